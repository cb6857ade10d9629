#include "sim/torque_effort.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/tov.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {

namespace {

Mat3 quatToMat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(); }

void matToQuat(const Mat3& R, mjtNum* q) {
  const Eigen::Quaterniond e(R);
  q[0] = e.w();
  q[1] = e.x();
  q[2] = e.y();
  q[3] = e.z();
}

/// Rotational inertia about the centre of mass, in the frame that R_principal is given in.
Mat3 inertiaMatrix(const Mat3& R_principal, const Vec3& moments) {
  return R_principal * moments.asDiagonal() * R_principal.transpose();
}

/// W's diagonal entry of joint i.
double jointWeight(const EffortModel& model, int i) {
  return model.options.weights.empty() ? 1.0 : model.options.weights[i];
}

}  // namespace

CarriedObject carriedObjectOfBody(const mjModel* m, int body) {
  if (body < 0 || body >= m->nbody) throw ModelError("carried object: no body " + std::to_string(body));
  CarriedObject o;
  o.mass = m->body_mass[body];
  o.com = Vec3(m->body_ipos[3 * body], m->body_ipos[3 * body + 1], m->body_ipos[3 * body + 2]);
  o.R_principal = quatToMat(m->body_iquat + 4 * body);
  o.inertia = Vec3(m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]);
  return o;
}

RigidInertia carriedInertia(const CarriedObject& object, const Pose& T_body_obj) {
  return {object.mass, T_body_obj * object.com,
          inertiaMatrix(T_body_obj.linear() * object.R_principal, object.inertia)};
}

void attachCarriedObject(const mjModel* base, mjModel* m, int body, const Pose& T_body_obj,
                         const CarriedObject& object) {
  const double m_b = base->body_mass[body];
  const RigidInertia own{
      m_b, Vec3(base->body_ipos[3 * body], base->body_ipos[3 * body + 1], base->body_ipos[3 * body + 2]),
      inertiaMatrix(
          quatToMat(base->body_iquat + 4 * body),
          Vec3(base->body_inertia[3 * body], base->body_inertia[3 * body + 1], base->body_inertia[3 * body + 2]))};
  const RigidInertia both = own + carriedInertia(object, T_body_obj);
  const double mass = both.mass;
  const Vec3& c = both.com;
  const Mat3& I = both.I_com;
  // Principal axes: eigenvectors (ascending moments), made a right-handed rotation.
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  Mat3 R = eig.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  m->body_mass[body] = mass;
  for (int k = 0; k < 3; ++k) {
    m->body_ipos[3 * body + k] = c[k];
    m->body_inertia[3 * body + k] = eig.eigenvalues()[k];
  }
  matToQuat(R, m->body_iquat + 4 * body);
  // Subtree masses of the body and its ancestors (mj_setConst's body_subtreemass).
  const double delta = mass - m_b;
  for (int b = body; b > 0; b = m->body_parentid[b]) m->body_subtreemass[b] = base->body_subtreemass[b] + delta;
  m->body_subtreemass[0] = base->body_subtreemass[0] + delta;
}

