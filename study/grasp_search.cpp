#include "study/grasp_search.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <Eigen/SVD>

#include "core/units.hpp"
#include "study/columns.hpp"
#include "study/tov_score_columns.hpp"

namespace tov {

namespace {

/// IK continuation of q (holding T_og) from object pose A to B in 1 cm / 2 deg steps.
bool carryAlong(const Chain& chain, ChainData& cd, const TovOptions& opt, const Pose& A, const Pose& B,
                const Pose& T_og, VecQ& q) {
  const Vec3 dp = B.translation() - A.translation();
  const Vec3 dr = so3Log(B.linear() * A.linear().transpose());
  const int steps = std::max(
      {1, static_cast<int>(std::ceil(dp.norm() / 0.01)), static_cast<int>(std::ceil(dr.norm() / degToRad(2.0)))});
  for (int k = 1; k <= steps; ++k) {
    const double a = static_cast<double>(k) / steps;
    const Pose T = makePose(A.translation() + a * dp, so3Exp(a * dr) * A.linear());
    if (solveIk(chain, cd, opt.task, opt.ik, T * T_og, q).status != IkStatus::kConverged) return false;
  }
  return chain.firstLimitViolation(q) < 0;
}

}  // namespace

GraspScore optimumScore(const PlacedProblem& p, const GraspOptimum& best) {
  GraspScore s;
  const GraspCheck check = checkGrasp(p.admissibility, best.T_og);
  s.admissible = check.admissible();
  s.admissibility = graspFaultName(check.fault);
  s.feasible = best.found;
  s.reason = best.found ? "ok" : "not_found";
  if (best.found) s.tov = best.tov;
  return s;
}

TovOptions scoringOptions(const TovOptions& options) {
  TovOptions o = options;
  o.joint_limits = true;
  o.joint_limit_margin = 0.0;
  o.joint_limit_weight = 0.0;
  o.report_min_singular_value = true;
  return o;
}

Scenario placeScenario(const Scenario& base, double x, double y, double yaw_deg, int rotation_sign) {
  Scenario s = base;
  const Pose T0 = poseFromArray(base.object.pose);
  const Mat3 R = so3Exp(Vec3(0.0, 0.0, degToRad(yaw_deg))) * T0.linear();
  s.object.pose = poseToArray(makePose(Vec3(x, y, T0.translation().z()), R));
  s.path.rotation_deg = rotation_sign * base.path.rotation_deg;
  return s;
}

PlacedProblem makePlacedProblem(const Chain& chain, const Scenario& base, const VecQ& base_seed,
                                const Scenario& placed) {
  PlacedProblem p;
  p.scenario = placed;
  p.model = makeTovModel(*makeObjectPath(placed), scoringOptions(placed.tov));
  const Pose T_ro0 = p.model.path.front().T_ro;
  p.admissibility = scenarioAdmissibility(placed, T_ro0);
  p.T_og_intuitive = poseFromArray(placed.grasp);
  ChainData cd(chain);
  const TovOptions& opt = p.model.options;
  const Pose T_base = poseFromArray(base.object.pose);
  VecQ q = base_seed;
  p.seeded = solveIk(chain, cd, opt.task, opt.ik, T_base * p.T_og_intuitive, q).status == IkStatus::kConverged &&
             carryAlong(chain, cd, opt, T_base, T_ro0, p.T_og_intuitive, q);
  if (!p.seeded) {
    q = base_seed;
    p.seeded = solveIk(chain, cd, opt.task, opt.ik, T_ro0 * p.T_og_intuitive, q).status == IkStatus::kConverged;
  }
  p.q_seed = q;
  return p;
}

bool homeConfiguration(const Chain& chain, const PlacedProblem& p, double height, VecQ& q) {
  const Pose T_ro0 = p.model.path.front().T_ro;
  const Vec3 x_o = T_ro0.linear().col(0);
  // TCP frame: z down, y along the object's y (horizontal part), x = y cross z.
  Mat3 R;
  R.col(2) = -Vec3::UnitZ();
  R.col(0) = Vec3(x_o.x(), x_o.y(), 0.0).normalized() * -1.0;
  R.col(1) = R.col(2).cross(R.col(0));
  const Pose T_top = makePose(T_ro0.translation() + height * Vec3::UnitZ(), R);
  ChainData cd(chain);
  q = p.q_seed;
  // From the intuitive grasp (TCP at the centre) up to the home pose, in the object frame.
  return seedTowardGrasp(chain, cd, p.model.options, T_ro0, p.T_og_intuitive, T_ro0.inverse() * T_top, q,
                         std::max(1, static_cast<int>(std::ceil(height / 0.01)))) &&
         chain.firstLimitViolation(q) < 0;
}

double alongObjectSigmaMin(const Chain& chain, const PlacedProblem& p) {
  if (!p.seeded) return 0.0;
  const GraspAdmissibility& a = p.admissibility;
  const double half = std::max(0.0, std::min(0.5 * a.size[0] - a.limits.contact_margin, a.limits.max_centre_offset));
  ChainData cd(chain);
  const Pose T_ro0 = p.model.path.front().T_ro;
  double lowest = std::numeric_limits<double>::infinity();
  constexpr double kTilt = degToRad(10.0);
  for (double f : {-1.0, -0.5, 0.5, 1.0})
    for (double tilt : {-kTilt, 0.0, kTilt}) {
      Pose T = p.T_og_intuitive;
      T.translation().x() += f * half;
      T.linear() = T.linear() * so3Exp(Vec3(0.0, tilt, 0.0));
      T = projectGrasp(a, T);  // off the table
      VecQ q = p.q_seed;
      if (!seedTowardGrasp(chain, cd, p.model.options, T_ro0, p.T_og_intuitive, T, q) ||
          chain.firstLimitViolation(q) >= 0)
        return 0.0;
      const Eigen::MatrixXd J = cd.J;  // seedTowardGrasp leaves the Jacobian at q in cd
      lowest = std::min(lowest, Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff());
    }
  return lowest;
}

GraspScore scoreGrasp(const Chain& chain, const PlacedProblem& p, GraspOptimizerData& data, const Pose& T_og) {
  GraspScore s;
  const GraspCheck check = checkGrasp(p.admissibility, T_og);
  s.admissible = check.admissible();
  s.admissibility = graspFaultName(check.fault);
  if (!p.seeded) {
    s.reason = "no_ik_seed";
    return s;
  }
  VecQ q = p.q_seed;
  if (!seedTowardGrasp(chain, data.chain, p.model.options, p.model.path.front().T_ro, p.T_og_intuitive, T_og, q)) {
    s.reason = "ik_failed";
    return s;
  }
  TovData& d = data.a;
  evaluateTov(chain, p.model, d, T_og, q);
  s.feasible = d.feasible;
  s.reason = infeasibilityName(d.reason);
  if (d.feasible) s.tov = tovScore(d);
  return s;
}

GraspOptimum searchOptimum(const Chain& chain, const PlacedProblem& p, GraspOptimizerData& data, const Pose& T_start,
                           const GraspOptimizerOptions& options) {
  if (!p.seeded) return {};
  std::vector<Pose> starts{T_start};
  for (const Pose& s : spreadOfStarts(p.admissibility, p.T_og_intuitive)) starts.push_back(s);
  return optimizeGrasp(chain, p.model, p.admissibility, data, starts, p.T_og_intuitive, p.q_seed, options);
}

SweepRange parseSweepRange(const std::string& text, const std::string& what) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  if (!text.empty() && text.back() == ':') parts.push_back("");
  auto number = [&](const std::string& t) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size() || !std::isfinite(v))
      throw ConfigError(what + ": '" + text + "' is not a range lo:hi:n or a number");
    return v;
  };
  SweepRange r;
  if (parts.size() == 1) {
    r.lo = r.hi = number(parts[0]);
    return r;
  }
  if (parts.size() != 3) throw ConfigError(what + ": '" + text + "' is not a range lo:hi:n or a number");
  r.lo = number(parts[0]);
  r.hi = number(parts[1]);
  const double n = number(parts[2]);
  if (!(n >= 1.0 && n <= 1000.0 && n == std::floor(n)))
    throw ConfigError(what + ": the count in '" + text + "' must be a whole number from 1 to 1000");
  r.n = static_cast<int>(n);
  if (r.n > 1 && !(r.hi > r.lo)) throw ConfigError(what + ": '" + text + "' needs hi > lo");
  return r;
}

