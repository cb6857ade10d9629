// The haptic loop's cue follows H, the torque effort E or their weighted sum
// (haptic.cue_objective), and the study's conditions fix the law and the objective. The loop's
// effort cue is checked against an independent evaluateEffortGradient at the same grasp, and the
// weighted cue against the sum of the other two (the raw cue is linear before saturation).
#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "mujoco_test.hpp"
#include "sim/haptic_loop.hpp"

namespace tov {
namespace {

class CueObjectiveLoop : public test::MujocoTest {
 protected:
  CueObjectiveLoop() : ex_(makeExecutionSetup(loadScenario(test::sourcePath("scenarios/cues_T1.yaml")))) {}

  /// The raw cue (before saturation) at the first tick, from the intuitive grasp, with `objective`.
  Cue firstCue(CueObjective objective, Vec6* grad_E = nullptr, Pose* T_og = nullptr, VecQ* q = nullptr) {
    const Scenario& sc = ex_.scenario();
    mj_resetDataKeyframe(ex_.scene.model.get(), ex_.data.get(), ex_.scene.home_key);
    EXPECT_TRUE(
        placeArm(ex_.scene, ex_.data.get(), ex_.path->sample(0).T_ro * poseFromArray(sc.grasp), ex_.tov.seed_q));
    HapticLoopConfig cfg = conditionLoop(sc.haptic.loop, CueCondition::kGuided);
    cfg.cue_law.law = CueLaw::kRaw;
    cfg.cue_objective.objective = objective;
    const TovModel cue_model = makeTovModel(*ex_.path, sc.haptic.cue_tov);
    PassiveFollower follower;
    const GraspAdmissibility problem = makeAdmissibility(ex_);
    HapticLoop loop(ex_.scene, ex_.data.get(), *ex_.path, cue_model, follower, cfg, sc.execution.controller, &problem,
                    &*ex_.cue_effort);
    if (q) *q = armQ(ex_.scene, ex_.data.get());  // the joints the first evaluation reads
    loop.tick();
    EXPECT_TRUE(loop.tov().feasible);
    if (grad_E) *grad_E = loop.effortGradient();
    if (T_og) *T_og = loop.grasp();
    return loop.cue();
  }

  ExecutionSetup ex_;
};

TEST_F(CueObjectiveLoop, TheEffortCueIsTheEffortsGradient) {
  Vec6 grad_E;
  Pose T_og;
  VecQ q;
  const Cue cue = firstCue(CueObjective::kEffort, &grad_E, &T_og, &q);
  // Independently: E's central differences at the loop's grasp, seeded at the arm's joints then.
  const EffortModel& model = *ex_.cue_effort;
  EffortData data(ex_.scene.chain, model);
  ASSERT_TRUE(evaluateEffortGradient(ex_.scene.chain, model, data, T_og, q, model.options.gradient_step));
  EXPECT_TRUE(grad_E.isApprox(data.grad, 1e-12)) << grad_E.transpose() << "\n" << data.grad.transpose();
  const HapticLoopConfig& cfg = ex_.scenario().haptic.loop;
  const Cue expected =
      tovCue(cfg.cue_objective.effort_weight * data.grad, ex_.path->sample(0).T_ro.linear(), cfg.gains, cfg.device);
  EXPECT_TRUE(cue.raw.isApprox(expected.raw, 1e-12)) << cue.raw.transpose() << "\n" << expected.raw.transpose();
  EXPECT_GT(cue.raw.norm(), 0.1);  // N: a cue that is felt
}

TEST_F(CueObjectiveLoop, TheWeightedCueIsTheSumOfTheTwo) {
  const Vec6 tov = firstCue(CueObjective::kTov).raw;
  const Vec6 effort = firstCue(CueObjective::kEffort).raw;
  const Vec6 weighted = firstCue(CueObjective::kWeighted).raw;
  EXPECT_TRUE(weighted.isApprox(tov + effort, 1e-10)) << weighted.transpose() << "\n" << (tov + effort).transpose();
  EXPECT_GT((weighted - tov).norm(), 0.1 * tov.norm());  // the effort's share is not negligible
}

TEST_F(CueObjectiveLoop, TheLoopRefusesAnEffortObjectiveWithoutTheModel) {
  HapticLoopConfig cfg = ex_.scenario().haptic.loop;
  cfg.cue_objective.objective = CueObjective::kWeighted;
  PassiveFollower follower;
  mj_resetDataKeyframe(ex_.scene.model.get(), ex_.data.get(), ex_.scene.home_key);
  EXPECT_THROW(HapticLoop(ex_.scene, ex_.data.get(), *ex_.path, ex_.tov.model, follower, cfg,
                          ex_.scenario().execution.controller),
               std::invalid_argument);
  cfg.cues = false;  // an unguided trial needs no effort model
  EXPECT_NO_THROW(HapticLoop(ex_.scene, ex_.data.get(), *ex_.path, ex_.tov.model, follower, cfg,
                             ex_.scenario().execution.controller));
}

TEST(CueConditions, EachFixesItsLawAndObjective) {
  HapticLoopConfig scenario;
  scenario.cue_law.law = CueLaw::kBarrier;
  scenario.cue_objective.objective = CueObjective::kWeighted;
  struct Expect {
    CueCondition c;
    bool cues;
    CueLaw law;
    CueObjective objective;
  };
  const Expect table[] = {
      {CueCondition::kUnguided, false, CueLaw::kBarrier, CueObjective::kWeighted},
      {CueCondition::kGuided, true, CueLaw::kBarrier, CueObjective::kWeighted},
      {CueCondition::kGuidedRaw, true, CueLaw::kRaw, CueObjective::kTov},
      {CueCondition::kGuidedAdmissible, true, CueLaw::kAdmissible, CueObjective::kTov},
      {CueCondition::kGuidedEffort, true, CueLaw::kAdmissible, CueObjective::kEffort},
  };
  for (const Expect& e : table) {
    const HapticLoopConfig loop = conditionLoop(scenario, e.c);
    EXPECT_EQ(loop.cues, e.cues) << conditionName(e.c);
    EXPECT_EQ(loop.cue_law.law, e.law) << conditionName(e.c);
    EXPECT_EQ(loop.cue_objective.objective, e.objective) << conditionName(e.c);
    EXPECT_EQ(cuesOn(e.c), e.cues);
  }
}

}  // namespace
}  // namespace tov
