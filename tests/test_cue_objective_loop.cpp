// The haptic loop's cue follows the weighted sum of the gradients of the costs haptic.cue_objective
// names, and the study's conditions fix the law and the objective. The loop's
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
  Cue firstCue(const std::vector<GraspCostKind>& objective, Vec6* grad_E = nullptr, Pose* T_og = nullptr,
               VecQ* q = nullptr) {
    const Scenario& sc = ex_.scenario();
    mj_resetDataKeyframe(ex_.scene.model.get(), ex_.data.get(), ex_.scene.home_key);
    EXPECT_TRUE(
        placeArm(ex_.scene, ex_.data.get(), ex_.path->sample(0).T_ro * poseFromArray(sc.grasp), ex_.tov.seed_q));
    HapticLoopConfig cfg = conditionLoop(sc.haptic.loop, CueCondition::kGuided);
    cfg.cue_law.law = CueLaw::kRaw;
    cfg.cue_objective.costs = objective;
    const TovModel cue_model = makeTovModel(*ex_.path, sc.haptic.cue_tov);
    PassiveFollower follower;
    const GraspAdmissibility problem = makeAdmissibility(ex_);
    HapticLoop loop(ex_.scene, ex_.data.get(), *ex_.path, cue_model, follower, cfg, sc.execution.controller, &problem,
                    cueTerms(hapticTrialSetup(ex_), cfg.cue_objective));
    if (q) *q = armQ(ex_.scene, ex_.data.get());  // the joints the first evaluation reads
    loop.tick();
    EXPECT_TRUE(loop.tov().feasible);
    if (grad_E) *grad_E = loop.termGradient(objective.size() - 1);  // the effort is the last term
    if (T_og) *T_og = loop.grasp();
    return loop.cue();
  }

  ExecutionSetup ex_;
};

TEST_F(CueObjectiveLoop, TheEffortCueIsTheEffortsGradient) {
  Vec6 grad_E;
  Pose T_og;
  VecQ q;
  const Cue cue = firstCue({GraspCostKind::kEffort}, &grad_E, &T_og, &q);
  // Independently: E's gradient at the loop's grasp (test_effort_gradient checks it against central
  // differences), seeded at the arm's joints then,
  // with the cue's effort model (the effort's options with cue_steps).
  EffortOptions options = ex_.scenario().effort;
  options.steps = options.cue_steps;
  const EffortModel model = makeEffortModel(ex_.tov, ex_.scene.model.get(), options);
  EffortData data(ex_.scene.chain, model);
  ASSERT_TRUE(evaluateEffortGradient(ex_.scene.chain, model, data, T_og, q));
  EXPECT_TRUE(grad_E.isApprox(data.grad, 1e-12)) << grad_E.transpose() << "\n" << data.grad.transpose();
  const HapticLoopConfig& cfg = ex_.scenario().haptic.loop;
  const Cue expected =
      tovCue(cfg.cue_objective.terms[static_cast<std::size_t>(GraspCostKind::kEffort)].weight * data.grad,
             ex_.path->sample(0).T_ro.linear(), cfg.gains, cfg.device);
  EXPECT_TRUE(cue.raw.isApprox(expected.raw, 1e-12)) << cue.raw.transpose() << "\n" << expected.raw.transpose();
  EXPECT_GT(cue.raw.norm(), 0.1);  // N: a cue that is felt
}

TEST_F(CueObjectiveLoop, TheWeightedCueIsTheSumOfTheTwo) {
  const Vec6 tov = firstCue({GraspCostKind::kTov}).raw;
  const Vec6 effort = firstCue({GraspCostKind::kEffort}).raw;
  const Vec6 weighted = firstCue({GraspCostKind::kTov, GraspCostKind::kEffort}).raw;
  EXPECT_TRUE(weighted.isApprox(tov + effort, 1e-10)) << weighted.transpose() << "\n" << (tov + effort).transpose();
  EXPECT_GT((weighted - tov).norm(), 0.1 * tov.norm());  // the effort's share is not negligible
}

TEST_F(CueObjectiveLoop, TheTrialRefusesAnObjectiveWhoseCostWasNotBuilt) {
  HapticLoopConfig cfg = ex_.scenario().haptic.loop;
  cfg.cue_objective.costs = {GraspCostKind::kTov, GraspCostKind::kEffort};
  HapticTrialSetup setup = hapticTrialSetup(ex_);
  EXPECT_EQ(cueTerms(setup, cfg.cue_objective).size(), 2u);
  setup.cue_costs = {};
  try {
    cueTerms(setup, cfg.cue_objective);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'effort'"), std::string::npos) << e.what();
  }
  cfg.cue_objective.costs = {GraspCostKind::kTov};  // the TOV is the loop's own
  ASSERT_EQ(cueTerms(setup, cfg.cue_objective).size(), 1u);
  EXPECT_EQ(cueTerms(setup, cfg.cue_objective)[0].cost, nullptr);
}

TEST(CueObjectiveParams, TheScenarioNamesTheCostsAndTheirTerms) {
  const Scenario sc = loadScenario(test::sourcePath("scenarios/cues_T1.yaml"));
  const CueObjectiveParams& p = sc.haptic.loop.cue_objective;
  EXPECT_EQ(p.costs, std::vector<GraspCostKind>{GraspCostKind::kTov});  // the default, the paper's
  const CueTermParams& effort = p.terms[static_cast<std::size_t>(GraspCostKind::kEffort)];
  EXPECT_EQ(effort.weight, graspCostEntry(GraspCostKind::kEffort).cue_weight);
  EXPECT_EQ(effort.rate, graspCostEntry(GraspCostKind::kEffort).cue_rate_hz);
}

TEST(CueConditions, EachFixesItsLawAndObjective) {
  HapticLoopConfig scenario;
  scenario.cue_law.law = CueLaw::kBarrier;
  using K = std::vector<GraspCostKind>;
  const K weighted{GraspCostKind::kTov, GraspCostKind::kEffort};
  scenario.cue_objective.costs = weighted;
  struct Expect {
    CueCondition c;
    bool cues;
    CueLaw law;
    K objective;
  };
  const Expect table[] = {
      {CueCondition::kUnguided, false, CueLaw::kBarrier, weighted},
      {CueCondition::kGuided, true, CueLaw::kBarrier, weighted},
      {CueCondition::kGuidedRaw, true, CueLaw::kRaw, K{GraspCostKind::kTov}},
      {CueCondition::kGuidedAdmissible, true, CueLaw::kAdmissible, K{GraspCostKind::kTov}},
      {CueCondition::kGuidedEffort, true, CueLaw::kAdmissible, K{GraspCostKind::kEffort}},
  };
  for (const Expect& e : table) {
    const HapticLoopConfig loop = conditionLoop(scenario, e.c);
    EXPECT_EQ(loop.cues, e.cues) << conditionName(e.c);
    EXPECT_EQ(loop.cue_law.law, e.law) << conditionName(e.c);
    EXPECT_EQ(loop.cue_objective.costs, e.objective) << conditionName(e.c);
    EXPECT_EQ(cuesOn(e.c), e.cues);
  }
}

}  // namespace
}  // namespace tov
