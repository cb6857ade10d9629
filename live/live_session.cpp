#include "live/live_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/one_line.hpp"
#include "live/input_devices.hpp"
#include "live/live_hooks.hpp"
#include "live/realtime_clock.hpp"
#include "sim/haptic_trial_system.hpp"
#include "sim/trial_loop.hpp"
#include "study/grasp_search.hpp"
#include "study/participant_folder.hpp"

namespace tov {

namespace fs = std::filesystem;

std::unique_ptr<LiveDevice> makeLiveDevice(const LiveOptions& o, const InputState* input) {
  if (o.lockstep && o.device.rfind("udp:", 0) != 0)
    throw std::invalid_argument("--lockstep needs --device udp:PORT (a simulated device over UDP)");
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
    return std::make_unique<UdpDevice>(port, o.watchdog, o.lockstep);
  }
  throw std::invalid_argument("--device " + o.device + ": unknown device (mouse, keyboard, spacemouse or udp:PORT)");
}

std::string deadlineLine(const LiveReport& r) {
  return deadlineLine(r.ticks, r.missed, r.missed_percent, r.stalls, r.worst_late_ms, r.realtime);
}

/// A scenario of the schedule with what its trials need (the setup refers into `ex`).
struct LiveSession::Scenario {
  std::string file;
  std::unique_ptr<ExecutionSetup> ex;
  std::unique_ptr<TovModel> cue_model;
  std::unique_ptr<HapticTrialSetup> setup;
  std::string robot, path;  // the records' columns
};

namespace {

/// A participant ID names a folder: letters, digits, '-', '_' and '.', not starting with '.'.
void checkParticipant(const std::string& id) {
  const bool ok = !id.empty() && id.front() != '.' && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (!ok) throw ConfigError("--participant '" + id + "': use letters, digits, '-', '_' and '.' (a folder name)");
}

bool sameScene(const mjModel* a, const mjModel* b) {
  return a->nq == b->nq && a->nv == b->nv && a->nu == b->nu && a->nbody == b->nbody && a->ngeom == b->ngeom;
}

}  // namespace

LiveSession::LiveSession(const LiveOptions& o) : o_(o) {
  if (o.trials < 1) throw ConfigError("--trials must be at least 1");
  if (!(o.duration > 0.0)) throw ConfigError("--duration must be positive (s)");
  if (!(o.max_approach > 0.0) || o.max_approach > 3600.0) throw ConfigError("--max-approach must be in (0, 3600] s");
  if (!(o.ramp_in >= 0.0) || !std::isfinite(o.ramp_in)) throw ConfigError("--ramp-in must be 0 or more (s)");
  if (!o.participant.empty()) checkParticipant(o.participant);
  if (!o.schedule.empty() && o.participant.empty()) throw ConfigError("--schedule needs --participant ID");
  schedule_ =
      o.schedule.empty() ? singleSchedule(o.scenario, o.condition, o.trials) : loadSchedule(o.schedule, o.participant);
  for (const ScheduledTrial& t : schedule_.trials) {
    auto it = std::find_if(scenarios_.begin(), scenarios_.end(), [&](const auto& s) { return s->file == t.scenario; });
    if (it == scenarios_.end()) {
      auto s = std::make_unique<Scenario>();
      s->file = t.scenario;
      s->ex = std::make_unique<ExecutionSetup>(makeExecutionSetup(loadScenario(t.scenario, o.sets)));
      const tov::Scenario& sc = s->ex->scenario();
      if (!sc.haptic.present) throw ConfigError(sc.file + ": no 'haptic' section: nothing to run live");
      if (!scenarios_.empty()) {
        const tov::Scenario& first = scenarios_.front()->ex->scenario();
        if (!sameScene(scenarios_.front()->ex->scene.model.get(), s->ex->scene.model.get()))
          throw ConfigError(sc.file + ": its scene is not " + first.file + "'s: a session's scenarios share one scene");
        if (sc.haptic.loop.rate != first.haptic.loop.rate)
          throw ConfigError(sc.file + ": haptic rate_hz differs from " + first.file + "'s: a session has one rate");
        if (sc.costs != first.costs)
          throw ConfigError(sc.file + ": its costs are not " + first.file + "'s: a session's trials share one table");
      }
      s->cue_model = std::make_unique<TovModel>(makeTovModel(*s->ex->path, sc.haptic.cue_tov));
      s->setup = std::make_unique<HapticTrialSetup>(hapticTrialSetup(*s->ex));
      s->robot = fs::path(sc.robot.model).stem().string();
      s->path = pathLabel(sc, 1, false);
      scenarios_.push_back(std::move(s));
      it = scenarios_.end() - 1;
    }
    scenario_of_.push_back(static_cast<int>(it - scenarios_.begin()));
  }
}

