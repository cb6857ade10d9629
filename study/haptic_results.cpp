#include "study/haptic_results.hpp"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "study/columns.hpp"
#include "study/tov_score_columns.hpp"

namespace tov {

namespace {

nlohmann::json statsJson(const Stats& s) {
  if (s.n == 0) return {{"n", 0}, {"mean", nullptr}, {"std", nullptr}, {"ci95", nullptr}};
  return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}};
}

/// Two-sided 97.5% quantile of Student's t with `dof` degrees of freedom (table to 30, then the
/// normal approximation with the first correction term).
double t975(int dof) {
  static const double table[31] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                   2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                   2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 30) return table[std::max(dof, 1)];
  const double z = 1.959964;
  return z + (z * z * z + z) / (4.0 * dof);
}

bool feasible(const TrialRecord& r) { return r.feasible; }
bool executed(const TrialRecord& r) { return r.executed; }
/// trials.csv's names of the score; sigma_min has no key, the record's csv_row keeps it.
constexpr TovScoreNames kRecordTovNames = {
    {"H", "H"}, {"joint_velocity_integral_rad", "joint_velocity_integral"}, {"min_singular_value"}};

/// trials.csv's columns before the costs', and the record file's keys but csv_row.
const Columns<TrialRecord> kRecordHead = {
    field<&TrialRecord::trial>("trial", "trial"),
    {"condition", "condition", conditionCell<TrialRecord>, readCondition<TrialRecord>},
    field<&TrialRecord::status>("status", "status"),
    field<&TrialRecord::operator_closed>("operator_closed", "operator_closed"),
    field<&TrialRecord::approach_time>("approach_time_s", "approach_time"),
    field<&TrialRecord::admissible>("admissible", "admissible"),
    field<&TrialRecord::admissibility>("admissibility"),
    field<&TrialRecord::feasible>("feasible", "feasible"),
    field<&TrialRecord::executed>("executed", "executed"),
    field<&TrialRecord::grasped>("grasped"),
    field<&TrialRecord::arrived>("arrived", "arrived"),
    field<&TrialRecord::reason>("reason", "reason").quote(),
    tovScoreColumns<&TrialRecord::tov>(kRecordTovNames, feasible),
    field<&TrialRecord::cue_saturated_fraction>("cue_saturated_fraction"),
    field<&TrialRecord::mean_joint_speed>("mean_joint_speed_rad_s", "mean_joint_speed").when(executed),
    field<&TrialRecord::peak_joint_speed>("peak_joint_speed_rad_s").when(executed),
    field<&TrialRecord::max_tcp_error>("max_tcp_error_m").when(executed),
    field<&TrialRecord::max_slip_position>("max_slip_position_m").when(executed),
    field<&TrialRecord::final_position_error>("final_position_error_m").when(executed),
    field<&TrialRecord::grasp>("grasp", "grasp").run(kPoseCells),
};

/// ... and after them.
const Columns<TrialRecord> kRecordTail = {
    field<&TrialRecord::effort_measured>("effort_measured_s", "effort_measured").when(executed),
};

/// The record's value of cost K (null: it does not score it).
template <std::size_t K>
const CostValue* costOf(const TrialRecord& r) {
  for (const CostValue& c : r.costs)
    if (c.kind == static_cast<GraspCostKind>(K)) return &c;
  return nullptr;
}
/// ... to be read into: appended if it is not there yet (a record reads its costs in column order).
template <std::size_t K>
CostValue& costSlot(TrialRecord& r) {
  if (const CostValue* c = costOf<K>(r)) return const_cast<CostValue&>(*c);
  r.costs.push_back(CostValue{static_cast<GraspCostKind>(K), false, 0.0});
  return r.costs.back();
}
template <std::size_t K>
bool costValid(const TrialRecord& r) {
  const CostValue* c = costOf<K>(r);
  return c && c->valid;
}
template <std::size_t K>
Cell costValidCell(const TrialRecord& r) {
  return costValid<K>(r);
}
template <std::size_t K>
Cell costValueCell(const TrialRecord& r) {
  const CostValue* c = costOf<K>(r);
  return c ? c->value : 0.0;
}
template <std::size_t K>
void readCostValid(TrialRecord& r, const nlohmann::json& j) {
  costSlot<K>(r).valid = j.get<bool>();
}
template <std::size_t K>
void readCostValue(TrialRecord& r, const nlohmann::json& j) {
  costSlot<K>(r).value = j.get<double>();
}

