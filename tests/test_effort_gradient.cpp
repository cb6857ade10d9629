// dE/dx of the torque effort (sim/torque_effort.hpp) on the exp2 paths: the central differences of
// the default step against those of a step twice as large, at 10 grasps per path near the
// intuitive one; and the scenario's `effort` section.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/units.hpp"
#include "mujoco_test.hpp"

namespace tov {
namespace {

/// The intuitive grasp perturbed by a few mm and degrees (deterministic, grasp j of 10).
Pose nearIntuitive(const Pose& T_og, int j) {
  Vec6 x;
  x << 0.003 * std::cos(1.0 * j), 0.003 * std::sin(1.7 * j), 0.002 * std::sin(0.9 * j),
      degToRad(3.0) * std::sin(1.3 * j), degToRad(3.0) * std::cos(0.7 * j), degToRad(3.0) * std::sin(2.1 * j);
  return perturbGrasp(T_og, x);
}

class EffortGradient : public test::MujocoTest {};

// The step: h = 1e-4 (m, rad), the default gradient_step. Against 2h, the central differences
// differ by 3 c h^2 (their truncation), and by the rounding of E over h; both must stay under
// 1e-5 of the gradient's largest component.
TEST_F(EffortGradient, CentralDifferencesAgreeAcrossStepsOnT1ToT3) {
  constexpr double kH = 1e-4, kRelTol = 1e-5;
  double worst = 0.0;
  for (const char* name : {"exp2_T1.yaml", "exp2_T2.yaml", "exp2_T3.yaml"}) {
    const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
    const EffortModel model = makeEffortModel(setup);
    EXPECT_EQ(model.options.gradient_step, kH);
    EXPECT_EQ(model.duration, setup.scenario.execution.config.duration);
    EffortData data(setup.chain, model);
    TovData tov(setup.chain, setup.model);
    int tested = 0, skipped = 0;
    for (int j = 0; tested < 10 && j < 40; ++j) {
      // Kept feasible: a perturbation that makes the path infeasible (T2 passes near a
      // singularity) is skipped for the next one.
      const Pose T_og = nearIntuitive(poseFromArray(setup.scenario.grasp), j);
      evaluateTov(setup.chain, setup.model, tov, T_og, setup.seed_q);
      if (!tov.feasible) {
        ++skipped;
        continue;
      }
      ++tested;
      ASSERT_TRUE(evaluateEffortGradient(setup.chain, model, data, T_og, setup.seed_q, kH)) << name << " " << j;
      const Vec6 g1 = data.grad;
      const double E = data.E;
      ASSERT_TRUE(evaluateEffortGradient(setup.chain, model, data, T_og, setup.seed_q, 2.0 * kH));
      const Vec6 g2 = data.grad;
      EXPECT_EQ(data.E, E);
      const double rel = (g1 - g2).cwiseAbs().maxCoeff() / g1.cwiseAbs().maxCoeff();
      worst = std::max(worst, rel);
      EXPECT_LT(rel, kRelTol) << name << " grasp " << j;
      if (tested == 1)
        std::printf("%s: E = %.6g s, dE/dx = [%.5g %.5g %.5g | %.5g %.5g %.5g], rel. diff h vs 2h %.2g\n", name, E,
                    g1[0], g1[1], g1[2], g1[3], g1[4], g1[5], rel);
    }
    EXPECT_EQ(tested, 10) << name;
    std::printf("%s: %d grasps tested, %d infeasible perturbations skipped\n", name, tested, skipped);
  }
  std::printf("worst relative difference of the central differences, h = 1e-4 vs 2e-4: %.3g (tolerance %.0e)\n", worst,
              kRelTol);
}

TEST_F(EffortGradient, TheEffortSectionIsReadStrictly) {
  const std::string file = test::sourcePath("scenarios/exp2_T1.yaml");
  const Scenario sc = loadScenario(file);
  EXPECT_EQ(sc.effort.steps, 200);
  EXPECT_TRUE(sc.effort.gravity);
  EXPECT_EQ(sc.execution.config.effort_weights, sc.effort.weights);
}

}  // namespace
}  // namespace tov
