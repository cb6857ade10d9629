// Where a world point lands in a rendered frame.
#pragma once

#include <array>
#include <optional>

#include <mujoco/mujoco.h>

#include "core/se3.hpp"

namespace tov {

/// Pixel coordinates of world point `p` (m) in a width x height frame rendered by mjr_render
/// from `scn` after mjv_updateScene: (x to the right, y down) from the top-left corner of the
/// frame, in pixels, pixel centres at +0.5. Uses the average of the scene's two GL cameras and
/// MuJoCo's frustum (horizontal extent matched to the frame's aspect ratio); assumes the scene's
/// model-to-room transform is off (the default). nullopt if `p` is not in front of the camera.
std::optional<std::array<double, 2>> projectToPixel(const mjvScene& scn, int width, int height, const Vec3& p);

}  // namespace tov
