// The scene identification (placement sweeps) and the admissible optimum of each exp2 path.
#include <filesystem>
#include <sstream>

#include "config/tov_setup.hpp"
#include "study/experiment_parts.hpp"
#include "study/grasp_search.hpp"
#include "study/placement_sweep.hpp"
#include "study/tov_score_columns.hpp"

namespace tov {

nlohmann::json runSceneSweeps(const ReproduceArgs& args) {
  const std::string& dir = args.scenarios_dir;
  const int points = args.sweep_points;
  nlohmann::json j;
  // A range "lo:hi:n" with `points` in place of n (unchanged for 0).
  auto resampled = [points](const std::string& range) {
    return points > 0 ? range.substr(0, range.rfind(':') + 1) + std::to_string(points) : range;
  };
  SweepArgs sweep;
  sweep.x = resampled(sweep.x);
  sweep.y = resampled(sweep.y);
  const nlohmann::json coarse = {{"x", sweep.x}, {"y", sweep.y}};
  for (size_t i = 0; i < experiment("sweep").scenarios.size(); ++i)
    sweep.scenarios.push_back(scenarioFile(dir, "sweep", i));
  sweep.both_signs = {"T2"};
  sweep.optimum = "needed";  // the criterion (renders/plot_sweep.py) reads no other optimum
  sweep.threads = args.threads;
  sweep.out_dir = args.out_dir + "/sweep/coarse";
  sweepPlacements(sweep);
  const Pose7 p = loadScenario(sweep.scenarios.front()).object.pose;
  auto range = [](double c, double half, int n) {
    std::ostringstream o;
    o << c - half << ":" << c + half << ":" << n;
    return o.str();
  };
  const int zoom_points = points > 0 ? points : 9;
  sweep.x = range(p[0], 0.08, zoom_points);
  sweep.y = range(p[1], 0.08, zoom_points);
  sweep.out_dir = args.out_dir + "/sweep/zoom";
  sweepPlacements(sweep);
  j["scenario_placement"] = {p[0], p[1]};
  const Scenario t2 = loadScenario(sweep.scenarios[1]);
  j["scenario_T2"] = pathLabel(t2, 1, true);
  const std::filesystem::path handpicked = scenarioFile(dir, "handpicked");
  if (std::filesystem::exists(handpicked)) {
    const Pose7 h = loadScenario(handpicked.string()).object.pose;
    j["handpicked_placement"] = {h[0], h[1]};
  }
  j["coarse"] = coarse;
  j["zoom"] = {{"x", sweep.x}, {"y", sweep.y}};
  return j;
}

namespace {

/// The intuitive grasp's score beside the optimum's (kTovScoreKeys).
constexpr TovScoreNames kIntuitiveKeys = {{nullptr, "intuitive_H"},
                                          {nullptr, "intuitive_joint_velocity_integral"},
                                          {nullptr, "intuitive_min_singular_value"}};

}  // namespace

nlohmann::json runOptima(const ReproduceArgs& args) {
  nlohmann::json j;
  const Experiment& e = experiment("optimum");
  for (size_t i = 0; i < e.scenarios.size(); ++i) {
    const std::string path(e.scenarios[i].label);
    const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(args.scenarios_dir, e.name, i)));
    const PlacedProblem p = makePlacedProblem(setup.chain, setup.scenario, setup.seed_q, setup.scenario);
    GraspOptimizerData data(setup.chain, p.model);
    const GraspScore start = scoreGrasp(setup.chain, p, data, p.T_og_intuitive);
    const GraspOptimum best = searchOptimum(setup.chain, p, data, p.T_og_intuitive);
    if (!best.found || !start.feasible) {
      j[path] = nullptr;
      continue;
    }
    const Pose7 g = poseToArray(best.T_og);
    nlohmann::json& o = j[path] = toJson(tovScoreColumns<&GraspOptimum::tov>(kTovScoreKeys), best);
    o.update(toJson(tovScoreColumns<&GraspScore::tov>(kIntuitiveKeys), start));
    o["grasp"] = std::vector<double>(g.begin(), g.end());
    // The reductions under the names `tovsim optimize --json` and the sweep's CSV give them.
    o["reduction_H_pct"] = 100.0 * (1.0 - best.tov.H / start.tov.H);
    o["reduction_jvi_pct"] = 100.0 * (1.0 - best.tov.joint_velocity_integral / start.tov.joint_velocity_integral);
  }
  return j;
}

}  // namespace tov
