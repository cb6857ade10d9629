// Reports of one TOV evaluation: the JSON of docs/design.md section 7 and a short text for people.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "config/tov_setup.hpp"
#include "core/tov.hpp"
#include "sim/torque_effort.hpp"

namespace tov {

/// JSON number, or null for a non-finite value (no NaN or infinity ever reaches a file).
nlohmann::json finiteOrNull(double x);
nlohmann::json poseJson(const Pose& T);

/// The `tovsim eval --json` document. Infeasible evaluations have H, grad, mean_radius and
/// joint_velocity_integral null, `reason` and `failed_s` set, and samples up to the failing one.
/// With `effort` (a scenario with an `execution` section), also `effort` (E, s with W in
/// 1/(N m)^2) and `effort_grad` (dE/dx, object frame), null where not computed.
nlohmann::json evalJson(const TovSetup& setup, const TovData& data, const Pose& T_og,
                        const EffortData* effort = nullptr);

/// A few lines for a person: feasibility, H, gradient, metrics and the closest approach to a
/// singularity.
std::string evalText(const TovSetup& setup, const TovData& data, const Pose& T_og, const EffortData* effort = nullptr);

/// True if the evaluated path comes closer to a singularity than near_singular_threshold.
bool nearSingularity(const TovModel& model, const TovData& data);

}  // namespace tov
