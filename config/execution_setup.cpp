#include "config/execution_setup.hpp"

namespace tov {

namespace {

/// The scene's object body. Throws ConfigError if it has none.
int objectBody(const Scenario& sc, const mjModel* scene_model) {
  const int body = mj_name2id(scene_model, mjOBJ_BODY, sc.execution.object_body.c_str());
  if (body < 0) throw ConfigError(sc.file + ": execution.scene has no body named '" + sc.execution.object_body + "'");
  return body;
}

}  // namespace

ExecutionSetup makeExecutionSetup(const Scenario& scenario) {
  if (!scenario.execution.present) throw ConfigError(scenario.file + ": no 'execution' section: nothing to execute");
  ExecutionSetup s;
  s.tov = makeTovSetup(scenario);
  s.scene = loadScene(scenario.execution.scene, scenario.execution.object_body, scenario.robot.tcp_site);
  s.path = makeObjectPath(scenario);
  s.data = makeData(s.scene.model.get());
  const mjModel* scene = s.scene.model.get();
  s.costs = makeGraspCosts(scenario.costs, graspCostContext(s.tov, *s.path, s.tov.model, scene, scenario.effort),
                           scenario.file);
  if (scenario.haptic.present) {
    std::vector<GraspCostKind> cue_kinds;
    for (CueCondition c : scenario.haptic.conditions)
      for (GraspCostKind k : conditionLoop(scenario.haptic.loop, c).cue_objective.costs)
        if (graspCostEntry(k).cue_key && !namesCost(cue_kinds, k)) cue_kinds.push_back(k);
    const TovModel cue_model = makeTovModel(*s.path, scenario.haptic.cue_tov);
    EffortOptions cue_effort = scenario.effort;
    cue_effort.steps = scenario.effort.cue_steps;
    s.cue_costs =
        makeGraspCosts(cue_kinds, graspCostContext(s.tov, *s.path, cue_model, scene, cue_effort), scenario.file);
  }
  return s;
}

GraspCostContext graspCostContext(const TovSetup& tov, const ObjectPath& path, const TovModel& model,
                                  const mjModel* scene_model, const EffortOptions& effort) {
  const Scenario& sc = tov.scenario;
  GraspCostContext c{tov.chain, path, model, tov.mj_model.get(), std::nullopt, effort, sc.execution.config.duration};
  if (scene_model) c.object = carriedObjectOfBody(scene_model, objectBody(sc, scene_model));
  return c;
}

std::vector<OwnedCost> makeGraspCosts(const std::vector<GraspCostKind>& kinds, const GraspCostContext& context,
                                      const std::string& file) {
  std::vector<OwnedCost> costs;
  for (GraspCostKind k : kinds) {
    try {
      costs.push_back({k, graspCostEntry(k).make(context)});
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file + ": " + e.what());
    }
  }
  return costs;
}

EffortModel makeEffortModel(const TovSetup& tov, const mjModel* scene_model) {
  return makeEffortModel(tov, scene_model, tov.scenario.effort);
}

EffortModel makeEffortModel(const TovSetup& tov, const mjModel* scene_model, const EffortOptions& options) {
  const Scenario& sc = tov.scenario;
  if (!sc.execution.present)
    throw ConfigError(sc.file + ": the torque effort needs an 'execution' section (the scene and the object's mass)");
  try {
    return makeEffortModel(tov.mj_model.get(), tov.chain, *makeObjectPath(sc),
                           carriedObjectOfBody(scene_model, objectBody(sc, scene_model)), options,
                           sc.execution.config.duration);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(sc.file + ": " + e.what());
  }
}

EffortModel makeEffortModel(const TovSetup& tov) {
  if (!tov.scenario.execution.present)
    throw ConfigError(tov.scenario.file +
                      ": the torque effort needs an 'execution' section (the scene and the object's mass)");
  const MjModelPtr scene = loadModel(tov.scenario.execution.scene);
  return makeEffortModel(tov, scene.get());
}

GraspAdmissibility scenarioAdmissibility(const Scenario& scenario, const Pose& T_ro0) {
  const HapticScenario& h = scenario.haptic;
  const Vec3 size(scenario.object.size[0], scenario.object.size[1], scenario.object.size[2]);
  return makeGraspAdmissibility(size, T_ro0, h.table_z, h.gripper, h.admissibility);
}

GraspAdmissibility makeAdmissibility(const ExecutionSetup& ex) {
  return scenarioAdmissibility(ex.scenario(), ex.path->sample(0.0).T_ro);
}

HapticTrialSetup hapticTrialSetup(const ExecutionSetup& ex) { return hapticTrialSetup(ex, ex.scenario().haptic); }

HapticTrialSetup hapticTrialSetup(const ExecutionSetup& ex, const HapticScenario& haptic) {
  const Scenario& sc = ex.scenario();
  return {ex.scene,
          *ex.path,
          ex.tov.model,
          ex.tov.seed_q,
          haptic,
          sc.execution.config,
          sc.execution.controller,
          makeAdmissibility(ex),
          namedCosts(ex.costs),
          cueCostsByKind(ex.cue_costs)};
}

}  // namespace tov
