// The joint path (core/joint_path.hpp) on the square Viper and the redundant Panda: the resolution
// each chain gets, FK of every sample against its target, J dq/ds = u, u against differences of
// the TCP path, dq/ds against central differences of the followed path, the TOV's closed-form
// dq/ds against jointVelocity, and a jump in the object path caught as an IK branch change.
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/joint_path.hpp"
#include "core/tov.hpp"
#include "core/units.hpp"
#include "panda_test.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {
namespace {

using test::matricesNear;

/// A screw path whose object, from s = 0.5 on, is displaced by `jump` (world frame, m): the TCP
/// target leaps between two samples while the twist per unit s stays the screw's.
class JumpingPath final : public ObjectPath {
 public:
  JumpingPath(const ScrewPath& path, const Vec3& jump) : path_(path), jump_(jump) {}
  PathSample sample(double s) const override {
    PathSample p = path_.sample(s);
    if (s >= 0.5) p.T_ro.translation() += jump_;
    return p;
  }

 private:
  ScrewPath path_;
  Vec3 jump_;
};

/// The joint path's model on `path` at n samples, continuation options `options`.
JointPathModel sampledModel(const ObjectPath& path, int n, const JointPathOptions& options) {
  TovOptions tov;
  static_cast<JointPathOptions&>(tov) = options;
  tov.samples = n;
  return makeTovModel(path, tov);
}

/// One arm, a path in front of it, a grasp and the seed of q(0).
struct Arm {
  Chain chain;
  std::unique_ptr<ScrewPath> path;
  Pose T_og;
  VecQ seed;
};

class JointPath : public test::PandaTest {
 protected:
  void SetUp() override {
    test::PandaTest::SetUp();
    viper_model_ = loadModel(test::sourcePath("models/viper_s850_robot.xml"));
    // The Viper: the box of the exp2 scenes lifted and carried sideways while it turns 60 deg
    // about z, held from above at its centre; seed on scenarios/bases' branch.
    viper_.chain = chainFromMjcf(viper_model_.get(), "tcp", "flange");
    viper_.path = std::make_unique<ScrewPath>(poseFromArray({0.60, -0.20, 0.025, 1, 0, 0, 0}), Vec3(0.0, 0.35, 0.15),
                                              Vec3::UnitZ(), degToRad(60.0));
    viper_.T_og = poseFromArray({0, 0, 0, 0, 0, 1, 0});
    viper_.seed = VecQ(6);
    const double deg[6] = {-18.4, -38.1, 190.0, 0.0, 28.1, -18.4};
    for (int i = 0; i < 6; ++i) viper_.seed[i] = degToRad(deg[i]);
    // The Panda: tests/test_tov_redundant.cpp's T3 (carried and turned 90 deg about z), from
    // Franka's ready pose, with the joint-centring term on.
    panda_.chain = chain_;
    panda_.path = std::make_unique<ScrewPath>(makePose(Vec3(0.45, -0.15, 0.15), Mat3::Identity()),
                                              Vec3(0.05, 0.25, 0.15), Vec3::UnitZ(), degToRad(90.0));
    panda_.T_og = makePose(Vec3::Zero(), Mat3(Eigen::AngleAxisd(kPi, Vec3::UnitX())));
    panda_.seed = VecQ(7);
    panda_.seed << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
    panda_options_.null_space_gain = 5.0;
  }

  /// The largest |dq/ds - central difference of q| over the interior samples of the path followed
  /// at n samples, relative to the largest |dq/ds|.
  static double centralDifferenceError(const Arm& arm, int n, const JointPathOptions& options) {
    const JointPathModel model = sampledModel(*arm.path, n, options);
    JointPathData data(arm.chain, model);
    EXPECT_TRUE(followJointPath(arm.chain, model, data, arm.T_og, arm.seed))
        << infeasibilityName(data.reason) << " at s = " << data.failed_s;
    double worst = 0.0, largest = 0.0;
    for (int i = 1; i + 1 < n; ++i) {
      const VecQ fd = (data.q[i + 1] - data.q[i - 1]) / (model.s[i + 1] - model.s[i - 1]);
      worst = std::max(worst, (fd - data.dq_ds[i]).cwiseAbs().maxCoeff());
      largest = std::max(largest, data.dq_ds[i].cwiseAbs().maxCoeff());
    }
    return worst / largest;
  }

