// A study's design and its folder: the balanced Latin square, schedules from their files, the
// participant folder's records and tables (study/latin_square.hpp, study/study_schedule.hpp,
// study/participant_folder.hpp).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "config/yaml_strict.hpp"
#include "study/latin_square.hpp"
#include "study/participant_folder.hpp"
#include "study/study_schedule.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace tov {
namespace {

namespace fs = std::filesystem;

// Balance, checked by counting (not by the construction): every row a permutation; every condition
// equally often at every position; every ordered pair of distinct conditions adjacent equally
// often; n rows for even n, 2n for odd n.
TEST(LatinSquare, IsBalancedForTwoThreeAndFourConditions) {
  for (int n : {2, 3, 4, 5, 6}) {
    const std::vector<std::vector<int>> rows = balancedLatinSquare(n);
    ASSERT_EQ(static_cast<int>(rows.size()), n % 2 == 0 ? n : 2 * n) << n;
    std::map<std::pair<int, int>, int> at, pairs;
    for (const std::vector<int>& r : rows) {
      ASSERT_EQ(static_cast<int>(r.size()), n);
      EXPECT_EQ(std::set<int>(r.begin(), r.end()).size(), static_cast<std::size_t>(n)) << "a permutation";
      for (int j = 0; j < n; ++j) ++at[{j, r[static_cast<std::size_t>(j)]}];
      for (int j = 0; j + 1 < n; ++j) ++pairs[{r[static_cast<std::size_t>(j)], r[static_cast<std::size_t>(j + 1)]}];
    }
    const int per_position = static_cast<int>(rows.size()) / n;
    EXPECT_EQ(static_cast<int>(at.size()), n * n) << n;
    for (const auto& [k, count] : at)
      EXPECT_EQ(count, per_position) << n << ": condition " << k.second << " at " << k.first;
    EXPECT_EQ(static_cast<int>(pairs.size()), n * (n - 1)) << n << ": every ordered pair occurs";
    const int per_pair = static_cast<int>(rows.size()) * (n - 1) / (n * (n - 1));
    for (const auto& [k, count] : pairs) EXPECT_EQ(count, per_pair) << n << ": " << k.first << " then " << k.second;
  }
  EXPECT_EQ(balancedLatinSquare(4)[0], (std::vector<int>{0, 1, 3, 2}));  // Williams' first row
}

// The participant's row: FNV-1a (its published test values), the same on every machine.
TEST(LatinSquare, TheParticipantsRowIsAStableHash) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
  for (const char* id : {"P01", "P02", "anna"}) EXPECT_EQ(latinSquareRow(id, 4), static_cast<int>(fnv1a64(id) % 4));
}

class ScheduleFile : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("tov_schedule_" + std::to_string(::getpid()));
  void SetUp() override {
    fs::create_directories(dir_);
    for (const char* s : {"a.yaml", "b.yaml"}) std::ofstream(dir_ / s) << "# a scenario\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    std::ofstream(dir_ / "schedule.yaml") << text;
    return (dir_ / "schedule.yaml").string();
  }
  std::string abs(const char* s) const { return fs::absolute(dir_ / s).lexically_normal().string(); }
};

TEST_F(ScheduleFile, AnExplicitListRunsInItsOrderWithItsRepetitionsNumbered) {
  const StudySchedule s = loadSchedule(write("trials:\n"
                                             "  - {scenario: a.yaml, condition: guided, practice: true}\n"
                                             "  - {scenario: a.yaml, condition: unguided, repetitions: 2}\n"
                                             "  - {scenario: b.yaml, condition: guided}\n"
                                             "  - {scenario: a.yaml, condition: unguided}\n"),
                                       "P01");
  ASSERT_EQ(s.trials.size(), 5u);
  EXPECT_EQ(s.latin_rows, 0);
  EXPECT_TRUE(s.trials[0].practice);
  EXPECT_EQ(s.trials[0].scenario, abs("a.yaml"));
  EXPECT_EQ(s.trials[1].condition, CueCondition::kUnguided);
  EXPECT_EQ(s.trials[2].repetition, 1);
  EXPECT_EQ(s.trials[3].scenario, abs("b.yaml"));
  EXPECT_EQ(s.trials[4].repetition, 2) << "the third of a.yaml unguided";
}

