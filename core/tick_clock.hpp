// The clock of a trial's loop (sim/trial_loop.hpp): simulated, or the wall clock of a live
// session (live/realtime_clock.hpp). Apart, so that a clock needs nothing of the simulator.
#pragma once

namespace tov {

class TickClock {
 public:
  virtual ~TickClock() = default;
  /// Returns at the next tick's deadline.
  virtual void wait() = 0;
};

}  // namespace tov
