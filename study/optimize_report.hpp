// What `tovsim optimize` reports: the admissible grasp of least H at the scenario's placement
// (study/grasp_search.hpp does the search), from a start grasp, as JSON and as text.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "config/tov_setup.hpp"

namespace tov {

struct OptimizeReport {
  bool found = false;   ///< some start reached a feasible admissible grasp
  nlohmann::json json;  ///< `tovsim optimize --json`'s document
  std::string text;     ///< its text for people
};

/// Searches from T_start (object frame, m): with `local` only the descent from it, else from it
/// and its spread of starts. Throws std::runtime_error if the intuitive grasp has no IK solution
/// from robot.seed_q_deg.
OptimizeReport optimizeReport(const TovSetup& setup, const Pose& T_start, bool local);

}  // namespace tov