TEST_F(ScheduleFile, ABalancedOneFollowsTheParticipantsRowsWithThePracticeFirst) {
  const std::string file = write(
      "balanced:\n  scenarios: [a.yaml, b.yaml]\n  conditions: [unguided, guided]\n"
      "  repetitions: 2\n  practice: 1\n");
  const StudySchedule s = loadSchedule(file, "P01");
  ASSERT_EQ(s.trials.size(), 2u + 8u);
  EXPECT_EQ(s.latin_rows, 4);
  EXPECT_EQ(s.latin_row, latinSquareRow("P01", 4));
  // Cells scenario-major: 0 a unguided, 1 a guided, 2 b unguided, 3 b guided.
  const auto cell = [&](const ScheduledTrial& t) {
    return (t.scenario == abs("b.yaml") ? 2 : 0) + (t.condition == CueCondition::kGuided ? 1 : 0);
  };
  const std::vector<std::vector<int>> square = balancedLatinSquare(4);
  for (int block = 0; block < 2; ++block)
    for (int j = 0; j < 4; ++j) {
      const ScheduledTrial& t = s.trials[static_cast<std::size_t>(2 + 4 * block + j)];
      EXPECT_FALSE(t.practice);
      EXPECT_EQ(t.repetition, block);
      EXPECT_EQ(cell(t), square[static_cast<std::size_t>((s.latin_row + block) % 4)][static_cast<std::size_t>(j)]);
    }
  // The practice: each condition once, on the first block's first scenario, in the order it meets them.
  EXPECT_TRUE(s.trials[0].practice && s.trials[1].practice);
  EXPECT_EQ(s.trials[0].scenario, s.trials[2].scenario);
  EXPECT_EQ(s.trials[0].condition, s.trials[2].condition);
  EXPECT_NE(s.trials[0].condition, s.trials[1].condition);
  // Another participant may get another row; the same one always the same schedule.
  EXPECT_EQ(scheduleJson(loadSchedule(file, "P01")), scheduleJson(s));
}

TEST_F(ScheduleFile, BadFilesNameTheirPlace) {
  const auto fails = [&](const std::string& text, const std::string& what) {
    try {
      loadSchedule(write(text), "P01");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("schedule.yaml:"), std::string::npos) << e.what();
    }
  };
  fails("trials:\n  - {scenario: a.yaml, condition: sideways}\n", "unknown condition 'sideways'");
  fails("trials:\n  - {scenario: c.yaml, condition: guided}\n", "no scenario file");
  fails("trials:\n  - {scenario: a.yaml}\n", "missing key 'condition'");
  fails("trials: []\n", "expected a non-empty list");
  fails("balanced:\n  scenarios: [a.yaml]\n  conditions: [guided, guided]\n  repetitions: 1\n", "'guided' twice");
  fails("balanced:\n  scenarios: [a.yaml]\n  conditions: [guided]\n  repetitions: 1.5\n", "expected an integer");
  fails("trials:\n  - {scenario: a.yaml, condition: guided}\nbalanced: {}\n", "either 'trials' or 'balanced'");
  fails("order: []\n", "unknown key 'order'");
}

// Every schedule shipped in scenarios/schedules/ loads, names existing scenarios, and a balanced
// one gives each participant every cell `repetitions` times.
TEST(ShippedSchedules, LoadAndAreBalanced) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(test::sourcePath("scenarios/schedules"))) {
    const StudySchedule s = loadSchedule(e.path().string(), "P01");
    ASSERT_FALSE(s.trials.empty()) << e.path();
    std::map<std::pair<std::string, CueCondition>, int> cells;
    for (const ScheduledTrial& t : s.trials) {
      EXPECT_TRUE(fs::is_regular_file(t.scenario)) << t.scenario;
      if (!t.practice) ++cells[{t.scenario, t.condition}];
    }
    if (s.latin_rows > 0) {
      for (const auto& [cell, count] : cells) EXPECT_EQ(count, cells.begin()->second) << cell.first;
    }
    ++n;
  }
  EXPECT_GE(n, 1);
}

class Participant : public ::testing::Test {
 protected:
  fs::path dir_ = fs::temp_directory_path() / ("tov_participant_" + std::to_string(::getpid()));
  void TearDown() override { fs::remove_all(dir_); }

  static DoneTrial trial(int k, CueCondition c, bool practice, double H) {
    DoneTrial d;
    d.study.participant = "P01";
    d.study.trial = k;
    d.study.scenario = "exp2_T1";
    d.study.condition = c;
    d.study.practice = practice;
    d.study.started_at = "2026-12-25T10:00:00.000Z";
    d.record.trial = k;
    d.record.condition = c;
    d.record.status = "ok";
    d.record.admissible = d.record.feasible = true;
    d.record.tov.H = H;
    return d;
  }
};

