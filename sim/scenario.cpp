#include "sim/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace tov {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string resolvePath(const std::string& dir, const std::string& file);

void readRobot(YamlMap map, const std::string& scenario_dir, RobotConfig& robot) {
  robot.model = resolvePath(scenario_dir, map.string("model"));
  robot.tcp_site = map.string("tcp_site", robot.tcp_site);
  robot.flange_site = map.string("flange_site", robot.flange_site);
  robot.seed_q.clear();
  for (double deg : map.numbers("seed_q_deg")) robot.seed_q.push_back(deg * kPi / 180.0);
  map.finish();
}

void readObject(YamlMap map, ObjectConfig& object) {
  object.shape = map.choice("shape", {"box", "cylinder"}, object.shape);
  const std::vector<double> size = map.numbers("size", 3);
  for (int i = 0; i < 3; ++i) {
    if (!(size[i] > 0.0)) map.fail("size", "every extent must be positive (m)");
    object.size[i] = size[i];
  }
  object.pose = map.pose("pose");
  map.finish();
}

void readPath(YamlMap map, PathConfig& path) {
  path.type = map.choice("type", {"screw", "piecewise"}, path.type);
  if (path.type == "screw") {
    const std::vector<double> t = map.numbers("translation", 3);
    path.translation = {t[0], t[1], t[2]};
    path.rotation_deg = map.number("rotation_deg", 0.0, -3600.0, 3600.0);
    if (path.rotation_deg != 0.0 || map.has("rotation_axis")) path.rotation_axis = map.direction("rotation_axis");
  } else {
    path.waypoints = map.poses("waypoints");
    if (map.has("knots")) {
      path.knots = map.numbers("knots", static_cast<int>(path.waypoints.size()) + 1);
      for (size_t i = 1; i < path.knots.size(); ++i)
        if (!(path.knots[i] > path.knots[i - 1])) map.fail("knots", "knots must increase strictly");
      if (path.knots.front() != 0.0 || path.knots.back() != 1.0)
        map.fail("knots", "knots must start at 0 and end at 1");
    }
  }
  map.finish();
}

std::string resolvePath(const std::string& dir, const std::string& file) {
  return std::filesystem::path(file).is_absolute()
             ? file
             : (std::filesystem::path(dir) / file).lexically_normal().string();
}

void readExecution(YamlMap map, const std::string& dir, ExecutionScenario& ex) {
  ex.present = true;
  ex.scene = resolvePath(dir, map.string("scene"));
  ex.object_body = map.string("object_body", ex.object_body);
  ExecutionConfig& c = ex.config;
  c.duration = map.number("duration", c.duration, 0.1, 600.0);
  c.approach_height = map.number("approach_height", c.approach_height, 0.0, 0.5);
  c.approach_speed = map.number("approach_speed", c.approach_speed, 1e-3, 1.0);
  c.close_time = map.number("close_time", c.close_time, 0.0, 10.0);
  c.hold_time = map.number("hold_time", c.hold_time, 0.0, 10.0);
  c.arrival_position_tolerance = map.number("arrival_position_tolerance", c.arrival_position_tolerance, 0.0, 1.0);
  c.arrival_angle_tolerance_deg = map.number("arrival_angle_tolerance_deg", c.arrival_angle_tolerance_deg, 0.0, 180.0);
  c.trace_every = map.integer("trace_every", c.trace_every, 0, 100000);
  SlaveControllerConfig& k = ex.controller;
  k.kp = map.number("kp", k.kp, 0.0, 1e6);
  k.kd = map.number("kd", k.kd, 0.0, 1e5);
  k.damping = map.number("damping", k.damping, 0.0, 1.0);
  k.grip_force = map.number("grip_force", k.grip_force, 0.0, 40.0);
  if (map.has("max_joint_speed")) {
    const std::vector<double> v = map.numbers("max_joint_speed", 6);
    for (int i = 0; i < 6; ++i) {
      if (!(v[i] > 0.0)) map.fail("max_joint_speed", "joint speed limits must be positive (rad/s)");
      k.max_joint_speed[i] = v[i];
    }
  }
  map.finish();
}

