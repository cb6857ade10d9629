// The placement sweep of the scene identification (`tovsim sweep`, `tovsim reproduce`): per object
// placement, the intuitive grasp's TOV and the admissible optimum of each path, into
// OUT/sweep.csv (study/grasp_search.hpp does the work; this is its batch with progress).
#pragma once

#include <string>
#include <vector>

#include "study/grasp_search.hpp"

namespace tov {

struct SweepArgs {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;    ///< --set key=value overrides, of every scenario
  std::string x = "0.30:0.80:11";   ///< object x range lo:hi:n (m, world)
  std::string y = "-0.40:0.20:11";  ///< object y range (m, world)
  std::string yaw = "0";            ///< object yaw range about world z (deg)
  /// Scenario labels ("T2") or names swept with both signs of their rotation.
  std::vector<std::string> both_signs;
  std::string out_dir = "out/sweep";
  int threads = 0;
  /// The rows that get the admissible optimum: all, needed (those the scene identification's
  /// criterion reads: sweepOptimumNeeded) or none (kSweepOptimumNames).
  std::string optimum = "all";
};
/// Runs the sweep, progress on stderr, and writes out_dir/sweep.csv. Throws ConfigError on bad
/// ranges, scenarios or `optimum`.
std::vector<SweepRow> sweepPlacements(const SweepArgs& args);

}  // namespace tov
