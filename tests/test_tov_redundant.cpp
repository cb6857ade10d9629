// TOV for the redundant Panda (docs/redundant_tov.md): the resolved joint path reaches every
// sample's pose, and the exact gradient of the discretised H matches central differences.
#include <algorithm>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/tov.hpp"
#include "core/tov_redundant.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {
namespace {

using test::matricesNear;

/// Paths shaped like the paper's T1-T3 (scenarios/exp2_T*.yaml), from an object in front of the
/// Panda; the gripper holds it from above at its centre (the intuitive grasp). T2 turns +90 deg
/// about world y (the paper gives no sign): with -90 the intuitive grasp leaves q4, q5 or q6's
/// range at every placement tried (x 0.35-0.55, z 0.05-0.25), with or without the null-space
/// term. This placement is not the Panda scene's (scenarios/bases/panda_exp2.yaml, placed by the sweep).
struct RedundantCase {
  const char* name;
  Vec3 translation;
  Vec3 axis;
  double angle_deg;
  double kappa;
};

std::ostream& operator<<(std::ostream& out, const RedundantCase& c) { return out << c.name; }

class RedundantTov : public test::MujocoTest, public ::testing::WithParamInterface<RedundantCase> {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    model_ = loadModel(test::sourcePath("models/panda.xml"));
    chain_ = chainFromMjcf(model_.get(), "tcp", "flange");
    const RedundantCase& c = GetParam();
    const Pose T_ro0 = makePose(Vec3(0.45, -0.15, 0.15), Mat3::Identity());
    path_ = std::make_unique<ScrewPath>(T_ro0, c.translation, c.axis, c.angle_deg * M_PI / 180.0);
    TovOptions options;
    options.samples = 100;
    options.null_space_gain = c.kappa;
    tov_model_ = makeTovModel(*path_, options);
    // Franka's ready pose: the seed of the s = 0 projection.
    seed_ = VecQ(7);
    seed_ << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  }
  /// Top-down at the centre (tcp z = -object z, fingers closing along the object's y), tcp x along
  /// the object's x: the ready pose's gripper orientation, which leaves q7 mid-range.
  static Pose intuitiveGrasp() { return makePose(Vec3::Zero(), Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX()))); }

  MjModelPtr model_;
  Chain chain_;
  std::unique_ptr<ObjectPath> path_;
  TovModel tov_model_;
  VecQ seed_;
};

TEST_P(RedundantTov, TheResolvedPathReachesEverySamplePose) {
  TovData data(chain_, tov_model_);
  evaluateTov(chain_, tov_model_, data, intuitiveGrasp(), seed_);
  ASSERT_TRUE(data.feasible) << infeasibilityName(data.reason) << " at sample " << data.failed_sample << " joint "
                             << data.failed_joint << " q " << data.q[data.failed_sample].transpose();
  ChainData cd(chain_);
  for (size_t i = 0; i < tov_model_.s.size(); ++i) {
    forwardKinematics(chain_, cd, data.q[i]);
    ASSERT_TRUE(matricesNear(cd.T_w_tcp.matrix(), data.T_rg[i].matrix(), 1e-10)) << "sample " << i;
  }
  EXPECT_GT(data.H, 0.0);
  EXPECT_GE(data.joint_velocity_integral, data.min_norm_joint_velocity_integral - 1e-12);
  std::printf("[ %s ] H %.6f, joint-velocity integral %.4f rad (minimum-norm part %.4f), sigma_min %.4f\n",
              GetParam().name, data.H, data.joint_velocity_integral, data.min_norm_joint_velocity_integral,
              data.min_singular_value);
}

TEST_P(RedundantTov, ExactGradientMatchesCentralDifferencesAt20RandomGrasps) {
  TovData data(chain_, tov_model_), scratch(chain_, tov_model_);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec6 spread = (Vec6() << 0.03, 0.01, 0.02, 0.3, 0.3, 0.6).finished();
  int checked = 0, tried = 0;
  double worst = 0.0;
  while (checked < 20 && tried < 200) {
    ++tried;
    Vec6 x;
    for (int k = 0; k < 6; ++k) x[k] = spread[k] * u(rng);
    const Pose T_og = perturbGrasp(intuitiveGrasp(), x);
    evaluateTov(chain_, tov_model_, data, T_og, seed_);
    if (!data.feasible) continue;
    Vec6 fd;
    // Step 2e-6: T2 passes sigma_min ~ 0.06, where 1e-5 leaves a truncation error of ~1e-4 (it
    // falls as step^2: 5.7e-5 at 1e-5, 5.7e-7 at 1e-6 on a T3 grasp near a singularity).
    if (!finiteDifferenceGradient(chain_, tov_model_, data, scratch, T_og, seed_, 2e-6, fd)) continue;
    const double rel = (data.grad - fd).norm() / fd.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-5) << "grasp " << checked << "\nexact " << data.grad.transpose() << "\nfd    " << fd.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 20) << "too few feasible grasps among " << tried;
  std::printf("[ %s ] worst relative error over %d grasps (of %d tried): %.3g\n", GetParam().name, checked, tried,
              worst);
}

