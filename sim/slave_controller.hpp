// The slave arm's controller: resolved-rate motion from a commanded TCP twist, or tracking of a
// joint trajectory, both turned into joint torques by computed-torque control with gravity
// compensation (MuJoCo's own mass matrix and bias forces), written to the arm's motors.
//
// Call order each control tick (MuJoCo's control pattern): mj_step1, command*, applyControl,
// mj_step2.
#pragma once

#include <array>
#include <vector>

#include "core/chain.hpp"
#include "core/schema.hpp"
#include "sim/scene.hpp"

namespace tov {

struct SlaveControllerConfig {
  /// Computed-torque gains on the joint error (1/s^2 and 1/s): a critically damped 50 rad/s loop.
  double kp = 2500.0;
  double kd = 100.0;
  /// Damped least squares near singularities: q_dot = J^T (J J^T + lambda^2 I)^-1 V, lambda in
  /// the Jacobian's mixed units; negligible where sigma_min(J) >> lambda.
  double damping = 0.01;
  /// Joint speed limits (rad/s), one per joint in chain order (the default: the Viper's six):
  /// commanded joint velocities are scaled down together. The controller throws
  /// std::invalid_argument if the count is not the chain's; scenarios are checked at load.
  std::vector<double> max_joint_speed{3.0, 3.0, 3.0, 5.0, 5.0, 7.0};
  /// 7-joint chains only: kappa (rad^2/s) of the redundant resolution's null-space term
  /// N k(q), k = jointCenteringTerm (nullSpaceMotion, core/joint_path.hpp), added to the resolved
  /// rate. Not a scenario key: loadScenario copies tov.null_space_gain here (the TOV's kappa, per
  /// second).
  double null_space_gain = 0.0;
  /// Gripper closing force per finger (N).
  double grip_force = 20.0;

  /// Keys of a scenario's `execution` section (next to ExecutionConfig's).
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(kp), unit("1/s^2").range(0.0, 1e6).doc("computed-torque stiffness on the joint error"));
    a->Visit(TOV_NVP(kd), unit("1/s").range(0.0, 1e5).doc("computed-torque damping on the joint velocity error"));
    a->Visit(TOV_NVP(damping), KeySpec().range(0.0, 1.0).doc("the damped least squares' lambda near singularities"));
    a->Visit(TOV_NVP(grip_force), unit("N").range(0.0, 40.0).doc("the gripper's closing force per finger"));
    a->Visit(TOV_NVP(max_joint_speed),
             unit("rad/s").positive().doc("joint speed limits, one per joint; all scale down together"));
  }
};

class SlaveController {
 public:
  SlaveController(const Scene& scene, const SlaveControllerConfig& config);

  /// Sets the reference to the arm's current configuration, at rest.
  void reset(const mjData* d);

  /// Resolved rate: moves the reference by the TCP twist V_w = (v, w) in the world frame (v of the
  /// TCP point, m/s; w rad/s) over dt seconds: q_dot = J^T (J J^T + lambda^2 I)^-1 V_tcp, plus for a
  /// 7-joint chain (the redundant resolution) its null-space term N k(q_ref) (gain
  /// null_space_gain). Returns false if a joint speed or position limit cut the motion.
  bool commandTwist(const Vec6& V_w, double dt);

  /// A haptic tick's share of the resolved rate: adds the TCP displacement V_w dt (world frame,
  /// as commandTwist) to the one pending until resolveTwist. The command matters only at a
  /// physics step, so the loop resolves once per step, not at every tick.
  void accumulateTwist(const Vec6& V_w, double dt) {
    pending_displacement_ += dt * V_w;
    pending_time_ += dt;
  }
  /// commandTwist of the pending displacement's mean twist over its time; nothing if none is
  /// pending. Returns commandTwist's result (true if none is pending).
  bool resolveTwist();

  /// Joint-space reference (rad, rad/s, rad/s^2), e.g. a post-grasp trajectory.
  void commandJoints(const VecQ& q, const VecQ& qd, const VecQ& qdd);

  /// Gripper: +1 closes with grip_force, -1 opens, 0 relaxes.
  void setGripper(int direction) { gripper_ = direction; }

  /// Writes the arm torques and finger forces into d->ctrl. Needs the position and velocity
  /// stages of d (mj_step1 or mj_forward) computed.
  void applyControl(const mjModel* m, mjData* d);

  const VecQ& referenceQ() const { return q_ref_; }

 private:
  const Scene& scene_;
  SlaveControllerConfig config_;
  bool redundant_;  ///< the chain's resolution on the spatial task (jointResolution)
  ChainData chain_data_;
  VecQ q_ref_, qd_ref_, qdd_ref_, nk_;
  int gripper_ = 0;
  Vec6 pending_displacement_ = Vec6::Zero();  ///< of accumulateTwist (m, rad; world frame)
  double pending_time_ = 0.0;                 ///< s
  std::vector<mjtNum> acc_, tau_;
};

}  // namespace tov
