// The shipped scenarios after their bases are merged: the three paths of one experiment share
// everything but the path section (and what a path needs of its own, named here).
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/key_list_archive.hpp"
#include "config/scenario.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

std::map<std::string, std::string> keysOf(const std::string& name) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/" + name));
  // The key reference's archive over the loaded values, every digit (config/key_list_archive.hpp).
  std::vector<KeyInfo> listed;
  KeyListArchive archive(&listed, "", 17);
  sc.Serialize(&archive);
  std::map<std::string, std::string> keys;
  for (const KeyInfo& k : listed) keys[k.key] = k.default_value;
  return keys;
}

/// The keys whose values differ, other than name, description and path.*.
std::set<std::string> differences(const std::string& a, const std::string& b) {
  const auto ka = keysOf(a), kb = keysOf(b);
  EXPECT_GT(ka.size(), 100u);  // the whole scenario, device and person included
  std::set<std::string> keys;
  for (const auto& m : {ka, kb})
    for (const auto& kv : m) keys.insert(kv.first);
  std::set<std::string> differ;
  for (const std::string& k : keys) {
    if (k == "name" || k == "description" || k.rfind("path.", 0) == 0) continue;
    if (!ka.count(k) || !kb.count(k) || ka.at(k) != kb.at(k)) differ.insert(k);
  }
  return differ;
}

using Keys = std::set<std::string>;

/// T2's cue: more samples and soft joint limits for its sharp wrist motion (exp2_T2.yaml).
const Keys kT2Cue{"haptic.cue_tov.samples", "haptic.cue_tov.joint_limits", "haptic.cue_tov.joint_limit_margin_deg",
                  "haptic.cue_tov.joint_limit_weight"};

TEST(ShippedScenarios, Exp2PathsDifferOnlyInThePath) {
  EXPECT_EQ(differences("exp2_T1.yaml", "exp2_T3.yaml"), Keys{});
  EXPECT_EQ(differences("exp2_T1.yaml", "exp2_T2.yaml"), kT2Cue);
  EXPECT_NE(keysOf("exp2_T1.yaml").at("path.translation"), keysOf("exp2_T3.yaml").at("path.translation"));
}

TEST(ShippedScenarios, HandpickedPathsDifferOnlyInThePathAndTheSceneOnlyInThePlacement) {
  EXPECT_EQ(differences("exp2_handpicked_T1.yaml", "exp2_handpicked_T3.yaml"), Keys{});
  EXPECT_EQ(differences("exp2_handpicked_T1.yaml", "exp2_handpicked_T2.yaml"), kT2Cue);
  EXPECT_EQ(differences("exp2_T1.yaml", "exp2_handpicked_T1.yaml"),
            (Keys{"robot.seed_q_deg", "object.pose", "haptic.cue_rate_hz"}));
}

TEST(ShippedScenarios, ExecutePathsDifferOnlyInThePath) {
  EXPECT_EQ(differences("execute_T1.yaml", "execute_T3.yaml"), Keys{});
  EXPECT_EQ(differences("execute_T1.yaml", "execute_T2.yaml"), Keys{"grasp"});  // T2's intuitive grasp is infeasible
}

TEST(ShippedScenarios, EveryFileReadIsRecorded) {
  const Scenario sc = loadScenario(test::sourcePath("scenarios/exp2_handpicked_T2.yaml"));
  EXPECT_EQ(sc.files, (std::vector<std::string>{test::sourcePath("scenarios/exp2_handpicked_T2.yaml"),
                                                test::sourcePath("scenarios/bases/exp2_handpicked.yaml"),
                                                test::sourcePath("scenarios/bases/exp2.yaml"),
                                                test::sourcePath("scenarios/devices/virtuose_6d.yaml"),
                                                test::sourcePath("scenarios/operators/noise_human.yaml")}));
}

TEST(ShippedScenarios, EveryOperatorsOptionsAreASectionOfTheHapticKeys) {
  // The registry's options column names keys the scenario schema has (HapticScenario::Serialize).
  const auto keys = keysOf("exp2_T1.yaml");
  for (const OperatorEntry& e : kOperators) {
    if (*e.options == '\0') continue;
    const std::string prefix = std::string("haptic.") + e.options + ".";
    const auto it = keys.lower_bound(prefix);
    EXPECT_TRUE(it != keys.end() && it->first.rfind(prefix, 0) == 0) << e.name << ": no keys " << prefix << "*";
  }
}

}  // namespace
}  // namespace tov