LiveSession::~LiveSession() = default;

const mjModel* LiveSession::model() const { return scenarios_.front()->ex->scene.model.get(); }

LiveReport runLive(const LiveOptions& o, LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  return LiveSession(o).run(device, view, stop);
}

nlohmann::json LiveSession::studyJson() const {
  return {{"kind", "study"},
          {"name", o_.participant},
          {"participant", o_.participant},
          {"schedule_file", o_.schedule.empty() ? "" : fs::absolute(o_.schedule).lexically_normal().string()},
          {"overrides", o_.sets},
          {"workload", o_.workload},
          {"schedule", scheduleJson(schedule_)}};
}

namespace {

std::string silentDevice(const LiveDevice& device, double duration) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: no valid packet from the device in %g s (--duration)", device.name().c_str(),
                duration);
  return buf;
}

/// The screens between trials, ticking at the loop's rate with the device told idle: the pause
/// before a trial and the NASA-TLX form after one. Their ticks are not the haptic loop's: they run
/// on a clock of their own (in lockstep, the device's pace).
class BetweenTrials {
 public:
  BetweenTrials(LiveSessionState& session, LiveDevice& device, LiveView* view, double rate, bool lockstep)
      : session_(session), device_(device), view_(view), wall_(1.0 / rate), lockstep_(lockstep), dt_(1.0 / rate) {}

  /// The pause before trial `k` (the arm shown at its start, `d`), until the person asks for it:
  /// close pressed and released on the device, or pressed in the view. False if the session ends
  /// instead (quit, stop, time).
  bool pause(LiveHud hud, const mjData* d) {
    hud.screen = LiveScreen::kPause;
    wall_.restart();
    bool held = false;
    for (long i = 0, ticks = 0;; ++i) {
      tick(kFlagPaused, ticks);
      const std::uint32_t b = device_.buttons(), v = view_ ? view_->takeButtons() : 0u;
      if (ended(b | v)) return false;
      if ((held && !(b & kButtonClose)) || (v & kButtonClose)) return true;
      held = b & kButtonClose;
      if (view_ && i % 30 == 0) view_->publish(d, hud);
    }
  }

  /// The ratings of trial `k` from the device or the view; nothing if the session ends instead.
  std::optional<Workload> workload(LiveHud hud) {
    hud.screen = LiveScreen::kWorkload;
    wall_.restart();
    Workload w;
    for (long i = 0, ticks = 0;; ++i) {
      tick(kFlagWorkload, ticks);
      if (device_.takeWorkload(hud.trial, w) || (view_ && view_->takeWorkload(w))) return w;
      if (ended(device_.buttons() | (view_ ? view_->takeButtons() : 0u))) return std::nullopt;
      if (view_ && i % 30 == 0) view_->publish(nullptr, hud);
    }
  }

 private:
  TickClock& clock() { return lockstep_ ? static_cast<TickClock&>(paced_) : wall_; }
  /// One tick of a screen: the device told idle with `flags` at the screen's time, which runs from
  /// the device's first word (a UDP master may come later).
  void tick(std::uint32_t flags, long& ticks) {
    clock().wait();
    device_.idle(ticks * dt_, flags);
    ticks += device_.ready();
  }
  /// Whether the session ends here: quit among `buttons`, or taken before, a stop or the time.
  bool ended(std::uint32_t buttons) {
    if (buttons & kButtonQuit) session_.quit = true;
    return session_.quit || session_.timeUp();
  }

