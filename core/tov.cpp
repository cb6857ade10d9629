#include "core/tov.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/SVD>

#include "core/small_lu.hpp"
#include "core/tov_redundant.hpp"

namespace tov {

const char* quadratureName(Quadrature q) { return nameIn(kQuadratureNames, q); }
const char* gradientName(GradientMethod g) { return nameIn(kGradientMethodNames, g); }

TovModel makeTovModel(const ObjectPath& path, const TovOptions& options) {
  const int n = options.samples;
  if (n < 2) throw std::invalid_argument("tov.samples must be at least 2");
  if (options.quadrature == Quadrature::kSimpson && (n < 3 || n % 2 == 0))
    throw std::invalid_argument("Simpson quadrature needs an odd number of samples >= 3");
  if (options.gradient == GradientMethod::kPaper && !options.task.isSpatial())
    throw std::invalid_argument("the paper's gradient (eq. 16) is defined for 6-D tasks only");
  if (!(options.singular_threshold >= 0.0) || !(options.near_singular_threshold >= 0.0))
    throw std::invalid_argument("singular thresholds must be non-negative");
  if (!(options.max_joint_step > 0.0)) throw std::invalid_argument("max_joint_step must be > 0");
  if (!(options.joint_limit_margin >= 0.0) || !(options.joint_limit_weight >= 0.0))
    throw std::invalid_argument("joint-limit margin and weight must be non-negative");

  TovModel model;
  model.options = options;
  model.continuation = options;
  const double ds = 1.0 / (n - 1);
  for (int i = 0; i < n; ++i) {
    const double s = (i == n - 1) ? 1.0 : i * ds;
    model.s.push_back(s);
    model.path.push_back(path.sample(s));
    double w = ds;
    if (options.quadrature == Quadrature::kTrapezoid) {
      if (i == 0 || i == n - 1) w = 0.5 * ds;
    } else {
      w = (i == 0 || i == n - 1) ? ds / 3.0 : (i % 2 == 1 ? 4.0 * ds / 3.0 : 2.0 * ds / 3.0);
    }
    model.weight.push_back(w);
  }
  for (const PathSample& p : model.path) {
    if (!(p.V_o.norm() > 0.0)) throw std::invalid_argument("the object path stops moving");
  }
  return model;
}

TovData::TovData(const Chain& chain, const TovModel& model)
    : JointPathData(chain, model),
      h(model.s.size(), 0.0),
      radius(model.s.size(), 0.0),
      joint_speed(model.s.size(), 0.0),
      min_norm_joint_speed(model.s.size(), 0.0),
      dh(model.s.size(), Vec6::Zero()),
      psi(model.s.size(), 0.0),
      dpsi(model.s.size(), Vec6::Zero()),
      sigma_lower(model.s.size(), 0.0),
      sigma(model.s.size(), -1.0),
      J_task(model.s.size(), MatKQ::Zero(model.options.task.size, chain.dof())),
      svd(model.options.task.size, chain.dof()) {
  if (resolution == JointResolution::kRedundant && model.options.gradient == GradientMethod::kPaper)
    throw std::invalid_argument("the paper's gradient (eq. 16) is defined for square Jacobians only");
}

double exactSigmaMin(TovData& data, int i) {
  data.svd.compute(data.J_task[i]);
  return data.svd.singularValues().minCoeff();
}

void findMinSingularValue(TovData& data) {
  int best_i = 0;
  for (int i = 1; i < data.jacobians_evaluated; ++i)
    if (data.sigma_lower[i] < data.sigma_lower[best_i]) best_i = i;
  if (data.sigma[best_i] < 0.0) data.sigma[best_i] = exactSigmaMin(data, best_i);
  double best = data.sigma[best_i];
  for (int i = 0; i < data.jacobians_evaluated; ++i) {
    if (!(data.sigma_lower[i] < best)) continue;
    if (data.sigma[i] < 0.0) data.sigma[i] = exactSigmaMin(data, i);
    if (data.sigma[i] < best) {
      best = data.sigma[i];
      best_i = i;
    }
  }
  data.min_singular_value = best;
  data.min_singular_sample = best_i;
}

double limitPenalty(const Chain& chain, double m, const VecQ& q, VecQ& g) {
  double psi = 0.0;
  for (int j = 0; j < chain.dof(); ++j) {
    const double to_lower = q[j] - chain.joints[j].lower, to_upper = chain.joints[j].upper - q[j];
    const bool upper_side = to_upper < to_lower;
    const double d = upper_side ? to_upper : to_lower;
    g[j] = 0.0;
    if (d >= m) continue;
    const double e = (m - d) / m;
    psi += e * e;
    g[j] = (upper_side ? 2.0 : -2.0) * e / m;  // d psi/dq: d falls as q nears the limit
  }
  return psi;
}

namespace {

/// The evaluation with the task size K fixed at compile time (Eigen::Dynamic for other sizes),
/// in stages: per path sample, track the joint path (core/joint_path.hpp), take the task direction
/// u, the manipulability h along it and dq/ds = |S u| J^-1 u_bar (the next sample's predictor),
/// check for a singularity, then the gradients; finally integrate. The workspaces are fixed-size
/// members: an evaluation allocates nothing.
template <int K>
class TovEvaluation {
 public:
  TovEvaluation(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og)
      : chain_(chain),
        model_(model),
        opt_(model.options),
        task_(model.options.task),
        data_(data),
        T_og_(T_og),
        t_og_(T_og.translation()),
        k_(task_.size),
        position_only_(task_.positionOnly()),
        limit_penalty_(opt_.joint_limit_margin > 0.0),
        g_limit_(VecQ::Zero(chain.dof())),
        J_(MatK::Zero(k_, k_)),
        J_prev_(MatK::Zero(k_, k_)),
        J_inv_(MatK::Zero(k_, k_)),
        M_task_(MatK::Zero(k_, k_)),
        u_task_(k_),
        u_bar_(k_),
        w_(k_),
        y_(k_),
        z_(k_),
        Py_(k_),
        r_(k_),
        du_dx_task_(k_, 6),
        lu_(k_) {}

