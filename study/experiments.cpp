#include "study/experiments.hpp"

#include <filesystem>
#include <stdexcept>

#ifndef TOV_SOURCE_DIR
#define TOV_SOURCE_DIR "."
#endif

namespace tov {

namespace {

// The paper's three post-grasp paths of experiment 2, in the identified scene (docs/design.md
// section 8).
const std::vector<ExperimentScenario> kExp2Paths = {{"T1", "exp2_T1"}, {"T2", "exp2_T2"}, {"T3", "exp2_T3"}};
// The same paths with the Franka Emika Panda, a 7-joint arm, in its own identified scene.
const std::vector<ExperimentScenario> kPandaPaths = {
    {"T1", "panda_exp2_T1"}, {"T2", "panda_exp2_T2"}, {"T3", "panda_exp2_T3"}};

}  // namespace

const std::vector<Experiment>& experiments() {
  static const std::vector<Experiment> registry = {
      {"intuitive", "the intuitive grasp's TOV on T1-T3, executed by the slave alone", kExp2Paths},
      {"fig2", "paper Fig. 2: 2-link arm on a vertical line", {{"", "fig2_planar_line"}}},
      {"fig3", "paper Fig. 3: 2-link arm carrying a rectangle on a half circle", {{"", "fig3_planar_arc"}}},
      {"exp1",
       "paper experiment 1 (Fig. 4): the passive follower, and the gradient ablation",
       {{"", "exp1_follow_cues"}}},
      {"sweep", "the scene identification: placement sweeps (beyond the paper)", kExp2Paths},
      {"handpicked",
       "the earlier hand-picked scene, marked on the sweep maps",
       {{"T1", "exp2_handpicked_T1"}, {"T2", "exp2_handpicked_T2"}, {"T3", "exp2_handpicked_T3"}}},
      {"optimum", "the admissible TOV optimum of each path (beyond the paper)", kExp2Paths},
      {"exp2", "paper experiment 2: unguided against guided, T1-T3", kExp2Paths},
      {"study", "experiment 2 with many virtual operators (beyond the paper)", kExp2Paths},
      {"panda_study",
       "experiment 2 with many virtual operators on the Franka Emika Panda, a redundant arm (beyond the paper)",
       kPandaPaths},
      {"videos", "one video per path and condition", kExp2Paths},
      {"cues",
       "the cue laws and objectives with the virtual people (beyond the paper)",
       {{"T1", "cues_T1"}, {"T2", "cues_T2"}, {"T3", "cues_T3"}}},
      {"cues_passive",
       "the cue laws and objectives with a passive follower from the people's grasps (beyond the paper)",
       {{"T1", "cues_passive_T1"}, {"T2", "cues_passive_T2"}, {"T3", "cues_passive_T3"}}},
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

std::string defaultScenariosDir() { return std::string(TOV_SOURCE_DIR) + "/scenarios"; }

}  // namespace tov
