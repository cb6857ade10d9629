// Everything an execution or haptic trial of a scenario needs: the TOV setup (chain, path-sampled
// model, IK seed), the MuJoCo scene of its `execution` section, the object path and an mjData.
#pragma once

#include <memory>
#include <optional>

#include "config/tov_setup.hpp"
#include "core/object_path.hpp"
#include "sim/grasp_cost_context.hpp"
#include "sim/grasp_costs.hpp"
#include "sim/haptic_trial.hpp"
#include "sim/scene.hpp"
#include "sim/torque_effort.hpp"

namespace tov {

struct ExecutionSetup {
  TovSetup tov;
  Scene scene;
  std::unique_ptr<ObjectPath> path;
  MjDataPtr data;
  /// The costs that score every chosen grasp (the scenario's `costs`), and the haptic cue's: every
  /// cost but the TOV that the cue objective of one of its conditions names, on the cue's TOV model
  /// (haptic.cue_tov) and with effort.cue_steps (only with a `haptic` section).
  std::vector<OwnedCost> costs, cue_costs;

  const Scenario& scenario() const { return tov.scenario; }
};

/// Builds the setup of a scenario with an `execution` section. Throws ConfigError if it has none,
/// ModelError for a bad scene. Controllers and loops keep references into it: do not move it
/// after handing it out.
ExecutionSetup makeExecutionSetup(const Scenario& scenario);

/// The torque-effort model of a scenario with an `execution` section: the arm of robot.model, the
/// object's inertial from the scene's object body (`scene_model`, body `execution.object_body`),
/// the path timed by the `effort` section (its duration, or the execution's). Throws ConfigError.
EffortModel makeEffortModel(const TovSetup& tov, const mjModel* scene_model);
/// The same with other effort options than the scenario's.
EffortModel makeEffortModel(const TovSetup& tov, const mjModel* scene_model, const EffortOptions& options);
/// The same, loading the scene's MJCF.
EffortModel makeEffortModel(const TovSetup& tov);

/// The context of the scenario's costs on `model` (its TOV model, or the cue's) with `effort`
/// (its effort options, or the cue's): the carried object from `scene_model`'s object body (null:
/// no scene, and no object). Throws ConfigError for a scene without the object body.
GraspCostContext graspCostContext(const TovSetup& tov, const ObjectPath& path, const TovModel& model,
                                  const mjModel* scene_model, const EffortOptions& effort);
/// The costs of `kinds`, built in `context`. Throws ConfigError naming the scenario's file.
std::vector<OwnedCost> makeGraspCosts(const std::vector<GraspCostKind>& kinds, const GraspCostContext& context,
                                      const std::string& file);

/// The admissibility problem of a scenario's object at its initial pose (its `haptic` gripper,
/// limits and table height; the defaults without a haptic section).
GraspAdmissibility scenarioAdmissibility(const Scenario& scenario, const Pose& T_ro0);

/// The admissibility problem of the scenario's object on its table.
GraspAdmissibility makeAdmissibility(const ExecutionSetup& ex);

/// The inputs of a haptic trial of the scenario (references into `ex`).
HapticTrialSetup hapticTrialSetup(const ExecutionSetup& ex);
/// The same with another haptic section (`haptic` outlives the setup).
HapticTrialSetup hapticTrialSetup(const ExecutionSetup& ex, const HapticScenario& haptic);

}  // namespace tov
