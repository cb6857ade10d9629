// The haptic trial as a steppable system (sim/haptic_trial_system.hpp) and its one loop
// (sim/trial_loop.hpp): stepped by hand, or as `tovsim live` steps it (waiting for execute), it gives
// runHapticTrial's bits; reset gives a fresh trial's start and result; quit ends without a grasp;
// the approach times out after exactly max_approach_time of ticks; a throw ends the trial with outcome
// error; and a record's status follows the outcome (not the reason string).
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "mujoco_test.hpp"
#include "sim/haptic_trial_system.hpp"
#include "sim/trial_loop.hpp"
#include "study/execution_batch.hpp"
#include "study/haptic_batch.hpp"
#include "study/haptic_results.hpp"

namespace tov {
namespace {

class SteppedTrial : public test::MujocoTest {
 protected:
  SteppedTrial()
      : ex_(makeExecutionSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")))),
        setup_(hapticTrialSetup(ex_)),
        cue_model_(makeTovModel(*ex_.path, ex_.scenario().haptic.cue_tov)) {}

  /// The scripted reach of exp2_T1 (noise-free: it closes within a few seconds).
  std::unique_ptr<Operator> reach() const {
    const Scenario& sc = ex_.scenario();
    const Pose target = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.03, 0.0, 0.01, 0.0, -0.1, 0.1).finished());
    return std::make_unique<ScriptedOperator>(target, makeAdmissibility(ex_), sc.haptic.loop.device.coupling,
                                              1.0 / sc.haptic.loop.rate);
  }

  ExecutionSetup ex_;
  HapticTrialSetup setup_;
  TovModel cue_model_;
};

void expectSameRows(const std::vector<HapticTraceRow>& a, const std::vector<HapticTraceRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t) << i;
    EXPECT_EQ(a[i].master, b[i].master) << i;
    EXPECT_EQ(a[i].tcp, b[i].tcp) << i;
    EXPECT_EQ(a[i].grasp, b[i].grasp) << i;
    EXPECT_EQ(a[i].grad, b[i].grad) << i;
    EXPECT_EQ(a[i].cue, b[i].cue) << i;
    EXPECT_EQ(a[i].H, b[i].H) << i;
  }
}

/// Equal to the bit: the grasp, its scores, the execution and both traces.
void expectSameBits(const HapticTrialResult& a, const HapticTrialResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.operator_closed, b.operator_closed);
  EXPECT_EQ(a.approach_time, b.approach_time);
  EXPECT_EQ(poseToArray(a.T_og), poseToArray(b.T_og));
  EXPECT_EQ(a.admissibility.fault, b.admissibility.fault);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.tov.H, b.tov.H);
  EXPECT_EQ(a.tov.joint_velocity_integral, b.tov.joint_velocity_integral);
  ASSERT_EQ(a.costs.size(), b.costs.size());
  for (std::size_t i = 0; i < a.costs.size(); ++i) {
    EXPECT_EQ(a.costs[i].valid, b.costs[i].valid);
    EXPECT_EQ(a.costs[i].value, b.costs[i].value);
  }
  EXPECT_EQ(a.cue_ticks, b.cue_ticks);
  EXPECT_EQ(a.saturated_ticks, b.saturated_ticks);
  EXPECT_EQ(a.executed, b.executed);
  EXPECT_EQ(a.execution.arrived, b.execution.arrived);
  EXPECT_EQ(a.execution.mean_joint_speed, b.execution.mean_joint_speed);
  EXPECT_EQ(a.execution.final_position_error, b.execution.final_position_error);
  EXPECT_EQ(a.execution.effort_measured, b.execution.effort_measured);
  expectSameRows(a.trace, b.trace);
  EXPECT_EQ(traceCsv(a.execution_trace, 6), traceCsv(b.execution_trace, 6));
}

