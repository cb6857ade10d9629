// dE/dx of the torque effort (sim/torque_effort.hpp) on the exp2 paths and the Panda's: the exact
// gradient against extrapolated central differences of E, at 10 grasps per path near the intuitive
// one; and the scenario's `effort` section.
#include <cmath>
#include <cstdio>
#include <vector>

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

/// Central differences of E extrapolated to the limit (Richardson: (4 D(h) - D(2h)) / 3), so that
/// their truncation (h^4) and rounding (of E over h) stay well under the tolerance.
Vec6 extrapolatedDifferences(const TovSetup& setup, const EffortModel& model, EffortData& data, const Pose& T_og) {
  constexpr double kH = 1e-4;
  Vec6 g1, g2;
  EXPECT_TRUE(effortFiniteDifferenceGradient(setup.chain, model, data, T_og, setup.seed_q, kH, g1));
  EXPECT_TRUE(effortFiniteDifferenceGradient(setup.chain, model, data, T_og, setup.seed_q, 2.0 * kH, g2));
  return (4.0 * g1 - g2) / 3.0;
}

/// The exact gradient against the extrapolated central differences at 10 feasible grasps near the
/// intuitive one per scenario; returns the worst difference relative to the gradient's largest
/// component.
double worstAgainstDifferences(const std::vector<const char*>& scenarios, double tolerance) {
  double worst = 0.0;
  for (const char* name : scenarios) {
    const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
    const EffortModel model = makeEffortModel(setup);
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
      const Vec6 fd = extrapolatedDifferences(setup, model, data, T_og);
      const double E = data.E;
      EXPECT_TRUE(evaluateEffortGradient(setup.chain, model, data, T_og, setup.seed_q)) << name << " " << j;
      EXPECT_EQ(data.E, E) << "the gradient's evaluation is E's";
      const double rel = (data.grad - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
      worst = std::max(worst, rel);
      EXPECT_LT(rel, tolerance) << name << " grasp " << j << "\nexact " << data.grad.transpose() << "\nfd    "
                                << fd.transpose();
      if (tested == 1)
        std::printf("%s: E = %.6g s, dE/dx = [%.5g %.5g %.5g | %.5g %.5g %.5g], rel. diff to differences %.2g\n", name,
                    E, data.grad[0], data.grad[1], data.grad[2], data.grad[3], data.grad[4], data.grad[5], rel);
    }
    EXPECT_EQ(tested, 10) << name;
    std::printf("%s: %d grasps tested, %d infeasible perturbations skipped\n", name, tested, skipped);
  }
  return worst;
}

TEST_F(EffortGradient, ExactGradientMatchesCentralDifferencesOnT1ToT3) {
  constexpr double kRelTol = 1e-6;
  const double worst = worstAgainstDifferences({"exp2_T1.yaml", "exp2_T2.yaml", "exp2_T3.yaml"}, kRelTol);
  std::printf("worst relative difference of the exact gradient to the central differences: %.3g (tolerance %.0e)\n",
              worst, kRelTol);
}

TEST_F(EffortGradient, ExactGradientMatchesCentralDifferencesOnThePanda) {
  // The redundant resolution: dq/dx through the projection's forward recursion.
  constexpr double kRelTol = 1e-6;
  const double worst = worstAgainstDifferences({"panda_exp2_T1.yaml"}, kRelTol);
  std::printf("Panda: worst relative difference to the central differences: %.3g (tolerance %.0e)\n", worst, kRelTol);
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
