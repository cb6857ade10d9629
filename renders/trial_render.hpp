// Video and still of one execution trial: frames at a fixed rate on simulated time, with the
// overlays of the paper's figures drawn into the MuJoCo scene: the object path as a dotted red
// line (Fig. 6), the planned gripper path, and manipulability ellipsoids along it (Fig. 2).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/object_path.hpp"
#include "core/tov.hpp"
#include "renders/camera.hpp"
#include "renders/renderer.hpp"
#include "renders/video_writer.hpp"
#include "sim/scene.hpp"

namespace tov {

struct TrialRenderConfig {
  int width = 640;
  int height = 480;
  double fps = 30.0;             ///< frames per second of simulated time
  std::string camera = "front";  ///< a camera of the scene
  int ellipsoids = 5;            ///< manipulability ellipsoids along the planned path
  double ellipsoid_scale = 0.05; ///< m per (m/rad) of TCP speed per unit joint speed
};

class TrialRenderer {
 public:
  /// Prepares the overlays from the core's plan (path, grasp T_og, the evaluated joint path in
  /// `plan`) and opens `out_dir`/trial_<k>.mp4.
  TrialRenderer(const Scene& scene, const ObjectPath& path, const Pose& T_og, const TovData& plan,
                const std::string& out_dir, int k, const TrialRenderConfig& config = {});

  /// Renders a frame whenever simulated time t (s) passes the next frame time.
  void observe(const mjData* d, double t);
  /// Writes the still (`trial_<k>.png`, the final state) and closes the video.
  void finish(const mjData* d);

 private:
  void draw(mjvScene* scn) const;

  const mjModel* model_;
  TrialRenderConfig config_;
  Renderer renderer_;
  VideoWriter video_;
  CameraPreset camera_;
  std::string png_path_;
  double next_frame_ = 0.0;
  std::vector<Vec3> object_path_, gripper_path_;
  struct Ellipsoid {
    Vec3 centre;
    Mat3 axes;
    Vec3 radii;
  };
  std::vector<Ellipsoid> ellipsoids_;
};

}  // namespace tov
