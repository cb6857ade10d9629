// The master device, the coupling and the TOV cue (paper eqs. 17-19).
#include <random>

#include <gtest/gtest.h>

#include "core/haptic_cue.hpp"
#include "core/master_device.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

TEST(MasterDevice, IsPassiveUnderALongRandomForceRun) {
  MasterDeviceParams p;
  MasterDeviceState s;
  MasterEnergy e;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 1e-3;
  Vec6 wrench = Vec6::Zero();
  for (int k = 0; k < 200000; ++k) {  // 200 s at 1 kHz
    if (k % 50 == 0)
      for (int i = 0; i < 6; ++i) wrench[i] = (i < 3 ? 8.0 : 0.5) * n(rng);
    stepMasterDevice(p, dt, wrench, s, &e);
    // Energy never exceeds the work done on the device by the applied forces.
    ASSERT_LE(e.kinetic, e.external_work + 1e-12) << "step " << k;
    ASSERT_GE(e.dissipated, -1e-12) << "step " << k;
  }
  EXPECT_GT(e.dissipated, 0.0);
  EXPECT_TRUE(s.twist.allFinite());
}

TEST(MasterDevice, MatchesTheClosedFormsOfFreeAndDampedMotion) {
  MasterDeviceParams p;
  p.damping_translation = 0.0;
  p.damping_rotation = 0.0;
  MasterDeviceState s;
  const double dt = 1e-3;
  const Vec6 F = (Vec6() << 0.5, 0, 0, 0, 0, 0).finished();
  for (int k = 0; k < 100; ++k) stepMasterDevice(p, dt, F, s);
  EXPECT_NEAR(s.twist[0], 0.5 / p.mass * 0.1, 1e-12);  // v = F t / m
  // Damped, unforced: v_k = v_0 (m / (m + dt b))^k, the implicit scheme's exact decay.
  MasterDeviceParams q;
  MasterDeviceState d;
  d.twist[1] = 0.2;
  for (int k = 0; k < 500; ++k) stepMasterDevice(q, dt, Vec6::Zero(), d);
  EXPECT_NEAR(d.twist[1], 0.2 * std::pow(q.mass / (q.mass + dt * q.damping_translation), 500), 1e-14);
}

TEST(MasterDevice, WorkspaceWallsStopTheHandle) {
  MasterDeviceParams p;
  MasterDeviceState s;
  const Vec6 push = (Vec6() << 0, 0, 5.0, 0, 0, 0).finished();
  for (int k = 0; k < 5000; ++k) stepMasterDevice(p, 1e-3, push, s);
  EXPECT_NEAR(s.T_mh.translation().z(), p.workspace_half_extent.z(), 1e-12);
  EXPECT_EQ(s.twist[2], 0.0);
}

TEST(Coupling, SlaveTwistIsLambdaTimesTheMasterTwist) {
  Coupling c{2.0, 0.5};
  const Vec6 master = (Vec6() << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6).finished();
  const Vec6 slave = c.slaveTwist(master);
  EXPECT_TRUE(test::matricesNear(slave.head<3>(), Vec3(2.0 * master.head<3>()), 1e-15));
  EXPECT_TRUE(test::matricesNear(slave.tail<3>(), Vec3(0.5 * master.tail<3>()), 1e-15));
}

TEST(Cue, PointsAlongTheNegativeGradientBeforeSaturation) {
  MasterDeviceParams device;
  CueGains gains;
  const Vec6 grad = (Vec6() << 16.3, -2.05, -1.81, -5.78, 9.80, 0.3).finished();
  const Mat3 R_mo = so3Exp(Vec3(0.1, -0.3, 0.7));
  const Cue cue = tovCue(grad, R_mo, gains, device);
  ASSERT_FALSE(cue.force_saturated || cue.torque_saturated);
  const Vec3 expected_f = -(R_mo * grad.head<3>());
  const Vec3 expected_t = -(R_mo * grad.tail<3>());
  EXPECT_GT(cue.wrench.head<3>().normalized().dot(expected_f.normalized()), 0.999);
  EXPECT_GT(cue.wrench.tail<3>().normalized().dot(expected_t.normalized()), 0.999);
  EXPECT_NEAR(cue.wrench.head<3>().norm(), gains.translation * grad.head<3>().norm(), 1e-12);
}

TEST(Cue, SaturatesAtTheDeviceLimitsKeepingTheDirection) {
  MasterDeviceParams device;
  CueGains gains{10.0, 10.0};
  const Vec6 grad = (Vec6() << 16.3, -2.05, -1.81, -5.78, 9.80, 0.3).finished();
  const Cue cue = tovCue(grad, Mat3::Identity(), gains, device);
  EXPECT_TRUE(cue.force_saturated && cue.torque_saturated);
  EXPECT_NEAR(cue.wrench.head<3>().norm(), device.max_force, 1e-12);
  EXPECT_NEAR(cue.wrench.tail<3>().norm(), device.max_torque, 1e-12);
  EXPECT_GT(cue.wrench.head<3>().normalized().dot(-grad.head<3>().normalized()), 1.0 - 1e-12);
}

}  // namespace
}  // namespace tov
