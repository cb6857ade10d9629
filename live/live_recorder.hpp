// Where a live session (live/live_session.hpp) writes its trials: the files of a batch of virtual
// operators (study/batch_folder.hpp) without batch.json and timing.json, plus live.json (the
// session). trials.csv and summary.json are rewritten after every trial, so that a session that
// stops leaves them whole.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/batch_folder.hpp"

namespace tov {

class LiveRecorder {
 public:
  /// `dir`: the folder (empty: record nothing, only count); `joints`: the arm's, for the execution
  /// trace's columns.
  LiveRecorder(const std::string& dir, int joints);
  /// Records trial `trial` (its traces, its record, the tables); `executes`: the person asked to
  /// execute the grasp; `costs`: the scenario's scored costs.
  void record(int trial, HapticTrialResult& r, bool executes, const std::vector<GraspCostKind>& costs);
  /// Writes live.json, the session's report.
  void finish(const nlohmann::json& session) const;
  /// The trials recorded.
  int count() const { return static_cast<int>(records_.size()); }

 private:
  std::optional<BatchFolder> folder_;
  int joints_;
  std::vector<TrialRecord> records_;
};

}  // namespace tov
