// The intuitive grasp on T1-T3 executed by the slave alone, in MuJoCo (DIR/execution/T*/).
#include "study/columns.hpp"
#include "study/execution_batch.hpp"
#include "study/experiment_parts.hpp"

namespace tov {

namespace {

/// The summary's keys of an execution: what it measured.
const Columns<ExecutionResult> kExecutionColumns = {
    field<&ExecutionResult::refused>(nullptr, "refused"),
    field<&ExecutionResult::grasped>(nullptr, "grasped"),
    field<&ExecutionResult::arrived>(nullptr, "arrived"),
    field<&ExecutionResult::reason>(nullptr, "reason"),
    field<&ExecutionResult::mean_joint_speed>(nullptr, "mean_joint_speed"),
    field<&ExecutionResult::predicted_mean_joint_speed>(nullptr, "predicted_mean_joint_speed"),
    field<&ExecutionResult::max_tcp_error>(nullptr, "max_tcp_error"),
    field<&ExecutionResult::max_slip_position>(nullptr, "max_slip_position"),
};

}  // namespace

nlohmann::json runExecution(const ReproduceArgs& args) {
  const Experiment& execution = experiment("execution");
  nlohmann::json j;
  for (size_t i = 0; i < execution.scenarios.size(); ++i) {
    const std::string path(execution.scenarios[i].label);
    // In the exp2 scene (the box where exp2_T*.yaml put it), the intuitive grasp: top-down at its centre.
    ExecutionBatchArgs run;
    run.scenario = scenarioFile(args.scenarios_dir, execution.name, i);
    run.grasp = "0 0 0 0 0 1 0";
    run.out_dir = args.out_dir + "/" + std::string(execution.name) + "/" + path;
    j[path] = toJson(kExecutionColumns, executeTrials(run).front());
  }
  return j;
}

}  // namespace tov
