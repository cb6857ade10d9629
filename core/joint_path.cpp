#include "core/joint_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/LU>

#include "core/joint_path_sensitivity.hpp"
#include "core/small_lu.hpp"

namespace tov {

const char* infeasibilityName(Infeasibility reason) { return nameIn(kInfeasibilityNames, reason); }

std::optional<JointResolution> jointResolution(const Chain& chain, const TaskSpace& task) {
  if (chain.dof() == task.size) return JointResolution::kSquare;
  // One joint more: the projector's kernel of J is one direction (docs/redundant_tov.md).
  if (task.isSpatial() && chain.dof() == task.size + 1) return JointResolution::kRedundant;
  return std::nullopt;
}

// ---- the redundant resolution ----

namespace {

/// The redundant resolution's fixed sizes: 7 joints for the 6-D task (jointResolution).
constexpr int kRedundantDof = 7;
using Mat67 = Eigen::Matrix<double, 6, kRedundantDof>;
using Vec7 = Eigen::Matrix<double, kRedundantDof, 1>;

}  // namespace

RedundantProjector::RedundantProjector(int dof)
    : n(dof), Jp(MatQ6::Zero(dof, 6)), N(MatQQ::Zero(dof, dof)), null(VecQ::Zero(dof)), Yt_(Mat76::Zero()) {}

bool RedundantProjector::factor(const ChainData& cd) {
  if (cd.J.cols() != kRedundantDof) return false;
  const Mat67 J = cd.J;
  llt.compute(J * J.transpose());
  if (llt.info() != Eigen::Success) return false;
  // Y = L^-1 J by forward substitution, one row of Y (a column of Y^T, contiguous) at a time.
  const Mat6& L = llt.matrixLLT();  // L in the lower triangle
  Yt_ = J.transpose();
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < r; ++k) Yt_.col(r) -= L(r, k) * Yt_.col(k);
    Yt_.col(r) /= L(r, r);
  }
  // N = I - Y^T Y = n n^T (rank one): n from N's largest diagonal entry's column.
  const Vec7 diag = Vec7::Ones() - Yt_.rowwise().squaredNorm();
  int j = 0;
  for (int r = 1; r < kRedundantDof; ++r)
    if (diag[r] > diag[j]) j = r;
  if (!(diag[j] > 0.0)) return false;
  Vec7 column = -(Yt_ * Yt_.row(j).transpose());
  column[j] += 1.0;
  null = column / std::sqrt(diag[j]);
  return true;
}

void RedundantProjector::pseudoInverse() {
  // J^+ = J^T (L L^T)^-1 = Y^T L^-1: J^+ L = Y^T, solved from the last column back.
  const Mat6& L = llt.matrixLLT();
  Mat76 P = Yt_;
  for (int c = 5; c >= 0; --c) {
    for (int k = c + 1; k < 6; ++k) P.col(c) -= L(k, c) * P.col(k);
    P.col(c) /= L(c, c);
  }
  Jp = P;
  N = null * null.transpose();
}

bool RedundantProjector::kinematics(const ChainData& cd) {
  if (!factor(cd)) return false;
  pseudoInverse();
  return true;
}

bool RedundantProjector::project(const Chain& chain, ChainData& cd, const IkOptions& ik, const Pose& target,
                                 const VecQ& qt, VecQ& q, int& iterations) {
  return project(chain, cd, ik, target, qt, qt, q, iterations);
}

bool RedundantProjector::project(const Chain& chain, ChainData& cd, const IkOptions& ik, const Pose& target,
                                 const VecQ& qt, const VecQ& start, VecQ& q, int& iterations) {
  q = start;
  singular = false;
  for (int iter = 0;; ++iter) {
    forwardKinematics(chain, cd, q);
    computeTcpBodyJacobian(chain, cd);
    // J^+ and N only at the solution: a step needs the factor and n alone.
    if (!factor(cd)) {
      singular = true;
      iterations += iter;
      return false;
    }
    const Vec6 e = bodyPoseError(cd.T_w_tcp, target);
    const Vec7 r = q - qt;
    const double c = null.dot(r);
    error = e.norm();
    if (error <= ik.tolerance && std::abs(c) <= ik.tolerance) {
      pseudoInverse();
      iterations += iter;
      return true;
    }
    if (iter == ik.max_iterations || !std::isfinite(error)) {
      iterations += iter;
      return false;
    }
    // A dq = (e, -c) with A = [J; a^T]: dq = J^+ e + n (-c - a^T J^+ e) / (a^T n).
    // lambda = (J J^T)^-1 J r = L^-T Y r, and J^+ e = Y^T L^-1 e.
    const Vec6 lambda = llt.matrixU().solve(Yt_.transpose() * r);
    computeJacobianContraction(chain, cd, null);
    const Vec7 a = null - cd.M.transpose() * lambda;
    const double an = a.dot(null);
    if (!(std::abs(an) > 1e-9)) {
      singular = true;
      iterations += iter;
      return false;
    }
    const Vec7 Jpe = Yt_ * llt.matrixL().solve(e);
    Vec7 dq = Jpe + null * ((-c - a.dot(Jpe)) / an);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > ik.max_step) dq *= ik.max_step / largest;
    q += dq;
  }
}

