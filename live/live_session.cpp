#include "live/live_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "live/input_devices.hpp"
#include "live/live_recorder.hpp"
#include "live/realtime_clock.hpp"
#include "sim/haptic_trial_system.hpp"
#include "sim/trial_loop.hpp"
#include "study/interrupt.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

std::unique_ptr<LiveDevice> makeLiveDevice(const LiveOptions& o, const InputState* input) {
  if (o.device == "keyboard" || o.device == "mouse") {
    if (!input) throw std::invalid_argument("--device " + o.device + " needs the window (drop --headless)");
    if (o.device == "keyboard") return std::make_unique<KeyboardDevice>(*input);
    return std::make_unique<MouseDevice>(*input);
  }
  if (o.device == "spacemouse") return std::make_unique<SpaceMouseDevice>();
  if (o.device.rfind("udp:", 0) == 0) {
    const std::string p = o.device.substr(4);
    std::size_t used = 0;
    int port = -1;
    try {
      port = std::stoi(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (p.empty() || used != p.size() || port < 0 || port > 65535)
      throw std::invalid_argument("--device " + o.device + ": expected udp:PORT with PORT in 0..65535");
    return std::make_unique<UdpDevice>(port, o.watchdog);
  }
  throw std::invalid_argument("--device " + o.device + ": unknown device (mouse, keyboard, spacemouse or udp:PORT)");
}

std::string deadlineLine(const LiveReport& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "ticks %ld, missed %ld (%.3f %%) in %ld stalls, worst late %.3f ms, scheduling %s",
                r.ticks, r.missed, r.missed_percent, r.stalls, r.worst_late_ms,
                r.realtime ? "SCHED_FIFO" : "normal (SCHED_FIFO refused)");
  return buf;
}

LiveSession::LiveSession(const LiveOptions& o) : o_(o) {
  if (o.trials < 1) throw ConfigError("--trials must be at least 1");
  if (!(o.duration > 0.0)) throw ConfigError("--duration must be positive (s)");
  ex_ = std::make_unique<ExecutionSetup>(makeExecutionSetup(loadScenario(o.scenario, o.sets)));
  const Scenario& sc = ex_->scenario();
  if (!sc.haptic.present) throw ConfigError(sc.file + ": no 'haptic' section: nothing to run live");
}

LiveSession::~LiveSession() = default;

const mjModel* LiveSession::model() const { return ex_->scene.model.get(); }

LiveReport runLive(const LiveOptions& o, LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  return LiveSession(o).run(device, view, stop);
}

namespace {

/// A trial's buttons in the order the session presses them, the first one the trial takes winning:
/// in the approach close and execute win over reset and quit; once closed, quit and reset win over
/// execute.
constexpr TrialButton kApproachButtons[] = {TrialButton::kExecute, TrialButton::kClose, TrialButton::kReset,
                                            TrialButton::kQuit};
constexpr TrialButton kClosedButtons[] = {TrialButton::kQuit, TrialButton::kReset, TrialButton::kExecute,
                                          TrialButton::kClose};

/// What the session adds to the trial loop: the device before each step (polled; told idle while no
/// haptic tick runs), its and the view's buttons after it, the session's time, and the view.
class LiveHooks final : public TrialHooks {
 public:
  LiveHooks(const LiveOptions& o, LiveDevice& device, LiveView* view, const mjData* d, const RealTimeClock& clock,
            const HapticTrialSetup& setup, const std::atomic<bool>* stop)
      : o_(o),
        device_(device),
        view_(view),
        d_(d),
        clock_(clock),
        admissibility_(setup.admissibility),
        T_ro0_(setup.path.sample(0.0).T_ro),
        publish_every_(std::max(1L, std::lround(setup.haptic.loop.rate / 60.0))),
        stop_(stop) {
    hud_.condition = conditionName(o.condition);
  }

  void beforeStep(HapticTrial& trial) override;
  void afterStep(HapticTrial& trial) override;
  /// The view's observer: the execution's frames, paced to the wall clock (the person watches it).
  void observe(const mjData* d, double t);

  /// A stop (SIGINT, SIGTERM, the window closed) ends the session as quit does.
  bool stopped() const { return stopSignal() != 0 || (stop_ && stop_->load()); }
  /// The session's duration has passed, or a stop came.
  bool timeUp() const { return secondsSince(start_) > o_.duration || stopped(); }
  /// Quit was taken: the session ends with this trial.
  bool quit() const { return quit_; }

 private:
  const LiveOptions& o_;
  LiveDevice& device_;
  LiveView* view_;
  const mjData* d_;
  const RealTimeClock& clock_;
  const GraspAdmissibility& admissibility_;
  const Pose T_ro0_;
  const long publish_every_;  // steps between views (about 60 a second)
  const std::atomic<bool>* stop_;
  const Clock::time_point start_ = Clock::now();
  LiveHud hud_;
  long steps_ = 0;
  bool quit_ = false;
  bool releasing_ = false;  // a reset was taken: the next approach begins once it is released
  bool executing_ = false;  // this step is the execution
  Clock::time_point exec_start_{};
  double exec_t0_ = 0.0;  // s, the trial's time at the execution's start

  /// The device's buttons held now and the view's pressed since the last call (LiveButton bits).
  std::uint32_t buttons() { return device_.buttons() | (view_ ? view_->takeButtons() : 0u); }
  void press(HapticTrial& trial);
  void publish(const HapticTrial& trial);
};

void LiveHooks::beforeStep(HapticTrial& trial) {
  switch (trial.phase()) {
    case HapticPhase::kWaiting:
      // One press of reset abandons one approach: the next begins once the button is released.
      releasing_ = releasing_ && (buttons() & kButtonReset);
      if (releasing_) return device_.idle(trial.loop().time(), kFlagClosed);
      device_.poll();
      if (device_.ready()) trial.begin();  // the trial's clock starts at the device's first word
      return;
    case HapticPhase::kApproach:
      return device_.poll();
    case HapticPhase::kClosed:
      return device_.idle(trial.loop().time(), kFlagClosed);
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
  if (view_ && !trial.done() && steps_++ % publish_every_ == 0) publish(trial);
  if (trial.phase() == HapticPhase::kApproach || trial.phase() == HapticPhase::kClosed) press(trial);
  // The time ends an approach as a timeout (scored, not executed); an execution asked for goes ahead.
  if (timeUp()) trial.expire();
}

void LiveHooks::press(HapticTrial& trial) {
  const bool approach = trial.phase() == HapticPhase::kApproach;
  const std::uint32_t held = buttons() | (stopped() ? kButtonQuit : 0u);
  for (TrialButton b : approach ? kApproachButtons : kClosedButtons) {
    if (!(held & buttonBit(b)) || !trial.press(b)) continue;
    quit_ = b == TrialButton::kQuit;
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
    hud_.force = loop.cue().wrench.head<3>().norm();
    hud_.cue_force = loop.cue().wrench.head<3>();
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

/// The session's report, also written to live.json.
LiveReport sessionReport(const LiveOptions& o, const RealTimeClock& clock, LiveRecorder& recorder, bool realtime,
                         const LiveDevice& device, double rate) {
  LiveReport report;
  report.ticks = clock.ticks();
  report.missed = clock.missed();
  report.stalls = clock.stalls();
  report.missed_percent = clock.missedPercent();
  report.worst_late_ms = clock.worstLate() * 1e3;
  report.trials = recorder.count();
  report.realtime = realtime;
  report.device = device.describe();
  recorder.finish({{"scenario", fs::absolute(o.scenario).lexically_normal().string()},
                   {"device", o.device},
                   {"condition", conditionName(o.condition)},
                   {"rate_hz", rate},
                   {"ticks", report.ticks},
                   {"missed", report.missed},
                   {"missed_percent", report.missed_percent},
                   {"stalls", report.stalls},
                   {"worst_late_ms", report.worst_late_ms},
                   {"sched_fifo", report.realtime},
                   {"trials", report.trials},
                   {"device_report", report.device}});
  return report;
}

std::string silentDevice(const LiveDevice& device, double duration) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: no valid packet from the device in %g s (--duration)", device.name().c_str(),
                duration);
  return buf;
}

}  // namespace

LiveReport LiveSession::run(LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  const ExecutionSetup& ex = *ex_;
  const Scenario& sc = ex.scenario();
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  const HapticTrialSetup setup = hapticTrialSetup(ex);
  MjDataPtr data = makeData(ex.scene.model.get());
  const double rate = sc.haptic.loop.rate;

  const bool realtime = o_.realtime && requestRealTimePriority();
  LiveRecorder recorder(o_.record_dir, ex.scene.chain.dof());
  RealTimeClock clock(1.0 / rate);
  LiveHooks hooks(o_, device, view, data.get(), clock, setup, stop);
  HapticTrialOptions options;
  options.master = device.masterSource();
  options.max_approach_time = o_.duration;  // the session's time (expire) ends it first
  options.await_execute = true;
  if (view) options.observer = [&hooks](const mjData* d, double t, const Cue&) { hooks.observe(d, t); };

  while (!hooks.quit() && recorder.count() < o_.trials && !hooks.timeUp()) {
    HapticTrial trial(setup, data.get(), cue_model, device, o_.condition, options);
    if (!o_.quiet && !trial.done() && !device.ready())
      std::cerr << "live: waiting for the device (" << device.name() << ")\n";
    clock.restart();
    runTrialLoop(trial, clock, hooks);
    if (trial.error()) std::rethrow_exception(trial.error());
    HapticTrialResult result = trial.takeResult();
    if (result.outcome == TrialOutcome::kStartUnreachable) throw ConfigError(sc.file + ": " + result.reason);
    if (!device.ready()) throw std::runtime_error(silentDevice(device, o_.duration));
    if (result.outcome == TrialOutcome::kAbandoned) break;  // an unfinished approach is not a trial
    const int k = recorder.count();
    recorder.record(k, result, result.outcome == TrialOutcome::kExecuted || result.outcome == TrialOutcome::kRefused,
                    sc.costs);
    if (!o_.quiet)
      std::cerr << "live: trial " << k << " " << conditionName(o_.condition) << ": " << result.reason << ", H "
                << (result.feasible ? std::to_string(result.tov.H) : std::string("-")) << ", approach "
                << result.approach_time << " s\n";
  }
  return sessionReport(o_, clock, recorder, realtime, device, rate);
}

}  // namespace tov
