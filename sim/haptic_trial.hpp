// One closed-loop haptic trial (docs/design.md sections 4-6): from the home pose (or a given starting
// grasp) the operator moves the master, the slave follows in MuJoCo and the TOV cue pushes back,
// until the operator closes the gripper; the chosen grasp is then checked (admissibility, TOV
// with hard limits) and, if it can be carried out, executed along the post-grasp path.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/grasp_admissibility.hpp"
#include "core/schema.hpp"
#include "core/tov_score.hpp"
#include "operators/human_operator.hpp"
#include "operators/operator_registry.hpp"
#include "sim/execution.hpp"
#include "sim/grasp_costs.hpp"
#include "sim/haptic_loop.hpp"

namespace tov {

/// A trial's cue condition. guided takes the scenario's cue law and objective; the others fix them
/// (the cue-law study): guided_raw the paper's eq. (19) on H, guided_admissible the admissible law
/// on H, guided_effort the admissible law on the torque effort (so that against guided_admissible
/// only the objective differs).
enum class CueCondition { kUnguided, kGuided, kGuidedRaw, kGuidedAdmissible, kGuidedEffort };
inline constexpr Named<CueCondition> kCueConditionNames[] = {{CueCondition::kUnguided, "unguided"},
                                                             {CueCondition::kGuided, "guided"},
                                                             {CueCondition::kGuidedRaw, "guided_raw"},
                                                             {CueCondition::kGuidedAdmissible, "guided_admissible"},
                                                             {CueCondition::kGuidedEffort, "guided_effort"}};
const char* conditionName(CueCondition c);

/// Whether the condition has cues (all but unguided).
inline bool cuesOn(CueCondition c) { return c != CueCondition::kUnguided; }

/// The loop of condition `c` from the scenario's: cues on or off, and the law and objective the
/// condition fixes.
HapticLoopConfig conditionLoop(const HapticLoopConfig& scenario_loop, CueCondition c);

/// The `haptic:` section of a scenario.
struct HapticScenario {
  bool present = false;
  /// Haptic rate, coupling, cue gains, device; loop.duration is the longest approach (s).
  HapticLoopConfig loop;
  OperatorKind op = OperatorKind::kHuman;
  HumanParams human;
  double passive_damping_translation = 4.0;  ///< N s/m (passive follower)
  double passive_damping_rotation = 0.02;    ///< N m s/rad
  std::vector<CueCondition> conditions{CueCondition::kUnguided, CueCondition::kGuided};
  /// The TOV options of the cue (the scenario's `tov`, with `cue_tov` overrides).
  TovOptions cue_tov;
  /// Start with the arm holding this grasp (experiment 1); otherwise from the home keyframe.
  std::optional<Pose7> start_grasp;
  /// Start each trial k holding the grasp trial k's virtual person would aim at (the human file's
  /// spread about intended_grasp, made admissible; study/haptic_batch): a passive follower then
  /// shows where the cue alone carries the grasps people pick. Excludes start_grasp.
  bool start_at_intended = false;
  /// The grasp the operator heads for (default: the scenario's grasp).
  std::optional<Pose7> intended_grasp;
  bool execute = true;
  ParallelGripper gripper;
  AdmissibilityLimits admissibility;
  double table_z = 0.0;  ///< m, world height of the table top

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Present(present);
    loop.Serialize(a);  // the loop's keys are the section's own
    a->Visit("operator", op, kOperatorKindNames,
             KeySpec().doc("who is at the master: a virtual operator of the registry"));
    a->Visit(TOV_NVP(human), KeySpec().file().doc("the virtual person's file (hand, reach, noise, yield)"));
    a->Section("passive", [this](auto* s) {
      s->Visit("damping_translation", passive_damping_translation,
               unit("N s/m").range(0.0, 1e4).doc("the passive follower's viscous resistance"));
      s->Visit("damping_rotation", passive_damping_rotation,
               unit("N m s/rad").range(0.0, 1e3).doc("the passive follower's rotational viscous resistance"));
    });
    a->Visit(TOV_NVP(conditions), kCueConditionNames, KeySpec().nonEmpty().doc("the conditions each trial runs in"));
    a->Visit(TOV_NVP(cue_tov), KeySpec().extends("tov"));  // any tov key, overriding the scenario's
    a->Visit(TOV_NVP(start_grasp), unit("m").pose().doc("start with the arm holding this grasp (experiment 1)"));
    a->Visit(TOV_NVP(start_at_intended), KeySpec().doc("start each trial holding the grasp its person aims at"));
    a->Require(!(start_at_intended && start_grasp), "start_at_intended", "excludes start_grasp");
    a->Visit(TOV_NVP(intended_grasp),
             unit("m").pose().doc("the grasp the person heads for (default: the scenario's grasp)"));
    a->Visit(TOV_NVP(execute), KeySpec().doc("execute the chosen grasp along the path after the approach"));
    a->Visit(TOV_NVP(table_z), unit("m").range(-10.0, 10.0).doc("the world height of the table top"));
    a->Visit(TOV_NVP(gripper));
    a->Visit(TOV_NVP(admissibility));
  }
};

