#include "study/haptic_results.hpp"

#include "study/csv.hpp"

#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace tov {

namespace {

void poseColumns(std::ostream& out, const char* prefix) {
  for (const char* c : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}) out << "," << prefix << "_" << c;
}

void sixColumns(std::ostream& out, const char* prefix, const char* const units[2]) {
  const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int i = 0; i < 6; ++i) out << "," << prefix << "_" << names[i] << "_" << units[i < 3 ? 0 : 1];
}

nlohmann::json statsJson(const Stats& s) {
  if (s.n == 0) return {{"n", 0}, {"mean", nullptr}, {"std", nullptr}, {"ci95", nullptr}};
  return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}};
}

/// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom (table to 30, then the
/// normal approximation with the first correction term).
double t975(int dof) {
  static const double table[31] = {0,      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                   2.201,  2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                   2.074,  2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 30) return table[std::max(dof, 1)];
  const double z = 1.959964;
  return z + (z * z * z + z) / (4.0 * dof);
}

const char* kTrialsHeader =
    "trial,condition,status,operator_closed,approach_time_s,admissible,admissibility,feasible,executed,grasped,"
    "arrived,reason,H,joint_velocity_integral_rad,min_singular_value,cue_saturated_fraction,mean_joint_speed_rad_s,"
    "peak_joint_speed_rad_s,max_tcp_error_m,max_slip_position_m,final_position_error_m,grasp_x_m,grasp_y_m,"
    "grasp_z_m,grasp_qw,grasp_qx,grasp_qy,grasp_qz\n";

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
    s.ci95 = t975(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

TrialRecord makeRecord(const HapticJob& job, const HapticTrialResult& r, bool executes) {
  TrialRecord rec;
  rec.trial = job.trial;
  rec.condition = job.condition;
  rec.reason = r.reason;
  rec.operator_closed = r.operator_closed;
  rec.admissible = r.admissibility.admissible();
  rec.feasible = r.feasible;
  rec.executed = r.executed;
  rec.arrived = r.execution.arrived;
  rec.H = r.H;
  rec.joint_velocity_integral = r.joint_velocity_integral;
  rec.mean_joint_speed = r.execution.mean_joint_speed;
  rec.approach_time = r.approach_time;
  rec.grasp = poseToArray(r.T_og);
  const bool error = r.reason.rfind("error:", 0) == 0;
  const bool ok = executes ? (r.executed && r.execution.arrived) : (rec.admissible && r.feasible);
  rec.status = error ? "error" : ok ? "ok" : "failed";

  const ExecutionResult& e = r.execution;
  std::ostringstream out;
  out.precision(10);
  out << job.trial << "," << conditionName(job.condition) << "," << rec.status << "," << r.operator_closed << ","
      << r.approach_time << "," << rec.admissible << "," << graspFaultName(r.admissibility.fault) << "," << r.feasible
      << "," << r.executed << "," << e.grasped << "," << e.arrived << "," << csvQuote(r.reason) << ",";
  if (r.feasible) out << r.H << "," << r.joint_velocity_integral << "," << r.min_singular_value;
  else out << ",,";
  out << "," << (r.cue_ticks > 0 ? static_cast<double>(r.saturated_ticks) / r.cue_ticks : 0.0) << ",";
  if (r.executed)
    out << e.mean_joint_speed << "," << e.peak_joint_speed << "," << e.max_tcp_error << "," << e.max_slip_position
        << "," << e.final_position_error;
  else out << ",,,,";
  for (double v : rec.grasp) out << "," << v;
  out << "\n";
  rec.csv_row = out.str();
  return rec;
}

nlohmann::json recordJson(const TrialRecord& r) {
  return {{"trial", r.trial},
          {"condition", conditionName(r.condition)},
          {"status", r.status},
          {"reason", r.reason},
          {"operator_closed", r.operator_closed},
          {"admissible", r.admissible},
          {"feasible", r.feasible},
          {"executed", r.executed},
          {"arrived", r.arrived},
          {"H", r.H},
          {"joint_velocity_integral", r.joint_velocity_integral},
          {"mean_joint_speed", r.mean_joint_speed},
          {"approach_time", r.approach_time},
          {"grasp", r.grasp},
          {"csv_row", r.csv_row}};
}

TrialRecord recordFromJson(const nlohmann::json& j) {
  try {
    TrialRecord r;
    r.trial = j.at("trial").get<int>();
    const std::string c = j.at("condition").get<std::string>();
    if (c != "guided" && c != "unguided") throw std::runtime_error("bad condition '" + c + "'");
    r.condition = c == "guided" ? CueCondition::kGuided : CueCondition::kUnguided;
    r.status = j.at("status").get<std::string>();
    r.reason = j.at("reason").get<std::string>();
    r.operator_closed = j.at("operator_closed").get<bool>();
    r.admissible = j.at("admissible").get<bool>();
    r.feasible = j.at("feasible").get<bool>();
    r.executed = j.at("executed").get<bool>();
    r.arrived = j.at("arrived").get<bool>();
    r.H = j.at("H").get<double>();
    r.joint_velocity_integral = j.at("joint_velocity_integral").get<double>();
    r.mean_joint_speed = j.at("mean_joint_speed").get<double>();
    r.approach_time = j.at("approach_time").get<double>();
    r.grasp = j.at("grasp").get<Pose7>();
    r.csv_row = j.at("csv_row").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed trial record: ") + e.what());
  }
}

std::string trialsCsv(const std::vector<TrialRecord>& records) {
  std::string out = kTrialsHeader;
  for (const TrialRecord& r : records) out += r.csv_row;
  return out;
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

nlohmann::json hapticSummaryJson(const std::vector<TrialRecord>& records) {
  nlohmann::json conditions = nlohmann::json::object();
  std::map<std::string, Stats> H_of, speed_of;
  for (CueCondition c : {CueCondition::kUnguided, CueCondition::kGuided}) {
    std::vector<double> H, jvi, speed;
    int n = 0, closed = 0, admissible = 0, feasible = 0, executed = 0, arrived = 0, failed = 0, errors = 0;
    for (const TrialRecord& r : records) {
      if (r.condition != c) continue;
      ++n;
      closed += r.operator_closed;
      admissible += r.admissible;
      failed += r.status == "failed";
      errors += r.status == "error";
      if (r.feasible && r.admissible) {
        ++feasible;
        H.push_back(r.H);
        jvi.push_back(r.joint_velocity_integral);
      }
      if (r.executed) {
        ++executed;
        arrived += r.arrived;
        speed.push_back(r.mean_joint_speed);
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
                        {"failed", failed},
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
