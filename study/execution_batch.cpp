#include "study/execution_batch.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "renders/trial_video.hpp"
#include "study/csv.hpp"
#include "study/tov_report.hpp"

namespace tov {

namespace {

const char* kTrialsHeader =
    "trial,refused,grasped,arrived,reason,predicted_H,predicted_mean_joint_speed_rad_s,"
    "mean_joint_speed_rad_s,joint_speed_integral_rad,peak_joint_speed_rad_s,max_tcp_error_m,"
    "mean_tcp_error_m,max_slip_position_m,max_slip_angle_deg,final_position_error_m,"
    "final_angle_error_deg,joint_limit_events,contact_loss_events,sim_time_s\n";

/// One row of trials.csv: results only (the wall time goes to summary.json), so that two runs
/// write the same bytes.
std::string trialRow(int k, const ExecutionResult& r) {
  std::ostringstream out;
  out.precision(10);
  out << k << "," << r.refused << "," << r.grasped << "," << r.arrived << "," << csvQuote(r.reason) << ","
      << r.predicted_H << "," << r.predicted_mean_joint_speed << "," << r.mean_joint_speed << ","
      << r.joint_speed_integral << "," << r.peak_joint_speed << "," << r.max_tcp_error << "," << r.mean_tcp_error
      << "," << r.max_slip_position << "," << r.max_slip_angle_deg << "," << r.final_position_error << ","
      << r.final_angle_error_deg << "," << r.joint_limit_events << "," << r.contact_loss_events << ","
      << r.sim_time << "\n";
  return out.str();
}

nlohmann::json resultJson(const ExecutionResult& r) {
  return {{"refused", r.refused},
          {"grasped", r.grasped},
          {"arrived", r.arrived},
          {"reason", r.reason},
          {"predicted_H", r.predicted_H},
          {"predicted_mean_joint_speed", r.predicted_mean_joint_speed},
          {"mean_joint_speed", r.mean_joint_speed},
          {"joint_speed_integral", r.joint_speed_integral},
          {"peak_joint_speed", r.peak_joint_speed},
          {"max_tcp_error", r.max_tcp_error},
          {"mean_tcp_error", r.mean_tcp_error},
          {"max_slip_position", r.max_slip_position},
          {"max_slip_angle_deg", r.max_slip_angle_deg},
          {"final_position_error", r.final_position_error},
          {"final_angle_error_deg", r.final_angle_error_deg},
          {"joint_limit_events", r.joint_limit_events},
          {"contact_loss_events", r.contact_loss_events},
          {"sim_time", r.sim_time}};
}

}  // namespace

std::string traceCsv(const std::vector<TraceRow>& rows) {
  std::ostringstream out;
  out.precision(10);
  out << "t_s,phase,s";
  for (int i = 1; i <= 6; ++i) out << ",q" << i << "_rad";
  for (int i = 1; i <= 6; ++i) out << ",qd" << i << "_rad_s";
  for (const char* p : {"tcp", "tcp_target", "object"})
    for (const char* c : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}) out << "," << p << "_" << c;
  out << ",tcp_error_m,slip_position_m,slip_angle_deg,both_pads_in_contact\n";
  for (const TraceRow& r : rows) {
    out << r.t << "," << r.phase << "," << r.s;
    for (int i = 0; i < r.q.size(); ++i) out << "," << r.q[i];
    for (int i = 0; i < r.qd.size(); ++i) out << "," << r.qd[i];
    for (const Pose7* p : {&r.tcp, &r.tcp_target, &r.object})
      for (double v : *p) out << "," << v;
    out << "," << r.tcp_error << "," << r.slip_position << "," << r.slip_angle_deg << "," << r.both_pads_in_contact
        << "\n";
  }
  return out.str();
}

std::vector<ExecutionResult> executeTrials(const ExecutionBatchArgs& args) {
  std::vector<ExecutionResult> results;
  if (args.trials < 1) throw ConfigError("--trials must be at least 1");
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(args.scenario));
  const TovSetup& setup = ex.tov;
  const Scenario& sc = ex.scenario();
  const Scene& scene = ex.scene;
  const ObjectPath& path = *ex.path;
  mjData* data = ex.data.get();
  const Pose T_og = poseFromArray(args.grasp ? parsePose(*args.grasp, "--grasp") : sc.grasp);
  TovData plan(setup.chain, setup.model);  // the planned joint path, for the render overlays
  evaluateTov(setup.chain, setup.model, plan, T_og, setup.seed_q);

  std::string trials_csv = kTrialsHeader;
  nlohmann::json summary;
  summary["scenario"] = sc.name;
  summary["grasp"] = poseJson(T_og);
  summary["trials"] = nlohmann::json::array();
  const TrialVideoConfig video;
  for (int k = 0; k < args.trials; ++k) {
    std::vector<TraceRow> trace;
    std::unique_ptr<TrialVideo> renderer;
    if (args.render && plan.feasible)
      renderer = std::make_unique<TrialVideo>(scene, args.out_dir + "/trial_" + std::to_string(k),
                                              executionOverlays(scene, path, T_og, plan, video), video);
    const auto start = std::chrono::steady_clock::now();
    const ExecutionResult r =
        runExecution(scene, data, path, setup.model, T_og, setup.seed_q, sc.execution.config,
                     sc.execution.controller, &trace,
                     renderer ? StepObserver([&](const mjData* d, double t) { renderer->observe(d, t); })
                              : StepObserver());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (renderer) renderer->finish(data);
    trials_csv += trialRow(k, r);
    results.push_back(r);
    nlohmann::json j = resultJson(r);
    j["trial"] = k;
    j["wall_time"] = wall;
    summary["trials"].push_back(j);
    writeFileAtomic(args.out_dir + "/trace_" + std::to_string(k) + ".csv", traceCsv(trace));
    std::cerr << "trial " << k + 1 << "/" << args.trials << ": " << r.reason << " (" << wall << " s)\n";
  }
  writeFileAtomic(args.out_dir + "/trials.csv", trials_csv);
  writeFileAtomic(args.out_dir + "/summary.json", summary.dump(2) + "\n");
  std::cerr << "wrote " << args.out_dir << "/{trials.csv,summary.json,trace_*.csv}\n";
  return results;
}

}  // namespace tov
