// Paper Figs. 2 and 3: the 2-link arm, its TOV along a line and a half circle.
#include <array>

#include <Eigen/SVD>

#include "config/tov_setup.hpp"
#include "core/atomic_file.hpp"
#include "study/columns.hpp"
#include "study/experiment_parts.hpp"

namespace tov {

namespace {

/// One sample of Fig. 2: s, the joint angles (rad), the elbow and the TCP (world x-z, m), the
/// ellipse's semi-axes (world x-z, m/s per rad/s), h and a(s).
struct Figure2Row {
  double s = 0.0;
  std::array<double, 2> q{}, elbow{}, tcp{};
  Eigen::Vector2d axis1 = Eigen::Vector2d::Zero(), axis2 = Eigen::Vector2d::Zero();
  double h = 0.0, radius = 0.0;
};

constexpr const char* kJointCells[] = {"1_rad", "2_rad"};
constexpr const char* kPointCells[] = {"_x_m", "_z_m"};
constexpr const char* kAxisCells[] = {"_x", "_z"};

const Columns<Figure2Row> kFigure2Columns = {
    field<&Figure2Row::s>("s"),
    field<&Figure2Row::q>("q").run(kJointCells),
    field<&Figure2Row::elbow>("elbow").run(kPointCells),
    field<&Figure2Row::tcp>("tcp").run(kPointCells),
    field<&Figure2Row::axis1>("axis1").run(kAxisCells),
    field<&Figure2Row::axis2>("axis2").run(kAxisCells),
    field<&Figure2Row::h>("h"),
    field<&Figure2Row::radius>("radius"),
};

/// One grasp position of Fig. 3 (m along the top edge) and its TOV there.
struct Figure3Row {
  double x = 0.0;
  bool feasible = false;
  double H = 0.0, mean_radius = 0.0, joint_velocity_integral = 0.0;
};

bool feasible(const Figure3Row& r) { return r.feasible; }

const Columns<Figure3Row> kFigure3Columns = {
    field<&Figure3Row::x>("grasp_x_m"),
    field<&Figure3Row::feasible>("feasible"),
    field<&Figure3Row::H>("H").when(feasible),
    field<&Figure3Row::mean_radius>("avg_radius").when(feasible),
    field<&Figure3Row::joint_velocity_integral>("joint_velocity_integral_rad").when(feasible),
};

}  // namespace

nlohmann::json runFigure2(const ReproduceArgs& args) {
  const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(args.scenarios_dir, "fig2")));
  TovData data(setup.chain, setup.model);
  evaluateTov(setup.chain, setup.model, data, poseFromArray(setup.scenario.grasp), setup.seed_q);
  if (!data.feasible) throw ConfigError("fig2_planar_line.yaml: the path is infeasible");
  std::vector<Figure2Row> rows;
  ChainData cd(setup.chain);
  for (int i = 0; i < data.evaluated; ++i) {
    forwardKinematics(setup.chain, cd, data.q[i]);
    computeTcpBodyJacobian(setup.chain, cd);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> Jw = cd.T_w_tcp.linear() * cd.J.topRows<3>();
    Eigen::Matrix2d J;
    J << Jw(0, 0), Jw(0, 1), Jw(2, 0), Jw(2, 1);
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(J, Eigen::ComputeFullU);
    Figure2Row r;
    r.s = setup.model.s[i];
    r.q = {data.q[i][0], data.q[i][1]};
    const Vec3 elbow = cd.T_w_body[1].translation();
    r.elbow = {elbow.x(), elbow.z()};
    r.tcp = {cd.T_w_tcp.translation().x(), cd.T_w_tcp.translation().z()};
    r.axis1 = svd.matrixU().col(0) * svd.singularValues()[0];
    r.axis2 = svd.matrixU().col(1) * svd.singularValues()[1];
    r.h = data.h[i];
    r.radius = data.radius[i];
    rows.push_back(r);
  }
  writeFileAtomic(args.out_dir + "/fig2/fig2.csv", csvTable(kFigure2Columns, rows));
  return {{"H", data.H}, {"mean_radius", data.mean_radius}, {"joint_velocity_integral", data.joint_velocity_integral}};
}

nlohmann::json runFigure3(const ReproduceArgs& args) {
  const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(args.scenarios_dir, "fig3")));
  const Pose7 g = setup.scenario.grasp;  // the edge's centre; positions along it below
  const double half = 0.5 * setup.scenario.object.size[0];
  TovData data(setup.chain, setup.model);
  std::vector<Figure3Row> rows;
  double best_radius = -1, best_radius_x = 0, best_jvi = 1e300, best_jvi_x = 0;
  constexpr int kPositions = 81;
  for (int k = 0; k < kPositions; ++k) {
    const double x = -half + 2.0 * half * k / (kPositions - 1);
    Pose7 p = g;
    p[0] = x;
    evaluateTov(setup.chain, setup.model, data, poseFromArray(p), setup.seed_q);
    rows.push_back({x, data.feasible, data.H, data.mean_radius, data.joint_velocity_integral});
    if (data.feasible) {
      if (data.mean_radius > best_radius) best_radius = data.mean_radius, best_radius_x = x;
      if (data.joint_velocity_integral < best_jvi) best_jvi = data.joint_velocity_integral, best_jvi_x = x;
    }
  }
  writeFileAtomic(args.out_dir + "/fig3/fig3.csv", csvTable(kFigure3Columns, rows));
  return {{"best_mean_radius_x", best_radius_x},
          {"best_mean_radius", best_radius},
          {"best_joint_velocity_integral_x", best_jvi_x},
          {"best_joint_velocity_integral", best_jvi},
          {"positions", kPositions}};
}

}  // namespace tov
