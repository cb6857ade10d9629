// The carried object in a MuJoCo model, for the tests that check the chain's inverse dynamics
// (core/inverse_dynamics.hpp, the torque effort's payload) against mj_inverse: the object's
// inertial merged into a body's (test_torque_effort.cpp checks this against the object welded on
// as a child body).
#pragma once

#include <mujoco/mujoco.h>
#include <Eigen/Eigenvalues>

#include "core/spatial_algebra.hpp"
#include "sim/torque_effort.hpp"

namespace tov::test {

/// Writes into `m` (a copy of `base`) the inertial of body `body` of `base` combined with `object`
/// placed at T_body_obj (the object frame in the body frame): mass, centre of mass, principal axes
/// and moments (parallel-axis theorem), and the subtree masses of the body and its ancestors.
inline void attachCarriedObject(const mjModel* base, mjModel* m, int body, const Pose& T_body_obj,
                                const CarriedObject& object) {
  const mjtNum* iq = base->body_iquat + 4 * body;
  const Mat3 R_principal = Quat(iq[0], iq[1], iq[2], iq[3]).normalized().toRotationMatrix();
  const Vec3 moments(base->body_inertia[3 * body], base->body_inertia[3 * body + 1], base->body_inertia[3 * body + 2]);
  const RigidInertia own{base->body_mass[body],
                         Vec3(base->body_ipos[3 * body], base->body_ipos[3 * body + 1], base->body_ipos[3 * body + 2]),
                         R_principal * moments.asDiagonal() * R_principal.transpose()};
  const RigidInertia both = own + carriedInertia(object, T_body_obj);
  // Principal axes: eigenvectors (ascending moments), made a right-handed rotation.
  Eigen::SelfAdjointEigenSolver<Mat3> eig(both.I_com);
  Mat3 R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  m->body_mass[body] = both.mass;
  for (int k = 0; k < 3; ++k) {
    m->body_ipos[3 * body + k] = both.com[k];
    m->body_inertia[3 * body + k] = eig.eigenvalues()[k];
  }
  const Quat q(R);
  m->body_iquat[4 * body] = q.w();
  m->body_iquat[4 * body + 1] = q.x();
  m->body_iquat[4 * body + 2] = q.y();
  m->body_iquat[4 * body + 3] = q.z();
  // Subtree masses of the body and its ancestors (mj_setConst's body_subtreemass).
  const double delta = both.mass - base->body_mass[body];
  for (int b = body; b > 0; b = m->body_parentid[b]) m->body_subtreemass[b] = base->body_subtreemass[b] + delta;
  m->body_subtreemass[0] = base->body_subtreemass[0] + delta;
}

}  // namespace tov::test
