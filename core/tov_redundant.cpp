#include "core/tov_redundant.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "core/joint_path_sensitivity.hpp"

namespace tov {

namespace {

// The redundant resolution's fixed sizes (7 joints, jointResolution): faster than the dynamic-size
// products, which Eigen runs through its general matrix kernels from 7 x 7 x 6 up.
// (Mat76 and Vec7: core/joint_path_sensitivity.hpp.)
using Mat67 = Eigen::Matrix<double, 6, 7>;

/// The redundant evaluation, docs/redundant_tov.md sections 1-3, in stages per sample: the joint
/// path's predictor, projection onto the pose and checks (core/joint_path.hpp), the cost and
/// dq/ds = F (the next predictor), then the sensitivity Q_i = dq_i/dx and what the next
/// sensitivity predictor needs (F_q Q_i + F_x). All workspaces are fixed-size members.
class RedundantTovEvaluation {
 public:
  RedundantTovEvaluation(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og)
      : chain_(chain),
        model_(model),
        opt_(model.options),
        data_(data),
        T_og_(T_og),
        n_(chain.dof()),
        kappa_(model.options.null_space_gain),
        gradient_(model.options.gradient != GradientMethod::kNone),
        limit_penalty_(model.options.joint_limit_margin > 0.0),
        g_limit_(VecQ::Zero(n_)),
        k_(VecQ::Zero(n_)),
        hess_phi_(VecQ::Zero(chain.dof())),
        Q_(Mat76::Zero()),
        Qt_(Mat76::Zero()),
        dQ_ds_(Mat76::Zero()),
        J_(Mat67::Zero()),
        Jp_(Mat76::Zero()),
        proj_(data.projector),
        w_bar_(Vec7::Zero()) {
    for (int j = 0; j < n_; ++j) hess_phi_[j] = jointCenteringCurvature(chain.joints[j]);
  }

  void run(const VecQ& q_seed) {
    const int N = static_cast<int>(model_.s.size());
    beginJointPath(model_, data_, q_seed, Seeding::kContinuation);
    resetTovResult(data_);
    for (int i = 0; i < N; ++i) {
      if (i == 0) {
        Qt_.setZero();  // the seed does not depend on the grasp
      } else if (gradient_) {
        const double ds = model_.s[i] - model_.s[i - 1];
        Qt_ = Q_ + ds * dQ_ds_;
      }
      data_.sigma[i] = -1.0;
      if (!trackJointPathSample(chain_, model_, data_, T_og_, i)) break;
      J_ = data_.chain.J;  // the projection left FK, J, J^+, N and n at q_i
      Jp_ = proj_.Jp;
      if (!clearOfSingularity(i)) break;
      taskDirection(i);
      cost(i);
      data_.psi[i] = limit_penalty_ ? limitPenalty(chain_, opt_.joint_limit_margin, data_.q[i], g_limit_) : 0.0;
      if (!gradient_) {
        data_.dh[i].setZero();
        data_.dpsi[i].setZero();
        continue;
      }
      gradient(i);
    }
    finishJointPath(data_);
    if (opt_.report_min_singular_value && data_.jacobians_evaluated > 0) findMinSingularValue(data_);
    integrate();
  }

 private:
  /// sigma_min(J) >= 1 / |J^+|_F; the exact value (SVD) only when that bound does not clear the
  /// threshold.
  bool clearOfSingularity(int i) {
    data_.jacobians_evaluated = i + 1;
    data_.J_task[i] = J_;
    data_.sigma_lower[i] = 1.0 / proj_.Jp.norm();
    if (!(data_.sigma_lower[i] >= opt_.singular_threshold)) {
      data_.sigma[i] = exactSigmaMin(data_, i);
      if (!(data_.sigma[i] >= opt_.singular_threshold)) {
        failJointPath(model_, data_, i, Infeasibility::kSingular);
        return false;
      }
      data_.sigma_lower[i] = data_.sigma[i];
    }
    return true;
  }

  /// The joint path's u (docs/design.md section 2, spatial task) and u_bar.
  void taskDirection(int i) {
    u_ = data_.u[i];
    u_norm_ = u_.norm();
    u_bar_ = u_ / u_norm_;
  }

  /// h = u_bar^T (J J^T)^-1 u_bar, the metrics, and the resolved joint velocity F (dq/ds).
  void cost(int i) {
    // (J J^T)^-1 = J^+^T J^+: two products instead of the Cholesky's two substitutions.
    w_bar_ = Jp_ * u_bar_;
    mu_bar_ = Jp_.transpose() * w_bar_;
    const double h = u_bar_.dot(mu_bar_);
    data_.h[i] = h;
    data_.radius[i] = 1.0 / std::sqrt(h);
    jointCenteringTerm(chain_, kappa_, data_.q[i], k_);                   // -kappa grad(phi); hess_phi_ its derivative
    data_.dq_ds[i] = u_norm_ * w_bar_ + proj_.null * proj_.null.dot(k_);  // N = n n^T
    data_.joint_speed[i] = data_.dq_ds[i].norm();
    data_.min_norm_joint_speed[i] = u_norm_ * std::sqrt(h);
  }

