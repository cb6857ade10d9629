#include "core/inverse_dynamics.hpp"

#include <cmath>

namespace tov {

DynamicsData::DynamicsData(const Chain& chain, const ChainDynamics& dynamics)
    : tau(VecQ::Zero(chain.dof())),
      vjp_q(VecQ::Zero(chain.dof())),
      vjp_qd(VecQ::Zero(chain.dof())),
      vjp_qdd(VecQ::Zero(chain.dof())),
      dtau_dq(MatQQ::Zero(chain.dof(), chain.dof())),
      dtau_dqd(MatQQ::Zero(chain.dof(), chain.dof())),
      M(MatQQ::Zero(chain.dof(), chain.dof())),
      R(chain.dof(), Mat3::Identity()),
      p(chain.dof(), Vec3::Zero()),
      S(chain.dof(), Vec6::Zero()),
      v(chain.dof(), Vec6::Zero()),
      a(chain.dof(), Vec6::Zero()),
      c(chain.dof(), Vec6::Zero()),
      h(chain.dof(), Vec6::Zero()),
      F(chain.dof(), Vec6::Zero()),
      qd(VecQ::Zero(chain.dof())),
      zeta(chain.dof(), Vec6::Zero()) {
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    if (joint.type == JointType::kRevolute) {
      S[i].head<3>() = joint.anchor.cross(joint.axis);  // the origin's velocity about an axis through the anchor
      S[i].tail<3>() = joint.axis;
    } else {
      S[i].head<3>() = joint.axis;
    }
    z_hinge.push_back(joint.type == JointType::kRevolute && joint.anchor.isZero(0.0) && joint.axis == Vec3::UnitZ());
  }
  setPayload(dynamics, *this, RigidInertia{});
}

namespace {

/// The momentum of body i: its link's, the last link with the payload.
[[gnu::always_inline]] inline Vec6 bodyMomentum(const ChainDynamics& dynamics, const DynamicsData& data, int i,
                                                const Vec6& m) {
  return i + 1 == static_cast<int>(dynamics.link.size()) ? data.last_link.apply(m) : dynamics.link[i].apply(m);
}

// Joint i's motion S with a motion or a force: general, or for a hinge about z through the origin
// (S = (0, e_z): S x m = S x* m = (e_z x m_lin, e_z x m_ang), S . x = x_5) a few moves.
[[gnu::always_inline]] inline Vec6 zCross(const Vec6& x) {
  Vec6 r;
  r << -x[1], x[0], 0.0, -x[4], x[3], 0.0;
  return r;
}
/// S_i x m.
[[gnu::always_inline]] inline Vec6 jointCross(const DynamicsData& d, int i, const Vec6& m) {
  return d.z_hinge[i] ? zCross(m) : motionCross(d.S[i], m);
}
/// S_i x* F.
[[gnu::always_inline]] inline Vec6 jointForceCross(const DynamicsData& d, int i, const Vec6& F) {
  return d.z_hinge[i] ? zCross(F) : forceCross(d.S[i], F);
}
/// S_i^T x.
[[gnu::always_inline]] inline double jointDot(const DynamicsData& d, int i, const Vec6& x) {
  return d.z_hinge[i] ? x[5] : d.S[i].dot(x);
}

}  // namespace

void setPayload(const ChainDynamics& dynamics, DynamicsData& data, const RigidInertia& payload) {
  data.payload = payload;
  data.last_link = dynamics.link.back() + payload;
}

void rnea(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data, const VecQ& q, const VecQ& qd,
          const VecQ& qdd) {
  const int n = chain.dof();
  data.qd = qd;
  // Forward: each body's velocity and acceleration, gravity as an upward acceleration of the base.
  Vec6 v_prev = Vec6::Zero(), a_prev = Vec6::Zero();
  a_prev.head<3>() = -(chain.T_w_base.linear().transpose() * dynamics.gravity);
  for (int i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[i];
    // Body i in body i-1 (the chain base for i = 0): the fixed placement, then the joint's motion.
    const double dq = q[i] - joint.q_ref;
    data.R[i] = joint.R_prev_body;
    data.p[i] = joint.p_prev_body;
    const bool hinge = joint.type == JointType::kRevolute;
    applyJointMotion(joint, dq, hinge ? std::cos(dq) : 1.0, hinge ? std::sin(dq) : 0.0, data.R[i], data.p[i]);
    const Vec6& S = data.S[i];
    const Vec6 s = S * qd[i];
    data.v[i] = motionToChild(data.R[i], data.p[i], v_prev) + s;
    data.c[i] = -qd[i] * jointCross(data, i, data.v[i]);  // v_i x S qd_i
    data.a[i] = motionToChild(data.R[i], data.p[i], a_prev) + S * qdd[i] + data.c[i];
    data.h[i] = bodyMomentum(dynamics, data, i, data.v[i]);
    data.F[i] = bodyMomentum(dynamics, data, i, data.a[i]) + forceCross(data.v[i], data.h[i]);
    v_prev = data.v[i];
    a_prev = data.a[i];
  }
  // Backward: each joint carries its body's force and everything beyond.
  for (int i = n - 1; i >= 0; --i) {
    if (i + 1 < n) data.F[i] += forceToParent(data.R[i + 1], data.p[i + 1], data.F[i + 1]);
    data.tau[i] = jointDot(data, i, data.F[i]) + dynamics.armature[i] * qdd[i] + dynamics.damping[i] * qd[i] +
                  dynamics.stiffness[i] * (q[i] - dynamics.spring_ref[i]);
  }
}

