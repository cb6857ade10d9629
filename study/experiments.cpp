#include "study/experiments.hpp"

#include <filesystem>
#include <stdexcept>

#include "study/data_folder.hpp"
#include "study/experiment_parts.hpp"

namespace tov {

namespace {

// The paper's three post-grasp paths of experiment 2, in the identified scene (docs/design.md
// section 8).
const std::vector<ExperimentScenario> kExp2Paths = {{"T1", "exp2_T1"}, {"T2", "exp2_T2"}, {"T3", "exp2_T3"}};
// The same paths with the Franka Emika Panda, a 7-joint arm, in its own identified scene.
const std::vector<ExperimentScenario> kPandaPaths = {
    {"T1", "panda_exp2_T1"}, {"T2", "panda_exp2_T2"}, {"T3", "panda_exp2_T3"}};

/// A direct part.
Experiment directPart(std::string_view name, std::string_view reproduces, std::vector<ExperimentScenario> scenarios,
                      ExperimentRun run, std::vector<std::string_view> keys, bool per_scenario = false) {
  return {name, reproduces, std::move(scenarios), run, std::nullopt, nullptr, std::move(keys), per_scenario};
}

/// Haptic batches, one per path, summarised per path (summarizeHapticBatches).
Experiment hapticBatches(std::string_view name, std::string_view reproduces, std::vector<ExperimentScenario> scenarios,
                         BatchPlan plan, std::vector<std::string_view> keys) {
  return {name, reproduces, std::move(scenarios), nullptr, plan, summarizeHapticBatches, std::move(keys), true};
}

/// Batches that are their own result: no summary.
Experiment batchesOnly(std::string_view name, std::string_view reproduces, std::vector<ExperimentScenario> scenarios,
                       BatchPlan plan) {
  return {name, reproduces, std::move(scenarios), nullptr, plan, nullptr, {}, false};
}

/// Scenarios another experiment reads.
Experiment scenariosOnly(std::string_view name, std::string_view reproduces,
                         std::vector<ExperimentScenario> scenarios) {
  return {name, reproduces, std::move(scenarios), nullptr, std::nullopt, nullptr, {}, false};
}

// The keys of a haptic summary with and without the conditions `unguided` and `guided`, plus the
// paper's numbers.
const std::vector<std::string_view> kGuidedKeys = {"conditions", "H_reduction_pct", "jointvel_reduction_pct", "paper"};
const std::vector<std::string_view> kCueKeys = {"conditions", "paper"};

}  // namespace

const std::vector<Experiment>& experiments() {
  static const std::vector<Experiment> registry = {
      directPart("intuitive", "the intuitive grasp's TOV on T1-T3", kExp2Paths, runIntuitive,
                 {"feasible", "reason", "H", "mean_radius", "joint_velocity_integral", "min_singular_value",
                  "min_singular_s", "near_singularity"},
                 true),
      directPart("execution", "the intuitive grasp on T1-T3 executed by the slave alone", kExp2Paths, runExecution,
                 {"refused", "grasped", "arrived", "reason", "mean_joint_speed", "predicted_mean_joint_speed",
                  "max_tcp_error", "max_slip_position"},
                 true),
      directPart("fig2", "paper Fig. 2: 2-link arm on a vertical line", {{"", "fig2_planar_line"}}, runFigure2,
                 {"H", "mean_radius", "joint_velocity_integral"}),
      directPart("fig3", "paper Fig. 3: 2-link arm carrying a rectangle on a half circle", {{"", "fig3_planar_arc"}},
                 runFigure3,
                 {"best_mean_radius_x", "best_mean_radius", "best_joint_velocity_integral_x",
                  "best_joint_velocity_integral", "positions"}),
      directPart("exp1", "paper experiment 1 (Fig. 4): the passive follower, and the gradient ablation",
                 {{"", "exp1_follow_cues"}}, runExperiment1,
                 {"H_start", "H_end", "joint_velocity_integral_start", "joint_velocity_integral_end", "duration_s",
                  "ablation"}),
      // handpicked_placement too where the hand-picked scene's files are.
      directPart("sweep", "the scene identification: placement sweeps (beyond the paper)", kExp2Paths, runSceneSweeps,
                 {"scenario_placement", "scenario_T2", "coarse", "zoom"}),
      scenariosOnly("handpicked", "the earlier hand-picked scene, marked on the sweep maps",
                    {{"T1", "exp2_handpicked_T1"}, {"T2", "exp2_handpicked_T2"}, {"T3", "exp2_handpicked_T3"}}),
      directPart(
          "optimum", "the admissible TOV optimum of each path (beyond the paper)", kExp2Paths, runOptima,
          {"H", "joint_velocity_integral", "min_singular_value", "grasp", "intuitive_H",
           "intuitive_joint_velocity_integral", "intuitive_min_singular_value", "reduction_H_pct", "reduction_jvi_pct"},
          true),
      hapticBatches("exp2", "paper experiment 2: unguided against guided, T1-T3", kExp2Paths,
                    {&ReproduceArgs::trials, 0, /*traces*/ true, /*rendered*/ false}, kGuidedKeys),
      hapticBatches("study", "experiment 2 with many virtual operators (beyond the paper)", kExp2Paths,
                    {&ReproduceArgs::study_trials, 1000, /*traces*/ false, /*rendered*/ false}, kGuidedKeys),
      // The people and the passive followers meet the same persons (seed).
      hapticBatches("cues", "the cue laws and objectives with the virtual people (beyond the paper)",
                    {{"T1", "cues_T1"}, {"T2", "cues_T2"}, {"T3", "cues_T3"}},
                    {&ReproduceArgs::cue_trials, 2000, /*traces*/ false, /*rendered*/ false}, kCueKeys),
      hapticBatches("cues_passive",
                    "the cue laws and objectives with a passive follower from the people's grasps (beyond the paper)",
                    {{"T1", "cues_passive_T1"}, {"T2", "cues_passive_T2"}, {"T3", "cues_passive_T3"}},
                    {&ReproduceArgs::cue_trials, 2000, /*traces*/ false, /*rendered*/ false}, kCueKeys),
      // The study's virtual people (seed) with the Panda, in the Panda's scene.
      hapticBatches(
          "panda_study",
          "experiment 2 with many virtual operators on the Franka Emika Panda, a redundant arm (beyond the paper)",
          kPandaPaths, {&ReproduceArgs::study_trials, 1000, /*traces*/ false, /*rendered*/ false}, kGuidedKeys),
      // Trial 0 of experiment 2, rendered.
      batchesOnly("videos", "one video per path and condition", kExp2Paths,
                  {nullptr, 0, /*traces*/ true, /*rendered*/ true}),
  };
  return registry;
}

const Experiment& experiment(std::string_view name) {
  for (const Experiment& e : experiments())
    if (e.name == name) return e;
  throw std::out_of_range("no experiment '" + std::string(name) + "' in the registry");
}

std::string scenarioFile(const std::string& dir, std::string_view name, size_t i) {
  const Experiment& e = experiment(name);
  return (std::filesystem::path(dir) / (std::string(e.scenarios.at(i).stem) + ".yaml")).string();
}

StudyArgs scenarioBatch(const ReproduceArgs& args, const Experiment& e, size_t i) {
  StudyArgs batch;
  batch.scenario = scenarioFile(args.scenarios_dir, e.name, i);
  const std::string label(e.scenarios.at(i).label);
  batch.out_dir = args.out_dir + "/" + std::string(e.name) + (label.empty() ? "" : "/" + label);
  batch.quiet = true;
  return batch;
}

std::vector<StudyArgs> experimentBatches(const ReproduceArgs& args, const Experiment& e) {
  std::vector<StudyArgs> batches;
  if (!e.plan || (e.plan->rendered && !args.video)) return batches;
  const BatchPlan& plan = *e.plan;
  for (size_t i = 0; i < e.scenarios.size(); ++i) {
    StudyArgs batch = scenarioBatch(args, e, i);
    batch.trials = plan.trials ? args.*plan.trials : 1;
    batch.seed = args.seed + plan.seed_offset;
    batch.traces = plan.traces;
    batch.render = plan.rendered;
    if (plan.rendered) batch.video = args.video_config;
    batches.push_back(batch);
  }
  return batches;
}

std::string defaultScenariosDir() { return dataFolder() + "/scenarios"; }

}  // namespace tov
