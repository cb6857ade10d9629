#include "sim/execution.hpp"

#include <cmath>
#include <optional>

#include "core/ik.hpp"
#include "core/timing_law.hpp"
#include "core/units.hpp"

namespace tov {

namespace {

/// Which finger pads touch the object geom in the current contact list.
std::array<bool, 2> padContacts(const Scene& scene, const mjData* d) {
  std::array<bool, 2> touching{false, false};
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    for (int k = 0; k < 2; ++k) {
      const int pad = scene.finger_pad_geom[k];
      if ((g1 == pad && g2 == scene.object_geom) || (g2 == pad && g1 == scene.object_geom)) touching[k] = true;
    }
  }
  return touching;
}

void setObjectPose(const Scene& scene, mjData* d, const Pose& T) {
  const Pose7 p = poseToArray(T);
  for (int i = 0; i < 7; ++i) d->qpos[scene.object_qpos + i] = p[i];
  for (int i = 0; i < 6; ++i) d->qvel[scene.object_dof + i] = 0.0;
}

VecQ armQd(const Scene& scene, const mjData* d) {
  VecQ qd(scene.chain.dof());
  for (int i = 0; i < scene.chain.dof(); ++i) qd[i] = d->qvel[scene.arm_dof[i]];
  return qd;
}

double angleDeg(const Mat3& R) { return so3Log(R).norm() * kDegPerRad; }

}  // namespace

