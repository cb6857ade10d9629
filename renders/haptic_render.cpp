#include "renders/haptic_render.hpp"

#include "renders/overlays.hpp"

namespace tov {

HapticTrialRenderer::HapticTrialRenderer(const Scene& scene, const ObjectPath& path, const std::string& out_dir,
                                         const std::string& stem, const TrialRenderConfig& config,
                                         double arrow_m_per_n)
    : scene_(scene),
      config_(config),
      renderer_(scene.model.get(), config.width, config.height),
      video_(out_dir + "/" + stem + ".mp4", config.width, config.height, config.fps),
      camera_(CameraPreset::named(config.camera)),
      png_path_(out_dir + "/" + stem + ".png"),
      arrow_scale_(arrow_m_per_n) {
  constexpr int kPathPoints = 120;
  for (int i = 0; i <= kPathPoints; ++i)
    object_path_.push_back(path.sample(static_cast<double>(i) / kPathPoints).T_ro.translation());
}

void HapticTrialRenderer::draw(mjvScene* scn) const {
  addDottedPolyline(scn, object_path_, 0.02, 0.004, kOverlayRed);
  if (trail_.size() > 1) addLineStrip(scn, trail_, 2.0, kOverlayBlue);
  if (force_.norm() > 1e-6) addArrow(scn, tcp_, force_, arrow_scale_, 0.012, kOverlayOrange);
}

void HapticTrialRenderer::observe(const mjData* d, double t, const Cue& cue) {
  if (t + 1e-9 < next_frame_) return;
  next_frame_ += 1.0 / config_.fps;
  tcp_ = sitePose(scene_.model.get(), d, scene_.tcp_site).translation();
  force_ = cue.wrench.head<3>();
  trail_.push_back(tcp_);
  video_.write(renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); }));
}

void HapticTrialRenderer::finish(const mjData* d) {
  renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); });
  renderer_.writePng(png_path_);
  video_.close();
}

}  // namespace tov
