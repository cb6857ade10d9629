#include "sim/haptic_loop.hpp"

#include <cmath>

namespace tov {

HapticLoopResult runHapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                               Operator& op, const HapticLoopConfig& cfg,
                               const SlaveControllerConfig& controller_config) {
  const mjModel* m = scene.model.get();
  const Chain& chain = scene.chain;
  const double dt = 1.0 / cfg.rate;
  const int ticks_per_step = std::max(1, static_cast<int>(std::lround(m->opt.timestep / dt)));
  const int ticks = static_cast<int>(std::lround(cfg.duration / dt));
  const Pose T_ro0 = path.sample(0.0).T_ro;
  const Mat3 R_mo = T_ro0.linear();  // master frame parallel to the world frame

  HapticLoopResult result;
  SlaveController controller(scene, controller_config);
  mj_forward(m, d);
  controller.reset(d);
  ChainData cd(chain);
  TovData tov(chain, tov_model);
  MasterDeviceState master;
  VecQ q(chain.dof());
  bool have_previous = false;

  for (int k = 0; k < ticks; ++k) {
    // The slave's current configuration and the grasp it implies.
    for (int i = 0; i < chain.dof(); ++i) q[i] = d->qpos[scene.arm_qpos[i]];
    forwardKinematics(chain, cd, q);
    const Pose T_og = T_ro0.inverse() * cd.T_w_tcp;
    evaluateTov(chain, tov_model, tov, T_og, q, have_previous ? Seeding::kWarm : Seeding::kContinuation);
    have_previous = true;
    Cue cue;
    if (!tov.feasible) ++result.infeasible_ticks;
    if (cfg.cues && tov.feasible) cue = tovCue(tov.grad, R_mo, cfg.gains, cfg.device);

    OperatorInput in;
    in.t = k * dt;
    in.master = &master;
    in.cue = &cue;
    in.T_og = T_og;
    const Vec6 hand = op.handWrench(in);
    stepMasterDevice(cfg.device, dt, cue.wrench + hand, master);
    controller.commandTwist(cfg.coupling.slaveTwist(master.twist), dt);

    if (cfg.trace_every > 0 && k % cfg.trace_every == 0) {
      HapticTraceRow row;
      row.t = in.t;
      row.master = poseToArray(master.T_mh);
      row.master_twist = master.twist;
      row.tcp = poseToArray(cd.T_w_tcp);
      row.grasp = poseToArray(T_og);
      row.grad = tov.grad;
      row.cue = cue.wrench;
      row.saturated = cue.force_saturated || cue.torque_saturated;
      row.feasible = tov.feasible;
      row.H = tov.H;
      row.joint_velocity_integral = tov.joint_velocity_integral;
      result.trace.push_back(row);
    }
    if ((k + 1) % ticks_per_step == 0) {
      mj_step1(m, d);
      controller.applyControl(m, d);
      mj_step2(m, d);
    }
  }
  mj_forward(m, d);
  for (int i = 0; i < chain.dof(); ++i) q[i] = d->qpos[scene.arm_qpos[i]];
  forwardKinematics(chain, cd, q);
  result.T_og_final = T_ro0.inverse() * cd.T_w_tcp;
  return result;
}

}  // namespace tov
