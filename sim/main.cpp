// tovsim: the command-line front end (docs/design.md section 7).
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/commands.hpp"
#include "sim/haptic_study.hpp"
#include "sim/search_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tovsim: haptic shared-control grasping testbed (TOV cost, MuJoCo 2.2)"};
  app.require_subcommand(1);

  tov::EvalArgs eval;
  auto* eval_cmd = app.add_subcommand("eval", "TOV cost, gradient and path metrics of one grasp");
  eval_cmd->add_option("scenario", eval.scenario, "scenario YAML file")->required();
  eval_cmd->add_option("--grasp", eval.grasp, "grasp T_og as \"x y z qw qx qy qz\" (m; default: the scenario's)");
  eval_cmd->add_flag("--json", eval.json, "print the full result as JSON");

  tov::OptimizeArgs optimize;
  auto* optimize_cmd = app.add_subcommand("optimize", "admissible grasp of least H (local, from a start and a spread)");
  optimize_cmd->add_option("scenario", optimize.scenario, "scenario YAML file")->required();
  optimize_cmd->add_option("--grasp", optimize.grasp, "start grasp T_og \"x y z qw qx qy qz\" (m; default: the scenario's)");
  optimize_cmd->add_flag("--json", optimize.json, "print the result as JSON");
  optimize_cmd->add_flag("--local", optimize.local, "only the local descent from the start (no spread of starts)");

  tov::SweepArgs sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "object placements: intuitive grasp and admissible optimum per path");
  sweep_cmd->add_option("scenarios", sweep.scenarios, "scenario YAML files (one path each)")->required();
  sweep_cmd->add_option("--x", sweep.x, "object x range lo:hi:n (m)")->capture_default_str();
  sweep_cmd->add_option("--y", sweep.y, "object y range lo:hi:n (m)")->capture_default_str();
  sweep_cmd->add_option("--yaw", sweep.yaw, "object yaw range lo:hi:n (deg about world z)")->capture_default_str();
  sweep_cmd->add_option("--both-signs", sweep.both_signs, "paths (T2 or exp2_T2) swept with both signs of their rotation");
  sweep_cmd->add_option("--out", sweep.out_dir, "output folder")->capture_default_str();
  sweep_cmd->add_option("--threads", sweep.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  bool no_optimum = false;
  sweep_cmd->add_flag("--no-optimum", no_optimum, "intuitive grasp only");

  tov::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "trials in MuJoCo: haptic approach (if the scenario has one), grasp, post-grasp path");
  run_cmd->add_option("scenario", run.scenario, "scenario YAML file with an 'execution' (and optionally 'haptic') section")->required();
  run_cmd->add_option("--grasp", run.grasp, "grasp T_og as \"x y z qw qx qy qz\" (m; default: the scenario's)");
  run_cmd->add_option("--out", run.out_dir, "output folder")->capture_default_str();
  run_cmd->add_option("--trials", run.trials, "number of trials")->capture_default_str();
  run_cmd->add_option("--seed", run.seed, "haptic trials: batch seed (operator k is seeded from it and k)")
      ->capture_default_str();
  run_cmd->add_option("--threads", run.threads, "haptic trials: worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run_cmd->add_option("--shard", run.shard,
                      "haptic trials: run shard K of N (0 <= K < N: trials k with k % N == K); default: "
                      "SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT if set, else all");
  run_cmd->add_flag("--render", run.render, "write a video and a still per trial");
  bool no_traces = false;
  run_cmd->add_flag("--no-traces", no_traces, "haptic trials: skip the per-trial trace files (large batches)");

  std::string merge_out;
  std::vector<std::string> merge_shards;
  auto* merge_cmd = app.add_subcommand("merge", "join the shard folders of one haptic batch");
  merge_cmd->add_option("out", merge_out, "output folder")->required();
  merge_cmd->add_option("shards", merge_shards, "the shard folders (tovsim run --shard K/N --out ...)")->required();

  tov::ReproduceArgs reproduce;
  auto* reproduce_cmd = app.add_subcommand("reproduce", "run the paper's experiments into a folder");
  reproduce_cmd->add_option("--out", reproduce.out_dir, "output folder")->capture_default_str();
  reproduce_cmd->add_option("--scenarios", reproduce.scenarios_dir, "scenario folder (default: the source tree's)");
  bool no_video = false;
  reproduce_cmd->add_flag("--no-video", no_video, "skip the videos");
  reproduce_cmd->add_option("--trials", reproduce.trials, "experiment 2: trials per path and condition")
      ->check(CLI::PositiveNumber)->capture_default_str();
  reproduce_cmd->add_option("--study-trials", reproduce.study_trials,
                            "the larger study: virtual operators per path and condition")
      ->check(CLI::PositiveNumber)->capture_default_str();
  reproduce_cmd->add_option("--threads", reproduce.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  reproduce_cmd->add_option("--seed", reproduce.seed, "batch seed")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tovsim: error: " << e.what() << " (see tovsim --help)\n";
    return tov::kExitBadInput;
  }
  if (*eval_cmd) return tov::runEval(eval);
  if (*optimize_cmd) return tov::runOptimize(optimize);
  if (*sweep_cmd) {
    sweep.optimum = !no_optimum;
    return tov::runSweepCommand(sweep);
  }
  if (*run_cmd) {
    run.traces = !no_traces;
    return tov::runRun(run);
  }
  if (*merge_cmd) return tov::guardedCommand([&] {
    tov::mergeStudies(merge_out, merge_shards);
    std::cerr << "merged " << merge_shards.size() << " shards into " << merge_out << "\n";
    return tov::kExitOk;
  });
  if (*reproduce_cmd) {
    reproduce.video = !no_video;
    return tov::runReproduce(reproduce);
  }
  return tov::kExitBadInput;
}
