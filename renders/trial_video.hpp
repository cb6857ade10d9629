// Video and still of one trial, execution or haptic: frames at a fixed rate on simulated time,
// with the overlays of the paper's figures drawn into the MuJoCo scene: the object path as a
// dotted red line (Fig. 6); for an execution, the planned gripper path and manipulability
// ellipsoids along it (Fig. 2); for a haptic trial, the TCP's trail so far and the TOV cue felt
// at the handle as an orange arrow at the TCP (force part, world frame: the master frame is
// parallel to it).
#pragma once

#include <string>
#include <vector>

#include "core/haptic_cue.hpp"
#include "core/object_path.hpp"
#include "core/tov.hpp"
#include "renders/camera.hpp"
#include "renders/renderer.hpp"
#include "renders/video_writer.hpp"
#include "sim/scene.hpp"

namespace tov {

struct TrialVideoConfig {
  int width = 640;
  int height = 480;
  double fps = 30.0;              ///< frames per second of simulated time
  std::string camera = "front";   ///< a camera of the scene
  int ellipsoids = 5;             ///< manipulability ellipsoids along the planned path
  double ellipsoid_scale = 0.05;  ///< m per (m/rad) of TCP speed per unit joint speed
  double arrow_m_per_n = 0.04;    ///< cue arrow length (m) per newton of cue force

  /// The haptic trials' view: the scene's `grasp` camera, close on the object.
  static TrialVideoConfig closeUp() {
    TrialVideoConfig c;
    c.camera = "grasp";
    return c;
  }
};

/// What a trial video draws over the scene (world frame, m).
struct TrialOverlays {
  struct Ellipsoid {
    Vec3 centre;
    Mat3 axes;   ///< principal axes as columns (a rotation)
    Vec3 radii;  ///< m
  };
  std::vector<Vec3> object_path;   ///< the object's centre along its path: dotted red
  std::vector<Vec3> planned_path;  ///< the planned TCP path: a blue line
  std::vector<Ellipsoid> ellipsoids;
  bool tcp_trail = false;  ///< the TCP's trail so far: a blue line
  bool cue_arrow = false;  ///< the cue force at the TCP: an orange arrow
};

/// An execution's overlays: the object path, the gripper path T_ro(s) T_og, and `config.ellipsoids`
/// linear-velocity manipulability ellipsoids {J_v qd : |qd| = 1} at evenly spaced samples of the
/// planned joint path in `plan`.
TrialOverlays executionOverlays(const Scene& scene, const ObjectPath& path, const Pose& T_og, const TovData& plan,
                                const TrialVideoConfig& config);

/// A haptic trial's overlays: the object path, the TCP trail and the cue arrow.
TrialOverlays hapticOverlays(const ObjectPath& path);

class TrialVideo {
 public:
  /// Opens `stem`.mp4; the still goes to `stem`.png (stem: a path without extension).
  TrialVideo(const Scene& scene, const std::string& stem, TrialOverlays overlays, const TrialVideoConfig& config);

  /// Renders a frame whenever simulated time t (s) passes the next frame time; `cue` (N, N m,
  /// master frame) is drawn if the overlays have the arrow.
  void observe(const mjData* d, double t, const Cue& cue = Cue());
  /// Writes the still (the final state) and closes the video.
  void finish(const mjData* d);

 private:
  void draw(mjvScene* scn) const;

  const Scene& scene_;
  TrialVideoConfig config_;
  TrialOverlays overlays_;
  Renderer renderer_;
  VideoWriter video_;
  CameraPreset camera_;
  std::string png_path_;
  double next_frame_ = 0.0;
  std::vector<Vec3> trail_;
  Vec3 tcp_ = Vec3::Zero(), force_ = Vec3::Zero();
};

}  // namespace tov
