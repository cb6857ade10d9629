#include "sim/haptic_trial_system.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace tov {

namespace {

/// Step 1 (docs/design.md section 4): resets `d` to the trial's start; false, with result.reason, if the
/// start grasp is out of reach.
bool startHapticTrial(const HapticTrialSetup& ex, mjData* d, HapticTrialResult& result) {
  const HapticScenario& h = ex.haptic;
  const Scene& scene = ex.scene;
  const mjModel* m = scene.model.get();
  const Pose T_ro0 = ex.path.sample(0.0).T_ro;

  // Start: home keyframe (gripper above the object), object at T_ro(0); or holding start_grasp.
  if (scene.home_key >= 0)
    mj_resetDataKeyframe(m, d, scene.home_key);
  else
    mj_resetData(m, d);
  const Pose7 p = poseToArray(T_ro0);
  for (int i = 0; i < 7; ++i) d->qpos[scene.object_qpos + i] = p[i];
  for (int k = 0; k < 2; ++k) d->qpos[scene.finger_qpos[k]] = 0.0;
  if (h.start_grasp && !placeArm(scene, d, T_ro0 * poseFromArray(*h.start_grasp), ex.seed_q)) {
    result.reason = "start grasp unreachable";
    return false;
  }
  mj_forward(m, d);
  return true;
}

/// Step 2's end: whether the operator closed, the approach time, the cue counts and (with traces
/// on) the trace row of the state at closing.
void endHapticApproach(HapticLoop& loop, bool closed, HapticTrialResult& result) {
  result.operator_closed = closed;
  result.approach_time = loop.time();
  result.cue_ticks = loop.cueTicks();
  result.saturated_ticks = loop.saturatedTicks();
  if (loop.config().trace_every > 0) result.trace.push_back(loop.traceRow());  // the state at closing
}

/// Step 3: the chosen grasp as the arm holds it now (result.T_og, admissibility, H, costs, reason),
/// leaving its TOV in `tov` (a data of setup.model) and the arm's configuration in `q`.
void scoreHapticGrasp(const HapticTrialSetup& ex, mjData* d, HapticTrialResult& result, TovData& tov, VecQ& q) {
  const Scene& scene = ex.scene;
  const mjModel* m = scene.model.get();
  const Pose T_ro0 = ex.path.sample(0.0).T_ro;
  // The chosen grasp, as the arm really holds it now.
  mj_forward(m, d);
  q = armQ(scene, d);
  ChainData cd(scene.chain);
  forwardKinematics(scene.chain, cd, q);
  result.T_og = T_ro0.inverse() * cd.T_w_tcp;
  result.admissibility = checkGrasp(ex.admissibility, result.T_og);
  evaluateTov(scene.chain, ex.model, tov, result.T_og, q);
  result.feasible = tov.feasible;
  result.reason =
      tov.feasible ? "ok" : std::string(infeasibilityName(tov.reason)) + " at s = " + std::to_string(tov.failed_s);
  if (tov.feasible) result.tov = tovScore(tov);
  for (const NamedCost& c : ex.costs) {
    const std::unique_ptr<GraspCostData> data = c.cost->makeData();
    c.cost->evaluate(*data, result.T_og, q, CostOrder::kValue);
    result.costs.push_back(CostValue{c.kind, data->feasible, data->feasible ? data->value : 0.0});
  }
  if (!result.admissibility.admissible())
    result.reason = std::string("inadmissible grasp: ") + graspFaultName(result.admissibility.fault);
}

/// Step 4: closes the gripper and executes the post-grasp path from the current state (tov, q: from
/// scoreHapticGrasp). Sets result.execution, executed, reason.
void executeHapticGrasp(const HapticTrialSetup& ex, mjData* d, HapticTrialResult& result, TovData& tov, const VecQ& q,
                        const HapticObserver& observer, TrialProfile* profile) {
  // Close and execute the post-grasp path from where the operator left the gripper.
  ExecutionConfig exec_cfg = ex.execution;
  exec_cfg.start_from_current_state = true;
  const double t0 = result.approach_time;
  const Cue no_cue;
  result.execution = runExecution(
      ex.scene, d, ex.path, ex.model, result.T_og, q, exec_cfg, ex.controller, &result.execution_trace,
      observer ? StepObserver([&](const mjData* dd, double t) { observer(dd, t0 + t, no_cue); }) : StepObserver(), &tov,
      profile);
  result.executed = !result.execution.refused;
  if (result.executed) result.reason = result.execution.reason;
}

HapticLoopConfig trialLoop(const HapticTrialSetup& setup, CueCondition condition, const HapticTrialOptions& options) {
  HapticLoopConfig loop = conditionLoop(setup.haptic.loop, condition);
  if (options.max_approach_time > 0.0) loop.duration = options.max_approach_time;
  loop.ramp_in = options.ramp_in;
  return loop;
}

}  // namespace

template <typename F>
void HapticTrial::guarded(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    error_ = std::current_exception();
    result_ = failedTrial(result_.condition, e.what());
    phase_ = HapticPhase::kDone;
  }
}

