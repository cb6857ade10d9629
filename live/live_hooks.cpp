#include "live/live_hooks.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "study/interrupt.hpp"

namespace tov {

namespace {

/// A trial's buttons in the order the session presses them, the first one the trial takes winning:
/// in the approach close and execute win over reset and quit; once closed, quit and reset win over
/// execute.
constexpr TrialButton kApproachButtons[] = {TrialButton::kExecute, TrialButton::kClose, TrialButton::kReset,
                                            TrialButton::kQuit};
constexpr TrialButton kClosedButtons[] = {TrialButton::kQuit, TrialButton::kReset, TrialButton::kExecute,
                                          TrialButton::kClose};

}  // namespace

bool LiveSessionState::stopped() const { return stopSignal() != 0 || (stop && stop->load()); }

bool LiveSessionState::timeUp() const {
  return std::chrono::duration<double>(Clock::now() - start).count() > options.duration || stopped();
}

LiveHooks::LiveHooks(LiveSessionState& session, LiveDevice& device, LiveView* view, const mjData* d,
                     RealTimeClock& clock, const HapticTrialSetup& setup, const LiveHud& hud)
    : session_(session),
      device_(device),
      view_(view),
      d_(d),
      clock_(clock),
      admissibility_(setup.admissibility),
      T_ro0_(setup.path.sample(0.0).T_ro),
      publish_every_(std::max(1L, std::lround(setup.haptic.loop.rate / 60.0))),
      dt_(1.0 / setup.haptic.loop.rate),
      hud_(hud) {}

void LiveHooks::beforeStep(HapticTrial& trial) {
  phase_before_ = trial.phase();
  switch (trial.phase()) {
    case HapticPhase::kWaiting: {
      // Quit ends the session before the device has spoken too; the other presses mean nothing
      // before an approach and are dropped, not kept for its first tick.
      const std::uint32_t b = buttons() | (session_.stopped() ? kButtonQuit : 0u);
      if (b & kButtonQuit) {
        session_.quit = trial.press(TrialButton::kQuit);
        return;
      }
      // One press of reset abandons one approach: the next begins once the button is released.
      releasing_ = releasing_ && (b & kButtonReset);
      if (releasing_) return device_.idle(trial.loop().time(), kFlagClosed);
      device_.poll();
      if (device_.ready()) {
        trial.begin();  // the trial's clock starts at the device's first word
        zeroed_ = false;
      }
      return;
    }
    case HapticPhase::kApproach: {
      // The approach's time limit ends it in this step, and the grasp is scored there: zero first.
      if (trial.loop().time() + 1.5 * dt_ >= session_.options.max_approach) zero(trial);
      device_.poll();
      const bool clutch = device_.buttons() & kButtonClutch;
      trial.setClutch(clutch);
      clutch_ticks_ += clutch;
      return;
    }
    case HapticPhase::kClosed:
      // The loop has stopped; the device's clock goes on (a person waits some time to execute).
      return device_.idle(trial.loop().time() + static_cast<double>(++closed_ticks_) * dt_, kFlagClosed);
    case HapticPhase::kExecuting:
      hud_.phase = hapticPhaseName(HapticPhase::kExecuting);
      executing_ = true;
      exec_start_ = Clock::now();
      exec_t0_ = trial.result().approach_time;
      return;
    case HapticPhase::kDone:
      return;
  }
}

void LiveHooks::afterStep(HapticTrial& trial) {
  executing_ = false;
  if (phase_before_ == HapticPhase::kExecuting) clock_.restart();  // the execution ran in this step
  if (view_ && !trial.done() && steps_++ % publish_every_ == 0) publish(trial);
  if (trial.phase() == HapticPhase::kApproach || trial.phase() == HapticPhase::kClosed) press(trial);
  // The time ends an approach as a timeout (scored, not executed); an execution asked for goes ahead.
  if (session_.timeUp()) {
    if (trial.phase() == HapticPhase::kApproach) zero(trial);
    trial.expire();
  }
  // However the approach ended (its time limit, quit), the device renders nothing from now on.
  if (phase_before_ == HapticPhase::kApproach && trial.phase() != HapticPhase::kApproach) zero(trial);
}

void LiveHooks::zero(const HapticTrial& trial) {
  if (zeroed_) return;
  device_.idle(trial.loop().time(), kFlagClosed);
  zeroed_ = true;
}

void LiveHooks::press(HapticTrial& trial) {
  const bool approach = trial.phase() == HapticPhase::kApproach;
  const std::uint32_t held = buttons() | (session_.stopped() ? kButtonQuit : 0u);
  for (TrialButton b : approach ? kApproachButtons : kClosedButtons) {
    if (!(held & buttonBit(b))) continue;
    const bool ends_approach = approach && (b == TrialButton::kClose || b == TrialButton::kExecute);
    // The device renders nothing from the close on: zero it before the grasp is scored (which
    // takes longer than a tick).
    if (ends_approach) zero(trial);
    if (!trial.press(b)) continue;
    if (ends_approach) clock_.restart();
    session_.quit = b == TrialButton::kQuit;
    releasing_ = approach && b == TrialButton::kReset;
    return;
  }
}

void LiveHooks::publish(const HapticTrial& trial) {
  hud_.phase = hapticPhaseName(trial.phase());
  if (trial.phase() == HapticPhase::kApproach) {
    const HapticLoop& loop = trial.loop();
    hud_.t = loop.time();
    hud_.H = loop.tov().H;
    hud_.feasible = loop.tov().feasible;
    const Vec6 rendered = loop.rendered();
    hud_.force = rendered.head<3>().norm();
    hud_.cue_force = rendered.head<3>();
    hud_.clutched = loop.clutched();
    hud_.admissible = checkGrasp(admissibility_, loop.grasp()).admissible();
    hud_.tcp = (T_ro0_ * loop.grasp()).translation();
  }
  if (trial.phase() == HapticPhase::kClosed) hud_.admissible = trial.result().admissibility.admissible();
  hud_.ticks = clock_.ticks();
  hud_.missed = clock_.missed();
  view_->publish(d_, hud_);
}

void LiveHooks::observe(const mjData* d, double t) {
  if (!executing_) return;
  hud_.t = t;
  view_->publish(d, hud_);
  std::this_thread::sleep_until(
      exec_start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t - exec_t0_)));
}

}  // namespace tov
