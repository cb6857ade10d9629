// Paper experiment 1 in the closed loop: a passive follower lets the TOV cue move the master;
// the slave follows in MuJoCo; H falls monotonically and the joint-velocity integral with it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "core/ik.hpp"
#include "mujoco_test.hpp"
#include "sim/haptic_loop.hpp"
#include "sim/trial_profile.hpp"

namespace tov {
namespace {

class PassiveFollowerLoop : public test::MujocoTest {};

struct HapticLoopResult {
  std::vector<HapticTraceRow> trace;
  int infeasible_ticks = 0;
};

/// The loop for config.duration from the arm's current state in `d`: a trace row after every
/// trace_every-th tick from the first, and the ticks whose cue TOV was infeasible.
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
  return result;
}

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
      (Vec6() << 0.06, 0.0, 0.06, 0.0, 0.0, 0.0).finished(), (Vec6() << -0.05, 0.02, 0.07, 0.0, 0.15, 0.0).finished(),
      (Vec6() << 0.0, -0.03, 0.06, 0.1, 0.0, 0.3).finished(), (Vec6() << 0.04, 0.03, 0.08, -0.1, -0.1, -0.4).finished(),
      (Vec6() << -0.02, 0.0, 0.05, 0.0, 0.2, 0.6).finished()};
  for (int k = 0; k < 5; ++k) {
    const Pose T_og0 = perturbGrasp(intuitive, starts[k]);
    mj_resetDataKeyframe(scene.model.get(), d, scene.home_key);
    ASSERT_TRUE(placeArm(scene, d, T_ro0 * T_og0, setup.seed_q)) << "start " << k;
    PassiveFollower follower;
    HapticLoopConfig cfg;
    cfg.duration = 4.0;
    cfg.trace_every = 250;  // every 0.25 s
    const HapticLoopResult r = runHapticLoop(scene, d, *path, setup.model, follower, cfg, sc.execution.controller);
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

/// The guided loop of experiment 1's start (5 cm along the box, 6 cm up) for `ticks` ticks, with a
/// profile; `cue_rate` as the scenario key (0: every slave change).
struct ProfiledLoop {
  TrialProfile profile;
  HapticLoopResult result;
};

ProfiledLoop runProfiledLoop(const ExecutionSetup& ex, bool cues, double cue_rate, long ticks, int trace_every) {
  const Scenario& sc = ex.scenario();
  mjData* d = ex.data.get();
  const Pose T_ro0 = ex.path->sample(0.0).T_ro;
  const Pose T_og0 = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.05, 0, 0.06, 0, 0, 0).finished());
  mj_resetDataKeyframe(ex.scene.model.get(), d, ex.scene.home_key);
  EXPECT_TRUE(placeArm(ex.scene, d, T_ro0 * T_og0, ex.tov.seed_q));
  PassiveFollower follower;
  HapticLoopConfig cfg;
  cfg.cues = cues;
  cfg.cue_rate = cue_rate;
  cfg.trace_every = trace_every;
  HapticLoop loop(ex.scene, d, *ex.path, ex.tov.model, follower, cfg, sc.execution.controller);
  ProfiledLoop out;
  loop.setProfile(&out.profile);
  for (long k = 0; k < ticks; ++k) {
    loop.tick();
    if (trace_every > 0 && k % trace_every == 0) out.result.trace.push_back(loop.traceRow());
  }
  return out;
}

class CueSchedule : public test::MujocoTest {
 protected:
  CueSchedule() {
    Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T1.yaml"));
    sc.tov.samples = 20;
    sc.tov.report_min_singular_value = false;
    ex_ = std::make_unique<ExecutionSetup>(makeExecutionSetup(sc));
  }
  std::unique_ptr<ExecutionSetup> ex_;
};

TEST_F(CueSchedule, TheCueIsEvaluatedOncePerChangeOfTheSlavesState) {
  const ProfiledLoop r = runProfiledLoop(*ex_, true, 0.0, 2000, 0);
  const long ticks_per_step = std::lround(ex_->scene.model->opt.timestep * 1000.0);
  ASSERT_GT(ticks_per_step, 1);
  EXPECT_EQ(r.profile.physics_steps, 2000 / ticks_per_step);
  // The first tick, then the first tick after each step (the last step is not seen).
  EXPECT_EQ(r.profile.cue_evaluations, r.profile.physics_steps);
  expectNoDataWarnings(ex_->data.get());
}

TEST_F(CueSchedule, ASkippedEvaluationWouldHaveGivenTheSameCue) {
  // Between two MuJoCo steps the slave does not move, so the loop keeps its last evaluation: a
  // fresh one (continuation, not warm) at the grasp the loop holds gives the same gradient.
  const Scenario& sc = ex_->scenario();
  mjData* d = ex_->data.get();
  const Pose T_ro0 = ex_->path->sample(0.0).T_ro;
  mj_resetDataKeyframe(ex_->scene.model.get(), d, ex_->scene.home_key);
  ASSERT_TRUE(placeArm(ex_->scene, d,
                       T_ro0 * perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.05, 0, 0.06, 0, 0, 0).finished()),
                       ex_->tov.seed_q));
  PassiveFollower follower;
  HapticLoop loop(ex_->scene, d, *ex_->path, ex_->tov.model, follower, HapticLoopConfig{}, sc.execution.controller);
  TovData fresh(ex_->scene.chain, ex_->tov.model);
  for (int k = 0; k < 600; ++k) {
    loop.tick();
    if (k % 50 != 1) continue;
    evaluateTov(ex_->scene.chain, ex_->tov.model, fresh, loop.grasp(), armQ(ex_->scene, d));
    ASSERT_TRUE(fresh.feasible && loop.tov().feasible);
    EXPECT_LT((fresh.grad - loop.tov().grad).norm(), 1e-6 * fresh.grad.norm()) << "tick " << k;
    EXPECT_NEAR(fresh.H, loop.tov().H, 1e-9 * fresh.H) << "tick " << k;
  }
}

