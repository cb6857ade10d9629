// Infeasible grasps are reported with the failing s and the reason, never as NaN.
#include <cmath>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "mujoco_test.hpp"
#include "study/tov_report.hpp"

namespace tov {
namespace {

void expectAllFinite(const nlohmann::json& j) {
  if (j.is_number_float()) {
    EXPECT_TRUE(std::isfinite(j.get<double>()));
  }
  if (j.is_structured())
    for (const auto& item : j) expectAllFinite(item);
}

class TovFeasibility : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    setup_ = makeTovSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")));
  }
  TovSetup setup_;
};

TEST_F(TovFeasibility, IntuitiveGraspOnT2LeavesTheWristRange) {
  // With the box at docs/design.md's default place (x = 0.60, execute_T2.yaml), turning the top-down
  // gripper 90 deg about y bends the wrist past q5's 120 deg limit.
  const TovSetup s = makeTovSetup(loadScenario(test::sourcePath("scenarios/execute_T2.yaml")));
  TovData data(s.chain, s.model);
  evaluateTov(s.chain, s.model, data, poseFromArray({0, 0, 0, 0, 0, 1, 0}), s.seed_q);
  EXPECT_FALSE(data.feasible);
  EXPECT_EQ(data.reason, Infeasibility::kJointLimit);
  EXPECT_EQ(data.failed_joint, 4);
  EXPECT_GT(data.failed_s, 0.5);
}

TEST_F(TovFeasibility, IntuitiveGraspsOfT1AndT3AreFeasible) {
  for (const char* name : {"exp2_T1.yaml", "exp2_T3.yaml"}) {
    const TovSetup s = makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
    TovData data(s.chain, s.model);
    evaluateTov(s.chain, s.model, data, poseFromArray(s.scenario.grasp), s.seed_q);
    EXPECT_TRUE(data.feasible) << name << ": " << infeasibilityName(data.reason) << " at s = " << data.failed_s;
    EXPECT_GT(data.H, 0.0);
    EXPECT_GT(data.min_singular_value, s.model.options.singular_threshold);
  }
}

TEST_F(TovFeasibility, OutOfReachGraspIsInfeasibleWithoutNaN) {
  TovData data(setup_.chain, setup_.model);
  // The gripper 1.5 m above the object: the path starts out of reach.
  const Pose T_og = makePose(Vec3(0.0, 0.0, 1.5), poseFromArray(setup_.scenario.grasp).linear());
  evaluateTov(setup_.chain, setup_.model, data, T_og, setup_.seed_q);
  EXPECT_FALSE(data.feasible);
  EXPECT_EQ(data.reason, Infeasibility::kIkFailed);
  EXPECT_EQ(data.failed_s, 0.0);
  const nlohmann::json j = evalJson(setup_, data, T_og);
  EXPECT_TRUE(j["H"].is_null());
  EXPECT_EQ(j["reason"], "ik_failed");
  expectAllFinite(j);
}

TEST_F(TovFeasibility, PathThroughAJointLimitIsInfeasible) {
  // Carry the object around the robot's right side to behind it: q1 passes -170 degrees.
  const Pose T_ro0 = poseFromArray(setup_.scenario.object.pose);
  const Mat3 R = T_ro0.linear();
  PiecewisePath around({T_ro0, makePose(Vec3(0.1, -0.6, 0.025), R), makePose(Vec3(-0.45, -0.4, 0.025), R),
                        makePose(Vec3(-0.6, 0.05, 0.025), R)});
  const TovModel model = makeTovModel(around, setup_.model.options);
  TovData data(setup_.chain, model);
  const Pose T_og = poseFromArray(setup_.scenario.grasp);
  evaluateTov(setup_.chain, model, data, T_og, setup_.seed_q);
  ASSERT_FALSE(data.feasible);
  EXPECT_EQ(data.reason, Infeasibility::kJointLimit);
  EXPECT_EQ(data.failed_joint, 0);
  EXPECT_GT(data.failed_s, 0.5);
  // Every sample before the failure is within the limits.
  for (int i = 0; i < data.failed_sample; ++i) EXPECT_TRUE(setup_.chain.withinLimits(data.q[i]));
  TovSetup report = std::move(setup_);
  report.model = model;
  const nlohmann::json j = evalJson(report, data, T_og);
  EXPECT_EQ(j["reason"], "joint_limit");
  EXPECT_NEAR(j["failed_s"].get<double>(), data.failed_s, 0.0);
  expectAllFinite(j);
}

TEST_F(TovFeasibility, SingularPathIsInfeasible) {
  // Lift the object straight up to where the arm is stretched out: the elbow singularity.
  const Pose T_ro0 = poseFromArray(setup_.scenario.object.pose);
  ScrewPath up(T_ro0, Vec3(0.35, 0.0, 0.5), Vec3::UnitZ(), 0.0);
  const TovModel model = makeTovModel(up, setup_.model.options);
  TovData data(setup_.chain, model);
  evaluateTov(setup_.chain, model, data, poseFromArray(setup_.scenario.grasp), setup_.seed_q);
  ASSERT_FALSE(data.feasible);
  EXPECT_TRUE(data.reason == Infeasibility::kSingular || data.reason == Infeasibility::kIkFailed)
      << infeasibilityName(data.reason);
  EXPECT_GT(data.failed_s, 0.0);
  for (int i = 0; i < data.evaluated; ++i) EXPECT_TRUE(data.q[i].allFinite());
}

TEST_F(TovFeasibility, MinSingularValueIsExactOverTheSamples) {
  TovData data(setup_.chain, setup_.model);
  evaluateTov(setup_.chain, setup_.model, data, poseFromArray(setup_.scenario.grasp), setup_.seed_q);
  ASSERT_TRUE(data.feasible);
  double brute = 1e300;
  for (int i = 0; i < data.evaluated; ++i)
    brute = std::min(brute, Eigen::JacobiSVD<MatKQ>(data.J_task[i]).singularValues().minCoeff());
  EXPECT_NEAR(data.min_singular_value, brute, 1e-14);
}

TEST_F(TovFeasibility, SigmaBoundsAreLowerBoundsAtEverySample) {
  // The cheap per-sample bounds (Lipschitz chain, inverse Frobenius norm) that guard the
  // singular threshold never exceed the true sigma_min.
  for (const char* name : {"exp2_T1.yaml", "exp2_T3.yaml"}) {
    const TovSetup s = makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
    TovData data(s.chain, s.model);
    evaluateTov(s.chain, s.model, data, poseFromArray(s.scenario.grasp), s.seed_q);
    ASSERT_TRUE(data.feasible);
    for (int i = 0; i < data.evaluated; ++i) {
      const double exact = Eigen::JacobiSVD<MatKQ>(data.J_task[i]).singularValues().minCoeff();
      EXPECT_LE(data.sigma_lower[i], exact * (1 + 1e-12)) << name << " sample " << i;
      EXPECT_GT(data.sigma_lower[i], 0.0);
    }
  }
}

}  // namespace
}  // namespace tov
