// The result records' files, checked independently of their column tables: records with every
// field set by hand are written, the CSV is parsed with the small splitter below and the JSON with
// nlohmann, and each cell and key is compared with the value set. Every row has as many cells as
// the header; the JSON has exactly the documented keys; a record read back is the record written.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/units.hpp"
#include "study/execution_batch.hpp"
#include "study/grasp_search.hpp"
#include "study/haptic_results.hpp"

namespace tov {
namespace {

/// A CSV text as lines of fields (RFC 4180 quoting; a quoted field keeps its quotes).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> fields{""};
  bool in_quotes = false;
  for (char c : text) {
    if (c == '"') in_quotes = !in_quotes;
    if (!in_quotes && c == ',') {
      fields.emplace_back();
    } else if (!in_quotes && c == '\n') {
      lines.push_back(fields);
      fields = {""};
    } else {
      fields.back() += c;
    }
  }
  EXPECT_EQ(fields, std::vector<std::string>{""}) << "the text ends with a newline";
  return lines;
}

/// Row `i` (0: the first after the header) by column name; every row as wide as the header.
std::map<std::string, std::string> row(const std::vector<std::vector<std::string>>& csv, size_t i) {
  EXPECT_GT(csv.size(), i + 1);
  for (size_t k = 1; k < csv.size(); ++k) EXPECT_EQ(csv[k].size(), csv[0].size()) << "row " << k - 1;
  std::map<std::string, std::string> named;
  for (size_t c = 0; c < csv[0].size(); ++c) {
    EXPECT_TRUE(named.emplace(csv[0][c], csv[i + 1].at(c)).second) << "column " << csv[0][c] << " twice";
  }
  return named;
}

/// Every name -> cell of `expected` is in the row (and the row has exactly `columns` cells).
void expectCells(const std::map<std::string, std::string>& cells, size_t columns,
                 const std::map<std::string, std::string>& expected) {
  EXPECT_EQ(cells.size(), columns);
  for (const auto& [name, text] : expected) {
    ASSERT_TRUE(cells.count(name)) << name;
    EXPECT_EQ(cells.at(name), text) << name;
  }
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

ExecutionResult someExecution() {
  ExecutionResult r;
  r.refused = false;
  r.reason = "slipped, \"badly\"";
  r.grasped = true;
  r.arrived = false;
  r.predicted_mean_joint_speed = 0.25;
  r.predicted_H = 2.5;
  r.mean_joint_speed = 0.375;
  r.joint_speed_integral = 1.125;
  r.peak_joint_speed = 0.5;
  r.max_tcp_error = 0.001;
  r.mean_tcp_error = 0.0005;
  r.max_slip_position = 0.002;
  r.max_slip_angle_deg = 1.5;
  r.final_position_error = 0.003;
  r.final_angle_error_deg = 2.25;
  r.joint_limit_events = 3;
  r.contact_loss_events = 4;
  r.sim_time = 6.5;
  r.effort_measured = 8125.5;
  return r;
}

TEST(Records, ExecutionTrialsCsvAndSummaryHoldEveryResult) {
  ExecutionResult refused;
  refused.refused = true;
  refused.reason = "joint_limit";
  const std::vector<ExecutionResult> results = {someExecution(), refused};
  const auto csv = parseCsv(executionTrialsCsv(results));
  ASSERT_EQ(csv.size(), 3u);
  expectCells(row(csv, 0), 20,
              {{"trial", "0"},
               {"refused", "0"},
               {"grasped", "1"},
               {"arrived", "0"},
               {"reason", "\"slipped, \"\"badly\"\"\""},
               {"predicted_H", "2.5"},
               {"predicted_mean_joint_speed_rad_s", "0.25"},
               {"mean_joint_speed_rad_s", "0.375"},
               {"joint_speed_integral_rad", "1.125"},
               {"peak_joint_speed_rad_s", "0.5"},
               {"max_tcp_error_m", "0.001"},
               {"mean_tcp_error_m", "0.0005"},
               {"max_slip_position_m", "0.002"},
               {"max_slip_angle_deg", "1.5"},
               {"final_position_error_m", "0.003"},
               {"final_angle_error_deg", "2.25"},
               {"joint_limit_events", "3"},
               {"contact_loss_events", "4"},
               {"sim_time_s", "6.5"},
               {"effort_measured_s", "8125.5"}});
  expectCells(row(csv, 1), 20, {{"trial", "1"}, {"refused", "1"}, {"reason", "\"joint_limit\""}});

  const nlohmann::json summary = executionSummaryJson("exp", Pose::Identity(), results);
  EXPECT_EQ(keys(summary), (std::set<std::string>{"scenario", "grasp", "trials"}));
  EXPECT_EQ(summary["scenario"], "exp");
  ASSERT_EQ(summary["trials"].size(), 2u);
  const nlohmann::json& t = summary["trials"][0];
  const nlohmann::json expected = {{"trial", 0},
                                   {"refused", false},
                                   {"grasped", true},
                                   {"arrived", false},
                                   {"reason", "slipped, \"badly\""},
                                   {"predicted_H", 2.5},
                                   {"predicted_mean_joint_speed", 0.25},
                                   {"mean_joint_speed", 0.375},
                                   {"joint_speed_integral", 1.125},
                                   {"peak_joint_speed", 0.5},
                                   {"max_tcp_error", 0.001},
                                   {"mean_tcp_error", 0.0005},
                                   {"max_slip_position", 0.002},
                                   {"max_slip_angle_deg", 1.5},
                                   {"final_position_error", 0.003},
                                   {"final_angle_error_deg", 2.25},
                                   {"joint_limit_events", 3},
                                   {"contact_loss_events", 4},
                                   {"sim_time", 6.5},
                                   {"effort_measured", 8125.5}};
  EXPECT_EQ(t, expected) << t.dump();
  EXPECT_EQ(summary["trials"][1]["trial"], 1);
  EXPECT_EQ(summary["trials"][1]["refused"], true);
}

/// A guided trial that was executed: every field set, none at its default.
TrialRecord executedRecord() {
  TrialRecord r;
  r.trial = 7;
  r.condition = CueCondition::kGuided;
  r.status = "failed";
  r.operator_closed = true;
  r.approach_time = 3.25;
  r.admissible = true;
  r.admissibility = "none";
  r.feasible = true;
  r.executed = true;
  r.grasped = true;
  r.arrived = false;
  r.reason = "did not arrive, \"far\"";
  r.tov.H = 4.5;
  r.tov.joint_velocity_integral = 1.75;
  r.tov.min_singular_value = 0.0625;
  r.cue_saturated_fraction = 0.125;
  r.mean_joint_speed = 0.375;
  r.peak_joint_speed = 0.875;
  r.max_tcp_error = 0.001;
  r.max_slip_position = 0.0025;
  r.final_position_error = 0.03;
  r.grasp = {0.01, -0.02, 0.03, 0.5, 0.5, -0.5, 0.5};
  r.costs = {CostValue{GraspCostKind::kEffort, true, 6875.5}};
  r.effort_measured = 6750.25;
  return r;
}

/// An unguided trial whose grasp was infeasible: the TOV and execution values do not exist (0).
TrialRecord infeasibleRecord() {
  TrialRecord r;
  r.trial = 2;
  r.condition = CueCondition::kUnguided;
  r.status = "failed";
  r.approach_time = 10.0;
  r.admissibility = "collides_with_table";
  r.reason = "infeasible: joint_limit";
  r.cue_saturated_fraction = 0.0;
  r.grasp = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
  r.costs = {CostValue{GraspCostKind::kEffort, false, 0.0}};
  return r;
}

void expectSameRecord(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.condition, b.condition);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.operator_closed, b.operator_closed);
  EXPECT_EQ(a.approach_time, b.approach_time);
  EXPECT_EQ(a.admissible, b.admissible);
  EXPECT_EQ(a.admissibility, b.admissibility);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.executed, b.executed);
  EXPECT_EQ(a.grasped, b.grasped);
  EXPECT_EQ(a.arrived, b.arrived);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.tov.H, b.tov.H);
  EXPECT_EQ(a.tov.joint_velocity_integral, b.tov.joint_velocity_integral);
  EXPECT_EQ(a.tov.min_singular_value, b.tov.min_singular_value);
  EXPECT_EQ(a.cue_saturated_fraction, b.cue_saturated_fraction);
  EXPECT_EQ(a.mean_joint_speed, b.mean_joint_speed);
  EXPECT_EQ(a.peak_joint_speed, b.peak_joint_speed);
  EXPECT_EQ(a.max_tcp_error, b.max_tcp_error);
  EXPECT_EQ(a.max_slip_position, b.max_slip_position);
  EXPECT_EQ(a.final_position_error, b.final_position_error);
  EXPECT_EQ(a.grasp, b.grasp);
  ASSERT_EQ(a.costs.size(), b.costs.size());
  for (std::size_t i = 0; i < a.costs.size(); ++i) {
    EXPECT_EQ(a.costs[i].kind, b.costs[i].kind);
    EXPECT_EQ(a.costs[i].valid, b.costs[i].valid);
    EXPECT_EQ(a.costs[i].value, b.costs[i].value);
  }
  EXPECT_EQ(a.effort_measured, b.effort_measured);
}

