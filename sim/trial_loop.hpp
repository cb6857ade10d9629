// The one loop of a haptic trial, batch or live: wait for the clock's tick, then the hooks, the
// trial's step and the hooks again, until the trial is done. The batch runs it on a simulated
// clock that never waits (the trial's time is its own ticks) with the operator's close as its hook
// (runHapticTrial); `tovsim live` on the wall clock (live/realtime_clock.hpp) with the device, the
// buttons and the view as its hooks (live/live_session.cpp).
#pragma once

#include "core/tick_clock.hpp"
#include "operators/operator.hpp"
#include "sim/haptic_trial_system.hpp"

namespace tov {

/// The batch's clock: simulated time is the loop's own ticks, so it never waits.
class SimulatedClock final : public TickClock {
 public:
  void wait() override {}
};

/// What a driver adds to each step (nothing by default). Either may press the trial's buttons,
/// begin or expire it.
class TrialHooks {
 public:
  virtual ~TrialHooks() = default;
  /// After the clock's wait, before the step (e.g. read the device; begin once it is ready).
  virtual void beforeStep(HapticTrial& /*trial*/) {}
  /// After the step (e.g. the buttons, the session's time, the view).
  virtual void afterStep(HapticTrial& /*trial*/) {}
};

/// The batch's close: the operator's own, once it has settled (its state's wants_to_close), in the
/// approach.
class OperatorCloses : public TrialHooks {
 public:
  explicit OperatorCloses(const Operator& op) : op_(op) {}
  void afterStep(HapticTrial& trial) override;

 private:
  const Operator& op_;
};

/// Steps `trial` on `clock` until it is done.
void runTrialLoop(HapticTrial& trial, TickClock& clock, TrialHooks& hooks);

}  // namespace tov