TEST_F(Participant, AFolderHoldsOneStudyAndItsDoneTrials) {
  const ParticipantFolder folder((dir_ / "P01").string());
  const nlohmann::json study = {{"participant", "P01"}, {"schedule", {1, 2}}};
  folder.claim(study);
  folder.claim(study);  // a later sitting
  EXPECT_THROW(folder.claim({{"participant", "P01"}, {"schedule", {1, 2, 3}}}), ConfigError);
  EXPECT_TRUE(folder.done().empty());

  HapticTrialResult result;
  const DoneTrial t0 = trial(0, CueCondition::kGuided, true, 5.0), t1 = trial(1, CueCondition::kUnguided, false, 6.0);
  folder.writeTrial(t0.study, t0.record, result, 6);
  folder.writeTrial(t1.study, t1.record, result, 6);
  Workload w;
  w.ratings = {10, 20, 30, 40, 50, 60};
  folder.writeWorkload(1, w);
  const std::vector<DoneTrial> done = folder.done();
  ASSERT_EQ(done.size(), 2u);
  EXPECT_FALSE(done[0].workload.has_value());
  ASSERT_TRUE(done[1].workload.has_value());
  EXPECT_DOUBLE_EQ(done[1].workload->raw(), 35.0);
  EXPECT_EQ(done[1].study.started_at, t1.study.started_at);
  EXPECT_EQ(done[1].record.tov.H, 6.0);

  // Damaged ratings leave the trial done, unrated (it is not run again).
  std::ofstream(dir_ / "P01/workload/1.json") << "{\"mental\": ";
  ASSERT_EQ(folder.done().size(), 2u);
  EXPECT_FALSE(folder.done()[1].workload.has_value());

  // A study record without its trial record (a sitting killed between the two) is no done trial.
  fs::remove(dir_ / "P01/jobs/0_guided.json");
  EXPECT_EQ(folder.done().size(), 1u);

  // A trial run again after a killed attempt that executed leaves no execution trace of that attempt.
  std::ofstream(dir_ / "P01/execution_0_guided.csv") << "t_s\n0\n";
  folder.writeTrial(t0.study, t0.record, result, 6);
  EXPECT_FALSE(fs::exists(dir_ / "P01/execution_0_guided.csv"));

  // One session at a time: a second hold on the folder is refused while the first lasts.
  {
    const ParticipantFolder::Lock held = folder.lock();
    EXPECT_THROW(folder.lock(), ConfigError);
  }
  EXPECT_NO_THROW(folder.lock());

  // Sittings never share a log.
  EXPECT_EQ(folder.newSession({{"n", 0}}), 0);
  EXPECT_EQ(folder.newSession({{"n", 1}}), 1);

  // A folder of something else is not taken over.
  fs::create_directories(dir_ / "batch");
  std::ofstream(dir_ / "batch/trials.csv") << "trial\n";
  EXPECT_THROW(ParticipantFolder((dir_ / "batch").string()).claim(study), ConfigError);

  // Merged: each participant's folder and the study's report over all of them.
  const ParticipantFolder second((dir_ / "P02").string());
  second.claim({{"participant", "P02"}, {"schedule", {1, 2}}});
  DoneTrial t2 = trial(0, CueCondition::kUnguided, false, 7.0);
  t2.study.participant = "P02";
  second.writeTrial(t2.study, t2.record, result, 6);
  mergeStudies((dir_ / "all").string(), {folder.dir(), second.dir()});
  EXPECT_TRUE(fs::exists(dir_ / "all/P01/trials/1.json"));
  EXPECT_TRUE(fs::exists(dir_ / "all/P02/trials/0.json"));
  const std::string report = test::fileText(dir_ / "all/report.md");
  EXPECT_NE(report.find("# 2 participants"), std::string::npos) << report;
  EXPECT_NE(report.find("| exp2_T1 | unguided | 2 |"), std::string::npos) << report;
  EXPECT_THROW(mergeStudies((dir_ / "all").string(), {folder.dir()}), ConfigError) << "P01 is there already";
}

TEST_F(Participant, TheTablesPutTheStudysColumnsAroundTheRecordsAndLeaveThePracticeOut) {
  std::vector<DoneTrial> done = {
      trial(0, CueCondition::kGuided, true, 1.0), trial(1, CueCondition::kGuided, false, 5.0),
      trial(2, CueCondition::kUnguided, false, 7.0), trial(3, CueCondition::kGuided, false, 6.0)};
  done[1].workload = Workload{{20, 20, 20, 20, 20, 20}};
  done[3].workload = Workload{{40, 40, 40, 40, 40, 40}};
  const std::string csv = studyTrialsCsv(done);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("participant,trial,scenario,robot,path,condition,practice,repetition,status,", 0), 0u)
      << header;
  EXPECT_NE(header.find(",tlx_mental,tlx_physical,tlx_temporal,tlx_performance,tlx_effort,tlx_frustration,tlx_raw,"),
            std::string::npos);
  EXPECT_EQ(header.substr(header.size() - 27), "started_at,ended_at,version");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  const nlohmann::json s = studySummaryJson(done);
  EXPECT_EQ(s["practice"], 1);
  const nlohmann::json& guided = s["scenarios"]["exp2_T1"]["conditions"]["guided"];
  EXPECT_EQ(guided["trials"], 2) << "the practice trial is left out";
  EXPECT_DOUBLE_EQ(guided["H"]["mean"].get<double>(), 5.5);
  const nlohmann::json& tlx = s["scenarios"]["exp2_T1"]["workload"]["guided"]["raw_tlx"];
  EXPECT_DOUBLE_EQ(tlx["mean"].get<double>(), 30.0);
  EXPECT_EQ(tlx["n"], 2);
  EXPECT_FALSE(s["scenarios"]["exp2_T1"]["workload"].contains("unguided")) << "no ratings, no workload";
  const std::string md = studyReportMarkdown(done);
  EXPECT_NE(md.find("| exp2_T1 | guided | 2 |"), std::string::npos) << md;
}

}  // namespace
}  // namespace tov
