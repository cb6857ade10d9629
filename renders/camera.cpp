#include "renders/camera.hpp"

#include <cmath>

#include "renders/render_error.hpp"

namespace tov {
namespace {

CameraPreset freeCamera(const Vec3& lookat, double distance, double azimuth, double elevation) {
  CameraPreset p;
  p.kind = CameraPreset::Kind::kFree;
  p.lookat = lookat;
  p.distance = distance;
  p.azimuth_deg = azimuth;
  p.elevation_deg = elevation;
  return p;
}

}  // namespace

CameraPreset CameraPreset::front(const Vec3& lookat, double distance) {
  return freeCamera(lookat, distance, 180.0, -25.0);
}

CameraPreset CameraPreset::side(const Vec3& lookat, double distance) {
  return freeCamera(lookat, distance, 90.0, -15.0);
}

CameraPreset CameraPreset::top(const Vec3& lookat, double distance) {
  // Elevation -90 exactly: MuJoCo builds the up vector from the angles, (cos az, sin az, 0)
  // here, so the view is well defined; azimuth 0 puts +x up in the image.
  return freeCamera(lookat, distance, 0.0, -90.0);
}

CameraPreset CameraPreset::named(const std::string& name) {
  CameraPreset p;
  p.kind = Kind::kFixed;
  p.camera_name = name;
  return p;
}

void applyCamera(const mjModel* model, const CameraPreset& preset, mjvCamera* cam) {
  mjv_defaultCamera(cam);
  if (preset.kind == CameraPreset::Kind::kFixed) {
    const int id = mj_name2id(model, mjOBJ_CAMERA, preset.camera_name.c_str());
    if (id < 0) throw RenderError("model has no camera named '" + preset.camera_name + "'");
    cam->type = mjCAMERA_FIXED;
    cam->fixedcamid = id;
    return;
  }
  if (!(preset.distance > 0.0) || !std::isfinite(preset.distance)) {
    throw RenderError("free camera distance must be positive and finite");
  }
  cam->type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam->lookat[i] = preset.lookat[i];
  cam->distance = preset.distance;
  cam->azimuth = preset.azimuth_deg;
  cam->elevation = preset.elevation_deg;
}

}  // namespace tov