std::string pathLabel(const Scenario& scenario, int rotation_sign, bool show_sign) {
  std::string label = scenario.name;
  const size_t us = label.rfind('_');
  if (us != std::string::npos && us + 1 < label.size()) label = label.substr(us + 1);
  if (show_sign) {
    std::ostringstream o;
    o << label << (rotation_sign * scenario.path.rotation_deg >= 0 ? "+" : "-") << std::abs(scenario.path.rotation_deg);
    label = o.str();
  }
  return label;
}

std::vector<SweepRow> runSweep(const SweepSpec& spec, const std::function<void(int, int)>& progress) {
  // Setups on this thread (model loading is not thread-safe to share; chains are const after).
  std::vector<TovSetup> setups;
  for (const SweepPath& p : spec.paths) setups.push_back(makeTovSetup(p.scenario));
  const int per_path = spec.x.n * spec.y.n * spec.yaw.n;
  const int total = per_path * static_cast<int>(spec.paths.size());
  std::vector<SweepRow> rows(total);
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  std::exception_ptr error;
  auto worker = [&] {
    std::vector<std::unique_ptr<GraspOptimizerData>> data(setups.size());
    for (int job; (job = next.fetch_add(1)) < total;) {
      try {
        const int path = job / per_path;
        const int rest = job % per_path;
        const int ix = rest % spec.x.n, iy = (rest / spec.x.n) % spec.y.n, iyaw = rest / (spec.x.n * spec.y.n);
        const TovSetup& setup = setups[path];
        const SweepPath& sp = spec.paths[path];
        const Scenario placed =
            placeScenario(sp.scenario, spec.x.at(ix), spec.y.at(iy), spec.yaw.at(iyaw), sp.rotation_sign);
        const PlacedProblem problem = makePlacedProblem(setup.chain, sp.scenario, setup.seed_q, placed);
        if (!data[path]) data[path] = std::make_unique<GraspOptimizerData>(setup.chain, problem.model);
        SweepRow& row = rows[job];
        row.label = sp.label;
        row.x = spec.x.at(ix);
        row.y = spec.y.at(iy);
        row.yaw_deg = spec.yaw.at(iyaw);
        row.rotation_deg = placed.path.rotation_deg;
        row.seeded = problem.seeded;
        row.q_seed = problem.q_seed;
        row.along_sigma_min = alongObjectSigmaMin(setup.chain, problem);
        row.graspable_along = row.along_sigma_min >= problem.model.options.singular_threshold;
        row.intuitive = scoreGrasp(setup.chain, problem, *data[path], problem.T_og_intuitive);
        if (spec.optimum && problem.seeded) {
          const GraspOptimum best = searchOptimum(setup.chain, problem, *data[path], problem.T_og_intuitive);
          row.evaluations = best.evaluations;
          row.optimum_found = best.found;
          if (best.found) {
            row.T_og_optimum = best.T_og;
            row.optimum = optimumScore(problem, best);
          }
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!error) error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, total);
    }
  };
  const int n = spec.threads > 0 ? spec.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return rows;
}

