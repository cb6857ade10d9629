// The device a client drives: the handle of a haptic master as the live bridge sees it
// (docs/live_protocol.md). A lab implements it for its hardware (clients/chai3d_device.cpp is one);
// clients/simulated_device.hpp is a simulated one for tests and for running without hardware.
//
// Frames: the master base frame m, parallel to the world frame of the scene (z up). The handle
// pose T_mh is the handle frame h in m; its twist (v, w) and the wrench (f, tau) are in m.
// Units: m, m/s, rad/s, N, N m, s.
#pragma once

#include <cstdint>
#include <string>

#include "core/se3.hpp"
#include "live/live_protocol.hpp"

namespace tov::client {

/// The handle's state at one instant.
struct HandleState {
  Vec3 position = Vec3::Zero();         ///< m, p_mh: the handle origin in frame m
  Quat orientation = Quat::Identity();  ///< R_mh as a unit quaternion (w, x, y, z)
  Vec6 twist = Vec6::Zero();            ///< (v m/s, w rad/s) of the handle, frame m
  std::uint32_t buttons = 0;            ///< LiveButton bits, set while held
};

/// What a device can do, for the session's log and for planning motions inside its workspace.
struct DeviceDescription {
  std::string name;
  int force_channels = 3;                            ///< 3: renders f; 0: renders no force (a passive device)
  int torque_channels = 3;                           ///< 3: renders tau; 0: renders no torque (e.g. a 3-DoF device)
  Vec3 workspace_half_extent = Vec3::Constant(0.1);  ///< m: a box about the workspace centre, frame m
  double max_force = 0.0;                            ///< N, continuous; 0 where unknown
  double max_torque = 0.0;                           ///< N m, continuous; 0 where unknown
};

/// A haptic master. The client calls, for each exchange: advance(dt), writeWrench(), read().
/// None of these may allocate or block for long: they run in the 1 kHz loop.
class HapticDevice {
 public:
  virtual ~HapticDevice() = default;

  virtual DeviceDescription description() const = 0;

  /// Moves the device's time on by `dt` seconds: a simulated device integrates its dynamics under
  /// the last wrench written; a real one does nothing (its time is the wall clock).
  virtual void advance(double dt) = 0;

  /// Renders `wrench` = (f N, tau N m), frame m, until the next call. A device without force or
  /// torque channels ignores that part.
  virtual void writeWrench(const Vec6& wrench) = 0;

  /// The handle's current state.
  virtual void read(HandleState& state) = 0;
};

/// Whoever is at the device (a person at a real one: nothing to do; a script at a simulated one):
/// told each WrenchPacket before the device advances, and asked for the workload ratings.
class Participant {
 public:
  virtual ~Participant() = default;

  /// Before the device advances for packet `w`; `handle` is the state last read (the reply to the
  /// previous packet). Must not allocate.
  virtual void onWrench(const WrenchPacket& w, const HandleState& handle) = 0;

  /// The NASA-TLX ratings (0..100, in the order of kTlxScaleNames) of trial `trial`; false if this
  /// participant gives them elsewhere (the client then replies with a MasterPacket).
  virtual bool rate(std::uint32_t trial, double ratings[kTlxScales]) = 0;
};

}  // namespace tov::client
