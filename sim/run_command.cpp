#include "sim/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.hpp"
#include "sim/command_support.hpp"
#include "sim/execution.hpp"
#include "sim/execution_setup.hpp"
#include "sim/haptic_batch.hpp"
#include "sim/haptic_render.hpp"
#include "sim/haptic_results.hpp"
#include "sim/scenario.hpp"
#include "sim/tov_report.hpp"
#include "sim/tov_setup.hpp"
#include "sim/trial_render.hpp"

namespace tov {

namespace {

std::string csvQuote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const char* kTrialsHeader =
    "trial,refused,grasped,arrived,reason,predicted_H,predicted_mean_joint_speed_rad_s,"
    "mean_joint_speed_rad_s,joint_speed_integral_rad,peak_joint_speed_rad_s,max_tcp_error_m,"
    "mean_tcp_error_m,max_slip_position_m,max_slip_angle_deg,final_position_error_m,"
    "final_angle_error_deg,joint_limit_events,contact_loss_events,sim_time_s,wall_time_s\n";

std::string trialRow(int k, const ExecutionResult& r, double wall) {
  std::ostringstream out;
  out.precision(10);
  out << k << "," << r.refused << "," << r.grasped << "," << r.arrived << "," << csvQuote(r.reason) << ","
      << r.predicted_H << "," << r.predicted_mean_joint_speed << "," << r.mean_joint_speed << ","
      << r.joint_speed_integral << "," << r.peak_joint_speed << "," << r.max_tcp_error << "," << r.mean_tcp_error
      << "," << r.max_slip_position << "," << r.max_slip_angle_deg << "," << r.final_position_error << ","
      << r.final_angle_error_deg << "," << r.joint_limit_events << "," << r.contact_loss_events << ","
      << r.sim_time << "," << wall << "\n";
  return out.str();
}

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

std::vector<ExecutionResult> executeTrials(const RunArgs& args) {
  {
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
      trials_csv += trialRow(k, r, wall);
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
}

std::vector<HapticTrialResult> runHapticTrials(const RunArgs& args) {
  if (args.trials < 1) throw ConfigError("--trials must be at least 1");
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(args.scenario));
  const Scenario& sc = ex.scenario();
  if (!sc.haptic.present) throw ConfigError(sc.file + ": no 'haptic' section: no haptic trials to run");
  const std::vector<HapticJob> jobs = hapticJobs(sc, args.trials);
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> wall(jobs.size(), 0.0);
  size_t finished = 0;
  auto progress = [&](size_t j, const HapticTrialResult& r, double seconds) {
    wall[j] = seconds;
    ++finished;
    writeFileAtomic(args.out_dir + "/trace_" + std::to_string(jobs[j].trial) + "_" + conditionName(jobs[j].condition) +
                        ".csv",
                    hapticTraceCsv(r.trace));
    std::cerr << "trial " << jobs[j].trial << " " << conditionName(jobs[j].condition) << " (" << finished << "/"
              << jobs.size() << "): " << r.reason << ", H " << (r.feasible ? std::to_string(r.H) : "-") << " ("
              << seconds << " s)\n";
  };
  std::vector<HapticTrialResult> results;
  if (args.render) {
    // Rendering runs on this thread, one trial at a time (one GL context).
    const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
    MjDataPtr data = makeData(ex.scene.model.get());
    for (size_t j = 0; j < jobs.size(); ++j) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::string stem = "trial_" + std::to_string(jobs[j].trial) + "_" + conditionName(jobs[j].condition);
      HapticTrialRenderer renderer(ex.scene, *ex.path, args.out_dir, stem);
      std::unique_ptr<Operator> op = makeOperator(ex, jobs[j], args.seed);
      results.push_back(runHapticTrial(ex, data.get(), cue_model, *op, jobs[j].condition,
                                       [&](const mjData* d, double t, const Cue& cue) { renderer.observe(d, t, cue); }));
      renderer.finish(data.get());
      progress(j, results.back(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  } else {
    results = runHapticBatch(ex, jobs, args.seed, args.threads, progress);
  }
  for (size_t j = 0; j < jobs.size(); ++j) {
    const std::string stem = std::to_string(jobs[j].trial) + "_" + conditionName(jobs[j].condition);
    if (!results[j].execution_trace.empty())
      writeFileAtomic(args.out_dir + "/execution_" + stem + ".csv", traceCsv(results[j].execution_trace));
  }
  writeFileAtomic(args.out_dir + "/trials.csv", hapticTrialsCsv(jobs, results));
  nlohmann::json summary = hapticSummaryJson(jobs, results);
  summary["scenario"] = sc.name;
  summary["seed"] = args.seed;
  summary["trials"] = args.trials;
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double simulated = 0.0, busy = 0.0;
  for (size_t j = 0; j < jobs.size(); ++j) {
    simulated += results[j].approach_time + results[j].execution.sim_time;
    busy += wall[j];
  }
  summary["timing"] = {{"wall_s", total},
                       {"threads", args.render ? 1 : resolveThreads(args.threads, jobs.size())},
                       {"simulated_s", simulated},
                       {"real_time_factor_per_thread", busy > 0.0 ? simulated / busy : 0.0}};
  writeFileAtomic(args.out_dir + "/summary.json", summary.dump(2) + "\n");
  std::cerr << "wrote " << args.out_dir << "/{trials.csv,summary.json,trace_*.csv,execution_*.csv} in " << total
            << " s\n";
  return results;
}

int runRun(const RunArgs& args) {
  return guardedCommand([&] {
    const Scenario sc = loadScenario(args.scenario);
    if (sc.haptic.present && !args.grasp)
      runHapticTrials(args);
    else
      executeTrials(args);
    return kExitOk;
  });
}

}  // namespace tov
