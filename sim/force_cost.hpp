// Task-oriented force manipulability along the path (beyond the paper; docs/design.md section 5,
// 'Force manipulability'): a third GraspCost, added as a user would add one (its own files, a
// factory, three lines in sim/grasp_costs.hpp).
//
// For a grasp T_og, at the TOV model's samples s_i along the joint path q(s_i) the TOV follows:
//   w_c = (f_o, tau_c)       the wrench the gripper applies to the object about its centre of
//                            mass, object frame: f_o = m R_ro^T (a_c - g), tau_c = I alpha +
//                            omega x I omega, with the path traversed uniformly in T
//   w_g = (R_go f_o, R_go (tau_c + (c_o - t_og) x f_o))   the same wrench at the TCP, TCP frame
//   d = w_g / |w_g|,  p = J^T d,  h_f = |p|^2 = 1 / r_f^2
// (J the 6 x 6 body Jacobian at the TCP, rows (v, w); r_f the radius of the force ellipsoid
// {w : |J^T w| <= 1} along d), and F = integral of h_f ds by the TOV model's quadrature. Small F:
// the arm holds the load's direction with little joint torque per unit of wrench. The exact dF/dx
// (x = (dt, dtheta) of perturbGrasp) adds the path through q (dq = J^-1 G dx) and the path
// through d (the moment arm and the frame of w_g). Square 6-joint arms on the spatial task only.
//
// Model/Data split: ForceModel is const (the TOV model it follows, the grasp-independent wrench per
// sample), ForceCostData the workspace (a TovData for the joint path) and the per-sample results.
// evaluate allocates nothing.
#pragma once

#include <vector>

#include "core/grasp_cost.hpp"
#include "core/tov.hpp"
#include "sim/grasp_cost_context.hpp"

namespace tov {

/// Everything about F that does not depend on the grasp.
struct ForceModel {
  /// The context's TOV model, without its gradient and its sigma_min report: the joint path and
  /// the feasibility F follows (the same samples, options and quadrature weights).
  TovModel tov;
  double duration = 0.0;  ///< s, the uniform traversal's T (s_dot = 1/T)
  /// Per sample, object frame: the force f_o (N) the gripper applies to the object and its moment
  /// tau_o = tau_c + c_o x f_o (N m) about the object frame's origin.
  std::vector<Vec3> force, moment;
};

/// The cost's data: the joint path's TovData and the per-sample integrand.
struct ForceCostData : GraspCostData {
  ForceCostData(const Chain& chain, const ForceModel& model);
  TovData tov;
  std::vector<double> h;       ///< h_f(s_i) = |J^T d|^2 (valid up to tov.evaluated when feasible)
  std::vector<Vec6> dh;        ///< dh_f/dx at s_i (with CostOrder::kGradient)
  std::vector<Vec6> wrench_g;  ///< w_g(s_i) = (f_g [N], tau_g [N m]), TCP frame
  ChainData chain;             ///< workspace of the Jacobian contraction
};

/// F on its own copy of the chain.
class ForceCost final : public ChainModelCost<ForceModel, ForceCostData> {
 public:
  using ChainModelCost::ChainModelCost;
  /// The TOV's joint path (with `seeding`), then F and, with CostOrder::kGradient, dF/dx.
  void evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                Seeding seeding = Seeding::kContinuation) const override;
};

/// The model on the context's TOV model, path, carried object and execution duration, with the
/// arm model's gravity. Throws std::invalid_argument without the object, for a non-positive
/// duration, a chain that is not a square 6-joint arm on the spatial task, or a sample where the
/// wrench vanishes.
ForceModel makeForceModel(const GraspCostContext& context);

/// F of the context (makeForceModel's model); throws as it does.
std::unique_ptr<GraspCost> makeForceCost(const GraspCostContext& context);

}  // namespace tov
