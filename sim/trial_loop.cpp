#include "sim/trial_loop.hpp"

namespace tov {

void runTrialLoop(HapticTrial& trial, TickClock& clock, TrialHooks& hooks) {
  while (!trial.done()) {
    clock.wait();
    hooks.beforeStep(trial);
    trial.step();
    hooks.afterStep(trial);
  }
}

}  // namespace tov
