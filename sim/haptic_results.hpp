// Result files of haptic trials: trials.csv (one row per trial and condition), a trace CSV per
// trial, and the summary statistics per condition (JSON). Units are in the column names; a value
// that does not exist (H of an infeasible grasp) is an empty cell / null, never NaN.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/haptic_batch.hpp"

namespace tov {

std::string hapticTrialsCsv(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& results);
std::string hapticTraceCsv(const std::vector<HapticTraceRow>& rows);

/// Per condition: counts (closed, admissible, feasible, executed, arrived) and mean / std / n of
/// H, the joint-velocity integral and the measured mean joint speed; with both conditions, the
/// reductions guided vs unguided (percent of the unguided mean).
nlohmann::json hapticSummaryJson(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& results);

/// Mean, sample standard deviation and count of a list (zeros for an empty one).
struct Stats {
  double mean = 0.0, std = 0.0;
  int n = 0;
};
Stats stats(const std::vector<double>& v);

}  // namespace tov
