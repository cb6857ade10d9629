// IK round trips: FK of a random configuration, IK from a nearby seed, same pose (and, away from
// singularities, the same configuration).
#include <random>

#include <gtest/gtest.h>

#include "core/ik.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {
namespace {

class Ik : public test::MujocoTest {};

TEST_F(Ik, ViperRoundTripsFromPerturbedSeeds) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  ChainData data(chain);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  int converged = 0;
  for (int k = 0; k < 100; ++k) {
    const VecQ q_true = test::randomConfiguration(chain, rng, 0.2);
    forwardKinematics(chain, data, q_true);
    computeTcpBodyJacobian(chain, data);
    const Pose target = data.T_w_tcp;
    // Skip near-singular configurations, where the round trip is ill-posed.
    if (Eigen::JacobiSVD<Mat6Q>(data.J).singularValues().minCoeff() < 0.05) continue;
    VecQ q = q_true;
    for (int i = 0; i < 6; ++i) q[i] += noise(rng);
    const IkResult r = solveIk(chain, data, TaskSpace::spatial(), IkOptions{}, target, q);
    ASSERT_EQ(r.status, IkStatus::kConverged) << "config " << k << " error " << r.error;
    ++converged;
    EXPECT_LT(bodyPoseError(data.T_w_tcp, target).norm(), 1e-12);
    EXPECT_TRUE(test::matricesNear(q, q_true, 1e-9)) << "config " << k;
    EXPECT_LE(r.iterations, 10);
  }
  EXPECT_GT(converged, 50);
}

TEST_F(Ik, UnreachableTargetIsReportedNotFaked) {
  MjModelPtr m = loadModel(test::sourcePath("models/viper_s850.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp", "flange");
  ChainData data(chain);
  VecQ q = VecQ::Zero(6);
  q[4] = 0.5;
  const Pose far_away = makePose(Vec3(3.0, 0.0, 0.5), Mat3::Identity());
  const IkResult r = solveIk(chain, data, TaskSpace::spatial(), IkOptions{}, far_away, q);
  EXPECT_NE(r.status, IkStatus::kConverged);
  EXPECT_TRUE(q.allFinite());
}

TEST_F(Ik, PlanarArmPositionOnlyRoundTrip) {
  MjModelPtr m = loadModel(test::sourcePath("models/planar_2link.xml"));
  const Chain chain = chainFromMjcf(m.get(), "tcp");
  ChainData data(chain);
  VecQ q_true(2);
  q_true << 0.4, 1.1;
  forwardKinematics(chain, data, q_true);
  const Pose target = makePose(data.T_w_tcp.translation(), Mat3::Identity());  // orientation ignored
  VecQ q(2);
  q << 0.5, 1.0;
  const IkResult r = solveIk(chain, data, TaskSpace::planarXZ(), IkOptions{}, target, q);
  ASSERT_EQ(r.status, IkStatus::kConverged);
  EXPECT_TRUE(test::matricesNear(q, q_true, 1e-10));
}

}  // namespace
}  // namespace tov
