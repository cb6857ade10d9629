// A cost of a grasp over the object's post-grasp path, in the shape of Crocoddyl's calc/calcDiff
// and MJPC's residuals: a const model that knows the chain, the path and its own options, and a
// preallocated data per thread that one evaluation fills with the value and its gradient.
//
// The gradient is with respect to x = (dt, dtheta) of perturbGrasp (core/tov.hpp): the grasp's
// translation (per m) and rotation (per rad), in the object frame. A cost names nothing outside
// itself; sim/grasp_costs.hpp lists the costs a scenario can name and builds them.
#pragma once

#include <memory>
#include <utility>

#include "core/chain.hpp"
#include "core/joint_path.hpp"
#include "core/se3.hpp"

namespace tov {

/// What one evaluation leaves; a cost's own data extends it with its workspace and path metrics.
struct GraspCostData {
  virtual ~GraspCostData() = default;
  bool feasible = false;     ///< the value exists (the joint path followed the object's path)
  double value = 0.0;        ///< in the cost's unit (GraspCostEntry::unit); 0 where infeasible
  bool grad_valid = false;   ///< the gradient exists (it was asked for and could be formed)
  Vec6 grad = Vec6::Zero();  ///< d value / dx: per m (3), per rad (3), object frame; 0 where not valid
};

/// Whether an evaluation forms the gradient too (a cost may form it anyway where it is free).
enum class CostOrder { kValue, kGradient };

class GraspCost {
 public:
  virtual ~GraspCost() = default;
  /// A workspace for this cost (one per thread).
  virtual std::unique_ptr<GraspCostData> makeData() const = 0;
  /// The cost of grasp T_og (gripper pose in the object frame), and with CostOrder::kGradient its
  /// gradient, into `data` (made by this cost's makeData). q_start seeds the IK at s = 0 and so
  /// selects the arm's branch; `seeding` kWarm starts from the path `data` holds (the haptic loop,
  /// the grasp moved a little). Allocates nothing.
  virtual void evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                        Seeding seeding = Seeding::kContinuation) const = 0;
};

/// A cost on its own copies of the chain and of its Model, whose Data (a GraspCostData) is made
/// from both: the shape every cost of sim/grasp_costs.hpp has. A cost derives from it and defines
/// evaluate.
template <class Model, class Data>
class ChainModelCost : public GraspCost {
 public:
  ChainModelCost(Chain chain, Model model) : chain_(std::move(chain)), model_(std::move(model)) {}
  std::unique_ptr<GraspCostData> makeData() const override { return std::make_unique<Data>(chain_, model_); }

 protected:
  Chain chain_;
  Model model_;
};

}  // namespace tov