  /// Section 3: Q_i from the projection (3.2), dh/dx (3.4), d psi/dx, and dQ/ds = F_q Q_i + F_x for
  /// the next predictor (3.3).
  void gradient(int i) {
    // Q_i and dQ/ds_i = F_q Q_i + F_x, the joint path's sensitivity (3.2, 3.3).
    du_dx_ = tcpTwistGraspDerivative(model_.path[i], T_og_);
    redundantSampleSensitivity(chain_, model_, data_, hess_phi_, T_og_, du_dx_, i, Qt_, Q_, dQ_ds_);
    // dh/dx = 2 [ du/dx^T P mu_bar / |u| - Q^T M(w_bar)^T mu_bar ].
    computeJacobianContraction(chain_, data_.chain, w_bar_);
    const Vec6 P_mu = mu_bar_ - u_bar_ * u_bar_.dot(mu_bar_);
    const Vec7 Mt_mu = data_.chain.M.transpose() * mu_bar_;
    data_.dh[i] = 2.0 * (du_dx_.transpose() * P_mu / u_norm_ - Q_.transpose() * Mt_mu);
    data_.dpsi[i] = (limit_penalty_ && data_.psi[i] > 0.0) ? Vec6(Q_.transpose() * g_limit_) : Vec6::Zero();
  }

  void integrate() {
    integrateTovSamples(model_, data_);
    data_.min_norm_joint_velocity_integral = 0.0;
    if (!data_.feasible) return;
    for (size_t i = 0; i < model_.s.size(); ++i)
      data_.min_norm_joint_velocity_integral += model_.weight[i] * data_.min_norm_joint_speed[i];
  }

  const Chain& chain_;
  const TovModel& model_;
  const TovOptions& opt_;
  TovData& data_;
  const Pose& T_og_;
  const int n_;
  const double kappa_;
  const bool gradient_;
  const bool limit_penalty_;
  // Carried from sample to sample: Q_{i-1} and dQ/ds there (q_{i-1} and F(q_{i-1}) are the joint
  // path's).
  VecQ g_limit_, k_;
  VecQ hess_phi_;
  Mat76 Q_, Qt_, dQ_ds_;
  Mat67 J_;
  Mat76 Jp_;
  RedundantProjector& proj_;  // the joint path's, at q_i
  Mat6 du_dx_;
  Vec6 u_, u_bar_, mu_bar_;
  Vec7 w_bar_;
  double u_norm_ = 0.0;
};

}  // namespace

void evaluateRedundantTov(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og,
                          const VecQ& q_seed) {
  RedundantTovEvaluation(chain, model, data, T_og).run(q_seed);
}

std::vector<SelfMotionPoint> traceSelfMotion(const Chain& chain, const Pose& T_w_tcp, const VecQ& q_seed,
                                             const TovOptions& options, double step, int max_points_per_side) {
  std::vector<SelfMotionPoint> points;
  ChainData cd(chain);
  RedundantProjector proj(chain.dof());
  Eigen::JacobiSVD<MatKQ> svd(6, chain.dof());
  int iterations = 0;
  // Usable: within the limits (if hard) and clear of a singularity, at proj's configuration.
  auto usable = [&](const VecQ& q) {
    if (options.joint_limits && chain.firstLimitViolation(q) >= 0) return false;
    if (1.0 / proj.Jp.norm() >= options.singular_threshold) return true;
    svd.compute(MatKQ(cd.J));
    return svd.singularValues().minCoeff() >= options.singular_threshold;
  };
  VecQ q0(chain.dof());
  if (!proj.project(chain, cd, options.ik, T_w_tcp, q_seed, q0, iterations) || !usable(q0)) return points;
  points.push_back({0.0, q0});
  const VecQ n0 = proj.null;
  bool closed = false;
  for (int dir : {1, -1}) {
    if (closed) break;
    forwardKinematics(chain, cd, q0);
    computeTcpBodyJacobian(chain, cd);
    proj.kinematics(cd);
    VecQ q = q0, next(chain.dof());
    VecQ along = dir * n0;
    double sigma = 0.0;
    for (int k = 1; k <= max_points_per_side; ++k) {
      const VecQ n = proj.null.dot(along) >= 0.0 ? VecQ(proj.null) : VecQ(-proj.null);
      if (!proj.project(chain, cd, options.ik, T_w_tcp, q + step * n, next, iterations) || !usable(next)) break;
      sigma += (next - q).norm();
      along = n;
      q = next;
      if (k > 2 && (q - q0).norm() < 0.5 * step) {  // back at the start: a closed loop
        closed = true;
        break;
      }
      points.push_back({dir * sigma, q});
    }
  }
  std::sort(points.begin(), points.end(),
            [](const SelfMotionPoint& a, const SelfMotionPoint& b) { return a.sigma < b.sigma; });
  return points;
}

}  // namespace tov
