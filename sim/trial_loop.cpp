#include "sim/trial_loop.hpp"

namespace tov {

void OperatorCloses::afterStep(HapticTrial& trial) {
  if (trial.phase() == HapticPhase::kApproach && op_.state().wants_to_close) trial.press(TrialButton::kClose);
}

void runTrialLoop(HapticTrial& trial, TickClock& clock, TrialHooks& hooks) {
  while (!trial.done()) {
    clock.wait();
    hooks.beforeStep(trial);
    trial.step();
    hooks.afterStep(trial);
  }
}

}  // namespace tov
