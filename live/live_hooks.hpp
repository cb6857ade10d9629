// What a live session adds to a trial's loop (sim/trial_loop.hpp): the device before each step
// (polled; told idle while no haptic tick runs), the clutch, its and the view's buttons after it,
// the session's time, and the view.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include <mujoco/mujoco.h>

#include "live/live_session.hpp"
#include "live/realtime_clock.hpp"
#include "sim/trial_loop.hpp"

namespace tov {

/// What outlives a trial: the session's start, its stop and whether quit was taken.
struct LiveSessionState {
  using Clock = std::chrono::steady_clock;
  const LiveOptions& options;
  const std::atomic<bool>* stop = nullptr;
  const Clock::time_point start = Clock::now();
  bool quit = false;  ///< quit was taken: the session ends with this trial

  /// A stop (SIGINT, SIGTERM, the window closed) ends the session as quit does.
  bool stopped() const;
  /// The session's duration has passed, or a stop came.
  bool timeUp() const;
};

class LiveHooks final : public TrialHooks {
 public:
  /// `clock`: the session's wall clock, restarted after work that is not a haptic tick (scoring
  /// the grasp at the close, the execution), so that its deadlines are the haptic loop's.
  LiveHooks(LiveSessionState& session, LiveDevice& device, LiveView* view, const mjData* d, RealTimeClock& clock,
            const HapticTrialSetup& setup, const LiveHud& hud);

  void beforeStep(HapticTrial& trial) override;
  void afterStep(HapticTrial& trial) override;
  /// The view's observer: the execution's frames, paced to the wall clock (the person watches it).
  void observe(const mjData* d, double t);

  /// Approach ticks with the clutch held.
  int clutchTicks() const { return clutch_ticks_; }

 private:
  using Clock = std::chrono::steady_clock;
  LiveSessionState& session_;
  LiveDevice& device_;
  LiveView* view_;
  const mjData* d_;
  RealTimeClock& clock_;
  const GraspAdmissibility& admissibility_;
  const Pose T_ro0_;
  const long publish_every_;                          // steps between views (about 60 a second)
  const double dt_;                                   // s, a tick
  long closed_ticks_ = 0;                             // ticks since the approach closed
  HapticPhase phase_before_ = HapticPhase::kWaiting;  // the trial's phase before this step
  bool zeroed_ = false;                               // the approach's end was sent
  LiveHud hud_;
  long steps_ = 0;
  int clutch_ticks_ = 0;
  bool releasing_ = false;  // a reset was taken: the next approach begins once it is released
  bool executing_ = false;  // this step is the execution
  Clock::time_point exec_start_{};
  double exec_t0_ = 0.0;  // s, the trial's time at the execution's start

  /// The device's buttons held now and the view's pressed since the last call (LiveButton bits).
  std::uint32_t buttons() { return device_.buttons() | (view_ ? view_->takeButtons() : 0u); }
  void press(HapticTrial& trial);
  /// Sends the device a zero wrench flagged closed, once per approach (its end).
  void zero(const HapticTrial& trial);
  void publish(const HapticTrial& trial);
};

}  // namespace tov
