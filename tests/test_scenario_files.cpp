// The shipped scenarios after their bases are merged: the three paths of one experiment share
// everything but the path section (and what a path needs of its own, named here).
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

/// A second archive over the same Serialize templates: every key of a loaded struct, with its
/// value (in the member's units) as text, under its full name ("haptic.cue_tov.samples").
class KeyDump {
 public:
  KeyDump(std::map<std::string, std::string>& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

  void Visit(const char* key, double& v, const KeySpec& = {}) { put(key, text(v)); }
  void Visit(const char* key, int& v, const KeySpec& = {}) { put(key, text(v)); }
  void Visit(const char* key, bool& v, const KeySpec& = {}) { put(key, text(v)); }
  void Visit(const char* key, std::string& v, const KeySpec& = {}) { put(key, v); }
  void Visit(const char* key, std::vector<double>& v, const KeySpec& = {}) { put(key, list(v)); }
  void Visit(const char* key, Vec3& v, const KeySpec& = {}) {
    put(key, list(std::vector<double>(v.data(), v.data() + 3)));
  }
  template <std::size_t N>
  void Visit(const char* key, std::array<double, N>& v, const KeySpec& = {}) {
    put(key, list(v));
  }
  void Visit(const char* key, std::optional<Pose7>& v, const KeySpec& = {}) { put(key, v ? list(*v) : "none"); }
  void Visit(const char* key, std::vector<Pose7>& v, const KeySpec& = {}) {
    std::string t;
    for (const Pose7& p : v) t += list(p) + "; ";
    put(key, t);
  }
  template <typename T, std::size_t N>
  void Visit(const char* key, T& v, const Named<T> (&names)[N], const KeySpec& = {}) {
    put(key, nameIn(names, v));
  }
  template <typename T, std::size_t N>
  void Visit(const char* key, std::vector<T>& v, const Named<T> (&names)[N], const KeySpec& = {}) {
    std::string t;
    for (const T& x : v) t += std::string(nameIn(names, x)) + " ";
    put(key, t);
  }
  template <typename T>
  void Visit(const char* key, T& v, const KeySpec& = {}) {
    KeyDump sub(out_, prefix_ + key + ".");
    v.Serialize(&sub);
  }
  template <typename F>
  void Section(const char* key, F&& visit, const KeySpec& = {}) {
    KeyDump sub(out_, prefix_ + key + ".");
    visit(&sub);
  }
  void Present(bool&) {}
  void Require(bool, const char*, const char*) {}

 private:
  template <typename T>
  static std::string text(const T& v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  }
  template <typename List>
  static std::string list(const List& v) {
    std::string t;
    for (double x : v) t += text(x) + " ";
    return t;
  }
  void put(const char* key, const std::string& value) { out_[prefix_ + key] = value; }

  std::map<std::string, std::string>& out_;
  std::string prefix_;
};

std::map<std::string, std::string> keysOf(const std::string& name) {
  Scenario sc = loadScenario(test::sourcePath("scenarios/" + name));
  std::map<std::string, std::string> keys;
  KeyDump dump(keys, "");
  sc.Serialize(&dump);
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