void rneaVectorJacobianProduct(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data,
                               const VecQ& lambda) {
  const int n = chain.dof();
  // lambda^T tau = sum_i zeta_i^T f_i, zeta the body velocities of joint velocities lambda: the
  // adjoint of the forward sweep runs backward with the adjoints a_bar (of a_i) and v_bar (of v_i),
  // and the force F_i is the adjoint of zeta_i. X_i's derivative in q_i is -S_i x X_i.
  Vec6 zeta_prev = Vec6::Zero();
  for (int i = 0; i < n; ++i) {
    data.zeta[i] = motionToChild(data.R[i], data.p[i], zeta_prev) + data.S[i] * lambda[i];
    zeta_prev = data.zeta[i];
  }
  Vec6 a_bar_next = Vec6::Zero(), v_bar_next = Vec6::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Vec6& zeta = data.zeta[i];
    const Vec6& v = data.v[i];
    Vec6 a_bar = bodyMomentum(dynamics, data, i, zeta);
    if (i + 1 < n) a_bar += forceToParent(data.R[i + 1], data.p[i + 1], a_bar_next);
    // v_i enters f_i and, through v_i x S_i qd_i, a_i (whose adjoint is complete now).
    Vec6 v_bar = data.qd[i] * jointForceCross(data, i, a_bar) - forceCross(zeta, data.h[i]) -
                 bodyMomentum(dynamics, data, i, motionCross(v, zeta));
    if (i + 1 < n) v_bar += forceToParent(data.R[i + 1], data.p[i + 1], v_bar_next);
    const Vec6 Sv = jointCross(data, i, v);
    data.vjp_qdd[i] = jointDot(data, i, a_bar) + dynamics.armature[i] * lambda[i];
    // S^T (v x* a_bar) = (S x v)^T a_bar: the velocity product's own qd_i.
    data.vjp_qd[i] = jointDot(data, i, v_bar) - Sv.dot(a_bar) + dynamics.damping[i] * lambda[i];
    data.vjp_q[i] = -(v_bar.dot(Sv) + a_bar.dot(jointCross(data, i, data.a[i] - data.c[i])) +
                      data.F[i].dot(jointCross(data, i, zeta))) +
                    dynamics.stiffness[i] * lambda[i];
    a_bar_next = a_bar;
    v_bar_next = v_bar;
  }
  // The payload moved by d changes its inertia by d x* I - I d x; collected as a force dual to d.
  const int L = n - 1;
  const RigidInertia& I = data.payload;
  const Vec6 &zeta = data.zeta[L], &v = data.v[L], &a = data.a[L];
  const Vec6 y = motionCross(v, zeta);
  data.vjp_payload = forceCross(y, I.apply(v)) + forceCross(v, I.apply(y)) - forceCross(zeta, I.apply(a)) -
                     forceCross(a, I.apply(zeta));
}

void computeRneaDerivatives(const Chain& chain, const ChainDynamics& dynamics, DynamicsData& data, const VecQ& q,
                            const VecQ& qd, const VecQ& qdd) {
  rnea(chain, dynamics, data, q, qd, qdd);
  const int n = chain.dof();
  VecQ e = VecQ::Zero(n);
  for (int r = 0; r < n; ++r) {
    e.setZero();
    e[r] = 1.0;
    rneaVectorJacobianProduct(chain, dynamics, data, e);
    data.dtau_dq.row(r) = data.vjp_q.transpose();
    data.dtau_dqd.row(r) = data.vjp_qd.transpose();
    data.M.row(r) = data.vjp_qdd.transpose();
  }
}

}  // namespace tov
