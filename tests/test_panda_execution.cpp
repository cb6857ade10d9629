// The Franka Emika Panda, a 7-joint arm, through IK, the slave and the execution in MuJoCo: every
// one of them on the TOV's redundancy resolution (docs/design.md section 5).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/ik.hpp"
#include "core/tov_redundant.hpp"
#include "panda_test.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/execution.hpp"
#include "sim/slave_controller.hpp"

namespace tov {
namespace {

/// The TCP twist per unit s (TCP frame) of a path sample and a grasp: u of docs/design.md 2.
Vec6 gripperTwist(const PathSample& ps, const Pose& T_og) {
  const Mat3 R_go = T_og.linear().transpose();
  const Vec3 v = ps.V_o.head<3>(), w = ps.V_o.tail<3>();
  Vec6 u;
  u.head<3>() = R_go * (v + w.cross(T_og.translation()));
  u.tail<3>() = R_go * w;
  return u;
}

class PandaIk : public test::PandaTest {};

TEST_F(PandaIk, ReachesThePoseAndIsTheTovsProjectionAndNullSpaceTerm) {
  ASSERT_EQ(chain_.dof(), 7);
  std::mt19937 rng(1313);
  std::normal_distribution<double> noise(0.0, 0.1);
  ChainData cd(chain_);
  int converged = 0, compared = 0;
  double worst_error = 0.0, worst_tov = 0.0, worst_speed = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const VecQ q_true = test::randomConfiguration(chain_, rng, 0.3);
    forwardKinematics(chain_, cd, q_true);
    const Pose target = cd.T_w_tcp;
    VecQ seed = q_true;
    for (int j = 0; j < 7; ++j) seed[j] += noise(rng);
    VecQ q = seed;
    const IkResult ik = solveIk(chain_, cd, TaskSpace::spatial(), IkOptions{}, target, q);
    if (ik.status != IkStatus::kConverged) continue;
    ++converged;
    forwardKinematics(chain_, cd, q);
    worst_error = std::max(worst_error, bodyPoseError(cd.T_w_tcp, target).norm());
    // The TOV's grasp configuration from the same seed is the same point, and its joint speed at
    // every sample is |J^+ u + N k| of the shared null-space term.
    const Pose T_og = Pose::Identity();
    const ScrewPath path(target, Vec3(0.0, 0.05, 0.05), Vec3::UnitZ(), 0.3);
    TovOptions options;
    options.samples = 11;
    options.null_space_gain = 5.0;
    options.joint_limits = false;
    const TovModel model = makeTovModel(path, options);
    TovData data(chain_, model);
    evaluateTov(chain_, model, data, T_og, seed);
    if (!data.feasible) continue;
    ++compared;
    worst_tov = std::max(worst_tov, (data.q[0] - q).cwiseAbs().maxCoeff());
    for (size_t i = 0; i < model.s.size(); ++i) {
      forwardKinematics(chain_, cd, data.q[i]);
      computeTcpBodyJacobian(chain_, cd);
      VecQ dq(7);
      ASSERT_TRUE(redundantJointVelocity(chain_, cd, 5.0, data.q[i], gripperTwist(model.path[i], T_og), dq));
      worst_speed = std::max(worst_speed, std::abs(dq.norm() - data.joint_speed[i]) / data.joint_speed[i]);
    }
  }
  EXPECT_GE(converged, 48);
  EXPECT_GE(compared, 35);
  EXPECT_LT(worst_error, 1e-10);
  EXPECT_LT(worst_tov, 1e-12);
  EXPECT_LT(worst_speed, 1e-10);
  std::printf(
      "[ panda IK ] %d/50 converged, pose error <= %.2e; TOV q(0) vs IK <= %.2e rad; |J+u + Nk| vs TOV's joint "
      "speed <= %.2e (relative, %d paths)\n",
      converged, worst_error, worst_tov, worst_speed, compared);
}

class PandaScene : public test::MujocoTest {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    scene_ = loadScene(test::sourcePath("models/scene_tabletop_panda.xml"));
    data_ = makeData(scene_.model.get());
  }
  Scene scene_;
  MjDataPtr data_;
};

