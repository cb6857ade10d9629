#include "core/haptic_cue.hpp"

namespace tov {

Cue tovCue(const Vec6& grad_o, const Mat3& R_mo, const CueGains& gains, const MasterDeviceParams& device) {
  Vec6 raw;
  raw.head<3>() = -gains.translation * (R_mo * grad_o.head<3>());
  raw.tail<3>() = -gains.rotation * (R_mo * grad_o.tail<3>());
  return saturateCue(raw, device);
}

Cue saturateCue(const Vec6& raw, const MasterDeviceParams& device) {
  Cue cue;
  cue.raw = raw;
  cue.wrench = cue.raw;
  const double f = cue.raw.head<3>().norm(), t = cue.raw.tail<3>().norm();
  // A part the device has no channels for is not saturated: it is dropped where it is rendered
  // (HapticLoop::rendered), and counted there.
  if (device.force_channels > 0 && f > device.max_force) {
    cue.wrench.head<3>() *= device.max_force / f;
    cue.force_saturated = true;
  }
  if (device.torque_channels > 0 && t > device.max_torque) {
    cue.wrench.tail<3>() *= device.max_torque / t;
    cue.torque_saturated = true;
  }
  return cue;
}

}  // namespace tov
