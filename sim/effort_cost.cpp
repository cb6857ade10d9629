#include "sim/effort_cost.hpp"

#include <stdexcept>

namespace tov {

void EffortCost::evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                          Seeding /*seeding*/) const {
  EffortData& e = static_cast<EffortCostData&>(data).effort;
  if (order == CostOrder::kGradient) {
    evaluateEffortGradient(chain_, model_, e, T_og, q_start);
  } else {
    evaluateEffort(chain_, model_, e, T_og, q_start);
  }
  data.feasible = e.feasible;
  data.value = e.E;
  data.grad_valid = e.feasible && e.grad_valid;
  data.grad = data.grad_valid ? e.grad : Vec6::Zero();
}

std::unique_ptr<GraspCost> makeEffortCost(const GraspCostContext& c) {
  if (!c.object)
    throw std::invalid_argument("the torque effort needs an 'execution' section (the scene and the object's mass)");
  return std::make_unique<EffortCost>(
      c.chain, makeEffortModel(c.arm, c.chain, c.path, *c.object, c.effort, c.execution_duration));
}

}  // namespace tov
