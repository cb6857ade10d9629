// The grasp costs a scenario can name, in one table in the manner of MJPC's tasks.cc: per cost its
// kind, its name (as `costs:` and `haptic.cue_objective` spell it, and the JSON key of its value),
// its trials.csv columns, its unit, its cue term's key and defaults, and its factory. The
// scenario's name table (kGraspCostNames) is made from this table. A new cost is its own files (a
// GraspCost, core/grasp_cost.hpp, with a factory taking the GraspCostContext) plus three lines
// here: its header's include, its enumerator and its entry.
#pragma once

#include <array>
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

#include "core/enum_names.hpp"
#include "core/grasp_cost.hpp"
#include "sim/effort_cost.hpp"
#include "sim/force_cost.hpp"
#include "sim/grasp_cost_context.hpp"

namespace tov {

/// In the order of kGraspCosts.
enum class GraspCostKind { kTov, kEffort, kForce };

/// The TOV of the context's model (core/tov_cost.hpp).
std::unique_ptr<GraspCost> makeTovCost(const GraspCostContext& context);

/// One registered cost.
struct GraspCostEntry {
  GraspCostKind kind;
  const char* name;  ///< as files spell it; the JSON key of its value
  /// trials.csv's column (and the record's key) of whether the value exists, and of the value
  /// with its unit suffix; null for the TOV, which every record scores (TovScore's columns).
  const char* valid_column;
  const char* column;
  const char* unit;       ///< the value's unit (eval's "units")
  const char* grad_unit;  ///< the gradient's units (eval's "units")
  /// The `haptic:` key of its cue term ({weight, rate_hz}); null: the cue's own TOV, weight 1 and
  /// evaluated at haptic.cue_rate_hz (its value is the trace's H).
  const char* cue_key;
  const char* cue_weight_unit;  ///< of its cue weight: units of H per unit of the value
  double cue_weight;            ///< default weight of its cue term
  double cue_rate_hz;           ///< default evaluations of its gradient per second in the cue
  std::unique_ptr<GraspCost> (*make)(const GraspCostContext& context);
};

inline constexpr GraspCostEntry kGraspCosts[] = {
    {GraspCostKind::kTov, "tov", nullptr, nullptr, "", "per m (3), per rad (3), object frame", nullptr, "", 1.0, 0.0,
     &makeTovCost},
    // w_E = 0.001: at T1's intuitive grasp a force cue of the TOV's order (|w_E dE/dt| = 29.9
    // against |dH/dt| = 17.7 per m; tovsim eval). 10 Hz: E varies slowly with the grasp, and its
    // gradient (13 evaluations of E) costs about a hundred TOV evaluations.
    {GraspCostKind::kEffort, "effort", "effort_valid", "effort_s",
     "s (integral of tau^T W tau dt, tau in N m, W in 1/(N m)^2)", "s per m (3), s per rad (3), object frame",
     "effort_cue", "H per s", 0.001, 10.0, &makeEffortCost},
    // w_F = 40: at T1's intuitive grasp |w_F dF/dt| = 17.8 against |dH/dt| = 17.7 per m (and 2.8
    // against 11.4 per rad); tovsim eval. 50 Hz: F costs about one TOV evaluation with its gradient.
    {GraspCostKind::kForce, "force", "force_valid", "force_cost",
     "1/(force radius)^2 (|J^T d|^2, J^T in m and 1: mixed)", "per m (3), per rad (3), object frame", "force_cue",
     "H per unit of F", 40.0, 50.0, &makeForceCost},
};
inline constexpr std::size_t kGraspCostCount = std::size(kGraspCosts);

static_assert(kindsInOrder(kGraspCosts), "kGraspCosts: entry i needs the kind numbered i");

namespace detail {
inline constexpr auto kGraspCostNameTable = registryNames<GraspCostKind>(kGraspCosts);
}  // namespace detail

/// {kind, name} of every entry, in order: the table `costs:` and `haptic.cue_objective` are read by.
inline constexpr const auto& kGraspCostNames = detail::kGraspCostNameTable.names;

/// The entry of `kind`.
inline const GraspCostEntry& graspCostEntry(GraspCostKind kind) { return kGraspCosts[static_cast<std::size_t>(kind)]; }

/// Whether `kinds` holds `kind`.
inline bool namesCost(const std::vector<GraspCostKind>& kinds, GraspCostKind kind) {
  for (GraspCostKind k : kinds)
    if (k == kind) return true;
  return false;
}

/// The value of one named cost at one grasp, as records keep it.
struct CostValue {
  GraspCostKind kind = GraspCostKind::kTov;
  bool valid = false;  ///< the cost exists at the grasp
  double value = 0.0;  ///< in the entry's unit; 0 where not valid
};

/// A cost with its kind, as a setup lists the costs it scores with.
struct NamedCost {
  GraspCostKind kind = GraspCostKind::kTov;
  const GraspCost* cost = nullptr;
};

/// A cost with its kind, owned.
struct OwnedCost {
  GraspCostKind kind = GraspCostKind::kTov;
  std::unique_ptr<GraspCost> cost;
};

/// The costs of `owned`, not owned.
std::vector<NamedCost> namedCosts(const std::vector<OwnedCost>& owned);
/// The costs of `owned` by kind (null: not in it).
std::array<const GraspCost*, kGraspCostCount> cueCostsByKind(const std::vector<OwnedCost>& owned);

}  // namespace tov
