// Every scenario file loads and runs (a registry smoke test, in the manner of MJPC's): the TOV
// evaluation of its grasp, and, shortened, its MuJoCo execution or haptic trial.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/execution_setup.hpp"
#include "sim/haptic_batch.hpp"
#include "sim/scenario.hpp"
#include "sim/tov_setup.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

std::vector<std::string> scenarioFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("scenarios")))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class ScenarioSmoke : public test::MujocoTest {};

TEST_F(ScenarioSmoke, EveryScenarioLoadsAndRuns) {
  const std::vector<std::string> files = scenarioFiles();
  // One per paper figure and experiment (tovsim reproduce runs these), and the execution ones.
  for (const char* name : {"fig2_planar_line", "fig3_planar_arc", "exp1_follow_cues", "exp2_T1", "exp2_T2",
                           "exp2_T3", "execute_T1", "execute_T2", "execute_T3"})
    EXPECT_NE(std::find_if(files.begin(), files.end(),
                           [&](const std::string& f) { return f.find(std::string(name) + ".yaml") != std::string::npos; }),
              files.end())
        << name;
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
      const ExecutionSetup ex = makeExecutionSetup(sc);
      const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
      for (CueCondition c : sc.haptic.conditions) {
        const std::unique_ptr<Operator> op = makeOperator(ex, HapticJob{0, c}, 1);
        const HapticTrialResult r = runHapticTrial(ex, ex.data.get(), cue_model, *op, c);
        EXPECT_NEAR(r.approach_time, 0.3, 1e-9);
        EXPECT_FALSE(r.trace.empty());
      }
      expectNoDataWarnings(ex.data.get());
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

}  // namespace
}  // namespace tov
