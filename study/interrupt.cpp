#include "study/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace tov {

namespace {

std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler's store must be async-signal-safe");

using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL, g_previous_term = SIG_DFL;

extern "C" void onStopSignal(int signo) {
  if (g_stop.exchange(signo) != 0) {  // the second one: stop now
    std::signal(signo, SIG_DFL);
    std::raise(signo);
  }
}

}  // namespace

BatchSignals::BatchSignals() {
  g_stop = 0;
  g_previous_int = std::signal(SIGINT, onStopSignal);
  g_previous_term = std::signal(SIGTERM, onStopSignal);
}

BatchSignals::~BatchSignals() {
  std::signal(SIGINT, g_previous_int);
  std::signal(SIGTERM, g_previous_term);
}

int stopSignal() { return g_stop.load(); }

}  // namespace tov