namespace {

bool intuitiveFeasible(const SweepRow& r) { return r.intuitive.feasible; }
bool optimumScored(const SweepRow& r) { return r.optimum.feasible; }
/// The optimum was found and its path is feasible.
bool optimumFeasible(const SweepRow& r) { return r.optimum_found && r.optimum.feasible; }
bool bothFeasible(const SweepRow& r) { return optimumFeasible(r) && r.intuitive.feasible; }
bool seeded(const SweepRow& r) { return r.seeded; }

// The sweep's names of the two scores (shorter than trials.csv's).
constexpr TovScoreNames kIntuitiveNames = {{"intuitive_H"}, {"intuitive_jvi"}, {"intuitive_sigma_min"}};
constexpr TovScoreNames kOptimumNames = {{"optimum_H"}, {"optimum_jvi"}, {"optimum_sigma_min"}};

/// Numbers in one cell, space-separated, with `precision` significant digits.
template <class V>
std::string spaced(const V& values, int precision) {
  std::ostringstream o;
  o.precision(precision);
  for (int i = 0; i < static_cast<int>(values.size()); ++i) o << (i ? " " : "") << values[i];
  return o.str();
}

const Columns<SweepRow> kSweepColumns = {
    field<&SweepRow::label>("path").quote(),
    field<&SweepRow::rotation_deg>("rotation_deg"),
    field<&SweepRow::x>("x"),
    field<&SweepRow::y>("y"),
    field<&SweepRow::yaw_deg>("yaw_deg"),
    field<&SweepRow::seeded>("seeded"),
    field<&SweepRow::intuitive, &GraspScore::admissible>("intuitive_admissible"),
    field<&SweepRow::intuitive, &GraspScore::feasible>("intuitive_feasible"),
    field<&SweepRow::intuitive, &GraspScore::reason>("intuitive_reason").quote(),
    tovScoreColumns<&SweepRow::intuitive, &GraspScore::tov>(kIntuitiveNames, intuitiveFeasible),
    field<&SweepRow::optimum_found>("optimum_found"),
    {"optimum_feasible", nullptr, [](const SweepRow& r) -> Cell { return optimumFeasible(r); }},
    tovScoreColumns<&SweepRow::optimum, &GraspScore::tov>(kOptimumNames, optimumScored),
    Column<SweepRow>{"optimum_grasp", nullptr,
                     [](const SweepRow& r) -> Cell { return spaced(poseToArray(r.T_og_optimum), 6); }}
        .when(optimumFeasible)
        .quote(),
    Column<SweepRow>{"reduction_H_pct", nullptr,
                     [](const SweepRow& r) -> Cell { return 100.0 * (1.0 - r.optimum.tov.H / r.intuitive.tov.H); }}
        .when(bothFeasible),
    Column<SweepRow>{"reduction_jvi_pct", nullptr,
                     [](const SweepRow& r) -> Cell {
                       return 100.0 *
                              (1.0 - r.optimum.tov.joint_velocity_integral / r.intuitive.tov.joint_velocity_integral);
                     }}
        .when(bothFeasible),
    field<&SweepRow::evaluations>("evaluations"),
    Column<SweepRow>{
        "seed_q_deg", nullptr,
        [](const SweepRow& r) -> Cell { return spaced(r.q_seed.unaryExpr([](double q) { return radToDeg(q); }), 8); }}
        .when(seeded)
        .quote(),
    field<&SweepRow::along_sigma_min>("along_sigma_min"),
    field<&SweepRow::graspable_along>("graspable_along"),
};

}  // namespace

std::string sweepCsv(const std::vector<SweepRow>& rows) { return csvTable(kSweepColumns, rows); }

}  // namespace tov
