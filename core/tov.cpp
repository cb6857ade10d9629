#include "core/tov.hpp"

#include "core/small_lu.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/SVD>

namespace tov {

const char* quadratureName(Quadrature q) { return nameIn(kQuadratureNames, q); }
const char* gradientName(GradientMethod g) { return nameIn(kGradientMethodNames, g); }
const char* infeasibilityName(Infeasibility reason) { return nameIn(kInfeasibilityNames, reason); }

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
    : q(model.s.size(), VecQ::Zero(chain.dof())),
      T_rg(model.s.size(), Pose::Identity()),
      h(model.s.size(), 0.0),
      radius(model.s.size(), 0.0),
      joint_speed(model.s.size(), 0.0),
      dh(model.s.size(), Vec6::Zero()),
      psi(model.s.size(), 0.0),
      dpsi(model.s.size(), Vec6::Zero()),
      sigma_lower(model.s.size(), 0.0),
      sigma(model.s.size(), -1.0),
      J_task(model.s.size(), MatKQ::Zero(model.options.task.size, chain.dof())),
      chain(chain),
      svd(model.options.task.size, chain.dof()),
      q_prev(model.s.size(), VecQ::Zero(chain.dof())) {
  if (chain.dof() != model.options.task.size)
    throw std::invalid_argument("TOV needs a square Jacobian: " + std::to_string(chain.dof()) +
                                " joints for a " + std::to_string(model.options.task.size) +
                                "-D task");
}

namespace {

double exactSigmaMin(TovData& data, int i) {
  data.svd.compute(data.J_task[i]);
  return data.svd.singularValues().minCoeff();
}

/// Computes the exact minimum of sigma_min over the evaluated samples from as few SVDs as the
/// bounds allow: sigma_lower_i <= sigma_min_i <= sqrt(K) sigma_lower_i.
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

/// Joint-limit penalty integrand psi(q) = sum_j ((d_j - m) / m)^2 over the joints within m of a
/// limit (d_j: signed distance to the nearer limit), and its gradient d psi / dq in `g`.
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

/// Re-tracks the joint path from sample i-1 to sample i in kSubsteps continuation steps along the
/// geodesic between the two object poses (exact for screw paths). On success data.q[i] is the
/// continuously tracked solution and the chain workspace holds its FK and Jacobian.
bool trackInterval(const Chain& chain, const TovModel& model, TovData& data, int i, const Pose& T_og) {
  constexpr int kSubsteps = 32;
  const Pose& A = model.path[i - 1].T_ro;
  const Pose& B = model.path[i].T_ro;
  const Vec3 dp = B.translation() - A.translation();
  const Vec3 dr = so3Log(B.linear() * A.linear().transpose());
  const TovOptions& opt = model.options;
  VecQ q = data.q[i - 1];
  for (int k = 1; k <= kSubsteps; ++k) {
    const double alpha = static_cast<double>(k) / kSubsteps;
    const Pose T_ro = k == kSubsteps ? B : makePose(A.translation() + alpha * dp, so3Exp(alpha * dr) * A.linear());
    VecQ q_prev = q;
    const IkResult r = solveIk(chain, data.chain, opt.task, opt.ik, T_ro * T_og, q);
    data.ik_iterations += r.iterations;
    if (r.status != IkStatus::kConverged) return false;
    if ((q - q_prev).cwiseAbs().maxCoeff() > opt.max_joint_step) return false;
  }
  data.q[i] = q;
  return true;
}

/// The evaluation with the task size K fixed at compile time (Eigen::Dynamic for other sizes).
template <int K>
void evaluateTovImpl(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og,
                     const VecQ& q_start, Seeding seeding) {
  constexpr int kMax = K == Eigen::Dynamic ? 6 : K;
  using MatK = Eigen::Matrix<double, K, K, 0, kMax, kMax>;
  using VecKf = Eigen::Matrix<double, K, 1, 0, kMax, 1>;
  using MatK6 = Eigen::Matrix<double, K, 6, 0, kMax, 6>;
  const TovOptions& opt = model.options;
  const TaskSpace& task = opt.task;
  const int N = static_cast<int>(model.s.size());
  const int k = task.size;

  const bool warm = seeding == Seeding::kWarm && data.prev_feasible && data.prev_evaluated == N;
  if (warm) std::swap(data.q, data.q_prev);

  data.feasible = true;
  data.reason = Infeasibility::kNone;
  data.failed_sample = -1;
  data.failed_s = -1.0;
  data.failed_joint = -1;
  data.evaluated = 0;
  data.jacobians_evaluated = 0;
  data.ik_iterations = 0;
  data.min_singular_value = 0.0;
  data.min_singular_sample = -1;

  const Vec3 t_og = T_og.translation();
  // A position-only task (planar arms) does not control the TCP orientation: u must then be
  // expressed in the actual TCP frame, which depends on q; a full task reaches R_og exactly.
  const bool position_only = task.positionOnly();

  VecQ q = q_start;
  VecQ dq_ds = VecQ::Zero(chain.dof());
  MatK J = MatK::Zero(k, k), J_prev = MatK::Zero(k, k), J_inv = MatK::Zero(k, k), M_task = MatK::Zero(k, k);
  VecKf u_task(k), u_bar(k), w(k), y(k), z(k), Py(k), r(k);
  VecQ g_limit = VecQ::Zero(chain.dof());
  const bool limit_penalty = opt.joint_limit_margin > 0.0;
  MatK6 du_dx_task(k, 6);
  Mat6 du_dx;
  SmallLu<K> lu(k);

  auto fail = [&](int i, Infeasibility reason) {
    data.feasible = false;
    data.reason = reason;
    data.failed_sample = i;
    data.failed_s = model.s[i];
  };

  for (int i = 0; i < N; ++i) {
    if (i > 0) {
      if (warm)
        q = data.q_prev[i] + (data.q[i - 1] - data.q_prev[i - 1]);
      else
        q = data.q[i - 1] + (model.s[i] - model.s[i - 1]) * dq_ds;
    }
    const PathSample& path = model.path[i];
    data.T_rg[i] = path.T_ro * T_og;
    const IkResult ik = solveIk(chain, data.chain, task, opt.ik, data.T_rg[i], q);
    data.ik_iterations += ik.iterations;
    data.q[i] = q;
    data.evaluated = i + 1;
    data.sigma[i] = -1.0;
    if (ik.status != IkStatus::kConverged) {
      fail(i, Infeasibility::kIkFailed);
      break;
    }
    int joint = opt.joint_limits ? chain.firstLimitViolation(q) : -1;
    if (joint < 0 && i > 0 && (q - data.q[i - 1]).cwiseAbs().maxCoeff() > opt.max_joint_step) {
      // A large step is either fast but continuous motion (near a singularity) or a jump to
      // another IK branch: track the interval in small steps to tell which.
      if (!trackInterval(chain, model, data, i, T_og)) {
        fail(i, Infeasibility::kBranchJump);
        break;
      }
      q = data.q[i];
      joint = opt.joint_limits ? chain.firstLimitViolation(q) : -1;
    }
    if (joint >= 0) {
      fail(i, Infeasibility::kJointLimit);
      data.failed_joint = joint;
      break;
    }

    // Gripper twist per unit s in the gripper frame (eq. 10) and its task-space direction.
    const Mat3 R_og = position_only ? Mat3(path.T_ro.linear().transpose() * data.chain.T_w_tcp.linear())
                                    : Mat3(T_og.linear());
    const Mat3 R_go = R_og.transpose();
    const Vec3 v_o = path.V_o.head<3>();
    const Vec3 w_o = path.V_o.tail<3>();
    const Vec3 v_go = v_o + w_o.cross(t_og);  // velocity of the TCP point, object frame
    Vec6 u;
    u.head<3>() = R_go * v_go;
    u.tail<3>() = R_go * w_o;
    for (int a = 0; a < k; ++a) u_task[a] = u[task.rows[a]];
    const double u_norm = u_task.norm();
    u_bar = u_task / u_norm;

    if constexpr (K == 6) {
      J = data.chain.J;
    } else {
      for (int a = 0; a < k; ++a) J.row(a) = data.chain.J.row(task.rows[a]);
    }
    data.J_task[i] = J;
    const bool regular = lu.compute(J, 0.0);
    if (regular) {
      w = lu.solve(u_bar);
    } else {
      w.setConstant(std::numeric_limits<double>::infinity());  // exactly singular
    }
    const double h = w.squaredNorm();
    data.h[i] = h;
    data.radius[i] = 1.0 / std::sqrt(h);
    data.joint_speed[i] = u_norm * std::sqrt(h);
    dq_ds = u_norm * w;

    // Singularity check with a guaranteed lower bound on sigma_min(J), cheapest first:
    // sigma_min is 1-Lipschitz in J, so sigma_min(J_i) >= bound_{i-1} - |J_i - J_{i-1}|_F; when
    // that no longer clears the threshold, a fresh bound 1/|J^-1|_F; the exact value (SVD) only
    // when even that one does not.
    data.jacobians_evaluated = i + 1;
    double bound = -1.0;
    if (i > 0 && regular) bound = data.sigma_lower[i - 1] - (J - J_prev).norm();
    if (!(bound >= opt.singular_threshold) && regular) {
      lu.inverse(J_inv);
      bound = 1.0 / J_inv.norm();
    }
    data.sigma_lower[i] = std::max(bound, 0.0);
    J_prev = J;
    if (!(data.sigma_lower[i] >= opt.singular_threshold)) {
      data.sigma[i] = exactSigmaMin(data, i);
      if (!(data.sigma[i] >= opt.singular_threshold) || !std::isfinite(h)) {
        fail(i, Infeasibility::kSingular);
        break;
      }
      data.sigma_lower[i] = data.sigma[i];
    }

    data.psi[i] = limit_penalty ? limitPenalty(chain, opt.joint_limit_margin, q, g_limit) : 0.0;
    if (opt.gradient == GradientMethod::kNone) {
      data.dh[i].setZero();
      data.dpsi[i].setZero();
      continue;
    }
    if (limit_penalty) {
      // d psi/dx = (dq/dx)^T g with dq = J^-1 S G dx, G = blockdiag(R_go, R_go).
      data.dpsi[i].setZero();
      if (data.psi[i] > 0.0) {
        for (int a = 0; a < k; ++a) r[a] = g_limit[a];
        z = lu.solveTranspose(r);
        Vec6 z6 = Vec6::Zero();
        for (int a = 0; a < k; ++a) z6[task.rows[a]] = z[a];
        data.dpsi[i].head<3>() = R_og * z6.head<3>();
        data.dpsi[i].tail<3>() = position_only ? Vec3::Zero() : Vec3(R_og * z6.tail<3>());
      }
    }
    // du/dx for x = (dt, dtheta): linear rows R_go [w_o]x dt + R_go [v_go]x dtheta,
    // angular rows R_go [w_o]x dtheta.
    // (With a position-only task R_og follows q, not the grasp: no dtheta terms.)
    const Mat3 Rw = R_go * skew(w_o);
    du_dx.setZero();
    du_dx.topLeftCorner<3, 3>() = Rw;
    if (!position_only) {
      du_dx.topRightCorner<3, 3>() = R_go * skew(v_go);
      du_dx.bottomRightCorner<3, 3>() = Rw;
    }
    for (int a = 0; a < k; ++a) du_dx_task.row(a) = du_dx.row(task.rows[a]);

    y = lu.solveTranspose(w);
    Py = y - u_bar * u_bar.dot(y);
    computeJacobianContraction(chain, data.chain, w);
    for (int a = 0; a < k; ++a) M_task.row(a) = data.chain.M.row(task.rows[a]);
    Vec6 dh = du_dx_task.transpose() * Py / u_norm;
    r.noalias() = M_task.transpose() * y;
    if (opt.gradient == GradientMethod::kExact) {
      // dh = 2 (Py^T S du/dx / |Su| - r^T dq) with r = M^T y - (du/dq)^T S^T Py / |Su| and
      // dq = J^-1 S G dx, G = blockdiag(R_go, R_go). du/dq is zero for a full task; for a
      // position-only one du_lin/dq = [u_lin]x J_w (the TCP frame turns with q).
      if (position_only) {
        Vec3 py_lin = Vec3::Zero();
        for (int a = 0; a < k; ++a) py_lin[task.rows[a]] = Py[a];
        r += data.chain.J.bottomRows<3>().transpose() * (u.head<3>().cross(py_lin)) / u_norm;
      }
      z = lu.solveTranspose(r);
      Vec6 z6 = Vec6::Zero();
      for (int a = 0; a < k; ++a) z6[task.rows[a]] = z[a];
      dh.head<3>() -= R_og * z6.head<3>();
      dh.tail<3>() -= R_og * z6.tail<3>();
    } else {
      // Paper eq. (16): dq/dt = Jv^+ R_go, dq/dtheta = Jw^+ R_go (6-D task only).
      const Eigen::Matrix<double, 3, 6> Jv = data.chain.J.topRows<3>();
      const Eigen::Matrix<double, 3, 6> Jw = data.chain.J.bottomRows<3>();
      const Eigen::Matrix<double, 6, 3> Jv_pinv = Jv.transpose() * (Jv * Jv.transpose()).inverse();
      const Eigen::Matrix<double, 6, 3> Jw_pinv = Jw.transpose() * (Jw * Jw.transpose()).inverse();
      Vec6 My = Vec6::Zero();  // M^T y (k = 6 here)
      for (int a = 0; a < k; ++a) My[a] = r[a];
      dh.head<3>() -= R_og * (Jv_pinv.transpose() * My);
      dh.tail<3>() -= R_og * (Jw_pinv.transpose() * My);
    }
    data.dh[i] = 2.0 * dh;
  }

  data.prev_evaluated = data.evaluated;
  data.prev_feasible = data.feasible;
  if (opt.report_min_singular_value && data.jacobians_evaluated > 0) findMinSingularValue(data);

  data.H = 0.0;
  data.grad.setZero();
  data.mean_radius = 0.0;
  data.joint_velocity_integral = 0.0;
  data.limit_penalty = 0.0;
  data.limit_grad.setZero();
  if (!data.feasible) return;
  for (int i = 0; i < N; ++i) {
    const double wq = model.weight[i];
    data.limit_penalty += wq * data.psi[i];
    data.limit_grad += wq * data.dpsi[i];
    data.H += wq * data.h[i];
    data.grad += wq * data.dh[i];
    data.mean_radius += wq * data.radius[i];
    data.joint_velocity_integral += wq * data.joint_speed[i];
  }
}

}  // namespace

void evaluateTov(const Chain& chain, const TovModel& model, TovData& data, const Pose& T_og,
                 const VecQ& q_start, Seeding seeding) {
  switch (model.options.task.size) {
    case 6: return evaluateTovImpl<6>(chain, model, data, T_og, q_start, seeding);
    case 2: return evaluateTovImpl<2>(chain, model, data, T_og, q_start, seeding);
    default: return evaluateTovImpl<Eigen::Dynamic>(chain, model, data, T_og, q_start, seeding);
  }
}

Pose perturbGrasp(const Pose& T_og, const Vec6& x) {
  return makePose(T_og.translation() + x.head<3>(), so3Exp(x.tail<3>()) * T_og.linear());
}

bool finiteDifferenceGradient(const Chain& chain, const TovModel& model, const TovData& base,
                              TovData& scratch, const Pose& T_og, const VecQ& q_start, double step,
                              Vec6& grad) {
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
