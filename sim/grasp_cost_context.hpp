// What a grasp cost is built from (sim/grasp_costs.hpp): references into a scenario's setup, and
// the options a cost takes. A cost copies what it keeps, so it outlives the context.
#pragma once

#include <optional>

#include "core/chain.hpp"
#include "core/object_path.hpp"
#include "core/tov.hpp"
#include "sim/torque_effort.hpp"

namespace tov {

struct GraspCostContext {
  const Chain& chain;
  const ObjectPath& path;
  /// The TOV's model on `path`: the scenario's for a score, haptic.cue_tov's for the cue.
  const TovModel& tov;
  const mjModel* arm;  ///< robot.model as loaded (the arm's dynamics)
  /// The carried object's inertial, from the scene's object body; unset without an `execution`
  /// section (costs that need the object refuse to be built).
  std::optional<CarriedObject> object;
  /// The scenario's `effort` section; for the cue, its steps are effort.cue_steps.
  EffortOptions effort;
  double execution_duration = 0.0;  ///< s, the execution's path duration
};

}  // namespace tov
