#include "core/chain.hpp"

namespace tov {

int Chain::firstLimitViolation(const VecQ& q, double tol) const {
  for (int i = 0; i < dof(); ++i) {
    if (q[i] < joints[i].lower - tol || q[i] > joints[i].upper + tol) return i;
  }
  return -1;
}

bool Chain::withinLimits(const VecQ& q, double tol) const { return firstLimitViolation(q, tol) < 0; }

ChainData::ChainData(const Chain& chain)
    : T_w_body(chain.joints.size(), Pose::Identity()), J(6, chain.dof()), M(6, chain.dof()) {
  J.setZero();
  M.setZero();
}

namespace {

/// Motion of a joint by dq from its reference: rotation about the axis through the anchor, or a
/// translation along the axis.
Pose jointMotion(const ChainJoint& joint, double dq) {
  Pose T = Pose::Identity();
  if (joint.type == JointType::kRevolute) {
    const Mat3 R = Eigen::AngleAxisd(dq, joint.axis).toRotationMatrix();
    T.linear() = R;
    T.translation() = joint.anchor - R * joint.anchor;
  } else {
    T.translation() = dq * joint.axis;
  }
  return T;
}

}  // namespace

void forwardKinematics(const Chain& chain, ChainData& data, const VecQ& q) {
  Pose T = chain.T_w_base;
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    T = T * joint.T_prev_body * jointMotion(joint, q[i] - joint.q_ref);
    data.T_w_body[i] = T;
  }
  data.T_w_tcp = T * chain.T_last_tcp;
}

void computeTcpBodyJacobian(const Chain& chain, ChainData& data) {
  const Mat3 R_tcp_w = data.T_w_tcp.linear().transpose();
  const Vec3& p_tcp = data.T_w_tcp.translation();
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    const Pose& T_wb = data.T_w_body[i];
    const Vec3 axis_w = T_wb.linear() * joint.axis;
    if (joint.type == JointType::kRevolute) {
      const Vec3 anchor_w = T_wb * joint.anchor;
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

}  // namespace tov
