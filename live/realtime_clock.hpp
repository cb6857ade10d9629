// Fixed-rate ticks on the steady clock: sleep until each tick's deadline, count the ticks whose
// work ran past the next deadline (missed), and report them: the clock of `tovsim live`'s trial loop.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <sched.h>

#include "core/tick_clock.hpp"

namespace tov {

/// Asks for the real-time FIFO scheduling class (priority `priority`) for the calling thread, so that
/// other processes' work does not delay its deadlines; false if not permitted (CAP_SYS_NICE or an
/// RLIMIT_RTPRIO), in which case it keeps its normal class.
inline bool requestRealTimePriority(int priority = 20) {
  sched_param p{};
  p.sched_priority = priority;
  return sched_setscheduler(0, SCHED_FIFO, &p) == 0;
}

class RealTimeClock final : public TickClock {
 public:
  using Clock = std::chrono::steady_clock;

  /// Ticks every `period` seconds (1e-3: 1 kHz).
  explicit RealTimeClock(double period)
      : period_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period))) {}

  /// Starts (or restarts, after a pause such as an execution run at full speed) the tick grid now.
  void restart() {
    next_ = Clock::now();
    running_ = previous_missed_ = false;
  }

  /// Ends the previous tick (counting it missed if its work ran past this tick's deadline) and
  /// sleeps until this tick's deadline. A late tick is not skipped: the following ones catch up, so
  /// that the loop's time stays on the wall clock.
  void wait() override {
    if (running_) {
      const Clock::time_point now = Clock::now();
      const auto late = now - (next_ + period_);
      const bool missed = late > Clock::duration::zero();
      if (missed) {
        ++missed_;
        if (!previous_missed_) ++stalls_;
        worst_late_ = std::max(worst_late_, late);
      }
      previous_missed_ = missed;
    }
    next_ += period_;
    std::this_thread::sleep_until(next_);
    running_ = true;
    ++ticks_;
  }

  long ticks() const { return ticks_; }
  /// Runs of consecutive missed ticks: one stall of L ms costs about L / period missed ticks.
  long stalls() const { return stalls_; }
  long missed() const { return missed_; }
  double missedPercent() const { return ticks_ > 0 ? 100.0 * missed_ / ticks_ : 0.0; }
  /// s by which the latest tick ran past its deadline.
  double worstLate() const { return std::chrono::duration<double>(worst_late_).count(); }

 private:
  Clock::duration period_;
  Clock::time_point next_ = Clock::now();
  Clock::duration worst_late_ = Clock::duration::zero();
  bool running_ = false, previous_missed_ = false;
  long ticks_ = 0, missed_ = 0, stalls_ = 0;
};

/// "ticks N, missed M (P %) in S stalls, worst late L ms, scheduling ...": the line `tovsim live`
/// and the bare loop of scripts/deadline-floor.sh print.
inline std::string deadlineLine(long ticks, long missed, double missed_percent, long stalls, double worst_late_ms,
                                bool realtime) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "ticks %ld, missed %ld (%.3f %%) in %ld stalls, worst late %.3f ms, scheduling %s",
                ticks, missed, missed_percent, stalls, worst_late_ms,
                realtime ? "SCHED_FIFO" : "normal (SCHED_FIFO refused)");
  return buf;
}

/// The line of `clock` so far.
inline std::string deadlineLine(const RealTimeClock& clock, bool realtime) {
  return deadlineLine(clock.ticks(), clock.missed(), clock.missedPercent(), clock.stalls(), clock.worstLate() * 1e3,
                      realtime);
}

}  // namespace tov