TEST_F(CueSchedule, AMultiRateCueEvaluatesAtItsRate) {
  const ProfiledLoop r = runProfiledLoop(*ex_, true, 50.0, 2000, 0);
  EXPECT_EQ(r.profile.cue_evaluations, 2000 / 20);  // every 20 ticks (20 ms), on a slave step
}

TEST_F(CueSchedule, WithoutCuesOnlyTraceRowsEvaluateTheTov) {
  EXPECT_EQ(runProfiledLoop(*ex_, false, 0.0, 2000, 0).profile.cue_evaluations, 0);
  const ProfiledLoop traced = runProfiledLoop(*ex_, false, 0.0, 2000, 20);
  EXPECT_EQ(traced.profile.cue_evaluations, 2000 / 20);
  for (const HapticTraceRow& row : traced.result.trace) {
    EXPECT_TRUE(row.feasible);
    EXPECT_GT(row.H, 0.0);
    EXPECT_TRUE(row.cue.isZero());
  }
}

// What the device renders (HapticLoop::rendered), checked against the cue of the same loop: the
// same bits by default; a linear fade over ramp_in; no torque on a device without torque channels
// (each such tick counted, the largest torque kept); nothing, and a slave that holds still, while
// the clutch is engaged, which re-centres the simulated handle.
class RenderedCue : public test::MujocoTest {};

TEST_F(RenderedCue, RampChannelsAndClutchShapeTheCueAsTheDeviceRendersIt) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T1.yaml"));
  sc.tov.samples = 20;
  sc.tov.report_min_singular_value = false;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  const Scene& scene = ex.scene;
  mjData* d = ex.data.get();
  const Pose T_ro0 = ex.path->sample(0.0).T_ro;
  const Pose start = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.06, 0.0, 0.06, 0.1, 0.0, 0.3).finished());
  const auto run = [&](HapticLoopConfig cfg, long ticks, auto&& each) {
    mj_resetDataKeyframe(scene.model.get(), d, scene.home_key);
    ASSERT_TRUE(placeArm(scene, d, T_ro0 * start, ex.tov.seed_q));
    PassiveFollower follower;
    HapticLoop loop(scene, d, *ex.path, ex.tov.model, follower, cfg, sc.execution.controller);
    for (long k = 0; k < ticks; ++k) {
      loop.tick();
      each(loop, k);
    }
  };
  HapticLoopConfig plain;
  plain.duration = 1.0;
  run(plain, 300, [](HapticLoop& loop, long) {
    ASSERT_EQ(loop.rendered(), loop.cue().wrench) << "by default the cue as it is";
    EXPECT_EQ(loop.droppedTorqueTicks(), 0);
  });

  HapticLoopConfig ramp = plain;
  ramp.ramp_in = 0.2;  // s
  run(ramp, 300, [](HapticLoop& loop, long) {
    const double t = loop.time() - 1e-3, scale = std::min(1.0, t / 0.2);  // the tick's time
    ASSERT_LT((loop.rendered() - scale * loop.cue().wrench).norm(), 1e-12 * (1.0 + loop.cue().wrench.norm())) << t;
  });

  HapticLoopConfig force_only = plain;
  force_only.device.torque_channels = 0;
  double peak = 0.0;
  long with_torque = 0;
  run(force_only, 300, [&](HapticLoop& loop, long) {
    const Vec6 w = loop.rendered();
    ASSERT_TRUE(w.tail<3>().isZero(0.0));
    ASSERT_EQ(w.head<3>(), loop.cue().wrench.head<3>());
    const double tau = loop.cue().wrench.tail<3>().norm();
    with_torque += tau > 0.0;
    peak = std::max(peak, tau);
    EXPECT_EQ(loop.droppedTorqueTicks(), with_torque);
    EXPECT_EQ(loop.droppedTorquePeak(), peak);
  });
  EXPECT_GT(with_torque, 100) << "the cue has a torque to drop";

  Vec3 tcp_at_clutch = Vec3::Zero();
  run(plain, 600, [&](HapticLoop& loop, long k) {
    if (k == 199) {
      EXPECT_GT(loop.master().T_mh.translation().norm(), 1e-4) << "the cue has moved the handle";
      loop.setClutch(true);
      EXPECT_TRUE(loop.master().T_mh.isApprox(Pose::Identity())) << "engaging re-centres the simulated handle";
      tcp_at_clutch = (T_ro0 * loop.grasp()).translation();
    }
    if (k >= 200 && k < 400) {
      ASSERT_TRUE(loop.rendered().isZero(0.0));
      EXPECT_LT(((T_ro0 * loop.grasp()).translation() - tcp_at_clutch).norm(), 1e-3) << "the slave holds";
    }
    if (k == 399) loop.setClutch(false);
    if (k >= 400) {
      ASSERT_EQ(loop.rendered(), loop.cue().wrench);
    }
  });
  // With a ramp, the cue fades in again after the clutch is released.
  run(ramp, 600, [&](HapticLoop& loop, long k) {
    if (k == 299) loop.setClutch(true);
    if (k == 399) loop.setClutch(false);
    if (k >= 400 && k < 600) {
      const double since = (k - 400) * 1e-3, scale = std::min(1.0, since / 0.2);
      ASSERT_LT((loop.rendered() - scale * loop.cue().wrench).norm(), 1e-12 * (1.0 + loop.cue().wrench.norm())) << k;
    }
  });
  expectNoDataWarnings(d);
}

}  // namespace
}  // namespace tov
