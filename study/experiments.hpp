// The experiment registry: every experiment `tovsim reproduce` runs, what of the paper it
// reproduces and the scenario files it reads. reproduce takes its scenario files from here, and
// the smoke test (tests/test_scenarios_smoke.cpp) checks and runs every one of them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tov {

/// One scenario of an experiment: the label it has in the results ("T1", or "" for a single
/// one) and the file's stem in the scenarios folder.
struct ExperimentScenario {
  std::string_view label;
  std::string_view stem;
};

struct Experiment {
  std::string_view name;        ///< its output folder under reproduce's DIR, and its key in summary.json
  std::string_view reproduces;  ///< what of the paper (or beyond it), in a few words
  std::vector<ExperimentScenario> scenarios;
};

/// All experiments, in the order `tovsim reproduce` runs them.
const std::vector<Experiment>& experiments();

/// The experiment called `name`. Throws std::out_of_range naming it if there is none.
const Experiment& experiment(std::string_view name);

/// The file of scenario `i` of experiment `name` in the folder `dir`.
std::string scenarioFile(const std::string& dir, std::string_view name, size_t i = 0);

/// The scenarios/ folder of the source tree this binary was built from.
std::string defaultScenariosDir();

}  // namespace tov
