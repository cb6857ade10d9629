// Closed-loop haptic trials in MuJoCo: the scripted reach grasps what it aims at; the passive
// follower of experiment 1 lowers H monotonically; the noise-modelled human ends with a lower mean
// H with cues than without on T1 and T2, every chosen grasp admissible; results do not depend on
// the thread count.
#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "mujoco_test.hpp"
#include "study/haptic_batch.hpp"
#include "study/haptic_results.hpp"

namespace tov {
namespace {

class HapticTrial : public test::MujocoTest {
 protected:
  static ExecutionSetup setup(const char* name) {
    return makeExecutionSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
  }
};

TEST_F(HapticTrial, ScriptedReachGraspsWhereItAimsAndTheRobotExecutesIt) {
  const ExecutionSetup ex = setup("exp2_T1.yaml");
  const Scenario& sc = ex.scenario();
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  const Pose target = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.03, 0.0, 0.01, 0.0, -0.1, 0.1).finished());
  ScriptedOperator op(target, makeAdmissibility(ex), sc.haptic.loop.device.coupling, 1.0 / sc.haptic.loop.rate);
  const HapticTrialResult r =
      runHapticTrial(hapticTrialSetup(ex), ex.data.get(), cue_model, op, CueCondition::kUnguided);
  EXPECT_TRUE(r.operator_closed);
  EXPECT_LT((r.T_og.translation() - target.translation()).norm(), 0.006);
  EXPECT_LT(so3Log(r.T_og.linear() * target.linear().transpose()).norm(), 0.06);
  EXPECT_TRUE(r.admissibility.admissible()) << graspFaultName(r.admissibility.fault);
  EXPECT_TRUE(r.executed) << r.reason;
  EXPECT_TRUE(r.execution.grasped);
  EXPECT_TRUE(r.execution.arrived) << r.reason;
  EXPECT_EQ(r.cue_ticks, 0);  // unguided: no cue at all
  expectNoDataWarnings(ex.data.get());
}

TEST_F(HapticTrial, APassiveFollowerStartsAtThePersonsGraspAndStaysThereUnguided) {
  // cues_passive_T1: trial k starts holding the grasp trial k's person of cues_T1 aims at; without
  // a cue the passive follower keeps it (the arm holds still), and the record has its effort.
  const ExecutionSetup people = setup("cues_T1.yaml");
  const ExecutionSetup ex = setup("cues_passive_T1.yaml");
  const std::uint64_t seed = 7;
  for (int k = 0; k < 2; ++k) {
    const HapticJob job{k, CueCondition::kUnguided};
    const std::unique_ptr<Operator> person = makeOperator(people, job, seed);
    const Pose aim = static_cast<const HumanOperator&>(*person).initialTarget();
    const Pose start = poseFromArray(intendedStart(ex, job, seed));
    EXPECT_LT((start.translation() - aim.translation()).norm(), 1e-12) << k;
    EXPECT_TRUE(checkGrasp(makeAdmissibility(ex), start).admissible()) << k;
    const HapticTrialResult r =
        runHapticJob(ex, ex.data.get(), makeTovModel(*ex.path, ex.scenario().haptic.cue_tov), job, seed);
    EXPECT_LT((r.T_og.translation() - start.translation()).norm(), 0.003) << k << ": " << r.reason;
    EXPECT_LT(so3Log(r.T_og.linear() * start.linear().transpose()).norm(), 0.03) << k;
    EXPECT_TRUE(r.admissibility.admissible()) << k;
    ASSERT_EQ(r.costs.size(), 1u) << k;  // the scenario's costs: the effort
    const CostValue& effort = r.costs[0];
    EXPECT_EQ(effort.kind, GraspCostKind::kEffort);
    EXPECT_TRUE(effort.valid) << k;
    EXPECT_GT(effort.value, 0.0) << k;
    EXPECT_TRUE(r.executed) << k << ": " << r.reason;
    // E predicted from the grasp against the effort MuJoCo measured executing it: within 10 %
    // (tests/test_effort_measured.cpp compares them over 10 grasps per path).
    EXPECT_NEAR(r.execution.effort_measured, effort.value, 0.1 * effort.value) << k;
  }
}

