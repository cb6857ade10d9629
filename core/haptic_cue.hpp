// The TOV force cue (eq. 19); the coupling of eq. (18) is the device's (core/master_device.hpp).
#pragma once

#include "core/master_device.hpp"
#include "core/schema.hpp"
#include "core/se3.hpp"

namespace tov {

struct CueGains {
  double translation = 0.02;  ///< K_m for the force: N per (unit of H per m)
  double rotation = 0.002;    ///< K_m for the torque: N m per (unit of H per rad)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(translation), unit("N per (H per m)").range(0.0, 1e3).doc("K_m for the cue's force"));
    a->Visit(TOV_NVP(rotation), unit("N m per (H per rad)").range(0.0, 1e3).doc("K_m for the cue's torque"));
  }
};

struct Cue {
  Vec6 wrench = Vec6::Zero();  ///< (force N, torque N m) in the master frame, after saturation
  Vec6 raw = Vec6::Zero();     ///< before saturation
  bool force_saturated = false;
  bool torque_saturated = false;
};

/// f = -K_m Q dH/dx: the gradient (object frame, per m and per rad, docs/design.md section 3) rotated
/// into the master frame by R_mo (= R_ro: the master frame is parallel to the world frame), scaled
/// by the gains, and each part scaled down to the device's limits keeping its direction.
Cue tovCue(const Vec6& grad_o, const Mat3& R_mo, const CueGains& gains, const MasterDeviceParams& device);

/// The cue of a raw wrench (N, N m; master frame): each part scaled down to the device's limits
/// keeping its direction.
Cue saturateCue(const Vec6& raw, const MasterDeviceParams& device);

}  // namespace tov