IkResult projectOntoPose(const Chain& chain, ChainData& cd, const IkOptions& options, const Pose& T_w_tcp, VecQ& q) {
  RedundantProjector proj(chain.dof());
  const VecQ qt = q;
  IkResult result;
  const bool ok = proj.project(chain, cd, options, T_w_tcp, qt, q, result.iterations);
  result.error = proj.error;
  result.status = ok ? IkStatus::kConverged : proj.singular ? IkStatus::kSingular : IkStatus::kMaxIterations;
  return result;
}

double jointCenteringCurvature(const ChainJoint& joint) {
  if (!(joint.lower > -1e9 && joint.upper < 1e9)) return 0.0;
  const double range = joint.upper - joint.lower;
  return 4.0 / (range * range);  // phi = 1/2 sum ((q - mid) / (range / 2))^2
}

void jointCenteringTerm(const Chain& chain, double kappa, const VecQ& q, VecQ& k) {
  const int n = chain.dof();
  k.setZero(n);
  for (int j = 0; j < n; ++j) {
    const ChainJoint& joint = chain.joints[j];
    const double hess_phi = jointCenteringCurvature(joint);
    if (hess_phi == 0.0) continue;
    const double mid = 0.5 * (joint.lower + joint.upper);
    k[j] = -kappa * hess_phi * (q[j] - mid);
  }
}

bool redundantJointVelocity(const Chain& chain, const ChainData& cd, double kappa, const VecQ& q, const Vec6& u,
                            VecQ& dq) {
  const Mat6Q& J = cd.J;
  const Eigen::LLT<Mat6> llt(J * J.transpose());
  if (llt.info() != Eigen::Success) return false;
  VecQ k(chain.dof());
  jointCenteringTerm(chain, kappa, q, k);
  // J^+ u + (I - J^+ J) k = k + J^T (J J^T)^-1 (u - J k).
  dq = k + J.transpose() * llt.solve(u - J * k);
  return true;
}

bool nullSpaceMotion(const Chain& chain, const ChainData& cd, double kappa, const VecQ& q, VecQ& nk) {
  const Mat6Q& J = cd.J;
  const Eigen::LLT<Mat6> llt(J * J.transpose());
  if (llt.info() != Eigen::Success) return false;
  VecQ k(chain.dof());
  jointCenteringTerm(chain, kappa, q, k);
  nk = k - J.transpose() * llt.solve(J * k);
  return true;
}

// ---- either resolution ----

bool jointVelocity(const Chain& chain, JointResolution resolution, const JointPathOptions& options, const ChainData& cd,
                   const VecQ& q, const Vec6& u, VecQ& dq) {
  if (resolution == JointResolution::kRedundant)
    return redundantJointVelocity(chain, cd, options.null_space_gain, q, u, dq);
  const TaskSpace& task = options.task;
  if (task.isSpatial()) {
    const Mat6 J = cd.J;
    dq = J.partialPivLu().solve(u);
    return true;
  }
  // A task of fewer components (planar arms): the selected rows of J and u.
  SmallLu<Eigen::Dynamic>::Matrix J(task.size, task.size);
  SmallLu<Eigen::Dynamic>::Vector Su(task.size);
  for (int a = 0; a < task.size; ++a) {
    J.row(a) = cd.J.row(task.rows[a]);
    Su[a] = u[task.rows[a]];
  }
  SmallLu<Eigen::Dynamic> lu(task.size);
  if (!lu.compute(J, 0.0)) return false;
  dq = lu.solve(Su);
  return true;
}

Mat3 tcpRotationInObject(const TaskSpace& task, const PathSample& sample, const ChainData& cd, const Pose& T_og) {
  return task.positionOnly() ? Mat3(sample.T_ro.linear().transpose() * cd.T_w_tcp.linear()) : Mat3(T_og.linear());
}

// ---- the continuation ----

