#include "config/tov_setup.hpp"

#include "core/joint_path.hpp"
#include "sim/chain_from_mjcf.hpp"

namespace tov {

TovSetup makeTovSetup(const Scenario& scenario) {
  TovSetup setup;
  setup.scenario = scenario;
  setup.mj_model = loadModel(scenario.robot.model);
  setup.chain = chainFromMjcf(setup.mj_model.get(), scenario.robot.tcp_site, scenario.robot.flange_site);
  const int dof = setup.chain.dof();
  if (static_cast<int>(scenario.robot.seed_q.size()) != dof) {
    throw ConfigError(scenario.file + ": robot.seed_q_deg has " + std::to_string(scenario.robot.seed_q.size()) +
                      " values but the chain to '" + scenario.robot.tcp_site + "' has " + std::to_string(dof) +
                      " joints");
  }
  setup.seed_q = VecQ::Map(scenario.robot.seed_q.data(), dof);
  // Square, or a 7-joint arm with the spatial task (the joint path's redundant resolution).
  if (!jointResolution(setup.chain, scenario.tov.task)) {
    throw ConfigError(scenario.file + ": tov.task has " + std::to_string(scenario.tov.task.size) +
                      " components but the robot has " + std::to_string(dof) +
                      " joints (TOV needs a square Jacobian, or 7 joints and the spatial task)");
  }
  // Per-joint lists: as many values as the chain has joints.
  auto perJoint = [&](const char* key, size_t size, bool empty_ok) {
    if ((empty_ok && size == 0) || static_cast<int>(size) == dof) return;
    throw ConfigError(scenario.file + ": " + key + " has " + std::to_string(size) + " values but the chain to '" +
                      scenario.robot.tcp_site + "' has " + std::to_string(dof) + " joints");
  };
  perJoint("effort.weights", scenario.effort.weights.size(), true);
  if (scenario.execution.present)
    perJoint("execution.max_joint_speed", scenario.execution.controller.max_joint_speed.size(), false);
  setup.model = makeTovModel(*makeObjectPath(scenario), scenario.tov);
  return setup;
}

}  // namespace tov