TEST(Records, TrialsCsvHasEveryColumnAndEmptyCellsForValuesThatDoNotExist) {
  const std::string text = trialsCsv({executedRecord(), infeasibleRecord()});
  const auto csv = parseCsv(text);
  ASSERT_EQ(csv.size(), 3u);
  expectCells(row(csv, 0), 31,
              {{"trial", "7"},
               {"condition", "guided"},
               {"status", "failed"},
               {"operator_closed", "1"},
               {"approach_time_s", "3.25"},
               {"admissible", "1"},
               {"admissibility", "none"},
               {"feasible", "1"},
               {"executed", "1"},
               {"grasped", "1"},
               {"arrived", "0"},
               {"reason", "\"did not arrive, \"\"far\"\"\""},
               {"H", "4.5"},
               {"joint_velocity_integral_rad", "1.75"},
               {"min_singular_value", "0.0625"},
               {"cue_saturated_fraction", "0.125"},
               {"mean_joint_speed_rad_s", "0.375"},
               {"peak_joint_speed_rad_s", "0.875"},
               {"max_tcp_error_m", "0.001"},
               {"max_slip_position_m", "0.0025"},
               {"final_position_error_m", "0.03"},
               {"grasp_x_m", "0.01"},
               {"grasp_y_m", "-0.02"},
               {"grasp_z_m", "0.03"},
               {"grasp_qw", "0.5"},
               {"grasp_qx", "0.5"},
               {"grasp_qy", "-0.5"},
               {"grasp_qz", "0.5"},
               {"effort_valid", "1"},
               {"effort_s", "6875.5"},
               {"effort_measured_s", "6750.25"}});
  expectCells(row(csv, 1), 31,
              {{"condition", "unguided"},
               {"feasible", "0"},
               {"executed", "0"},
               {"admissibility", "collides_with_table"},
               {"H", ""},
               {"joint_velocity_integral_rad", ""},
               {"min_singular_value", ""},
               {"cue_saturated_fraction", "0"},
               {"mean_joint_speed_rad_s", ""},
               {"peak_joint_speed_rad_s", ""},
               {"max_tcp_error_m", ""},
               {"max_slip_position_m", ""},
               {"final_position_error_m", ""},
               {"grasp_qw", "1"},
               {"effort_valid", "0"},
               {"effort_s", ""},
               {"effort_measured_s", ""}});
  // No records: the header alone, without cost columns (no record names a cost).
  const std::string header = trialsCsv({});
  EXPECT_EQ(header.find("effort_s"), std::string::npos);
  EXPECT_NE(header.find("effort_measured_s"), std::string::npos);
}

