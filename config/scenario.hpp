// Scenario files (docs/design.md section 7, "Scenario files"): the schema of each section, declared
// once in its struct's Serialize, and the loader that reads a file (and its bases) strictly.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/yaml_strict.hpp"
#include "core/enum_names.hpp"
#include "core/object_path.hpp"
#include "core/schema.hpp"
#include "core/tov.hpp"
#include "sim/execution.hpp"
#include "sim/grasp_costs.hpp"
#include "sim/haptic_trial.hpp"
#include "sim/torque_effort.hpp"

namespace tov {

struct RobotConfig {
  /// MJCF file (resolved against the file stating it). Required.
  std::string model;
  std::string tcp_site = "tcp";
  std::string flange_site = "flange";  ///< "" for a bare arm
  /// IK seed at s = 0 (rad; key seed_q_deg, required): selects the IK branch of the arm holding
  /// the object.
  std::vector<double> seed_q;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(model), required().file().doc("the robot's MJCF file"));
    a->Visit(TOV_NVP(tcp_site), KeySpec().doc("the MJCF site of the tool centre point (the grasp frame g)"));
    a->Visit(TOV_NVP(flange_site), KeySpec().doc("the MJCF site of the flange (empty for a bare arm)"));
    a->Visit("seed_q_deg", seed_q,
             required().degrees().doc("IK seed at s = 0: picks the branch of the arm holding the object"));
  }
};

/// The object is a box (core/grasp_admissibility.hpp works on box extents); the scene's MJCF
/// gives its collision shape.
struct ObjectConfig {
  /// Full extents along the object's x, y, z axes (m). Required.
  std::array<double, 3> size{};
  /// Initial object pose T_ro(0) in the world frame. Required.
  Pose7 pose{};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(size), unit("m").positive().required().doc("the box's full extents along its x, y, z axes"));
    a->Visit(TOV_NVP(pose), unit("m").pose().required().doc("the object's initial pose T_ro(0) in the world frame"));
  }
};

enum class PathType {
  kScrew,      ///< straight translation + rotation about a world axis through the object centre
  kPiecewise,  ///< screw segments through waypoints
  kArc,        ///< the centre on a circular arc, the orientation fixed
};
inline constexpr Named<PathType> kPathTypeNames[] = {
    {PathType::kScrew, "screw"}, {PathType::kPiecewise, "piecewise"}, {PathType::kArc, "arc"}};

struct PathConfig {
  /// Required: it decides which other keys the section takes.
  PathType type = PathType::kScrew;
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

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(type), kPathTypeNames, required().doc("the shape of the object's post-grasp path"));
    const KeySpec angle = unit("deg").range(-3600.0, 3600.0);  // kept in degrees: makeObjectPath converts
    if (type == PathType::kArc) {
      a->Visit(TOV_NVP(centre),
               unit("m").required().doc("the centre of the arc the object's centre turns about (world)"));
      a->Visit(TOV_NVP(rotation_axis), KeySpec().direction().required().doc("the axis of the arc (world)"));
      a->Visit(TOV_NVP(rotation_deg), angle.required().doc("the angle the object's centre turns along the arc"));
    } else if (type == PathType::kScrew) {
      a->Visit(TOV_NVP(translation), unit("m").required().doc("the object's displacement along the path (world)"));
      a->Visit(TOV_NVP(rotation_deg),
               angle.doc("the object's rotation along the path, about rotation_axis through its centre"));
      a->Visit(TOV_NVP(rotation_axis), KeySpec()
                                           .direction()
                                           .required(rotation_deg != 0.0)
                                           .doc("the rotation's axis (world); needed when rotation_deg is not 0"));
    } else {
      a->Visit(TOV_NVP(waypoints), unit("m").pose().required().doc("the object poses after the initial one (world)"));
      a->Visit(TOV_NVP(knots),
               KeySpec().doc("the path parameter s at each pose, the initial one included (0 ... 1; default uniform)"));
      a->Require(knots.empty() || knots.size() == waypoints.size() + 1, "knots",
                 "needs one knot per pose, the initial one included");
      bool increasing = true;
      for (size_t i = 1; i < knots.size(); ++i) increasing = increasing && knots[i] > knots[i - 1];
      a->Require(increasing, "knots", "knots must increase strictly");
      a->Require(knots.empty() || (knots.front() == 0.0 && knots.back() == 1.0), "knots",
                 "knots must start at 0 and end at 1");
    }
  }
};

