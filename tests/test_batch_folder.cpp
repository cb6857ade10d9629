// The batch folder without running trials: synthetic results are written as a batch would write
// them. A claim takes an empty folder once (also against runs claiming at once), keeps its own
// batch and refuses another; resume finds the finished records only; the shards merged are the
// unsharded folder byte for byte; and a write that fails (a file size limit) leaves every file as
// it was, no temporary, and no record for a trial whose traces were not written.
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "config/yaml_strict.hpp"
#include "core/atomic_file.hpp"
#include "study/batch_folder.hpp"
#include "test_files.hpp"

namespace tov {
namespace {

namespace fs = std::filesystem;

constexpr int kTrials = 5;
constexpr int kJoints = 6;
constexpr CueCondition kConditions[] = {CueCondition::kUnguided, CueCondition::kGuided};

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tov_folder_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json batchOf(int seed, int shard_index = 0, int shard_count = 1) {
  return {{"scenario", "/scenarios/synthetic.yaml"},
          {"content_hash", "0123456789abcdef"},
          {"traces", true},
          {"name", "synthetic"},
          {"seed", seed},
          {"trials", kTrials},
          {"conditions", {"unguided", "guided"}},
          {"shard", {shard_index, shard_count}}};
}

/// A trial's result with values that differ per trial and condition; every other trial executed
/// (with an execution trace), every third infeasible. `rows`: haptic trace rows.
HapticTrialResult syntheticResult(int trial, CueCondition c, int rows = 3) {
  HapticTrialResult r;
  r.condition = c;
  r.T_og = makePose(Vec3(0.01 * trial, 0.002, -0.001), so3Exp(Vec3(0.0, 0.1 * trial, 0.0)));
  r.approach_time = 3.0 + 0.125 * trial;
  r.operator_closed = true;
  r.feasible = trial % 3 != 0;
  r.tov.H = 2.0 + trial + (c == CueCondition::kGuided ? -0.75 : 0.0);
  r.reason = r.feasible ? "ok" : "infeasible: singular";
  r.cue_ticks = 100;
  r.saturated_ticks = 10 * trial;
  for (int k = 0; k < rows; ++k) {
    HapticTraceRow row;
    row.t = 0.01 * k;
    row.H = r.tov.H + k;
    r.trace.push_back(row);
  }
  if (trial % 2 == 0) {
    r.executed = true;
    r.execution.mean_joint_speed = 0.1 * (trial + 1);
    TraceRow row;
    row.q = VecQ::Constant(kJoints, 0.1 * trial);
    row.qd = VecQ::Zero(kJoints);
    r.execution_trace.push_back(row);
  }
  return r;
}

/// Writes shard `shard` of `count` of the synthetic batch of `seed` into `f` as a batch run does: claim,
/// each trial's files, then the tables.
void writeBatch(const BatchFolder& f, int shard, int count, int seed = 1) {
  const nlohmann::json batch = batchOf(seed, shard, count);
  f.claim(batch);
  std::vector<TrialRecord> records;
  for (int k = 0; k < kTrials; ++k) {
    if (k % count != shard) continue;
    for (CueCondition c : kConditions) {
      const HapticTrialResult r = syntheticResult(k, c);
      records.push_back(makeRecord({k, c}, r, true, {}));
      f.writeTrial(records.back(), r, kJoints, true);
    }
  }
  f.writeTables(records, batch);
}

/// Every file below `dir` by its relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = test::fileText(e.path());
  return files;
}

/// Runs `f` in a child process and returns its exit code (f's return value; 99 if it threw).
template <typename F>
int inChild(F f) {
  const pid_t child = ::fork();
  if (child == 0) {
    int code = 99;
    try {
      code = f();
    } catch (...) {
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BatchFolder, AClaimKeepsItsOwnBatchAndRefusesAnother) {
  const fs::path dir = freshDir("claim");
  const BatchFolder f(dir.string());
  f.claim(batchOf(1));
  EXPECT_EQ(test::fileText(dir / "batch.json"), batchOf(1).dump(2) + "\n");
  EXPECT_NO_THROW(f.claim(batchOf(1)));  // the same batch: a rerun resumes it
  EXPECT_THROW(f.claim(batchOf(2)), ConfigError);
  EXPECT_THROW(f.claim(batchOf(1, 1, 2)), ConfigError);  // another shard is another batch's folder
  EXPECT_EQ(test::fileText(dir / "batch.json"), batchOf(1).dump(2) + "\n");
  std::ofstream(dir / "batch.json") << "{ not json";
  EXPECT_THROW(f.claim(batchOf(1)), ConfigError);
  EXPECT_EQ(tree(dir).size(), 1u) << "no temporary of the claims is left";
  fs::remove_all(dir);
}

TEST(BatchFolder, OfRunsClaimingOneFolderAtOnceOneTakesIt) {
  const fs::path dir = freshDir("race");
  const BatchFolder f(dir.string());
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  std::vector<pid_t> children;
  for (int i = 0; i < 4; ++i) {
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(go[1]);
      char c;
      (void)!::read(go[0], &c, 1);  // all start when the parent closes the pipe
      try {
        f.claim(batchOf(10 + i));
        ::_exit(0);
      } catch (const ConfigError&) {
        ::_exit(1);
      } catch (...) {
        ::_exit(2);
      }
    }
    children.push_back(child);
  }
  ::close(go[0]);
  ::close(go[1]);
  int took = 0, refused = 0;
  for (pid_t child : children) {
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    took += WEXITSTATUS(status) == 0;
    refused += WEXITSTATUS(status) == 1;
  }
  EXPECT_EQ(took, 1);
  EXPECT_EQ(refused, 3);
  const int seed = nlohmann::json::parse(test::fileText(dir / "batch.json")).at("seed").get<int>();
  EXPECT_GE(seed, 10);
  EXPECT_LT(seed, 14);
  EXPECT_EQ(tree(dir).size(), 1u);
  fs::remove_all(dir);
}

TEST(BatchFolder, ResumeFindsTheFinishedRecordsOnly) {
  const fs::path dir = freshDir("resume");
  const BatchFolder f(dir.string());
  const HapticTrialResult r = syntheticResult(2, CueCondition::kGuided);
  const TrialRecord rec = makeRecord({2, CueCondition::kGuided}, r, true, {});
  f.writeTrial(rec, r, kJoints, true);
  const std::optional<TrialRecord> back = f.finished({2, CueCondition::kGuided});
  ASSERT_TRUE(back);
  EXPECT_EQ(recordJson(*back), recordJson(rec));
  EXPECT_FALSE(f.finished({2, CueCondition::kUnguided}));
  EXPECT_FALSE(f.finished({3, CueCondition::kGuided}));
  EXPECT_TRUE(fs::exists(dir / "trace_2_guided.csv"));
  EXPECT_TRUE(fs::exists(dir / "execution_2_guided.csv"));
  // A damaged record is none: the trial is redone.
  std::ofstream(dir / "jobs" / "1_guided.json") << "{\"trial\": 1";
  EXPECT_FALSE(f.finished({1, CueCondition::kGuided}));
  // The temporaries of a run that is gone go, this run's stay.
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const fs::path stale = dir / "jobs" / ("0_guided.json.tmp." + std::to_string(gone) + ".0");
  const fs::path mine = dir / ("trials.csv.tmp." + std::to_string(::getpid()) + ".0");
  std::ofstream(stale) << "partial";
  std::ofstream(mine) << "partial";
  f.removeStaleTemporaries();
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(mine));
  EXPECT_FALSE(f.finished({0, CueCondition::kGuided}));
  fs::remove_all(dir);
}

TEST(BatchFolder, MergedShardsAreTheUnshardedFolder) {
  const fs::path dir = freshDir("merge");
  writeBatch(BatchFolder((dir / "all").string()), 0, 1);
  for (int k = 0; k < 3; ++k) writeBatch(BatchFolder((dir / ("shard" + std::to_string(k))).string()), k, 3);
  const std::string s0 = (dir / "shard0").string(), s1 = (dir / "shard1").string(), s2 = (dir / "shard2").string();
  mergeShards((dir / "merged").string(), {s2, s0, s1});  // in any order
  const auto all = tree(dir / "all"), merged = tree(dir / "merged");
  // batch.json and the tables, 10 records, 10 haptic traces, 6 execution traces (trials 0, 2, 4).
  EXPECT_EQ(all.size(), 3u + 10 + 10 + 6);
  EXPECT_EQ(merged, all);
  // Not the shards of one batch, each once: refused.
  EXPECT_THROW(mergeShards((dir / "bad1").string(), {s0, s1}), ConfigError);
  EXPECT_THROW(mergeShards((dir / "bad2").string(), {s0, s1, s1}), ConfigError);
  EXPECT_THROW(mergeShards((dir / "merged").string(), {s0, s1, s2}), ConfigError);  // it holds a batch
  writeBatch(BatchFolder((dir / "other").string()), 1, 3, 2);                       // another seed's shard 1
  EXPECT_THROW(mergeShards((dir / "bad3").string(), {s0, (dir / "other").string(), s2}), ConfigError);
  // A record in the wrong shard, or one missing: refused.
  fs::copy_file(dir / "shard1" / "jobs" / "1_guided.json", dir / "shard0" / "jobs" / "1_guided.json");
  EXPECT_THROW(mergeShards((dir / "bad4").string(), {s0, s1, s2}), ConfigError);
  fs::remove(dir / "shard0" / "jobs" / "1_guided.json");
  fs::remove(dir / "shard0" / "jobs" / "3_guided.json");
  EXPECT_THROW(mergeShards((dir / "bad5").string(), {s0, s1, s2}), ConfigError);
  fs::remove_all(dir);
}

TEST(BatchFolder, AWriteThatFailsLeavesEveryFileAsItWas) {
  const fs::path dir = freshDir("atomic");
  const BatchFolder f(dir.string());
  writeBatch(f, 0, 1);
  const auto before = tree(dir);
  // Tables and traces larger than the file size limit of a child process: each write fails.
  std::vector<TrialRecord> many;
  for (int k = 0; k < 100; ++k)
    many.push_back(makeRecord({k, CueCondition::kGuided}, syntheticResult(k, CueCondition::kGuided), true, {}));
  const HapticTrialResult long_trace = syntheticResult(7, CueCondition::kGuided, 200);
  const TrialRecord rec = makeRecord({7, CueCondition::kGuided}, long_trace, true, {});
  const int limit = 4096;  // bytes; every file of the batch above is smaller
  for (const auto& [name, bytes] : before) ASSERT_LT(bytes.size(), static_cast<size_t>(limit)) << name;
  auto limited = [&](auto write) {
    return inChild([&] {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit r{limit, limit};
      if (::setrlimit(RLIMIT_FSIZE, &r) != 0) return 3;
      try {
        write();
      } catch (const FileError&) {
        return 0;
      }
      return 1;
    });
  };
  EXPECT_EQ(limited([&] { f.writeTables(many, batchOf(1)); }), 0);
  EXPECT_EQ(limited([&] { f.writeTrial(rec, long_trace, kJoints, true); }), 0);
  EXPECT_EQ(tree(dir), before) << "a file changed, or a temporary or a record was left";
  EXPECT_FALSE(f.finished({7, CueCondition::kGuided}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tov