TEST_F(PandaScene, LoadsAndItsHomeIsTheScenariosSeedBranch) {
  ASSERT_EQ(scene_.chain.dof(), 7);
  ASSERT_GE(scene_.home_key, 0);
  mjModel* m = scene_.model.get();
  mjData* d = data_.get();
  mj_resetDataKeyframe(m, d, scene_.home_key);
  mj_forward(m, d);
  // The home keyframe: the TCP 0.25 m above the box of bases/panda_exp2.yaml, pointing down with
  // tcp x along world x (the intuitive grasp's wrist), where the IK from the scenario's seed puts it.
  const Scenario sc = loadScenario(test::sourcePath("scenarios/panda_exp2_T1.yaml"));
  const Pose T_box = poseFromArray(sc.object.pose);
  const Pose T_home =
      makePose(T_box.translation() + Vec3(0.0, 0.0, 0.25), Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX())));
  const Pose T_tcp = sitePose(m, d, scene_.tcp_site);
  EXPECT_LT(bodyPoseError(T_tcp, T_home).norm(), 1e-9);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(bodyPose(m, d, scene_.object_body).translation()[i], T_box.translation()[i], 1e-12);
  ChainData cd(scene_.chain);
  VecQ q(7);
  for (int j = 0; j < 7; ++j) q[j] = sc.robot.seed_q[j];
  ASSERT_EQ(solveIk(scene_.chain, cd, TaskSpace::spatial(), IkOptions{}, T_home, q).status, IkStatus::kConverged);
  const VecQ key = armQ(scene_, d);
  EXPECT_LT((key - q).cwiseAbs().maxCoeff(), 1e-9) << "home keyframe: " << q.transpose();
  // Stepping the scene at rest raises no warning.
  for (int k = 0; k < 50; ++k) mj_step(m, d);
  expectNoDataWarnings(d);
}

TEST_F(PandaScene, SlaveAddsTheTovsNullSpaceTerm) {
  mjModel* m = scene_.model.get();
  mjData* d = data_.get();
  mj_resetDataKeyframe(m, d, scene_.home_key);
  mj_forward(m, d);
  SlaveControllerConfig config;
  config.max_joint_speed = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  config.null_space_gain = 5.0;
  SlaveController slave(scene_, config);
  slave.reset(d);
  const VecQ q0 = slave.referenceQ();
  const double dt = 0.004;
  slave.commandTwist(Vec6::Zero(), dt);
  const VecQ qd = (slave.referenceQ() - q0) / dt;
  // At rest the resolved rate is N k(q): a self-motion (J qd = 0) equal to k - J^+ J k.
  ChainData cd(scene_.chain);
  forwardKinematics(scene_.chain, cd, q0);
  computeTcpBodyJacobian(scene_.chain, cd);
  VecQ k(7);
  jointCenteringTerm(scene_.chain, 5.0, q0, k);
  const Mat6Q& J = cd.J;
  const VecQ Nk = k - J.transpose() * (J * J.transpose()).llt().solve(J * k);
  EXPECT_GT(Nk.norm(), 1e-3);
  EXPECT_LT((qd - Nk).norm(), 1e-9 * Nk.norm());
  EXPECT_LT((J * qd).norm(), 1e-9);
  // A wrong count of speed limits is one clear error.
  SlaveControllerConfig six;
  try {
    SlaveController bad(scene_, six);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_joint_speed has 6 values but the arm has 7 joints"), std::string::npos)
        << e.what();
  }
}

/// The TOV's joint path at s, linear between its samples.
VecQ tovQ(const TovModel& model, const TovData& data, double s) {
  const auto it = std::upper_bound(model.s.begin(), model.s.end(), s);
  const size_t i = std::min<size_t>(std::max<std::ptrdiff_t>(it - model.s.begin(), 1), model.s.size() - 1);
  const double a = (s - model.s[i - 1]) / (model.s[i] - model.s[i - 1]);
  return data.q[i - 1] + a * (data.q[i] - data.q[i - 1]);
}

