#include "sim/haptic_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tov {

HapticLoop::HapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model, Operator& op,
                       const HapticLoopConfig& config, const SlaveControllerConfig& controller_config,
                       const GraspAdmissibility* admissibility, const EffortModel* effort)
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
      ticks_per_step_(std::max(1, static_cast<int>(std::lround(scene.model->opt.timestep * config.rate)))),
      cue_every_(config.cue_rate > 0.0 ? std::max(1L, std::lround(config.rate / config.cue_rate)) : 1),
      effort_every_(std::max(1L, std::lround(config.rate / config.cue_objective.effort_rate))) {
  if (admissibility) {
    admissibility_ = *admissibility;
    has_admissibility_ = true;
  } else if (config.cue_law.law != CueLaw::kRaw) {
    throw std::invalid_argument(std::string("haptic loop: cue law '") + cueLawName(config.cue_law.law) +
                                "' needs the grasp admissibility problem");
  }
  if (config.cues && config.cue_objective.usesEffort()) {
    if (!effort)
      throw std::invalid_argument(std::string("haptic loop: cue objective '") +
                                  cueObjectiveName(config.cue_objective.objective) + "' needs the torque effort model");
    effort_model_ = effort;
    effort_.emplace(scene.chain, *effort);
  }
  mj_forward(scene.model.get(), d);
  controller_.reset(d);
}

void HapticLoop::readSlave() {
  q_ = armQ(scene_, d_);
  forwardKinematics(scene_.chain, cd_, q_);
  T_og_ = T_ro0_.inverse() * cd_.T_w_tcp;
  slave_moved_ = false;
  tov_current_ = false;
  cue_formed_ = false;
}

void HapticLoop::evaluateCueTov() {
  evaluateTov(scene_.chain, tov_model_, tov_, T_og_, q_, evaluated_once_ ? Seeding::kWarm : Seeding::kContinuation);
  tov_current_ = evaluated_once_ = true;
  last_evaluation_ = k_;
  if (profile_) ++profile_->cue_evaluations;
  // The cue follows its objective (H and/or the effort) plus the (optional) joint-limit penalty of
  // soft limits, which E's own IK does not know; the gradient is held until the next evaluation.
  cue_grad_ = objectiveGradient(cfg_.cue_objective, tov_.grad, grad_E_) +
              tov_model_.options.joint_limit_weight * tov_.limit_grad;
  formCue();
}

void HapticLoop::formCue() {
  // The master frame is parallel to the world frame: R_mo = R_ro(0).
  cue_ = Cue();
  if (cueActive())
    cue_ = lawCue(cfg_.cue_law, has_admissibility_ ? &admissibility_ : nullptr, T_og_, cue_grad_, T_ro0_.linear(),
                  cfg_.gains, cfg_.device);
  cue_formed_ = true;
}

bool HapticLoop::cueActive() const {
  // The cue needs its objective's gradient: H's where the TOV is feasible, E's where the IK
  // followed the path from every perturbed grasp (held from the last evaluation that did).
  if (!cfg_.cues) return false;
  const CueObjective o = cfg_.cue_objective.objective;
  return (o == CueObjective::kEffort || tov_.feasible) && (o == CueObjective::kTov || effort_valid_);
}

void HapticLoop::updateCueEffort() {
  evaluateEffortGradient(scene_.chain, *effort_model_, *effort_, T_og_, q_, effort_model_->options.gradient_step);
  // Where a perturbed grasp is beyond the IK, the last valid gradient is held.
  if (effort_->feasible && effort_->grad_valid) {
    grad_E_ = effort_->grad;
    effort_valid_ = true;
  }
  last_effort_ = k_;
}

void HapticLoop::tick() {
  if (slave_moved_) readSlave();
  if (cfg_.cues && !tov_current_ && (!evaluated_once_ || k_ - last_evaluation_ >= cue_every_)) {
    if (effort_ && (last_effort_ < 0 || k_ - last_effort_ >= effort_every_)) {
      PhaseTimer timer(profile_, TrialPhase::kCueEffort);
      updateCueEffort();
    }
    PhaseTimer timer(profile_, TrialPhase::kCueTov);
    evaluateCueTov();
  }
  // The admissible and barrier laws depend on the grasp itself: between evaluations they are formed
  // anew from the held gradient at every slave step, so that the set's edge is felt where it is
  // (the raw cue is the gradient's alone).
  if (cfg_.cues && !cue_formed_ && cfg_.cue_law.law != CueLaw::kRaw) formCue();
  if (cueActive()) {
    ++cue_ticks_;
    if (cue_.force_saturated || cue_.torque_saturated) ++saturated_ticks_;
  }

  if (source_) {
    // A real master: its handle moves under the person's hand and the cue; the loop only reads it.
    PhaseTimer timer(profile_, TrialPhase::kController);
    source_->exchange(time(), cue_, master_);
    controller_.commandTwist(cfg_.coupling.slaveTwist(master_.twist), dt_);
  } else {
    simulateMaster();
  }
  stepSlave();
}

void HapticLoop::simulateMaster() {
  OperatorInput in;
  in.t = time();
  in.dt = dt_;
  in.master = &master_;
  in.cue = &cue_;
  in.T_og = T_og_;
  in.R_mo = T_ro0_.linear();
  Vec6 hand;
  {
    PhaseTimer timer(profile_, TrialPhase::kOperator);
    hand = op_.handWrench(in);
  }
  {
    PhaseTimer timer(profile_, TrialPhase::kController);
    stepMasterDevice(cfg_.device, dt_, cue_.wrench + hand, master_);
    controller_.commandTwist(cfg_.coupling.slaveTwist(master_.twist), dt_);
  }
}

void HapticLoop::stepSlave() {
  ++k_;
  if (k_ % ticks_per_step_ == 0) {
    const mjModel* m = scene_.model.get();
    {
      PhaseTimer timer(profile_, TrialPhase::kPhysics);
      mj_step1(m, d_);
    }
    {
      PhaseTimer timer(profile_, TrialPhase::kController);
      controller_.applyControl(m, d_);
    }
    {
      PhaseTimer timer(profile_, TrialPhase::kPhysics);
      mj_step2(m, d_);
    }
    if (profile_) ++profile_->physics_steps;
    slave_moved_ = true;
  }
}

HapticTraceRow HapticLoop::traceRow() {
  PhaseTimer timer(profile_, TrialPhase::kTrace);
  if (!tov_current_) evaluateCueTov();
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

}  // namespace tov
