// Result records of haptic trials and the files made from them: trials.csv (one row per trial
// and condition), a trace CSV per trial, and the summary statistics per condition (JSON).
//
// A TrialRecord is what a finished trial leaves behind (jobs/<trial>_<condition>.json in the
// output folder): batches resume from them and shards merge them, and trials.csv and
// summary.json are made from records only, so they are the same bytes however the batch ran.
// Units are in the column names; a value that does not exist (H of an infeasible grasp) is an
// empty cell / null, never NaN.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/columns.hpp"
#include "study/haptic_batch.hpp"

namespace tov {

/// What trials.csv shows of a trial; the JSON record holds the fields with a JSON key
/// (haptic_results.cpp lists them) and the trial's row of trials.csv, which keeps the others (to its
/// 10 significant digits). A value that does not exist is 0 here (the trial leaves it so) and an
/// empty cell in trials.csv.
struct TrialRecord {
  int trial = 0;
  CueCondition condition = CueCondition::kGuided;
  /// "ok" (executed and arrived, or admissible and feasible when not executing), "failed" (the
  /// trial ran; the grasp was inadmissible, infeasible, not grasped or did not arrive), "error"
  /// (the trial could not run; reason says why).
  std::string status;
  bool operator_closed = false;
  double approach_time = 0.0;  ///< s
  bool admissible = false;
  std::string admissibility;  ///< the grasp's fault (graspFaultName)
  bool feasible = false, executed = false, grasped = false, arrived = false;
  std::string reason;
  TovScore tov;                         ///< the chosen grasp's
  double cue_saturated_fraction = 0.0;  ///< of the ticks with a cue
  /// The chosen grasp's value of every cost the scenario scores with (its `costs`), in that order:
  /// two columns each (the entry's valid_column and column, sim/grasp_costs.hpp).
  std::vector<CostValue> costs;
  /// The torque effort measured in the execution (integral of qfrc_actuator^T W qfrc_actuator dt;
  /// s with W in 1/(N m)^2).
  double effort_measured = 0.0;
  /// Measured in the execution: mean and peak joint speed (rad/s), the largest TCP error and
  /// object slip, and the object's final position error (m).
  double mean_joint_speed = 0.0, peak_joint_speed = 0.0, max_tcp_error = 0.0, max_slip_position = 0.0,
         final_position_error = 0.0;
  Pose7 grasp{};
};

/// The record of a trial of a scenario scoring `costs` (its `costs`): a cost the result lacks (a
/// trial that failed before scoring) is recorded as not valid.
TrialRecord makeRecord(const HapticJob& job, const HapticTrialResult& result, bool executes,
                       const std::vector<GraspCostKind>& costs);
/// The job's record file (jobs/<trial>_<condition>.json).
nlohmann::json recordJson(const TrialRecord& r);
/// Throws std::runtime_error on a malformed record, or one whose row is not its fields'.
TrialRecord recordFromJson(const nlohmann::json& j);

/// The header and the records' rows, in the records' order; the cost columns are the first
/// record's (a batch's records all score the same costs).
std::string trialsCsv(const std::vector<TrialRecord>& records);
std::string hapticTraceCsv(const std::vector<HapticTraceRow>& rows);

/// Per condition: counts (closed, admissible, feasible = admissible and TOV-feasible, executed,
/// arrived, failed, errors) and
/// mean / std / n / 95% confidence half-width of H (admissible and feasible grasps), the
/// joint-velocity integral, each scored cost (same grasps, keyed by its name), and the measured mean
/// joint speed and torque effort (executed trials); with unguided and guided, the reductions guided
/// vs unguided (percent of the unguided mean). Conditions without trials are left out.
nlohmann::json hapticSummaryJson(const std::vector<TrialRecord>& records);

/// Mean, sample standard deviation, count and the half-width of the two-sided 95% confidence
/// interval of the mean (Student t); zeros for an empty list.
struct Stats {
  double mean = 0.0, std = 0.0, ci95 = 0.0;
  int n = 0;
};
Stats stats(const std::vector<double>& v);

/// The condition column of a record with a `condition` member (its name table's spelling): its
/// cell, and its read-back, which throws std::runtime_error for a name the table does not have.
template <class R>
Cell conditionCell(const R& r) {
  return std::string(conditionName(r.condition));
}
template <class R>
void readCondition(R& r, const nlohmann::json& j) {
  const std::string c = j.get<std::string>();
  const CueCondition* value = valueIn(kCueConditionNames, c);
  if (!value) throw std::runtime_error("bad condition '" + c + "'");
  r.condition = *value;
}

}  // namespace tov
