// The admissible TOV optimum: the grasp that the best possible guided operator could reach.
//
// Minimises H(T_og) over the admissible grasps of core/grasp_admissibility, locally, by projected
// gradient descent with an Armijo backtracking line search on the exact gradient dH/dx of
// core/tov. Why this method: the admissible set is only available as a projection (projectGrasp)
// and a membership test (checkGrasp), not as smooth constraint functions, which SQP or an
// augmented Lagrangian would need; the projection also handles the set's corners (tilt and
// centre-offset limits active together) without an active-set logic. H is infeasible (IK,
// joint limit, singularity) outside an unknown region, so every trial step is simply evaluated
// and rejected (step halved) when infeasible.
//
// Metric: x = (dt, dtheta) in the object frame mixes m and rad; the step is taken in scaled
// coordinates (dt / length_scale, dtheta), i.e. the descent direction is
// -(length_scale^2 grad_t, grad_theta).
//
// IK branch: every trial grasp is seeded from the arm configuration of the current accepted grasp
// at s = 0 (and warm along the path), so the optimiser follows the arm's branch continuously, as
// an operator moving the master would. A new start is reached from the seed by IK continuation
// between the grasps (seedTowardGrasp).
//
// sigma_min: the trial evaluations skip the model's exact minimum singular value (its SVDs are
// most of an evaluation's time and only the returned grasp reports it); the returned grasp's is
// computed once, from its own evaluation's Jacobians and bounds: the same bits. optimizeGrasp
// keeps the best start's evaluation aside and computes it for that one only.
#pragma once

#include <vector>

#include "core/grasp_admissibility.hpp"
#include "core/tov.hpp"
#include "core/tov_score.hpp"

namespace tov {

struct GraspOptimizerOptions {
  int max_iterations = 60;           ///< accepted steps at most, per start
  int max_backtracks = 10;           ///< step halvings per iteration before stopping
  double length_scale = 0.1;         ///< m per rad in the step metric
  double initial_step = 0.2;         ///< first trial step, scaled units (rad, or length_scale m)
  double armijo = 1e-4;              ///< sufficient-decrease constant c in H_new <= H + c g.dx
  double relative_tolerance = 1e-5;  ///< stop when an accepted step lowers H by less than this fraction
};

/// The outcome of one optimisation (one start or the best of several).
struct GraspOptimum {
  bool found = false;            ///< a feasible admissible grasp was reached
  Pose T_og = Pose::Identity();  ///< the best grasp (object frame)
  VecQ q_start;                  ///< its arm configuration at s = 0 (rad)
  TovScore tov;                  ///< the best grasp's
  int start = -1;                ///< index of the start it came from
  int iterations = 0;            ///< accepted steps (of that start)
  int evaluations = 0;           ///< TOV evaluations, all starts together
};

/// Preallocated TOV workspaces for one thread: current and trial, and the best start's.
struct GraspOptimizerData {
  GraspOptimizerData(const Chain& chain, const TovModel& model)
      : a(chain, model), b(chain, model), c(chain, model), chain(chain), trials(model) {}
  TovData a, b, c;
  ChainData chain;  ///< for seedTowardGrasp
  /// The model being optimised without report_min_singular_value, for the trial evaluations
  /// (copied per optimisation: the same sizes, so no allocation).
  TovModel trials;
};

/// Moves the arm configuration `q` (holding the object at T_ro with grasp T_from) to one holding
/// it with T_to, by IK continuation along the geodesic between the grasps in `steps` steps.
/// Returns false (q undefined) if an IK step fails. Allocates nothing.
bool seedTowardGrasp(const Chain& chain, ChainData& cd, const TovOptions& options, const Pose& T_ro, const Pose& T_from,
                     const Pose& T_to, VecQ& q, int steps = 8);

/// Local projected-gradient descent from T_start (projected first), the arm at q_start (rad,
/// holding the object with T_start at s = 0). The result's H and metrics are those of the
/// returned grasp, scored with the model's options. Allocates nothing.
GraspOptimum optimizeGraspLocal(const Chain& chain, const TovModel& model, const GraspAdmissibility& problem,
                                GraspOptimizerData& data, const Pose& T_start, const VecQ& q_start,
                                const GraspOptimizerOptions& options = {});

/// The stated spread of starts around a top-down grasp T_centre: TCP offsets of -0.6, 0, +0.6
/// times the admissible half-range along the box's long axis, times tilts of -40, 0, +40 deg
/// about the closing axis (9 grasps, T_centre first), each projected onto the admissible set.
std::vector<Pose> spreadOfStarts(const GraspAdmissibility& problem, const Pose& T_centre);

/// The best of local descents from each start (each reached from (T_seed, q_seed) by
/// seedTowardGrasp; a start whose seeding or evaluation fails is skipped). `evaluations`
/// counts all starts.
GraspOptimum optimizeGrasp(const Chain& chain, const TovModel& model, const GraspAdmissibility& problem,
                           GraspOptimizerData& data, const std::vector<Pose>& starts, const Pose& T_seed,
                           const VecQ& q_seed, const GraspOptimizerOptions& options = {});

}  // namespace tov
