// Reports of one TOV evaluation: the JSON of docs/design.md section 7 and a short text for people.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/grasp_evaluator.hpp"
#include "config/tov_setup.hpp"
#include "core/grasp_cost.hpp"
#include "core/tov.hpp"
#include "sim/grasp_costs.hpp"

namespace tov {

/// JSON number, or null for a non-finite value (no NaN or infinity ever reaches a file).
nlohmann::json finiteOrNull(double x);
nlohmann::json poseJson(const Pose& T);

/// One cost's evaluation at the grasp, for the reports.
struct EvaluatedCost {
  GraspCostKind kind;
  const GraspCostData* data;
};

/// "feasible", or why not: the reason, where along the path, and for a joint limit the joint and
/// its value (eval's reason_detail).
std::string feasibilityText(const TovSetup& setup, const TovData& data);

/// The costs of an evaluation, for the reports (pointers into `e`).
std::vector<EvaluatedCost> evaluatedCosts(const GraspEvaluator& evaluator, const GraspEvaluation& e);

/// The `tovsim eval --json` document. Infeasible evaluations have H, grad, mean_radius and
/// joint_velocity_integral null, `reason` and `failed_s` set, and samples up to the failing one.
/// Each of `costs` (the scenario's `costs`) adds its value under its name and its gradient under
/// `<name>_grad` (object frame), null where it does not exist, and their units.
nlohmann::json evalJson(const TovSetup& setup, const TovData& data, const Pose& T_og,
                        const std::vector<EvaluatedCost>& costs = {});

/// A few lines for a person: feasibility, H, gradient, metrics, the costs and the closest
/// approach to a singularity.
std::string evalText(const TovSetup& setup, const TovData& data, const Pose& T_og,
                     const std::vector<EvaluatedCost>& costs = {});

/// True if the evaluated path comes closer to a singularity than near_singular_threshold.
bool nearSingularity(const TovModel& model, const TovData& data);

}  // namespace tov