TEST_F(SteppedTrial, SteppedByHandItGivesRunHapticTrialsBits) {
  const std::unique_ptr<Operator> op = reach();
  const HapticTrialResult batch = runHapticTrial(setup_, ex_.data.get(), cue_model_, *op, CueCondition::kGuided);
  ASSERT_EQ(batch.outcome, TrialOutcome::kExecuted) << batch.reason;
  ASSERT_TRUE(batch.operator_closed);
  ASSERT_TRUE(batch.execution.arrived) << batch.reason;

  const std::unique_ptr<Operator> same = reach();
  MjDataPtr d = makeData(ex_.scene.model.get());
  HapticTrial trial(setup_, d.get(), cue_model_, *same, CueCondition::kGuided);
  EXPECT_EQ(trial.phase(), HapticPhase::kWaiting);
  trial.begin();
  long ticks = 0;
  while (trial.phase() == HapticPhase::kApproach) {
    trial.step();
    ++ticks;
    if (same->state().wants_to_close) {
      EXPECT_TRUE(trial.press(TrialButton::kClose));
    }
  }
  // One step per haptic tick: the approach's time is its ticks.
  EXPECT_EQ(trial.result().approach_time, ticks * (1.0 / ex_.scenario().haptic.loop.rate));
  EXPECT_EQ(trial.phase(), HapticPhase::kExecuting);  // haptic.execute, the grasp executable
  trial.step();
  ASSERT_TRUE(trial.done());
  expectSameBits(trial.result(), batch);
  expectNoDataWarnings(d.get());
}

/// Counts the clock's waits.
class CountingClock final : public TickClock {
 public:
  void wait() override { ++waits; }
  long waits = 0;
};

/// As `tovsim live` drives a trial: close when the person settles, execute some steps later.
class CloseThenExecute final : public TrialHooks {
 public:
  explicit CloseThenExecute(const Operator& op) : op_(op) {}
  void afterStep(HapticTrial& trial) override {
    ++steps;
    if (trial.phase() == HapticPhase::kApproach && op_.state().wants_to_close) {
      EXPECT_TRUE(trial.press(TrialButton::kClose));
      EXPECT_EQ(trial.phase(), HapticPhase::kClosed);
      EXPECT_FALSE(trial.press(TrialButton::kClose));
      EXPECT_TRUE(trial.result().operator_closed);
      EXPECT_EQ(trial.result().reason, "ok");  // scored
    }
    if (trial.phase() == HapticPhase::kClosed && ++closed_steps == 5) {
      EXPECT_TRUE(trial.press(TrialButton::kExecute));
    }
  }
  long steps = 0, closed_steps = 0;

 private:
  const Operator& op_;
};

TEST_F(SteppedTrial, CloseThenExecuteOnTheLoopGivesTheBatchsBits) {
  const std::unique_ptr<Operator> op = reach();
  const HapticTrialResult batch = runHapticTrial(setup_, ex_.data.get(), cue_model_, *op, CueCondition::kUnguided);
  ASSERT_EQ(batch.outcome, TrialOutcome::kExecuted) << batch.reason;

  const std::unique_ptr<Operator> person = reach();
  HapticTrialOptions live;
  live.await_execute = true;
  HapticTrial trial(setup_, ex_.data.get(), cue_model_, *person, CueCondition::kUnguided, live);
  trial.begin();
  CountingClock clock;
  CloseThenExecute hooks(*person);
  runTrialLoop(trial, clock, hooks);
  ASSERT_TRUE(trial.done());
  EXPECT_EQ(hooks.closed_steps, 5);  // closed waited for execute
  EXPECT_EQ(clock.waits, hooks.steps);
  expectSameBits(trial.result(), batch);
}

TEST_F(SteppedTrial, ResetAbandonsTheApproachAndStartsTheTrialAgain) {
  // A passive follower has no state of its own: after a reset the trial is a fresh one, to the bit.
  PassiveFollower follower;
  HapticTrialOptions live;
  live.await_execute = true;
  MjDataPtr fresh_data = makeData(ex_.scene.model.get());
  HapticTrial fresh(setup_, fresh_data.get(), cue_model_, follower, CueCondition::kGuided, live);
  HapticTrial trial(setup_, ex_.data.get(), cue_model_, follower, CueCondition::kGuided, live);
  trial.begin();
  for (int k = 0; k < 150; ++k) trial.step();
  const double moved = (trial.loop().grasp().translation() - fresh.loop().grasp().translation()).norm();
  EXPECT_GT(moved, 1e-4);  // the cue moved the arm

  ASSERT_TRUE(trial.press(TrialButton::kReset));
  EXPECT_EQ(trial.phase(), HapticPhase::kWaiting);
  EXPECT_TRUE(trial.result().trace.empty());
  EXPECT_EQ(trial.loop().ticks(), 0);
  const mjModel* m = ex_.scene.model.get();
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(ex_.data->qpos[i], fresh_data->qpos[i]) << i;
  EXPECT_FALSE(trial.press(TrialButton::kReset));  // nothing to abandon while waiting

  for (HapticTrial* t : {&trial, &fresh}) {
    t->begin();
    for (int k = 0; k < 120; ++k) t->step();
    ASSERT_TRUE(t->press(TrialButton::kClose));
    ASSERT_TRUE(t->press(TrialButton::kReset));  // once closed, reset ends the trial: the grasp is kept
    EXPECT_EQ(t->result().outcome, TrialOutcome::kScored);
  }
  expectSameBits(trial.result(), fresh.result());
  EXPECT_EQ(trial.result().approach_time, fresh.result().approach_time);
}

