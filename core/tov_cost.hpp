// The TOV (core/tov.hpp) as a GraspCost: value H, gradient dH/dx of the model's gradient method.
#pragma once

#include <utility>

#include "core/grasp_cost.hpp"
#include "core/tov.hpp"

namespace tov {

/// The TOV's data: the evaluation's whole TovData (H, dH/dx and the path metrics).
struct TovCostData : GraspCostData {
  TovCostData(const Chain& chain, const TovModel& model) : tov(chain, model) {}
  TovData tov;
};

/// H of a TovModel's path, on its own copies of the chain and the model.
class TovCost final : public ChainModelCost<TovModel, TovCostData> {
 public:
  using ChainModelCost::ChainModelCost;
  /// Forms dH/dx whatever `order` asks, by the model's gradient method (none: not valid).
  void evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                Seeding seeding = Seeding::kContinuation) const override;
};

}  // namespace tov