TEST_P(RedundantTov, HOverTheGraspConfigurationsSelfMotion) {
  // docs/redundant_tov.md section 4: the intuitive grasp evaluated from every configuration of its
  // s = 0 self-motion (each one is its own closest point, so it is the evaluation's q0).
  TovData data(chain_, tov_model_), at(chain_, tov_model_);
  evaluateTov(chain_, tov_model_, data, intuitiveGrasp(), seed_);
  ASSERT_TRUE(data.feasible);
  const Pose T_start = tov_model_.path[0].T_ro * intuitiveGrasp();
  const std::vector<SelfMotionPoint> family = traceSelfMotion(chain_, T_start, seed_, tov_model_.options, 0.02, 400);
  ASSERT_GT(family.size(), 10u);
  ChainData cd(chain_);
  double H_min = 1e300, H_max = -1e300, sigma_at_min = 0, sigma_at_max = 0;
  int feasible = 0;
  for (const SelfMotionPoint& p : family) {
    forwardKinematics(chain_, cd, p.q);
    ASSERT_TRUE(matricesNear(cd.T_w_tcp.matrix(), T_start.matrix(), 1e-10)) << "sigma " << p.sigma;
    evaluateTov(chain_, tov_model_, at, intuitiveGrasp(), p.q);
    if (p.sigma == 0.0) {
      // The same point and H, to rounding (the two chain workspaces' sin/cos caches differ).
      EXPECT_TRUE(matricesNear(p.q, data.q[0], 1e-12)) << "the closest point to the seed is the evaluation's q0";
      EXPECT_NEAR(at.H, data.H, 1e-10 * data.H);
    }
    if (!at.feasible) continue;
    ++feasible;
    if (at.H < H_min) H_min = at.H, sigma_at_min = p.sigma;
    if (at.H > H_max) H_max = at.H, sigma_at_max = p.sigma;
  }
  ASSERT_GT(feasible, 0);
  EXPECT_LE(H_min, data.H);
  EXPECT_GE(H_max, data.H);
  std::printf(
      "[ %s ] self-motion sigma %.2f..%.2f rad (%zu points, %d feasible): H %.4f (sigma %.2f) .. %.4f "
      "(sigma %.2f); from the seed H %.4f\n",
      GetParam().name, family.front().sigma, family.back().sigma, family.size(), feasible, H_min, sigma_at_min, H_max,
      sigma_at_max, data.H);
}

/// The evaluation starts most samples' Newton iterations nearer the solution than the predictor
/// qt_i (core/joint_path.cpp); the joint path is still the closest-point projection of qt_i. These
/// tests rebuild each tracked sample's qt_i from the evaluation's q_{i-1} and dq/ds_{i-1}, project
/// it with a plain RedundantProjector::project started at qt_i, and compare.
class RedundantProjection : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    model_ = loadModel(test::sourcePath("models/panda.xml"));
    chain_ = chainFromMjcf(model_.get(), "tcp", "flange");
    seed_ = VecQ(7);
    seed_ << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  }

  /// What the plain projections give along an evaluated path.
  struct Plain {
    double worst = 0.0;  ///< largest joint difference to the evaluation's q_i (rad)
    double H = 0.0;      ///< H from the plain projections' J^+ (of a feasible path)
    int iterations = 0;  ///< their Newton iterations
  };

  /// Projects every tracked sample's predictor plainly: each must converge where the evaluation's
  /// did (and fail where it failed with ik_failed), to the same q_i within 1e-10 rad.
  Plain projectPlainly(const TovModel& tov_model, const TovData& data) {
    RedundantProjector plain(chain_.dof());
    ChainData cd(chain_);
    VecQ qt = seed_, q(7);
    Plain result;
    for (int i = 0; i < data.evaluated; ++i) {
      if (i > 0) qt = data.q[i - 1] + (tov_model.s[i] - tov_model.s[i - 1]) * data.dq_ds[i - 1];
      const bool converged = plain.project(chain_, cd, tov_model.options.ik, data.T_rg[i], qt, q, result.iterations);
      const bool failed_here = i == data.failed_sample && data.reason == Infeasibility::kIkFailed;
      EXPECT_EQ(converged, !failed_here) << "sample " << i;
      if (!converged) break;
      result.worst = std::max(result.worst, (q - data.q[i]).cwiseAbs().maxCoeff());
      result.H += tov_model.weight[i] * (plain.Jp * data.u[i].normalized()).squaredNorm();
    }
    EXPECT_EQ(qt, data.ik_start) << "the rebuilt predictor is the evaluation's";
    EXPECT_LT(result.worst, 1e-10);
    return result;
  }

  TovModel screwModel(const Vec3& object, const Vec3& translation, const Vec3& axis, double angle_deg,
                      const TovOptions& options) const {
    const ScrewPath path(makePose(object, Mat3::Identity()), translation, axis, angle_deg * M_PI / 180.0);
    return makeTovModel(path, options);
  }

  /// The grasp x = (dt, dtheta) away from the top-down grasp at the centre, x uniform in +-spread.
  static Pose randomGrasp(std::mt19937& rng, const Vec6& spread) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec6 x;
    for (int j = 0; j < 6; ++j) x[j] = spread[j] * u(rng);
    return perturbGrasp(topDown(), x);
  }
  static Pose topDown() { return makePose(Vec3::Zero(), Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX()))); }

  MjModelPtr model_;
  Chain chain_;
  VecQ seed_;
};

