#include "sim/haptic_trial.hpp"

#include <stdexcept>
#include <string>

#include "core/one_line.hpp"
#include "sim/haptic_trial_system.hpp"
#include "sim/trial_loop.hpp"

namespace tov {

const char* conditionName(CueCondition c) { return nameIn(kCueConditionNames, c); }

HapticLoopConfig conditionLoop(const HapticLoopConfig& scenario_loop, CueCondition c) {
  HapticLoopConfig loop = scenario_loop;
  loop.cues = cuesOn(c);
  switch (c) {
    case CueCondition::kGuidedRaw:
      loop.cue_law.law = CueLaw::kRaw;
      loop.cue_objective.costs = {GraspCostKind::kTov};
      break;
    case CueCondition::kGuidedAdmissible:
      loop.cue_law.law = CueLaw::kAdmissible;
      loop.cue_objective.costs = {GraspCostKind::kTov};
      break;
    case CueCondition::kGuidedEffort:
      loop.cue_law.law = CueLaw::kAdmissible;
      loop.cue_objective.costs = {GraspCostKind::kEffort};
      break;
    case CueCondition::kUnguided:
    case CueCondition::kGuided:
      break;
  }
  return loop;
}

std::vector<CueTerm> cueTerms(const HapticTrialSetup& setup, const CueObjectiveParams& objective) {
  std::vector<CueTerm> terms;
  for (GraspCostKind kind : objective.costs) {
    const GraspCostEntry& entry = graspCostEntry(kind);
    const CueTermParams& p = objective.terms[static_cast<std::size_t>(kind)];
    if (!entry.cue_key) {  // the loop's own TOV
      terms.push_back(CueTerm{nullptr, 1.0, 0.0});
      continue;
    }
    const GraspCost* cost = setup.cue_costs[static_cast<std::size_t>(kind)];
    if (!cost)
      throw std::invalid_argument(std::string("haptic trial: the cue objective's cost '") + entry.name +
                                  "' was not built for the cue");
    terms.push_back(CueTerm{cost, p.weight, p.rate});
  }
  return terms;
}

bool canExecute(const HapticTrialResult& result) { return result.admissibility.admissible() && result.feasible; }

HapticTrialResult failedTrial(CueCondition condition, const std::string& what) {
  HapticTrialResult r;
  r.condition = condition;
  r.outcome = TrialOutcome::kError;
  r.reason = "error: " + oneLine(what);  // a record's cell: a Python traceback spans lines
  return r;
}

HapticTrialResult runHapticTrial(const HapticTrialSetup& ex, mjData* d, const TovModel& cue_model, Operator& op,
                                 CueCondition condition, const HapticObserver& observer, TrialProfile* profile) {
  HapticTrialOptions options;
  options.observer = observer;
  options.profile = profile;
  HapticTrial trial(ex, d, cue_model, op, condition, options);
  trial.begin();
  SimulatedClock clock;
  OperatorCloses hooks(op);
  runTrialLoop(trial, clock, hooks);
  return trial.takeResult();
}

}  // namespace tov
