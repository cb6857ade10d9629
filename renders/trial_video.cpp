#include "renders/trial_video.hpp"

#include <Eigen/SVD>

#include "renders/overlays.hpp"

namespace tov {

namespace {

constexpr int kPathPoints = 120;  // samples of the drawn paths

std::vector<Vec3> objectPath(const ObjectPath& path) {
  std::vector<Vec3> points;
  for (int i = 0; i <= kPathPoints; ++i)
    points.push_back(path.sample(static_cast<double>(i) / kPathPoints).T_ro.translation());
  return points;
}

}  // namespace

TrialOverlays executionOverlays(const Scene& scene, const ObjectPath& path, const Pose& T_og, const TovData& plan,
                                const TrialVideoConfig& config) {
  TrialOverlays o;
  o.object_path = objectPath(path);
  for (int i = 0; i <= kPathPoints; ++i)
    o.planned_path.push_back((path.sample(static_cast<double>(i) / kPathPoints).T_ro * T_og).translation());
  ChainData cd(scene.chain);
  const int n = plan.evaluated;
  for (int e = 0; e < config.ellipsoids && n > 1; ++e) {
    const int i = (n - 1) * e / std::max(1, config.ellipsoids - 1);
    forwardKinematics(scene.chain, cd, plan.q[i]);
    computeTcpBodyJacobian(scene.chain, cd);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> Jv = cd.T_w_tcp.linear() * cd.J.topRows<3>();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(Jv), Eigen::ComputeFullU);
    TrialOverlays::Ellipsoid el;
    el.centre = cd.T_w_tcp.translation();
    el.axes = svd.matrixU();
    if (el.axes.determinant() < 0) el.axes.col(2) *= -1.0;
    el.radii = config.ellipsoid_scale * svd.singularValues().head<3>();
    o.ellipsoids.push_back(el);
  }
  return o;
}

TrialOverlays hapticOverlays(const ObjectPath& path) {
  TrialOverlays o;
  o.object_path = objectPath(path);
  o.tcp_trail = o.cue_arrow = true;
  return o;
}

TrialVideo::TrialVideo(const Scene& scene, const std::string& stem, TrialOverlays overlays,
                       const TrialVideoConfig& config)
    : scene_(scene),
      config_(config),
      overlays_(std::move(overlays)),
      renderer_(scene.model.get(), config.width, config.height),
      video_(stem + ".mp4", config.width, config.height, config.fps),
      camera_(CameraPreset::named(config.camera)),
      png_path_(stem + ".png") {}

void TrialVideo::draw(mjvScene* scn) const {
  addDottedPolyline(scn, overlays_.object_path, 0.02, 0.004, kOverlayRed);
  // GL lines: cheap under llvmpipe.
  if (!overlays_.planned_path.empty()) addLineStrip(scn, overlays_.planned_path, 2.0, kOverlayBlue);
  if (trail_.size() > 1) addLineStrip(scn, trail_, 2.0, kOverlayBlue);
  for (const TrialOverlays::Ellipsoid& el : overlays_.ellipsoids) addEllipsoid(scn, el.centre, el.axes, el.radii);
  if (overlays_.cue_arrow && force_.norm() > 1e-6)
    addArrow(scn, tcp_, force_, config_.arrow_m_per_n, 0.012, kOverlayOrange);
}

void TrialVideo::observe(const mjData* d, double t, const Cue& cue) {
  if (t + 1e-9 < next_frame_) return;
  next_frame_ += 1.0 / config_.fps;
  if (overlays_.tcp_trail || overlays_.cue_arrow) {
    tcp_ = sitePose(scene_.model.get(), d, scene_.tcp_site).translation();
    force_ = cue.wrench.head<3>();
    if (overlays_.tcp_trail) trail_.push_back(tcp_);
  }
  video_.write(renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); }));
}

void TrialVideo::finish(const mjData* d) {
  renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); });
  renderer_.writePng(png_path_);
  video_.close();
}

}  // namespace tov
