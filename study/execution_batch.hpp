// Execution trials of a scenario in MuJoCo (no operator: the slave alone carries out a given
// grasp along the post-grasp path), with per-trial CSV, a JSON summary, a time trace per trial
// and, optionally, a video and a still per trial:
//   OUT/trials.csv, OUT/summary.json, OUT/trace_<k>.csv  the same bytes every run
//   OUT/timing.json                                      the wall times of this run
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/execution.hpp"

namespace tov {

struct ExecutionBatchArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< "x y z qw qx qy qz"; default: the scenario's grasp
  std::string out_dir = "out/run";
  int trials = 1;
  bool render = false;            ///< a video and a still per trial
  std::vector<std::string> sets;  ///< --set key=value overrides of the scenario's keys
};

/// Runs the trials and writes their results; throws on bad input (ConfigError, ModelError).
std::vector<ExecutionResult> executeTrials(const ExecutionBatchArgs& args);

/// trials.csv: a row per trial (trial k is results[k]).
std::string executionTrialsCsv(const std::vector<ExecutionResult>& results);

/// summary.json: the scenario's name, the grasp, and per trial the quantities of trials.csv (keys
/// without the unit suffixes).
nlohmann::json executionSummaryJson(const std::string& scenario, const Pose& T_og,
                                    const std::vector<ExecutionResult>& results);

/// An execution trace as CSV (time, phase, s, joints, TCP / planned / object poses, errors); `joints`
/// (the chain's dof) names the joint cells q1..qn, qd1..qn.
std::string traceCsv(const std::vector<TraceRow>& rows, int joints);

}  // namespace tov
