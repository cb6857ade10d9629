// The master haptic device (paper eq. 17): M xdd + C xd = tau + tau_h, 6-DoF, gravity
// pre-compensated, with the controller's damping tau = -B_m xd + f (eq. 19) integrated
// implicitly so that the discrete system stays passive for any damping and time step.
//
// State: handle pose T_mh (handle in the master base frame m, parallel to the world frame) and
// twist (v, w) in frame m. Forces are wrenches (force N, torque N m) in frame m.
#pragma once

#include "core/schema.hpp"
#include "core/se3.hpp"

namespace tov {

/// Lambda of eq. (18): slave TCP twist (world frame) = diag(scale_translation I, scale_rotation I)
/// times the master handle twist (master frame, parallel to the world frame).
struct Coupling {
  double scale_translation = 1.0;
  double scale_rotation = 1.0;
  Vec6 slaveTwist(const Vec6& master_twist) const {
    Vec6 V;
    V.head<3>() = scale_translation * master_twist.head<3>();
    V.tail<3>() = scale_rotation * master_twist.tail<3>();
    return V;
  }

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("translation", scale_translation,
             KeySpec().range(1e-3, 100.0).doc("Lambda_t: slave TCP velocity per master handle velocity"));
    a->Visit("rotation", scale_rotation,
             KeySpec().range(1e-3, 100.0).doc("Lambda_r: slave angular velocity per master angular velocity"));
  }
};

struct MasterDeviceParams {
  /// Effective handle mass (kg) and rotational inertia (kg m^2), isotropic: with a constant,
  /// isotropic inertia the Coriolis term C vanishes.
  double mass = 1.0;
  double inertia = 0.004;
  /// Controller damping B_m of eq. (19): translational (N s/m) and rotational (N m s/rad).
  double damping_translation = 8.0;
  double damping_rotation = 0.05;
  /// Workspace: a box of half-extents (m) around the base pose, and a rotation range (rad).
  Vec3 workspace_half_extent{0.2, 0.2, 0.2};
  double workspace_angle = 1.0;
  /// Continuous force (N) and torque (N m) the device can render: cue saturation.
  double max_force = 10.0;
  double max_torque = 1.0;
  /// The wrench channels the device renders: 3 (all three axes) or 0 (none). A 3-DoF device (a
  /// Touch, a Falcon) has torque_channels 0: the cue's torque is dropped (and counted) before it is
  /// sent or simulated.
  int force_channels = 3;
  int torque_channels = 3;
  /// The workspace scale: the slave's twist per handle twist (eq. 18). The device's, since it maps
  /// that device's workspace onto the slave's; a scenario's haptic.coupling overrides it.
  Coupling coupling;

  /// A device file (scenarios/devices/) describes one device completely: every key is required.
  /// The initializers serve code that builds a device without a file.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(mass), unit("kg").range(1e-3, 100.0).required().doc("the handle's effective mass"));
    a->Visit(TOV_NVP(inertia),
             unit("kg m^2").range(1e-6, 10.0).required().doc("the handle's rotational inertia (isotropic)"));
    a->Visit(TOV_NVP(damping_translation),
             unit("N s/m").range(0.0, 1e4).required().doc("the device controller's damping"));
    a->Visit(TOV_NVP(damping_rotation),
             unit("N m s/rad").range(0.0, 1e3).required().doc("the device controller's rotational damping"));
    a->Visit(TOV_NVP(workspace_half_extent),
             unit("m").positive().required().doc("half the workspace along each axis (a box about the centre)"));
    a->Visit("workspace_angle_deg", workspace_angle,
             KeySpec()
                 .degrees()
                 .range(1.0, 180.0)
                 .required()
                 .doc("the largest handle rotation from its centre orientation"));
    a->Visit(TOV_NVP(max_force),
             unit("N").range(0.0, 1e3).required().doc("the continuous force the device can render"));
    a->Visit(TOV_NVP(max_torque),
             unit("N m").range(0.0, 1e2).required().doc("the continuous torque the device can render"));
    a->Visit(TOV_NVP(force_channels), KeySpec().range(0, 3).required().doc("force axes rendered: 3 or 0"));
    a->Visit(TOV_NVP(torque_channels),
             KeySpec().range(0, 3).required().doc("torque axes rendered: 3, or 0 for a 3-DoF device"));
    a->Require(force_channels == 0 || force_channels == 3, "force_channels", "must be 0 or 3");
    a->Require(torque_channels == 0 || torque_channels == 3, "torque_channels", "must be 0 or 3");
    a->Visit(TOV_NVP(coupling), KeySpec().required().doc("the workspace scale (eq. 18) on this device"));
  }
};

struct MasterDeviceState {
  Pose T_mh = Pose::Identity();  ///< handle pose in the master frame
  Vec6 twist = Vec6::Zero();     ///< (v m/s, w rad/s), master frame
  /// A real master has fallen silent (its watchdog): the slave is held, nothing is rendered, and
  /// the cue fades in again once it speaks.
  bool silent = false;
};

/// Energy bookkeeping of the device, for passivity checks.
struct MasterEnergy {
  double kinetic = 0.0;        ///< J, 1/2 v^T M v after the step
  double external_work = 0.0;  ///< J, accumulated work of the applied wrench (cue + hand)
  double dissipated = 0.0;     ///< J, accumulated damping and integration dissipation
};

/// One step of dt seconds under the applied wrench `wrench` (cue f plus hand tau_h, frame m):
/// M (v1 - v0) = dt (wrench - B v1), then T_mh advances by v1 and exp(dt w1). The workspace
/// limits stop the motion at the boundary (the velocity component into it is removed).
/// Allocates nothing.
void stepMasterDevice(const MasterDeviceParams& params, double dt, const Vec6& wrench, MasterDeviceState& state,
                      MasterEnergy* energy = nullptr);

}  // namespace tov
