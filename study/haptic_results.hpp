// Result records of haptic trials and the files made from them: trials.csv (one row per trial
// and condition), a trace CSV per trial, and the summary statistics per condition (JSON).
//
// A TrialRecord is what a finished trial leaves behind (jobs/<trial>_<condition>.json in the
// output folder): batches resume from them and shards merge them, and trials.csv and
// summary.json are made from records only, so they are the same bytes however the batch ran.
// Units are in the column names; a value that does not exist (H of an infeasible grasp) is an
// empty cell / null, never NaN.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/haptic_batch.hpp"

namespace tov {

struct TrialRecord {
  int trial = 0;
  CueCondition condition = CueCondition::kGuided;
  /// "ok" (executed and arrived, or admissible and feasible when not executing), "failed" (the
  /// trial ran; the grasp was inadmissible, infeasible, not grasped or did not arrive), "error"
  /// (the trial could not run; reason says why).
  std::string status;
  std::string reason;
  bool operator_closed = false, admissible = false, feasible = false, executed = false, arrived = false;
  double H = 0.0, joint_velocity_integral = 0.0, mean_joint_speed = 0.0, approach_time = 0.0;
  Pose7 grasp{};
  std::string csv_row;  ///< this trial's row of trials.csv (with its newline)
};

TrialRecord makeRecord(const HapticJob& job, const HapticTrialResult& result, bool executes);
nlohmann::json recordJson(const TrialRecord& r);
/// Throws std::runtime_error on a malformed record.
TrialRecord recordFromJson(const nlohmann::json& j);

/// The header and the records' rows, in the records' order.
std::string trialsCsv(const std::vector<TrialRecord>& records);
std::string hapticTraceCsv(const std::vector<HapticTraceRow>& rows);

/// Per condition: counts (closed, admissible, feasible = admissible and TOV-feasible, executed,
/// arrived, failed, errors) and
/// mean / std / n / 95% confidence half-width of H (admissible and feasible grasps), the
/// joint-velocity integral and the measured mean joint speed; with both conditions, the
/// reductions guided vs unguided (percent of the unguided mean).
nlohmann::json hapticSummaryJson(const std::vector<TrialRecord>& records);

/// Mean, sample standard deviation, count and the half-width of the two-sided 95% confidence
/// interval of the mean (Student t); zeros for an empty list.
struct Stats {
  double mean = 0.0, std = 0.0, ci95 = 0.0;
  int n = 0;
};
Stats stats(const std::vector<double>& v);

}  // namespace tov
