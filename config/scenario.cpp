#include "config/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/units.hpp"

namespace tov {

namespace {

std::string resolvePath(const std::string& dir, const std::string& file);

void readRobot(YamlMap map, const std::string& scenario_dir, RobotConfig& robot) {
  robot.model = resolvePath(scenario_dir, map.string("model"));
  robot.tcp_site = map.string("tcp_site", robot.tcp_site);
  robot.flange_site = map.string("flange_site", robot.flange_site);
  robot.seed_q.clear();
  for (double deg : map.numbers("seed_q_deg")) robot.seed_q.push_back(degToRad(deg));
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
  path.type = map.choice("type", {"screw", "piecewise", "arc"}, path.type);
  if (path.type == "arc") {
    const std::vector<double> c = map.numbers("centre", 3);
    path.centre = {c[0], c[1], c[2]};
    path.rotation_axis = map.direction("rotation_axis");
    path.rotation_deg = map.number("rotation_deg", -3600.0, 3600.0);
  } else if (path.type == "screw") {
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
  // Fallbacks are the current values, so that an override section (haptic.cue_tov) changes only
  // what it names.
  const std::string quadrature =
      map.choice("quadrature", {"trapezoid", "simpson"}, tov.quadrature == Quadrature::kSimpson ? "simpson" : "trapezoid");
  tov.quadrature = quadrature == "simpson" ? Quadrature::kSimpson : Quadrature::kTrapezoid;
  if (tov.quadrature == Quadrature::kSimpson && tov.samples % 2 == 0)
    map.fail("samples", "Simpson quadrature needs an odd number of samples");
  const std::string gradient = map.choice("gradient", {"exact", "paper", "none"},
                                          tov.gradient == GradientMethod::kPaper  ? "paper"
                                          : tov.gradient == GradientMethod::kNone ? "none"
                                                                                  : "exact");
  tov.gradient = gradient == "paper" ? GradientMethod::kPaper
                 : gradient == "none" ? GradientMethod::kNone
                                      : GradientMethod::kExact;
  const std::string task = map.choice("task", {"spatial", "planar_xz"}, tov.task.isSpatial() ? "spatial" : "planar_xz");
  tov.task = task == "planar_xz" ? TaskSpace::planarXZ() : TaskSpace::spatial();
  if (tov.gradient == GradientMethod::kPaper && !tov.task.isSpatial())
    map.fail("gradient", "the paper's gradient is defined for the spatial task only");
  tov.singular_threshold = map.number("singular_threshold", tov.singular_threshold, 0.0, 1e3);
  tov.near_singular_threshold =
      map.number("near_singular_threshold", tov.near_singular_threshold, 0.0, 1e3);
  tov.max_joint_step = map.number("max_joint_step", tov.max_joint_step, 1e-6, 10.0);
  tov.ik.tolerance = map.number("ik_tolerance", tov.ik.tolerance, 1e-15, 1e-3);
  tov.joint_limits = map.choice("joint_limits", {"hard", "soft"}, tov.joint_limits ? "hard" : "soft") == "hard";
  tov.joint_limit_margin =
      degToRad(map.number("joint_limit_margin_deg", radToDeg(tov.joint_limit_margin), 0.0, 90.0));
  tov.joint_limit_weight = map.number("joint_limit_weight", tov.joint_limit_weight, 0.0, 1e9);
  map.finish();
}

/// A 3-vector key times `scale` (e.g. deg -> rad); `fallback` (already in the scaled unit) if absent.
Vec3 vec3(YamlMap& map, const std::string& key, const Vec3& fallback, double scale = 1.0) {
  if (!map.has(key)) return fallback;
  const std::vector<double> v = map.numbers(key, 3);
  return Vec3(v[0], v[1], v[2]) * scale;
}

/// A master device file (e.g. scenarios/devices/virtuose_6d.yaml).
void readDevice(YamlMap map, MasterDeviceParams& d) {
  d.mass = map.number("mass", d.mass, 1e-3, 100.0);
  d.inertia = map.number("inertia", d.inertia, 1e-6, 10.0);
  d.damping_translation = map.number("damping_translation", d.damping_translation, 0.0, 1e4);
  d.damping_rotation = map.number("damping_rotation", d.damping_rotation, 0.0, 1e3);
  d.workspace_half_extent = vec3(map, "workspace_half_extent", d.workspace_half_extent);
  if (!(d.workspace_half_extent.minCoeff() > 0.0)) map.fail("workspace_half_extent", "must be positive (m)");
  d.workspace_angle = degToRad(map.number("workspace_angle_deg", radToDeg(d.workspace_angle), 1.0, 180.0));
  d.max_force = map.number("max_force", d.max_force, 0.0, 1e3);
  d.max_torque = map.number("max_torque", d.max_torque, 0.0, 1e2);
  map.finish();
}

/// A human operator file (e.g. scenarios/operators/noise_human.yaml).
void readHuman(YamlMap map, HumanParams& p) {
  if (auto m = map.optionalMap("hand")) {
    HandImpedance& h = p.hand;
    h.stiffness_translation = m->number("stiffness_translation", h.stiffness_translation, 0.0, 1e5);
    h.damping_translation = m->number("damping_translation", h.damping_translation, 0.0, 1e4);
    h.stiffness_rotation = m->number("stiffness_rotation", h.stiffness_rotation, 0.0, 1e3);
    h.damping_rotation = m->number("damping_rotation", h.damping_rotation, 0.0, 1e2);
    h.visual_gain = m->number("visual_gain", h.visual_gain, 0.0, 100.0);
    m->finish();
  }
  if (auto m = map.optionalMap("reach")) {
    ReachPlan& r = p.reach;
    r.pre_grasp_distance = m->number("pre_grasp_distance", r.pre_grasp_distance, 0.0, 1.0);
    r.reach_time = m->number("reach_time", r.reach_time, 0.05, 60.0);
    r.descend_time = m->number("descend_time", r.descend_time, 0.05, 60.0);
    r.position_tolerance = m->number("position_tolerance", r.position_tolerance, 1e-5, 1.0);
    r.angle_tolerance = degToRad(m->number("angle_tolerance_deg", radToDeg(r.angle_tolerance), 1e-3, 90.0));
    r.settle_speed = m->number("settle_speed", r.settle_speed, 1e-5, 10.0);
    r.settle_time = m->number("settle_time", r.settle_time, 0.0, 60.0);
    r.max_time = m->number("max_time", r.max_time, 0.1, 600.0);
    m->finish();
  }
  if (auto m = map.optionalMap("noise")) {
    HumanNoise& n = p.noise;
    n.reaction_delay = m->number("reaction_delay", n.reaction_delay, 0.0, 2.0);
    n.tremor_amplitude = m->number("tremor_amplitude", n.tremor_amplitude, 0.0, 0.05);
    const std::vector<double> band = m->has("tremor_band_hz") ? m->numbers("tremor_band_hz", 2)
                                                              : std::vector<double>{n.tremor_low_hz, n.tremor_high_hz};
    if (!(band[0] > 0.0 && band[1] >= band[0])) m->fail("tremor_band_hz", "need 0 < low <= high (Hz)");
    n.tremor_low_hz = band[0];
    n.tremor_high_hz = band[1];
    n.drift_std = m->number("drift_std", n.drift_std, 0.0, 0.1);
    n.drift_angle_std = degToRad(m->number("drift_angle_std_deg", radToDeg(n.drift_angle_std), 0.0, 30.0));
    n.drift_time_constant = m->number("drift_time_constant", n.drift_time_constant, 1e-3, 1e3);
    n.force_threshold = m->number("force_threshold", n.force_threshold, 0.0, 100.0);
    n.torque_threshold = m->number("torque_threshold", n.torque_threshold, 0.0, 10.0);
    n.grasp_spread_position = vec3(*m, "grasp_spread_position", n.grasp_spread_position);
    n.grasp_spread_angle = vec3(*m, "grasp_spread_angle_deg", n.grasp_spread_angle, degToRad(1.0));
    if (n.grasp_spread_position.minCoeff() < 0.0 || n.grasp_spread_angle.minCoeff() < 0.0)
      m->fail("grasp_spread_position", "spreads are standard deviations: non-negative");
    m->finish();
  }
  if (auto m = map.optionalMap("yield")) {
    YieldPolicy& y = p.yield;
    y.rate_translation = m->number("rate_translation", y.rate_translation, 0.0, 10.0);
    y.rate_rotation = m->number("rate_rotation", y.rate_rotation, 0.0, 100.0);
    y.target_still_speed = m->number("target_still_speed", y.target_still_speed, 0.0, 1.0);
    y.target_still_rate = m->number("target_still_rate", y.target_still_rate, 0.0, 10.0);
    m->finish();
  }
  map.finish();
}

void readHaptic(YamlMap map, const std::string& dir, Scenario& sc) {
  HapticScenario& h = sc.haptic;
  h.present = true;
  HapticLoopConfig& l = h.loop;
  l.rate = map.number("rate_hz", l.rate, 100.0, 10000.0);
  l.duration = map.number("max_approach_time", 12.0, 0.01, 600.0);
  l.trace_every = map.integer("trace_every", l.trace_every, 0, 1000000);
  l.cue_rate = map.number("cue_rate_hz", l.cue_rate, 0.0, l.rate);
  if (map.has("device")) {
    const std::string file = resolvePath(dir, map.string("device"));
    readDevice(YamlMap(loadYamlFile(file), file, ""), l.device);
    h.device_file = file;
  }
  if (auto m = map.optionalMap("coupling")) {
    l.coupling.scale_translation = m->number("translation", l.coupling.scale_translation, 1e-3, 100.0);
    l.coupling.scale_rotation = m->number("rotation", l.coupling.scale_rotation, 1e-3, 100.0);
    m->finish();
  }
  if (auto m = map.optionalMap("cue_gains")) {
    l.gains.translation = m->number("translation", l.gains.translation, 0.0, 1e3);
    l.gains.rotation = m->number("rotation", l.gains.rotation, 0.0, 1e3);
    m->finish();
  }
  const std::string op = map.choice("operator", {"human", "scripted", "passive"}, "human");
  h.op = op == "passive" ? OperatorKind::kPassive : op == "scripted" ? OperatorKind::kScripted : OperatorKind::kHuman;
  if (map.has("human")) {
    const std::string file = resolvePath(dir, map.string("human"));
    readHuman(YamlMap(loadYamlFile(file), file, ""), h.human);
    h.human_file = file;
  }
  if (h.op == OperatorKind::kScripted) h.human = scriptedParams(h.human);
  if (auto m = map.optionalMap("passive")) {
    h.passive_damping_translation = m->number("damping_translation", h.passive_damping_translation, 0.0, 1e4);
    h.passive_damping_rotation = m->number("damping_rotation", h.passive_damping_rotation, 0.0, 1e3);
    m->finish();
  }
  if (map.has("conditions")) {
    h.conditions.clear();
    // A list of "unguided" / "guided".
    for (const std::string& c : map.strings("conditions")) {
      if (c != "guided" && c != "unguided") map.fail("conditions", "each condition is 'guided' or 'unguided'");
      h.conditions.push_back(c == "guided" ? CueCondition::kGuided : CueCondition::kUnguided);
    }
    if (h.conditions.empty()) map.fail("conditions", "at least one condition");
  }
  h.cue_tov = sc.tov;
  h.cue_tov.report_min_singular_value = false;  // not needed at every tick
  if (auto m = map.optionalMap("cue_tov")) readTov(*m, h.cue_tov);
  if (map.has("start_grasp")) h.start_grasp = map.pose("start_grasp");
  if (map.has("intended_grasp")) h.intended_grasp = map.pose("intended_grasp");
  h.execute = map.boolean("execute", h.execute);
  h.table_z = map.number("table_z", h.table_z, -10.0, 10.0);
  if (auto m = map.optionalMap("gripper")) {
    ParallelGripper& g = h.gripper;
    g.max_opening = m->number("max_opening", g.max_opening, 1e-3, 1.0);
    g.tip_extension = m->number("tip_extension", g.tip_extension, -0.5, 0.5);
    g.finger_half_width = m->number("finger_half_width", g.finger_half_width, 0.0, 0.5);
    g.finger_thickness = m->number("finger_thickness", g.finger_thickness, 0.0, 0.5);
    m->finish();
  }
  if (auto m = map.optionalMap("admissibility")) {
    AdmissibilityLimits& a = h.admissibility;
    a.clearance = m->number("clearance", a.clearance, 0.0, 0.5);
    a.contact_margin = m->number("contact_margin", a.contact_margin, 0.0, 0.5);
    a.closing_axis_tolerance =
        degToRad(m->number("closing_axis_tolerance_deg", radToDeg(a.closing_axis_tolerance), 0.0, 90.0));
    a.max_approach_tilt = degToRad(m->number("max_approach_tilt_deg", radToDeg(a.max_approach_tilt), 0.0, 180.0));
    a.max_centre_offset = m->number("max_centre_offset", a.max_centre_offset, 0.0, 10.0);
    m->finish();
  }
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
  if (auto h = top.optionalMap("haptic")) {
    if (!scenario.execution.present) h->fail("scene", "a 'haptic' section needs an 'execution' section (the scene)");
    readHaptic(*h, dir.empty() ? "." : dir, scenario);
  }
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
  if (p.type == "arc") {
    return std::make_unique<ArcPath>(T_ro0, Vec3(p.centre[0], p.centre[1], p.centre[2]),
                                     Vec3(p.rotation_axis[0], p.rotation_axis[1], p.rotation_axis[2]),
                                     degToRad(p.rotation_deg));
  }
  if (p.type == "screw") {
    return std::make_unique<ScrewPath>(T_ro0, Vec3(p.translation[0], p.translation[1], p.translation[2]),
                                       Vec3(p.rotation_axis[0], p.rotation_axis[1], p.rotation_axis[2]),
                                       degToRad(p.rotation_deg));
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
