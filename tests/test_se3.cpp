#include <random>

#include <gtest/gtest.h>

#include "core/se3.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

TEST(Se3, ExpLogRoundTrip) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    Vec3 w(u(rng), u(rng), u(rng));
    w *= (k % 2 ? 3.1 : 1e-7) / std::max(w.norm(), 1e-12) * std::abs(u(rng));
    EXPECT_TRUE(test::matricesNear(so3Log(so3Exp(w)), w, 1e-12));
  }
}

TEST(Se3, ExpMatchesAngleAxisAndIsOrthonormal) {
  const Vec3 w(0.3, -1.2, 0.7);
  const Mat3 R = so3Exp(w);
  EXPECT_TRUE(test::matricesNear(R, Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix(), 1e-15));
  EXPECT_TRUE(test::matricesNear(R.transpose() * R, Mat3::Identity(), 1e-15));
}

TEST(Se3, AdIsTheLieBracketOfTwists) {
  // [A, B] of se(3) elements as 4x4 matrices equals the hat of ad(A) B.
  auto hat = [](const Vec6& V) {
    Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
    X.topLeftCorner<3, 3>() = skew(V.tail<3>());
    X.topRightCorner<3, 1>() = V.head<3>();
    return X;
  };
  Vec6 A, B;
  A << 0.1, -0.4, 0.3, 0.7, -0.2, 0.5;
  B << -0.3, 0.2, 0.9, -0.1, 0.6, 0.4;
  const Eigen::Matrix4d bracket = hat(A) * hat(B) - hat(B) * hat(A);
  EXPECT_TRUE(test::matricesNear(hat(ad(A) * B), bracket, 1e-15));
}

TEST(Se3, PoseArrayRoundTripUsesNonNegativeQw) {
  const Pose7 p{0.1, -0.2, 0.3, -0.5, 0.5, -0.5, 0.5};
  const Pose7 back = poseToArray(poseFromArray(p));
  EXPECT_NEAR(back[3], 0.5, 1e-15);
  EXPECT_NEAR(back[4], -0.5, 1e-15);
  EXPECT_NEAR(back[0], 0.1, 1e-15);
}

TEST(Se3, BodyPoseErrorVanishesOnlyAtTheTarget) {
  const Pose T = makePose(Vec3(0.1, 0.2, 0.3), so3Exp(Vec3(0.2, -0.1, 0.4)));
  EXPECT_LT(bodyPoseError(T, T).norm(), 1e-15);
  const Pose T2 = makePose(Vec3(0.1, 0.2, 0.31), T.linear());
  EXPECT_NEAR(bodyPoseError(T, T2).norm(), 0.01, 1e-12);
}

}  // namespace
}  // namespace tov
