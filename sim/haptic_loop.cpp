#include "sim/haptic_loop.hpp"

#include <algorithm>
#include <cmath>

namespace tov {

HapticLoop::HapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                       Operator& op, const HapticLoopConfig& config, const SlaveControllerConfig& controller_config)
    : scene_(scene),
      d_(d),
      tov_model_(tov_model),
      op_(op),
      cfg_(config),
      controller_(scene, controller_config),
      cd_(scene.chain),
      tov_(scene.chain, tov_model),
      T_ro0_(path.sample(0.0).T_ro),
      q_(scene.chain.dof()),
      dt_(1.0 / config.rate),
      ticks_per_step_(std::max(1, static_cast<int>(std::lround(scene.model->opt.timestep * config.rate)))) {
  mj_forward(scene.model.get(), d);
  controller_.reset(d);
}

void HapticLoop::tick() {
  const Chain& chain = scene_.chain;
  // The slave's current configuration and the grasp it implies.
  q_ = armQ(scene_, d_);
  forwardKinematics(chain, cd_, q_);
  T_og_ = T_ro0_.inverse() * cd_.T_w_tcp;
  evaluateTov(chain, tov_model_, tov_, T_og_, q_, k_ > 0 ? Seeding::kWarm : Seeding::kContinuation);
  cue_ = Cue();
  // The master frame is parallel to the world frame: R_mo = R_ro(0).
  // The cue follows H plus the (optional) joint-limit penalty.
  if (cfg_.cues && tov_.feasible) {
    const Vec6 grad = tov_.grad + tov_model_.options.joint_limit_weight * tov_.limit_grad;
    cue_ = tovCue(grad, T_ro0_.linear(), cfg_.gains, cfg_.device);
    ++cue_ticks_;
    if (cue_.force_saturated || cue_.torque_saturated) ++saturated_ticks_;
  }

  OperatorInput in;
  in.t = time();
  in.dt = dt_;
  in.master = &master_;
  in.cue = &cue_;
  in.T_og = T_og_;
  in.R_mo = T_ro0_.linear();
  const Vec6 hand = op_.handWrench(in);
  stepMasterDevice(cfg_.device, dt_, cue_.wrench + hand, master_);
  controller_.commandTwist(cfg_.coupling.slaveTwist(master_.twist), dt_);

  ++k_;
  if (k_ % ticks_per_step_ == 0) {
    const mjModel* m = scene_.model.get();
    mj_step1(m, d_);
    controller_.applyControl(m, d_);
    mj_step2(m, d_);
  }
}

HapticTraceRow HapticLoop::traceRow() const {
  HapticTraceRow row;
  row.t = time();
  row.master = poseToArray(master_.T_mh);
  row.master_twist = master_.twist;
  row.tcp = poseToArray(cd_.T_w_tcp);
  row.grasp = poseToArray(T_og_);
  row.grad = tov_.grad;
  row.cue = cue_.wrench;
  row.saturated = cue_.force_saturated || cue_.torque_saturated;
  row.feasible = tov_.feasible;
  row.H = tov_.H;
  row.joint_velocity_integral = tov_.joint_velocity_integral;
  row.limit_penalty = tov_.limit_penalty;
  const OperatorState st = op_.state();
  row.operator_phase = st.phase;
  row.target = poseToArray(st.T_og_target);
  return row;
}

HapticLoopResult runHapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                               Operator& op, const HapticLoopConfig& cfg,
                               const SlaveControllerConfig& controller_config) {
  HapticLoop loop(scene, d, path, tov_model, op, cfg, controller_config);
  HapticLoopResult result;
  const long ticks = std::lround(cfg.duration * cfg.rate);
  for (long k = 0; k < ticks; ++k) {
    loop.tick();
    if (!loop.tov().feasible) ++result.infeasible_ticks;
    if (cfg.trace_every > 0 && k % cfg.trace_every == 0) result.trace.push_back(loop.traceRow());
  }
  mj_forward(scene.model.get(), d);
  const VecQ q = armQ(scene, d);
  ChainData cd(scene.chain);
  forwardKinematics(scene.chain, cd, q);
  result.T_og_final = path.sample(0.0).T_ro.inverse() * cd.T_w_tcp;
  return result;
}

}  // namespace tov
