// The folder of a batch of haptic trials, written by a batch of virtual operators
// (study/haptic_study.hpp) and a merge of shards; a live session's participant folder
// (study/participant_folder.hpp) keeps its trials' files the same way:
//   DIR/batch.json                  what the batch is (scenario, seed, trials, conditions, shard)
//   DIR/jobs/<k>_<condition>.json   one record per finished trial
//   DIR/trace_<k>_<condition>.csv   its haptic trace; execution_<k>_<condition>.csv
//   DIR/trial_<k>_<condition>.*     a rendered trial's video and still
//   DIR/trials.csv, DIR/summary.json  made from the records only (same bytes however it ran)
//   DIR/timing.json                 wall time, threads, real-time factor of this run
// Every file is written atomically (core/atomic_file.hpp). A rerun resumes from the records; the
// shards of a batch merge into the unsharded files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/haptic_results.hpp"

namespace tov {

class BatchFolder {
 public:
  /// The folder `dir` (as given: messages name it so). Nothing is read or written here.
  explicit BatchFolder(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  /// "<k>_<condition>": the stem of a trial's files.
  static std::string stem(const HapticJob& job);
  /// DIR/trial_<k>_<condition>, without extension (the video and the still of a rendered trial).
  std::string videoStem(const HapticJob& job) const;

  /// Creates the folder and its jobs/.
  void create() const;
  /// Claims the folder for the batch `batch` describes (batch.json, created exclusively: of two runs
  /// started into one folder at once only one takes it for a new batch), or checks that it holds
  /// that batch already (a rerun resumes it). Throws ConfigError if it holds another, or its
  /// batch.json is unreadable.
  void claim(const nlohmann::json& batch) const;
  /// Removes the temporaries a killed run (SIGKILL, a crash) left in the folder and in jobs/: not
  /// results, so not kept.
  void removeStaleTemporaries() const;

  /// The record of `job`, if the folder holds a readable one (a damaged one, as a full disk may
  /// leave, is none: the trial is redone).
  std::optional<TrialRecord> finished(const HapticJob& job) const;
  /// Every readable record of the folder, by trial and then condition (the order of CueCondition).
  std::vector<TrialRecord> records() const;
  /// Writes a finished trial: with `traces`, its haptic trace and (if it has one) its execution
  /// trace (`joints`: the arm's, for the columns); then its record, last, so that a record means
  /// the trial's files are whole.
  void writeTrial(const TrialRecord& record, const HapticTrialResult& result, int joints, bool traces) const;
  /// trials.csv and summary.json from `records` (in their order). summary.json carries the batch's
  /// name (as `scenario`), seed and trials from `batch` (its batch.json), unless it is null.
  void writeTables(const std::vector<TrialRecord>& records, const nlohmann::json& batch) const;
  /// timing.json.
  void writeTiming(const nlohmann::json& timing) const;

 private:
  std::string dir_;
};

/// Joins shard folders of one batch into the new folder `out_dir`: their records and trial files,
/// batch.json (shard [0, 1]), trials.csv and summary.json, the same bytes as an unsharded run's.
/// Throws ConfigError if `out_dir` holds a batch, the folders are not the shards of one batch
/// (each once), a record is not its shard's, or a trial is missing or duplicated.
void mergeShards(const std::string& out_dir, const std::vector<std::string>& shard_dirs);

/// The bytes of file `path` ("" if it cannot be read).
std::string readFileBytes(const std::string& path);
/// The JSON file `path`; throws nlohmann::json::exception if it is not JSON.
nlohmann::json readJsonFile(const std::string& path);
/// Writes `j` to `path`, indented, atomically.
void writeJsonFile(const std::string& path, const nlohmann::json& j);

}  // namespace tov