TEST_F(SteppedTrial, QuitEndsWithoutATrial) {
  PassiveFollower follower;
  HapticTrial trial(setup_, ex_.data.get(), cue_model_, follower, CueCondition::kUnguided);
  trial.begin();
  for (int k = 0; k < 20; ++k) trial.step();
  ASSERT_TRUE(trial.press(TrialButton::kQuit));
  EXPECT_TRUE(trial.done());
  const HapticTrialResult& r = trial.result();
  EXPECT_EQ(r.outcome, TrialOutcome::kAbandoned);
  EXPECT_FALSE(r.operator_closed);
  EXPECT_EQ(r.approach_time, 0.0);                            // no approach ended
  EXPECT_EQ(r.admissibility.fault, GraspFault::kNotChecked);  // no grasp scored
  EXPECT_TRUE(r.reason.empty());
  EXPECT_FALSE(trial.press(TrialButton::kExecute));
  // Waiting, quit abandons too.
  HapticTrial waiting(setup_, ex_.data.get(), cue_model_, follower, CueCondition::kUnguided);
  EXPECT_TRUE(waiting.press(TrialButton::kQuit));
  EXPECT_EQ(waiting.result().outcome, TrialOutcome::kAbandoned);
}

TEST_F(SteppedTrial, TheApproachTimesOutAfterItsTicksWithTheOperatorNotClosed) {
  HapticScenario h = ex_.scenario().haptic;
  h.execute = false;
  const HapticTrialSetup s{setup_.scene,     setup_.path,       setup_.model,         setup_.seed_q, h,
                           setup_.execution, setup_.controller, setup_.admissibility, setup_.costs,  setup_.cue_costs};
  PassiveFollower follower;
  HapticTrialOptions options;
  options.max_approach_time = 0.1;  // s: 100 ticks at 1 kHz
  HapticTrial trial(s, ex_.data.get(), cue_model_, follower, CueCondition::kUnguided, options);
  trial.begin();
  const long ticks = std::lround(0.1 * h.loop.rate);
  for (long k = 0; k < ticks; ++k) {
    trial.step();
    ASSERT_EQ(trial.phase(), HapticPhase::kApproach) << k;
  }
  trial.step();  // the step after the last tick ends the approach
  ASSERT_TRUE(trial.done());
  const HapticTrialResult& r = trial.result();
  EXPECT_FALSE(r.operator_closed);
  EXPECT_EQ(r.approach_time, ticks * (1.0 / h.loop.rate));
  EXPECT_EQ(r.outcome, TrialOutcome::kScored);  // haptic.execute false
  EXPECT_NE(r.admissibility.fault, GraspFault::kNotChecked);
  // A row every trace_every ticks from the first, and the closing one.
  EXPECT_EQ(static_cast<long>(r.trace.size()), (ticks + h.loop.trace_every - 1) / h.loop.trace_every + 1);

  // The session's time (expire) ends an approach as timed out: scored, the operator not closed.
  HapticTrialOptions live;
  live.await_execute = true;
  HapticTrial expired(setup_, ex_.data.get(), cue_model_, follower, CueCondition::kUnguided, live);
  expired.begin();
  for (int k = 0; k < 30; ++k) expired.step();
  expired.expire();
  EXPECT_EQ(expired.result().outcome, TrialOutcome::kTimedOut);
  EXPECT_FALSE(expired.result().operator_closed);
  EXPECT_EQ(expired.result().approach_time, 30 * (1.0 / h.loop.rate));
  EXPECT_NE(expired.result().admissibility.fault, GraspFault::kNotChecked);
}

/// Throws at its first tick.
class ThrowingOperator final : public Operator {
 public:
  Vec6 handWrench(const OperatorInput&) override { throw std::runtime_error("the hand slipped"); }
};

