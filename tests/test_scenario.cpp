// Strict scenario loading: every mistake is one clear error with file:line:column.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

const char* kValid = R"(name: test
robot:
  model: MODEL
  seed_q_deg: [0, -60, 150, 0, 60, 0]
object:
  size: [0.2, 0.05, 0.05]
  pose: [0.6, -0.1, 0.025, 1, 0, 0, 0]
path:
  type: screw
  translation: [0, 0.35, 0.15]
grasp: [0, 0, 0, 0, 0, 1, 0]
)";

class ScenarioFile : public ::testing::Test {
 protected:
  std::string write(std::string text) {
    const std::string model = test::sourcePath("models/viper_s850.xml");
    const auto pos = text.find("MODEL");
    if (pos != std::string::npos) text.replace(pos, 5, model);
    // One name per process and file: ctest runs the tests of this binary in parallel processes.
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("tov_scenario_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) +
                               ".yaml")).string();
    std::ofstream(file) << text;
    return file;
  }
  /// The ConfigError message of loading `text`.
  std::string errorOf(const std::string& text) {
    const std::string file = write(text);
    try {
      makeTovSetup(loadScenario(file));
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(file, 0), 0u) << "message must start with the file: " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
      return msg.substr(file.size());
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
  }
  int counter_ = 0;
};

TEST_F(ScenarioFile, ValidFileLoadsWithDefaults) {
  const Scenario sc = loadScenario(write(kValid));
  EXPECT_EQ(sc.name, "test");
  EXPECT_EQ(sc.tov.samples, 100);
  EXPECT_EQ(sc.path.type, "screw");
  EXPECT_NEAR(sc.robot.seed_q[1], -M_PI / 3, 1e-15);
}

TEST_F(ScenarioFile, HapticSectionOverridesOnlyWhatItNames) {
  // cue_tov inherits the top-level tov options and changes only the keys it names; an operator
  // file's omitted keys keep the code's defaults (angles in radians).
  const std::string human = write("noise:\n  reaction_delay: 0.2\n");
  const Scenario sc = loadScenario(write(std::string(kValid) +
                                         "tov:\n  gradient: paper\n  quadrature: simpson\n  samples: 51\n"
                                         "execution:\n  scene: MODEL\n"
                                         "haptic:\n  human: " + human + "\n  cue_tov:\n    samples: 21\n"));
  ASSERT_TRUE(sc.haptic.present);
  EXPECT_EQ(sc.haptic.cue_tov.samples, 21);
  EXPECT_EQ(sc.haptic.cue_tov.gradient, GradientMethod::kPaper);
  EXPECT_EQ(sc.haptic.cue_tov.quadrature, Quadrature::kSimpson);
  EXPECT_TRUE(sc.haptic.cue_tov.joint_limits);
  EXPECT_NEAR(sc.haptic.human.noise.reaction_delay, 0.2, 1e-15);
  EXPECT_EQ(sc.haptic.human.noise.grasp_spread_angle, HumanNoise{}.grasp_spread_angle);
  EXPECT_EQ(sc.haptic.human_file, human);
}

TEST_F(ScenarioFile, UnknownKeyIsAnErrorWithPosition) {
  const std::string msg = errorOf(replaced(kValid, "  type: screw\n", "  type: screw\n  speling: 3\n"));
  EXPECT_EQ(msg, ":10:3: unknown key 'path.speling'");
}

TEST_F(ScenarioFile, MissingKeyIsAnError) {
  const std::string msg = errorOf(replaced(kValid, "grasp: [0, 0, 0, 0, 0, 1, 0]\n", ""));
  EXPECT_NE(msg.find("missing key 'grasp'"), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind(":1:1:", 0), 0u) << msg;
}

TEST_F(ScenarioFile, WrongTypeIsAnError) {
  const std::string msg = errorOf(replaced(kValid, "[0.2, 0.05, 0.05]", "[0.2, wide, 0.05]"));
  EXPECT_EQ(msg, ":6:15: 'object.size' must be a number");
}

TEST_F(ScenarioFile, NonUnitQuaternionIsAnError) {
  const std::string msg = errorOf(replaced(kValid, "grasp: [0, 0, 0, 0, 0, 1, 0]", "grasp: [0, 0, 0, 0, 0, 2, 0]"));
  EXPECT_NE(msg.find(":11:8: 'grasp': quaternion"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, ImpossibleValuesAreErrors) {
  EXPECT_NE(errorOf(replaced(kValid, "[0.2, 0.05, 0.05]", "[0.2, -0.05, 0.05]")).find("positive"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "translation: [0, 0.35, 0.15]", "translation: [0, 0, 0]")).find("does not move"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "tov:\n  samples: 1\n").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "tov:\n  quadrature: simpson\n").find("odd"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "tov:\n  gradient: fancy\n").find("one of exact, paper, none"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "[0, -60, 150, 0, 60, 0]", "[0, -60, 150]")).find("3 values"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "0.025, 1, 0, 0, 0]", "0.025, 1, 0, 0, .nan]")).find("finite"),
            std::string::npos);
}

TEST_F(ScenarioFile, DuplicateKeysAndSyntaxErrorsAreErrors) {
  EXPECT_NE(errorOf(std::string(kValid) + "name: again\n").find("duplicate key 'name'"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "path:\n", "path: [\n")).find("YAML syntax error"), std::string::npos);
}

TEST_F(ScenarioFile, AComplexKeyIsAnErrorWithPosition) {
  // Found by fuzz/fuzz_scenario: "? key" makes a key that is not a plain name; yaml-cpp's own
  // "bad conversion" used to escape the strict loader.
  EXPECT_NE(errorOf(std::string(kValid) + "? [a, b]\n: 1\n").find("a key must be a plain name"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "path:\n", "? path:\n")).find("a key must be a plain name"), std::string::npos);
}

TEST_F(ScenarioFile, AFolderWhereAFileBelongsIsAnError) {
  // Found by fuzz/fuzz_scenario: an empty file key (device:, human:) resolves to the scenario's own
  // folder, which opened as a stream and failed when read, escaping as std::ios_base::failure.
  const std::string folder = std::filesystem::temp_directory_path().string();
  try {
    loadYamlFile(folder);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": not a file");
  }
}

TEST_F(ScenarioFile, MissingModelFileIsAModelError) {
  const std::string file = write(replaced(kValid, "model: MODEL", "model: /no/such/robot.xml"));
  EXPECT_THROW(makeTovSetup(loadScenario(file)), ModelError);
}

TEST(ParsePose, AcceptsSpacesAndCommasRejectsTheRest) {
  EXPECT_EQ(parsePose("0.1 0.2 0.3 1 0 0 0", "--grasp")[0], 0.1);
  EXPECT_EQ(parsePose("[0.1, 0.2, 0.3, 0, 0, 1, 0]", "--grasp")[5], 1.0);
  EXPECT_THROW(parsePose("0.1 0.2 0.3 1 0 0", "--grasp"), ConfigError);
  EXPECT_THROW(parsePose("0.1 0.2 0.3 1 0 0 x", "--grasp"), ConfigError);
  EXPECT_THROW(parsePose("0 0 0 1 1 0 0", "--grasp"), ConfigError);
  EXPECT_THROW(parsePose("0 0 nan 1 0 0 0", "--grasp"), ConfigError);
}

}  // namespace
}  // namespace tov
