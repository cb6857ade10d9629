#include "live/live_session.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "live/input_devices.hpp"
#include "live/live_recorder.hpp"
#include "live/realtime_clock.hpp"
#include "study/execution_batch.hpp"
#include "study/haptic_results.hpp"
#include "study/interrupt.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

enum class Outcome { kClose, kExecute, kReset, kQuit, kTimeout };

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
  ex_ = std::make_unique<ExecutionSetup>(makeExecutionSetup(loadScenario(o.scenario)));
  const Scenario& sc = ex_->scenario();
  if (!sc.haptic.present) throw ConfigError(sc.file + ": no 'haptic' section: nothing to run live");
}

LiveSession::~LiveSession() = default;

const mjModel* LiveSession::model() const { return ex_->scene.model.get(); }

LiveReport runLive(const LiveOptions& o, LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  return LiveSession(o).run(device, view, stop);
}

LiveReport LiveSession::run(LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  const LiveOptions& o = o_;
  const ExecutionSetup& ex = *ex_;
  const Scenario& sc = ex.scenario();
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  const HapticTrialSetup setup = hapticTrialSetup(ex);
  MjDataPtr data = makeData(ex.scene.model.get());
  mjData* d = data.get();
  HapticLoopConfig loop_cfg = conditionLoop(sc.haptic.loop, o.condition);
  loop_cfg.duration = o.duration;
  const double dt = 1.0 / loop_cfg.rate;

  const bool realtime = o.realtime && requestRealTimePriority();
  LiveRecorder recorder(o.record_dir, ex.scene.chain.dof());
  RealTimeClock clock(dt);
  const Clock::time_point session_start = Clock::now();
  // A stop (SIGINT, SIGTERM, the window closed) ends the session as quit does; the duration ends an
  // approach as a timeout.
  auto stopped = [&] { return stopSignal() != 0 || (stop && stop->load()); };
  auto timeUp = [&] { return secondsSince(session_start) > o.duration || stopped(); };
  const Pose T_ro0 = ex.path->sample(0.0).T_ro;
  std::uint32_t view_buttons = 0;
  auto buttons = [&] {
    if (view) view_buttons |= view->takeButtons();
    const std::uint32_t b = device.buttons() | view_buttons;
    view_buttons = 0;
    return b;
  };
  const long publish_every = std::max(1L, std::lround(loop_cfg.rate / 60.0));
  LiveHud hud;
  hud.condition = conditionName(o.condition);
  bool quit = false;
  int trial = 0;

  while (!quit && recorder.count() < o.trials && !timeUp()) {
    HapticTrialResult result;
    result.condition = o.condition;
    if (!startHapticTrial(setup, d, result)) throw ConfigError(sc.file + ": " + result.reason);
    HapticLoop loop(ex.scene, d, *ex.path, cue_model, device, loop_cfg, setup.controller, &setup.admissibility,
                    setup.cue_effort);
    if (MasterSource* source = device.masterSource()) loop.setMasterSource(source);

    // Wait for the device: the trial's clock starts at its first word.
    hud.phase = "waiting";
    if (!o.quiet && !device.ready()) std::cerr << "live: waiting for the device (" << device.name() << ")\n";
    clock.restart();
    long k = 0;
    while (!device.ready() && !timeUp()) {
      clock.wait();
      device.poll();
      if (view && ++k % publish_every == 0) view->publish(d, hud);
    }
    if (!device.ready()) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s: no valid packet from the device in %g s (--duration)", device.name().c_str(),
                    o.duration);
      throw std::runtime_error(buf);
    }

    // The approach, one haptic tick per deadline.
    result.trace.reserve(
        loop_cfg.trace_every > 0 ? static_cast<std::size_t>(o.duration * loop_cfg.rate / loop_cfg.trace_every) + 2 : 0);
    hud.phase = "approach";
    Outcome outcome = Outcome::kTimeout;
    for (k = 0;; ++k) {
      clock.wait();
      device.poll();
      loop.tick();
      const std::uint32_t b = buttons();
      if (loop_cfg.trace_every > 0 && k % loop_cfg.trace_every == 0) result.trace.push_back(loop.traceRow());
      if (view && k % publish_every == 0) {
        hud.t = loop.time();
        hud.H = loop.tov().H;
        hud.feasible = loop.tov().feasible;
        hud.force = loop.cue().wrench.head<3>().norm();
        hud.cue_force = loop.cue().wrench.head<3>();
        hud.admissible = checkGrasp(setup.admissibility, loop.grasp()).admissible();
        hud.tcp = (T_ro0 * loop.grasp()).translation();
        hud.ticks = clock.ticks();
        hud.missed = clock.missed();
        view->publish(d, hud);
      }
      if (b & kButtonQuit || stopped()) outcome = Outcome::kQuit;
      if (b & kButtonReset) outcome = Outcome::kReset;
      if (b & kButtonClose) outcome = Outcome::kClose;
      if (b & kButtonExecute) outcome = Outcome::kExecute;
      if (outcome != Outcome::kTimeout || timeUp()) break;
    }
    if (outcome == Outcome::kQuit) break;  // an unfinished approach is not a trial
    if (outcome == Outcome::kReset) {
      // Wait for the button's release, so that one press abandons one trial.
      while ((buttons() & kButtonReset) && !timeUp()) {
        clock.wait();
        device.idle(loop.time(), kFlagClosed);
      }
      continue;
    }
    endHapticApproach(loop, outcome != Outcome::kTimeout, result);
    TovData tov(ex.scene.chain, setup.model);
    VecQ q;
    scoreHapticGrasp(setup, d, result, tov, q);
    hud.phase = "closed";
    hud.admissible = result.admissibility.admissible();

    // Closed: wait for execute (unless given already), reset or quit.
    while (outcome == Outcome::kClose && !timeUp()) {
      clock.wait();
      device.idle(loop.time(), kFlagClosed);
      const std::uint32_t b = buttons();
      if (b & kButtonExecute) outcome = Outcome::kExecute;
      if (b & kButtonReset) outcome = Outcome::kReset;
      if (b & kButtonQuit || stopped()) outcome = Outcome::kQuit;
      if (view && ++k % publish_every == 0) view->publish(d, hud);
    }
    const bool execute = outcome == Outcome::kExecute;
    if (execute && canExecute(result)) {
      hud.phase = "executing";
      // In a window the execution is paced to the wall clock (the person watches it); headless it
      // runs at full speed.
      const Clock::time_point exec_start = Clock::now();
      const double t0 = result.approach_time;
      executeHapticGrasp(setup, d, result, tov, q,
                         view ? HapticObserver([&](const mjData* dd, double t, const Cue&) {
                           hud.t = t;
                           view->publish(dd, hud);
                           std::this_thread::sleep_until(exec_start + std::chrono::duration_cast<Clock::duration>(
                                                                          std::chrono::duration<double>(t - t0)));
                         })
                              : HapticObserver());
      clock.restart();  // the execution ran off the tick grid
    }
    recorder.record(trial++, result, execute);
    if (!o.quiet)
      std::cerr << "live: trial " << trial - 1 << " " << conditionName(o.condition) << ": " << result.reason << ", H "
                << (result.feasible ? std::to_string(result.H) : std::string("-")) << ", approach "
                << result.approach_time << " s\n";
    if (outcome == Outcome::kQuit) quit = true;
  }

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
                   {"rate_hz", loop_cfg.rate},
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

}  // namespace tov
