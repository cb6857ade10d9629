// A simulated master handle: a mass-damper in translation and an inertia-damper in rotation,
// pulled by a hand (a stiff spring-damper toward the participant's hand target) and by the
// rendered wrench, inside a box workspace. For tests and for running a session without hardware.
//
//   m dv/dt = -b v + k_h (x_hand - x) + b_h (v_hand - v) + f
//   J dw/dt = -b_r w - k_hr log(R_mh) - b_hr w + tau          (the hand holds R_mh at identity)
//
// Integration: semi-implicit Euler, the damping implicit (so the velocity update is passive for any
// damping and step), then the position from the new velocity. At a workspace wall the handle stops
// there and the velocity component into the wall is removed, so the twist it reports is the
// handle's actual velocity. Frame m throughout (clients/haptic_device.hpp).
#pragma once

#include <string>

#include "clients/haptic_device.hpp"

namespace tov::client {

struct SimulatedDeviceParams {
  double mass = 0.5;               ///< kg, the handle's effective mass
  double damping = 2.0;            ///< N s/m, the device's own damping
  double inertia = 1e-3;           ///< kg m^2, isotropic rotational inertia
  double damping_rotation = 0.01;  ///< N m s/rad
  /// The hand: a spring-damper from the handle to the hand target. 300 N/m and 20 N s/m: a firm
  /// grip that follows a reach within a few mm and damps the handle near critically.
  double hand_stiffness = 300.0;                     ///< N/m
  double hand_damping = 20.0;                        ///< N s/m
  double hand_stiffness_rotation = 1.0;              ///< N m/rad
  double hand_damping_rotation = 0.05;               ///< N m s/rad
  Vec3 workspace_centre = Vec3::Zero();              ///< m, frame m
  Vec3 workspace_half_extent = Vec3::Constant(0.1);  ///< m, along each axis of m
  int force_channels = 3;                            ///< 0 or 3
  int torque_channels = 3;                           ///< 0 or 3: a 3-DoF device (0) ignores the torque
  std::string name = "simulated";
};

class SimulatedDevice final : public HapticDevice {
 public:
  /// Starts at rest at the workspace centre, orientation identity. Throws std::invalid_argument on a
  /// non-positive mass, inertia or half extent, negative damping or stiffness, or channels not 0 or 3.
  explicit SimulatedDevice(const SimulatedDeviceParams& p = {});

  DeviceDescription description() const override;
  void advance(double dt) override;
  void writeWrench(const Vec6& wrench) override;
  void read(HandleState& state) override { state = state_; }

  /// The hand target (m, frame m) and its velocity (m/s): what the participant's hand does.
  void setHand(const Vec3& position, const Vec3& velocity) {
    hand_position_ = position;
    hand_velocity_ = velocity;
  }
  /// Whether the hand holds the handle at all (false: no hand force or torque, a free handle).
  void setHandConnected(bool on) { hand_connected_ = on; }
  /// The buttons the participant holds (LiveButton bits).
  void setButtons(std::uint32_t buttons) { state_.buttons = buttons; }
  /// Puts the handle at `position` (clamped into the workspace) with `twist`, orientation `q`.
  void reset(const Vec3& position, const Quat& q, const Vec6& twist);

  const SimulatedDeviceParams& params() const { return p_; }
  /// J: the handle's kinetic energy (translation and rotation).
  double kineticEnergy() const;

 private:
  void clampToWorkspace();

  SimulatedDeviceParams p_;
  HandleState state_;
  Vec6 wrench_ = Vec6::Zero();
  Vec3 hand_position_ = Vec3::Zero();
  Vec3 hand_velocity_ = Vec3::Zero();
  bool hand_connected_ = true;
};

}  // namespace tov::client
