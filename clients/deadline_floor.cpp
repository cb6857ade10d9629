// tovsim-deadline-floor: the bare 1 kHz loop of `tovsim live` with no work in it, to measure the
// machine's floor of missed deadlines (scripts/deadline-floor.sh).
//
//   tovsim-deadline-floor [SECONDS]      (default 30)
//
// It asks for SCHED_FIFO at priority 20 (falling back to the normal class, and saying so), sleeps
// until each 1 ms deadline on the steady clock and prints one line in the format of the session's
// deadline line (live/live_session.cpp deadlineLine).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include <sched.h>

namespace {

// The accounting of RealTimeClock::wait() (live/realtime_clock.hpp), reimplemented here because that
// header brings in the trial loop and with it the simulator: a tick is missed when the wake-up is past
// the next tick's deadline; a run of consecutive missed ticks is one stall; late ticks are not
// skipped.
class FloorClock {
 public:
  using Clock = std::chrono::steady_clock;
  explicit FloorClock(Clock::duration period) : period_(period), next_(Clock::now()) {}

  void wait() {
    if (running_) {
      const auto late = Clock::now() - (next_ + period_);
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
  long stalls() const { return stalls_; }
  long missed() const { return missed_; }
  double missedPercent() const { return ticks_ > 0 ? 100.0 * missed_ / ticks_ : 0.0; }
  /// ms by which the latest tick ran past its deadline.
  double worstLateMs() const { return std::chrono::duration<double, std::milli>(worst_late_).count(); }

 private:
  Clock::duration period_;
  Clock::time_point next_;
  Clock::duration worst_late_ = Clock::duration::zero();
  bool running_ = false, previous_missed_ = false;
  long ticks_ = 0, missed_ = 0, stalls_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  double seconds = 30.0;
  if (argc > 2) {
    std::fprintf(stderr, "usage: tovsim-deadline-floor [SECONDS]\n");
    return 1;
  }
  if (argc == 2) {
    char* end = nullptr;
    seconds = std::strtod(argv[1], &end);
    if (end == argv[1] || *end != '\0' || !(seconds > 0.0) || seconds > 86400.0) {
      std::fprintf(stderr, "tovsim-deadline-floor: error: SECONDS must be a number in (0, 86400], not '%s'\n", argv[1]);
      return 1;
    }
  }
  sched_param p{};
  p.sched_priority = 20;  // as live/realtime_clock.hpp requestRealTimePriority
  const bool realtime = sched_setscheduler(0, SCHED_FIFO, &p) == 0;

  const auto period = std::chrono::milliseconds(1);
  const long n = static_cast<long>(seconds * 1000.0 + 0.5);
  FloorClock clock(period);
  for (long k = 0; k < n; ++k) clock.wait();  // no work: only the wake-ups' lateness counts

  std::printf("floor: ticks %ld, missed %ld (%.3f %%) in %ld stalls, worst late %.3f ms, scheduling %s\n",
              clock.ticks(), clock.missed(), clock.missedPercent(), clock.stalls(), clock.worstLateMs(),
              realtime ? "SCHED_FIFO" : "normal (SCHED_FIFO refused)");
  return 0;
}