namespace {

JointResolution requireResolution(const Chain& chain, const TaskSpace& task) {
  if (const std::optional<JointResolution> r = jointResolution(chain, task)) return *r;
  throw std::invalid_argument("the joint path needs a square Jacobian (or 7 joints for the 6-D task): " +
                              std::to_string(chain.dof()) + " joints for a " + std::to_string(task.size) + "-D task");
}

}  // namespace

JointPathData::JointPathData(const Chain& chain_, const JointPathModel& model)
    : resolution(requireResolution(chain_, model.continuation.task)),
      q(model.s.size(), VecQ::Zero(chain_.dof())),
      T_rg(model.s.size(), Pose::Identity()),
      u(model.s.size(), Vec6::Zero()),
      dq_ds(model.s.size(), VecQ::Zero(chain_.dof())),
      chain(chain_),
      projector(chain_.dof()),
      ik_start(VecQ::Zero(chain_.dof())),
      corrections{VecQ::Zero(chain_.dof()), VecQ::Zero(chain_.dof()), VecQ::Zero(chain_.dof())},
      newton_start(VecQ::Zero(chain_.dof())),
      q_prev(model.s.size(), VecQ::Zero(chain_.dof())) {}

void beginJointPath(const JointPathModel& model, JointPathData& data, const VecQ& q_seed, Seeding seeding) {
  const int n = static_cast<int>(model.s.size());
  data.warm = seeding == Seeding::kWarm && data.resolution == JointResolution::kSquare && data.prev_feasible &&
              data.prev_evaluated == n;
  if (data.warm)
    std::swap(data.q, data.q_prev);
  else
    data.chain.forgetTrigBase();  // from the seed: the same bits however the data was used before
  data.feasible = true;
  data.reason = Infeasibility::kNone;
  data.failed_sample = -1;
  data.failed_s = -1.0;
  data.failed_joint = -1;
  data.evaluated = 0;
  data.ik_iterations = 0;
  data.ik_start = q_seed;
}

void failJointPath(const JointPathModel& model, JointPathData& data, int i, Infeasibility reason) {
  data.feasible = false;
  data.reason = reason;
  data.failed_sample = i;
  data.failed_s = model.s[i];
}

void finishJointPath(JointPathData& data) {
  data.prev_evaluated = data.evaluated;
  data.prev_feasible = data.feasible;
}

