#include "core/tov_cost.hpp"

namespace tov {

void TovCost::evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder /*order*/,
                       Seeding seeding) const {
  TovData& t = static_cast<TovCostData&>(data).tov;
  evaluateTov(chain_, model_, t, T_og, q_start, seeding);
  data.feasible = t.feasible;
  data.value = t.H;
  data.grad_valid = t.feasible && model_.options.gradient != GradientMethod::kNone;
  data.grad = t.grad;
}

}  // namespace tov
