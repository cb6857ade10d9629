#include "sim/force_cost.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "core/small_lu.hpp"

namespace tov {

namespace {

/// The CoM's world velocity per unit s, dp_c/ds = R_ro (v_o + w_o x c_o), and the object-frame
/// angular velocity per unit s, w_o, at s.
void comVelocity(const ObjectPath& path, double s, const Vec3& com, Vec3& v_c, Vec3& w_o) {
  const PathSample p = path.sample(s);
  w_o = p.V_o.tail<3>();
  v_c = p.T_ro.linear() * (p.V_o.head<3>() + w_o.cross(com));
}

/// d/ds of dp_c/ds (world) and of w_o (object frame) at s by the three-point one-sided formula
/// toward larger s (toward smaller s within 2 h of s = 1), step h: second order, and at a
/// piecewise path's knot it takes the segment that starts there, as the path's twist does.
void comAcceleration(const ObjectPath& path, double s, const Vec3& com, Vec3& a_c, Vec3& alpha_o) {
  constexpr double h = 1e-4;
  const double step = s + 2.0 * h <= 1.0 ? h : -h;
  Vec3 v[3], w[3];
  for (int k = 0; k < 3; ++k) comVelocity(path, s + k * step, com, v[k], w[k]);
  a_c = (-3.0 * v[0] + 4.0 * v[1] - v[2]) / (2.0 * step);
  alpha_o = (-3.0 * w[0] + 4.0 * w[1] - w[2]) / (2.0 * step);
}

}  // namespace

ForceModel makeForceModel(const GraspCostContext& c) {
  if (!c.object)
    throw std::invalid_argument(
        "the force manipulability cost needs an 'execution' section (the scene and the object's inertial)");
  if (!c.arm) throw std::invalid_argument("the force manipulability cost needs the arm model (its gravity)");
  if (!(c.execution_duration > 0.0))
    throw std::invalid_argument("the force manipulability cost needs a positive execution duration");
  if (c.chain.dof() != 6 || !c.tov.options.task.isSpatial())
    throw std::invalid_argument("the force manipulability cost is defined for square arms (6 joints, spatial task)");
  const CarriedObject& obj = *c.object;
  ForceModel m;
  m.tov = c.tov;
  m.tov.options.gradient = GradientMethod::kNone;
  m.tov.options.report_min_singular_value = false;
  m.duration = c.execution_duration;
  const Vec3 g(c.arm->opt.gravity[0], c.arm->opt.gravity[1], c.arm->opt.gravity[2]);  // world frame
  const Mat3 I_c = obj.R_principal * obj.inertia.asDiagonal() * obj.R_principal.transpose();
  const double sd = 1.0 / m.duration;  // s_dot, uniform traversal (s_ddot = 0)
  for (size_t i = 0; i < m.tov.s.size(); ++i) {
    const double s = m.tov.s[i];
    const PathSample& p = m.tov.path[i];
    Vec3 a_c, alpha;
    comAcceleration(c.path, s, obj.com, a_c, alpha);
    const Vec3 omega = p.V_o.tail<3>() * sd;                                        // rad/s, object frame
    alpha *= sd * sd;                                                               // rad/s^2, object frame
    const Vec3 f = obj.mass * (p.T_ro.linear().transpose() * (a_c * sd * sd - g));  // N, object frame
    const Vec3 tau_c = I_c * alpha + omega.cross(I_c * omega);                      // N m about the CoM
    if (!(f.norm() + tau_c.norm() > 0.0))
      throw std::invalid_argument("the force manipulability cost: the object's wrench vanishes at s = " +
                                  std::to_string(s));
    m.force.push_back(f);
    m.moment.push_back(tau_c + obj.com.cross(f));
  }
  return m;
}

ForceCostData::ForceCostData(const Chain& chain, const ForceModel& model)
    : tov(chain, model.tov),
      h(model.tov.s.size(), 0.0),
      dh(model.tov.s.size(), Vec6::Zero()),
      wrench_g(model.tov.s.size(), Vec6::Zero()),
      chain(chain) {}

void ForceCost::evaluate(GraspCostData& data, const Pose& T_og, const VecQ& q_start, CostOrder order,
                         Seeding seeding) const {
  ForceCostData& f = static_cast<ForceCostData&>(data);
  TovData& t = f.tov;
  evaluateTov(chain_, model_.tov, t, T_og, q_start, seeding);
  data.feasible = t.feasible;
  data.value = 0.0;
  data.grad.setZero();
  data.grad_valid = t.feasible && order == CostOrder::kGradient;
  if (!t.feasible) return;
  const bool gradient = data.grad_valid;
  const Mat3 R_og = T_og.linear();
  const Mat3 R_go = R_og.transpose();
  const Vec3 t_og = T_og.translation();
  SmallLu<6> lu(6);
  for (size_t i = 0; i < model_.tov.s.size(); ++i) {
    const Vec3& f_o = model_.force[i];
    const Vec3 v_o = model_.moment[i] - t_og.cross(f_o);  // moment about the TCP, object frame
    Vec6 w;
    w.head<3>() = R_go * f_o;
    w.tail<3>() = R_go * v_o;
    f.wrench_g[i] = w;
    const double n = w.norm();
    const Vec6 d = w / n;
    const Mat6 J = t.J_task[i];
    const Vec6 p = J.transpose() * d;
    const double h = p.squaredNorm();
    f.h[i] = h;
    data.value += model_.tov.weight[i] * h;
    if (!gradient) continue;
    // Through d (q fixed): dh/dw = 2 (J p - h d) / |w|; dw/dx = [[0, R_go [f_o]x],
    // [R_go [f_o]x, R_go [v_o]x]] (rows f, tau; columns dt, dtheta).
    const Vec6 dh_dw = 2.0 * (J * p - h * d) / n;
    const Mat3 Rf = R_go * skew(f_o);
    const Vec3 a = dh_dw.head<3>(), b = dh_dw.tail<3>();
    Vec6 dh;
    dh.head<3>() = Rf.transpose() * b;
    dh.tail<3>() = Rf.transpose() * a + (R_go * skew(v_o)).transpose() * b;
    // Through q: dh = 2 d^T M(p) dq, dq = J^-1 G dx, G = blockdiag(R_go, R_go).
    f.chain.J = J;
    computeJacobianContraction(chain_, f.chain, p);
    const Vec6 r = 2.0 * (f.chain.M.transpose() * d);
    lu.compute(J, 0.0);
    const Vec6 z = lu.solveTranspose(r);
    dh.head<3>() += R_og * z.head<3>();
    dh.tail<3>() += R_og * z.tail<3>();
    f.dh[i] = dh;
    data.grad += model_.tov.weight[i] * dh;
  }
}

std::unique_ptr<GraspCost> makeForceCost(const GraspCostContext& context) {
  return std::make_unique<ForceCost>(context.chain, makeForceModel(context));
}

}  // namespace tov
