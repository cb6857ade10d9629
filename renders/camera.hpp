// Camera presets for the table-top scene: free cameras orbiting a target point, or a camera that
// the model names.
//
// World frame: the robot base, z up, the object area around x = 0.5 m in front of the robot.
// MuJoCo's free camera looks along (cos(el) cos(az), cos(el) sin(az), sin(el)) from
// `distance` away from `lookat`: azimuth 0 looks along +x, 90 along +y; elevation < 0 looks down.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "core/se3.hpp"

namespace tov {

/// The default target of the presets: the object area on the table, (0.5, 0, 0.2) in the world
/// frame (m). A function, not a global, so that static presets elsewhere are safe to build.
inline Vec3 objectArea() { return Vec3(0.5, 0.0, 0.2); }

/// Where a render looks from: a free camera (lookat / distance / azimuth / elevation), or a
/// camera of the model by name (mjCAMERA_FIXED).
struct CameraPreset {
  enum class Kind { kFree, kFixed };

  Kind kind = Kind::kFree;
  Vec3 lookat = objectArea();    ///< free camera target, world frame (m)
  double distance = 1.8;         ///< free camera distance from `lookat` (m)
  double azimuth_deg = 180.0;    ///< about world z (deg); 0 looks along +x
  double elevation_deg = -25.0;  ///< above the horizon (deg); negative looks down
  std::string camera_name;       ///< the model camera, for kFixed

  /// In front of the robot, past the object, looking back at it (along -x) and down 25 deg.
  static CameraPreset front(const Vec3& lookat = objectArea(), double distance = 1.8);
  /// From the robot's right (-y side), looking along +y and down 15 deg.
  static CameraPreset side(const Vec3& lookat = objectArea(), double distance = 1.8);
  /// Straight down (along -z), +x pointing up in the image and +y to the left.
  static CameraPreset top(const Vec3& lookat = objectArea(), double distance = 1.8);
  /// The model's camera `name` (its pose and fovy come from the MJCF).
  static CameraPreset named(const std::string& name);
};

/// Sets `cam` to `preset` for `model`. Throws RenderError if a named camera does not exist or
/// a free camera's distance is not positive.
void applyCamera(const mjModel* model, const CameraPreset& preset, mjvCamera* cam);

}  // namespace tov