TEST_F(SteppedTrial, AThrowEndsTheTrialWithOutcomeError) {
  ThrowingOperator op;
  HapticTrial trial(setup_, ex_.data.get(), cue_model_, op, CueCondition::kUnguided);
  trial.begin();
  trial.step();
  ASSERT_TRUE(trial.done());
  EXPECT_EQ(trial.result().outcome, TrialOutcome::kError);
  EXPECT_EQ(trial.result().reason, "error: the hand slipped");
  EXPECT_TRUE(trial.result().trace.empty());  // only condition and reason: failedTrial
  EXPECT_EQ(trial.result().condition, CueCondition::kUnguided);
  EXPECT_THROW(std::rethrow_exception(trial.error()), std::runtime_error);  // kept, with its type
  const HapticTrialResult batch = runHapticTrial(setup_, ex_.data.get(), cue_model_, op, CueCondition::kGuided);
  EXPECT_EQ(batch.outcome, TrialOutcome::kError);
  EXPECT_EQ(batch.reason, "error: the hand slipped");
  const TrialRecord record = makeRecord({0, CueCondition::kGuided}, batch, true, ex_.scenario().costs);
  EXPECT_EQ(record.status, "error");
  // The record still has the scenario's cost columns, not valid.
  ASSERT_EQ(record.costs.size(), ex_.scenario().costs.size());
  for (const CostValue& v : record.costs) EXPECT_FALSE(v.valid);

  // At the start: the effort cue without the cue's effort cost, which the trial refuses.
  HapticTrialSetup no_effort = setup_;
  no_effort.cue_costs = {};
  PassiveFollower follower;
  HapticTrial start(no_effort, ex_.data.get(), cue_model_, follower, CueCondition::kGuidedEffort);
  ASSERT_TRUE(start.done());
  EXPECT_EQ(start.result().outcome, TrialOutcome::kError);
  EXPECT_NE(start.result().reason.find("'effort' was not built"), std::string::npos) << start.result().reason;
  EXPECT_THROW(std::rethrow_exception(start.error()), std::invalid_argument);
}

TEST(TrialOutcomes, EachHasOneNameAndTheRecordsStatusFollowsIt) {
  std::set<std::string> names;
  for (const Named<TrialOutcome>& n : kTrialOutcomeNames) {
    EXPECT_TRUE(names.insert(n.name).second) << n.name;
    EXPECT_EQ(*valueIn(kTrialOutcomeNames, n.name), n.value);
  }
  EXPECT_EQ(names.size(), 7u);
  // For each outcome, trials as they end with it (and some as they never do: abandoned or error
  // with an executable, executed grasp), the batch's `executes` and the status expected.
  struct Case {
    TrialOutcome outcome;
    bool executes, executable, executed, arrived;
    const char* status;
  };
  const Case cases[] = {
      {TrialOutcome::kExecuted, true, true, true, true, "ok"},
      {TrialOutcome::kExecuted, true, true, true, false, "failed"},
      {TrialOutcome::kScored, false, true, false, false, "ok"},
      {TrialOutcome::kScored, false, false, false, false, "failed"},
      {TrialOutcome::kRefused, true, false, false, false, "failed"},
      {TrialOutcome::kRefused, true, true, false, false, "failed"},  // the execution's own refusal
      {TrialOutcome::kTimedOut, false, true, false, false, "ok"},
      {TrialOutcome::kTimedOut, false, false, false, false, "failed"},
      {TrialOutcome::kAbandoned, false, true, false, false, "failed"},
      {TrialOutcome::kAbandoned, true, true, true, true, "failed"},
      {TrialOutcome::kStartUnreachable, true, false, false, false, "failed"},
      {TrialOutcome::kStartUnreachable, false, false, false, false, "failed"},
      {TrialOutcome::kError, true, true, true, true, "error"},
      {TrialOutcome::kError, false, false, false, false, "error"},
  };
  std::set<std::string> covered;
  for (const Case& c : cases) {
    HapticTrialResult r;
    r.outcome = c.outcome;
    r.admissibility.fault = c.executable ? GraspFault::kNone : GraspFault::kOutsideExtent;
    r.feasible = c.executable;
    r.executed = c.executed;
    r.execution.arrived = c.arrived;
    r.reason = "error: in the reason only";  // the status reads the outcome, not the reason
    EXPECT_EQ(makeRecord({0, CueCondition::kGuided}, r, c.executes, {}).status, c.status)
        << trialOutcomeName(c.outcome) << " executes " << c.executes << " executable " << c.executable;
    covered.insert(trialOutcomeName(c.outcome));
  }
  EXPECT_EQ(covered, names);  // every enumerator
  // Phases: the HUD's names.
  EXPECT_STREQ(hapticPhaseName(HapticPhase::kWaiting), "waiting");
  EXPECT_STREQ(hapticPhaseName(HapticPhase::kExecuting), "executing");
}

}  // namespace
}  // namespace tov
