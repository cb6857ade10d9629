// The exact gradient of the discretised H against central finite differences, on the paper's
// three paths with the Viper s850; invariances of H.
#include <random>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "mujoco_test.hpp"

namespace tov {
namespace {

/// A scenario and the grasps to test it at: random ones around `centre`, `spread` apart at most.
struct GradientCase {
  const char* scenario;
  Pose7 centre;
  Vec6 spread;
};

std::ostream& operator<<(std::ostream& out, const GradientCase& c) { return out << c.scenario; }

class TovGradient : public test::MujocoTest, public ::testing::WithParamInterface<GradientCase> {
 protected:
  void SetUp() override {
    test::MujocoTest::SetUp();
    setup_ = makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/") + GetParam().scenario)));
    centre_ = poseFromArray(GetParam().centre);
  }
  Pose randomGrasp(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vec6 x;
    for (int k = 0; k < 6; ++k) x[k] = GetParam().spread[k] * u(rng);
    return perturbGrasp(centre_, x);
  }
  TovSetup setup_;
  Pose centre_;
};

TEST_P(TovGradient, ExactGradientMatchesCentralDifferencesAt20RandomGrasps) {
  TovData data(setup_.chain, setup_.model), scratch(setup_.chain, setup_.model);
  std::mt19937 rng(2024);
  int checked = 0, tried = 0;
  double worst = 0.0;
  while (checked < 20 && tried < 200) {
    ++tried;
    const Pose T_og = randomGrasp(rng);
    evaluateTov(setup_.chain, setup_.model, data, T_og, setup_.seed_q);
    if (!data.feasible) continue;
    Vec6 fd;
    if (!finiteDifferenceGradient(setup_.chain, setup_.model, data, scratch, T_og, setup_.seed_q, 1e-5, fd)) continue;
    const double rel = (data.grad - fd).norm() / fd.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-5) << "grasp " << checked << "\nexact " << data.grad.transpose() << "\nfd    " << fd.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 20) << "too few feasible grasps among " << tried;
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("[ %s ] worst relative error over %d grasps: %.3g\n", GetParam().scenario, checked, worst);
}

TEST_P(TovGradient, RotationAboutTheLastJointAxisLeavesHUnchanged) {
  // The TCP lies on joint 6's axis (the approach axis z_g): turning the grasp about it only
  // shifts q6, so H is unchanged and the gradient has no component along that rotation.
  TovData data(setup_.chain, setup_.model), turned(setup_.chain, setup_.model);
  const Pose T_og = centre_;
  evaluateTov(setup_.chain, setup_.model, data, T_og, setup_.seed_q);
  ASSERT_TRUE(data.feasible);
  const Vec3 axis_o = T_og.linear().col(2);  // gripper z in the object frame
  for (double angle : {0.3, -0.7}) {
    Vec6 x = Vec6::Zero();
    x.tail<3>() = angle * axis_o;
    VecQ seed = setup_.seed_q;
    evaluateTov(setup_.chain, setup_.model, turned, perturbGrasp(T_og, x), seed);
    ASSERT_TRUE(turned.feasible) << infeasibilityName(turned.reason);
    EXPECT_NEAR(turned.H, data.H, 1e-9 * data.H);
    EXPECT_NEAR(turned.joint_velocity_integral, data.joint_velocity_integral, 1e-9);
  }
  const double along = data.grad.tail<3>().dot(axis_o);
  EXPECT_LT(std::abs(along), 1e-9 * data.grad.norm()) << "grad " << data.grad.transpose();
}

TEST_P(TovGradient, PaperVariantIsAnApproximationOfTheExactGradient) {
  Scenario sc = setup_.scenario;
  sc.tov.gradient = GradientMethod::kPaper;
  const TovSetup paper = makeTovSetup(sc);
  TovData exact(setup_.chain, setup_.model), approx(paper.chain, paper.model);
  const Pose T_og = centre_;
  evaluateTov(setup_.chain, setup_.model, exact, T_og, setup_.seed_q);
  evaluateTov(paper.chain, paper.model, approx, T_og, paper.seed_q);
  ASSERT_TRUE(exact.feasible && approx.feasible);
  EXPECT_DOUBLE_EQ(exact.H, approx.H);  // same cost, different derivative
  EXPECT_GT((exact.grad - approx.grad).norm(), 1e-6 * exact.grad.norm());
}

TEST_P(TovGradient, WarmStartGivesTheSameAnswerAsColdStart) {
  TovData cold(setup_.chain, setup_.model), warm(setup_.chain, setup_.model);
  const Pose T_og = centre_;
  const Pose moved = perturbGrasp(T_og, (Vec6() << 1e-4, 0, -1e-4, 0, 1e-2, 0).finished());
  evaluateTov(setup_.chain, setup_.model, warm, T_og, setup_.seed_q);
  evaluateTov(setup_.chain, setup_.model, warm, moved, setup_.seed_q, Seeding::kWarm);
  evaluateTov(setup_.chain, setup_.model, cold, moved, setup_.seed_q);
  ASSERT_TRUE(cold.feasible && warm.feasible);
  EXPECT_NEAR(warm.H, cold.H, 1e-11 * cold.H);
  EXPECT_TRUE(test::matricesNear(warm.grad, cold.grad, 1e-9 * cold.grad.norm()));
}

TEST_P(TovGradient, SimpsonAndTrapezoidAgreeAsSamplesGrow) {
  Scenario sc = setup_.scenario;
  sc.tov.samples = 401;
  const TovSetup trap = makeTovSetup(sc);
  sc.tov.quadrature = Quadrature::kSimpson;
  const TovSetup simp = makeTovSetup(sc);
  TovData a(trap.chain, trap.model), b(simp.chain, simp.model);
  const Pose T_og = centre_;
  evaluateTov(trap.chain, trap.model, a, T_og, trap.seed_q);
  evaluateTov(simp.chain, simp.model, b, T_og, simp.seed_q);
  ASSERT_TRUE(a.feasible && b.feasible);
  EXPECT_NEAR(a.H, b.H, 1e-4 * b.H);
}

// The joint-limit penalty (beyond the paper) and its exact gradient, against central differences,
// on T2 with soft limits: its intuitive grasp's path takes q5 past its limit, so the penalty is
// large there and its gradient must point back into range.
class JointLimitPenalty : public test::MujocoTest {};

TEST_F(JointLimitPenalty, GradientMatchesCentralDifferences) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T2.yaml"));
  sc.grasp = {0, 0, 0, 0, 0, 1, 0};  // intuitive: past q5's limit with the box at x = 0.60
  sc.tov.joint_limits = false;
  sc.tov.joint_limit_margin = 0.35;
  sc.tov.report_min_singular_value = false;
  const TovSetup setup = makeTovSetup(sc);
  TovData data(setup.chain, setup.model), scratch(setup.chain, setup.model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec6 spread = (Vec6() << 0.02, 0.01, 0.01, 0.1, 0.2, 0.1).finished();
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 10; ++trial) {
    Vec6 x;
    for (int k = 0; k < 6; ++k) x[k] = spread[k] * u(rng);
    const Pose T_og = perturbGrasp(poseFromArray(sc.grasp), x);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    if (!data.feasible || !(data.limit_penalty > 0.01)) continue;
    Vec6 fd;
    bool ok = true;
    for (int k = 0; k < 6 && ok; ++k) {
      double P[2];
      for (int side = 0; side < 2; ++side) {
        Vec6 e = Vec6::Zero();
        e[k] = side == 0 ? 1e-6 : -1e-6;
        scratch.q = data.q;
        scratch.prev_evaluated = data.evaluated;
        scratch.prev_feasible = true;
        evaluateTov(setup.chain, setup.model, scratch, perturbGrasp(T_og, e), setup.seed_q, Seeding::kWarm);
        ok = ok && scratch.feasible;
        P[side] = scratch.limit_penalty;
      }
      fd[k] = (P[0] - P[1]) / 2e-6;
    }
    if (!ok) continue;
    const double rel = (data.limit_grad - fd).norm() / fd.norm();
    EXPECT_LT(rel, 1e-5) << "P " << data.limit_penalty << "\nexact " << data.limit_grad.transpose() << "\nfd    "
                         << fd.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 5);
  // Hard limits: the same grasp is infeasible.
  sc.tov.joint_limits = true;
  const TovSetup hard = makeTovSetup(sc);
  TovData hard_data(hard.chain, hard.model);
  evaluateTov(hard.chain, hard.model, hard_data, poseFromArray(sc.grasp), hard.seed_q);
  EXPECT_EQ(hard_data.reason, Infeasibility::kJointLimit);
}