TEST(Records, RecordJsonHasTheDocumentedKeysAndItsTrialsCsvRow) {
  const TrialRecord r = executedRecord();
  const nlohmann::json j = recordJson(r);
  EXPECT_EQ(keys(j), (std::set<std::string>{"trial", "condition", "status", "reason", "operator_closed", "admissible",
                                            "feasible", "executed", "arrived", "H", "joint_velocity_integral",
                                            "mean_joint_speed", "approach_time", "grasp", "effort_valid", "effort",
                                            "effort_measured", "csv_row"}));
  EXPECT_EQ(j["trial"], 7);
  EXPECT_EQ(j["condition"], "guided");
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["reason"], "did not arrive, \"far\"");
  EXPECT_EQ(j["operator_closed"], true);
  EXPECT_EQ(j["admissible"], true);
  EXPECT_EQ(j["feasible"], true);
  EXPECT_EQ(j["executed"], true);
  EXPECT_EQ(j["arrived"], false);
  EXPECT_EQ(j["H"], 4.5);
  EXPECT_EQ(j["joint_velocity_integral"], 1.75);
  EXPECT_EQ(j["mean_joint_speed"], 0.375);
  EXPECT_EQ(j["approach_time"], 3.25);
  EXPECT_EQ(j["grasp"], nlohmann::json({0.01, -0.02, 0.03, 0.5, 0.5, -0.5, 0.5}));
  const std::string csv = trialsCsv({r});
  EXPECT_EQ(j["csv_row"], csv.substr(csv.find('\n') + 1));
}

