#include "study/tov_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace tov {

using nlohmann::json;

json finiteOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json poseJson(const Pose& T) {
  json out = json::array();
  for (double v : poseToArray(T)) out.push_back(finiteOrNull(v));
  return out;
}

namespace {

template <typename Vector>
json vectorJson(const Vector& v) {
  json out = json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(finiteOrNull(v[i]));
  return out;
}

}  // namespace

std::string feasibilityText(const TovSetup& setup, const TovData& d) {
  if (d.feasible) return "feasible";
  std::ostringstream out;
  out << infeasibilityName(d.reason) << " at s = " << d.failed_s;
  if (d.reason == Infeasibility::kJointLimit && d.failed_joint >= 0) {
    const ChainJoint& j = setup.chain.joints[d.failed_joint];
    out << " (" << j.name << " = " << d.q[d.failed_sample][d.failed_joint] << " rad outside [" << j.lower << ", "
        << j.upper << "])";
  }
  return out.str();
}

std::vector<EvaluatedCost> evaluatedCosts(const GraspEvaluator& evaluator, const GraspEvaluation& e) {
  std::vector<EvaluatedCost> out;
  for (std::size_t k = 0; k < evaluator.costs().size(); ++k)
    out.push_back({evaluator.costs()[k].kind, e.costs[k].get()});
  return out;
}

bool nearSingularity(const TovModel& model, const TovData& data) {
  return data.min_singular_sample >= 0 && data.min_singular_value < model.options.near_singular_threshold;
}

json evalJson(const TovSetup& setup, const TovData& d, const Pose& T_og, const std::vector<EvaluatedCost>& costs) {
  const TovModel& model = setup.model;
  json out;
  out["scenario"] = setup.scenario.name;
  out["grasp"] = poseJson(T_og);
  out["feasible"] = d.feasible;
  out["reason"] = infeasibilityName(d.reason);
  out["reason_detail"] = feasibilityText(setup, d);
  out["failed_s"] = d.feasible ? json(nullptr) : json(d.failed_s);
  out["H"] = d.feasible ? finiteOrNull(d.H) : json(nullptr);
  out["grad"] = d.feasible && model.options.gradient != GradientMethod::kNone ? vectorJson(d.grad) : json(nullptr);
  out["mean_radius"] = d.feasible ? finiteOrNull(d.mean_radius) : json(nullptr);
  out["joint_velocity_integral"] = d.feasible ? finiteOrNull(d.joint_velocity_integral) : json(nullptr);
  const bool have_sigma = d.min_singular_sample >= 0;
  out["min_singular_value"] = have_sigma ? finiteOrNull(d.min_singular_value) : json(nullptr);
  out["min_singular_s"] = have_sigma ? json(model.s[d.min_singular_sample]) : json(nullptr);
  out["near_singularity"] = nearSingularity(model, d);
  out["singular_threshold"] = model.options.singular_threshold;
  out["near_singular_threshold"] = model.options.near_singular_threshold;
  out["quadrature"] = quadratureName(model.options.quadrature);
  out["gradient_method"] = gradientName(model.options.gradient);
  out["ik_iterations"] = d.ik_iterations;
  out["units"] = {{"H", "1 (h = |J^-1 u_bar|^2, mixed m/rad)"},
                  {"grad", "per m (3), per rad (3), object frame"},
                  {"mean_radius", "ellipsoid radius along u_bar"},
                  {"joint_velocity_integral", "rad"},
                  {"q", "rad"}};
  for (const EvaluatedCost& c : costs) {
    const GraspCostEntry& e = graspCostEntry(c.kind);
    const std::string grad_key = std::string(e.name) + "_grad";
    out[e.name] = c.data->feasible ? finiteOrNull(c.data->value) : json(nullptr);
    out[grad_key] = c.data->grad_valid ? vectorJson(c.data->grad) : json(nullptr);
    out["units"][e.name] = e.unit;
    out["units"][grad_key] = e.grad_unit;
  }
  json robot;
  robot["model"] = setup.scenario.robot.model;
  robot["base_pose"] = poseJson(setup.chain.T_w_base);
  robot["tcp_in_flange"] = poseJson(setup.chain.T_flange_tcp);
  json joints = json::array();
  for (const ChainJoint& j : setup.chain.joints)
    joints.push_back({{"name", j.name}, {"lower", j.lower}, {"upper", j.upper}});
  robot["joints"] = joints;
  out["robot"] = robot;
  json samples = json::array();
  for (int i = 0; i < d.evaluated; ++i) {
    const bool computed = d.feasible || i < d.failed_sample;
    json s;
    s["s"] = model.s[i];
    s["q"] = vectorJson(d.q[i]);
    s["object_pose"] = poseJson(model.path[i].T_ro);
    s["gripper_pose"] = poseJson(d.T_rg[i]);
    s["h"] = computed ? finiteOrNull(d.h[i]) : json(nullptr);
    s["radius"] = computed ? finiteOrNull(d.radius[i]) : json(nullptr);
    s["joint_speed"] = computed ? finiteOrNull(d.joint_speed[i]) : json(nullptr);
    samples.push_back(s);
  }
  out["samples"] = samples;
  return out;
}

std::string evalText(const TovSetup& setup, const TovData& d, const Pose& T_og,
                     const std::vector<EvaluatedCost>& costs) {
  const TovModel& model = setup.model;
  std::ostringstream out;
  out.precision(6);
  const Pose7 g = poseToArray(T_og);
  out << setup.scenario.name << ": grasp T_og = [";
  for (int i = 0; i < 7; ++i) out << (i ? " " : "") << g[i];
  out << "]\n";
  if (!d.feasible) {
    out << "  infeasible: " << feasibilityText(setup, d) << "\n";
  } else {
    out << "  H = " << d.H << "  (TOV over " << model.s.size() << " samples, "
        << quadratureName(model.options.quadrature) << ")\n";
    if (model.options.gradient != GradientMethod::kNone) {
      out << "  dH/dx = [";
      for (int i = 0; i < 6; ++i) out << (i ? " " : "") << d.grad[i];
      out << "]  (per m: dt; per rad: dtheta; object frame; " << gradientName(model.options.gradient) << ")\n";
    }
    out << "  mean ellipsoid radius = " << d.mean_radius << ", joint-velocity integral = " << d.joint_velocity_integral
        << " rad\n";
  }
  for (const EvaluatedCost& c : costs) {
    if (!d.feasible) break;  // the costs are evaluated along a feasible path only
    const GraspCostEntry& e = graspCostEntry(c.kind);
    if (!c.data->feasible) {
      out << "  " << e.name << ": its joint path failed\n";
      continue;
    }
    out << "  " << e.name << " = " << c.data->value << "  (" << e.unit << ")\n";
    if (c.data->grad_valid) {
      out << "  d " << e.name << "/dx = [";
      for (int i = 0; i < 6; ++i) out << (i ? " " : "") << c.data->grad[i];
      out << "]  (" << e.grad_unit << ")\n";
    }
  }
  if (d.min_singular_sample >= 0) {
    out << "  closest to a singularity: sigma_min(J) = " << d.min_singular_value
        << " at s = " << model.s[d.min_singular_sample];
    if (nearSingularity(model, d))
      out << "  -> NEARS A SINGULARITY (below " << model.options.near_singular_threshold << ")\n";
    else
      out << "  (clear of singularities: threshold " << model.options.near_singular_threshold << ")\n";
  }
  return out.str();
}

}  // namespace tov
