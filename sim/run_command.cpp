#include "sim/run_command.hpp"

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.hpp"
#include "sim/command_support.hpp"
#include "sim/csv.hpp"
#include "sim/execution.hpp"
#include "sim/execution_setup.hpp"
#include "sim/haptic_study.hpp"
#include "sim/scenario.hpp"
#include "sim/tov_report.hpp"
#include "sim/tov_setup.hpp"
#include "sim/trial_render.hpp"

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

namespace {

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

/// The shard of this run: --shard K/N, else a Slurm job array's task (SLURM_ARRAY_TASK_ID among
/// SLURM_ARRAY_TASK_COUNT tasks, counted from SLURM_ARRAY_TASK_MIN), else the whole batch.
void shardFromArgs(const RunArgs& args, int& index, int& count) {
  index = 0;
  count = 1;
  if (args.shard) {
    parseShard(*args.shard, "--shard", index, count);
    return;
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* n = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !n) return;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  try {
    const int k = std::stoi(id) - (min ? std::stoi(min) : 0);
    parseShard(std::to_string(k) + "/" + n, "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT", index, count);
  } catch (const std::logic_error&) {
    throw ConfigError(std::string("SLURM_ARRAY_TASK_ID/COUNT are not numbers: '") + id + "', '" + n + "'");
  }
}

}  // namespace

std::vector<ExecutionResult> executeTrials(const RunArgs& args) {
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
  for (int k = 0; k < args.trials; ++k) {
    std::vector<TraceRow> trace;
    std::unique_ptr<TrialRenderer> renderer;
    if (args.render && plan.feasible)
      renderer = std::make_unique<TrialRenderer>(scene, path, T_og, plan, args.out_dir, k);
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

int runRun(const RunArgs& args) {
  return guardedCommand([&] {
    const Scenario sc = loadScenario(args.scenario);
    if (sc.haptic.present && !args.grasp) {
      StudyArgs study;
      study.scenario = args.scenario;
      study.out_dir = args.out_dir;
      study.trials = args.trials;
      study.seed = args.seed;
      study.threads = args.threads;
      study.render = args.render;
      study.traces = args.traces;
      shardFromArgs(args, study.shard_index, study.shard_count);
      runStudy(study);
    } else
      executeTrials(args);
    return kExitOk;
  });
}

}  // namespace tov
