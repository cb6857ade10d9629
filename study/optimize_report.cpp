#include "study/optimize_report.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/units.hpp"
#include "study/grasp_search.hpp"
#include "study/tov_score_columns.hpp"

namespace tov {

namespace {

using nlohmann::json;

bool feasible(const GraspScore& s) { return s.feasible; }

json scoreJson(const GraspScore& s, const Pose& T_og) {
  json j = summaryJson(tovScoreColumns<&GraspScore::tov>(kTovScoreKeys, feasible), s);  // null where infeasible
  const Pose7 p = poseToArray(T_og);
  j["grasp"] = std::vector<double>(p.begin(), p.end());
  j["admissible"] = s.admissible;
  j["admissibility"] = s.admissibility;
  j["feasible"] = s.feasible;
  j["reason"] = s.reason;
  return j;
}

std::string poseText(const Pose& T) {
  std::ostringstream o;
  o.precision(6);
  const Pose7 p = poseToArray(T);
  for (int i = 0; i < 7; ++i) o << (i ? " " : "") << p[i];
  return o.str();
}

std::string scoreText(const GraspScore& s) {
  std::ostringstream o;
  o.precision(5);
  if (s.feasible)
    o << "H " << s.tov.H << ", joint-velocity integral " << s.tov.joint_velocity_integral << " rad, sigma_min "
      << s.tov.min_singular_value;
  else
    o << "infeasible (" << s.reason << ")";
  o << (s.admissible ? ", admissible" : ", inadmissible (" + s.admissibility + ")");
  return o.str();
}

}  // namespace

OptimizeReport optimizeReport(const TovSetup& setup, const Pose& T_start, bool local) {
  const Scenario& sc = setup.scenario;
  const PlacedProblem p = makePlacedProblem(setup.chain, sc, setup.seed_q, sc);
  if (!p.seeded) throw std::runtime_error("no IK solution for the intuitive grasp from robot.seed_q_deg");
  GraspOptimizerData data(setup.chain, p.model);
  const GraspScore start = scoreGrasp(setup.chain, p, data, T_start);
  const GraspOptimum best =
      local ? optimizeGrasp(setup.chain, p.model, p.admissibility, data, {T_start}, p.T_og_intuitive, p.q_seed)
            : searchOptimum(setup.chain, p, data, T_start);
  const GraspScore opt = optimumScore(p, best);
  const bool reduction = best.found && start.feasible;
  const double dH = reduction ? 100.0 * (1.0 - opt.tov.H / start.tov.H) : 0.0;
  const double dJ =
      reduction ? 100.0 * (1.0 - opt.tov.joint_velocity_integral / start.tov.joint_velocity_integral) : 0.0;
  OptimizeReport report;
  report.found = best.found;
  json& out = report.json;
  out["scenario"] = sc.name;
  out["start"] = scoreJson(start, T_start);
  out["optimum"] = best.found ? scoreJson(opt, best.T_og) : json(nullptr);
  out["optimum_from_start"] = best.found ? json(best.start) : json(nullptr);
  out["starts"] = local ? 1 : 1 + static_cast<int>(spreadOfStarts(p.admissibility, p.T_og_intuitive).size());
  out["evaluations"] = best.evaluations;
  out["reduction_H_pct"] = reduction ? json(dH) : json(nullptr);
  out["reduction_jvi_pct"] = reduction ? json(dJ) : json(nullptr);
  auto degrees = [](const VecQ& q) {
    std::vector<double> v;
    for (int i = 0; i < q.size(); ++i) v.push_back(radToDeg(q[i]));
    return v;
  };
  // The arm holding the intuitive grasp (robot.seed_q_deg's branch) and, on that branch, the
  // scene's home pose (models/scene_tabletop.xml: TCP 0.25 m above the object, pointing down).
  out["arm_intuitive_q_deg"] = degrees(p.q_seed);
  VecQ home;
  out["arm_home_q_deg"] = homeConfiguration(setup.chain, p, 0.25, home) ? json(degrees(home)) : json(nullptr);
  out["units"] = {{"grasp", "x y z qw qx qy qz, object frame (m)"}, {"joint_velocity_integral", "rad"}};
  std::ostringstream text;
  text << "scenario: " << sc.name << "\n"
       << "start:    " << poseText(T_start) << "\n          " << scoreText(start) << "\n";
  if (best.found)
    text << "optimum:  " << poseText(best.T_og) << "\n          " << scoreText(opt) << "\n"
         << (local ? std::string("          local descent from the start, ")
                   : "          from start " + std::to_string(best.start) + " of the start and its spread, ")
         << best.evaluations << " TOV evaluations\n";
  else
    text << "optimum:  no start reached a feasible admissible grasp\n";
  if (reduction) text << "reduction against the start: H " << dH << " %, joint-velocity integral " << dJ << " %\n";
  report.text = text.str();
  return report;
}

}  // namespace tov
