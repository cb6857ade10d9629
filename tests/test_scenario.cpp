// Strict scenario loading: every mistake is one clear error with file:line:column naming the key,
// and `base:` files merge into the scenario that names them.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/key_list_archive.hpp"
#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

namespace fs = std::filesystem;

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
  void SetUp() override {
    // One folder per process and test: ctest runs the tests of this binary in parallel processes.
    dir_ = fs::temp_directory_path() / ("tov_scenario_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes `text` (MODEL replaced by the Viper's MJCF) to `name` in the test's folder.
  std::string writeAt(const std::string& name, std::string text) {
    const auto pos = text.find("MODEL");
    if (pos != std::string::npos) text.replace(pos, 5, test::sourcePath("models/viper_s850.xml"));
    const fs::path file = dir_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }
  std::string write(const std::string& text) { return writeAt("s" + std::to_string(counter_++) + ".yaml", text); }

  /// The ConfigError message of loading `file`, which must start with `blamed` (one line).
  static std::string errorOfFile(const std::string& file, const std::string& blamed) {
    try {
      makeTovSetup(loadScenario(file));
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(blamed, 0), 0u) << "message must start with " << blamed << ": " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
      return msg.rfind(blamed, 0) == 0 ? msg.substr(blamed.size()) : msg;
    }
    ADD_FAILURE() << "no error for " << file;
    return "";
  }
  /// The ConfigError message of loading `text`, after the file name.
  std::string errorOf(const std::string& text) {
    const std::string file = write(text);
    return errorOfFile(file, file);
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    return text.replace(pos, from.size(), to);
  }

  fs::path dir_;
  int counter_ = 0;
};

TEST_F(ScenarioFile, ValidFileLoadsWithDefaults) {
  const std::string file = write(kValid);
  const Scenario sc = loadScenario(file);
  EXPECT_EQ(sc.name, "test");
  EXPECT_EQ(sc.tov.samples, 100);
  EXPECT_EQ(sc.path.type, PathType::kScrew);
  EXPECT_EQ(sc.robot.tcp_site, "tcp");
  EXPECT_EQ(sc.robot.seed_q[1], degToRad(-60.0));
  EXPECT_FALSE(sc.execution.present);
  EXPECT_FALSE(sc.haptic.present);
  EXPECT_EQ(sc.files, std::vector<std::string>{file});
}

TEST_F(ScenarioFile, HapticSectionOverridesOnlyWhatItNames) {
  // cue_tov inherits the top-level tov options and changes only the keys it names; an operator
  // file deriving from the shipped one changes only what it names (angles in radians).
  const std::string shipped = test::sourcePath("scenarios/operators/noise_human.yaml");
  const std::string human = writeAt("person.yaml", "base: " + shipped + "\nnoise:\n  reaction_delay: 0.2\n");
  const std::string file = write(std::string(kValid) +
                                 "tov:\n  gradient: paper\n  quadrature: simpson\n  samples: 51\n"
                                 "execution:\n  scene: MODEL\n"
                                 "haptic:\n  max_approach_time: 3\n  human: person.yaml\n"
                                 "  cue_tov:\n    samples: 21\n");
  const Scenario sc = loadScenario(file);
  ASSERT_TRUE(sc.haptic.present);
  EXPECT_EQ(sc.haptic.cue_tov.samples, 21);
  EXPECT_EQ(sc.haptic.cue_tov.gradient, GradientMethod::kPaper);
  EXPECT_EQ(sc.haptic.cue_tov.quadrature, Quadrature::kSimpson);
  EXPECT_TRUE(sc.haptic.cue_tov.joint_limits);
  EXPECT_FALSE(sc.haptic.cue_tov.report_min_singular_value);
  EXPECT_EQ(sc.haptic.loop.duration, 3.0);
  EXPECT_EQ(sc.haptic.human.noise.reaction_delay, 0.2);
  EXPECT_EQ(sc.haptic.human.noise.drift_angle_std, degToRad(1.0));
  EXPECT_EQ(sc.haptic.human.noise.grasp_spread_angle, Vec3(1.7, 2.9, 2.9) * degToRad(1.0));
  EXPECT_EQ(sc.files, (std::vector<std::string>{file, human, shipped}));
}

