// TOV for a redundant arm: a 6-D (spatial) task and one more joint than that (docs/redundant_tov.md).
//
// The joint path is the redundant resolution of core/joint_path.hpp: the minimum-norm velocity
// solution plus the null-space term -kappa N grad(phi) (Liegeois's mid-range criterion, kappa =
// TovOptions::null_space_gain), discretised as an explicit Euler predictor followed by the
// closest-point projection onto the sample's pose; the grasp configuration is the closest point to
// the seed on the s = 0 self-motion manifold. H and its exact gradient w.r.t. the grasp follow
// sections 2 and 3 of that document. evaluateTov dispatches here for the redundant resolution; the
// square case never comes here.
#pragma once

#include <vector>

#include "core/tov.hpp"

namespace tov {

/// evaluateTov for the redundant resolution. Fills the same TovData results; the seeding mode is
/// not used (the resolution fixes the path from q_seed). Allocates nothing.
void evaluateRedundantTov(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og,
                          const VecQ& q_seed);

/// A configuration on a pose's self-motion manifold and its signed joint-space arc length sigma
/// (rad) from the closest point to the seed.
struct SelfMotionPoint {
  double sigma = 0.0;
  VecQ q;
};

/// The self-motion manifold {q : FK(q) = T_w_tcp} of a 7-joint chain through the closest point to
/// q_seed (docs/redundant_tov.md section 4): steps of `step` rad along the kernel direction n of J,
/// each projected back onto the pose, both ways, until a joint leaves its range (with
/// options.joint_limits hard), sigma_min(J) < options.singular_threshold, a projection fails,
/// `max_points_per_side` points, or the curve closes. Ordered by sigma; point sigma = 0 is the
/// closest point itself. Empty if that one cannot be found or is not usable.
std::vector<SelfMotionPoint> traceSelfMotion(const Chain& chain, const Pose& T_w_tcp, const VecQ& q_seed,
                                             const TovOptions& options, double step, int max_points_per_side);

}  // namespace tov
