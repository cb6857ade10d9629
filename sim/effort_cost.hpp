// The torque effort E (sim/torque_effort.hpp) as a GraspCost: value E (s, with W in 1/(N m)^2),
// its exact gradient dE/dx.
#pragma once

#include "core/grasp_cost.hpp"
#include "sim/grasp_cost_context.hpp"
#include "sim/torque_effort.hpp"

namespace tov {

/// The effort's data: the evaluation's whole EffortData (E, dE/dx, the torques along the path).
struct EffortCostData : GraspCostData {
  EffortCostData(const Chain& chain, const EffortModel& model) : effort(chain, model) {}
  EffortData effort;
};

/// E of an effort model it owns, on its own copy of the chain.
class EffortCost final : public ChainModelCost<EffortModel, EffortCostData> {
 public:
  using ChainModelCost::ChainModelCost;
  /// The gradient costs about two evaluations of E; `seeding` is not used (E's IK always continues
  /// from q_start).
  void evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                Seeding seeding = Seeding::kContinuation) const override;
};

/// E of the context's path, arm and carried object with its effort options. Throws
/// std::invalid_argument without the object (no `execution` section) or for bad options.
std::unique_ptr<GraspCost> makeEffortCost(const GraspCostContext& context);

}  // namespace tov
