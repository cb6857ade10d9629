// `tovsim live`: a person at the master in real time (docs/design.md section 7; running a study:
// docs/study_protocol.md). The haptic loop of each trial runs at its scenario's rate (1 kHz) on the
// wall clock (or, in lockstep, at the pace of a simulated device's answers), the slave in MuJoCo,
// the device in the loop (live/live_device.hpp), the cue back to it.
//
// A session runs a schedule (study/study_schedule.hpp) trial by trial: a given one, or N trials of
// one scenario and condition. Each trial: reset to its scenario's start; wait for the device (a UDP
// master's first packet: the trial's t = 0); the approach until the person presses close (or
// execute), or the session's duration passes; the grasp is scored; execute runs the post-grasp
// path (at full speed headless, on the wall clock in a window), reset abandons it, quit ends the
// session. Then, in a participant's session, the NASA-TLX ratings of the trial (from the window
// or the device) and a pause until the person asks for the next trial.
//
// With --record every trial goes into a participant folder (study/participant_folder.hpp) the
// moment it ends, never over another's: a later session into it resumes at its first trial not done.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include "core/workload.hpp"
#include "live/live_device.hpp"
#include "sim/haptic_trial.hpp"
#include "study/study_schedule.hpp"

namespace tov {

struct LiveOptions {
  std::string scenario;             ///< without a schedule: the one scenario
  std::string schedule;             ///< a schedule file (study/study_schedule.hpp); empty: `trials` of `scenario`
  std::string participant;          ///< the participant's ID (empty: none; the folder is record_dir itself)
  std::vector<std::string> sets;    ///< --set key=value overrides of every scenario's keys
  std::string device = "keyboard";  ///< mouse | keyboard | spacemouse | udp:PORT
  CueCondition condition = CueCondition::kGuided;  ///< without a schedule
  std::string record_dir;       ///< empty: record nothing; else the participant's folder is record_dir/participant
  double duration = 120.0;      ///< s of wall time; an approach still going then ends (not executed)
  double max_approach = 120.0;  ///< s: an approach still going then ends (not closed)
  double watchdog = UdpBridge::kDefaultWatchdog;  ///< s (udp)
  int trials = 1;                                 ///< without a schedule: its length
  /// Ask for the NASA-TLX ratings after each trial and pause before the next (a participant's
  /// session: on by default with a participant).
  bool workload = false;
  double ramp_in = 0.5;   ///< s: the rendered wrench fades in over each approach's first ramp_in s
  bool lockstep = false;  ///< udp: one client datagram per tick, waited for (a simulated device)
  std::string version;    ///< tovsim's, for the records
  bool quiet = false;
  bool realtime = true;  ///< ask for SCHED_FIFO for the loop's thread (kept normal if refused)
};

/// What the window shows besides the trial: nothing else, the pause before trial `trial`, or the
/// NASA-TLX form of trial `trial`.
enum class LiveScreen { kTrial, kPause, kWorkload, kDone };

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
  bool clutched = false;
  LiveScreen screen = LiveScreen::kTrial;
  int trial = 0, trials = 0;  ///< the schedule index shown (running, rated or next) and the schedule's length
  char next[160] = "";        ///< the pause: what trial `trial` is (scenario, condition, practice)
};

/// A view of the session (the GLFW window) fed from the loop's thread.
class LiveView {
 public:
  virtual ~LiveView() = default;
  /// Called about 60 times a second: copy what is needed, quickly (the 1 kHz loop waits).
  virtual void publish(const mjData* d, const LiveHud& hud) = 0;
  /// Buttons pressed in the view since the last call (LiveButton bits).
  virtual std::uint32_t takeButtons() = 0;
  /// The NASA-TLX ratings entered for the trial the workload screen shows, once (then false).
  virtual bool takeWorkload(Workload& /*w*/) { return false; }
};

struct LiveReport {
  long ticks = 0, missed = 0, stalls = 0;  ///< stalls: runs of consecutive missed ticks
  double missed_percent = 0.0, worst_late_ms = 0.0;
  int trials = 0;                    ///< recorded in this session
  int done = 0;                      ///< of the schedule, done in all sessions
  int scheduled = 0;                 ///< the schedule's length
  bool realtime = false;             ///< the loop ran in SCHED_FIFO
  std::string device;                ///< the device's report line
  long dropped_torque_ticks = 0;     ///< ticks whose cue torque the device could not render
  double dropped_torque_peak = 0.0;  ///< N m
};

struct InputState;

/// The device of `options.device` (throws std::invalid_argument for an unknown one, and the
/// device's own one-line error, e.g. a port in use or no spacenavd). The keyboard and the mouse
/// read `input` (the window's; std::invalid_argument without one).
std::unique_ptr<LiveDevice> makeLiveDevice(const LiveOptions& options, const InputState* input = nullptr);

/// A session's schedule and scenarios, loaded (throws ConfigError for a bad schedule or scenario,
/// one without `haptic`, or scenarios of different scenes).
class LiveSession {
 public:
  explicit LiveSession(const LiveOptions& options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  /// The scene's model (for a view): every scenario of the schedule has the same scene.
  const mjModel* model() const;

  /// Runs the session with `device` (and `view`, if given) from the first trial not done until the
  /// schedule is done, quit, the duration passes, a SIGINT or SIGTERM arrives
  /// (study/interrupt.hpp), or `stop` becomes true (these two as quit: an unfinished approach is
  /// not recorded). Throws std::runtime_error when the device never speaks, ConfigError when the
  /// record folder holds another study.
  LiveReport run(LiveDevice& device, LiveView* view = nullptr, const std::atomic<bool>* stop = nullptr);

 private:
  struct Scenario;  // a scenario of the schedule, loaded
  LiveOptions o_;
  StudySchedule schedule_;
  std::vector<std::unique_ptr<Scenario>> scenarios_;  // in order of first appearance
  std::vector<int> scenario_of_;                      // trial -> scenarios_ index

  nlohmann::json studyJson() const;
};

/// LiveSession(options).run(device, view, stop).
LiveReport runLive(const LiveOptions& options, LiveDevice& device, LiveView* view = nullptr,
                   const std::atomic<bool>* stop = nullptr);

/// "ticks N, missed M (P %) in S stalls, worst late L ms, scheduling ...".
std::string deadlineLine(const LiveReport& r);

}  // namespace tov
