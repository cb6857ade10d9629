// Grasp and post-grasp execution in MuJoCo with real contacts, against the core's predictions.
#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "mujoco_test.hpp"
#include "sim/execution.hpp"

namespace tov {
namespace {

class Execution : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    scene_ = loadScene(test::sourcePath("models/scene_tabletop.xml"));
    data_ = makeData(scene_.model.get());
  }
  ExecutionResult run(const std::string& scenario, const Pose* grasp = nullptr,
                      std::vector<TraceRow>* trace = nullptr) {
    const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath("scenarios/" + scenario)));
    const auto path = makeObjectPath(setup.scenario);
    const Pose T_og = grasp ? *grasp : poseFromArray(setup.scenario.grasp);
    return runExecution(scene_, data_.get(), *path, setup.model, T_og, setup.seed_q, ExecutionConfig{},
                        SlaveControllerConfig{}, trace);
  }
  Scene scene_;
  MjDataPtr data_;
};

TEST_F(Execution, IntuitiveGraspCarriesTheObjectAlongT1AndT3) {
  for (const char* name : {"exp2_T1.yaml", "exp2_T3.yaml"}) {
    const ExecutionResult r = run(name);
    ASSERT_FALSE(r.refused) << name << ": " << r.reason;
    EXPECT_TRUE(r.grasped) << name;
    EXPECT_TRUE(r.arrived) << name << ": final error " << r.final_position_error << " m, " << r.final_angle_error_deg
                           << " deg";
    EXPECT_LT(r.max_slip_position, 0.005) << name;
    EXPECT_LT(r.max_slip_angle_deg, 3.0) << name;
    EXPECT_EQ(r.contact_loss_events, 0) << name;
    // The measured mean joint speed agrees with the core's prediction from q(s) and s(t).
    EXPECT_NEAR(r.mean_joint_speed, r.predicted_mean_joint_speed, 0.05 * r.predicted_mean_joint_speed) << name;
    std::printf(
        "[ %s ] mean |qd| %.4f rad/s (predicted %.4f), peak %.3f, max TCP error %.2f mm, slip %.2f mm "
        "%.2f deg, final error %.2f mm\n",
        name, r.mean_joint_speed, r.predicted_mean_joint_speed, r.peak_joint_speed, 1e3 * r.max_tcp_error,
        1e3 * r.max_slip_position, r.max_slip_angle_deg, 1e3 * r.final_position_error);
  }
  expectNoDataWarnings(data_.get());
}

TEST_F(Execution, InfeasibleGraspIsRefusedBeforeMotion) {
  // T2 with the intuitive grasp and the box at docs/design.md's default place leaves q5's range (see
  // the TOV tests).
  const Pose intuitive = poseFromArray({0, 0, 0, 0, 0, 1, 0});
  const ExecutionResult r = run("execute_T2.yaml", &intuitive);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("joint_limit"), std::string::npos) << r.reason;
  EXPECT_EQ(r.sim_time, 0.0);
}

TEST_F(Execution, TrialIsBitForBitRepeatable) {
  std::vector<TraceRow> a, b;
  const ExecutionResult ra = run("exp2_T1.yaml", nullptr, &a);
  const ExecutionResult rb = run("exp2_T1.yaml", nullptr, &b);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(ra.mean_joint_speed, rb.mean_joint_speed);
  EXPECT_EQ(ra.max_slip_position, rb.max_slip_position);
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].object, b[i].object) << "row " << i;
    ASSERT_EQ(a[i].tcp, b[i].tcp) << "row " << i;
  }
}

}  // namespace
}  // namespace tov
