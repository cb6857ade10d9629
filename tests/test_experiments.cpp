// The experiment registry as reproduce runs it: every entry is one kind of experiment, the batches
// follow reproduce's arguments as docs/design.md states them, each experiment's summary has every
// key it promises, and the CSVs the parts write agree with their summaries.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "study/columns.hpp"
#include "study/csv.hpp"
#include "study/reproduce.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

namespace fs = std::filesystem;

ReproduceArgs quickArgs(const std::string& out) {
  ReproduceArgs args;
  args.out_dir = out;
  args.scenarios_dir = test::sourcePath("scenarios");
  args.trials = 2;
  args.study_trials = 3;
  args.cue_trials = 4;
  args.seed = 7;
  return args;
}

/// A fresh folder per process (another checkout's tests may run at the same time).
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::vector<std::string>> csvCells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(csvSplit(line));
  return rows;
}

void expectKeys(const Experiment& e, const nlohmann::json& entry) {
  const std::vector<const nlohmann::json*> objects = [&] {
    std::vector<const nlohmann::json*> o;
    if (!e.per_scenario) return std::vector<const nlohmann::json*>{&entry};
    for (const ExperimentScenario& s : e.scenarios) {
      EXPECT_TRUE(entry.contains(std::string(s.label))) << e.name << " " << s.label;
      o.push_back(&entry[std::string(s.label)]);
    }
    return o;
  }();
  for (const nlohmann::json* o : objects)
    for (std::string_view key : e.keys) EXPECT_TRUE(o->contains(std::string(key))) << e.name << ": " << key;
}

TEST(ExperimentRegistry, EveryEntryIsADirectPartBatchesOrScenariosAnotherReads) {
  for (const Experiment& e : experiments()) {
    SCOPED_TRACE(std::string(e.name));
    EXPECT_FALSE(e.run && e.plan) << "both a direct part and batches";
    EXPECT_TRUE(!e.summarize || e.plan) << "a summary without batches";
    // An entry in summary.json exactly where the experiment makes a summary, and it has keys.
    EXPECT_EQ(!e.keys.empty(), e.run != nullptr || e.summarize != nullptr);
    for (const ExperimentScenario& s : e.scenarios)
      EXPECT_EQ(s.label.empty(), e.scenarios.size() == 1) << "labels tell several scenarios apart";
    EXPECT_TRUE(!e.per_scenario || e.scenarios.size() > 1);
  }
}

TEST(ExperimentRegistry, BatchesFollowReproducesArguments) {
  // docs/design.md, the reproduce table: trials, seeds (equal seeds: the same virtual people),
  // traces, and the videos only with video.
  struct Expected {
    int trials;
    std::uint64_t seed;
    bool traces, render;
  };
  const std::map<std::string, Expected> expected = {
      {"exp2", {2, 7, true, false}},
      {"study", {3, 1007, false, false}},
      {"cues", {4, 2007, false, false}},
      {"cues_passive", {4, 2007, false, false}},
      {"panda_study", {3, 1007, false, false}},
      {"videos", {1, 7, true, true}},
  };
  for (bool video : {true, false}) {
    ReproduceArgs args = quickArgs("/o");
    args.video = video;
    args.video_config.fps = 4;
    const std::vector<ExperimentBatches> parts = reproduceBatches(args);
    std::vector<std::string> names;
    for (const ExperimentBatches& p : parts) {
      const Experiment& e = *p.experiment;
      const std::string name(e.name);
      names.push_back(name);
      ASSERT_TRUE(expected.count(name)) << name;
      const Expected& x = expected.at(name);
      // One outcome per scenario comes back to each experiment: as many batches.
      ASSERT_EQ(p.batches.size(), x.render && !video ? 0u : e.scenarios.size()) << name;
      for (size_t i = 0; i < p.batches.size(); ++i) {
        const StudyArgs& b = p.batches[i];
        EXPECT_EQ(b.scenario, args.scenarios_dir + "/" + std::string(e.scenarios[i].stem) + ".yaml");
        EXPECT_EQ(b.out_dir, "/o/" + name + "/" + std::string(e.scenarios[i].label));
        EXPECT_EQ(b.trials, x.trials) << name;
        EXPECT_EQ(b.seed, x.seed) << name;
        EXPECT_EQ(b.traces, x.traces) << name;
        EXPECT_EQ(b.render, x.render) << name;
        EXPECT_TRUE(!b.render || b.video.fps == 4);
        EXPECT_TRUE(b.quiet);
      }
    }
    // Every batch experiment of the registry, in the registry's order.
    std::vector<std::string> registered;
    for (const Experiment& e : experiments())
      if (e.plan) registered.emplace_back(e.name);
    EXPECT_EQ(names, registered);
    EXPECT_EQ(names.size(), expected.size());
  }
}

