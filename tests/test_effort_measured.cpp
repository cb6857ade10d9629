// The torque effort predicted by inverse dynamics (sim/torque_effort.hpp) against the effort the
// arm's motors spend in a MuJoCo execution (ExecutionResult::effort_measured), at 10 grasps per
// exp2 path: their Spearman rank correlation, per path and pooled. The 30 pairs go to
// effort_predicted_measured.csv in the working directory (renders/plot_effort.py draws them).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/units.hpp"
#include "mujoco_test.hpp"
#include "sim/execution.hpp"

namespace tov {
namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<int> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size(); ++i) r[order[i]] = static_cast<double>(i);
  return r;
}

/// Spearman's rank correlation (no ties in continuous data): Pearson's of the ranks.
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = (n - 1.0) / 2.0;
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return sab / std::sqrt(saa * sbb);
}

/// Grasp j: along the box's length from -4.5 to +4.5 cm (cycling), yawed and tilted by a few degrees.
Vec6 graspOffset(int j) {
  Vec6 x;
  x << -0.045 + 0.01 * (j % 10) + 0.0025 * (j / 10), 0.002 * std::sin(1.7 * j), 0.0, degToRad(4.0) * std::cos(2.0 * j),
      0.0, degToRad(8.0) * std::sin(1.0 * j);
  return x;
}

class EffortMeasured : public test::MujocoTest {};

TEST_F(EffortMeasured, PredictedEffortRanksTheExecutionsEffort) {
  std::ofstream csv("effort_predicted_measured.csv");
  csv << "path,grasp,dx_m,dy_m,dz_m,dthx_rad,dthy_rad,dthz_rad,effort_predicted_s,effort_measured_s,H\n";
  csv.precision(10);
  std::vector<double> all_pred, all_meas;
  for (const char* path : {"T1", "T2", "T3"}) {
    const ExecutionSetup ex =
        makeExecutionSetup(loadScenario(test::sourcePath(std::string("scenarios/exp2_") + path + ".yaml")));
    const TovSetup& setup = ex.tov;
    const Scenario& sc = ex.scenario();
    const EffortModel model = makeEffortModel(setup, ex.scene.model.get());
    EffortData effort(setup.chain, model);
    TovData tov(setup.chain, setup.model);
    std::vector<double> pred, meas;
    int skipped = 0;
    for (int j = 0; pred.size() < 10 && j < 40; ++j) {
      // Feasible and executable grasps only: an infeasible path or a failed execution is skipped.
      const Vec6 x = graspOffset(j);
      const Pose T_og = perturbGrasp(poseFromArray(sc.grasp), x);
      evaluateTov(setup.chain, setup.model, tov, T_og, setup.seed_q);
      if (!tov.feasible || !evaluateEffort(setup.chain, model, effort, T_og, setup.seed_q)) {
        ++skipped;
        continue;
      }
      const ExecutionResult r = runExecution(ex.scene, ex.data.get(), *ex.path, setup.model, T_og, setup.seed_q,
                                             sc.execution.config, sc.execution.controller, nullptr, nullptr, &tov);
      if (!(r.grasped && r.arrived)) {
        std::printf("%s grasp %d skipped: %s\n", path, j, r.reason.c_str());
        ++skipped;
        continue;
      }
      pred.push_back(effort.E);
      meas.push_back(r.effort_measured);
      csv << path << "," << j;
      for (int i = 0; i < 6; ++i) csv << "," << x[i];
      csv << "," << effort.E << "," << r.effort_measured << "," << tov.H << "\n";
    }
    ASSERT_EQ(pred.size(), 10u) << path << ": " << skipped << " grasps skipped";
    const double rho = spearman(pred, meas);
    double worst = 0.0;
    for (size_t i = 0; i < pred.size(); ++i) worst = std::max(worst, std::abs(meas[i] / pred[i] - 1.0));
    std::printf(
        "%s: Spearman rho(predicted, measured) = %.4f over 10 grasps (%d skipped); E predicted %.5g..%.5g s, measured/"
        "predicted - 1 up to %.3g\n",
        path, rho, skipped, *std::min_element(pred.begin(), pred.end()), *std::max_element(pred.begin(), pred.end()),
        worst);
    EXPECT_GE(rho, 0.9) << path;
    all_pred.insert(all_pred.end(), pred.begin(), pred.end());
    all_meas.insert(all_meas.end(), meas.begin(), meas.end());
  }
  const double pooled = spearman(all_pred, all_meas);
  std::printf("pooled: Spearman rho = %.4f over 30 grasps\n", pooled);
  EXPECT_GE(pooled, 0.9);
}

}  // namespace
}  // namespace tov
