// Scenario files: every number an experiment uses (docs/design.md section 8), loaded strictly.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/object_path.hpp"
#include "core/tov.hpp"
#include "sim/execution.hpp"
#include "sim/haptic_trial.hpp"
#include "config/yaml_strict.hpp"

namespace tov {

struct RobotConfig {
  /// MJCF file (absolute, resolved against the scenario's folder).
  std::string model;
  std::string tcp_site = "tcp";
  std::string flange_site = "flange";
  /// IK seed at s = 0 (rad): selects the IK branch of the arm holding the object.
  std::vector<double> seed_q;
};

struct ObjectConfig {
  std::string shape = "box";
  /// Full extents along the object's x, y, z axes (m).
  std::array<double, 3> size{0.20, 0.05, 0.05};
  /// Initial object pose T_ro(0) in the world frame.
  Pose7 pose{0.60, -0.10, 0.025, 1.0, 0.0, 0.0, 0.0};
};

struct PathConfig {
  /// "screw": straight translation + rotation about a world axis through the object centre;
  /// "piecewise": screw segments through waypoints; "arc": the centre on a circular arc.
  std::string type = "screw";
  std::array<double, 3> translation{0.0, 0.0, 0.0};  ///< m, world frame
  std::array<double, 3> rotation_axis{0.0, 0.0, 1.0};
  double rotation_deg = 0.0;
  /// piecewise: the object poses after the initial one, and optional knots (one per pose,
  /// including s = 0 for the initial pose).
  std::vector<Pose7> waypoints;
  std::vector<double> knots;
  /// arc: the object's centre turns by rotation_deg about rotation_axis through `centre` (world,
  /// m), the object keeping its orientation.
  std::array<double, 3> centre{0.0, 0.0, 0.0};
};

/// Post-grasp execution in MuJoCo (optional `execution:` section; `tovsim run` needs it).
struct ExecutionScenario {
  bool present = false;
  /// Scene MJCF (absolute, resolved against the scenario's folder) and the object's body name.
  std::string scene;
  std::string object_body = "box";
  ExecutionConfig config;
  SlaveControllerConfig controller;
};

struct Scenario {
  std::string file;
  std::string name;
  std::string description;
  RobotConfig robot;
  ObjectConfig object;
  PathConfig path;
  /// Default grasp T_og (gripper pose in the object frame).
  Pose7 grasp{0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  TovOptions tov;
  ExecutionScenario execution;
  /// Closed-loop haptic trials (optional `haptic:` section; needs `execution:` too).
  HapticScenario haptic;
};

/// Loads and validates a scenario. Throws ConfigError ("file:line:column: message").
Scenario loadScenario(const std::string& file);

/// The object path of a scenario, starting at object.pose.
std::unique_ptr<ObjectPath> makeObjectPath(const Scenario& scenario);

/// Parses "x y z qw qx qy qz" (spaces or commas). Throws ConfigError naming `what`.
Pose7 parsePose(const std::string& text, const std::string& what);

}  // namespace tov
