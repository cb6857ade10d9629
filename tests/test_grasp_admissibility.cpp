// Grasp admissibility of a parallel-jaw grasp on the paper's box, against hand-worked cases, and
// the projection onto the admissible set: always admissible, the identity on admissible grasps.
#include <random>

#include <gtest/gtest.h>

#include "core/grasp_admissibility.hpp"
#include "core/tov.hpp"
#include "core/units.hpp"

namespace tov {
namespace {

constexpr double kDeg = degToRad(1.0);

class GraspAdmissibilityTest : public ::testing::Test {
 protected:
  // The 20 x 5 x 5 cm box lying on the table (centre 2.5 cm up), the Viper's gripper.
  GraspAdmissibility problem_ =
      makeGraspAdmissibility(Vec3(0.20, 0.05, 0.05), makePose(Vec3(0.6, -0.1, 0.025), Mat3::Identity()), 0.0);
  // Top-down at the centre, fingers across the width: R_og = R_y(pi).
  Pose intuitive_ = makePose(Vec3::Zero(), so3Exp(Vec3(0, kPi, 0)));
  GraspFault fault(const Pose& T) const { return checkGrasp(problem_, T).fault; }
};

TEST_F(GraspAdmissibilityTest, HandWorkedCases) {
  EXPECT_FALSE(GraspCheck{}.admissible());  // a grasp never checked is not admissible
  EXPECT_EQ(fault(intuitive_), GraspFault::kNone);
  EXPECT_EQ(checkGrasp(problem_, intuitive_).face_axis, 1);
  // Fingertips 2 cm past the TCP, the TCP 2.5 cm above the table: 5 mm left, exactly the clearance.
  EXPECT_NEAR(checkGrasp(problem_, intuitive_).table_height, 0.005, 1e-12);
  // Along the box (x) the TCP may go 5 cm from the centre (the grip's torque); with that limit
  // lifted, to 10 cm - 5 mm, past which the pads miss the end faces.
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0.049, 0, 0.01, 0, 0, 0).finished())), GraspFault::kNone);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0.051, 0, 0.01, 0, 0, 0).finished())),
            GraspFault::kOutsideExtent);
  GraspAdmissibility long_reach = problem_;
  long_reach.limits.max_centre_offset = 1.0;
  EXPECT_EQ(checkGrasp(long_reach, perturbGrasp(intuitive_, (Vec6() << 0.094, 0, 0.01, 0, 0, 0).finished())).fault,
            GraspFault::kNone);
  EXPECT_EQ(checkGrasp(long_reach, perturbGrasp(intuitive_, (Vec6() << 0.096, 0, 0.01, 0, 0, 0).finished())).fault,
            GraspFault::kOutsideExtent);
  // Across the width: open pads 4 cm from the TCP, faces 2.5 cm: 1.5 cm of offset, less the 5 mm
  // clearance.
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0.0099, 0, 0, 0, 0).finished())), GraspFault::kNone);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0.0101, 0, 0, 0, 0).finished())), GraspFault::kOpening);
  // Turned 90 deg about the vertical: the fingers would close across the 20 cm length.
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0, 0, 0, 90 * kDeg).finished())),
            GraspFault::kNoGraspableFaces);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0, 0, 0, 14 * kDeg).finished())), GraspFault::kNone);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0, 0, 0, 16 * kDeg).finished())),
            GraspFault::kNoGraspableFaces);
  // Fingers across the top and bottom faces (closing axis vertical) would need a sideways
  // approach: not a graspable pair from above.
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0, 90 * kDeg, 0, 0).finished())),
            GraspFault::kNoGraspableFaces);
  // Rolled 20 deg about x_g (fingers still across the width within 15 deg? no: 20 > 15).
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0.01, 20 * kDeg, 0, 0).finished())),
            GraspFault::kNoGraspableFaces);
  // Tilted 27 deg about the closing axis at mid-height: a fingertip corner dips into the table
  // (2 cm cos 27 + 1.2 cm sin 27 = 2.33 cm below the TCP, which is 2.5 cm up); 1 cm higher is fine.
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0, 0, 27 * kDeg, 0).finished())),
            GraspFault::kTableCollision);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0.01, 0, 27 * kDeg, 0).finished())), GraspFault::kNone);
  EXPECT_EQ(fault(perturbGrasp(intuitive_, (Vec6() << 0, 0, 0.02, 0, 61 * kDeg, 0).finished())),
            GraspFault::kApproachTilt);
}

TEST_F(GraspAdmissibilityTest, ProjectionIsAdmissibleAndTheIdentityOnAdmissibleGrasps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int already = 0;
  for (int k = 0; k < 2000; ++k) {
    // Half the samples wide (mostly inadmissible), half narrow (many admissible).
    const double scale = k % 2 == 0 ? 1.0 : 0.12;
    Vec6 x;
    x << 0.15 * u(rng), 0.05 * u(rng), 0.08 * u(rng), 1.2 * u(rng), 1.2 * u(rng), 1.2 * u(rng);
    x *= scale;
    const Pose T = perturbGrasp(intuitive_, x);
    const Pose P = projectGrasp(problem_, T);
    const GraspCheck c = checkGrasp(problem_, P);
    ASSERT_TRUE(c.admissible()) << "sample " << k << ": " << graspFaultName(c.fault) << " x = " << x.transpose();
    EXPECT_LT((P.linear() * P.linear().transpose() - Mat3::Identity()).norm(), 1e-12);
    // Projecting twice changes nothing.
    const Pose PP = projectGrasp(problem_, P);
    EXPECT_LT((PP.matrix() - P.matrix()).norm(), 1e-15);
    if (checkGrasp(problem_, T).admissible()) {
      ++already;
      EXPECT_LT((P.matrix() - T.matrix()).norm(), 1e-15);
    } else if (scale < 1.0) {
      // Near the admissible set the projection is local: it turns the grasp no further than the
      // intuitive grasp (admissible) is from it.
      EXPECT_LE(so3Log(T.linear().transpose() * P.linear()).norm(), x.tail<3>().norm() + 1e-9)
          << "x = " << x.transpose();
    }
  }
  EXPECT_GT(already, 20);  // the sample reaches both sides of the boundary
}

TEST_F(GraspAdmissibilityTest, NothingFitsAGripperTooSmall) {
  GraspAdmissibility small = problem_;
  small.gripper.max_opening = 0.04;
  EXPECT_EQ(checkGrasp(small, intuitive_).fault, GraspFault::kNoGraspableFaces);
  EXPECT_LT((projectGrasp(small, intuitive_).matrix() - intuitive_.matrix()).norm(), 1e-15);
}

}  // namespace
}  // namespace tov