ExecutionResult runExecution(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                             const Pose& T_og, const VecQ& seed_q, const ExecutionConfig& cfg,
                             const SlaveControllerConfig& controller_config, std::vector<TraceRow>* trace,
                             const StepObserver& observer, const TovData* evaluated, TrialProfile* profile) {
  const mjModel* m = scene.model.get();
  const Chain& chain = scene.chain;
  const int n = chain.dof();
  const double dt = m->opt.timestep;
  ExecutionResult result;

  // Refuse before any motion if the core finds the grasp's path infeasible.
  std::optional<TovData> own;
  if (!evaluated) {
    own.emplace(chain, tov_model);
    evaluateTov(chain, tov_model, *own, T_og, seed_q);
  }
  const TovData& tov = evaluated ? *evaluated : *own;
  if (!tov.feasible) {
    result.refused = true;
    result.reason = std::string(infeasibilityName(tov.reason)) + " at s = " + std::to_string(tov.failed_s);
    return result;
  }
  result.predicted_H = tov.H;
  result.predicted_mean_joint_speed = tov.joint_velocity_integral / cfg.duration;

  // Initial state: object at T_ro(0), fingers open, arm at the pre-grasp pose on the IK branch
  // of the evaluated path (or the state as it is, the gripper at the grasp).
  const Pose T_ro0 = path.sample(0.0).T_ro;
  ChainData cd(chain);
  const Pose T_grasp = T_ro0 * T_og;
  const Vec3 approach_w = T_grasp.linear().col(2);
  if (!cfg.start_from_current_state) {
    if (scene.home_key >= 0) mj_resetDataKeyframe(m, d, scene.home_key); else mj_resetData(m, d);
    setObjectPose(scene, d, T_ro0);
    Pose T_pre = T_grasp;
    T_pre.translation() -= cfg.approach_height * approach_w;
    if (!placeArm(scene, d, T_pre, tov.q[0])) {
      result.refused = true;
      result.reason = "pre-grasp pose unreachable";
      return result;
    }
    for (int k = 0; k < 2; ++k) d->qpos[scene.finger_qpos[k]] = 0.0;
  }
  mj_forward(m, d);

  SlaveController controller(scene, controller_config);
  controller.reset(d);

  const int approach_ticks =
      cfg.start_from_current_state ? 0 : static_cast<int>(std::lround(cfg.approach_height / cfg.approach_speed / dt));
  const int settle_ticks = static_cast<int>(std::lround(0.1 / dt));
  const int close_ticks = static_cast<int>(std::lround(cfg.close_time / dt));
  const int path_ticks = static_cast<int>(std::lround(cfg.duration / dt));
  const int hold_ticks = static_cast<int>(std::lround(cfg.hold_time / dt));
  const int total = approach_ticks + settle_ticks + close_ticks + path_ticks + hold_ticks;

  VecQ q_path = tov.q[0], qd_path = VecQ::Zero(n), qd_prev = VecQ::Zero(n);
  Pose T_go_start = Pose::Identity();
  bool was_both = false;
  std::vector<bool> near_limit(n, false);
  double tcp_error_sum = 0.0;
  const double margin = cfg.limit_margin_deg / kDegPerRad;
  const Vec6 approach_twist = (Vec6() << cfg.approach_speed * approach_w, Vec3::Zero()).finished();

  for (int k = 0; k < total; ++k) {
    const double t = k * dt;
    {
      PhaseTimer timer(profile, TrialPhase::kPhysics);
      mj_step1(m, d);
    }
    const int phase = k < approach_ticks ? 0 : k < approach_ticks + settle_ticks + close_ticks ? 1
                      : k < total - hold_ticks                                   ? 2
                                                                                 : 3;
    const int k_path = k - (approach_ticks + settle_ticks + close_ticks);
    TimingSample timing;
    Pose T_target = T_grasp;
    PhaseTimer ik_timer(profile, phase >= 2 ? TrialPhase::kExecutionIk : TrialPhase::kController);

    if (phase == 0) {
      controller.commandTwist(approach_twist, dt);
    } else if (phase == 1) {
      if (k == approach_ticks) {
        // Land exactly on the grasp pose's IK (removes resolved-rate integration drift).
        VecQ q_grasp = controller.referenceQ();
        solveIk(chain, cd, TaskSpace::spatial(), IkOptions{}, T_grasp, q_grasp);
        controller.commandJoints(q_grasp, VecQ::Zero(n), VecQ::Zero(n));
      }
      if (k >= approach_ticks + settle_ticks) controller.setGripper(+1);
    } else {
      timing = phase == 2 ? minimumJerk(k_path * dt, cfg.duration) : TimingSample{1.0, 0.0, 0.0};
      const PathSample ps = path.sample(timing.s);
      T_target = ps.T_ro * T_og;
      if (k_path == 0) {
        const auto pads = padContacts(scene, d);
        result.grasped = pads[0] && pads[1];
        T_go_start = sitePose(m, d, scene.tcp_site).inverse() * bodyPose(m, d, scene.object_body);
        q_path = controller.referenceQ();
        was_both = result.grasped;
      }
      solveIk(chain, cd, TaskSpace::spatial(), IkOptions{}, T_target, q_path);
      // qd = J^-1 u s_dot with u the gripper twist per unit s (gripper frame, eq. 10).
      const Vec3 v_o = ps.V_o.head<3>(), w_o = ps.V_o.tail<3>();
      Vec6 u;
      u.head<3>() = T_og.linear().transpose() * (v_o + w_o.cross(T_og.translation()));
      u.tail<3>() = T_og.linear().transpose() * w_o;
      const Mat6 J = cd.J;
      qd_path = J.partialPivLu().solve(u * timing.s_dot);
      const VecQ qdd_path = k_path == 0 ? VecQ::Zero(n) : VecQ((qd_path - qd_prev) / dt);
      qd_prev = qd_path;
      controller.commandJoints(q_path, qd_path, qdd_path);
    }
    ik_timer.stop();

    // Measurements at time t (kinematics and contacts of mj_step1).
    const Pose T_tcp = sitePose(m, d, scene.tcp_site);
    const Pose T_obj = bodyPose(m, d, scene.object_body);
    const VecQ qd_now = armQd(scene, d);
    const auto pads = padContacts(scene, d);
    const bool both = pads[0] && pads[1];
    double slip_p = 0.0, slip_a = 0.0, tcp_error = 0.0;
    if (phase >= 2) {
      const Pose delta = T_go_start.inverse() * (T_tcp.inverse() * T_obj);
      slip_p = delta.translation().norm();
      slip_a = angleDeg(delta.linear());
      result.max_slip_position = std::max(result.max_slip_position, slip_p);
      result.max_slip_angle_deg = std::max(result.max_slip_angle_deg, slip_a);
      if (was_both && !both) ++result.contact_loss_events;
      was_both = both;
      const VecQ q_now = armQ(scene, d);
      for (int i = 0; i < n; ++i) {
        const bool near = q_now[i] - chain.joints[i].lower < margin || chain.joints[i].upper - q_now[i] < margin;
        if (near && !near_limit[i]) ++result.joint_limit_events;
        near_limit[i] = near;
      }
    }
    if (phase == 2) {
      tcp_error = (T_tcp.translation() - T_target.translation()).norm();
      result.max_tcp_error = std::max(result.max_tcp_error, tcp_error);
      tcp_error_sum += tcp_error;
      const double speed = qd_now.norm();
      result.joint_speed_integral += speed * dt;
      result.peak_joint_speed = std::max(result.peak_joint_speed, qd_now.cwiseAbs().maxCoeff());
    }
    if (trace && cfg.trace_every > 0 && k % cfg.trace_every == 0) {
      PhaseTimer timer(profile, TrialPhase::kTrace);
      TraceRow row;
      row.t = t;
      row.phase = phase;
      row.s = timing.s;
      row.q = armQ(scene, d);
      row.qd = qd_now;
      row.tcp = poseToArray(T_tcp);
      row.tcp_target = poseToArray(T_target);
      row.object = poseToArray(T_obj);
      row.tcp_error = tcp_error;
      row.slip_position = slip_p;
      row.slip_angle_deg = slip_a;
      row.both_pads_in_contact = both;
      trace->push_back(row);
    }

    if (observer) observer(d, t);
    {
      PhaseTimer timer(profile, TrialPhase::kController);
      controller.applyControl(m, d);
    }
    {
      PhaseTimer timer(profile, TrialPhase::kPhysics);
      mj_step2(m, d);
    }
    if (profile) ++profile->physics_steps;
  }
  mj_forward(m, d);
  result.sim_time = total * dt;
  result.mean_joint_speed = result.joint_speed_integral / cfg.duration;
  result.mean_tcp_error = path_ticks > 0 ? tcp_error_sum / path_ticks : 0.0;
  const Pose T_end = path.sample(1.0).T_ro;
  const Pose T_obj = bodyPose(m, d, scene.object_body);
  result.final_position_error = (T_obj.translation() - T_end.translation()).norm();
  result.final_angle_error_deg = angleDeg(T_end.linear().transpose() * T_obj.linear());
  result.arrived = result.final_position_error < cfg.arrival_position_tolerance &&
                   result.final_angle_error_deg < cfg.arrival_angle_tolerance_deg;
  result.reason = !result.grasped ? "not grasped" : !result.arrived ? "object did not arrive" : "ok";
  return result;
}

}  // namespace tov
