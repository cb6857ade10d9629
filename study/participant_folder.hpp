// The folder of one participant's study at the master (docs/study_protocol.md), written by `tovsim
// live --participant ID`, trial by trial, over as many sittings as it takes:
//
//   DIR/study.json                 the participant and the schedule (study/study_schedule.hpp),
//                                  written once; a later sitting must run the same schedule
//   DIR/jobs/<k>_<condition>.json  trial k's record (study/haptic_results.hpp), as in a batch
//   DIR/trace_<k>_<condition>.csv  its haptic trace; execution_<k>_<condition>.csv
//   DIR/trials/<k>.json            what the study adds to it: scenario, practice, repetition, clutch,
//                                  dropped torque, wall-clock start and end, software version;
//                                  written last, so that it means trial k is done
//   DIR/workload/<k>.json          its NASA-TLX ratings, given after it
//   DIR/trials.csv, summary.json, report.md   made from the done trials only (every sitting's)
//   DIR/sessions/<n>.json          sitting n: when, which trials, the device and the deadlines
//
// Nothing a sitting has written is overwritten by another: a sitting begins at the first trial of
// the schedule that is not done (a crashed or quit one resumes there), and the tables are made
// anew from every done trial. Every file is written atomically (core/atomic_file.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/workload.hpp"
#include "study/haptic_results.hpp"

namespace tov {

/// What the study records of a trial beside its TrialRecord.
struct StudyTrial {
  std::string participant;
  int trial = 0;         ///< its index in the schedule
  std::string scenario;  ///< the scenario's name
  std::string robot;     ///< its robot model file's stem
  std::string path;      ///< its path label (T1, ...)
  CueCondition condition = CueCondition::kGuided;
  bool practice = false;
  int repetition = 0;
  int clutch_ticks = 0;              ///< haptic ticks with the clutch held
  int dropped_torque_ticks = 0;      ///< ticks whose cue torque the device could not render
  double dropped_torque_peak = 0.0;  ///< N m, the largest such torque
  std::string started_at, ended_at;  ///< wall clock, UTC, ISO 8601 (the approach's start; the trial's end)
  std::string version;               ///< tovsim's
};

/// A trial of the schedule that is done: its study record, its trial record, its ratings if given.
struct DoneTrial {
  StudyTrial study;
  TrialRecord record;
  std::optional<Workload> workload;
};

class ParticipantFolder {
 public:
  explicit ParticipantFolder(std::string dir) : dir_(std::move(dir)) {}
  const std::string& dir() const { return dir_; }

  /// Creates the folder for `study` (study.json, created exclusively), or checks that it holds that
  /// study already (a later sitting). Throws ConfigError if it holds another one (another
  /// participant or schedule), files but no study.json, or an unreadable study.json. Removes the temporaries a killed
  /// sitting left.
  void claim(const nlohmann::json& study) const;

  /// An exclusive hold on the folder for one session (flock on study.json), released when it goes.
  class Lock {
   public:
    explicit Lock(int fd) : fd_(fd) {}
    Lock(Lock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    Lock(const Lock&) = delete;
    Lock& operator=(const Lock&) = delete;
    ~Lock();

   private:
    int fd_;
  };
  /// Takes the folder for this session (after claim). Throws ConfigError if another session holds it.
  Lock lock() const;

  /// The done trials (trials/<k>.json and jobs/<k>_<condition>.json both readable), by index; a
  /// trial whose ratings cannot be read is done, unrated.
  std::vector<DoneTrial> done() const;

  /// Writes a finished trial: its traces and record (as a batch does), then trials/<k>.json.
  void writeTrial(const StudyTrial& study, const TrialRecord& record, const HapticTrialResult& result,
                  int joints) const;
  /// workload/<k>.json.
  void writeWorkload(int trial, const Workload& w) const;
  /// trials.csv, summary.json and report.md from `done` (in its order).
  void writeTables(const std::vector<DoneTrial>& done) const;
  /// Trial k's ratings, if given and readable.
  std::optional<Workload> readWorkload(int trial) const;
  /// sessions/<n>.json, n the first free number (created exclusively); returns n.
  int newSession(const nlohmann::json& session) const;
  /// Rewrites sitting n's file (its end).
  void writeSession(int n, const nlohmann::json& session) const;

 private:
  std::string workloadFile(int trial) const;

  std::string dir_;
};

/// The table of done trials: per trial the study's columns, the record's (as trials.csv of a
/// batch has them, without its trial and condition), the TLX ratings and their raw mean (empty
/// cells where not given), then the wall-clock columns.
std::string studyTrialsCsv(const std::vector<DoneTrial>& done);

/// The participants, the trials done and practice, and per scenario, per condition, of the
/// measured (not practice) trials: the batch summary (hapticSummaryJson) and the workload: each
/// subscale's and the raw TLX's Stats.
nlohmann::json studySummaryJson(const std::vector<DoneTrial>& done);

/// The summary as a Markdown table, one row per scenario and condition.
std::string studyReportMarkdown(const std::vector<DoneTrial>& done);

/// Joins participant folders (each holding study.json) into `out_dir`, each as out_dir/<participant>,
/// with the study's summary.json and report.md over all of them.
/// Throws ConfigError for a folder that is not a participant's, a participant twice, or one
/// out_dir holds already.
void mergeStudies(const std::string& out_dir, const std::vector<std::string>& dirs);

/// Whether `dir` is a participant folder (holds study.json).
bool isParticipantFolder(const std::string& dir);

/// The wall clock now as UTC ISO 8601 with milliseconds ("2026-12-25T04:20:30.123Z").
std::string wallClockNow();

}  // namespace tov
