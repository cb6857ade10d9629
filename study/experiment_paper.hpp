// The paper's own numbers (Ghalamzan et al., IROS 2017, section VI-B), the one place they are
// written: reproduce puts them into summary.json beside the results, and renders/plot_figures.py
// reads them from there.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

namespace tov {

/// Experiment 2's trials per path and condition.
inline constexpr int kPaperTrials = 6;

/// Experiment 2 on one path: the reductions guided against unguided (percent of the unguided mean)
/// of H and of the mean joint speed, and the paper's word where it gives no number.
struct PaperExperiment2 {
  std::string_view path;
  int H_reduction_pct;
  int joint_speed_reduction_pct;
  std::string_view note;  ///< "" where the numbers are the paper's
};

/// T3 had "no significant effect": about 0.
inline constexpr PaperExperiment2 kPaperExperiment2[] = {
    {"T1", 40, 25, ""}, {"T2", 87, 63, ""}, {"T3", 0, 0, "about 0"}};

/// The paper's experiment 2 on `path` under the keys of a haptic summary (hapticSummaryJson), and
/// `trials`. Throws std::out_of_range for a path the paper does not have.
nlohmann::json paperJson(std::string_view path);

}  // namespace tov