/// Cost K's two columns: whether it exists, and its value.
template <std::size_t K>
std::array<Column<TrialRecord>, 2> costColumns() {
  const GraspCostEntry& e = kGraspCosts[K];
  Column<TrialRecord> valid{e.valid_column, e.valid_column, &costValidCell<K>, &readCostValid<K>};
  Column<TrialRecord> value{e.column, e.name, &costValueCell<K>, &readCostValue<K>};
  return {valid, value.when(&costValid<K>)};
}
template <std::size_t... K>
std::array<std::array<Column<TrialRecord>, 2>, kGraspCostCount> allCostColumns(std::index_sequence<K...>) {
  return {costColumns<K>()...};
}
const std::array<std::array<Column<TrialRecord>, 2>, kGraspCostCount> kCostColumns =
    allCostColumns(std::make_index_sequence<kGraspCostCount>());

/// A record's columns when it scores `kinds`.
Columns<TrialRecord> recordColumns(const std::vector<CostValue>& costs) {
  Columns<TrialRecord> c = kRecordHead;
  for (const CostValue& v : costs)
    for (const Column<TrialRecord>& column : kCostColumns[static_cast<std::size_t>(v.kind)]) c.push_back(column);
  c.insert(c.end(), kRecordTail.begin(), kRecordTail.end());
  return c;
}

/// The columns of a record file: the costs are those whose keys it has.
Columns<TrialRecord> recordColumns(const nlohmann::json& j) {
  std::vector<CostValue> costs;
  for (const GraspCostEntry& e : kGraspCosts)
    if (e.valid_column && j.contains(e.valid_column)) costs.push_back(CostValue{e.kind, false, 0.0});
  return recordColumns(costs);
}

/// The record file's key of the trial's row: the values without a key of their own are in it.
constexpr const char* kCsvRowKey = "csv_row";

constexpr const char* kTwistCells[] = {"_x_m_s", "_y_m_s", "_z_m_s", "_rx_rad_s", "_ry_rad_s", "_rz_rad_s"};
constexpr const char* kGradCells[] = {"_x_per_m", "_y_per_m", "_z_per_m", "_rx_per_rad", "_ry_per_rad", "_rz_per_rad"};
constexpr const char* kWrenchCells[] = {"_x_N", "_y_N", "_z_N", "_rx_Nm", "_ry_Nm", "_rz_Nm"};

bool cueFeasible(const HapticTraceRow& r) { return r.feasible; }

const Columns<HapticTraceRow> kHapticTraceColumns = {
    field<&HapticTraceRow::t>("t_s"),
    field<&HapticTraceRow::master>("master").run(kPoseCells),
    field<&HapticTraceRow::master_twist>("master_twist").run(kTwistCells),
    field<&HapticTraceRow::tcp>("tcp").run(kPoseCells),
    field<&HapticTraceRow::grasp>("grasp").run(kPoseCells),
    field<&HapticTraceRow::feasible>("feasible"),
    field<&HapticTraceRow::H>("H").when(cueFeasible),
    field<&HapticTraceRow::joint_velocity_integral>("joint_velocity_integral_rad").when(cueFeasible),
    field<&HapticTraceRow::limit_penalty>("limit_penalty").when(cueFeasible),
    field<&HapticTraceRow::grad>("grad").run(kGradCells),
    field<&HapticTraceRow::cue>("cue").run(kWrenchCells),
    field<&HapticTraceRow::saturated>("cue_saturated"),
    field<&HapticTraceRow::operator_phase>("operator_phase"),
    field<&HapticTraceRow::target>("target").run(kPoseCells),
};

}  // namespace

Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = static_cast<int>(v.size());
  if (s.n == 0) return s;
  for (double x : v) s.mean += x;
  s.mean /= s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
    s.ci95 = t975(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

namespace {

/// TrialRecord::status from how the trial ended: a trial that chose a grasp is ok if it was to be
/// executed (`executes`) and was executed and arrived, or else if the grasp could be executed.
const char* recordStatus(const HapticTrialResult& r, bool executes) {
  switch (r.outcome) {
    case TrialOutcome::kError:
      return "error";
    case TrialOutcome::kStartUnreachable:
    case TrialOutcome::kAbandoned:
      return "failed";  // no grasp was chosen
    case TrialOutcome::kExecuted:
    case TrialOutcome::kScored:
    case TrialOutcome::kRefused:
    case TrialOutcome::kTimedOut:
      break;
  }
  const bool ok = executes ? (r.executed && r.execution.arrived) : canExecute(r);
  return ok ? "ok" : "failed";
}

}  // namespace

TrialRecord makeRecord(const HapticJob& job, const HapticTrialResult& r, bool executes,
                       const std::vector<GraspCostKind>& costs) {
  const ExecutionResult& e = r.execution;
  TrialRecord rec;
  rec.trial = job.trial;
  rec.condition = job.condition;
  rec.operator_closed = r.operator_closed;
  rec.approach_time = r.approach_time;
  rec.admissible = r.admissibility.admissible();
  rec.admissibility = graspFaultName(r.admissibility.fault);
  rec.feasible = r.feasible;
  rec.executed = r.executed;
  rec.grasped = e.grasped;
  rec.arrived = e.arrived;
  rec.reason = r.reason;
  rec.tov = r.tov;
  rec.cue_saturated_fraction = r.cue_ticks > 0 ? static_cast<double>(r.saturated_ticks) / r.cue_ticks : 0.0;
  rec.mean_joint_speed = e.mean_joint_speed;
  rec.peak_joint_speed = e.peak_joint_speed;
  rec.max_tcp_error = e.max_tcp_error;
  rec.max_slip_position = e.max_slip_position;
  rec.final_position_error = e.final_position_error;
  rec.grasp = poseToArray(r.T_og);
  for (GraspCostKind kind : costs) {
    CostValue v{kind, false, 0.0};
    for (const CostValue& scored : r.costs)
      if (scored.kind == kind) v = scored;
    rec.costs.push_back(v);
  }
  rec.effort_measured = e.effort_measured;
  rec.status = recordStatus(r, executes);
  return rec;
}

nlohmann::json recordJson(const TrialRecord& r) {
  const Columns<TrialRecord> columns = recordColumns(r.costs);
  nlohmann::json j = toJson(columns, r);
  j[kCsvRowKey] = csvRow(columns, r);
  return j;
}

TrialRecord recordFromJson(const nlohmann::json& j) {
  try {
    const Columns<TrialRecord> columns = recordColumns(j);
    TrialRecord r = fromJson(columns, j);
    readCsvOnly(columns, j.at(kCsvRowKey).get<std::string>(), r);
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("malformed trial record: ") + e.what());
  }
}

