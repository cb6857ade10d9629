#include "renders/trial_render.hpp"

#include <Eigen/SVD>

#include "renders/overlays.hpp"

namespace tov {

TrialRenderer::TrialRenderer(const Scene& scene, const ObjectPath& path, const Pose& T_og, const TovData& plan,
                             const std::string& out_dir, int k, const TrialRenderConfig& config)
    : model_(scene.model.get()),
      config_(config),
      renderer_(scene.model.get(), config.width, config.height),
      video_(out_dir + "/trial_" + std::to_string(k) + ".mp4", config.width, config.height, config.fps),
      camera_(CameraPreset::named(config.camera)),
      png_path_(out_dir + "/trial_" + std::to_string(k) + ".png") {
  constexpr int kPathPoints = 120;
  for (int i = 0; i <= kPathPoints; ++i) {
    const Pose T_ro = path.sample(static_cast<double>(i) / kPathPoints).T_ro;
    object_path_.push_back(T_ro.translation());
    gripper_path_.push_back((T_ro * T_og).translation());
  }
  // Manipulability ellipsoids of the TCP's linear velocity, {J_v qd : |qd| = 1} in the world frame,
  // at evenly spaced samples of the planned joint path.
  ChainData cd(scene.chain);
  const int n = plan.evaluated;
  for (int e = 0; e < config.ellipsoids && n > 1; ++e) {
    const int i = (n - 1) * e / std::max(1, config.ellipsoids - 1);
    forwardKinematics(scene.chain, cd, plan.q[i]);
    computeTcpBodyJacobian(scene.chain, cd);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> Jv = cd.T_w_tcp.linear() * cd.J.topRows<3>();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(Jv), Eigen::ComputeFullU);
    Ellipsoid el;
    el.centre = cd.T_w_tcp.translation();
    el.axes = svd.matrixU();
    if (el.axes.determinant() < 0) el.axes.col(2) *= -1.0;
    el.radii = config.ellipsoid_scale * svd.singularValues().head<3>();
    ellipsoids_.push_back(el);
  }
}

void TrialRenderer::draw(mjvScene* scn) const {
  addDottedPolyline(scn, object_path_, 0.02, 0.004, kOverlayRed);
  addLineStrip(scn, gripper_path_, 2.0, kOverlayBlue);  // GL lines: cheap under llvmpipe
  for (const Ellipsoid& el : ellipsoids_) addEllipsoid(scn, el.centre, el.axes, el.radii);
}

void TrialRenderer::observe(const mjData* d, double t) {
  if (t + 1e-9 < next_frame_) return;
  next_frame_ += 1.0 / config_.fps;
  video_.write(renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); }));
}

void TrialRenderer::finish(const mjData* d) {
  renderer_.render(d, camera_, [this](mjvScene* scn) { draw(scn); });
  renderer_.writePng(png_path_);
  video_.close();
}

}  // namespace tov