TEST_F(ScenarioFile, CueLawKeys) {
  const std::string haptic = "execution:\n  scene: MODEL\nhaptic:\n  max_approach_time: 3\n";
  // Default: the paper's raw cue.
  EXPECT_EQ(loadScenario(write(std::string(kValid) + haptic)).haptic.loop.cue_law.law, CueLaw::kRaw);
  const Scenario sc =
      loadScenario(write(std::string(kValid) + haptic +
                         "  cue_law: admissible\n"
                         "  admissible_cue: { step: 0.002, restoring_translation: 50, margin_angle_deg: 1 }\n"
                         "  barrier_cue: { weight: 0.1, band_angle_deg: 10 }\n"));
  const CueLawParams& law = sc.haptic.loop.cue_law;
  EXPECT_EQ(law.law, CueLaw::kAdmissible);
  EXPECT_EQ(law.step, 0.002);
  EXPECT_EQ(law.restoring_translation, 50.0);
  EXPECT_EQ(law.restoring_rotation, CueLawParams{}.restoring_rotation);
  EXPECT_EQ(law.margin_angle, degToRad(1.0));
  EXPECT_EQ(law.barrier_weight, 0.1);
  EXPECT_EQ(law.barrier_band_angle, degToRad(10.0));
  EXPECT_NE(errorOf(std::string(kValid) + haptic + "  cue_law: projected\n").find("cue_law"), std::string::npos);
}

TEST_F(ScenarioFile, UnknownKeyIsAnErrorWithPosition) {
  EXPECT_EQ(errorOf(replaced(kValid, "  type: screw\n", "  type: screw\n  speling: 3\n")),
            ":10:3: unknown key 'path.speling'");
}

TEST_F(ScenarioFile, MissingKeyIsAnError) {
  EXPECT_EQ(errorOf(replaced(kValid, "grasp: [0, 0, 0, 0, 0, 1, 0]\n", "")), ":1:1: missing key 'grasp'");
  EXPECT_EQ(errorOf(replaced(kValid, "  type: screw\n", "")), ":9:3: missing key 'path.type'");
  // A device file describes the whole device.
  const std::string device = writeAt("device.yaml", "mass: 1.0\n");
  EXPECT_EQ(errorOfFile(write(std::string(kValid) + "execution:\n  scene: MODEL\n"
                                                    "haptic:\n  max_approach_time: 3\n  device: device.yaml\n"),
                        device),
            ":1:1: missing key 'inertia'");
}

TEST_F(ScenarioFile, WrongTypeIsAnError) {
  EXPECT_EQ(errorOf(replaced(kValid, "[0.2, 0.05, 0.05]", "[0.2, wide, 0.05]")),
            ":6:15: 'object.size' must be a number");
  EXPECT_EQ(errorOf(std::string(kValid) + "tov:\n  samples: many\n"), ":13:12: 'tov.samples' must be an integer");
  EXPECT_EQ(errorOf(replaced(kValid, "  type: screw", "  type: [screw]")), ":9:9: 'path.type' must be a string");
  EXPECT_EQ(errorOf(replaced(kValid, "robot:\n", "robot: 3\nx:\n")),
            ":2:8: 'robot' must be a mapping of keys to values");
}

TEST_F(ScenarioFile, OutOfRangeIsAnErrorNamingTheRangeAndUnit) {
  EXPECT_EQ(errorOf(std::string(kValid) + "tov:\n  samples: 1\n"),
            ":13:12: 'tov.samples' = 1 is out of range [2, 100000] (samples)");
  EXPECT_EQ(errorOf(replaced(kValid, "[0.2, 0.05, 0.05]", "[0.2, -0.05, 0.05]")),
            ":6:15: 'object.size' = -0.05 is out of range (0, inf) (m)");
  EXPECT_EQ(errorOf(std::string(kValid) + "tov:\n  joint_limit_margin_deg: 91\n"),
            ":13:27: 'tov.joint_limit_margin_deg' = 91 is out of range [0, 90] (deg)");
}

