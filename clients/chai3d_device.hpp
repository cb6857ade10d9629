// A CHAI3D haptic device as a HapticDevice (clients/chai3d_device.cpp, docs/chai3d_devices.md).
// Built only with -DTOV_CHAI3D=ON where CHAI3D is found (TOV_HAVE_CHAI3D); untested here.
#pragma once

#include <memory>

#include "clients/haptic_device.hpp"

namespace tov::client {

/// Opens and calibrates CHAI3D's device `index` (0: the first one found). `R_mc` rotates CHAI3D's
/// device frame c into frame m (identity: the axes coincide, see docs/chai3d_devices.md). Throws
/// std::runtime_error (one line) if there is no such device or it does not open.
std::unique_ptr<HapticDevice> makeChai3dDevice(int index, const Mat3& R_mc);

}  // namespace tov::client
