// MuJoCo's fatal errors (mju_error) become a MujocoError: in a batch the trial fails with
// MuJoCo's message and the other trials still run, instead of MuJoCo ending the process.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "mujoco_test.hpp"
#include "study/haptic_batch.hpp"
#include "test_files.hpp"

namespace tov {
namespace {

namespace fs = std::filesystem;

using tov::test::fileText;

class MujocoErrors : public test::MujocoTest {};

TEST_F(MujocoErrors, AnExhaustedStackThrowsAndTheDataCanBeResetAndReused) {
  // 100 stack fields: enough for the compiler's pass with the box in the air, not for a step with
  // the box's four contacts on the plane.
  const MjModelPtr small = loadModelFromString(R"(
    <mujoco><size nstack="100"/><worldbody><geom type="plane" size="1 1 0.1"/>
      <body pos="0 0 0.5"><freejoint/><geom type="box" size="0.05 0.05 0.05" mass="1"/></body>
    </worldbody></mujoco>)");
  MjDataPtr d = makeData(small.get());
  d->qpos[2] = 0.04;
  try {
    mj_step(small.get(), d.get());
    FAIL() << "no MuJoCo error";
  } catch (const MujocoError& e) {
    EXPECT_EQ(std::string(e.what()), "MuJoCo error: Stack overflow");
  }
  // The same process goes on: another model steps normally.
  const MjModelPtr normal = loadModelFromString(R"(
    <mujoco><worldbody><body><freejoint/><geom type="sphere" size="0.1"/></body></worldbody></mujoco>)");
  MjDataPtr d2 = makeData(normal.get());
  mj_resetData(normal.get(), d2.get());
  for (int k = 0; k < 10; ++k) mj_step(normal.get(), d2.get());
  EXPECT_LT(d2->qpos[2], 0.0);  // it fell
}

TEST(MujocoModelErrors, AParseErrorIsOneLine) {
  // MuJoCo's XML parser reports over several lines; the command line prints one.
  try {
    loadModelFromString("<mujoco><worldbody><body></mujoco>");
    FAIL() << "no ModelError";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos) << what;
  }
}

TEST_F(MujocoErrors, InABatchEachTrialFailsWithTheMessageAndTheBatchFinishes) {
  // The table-top scene with the smallest mjData stack it compiles with (the compiler's own
  // forward pass, at rest): a trial needs more (the gripper's contacts) and hits mju_error.
  const fs::path dir = fs::temp_directory_path() / ("tov_mujoco_error_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(test::sourcePath("models/viper_s850_robot.xml"), dir / "viper_s850_robot.xml",
                fs::copy_options::overwrite_existing);
  const std::string scene = fileText(test::sourcePath("models/scene_tabletop.xml"));
  int nstack = 100;
  for (;; nstack += 50) {
    ASSERT_LT(nstack, 20000) << "the scene never compiled";
    std::ofstream(dir / "scene.xml") << std::regex_replace(
        scene, std::regex(R"(<include file="viper_s850_robot.xml"/>)"),
        "<include file=\"viper_s850_robot.xml\"/><size nstack=\"" + std::to_string(nstack) + "\"/>");
    try {
      loadModel((dir / "scene.xml").string());
      break;
    } catch (const ModelError&) {
    }
  }
  std::ofstream(dir / "scenario.yaml") << "base: " << test::sourcePath("scenarios/exp2_T3.yaml") << "\n"
                                       << "execution:\n  scene: scene.xml\n";

  const ExecutionSetup ex = makeExecutionSetup(loadScenario((dir / "scenario.yaml").string()));
  const std::vector<HapticTrialResult> results = runHapticBatch(ex, hapticJobs(ex.scenario(), 2), 1, 2);
  ASSERT_EQ(results.size(), 4u);
  for (const HapticTrialResult& r : results) {
    EXPECT_FALSE(r.executed);
    EXPECT_EQ(r.reason, "error: MuJoCo error: Stack overflow") << "nstack " << nstack;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tov
