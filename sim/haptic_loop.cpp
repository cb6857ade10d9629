#include "sim/haptic_loop.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tov {

HapticLoop::HapticLoop(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model, Operator& op,
                       const HapticLoopConfig& config, const SlaveControllerConfig& controller_config,
                       const GraspAdmissibility* admissibility, const std::vector<CueTerm>& objective)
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
      cue_every_(config.cue_rate > 0.0 ? std::max(1L, std::lround(config.rate / config.cue_rate)) : 1) {
  if (admissibility) {
    admissibility_ = *admissibility;
    has_admissibility_ = true;
  } else if (config.cue_law.law != CueLaw::kRaw) {
    throw std::invalid_argument(std::string("haptic loop: cue law '") + cueLawName(config.cue_law.law) +
                                "' needs the grasp admissibility problem");
  }
  if (objective.empty()) throw std::invalid_argument("haptic loop: the cue objective has no term");
  terms_.resize(objective.size());
  for (std::size_t i = 0; i < objective.size(); ++i) {
    Term& t = terms_[i];
    t.term = objective[i];
    if (!t.term.cost) continue;
    if (config.cues) t.data = t.term.cost->makeData();
    if (t.term.rate > 0.0) t.every = std::max(1L, std::lround(config.rate / t.term.rate));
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
  // The cue follows its objective's weighted gradients plus the (optional) joint-limit penalty of
  // soft limits, which the other costs' IK does not know; the sum is held until the next evaluation.
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Vec6 g = terms_[i].term.weight * termGradient(i);
    cue_grad_ = i == 0 ? g : Vec6(cue_grad_ + g);
  }
  cue_grad_ += tov_model_.options.joint_limit_weight * tov_.limit_grad;
  formCue();
}

const Vec6& HapticLoop::termGradient(std::size_t i) const {
  assert(i < terms_.size());
  const Term& t = terms_[i];
  return t.term.cost ? t.grad : tov_.grad;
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
  // The cue needs every term's gradient: H's where the TOV is feasible, another cost's where its
  // last evaluation that formed one did (held since).
  if (!cfg_.cues) return false;
  for (const Term& t : terms_)
    if (t.term.cost ? !t.valid : !tov_.feasible) return false;
  return true;
}

void HapticLoop::updateCueCosts() {
  for (Term& t : terms_) {
    if (!t.term.cost || (t.last >= 0 && k_ - t.last < t.every)) continue;
    t.term.cost->evaluate(*t.data, T_og_, q_, CostOrder::kGradient);
    // Where the gradient cannot be formed (a perturbed grasp beyond the IK), the last one is held.
    if (t.data->feasible && t.data->grad_valid) {
      t.grad = t.data->grad;
      t.valid = true;
    }
    t.last = k_;
  }
}

void HapticLoop::tick() {
  if (slave_moved_) readSlave();
  if (cfg_.cues && !tov_current_ && (!evaluated_once_ || k_ - last_evaluation_ >= cue_every_)) {
    {
      PhaseTimer timer(profile_, TrialPhase::kCueCosts);
      updateCueCosts();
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

  rendered_cue_ = cue_;
  rendered_cue_.wrench = shaped(time());
  if (cfg_.device.torque_channels == 0 && !clutched_) {
    const double dropped = cue_.wrench.tail<3>().norm();
    if (dropped > 0.0) ++dropped_torque_ticks_;
    dropped_torque_peak_ = std::max(dropped_torque_peak_, dropped);
  }
  if (source_) {
    // A real master: its handle moves under the person's hand and the cue; the loop only reads it.
    PhaseTimer timer(profile_, TrialPhase::kController);
    source_->exchange(time(), rendered_cue_, master_);
    if (master_.silent) ramp_start_ = time();
    controller_.accumulateTwist(slaveTwist(), dt_);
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
  in.cue = &rendered_cue_;  // what the handle renders, as a person feels it
  in.T_og = T_og_;
  in.R_mo = T_ro0_.linear();
  Vec6 hand;
  {
    PhaseTimer timer(profile_, TrialPhase::kOperator);
    hand = op_.handWrench(in);
  }
  {
    PhaseTimer timer(profile_, TrialPhase::kController);
    stepMasterDevice(cfg_.device, dt_, rendered_cue_.wrench + hand, master_);
    controller_.accumulateTwist(slaveTwist(), dt_);
  }
}

Vec6 HapticLoop::slaveTwist() const {
  return clutched_ ? Vec6::Zero() : cfg_.device.coupling.slaveTwist(master_.twist);
}

Vec6 HapticLoop::shaped(double t) const {
  if (clutched_) return Vec6::Zero();
  Vec6 w = cue_.wrench;
  if (cfg_.ramp_in > 0.0 && t - ramp_start_ < cfg_.ramp_in) w *= std::max(0.0, t - ramp_start_) / cfg_.ramp_in;
  if (cfg_.device.force_channels == 0) w.head<3>().setZero();
  if (cfg_.device.torque_channels == 0) w.tail<3>().setZero();
  return w;
}

void HapticLoop::setClutch(bool engaged) {
  if (engaged && !clutched_ && !source_) master_ = MasterDeviceState();  // the simulated handle to its centre
  if (!engaged && clutched_) ramp_start_ = time();                       // the cue comes back gently
  clutched_ = engaged;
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
      controller_.resolveTwist();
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
  row.cue = shaped(time() - dt_);  // the last tick's, of the cue at the traced state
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