TEST_F(ScenarioFile, BadEffortSectionsAreOneLineErrors) {
  EXPECT_EQ(errorOf(std::string(kValid) + "effort:\n  steps: 1\n"),
            ":13:10: 'effort.steps' = 1 is out of range [2, 100000] (steps)");
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  weights: [1, 1, -1, 1, 1, 1]\n").find("'effort.weights'"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  weights: [1, 1]\n").find("effort.weights"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  gravity: sometimes\n").find("effort.gravity"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  duration: -1\n").find("effort.duration"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  cue_steps: 0\n").find("effort.cue_steps"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kValid) + "effort:\n  stpes: 10\n").find("effort.stpes"), std::string::npos);
  // Without an execution section, or with a scene lacking the object's body: one ConfigError line.
  const TovSetup plain = makeTovSetup(loadScenario(write(kValid)));
  EXPECT_THROW(makeEffortModel(plain), ConfigError);
  const TovSetup no_box = makeTovSetup(loadScenario(
      write(std::string(kValid) + "execution:\n  scene: " + test::sourcePath("models/viper_s850.xml") + "\n")));
  try {
    makeEffortModel(no_box);
    ADD_FAILURE() << "no error for a scene without the object body";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no body named 'box'"), std::string::npos) << e.what();
  }
}