TEST_F(HapticTrial, PassiveFollowerOfExperimentOneLowersHMonotonically) {
  const ExecutionSetup ex = setup("exp1_follow_cues.yaml");
  const std::vector<HapticTrialResult> r = runHapticBatch(ex, hapticJobs(ex.scenario(), 1), 1, 1);
  ASSERT_EQ(r.size(), 1u);
  const std::vector<HapticTraceRow>& trace = r[0].trace;
  ASSERT_GT(trace.size(), 100u);
  int checked = 0;
  for (size_t i = 25; i < trace.size(); i += 25) {  // every 0.5 s
    ASSERT_TRUE(trace[i].feasible) << "t = " << trace[i].t;
    EXPECT_LT(trace[i].H, trace[i - 25].H) << "t = " << trace[i].t;
    ++checked;
  }
  EXPECT_GE(checked, 14);
  EXPECT_LT(trace.back().H, 0.6 * trace.front().H);
  EXPECT_LT(trace.back().joint_velocity_integral, trace.front().joint_velocity_integral);
  std::printf("[ exp1 ] H %.3f -> %.3f, joint-velocity integral %.3f -> %.3f rad over %.1f s\n", trace.front().H,
              trace.back().H, trace.front().joint_velocity_integral, trace.back().joint_velocity_integral,
              trace.back().t);
}

/// Mean H of the admissible, feasible chosen grasps of one condition, and their count.
Stats chosenH(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& r, CueCondition c,
              int* admissible) {
  std::vector<double> H;
  *admissible = 0;
  for (size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].condition != c) continue;
    *admissible += r[j].admissibility.admissible();
    if (r[j].feasible && r[j].admissibility.admissible()) H.push_back(r[j].tov.H);
  }
  return stats(H);
}

TEST_F(HapticTrial, NoiseModelledHumanEndsWithALowerHWithCuesOnT1AndT2) {
  for (const char* name : {"exp2_T1.yaml", "exp2_T2.yaml"}) {
    const ExecutionSetup ex = setup(name);
    const int trials = 4;
    const std::vector<HapticJob> jobs = hapticJobs(ex.scenario(), trials);
    const std::vector<HapticTrialResult> r = runHapticBatch(ex, jobs, 1, 2);
    int adm_off = 0, adm_on = 0;
    const Stats off = chosenH(jobs, r, CueCondition::kUnguided, &adm_off);
    const Stats on = chosenH(jobs, r, CueCondition::kGuided, &adm_on);
    std::printf("[ %s ] mean H unguided %.3f (%d feasible of %d), guided %.3f (%d feasible of %d)\n", name, off.mean,
                off.n, trials, on.mean, on.n, trials);
    EXPECT_EQ(adm_on, trials) << name << ": every guided grasp admissible";
    EXPECT_EQ(adm_off, trials) << name << ": every unguided grasp admissible";
    ASSERT_GT(off.n, 0) << name;
    ASSERT_GT(on.n, 0) << name;
    EXPECT_LT(on.mean, off.mean) << name;
    // Guidance never costs executability: at least as many guided grasps are feasible.
    EXPECT_GE(on.n, off.n) << name;
  }
}

std::string csvOf(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& r) {
  std::vector<TrialRecord> records;
  for (size_t j = 0; j < jobs.size(); ++j) records.push_back(makeRecord(jobs[j], r[j], true, {GraspCostKind::kEffort}));
  return trialsCsv(records);
}

TEST_F(HapticTrial, ResultsDoNotDependOnTheThreadCount) {
  const ExecutionSetup ex = setup("exp2_T1.yaml");
  const std::vector<HapticJob> jobs = hapticJobs(ex.scenario(), 2);
  const std::vector<HapticTrialResult> one = runHapticBatch(ex, jobs, 9, 1);
  const std::vector<HapticTrialResult> two = runHapticBatch(ex, jobs, 9, 2);
  EXPECT_EQ(csvOf(jobs, one), csvOf(jobs, two));
  for (size_t j = 0; j < jobs.size(); ++j) EXPECT_EQ(hapticTraceCsv(one[j].trace), hapticTraceCsv(two[j].trace));
  // And a different seed is a different person.
  const std::vector<HapticTrialResult> other = runHapticBatch(ex, jobs, 10, 2);
  EXPECT_NE(csvOf(jobs, one), csvOf(jobs, other));
}

}  // namespace
}  // namespace tov
