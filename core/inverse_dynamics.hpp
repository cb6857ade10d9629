// Inverse dynamics of a serial chain and its analytic derivatives (docs/design.md section 2,
// "Torque effort"): the recursive Newton-Euler algorithm (RNEA) in body frames,
//   tau = RNEA(q, qd, qdd) + armature qdd + damping qd + stiffness (q - q_spring),
// which is MuJoCo's mj_inverse of the same arm with its other joints at rest and no constraints
// (qfrc_inverse = M qacc + qfrc_bias - qfrc_passive), and the vector-Jacobian product of the
// RNEA, lambda^T d tau / d(q, qd, qdd) and the derivative of lambda^T tau with respect to a rigid
// displacement of a payload on the last link, by one reverse (adjoint) sweep: O(dof), as cheap as
// a few RNEAs. The full derivatives d tau/dq, d tau/dqd and M are dof such products (as Pinocchio's
// computeRNEADerivatives returns them).
//
// Spatial vectors as core/spatial_algebra.hpp: motions (v, w), forces (f, n), each in its body's
// frame (the chain's body frame i of core/chain.hpp, after joint i's motion).
//
// Model/Data split: ChainDynamics is const (the links' inertias, the joints' armature, damping and
// springs, gravity), DynamicsData the preallocated workspace and results, with the payload the
// caller places on the last link. Nothing here allocates after construction.
#pragma once

#include <vector>

#include "core/chain.hpp"
#include "core/spatial_algebra.hpp"

namespace tov {

/// The dynamic parameters of a chain, one entry per chain joint (in chain order).
struct ChainDynamics {
  /// Inertia of everything rigidly attached to body i (its link), in body frame i.
  std::vector<RigidInertia> link;
  /// Per joint: rotor inertia added to M's diagonal (kg m^2 or kg), viscous damping (N m s/rad
  /// or N s/m), spring stiffness (N m/rad or N/m) and the spring's rest position (rad or m).
  std::vector<double> armature, damping, stiffness, spring_ref;
  /// Gravitational acceleration in the world frame (m/s^2); zero for a gravity-free effort.
  Vec3 gravity = Vec3::Zero();
};

/// Workspace and results of the RNEA and its derivatives, sized for one chain.
struct DynamicsData {
  /// Sized for `chain`, with no payload on the last link of `dynamics`.
  DynamicsData(const Chain& chain, const ChainDynamics& dynamics);

  /// The payload rigidly held by the last link (its inertia in the last body frame; zero mass for
  /// none), and the last link's inertia with it: set by setPayload.
  RigidInertia payload, last_link;

  // ---- results ----
  VecQ tau;  ///< joint forces (N m or N), size dof
  /// lambda^T d tau/dq, lambda^T d tau/dqd, lambda^T d tau/dqdd (= M lambda), size dof, for the
  /// lambda of the last rneaVectorJacobianProduct.
  VecQ vjp_q, vjp_qd, vjp_qdd;
  /// The derivative of lambda^T tau with respect to a small rigid displacement d = (dv, dw) of the
  /// payload, a motion in the last body frame: d(lambda^T tau) = vjp_payload^T d (a force, N and
  /// N m per unit lambda).
  Vec6 vjp_payload = Vec6::Zero();
  /// d tau/dq, d tau/dqd and the joint-space inertia M (with the armature), dof x dof, of the last
  /// computeRneaDerivatives.
  MatQQ dtau_dq, dtau_dqd, M;

  // ---- per body, of the last rnea (size dof) ----
  std::vector<Mat3> R;        ///< rotation of body i in body i-1 (the chain base for i = 0)
  std::vector<Vec3> p;        ///< origin of body i in body i-1 (m)
  std::vector<Vec6> S;        ///< joint i's motion per unit qd_i, body frame i
  std::vector<char> z_hinge;  ///< joint i is a hinge about its body z axis through the origin
  std::vector<Vec6> v, a;     ///< spatial velocity and acceleration (gravity included) of body i
  std::vector<Vec6> c;        ///< a's velocity-product part v_i x S_i qd_i
  std::vector<Vec6> h, F;     ///< momentum of body i; force transmitted by joint i into body i
  VecQ qd;                    ///< the joint velocities of the last rnea
  // ---- the adjoint sweep's workspace ----
  std::vector<Vec6> zeta;  ///< velocity of body i if the joint velocities were lambda
};

/// Places `payload` (its inertia in the last body frame) on the last link for the next rnea calls.
void setPayload(const ChainDynamics& dynamics, DynamicsData& data, const RigidInertia& payload);

/// tau at (q, qd, qdd) (rad, rad/s, rad/s^2; m for prismatic joints) with the payload of the last
/// setPayload. Keeps the per-body quantities for rneaVectorJacobianProduct. Allocates nothing.
void rnea(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data, const VecQ& q, const VecQ& qd,
          const VecQ& qdd);

/// After rnea at the same point: vjp_q, vjp_qd, vjp_qdd and vjp_payload for `lambda` (size dof).
/// Allocates nothing.
void rneaVectorJacobianProduct(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data,
                               const VecQ& lambda);

/// rnea, then d tau/dq, d tau/dqd and M row by row (one vector-Jacobian product per joint).
/// Allocates nothing.
void computeRneaDerivatives(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data, const VecQ& q,
                            const VecQ& qd, const VecQ& qdd);

}  // namespace tov
