#include "renders/projection.hpp"

namespace tov {

std::optional<std::array<double, 2>> projectToPixel(const mjvScene& scn, int width, int height, const Vec3& p) {
  const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  const Vec3 pos(cam.pos[0], cam.pos[1], cam.pos[2]);
  const Vec3 forward = Vec3(cam.forward[0], cam.forward[1], cam.forward[2]).normalized();
  const Vec3 up = Vec3(cam.up[0], cam.up[1], cam.up[2]).normalized();
  const Vec3 right = forward.cross(up);
  const Vec3 d = p - pos;
  const double depth = d.dot(forward);
  if (!(depth > cam.frustum_near)) return std::nullopt;
  // Point on the near plane, in the camera's (right, up) coordinates (m).
  const double xn = d.dot(right) * cam.frustum_near / depth;
  const double yn = d.dot(up) * cam.frustum_near / depth;
  const double half_width =
      0.5 * static_cast<double>(width) / static_cast<double>(height) * (cam.frustum_top - cam.frustum_bottom);
  const double left = cam.frustum_center - half_width;
  const double u = (xn - left) / (2.0 * half_width) * width;
  const double v = (yn - cam.frustum_bottom) / (cam.frustum_top - cam.frustum_bottom) * height;
  return std::array<double, 2>{u, height - v};
}

}  // namespace tov
