#include "renders/renderer.hpp"

#include "renders/projection.hpp"
#include "renders/render_error.hpp"

namespace tov {

Renderer::Renderer(const mjModel* model, int width, int height, int maxgeom)
    : model_(model), context_(model, width, height) {
  if (maxgeom <= 0) throw RenderError("Renderer: maxgeom must be positive");
  mjv_defaultScene(&scene_);
  mjv_makeScene(model, &scene_, maxgeom);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  image_.resize(width, height);
}

Renderer::~Renderer() { mjv_freeScene(&scene_); }

const RgbImage& Renderer::render(const mjData* data, const CameraPreset& camera, OverlayFn overlay) {
  context_.makeCurrent();
  applyCamera(model_, camera, &camera_);
  // mjv_updateScene reads the state; its signature is non-const only for scratch memory.
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (overlay) overlay(&scene_);
  mjr_render(context_.viewport(), &scene_, context_.mjr());
  readFrame(context_, &image_);
  rendered_ = true;
  return image_;
}

void Renderer::writePng(const std::string& path) const {
  if (!rendered_) throw RenderError(path + ": nothing rendered yet");
  tov::writePng(path, image_);
}

std::optional<std::array<double, 2>> Renderer::project(const Vec3& p) const {
  if (!rendered_) return std::nullopt;
  return projectToPixel(scene_, width(), height(), p);
}

}  // namespace tov