  MjModelPtr viper_model_;
  Arm viper_, panda_;
  JointPathOptions viper_options_, panda_options_;
};

TEST_F(JointPath, TheResolutionIsChosenFromTheJointsAgainstTheTask) {
  EXPECT_EQ(jointResolution(viper_.chain, TaskSpace::spatial()), JointResolution::kSquare);
  EXPECT_EQ(jointResolution(panda_.chain, TaskSpace::spatial()), JointResolution::kRedundant);
  const Chain planar = chainFromMjcf(loadModel(test::sourcePath("models/planar_2link.xml")).get(), "tcp");
  EXPECT_EQ(jointResolution(planar, TaskSpace::planarXZ()), JointResolution::kSquare);
  EXPECT_FALSE(jointResolution(planar, TaskSpace::spatial()));
  EXPECT_FALSE(jointResolution(viper_.chain, TaskSpace::planarXZ()));
  EXPECT_FALSE(jointResolution(panda_.chain, TaskSpace::planarXZ()));
  // The data choose it once, from the chain and the model's task; a pairing without one is refused.
  const JointPathModel model = sampledModel(*viper_.path, 11, viper_options_);
  EXPECT_EQ(JointPathData(viper_.chain, model).resolution, JointResolution::kSquare);
  EXPECT_EQ(JointPathData(panda_.chain, model).resolution, JointResolution::kRedundant);
  EXPECT_THROW(JointPathData(planar, model), std::invalid_argument);
}

TEST_F(JointPath, EverySampleReachesItsTargetAndResolvesItsTwist) {
  for (const Arm* arm : {&viper_, &panda_}) {
    const JointPathOptions& options = arm == &viper_ ? viper_options_ : panda_options_;
    const JointPathModel model = sampledModel(*arm->path, 101, options);
    JointPathData data(arm->chain, model);
    ASSERT_TRUE(followJointPath(arm->chain, model, data, arm->T_og, arm->seed))
        << arm->chain.dof() << " joints: " << infeasibilityName(data.reason) << " at s = " << data.failed_s;
    ASSERT_EQ(data.evaluated, 101);
    ChainData cd(arm->chain);
    double worst_twist = 0.0;
    for (int i = 0; i < 101; ++i) {
      forwardKinematics(arm->chain, cd, data.q[i]);
      computeTcpBodyJacobian(arm->chain, cd);
      const Pose target = model.path[i].T_ro * arm->T_og;
      EXPECT_TRUE(matricesNear(data.T_rg[i].matrix(), target.matrix(), 1e-15)) << "sample " << i;
      EXPECT_TRUE(matricesNear(cd.T_w_tcp.matrix(), data.T_rg[i].matrix(), 1e-10)) << "sample " << i;
      // J dq/ds = u (the redundant resolution's N k lies in J's kernel).
      EXPECT_TRUE(matricesNear(cd.J * data.dq_ds[i], data.u[i], 1e-10 * data.u[i].norm())) << "sample " << i;
      // u: the TCP's body twist per unit s, against a central difference of the target path.
      const double h = 1e-6, s = model.s[i];
      const Pose before = arm->path->sample(std::max(0.0, s - h)).T_ro * arm->T_og;
      const Pose after = arm->path->sample(std::min(1.0, s + h)).T_ro * arm->T_og;
      const Vec6 u_fd = bodyPoseError(before, after) / (std::min(1.0, s + h) - std::max(0.0, s - h));
      worst_twist = std::max(worst_twist, (u_fd - data.u[i]).norm() / data.u[i].norm());
    }
    EXPECT_LT(worst_twist, 1e-5) << arm->chain.dof() << " joints";
  }
}

TEST_F(JointPath, APathFromTheSeedIsTheSameBitsWhateverTheDataComputedBefore) {
  // The FK's trig base (core/chain.hpp) changes results at rounding; a path from the seed forgets
  // it, so one workspace reused over many grasps gives each the numbers a fresh one does.
  for (const Arm* arm : {&viper_, &panda_}) {
    const JointPathOptions& options = arm == &viper_ ? viper_options_ : panda_options_;
    const JointPathModel model = sampledModel(*arm->path, 101, options);
    JointPathData used(arm->chain, model);
    for (double dx : {0.004, -0.003, 0.002}) {
      const Pose other = makePose(arm->T_og.translation() + Vec3(dx, 0.5 * dx, 0.0), arm->T_og.linear());
      followJointPath(arm->chain, model, used, other, arm->seed);
    }
    JointPathData fresh(arm->chain, model);
    ASSERT_TRUE(followJointPath(arm->chain, model, fresh, arm->T_og, arm->seed));
    ASSERT_TRUE(followJointPath(arm->chain, model, used, arm->T_og, arm->seed));
    for (int i = 0; i < 101; ++i) {
      EXPECT_EQ(used.q[i], fresh.q[i]) << arm->chain.dof() << " joints, sample " << i;
      EXPECT_EQ(used.dq_ds[i], fresh.dq_ds[i]) << arm->chain.dof() << " joints, sample " << i;
    }
    EXPECT_EQ(used.ik_iterations, fresh.ik_iterations);
  }
}

TEST_F(JointPath, DqDsMatchesCentralDifferencesOfTheFollowedPath) {
  // The square path is the IK of each sample's pose: its central differences are second order in
  // ds. The redundant path is Euler's scheme with a projection: first order.
  const double viper_coarse = centralDifferenceError(viper_, 201, viper_options_);
  const double viper_fine = centralDifferenceError(viper_, 401, viper_options_);
  const double panda_coarse = centralDifferenceError(panda_, 401, panda_options_);
  const double panda_fine = centralDifferenceError(panda_, 801, panda_options_);
  std::printf("[ dq/ds vs central differences ] Viper %.2e (201) %.2e (401); Panda %.2e (401) %.2e (801)\n",
              viper_coarse, viper_fine, panda_coarse, panda_fine);
  EXPECT_LT(viper_fine, 1e-4);
  EXPECT_NEAR(viper_coarse / viper_fine, 4.0, 0.5);
  EXPECT_LT(panda_fine, 1e-2);
  EXPECT_NEAR(panda_coarse / panda_fine, 2.0, 0.3);
}

TEST_F(JointPath, TheTovsClosedFormsGiveTheResolutionsJointVelocity) {
  // The TOV takes dq/ds from its own factorisations (|S u| J^-1 u_bar; |u| J^T (J J^T)^-1 u_bar +
  // N k): the same as jointVelocity at the TOV's samples.
  for (const Arm* arm : {&viper_, &panda_}) {
    TovOptions options;
    static_cast<JointPathOptions&>(options) = arm == &viper_ ? viper_options_ : panda_options_;
    const TovModel model = makeTovModel(*arm->path, options);
    TovData data(arm->chain, model);
    evaluateTov(arm->chain, model, data, arm->T_og, arm->seed);
    ASSERT_TRUE(data.feasible) << infeasibilityName(data.reason);
    ChainData cd(arm->chain);
    for (int i = 0; i < data.evaluated; ++i) {
      forwardKinematics(arm->chain, cd, data.q[i]);
      computeTcpBodyJacobian(arm->chain, cd);
      VecQ dq(arm->chain.dof());
      ASSERT_TRUE(jointVelocity(arm->chain, data.resolution, model.continuation, cd, data.q[i], data.u[i], dq));
      EXPECT_TRUE(matricesNear(dq, data.dq_ds[i], 1e-9 * dq.norm())) << arm->chain.dof() << " joints, sample " << i;
    }
  }
}

TEST_F(JointPath, APlanarArmsSquareResolutionSolvesItsTwoComponents) {
  const Chain planar = chainFromMjcf(loadModel(test::sourcePath("models/planar_2link.xml")).get(), "tcp");
  JointPathOptions options;
  options.task = TaskSpace::planarXZ();
  ChainData cd(planar);
  VecQ q(2), dq(2);
  q << 0.3, 1.1;
  forwardKinematics(planar, cd, q);
  computeTcpBodyJacobian(planar, cd);
  const Vec6 u = (Vec6() << 0.2, -0.4, 0.7, 0.0, 0.3, 0.0).finished();
  ASSERT_TRUE(jointVelocity(planar, JointResolution::kSquare, options, cd, q, u, dq));
  const Vec6 v = cd.J * dq;
  EXPECT_NEAR(v[0], u[0], 1e-14);
  EXPECT_NEAR(v[2], u[2], 1e-14);
}

TEST_F(JointPath, AJumpOfTheObjectIsABranchChangeUnlessTheSubstepsFollowIt) {
  // At s = 0.5 the object leaps 0.3 m: the joints move 0.5 rad there, 0.03 to 0.06 rad per sample
  // elsewhere. The redundant path is its discretisation: the leap is a branch change at the first
  // sample past it. The square path re-tracks the interval in 32 steps along the pose geodesic and
  // follows it, unless even those steps move a joint too far.
  const Vec3 jump(0.0, 0.3, 0.0);
  for (const Arm* arm : {&viper_, &panda_}) {
    const JumpingPath path(*arm->path, jump);
    JointPathOptions options = arm == &viper_ ? viper_options_ : panda_options_;
    const JointPathModel smooth = sampledModel(*arm->path, 21, options);
    JointPathData data(arm->chain, smooth);
    ASSERT_TRUE(followJointPath(arm->chain, smooth, data, arm->T_og, arm->seed));
    const JointPathModel model = sampledModel(path, 21, options);
    const bool followed = followJointPath(arm->chain, model, data, arm->T_og, arm->seed);
    if (data.resolution == JointResolution::kRedundant) {
      EXPECT_FALSE(followed);
      EXPECT_EQ(data.reason, Infeasibility::kBranchJump);
      EXPECT_EQ(data.failed_sample, 10);
      EXPECT_EQ(data.failed_s, 0.5);
      continue;
    }
    ASSERT_TRUE(followed) << infeasibilityName(data.reason) << " at s = " << data.failed_s;
    ChainData cd(arm->chain);
    forwardKinematics(arm->chain, cd, data.q[10]);
    EXPECT_TRUE(matricesNear(cd.T_w_tcp.matrix(), data.T_rg[10].matrix(), 1e-10));
    EXPECT_GT((data.q[10] - data.q[9]).cwiseAbs().maxCoeff(), options.max_joint_step);
    // A joint step the substeps of the smooth part stay under and those across the leap do not.
    options.max_joint_step = 0.005;
    const JointPathModel strict = sampledModel(path, 21, options);
    EXPECT_FALSE(followJointPath(arm->chain, strict, data, arm->T_og, arm->seed));
    EXPECT_EQ(data.reason, Infeasibility::kBranchJump);
    EXPECT_EQ(data.failed_sample, 10);
  }
}

}  // namespace
}  // namespace tov