void readTov(YamlMap map, TovOptions& tov) {
  tov.samples = map.integer("samples", tov.samples, 2, 100000);
  const std::string quadrature = map.choice("quadrature", {"trapezoid", "simpson"}, "trapezoid");
  tov.quadrature = quadrature == "simpson" ? Quadrature::kSimpson : Quadrature::kTrapezoid;
  if (tov.quadrature == Quadrature::kSimpson && tov.samples % 2 == 0)
    map.fail("samples", "Simpson quadrature needs an odd number of samples");
  const std::string gradient = map.choice("gradient", {"exact", "paper", "none"}, "exact");
  tov.gradient = gradient == "paper" ? GradientMethod::kPaper
                 : gradient == "none" ? GradientMethod::kNone
                                      : GradientMethod::kExact;
  const std::string task = map.choice("task", {"spatial", "planar_xz"}, "spatial");
  tov.task = task == "planar_xz" ? TaskSpace::planarXZ() : TaskSpace::spatial();
  if (tov.gradient == GradientMethod::kPaper && !tov.task.isSpatial())
    map.fail("gradient", "the paper's gradient is defined for the spatial task only");
  tov.singular_threshold = map.number("singular_threshold", tov.singular_threshold, 0.0, 1e3);
  tov.near_singular_threshold =
      map.number("near_singular_threshold", tov.near_singular_threshold, 0.0, 1e3);
  tov.max_joint_step = map.number("max_joint_step", tov.max_joint_step, 1e-6, 10.0);
  tov.joint_limits = map.choice("joint_limits", {"hard", "soft"}, "hard") == "hard";
  tov.joint_limit_margin =
      map.number("joint_limit_margin_deg", tov.joint_limit_margin * 180.0 / kPi, 0.0, 90.0) * kPi / 180.0;
  tov.joint_limit_weight = map.number("joint_limit_weight", tov.joint_limit_weight, 0.0, 1e9);
  map.finish();
}

}  // namespace

Scenario loadScenario(const std::string& file) {
  Scenario scenario;
  scenario.file = file;
  YamlMap top(loadYamlFile(file), file, "");
  const std::string dir = std::filesystem::path(file).parent_path().string();
  scenario.name = top.string("name");
  scenario.description = top.string("description", "");
  readRobot(top.map("robot"), dir.empty() ? "." : dir, scenario.robot);
  readObject(top.map("object"), scenario.object);
  readPath(top.map("path"), scenario.path);
  scenario.grasp = top.pose("grasp");
  if (auto tov = top.optionalMap("tov")) readTov(*tov, scenario.tov);
  if (auto ex = top.optionalMap("execution")) readExecution(*ex, dir.empty() ? "." : dir, scenario.execution);
  top.finish();
  try {
    makeObjectPath(scenario);
  } catch (const std::invalid_argument& e) {
    top.fail("path", e.what());
  }
  return scenario;
}

std::unique_ptr<ObjectPath> makeObjectPath(const Scenario& sc) {
  const Pose T_ro0 = poseFromArray(sc.object.pose);
  const PathConfig& p = sc.path;
  if (p.type == "screw") {
    return std::make_unique<ScrewPath>(T_ro0, Vec3(p.translation[0], p.translation[1], p.translation[2]),
                                       Vec3(p.rotation_axis[0], p.rotation_axis[1], p.rotation_axis[2]),
                                       p.rotation_deg * kPi / 180.0);
  }
  std::vector<Pose> poses{T_ro0};
  for (const Pose7& w : p.waypoints) poses.push_back(poseFromArray(w));
  return std::make_unique<PiecewisePath>(poses, p.knots);
}

Pose7 parsePose(const std::string& text, const std::string& what) {
  std::string cleaned = text;
  for (char& c : cleaned) if (c == ',' || c == '[' || c == ']') c = ' ';
  std::istringstream in(cleaned);
  std::vector<double> v;
  std::string token;
  while (in >> token) {
    try {
      size_t used = 0;
      const double x = std::stod(token, &used);
      if (used != token.size() || !std::isfinite(x)) throw std::invalid_argument(token);
      v.push_back(x);
    } catch (const std::exception&) {
      throw ConfigError(what + ": '" + token + "' is not a number");
    }
  }
  if (v.size() != 7) throw ConfigError(what + ": expected 7 numbers \"x y z qw qx qy qz\", got " + std::to_string(v.size()));
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::abs(norm - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << what << ": quaternion must have unit norm (norm is " << norm << ")";
    throw ConfigError(msg.str());
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
}

}  // namespace tov
