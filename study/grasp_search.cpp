#include "study/grasp_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include <Eigen/SVD>

#include "core/units.hpp"
#include "study/columns.hpp"
#include "study/job_pool.hpp"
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

bool sweepRowExecutable(const SweepRow& row) {
  return row.intuitive.admissible && row.intuitive.feasible && row.graspable_along;
}

std::vector<bool> sweepOptimumNeeded(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  const int paths = static_cast<int>(spec.paths.size());
  const int places = paths > 0 ? static_cast<int>(rows.size()) / paths : 0;
  // Scenario of each path, numbered 0..scenarios-1 (a path with index -1 is one of its own).
  std::vector<int> scenario(paths);
  std::vector<int> indices;
  for (int k = 0; k < paths; ++k) {
    const int index = spec.paths[k].scenario_index >= 0 ? spec.paths[k].scenario_index : -1 - k;
    const auto at = std::find(indices.begin(), indices.end(), index);
    scenario[k] = static_cast<int>(at - indices.begin());
    if (at == indices.end()) indices.push_back(index);
  }
  const int scenarios = static_cast<int>(indices.size());
  // executable[place * scenarios + s]: one of scenario s's rows there is executable.
  std::vector<bool> executable(static_cast<size_t>(places) * scenarios, false);
  for (int k = 0; k < paths; ++k)
    for (int place = 0; place < places; ++place)
      if (sweepRowExecutable(rows[k * places + place])) executable[place * scenarios + scenario[k]] = true;
  std::vector<bool> needed(rows.size(), false);
  for (int k = 0; k < paths; ++k)
    for (int place = 0; place < places; ++place) {
      bool all = sweepRowExecutable(rows[k * places + place]);
      for (int sc = 0; sc < scenarios && all; ++sc) all = executable[place * scenarios + sc];
      needed[k * places + place] = all;
    }
  return needed;
}

namespace {

/// The setups of a sweep's paths, built on the calling thread (model loading is not thread-safe
/// to share; chains are const after), one per scenario: both signs of a rotation share it.
std::vector<const TovSetup*> sweepSetups(const SweepSpec& spec, std::vector<std::unique_ptr<TovSetup>>& owned) {
  std::vector<const TovSetup*> setups;
  std::vector<int> built_for;  // scenario_index of owned[i]
  for (const SweepPath& path : spec.paths) {
    const auto at = std::find(built_for.begin(), built_for.end(), path.scenario_index);
    if (path.scenario_index >= 0 && at != built_for.end()) {
      setups.push_back(owned[at - built_for.begin()].get());
      continue;
    }
    owned.push_back(std::make_unique<TovSetup>(makeTovSetup(path.scenario)));
    built_for.push_back(path.scenario_index);
    setups.push_back(owned.back().get());
  }
  return setups;
}

/// A sweep's shared state: its setups and, per worker and path, the optimiser's workspaces.
class SweepWork {
 public:
  SweepWork(const SweepSpec& spec, int workers)
      : spec_(spec), setups_(sweepSetups(spec, owned_)), data_(workers), per_path_(spec.x.n * spec.y.n * spec.yaw.n) {
    for (auto& d : data_) d.resize(spec.paths.size());
  }

  int rows() const { return per_path_ * static_cast<int>(spec_.paths.size()); }

  struct Placement {
    int path = 0;
    double x = 0.0, y = 0.0, yaw_deg = 0.0;  ///< m, m, deg
  };
  /// Row `job`'s path and placement (rows in the order path, yaw, y, x).
  Placement placement(int job) const {
    const int rest = job % per_path_;
    const int ix = rest % spec_.x.n, iy = (rest / spec_.x.n) % spec_.y.n, iyaw = rest / (spec_.x.n * spec_.y.n);
    return {job / per_path_, spec_.x.at(ix), spec_.y.at(iy), spec_.yaw.at(iyaw)};
  }

  /// Row `job`'s path and placement, into `row`.
  void describe(int job, SweepRow& row) const {
    const Placement at = placement(job);
    row.label = spec_.paths[at.path].label;
    row.x = at.x;
    row.y = at.y;
    row.yaw_deg = at.yaw_deg;
    row.rotation_deg = spec_.paths[at.path].rotation_sign * spec_.paths[at.path].scenario.path.rotation_deg;
  }

  /// Row `job`'s problem. The second stage builds it again rather than keep it from the first:
  /// about 50 us, where a sweep's problems kept would hold a path model per row.
  PlacedProblem problem(int job) const {
    const Placement at = placement(job);
    const SweepPath& sp = spec_.paths[at.path];
    const Scenario placed = placeScenario(sp.scenario, at.x, at.y, at.yaw_deg, sp.rotation_sign);
    return makePlacedProblem(chain(job), sp.scenario, setups_[at.path]->seed_q, placed);
  }

