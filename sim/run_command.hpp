// `tovsim run`: execution trials of a scenario in MuJoCo, with per-trial CSV, a JSON summary,
// a time trace per trial and, with --render, a video and a still per trial.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/execution.hpp"

namespace tov {

struct RunArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz"; default: the scenario's grasp
  std::string out_dir = "out/run";
  int trials = 1;
  std::uint64_t seed = 1;  ///< haptic trials: operator k is seeded from (seed, k)
  int threads = 0;         ///< haptic trials: 0 = all cores
  std::optional<std::string> shard;  ///< haptic trials: "K/N" (default: Slurm's array task, or all)
  bool render = false;
  bool traces = true;      ///< haptic trials: write the per-trial traces
};

/// Runs the trials and writes their results; throws on bad input (ConfigError, ModelError).
std::vector<ExecutionResult> executeTrials(const RunArgs& args);

/// An execution trace as CSV (time, phase, s, joints, TCP / planned / object poses, errors).
std::string traceCsv(const std::vector<TraceRow>& rows);

/// `tovsim run`: haptic trials (runStudy: resumable, shardable) if the scenario has a `haptic`
/// section and no --grasp is given, execution trials otherwise; one-line errors. Returns the exit code (0 ok; 2 bad input;
/// 1 a failure writing results).
int runRun(const RunArgs& args);

}  // namespace tov
