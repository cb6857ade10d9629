// `tovsim reproduce`: the paper's experiments and figures, and the studies beyond it, into one
// folder. This file runs the registry's experiments (study/experiments.cpp; their parts are
// study/experiment_*.cpp), which write their data (CSV, JSON); the figures and report.md are
// drawn from those files by renders/plot_figures.py (matplotlib), the scene's while the studies
// run.
//
//   DIR/tov_intuitive.csv           TOV of the intuitive grasp on T1-T3
//   DIR/execution/T*/               that grasp executed in MuJoCo (scripted, no operator)
//   DIR/fig2/fig2.csv               2-link arm on a vertical line: configurations, ellipses, a(s)
//   DIR/fig3/fig3.csv               2-link arm on a half circle: mean a and joint-velocity
//                                   integral against the grasp position on the top edge
//   DIR/exp1/                       experiment 1 (passive follower), trace; ablation.csv: the
//                                   exact gradient against the eq. (16) one along the run
//   DIR/sweep/coarse/, sweep/zoom/  the placement sweeps of the scene identification (tovsim
//                                   sweep: T1, T2 with both signs, T3), the zoom around the
//                                   scenarios' placement in 2 cm steps
//   DIR/exp2/T*/                    experiment 2, `trials` per path and condition
//   DIR/study/T*/                   the same with `study_trials` virtual operators
//   DIR/cues/T*/, cues_passive/T*/  the cue-law study: `cue_trials` people, and passive followers
//                                   from their grasps, per path and condition
//   DIR/panda_study/T*/             the same people with the Franka Emika Panda, a 7-joint arm
//                                   in its own identified scene
//   DIR/videos/T*/                  one video per path and condition (unless --no-video)
//   DIR/summary.json                every number of the report, and the paper's (per experiment
//                                   its entry; `settings`)
#include "study/reproduce.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "study/child_process.hpp"
#include "study/data_folder.hpp"
#include "study/job_pool.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

void checkArgs(const ReproduceArgs& args) {
  if (args.trials < 1 || args.study_trials < 1 || args.cue_trials < 1)
    throw ConfigError("--trials, --study-trials and --cue-trials must be at least 1");
  if (args.sweep_points < 0 || args.sweep_points == 1)
    throw ConfigError("--sweep-points must be 0 (the default grids) or at least 2");
}

/// The direct parts, in the registry's order.
void runDirectParts(const ReproduceArgs& args, nlohmann::json& summary) {
  for (const Experiment& e : experiments()) {
    if (!e.run) continue;
    summary[std::string(e.name)] = e.run(args);
    std::cerr << "reproduce: " << e.name << " done (" << e.reproduces << ")\n";
  }
}

/// Every batch of every experiment through one pool of workers (no core waits between paths or
/// experiments); then each experiment, with its own outcomes, summarises itself.
void runBatchExperiments(const ReproduceArgs& args, nlohmann::json& summary) {
  const std::vector<ExperimentBatches> parts = reproduceBatches(args);
  std::vector<StudyArgs> all;
  for (const ExperimentBatches& p : parts) all.insert(all.end(), p.batches.begin(), p.batches.end());
  const std::vector<StudyOutcome> outcomes = runStudies(all, args.threads);
  size_t trials = 0, resumed = 0;
  for (const StudyOutcome& o : outcomes) trials += o.records.size(), resumed += static_cast<size_t>(o.resumed);
  if (resumed > 0)
    std::cerr << "reproduce: " << resumed << " of " << trials << " trials resumed from an earlier run into "
              << args.out_dir << "\n";
  auto next = outcomes.begin();
  for (const ExperimentBatches& p : parts) {
    const Experiment& e = *p.experiment;
    const std::vector<StudyOutcome> own(next, next + static_cast<std::ptrdiff_t>(p.batches.size()));
    next += static_cast<std::ptrdiff_t>(p.batches.size());
    for (size_t i = 0; i < own.size(); ++i)
      std::cerr << "  " << e.name << " " << e.scenarios[i].label << ": " << own[i].records.size() << " trials ("
                << own[i].ran << " run, " << own[i].resumed << " resumed), done after " << own[i].wall_seconds
                << " s\n";
    if (!e.summarize || own.empty()) continue;
    const ExperimentTables tables = e.summarize(e, p.batches, own);
    for (const auto& [file, text] : tables.files) writeFileAtomic(file, text);
    summary[std::string(e.name)] = tables.summary;
    std::cerr << "reproduce: " << e.name << " done (" << e.reproduces << ")\n";
  }
}

/// The figure process (renders/plot_figures.py --staged) on the files in `out`: it imports at
/// once, draws the scene's figures once sent "scene" (from the direct parts' summary in
/// `scene_summary`) and the studies' (with up to `jobs` processes) once sent "studies".
std::unique_ptr<ChildProcess> startFigures(const std::string& out, const std::string& scene_summary, int jobs) {
  // Debian's interpreter, whose matplotlib / numpy / scipy scripts/install-deps.sh installs.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{python, dataFolder() + "/renders/plot_figures.py", out, "--staged", "--summary",
                               scene_summary, "--jobs", std::to_string(jobs)},
      /*with_input*/ true);
}

}  // namespace

std::vector<ExperimentBatches> reproduceBatches(const ReproduceArgs& args) {
  std::vector<ExperimentBatches> parts;
  for (const Experiment& e : experiments())
    if (e.plan) parts.push_back({&e, experimentBatches(args, e)});
  return parts;
}

void reproducePaper(const ReproduceArgs& given) {
  checkArgs(given);
  ReproduceArgs args = given;
  if (args.scenarios_dir.empty()) args.scenarios_dir = defaultScenariosDir();
  fs::create_directories(args.out_dir);
  nlohmann::json summary;
  summary["settings"] = {{"trials", args.trials},
                         {"study_trials", args.study_trials},
                         {"cue_trials", args.cue_trials},
                         {"seed", args.seed},
                         {"sweep_points", args.sweep_points},
                         {"video", args.video},
                         {"video_fps", args.video_config.fps}};
  // The figure process starts first: its imports fill the core the direct parts' serial steps
  // leave idle. The scene's figures read only the direct parts' files: it draws them while the
  // studies run (where the python step would otherwise leave a core idle at the end), then waits
  // for the studies. It reads the direct parts' summary from a file of its own: summary.json marks
  // a finished run.
  const std::string scene_summary = args.out_dir + "/.scene_summary.json";
  const std::unique_ptr<ChildProcess> figures =
      startFigures(args.out_dir, scene_summary, resolveThreads(args.threads, 2));
  runDirectParts(args, summary);
  writeFileAtomic(scene_summary, summary.dump(2) + "\n");
  figures->send("scene\n");  // if it has failed, the wait says so
  runBatchExperiments(args, summary);
  writeFileAtomic(args.out_dir + "/summary.json", summary.dump(2) + "\n");
  figures->send("studies\n");
  const bool drawn = figures->wait();
  fs::remove(scene_summary);
  if (!drawn)
    throw std::runtime_error("figures: " + figures->command() + " failed (results are in " + args.out_dir + ")");
  std::cout << "wrote " << args.out_dir << "/{report.md,summary.json,figures/} and every experiment's results\n";
}

}  // namespace tov
