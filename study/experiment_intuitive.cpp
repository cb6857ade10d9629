// The intuitive grasp's TOV on T1-T3 (tov_intuitive.csv).
#include <cmath>
#include <limits>

#include "config/tov_setup.hpp"
#include "core/atomic_file.hpp"
#include "study/columns.hpp"
#include "study/experiment_parts.hpp"
#include "study/tov_report.hpp"

namespace tov {

namespace {

/// One path's row of tov_intuitive.csv, from the evaluation's JSON (evalJson); NaN where that has
/// null.
struct IntuitiveRow {
  std::string path;
  bool feasible = false;
  std::string reason;
  double H = 0.0, mean_radius = 0.0, joint_velocity_integral = 0.0, min_singular_value = 0.0, min_singular_s = 0.0;
  bool near_singularity = false;
};

template <double IntuitiveRow::*M>
bool exists(const IntuitiveRow& r) {
  return !std::isnan(r.*M);
}

template <double IntuitiveRow::*M>
Column<IntuitiveRow> number(const char* csv, const char* json) {
  return field<M>(csv, json).when(exists<M>).exactly();
}

/// tov_intuitive.csv's columns (numbers as the evaluation's JSON writes them) and the summary's keys.
const Columns<IntuitiveRow> kIntuitiveColumns = {
    field<&IntuitiveRow::path>("path"),
    field<&IntuitiveRow::feasible>("feasible", "feasible"),
    field<&IntuitiveRow::reason>("reason", "reason"),
    number<&IntuitiveRow::H>("H", "H"),
    number<&IntuitiveRow::mean_radius>("avg_radius", "mean_radius"),
    number<&IntuitiveRow::joint_velocity_integral>("joint_velocity_integral_rad", "joint_velocity_integral"),
    number<&IntuitiveRow::min_singular_value>("min_singular_value", "min_singular_value"),
    number<&IntuitiveRow::min_singular_s>("min_singular_s", "min_singular_s"),
    field<&IntuitiveRow::near_singularity>("near_singularity", "near_singularity"),
};

IntuitiveRow intuitiveRow(const std::string& path, const nlohmann::json& e) {
  auto value = [&e](const char* key) {
    return e[key].is_null() ? std::numeric_limits<double>::quiet_NaN() : e[key].get<double>();
  };
  IntuitiveRow r;
  r.path = path;
  r.feasible = e["feasible"];
  r.reason = e["reason"];
  r.H = value("H");
  r.mean_radius = value("mean_radius");
  r.joint_velocity_integral = value("joint_velocity_integral");
  r.min_singular_value = value("min_singular_value");
  r.min_singular_s = value("min_singular_s");
  r.near_singularity = e["near_singularity"];
  return r;
}

}  // namespace

nlohmann::json runIntuitive(const ReproduceArgs& args) {
  const Experiment& intuitive = experiment("intuitive");
  nlohmann::json j;
  std::vector<IntuitiveRow> rows;
  for (size_t i = 0; i < intuitive.scenarios.size(); ++i) {
    const std::string path(intuitive.scenarios[i].label);
    const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(args.scenarios_dir, intuitive.name, i)));
    const Pose T_og = poseFromArray(setup.scenario.grasp);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    rows.push_back(intuitiveRow(path, evalJson(setup, data, T_og)));
    j[path] = summaryJson(kIntuitiveColumns, rows.back());
  }
  writeFileAtomic(args.out_dir + "/tov_intuitive.csv", csvTable(kIntuitiveColumns, rows));
  return j;
}

}  // namespace tov