  void run(const VecQ& q_start, Seeding seeding) {
    const int N = static_cast<int>(model_.s.size());
    beginJointPath(model_, data_, q_start, seeding);
    resetTovResult(data_);
    for (int i = 0; i < N; ++i) {
      data_.sigma[i] = -1.0;
      if (!trackJointPathSample(chain_, model_, data_, T_og_, i)) break;
      taskDirection(i);
      manipulability(i);
      if (!clearOfSingularity(i)) break;
      data_.psi[i] = limit_penalty_ ? limitPenalty(chain_, opt_.joint_limit_margin, data_.q[i], g_limit_) : 0.0;
      if (opt_.gradient == GradientMethod::kNone) {
        data_.dh[i].setZero();
        data_.dpsi[i].setZero();
        continue;
      }
      graspFrames(i);
      if (limit_penalty_) limitPenaltyGradient(i);
      costGradient(i);
    }
    finishJointPath(data_);
    if (opt_.report_min_singular_value && data_.jacobians_evaluated > 0) findMinSingularValue(data_);
    integrateTovSamples(model_, data_);
  }

 private:
  static constexpr int kMax = K == Eigen::Dynamic ? 6 : K;
  using MatK = Eigen::Matrix<double, K, K, 0, kMax, kMax>;
  using VecKf = Eigen::Matrix<double, K, 1, 0, kMax, 1>;
  using MatK6 = Eigen::Matrix<double, K, 6, 0, kMax, 6>;

  /// The joint path's gripper twist per unit s in the gripper frame (eq. 10) and its task-space
  /// direction.
  void taskDirection(int i) {
    u_ = data_.u[i];
    for (int a = 0; a < k_; ++a) u_task_[a] = u_[task_.rows[a]];
    u_norm_ = u_task_.norm();
    u_bar_ = u_task_ / u_norm_;
  }

  /// h = |J^-1 u_bar|^2 at sample i, the velocity radius 1/sqrt(h), the joint speed and dq/ds.
  void manipulability(int i) {
    if constexpr (K == 6) {
      J_ = data_.chain.J;
    } else {
      for (int a = 0; a < k_; ++a) J_.row(a) = data_.chain.J.row(task_.rows[a]);
    }
    data_.J_task[i] = J_;
    regular_ = lu_.compute(J_, 0.0);
    if (regular_) {
      w_ = lu_.solve(u_bar_);
    } else {
      w_.setConstant(std::numeric_limits<double>::infinity());  // exactly singular
    }
    h_ = w_.squaredNorm();
    data_.h[i] = h_;
    data_.radius[i] = 1.0 / std::sqrt(h_);
    data_.joint_speed[i] = u_norm_ * std::sqrt(h_);
    data_.dq_ds[i] = u_norm_ * w_;
  }