TEST_F(RedundantProjection, TheJointPathIsTheClosestPointProjectionOfEveryPredictor) {
  // H and the gradient as recorded before the Newton start changed (Newton from qt_i everywhere).
  struct Recorded {
    double H;
    Vec6 grad;
  };
  struct PathCase {
    const char* name;
    Vec3 translation;
    Vec3 axis;
    double angle_deg;
    double kappa;
    std::vector<Recorded> recorded;  // the top-down grasp, then random ones
  };
  const std::vector<PathCase> paths = {
      {"T1_min_norm",
       Vec3(0.0, 0.35, 0.15),
       Vec3::UnitZ(),
       0.0,
       0.0,
       {{8.1780106128103629, (Vec6() << -20.134749589750218, 1.5906676510648921, -5.7602104748899068,
                              -1.6041056038790285, -9.5522623064468846, -0.0080726005150515961)
                                 .finished()},
        {9.5639515703084452, (Vec6() << -22.760000630296084, -1.0389628026523283, -12.984131193423034,
                              -0.31378368568184939, -12.147401632700451, 0.65082534285889782)
                                 .finished()},
        {7.0500380267994815, (Vec6() << -18.868780086863897, 1.2557337346921564, -0.24268473405447721,
                              -2.3704028613256045, -5.5342549791429185, 0.24510722485974276)
                                 .finished()},
        {8.750805783206971, (Vec6() << -25.548310745940242, 1.1319124768065567, -10.967333546795352,
                             -1.8888377081832617, -13.667291324465438, -1.9147512363866406)
                                .finished()},
        {10.596456462189213, (Vec6() << -34.717390745352368, 4.6822117010362616, -19.860637168205102,
                              -5.1385126459154851, -20.944760978710246, -5.9423177909776985)
                                 .finished()}}},
      {"T2_null_space",
       Vec3(0.0, 0.25, 0.15),
       Vec3::UnitY(),
       90.0,
       5.0,
       {{3.564495929499349, (Vec6() << -13.070975905253569, 6.2861215555429837, 33.358788470157968, -1.8805198936923355,
                             0.051861200830607308, 0.00044731091607156542)
                                .finished()},
        {5.0411549369133493, (Vec6() << -41.606870540684326, 23.219400123681009, 201.68747723489813,
                              -10.204642209834649, 12.899115309355976, -1.7063497724130055)
                                 .finished()},
        {3.1114428137845356, (Vec6() << -10.972377829496626, 6.4407666716572862, 25.989447342360002,
                              -1.1085630527773394, -0.88986003284359838, 0.23964296655079953)
                                 .finished()},
        {3.5585787063593357, (Vec6() << -12.764056517293657, 3.4053031202239348, 24.609718414474084,
                              -2.7525386428635144, -0.52935754188505668, -0.24114855070261532)
                                 .finished()},
        {3.3238737177288482, (Vec6() << -11.82374279175473, 2.5609986783219569, 7.380226357798529, -2.4211604833763301,
                              -2.8042687991186406, -1.0807950263530441)
                                 .finished()}}},
  };
  for (const PathCase& c : paths) {
    TovOptions options;
    options.samples = 100;
    options.null_space_gain = c.kappa;
    const TovModel tov_model = screwModel(Vec3(0.45, -0.15, 0.15), c.translation, c.axis, c.angle_deg, options);
    TovData data(chain_, tov_model);
    std::mt19937 rng(7);
    for (size_t k = 0; k < c.recorded.size(); ++k) {
      const Pose T_og = k == 0 ? topDown() : randomGrasp(rng, (Vec6() << 0.03, 0.01, 0.02, 0.3, 0.3, 0.6).finished());
      evaluateTov(chain_, tov_model, data, T_og, seed_);
      ASSERT_TRUE(data.feasible) << c.name << " grasp " << k;
      const Plain plain = projectPlainly(tov_model, data);
      const Recorded& r = c.recorded[k];
      EXPECT_NEAR(plain.H, data.H, 1e-10 * data.H);
      EXPECT_NEAR(data.H, r.H, 1e-10 * r.H);
      EXPECT_LT((data.grad - r.grad).norm(), 1e-10 * r.grad.norm())
          << "gradient " << data.grad.transpose() << "\nrecorded " << r.grad.transpose();
      std::printf(
          "[ %s ] grasp %zu: largest joint difference %.2g rad; H %.2g and gradient %.2g relative to the recorded; "
          "%d Newton iterations (plain %d)\n",
          c.name, k, plain.worst, std::abs(data.H - r.H) / r.H, (data.grad - r.grad).norm() / r.grad.norm(),
          data.ik_iterations, plain.iterations);
    }
  }
}