/// A finished batch of `trials` trials per condition of its scenario, the trials' values made up.
StudyOutcome madeUpOutcome(const StudyArgs& batch, int trials) {
  StudyOutcome o;
  const Scenario sc = loadScenario(batch.scenario);
  for (int k = 0; k < trials; ++k)
    for (CueCondition c : sc.haptic.conditions) {
      TrialRecord r;
      r.trial = k;
      r.condition = c;
      r.status = "ok";
      r.admissible = r.feasible = r.executed = r.arrived = true;
      r.tov.H = 1.0 + k + (c == CueCondition::kUnguided ? 1.0 : 0.0);
      r.tov.joint_velocity_integral = 0.5 * r.tov.H;
      r.mean_joint_speed = 0.1 * r.tov.H;
      o.records.push_back(r);
    }
  o.ran = static_cast<int>(o.records.size());
  return o;
}

TEST(ExperimentRegistry, BatchSummariesHaveEveryKeyThePapersNumbersAndThePaths) {
  const ReproduceArgs args = quickArgs("/o");
  // The paper, section VI-B: reductions of H and of the mean joint speed, six trials each.
  const std::map<std::string, nlohmann::json> paper = {
      {"T1", {{"H_reduction_pct", 40}, {"jointvel_reduction_pct", 25}, {"trials", 6}}},
      {"T2", {{"H_reduction_pct", 87}, {"jointvel_reduction_pct", 63}, {"trials", 6}}},
      {"T3", {{"H_reduction_pct", 0}, {"jointvel_reduction_pct", 0}, {"trials", 6}, {"note", "about 0"}}},
  };
  for (const ExperimentBatches& p : reproduceBatches(args)) {
    const Experiment& e = *p.experiment;
    if (!e.summarize) continue;
    SCOPED_TRACE(std::string(e.name));
    std::vector<StudyOutcome> outcomes;
    for (const StudyArgs& b : p.batches) outcomes.push_back(madeUpOutcome(b, b.trials));
    const ExperimentTables tables = e.summarize(e, p.batches, outcomes);
    expectKeys(e, tables.summary);
    ASSERT_EQ(tables.files.size(), p.batches.size());
    for (size_t i = 0; i < p.batches.size(); ++i) {
      const std::string label(e.scenarios[i].label);
      nlohmann::json s = tables.summary[label];
      EXPECT_EQ(s["paper"], paper.at(label)) << label;
      s.erase("paper");
      EXPECT_EQ(s, hapticSummaryJson(outcomes[i].records)) << label;
      // path.csv: the object's path at s = 0, 0.01, ..., 1, beside the batch.
      const auto& [file, text] = tables.files[i];
      EXPECT_EQ(file, p.batches[i].out_dir + "/path.csv");
      const auto rows = csvCells(text);
      ASSERT_EQ(rows.size(), 102u);
      EXPECT_EQ(rows[0], (std::vector<std::string>{"s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}));
      const auto path = makeObjectPath(loadScenario(p.batches[i].scenario));
      for (int k : {0, 37, 100}) {
        const Pose7 want = poseToArray(path->sample(k / 100.0).T_ro);
        EXPECT_NEAR(std::stod(rows[k + 1][0]), k / 100.0, 1e-12);
        for (int c = 0; c < 7; ++c) EXPECT_NEAR(std::stod(rows[k + 1][c + 1]), want[c], 1e-9) << k << " " << c;
      }
    }
    // Outcomes are taken by count: one too few is an error, not a shifted summary.
    outcomes.pop_back();
    EXPECT_THROW(e.summarize(e, p.batches, outcomes), std::logic_error);
  }
}

TEST(ExperimentRegistry, QuickDirectPartsHaveEveryKeyAndTheirCsvsAgreeWithTheSummaries) {
  const fs::path out = freshDir("tov_experiments_parts");
  const ReproduceArgs args = quickArgs(out.string());
  std::map<std::string, nlohmann::json> summary;
  for (const char* name : {"intuitive", "fig2", "fig3"}) {
    const Experiment& e = experiment(name);
    summary[name] = e.run(args);
    expectKeys(e, summary[name]);
  }
  // tov_intuitive.csv writes the summary's numbers exactly (the JSON's shortest text), empty cells
  // for null.
  const auto intuitive = csvCells(test::fileText(out / "tov_intuitive.csv"));
  ASSERT_EQ(intuitive.size(), 4u);
  EXPECT_EQ(intuitive[0][4], "avg_radius");
  for (size_t r = 1; r < intuitive.size(); ++r) {
    const nlohmann::json& j = summary["intuitive"][intuitive[r][0]];
    EXPECT_EQ(intuitive[r][1], j["feasible"].get<bool>() ? "1" : "0");
    const char* keys[] = {"H", "mean_radius", "joint_velocity_integral", "min_singular_value", "min_singular_s"};
    for (int c = 0; c < 5; ++c) {
      if (j[keys[c]].is_null())
        EXPECT_EQ(intuitive[r][3 + c], "");
      else
        EXPECT_EQ(std::stod(intuitive[r][3 + c]), j[keys[c]].get<double>()) << intuitive[r][0] << " " << keys[c];
    }
  }
  // fig3's best points are the extremes of its CSV (to its 10 digits).
  const auto fig3 = csvCells(test::fileText(out / "fig3" / "fig3.csv"));
  ASSERT_EQ(fig3.size(), 82u);
  double best_radius = -1, best_jvi = 1e300;
  for (size_t r = 1; r < fig3.size(); ++r) {
    if (fig3[r][1] != "1") continue;
    best_radius = std::max(best_radius, std::stod(fig3[r][3]));
    best_jvi = std::min(best_jvi, std::stod(fig3[r][4]));
  }
  EXPECT_NEAR(summary["fig3"]["best_mean_radius"].get<double>(), best_radius, 1e-9);
  EXPECT_NEAR(summary["fig3"]["best_joint_velocity_integral"].get<double>(), best_jvi, 1e-9);
  // fig2's radius a(s) averages to the summary's mean radius (a rule over s in [0, 1]).
  const auto fig2 = csvCells(test::fileText(out / "fig2" / "fig2.csv"));
  ASSERT_GT(fig2.size(), 10u);
  double trapezoid = 0.0;
  for (size_t r = 2; r < fig2.size(); ++r)
    trapezoid += 0.5 * (std::stod(fig2[r][12]) + std::stod(fig2[r - 1][12])) *
                 (std::stod(fig2[r][0]) - std::stod(fig2[r - 1][0]));
  EXPECT_NEAR(trapezoid, summary["fig2"]["mean_radius"].get<double>(), 1e-3);
  fs::remove_all(out);
}

TEST(ExperimentRegistry, TheOtherDirectPartsHaveEveryKey) {
  // The slower parts at their smallest: experiment 1, the executions, the optima and 2 x 2 sweeps.
  const fs::path out = freshDir("tov_experiments_slow_parts");
  ReproduceArgs args = quickArgs(out.string());
  args.sweep_points = 2;
  args.threads = 2;
  for (const Experiment& e : experiments()) {
    const std::string name(e.name);
    if (!e.run || name == "intuitive" || name == "fig2" || name == "fig3") continue;
    SCOPED_TRACE(name);
    expectKeys(e, e.run(args));
  }
  fs::remove_all(out);
}

struct Sample {
  double x = 0.0;
  bool has = false;
};

bool has(const Sample& s) { return s.has; }

TEST(Columns, ExactNumbersAreTheJsonsTextAndASummaryHasNullWhereAValueIsMissing) {
  const Columns<Sample> columns = {field<&Sample::x>("x", "x").when(has).exactly(),
                                   field<&Sample::x>("x10", "x10").when(has)};
  const Sample a{0.1 + 0.2, true}, b{2.5, false};
  EXPECT_EQ(csvRow(columns, a), "0.30000000000000004,0.3\n");
  EXPECT_EQ(csvRow(columns, b), ",\n");
  EXPECT_EQ(std::stod(csvSplit(csvRow(columns, a)).front()), a.x);  // reads back to the same double
  EXPECT_EQ(csvRow(columns, Sample{0.0, true}), "0.0,0\n");         // as nlohmann writes a double zero
  EXPECT_EQ(summaryJson(columns, a), (nlohmann::json{{"x", a.x}, {"x10", a.x}}));
  EXPECT_EQ(summaryJson(columns, b), (nlohmann::json{{"x", nullptr}, {"x10", nullptr}}));
  EXPECT_EQ(toJson(columns, b), (nlohmann::json{{"x", 2.5}, {"x10", 2.5}}));  // a record keeps its fields
}

}  // namespace
}  // namespace tov