/// How a trial ended (HapticTrial; the record's status follows from it, study/haptic_results.cpp).
enum class TrialOutcome {
  /// The chosen grasp was executed (execution.arrived says whether the object arrived).
  kExecuted,
  /// The chosen grasp was scored and not executed, as asked: haptic.execute false, or (live) reset
  /// or quit once closed.
  kScored,
  /// Execution was asked and refused: the grasp inadmissible or infeasible, or refused by the
  /// execution itself (execution.refused).
  kRefused,
  /// The time ran out (HapticTrial::expire: live's session) before execution was asked; scored.
  kTimedOut,
  /// Quit in the approach, or the time ran out before it began: no grasp. A trial still running
  /// reads so too.
  kAbandoned,
  /// The start grasp is out of reach (reason says so): nothing ran.
  kStartUnreachable,
  /// The trial threw: only condition and reason ("error: <what>") are set.
  kError,
};
inline constexpr Named<TrialOutcome> kTrialOutcomeNames[] = {
    {TrialOutcome::kExecuted, "executed"},   {TrialOutcome::kScored, "scored"},
    {TrialOutcome::kRefused, "refused"},     {TrialOutcome::kTimedOut, "timed_out"},
    {TrialOutcome::kAbandoned, "abandoned"}, {TrialOutcome::kStartUnreachable, "start_unreachable"},
    {TrialOutcome::kError, "error"}};
inline const char* trialOutcomeName(TrialOutcome o) { return nameIn(kTrialOutcomeNames, o); }

struct HapticTrialResult {
  CueCondition condition = CueCondition::kGuided;
  TrialOutcome outcome = TrialOutcome::kAbandoned;
  Pose T_og = Pose::Identity();  ///< the chosen grasp (TCP relative to T_ro(0)) at closing
  double approach_time = 0.0;    ///< s from the start to closing
  bool operator_closed = false;  ///< the operator settled (else the approach timed out)
  GraspCheck admissibility;
  /// The chosen grasp's TOV with the scenario's options (hard limits): the experiment's H.
  bool feasible = false;
  std::string reason;
  TovScore tov;  ///< zeros where infeasible
  /// The chosen grasp's value of every cost the setup scores it with (HapticTrialSetup::costs),
  /// in that order.
  std::vector<CostValue> costs;
  long cue_ticks = 0, saturated_ticks = 0;
  bool executed = false;
  ExecutionResult execution;
  std::vector<HapticTraceRow> trace;
  std::vector<TraceRow> execution_trace;
};

/// Called at every MuJoCo step of the trial with the trial time (s) and the cue (N, N m; zero in
/// the execution phase), e.g. to render frames.
using HapticObserver = std::function<void(const mjData* d, double t, const Cue& cue)>;

/// What a haptic trial reads, all of it outliving the trial (config/execution_setup.hpp builds
/// it from a scenario).
struct HapticTrialSetup {
  const Scene& scene;
  const ObjectPath& path;
  const TovModel& model;  ///< scores the chosen grasp (the scenario's options, hard limits)
  const VecQ& seed_q;     ///< IK seed (rad) for a start grasp
  const HapticScenario& haptic;
  const ExecutionConfig& execution;
  const SlaveControllerConfig& controller;
  GraspAdmissibility admissibility;  ///< the object on its table
  /// The costs that score every chosen grasp beside its TOV (the scenario's `costs`), in order.
  std::vector<NamedCost> costs;
  /// The cue's costs by kind (GraspCostKind's order; null: not built): those the cue objective of
  /// a guided condition names, but the TOV, which is the loop's own.
  std::array<const GraspCost*, kGraspCostCount> cue_costs{};
};

/// The terms of a cue objective (HapticLoop's `objective`) with the setup's cue costs. Throws
/// std::invalid_argument for a cost the setup has not built.
std::vector<CueTerm> cueTerms(const HapticTrialSetup& setup, const CueObjectiveParams& objective);

/// Whether the scored grasp can be executed (admissible and feasible).
bool canExecute(const HapticTrialResult& result);

/// A trial that could not run: outcome error, reason "error: <what>" (on one line), nothing else set.
HapticTrialResult failedTrial(CueCondition condition, const std::string& what);

/// Runs one trial in `d` (a data of setup.scene.model) with `op`: a HapticTrial
/// (sim/haptic_trial_system.hpp) on the simulated clock, closed when the operator settles (its
/// state's wants_to_close) or the approach times out, then executed as haptic.execute says.
/// `cue_model` is the TOV model of the cue (the scenario's haptic cue_tov). `observer` is called at
/// every MuJoCo step; `profile`, if given, receives the per-phase wall times. A trial that throws a
/// std::exception returns failedTrial.
HapticTrialResult runHapticTrial(const HapticTrialSetup& setup, mjData* d, const TovModel& cue_model, Operator& op,
                                 CueCondition condition, const HapticObserver& observer = nullptr,
                                 TrialProfile* profile = nullptr);

}  // namespace tov
