#include "config/execution_setup.hpp"

namespace tov {

ExecutionSetup makeExecutionSetup(const Scenario& scenario) {
  if (!scenario.execution.present) throw ConfigError(scenario.file + ": no 'execution' section: nothing to execute");
  ExecutionSetup s;
  s.tov = makeTovSetup(scenario);
  s.scene = loadScene(scenario.execution.scene, scenario.execution.object_body, scenario.robot.tcp_site);
  s.path = makeObjectPath(scenario);
  s.data = makeData(s.scene.model.get());
  return s;
}

GraspAdmissibility makeAdmissibility(const ExecutionSetup& ex) {
  const Scenario& sc = ex.scenario();
  const HapticScenario& h = sc.haptic;
  const Vec3 size(sc.object.size[0], sc.object.size[1], sc.object.size[2]);
  return makeGraspAdmissibility(size, ex.path->sample(0.0).T_ro, h.table_z, h.gripper, h.admissibility);
}

HapticTrialSetup hapticTrialSetup(const ExecutionSetup& ex) {
  const Scenario& sc = ex.scenario();
  return {ex.scene,
          *ex.path,
          ex.tov.model,
          ex.tov.seed_q,
          sc.haptic,
          sc.execution.config,
          sc.execution.controller,
          makeAdmissibility(ex)};
}

}  // namespace tov
