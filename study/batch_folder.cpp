#include "study/batch_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "config/yaml_strict.hpp"
#include "core/atomic_file.hpp"
#include "study/columns.hpp"
#include "study/execution_batch.hpp"

namespace tov {

namespace fs = std::filesystem;

namespace {

constexpr const char* kBatchFile = "batch.json";
constexpr const char* kJobsFolder = "jobs";
/// The prefixes of a trial's own files beside its record: its traces and its video.
constexpr const char* kTracePrefix = "trace_";
constexpr const char* kExecutionPrefix = "execution_";
constexpr const char* kVideoPrefix = "trial_";

/// The batch description without the shard (what all shards of one batch share).
nlohmann::json withoutShard(nlohmann::json j) {
  j.erase("shard");
  return j;
}

/// Job order: trial-major, conditions in the batch's order (`conditions`: batch.json's).
void sortRecords(std::vector<TrialRecord>& records, const nlohmann::json& conditions) {
  auto rank = [&](CueCondition c) {
    for (size_t i = 0; i < conditions.size(); ++i)
      if (conditions[i].get<std::string>() == conditionName(c)) return static_cast<int>(i);
    return 99;
  };
  std::sort(records.begin(), records.end(), [&](const TrialRecord& a, const TrialRecord& b) {
    return a.trial != b.trial ? a.trial < b.trial : rank(a.condition) < rank(b.condition);
  });
}

/// A shard folder's batch.json and its shard K of N.
struct Shard {
  nlohmann::json batch;
  int index = 0, count = 0;
};

/// Shard folder `dir`'s description (`out`: the merge's folder, which it must not be).
Shard readShard(const std::string& dir, const fs::path& out) {
  const fs::path batch_file = fs::path(dir) / kBatchFile;
  if (!fs::exists(batch_file)) throw ConfigError(dir + ": no batch.json: not a batch folder");
  if (fs::exists(out) && fs::equivalent(out, dir)) throw ConfigError(dir + ": merge into a new folder, not a shard's");
  Shard s;
  try {
    s.batch = readJsonFile(batch_file.string());
    s.index = jsonValue<int>(s.batch.at("shard").at(0));
    s.count = jsonValue<int>(s.batch.at("shard").at(1));
    jsonValue<int>(s.batch.at("trials"));
    s.batch.at("conditions").size();
  } catch (const std::exception&) {
    throw ConfigError(batch_file.string() + ": unreadable or not a batch description");
  }
  return s;
}

/// Shard `s`'s records (each checked to be one of its trials), copied into out/jobs and appended
/// to `records`; then its trials' files, copied into `out`.
void mergeShard(const std::string& dir, const Shard& s, const fs::path& out, std::vector<TrialRecord>& records) {
  const int trials = jsonValue<int>(s.batch["trials"]);
  if (fs::exists(fs::path(dir) / kJobsFolder))
    for (const auto& entry : fs::directory_iterator(fs::path(dir) / kJobsFolder)) {
      if (entry.path().extension() != ".json") continue;
      TrialRecord rec;
      try {
        rec = recordFromJson(readJsonFile(entry.path().string()));
      } catch (const std::exception& e) {
        throw ConfigError(entry.path().string() + ": " + e.what());
      }
      if (rec.trial < 0 || rec.trial >= trials || rec.trial % s.count != s.index)
        throw ConfigError(entry.path().string() + ": trial " + std::to_string(rec.trial) +
                          " does not belong to shard " + std::to_string(s.index) + "/" + std::to_string(s.count));
      records.push_back(rec);
      fs::create_directories(out / kJobsFolder);
      fs::copy_file(entry.path(), out / kJobsFolder / entry.path().filename(), fs::copy_options::overwrite_existing);
    }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() &&
        (name.rfind(kTracePrefix, 0) == 0 || name.rfind(kExecutionPrefix, 0) == 0 || name.rfind(kVideoPrefix, 0) == 0))
      fs::copy_file(entry.path(), out / name, fs::copy_options::overwrite_existing);
  }
}

/// The merged records, checked complete (`batch`: the shards' common description) and in job order.
void checkAndSortMerged(std::vector<TrialRecord>& records, const nlohmann::json& batch) {
  const int expected = jsonValue<int>(batch["trials"]) * static_cast<int>(batch["conditions"].size());
  if (static_cast<int>(records.size()) != expected)
    throw ConfigError("merge: " + std::to_string(records.size()) + " of " + std::to_string(expected) +
                      " trials finished; rerun the unfinished shards (they resume)");
  sortRecords(records, batch["conditions"]);
  for (size_t i = 1; i < records.size(); ++i)
    if (records[i].trial == records[i - 1].trial && records[i].condition == records[i - 1].condition)
      throw ConfigError("merge: trial " + std::to_string(records[i].trial) + " " + conditionName(records[i].condition) +
                        " appears twice");
}

}  // namespace

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string BatchFolder::stem(const HapticJob& job) {
  return std::to_string(job.trial) + "_" + conditionName(job.condition);
}

std::string BatchFolder::videoStem(const HapticJob& job) const { return dir_ + "/" + kVideoPrefix + stem(job); }

void BatchFolder::create() const { fs::create_directories(fs::path(dir_) / kJobsFolder); }