namespace {

/// Re-tracks the square resolution's joint path from sample i-1 to sample i in kSubsteps steps
/// along the geodesic between the two object poses (exact for screw paths). On success data.q[i]
/// is the continuously tracked solution and data.chain holds its FK and Jacobian.
bool retrackInterval(const Chain& chain, const JointPathModel& model, JointPathData& data, int i, const Pose& T_og) {
  constexpr int kSubsteps = 32;
  const Pose& A = model.path[i - 1].T_ro;
  const Pose& B = model.path[i].T_ro;
  const Vec3 dp = B.translation() - A.translation();
  const Vec3 dr = so3Log(B.linear() * A.linear().transpose());
  const JointPathOptions& opt = model.continuation;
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

/// The Newton start of sample i: the predictor data.ik_start plus the extrapolation of the last
/// samples' corrections q - ik_start (quadratic through three; not sample 0's, the distance from the
/// seed). The correction is O(ds^2) and smooth along the path, so this starts Newton nearer the
/// solution: one iteration instead of two. False where no correction is known yet (samples 0, 1).
bool extrapolatedStart(JointPathData& data, int i) {
  const std::array<VecQ, 3>& c = data.corrections;
  VecQ& start = data.newton_start;
  start = data.ik_start;
  const int known = std::min(i - 1, 3);
  if (known == 3)
    start += 3.0 * c[0] - 3.0 * c[1] + c[2];
  else if (known == 2)
    start += 2.0 * c[0] - c[1];
  else if (known == 1)
    start += c[0];
  return known > 0;
}

/// Sample i's correction, for the next extrapolatedStart.
void recordCorrection(JointPathData& data, int i) {
  std::array<VecQ, 3>& c = data.corrections;
  c[2] = c[1];
  c[1] = c[0];
  c[0] = data.q[i] - data.ik_start;
}

/// The extrapolated start's Newton run is kept only if it converges within this many iterations,
/// i.e. from within the quadratic range of its solution, which is then the predictor's (locally
/// unique); near a singularity the extrapolation can land far off and Newton reach another root.
/// Otherwise the IK runs from ik_start.
constexpr int kExtrapolatedIterations = 2;

/// The redundant resolution's projection of the predictor data.ik_start at sample i into data.q[i].
bool projectSample(const Chain& chain, const JointPathModel& model, JointPathData& data, int i) {
  RedundantProjector& proj = data.projector;
  IkOptions extrapolated = model.continuation.ik;
  extrapolated.max_iterations = kExtrapolatedIterations;
  bool ok = extrapolatedStart(data, i) && proj.project(chain, data.chain, extrapolated, data.T_rg[i], data.ik_start,
                                                       data.newton_start, data.q[i], data.ik_iterations);
  if (!ok)
    ok = proj.project(chain, data.chain, model.continuation.ik, data.T_rg[i], data.ik_start, data.q[i],
                      data.ik_iterations);
  recordCorrection(data, i);
  return ok;
}

/// The square resolution's IK at sample i from data.ik_start (or, with extrapolated_start in a
/// continuation, from the extrapolated start first) into data.q[i].
bool solveSquareSample(const Chain& chain, const JointPathModel& model, JointPathData& data, int i) {
  const JointPathOptions& opt = model.continuation;
  const bool extrapolate = opt.extrapolated_start && !data.warm;
  if (extrapolate && extrapolatedStart(data, i)) {
    IkOptions extrapolated = opt.ik;
    extrapolated.max_iterations = kExtrapolatedIterations;
    data.q[i] = data.newton_start;
    const IkResult ik = solveIk(chain, data.chain, opt.task, extrapolated, data.T_rg[i], data.q[i]);
    data.ik_iterations += ik.iterations;
    if (ik.status == IkStatus::kConverged) {
      recordCorrection(data, i);
      return true;
    }
  }
  data.q[i] = data.ik_start;
  const IkResult ik = solveIk(chain, data.chain, opt.task, opt.ik, data.T_rg[i], data.q[i]);
  data.ik_iterations += ik.iterations;
  if (extrapolate) recordCorrection(data, i);
  return ik.status == IkStatus::kConverged;
}

/// The IK at sample i from data.ik_start into data.q[i], with the model's resolution.
bool solveSample(const Chain& chain, const JointPathModel& model, JointPathData& data, int i) {
  if (data.resolution == JointResolution::kRedundant) return projectSample(chain, model, data, i);
  return solveSquareSample(chain, model, data, i);
}

}  // namespace

bool trackJointPathSample(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                          int i) {
  const JointPathOptions& opt = model.continuation;
  if (i > 0 && data.warm) {
    data.ik_start = data.q_prev[i] + (data.q[i - 1] - data.q_prev[i - 1]);
  } else if (i > 0) {
    data.ik_start = data.q[i - 1] + (model.s[i] - model.s[i - 1]) * data.dq_ds[i - 1];
  }
  data.T_rg[i] = model.path[i].T_ro * T_og;
  const bool converged = solveSample(chain, model, data, i);
  data.evaluated = i + 1;
  if (!converged) {
    failJointPath(model, data, i, Infeasibility::kIkFailed);
    return false;
  }
  int joint = opt.joint_limits ? chain.firstLimitViolation(data.q[i]) : -1;
  if (joint < 0 && i > 0 && (data.q[i] - data.q[i - 1]).cwiseAbs().maxCoeff() > opt.max_joint_step) {
    if (data.resolution == JointResolution::kRedundant || !retrackInterval(chain, model, data, i, T_og)) {
      failJointPath(model, data, i, Infeasibility::kBranchJump);
      return false;
    }
    joint = opt.joint_limits ? chain.firstLimitViolation(data.q[i]) : -1;
  }
  if (joint >= 0) {
    failJointPath(model, data, i, Infeasibility::kJointLimit);
    data.failed_joint = joint;
    return false;
  }
  const Mat3 R_go = tcpRotationInObject(opt.task, model.path[i], data.chain, T_og).transpose();
  data.u[i] = tcpTwist(model.path[i], R_go, T_og.translation());
  return true;
}

bool followJointPath(const Chain& chain, const JointPathModel& model, JointPathData& data, const Pose& T_og,
                     const VecQ& q_seed, Seeding seeding, JointPathSensitivity* sensitivity) {
  beginJointPath(model, data, q_seed, seeding);
  for (int i = 0; i < static_cast<int>(model.s.size()); ++i) {
    if (!trackJointPathSample(chain, model, data, T_og, i)) break;
    if (!jointVelocity(chain, data.resolution, model.continuation, data.chain, data.q[i], data.u[i], data.dq_ds[i])) {
      failJointPath(model, data, i, Infeasibility::kSingular);
      break;
    }
    if (sensitivity) updateJointPathSensitivity(chain, model, data, T_og, i, *sensitivity);
  }
  finishJointPath(data);
  return data.feasible;
}

}  // namespace tov