EffortModel makeEffortModel(const mjModel* arm, const Chain& chain, const std::string& tcp_site, const ObjectPath& path,
                            const CarriedObject& object, const EffortOptions& options, double execution_duration) {
  EffortModel model;
  model.options = options;
  model.duration = options.duration > 0.0 ? options.duration : execution_duration;
  if (!(model.duration > 0.0) || !std::isfinite(model.duration))
    throw std::invalid_argument("effort: the duration must be positive (effort.duration or execution.duration)");
  if (options.steps < 2) throw std::invalid_argument("effort: steps must be at least 2");
  if (!options.weights.empty() && static_cast<int>(options.weights.size()) != chain.dof())
    throw std::invalid_argument("effort.weights has " + std::to_string(options.weights.size()) +
                                " values but the arm has " + std::to_string(chain.dof()) + " joints");
  if (!(object.mass >= 0.0) || !std::isfinite(object.mass))
    throw std::invalid_argument("effort: the carried object's mass must be finite and non-negative");
  for (double w : options.weights)
    if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument("effort: weights must be finite, >= 0");
  model.arm.reset(mj_copyModel(nullptr, arm));
  if (!model.arm) throw MujocoError("MuJoCo error: cannot copy the arm model");
  model.tcp_site = requireId(arm, mjOBJ_SITE, tcp_site);
  model.tcp_body = arm->site_bodyid[model.tcp_site];
  model.T_body_tcp = Pose::Identity();
  model.T_body_tcp.linear() = quatToMat(arm->site_quat + 4 * model.tcp_site);
  model.T_body_tcp.translation() = Vec3(arm->site_pos[3 * model.tcp_site], arm->site_pos[3 * model.tcp_site + 1],
                                        arm->site_pos[3 * model.tcp_site + 2]);
  for (const ChainJoint& j : chain.joints) {
    const int id = requireId(arm, mjOBJ_JOINT, j.name);
    model.arm_qpos.push_back(arm->jnt_qposadr[id]);
    model.arm_dof.push_back(arm->jnt_dofadr[id]);
  }
  model.object = object;
  model.continuation.max_joint_step = std::numeric_limits<double>::infinity();
  model.continuation.joint_limits = false;
  model.continuation.null_space_gain = options.null_space_gain;
  const int n = options.steps;
  const double dt = model.duration / n;
  for (int k = 0; k <= n; ++k) {
    const double t = k == n ? model.duration : k * dt;
    model.t.push_back(t);
    model.weight.push_back(k == 0 || k == n ? 0.5 * dt : dt);
    model.timing.push_back(minimumJerk(t, model.duration));
    if (k == n) model.timing.back() = TimingSample{1.0, 0.0, 0.0};
    model.s.push_back(model.timing.back().s);
    model.path.push_back(path.sample(model.s.back()));
  }
  model.stencil.assign(n + 1, EffortModel::Stencil{});
  for (int k = 1; k < n; ++k) {
    const TimingSample& ts = model.timing[k];
    const double h1 = ts.s - model.timing[k - 1].s, h2 = model.timing[k + 1].s - ts.s;
    if (ts.s_dot != 0.0 && h1 > 0.0 && h2 > 0.0)
      model.stencil[k] = {true, ts.s_dot * ts.s_dot / (h1 * h2 * (h1 + h2)), h1, h2};
  }
  model.dynamics = chainDynamicsFromMjcf(arm, chain);
  if (!options.gravity) model.dynamics.gravity.setZero();
  return model;
}

EffortData::EffortData(const Chain& chain_, const EffortModel& model)
    : JointPathData(chain_, model),
      m(mj_copyModel(nullptr, model.arm.get())),
      sensitivity(chain_, model),
      dynamics(chain_) {
  if (!m) throw MujocoError("MuJoCo error: cannot copy the arm model");
  // Inverse dynamics of the free motion: no contacts, joint limits or equalities (the fingers
  // are held at rest); gravity as the options say.
  m->opt.disableflags |= mjDSBL_CONSTRAINT;
  if (!model.options.gravity) m->opt.disableflags |= mjDSBL_GRAVITY;
  d = makeData(m.get());
  const size_t N = model.t.size();
  const VecQ zero = VecQ::Zero(chain_.dof());
  qd.assign(N, zero);
  qdd.assign(N, zero);
  tau.assign(N, zero);
}

namespace {

/// E at T_og; with a `sensitivity`, the joint path's too.
bool effortAt(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og, const VecQ& q_start,
              JointPathSensitivity* sensitivity) {
  const int N = static_cast<int>(model.t.size());
  const int n = chain.dof();
  data.failed_step = -1;
  data.E = 0.0;
  data.grad_valid = false;  // a gradient belongs to the grasp evaluateEffortGradient was given
  data.grad.setZero();
  data.peak_torque = 0.0;
  // The object in the TCP body: T_body_obj = T_body_tcp T_tcp_obj, T_tcp_obj = T_og^-1.
  attachCarriedObject(model.arm.get(), data.m.get(), model.tcp_body, model.T_body_tcp * T_og.inverse(), model.object);
  // The joint path from q_start and its dq/ds.
  if (!followJointPath(chain, model, data, T_og, q_start, Seeding::kContinuation, sensitivity)) {
    data.failed_step = data.failed_sample;
    return false;
  }
  // qd = dq/ds s_dot; qdd = dq/ds s_ddot + d(dq/ds)/ds s_dot^2 (the model's stencil; s_dot = 0 at
  // both ends, where the term vanishes).
  for (int k = 0; k < N; ++k) {
    const TimingSample& ts = model.timing[k];
    data.qd[k] = data.dq_ds[k] * ts.s_dot;
    data.qdd[k] = data.dq_ds[k] * ts.s_ddot;
    const EffortModel::Stencil& st = model.stencil[k];
    if (st.used)
      data.qdd[k] += st.c * (st.h1 * st.h1 * data.dq_ds[k + 1] - st.h2 * st.h2 * data.dq_ds[k - 1] +
                             (st.h2 * st.h2 - st.h1 * st.h1) * data.dq_ds[k]);
  }
  // tau = mj_inverse at each grid point (fingers open and at rest), E by the trapezoid rule.
  mjModel* m = data.m.get();
  mjData* d = data.d.get();
  double E = 0.0, peak = 0.0;
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = d->qacc[i] = 0.0;
    for (int i = 0; i < n; ++i) {
      d->qpos[model.arm_qpos[i]] = data.q[k][i];
      d->qvel[model.arm_dof[i]] = data.qd[k][i];
      d->qacc[model.arm_dof[i]] = data.qdd[k][i];
    }
    mj_inverse(m, d);
    double e = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = d->qfrc_inverse[model.arm_dof[i]];
      data.tau[k][i] = t;
      e += jointWeight(model, i) * t * t;
      peak = std::max(peak, std::abs(t));
    }
    E += model.weight[k] * e;
  }
  if (!std::isfinite(E)) {
    data.feasible = false;
    data.failed_step = N - 1;
    return false;
  }
  data.E = E;
  data.peak_torque = peak;
  return true;
}

}  // namespace

