// The torque-level effort of a grasp (docs/design.md section 2, "Torque effort"): the joint torques
// the arm needs to carry the object along its path with the execution's timing,
//   E = integral over t in [0, T] of tau(t)^T W tau(t) dt,
// with the arm's joint path q(s) and dq/ds of core/joint_path.hpp (followJointPath: the TOV's
// continuation and resolution, J^-1 u or, for a 7-joint arm, J^+ u + N k(q), docs/design.md 5),
// qd = dq/ds s_dot, qdd = dq/ds s_ddot + d(dq/ds)/ds s_dot^2 (the s-derivative by three-point
// differences on the time grid's s values), and tau the chain's inverse dynamics
// (core/inverse_dynamics.hpp: MuJoCo's mj_inverse of the arm model, fingers at rest and no
// constraints, with the object's mass and inertia rigidly on the last link at the grasp).
//
// Its exact gradient dE/dx chains lambda_k = 2 w_k W tau_k through the inverse dynamics'
// vector-Jacobian product and the joint path's sensitivity dq/dx, d(dq/ds)/dx
// (core/joint_path_sensitivity.hpp); the object's own displacement with the grasp enters through
// the payload's.
//
// Model/Data split in the manner of Pinocchio: EffortModel is const (the arm's dynamics, the time
// grid, the joint path's samples, the carried object), EffortData the preallocated workspace and
// the outputs; they extend JointPathModel and JointPathData. Nothing here allocates.
#pragma once

#include <array>
#include <vector>

#include "core/chain.hpp"
#include "core/inverse_dynamics.hpp"
#include "core/joint_path.hpp"
#include "core/joint_path_sensitivity.hpp"
#include "core/object_path.hpp"
#include "core/schema.hpp"
#include "core/timing_law.hpp"
#include "sim/mujoco_model.hpp"

namespace tov {

struct EffortOptions {
  /// Path duration T (s); 0: the execution's (ExecutionConfig::duration).
  double duration = 0.0;
  /// Time steps over [0, T] (steps + 1 grid points, trapezoid rule in time).
  int steps = 200;
  /// Time steps of the haptic cue's effort (a cue objective naming the effort): 50 steps give
  /// dE/dx within 2 % of 200 on exp2_T2's intuitive grasp, at a quarter of the cost.
  int cue_steps = 50;
  /// Diagonal of W, one per joint in chain order (1/(N m)^2); empty: 1 for every joint. A count
  /// other than the chain's is refused (makeEffortModel; scenarios at load).
  std::vector<double> weights;
  /// Gravity on (the model's) or off (a gravity-free effort: inertial and damping torques only).
  bool gravity = true;
  /// 7-joint arms: kappa (rad^2 per unit s) of the joint path's null-space term. Not a scenario
  /// key: loadScenario copies tov.null_space_gain here (the TOV's resolution).
  double null_space_gain = 0.0;

  /// The keys of a scenario's `effort` section.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(duration),
             unit("s").range(0.0, 600.0).doc("the path's duration T for the torque effort (0: the execution's)"));
    a->Visit(TOV_NVP(steps), unit("steps").range(2, 100000).doc("time steps of the effort's quadrature over [0, T]"));
    a->Visit(TOV_NVP(cue_steps),
             unit("steps").range(2, 100000).doc("time steps of the effort when it is a cue objective"));
    a->Visit(TOV_NVP(weights),
             unit("1/(N m)^2").range(0.0, 1e6).doc("the diagonal of W, one per joint (default: all 1)"));
    a->Visit(TOV_NVP(gravity), KeySpec().doc("whether the effort includes gravity"));
  }
};

/// The carried object's rigid-body inertia in its own (object) frame, as MuJoCo states a body's:
/// mass, centre of mass, principal axes (iquat) and principal moments about the centre of mass.
struct CarriedObject {
  double mass = 0.0;        ///< kg
  Vec3 com = Vec3::Zero();  ///< m, object frame
  Mat3 R_principal = Mat3::Identity();
  Vec3 inertia = Vec3::Zero();  ///< kg m^2
};

/// The inertial of body `body` of a MuJoCo model (e.g. the scene's object body).
CarriedObject carriedObjectOfBody(const mjModel* m, int body);

