// TOV on the paper's 2-link planar arm against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "core/tov.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {
namespace {

constexpr double kL1 = 1.0, kL2 = 1.0;  // models/planar_2link.xml

/// World-frame (x, z) position Jacobian of the 2-link arm, q positive from x towards z.
Eigen::Matrix2d closedFormJacobian(double q1, double q2) {
  Eigen::Matrix2d J;
  J << -kL1 * std::sin(q1) - kL2 * std::sin(q1 + q2), -kL2 * std::sin(q1 + q2),
      kL1 * std::cos(q1) + kL2 * std::cos(q1 + q2), kL2 * std::cos(q1 + q2);
  return J;
}

/// Closed-form IK of the 2-link arm, elbow sign `elbow` (+1 or -1).
Eigen::Vector2d closedFormIk(double x, double z, double elbow) {
  const double c2 = (x * x + z * z - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
  const double q2 = elbow * std::acos(c2);
  const double q1 = std::atan2(z, x) - std::atan2(kL2 * std::sin(q2), kL1 + kL2 * std::cos(q2));
  return {q1, q2};
}

class PlanarTov : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    model_ = loadModel(test::sourcePath("models/planar_2link.xml"));
    chain_ = chainFromMjcf(model_.get(), "tcp");
  }
  MjModelPtr model_;
  Chain chain_;
};

TEST_F(PlanarTov, IntegrandEqualsClosedFormOnAVerticalLine) {
  // Paper Fig. 2: the end effector follows a vertical line from bottom to top.
  const Vec3 start(1.2, 0.0, -0.6), rise(0.0, 0.0, 1.2);
  ScrewPath path(makePose(start, Mat3::Identity()), rise, Vec3::UnitZ(), 0.0);
  TovOptions options;
  options.task = TaskSpace::planarXZ();
  options.samples = 41;
  const TovModel model = makeTovModel(path, options);
  TovData data(chain_, model);
  const Eigen::Vector2d q0 = closedFormIk(start.x(), start.z(), +1.0);
  VecQ seed(2);
  seed << q0[0] + 0.05, q0[1] - 0.05;
  evaluateTov(chain_, model, data, Pose::Identity(), seed);
  ASSERT_TRUE(data.feasible) << infeasibilityName(data.reason) << " at s = " << data.failed_s;

  const Eigen::Vector2d u_bar(0.0, 1.0);  // world (x, z) direction of motion
  double H_cf = 0.0;
  for (int i = 0; i < options.samples; ++i) {
    const double s = model.s[i];
    const Eigen::Vector2d q_cf = closedFormIk(start.x(), start.z() + s * rise.z(), +1.0);
    EXPECT_NEAR(data.q[i][0], q_cf[0], 1e-10);
    EXPECT_NEAR(data.q[i][1], q_cf[1], 1e-10);
    const double h_cf = (closedFormJacobian(q_cf[0], q_cf[1]).inverse() * u_bar).squaredNorm();
    EXPECT_NEAR(data.h[i], h_cf, 1e-10 * h_cf) << "s = " << s;
    EXPECT_NEAR(data.radius[i], 1.0 / std::sqrt(h_cf), 1e-10);
    // |dq/ds| = |J^-1 dp/ds| with |dp/ds| = 1.2.
    EXPECT_NEAR(data.joint_speed[i], 1.2 * std::sqrt(h_cf), 1e-9);
    H_cf += model.weight[i] * h_cf;
  }
  EXPECT_NEAR(data.H, H_cf, 1e-10 * H_cf);
}

TEST_F(PlanarTov, GradientMatchesFiniteDifferencesInThePlane) {
  // Paper Fig. 3 flavour: an object on a half circle, grasped off its centre.
  std::vector<Pose> poses;
  for (int k = 0; k <= 8; ++k) {
    const double a = M_PI * k / 8.0;
    poses.push_back(makePose(Vec3(0.9 + 0.4 * std::cos(a), 0.0, 0.5 * std::sin(a)), Mat3::Identity()));
  }
  PiecewisePath path(poses);
  TovOptions options;
  options.task = TaskSpace::planarXZ();
  options.samples = 81;
  const TovModel model = makeTovModel(path, options);
  TovData data(chain_, model), scratch(chain_, model);
  const Pose T_og = makePose(Vec3(0.05, 0.0, 0.1), Mat3::Identity());
  const Eigen::Vector2d q0 = closedFormIk(1.35, 0.1, +1.0);
  VecQ seed(2);
  seed << q0[0], q0[1];
  evaluateTov(chain_, model, data, T_og, seed);
  ASSERT_TRUE(data.feasible) << infeasibilityName(data.reason);
  Vec6 fd;
  ASSERT_TRUE(finiteDifferenceGradient(chain_, model, data, scratch, T_og, seed, 1e-6, fd));
  for (int k : {0, 2, 4}) {  // x, z translation and rotation about y: the in-plane components
    EXPECT_NEAR(data.grad[k], fd[k], 1e-6 * fd.norm()) << "component " << k;
  }
}

}  // namespace
}  // namespace tov
