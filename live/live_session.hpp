// `tovsim live`: a person at the master in real time (docs/design.md section 7). The haptic loop
// of a scenario's trial runs at its rate (1 kHz) on the wall clock, the slave in MuJoCo, the device
// in the loop (live/live_device.hpp), the cue back to it. Each finished trial leaves the same
// files as a batch of virtual operators (study/haptic_results.hpp): trace_<k>_<condition>.csv,
// execution_<k>_<condition>.csv, jobs/<k>_<condition>.json, trials.csv and summary.json, plus
// live.json (the session: device, ticks, missed deadlines).
//
// A trial (sim/haptic_trial_system.hpp, on the trial loop of sim/trial_loop.hpp with the wall
// clock): reset to the scenario's start; wait for the device (a UDP master's first packet: the
// trial's t = 0); the approach until the person presses close (or execute), or the session's
// duration passes; the grasp is scored; execute runs the post-grasp path (at full speed headless, on
// the wall clock in a window), reset abandons it, quit ends the session; then the next trial.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "live/live_device.hpp"
#include "sim/haptic_trial.hpp"

namespace tov {

struct LiveOptions {
  std::string scenario;
  std::vector<std::string> sets;    ///< --set key=value overrides of the scenario's keys
  std::string device = "keyboard";  ///< mouse | keyboard | spacemouse | udp:PORT
  CueCondition condition = CueCondition::kGuided;
  std::string record_dir;                         ///< empty: record nothing
  double duration = 120.0;                        ///< s of wall time; an approach still going then ends (not executed)
  double watchdog = UdpBridge::kDefaultWatchdog;  ///< s (udp)
  int trials = 1;                                 ///< the session ends after this many recorded trials
  bool quiet = false;
  bool realtime = true;  ///< ask for SCHED_FIFO for the loop's thread (kept normal if refused)
};

/// What the window shows (live/live_window.hpp), published by the loop.
struct LiveHud {
  const char* condition = "";
  double t = 0.0;  ///< s, the trial's loop time
  double H = 0.0;  ///< the cue's TOV at the current grasp
  bool feasible = false;
  double force = 0.0;  ///< N, |f| of the cue
  bool admissible = false;
  const char* phase = "";                             ///< the trial's (hapticPhaseName)
  Vec3 tcp = Vec3::Zero(), cue_force = Vec3::Zero();  ///< world frame (m, N)
  long ticks = 0, missed = 0;
};

/// A view of the session (the GLFW window) fed from the loop's thread.
class LiveView {
 public:
  virtual ~LiveView() = default;
  /// Called about 60 times a second: copy what is needed, quickly (the 1 kHz loop waits).
  virtual void publish(const mjData* d, const LiveHud& hud) = 0;
  /// Buttons pressed in the view since the last call (LiveButton bits).
  virtual std::uint32_t takeButtons() = 0;
};

struct LiveReport {
  long ticks = 0, missed = 0, stalls = 0;  ///< stalls: runs of consecutive missed ticks
  double missed_percent = 0.0, worst_late_ms = 0.0;
  int trials = 0;
  bool realtime = false;  ///< the loop ran in SCHED_FIFO
  std::string device;     ///< the device's report line
};

struct InputState;

/// The device of `options.device` (throws std::invalid_argument for an unknown one, and the
/// device's own one-line error, e.g. a port in use or no spacenavd). The keyboard and the mouse
/// read `input` (the window's; std::invalid_argument without one).
std::unique_ptr<LiveDevice> makeLiveDevice(const LiveOptions& options, const InputState* input = nullptr);

struct ExecutionSetup;

/// A session's scenario, loaded (throws ConfigError for a bad scenario or one without `haptic`).
class LiveSession {
 public:
  explicit LiveSession(const LiveOptions& options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  /// The scene's model (for a view).
  const mjModel* model() const;

  /// Runs the session with `device` (and `view`, if given) until its trials are recorded, quit,
  /// the duration passes, a SIGINT or SIGTERM arrives (study/interrupt.hpp), or `stop` becomes
  /// true (these two as quit: an unfinished approach is not recorded). Throws std::runtime_error
  /// when the device never speaks.
  LiveReport run(LiveDevice& device, LiveView* view = nullptr, const std::atomic<bool>* stop = nullptr);

 private:
  LiveOptions o_;
  std::unique_ptr<ExecutionSetup> ex_;
};

/// LiveSession(options).run(device, view, stop).
LiveReport runLive(const LiveOptions& options, LiveDevice& device, LiveView* view = nullptr,
                   const std::atomic<bool>* stop = nullptr);

/// "ticks N, missed M (P %) in S stalls, worst late L ms, scheduling ...".
std::string deadlineLine(const LiveReport& r);

}  // namespace tov