  LiveSessionState& session_;
  LiveDevice& device_;
  LiveView* view_;
  RealTimeClock wall_;
  SimulatedClock paced_;
  bool lockstep_;
  double dt_;
};

/// The sitting's log at its end (sessions/<n>.json).
void endSitting(nlohmann::json& sitting, const LiveReport& r, double rate) {
  sitting["ended_at"] = wallClockNow();
  sitting["trials"] = r.trials;
  sitting["done"] = r.done;
  sitting["rate_hz"] = rate;
  sitting["ticks"] = r.ticks;
  sitting["missed"] = r.missed;
  sitting["missed_percent"] = r.missed_percent;
  sitting["stalls"] = r.stalls;
  sitting["worst_late_ms"] = r.worst_late_ms;
  sitting["sched_fifo"] = r.realtime;
  sitting["device_report"] = r.device;
  sitting["dropped_torque_ticks"] = r.dropped_torque_ticks;
  sitting["dropped_torque_peak_Nm"] = r.dropped_torque_peak;
}

}  // namespace

LiveReport LiveSession::run(LiveDevice& device, LiveView* view, const std::atomic<bool>* stop) {
  const int scheduled = static_cast<int>(schedule_.trials.size());
  std::optional<ParticipantFolder> folder;
  std::optional<ParticipantFolder::Lock> lock;  // one session at a time records into a folder
  std::vector<DoneTrial> done;
  if (!o_.record_dir.empty()) {
    folder.emplace(o_.participant.empty() ? o_.record_dir : (fs::path(o_.record_dir) / o_.participant).string());
    folder->claim(studyJson());
    lock.emplace(folder->lock());
    done = folder->done();
  }
  auto isDone = [&](int k) {
    return std::any_of(done.begin(), done.end(), [k](const DoneTrial& d) { return d.study.trial == k; });
  };
  int next = 0;
  while (next < scheduled && isDone(next)) ++next;

  const double rate = scenarios_.front()->ex->scenario().haptic.loop.rate;
  const bool realtime = !o_.lockstep && o_.realtime && requestRealTimePriority();
  RealTimeClock wall_clock(1.0 / rate);  // the haptic loop's, whose deadlines are reported
  SimulatedClock device_paced;           // lockstep: the device's answers set the pace
  TickClock& clock = o_.lockstep ? static_cast<TickClock&>(device_paced) : wall_clock;
  LiveSessionState session{o_, stop};
  BetweenTrials between(session, device, view, rate, o_.lockstep);

  nlohmann::json sitting = {{"started_at", wallClockNow()}, {"first_trial", next},     {"scheduled", scheduled},
                            {"device", o_.device},          {"lockstep", o_.lockstep}, {"version", o_.version},
                            {"participant", o_.participant}};
  const int sitting_n = folder ? folder->newSession(sitting) : -1;

  LiveReport report;
  report.scheduled = scheduled;
  const auto finish = [&] {
    report.ticks = wall_clock.ticks();
    report.missed = wall_clock.missed();
    report.stalls = wall_clock.stalls();
    report.missed_percent = wall_clock.missedPercent();
    report.worst_late_ms = wall_clock.worstLate() * 1e3;
    report.realtime = realtime;
    report.device = device.describe();
    report.done = static_cast<int>(done.size());
    if (!folder) return;
    endSitting(sitting, report, rate);
    folder->writeSession(sitting_n, sitting);
  };
  LiveHud hud;
  hud.trials = scheduled;
  auto rate_trial = [&](int k) {
    hud.trial = k;
    device.setTrial(k);
    if (!view && !o_.quiet)
      std::cerr << "live: waiting for the NASA-TLX ratings of trial " << k << " from the device\n";
    const std::optional<Workload> w = between.workload(hud);
    if (!w) return false;
    if (folder) {
      folder->writeWorkload(k, *w);
      done = folder->done();
      folder->writeTables(done);
    }
    return true;
  };

  try {
    // A trial done in an earlier sitting but not rated (the sitting ended in its form) is rated first.
    bool ended = false;
    if (o_.workload && !done.empty() && !done.back().workload) ended = !rate_trial(done.back().study.trial);

    for (int k = next; k < scheduled && !ended && !session.quit && !session.timeUp(); ++k) {
      if (isDone(k)) continue;
      const ScheduledTrial& planned = schedule_.trials[static_cast<std::size_t>(k)];
      const Scenario& s = *scenarios_[static_cast<std::size_t>(scenario_of_[static_cast<std::size_t>(k)])];
      const tov::Scenario& sc = s.ex->scenario();
      hud.trial = k;
      hud.condition = conditionName(planned.condition);
      std::snprintf(hud.next, sizeof hud.next, "%s, %s%s", sc.name.c_str(), conditionName(planned.condition),
                    planned.practice ? ", practice" : "");
      device.setTrial(k);

      MjDataPtr data = makeData(s.ex->scene.model.get());
      LiveHooks hooks(session, device, view, data.get(), wall_clock, *s.setup, hud);
      HapticTrialOptions options;
      options.master = device.masterSource();
      options.max_approach_time = o_.max_approach;
      options.await_execute = true;
      options.ramp_in = o_.ramp_in;
      if (view) options.observer = [&hooks](const mjData* d, double t, const Cue&) { hooks.observe(d, t); };
      HapticTrial trial(*s.setup, data.get(), *s.cue_model, device, planned.condition, options);  // at its start
      if (o_.workload && !between.pause(hud, data.get())) break;
      wall_clock.restart();
      if (!o_.quiet && !trial.done() && !device.ready())
        std::cerr << "live: waiting for the device (" << device.name() << ")\n";
      const std::string started_at = wallClockNow();
      runTrialLoop(trial, clock, hooks);
      if (trial.error()) std::rethrow_exception(trial.error());
      HapticTrialResult result = trial.takeResult();
      if (result.outcome == TrialOutcome::kStartUnreachable) throw ConfigError(sc.file + ": " + result.reason);
      if (result.outcome == TrialOutcome::kAbandoned) break;  // an unfinished approach is not a trial

      StudyTrial st;
      st.participant = o_.participant;
      st.trial = k;
      st.scenario = sc.name;
      st.robot = s.robot;
      st.path = s.path;
      st.condition = planned.condition;
      st.practice = planned.practice;
      st.repetition = planned.repetition;
      st.clutch_ticks = hooks.clutchTicks();
      if (trial.started()) {
        st.dropped_torque_ticks = static_cast<int>(trial.loop().droppedTorqueTicks());
        st.dropped_torque_peak = trial.loop().droppedTorquePeak();
      }
      st.started_at = started_at;
      st.ended_at = wallClockNow();
      st.version = o_.version;
      report.dropped_torque_ticks += st.dropped_torque_ticks;
      report.dropped_torque_peak = std::max(report.dropped_torque_peak, st.dropped_torque_peak);
      const bool executes = result.outcome == TrialOutcome::kExecuted || result.outcome == TrialOutcome::kRefused;
      const TrialRecord record = makeRecord({k, planned.condition}, result, executes, sc.costs);
      if (folder) {
        folder->writeTrial(st, record, result, s.ex->scene.chain.dof());
        done = folder->done();
        folder->writeTables(done);
      } else {
        done.push_back({st, record, std::nullopt});
      }
      ++report.trials;
      if (!o_.quiet)
        std::cerr << "live: trial " << k << " " << conditionName(planned.condition)
                  << (planned.practice ? " (practice)" : "") << ": " << result.reason << ", H "
                  << (result.feasible ? std::to_string(result.tov.H) : std::string("-")) << ", approach "
                  << result.approach_time << " s\n";
      // Quit in the closed phase records the trial and ends the session at once, without its form.
      if (o_.workload && !session.quit && !rate_trial(k)) break;
    }
    // A device that never spoke, unless the session was ended before it could.
    if (!device.ready() && !session.quit && !session.stopped())
      throw std::runtime_error(silentDevice(device, o_.duration));
  } catch (const std::exception& e) {
    sitting["error"] = oneLine(e.what());
    finish();
    throw;
  }
  if (view) {
    hud.screen = LiveScreen::kDone;
    view->publish(nullptr, hud);
  }
  finish();
  return report;
}

}  // namespace tov