TEST_F(RedundantProjection, AlsoNearTheSingularityAndWithTheCuesFewSamples) {
  // The Panda scene's T2 (scenarios/panda_exp2_T2.yaml: sigma_min 0.022 on the intuitive grasp)
  // with its cue's settings, where the corrections grow and change fast: an extrapolated start
  // can be far off there. 100 grasps around the top-down one, feasible or not.
  for (int samples : {20, 50, 100}) {
    TovOptions options;
    options.samples = samples;
    options.null_space_gain = 5.0;
    options.joint_limits = false;
    options.joint_limit_margin = 10.0 * M_PI / 180.0;
    options.joint_limit_weight = 10.0;
    const TovModel tov_model =
        screwModel(Vec3(0.55, 0.14, 0.025), Vec3(0.0, 0.25, 0.15), Vec3::UnitY(), -90.0, options);
    TovData data(chain_, tov_model);
    std::mt19937 rng(3);
    double worst = 0.0;
    int feasible = 0, iterations = 0, plain_iterations = 0;
    for (int k = 0; k < 100; ++k) {
      evaluateTov(chain_, tov_model, data, randomGrasp(rng, (Vec6() << 0.05, 0.02, 0.02, 0.4, 0.4, 0.8).finished()),
                  seed_);
      const Plain plain = projectPlainly(tov_model, data);
      worst = std::max(worst, plain.worst);
      if (!data.feasible) continue;
      ++feasible;
      iterations += data.ik_iterations;
      plain_iterations += plain.iterations;
      EXPECT_NEAR(plain.H, data.H, 1e-10 * data.H);
    }
    std::printf(
        "[ N %d ] largest joint difference %.2g rad over 100 grasps (%d feasible); Newton iterations per feasible "
        "evaluation %.1f (plain %.1f)\n",
        samples, worst, feasible, double(iterations) / feasible, double(plain_iterations) / feasible);
  }
}

INSTANTIATE_TEST_SUITE_P(
    PandaPaths, RedundantTov,
    ::testing::Values(RedundantCase{"T1_min_norm", Vec3(0.0, 0.35, 0.15), Vec3::UnitZ(), 0.0, 0.0},
                      RedundantCase{"T2_min_norm", Vec3(0.0, 0.25, 0.15), Vec3::UnitY(), 90.0, 0.0},
                      RedundantCase{"T3_min_norm", Vec3(0.05, 0.25, 0.15), Vec3::UnitZ(), 90.0, 0.0},
                      RedundantCase{"T1_null_space", Vec3(0.0, 0.35, 0.15), Vec3::UnitZ(), 0.0, 5.0},
                      RedundantCase{"T2_null_space", Vec3(0.0, 0.25, 0.15), Vec3::UnitY(), 90.0, 5.0},
                      RedundantCase{"T3_null_space", Vec3(0.05, 0.25, 0.15), Vec3::UnitZ(), 90.0, 5.0},
                      // A gain at which the self-motion visibly changes the path (and H).
                      RedundantCase{"T1_strong_null_space", Vec3(0.0, 0.35, 0.15), Vec3::UnitZ(), 0.0, 50.0},
                      RedundantCase{"T3_strong_null_space", Vec3(0.05, 0.25, 0.15), Vec3::UnitZ(), 90.0, 50.0}),
    [](const ::testing::TestParamInfo<RedundantCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tov
