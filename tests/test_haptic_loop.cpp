// Paper experiment 1 in the closed loop: a passive follower lets the TOV cue move the master;
// the slave follows in MuJoCo; H falls monotonically and the joint-velocity integral with it.
#include <gtest/gtest.h>

#include "core/ik.hpp"
#include "sim/execution_setup.hpp"
#include "sim/haptic_loop.hpp"
#include "sim/scenario.hpp"
#include "sim/tov_setup.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

class PassiveFollowerLoop : public test::MujocoTest {};

TEST_F(PassiveFollowerLoop, HFallsMonotonicallyFromFiveStartingGrasps) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T1.yaml"));
  sc.tov.samples = 50;
  sc.tov.report_min_singular_value = false;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  const TovSetup& setup = ex.tov;
  const Scene& scene = ex.scene;
  const auto& path = ex.path;
  mjData* d = ex.data.get();
  const Pose T_ro0 = path->sample(0.0).T_ro;
  const Pose intuitive = poseFromArray(sc.grasp);

  // Poor starting grasps near the object, the gripper above it (fingertips clear of the box).
  const Vec6 starts[5] = {
      (Vec6() << 0.06, 0.0, 0.06, 0.0, 0.0, 0.0).finished(),   (Vec6() << -0.05, 0.02, 0.07, 0.0, 0.15, 0.0).finished(),
      (Vec6() << 0.0, -0.03, 0.06, 0.1, 0.0, 0.3).finished(),  (Vec6() << 0.04, 0.03, 0.08, -0.1, -0.1, -0.4).finished(),
      (Vec6() << -0.02, 0.0, 0.05, 0.0, 0.2, 0.6).finished()};
  for (int k = 0; k < 5; ++k) {
    const Pose T_og0 = perturbGrasp(intuitive, starts[k]);
    mj_resetDataKeyframe(scene.model.get(), d, scene.home_key);
    ASSERT_TRUE(placeArm(scene, d, T_ro0 * T_og0, setup.seed_q)) << "start " << k;
    PassiveFollower follower;
    HapticLoopConfig cfg;
    cfg.duration = 4.0;
    cfg.trace_every = 250;  // every 0.25 s
    const HapticLoopResult r =
        runHapticLoop(scene, d, *path, setup.model, follower, cfg, sc.execution.controller);
    ASSERT_GE(r.trace.size(), 10u);
    EXPECT_EQ(r.infeasible_ticks, 0) << "start " << k;
    for (size_t i = 1; i < r.trace.size(); ++i) {
      EXPECT_LT(r.trace[i].H, r.trace[i - 1].H) << "start " << k << " at t = " << r.trace[i].t;
    }
    EXPECT_LT(r.trace.back().joint_velocity_integral, r.trace.front().joint_velocity_integral) << "start " << k;
    std::printf("[ start %d ] H %.4f -> %.4f, joint-velocity integral %.4f -> %.4f rad\n", k, r.trace.front().H,
                r.trace.back().H, r.trace.front().joint_velocity_integral, r.trace.back().joint_velocity_integral);
  }
  expectNoDataWarnings(d);
}

}  // namespace
}  // namespace tov
