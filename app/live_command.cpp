// `tovsim live SCENARIO`: a person at the master in real time (live/live_session.hpp), headless or
// in a window (live/live_window.hpp).
#include <atomic>
#include <chrono>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "app/command.hpp"
#include "live/live_session.hpp"
#include "live/live_window.hpp"

namespace tov {

namespace {

struct LiveArgs {
  LiveOptions options;
  std::string condition = "guided";
  double watchdog_ms = UdpBridge::kDefaultWatchdog * 1e3;
  bool headless = false;
  bool no_realtime = false;
  bool no_workload = false;
};

int runLiveCommand(LiveArgs& a) {
  return guardedCommand([&] {
    LiveOptions& o = a.options;
    const CueCondition* condition = valueIn(kCueConditionNames, a.condition);
    if (!condition)
      throw std::invalid_argument("--condition " + a.condition + ": expected one of " + namesIn(kCueConditionNames));
    o.condition = *condition;
    if (o.scenario.empty() == o.schedule.empty())
      throw std::invalid_argument("give a scenario, or a --schedule with --participant (not both)");
    o.workload = !o.participant.empty() && !a.no_workload;
    o.version = TOV_VERSION;
    if (!(a.watchdog_ms > 0.0)) throw std::invalid_argument("--watchdog-ms must be positive");
    o.watchdog = a.watchdog_ms * 1e-3;
    o.realtime = !a.no_realtime;
    if (a.headless && o.workload && o.device == "spacemouse")
      throw std::invalid_argument(
          "--participant --headless with --device spacemouse: nothing can give the NASA-TLX "
          "(drop --headless, or --no-workload)");
    if (a.headless && (o.device == "keyboard" || o.device == "mouse"))
      throw std::invalid_argument("--device " + o.device + " needs the window (drop --headless, or use udp:PORT)");
    LiveSession session(o);
    const BatchSignals signals;  // SIGINT / SIGTERM end the session as quit does
    LiveReport r;
    if (a.headless) {
      std::unique_ptr<LiveDevice> device = makeLiveDevice(o);
      r = session.run(*device);
    } else {
      // The window on this thread (GLFW's rule), the 1 kHz loop on another.
      LiveWindow window(session.model());
      std::unique_ptr<LiveDevice> device = makeLiveDevice(o, &window.input());
      std::atomic<bool> stop{false}, done{false};
      std::exception_ptr failure;
      std::thread loop([&] {
        try {
          r = session.run(*device, &window, &stop);
        } catch (...) {
          failure = std::current_exception();
        }
        done = true;
      });
      while (!done) {
        if (!window.frame()) stop = true;  // the window was closed: end as quit does
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
      }
      loop.join();
      if (failure) std::rethrow_exception(failure);
    }
    std::cout << "live: " << (o.lockstep ? "lockstep: paced by the device, no deadlines" : deadlineLine(r)) << "\n";
    std::cout << "live: " << r.device << "\n";
    if (r.dropped_torque_ticks > 0)
      std::cout << "live: the device renders no torque: the cue's torque was dropped at " << r.dropped_torque_ticks
                << " ticks (peak " << r.dropped_torque_peak << " N m)\n";
    std::cout << "live: " << r.trials << " trials recorded" << (o.record_dir.empty() ? "" : " in " + o.record_dir)
              << "; " << r.done << " of " << r.scheduled << " scheduled trials done\n";
    return kExitOk;
  });
}

}  // namespace

Command addLiveCommand(CLI::App& app) {
  auto args = std::make_shared<LiveArgs>();
  CLI::App* cmd = app.add_subcommand("live", "a person at the master in real time: window, input device, UDP bridge");
  cmd->add_option("scenario", args->options.scenario, "scenario YAML file with a 'haptic' section (or --schedule)");
  cmd->add_option("--participant", args->options.participant,
                  "the participant's ID: record into DIR/ID, ask the NASA-TLX after each trial, pause between trials");
  cmd->add_option("--schedule", args->options.schedule,
                  "a schedule YAML file (trials: a list; balanced: a Latin square per participant)");
  addSetOption(cmd, args->options.sets);
  cmd->add_option("--device", args->options.device, "mouse | keyboard | spacemouse | udp:PORT (a real master)")
      ->capture_default_str();
  cmd->add_option("--condition", args->condition, "guided (the TOV cue) or unguided")->capture_default_str();
  cmd->add_option("--record", args->options.record_dir, "write the trials' records and traces into DIR");
  cmd->add_option("--duration", args->options.duration, "session wall time (s)")->capture_default_str();
  cmd->add_option("--trials", args->options.trials, "without a schedule: the trials of the scenario")
      ->capture_default_str();
  cmd->add_option("--watchdog-ms", args->watchdog_ms, "udp: hold the slave and zero the force after this silence (ms)")
      ->capture_default_str();
  cmd->add_option("--max-approach", args->options.max_approach, "an approach still going after S seconds ends")
      ->capture_default_str();
  cmd->add_option("--ramp-in", args->options.ramp_in, "fade the wrench in over each approach's first S seconds")
      ->capture_default_str();
  cmd->add_flag("--no-workload", args->no_workload, "with --participant: no NASA-TLX and no pause between trials");
  cmd->add_flag("--lockstep", args->options.lockstep,
                "udp: one client datagram per tick, waited for (a simulated device; deterministic)");
  cmd->add_flag("--headless", args->headless, "no window (udp and spacemouse only)");
  cmd->add_flag("--quiet", args->options.quiet, "no per-trial lines on stderr");
  cmd->add_flag("--no-realtime", args->no_realtime, "keep the normal scheduling class (no SCHED_FIFO)");
  return {cmd, [args] { return runLiveCommand(*args); }};
}

}  // namespace tov
