#include "core/chain.hpp"

#include <cmath>
#include <limits>

namespace tov {

int Chain::firstLimitViolation(const VecQ& q, double tol) const {
  for (int i = 0; i < dof(); ++i) {
    if (q[i] < joints[i].lower - tol || q[i] > joints[i].upper + tol) return i;
  }
  return -1;
}

bool Chain::withinLimits(const VecQ& q, double tol) const { return firstLimitViolation(q, tol) < 0; }

ChainData::ChainData(const Chain& chain)
    : T_w_body(chain.joints.size(), Pose::Identity()),
      J(6, chain.dof()),
      M(6, chain.dof()),
      L(chain.dof(), chain.dof()),
      trig_base_angle(VecQ::Constant(chain.dof(), std::numeric_limits<double>::quiet_NaN())),
      trig_base_cos(VecQ::Zero(chain.dof())),
      trig_base_sin(VecQ::Zero(chain.dof())) {
  J.setZero();
  M.setZero();
  L.setZero();
  for (const ChainJoint& joint : chain.joints) {
    FixedRotation f;
    f.signed_permutation = true;
    for (int c = 0; c < 3 && f.signed_permutation; ++c) {
      int row = -1;
      for (int r = 0; r < 3; ++r) {
        // Within rounding of the MJCF's quaternions (1e-16): such a rotation is exact.
        const double v = joint.R_prev_body(r, c);
        if (std::abs(std::abs(v) - 1.0) < 1e-12) {
          row = r;
          f.sign[c] = v > 0.0 ? 1.0 : -1.0;
        } else if (std::abs(v) > 1e-12) {
          f.signed_permutation = false;
        }
      }
      if (row < 0) f.signed_permutation = false;
      f.perm[c] = row;
    }
    fixed_rotation.push_back(f);
  }
}

namespace {

/// cos and sin of joint i's angle `a`, from the data's exact base when `a` is close to it.
void jointTrig(ChainData& data, int i, double a, double& c, double& s) {
  const double d = a - data.trig_base_angle[i];
  if (std::abs(d) < 1e-3) {  // series to d^6 / d^7: below 1e-20, far under rounding
    const double d2 = d * d;
    const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
    const double sd = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 * (1.0 / 5040.0))));
    c = data.trig_base_cos[i] * cd - data.trig_base_sin[i] * sd;
    s = data.trig_base_sin[i] * cd + data.trig_base_cos[i] * sd;
    return;
  }
  c = std::cos(a);
  s = std::sin(a);
  data.trig_base_angle[i] = a;
  data.trig_base_cos[i] = c;
  data.trig_base_sin[i] = s;
}

}  // namespace

void applyJointMotion(const ChainJoint& joint, double dq, double c, double s, Mat3& R, Vec3& p) {
  if (joint.type == JointType::kPrismatic) {
    p.noalias() += R * (dq * joint.axis);
    return;
  }
  if (joint.anchor.isZero(0.0) && joint.axis == Vec3::UnitZ()) {
    const Vec3 x = R.col(0), y = R.col(1);
    R.col(0) = c * x + s * y;
    R.col(1) = c * y - s * x;
    return;
  }
  // Rodrigues: R = c I + s [a]x + (1 - c) a a^T.
  const Mat3 Rj = c * Mat3::Identity() + s * skew(joint.axis) + (1.0 - c) * joint.axis * joint.axis.transpose();
  p.noalias() += R * (joint.anchor - Rj * joint.anchor);
  R = R * Rj;
}

void forwardKinematics(const Chain& chain, ChainData& data, const VecQ& q) {
  // Rotation and translation kept apart: cheaper than products of 4x4 transforms.
  Mat3 R = chain.T_w_base.linear();
  Vec3 p = chain.T_w_base.translation();
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    p.noalias() += R * joint.p_prev_body;
    const ChainData::FixedRotation& f = data.fixed_rotation[i];
    if (f.signed_permutation) {
      const Mat3 R0 = R;
      for (int c = 0; c < 3; ++c) R.col(c) = f.sign[c] * R0.col(f.perm[c]);
    } else {
      R = R * joint.R_prev_body;
    }
    const double dq = q[i] - joint.q_ref;
    double c = 1.0, s = 0.0;
    if (joint.type == JointType::kRevolute) jointTrig(data, i, dq, c, s);
    applyJointMotion(joint, dq, c, s, R, p);
    data.T_w_body[i].linear() = R;
    data.T_w_body[i].translation() = p;
  }
  data.T_w_tcp.linear() = R * chain.T_last_tcp.linear();
  data.T_w_tcp.translation() = p + R * chain.T_last_tcp.translation();
}

void computeTcpBodyJacobian(const Chain& chain, ChainData& data) {
  const Mat3 R_tcp_w = data.T_w_tcp.linear().transpose();
  const Vec3& p_tcp = data.T_w_tcp.translation();
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    const Pose& T_wb = data.T_w_body[i];
    const bool z_at_origin = joint.anchor.isZero(0.0) && joint.axis == Vec3::UnitZ();
    const Vec3 axis_w = z_at_origin ? Vec3(T_wb.linear().col(2)) : Vec3(T_wb.linear() * joint.axis);
    if (joint.type == JointType::kRevolute) {
      const Vec3 anchor_w = z_at_origin ? Vec3(T_wb.translation()) : Vec3(T_wb * joint.anchor);
      data.J.col(i).head<3>() = R_tcp_w * axis_w.cross(p_tcp - anchor_w);
      data.J.col(i).tail<3>() = R_tcp_w * axis_w;
    } else {
      data.J.col(i).head<3>() = R_tcp_w * axis_w;
      data.J.col(i).tail<3>().setZero();
    }
  }
}

void computeJacobianContraction(const Chain& chain, ChainData& data, const VecQ& w) {
  // M(:, k) = sum_{i<k} w_i ad(J_i) J_k = -ad(J_k) S_k with S_k = sum_{i<k} w_i J_i.
  // -ad(J_k) S = -(w_k x s_v + v_k x s_w, w_k x s_w) for J_k = (v_k, w_k), S = (s_v, s_w).
  Vec6 S = Vec6::Zero();
  for (int k = 0; k < chain.dof(); ++k) {
    const Vec3 v_k = data.J.col(k).head<3>();
    const Vec3 w_k = data.J.col(k).tail<3>();
    const Vec3 s_v = S.head<3>();
    const Vec3 s_w = S.tail<3>();
    data.M.col(k).head<3>() = -(w_k.cross(s_v) + v_k.cross(s_w));
    data.M.col(k).tail<3>() = -w_k.cross(s_w);
    S += w[k] * data.J.col(k);
  }
}

void computeJacobianTransposeContraction(const Chain& chain, ChainData& data, const Vec6& rho) {
  // -ad(J_k)^T rho = (w_k x rho_v, v_k x rho_v + w_k x rho_w) for J_k = (v_k, w_k).
  const Vec3 rho_v = rho.head<3>();
  const Vec3 rho_w = rho.tail<3>();
  const int n = chain.dof();
  for (int k = 0; k < n; ++k) {
    const Vec3 v_k = data.J.col(k).head<3>();
    const Vec3 w_k = data.J.col(k).tail<3>();
    Vec6 a;
    a.head<3>() = w_k.cross(rho_v);
    a.tail<3>() = v_k.cross(rho_v) + w_k.cross(rho_w);
    for (int i = 0; i < n; ++i) data.L(i, k) = i < k ? data.J.col(i).dot(a) : 0.0;
  }
}

}  // namespace tov
