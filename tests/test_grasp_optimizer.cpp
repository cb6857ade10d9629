// The admissible optimum (core/grasp_optimizer, sim/grasp_search): on each experiment-2 path,
// optimising from three different starting grasps ends within 1 % of the H of a dense grid
// search (offset along the box x tilt about the closing axis x approach yaw, >= 2000 admissible
// grasps), or below it, and every returned grasp is admissible; the sweep's pieces on bad input.
#include <cstdio>

#include <gtest/gtest.h>

#include "config/yaml_strict.hpp"
#include "core/grasp_optimizer.hpp"
#include "core/units.hpp"
#include "study/grasp_search.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

constexpr double kDeg = degToRad(1.0);

class GraspOptimizerTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    setup_ = std::make_unique<TovSetup>(
        makeTovSetup(loadScenario(test::sourcePath(std::string("scenarios/exp2_") + GetParam() + ".yaml"))));
    problem_ = makePlacedProblem(setup_->chain, setup_->scenario, setup_->seed_q, setup_->scenario);
    ASSERT_TRUE(problem_.seeded);
    data_ = std::make_unique<GraspOptimizerData>(setup_->chain, problem_.model);
  }
  /// The intuitive grasp moved by `offset` along the box, tilted about the closing axis and
  /// turned about the approach, then projected (which raises the TCP off the table if needed).
  Pose grasp(double offset, double tilt_deg, double yaw_deg) const {
    Pose T = problem_.T_og_intuitive;
    T.translation().x() += offset;
    T.linear() = T.linear() * so3Exp(Vec3(0, tilt_deg * kDeg, 0)) * so3Exp(Vec3(0, 0, yaw_deg * kDeg));
    return projectGrasp(problem_.admissibility, T);
  }
  std::unique_ptr<TovSetup> setup_;
  PlacedProblem problem_;
  std::unique_ptr<GraspOptimizerData> data_;
};

TEST_P(GraspOptimizerTest, MatchesADenseGridFromThreeStarts) {
  // The grid: 21 offsets over the admissible +-5 cm x 25 tilts over +-60 deg x 5 yaws over +-14 deg.
  int admissible = 0;
  double grid_best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 21; ++i)
    for (int j = 0; j < 25; ++j)
      for (int k = 0; k < 5; ++k) {
        const Pose T = grasp(-0.05 + 0.005 * i, -60.0 + 5.0 * j, -14.0 + 7.0 * k);
        if (!checkGrasp(problem_.admissibility, T).admissible()) continue;
        ++admissible;
        const GraspScore s = scoreGrasp(setup_->chain, problem_, *data_, T);
        if (s.feasible) grid_best = std::min(grid_best, s.tov.H);
      }
  ASSERT_GE(admissible, 2000);
  ASSERT_TRUE(std::isfinite(grid_best));
  for (const Pose& start : {problem_.T_og_intuitive, grasp(0.03, 20.0, 5.0), grasp(-0.035, -30.0, -10.0)}) {
    const GraspOptimum best = searchOptimum(setup_->chain, problem_, *data_, start);
    ASSERT_TRUE(best.found);
    EXPECT_TRUE(checkGrasp(problem_.admissibility, best.T_og).admissible());
    EXPECT_LE(best.tov.H, 1.01 * grid_best) << GetParam() << ": grid " << grid_best << ", optimum " << best.tov.H;
    std::printf("%s: %d admissible grid grasps, grid best H %.5f, optimum %.5f (%d evaluations)\n", GetParam(),
                admissible, grid_best, best.tov.H, best.evaluations);
    // The reported H is that of the returned grasp on the branch the optimiser followed.
    const GraspScore again = scoreGrasp(setup_->chain, problem_, *data_, best.T_og);
    EXPECT_TRUE(again.feasible);
    if (again.feasible) {
      EXPECT_NEAR(again.tov.H, best.tov.H, 1e-6 * best.tov.H);
    }
  }
}

TEST_P(GraspOptimizerTest, LocalDescentNeverRaisesHAndStaysAdmissible) {
  const GraspOptimum r = optimizeGraspLocal(setup_->chain, problem_.model, problem_.admissibility, *data_,
                                            problem_.T_og_intuitive, problem_.q_seed);
  ASSERT_TRUE(r.found);
  const GraspScore start = scoreGrasp(setup_->chain, problem_, *data_, problem_.T_og_intuitive);
  ASSERT_TRUE(start.feasible);
  EXPECT_LE(r.tov.H, start.tov.H);
  EXPECT_TRUE(checkGrasp(problem_.admissibility, r.T_og).admissible());
}

INSTANTIATE_TEST_SUITE_P(Exp2Paths, GraspOptimizerTest, ::testing::Values("T1", "T2", "T3"));

TEST(SweepRange, ParsesAndRejects) {
  const SweepRange r = parseSweepRange("0.3:0.5:5", "--x");
  EXPECT_EQ(r.n, 5);
  EXPECT_DOUBLE_EQ(r.at(0), 0.3);
  EXPECT_DOUBLE_EQ(r.at(4), 0.5);
  EXPECT_DOUBLE_EQ(parseSweepRange("0.4", "--x").at(0), 0.4);
  for (const char* bad :
       {"", "a", "0.3:0.5", "0.3:0.5:0", "0.5:0.3:3", "0.3:0.5:2.5", "0.3:nan:3", "1:2:3:4", "0.3:0.5:"})
    EXPECT_THROW(parseSweepRange(bad, "--x"), ConfigError) << bad;
}

}  // namespace
}  // namespace tov
