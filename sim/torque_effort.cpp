#include "sim/torque_effort.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/tov.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {

namespace {

Mat3 quatToMat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(); }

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

EffortModel makeEffortModel(const mjModel* arm, const Chain& chain, const ObjectPath& path, const CarriedObject& object,
                            const EffortOptions& options, double execution_duration) {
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
  model.dynamics = chainDynamicsFromMjcf(arm, chain);
  if (!options.gravity) model.dynamics.gravity.setZero();
  model.object = object;
  model.continuation.max_joint_step = std::numeric_limits<double>::infinity();
  model.continuation.joint_limits = false;
  model.continuation.null_space_gain = options.null_space_gain;
  model.continuation.extrapolated_start = true;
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
  return model;
}

EffortData::EffortData(const Chain& chain_, const EffortModel& model)
    : JointPathData(chain_, model), sensitivity(chain_, model), dynamics(chain_, model.dynamics) {
  const size_t N = model.t.size();
  const VecQ zero = VecQ::Zero(chain_.dof());
  for (std::vector<VecQ>* v : {&qd, &qdd, &tau, &dE_dq, &dE_dqd, &dE_dqdd}) v->assign(N, zero);
}

namespace {

/// E at T_og, and with `gradient` dE/dx: the joint path (and its sensitivity), qd and qdd, then per
/// grid point tau by the chain's inverse dynamics, its term of E and of dE/dx.
bool effortAt(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og, const VecQ& q_start,
              bool gradient) {
  const int N = static_cast<int>(model.t.size());
  const int n = chain.dof();
  data.failed_step = -1;
  data.E = 0.0;
  data.grad_valid = false;
  data.grad.setZero();
  data.peak_torque = 0.0;
  JointPathSensitivity& sens = data.sensitivity;
  if (!followJointPath(chain, model, data, T_og, q_start, Seeding::kContinuation, gradient ? &sens : nullptr)) {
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
  // The object in the last body: T_last_obj = T_last_tcp T_tcp_obj, T_tcp_obj = T_og^-1.
  DynamicsData& dyn = data.dynamics;
  setPayload(model.dynamics, dyn, carriedInertia(model.object, chain.T_last_tcp * T_og.inverse()));
  // E by the trapezoid rule; dE/dx = sum_k lambda_k^T d tau_k/dx, lambda_k = 2 w_k W tau_k, through
  // q_k, qd_k = s_dot dq/ds_k, qdd_k = s_ddot dq/ds_k + the stencil on dq/ds_{k-1..k+1}, and the
  // payload.
  double E = 0.0, peak = 0.0;
  Vec6 payload_force = Vec6::Zero();
  VecQ lambda(n);
  for (int k = 0; k < N; ++k) {
    rnea(chain, model.dynamics, dyn, data.q[k], data.qd[k], data.qdd[k]);
    data.tau[k] = dyn.tau;
    double e = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = dyn.tau[i];
      e += jointWeight(model, i) * t * t;
      peak = std::max(peak, std::abs(t));
    }
    E += model.weight[k] * e;
    if (!gradient) continue;
    for (int i = 0; i < n; ++i) lambda[i] = 2.0 * model.weight[k] * jointWeight(model, i) * dyn.tau[i];
    rneaVectorJacobianProduct(chain, model.dynamics, dyn, lambda);
    data.dE_dq[k] = dyn.vjp_q;
    data.dE_dqd[k] = dyn.vjp_qd;
    data.dE_dqdd[k] = dyn.vjp_qdd;
    payload_force += dyn.vjp_payload;
  }
  if (!std::isfinite(E)) {
    data.feasible = false;
    data.failed_step = N - 1;
    return false;
  }
  data.E = E;
  data.peak_torque = peak;
  if (!gradient) return true;
  // Through the joint path: E's derivative in dq/ds_k collects qd_k's, qdd_k's and the stencils'
  // of the neighbours k-1 and k+1.
  Vec6 grad = Vec6::Zero();
  VecQ dE_ddqds(n);
  for (int k = 0; k < N; ++k) {
    const TimingSample& ts = model.timing[k];
    dE_ddqds = ts.s_dot * data.dE_dqd[k] + ts.s_ddot * data.dE_dqdd[k];
    const EffortModel::Stencil& st = model.stencil[k];
    if (st.used) dE_ddqds += st.c * (st.h2 * st.h2 - st.h1 * st.h1) * data.dE_dqdd[k];
    if (k > 0 && model.stencil[k - 1].used) {
      const EffortModel::Stencil& prev = model.stencil[k - 1];
      dE_ddqds += prev.c * prev.h1 * prev.h1 * data.dE_dqdd[k - 1];
    }
    if (k + 1 < N && model.stencil[k + 1].used) {
      const EffortModel::Stencil& next = model.stencil[k + 1];
      dE_ddqds -= next.c * next.h2 * next.h2 * data.dE_dqdd[k + 1];
    }
    grad += sensitivityTransposeProduct(model, sens, data.resolution, T_og, k, data.dE_dq[k], dE_ddqds);
  }
  // The grasp change x moves the TCP by the body twist G x, so the object, whose frame is T_og^-1
  // from the TCP, by -Ad(T_last_tcp) G x in the last body frame.
  const Mat6 G = graspPerturbationTwist(T_og);
  for (int j = 0; j < 6; ++j) grad[j] -= payload_force.dot(motionToParent(chain.T_last_tcp, G.col(j)));
  data.grad_valid = grad.allFinite();
  data.grad = data.grad_valid ? grad : Vec6::Zero();
  return true;
}

}  // namespace

bool evaluateEffort(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                    const VecQ& q_start) {
  return effortAt(chain, model, data, T_og, q_start, false);
}

bool evaluateEffortGradient(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                            const VecQ& q_start) {
  return effortAt(chain, model, data, T_og, q_start, true) && data.grad_valid;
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
