// `tovsim run SCENARIO`: haptic trials (study/haptic_study.hpp: resumable, shardable) if the
// scenario has a `haptic` section and no --grasp is given, execution trials otherwise
// (study/execution_batch.hpp). With --sweep, one such batch per point of a product of key values
// (study/key_sweep.hpp).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "study/execution_batch.hpp"
#include "study/haptic_study.hpp"
#include "study/key_sweep.hpp"

namespace tov {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> concatenated(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct RunArgs {
  /// Haptic trials: the batch, but for its shard (below). Execution trials: its scenario, out_dir,
  /// trials and render.
  StudyArgs study;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz"; default: the scenario's grasp
  std::optional<std::string> shard;  ///< haptic trials: "K/N" (default: Slurm's array task, or all)
  std::vector<std::string> sweeps;   ///< --sweep key=v1,v2,...: one batch per point of the product
};

/// The shard of this run: --shard K/N, else a Slurm job array's task (SLURM_ARRAY_TASK_ID among
/// SLURM_ARRAY_TASK_COUNT tasks, counted from SLURM_ARRAY_TASK_MIN), else the whole batch.
void shardFromArgs(const RunArgs& args, int& index, int& count) {
  index = 0;
  count = 1;
  if (args.shard) {
    parseShard(*args.shard, "--shard", index, count);
    return;
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* n = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !n) return;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  try {
    const int k = std::stoi(id) - (min ? std::stoi(min) : 0);
    parseShard(std::to_string(k) + "/" + n, "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT", index, count);
  } catch (const std::logic_error&) {
    throw ConfigError(std::string("SLURM_ARRAY_TASK_ID/COUNT are not numbers: '") + id + "', '" + n + "'");
  }
}

/// The scenario's trials into s.out_dir: a haptic batch if it has a haptic section and no --grasp
/// is given, execution trials otherwise.
void runTrials(const RunArgs& args, const StudyArgs& s) {
  const Scenario sc = loadScenario(s.scenario, s.sets);
  if (sc.haptic.present && !args.grasp) {
    StudyArgs study = s;
    shardFromArgs(args, study.shard_index, study.shard_count);
    runStudy(study);
  } else
    executeTrials({s.scenario, args.grasp, s.out_dir, s.trials, s.render, s.sets});
}

/// One batch per point of the --sweep product, each in OUT/<its values> (sweepPointFolder) under
/// the point's overrides after the --set ones, and OUT/index.csv of them, written first.
void runSweep(const RunArgs& args) {
  std::vector<SweepAxis> axes;
  for (const std::string& text : args.sweeps) axes.push_back(parseSweepAxis(text));
  const std::vector<std::vector<std::string>> points = sweepPoints(axes);
  std::set<std::string> folders;
  for (const auto& p : points)
    if (!folders.insert(sweepPointFolder(p)).second)
      throw ConfigError("--sweep: two points share the folder " + sweepPointFolder(p));
  for (const auto& p : points) loadScenario(args.study.scenario, concatenated(args.study.sets, p));  // all valid
  const fs::path out(args.study.out_dir);
  writeFileAtomic((out / "index.csv").string(), sweepIndexCsv(axes, points));
  for (std::size_t k = 0; k < points.size(); ++k) {
    StudyArgs s = args.study;
    s.sets = concatenated(s.sets, points[k]);
    s.out_dir = (out / sweepPointFolder(points[k])).string();
    if (!s.quiet) std::cerr << "sweep: point " << k + 1 << "/" << points.size() << ": " << s.out_dir << "\n";
    runTrials(args, s);
  }
  std::cerr << "wrote " << (out / "index.csv").string() << " (" << points.size() << " points)\n";
}

int runRun(const RunArgs& args) {
  return guardedCommand([&] {
    if (args.sweeps.empty())
      runTrials(args, args.study);
    else
      runSweep(args);
    return kExitOk;
  });
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto no_traces = std::make_shared<bool>(false);
  CLI::App* cmd =
      app.add_subcommand("run", "trials in MuJoCo: haptic approach (if the scenario has one), grasp, post-grasp path");
  cmd->add_option("scenario", args->study.scenario,
                  "scenario YAML file with an 'execution' (and optionally 'haptic') section")
      ->required();
  cmd->add_option("--grasp", args->grasp, "grasp T_og as \"x y z qw qx qy qz\" (m; default: the scenario's)");
  addSetOption(cmd, args->study.sets);
  cmd->add_option("--sweep", args->sweeps,
                  "sweep a scenario key over values, e.g. --sweep haptic.cue_gains.rotation=0.01,0.02,0.04 "
                  "(repeatable: the cartesian product; each point a batch in OUT/<its values>, listed in "
                  "OUT/index.csv)")
      ->allow_extra_args(false);
  cmd->add_option("--out", args->study.out_dir, "output folder")->capture_default_str();
  cmd->add_option("--trials", args->study.trials, "number of trials")->capture_default_str();
  cmd->add_option("--seed", args->study.seed, "haptic trials: batch seed (operator k is seeded from it and k)")
      ->capture_default_str();
  cmd->add_option("--threads", args->study.threads, "haptic trials: worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "haptic trials: run shard K of N (0 <= K < N: trials k with k % N == K); default: "
                  "SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT if set, else all");
  cmd->add_flag("--render", args->study.render, "write a video and a still per trial");
  cmd->add_flag("--no-traces", *no_traces, "haptic trials: skip the per-trial trace files (large batches)");
  return {cmd, [args, no_traces] {
            args->study.traces = !*no_traces;
            return runRun(*args);
          }};
}

}  // namespace tov
