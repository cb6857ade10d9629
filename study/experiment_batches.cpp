// The summary of a set of haptic batches (experiment 2 and the studies beyond it), with the
// paper's numbers beside each path's.
#include <stdexcept>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "study/columns.hpp"
#include "study/experiment_parts.hpp"

namespace tov {

namespace {

/// The object's pose (centre, world frame) at s.
struct PathSample {
  double s = 0.0;
  Pose7 pose{};
};

constexpr const char* kPathPoseCells[] = {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"};

const Columns<PathSample> kPathColumns = {
    field<&PathSample::s>("s"),
    field<&PathSample::pose>("").run(kPathPoseCells),
};

/// path.csv: the object's path of a batch's scenario at s = 0, 0.01, ..., 1.
std::string pathCsv(const std::string& scenario) {
  const auto object_path = makeObjectPath(loadScenario(scenario));
  std::vector<PathSample> samples;
  for (int k = 0; k <= 100; ++k) samples.push_back({k / 100.0, poseToArray(object_path->sample(k / 100.0).T_ro)});
  return csvTable(kPathColumns, samples);
}

}  // namespace

ExperimentTables summarizeHapticBatches(const Experiment& e, const std::vector<StudyArgs>& batches,
                                        const std::vector<StudyOutcome>& outcomes) {
  if (batches.size() != e.scenarios.size() || outcomes.size() != batches.size())
    throw std::logic_error(std::string(e.name) + ": a batch and an outcome per scenario are due");
  ExperimentTables tables;
  for (size_t i = 0; i < batches.size(); ++i) {
    const std::string path(e.scenarios[i].label);
    nlohmann::json s = hapticSummaryJson(outcomes[i].records);
    s["paper"] = paperJson(path);
    tables.summary[path] = s;
    tables.files.emplace_back(batches[i].out_dir + "/path.csv", pathCsv(batches[i].scenario));
  }
  return tables;
}

}  // namespace tov
