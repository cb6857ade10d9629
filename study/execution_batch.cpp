#include "study/execution_batch.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "core/atomic_file.hpp"
#include "renders/trial_video.hpp"
#include "study/columns.hpp"
#include "study/tov_report.hpp"

namespace tov {

namespace {

/// One trial of trials.csv and summary.json: its index and its result.
struct ExecutionTrial {
  int trial = 0;
  ExecutionResult result;
};

template <auto M>
Column<ExecutionTrial> ofResult(const char* csv, const char* json) {
  return field<&ExecutionTrial::result, M>(csv, json);
}

const Columns<ExecutionTrial> kTrialColumns = {
    field<&ExecutionTrial::trial>("trial", "trial"),
    ofResult<&ExecutionResult::refused>("refused", "refused"),
    ofResult<&ExecutionResult::grasped>("grasped", "grasped"),
    ofResult<&ExecutionResult::arrived>("arrived", "arrived"),
    ofResult<&ExecutionResult::reason>("reason", "reason").quote(),
    ofResult<&ExecutionResult::predicted_H>("predicted_H", "predicted_H"),
    ofResult<&ExecutionResult::predicted_mean_joint_speed>("predicted_mean_joint_speed_rad_s",
                                                           "predicted_mean_joint_speed"),
    ofResult<&ExecutionResult::mean_joint_speed>("mean_joint_speed_rad_s", "mean_joint_speed"),
    ofResult<&ExecutionResult::joint_speed_integral>("joint_speed_integral_rad", "joint_speed_integral"),
    ofResult<&ExecutionResult::peak_joint_speed>("peak_joint_speed_rad_s", "peak_joint_speed"),
    ofResult<&ExecutionResult::max_tcp_error>("max_tcp_error_m", "max_tcp_error"),
    ofResult<&ExecutionResult::mean_tcp_error>("mean_tcp_error_m", "mean_tcp_error"),
    ofResult<&ExecutionResult::max_slip_position>("max_slip_position_m", "max_slip_position"),
    ofResult<&ExecutionResult::max_slip_angle_deg>("max_slip_angle_deg", "max_slip_angle_deg"),
    ofResult<&ExecutionResult::final_position_error>("final_position_error_m", "final_position_error"),
    ofResult<&ExecutionResult::final_angle_error_deg>("final_angle_error_deg", "final_angle_error_deg"),
    ofResult<&ExecutionResult::joint_limit_events>("joint_limit_events", "joint_limit_events"),
    ofResult<&ExecutionResult::contact_loss_events>("contact_loss_events", "contact_loss_events"),
    ofResult<&ExecutionResult::sim_time>("sim_time_s", "sim_time"),
    ofResult<&ExecutionResult::effort_measured>("effort_measured_s", "effort_measured"),
};

std::vector<ExecutionTrial> numbered(const std::vector<ExecutionResult>& results) {
  std::vector<ExecutionTrial> trials;
  for (const ExecutionResult& r : results) trials.push_back({static_cast<int>(trials.size()), r});
  return trials;
}

// The joint cells of a trace: q1..qn and qd1..qn in chain order, n = the chain's joints.
constexpr const char* kJointCells[kMaxDof] = {"1_rad", "2_rad", "3_rad", "4_rad", "5_rad", "6_rad", "7_rad"};
constexpr const char* kJointSpeedCells[kMaxDof] = {"1_rad_s", "2_rad_s", "3_rad_s", "4_rad_s",
                                                   "5_rad_s", "6_rad_s", "7_rad_s"};

Columns<TraceRow> traceColumns(int joints) {
  if (joints < 1 || joints > kMaxDof) throw std::invalid_argument("trace: 1 to 7 joints");
  return {
      field<&TraceRow::t>("t_s"),
      field<&TraceRow::phase>("phase"),
      field<&TraceRow::s>("s"),
      field<&TraceRow::q>("q").run(kJointCells, joints),
      field<&TraceRow::qd>("qd").run(kJointSpeedCells, joints),
      field<&TraceRow::tcp>("tcp").run(kPoseCells),
      field<&TraceRow::tcp_target>("tcp_target").run(kPoseCells),
      field<&TraceRow::object>("object").run(kPoseCells),
      field<&TraceRow::tcp_error>("tcp_error_m"),
      field<&TraceRow::slip_position>("slip_position_m"),
      field<&TraceRow::slip_angle_deg>("slip_angle_deg"),
      field<&TraceRow::both_pads_in_contact>("both_pads_in_contact"),
  };
}

}  // namespace

std::string executionTrialsCsv(const std::vector<ExecutionResult>& results) {
  return csvTable(kTrialColumns, numbered(results));
}

nlohmann::json executionSummaryJson(const std::string& scenario, const Pose& T_og,
                                    const std::vector<ExecutionResult>& results) {
  nlohmann::json trials = nlohmann::json::array();
  for (const ExecutionTrial& t : numbered(results)) trials.push_back(toJson(kTrialColumns, t));
  return {{"scenario", scenario}, {"grasp", poseJson(T_og)}, {"trials", trials}};
}

std::string traceCsv(const std::vector<TraceRow>& rows, int joints) { return csvTable(traceColumns(joints), rows); }

std::vector<ExecutionResult> executeTrials(const ExecutionBatchArgs& args) {
  std::vector<ExecutionResult> results;
  if (args.trials < 1) throw ConfigError("--trials must be at least 1");
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(args.scenario, args.sets));
  const TovSetup& setup = ex.tov;
  const Scenario& sc = ex.scenario();
  const Scene& scene = ex.scene;
  const ObjectPath& path = *ex.path;
  mjData* data = ex.data.get();
  const Pose T_og = graspOption(args.grasp, sc);
  TovData plan(setup.chain, setup.model);  // the planned joint path, for the render overlays
  evaluateTov(setup.chain, setup.model, plan, T_og, setup.seed_q);