// T1 and T3 around the intuitive grasp (top-down at the centre). On T2 the intuitive grasp's path
// leaves q5's range, so its grasps are taken around a feasible one tilted 27 deg about the object's
// y axis, whose path passes close to the wrist singularity.
const Pose7 kIntuitive{0, 0, 0, 0, 0, 1, 0};
const Pose7 kTiltedT2{0, 0, 0, 0.23344536385590547, 0, 0.9723699203976766, 0};  // R_y(pi - 27 deg)
const Vec6 kWide = (Vec6() << 0.04, 0.02, 0.04, 0.2, 0.2, 0.35).finished();
const Vec6 kNarrow = (Vec6() << 0.01, 0.01, 0.01, 0.02, 0.02, 0.1).finished();

INSTANTIATE_TEST_SUITE_P(PaperPaths, TovGradient,
                         // The hand-picked exp2 scene: the identified one is chosen for its near-singular
                         // paths, and near a singularity the central differences, not the gradient,
                         // lose their accuracy (seen at a far placement with the wide spread).
                         ::testing::Values(GradientCase{"exp2_handpicked_T1.yaml", kIntuitive, kWide},
                                           GradientCase{"execute_T2.yaml", kTiltedT2, kNarrow},
                                           GradientCase{"exp2_handpicked_T3.yaml", kIntuitive, kWide}),
                         [](const auto& info) {
                           const std::string name = info.param.scenario;
                           return name.substr(name.rfind('_') + 1, 2);
                         });

}  // namespace
}  // namespace tov
