// The passive follower of experiment 1 on exp2_T1's scene, moved by the cue alone for a
// fixed time through the haptic trial (MuJoCo, no execution), from the intuitive grasp and four
// perturbed ones (one past the admissible set's edge). With the admissible cue law every end grasp
// is admissible and no worse in H than the best admissible end of the raw cue (the paper's eq.
// 19) from the same starts; the raw cue's inadmissible ends are counted.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/grasp_optimizer.hpp"
#include "core/units.hpp"
#include "mujoco_test.hpp"
#include "sim/haptic_trial.hpp"

namespace tov {
namespace {

class CueLawTrial : public test::MujocoTest {};

struct End {
  bool admissible = false;
  bool feasible = false;
  double H = 0.0;
  Pose T_og = Pose::Identity();
  GraspFault fault = GraspFault::kNotChecked;
};

/// The passive follower's end grasp of one trial (no execution) from setup's start grasp.
End followerEnd(const HapticTrialSetup& setup, const ExecutionSetup& ex, const TovModel& cue_model) {
  PassiveFollower follower(setup.haptic.passive_damping_translation, setup.haptic.passive_damping_rotation);
  const HapticTrialResult r = runHapticTrial(setup, ex.data.get(), cue_model, follower, CueCondition::kGuided);
  EXPECT_NE(r.reason, "start grasp unreachable");
  End e;
  e.admissible = r.admissibility.admissible();
  e.fault = r.admissibility.fault;
  e.feasible = r.feasible;
  e.H = r.tov.H;
  e.T_og = r.T_og;
  return e;
}

void printEnd(const End& e, const Pose& intuitive) {
  const Vec3 t = e.T_og.translation();
  const Vec3 w = so3Log(e.T_og.linear() * intuitive.linear().transpose()) / degToRad(1.0);
  std::printf("end admissible %-3s (%-18s) H %.4f  t (%.4f, %.4f, %.4f) m  rot (%.1f, %.1f, %.1f) deg\n",
              e.admissible ? "yes" : "no", graspFaultName(e.fault), e.H, t.x(), t.y(), t.z(), w.x(), w.y(), w.z());
}

TEST_F(CueLawTrial, PassiveFollowerOnT1EndsAdmissibleWithTheAdmissibleCue) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/exp2_T1.yaml"));
  HapticScenario& h = sc.haptic;
  h.op = OperatorKind::kPassive;
  h.execute = false;
  h.conditions = {CueCondition::kGuided};
  h.loop.duration = 12.0;  // s: the admissible cue's ends are the same (to 0.1 mm, 1e-4 in H) at 10, 20 and 30 s
  h.loop.rate = 500.0;     // Hz: two haptic ticks per MuJoCo step, half the cost of 1 kHz
  h.loop.trace_every = 0;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  const HapticTrialSetup base = hapticTrialSetup(ex);
  const TovModel cue_model = makeTovModel(*ex.path, h.cue_tov);
  const Pose intuitive = poseFromArray(sc.grasp);

  // The intuitive grasp (on the table-clearance edge: its fingertips 5 mm above the table) and four
  // perturbed ones; the last starts 1 cm past the 5 cm centre-offset limit.
  const Vec6 starts[5] = {Vec6::Zero(), (Vec6() << 0.03, 0.0, 0.01, 0.0, 0.0, 0.2).finished(),
                          (Vec6() << -0.03, 0.005, 0.015, 0.0, 0.3, 0.0).finished(),
                          (Vec6() << 0.045, 0.0, 0.005, 0.0, -0.2, -0.3).finished(),
                          (Vec6() << 0.06, 0.0, 0.01, 0.0, 0.0, 0.0).finished()};
  const GraspAdmissibility& problem = base.admissibility;
  EXPECT_FALSE(checkGrasp(problem, perturbGrasp(intuitive, starts[4])).admissible());

  std::vector<End> ends[3];  // raw, admissible, barrier
  for (CueLaw law : {CueLaw::kRaw, CueLaw::kAdmissible, CueLaw::kBarrier}) {
    for (int k = 0; k < 5; ++k) {
      HapticScenario hk = h;
      hk.loop.cue_law.law = law;
      hk.start_grasp = poseToArray(perturbGrasp(intuitive, starts[k]));
      const HapticTrialSetup setup{base.scene,     base.path,       base.model,         base.seed_q, hk,
                                   base.execution, base.controller, base.admissibility, base.costs,  base.cue_costs};
      const End e = followerEnd(setup, ex, cue_model);
      std::printf("[ %-10s start %d ] ", cueLawName(law), k);
      printEnd(e, intuitive);
      ends[static_cast<int>(law)].push_back(e);
    }
  }
  double best_raw = std::numeric_limits<double>::infinity();
  int raw_inadmissible = 0;
  for (const End& e : ends[0]) {
    raw_inadmissible += !e.admissible;
    if (e.admissible && e.feasible) best_raw = std::min(best_raw, e.H);
  }
  std::printf("[ raw ] %d of 5 ends inadmissible; best admissible end H %.4f\n", raw_inadmissible, best_raw);
  for (size_t k = 0; k < ends[1].size(); ++k) {
    const End& e = ends[1][k];
    EXPECT_TRUE(e.admissible) << "start " << k << ": " << graspFaultName(e.fault);
    EXPECT_TRUE(e.feasible) << "start " << k;
    EXPECT_LE(e.H, best_raw) << "start " << k;
  }
  EXPECT_GE(raw_inadmissible, 1) << "the raw cue should pull some follower off the set";

  // The admissible optimum from the same (projected) starts, by the grasp optimizer's projected
  // gradient descent on the scenario's H: the admissible cue's ends are near it (the cue aims
  // 1 mm and 0.5 deg inside the set's edges, and follows the cue's 20-sample H).
  std::vector<Pose> projected;
  for (const Vec6& x : starts) projected.push_back(projectGrasp(problem, perturbGrasp(intuitive, x)));
  GraspOptimizerData data(ex.scene.chain, ex.tov.model);
  const GraspOptimum opt =
      optimizeGrasp(ex.scene.chain, ex.tov.model, problem, data, projected, intuitive, ex.tov.seed_q);
  ASSERT_TRUE(opt.found);
  const Vec3 t = opt.T_og.translation();
  std::printf("[ optimizer ] admissible optimum H %.4f at t (%.4f, %.4f, %.4f) m (from start %d)\n", opt.tov.H, t.x(),
              t.y(), t.z(), opt.start);
  for (size_t k = 0; k < ends[1].size(); ++k) EXPECT_LT(ends[1][k].H, 1.01 * opt.tov.H) << "start " << k;
  // The barrier cue keeps the followers that start inside the set inside it (the one starting
  // outside is pushed back in too).
  for (size_t k = 0; k < ends[2].size(); ++k)
    EXPECT_TRUE(ends[2][k].admissible) << "barrier, start " << k << ": " << graspFaultName(ends[2][k].fault);
  expectNoDataWarnings(ex.data.get());
}

TEST_F(CueLawTrial, TheLoopRefusesALawThatNeedsTheProblemWithoutIt) {
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")));
  HapticLoopConfig cfg = ex.scenario().haptic.loop;
  PassiveFollower follower;
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  for (CueLaw law : {CueLaw::kAdmissible, CueLaw::kBarrier}) {
    cfg.cue_law.law = law;
    EXPECT_THROW(
        HapticLoop(ex.scene, ex.data.get(), *ex.path, ex.tov.model, follower, cfg, ex.scenario().execution.controller),
        std::invalid_argument);
  }
}

}  // namespace
}  // namespace tov
