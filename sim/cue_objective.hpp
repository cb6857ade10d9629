// The cue objective (beyond the paper; docs/design.md section 4, 'Cue objectives'): the costs
// whose weighted gradients, summed, the cue law turns into the force cue,
//   g = sum over the named costs c of w_c dc/dx  (+ the cue TOV's joint-limit penalty gradient),
// each evaluated at its own rate and held in between. The TOV's term is the loop's own
// evaluation (weight 1, at haptic.cue_rate_hz); every other cost has a `<name>_cue` section
// (sim/grasp_costs.hpp) with its weight w_c (units of H per unit of the cost: the cue gains are
// tuned to dH/dx) and its rate.
#pragma once

#include <array>
#include <vector>

#include "core/schema.hpp"
#include "sim/grasp_costs.hpp"

namespace tov {

/// One cost's term in the cue objective.
struct CueTermParams {
  double weight = 1.0;  ///< units of H per unit of the cost
  double rate = 0.0;    ///< evaluations of its gradient per second (Hz); 0: the cue's own TOV rate
};

struct CueObjectiveParams {
  /// The costs the cue follows, each once (default: the paper's, the TOV).
  std::vector<GraspCostKind> costs{GraspCostKind::kTov};
  /// Per kind (kGraspCosts' order) its term's weight and rate; the entries' defaults.
  std::array<CueTermParams, kGraspCostCount> terms = defaultTerms();

  static std::array<CueTermParams, kGraspCostCount> defaultTerms() {
    std::array<CueTermParams, kGraspCostCount> t{};
    for (std::size_t i = 0; i < kGraspCostCount; ++i) t[i] = {kGraspCosts[i].cue_weight, kGraspCosts[i].cue_rate_hz};
    return t;
  }
  /// Keys of the scenario's `haptic` section: cue_objective, and each cost's `<name>_cue`.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("cue_objective", costs, kGraspCostNames,
             KeySpec().nonEmpty().doc("the costs whose weighted gradients the cue follows"));
    for (std::size_t i = 0; i < kGraspCostCount; ++i) {
      const GraspCostEntry& e = kGraspCosts[i];
      if (!e.cue_key) continue;
      a->Section(e.cue_key, [&](auto* s) {
        s->Visit("weight", terms[i].weight,
                 unit(e.cue_weight_unit).range(0.0, 1e3).doc("the weight of this cost's gradient in the cue"));
        s->Visit("rate_hz", terms[i].rate,
                 unit("Hz").range(0.1, 1000.0).doc("this cost's evaluations per second for the cue"));
      });
    }
    for (std::size_t i = 0; i < costs.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) a->Require(costs[i] != costs[j], "cue_objective", "names a cost twice");
  }
};

}  // namespace tov
