// tovsim-deadline-floor: the bare 1 kHz loop of `tovsim live` with no work in it, to measure the
// machine's floor of missed deadlines (scripts/deadline-floor.sh).
//
//   tovsim-deadline-floor [SECONDS]      (default 30)
//
// It asks for SCHED_FIFO as the session does (falling back to the normal class, and saying so),
// sleeps until each 1 ms deadline on the session's own clock (live/realtime_clock.hpp) and prints
// the session's deadline line.
#include <cstdio>
#include <cstdlib>

#include "live/realtime_clock.hpp"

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
  const bool realtime = tov::requestRealTimePriority();
  const long n = static_cast<long>(seconds * 1000.0 + 0.5);
  tov::RealTimeClock clock(1e-3);
  clock.restart();
  for (long k = 0; k < n; ++k) clock.wait();  // no work: only the wake-ups' lateness counts
  std::printf("floor: %s\n", tov::deadlineLine(clock, realtime).c_str());
  return 0;
}
