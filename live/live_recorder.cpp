#include "live/live_recorder.hpp"

namespace tov {

LiveRecorder::LiveRecorder(const std::string& dir, int joints) : joints_(joints) {
  if (dir.empty()) return;
  folder_.emplace(dir);
  folder_->create();
}

void LiveRecorder::record(int trial, HapticTrialResult& r, bool executes, const std::vector<GraspCostKind>& costs) {
  records_.push_back(makeRecord({trial, r.condition}, r, executes, costs));
  if (!folder_) return;
  folder_->writeTrial(records_.back(), r, joints_, true);
  folder_->writeTables(records_, nullptr);  // no batch.json: the summary of the records alone
}

void LiveRecorder::finish(const nlohmann::json& session) const {
  if (folder_) folder_->writeJson("live.json", session);
}

}  // namespace tov
