// Spatial vectors for the inverse dynamics (core/inverse_dynamics.hpp), in the project's order:
// a motion (twist) m = (v, w), linear part first, v the velocity of the frame's origin; a force
// (wrench) F = (f, n), the force and the moment about the frame's origin. Both are expressed in
// one body frame; the pairing m^T F is power (W). Featherstone's cross operators and the rigid
// body inertia in this order, written out on 3-vectors (no 6 x 6 matrices in the hot loops).
#pragma once

#include "core/se3.hpp"

namespace tov {

/// a x b on 3-vectors or blocks of them (Eigen's cross is not inlined into these sweeps).
template <typename A, typename B>
[[gnu::always_inline]] inline Vec3 cross3(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return Vec3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

/// m1 x m2 (Featherstone's crm(m1) m2): the derivative of motion m2 carried by a frame moving
/// with m1.
[[gnu::always_inline]] inline Vec6 motionCross(const Vec6& m1, const Vec6& m2) {
  Vec6 r;
  r.head<3>() = cross3(m1.tail<3>(), m2.head<3>()) + cross3(m1.head<3>(), m2.tail<3>());
  r.tail<3>() = cross3(m1.tail<3>(), m2.tail<3>());
  return r;
}

/// m x* F (Featherstone's crf(m) F = -crm(m)^T F): the derivative of force F carried by a frame
/// moving with m. For every motion d: d^T (m x* F) = -(m x d)^T F.
[[gnu::always_inline]] inline Vec6 forceCross(const Vec6& m, const Vec6& F) {
  Vec6 r;
  r.head<3>() = cross3(m.tail<3>(), F.head<3>());
  r.tail<3>() = cross3(m.tail<3>(), F.tail<3>()) + cross3(m.head<3>(), F.head<3>());
  return r;
}

/// A motion of the parent frame, expressed in the parent, seen from a child frame whose pose in the
/// parent is (R, p): X m = (R^T (v + w x p), R^T w).
[[gnu::always_inline]] inline Vec6 motionToChild(const Mat3& R, const Vec3& p, const Vec6& m) {
  Vec6 r;
  r.head<3>() = R.transpose() * (m.head<3>() + cross3(m.tail<3>(), p));
  r.tail<3>() = R.transpose() * m.tail<3>();
  return r;
}

/// The transpose of motionToChild: a force on the child, in the child frame, expressed in the
/// parent frame about its origin: X^T F = (R f, R n + p x R f).
[[gnu::always_inline]] inline Vec6 forceToParent(const Mat3& R, const Vec3& p, const Vec6& F) {
  Vec6 r;
  r.head<3>() = R * F.head<3>();
  r.tail<3>() = R * F.tail<3>() + cross3(p, r.head<3>());
  return r;
}

/// A motion of frame b expressed in frame a, for the pose T_ab (the adjoint Ad(T_ab)):
/// (R v + p x R w, R w).
[[gnu::always_inline]] inline Vec6 motionToParent(const Pose& T_ab, const Vec6& m) {
  Vec6 r;
  r.tail<3>() = T_ab.linear() * m.tail<3>();
  r.head<3>() = T_ab.linear() * m.head<3>() + cross3(T_ab.translation(), r.tail<3>());
  return r;
}

/// The inertia of a rigid body in a body frame: mass (kg), centre of mass `com` (m) and the
/// rotational inertia about the centre of mass, I_com (kg m^2), both in that frame.
struct RigidInertia {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 I_com = Mat3::Zero();

  /// The momentum (f, n) of motion m = (v, w): f = mass (v + w x com), n = I_com w + com x f.
  [[gnu::always_inline]] Vec6 apply(const Vec6& m) const {
    Vec6 h;
    h.head<3>() = mass * (m.head<3>() + cross3(m.tail<3>(), com));
    h.tail<3>() = I_com * m.tail<3>() + cross3(com, h.head<3>());
    return h;
  }

  /// The same body in a frame a, given this frame b's pose T_ab in it.
  RigidInertia expressedIn(const Pose& T_ab) const {
    return {mass, T_ab * com, T_ab.linear() * I_com * T_ab.linear().transpose()};
  }

  /// Two bodies rigidly joined (both in this frame): masses add, the centre of mass is their
  /// weighted mean, and each rotational inertia moves to it by the parallel-axis theorem.
  RigidInertia operator+(const RigidInertia& o) const {
    const double m = mass + o.mass;
    if (!(m > 0.0)) return {m, com, I_com + o.I_com};
    const Vec3 c = (mass * com + o.mass * o.com) / m;
    return {m, c, I_com + parallelAxis(mass, com - c) + o.I_com + parallelAxis(o.mass, o.com - c)};
  }

  /// The inertia about a point displaced by d from the centre of mass, less I_com.
  static Mat3 parallelAxis(double m, const Vec3& d) {
    return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
};

}  // namespace tov
