// One execution trial in MuJoCo (docs/design.md section 5): from above the chosen grasp, approach
// under resolved-rate control, close the gripper on the object with real contacts, then execute
// the object path T_ro(s(t)) with that grasp (IK joint trajectory tracked by the arm under a
// minimum-jerk timing law) and measure what the robot really did.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/object_path.hpp"
#include "core/schema.hpp"
#include "core/tov.hpp"
#include "sim/scene.hpp"
#include "sim/slave_controller.hpp"
#include "sim/trial_profile.hpp"

namespace tov {

struct ExecutionConfig {
  double approach_height = 0.08;             ///< m: the trial starts this far back along the approach axis
  double approach_speed = 0.05;              ///< m/s
  double close_time = 0.5;                   ///< s: gripper closing and settling before the path starts
  double duration = 4.0;                     ///< s: post-grasp path duration (minimum-jerk timing law)
  double hold_time = 0.3;                    ///< s: after the path, before the arrival check
  double arrival_position_tolerance = 0.01;  ///< m
  double arrival_angle_tolerance_deg = 5.0;
  double limit_margin_deg = 0.5;  ///< a joint this close to a limit counts as a limit hit
  int trace_every = 5;            ///< control ticks between trace rows (0: no trace): 20 ms at 4 ms
  /// Start from the state already in mjData (the gripper at the grasp, fingers open: after a
  /// haptic approach) instead of resetting to the pre-grasp pose and approaching. Not a scenario
  /// key: the haptic trial sets it.
  bool start_from_current_state = false;
  /// Diagonal of W of the measured torque effort (1/(N m)^2), one per joint in chain order; empty:
  /// 1 for every joint. Not a scenario key: the scenario's effort.weights (loadScenario copies them
  /// here).
  std::vector<double> effort_weights;

  /// Keys of a scenario's `execution` section (limit_margin_deg is not one).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(duration), unit("s").range(0.1, 600.0).doc("the time the post-grasp path takes"));
    a->Visit(TOV_NVP(approach_height),
             unit("m").range(0.0, 0.5).doc("the pre-grasp height above the grasp along -z_g"));
    a->Visit(TOV_NVP(approach_speed), unit("m/s").range(1e-3, 1.0).doc("the approach's speed along z_g"));
    a->Visit(TOV_NVP(close_time), unit("s").range(0.0, 10.0).doc("the time the gripper takes to close"));
    a->Visit(TOV_NVP(hold_time), unit("s").range(0.0, 10.0).doc("the time the grip settles before the object moves"));
    a->Visit(TOV_NVP(arrival_position_tolerance),
             unit("m").range(0.0, 1.0).doc("the object's final position error that counts as arrived"));
    a->Visit(TOV_NVP(arrival_angle_tolerance_deg),
             unit("deg").range(0.0, 180.0).doc("the object's final angle error that counts as arrived"));
    a->Visit(TOV_NVP(trace_every),
             unit("control ticks").range(0, 100000).doc("control ticks between trace rows (0: no trace)"));
  }
};

/// One row of a trial's time trace.
struct TraceRow {
  double t = 0.0;  ///< s since the trial started
  int phase = 0;   ///< 0 approach, 1 close, 2 path, 3 hold
  double s = 0.0;  ///< path parameter
  VecQ q, qd;      ///< arm joints (rad, rad/s)
  Pose7 tcp{}, tcp_target{}, object{};
  double tcp_error = 0.0;  ///< m
  double slip_position = 0.0, slip_angle_deg = 0.0;
  bool both_pads_in_contact = false;
};

struct ExecutionResult {
  /// Refused before any motion: the core found the grasp's path infeasible.
  bool refused = false;
  std::string reason;                       ///< why refused / why it failed, "ok" otherwise
  bool grasped = false;                     ///< both pads on the object after closing
  bool arrived = false;                     ///< object at the path's end pose within tolerance
  double predicted_mean_joint_speed = 0.0;  ///< rad/s: core's joint-velocity integral / duration
  double predicted_H = 0.0;
  double mean_joint_speed = 0.0;      ///< rad/s over the path phase, from MuJoCo's qvel
  double joint_speed_integral = 0.0;  ///< rad
  double peak_joint_speed = 0.0;      ///< rad/s (largest |qd_i|)
  double max_tcp_error = 0.0;         ///< m, actual TCP vs planned during the path
  double mean_tcp_error = 0.0;        ///< m
  double max_slip_position = 0.0;     ///< m, object relative to the gripper since the path began
  double max_slip_angle_deg = 0.0;
  double final_position_error = 0.0;  ///< m, object vs T_ro(1)
  double final_angle_error_deg = 0.0;
  int joint_limit_events = 0;
  int contact_loss_events = 0;
  double sim_time = 0.0;  ///< s of simulated time
  /// Measured torque effort over the path phase: sum over its ticks of qfrc_actuator^T W
  /// qfrc_actuator dt on the arm's joints (s with W in 1/(N m)^2; N^2 m^2 s with unit weights).
  double effort_measured = 0.0;
};

/// Called at every control tick with the state at simulated time t (s) and the planned object
/// path and gripper poses (e.g. to render video frames at a fixed rate on simulated time).
using StepObserver = std::function<void(const mjData* d, double t)>;

/// Runs one trial. `seed_q` seeds the IK at s = 0 (selects the branch); `tov_model` is the core's
/// model of the same path (used to refuse an infeasible grasp before motion and to predict the
/// joint speed). The scene's object is first placed at T_ro(0). Trace rows are appended to
/// `trace` if given. `evaluated`, if given, is the caller's evaluation of T_og with `tov_model`
/// from `seed_q` (not computed again). `profile`, if given, receives the per-phase wall times.
ExecutionResult runExecution(const Scene& scene, mjData* d, const ObjectPath& path, const TovModel& tov_model,
                             const Pose& T_og, const VecQ& seed_q, const ExecutionConfig& config,
                             const SlaveControllerConfig& controller_config, std::vector<TraceRow>* trace,
                             const StepObserver& observer = nullptr, const TovData* evaluated = nullptr,
                             TrialProfile* profile = nullptr);

}  // namespace tov