  std::vector<double> wall;  // s per trial: timing.json, so that the other files are the same every run
  const auto batch_start = std::chrono::steady_clock::now();
  const TrialVideoConfig video;
  for (int k = 0; k < args.trials; ++k) {
    std::vector<TraceRow> trace;
    std::unique_ptr<TrialVideo> renderer;
    if (args.render && plan.feasible)
      renderer = std::make_unique<TrialVideo>(scene, args.out_dir + "/trial_" + std::to_string(k),
                                              executionOverlays(scene, path, T_og, plan, video), video);
    const auto start = std::chrono::steady_clock::now();
    const ExecutionResult r = runExecution(
        scene, data, path, setup.model, T_og, setup.seed_q, sc.execution.config, sc.execution.controller, &trace,
        renderer ? StepObserver([&](const mjData* d, double t) { renderer->observe(d, t); }) : StepObserver());
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (renderer) renderer->finish(data);
    results.push_back(r);
    writeFileAtomic(args.out_dir + "/trace_" + std::to_string(k) + ".csv", traceCsv(trace, scene.chain.dof()));
    std::cerr << "trial " << k + 1 << "/" << args.trials << ": " << r.reason << " (" << wall.back() << " s)\n";
  }
  const double batch_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - batch_start).count();
  writeFileAtomic(args.out_dir + "/trials.csv", executionTrialsCsv(results));
  writeFileAtomic(args.out_dir + "/summary.json", executionSummaryJson(sc.name, T_og, results).dump(2) + "\n");
  const nlohmann::json timing = {{"wall_s", batch_wall}, {"trial_wall_s", wall}};
  writeFileAtomic(args.out_dir + "/timing.json", timing.dump(2) + "\n");
  std::cerr << "wrote " << args.out_dir << "/{trials.csv,summary.json,timing.json,trace_*.csv}\n";
  return results;
}

}  // namespace tov