  /// Singularity check with a guaranteed lower bound on sigma_min(J), cheapest first:
  /// sigma_min is 1-Lipschitz in J, so sigma_min(J_i) >= bound_{i-1} - |J_i - J_{i-1}|_F; when
  /// that no longer clears the threshold, a fresh bound 1/|J^-1|_F; the exact value (SVD) only
  /// when even that one does not.
  bool clearOfSingularity(int i) {
    data_.jacobians_evaluated = i + 1;
    double bound = -1.0;
    if (i > 0 && regular_) bound = data_.sigma_lower[i - 1] - (J_ - J_prev_).norm();
    if (!(bound >= opt_.singular_threshold) && regular_) {
      lu_.inverse(J_inv_);
      bound = 1.0 / J_inv_.norm();
    }
    data_.sigma_lower[i] = std::max(bound, 0.0);
    J_prev_ = J_;
    if (!(data_.sigma_lower[i] >= opt_.singular_threshold)) {
      data_.sigma[i] = exactSigmaMin(data_, i);
      if (!(data_.sigma[i] >= opt_.singular_threshold) || !std::isfinite(h_)) {
        failJointPath(model_, data_, i, Infeasibility::kSingular);
        return false;
      }
      data_.sigma_lower[i] = data_.sigma[i];
    }
    return true;
  }

  /// The frames the gradients map through: R_og of the joint path's u (a position-only task, as
  /// planar arms have, leaves the TCP orientation free: R_og is then the actual TCP's), and the
  /// velocity v_go = v_o + w_o x t_og of the TCP point (object frame).
  void graspFrames(int i) {
    const PathSample& path = model_.path[i];
    R_og_ = tcpRotationInObject(task_, path, data_.chain, T_og_);
    R_go_ = R_og_.transpose();
    const Vec3 v_o = path.V_o.head<3>();
    w_o_ = path.V_o.tail<3>();
    v_go_ = v_o + w_o_.cross(t_og_);
  }

  /// d psi/dx = (dq/dx)^T g with dq = J^-1 S G dx, G = blockdiag(R_go, R_go).
  void limitPenaltyGradient(int i) {
    data_.dpsi[i].setZero();
    if (!(data_.psi[i] > 0.0)) return;
    for (int a = 0; a < k_; ++a) r_[a] = g_limit_[a];
    z_ = lu_.solveTranspose(r_);
    Vec6 z6 = Vec6::Zero();
    for (int a = 0; a < k_; ++a) z6[task_.rows[a]] = z_[a];
    data_.dpsi[i].head<3>() = R_og_ * z6.head<3>();
    data_.dpsi[i].tail<3>() = position_only_ ? Vec3::Zero() : Vec3(R_og_ * z6.tail<3>());
  }

  /// dh/dx at sample i, exact or the paper's eq. (16).
  void costGradient(int i) {
    // du/dx for x = (dt, dtheta): linear rows R_go [w_o]x dt + R_go [v_go]x dtheta,
    // angular rows R_go [w_o]x dtheta.
    // (With a position-only task R_og follows q, not the grasp: no dtheta terms.)
    const Mat3 Rw = R_go_ * skew(w_o_);
    du_dx_.setZero();
    du_dx_.topLeftCorner<3, 3>() = Rw;
    if (!position_only_) {
      du_dx_.topRightCorner<3, 3>() = R_go_ * skew(v_go_);
      du_dx_.bottomRightCorner<3, 3>() = Rw;
    }
    for (int a = 0; a < k_; ++a) du_dx_task_.row(a) = du_dx_.row(task_.rows[a]);

    y_ = lu_.solveTranspose(w_);
    Py_ = y_ - u_bar_ * u_bar_.dot(y_);
    computeJacobianContraction(chain_, data_.chain, w_);
    for (int a = 0; a < k_; ++a) M_task_.row(a) = data_.chain.M.row(task_.rows[a]);
    Vec6 dh = du_dx_task_.transpose() * Py_ / u_norm_;
    r_.noalias() = M_task_.transpose() * y_;
    if (opt_.gradient == GradientMethod::kExact) {
      // dh = 2 (Py^T S du/dx / |Su| - r^T dq) with r = M^T y - (du/dq)^T S^T Py / |Su| and
      // dq = J^-1 S G dx, G = blockdiag(R_go, R_go). du/dq is zero for a full task; for a
      // position-only one du_lin/dq = [u_lin]x J_w (the TCP frame turns with q).
      if (position_only_) {
        Vec3 py_lin = Vec3::Zero();
        for (int a = 0; a < k_; ++a) py_lin[task_.rows[a]] = Py_[a];
        r_ += data_.chain.J.bottomRows<3>().transpose() * (u_.head<3>().cross(py_lin)) / u_norm_;
      }
      z_ = lu_.solveTranspose(r_);
      Vec6 z6 = Vec6::Zero();
      for (int a = 0; a < k_; ++a) z6[task_.rows[a]] = z_[a];
      dh.head<3>() -= R_og_ * z6.head<3>();
      dh.tail<3>() -= R_og_ * z6.tail<3>();
    } else {
      // Paper eq. (16): dq/dt = Jv^+ R_go, dq/dtheta = Jw^+ R_go (6-D task only).
      const Eigen::Matrix<double, 3, 6> Jv = data_.chain.J.topRows<3>();
      const Eigen::Matrix<double, 3, 6> Jw = data_.chain.J.bottomRows<3>();
      const Eigen::Matrix<double, 6, 3> Jv_pinv = Jv.transpose() * (Jv * Jv.transpose()).inverse();
      const Eigen::Matrix<double, 6, 3> Jw_pinv = Jw.transpose() * (Jw * Jw.transpose()).inverse();
      Vec6 My = Vec6::Zero();  // M^T y (k = 6 here)
      for (int a = 0; a < k_; ++a) My[a] = r_[a];
      dh.head<3>() -= R_og_ * (Jv_pinv.transpose() * My);
      dh.tail<3>() -= R_og_ * (Jw_pinv.transpose() * My);
    }
    data_.dh[i] = 2.0 * dh;
  }