TEST(Records, ARecordReadsBackExactly) {
  for (const TrialRecord& r : {executedRecord(), infeasibleRecord()}) {
    const nlohmann::json j = nlohmann::json::parse(recordJson(r).dump());  // through the text, as on disk
    const TrialRecord back = recordFromJson(j);
    expectSameRecord(back, r);
    EXPECT_EQ(recordJson(back), recordJson(r));
  }
}

TEST(Records, AMalformedRecordIsRefused) {
  const nlohmann::json good = recordJson(executedRecord());
  auto refused = [](const nlohmann::json& j, const char* what) {
    EXPECT_THROW(recordFromJson(j), std::runtime_error) << what;
  };
  auto with = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[key] = value;
    return j;
  };
  // The row with the cell of `column` replaced.
  auto rowWith = [&](const std::string& column, const std::string& cell) {
    auto csv = parseCsv(trialsCsv({executedRecord()}));
    std::string row;
    for (size_t c = 0; c < csv[0].size(); ++c) row += (c ? "," : "") + (csv[0][c] == column ? cell : csv[1][c]);
    return with("csv_row", row + "\n");
  };
  nlohmann::json missing = good;
  missing.erase("H");
  refused(missing, "a key missing");
  refused(with("feasible", 1), "a number for a boolean");
  // An integer field out of its type's range or not an integer (converting 1e84 to an int is
  // undefined behaviour; found by fuzzing).
  refused(with("trial", nlohmann::json::parse("1111111111111111111111111111111111111111111111111111111111111111")),
          "a trial index past int");
  refused(with("trial", 1e84), "a huge float for an integer");
  refused(with("trial", 2.5), "a fraction for an integer");
  refused(with("trial", 4294967296LL), "a trial index past int");
  refused(with("condition", "sometimes"), "an unknown condition");
  refused(with("H", 4.25), "a key that disagrees with its cell in the row");
  refused(rowWith("min_singular_value", "small"), "a cell that is not a number");
  refused(rowWith("peak_joint_speed_rad_s", "nan"), "a non-finite cell");
  refused(rowWith("grasped", "2"), "a cell that is not a boolean");
  refused(rowWith("max_tcp_error_m", ""), "an empty cell for a value that exists");
  refused(with("csv_row", good["csv_row"].get<std::string>().substr(0, 40) + "\n"), "a short row");
  refused(with("csv_row", "7,guided"), "a row without its newline");
  EXPECT_NO_THROW(recordFromJson(rowWith("peak_joint_speed_rad_s", "0.75"))) << "the row is where that value is kept";
}

