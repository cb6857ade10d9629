// Object paths: exact twists against central differences of the poses.
#include <gtest/gtest.h>

#include "core/object_path.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

/// Twist per unit s in the object frame from central differences of T_ro(s).
Vec6 numericTwist(const ObjectPath& path, double s, double ds = 1e-6) {
  const Pose Tp = path.sample(s + ds).T_ro, Tm = path.sample(s - ds).T_ro;
  const Pose T = path.sample(s).T_ro;
  Vec6 V;
  V.head<3>() = T.linear().transpose() * (Tp.translation() - Tm.translation()) / (2 * ds);
  V.tail<3>() = so3Log(Tm.linear().transpose() * Tp.linear()) / (2 * ds);
  return V;
}

const Pose kStart = makePose(Vec3(0.6, -0.1, 0.025), so3Exp(Vec3(0.0, 0.0, 0.3)));

TEST(ObjectPath, ScrewPathEndpointsAndTwist) {
  const double angle = M_PI / 2;
  ScrewPath path(kStart, Vec3(0.0, 0.25, 0.15), Vec3(0, 1, 0), angle);
  EXPECT_TRUE(test::matricesNear(path.sample(0.0).T_ro.matrix(), kStart.matrix(), 1e-15));
  const Pose end = path.sample(1.0).T_ro;
  EXPECT_TRUE(test::matricesNear(end.translation(), Vec3(0.6, 0.15, 0.175), 1e-15));
  EXPECT_TRUE(test::matricesNear(Mat3(end.linear()), Mat3(so3Exp(Vec3(0, angle, 0)) * kStart.linear()), 1e-15));
  for (double s : {0.1, 0.37, 0.5, 0.9}) {
    EXPECT_TRUE(test::matricesNear(path.sample(s).V_o, numericTwist(path, s), 1e-8)) << "s = " << s;
  }
}

TEST(ObjectPath, PiecewisePathPassesThroughWaypointsWithExactTwists) {
  const Pose p1 = makePose(Vec3(0.6, 0.0, 0.2), so3Exp(Vec3(0, 0, 0.8)));
  const Pose p2 = makePose(Vec3(0.4, 0.2, 0.3), so3Exp(Vec3(0.5, 0, 0.8)));
  PiecewisePath path({kStart, p1, p2}, {0.0, 0.4, 1.0});
  EXPECT_TRUE(test::matricesNear(path.sample(0.4).T_ro.matrix(), p1.matrix(), 1e-14));
  EXPECT_TRUE(test::matricesNear(path.sample(1.0).T_ro.matrix(), p2.matrix(), 1e-14));
  for (double s : {0.1, 0.3, 0.55, 0.8}) {
    EXPECT_TRUE(test::matricesNear(path.sample(s).V_o, numericTwist(path, s), 1e-7)) << "s = " << s;
  }
}

TEST(ObjectPath, ArcPathRunsAHalfCircleKeepingItsOrientation) {
  // Centre 0.2 m from the start along -x, half a turn about world y.
  const Vec3 centre = kStart.translation() - Vec3(0.2, 0.0, 0.0);
  ArcPath path(kStart, centre, Vec3(0, 1, 0), M_PI);
  const Pose end = path.sample(1.0).T_ro;
  EXPECT_TRUE(test::matricesNear(end.translation(), Vec3(centre.x() - 0.2, centre.y(), centre.z()), 1e-15));
  EXPECT_TRUE(test::matricesNear(Mat3(end.linear()), Mat3(kStart.linear()), 1e-15));
  for (double s : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    EXPECT_NEAR((path.sample(s).T_ro.translation() - centre).norm(), 0.2, 1e-15) << "s = " << s;
    const double ds = s == 0.0 || s == 1.0 ? 0.0 : 1e-6;
    if (ds > 0) {
      EXPECT_TRUE(test::matricesNear(path.sample(s).V_o, numericTwist(path, s), 1e-8)) << "s = " << s;
    }
    EXPECT_NEAR(path.sample(s).V_o.head<3>().norm(), 0.2 * M_PI, 1e-12);  // constant speed pi r
  }
  EXPECT_THROW(ArcPath(kStart, kStart.translation(), Vec3(0, 1, 0), M_PI), std::invalid_argument);
}

TEST(ObjectPath, RejectsPathsThatDoNotMove) {
  EXPECT_THROW(ScrewPath(kStart, Vec3::Zero(), Vec3(0, 0, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(PiecewisePath({kStart, kStart}), std::invalid_argument);
  EXPECT_THROW(PiecewisePath({kStart}), std::invalid_argument);
}

}  // namespace
}  // namespace tov
