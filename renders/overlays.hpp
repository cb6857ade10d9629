// Decorative geoms drawn over a MuJoCo scene: paths, ellipsoids, arrows, frames.
//
// Call these after mjv_updateScene and before mjr_render (Renderer's overlay callback does).
// They append mjCAT_DECOR geoms to mjvScene::geoms; geoms that do not fit (scn->ngeom reached
// scn->maxgeom) are dropped, never written out of bounds. Each function returns the number of
// geoms it added. Points are in the world frame, lengths in metres. Non-finite input adds
// nothing. Nothing allocates.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/se3.hpp"

namespace tov {

/// Colour and opacity, each in [0, 1].
using Rgba = std::array<float, 4>;

inline constexpr Rgba kOverlayRed{0.9f, 0.05f, 0.05f, 1.0f};
inline constexpr Rgba kOverlayGreen{0.1f, 0.8f, 0.1f, 1.0f};
inline constexpr Rgba kOverlayBlue{0.1f, 0.25f, 0.95f, 1.0f};
inline constexpr Rgba kOverlayOrange{1.0f, 0.55f, 0.0f, 1.0f};
inline constexpr Rgba kOverlayEllipsoid{0.2f, 0.6f, 1.0f, 0.35f};

/// Emission of every overlay geom: enough to keep its colour recognisable in shade.
inline constexpr float kOverlayEmission = 0.3f;

/// Dotted polyline (paper Fig. 6's dotted red line): spheres of `radius` every `spacing` of arc
/// length along the polyline through `points[0..count)`, from the first point on.
int addDottedPolyline(mjvScene* scn, const Vec3* points, std::size_t count, double spacing = 0.02,
                      double radius = 0.004, const Rgba& rgba = kOverlayRed);
inline int addDottedPolyline(mjvScene* scn, const std::vector<Vec3>& points, double spacing = 0.02,
                             double radius = 0.004, const Rgba& rgba = kOverlayRed) {
  return addDottedPolyline(scn, points.data(), points.size(), spacing, radius, rgba);
}

/// Solid polyline (the planned gripper path): one capsule of `radius` per segment.
/// Zero-length segments are skipped.
int addPolyline(mjvScene* scn, const Vec3* points, std::size_t count, double radius = 0.003,
                const Rgba& rgba = kOverlayBlue);
inline int addPolyline(mjvScene* scn, const std::vector<Vec3>& points, double radius = 0.003,
                       const Rgba& rgba = kOverlayBlue) {
  return addPolyline(scn, points.data(), points.size(), radius, rgba);
}

/// Solid polyline as GL lines `width_px` pixels wide (lit like MuJoCo's other line geoms): much
/// cheaper than capsules with llvmpipe (about 0.15 ms per capsule at 640x480), but its width
/// does not shrink with distance. Zero-length segments are skipped.
int addLineStrip(mjvScene* scn, const Vec3* points, std::size_t count, double width_px = 2.0,
                 const Rgba& rgba = kOverlayBlue);
inline int addLineStrip(mjvScene* scn, const std::vector<Vec3>& points, double width_px = 2.0,
                        const Rgba& rgba = kOverlayBlue) {
  return addLineStrip(scn, points.data(), points.size(), width_px, rgba);
}

/// Ellipsoid centred at `centre` whose principal axes are the columns of the rotation `R`
/// (world frame) with semi-axes `semi_axes` (m; each clamped to >= 1e-5 so that a flat
/// manipulability ellipsoid still draws).
int addEllipsoid(mjvScene* scn, const Vec3& centre, const Mat3& R, const Vec3& semi_axes,
                 const Rgba& rgba = kOverlayEllipsoid);

/// Arrow from `from` to `from + scale * vector` (scale in m per unit of `vector`, e.g. m/N for a
/// force cue), shaft radius `width`. A zero-length arrow adds nothing.
int addArrow(mjvScene* scn, const Vec3& from, const Vec3& vector, double scale = 1.0, double width = 0.006,
             const Rgba& rgba = kOverlayOrange);

/// Frame triad at `pose` (world frame): arrows of `length` along its x, y, z axes in red, green,
/// blue, shaft radius `width`.
int addFrame(mjvScene* scn, const Pose& pose, double length = 0.1, double width = 0.004);

}  // namespace tov
