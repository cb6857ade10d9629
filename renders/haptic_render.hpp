// Video and still of one haptic trial: the object path as a dotted red line (paper Fig. 6), the
// trail of the gripper so far (blue), and the TOV cue felt at the handle drawn as an orange arrow
// at the TCP (the force part, world frame: the master frame is parallel to it).
#pragma once

#include <string>
#include <vector>

#include "core/haptic_cue.hpp"
#include "core/object_path.hpp"
#include "renders/camera.hpp"
#include "renders/renderer.hpp"
#include "renders/video_writer.hpp"
#include "sim/scene.hpp"
#include "renders/trial_render.hpp"

namespace tov {

class HapticTrialRenderer {
 public:
  /// Opens `out_dir`/`stem`.mp4; the still goes to `stem`.png.
  /// The arrow is `arrow_m_per_n` long per newton of cue force.
  HapticTrialRenderer(const Scene& scene, const ObjectPath& path, const std::string& out_dir, const std::string& stem,
                      const TrialRenderConfig& config = closeUp(), double arrow_m_per_n = 0.04);
  /// The default view: the scene's `grasp` camera, close on the object.
  static TrialRenderConfig closeUp() {
    TrialRenderConfig c;
    c.camera = "grasp";
    return c;
  }
  /// Renders a frame whenever the trial time t (s) passes the next frame time.
  void observe(const mjData* d, double t, const Cue& cue);
  void finish(const mjData* d);

 private:
  void draw(mjvScene* scn) const;

  const Scene& scene_;
  TrialRenderConfig config_;
  Renderer renderer_;
  VideoWriter video_;
  CameraPreset camera_;
  std::string png_path_;
  double arrow_scale_;
  double next_frame_ = 0.0;
  std::vector<Vec3> object_path_, trail_;
  Vec3 tcp_ = Vec3::Zero(), force_ = Vec3::Zero();
};

}  // namespace tov
