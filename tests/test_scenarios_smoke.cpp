// Every scenario file loads and runs (a registry smoke test, in the manner of MJPC's): the TOV
// evaluation of its grasp, and, shortened, its MuJoCo execution or haptic trial. Likewise every
// registered operator (operators/operator_registry.hpp), named in a scenario, runs a haptic trial.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "mujoco_test.hpp"
#include "study/experiments.hpp"
#include "study/haptic_batch.hpp"
#include "study/haptic_study.hpp"

namespace tov {
namespace {

std::vector<std::string> scenarioFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("scenarios")))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class ScenarioSmoke : public test::MujocoTest {
 protected:
  /// Runs the haptic trial of every condition of `sc` (its approach shortened by the caller) and
  /// checks its length and trace; `check` (if given) sees each result and its operator.
  void expectShortTrials(const Scenario& sc, double approach_time,
                         const std::function<void(const HapticTrialResult&, const Operator&)>& check = nullptr) {
    const ExecutionSetup ex = makeExecutionSetup(sc);
    const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
    for (CueCondition c : sc.haptic.conditions) {
      const std::unique_ptr<Operator> op = makeOperator(ex, HapticJob{0, c}, 1);
      const HapticTrialResult r = runHapticTrial(hapticTrialSetup(ex), ex.data.get(), cue_model, *op, c);
      EXPECT_NEAR(r.approach_time, approach_time, 1e-9);
      EXPECT_FALSE(r.trace.empty());
      if (check && !r.trace.empty()) check(r, *op);
    }
    expectNoDataWarnings(ex.data.get());
  }
};

TEST_F(ScenarioSmoke, EveryScenarioLoadsAndRuns) {
  const std::vector<std::string> files = scenarioFiles();
  // Every scenario of the experiment registry (tovsim reproduce runs these) is among them.
  const std::string dir = test::sourcePath("scenarios");
  for (const Experiment& e : experiments())
    for (size_t i = 0; i < e.scenarios.size(); ++i)
      EXPECT_NE(std::find(files.begin(), files.end(), scenarioFile(dir, e.name, i)), files.end())
          << e.name << ": " << e.scenarios[i].stem;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    Scenario sc = loadScenario(file);
    const TovSetup setup = makeTovSetup(sc);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, poseFromArray(sc.grasp), setup.seed_q);
    EXPECT_TRUE(data.feasible || data.reason != Infeasibility::kNone);
    if (!sc.execution.present) continue;
    if (sc.haptic.present) {
      sc.haptic.loop.duration = 0.3;  // s of approach
      sc.haptic.execute = false;
      expectShortTrials(sc, 0.3);
    } else {
      sc.execution.config.duration = 0.5;
      const ExecutionSetup ex = makeExecutionSetup(sc);
      const ExecutionResult r = runExecution(ex.scene, ex.data.get(), *ex.path, ex.tov.model, poseFromArray(sc.grasp),
                                             ex.tov.seed_q, sc.execution.config, sc.execution.controller, nullptr);
      EXPECT_TRUE(r.refused || r.sim_time > 0.5) << r.reason;
      expectNoDataWarnings(ex.data.get());
    }
  }
}

TEST_F(ScenarioSmoke, EditingABaseMakesADifferentBatch) {
  // A batch's identity covers every file its scenario read: resuming after a base changed would
  // mix trials of two scenarios.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tov_base_batch_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path base = dir / "base.yaml";
  std::ofstream(base) << "base: " << test::sourcePath("scenarios/exp2_T1.yaml") << "\n"
                      << "haptic:\n  max_approach_time: 0.3\n  execute: false\n";
  std::ofstream(dir / "derived.yaml") << "base: base.yaml\nname: derived\n";
  StudyArgs args;
  args.scenario = (dir / "derived.yaml").string();
  args.out_dir = (dir / "out").string();
  args.threads = 1;
  args.quiet = true;
  args.traces = false;
  EXPECT_EQ(runStudy(args).ran, 2);
  EXPECT_EQ(runStudy(args).resumed, 2);
  std::ofstream(base, std::ios::app) << "# an edit\n";
  EXPECT_THROW(runStudy(args), ConfigError);
  fs::remove_all(dir);
}

TEST_F(ScenarioSmoke, EveryRegisteredOperatorRunsAHapticTrial) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tov_operator_smoke_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const OperatorEntry& e : kOperators) {
    SCOPED_TRACE(e.name);
    // The name as a scenario spells it, through the loader.
    const fs::path file = dir / (std::string(e.name) + ".yaml");
    std::ofstream(file) << "base: " << test::sourcePath("scenarios/exp2_T1.yaml") << "\n"
                        << "haptic:\n  operator: " << e.name << "\n  max_approach_time: 0.3\n  execute: false\n";
    const Scenario sc = loadScenario(file.string());
    ASSERT_EQ(sc.haptic.op, e.kind);
    expectShortTrials(sc, 0.3, [](const HapticTrialResult& r, const Operator& op) {
      EXPECT_EQ(r.trace.back().operator_phase, op.state().phase);  // the trace shows this operator
    });
  }
  fs::remove_all(dir);
}

TEST(ExperimentRegistry, NamesAreUniqueAndLookupsFailClearly) {
  std::vector<std::string_view> names;
  for (const Experiment& e : experiments()) {
    EXPECT_FALSE(e.scenarios.empty()) << e.name;
    EXPECT_EQ(&experiment(e.name), &e);
    names.push_back(e.name);
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  for (const char* name : {"fig2", "fig3", "exp1", "exp2", "panda_study"}) EXPECT_NO_THROW(experiment(name)) << name;
  try {
    experiment("exp9");
    FAIL() << "no error";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("exp9"), std::string::npos);
  }
  EXPECT_THROW(scenarioFile("x", "fig2", 1), std::out_of_range);
  EXPECT_EQ(scenarioFile("/s", "exp2", 1), "/s/exp2_T2.yaml");
  EXPECT_EQ(scenarioFile("/s", "panda_study", 1), "/s/panda_exp2_T2.yaml");
}

}  // namespace
}  // namespace tov