std::string trialsCsv(const std::vector<TrialRecord>& records) {
  return csvTable(recordColumns(records.empty() ? std::vector<CostValue>{} : records.front().costs), records);
}

std::string hapticTraceCsv(const std::vector<HapticTraceRow>& rows) { return csvTable(kHapticTraceColumns, rows); }

nlohmann::json hapticSummaryJson(const std::vector<TrialRecord>& records) {
  nlohmann::json conditions = nlohmann::json::object();
  std::map<std::string, Stats> H_of, speed_of;
  for (const Named<CueCondition>& named : kCueConditionNames) {
    const CueCondition c = named.value;
    std::vector<double> H, jvi, speed, effort_measured;
    std::vector<std::vector<double>> cost_values(kGraspCostCount);
    int n = 0, closed = 0, admissible = 0, feasible = 0, executed = 0, arrived = 0, failed = 0, errors = 0;
    for (const TrialRecord& r : records) {
      if (r.condition != c) continue;
      ++n;
      closed += r.operator_closed;
      admissible += r.admissible;
      failed += r.status == "failed";
      errors += r.status == "error";
      if (r.feasible && r.admissible) {
        ++feasible;
        H.push_back(r.tov.H);
        jvi.push_back(r.tov.joint_velocity_integral);
        for (const CostValue& v : r.costs)
          if (v.valid) cost_values[static_cast<std::size_t>(v.kind)].push_back(v.value);
      }
      if (r.executed) {
        ++executed;
        arrived += r.arrived;
        speed.push_back(r.mean_joint_speed);
        effort_measured.push_back(r.effort_measured);
      }
    }
    if (n == 0) continue;
    const std::string name = conditionName(c);
    H_of[name] = stats(H);
    speed_of[name] = stats(speed);
    conditions[name] = {{"trials", n},
                        {"operator_closed", closed},
                        {"admissible", admissible},
                        {"feasible", feasible},
                        {"executed", executed},
                        {"arrived", arrived},
                        {"failed", failed},
                        {"errors", errors},
                        {"H", statsJson(H_of[name])},
                        {"joint_velocity_integral", statsJson(stats(jvi))},
                        {"mean_joint_speed", statsJson(speed_of[name])},
                        {"effort_measured", statsJson(stats(effort_measured))}};
    if (!records.empty())
      for (const CostValue& v : records.front().costs)
        conditions[name][graspCostEntry(v.kind).name] = statsJson(stats(cost_values[static_cast<std::size_t>(v.kind)]));
  }
  nlohmann::json summary = {{"conditions", conditions}};
  auto reduction = [](const Stats& off, const Stats& on) -> nlohmann::json {
    if (off.n == 0 || on.n == 0 || !(off.mean > 0.0)) return nullptr;
    return 100.0 * (1.0 - on.mean / off.mean);
  };
  if (H_of.count("guided") && H_of.count("unguided")) {
    summary["H_reduction_pct"] = reduction(H_of["unguided"], H_of["guided"]);
    summary["jointvel_reduction_pct"] = reduction(speed_of["unguided"], speed_of["guided"]);
  }
  return summary;
}

}  // namespace tov
