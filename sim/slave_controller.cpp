#include "sim/slave_controller.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "core/joint_path.hpp"

namespace tov {

SlaveController::SlaveController(const Scene& scene, const SlaveControllerConfig& config)
    : scene_(scene),
      config_(config),
      redundant_(jointResolution(scene.chain, TaskSpace::spatial()) == JointResolution::kRedundant),
      chain_data_(scene.chain),
      q_ref_(VecQ::Zero(scene.chain.dof())),
      qd_ref_(VecQ::Zero(scene.chain.dof())),
      qdd_ref_(VecQ::Zero(scene.chain.dof())),
      nk_(VecQ::Zero(scene.chain.dof())),
      acc_(scene.model->nv, 0.0),
      tau_(scene.model->nv, 0.0) {
  if (static_cast<int>(config.max_joint_speed.size()) != scene.chain.dof())
    throw std::invalid_argument("execution.max_joint_speed has " + std::to_string(config.max_joint_speed.size()) +
                                " values but the arm has " + std::to_string(scene.chain.dof()) + " joints");
}

void SlaveController::reset(const mjData* d) {
  for (int i = 0; i < scene_.chain.dof(); ++i) q_ref_[i] = d->qpos[scene_.arm_qpos[i]];
  qd_ref_.setZero();
  qdd_ref_.setZero();
  pending_displacement_.setZero();
  pending_time_ = 0.0;
}

bool SlaveController::commandTwist(const Vec6& V_w, double dt) {
  const Chain& chain = scene_.chain;
  const int n = chain.dof();
  forwardKinematics(chain, chain_data_, q_ref_);
  computeTcpBodyJacobian(chain, chain_data_);
  // World twist into the TCP frame, where the body Jacobian lives.
  const Mat3 R_tw = chain_data_.T_w_tcp.linear().transpose();
  Vec6 V_b;
  V_b.head<3>() = R_tw * V_w.head<3>();
  V_b.tail<3>() = R_tw * V_w.tail<3>();
  const Mat6Q& J = chain_data_.J;
  const Mat6 A = J * J.transpose() + config_.damping * config_.damping * Mat6::Identity();
  VecQ qd = J.transpose() * A.ldlt().solve(V_b);
  // + N k(q_ref): the joint path's null-space term (core/joint_path.hpp).
  if (redundant_ && config_.null_space_gain > 0.0 &&
      nullSpaceMotion(chain, chain_data_, config_.null_space_gain, q_ref_, nk_))
    qd += nk_;

  bool free = true;
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    const double limit = config_.max_joint_speed[i];
    if (std::abs(qd[i]) > limit) scale = std::min(scale, limit / std::abs(qd[i]));
  }
  if (scale < 1.0) {
    qd *= scale;
    free = false;
  }
  for (int i = 0; i < n; ++i) {
    const double next = q_ref_[i] + qd[i] * dt;
    if (next < chain.joints[i].lower || next > chain.joints[i].upper) {
      qd[i] = 0.0;  // stop at the limit
      free = false;
    }
  }
  qdd_ref_ = (qd - qd_ref_) / dt;
  qd_ref_ = qd;
  q_ref_ += qd * dt;
  return free;
}

bool SlaveController::resolveTwist() {
  if (pending_time_ <= 0.0) return true;
  const bool free = commandTwist(pending_displacement_ / pending_time_, pending_time_);
  pending_displacement_.setZero();
  pending_time_ = 0.0;
  return free;
}

void SlaveController::commandJoints(const VecQ& q, const VecQ& qd, const VecQ& qdd) {
  q_ref_ = q;
  qd_ref_ = qd;
  qdd_ref_ = qdd;
}

void SlaveController::applyControl(const mjModel* m, mjData* d) {
  const int n = scene_.chain.dof();
  std::fill(acc_.begin(), acc_.end(), 0.0);
  for (int i = 0; i < n; ++i) {
    const int dof = scene_.arm_dof[i];
    const double e = q_ref_[i] - d->qpos[scene_.arm_qpos[i]];
    const double ed = qd_ref_[i] - d->qvel[dof];
    acc_[dof] = qdd_ref_[i] + config_.kp * e + config_.kd * ed;
  }
  // tau = M(q) qdd_des + bias - passive: MuJoCo's dynamics M qacc + bias = passive + actuator.
  mj_mulM(m, d, tau_.data(), acc_.data());
  for (int i = 0; i < n; ++i) {
    const int dof = scene_.arm_dof[i];
    d->ctrl[scene_.arm_actuator[i]] = tau_[dof] + d->qfrc_bias[dof] - d->qfrc_passive[dof];
  }
  for (int k = 0; k < 2; ++k) d->ctrl[scene_.finger_actuator[k]] = gripper_ * config_.grip_force;
}

}  // namespace tov
