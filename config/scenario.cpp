#include "config/scenario.hpp"

#include <cmath>
#include <sstream>

#include "config/yaml_read_archive.hpp"
#include "core/units.hpp"

namespace tov {

Scenario loadScenario(const std::string& file, const std::vector<std::string>& sets) {
  Scenario sc;
  sc.file = file;
  sc.overrides = sets;
  YamlReadArchive archive(file, sc.files, overrideLayers(sets));
  sc.Serialize(&archive);
  archive.finish();
  // Not keys: what the trials derive from the keys.
  sc.haptic.cue_tov.report_min_singular_value = false;     // not needed at every tick
  sc.execution.config.effort_weights = sc.effort.weights;  // the measured effort's W
  // A 7-joint arm's null-space gain: the TOV's, for the slave and the torque effort's joint path.
  sc.execution.controller.null_space_gain = sc.tov.null_space_gain;
  sc.effort.null_space_gain = sc.tov.null_space_gain;
  if (sc.haptic.op == OperatorKind::kScripted) sc.haptic.human = scriptedParams(sc.haptic.human);
  try {
    makeObjectPath(sc);
  } catch (const std::invalid_argument& e) {
    archive.fail("path", e.what());
  }
  return sc;
}

std::unique_ptr<ObjectPath> makeObjectPath(const Scenario& sc) {
  const Pose T_ro0 = poseFromArray(sc.object.pose);
  const PathConfig& p = sc.path;
  if (p.type == PathType::kArc) {
    return std::make_unique<ArcPath>(T_ro0, Vec3(p.centre[0], p.centre[1], p.centre[2]),
                                     Vec3(p.rotation_axis[0], p.rotation_axis[1], p.rotation_axis[2]),
                                     degToRad(p.rotation_deg));
  }
  if (p.type == PathType::kScrew) {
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
  for (char& c : cleaned)
    if (c == ',' || c == '[' || c == ']') c = ' ';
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
  return checkedPose(v, what);
}

Pose7 checkedPose(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 7)
    throw ConfigError(what + ": expected 7 numbers \"x y z qw qx qy qz\", got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw ConfigError(what + ": not finite");
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::abs(norm - 1.0) > 1e-6) {
    std::ostringstream msg;
    msg << what << ": quaternion must have unit norm (norm is " << norm << ")";
    throw ConfigError(msg.str());
  }
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
}

Pose graspOption(const std::optional<std::string>& text, const Scenario& scenario) {
  return poseFromArray(text ? parsePose(*text, "--grasp") : scenario.grasp);
}

}  // namespace tov