/// Post-grasp execution in MuJoCo (optional `execution:` section; `tovsim run` needs it).
struct ExecutionScenario {
  bool present = false;
  /// Scene MJCF (resolved against the file stating it; required) and the object's body name.
  std::string scene;
  std::string object_body = "box";
  ExecutionConfig config;
  SlaveControllerConfig controller;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Present(present);
    a->Visit(TOV_NVP(scene), required().file().doc("the MuJoCo scene MJCF (robot, gripper, table, object)"));
    a->Visit(TOV_NVP(object_body), KeySpec().doc("the object's body in the scene"));
    config.Serialize(a);  // the trial's and the controller's keys are the section's own
    controller.Serialize(a);
  }
};

struct Scenario {
  /// The file loaded, and every file read for it: this one, its bases (nearest first), then the
  /// device and operator files it names. Not keys.
  std::string file;
  std::vector<std::string> files;
  /// The command-line overrides it was loaded with ("key=value", in the order given). Not keys.
  std::vector<std::string> overrides;
  std::string name;
  std::string description;
  RobotConfig robot;
  ObjectConfig object;
  PathConfig path;
  /// Default grasp T_og (gripper pose in the object frame). Required.
  Pose7 grasp{};
  TovOptions tov;
  ExecutionScenario execution;
  /// The torque effort of the grasp (optional `effort:` section; reported with an `execution`
  /// section, whose scene gives the object's mass and whose duration is the default).
  EffortOptions effort;
  /// The costs beside the TOV (which is always scored) that score every chosen grasp and that
  /// `eval` reports, by name (sim/grasp_costs.hpp); default none.
  std::vector<GraspCostKind> costs;
  /// Closed-loop haptic trials (optional `haptic:` section; needs `execution:` too).
  HapticScenario haptic;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(TOV_NVP(name), required().doc("the scenario's name in outputs"));
    a->Visit(TOV_NVP(description), KeySpec().doc("one line for people"));
    a->Visit(TOV_NVP(robot), required());
    a->Visit(TOV_NVP(object), required());
    a->Visit(TOV_NVP(path), required());
    a->Visit(TOV_NVP(grasp),
             unit("m").pose().required().doc("the default grasp T_og: the gripper pose in the object frame"));
    a->Visit(TOV_NVP(tov));
    a->Visit(TOV_NVP(execution));
    a->Visit(TOV_NVP(effort));
    a->Visit(TOV_NVP(costs), kGraspCostNames,
             KeySpec().doc("the costs beside the TOV that score every chosen grasp and that eval reports"));
    a->Require(!namesCost(costs, GraspCostKind::kTov), "costs",
               "lists the costs beside the TOV, which is always scored");
    a->Visit(TOV_NVP(haptic));
    a->Require(execution.present || !haptic.present, "haptic",
               "a 'haptic' section needs an 'execution' section (the scene)");
  }
};

/// Loads and validates a scenario and its bases, with the command-line overrides `sets`
/// ("key=value", the last one winning; config/yaml_strict.hpp overrideLayers). Throws ConfigError
/// ("file:line:column: message", or "--set key=value: message" for an override).
Scenario loadScenario(const std::string& file, const std::vector<std::string>& sets = {});

/// The object path of a scenario, starting at object.pose.
std::unique_ptr<ObjectPath> makeObjectPath(const Scenario& scenario);

/// Parses "x y z qw qx qy qz" (spaces or commas). Throws ConfigError naming `what`.
Pose7 parsePose(const std::string& text, const std::string& what);
/// The pose of 7 numbers x y z qw qx qy qz (m): finite, its quaternion of unit norm to 1e-6.
/// Throws ConfigError naming `what`.
Pose7 checkedPose(const std::vector<double>& v, const std::string& what);

/// The grasp T_og of a command: `--grasp` text if given (parsePose), else the scenario's grasp.
Pose graspOption(const std::optional<std::string>& text, const Scenario& scenario);

}  // namespace tov