  const Chain& chain(int job) const { return setups_[job / per_path_]->chain; }

  /// The worker's workspaces for row `job`'s path (sized by its first problem's model).
  GraspOptimizerData& data(int worker, int job, const PlacedProblem& p) {
    std::unique_ptr<GraspOptimizerData>& d = data_[worker][job / per_path_];
    if (!d) d = std::make_unique<GraspOptimizerData>(chain(job), p.model);
    return *d;
  }

 private:
  const SweepSpec& spec_;
  std::vector<std::unique_ptr<TovSetup>> owned_;
  std::vector<const TovSetup*> setups_;
  std::vector<std::vector<std::unique_ptr<GraspOptimizerData>>> data_;
  int per_path_;
};

/// The first stage of a row: its seed, the along-object sigma_min and the intuitive grasp.
void scoreSweepRow(SweepWork& work, int worker, int job, SweepRow& row) {
  work.describe(job, row);
  const PlacedProblem problem = work.problem(job);
  const Chain& chain = work.chain(job);
  row.seeded = problem.seeded;
  row.q_seed = problem.q_seed;
  row.along_sigma_min = alongObjectSigmaMin(chain, problem);
  row.graspable_along = row.along_sigma_min >= problem.model.options.singular_threshold;
  row.intuitive = scoreGrasp(chain, problem, work.data(worker, job, problem), problem.T_og_intuitive);
}

/// The second stage of a row: the admissible optimum from the intuitive grasp.
void optimumSweepRow(SweepWork& work, int worker, int job, SweepRow& row) {
  const PlacedProblem problem = work.problem(job);
  row.optimum_computed = true;
  if (!problem.seeded) return;
  const GraspOptimum best =
      searchOptimum(work.chain(job), problem, work.data(worker, job, problem), problem.T_og_intuitive);
  row.evaluations = best.evaluations;
  row.optimum_found = best.found;
  if (best.found) {
    row.T_og_optimum = best.T_og;
    row.optimum = optimumScore(problem, best);
  }
}

/// The rows whose optimum the spec asks for, in row order.
std::vector<int> optimumJobs(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  std::vector<int> jobs;
  if (spec.optimum == SweepOptimum::kNone) return jobs;
  const std::vector<bool> needed =
      spec.optimum == SweepOptimum::kNeeded ? sweepOptimumNeeded(spec, rows) : std::vector<bool>(rows.size(), true);
  for (size_t k = 0; k < rows.size(); ++k)
    if (needed[k]) jobs.push_back(static_cast<int>(k));
  return jobs;
}

}  // namespace

std::vector<SweepRow> runSweep(const SweepSpec& spec, const SweepProgress& progress) {
  const int workers = resolveThreads(spec.threads, std::numeric_limits<int>::max());
  SweepWork work(spec, workers);
  std::vector<SweepRow> rows(work.rows());
  std::mutex progress_mutex;
  // One stage over `jobs` (row indices) on the pool, each job's progress reported.
  auto stage = [&](SweepStage which, const std::vector<int>& jobs, auto&& run) {
    if (progress) progress(which, 0, static_cast<int>(jobs.size()));
    int done = 0;
    runJobPool(jobs.size(), workers, [&](size_t j, int worker) {
      run(worker, jobs[j], rows[jobs[j]]);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(which, done, static_cast<int>(jobs.size()));
    });
  };
  std::vector<int> all(rows.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  stage(SweepStage::kRows, all, [&](int worker, int job, SweepRow& row) { scoreSweepRow(work, worker, job, row); });
  const std::vector<int> optima = optimumJobs(spec, rows);
  if (!optima.empty())
    stage(SweepStage::kOptima, optima,
          [&](int worker, int job, SweepRow& row) { optimumSweepRow(work, worker, job, row); });
  return rows;
}

namespace {

bool intuitiveFeasible(const SweepRow& r) { return r.intuitive.feasible; }
bool optimumScored(const SweepRow& r) { return r.optimum.feasible; }
/// The optimum was found and its path is feasible.
bool optimumFeasible(const SweepRow& r) { return r.optimum_found && r.optimum.feasible; }
bool bothFeasible(const SweepRow& r) { return optimumFeasible(r) && r.intuitive.feasible; }
bool seeded(const SweepRow& r) { return r.seeded; }
bool optimumComputed(const SweepRow& r) { return r.optimum_computed; }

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
    // Not computed (SweepOptimum): empty, unlike a search that found nothing (0).
    field<&SweepRow::optimum_found>("optimum_found").when(optimumComputed),
    Column<SweepRow>{"optimum_feasible", nullptr, [](const SweepRow& r) -> Cell { return optimumFeasible(r); }}.when(
        optimumComputed),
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
    field<&SweepRow::evaluations>("evaluations").when(optimumComputed),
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
