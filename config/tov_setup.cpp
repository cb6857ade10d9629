#include "config/tov_setup.hpp"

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
  if (dof != scenario.tov.task.size) {
    throw ConfigError(scenario.file + ": tov.task has " + std::to_string(scenario.tov.task.size) +
                      " components but the robot has " + std::to_string(dof) + " joints (TOV needs a square Jacobian)");
  }
  setup.model = makeTovModel(*makeObjectPath(scenario), scenario.tov);
  return setup;
}

}  // namespace tov
