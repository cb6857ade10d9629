// Grasp search over a scenario: the admissible optimum at one object placement (tovsim optimize)
// and a sweep of placements (tovsim sweep), scored as the experiments score a chosen grasp: the
// scenario's `tov` options with hard joint limits and no limit penalty.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "config/execution_setup.hpp"
#include "config/tov_setup.hpp"
#include "core/enum_names.hpp"
#include "core/grasp_optimizer.hpp"

namespace tov {

/// The scenario's TOV options as a chosen grasp is scored: hard joint limits, no penalty.
TovOptions scoringOptions(const TovOptions& options);

/// The scenario with its object placed at (x, y) on the table (m, world; height kept), turned by
/// yaw_deg about world z, and the path's rotation multiplied by rotation_sign (+1 or -1).
Scenario placeScenario(const Scenario& base, double x, double y, double yaw_deg, int rotation_sign);

/// One placement's grasp problem: the scored TOV model, the admissibility, and the arm holding
/// the object with the scenario's (intuitive) grasp at s = 0.
struct PlacedProblem {
  Scenario scenario;
  TovModel model;
  GraspAdmissibility admissibility;
  Pose T_og_intuitive = Pose::Identity();
  bool seeded = false;  ///< q_seed found
  VecQ q_seed;          ///< rad
};

/// Builds the problem for `placed` (a placeScenario of `base`). The seed: the base scenario's
/// robot.seed_q_deg solved for its own placement, then carried to the new one by IK continuation
/// along the straight line between the two object poses (1 cm / 2 deg steps), the arm always
/// holding the intuitive grasp: the arm's IK branch at the base placement, continued. If that
/// fails, one direct IK from the base seed is tried.
PlacedProblem makePlacedProblem(const Chain& chain, const Scenario& base, const VecQ& base_seed,
                                const Scenario& placed);

/// The arm holding nothing with its TCP `height` m straight above the object's centre, pointing
/// down, the fingers closing along the object's y (the scene's home keyframe): IK continuation
/// from p.q_seed, the TCP lifted in 1 cm steps. Returns false if an IK step fails.
bool homeConfiguration(const Chain& chain, const PlacedProblem& p, double height, VecQ& q);

/// Whether the object can be grasped anywhere along it: the intuitive grasp moved along the
/// object's x to -1, -1/2, +1/2 and +1 times its admissible half-range, each also tilted by -10
/// and +10 deg about the closing axis (an operator's few degrees of tilt, with margin; raised off
/// the table by projectGrasp), reached from p.q_seed by IK continuation at s = 0, within the joint
/// limits. Returns the smallest sigma_min(J) among them, 0 if one is out of reach (such a grasp
/// leaves the arm stretched out at a singularity).
double alongObjectSigmaMin(const Chain& chain, const PlacedProblem& p);

/// H and the companion metrics of one grasp (NaN-free: `feasible` says whether they exist).
struct GraspScore {
  bool admissible = false;
  std::string admissibility = "not_checked";
  bool feasible = false;
  std::string reason = "not_evaluated";
  TovScore tov;
};

/// Scores T_og at the placement, the arm reaching it from q_seed by seedTowardGrasp.
GraspScore scoreGrasp(const Chain& chain, const PlacedProblem& p, GraspOptimizerData& data, const Pose& T_og);

/// The optimum's score as the optimiser found it (on the branch it followed from the seed).
GraspScore optimumScore(const PlacedProblem& p, const GraspOptimum& best);

/// `tovsim optimize`'s and the sweep's search: T_start and the spread of starts around the
/// intuitive grasp (spreadOfStarts), best kept.
GraspOptimum searchOptimum(const Chain& chain, const PlacedProblem& p, GraspOptimizerData& data, const Pose& T_start,
                           const GraspOptimizerOptions& options = {});

/// A range "lo:hi:n" (n >= 1 values, lo..hi inclusive; n = 1: lo) or a single value.
struct SweepRange {
  double lo = 0.0, hi = 0.0;
  int n = 1;
  double at(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
};
/// Parses a range; throws ConfigError naming `what` on a malformed or non-finite one.
SweepRange parseSweepRange(const std::string& text, const std::string& what);

/// One path of a sweep: a scenario and the sign of its rotation.
struct SweepPath {
  std::string label;  ///< e.g. "T1", "T2+90", "T2-90"
  Scenario scenario;
  int rotation_sign = 1;
  /// The paths of one scenario (its two rotation signs) share this index, >= 0; -1: a scenario
  /// of its own. The needed optima (sweepOptimumNeeded) and the shared setups go by it.
  int scenario_index = -1;
};

/// Which rows of a sweep get the admissible optimum (`tovsim sweep --optimum`).
enum class SweepOptimum {
  kAll,     ///< every row (an unseeded row's search finds nothing)
  kNeeded,  ///< the rows the scene identification's criterion reads (sweepOptimumNeeded)
  kNone,    ///< none: the intuitive grasp only
};
inline constexpr Named<SweepOptimum> kSweepOptimumNames[] = {
    {SweepOptimum::kAll, "all"}, {SweepOptimum::kNeeded, "needed"}, {SweepOptimum::kNone, "none"}};

struct SweepRow {
  std::string label;
  double x = 0.0, y = 0.0, yaw_deg = 0.0, rotation_deg = 0.0;
  bool seeded = false;
  VecQ q_seed;  ///< the arm holding the intuitive grasp at s = 0 (rad)
  /// alongObjectSigmaMin, and whether it clears the scenario's singular_threshold.
  double along_sigma_min = 0.0;
  bool graspable_along = false;
  GraspScore intuitive;
  /// The optimum was searched for (SweepOptimum); if not, its cells in sweepCsv are empty.
  bool optimum_computed = false;
  bool optimum_found = false;
  GraspScore optimum;
  Pose T_og_optimum = Pose::Identity();
  int evaluations = 0;
};

struct SweepSpec {
  std::vector<SweepPath> paths;
  SweepRange x, y, yaw;
  SweepOptimum optimum = SweepOptimum::kAll;
  int threads = 0;  ///< 0: all cores
};

/// Whether a row's intuitive grasp is executable as the criterion counts it: admissible,
/// TOV-feasible and the box graspable all along it.
bool sweepRowExecutable(const SweepRow& row);

/// Per row of `rows` (runSweep's order, the optima not needed yet): whether the scene
/// identification's criterion (renders/plot_sweep.py, its condition 1) can read the row's
/// optimum: the row is executable and, for every other scenario of the sweep, so is at least one
/// of its rows (either rotation sign) at the same placement.
std::vector<bool> sweepOptimumNeeded(const SweepSpec& spec, const std::vector<SweepRow>& rows);

/// The two stages of a sweep: every row's seed, along-object sigma_min and intuitive grasp, then
/// the optima (SweepOptimum).
enum class SweepStage { kRows, kOptima };
/// progress(stage, done, total): once with done = 0 as a stage begins (on the calling thread),
/// then after each of its jobs (from the workers, serialised).
using SweepProgress = std::function<void(SweepStage, int, int)>;

/// Runs the sweep on spec.threads workers (0: all cores; one chain workspace and TOV data per
/// worker and path); rows in the order path, yaw, y, x. Every row's values depend on the row
/// alone, whatever the thread count.
std::vector<SweepRow> runSweep(const SweepSpec& spec, const SweepProgress& progress = {});

/// The sweep as CSV (one header line; an empty cell where a value does not exist).
std::string sweepCsv(const std::vector<SweepRow>& rows);

/// Short label of a scenario path ("T1" from "exp2_T1"; else the name).
std::string pathLabel(const Scenario& scenario, int rotation_sign, bool show_sign);

}  // namespace tov
