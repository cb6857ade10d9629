// A serial kinematic chain (revolute and prismatic joints) and its kinematics.
//
// Model/Data split in the style of Pinocchio: `Chain` is a const description (built once, e.g.
// from an MJCF by sim/chain_from_mjcf), `ChainData` is a preallocated workspace, and the
// algorithms are free functions `f(chain, data, q)` that write their outputs into `data` and
// never allocate.
//
// Frames: world w (= robot base frame r of docs/design.md when the base sits at the origin), one body
// frame per joint, and the tool centre point frame `tcp` (gripper frame g: z = approach, y = finger
// closing direction).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/se3.hpp"

namespace tov {

/// Largest number of joints a chain may have; workspaces are fixed-size up to it (no heap).
inline constexpr int kMaxDof = 7;

using VecQ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
/// 6 x n Jacobian (rows: v then w), n <= kMaxDof, stored without heap allocation.
using Mat6Q = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;
/// n x n joint-space matrix, n <= kMaxDof, without heap allocation.
using MatQQ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

enum class JointType { kRevolute, kPrismatic };

/// One joint and the fixed transform that places its body in the previous one.
struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// Pose of this joint's body frame in the previous joint's body frame (or in the chain base
  /// frame for the first joint), at joint value q = q_ref: rotation and translation, kept apart
  /// because the FK loop is faster on them than on a 4 x 4 transform.
  Mat3 R_prev_body = Mat3::Identity();
  Vec3 p_prev_body = Vec3::Zero();
  /// Unit joint axis in the body frame.
  Vec3 axis = Vec3::UnitZ();
  /// A point on the joint axis in the body frame (m); irrelevant for prismatic joints.
  Vec3 anchor = Vec3::Zero();
  /// Joint value at which the body sits at (R_prev_body, p_prev_body) (MuJoCo's qpos0), rad or m.
  double q_ref = 0.0;
  /// Joint limits, rad or m.
  double lower = -1e10;
  double upper = 1e10;
};

/// A serial chain from a fixed base to the TCP.
struct Chain {
  /// Pose of the chain base in the world frame.
  Pose T_w_base = Pose::Identity();
  std::vector<ChainJoint> joints;
  /// Pose of the TCP in the last joint's body frame.
  Pose T_last_tcp = Pose::Identity();
  /// Pose of the TCP in the flange frame (for reporting; identity if the chain has no flange).
  Pose T_flange_tcp = Pose::Identity();

  int dof() const { return static_cast<int>(joints.size()); }
  /// True if q is within every joint's limits (inclusive), with tolerance `tol`.
  bool withinLimits(const VecQ& q, double tol = 0.0) const;
  /// Index of the first joint outside its limits, or -1.
  int firstLimitViolation(const VecQ& q, double tol = 0.0) const;
};

/// Workspace for the chain algorithms, sized for one chain.
struct ChainData {
  explicit ChainData(const Chain& chain);

  /// World poses of each joint's body frame (after its joint motion), size dof.
  std::vector<Pose> T_w_body;
  /// World pose of the TCP.
  Pose T_w_tcp = Pose::Identity();
  /// Body Jacobian of the TCP expressed in the TCP frame: (v, w)_tcp = J * qdot. 6 x dof.
  Mat6Q J;
  /// Contraction M(:, k) = (dJ/dq_k) * w for the last w given to jacobianContraction. 6 x dof.
  Mat6Q M;
  /// Transposed contraction L(i, k) = rho^T (dJ_i/dq_k) for the last rho given to
  /// computeJacobianTransposeContraction (d(J^T rho) = L dq). dof x dof.
  MatQQ L;

  /// Joint angles (from the reference) whose cos and sin were last computed exactly. A later FK
  /// within 1e-3 rad of them (an IK step) uses the angle-addition formulas with series for the
  /// small difference instead of new sin/cos calls: exact to rounding, and never compounded,
  /// because the base only ever holds exactly computed values.
  VecQ trig_base_angle;
  VecQ trig_base_cos;
  VecQ trig_base_sin;
  /// Drops the base: the next FK computes every sin and cos anew. The base changes results only
  /// at rounding, but that makes them depend on the data's history; an evaluation that starts
  /// from it depends on its inputs alone.
  void forgetTrigBase() { trig_base_angle.setConstant(std::numeric_limits<double>::quiet_NaN()); }

  /// Per joint, whether R_prev_body is a signed permutation (as DH twists of +-90 and 180 deg
  /// are), and which: column c of R * R_prev_body is then sign[c] * R.col(perm[c]).
  struct FixedRotation {
    bool signed_permutation = false;
    std::array<int, 3> perm{0, 1, 2};
    std::array<double, 3> sign{1.0, 1.0, 1.0};
  };
  std::vector<FixedRotation> fixed_rotation;
};

/// Applies the motion of `joint` by dq from its reference (cos, sin of dq given; 1, 0 for a
/// prismatic joint) to the body pose (R, p) in place: a rotation about the axis through the
/// anchor, or a translation along the axis. The common hinge about z through the body origin costs
/// a few multiplications.
void applyJointMotion(const ChainJoint& joint, double dq, double c, double s, Mat3& R, Vec3& p);

/// Forward kinematics: fills data.T_w_body and data.T_w_tcp at joint values q (size dof).
void forwardKinematics(const Chain& chain, ChainData& data, const VecQ& q);

/// Body Jacobian of the TCP in the TCP frame at the configuration of the last
/// forwardKinematics call: fills data.J (6 x dof).
void computeTcpBodyJacobian(const Chain& chain, ChainData& data);

/// Contraction of the Jacobian's derivative with a joint-space vector w (size dof):
/// M(:, k) = (dJ/dq_k) w, using the last computeTcpBodyJacobian. For body Jacobian columns J_i,
/// dJ_i/dq_k = ad(J_i) J_k for i < k and 0 otherwise, so M(:, k) = -ad(J_k) sum_{i<k} w_i J_i:
/// a prefix sum, O(dof). Fills data.M.
void computeJacobianContraction(const Chain& chain, ChainData& data, const VecQ& w);

/// The other contraction of the Jacobian's derivative, with a task-space vector rho:
/// L(i, k) = rho^T dJ_i/dq_k, so that d(J^T rho) = L dq (docs/redundant_tov.md section 3.1). With
/// dJ_i/dq_k = ad(J_i) J_k = -ad(J_k) J_i for i < k, L(i, k) = -J_i^T ad(J_k)^T rho there and 0
/// for i >= k: O(dof^2). Uses the last computeTcpBodyJacobian; fills data.L.
void computeJacobianTransposeContraction(const Chain& chain, ChainData& data, const Vec6& rho);

}  // namespace tov
