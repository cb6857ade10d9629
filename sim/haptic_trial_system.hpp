// A haptic trial as a steppable system (in Drake's manner: explicit state, one step per haptic
// tick): its phase, the haptic loop of the approach and the result so far. The batch
// (runHapticTrial) and `tovsim live` drive it with the same loop (sim/trial_loop.hpp); what a person
// asks of it comes in through press(), the end of a session's time through expire().
//
//   waiting --begin()--> approach --close, or the approach timed out--> closed --execute--> executing --> done
//
// press(reset) in the approach abandons it and starts the trial again (back to waiting); quit ends
// it without a grasp. Once closed, the grasp is scored; reset and quit end the trial there. Without
// await_execute (the batch) the trial does not wait in closed: haptic.execute says at once whether
// it goes on to execute.
#pragma once

#include <exception>
#include <optional>

#include "core/enum_names.hpp"
#include "operators/master_source.hpp"
#include "sim/haptic_loop.hpp"
#include "sim/haptic_trial.hpp"
#include "sim/trial_button.hpp"

namespace tov {

enum class HapticPhase {
  kWaiting,    ///< at the start, for the device (no haptic tick runs; the trial's t = 0 is begin())
  kApproach,   ///< one haptic tick per step
  kClosed,     ///< the approach ended and the grasp is scored; waiting for execute
  kExecuting,  ///< the next step runs the whole post-grasp execution
  kDone,
};
inline constexpr Named<HapticPhase> kHapticPhaseNames[] = {{HapticPhase::kWaiting, "waiting"},
                                                           {HapticPhase::kApproach, "approach"},
                                                           {HapticPhase::kClosed, "closed"},
                                                           {HapticPhase::kExecuting, "executing"},
                                                           {HapticPhase::kDone, "done"}};
inline const char* hapticPhaseName(HapticPhase p) { return nameIn(kHapticPhaseNames, p); }

/// How a HapticTrial runs, beyond its setup. The defaults are runHapticTrial's.
struct HapticTrialOptions {
  /// A real master (HapticLoop::setMasterSource; null: the simulated master device).
  MasterSource* master = nullptr;
  /// s; 0: the scenario's haptic max_approach_time.
  double max_approach_time = 0.0;
  /// Execution waits in closed for press(execute) (a person at the master). Otherwise the scenario's
  /// haptic.execute decides at the close.
  bool await_execute = false;
  /// Called at every MuJoCo step, of the approach and of the execution.
  HapticObserver observer;
  /// Per-phase wall times (null: off).
  TrialProfile* profile = nullptr;
  /// s: the rendered wrench's fade-in at the approach's start (HapticLoopConfig::ramp_in).
  double ramp_in = 0.0;
};

class HapticTrial {
 public:
  /// Resets `d` (a data of setup.scene.model) to the trial's start: phase waiting, or done with
  /// outcome start_unreachable. `cue_model` is the cue's TOV model (the scenario's haptic cue_tov);
  /// `op` the operator (with options.master, only its state() is read). All of them outlive the
  /// trial. A std::exception thrown in the trial (here or in any member below) ends it with outcome
  /// error (failedTrial) and is kept in error().
  HapticTrial(const HapticTrialSetup& setup, mjData* d, const TovModel& cue_model, Operator& op, CueCondition condition,
              HapticTrialOptions options = {});
  HapticTrial(const HapticTrial&) = delete;
  HapticTrial& operator=(const HapticTrial&) = delete;

  /// Starts the approach from waiting (the device is ready: the trial's t = 0).
  void begin();
  /// One haptic tick: in the approach a tick of the loop, its trace row (every trace_every ticks)
  /// and the observer after a MuJoCo step; once the approach has run max_approach_time, it ends as a
  /// close does (operator_closed false). In executing, the whole post-grasp execution (runExecution,
  /// at full speed; the observer may pace it), then done. Nothing in the other phases.
  void step();
  /// A button: whether it changed the trial. Approach: close ends it (scored, then closed); execute
  /// closes and asks to execute; reset starts the trial again; quit abandons it. Closed: execute (to
  /// executing, or done refused if the grasp cannot be executed); reset and quit end it scored.
  /// Waiting: quit abandons. Otherwise nothing.
  bool press(TrialButton button);
  /// The time is up. Waiting, the trial is abandoned; in the approach it ends (not closed), is scored
  /// and ends timed out, as a closed trial does. An execution asked for goes ahead.
  void expire();

  HapticPhase phase() const { return phase_; }
  bool done() const { return phase_ == HapticPhase::kDone; }
  /// Whether the trial reached its start (not start_unreachable, nor an error there): loop() exists.
  bool started() const { return loop_.has_value(); }
  /// The approach's loop (started() only).
  const HapticLoop& loop() const { return *loop_; }
  /// The clutch in the approach (HapticLoop::setClutch); nothing in the other phases.
  void setClutch(bool engaged);
  /// The result so far; complete once done.
  const HapticTrialResult& result() const { return result_; }
  /// Moves the result out (once done).
  HapticTrialResult takeResult() { return std::move(result_); }
  /// The exception that ended the trial (outcome error), else null.
  std::exception_ptr error() const { return error_; }

 private:
  const HapticTrialSetup& setup_;
  mjData* d_;
  const TovModel& cue_model_;
  Operator& op_;
  HapticTrialOptions options_;
  HapticLoopConfig loop_cfg_;
  long approach_ticks_;  // the longest approach
  std::optional<HapticLoop> loop_;
  std::optional<TovData> tov_;  // the chosen grasp's (setup.model), from its scoring to its execution
  VecQ q_;                      // the arm's configuration at the close (rad)
  HapticTrialResult result_;
  HapticPhase phase_ = HapticPhase::kWaiting;
  std::exception_ptr error_;

  template <typename F>
  void guarded(F&& f);
  void start();
  void stepApproach();
  void endApproach(bool closed);
  void close(bool closed);
  void askExecution();
  void execute();
  void finish(TrialOutcome outcome);
  bool react(TrialButton button);
  void restart();
};

}  // namespace tov