HapticTrial::HapticTrial(const HapticTrialSetup& setup, mjData* d, const TovModel& cue_model, Operator& op,
                         CueCondition condition, HapticTrialOptions options)
    : setup_(setup),
      d_(d),
      cue_model_(cue_model),
      op_(op),
      options_(std::move(options)),
      loop_cfg_(trialLoop(setup, condition, options_)),
      approach_ticks_(std::lround(loop_cfg_.duration * loop_cfg_.rate)) {
  result_.condition = condition;
  guarded([this] { start(); });
}

void HapticTrial::start() {
  phase_ = HapticPhase::kWaiting;
  if (!startHapticTrial(setup_, d_, result_)) return finish(TrialOutcome::kStartUnreachable);
  loop_.emplace(setup_.scene, d_, setup_.path, cue_model_, op_, loop_cfg_, setup_.controller, &setup_.admissibility,
                cueTerms(setup_, loop_cfg_.cue_objective));
  loop_->setProfile(options_.profile);
  loop_->setMasterSource(options_.master);
}

void HapticTrial::setClutch(bool engaged) {
  if (phase_ == HapticPhase::kApproach) loop_->setClutch(engaged);
}

void HapticTrial::begin() {
  if (phase_ != HapticPhase::kWaiting) return;
  guarded([this] {
    // Room for every row of the longest approach: none allocates in a real-time loop.
    const int every = loop_cfg_.trace_every;
    if (every > 0) result_.trace.reserve(static_cast<std::size_t>(loop_cfg_.duration * loop_cfg_.rate / every) + 2);
    phase_ = HapticPhase::kApproach;
  });
}

void HapticTrial::step() {
  guarded([this] {
    switch (phase_) {
      case HapticPhase::kApproach:
        return stepApproach();
      case HapticPhase::kExecuting:
        return execute();
      case HapticPhase::kWaiting:
      case HapticPhase::kClosed:
      case HapticPhase::kDone:
        return;  // no haptic tick runs
    }
  });
}

void HapticTrial::stepApproach() {
  HapticLoop& loop = *loop_;
  if (loop.ticks() >= approach_ticks_) return close(false);  // timed out, as the step after the last tick
  loop.tick();
  const int every = loop_cfg_.trace_every;
  if (every > 0 && (loop.ticks() - 1) % every == 0) result_.trace.push_back(loop.traceRow());
  if (options_.observer && loop.stepped()) options_.observer(d_, loop.time(), loop.cue());
}

void HapticTrial::endApproach(bool closed) {
  endHapticApproach(*loop_, closed, result_);
  tov_.emplace(setup_.scene.chain, setup_.model);
  scoreHapticGrasp(setup_, d_, result_, *tov_, q_);
}

void HapticTrial::close(bool closed) {
  endApproach(closed);
  phase_ = HapticPhase::kClosed;
  if (options_.await_execute) return;
  if (setup_.haptic.execute)
    askExecution();
  else
    finish(TrialOutcome::kScored);
}

void HapticTrial::askExecution() {
  if (canExecute(result_))
    phase_ = HapticPhase::kExecuting;
  else
    finish(TrialOutcome::kRefused);
}

void HapticTrial::execute() {
  executeHapticGrasp(setup_, d_, result_, *tov_, q_, options_.observer, options_.profile);
  finish(result_.executed ? TrialOutcome::kExecuted : TrialOutcome::kRefused);
}

void HapticTrial::finish(TrialOutcome outcome) {
  result_.outcome = outcome;
  phase_ = HapticPhase::kDone;
}

bool HapticTrial::press(TrialButton button) {
  bool taken = false;
  guarded([&] { taken = react(button); });
  return taken;
}

bool HapticTrial::react(TrialButton button) {
  switch (phase_) {
    case HapticPhase::kWaiting:
      if (button != TrialButton::kQuit) return false;
      finish(TrialOutcome::kAbandoned);
      return true;
    case HapticPhase::kApproach:
      if (button == TrialButton::kClose || button == TrialButton::kExecute) {
        close(true);
        if (button == TrialButton::kExecute && phase_ == HapticPhase::kClosed) askExecution();
      } else if (button == TrialButton::kReset) {
        restart();
      } else {
        finish(TrialOutcome::kAbandoned);
      }
      return true;
    case HapticPhase::kClosed:
      if (button == TrialButton::kClose) return false;
      if (button == TrialButton::kExecute)
        askExecution();
      else
        finish(TrialOutcome::kScored);
      return true;
    case HapticPhase::kExecuting:
    case HapticPhase::kDone:
      break;
  }
  return false;
}

void HapticTrial::restart() {
  HapticTrialResult fresh;
  fresh.condition = result_.condition;
  result_ = std::move(fresh);
  start();
}

void HapticTrial::expire() {
  guarded([this] {
    switch (phase_) {
      case HapticPhase::kWaiting:
        return finish(TrialOutcome::kAbandoned);
      case HapticPhase::kApproach:
        endApproach(false);
        return finish(TrialOutcome::kTimedOut);
      case HapticPhase::kClosed:
        return finish(TrialOutcome::kTimedOut);
      case HapticPhase::kExecuting:
      case HapticPhase::kDone:
        return;
    }
  });
}

}  // namespace tov