bool evaluateEffort(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                    const VecQ& q_start) {
  return effortAt(chain, model, data, T_og, q_start, nullptr);
}

bool evaluateEffortGradient(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                            const VecQ& q_start) {
  JointPathSensitivity& sens = data.sensitivity;
  if (!effortAt(chain, model, data, T_og, q_start, &sens)) return false;
  const int N = static_cast<int>(model.t.size());
  const int n = chain.dof();
  // dE/dx = sum_k lambda_k^T d tau_k/dx, lambda_k = 2 w_k W tau_k, with d tau_k/dx through q_k,
  // qd_k = s_dot D_k, qdd_k = s_ddot D_k + the stencil on D_{k-1..k+1}, and the payload.
  DynamicsData& dyn = data.dynamics;
  const Pose T_last_obj = chain.T_last_tcp * T_og.inverse();
  dyn.payload = carriedInertia(model.object, T_last_obj);
  Vec6 grad = Vec6::Zero(), payload_force = Vec6::Zero();
  VecQ lambda(n);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < n; ++i) lambda[i] = 2.0 * model.weight[k] * jointWeight(model, i) * data.tau[k][i];
    rnea(chain, model.dynamics, dyn, data.q[k], data.qd[k], data.qdd[k]);
    rneaVectorJacobianProduct(chain, model.dynamics, dyn, lambda);
    const TimingSample& ts = model.timing[k];
    grad.noalias() += sens.Q[k].transpose() * dyn.vjp_q;
    grad.noalias() += sens.D[k].transpose() * (ts.s_dot * dyn.vjp_qd + ts.s_ddot * dyn.vjp_qdd);
    const EffortModel::Stencil& st = model.stencil[k];
    if (st.used) {
      const VecQ g = st.c * dyn.vjp_qdd;
      grad.noalias() += sens.D[k + 1].transpose() * (st.h1 * st.h1 * g);
      grad.noalias() -= sens.D[k - 1].transpose() * (st.h2 * st.h2 * g);
      grad.noalias() += sens.D[k].transpose() * ((st.h2 * st.h2 - st.h1 * st.h1) * g);
    }
    payload_force += dyn.vjp_payload;
  }
  // The grasp change x moves the TCP by the body twist G x, so the object, whose frame is T_og^-1
  // from the TCP, by -Ad(T_last_tcp) G x in the last body frame.
  const Mat6 G = graspPerturbationTwist(T_og);
  for (int j = 0; j < 6; ++j) grad[j] -= payload_force.dot(motionToParent(chain.T_last_tcp, G.col(j)));
  data.grad_valid = grad.allFinite();
  data.grad = data.grad_valid ? grad : Vec6::Zero();
  return data.grad_valid;
}

bool effortFiniteDifferenceGradient(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                                    const VecQ& q_start, double step, Vec6& grad) {
  bool valid = step > 0.0 && std::isfinite(step);
  for (int i = 0; i < 6 && valid; ++i) {
    Vec6 x = Vec6::Zero();
    x[i] = step;
    valid = evaluateEffort(chain, model, data, perturbGrasp(T_og, x), q_start);
    const double plus = data.E;
    valid = valid && evaluateEffort(chain, model, data, perturbGrasp(T_og, -x), q_start);
    grad[i] = (plus - data.E) / (2.0 * step);
  }
  return evaluateEffort(chain, model, data, T_og, q_start) && valid;
}

}  // namespace tov
