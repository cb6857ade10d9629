// Inverse kinematics of a Chain: Newton iterations on the TCP body Jacobian, from a seed.
//
// Used along a path by the continuation of core/joint_path.hpp (each sample seeded from the
// previous one), so that the whole joint path stays on one IK branch. Joint limits are checked by the caller on the
// converged solution (a limit crossing is a property of the grasp, not an IK failure).
#pragma once

#include "core/chain.hpp"
#include "core/task_space.hpp"

namespace tov {

struct IkOptions {
  /// Newton iterations at most.
  int max_iterations = 40;
  /// Convergence: norm of the selected body pose error (m and rad mixed, as in bodyPoseError).
  double tolerance = 1e-12;
  /// Largest change of any joint in one iteration, rad or m; larger steps are scaled down so the
  /// iteration cannot jump to another IK branch.
  double max_step = 0.25;
};

enum class IkStatus { kConverged, kMaxIterations, kSingular };

struct IkResult {
  IkStatus status = IkStatus::kMaxIterations;
  int iterations = 0;
  /// Norm of the final selected error.
  double error = 0.0;
};

/// Solves for q such that the TCP reaches T_w_tcp_target in the selected task components; the
/// task must have as many components as the chain has joints, or be the spatial task for a
/// 7-joint chain (jointResolution): then the solution is the
/// redundant resolution's projection (projectOntoPose in core/joint_path.hpp: the closest point to
/// the seed on the pose's self-motion manifold, as the joint path's grasp configuration). `q` is
/// the seed on input and the solution on output. On return, `chain_data` holds the FK and the body
/// Jacobian at the returned q (whatever the status). Allocates nothing: the workspace is fixed-size
/// on the stack.
IkResult solveIk(const Chain& chain, ChainData& chain_data, const TaskSpace& task, const IkOptions& options,
                 const Pose& T_w_tcp_target, VecQ& q);

}  // namespace tov
