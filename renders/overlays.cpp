#include "renders/overlays.hpp"

#include <algorithm>
#include <cmath>

namespace tov {
namespace {

/// The next free geom of the scene, initialised as a decor geom (null size, pos, mat: MuJoCo's
/// defaults), or nullptr if the scene is full. The caller completes it and bumps scn->ngeom.
mjvGeom* newGeom(mjvScene* scn, int type, const mjtNum* size, const mjtNum* pos, const mjtNum* mat, const Rgba& rgba) {
  if (scn == nullptr || scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom;
  mjv_initGeom(g, type, size, pos, mat, rgba.data());
  // MuJoCo 2.2's mjv_initGeom leaves these unset (mjr_render sets transparent and camdist).
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = -1;  // not drawn in segmentation renders
  g->emission = kOverlayEmission;
  return g;
}

bool finite(const Vec3& v) { return v.allFinite(); }

/// A sphere of `radius` at `p`; 1 if added.
int addSphere(mjvScene* scn, const Vec3& p, double radius, const Rgba& rgba) {
  const mjtNum size[3] = {radius, radius, radius};
  const mjtNum pos[3] = {p.x(), p.y(), p.z()};
  if (newGeom(scn, mjGEOM_SPHERE, size, pos, nullptr, rgba) == nullptr) return 0;
  ++scn->ngeom;
  return 1;
}

/// A connector geom (capsule, arrow) of `width` from a to b; 1 if added.
int addConnector(mjvScene* scn, int type, double width, const Vec3& a, const Vec3& b, const Rgba& rgba) {
  mjvGeom* g = newGeom(scn, type, nullptr, nullptr, nullptr, rgba);
  if (g == nullptr) return 0;
  mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  ++scn->ngeom;
  return 1;
}

bool allFinite(const Vec3* points, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) return false;
  }
  return true;
}

}  // namespace

int addDottedPolyline(mjvScene* scn, const Vec3* points, std::size_t count, double spacing, double radius,
                      const Rgba& rgba) {
  if (count == 0 || !(spacing > 0.0) || !(radius > 0.0) || !allFinite(points, count)) return 0;
  int added = addSphere(scn, points[0], radius, rgba);
  // A dot that round-off puts a hair past a segment's end is still placed (at the end).
  const double eps = 1e-9 * spacing;
  double to_next = spacing;  // arc length still to go to the next dot (m), always > eps
  for (std::size_t i = 1; i < count; ++i) {
    const Vec3 a = points[i - 1];
    const Vec3 seg = points[i] - a;
    const double len = seg.norm();
    double s = 0.0;  // arc length along this segment already covered (m)
    while (len - s >= to_next - eps) {
      s = std::min(s + to_next, len);
      to_next = spacing;
      if (addSphere(scn, a + seg * (s / len), radius, rgba) == 0) return added;
      ++added;
    }
    to_next -= len - s;
  }
  return added;
}

int addPolyline(mjvScene* scn, const Vec3* points, std::size_t count, double radius, const Rgba& rgba) {
  if (count < 2 || !(radius > 0.0) || !allFinite(points, count)) return 0;
  int added = 0;
  for (std::size_t i = 1; i < count; ++i) {
    if ((points[i] - points[i - 1]).norm() <= 0.0) continue;
    if (addConnector(scn, mjGEOM_CAPSULE, radius, points[i - 1], points[i], rgba) == 0) break;
    ++added;
  }
  return added;
}

int addLineStrip(mjvScene* scn, const Vec3* points, std::size_t count, double width_px, const Rgba& rgba) {
  if (count < 2 || !(width_px > 0.0) || !allFinite(points, count)) return 0;
  int added = 0;
  for (std::size_t i = 1; i < count; ++i) {
    if ((points[i] - points[i - 1]).norm() <= 0.0) continue;
    if (addConnector(scn, mjGEOM_LINE, width_px, points[i - 1], points[i], rgba) == 0) break;
    ++added;
  }
  return added;
}

int addEllipsoid(mjvScene* scn, const Vec3& centre, const Mat3& R, const Vec3& semi_axes, const Rgba& rgba) {
  if (!finite(centre) || !R.allFinite() || !finite(semi_axes)) return 0;
  constexpr double kMinAxis = 1e-5;  // m
  const mjtNum size[3] = {std::max(std::abs(semi_axes.x()), kMinAxis), std::max(std::abs(semi_axes.y()), kMinAxis),
                          std::max(std::abs(semi_axes.z()), kMinAxis)};
  const mjtNum pos[3] = {centre.x(), centre.y(), centre.z()};
  mjtNum mat[9];  // row-major, as MuJoCo stores rotations
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = R(r, c);
  }
  if (newGeom(scn, mjGEOM_ELLIPSOID, size, pos, mat, rgba) == nullptr) return 0;
  ++scn->ngeom;
  return 1;
}

int addArrow(mjvScene* scn, const Vec3& from, const Vec3& vector, double scale, double width, const Rgba& rgba) {
  const Vec3 to = from + scale * vector;
  if (!finite(from) || !finite(to) || !(width > 0.0) || (to - from).norm() <= 0.0) return 0;
  return addConnector(scn, mjGEOM_ARROW, width, from, to, rgba);
}

int addFrame(mjvScene* scn, const Pose& pose, double length, double width) {
  const Vec3 origin = pose.translation();
  const Mat3 R = pose.linear();
  const Rgba colours[3] = {Rgba{0.9f, 0.1f, 0.1f, 1.0f}, Rgba{0.1f, 0.8f, 0.1f, 1.0f}, Rgba{0.1f, 0.2f, 0.95f, 1.0f}};
  int added = 0;
  for (int axis = 0; axis < 3; ++axis) {
    added += addArrow(scn, origin, R.col(axis), length, width, colours[axis]);
  }
  return added;
}

}  // namespace tov
