#include "study/study_schedule.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "config/yaml_strict.hpp"
#include "study/latin_square.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

/// `name` as a condition; throws ConfigError at `node` for an unknown one.
CueCondition conditionAt(const std::string& file, const YAML::Node& node) {
  const std::string name = node.as<std::string>();
  if (const CueCondition* c = valueIn(kCueConditionNames, name)) return *c;
  throw ConfigError(positioned(
      file, node, "unknown condition '" + name + "' (expected one of: " + namesIn(kCueConditionNames) + ")"));
}

/// The scenario file `node` names, resolved against `file` and checked to exist.
std::string scenarioAt(const std::string& file, const YAML::Node& node) {
  const std::string path = resolveAgainst(file, node.as<std::string>());
  if (!fs::is_regular_file(path)) throw ConfigError(positioned(file, node, "no scenario file " + path));
  return fs::absolute(path).lexically_normal().string();
}

/// `node`'s keys, each one of `allowed`, with `required` among them.
void checkKeys(const std::string& file, const YAML::Node& node, const std::set<std::string>& allowed,
               const std::set<std::string>& required, const std::string& where) {
  if (!node.IsMap()) throw ConfigError(positioned(file, node, where + ": expected a mapping"));
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(positioned(file, kv.first, where + ": unknown key '" + key + "' (expected " + list + ")"));
    }
  }
  for (const std::string& r : required)
    if (!node[r]) throw ConfigError(positioned(file, node, where + ": missing key '" + r + "'"));
}

/// A non-negative integer at `node` (at least `min`).
int countAt(const std::string& file, const YAML::Node& node, int min) {
  int v = 0;
  try {
    v = node.as<int>();
  } catch (const YAML::Exception&) {
    throw ConfigError(positioned(file, node, "expected an integer"));
  }
  if (v < min) throw ConfigError(positioned(file, node, "must be at least " + std::to_string(min)));
  return v;
}

std::vector<YAML::Node> sequenceAt(const std::string& file, const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence() || node.size() == 0)
    throw ConfigError(positioned(file, node, where + ": expected a non-empty list"));
  return {node.begin(), node.end()};
}

}  // namespace

StudySchedule balancedSchedule(const std::vector<std::string>& scenarios, const std::vector<CueCondition>& conditions,
                               int repetitions, int practice, const std::string& participant) {
  struct Cell {
    std::string scenario;
    CueCondition condition;
  };
  std::vector<Cell> cells;
  for (const std::string& s : scenarios)
    for (CueCondition c : conditions) cells.push_back({s, c});
  const std::vector<std::vector<int>> square = balancedLatinSquare(static_cast<int>(cells.size()));
  StudySchedule out;
  out.latin_rows = static_cast<int>(square.size());
  out.latin_row = latinSquareRow(participant, out.latin_rows);
  const std::vector<int>& first = square[static_cast<std::size_t>(out.latin_row)];
  // Practice: each condition `practice` times on the first cell's scenario, in the order the first
  // block meets the conditions.
  std::vector<CueCondition> practice_order;
  for (int i : first) {
    const CueCondition c = cells[static_cast<std::size_t>(i)].condition;
    if (std::find(practice_order.begin(), practice_order.end(), c) == practice_order.end()) practice_order.push_back(c);
  }
  for (int p = 0; p < practice; ++p)
    for (CueCondition c : practice_order)
      out.trials.push_back({cells[static_cast<std::size_t>(first.front())].scenario, c, true, p});
  for (int r = 0; r < repetitions; ++r)
    for (int i : square[static_cast<std::size_t>((out.latin_row + r) % out.latin_rows)])
      out.trials.push_back(
          {cells[static_cast<std::size_t>(i)].scenario, cells[static_cast<std::size_t>(i)].condition, false, r});
  return out;
}

StudySchedule singleSchedule(const std::string& scenario, CueCondition condition, int repetitions) {
  StudySchedule out;
  for (int r = 0; r < repetitions; ++r)
    out.trials.push_back({fs::absolute(scenario).lexically_normal().string(), condition, false, r});
  return out;
}

StudySchedule loadSchedule(const std::string& file, const std::string& participant) {
  const YAML::Node root = loadYamlFile(file);
  checkKeys(file, root, {"trials", "balanced"}, {}, "schedule");
  if (root["trials"].IsDefined() == root["balanced"].IsDefined())
    throw ConfigError(positioned(file, root, "a schedule has either 'trials' or 'balanced'"));
  if (const YAML::Node b = root["balanced"]) {
    checkKeys(file, b, {"scenarios", "conditions", "repetitions", "practice"},
              {"scenarios", "conditions", "repetitions"}, "balanced");
    std::vector<std::string> scenarios;
    for (const YAML::Node& s : sequenceAt(file, b["scenarios"], "balanced.scenarios"))
      scenarios.push_back(scenarioAt(file, s));
    std::vector<CueCondition> conditions;
    for (const YAML::Node& c : sequenceAt(file, b["conditions"], "balanced.conditions")) {
      conditions.push_back(conditionAt(file, c));
      if (std::count(conditions.begin(), conditions.end(), conditions.back()) > 1)
        throw ConfigError(positioned(file, c, "balanced.conditions: '" + c.as<std::string>() + "' twice"));
    }
    return balancedSchedule(scenarios, conditions, countAt(file, b["repetitions"], 1),
                            b["practice"] ? countAt(file, b["practice"], 0) : 0, participant);
  }
  StudySchedule out;
  for (const YAML::Node& t : sequenceAt(file, root["trials"], "trials")) {
    checkKeys(file, t, {"scenario", "condition", "repetitions", "practice"}, {"scenario", "condition"}, "trials");
    const std::string scenario = scenarioAt(file, t["scenario"]);
    const CueCondition condition = conditionAt(file, t["condition"]);
    bool practice = false;
    if (t["practice"]) {
      try {
        practice = t["practice"].as<bool>();
      } catch (const YAML::Exception&) {
        throw ConfigError(positioned(file, t["practice"], "expected true or false"));
      }
    }
    const int repetitions = t["repetitions"] ? countAt(file, t["repetitions"], 1) : 1;
    int earlier = 0;  // repetitions of this cell listed before
    for (const ScheduledTrial& s : out.trials)
      earlier += s.scenario == scenario && s.condition == condition && s.practice == practice;
    for (int r = 0; r < repetitions; ++r) out.trials.push_back({scenario, condition, practice, earlier + r});
  }
  return out;
}

nlohmann::json scheduleJson(const StudySchedule& s) {
  nlohmann::json trials = nlohmann::json::array();
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const ScheduledTrial& t = s.trials[i];
    trials.push_back({{"trial", i},
                      {"scenario", t.scenario},
                      {"condition", conditionName(t.condition)},
                      {"practice", t.practice},
                      {"repetition", t.repetition}});
  }
  nlohmann::json j = {{"trials", trials}};
  if (s.latin_rows > 0) j["latin_square"] = {{"row", s.latin_row}, {"rows", s.latin_rows}};
  return j;
}

}  // namespace tov