/// The object's inertia in a body frame where the object frame sits at T_body_obj.
RigidInertia carriedInertia(const CarriedObject& object, const Pose& T_body_obj);

/// Everything about the effort that does not depend on the grasp. The joint path's samples are the
/// grid's s(t_k) and T_ro(s(t_k)), V_o(s(t_k)); its continuation the default IK on the spatial task
/// with neither joint limits nor branch detection (the effort of whatever path the IK follows) and
/// options.null_space_gain.
struct EffortModel : JointPathModel {
  EffortOptions options;
  double duration = 0.0;  ///< s (resolved)
  CarriedObject object;
  std::vector<double> t;             ///< time grid, t[0] = 0, t[steps] = T
  std::vector<double> weight;        ///< trapezoid weights in time (s), summing to T
  std::vector<TimingSample> timing;  ///< minimum-jerk s(t) at the grid
  /// The three-point s-derivative of dq/ds at grid point k: d(dq/ds)/ds s_dot^2 =
  /// c (h1^2 dq/ds_{k+1} - h2^2 dq/ds_{k-1} + (h2^2 - h1^2) dq/ds_k), h1 and h2 the s steps before
  /// and after; `used` false at the ends and where s does not advance.
  struct Stencil {
    bool used = false;
    double c = 0.0, h1 = 0.0, h2 = 0.0;
  };
  std::vector<Stencil> stencil;
  ChainDynamics dynamics;  ///< the arm's links, joints and (options.gravity) gravity, for dE/dx
};

/// Builds the model: the chain's dynamics from `arm` (the model the chain was extracted from:
/// chainDynamicsFromMjcf), the path sampled at the minimum-jerk times. `duration` is
/// options.duration if positive, else `execution_duration`. Throws ModelError for joint names the
/// model lacks, std::invalid_argument for bad options.
EffortModel makeEffortModel(const mjModel* arm, const Chain& chain, const ObjectPath& path, const CarriedObject& object,
                            const EffortOptions& options, double execution_duration);

/// Workspace and results of one evaluation; the joint path's part holds q and dq/ds per grid point.
struct EffortData : JointPathData {
  EffortData(const Chain& chain, const EffortModel& model);

  // ---- results ----
  /// `feasible` false: the joint path failed at grid point `failed_step` (or E is not finite,
  /// failed_step the last point); E and grad zero.
  int failed_step = -1;
  double E = 0.0;            ///< integral of tau^T W tau dt (s, with W in 1/(N m)^2)
  Vec6 grad = Vec6::Zero();  ///< dE/dx, x = (dt, dtheta) object frame (s per m, s per rad)
  bool grad_valid = false;   ///< the gradient of this grasp was computed
  double peak_torque = 0.0;  ///< N m, largest |tau_i| over the grid

  // ---- per grid point (size steps + 1) ----
  std::vector<VecQ> qd, qdd, tau;

  // ---- workspace ----
  /// Per grid point, E's derivatives in q_k, qd_k and qdd_k (the gradient's first sweep).
  std::vector<VecQ> dE_dq, dE_dqd, dE_dqdd;
  JointPathSensitivity sensitivity;  ///< the joint path's dq/dx and d(dq/ds)/dx, for dE/dx
  DynamicsData dynamics;             ///< the inverse dynamics' derivatives at one grid point
};

/// E for grasp T_og (gripper pose in the object frame); q_start seeds the IK at s = 0 (as for
/// evaluateTov). Returns `data.feasible`. Allocates nothing.
bool evaluateEffort(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                    const VecQ& q_start);

/// E and its exact gradient dE/dx into data.E and data.grad (see the top of this file); `data`
/// ends with the evaluation at T_og. Returns `data.feasible && data.grad_valid`. Allocates nothing.
bool evaluateEffortGradient(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                            const VecQ& q_start);

/// dE/dx by central differences of step `step` (m, rad) through evaluateEffort on the grasps
/// perturbGrasp(T_og, +-step e_i), into `grad` (the check of the exact gradient). `data` ends with
/// the evaluation at T_og. Returns false if a perturbed grasp or T_og is infeasible. Allocates
/// nothing.
bool effortFiniteDifferenceGradient(const Chain& chain, const EffortModel& model, EffortData& data, const Pose& T_og,
                                    const VecQ& q_start, double step, Vec6& grad);

}  // namespace tov
