#include "sim/execution_setup.hpp"

namespace tov {

ExecutionSetup makeExecutionSetup(const Scenario& scenario) {
  if (!scenario.execution.present)
    throw ConfigError(scenario.file + ": no 'execution' section: nothing to execute");
  ExecutionSetup s;
  s.tov = makeTovSetup(scenario);
  s.scene = loadScene(scenario.execution.scene, scenario.execution.object_body, scenario.robot.tcp_site);
  s.path = makeObjectPath(scenario);
  s.data = makeData(s.scene.model.get());
  return s;
}

}  // namespace tov
