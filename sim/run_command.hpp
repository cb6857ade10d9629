// `tovsim run`: execution trials of a scenario in MuJoCo, with per-trial CSV, a JSON summary,
// a time trace per trial and, with --render, a video and a still per trial.
#pragma once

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
  bool render = false;
};

/// Runs the trials and writes their results; throws on bad input (ConfigError, ModelError).
std::vector<ExecutionResult> executeTrials(const RunArgs& args);

/// `tovsim run`: executeTrials with one-line errors. Returns the exit code (0 ok; 2 bad input;
/// 1 a failure writing results).
int runRun(const RunArgs& args);

}  // namespace tov