class PandaExecution : public test::MujocoTest {};

TEST_F(PandaExecution, IntuitiveGraspFollowsTheTovsJointPathWithRealContacts) {
  for (const char* name : {"panda_exp2_T1.yaml", "panda_exp2_T2.yaml", "panda_exp2_T3.yaml"}) {
    SCOPED_TRACE(name);
    const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
    const Scenario& sc = ex.scenario();
    const Pose T_og = poseFromArray(sc.grasp);
    TovData tov(ex.tov.chain, ex.tov.model);
    evaluateTov(ex.tov.chain, ex.tov.model, tov, T_og, ex.tov.seed_q);
    ASSERT_TRUE(tov.feasible) << infeasibilityName(tov.reason) << " at s = " << tov.failed_s;
    // The same resolution with 1000 samples (the execution's 4 ms ticks are 1000 steps in s): the
    // Euler scheme's error in s, which the scenario's 100 samples carry, out of the comparison.
    TovOptions fine_options = ex.tov.model.options;
    fine_options.samples = 1001;
    const TovModel fine_model = makeTovModel(*ex.path, fine_options);
    TovData fine(ex.tov.chain, fine_model);
    evaluateTov(ex.tov.chain, fine_model, fine, T_og, ex.tov.seed_q);
    ASSERT_TRUE(fine.feasible);
    std::vector<TraceRow> trace;
    const ExecutionResult r = runExecution(ex.scene, ex.data.get(), *ex.path, ex.tov.model, T_og, ex.tov.seed_q,
                                           sc.execution.config, sc.execution.controller, &trace, nullptr, &tov);
    ASSERT_FALSE(r.refused) << r.reason;
    EXPECT_TRUE(r.grasped);
    EXPECT_TRUE(r.arrived) << "final error " << r.final_position_error << " m, " << r.final_angle_error_deg << " deg";
    EXPECT_EQ(r.contact_loss_events, 0);
    EXPECT_EQ(r.joint_limit_events, 0);
    // The measured joint path (MuJoCo's qpos on the path phase) against the TOV's prediction q(s).
    double worst = 0.0, worst_fine = 0.0;
    int rows = 0;
    for (const TraceRow& row : trace) {
      if (row.phase != 2) continue;
      ++rows;
      worst = std::max(worst, (row.q - tovQ(ex.tov.model, tov, row.s)).cwiseAbs().maxCoeff());
      worst_fine = std::max(worst_fine, (row.q - tovQ(fine_model, fine, row.s)).cwiseAbs().maxCoeff());
    }
    EXPECT_GT(rows, 100);
    // The stated tolerances (rad, largest joint): 5e-3 against the TOV's path at 1000 samples on
    // every path (tracking and the tick's Euler step); 0.15 against the scenario's 100 samples,
    // whose Euler error in s is 1e-3 on T1 and T3 but 0.1 on T2 (it passes sigma_min 0.022).
    EXPECT_LT(worst_fine, 5e-3);
    EXPECT_LT(worst, 0.15);
    EXPECT_NEAR(r.mean_joint_speed, fine.joint_velocity_integral / sc.execution.config.duration,
                0.02 * r.mean_joint_speed);
    std::printf(
        "[ %s ] grasped %d arrived %d; measured vs TOV joint path <= %.2e rad (TOV at 1001 samples), %.2e rad "
        "(at %zu) over %d rows; mean |qd| %.4f rad/s (predicted %.4f at %zu samples, %.4f at 1001); final error "
        "%.2f mm %.2f deg; slip %.2f mm\n",
        name, r.grasped, r.arrived, worst_fine, worst, ex.tov.model.s.size(), rows, r.mean_joint_speed,
        r.predicted_mean_joint_speed, ex.tov.model.s.size(),
        fine.joint_velocity_integral / sc.execution.config.duration, 1e3 * r.final_position_error,
        r.final_angle_error_deg, 1e3 * r.max_slip_position);
    expectNoDataWarnings(ex.data.get());
  }
}

}  // namespace
}  // namespace tov