void BatchFolder::claim(const nlohmann::json& batch) const {
  const fs::path out(dir_);
  const fs::path batch_file = out / kBatchFile;
  fs::create_directories(out);
  if (createFileExclusive(batch_file.string(), batch.dump(2) + "\n")) return;
  nlohmann::json existing;
  try {
    existing = readJsonFile(batch_file.string());
  } catch (const std::exception&) {
    throw ConfigError(batch_file.string() + ": unreadable; remove it or choose another --out");
  }
  if (existing != batch)
    throw ConfigError(dir_ + " holds another batch (" + existing.dump() + "); choose another --out or remove it");
}

void BatchFolder::removeStaleTemporaries() const {
  tov::removeStaleTemporaries(dir_);
  tov::removeStaleTemporaries((fs::path(dir_) / kJobsFolder).string());
}

std::optional<TrialRecord> BatchFolder::finished(const HapticJob& job) const {
  const fs::path f = fs::path(dir_) / kJobsFolder / (stem(job) + ".json");
  if (!fs::exists(f)) return std::nullopt;
  try {
    return recordFromJson(readJsonFile(f.string()));
  } catch (const std::exception&) {
    return std::nullopt;  // cannot happen with atomic writes, but a disk can fill
  }
}

std::vector<TrialRecord> BatchFolder::records() const {
  std::vector<TrialRecord> out;
  const fs::path jobs = fs::path(dir_) / kJobsFolder;
  if (!fs::is_directory(jobs)) return out;
  for (const auto& e : fs::directory_iterator(jobs)) {
    if (e.path().extension() != ".json") continue;
    try {
      out.push_back(recordFromJson(readJsonFile(e.path().string())));
    } catch (const std::exception&) {
      // a damaged record (a full disk) is no trial, as in finished()
    }
  }
  std::sort(out.begin(), out.end(), [](const TrialRecord& a, const TrialRecord& b) {
    return std::make_pair(a.trial, a.condition) < std::make_pair(b.trial, b.condition);
  });
  return out;
}

void BatchFolder::writeTrial(const TrialRecord& record, const HapticTrialResult& result, int joints,
                             bool traces) const {
  const fs::path out(dir_);
  const std::string s = stem({record.trial, record.condition});
  if (traces) writeFileAtomic((out / (kTracePrefix + s + ".csv")).string(), hapticTraceCsv(result.trace));
  const fs::path execution = out / (kExecutionPrefix + s + ".csv");
  if (traces && !result.execution_trace.empty())
    writeFileAtomic(execution.string(), traceCsv(result.execution_trace, joints));
  else
    fs::remove(execution);  // an earlier, killed attempt's (this one did not execute)
  writeFileAtomic((out / kJobsFolder / (s + ".json")).string(), recordJson(record).dump() + "\n");
}

void BatchFolder::writeTables(const std::vector<TrialRecord>& records, const nlohmann::json& batch) const {
  const fs::path out(dir_);
  writeFileAtomic((out / "trials.csv").string(), trialsCsv(records));
  nlohmann::json summary = hapticSummaryJson(records);
  if (!batch.is_null()) {
    summary["scenario"] = batch["name"];
    summary["seed"] = batch["seed"];
    summary["trials"] = batch["trials"];
  }
  writeJsonFile((out / "summary.json").string(), summary);
}

void BatchFolder::writeTiming(const nlohmann::json& timing) const {
  writeJsonFile((fs::path(dir_) / "timing.json").string(), timing);
}

nlohmann::json readJsonFile(const std::string& path) { return nlohmann::json::parse(readFileBytes(path)); }

void writeJsonFile(const std::string& path, const nlohmann::json& j) { writeFileAtomic(path, j.dump(2) + "\n"); }

void mergeShards(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  if (shard_dirs.empty()) throw ConfigError("merge: no shard folders given");
  if (fs::exists(fs::path(out_dir) / kBatchFile))
    throw ConfigError(out_dir + " already holds a batch; merge into a new folder");
  fs::create_directories(out_dir);
  const fs::path out(out_dir);
  nlohmann::json common;
  int count = -1;
  std::set<int> shards;
  std::vector<TrialRecord> records;
  for (const std::string& dir : shard_dirs) {
    const Shard s = readShard(dir, out);
    if (common.is_null())
      common = withoutShard(s.batch);
    else if (withoutShard(s.batch) != common)
      throw ConfigError(dir + ": a shard of another batch");
    if (count >= 0 && s.count != count)
      throw ConfigError(dir + ": shard count " + std::to_string(s.count) + " differs");
    count = s.count;
    if (!shards.insert(s.index).second) throw ConfigError(dir + ": shard " + std::to_string(s.index) + " given twice");
    mergeShard(dir, s, out, records);
  }
  if (static_cast<int>(shards.size()) != count)
    throw ConfigError("merge: " + std::to_string(shards.size()) + " of " + std::to_string(count) + " shards given");
  checkAndSortMerged(records, common);
  nlohmann::json batch = common;
  batch["shard"] = {0, 1};
  writeJsonFile((out / kBatchFile).string(), batch);
  BatchFolder(out_dir).writeTables(records, batch);
}

}  // namespace tov
