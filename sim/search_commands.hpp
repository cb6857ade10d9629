// tovsim optimize and tovsim sweep (sim/grasp_search.hpp does the work).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tov {

struct OptimizeArgs {
  std::string scenario;
  std::optional<std::string> grasp;  ///< start "x y z qw qx qy qz", default: the scenario's grasp
  bool json = false;
  bool local = false;  ///< only the local descent from the start (no spread of starts)
};
/// The admissible TOV optimum at the scenario's placement, from the start and the spread.
int runOptimize(const OptimizeArgs& args);

struct SweepArgs {
  std::vector<std::string> scenarios;
  std::string x = "0.30:0.80:11";   ///< object x range lo:hi:n (m, world)
  std::string y = "-0.40:0.20:11";  ///< object y range (m, world)
  std::string yaw = "0";            ///< object yaw range about world z (deg)
  /// Scenario labels ("T2") or names swept with both signs of their rotation.
  std::vector<std::string> both_signs;
  std::string out_dir = "out/sweep";
  int threads = 0;
  bool optimum = true;
};
/// The placement sweep: writes out_dir/sweep.csv, progress on stderr.
int runSweepCommand(const SweepArgs& args);

}  // namespace tov