TEST_F(ScenarioFile, NonUnitQuaternionIsAnError) {
  const std::string msg = errorOf(replaced(kValid, "grasp: [0, 0, 0, 0, 0, 1, 0]", "grasp: [0, 0, 0, 0, 0, 2, 0]"));
  EXPECT_NE(msg.find(":11:8: 'grasp': quaternion"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, ImpossibleValuesAreErrors) {
  EXPECT_NE(errorOf(replaced(kValid, "translation: [0, 0.35, 0.15]", "translation: [0, 0, 0]")).find("does not move"),
            std::string::npos);
  EXPECT_EQ(errorOf(std::string(kValid) + "tov:\n  quadrature: simpson\n"),
            ":13:3: 'tov.samples': Simpson quadrature needs an odd number of samples");
  EXPECT_EQ(errorOf(std::string(kValid) + "tov:\n  gradient: fancy\n"),
            ":13:13: 'tov.gradient' must be one of exact, paper, none (got 'fancy')");
  EXPECT_EQ(
      errorOf(replaced(kValid, "translation: [0, 0.35, 0.15]", "translation: [0, 0.35, 0.15]\n  rotation_deg: 9")),
      ":9:3: missing key 'path.rotation_axis'");
  EXPECT_EQ(errorOf(std::string(kValid) + "execution:\n  scene: MODEL\n"
                                          "haptic:\n  max_approach_time: 3\n  conditions: []\n"),
            ":16:15: 'haptic.conditions' must not be empty");
  EXPECT_NE(errorOf(replaced(kValid, "[0, -60, 150, 0, 60, 0]", "[0, -60, 150]")).find("3 values"), std::string::npos);
  EXPECT_NE(errorOf(replaced(kValid, "0.025, 1, 0, 0, 0]", "0.025, 1, 0, 0, .nan]")).find("finite"), std::string::npos);
  EXPECT_EQ(errorOf(std::string(kValid) + "haptic:\n  max_approach_time: 3\n"),
            ":13:3: 'haptic': a 'haptic' section needs an 'execution' section (the scene)");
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
  const std::string folder = fs::temp_directory_path().string();
  try {
    loadYamlFile(folder);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": not a file");
  }
  const std::string msg =
      errorOf(std::string(kValid) + "execution:\n  scene: MODEL\nhaptic:\n  max_approach_time: 3\n  device: \"\"\n");
  EXPECT_EQ(msg.rfind(":16:11: 'haptic.device': " + dir_.string(), 0), 0u) << msg;
  EXPECT_NE(msg.find(": not a file"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, MissingModelFileIsAModelError) {
  const std::string file = write(replaced(kValid, "model: MODEL", "model: /no/such/robot.xml"));
  EXPECT_THROW(makeTovSetup(loadScenario(file)), ModelError);
}

// ---- base: ----

/// A scenario split over a base in a subfolder; the derived file adds and replaces keys.
const char* kBase = R"(name: base
robot:
  model: ../models/arm.xml
  tcp_site: tip
  seed_q_deg: [0, -60, 150, 0, 60, 0]
object:
  size: [0.2, 0.05, 0.05]
  pose: [0.6, -0.1, 0.025, 1, 0, 0, 0]
path:
  type: screw
  translation: [0, 0.35, 0.15]
grasp: [0, 0, 0, 0, 0, 1, 0]
tov:
  samples: 51
  quadrature: simpson
execution:
  scene: scene.xml
haptic:
  max_approach_time: 5
  device: ../../devices/virtuose_6d.yaml
)";

TEST_F(ScenarioFile, BaseKeysMergeMappingsAndReplaceScalarsAndLists) {
  const std::string devices = dir_.string() + "/devices/virtuose_6d.yaml";
  fs::create_directories(dir_ / "devices");
  fs::copy_file(test::sourcePath("scenarios/devices/virtuose_6d.yaml"), devices);
  const std::string base = writeAt("scenarios/bases/base.yaml", kBase);
  const std::string file = writeAt("scenarios/derived.yaml", R"(base: bases/base.yaml
name: derived
robot:
  flange_site: ""
object:
  pose: [0.5, 0, 0.025, 1, 0, 0, 0]
tov:
  samples: 31
haptic:
  conditions: [guided]
  cue_tov:
    samples: 11
)");
  const Scenario sc = loadScenario(file);
  EXPECT_EQ(sc.name, "derived");
  EXPECT_EQ(sc.robot.tcp_site, "tip");  // the base's, beside the derived file's flange_site
  EXPECT_EQ(sc.robot.flange_site, "");
  EXPECT_EQ(sc.object.pose, (Pose7{0.5, 0, 0.025, 1, 0, 0, 0}));  // a list replaces the base's
  EXPECT_EQ(sc.object.size[0], 0.2);
  EXPECT_EQ(sc.tov.samples, 31);
  EXPECT_EQ(sc.tov.quadrature, Quadrature::kSimpson);
  EXPECT_EQ(sc.haptic.conditions, std::vector<CueCondition>{CueCondition::kGuided});
  EXPECT_EQ(sc.haptic.cue_tov.samples, 11);  // the derived cue_tov over the merged tov
  EXPECT_EQ(sc.haptic.cue_tov.quadrature, Quadrature::kSimpson);
  EXPECT_EQ(sc.haptic.loop.duration, 5.0);
  // File names resolve against the file that states them.
  EXPECT_EQ(sc.robot.model, dir_.string() + "/scenarios/models/arm.xml");
  EXPECT_EQ(sc.execution.scene, dir_.string() + "/scenarios/bases/scene.xml");
  EXPECT_EQ(sc.files, (std::vector<std::string>{file, base, devices}));
}

TEST_F(ScenarioFile, ABaseMayHaveABase) {
  writeAt("a.yaml", replaced(kBase, "  device: ../../devices/virtuose_6d.yaml\n", ""));
  writeAt("sub/b.yaml", "base: ../a.yaml\ntov:\n  samples: 41\n");
  const std::string file = writeAt("c.yaml", "base: sub/b.yaml\nname: c\n");
  const Scenario sc = loadScenario(file);
  EXPECT_EQ(sc.name, "c");
  EXPECT_EQ(sc.tov.samples, 41);
  ASSERT_EQ(sc.files.size(), 3u);
  EXPECT_EQ(sc.files[1], dir_.string() + "/sub/b.yaml");
  EXPECT_EQ(sc.files[2], dir_.string() + "/a.yaml");
}

TEST_F(ScenarioFile, ACycleOfBasesIsAnError) {
  const std::string a = writeAt("a.yaml", "base: b.yaml\nname: a\n");
  const std::string b = writeAt("b.yaml", "name: b\nbase: a.yaml\n");
  EXPECT_EQ(errorOfFile(a, b),
            ":2:7: 'base': a cycle of bases: " + a + " -> " + b + " -> " + a + " (the base of " + a + ")");
  const std::string self = writeAt("self.yaml", "base: ./self.yaml\n");
  EXPECT_EQ(errorOfFile(self, self), ":1:7: 'base': a cycle of bases: " + self + " -> " + self);
}

TEST_F(ScenarioFile, AMissingOrBadBaseIsAnErrorAtItsKey) {
  EXPECT_EQ(errorOf("name: x\nbase: nowhere.yaml\n"), ":2:7: 'base': " + dir_.string() + "/nowhere.yaml: not a file");
  EXPECT_EQ(errorOf("base: [a.yaml]\n"), ":1:7: 'base' must be a file name");
  EXPECT_EQ(errorOf(replaced(kValid, "robot:\n", "robot:\n  base: a.yaml\n")), ":3:3: unknown key 'robot.base'");
}

TEST_F(ScenarioFile, AnErrorInsideTheBaseNamesTheBase) {
  const std::string base =
      writeAt("bases/base.yaml", replaced(kBase, "  tcp_site: tip\n", "  tcp_site: tip\n  colour: red\n"));
  const std::string file = writeAt("derived.yaml", "base: bases/base.yaml\n");
  EXPECT_EQ(errorOfFile(file, base), ":5:3: unknown key 'robot.colour' (the base of " + file + ")");
  writeAt("bases/broken.yaml", "robot: [\n");
  const std::string broken = writeAt("broken.yaml", "base: bases/broken.yaml\n");
  EXPECT_NE(errorOfFile(broken, dir_.string() + "/bases/broken.yaml:").find("YAML syntax error"), std::string::npos);
  // A missing key is the merged scenario's: it is reported at the file asked for.
  const std::string partial = writeAt("partial.yaml", "base: bases/base.yaml\nname: p\n");
  writeAt("bases/base.yaml", replaced(kBase, "grasp: [0, 0, 0, 0, 0, 1, 0]\n", ""));
  EXPECT_EQ(errorOfFile(partial, partial), ":1:1: missing key 'grasp'");
}

/// The ConfigError message of loading `file` under the overrides `sets` (one line), or "".
std::string errorOfSets(const std::string& file, const std::vector<std::string>& sets) {
  try {
    loadScenario(file, sets);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    return msg;
  }
  return "";
}

TEST_F(ScenarioFile, SetOverridesAnyKeyOverTheFileAndItsBasesTheLastOneWinning) {
  const std::string shipped = test::sourcePath("scenarios/operators/noise_human.yaml");
  const std::string base = writeAt("bases/b.yaml", std::string(kValid) + "tov:\n  samples: 31\n");
  const std::string file = writeAt("derived.yaml",
                                   "base: bases/b.yaml\nexecution:\n  scene: MODEL\n"
                                   "haptic:\n  max_approach_time: 3\n  human: " +
                                       shipped + "\n");
  const Scenario plain = loadScenario(file);
  const Scenario sc = loadScenario(
      file, {"tov.samples=41", "object.pose=[0.5, 0, 0.025, 1, 0, 0, 0]", "haptic.cue_gains.rotation=0.05",
             "tov.samples=51", "haptic.human.yield.rate_rotation=2.5", "haptic.human.noise.drift_angle_std_deg=2"});
  EXPECT_EQ(plain.tov.samples, 31);
  EXPECT_EQ(sc.tov.samples, 51);             // the last --set of a key wins
  EXPECT_EQ(sc.haptic.cue_tov.samples, 51);  // cue_tov extends the overridden tov
  EXPECT_EQ(sc.object.pose, (Pose7{0.5, 0, 0.025, 1, 0, 0, 0}));
  EXPECT_EQ(sc.object.size, plain.object.size);  // a mapping merges: only the key set changes
  EXPECT_EQ(sc.haptic.loop.gains.rotation, 0.05);
  EXPECT_EQ(sc.haptic.loop.gains.translation, plain.haptic.loop.gains.translation);
  // Into the file a key names, with its units converted as the file's own would be.
  EXPECT_EQ(sc.haptic.human.yield.rate_rotation, 2.5);
  EXPECT_EQ(sc.haptic.human.yield.rate_translation, plain.haptic.human.yield.rate_translation);
  EXPECT_EQ(sc.haptic.human.noise.drift_angle_std, degToRad(2.0));
  EXPECT_EQ(sc.overrides.size(), 6u);
  EXPECT_EQ(sc.files, plain.files);
  // A file name given by --set resolves against the working folder, not the scenario's.
  const std::string person = writeAt("person.yaml", "base: " + shipped + "\nnoise:\n  reaction_delay: 0.2\n");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  const Scenario other = loadScenario(file, {"haptic.human=person.yaml"});
  fs::current_path(cwd);
  EXPECT_EQ(other.haptic.human.noise.reaction_delay, 0.2);
}

TEST_F(ScenarioFile, ABadSetIsOneErrorLineNamingTheOptionAndTheKey) {
  const std::string file = write(std::string(kValid) + "execution:\n  scene: MODEL\nhaptic:\n  max_approach_time: 3\n");
  EXPECT_EQ(errorOfSets(file, {"tov.sampels=3"}), "--set tov.sampels=3: unknown key 'tov.sampels'");
  EXPECT_EQ(errorOfSets(file, {"tov.samples=many"}), "--set tov.samples=many: 'tov.samples' must be an integer");
  EXPECT_EQ(errorOfSets(file, {"haptic.cue_gains.rotation=-1"}),
            "--set haptic.cue_gains.rotation=-1: 'haptic.cue_gains.rotation' = -1 is out of range [0, 1000] (N m per "
            "(H per rad))");
  EXPECT_EQ(errorOfSets(file, {"object.pose=[0.6, 0, 0]"}),
            "--set object.pose=[0.6, 0, 0]: 'object.pose' must be a pose [x, y, z, qw, qx, qy, qz]");
  EXPECT_EQ(errorOfSets(file, {"tov.samples"}), "--set tov.samples: expected key=value");
  EXPECT_EQ(errorOfSets(file, {"tov..samples=3"}), "--set tov..samples=3: 'tov..samples' is not a dotted key (a.b.c)");
  EXPECT_EQ(errorOfSets(file, {"base=x.yaml"}), "--set base=x.yaml: 'base' names a file's base and cannot be set");
  EXPECT_EQ(errorOfSets(file, {"tov.samples=[1"}).rfind("--set tov.samples=[1: the value is not YAML: ", 0), 0u);
  EXPECT_EQ(errorOfSets(file, {"haptic.human.yield.speed=1"}),
            "--set haptic.human.yield.speed=1: 'haptic.human' names no file to set keys in");
  EXPECT_EQ(errorOfSets(file, {"tov.samples=20"}), "");
}

TEST(KeyReference, EveryListedKeyIsOneTheLoaderTakesAtItsDefaultAndHasADoc) {
  // Each optional key the reference lists, set by --set to its listed default on a shipped haptic
  // scenario (with its device and person files), loads; a key it does not list is refused.
  const std::string file = test::sourcePath("scenarios/exp2_T1.yaml");
  const std::vector<KeyInfo> keys = scenarioKeys();
  EXPECT_GT(keys.size(), 130u);
  int checked = 0;
  for (const KeyInfo& k : keys) {
    EXPECT_FALSE(k.doc.empty()) << k.key;
    EXPECT_FALSE(k.type.empty()) << k.key;
    const bool other_path = k.doc.find("(path.type:") != std::string::npos;
    if (k.required || other_path || k.type.rfind("file", 0) == 0 || k.default_value.empty() ||
        k.default_value == "none" || k.default_value == "...")
      continue;
    EXPECT_EQ(errorOfSets(file, {k.key + "=" + k.default_value}), "") << k.key;
    ++checked;
  }
  EXPECT_GT(checked, 80);
  EXPECT_NE(errorOfSets(file, {"haptic.cue_gains.yaw=1"}), "");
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