TEST(Records, ExecutionTraceHasEveryColumn) {
  TraceRow r;
  r.t = 1.5;
  r.phase = 2;
  r.s = 0.25;
  r.q = (VecQ(6) << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  r.qd = (VecQ(6) << -0.1, -0.2, -0.3, -0.4, -0.5, -0.6).finished();
  r.tcp = {1, 2, 3, 1, 0, 0, 0};
  r.tcp_target = {4, 5, 6, 0, 1, 0, 0};
  r.object = {7, 8, 9, 0, 0, 1, 0};
  r.tcp_error = 0.004;
  r.slip_position = 0.005;
  r.slip_angle_deg = 0.75;
  r.both_pads_in_contact = true;
  const auto csv = parseCsv(traceCsv({r, r}, 6));
  ASSERT_EQ(csv.size(), 3u);
  expectCells(row(csv, 1), 40,
              {{"t_s", "1.5"},
               {"phase", "2"},
               {"s", "0.25"},
               {"q1_rad", "0.1"},
               {"q6_rad", "0.6"},
               {"qd1_rad_s", "-0.1"},
               {"qd6_rad_s", "-0.6"},
               {"tcp_x_m", "1"},
               {"tcp_qw", "1"},
               {"tcp_target_z_m", "6"},
               {"tcp_target_qx", "1"},
               {"object_y_m", "8"},
               {"object_qy", "1"},
               {"object_qz", "0"},
               {"tcp_error_m", "0.004"},
               {"slip_position_m", "0.005"},
               {"slip_angle_deg", "0.75"},
               {"both_pads_in_contact", "1"}});
}

TEST(Records, HapticTraceHasEveryColumnAndNoTovValuesWhereInfeasible) {
  HapticTraceRow r;
  r.t = 0.5;
  r.master = {0.1, 0.2, 0.3, 1, 0, 0, 0};
  r.tcp = {0.4, 0.5, 0.6, 0, 1, 0, 0};
  r.grasp = {0.01, 0.02, 0.03, 0, 0, 1, 0};
  r.target = {0.04, 0.05, 0.06, 0, 0, 0, 1};
  r.master_twist << 1, 2, 3, 4, 5, 6;
  r.grad << -1, -2, -3, -4, -5, -6;
  r.cue << 0.5, 1.5, 2.5, 3.5, 4.5, 5.5;
  r.saturated = true;
  r.feasible = true;
  r.H = 3.5;
  r.joint_velocity_integral = 1.25;
  r.limit_penalty = 0.125;
  r.operator_phase = 2;
  HapticTraceRow infeasible = r;
  infeasible.feasible = false;
  const auto csv = parseCsv(hapticTraceCsv({r, infeasible}));
  ASSERT_EQ(csv.size(), 3u);
  expectCells(row(csv, 0), 53,
              {{"t_s", "0.5"},
               {"master_x_m", "0.1"},
               {"master_qw", "1"},
               {"master_twist_x_m_s", "1"},
               {"master_twist_rz_rad_s", "6"},
               {"tcp_y_m", "0.5"},
               {"tcp_qx", "1"},
               {"grasp_z_m", "0.03"},
               {"grasp_qy", "1"},
               {"feasible", "1"},
               {"H", "3.5"},
               {"joint_velocity_integral_rad", "1.25"},
               {"limit_penalty", "0.125"},
               {"grad_x_per_m", "-1"},
               {"grad_rx_per_rad", "-4"},
               {"grad_rz_per_rad", "-6"},
               {"cue_x_N", "0.5"},
               {"cue_z_N", "2.5"},
               {"cue_rx_Nm", "3.5"},
               {"cue_rz_Nm", "5.5"},
               {"cue_saturated", "1"},
               {"operator_phase", "2"},
               {"target_x_m", "0.04"},
               {"target_qz", "1"}});
  expectCells(row(csv, 1), 53,
              {{"feasible", "0"},
               {"H", ""},
               {"joint_velocity_integral_rad", ""},
               {"limit_penalty", ""},
               {"grad_x_per_m", "-1"}});
}

TEST(Records, SweepCsvHasEveryColumnAndEmptyCellsForValuesThatDoNotExist) {
  SweepRow found;
  found.label = "T2-90";
  found.x = 0.6;
  found.y = -0.2;
  found.yaw_deg = 15;
  found.rotation_deg = -90;
  found.seeded = true;
  found.q_seed = (VecQ(6) << degToRad(10), degToRad(-20), degToRad(30), 0, degToRad(45), degToRad(90)).finished();
  found.along_sigma_min = 0.03;
  found.graspable_along = true;
  found.intuitive.admissible = true;
  found.intuitive.feasible = true;
  found.intuitive.reason = "ok";
  found.intuitive.tov.H = 4;
  found.intuitive.tov.joint_velocity_integral = 2;
  found.intuitive.tov.min_singular_value = 0.02;
  found.optimum_computed = true;
  found.optimum_found = true;
  found.optimum.feasible = true;
  found.optimum.tov.H = 1;
  found.optimum.tov.joint_velocity_integral = 1.5;
  found.optimum.tov.min_singular_value = 0.1;
  found.T_og_optimum = makePose(Vec3(0.1, 0.2, 0.3), Mat3::Identity());
  found.evaluations = 42;
  SweepRow unseeded;  // searched for (--optimum all), nothing found
  unseeded.label = "T1";
  unseeded.intuitive.reason = "no_ik_seed";
  unseeded.optimum_computed = true;
  SweepRow skipped = found;  // --optimum needed where the criterion does not read it
  skipped.optimum_computed = false;
  skipped.optimum_found = false;
  skipped.optimum = {};
  skipped.evaluations = 0;
  const auto csv = parseCsv(sweepCsv({found, unseeded, skipped}));
  ASSERT_EQ(csv.size(), 4u);
  expectCells(row(csv, 0), 24,
              {{"path", "\"T2-90\""},
               {"rotation_deg", "-90"},
               {"x", "0.6"},
               {"y", "-0.2"},
               {"yaw_deg", "15"},
               {"seeded", "1"},
               {"intuitive_admissible", "1"},
               {"intuitive_feasible", "1"},
               {"intuitive_reason", "\"ok\""},
               {"intuitive_H", "4"},
               {"intuitive_jvi", "2"},
               {"intuitive_sigma_min", "0.02"},
               {"optimum_found", "1"},
               {"optimum_feasible", "1"},
               {"optimum_H", "1"},
               {"optimum_jvi", "1.5"},
               {"optimum_sigma_min", "0.1"},
               {"optimum_grasp", "\"0.1 0.2 0.3 1 0 0 0\""},
               {"reduction_H_pct", "75"},
               {"reduction_jvi_pct", "25"},
               {"evaluations", "42"},
               {"seed_q_deg", "\"10 -20 30 0 45 90\""},
               {"along_sigma_min", "0.03"},
               {"graspable_along", "1"}});
  expectCells(row(csv, 1), 24,
              {{"path", "\"T1\""},
               {"seeded", "0"},
               {"intuitive_reason", "\"no_ik_seed\""},
               {"intuitive_H", ""},
               {"intuitive_jvi", ""},
               {"intuitive_sigma_min", ""},
               {"optimum_found", "0"},
               {"optimum_feasible", "0"},
               {"evaluations", "0"},
               {"optimum_H", ""},
               {"optimum_grasp", ""},
               {"reduction_H_pct", ""},
               {"reduction_jvi_pct", ""},
               {"seed_q_deg", ""},
               {"graspable_along", "0"}});
  expectCells(row(csv, 2), 24,
              {{"intuitive_H", "4"},
               {"optimum_found", ""},
               {"optimum_feasible", ""},
               {"optimum_H", ""},
               {"optimum_jvi", ""},
               {"optimum_sigma_min", ""},
               {"optimum_grasp", ""},
               {"reduction_H_pct", ""},
               {"reduction_jvi_pct", ""},
               {"evaluations", ""},
               {"graspable_along", "1"}});
}

}  // namespace
}  // namespace tov
