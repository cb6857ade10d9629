// Experiment 1 (the passive follower, paper Fig. 4) and the gradient ablation.
#include <algorithm>
#include <cmath>

#include "config/execution_setup.hpp"
#include "core/atomic_file.hpp"
#include "core/units.hpp"
#include "study/columns.hpp"
#include "study/experiment_parts.hpp"
#include "study/haptic_batch.hpp"

namespace tov {

namespace {

/// One traced tick of the exact run: H of both runs and, where both gradients exist, the angles
/// between them (deg): the whole 6-vector, its translation and its rotation part.
struct AblationRow {
  double t = 0.0, H_exact = 0.0, H_paper = 0.0;
  bool compared = false;
  double angle = 0.0, translation_angle = 0.0, rotation_angle = 0.0;
};

bool compared(const AblationRow& r) { return r.compared; }

const Columns<AblationRow> kAblationColumns = {
    field<&AblationRow::t>("t_s"),
    field<&AblationRow::H_exact>("H_exact_run"),
    field<&AblationRow::H_paper>("H_paper_run"),
    field<&AblationRow::angle>("angle_between_gradients_deg").when(compared),
    field<&AblationRow::translation_angle>("translation_angle_deg").when(compared),
    field<&AblationRow::rotation_angle>("rotation_angle_deg").when(compared),
};

/// Both gradients at the grasps of the exact run (the cue's model, warm along the run).
std::vector<AblationRow> ablationRows(const ExecutionSetup& exact, const HapticTrialResult& run_exact,
                                      const HapticTrialResult& run_paper) {
  TovOptions o = exact.scenario().haptic.cue_tov;
  const TovModel m_exact = makeTovModel(*exact.path, o);
  o.gradient = GradientMethod::kPaper;
  const TovModel m_paper = makeTovModel(*exact.path, o);
  TovData d_exact(exact.tov.chain, m_exact), d_paper(exact.tov.chain, m_paper);
  auto angle = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double c = a.dot(b) / (a.norm() * b.norm());
    return std::acos(std::max(-1.0, std::min(1.0, c)));
  };
  std::vector<AblationRow> rows;
  const size_t n = std::min(run_exact.trace.size(), run_paper.trace.size());
  for (size_t i = 0; i < n; ++i) {
    const HapticTraceRow& row = run_exact.trace[i];
    const Pose T_og = poseFromArray(row.grasp);
    evaluateTov(exact.tov.chain, m_exact, d_exact, T_og, exact.tov.seed_q, i ? Seeding::kWarm : Seeding::kContinuation);
    evaluateTov(exact.tov.chain, m_paper, d_paper, T_og, exact.tov.seed_q, i ? Seeding::kWarm : Seeding::kContinuation);
    AblationRow r;
    r.t = row.t;
    r.H_exact = row.H;
    r.H_paper = run_paper.trace[i].H;
    r.compared = d_exact.feasible && d_paper.feasible && d_exact.grad.norm() > 0 && d_paper.grad.norm() > 0;
    if (r.compared) {
      r.angle = angle(d_exact.grad, d_paper.grad) * kDegPerRad;
      r.translation_angle = angle(d_exact.grad.head<3>(), d_paper.grad.head<3>()) * kDegPerRad;
      r.rotation_angle = angle(d_exact.grad.tail<3>(), d_paper.grad.tail<3>()) * kDegPerRad;
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

nlohmann::json runExperiment1(const ReproduceArgs& args) {
  StudyArgs batch = scenarioBatch(args, experiment("exp1"));
  batch.threads = args.threads;
  runStudy(batch);
  const std::string& file = batch.scenario;

  Scenario paper_sc = loadScenario(file);
  paper_sc.haptic.cue_tov.gradient = GradientMethod::kPaper;
  const ExecutionSetup exact = makeExecutionSetup(loadScenario(file));
  const ExecutionSetup paper = makeExecutionSetup(paper_sc);
  const std::vector<HapticJob> job = hapticJobs(exact.scenario(), 1);
  const HapticTrialResult run_exact = runHapticBatch(exact, job, 1, 1).front();
  const HapticTrialResult run_paper = runHapticBatch(paper, job, 1, 1).front();

  const std::vector<AblationRow> rows = ablationRows(exact, run_exact, run_paper);
  writeFileAtomic(args.out_dir + "/exp1/ablation.csv", csvTable(kAblationColumns, rows));
  std::vector<double> angles;
  for (const AblationRow& r : rows)
    if (r.compared) angles.push_back(r.angle);
  const Stats a = stats(angles);
  return {{"H_start", run_exact.trace.front().H},
          {"H_end", run_exact.trace.back().H},
          {"joint_velocity_integral_start", run_exact.trace.front().joint_velocity_integral},
          {"joint_velocity_integral_end", run_exact.trace.back().joint_velocity_integral},
          {"duration_s", run_exact.approach_time},
          {"ablation",
           {{"H_end_exact", run_exact.trace.back().H},
            {"H_end_paper", run_paper.trace.back().H},
            {"angle_deg_mean", a.mean},
            {"angle_deg_max", angles.empty() ? 0.0 : *std::max_element(angles.begin(), angles.end())}}}};
}

}  // namespace tov
