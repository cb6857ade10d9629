#include "sim/haptic_results.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace tov {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void poseColumns(std::ostream& out, const char* prefix) {
  for (const char* c : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}) out << "," << prefix << "_" << c;
}

void sixColumns(std::ostream& out, const char* prefix, const char* const units[2]) {
  const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int i = 0; i < 6; ++i) out << "," << prefix << "_" << names[i] << "_" << units[i < 3 ? 0 : 1];
}

nlohmann::json statsJson(const Stats& s) {
  if (s.n == 0) return {{"n", 0}, {"mean", nullptr}, {"std", nullptr}};
  return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}};
}

}  // namespace

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (s.n == 0) return s;
  for (double x : v) s.mean += x;
  s.mean /= s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::string hapticTrialsCsv(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& results) {
  std::ostringstream out;
  out.precision(10);
  out << "trial,condition,operator_closed,approach_time_s,admissible,admissibility,feasible,executed,grasped,arrived,"
         "reason,H,joint_velocity_integral_rad,min_singular_value,cue_saturated_fraction,mean_joint_speed_rad_s,"
         "peak_joint_speed_rad_s,max_tcp_error_m,max_slip_position_m,final_position_error_m";
  poseColumns(out, "grasp");
  out << "\n";
  for (size_t j = 0; j < jobs.size(); ++j) {
    const HapticTrialResult& r = results[j];
    const ExecutionResult& e = r.execution;
    out << jobs[j].trial << "," << conditionName(jobs[j].condition) << "," << r.operator_closed << ","
        << r.approach_time << "," << r.admissibility.admissible() << "," << graspFaultName(r.admissibility.fault) << ","
        << r.feasible << "," << r.executed << "," << e.grasped << "," << e.arrived << "," << quoted(r.reason) << ",";
    if (r.feasible) out << r.H << "," << r.joint_velocity_integral << "," << r.min_singular_value;
    else out << ",,";
    out << "," << (r.cue_ticks > 0 ? static_cast<double>(r.saturated_ticks) / r.cue_ticks : 0.0) << ",";
    if (r.executed)
      out << e.mean_joint_speed << "," << e.peak_joint_speed << "," << e.max_tcp_error << "," << e.max_slip_position
          << "," << e.final_position_error;
    else out << ",,,,";
    for (double v : poseToArray(r.T_og)) out << "," << v;
    out << "\n";
  }
  return out.str();
}

std::string hapticTraceCsv(const std::vector<HapticTraceRow>& rows) {
  static const char* const kTwist[2] = {"m_s", "rad_s"};
  static const char* const kGrad[2] = {"per_m", "per_rad"};
  static const char* const kWrench[2] = {"N", "Nm"};
  std::ostringstream out;
  out.precision(10);
  out << "t_s";
  poseColumns(out, "master");
  sixColumns(out, "master_twist", kTwist);
  poseColumns(out, "tcp");
  poseColumns(out, "grasp");
  out << ",feasible,H,joint_velocity_integral_rad,limit_penalty";
  sixColumns(out, "grad", kGrad);
  sixColumns(out, "cue", kWrench);
  out << ",cue_saturated,operator_phase";
  poseColumns(out, "target");
  out << "\n";
  for (const HapticTraceRow& r : rows) {
    out << r.t;
    for (double v : r.master) out << "," << v;
    for (int i = 0; i < 6; ++i) out << "," << r.master_twist[i];
    for (double v : r.tcp) out << "," << v;
    for (double v : r.grasp) out << "," << v;
    out << "," << r.feasible << ",";
    if (r.feasible) out << r.H << "," << r.joint_velocity_integral << "," << r.limit_penalty;
    else out << ",,";
    for (int i = 0; i < 6; ++i) out << "," << r.grad[i];
    for (int i = 0; i < 6; ++i) out << "," << r.cue[i];
    out << "," << r.saturated << "," << r.operator_phase;
    for (double v : r.target) out << "," << v;
    out << "\n";
  }
  return out.str();
}

nlohmann::json hapticSummaryJson(const std::vector<HapticJob>& jobs, const std::vector<HapticTrialResult>& results) {
  nlohmann::json conditions = nlohmann::json::object();
  std::map<std::string, Stats> H_of, speed_of;
  for (CueCondition c : {CueCondition::kUnguided, CueCondition::kGuided}) {
    std::vector<double> H, jvi, speed;
    int n = 0, closed = 0, admissible = 0, feasible = 0, executed = 0, arrived = 0, errors = 0;
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (jobs[j].condition != c) continue;
      const HapticTrialResult& r = results[j];
      ++n;
      closed += r.operator_closed;
      admissible += r.admissibility.admissible();
      errors += r.reason.rfind("error:", 0) == 0;
      if (r.feasible && r.admissibility.admissible()) {
        ++feasible;
        H.push_back(r.H);
        jvi.push_back(r.joint_velocity_integral);
      }
      if (r.executed) {
        ++executed;
        arrived += r.execution.arrived;
        speed.push_back(r.execution.mean_joint_speed);
      }
    }
    if (n == 0) continue;
    const std::string name = conditionName(c);
    H_of[name] = stats(H);
    speed_of[name] = stats(speed);
    conditions[name] = {{"trials", n},
                        {"operator_closed", closed},
                        {"admissible", admissible},
                        {"feasible", feasible},
                        {"executed", executed},
                        {"arrived", arrived},
                        {"errors", errors},
                        {"H", statsJson(H_of[name])},
                        {"joint_velocity_integral", statsJson(stats(jvi))},
                        {"mean_joint_speed", statsJson(speed_of[name])}};
  }
  nlohmann::json summary = {{"conditions", conditions}};
  auto reduction = [](const Stats& off, const Stats& on) -> nlohmann::json {
    if (off.n == 0 || on.n == 0 || !(off.mean > 0.0)) return nullptr;
    return 100.0 * (1.0 - on.mean / off.mean);
  };
  if (H_of.count("guided") && H_of.count("unguided")) {
    summary["H_reduction_pct"] = reduction(H_of["unguided"], H_of["guided"]);
    summary["jointvel_reduction_pct"] = reduction(speed_of["unguided"], speed_of["guided"]);
  }
  return summary;
}

}  // namespace tov