  const Chain& chain_;
  const TovModel& model_;
  const TovOptions& opt_;
  const TaskSpace& task_;
  TovData& data_;
  const Pose& T_og_;
  const Vec3 t_og_;
  const int k_;
  const bool position_only_;
  const bool limit_penalty_;
  // Carried from sample to sample.
  VecQ g_limit_;
  MatK J_, J_prev_, J_inv_, M_task_;
  // The current sample's intermediates.
  VecKf u_task_, u_bar_, w_, y_, z_, Py_, r_;
  MatK6 du_dx_task_;
  Mat6 du_dx_;
  SmallLu<K> lu_;
  Mat3 R_og_, R_go_;
  Vec3 w_o_, v_go_;
  Vec6 u_;
  double u_norm_ = 0.0, h_ = 0.0;
  bool regular_ = false;
};

}  // namespace

void resetTovResult(TovData& data) {
  data.jacobians_evaluated = 0;
  data.min_singular_value = 0.0;
  data.min_singular_sample = -1;
}

void integrateTovSamples(const TovModel& model, TovData& data) {
  data.H = 0.0;
  data.grad.setZero();
  data.mean_radius = 0.0;
  data.joint_velocity_integral = 0.0;
  data.limit_penalty = 0.0;
  data.limit_grad.setZero();
  if (!data.feasible) return;
  for (size_t i = 0; i < model.s.size(); ++i) {
    const double wq = model.weight[i];
    data.limit_penalty += wq * data.psi[i];
    data.limit_grad += wq * data.dpsi[i];
    data.H += wq * data.h[i];
    data.grad += wq * data.dh[i];
    data.mean_radius += wq * data.radius[i];
    data.joint_velocity_integral += wq * data.joint_speed[i];
  }
}

void evaluateTov(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og, const VecQ& q_start,
                 Seeding seeding) {
  if (data.resolution == JointResolution::kRedundant) return evaluateRedundantTov(chain, model, data, T_og, q_start);
  switch (model.options.task.size) {
    case 6:
      return TovEvaluation<6>(chain, model, data, T_og).run(q_start, seeding);
    case 2:
      return TovEvaluation<2>(chain, model, data, T_og).run(q_start, seeding);
    default:
      return TovEvaluation<Eigen::Dynamic>(chain, model, data, T_og).run(q_start, seeding);
  }
}

Pose perturbGrasp(const Pose& T_og, const Vec6& x) {
  return makePose(T_og.translation() + x.head<3>(), so3Exp(x.tail<3>()) * T_og.linear());
}

bool finiteDifferenceGradient(const Chain& chain, const TovModel& model, const TovData& base, TovData& scratch,
                              const Pose& T_og, const VecQ& q_start, double step, Vec6& grad) {
  for (int k = 0; k < 6; ++k) {
    double H[2];
    for (int side = 0; side < 2; ++side) {
      Vec6 x = Vec6::Zero();
      x[k] = side == 0 ? step : -step;
      scratch.q = base.q;
      scratch.prev_evaluated = base.evaluated;
      scratch.prev_feasible = base.feasible;
      evaluateTov(chain, model, scratch, perturbGrasp(T_og, x), q_start, Seeding::kWarm);
      if (!scratch.feasible) return false;
      H[side] = scratch.H;
    }
    grad[k] = (H[0] - H[1]) / (2.0 * step);
  }
  return true;
}

}  // namespace tov
