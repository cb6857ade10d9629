// `tovsim reproduce`: the paper's experiments and figures, and the studies beyond it, into one
// folder. This file runs the simulations and writes their data (CSV, JSON); the figures and
// report.md are drawn from those files by renders/plot_figures.py (matplotlib).
//
//   DIR/tov_intuitive.csv           TOV of the intuitive grasp on T1-T3
//   DIR/execution/T*/               that grasp executed in MuJoCo (scripted, no operator)
//   DIR/fig2/fig2.csv               2-link arm on a vertical line: configurations, ellipses, a(s)
//   DIR/fig3/fig3.csv               2-link arm on a half circle: mean a and joint-velocity
//                                   integral against the grasp position on the top edge
//   DIR/exp1/                       experiment 1 (passive follower), trace; ablation.csv: the
//                                   exact gradient against the eq. (16) one along the run
//   DIR/exp2/T*/                    experiment 2, `trials` per path and condition
//   DIR/study/T*/                   the same with `study_trials` virtual operators
//   DIR/panda_study/T*/             the same people with the Franka Emika Panda, a 7-joint arm
//                                   in its own identified scene
//   DIR/cues/T*/, cues_passive/T*/  the cue-law study: `cue_trials` people, and passive followers
//                                   from their grasps, per path and condition
//   DIR/videos/T*/                  one video per path and condition (unless --no-video)
//   DIR/sweep/coarse/, sweep/zoom/  the placement sweeps of the scene identification (tovsim
//                                   sweep: T1, T2 with both signs, T3), the zoom around the
//                                   scenarios' placement in 2 cm steps
//   DIR/summary.json                every number of the report
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>

#include "study/reproduce.hpp"

#include "config/execution_setup.hpp"
#include "config/tov_setup.hpp"
#include "core/atomic_file.hpp"
#include "core/units.hpp"
#include "study/execution_batch.hpp"
#include "study/experiments.hpp"
#include "study/haptic_batch.hpp"
#include "study/haptic_study.hpp"
#include "study/placement_sweep.hpp"
#include "study/tov_report.hpp"

#ifndef TOV_SOURCE_DIR
#define TOV_SOURCE_DIR "."
#endif

namespace tov {

namespace fs = std::filesystem;

namespace {

/// The paper's experiment-2 reductions (section VI-B): H and mean joint speed, percent.
nlohmann::json paperNumbers(const std::string& path) {
  if (path == "T1") return {{"H_reduction_pct", 40}, {"jointvel_reduction_pct", 25}};
  if (path == "T2") return {{"H_reduction_pct", 87}, {"jointvel_reduction_pct", 63}};
  return {{"H_reduction_pct", 0}, {"jointvel_reduction_pct", 0}, {"note", "about 0"}};
}

/// The TOV of the intuitive grasp on T1-T3, and that grasp executed in MuJoCo by the slave alone.
nlohmann::json intuitiveGrasps(const std::string& dir, const std::string& out) {
  nlohmann::json j;
  std::ostringstream csv;
  csv << "path,feasible,reason,H,avg_radius,joint_velocity_integral_rad,min_singular_value,min_singular_s,"
         "near_singularity\n";
  const Experiment& intuitive = experiment("intuitive");
  for (size_t i = 0; i < intuitive.scenarios.size(); ++i) {
    const std::string path(intuitive.scenarios[i].label);
    const std::string file = scenarioFile(dir, "intuitive", i);
    const TovSetup setup = makeTovSetup(loadScenario(file));
    const Pose T_og = poseFromArray(setup.scenario.grasp);
    TovData data(setup.chain, setup.model);
    evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q);
    const nlohmann::json e = evalJson(setup, data, T_og);
    j["intuitive"][path] = {{"feasible", e["feasible"]},
                            {"reason", e["reason"]},
                            {"H", e["H"]},
                            {"avg_radius", e["avg_radius"]},
                            {"joint_velocity_integral", e["joint_velocity_integral"]},
                            {"min_singular_value", e["min_singular_value"]},
                            {"min_singular_s", e["min_singular_s"]},
                            {"near_singularity", e["near_singularity"]}};
    auto n = [](const nlohmann::json& v) { return v.is_null() ? std::string("") : v.dump(); };
    csv << path << "," << data.feasible << "," << e["reason"].get<std::string>() << "," << n(e["H"]) << ","
        << n(e["avg_radius"]) << "," << n(e["joint_velocity_integral"]) << "," << n(e["min_singular_value"]) << ","
        << n(e["min_singular_s"]) << "," << nearSingularity(setup.model, data) << "\n";

    // Executed by the robot alone, in the exp2 scene (the box where exp2_T*.yaml put it).
    ExecutionBatchArgs run;
    run.scenario = file;
    run.grasp = "0 0 0 0 0 1 0";
    run.out_dir = out + "/execution/" + path;
    const ExecutionResult r = executeTrials(run).front();
    j["execution"][path] = {{"refused", r.refused},
                            {"grasped", r.grasped},
                            {"arrived", r.arrived},
                            {"reason", r.reason},
                            {"mean_joint_speed", r.mean_joint_speed},
                            {"predicted_mean_joint_speed", r.predicted_mean_joint_speed},
                            {"max_tcp_error", r.max_tcp_error},
                            {"max_slip_position", r.max_slip_position}};
  }
  writeFileAtomic(out + "/tov_intuitive.csv", csv.str());
  return j;
}

/// Paper Fig. 2: the 2-link arm's TCP on a vertical line; per sample the configuration, the
/// manipulability ellipse {J qd : |qd| = 1} (world x-z; semi-axes as vectors) and a(s).
nlohmann::json figure2(const std::string& dir, const std::string& out) {
  const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(dir, "fig2")));
  TovData data(setup.chain, setup.model);
  evaluateTov(setup.chain, setup.model, data, poseFromArray(setup.scenario.grasp), setup.seed_q);
  if (!data.feasible) throw ConfigError("fig2_planar_line.yaml: the path is infeasible");
  std::ostringstream csv;
  csv.precision(10);
  csv << "s,q1_rad,q2_rad,elbow_x_m,elbow_z_m,tcp_x_m,tcp_z_m,axis1_x,axis1_z,axis2_x,axis2_z,h,radius\n";
  ChainData cd(setup.chain);
  for (int i = 0; i < data.evaluated; ++i) {
    forwardKinematics(setup.chain, cd, data.q[i]);
    computeTcpBodyJacobian(setup.chain, cd);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxDof> Jw = cd.T_w_tcp.linear() * cd.J.topRows<3>();
    Eigen::Matrix2d J;
    J << Jw(0, 0), Jw(0, 1), Jw(2, 0), Jw(2, 1);
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(J, Eigen::ComputeFullU);
    const Eigen::Vector2d a1 = svd.matrixU().col(0) * svd.singularValues()[0];
    const Eigen::Vector2d a2 = svd.matrixU().col(1) * svd.singularValues()[1];
    const Vec3 elbow = cd.T_w_body[1].translation();
    csv << setup.model.s[i] << "," << data.q[i][0] << "," << data.q[i][1] << "," << elbow.x() << "," << elbow.z() << ","
        << cd.T_w_tcp.translation().x() << "," << cd.T_w_tcp.translation().z() << "," << a1.x() << "," << a1.y() << ","
        << a2.x() << "," << a2.y() << "," << data.h[i] << "," << data.radius[i] << "\n";
  }
  writeFileAtomic(out + "/fig2/fig2.csv", csv.str());
  return {{"H", data.H}, {"avg_radius", data.mean_radius}, {"joint_velocity_integral", data.joint_velocity_integral}};
}

/// Paper Fig. 3: the 2-link arm holding a rectangle by a point of its top edge while the
/// rectangle's centre runs a half circle; mean a and joint-velocity integral against that point.
nlohmann::json figure3(const std::string& dir, const std::string& out) {
  const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(dir, "fig3")));
  const Pose7 g = setup.scenario.grasp;  // the edge's centre; positions along it below
  const double half = 0.5 * setup.scenario.object.size[0];
  TovData data(setup.chain, setup.model);
  std::ostringstream csv;
  csv.precision(10);
  csv << "grasp_x_m,feasible,H,avg_radius,joint_velocity_integral_rad\n";
  double best_radius = -1, best_radius_x = 0, best_jvi = 1e300, best_jvi_x = 0;
  constexpr int kPositions = 81;
  for (int k = 0; k < kPositions; ++k) {
    const double x = -half + 2.0 * half * k / (kPositions - 1);
    Pose7 p = g;
    p[0] = x;
    evaluateTov(setup.chain, setup.model, data, poseFromArray(p), setup.seed_q);
    csv << x << "," << data.feasible << ",";
    if (data.feasible) {
      csv << data.H << "," << data.mean_radius << "," << data.joint_velocity_integral;
      if (data.mean_radius > best_radius) best_radius = data.mean_radius, best_radius_x = x;
      if (data.joint_velocity_integral < best_jvi) best_jvi = data.joint_velocity_integral, best_jvi_x = x;
    } else {
      csv << ",,";
    }
    csv << "\n";
  }
  writeFileAtomic(out + "/fig3/fig3.csv", csv.str());
  return {{"best_mean_radius_x", best_radius_x},
          {"best_mean_radius", best_radius},
          {"best_joint_velocity_integral_x", best_jvi_x},
          {"best_joint_velocity_integral", best_jvi},
          {"positions", kPositions}};
}

/// The batch of scenario i of experiment `name` into out/<name>/<label> (out/<name> for an
/// experiment of one scenario); quiet, as reproduce reports each part itself.
StudyArgs experimentBatch(const std::string& dir, const std::string& out, const std::string& name, size_t i = 0) {
  StudyArgs args;
  args.scenario = scenarioFile(dir, name, i);
  const std::string label(experiment(name).scenarios.at(i).label);
  args.out_dir = out + "/" + name + (label.empty() ? "" : "/" + label);
  args.quiet = true;
  return args;
}

/// Experiment 1 and the gradient ablation: the passive follower with the exact gradient's cue (the
/// run of Fig. 4) and with the eq. (16) gradient's, for the same time; along the exact run, the
/// angle between the two gradients at each traced grasp.
nlohmann::json experiment1(const std::string& dir, const std::string& out, int threads) {
  StudyArgs args = experimentBatch(dir, out, "exp1");
  args.threads = threads;
  runStudy(args);
  const std::string& file = args.scenario;

  Scenario paper_sc = loadScenario(file);
  paper_sc.haptic.cue_tov.gradient = GradientMethod::kPaper;
  const ExecutionSetup exact = makeExecutionSetup(loadScenario(file));
  const ExecutionSetup paper = makeExecutionSetup(paper_sc);
  const std::vector<HapticJob> job = hapticJobs(exact.scenario(), 1);
  const HapticTrialResult run_exact = runHapticBatch(exact, job, 1, 1).front();
  const HapticTrialResult run_paper = runHapticBatch(paper, job, 1, 1).front();

  // Both gradients at the grasps of the exact run (the cue's model, warm along the run).
  TovOptions o = exact.scenario().haptic.cue_tov;
  const TovModel m_exact = makeTovModel(*exact.path, o);
  o.gradient = GradientMethod::kPaper;
  const TovModel m_paper = makeTovModel(*exact.path, o);
  TovData d_exact(exact.tov.chain, m_exact), d_paper(exact.tov.chain, m_paper);
  std::ostringstream csv;
  csv.precision(10);
  csv << "t_s,H_exact_run,H_paper_run,angle_between_gradients_deg,translation_angle_deg,rotation_angle_deg\n";
  const size_t n = std::min(run_exact.trace.size(), run_paper.trace.size());
  std::vector<double> angles;
  auto angle = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const double c = a.dot(b) / (a.norm() * b.norm());
    return std::acos(std::max(-1.0, std::min(1.0, c)));
  };
  for (size_t i = 0; i < n; ++i) {
    const HapticTraceRow& row = run_exact.trace[i];
    const Pose T_og = poseFromArray(row.grasp);
    evaluateTov(exact.tov.chain, m_exact, d_exact, T_og, exact.tov.seed_q, i ? Seeding::kWarm : Seeding::kContinuation);
    evaluateTov(exact.tov.chain, m_paper, d_paper, T_og, exact.tov.seed_q, i ? Seeding::kWarm : Seeding::kContinuation);
    csv << row.t << "," << row.H << "," << run_paper.trace[i].H << ",";
    if (d_exact.feasible && d_paper.feasible && d_exact.grad.norm() > 0 && d_paper.grad.norm() > 0) {
      const double a = angle(d_exact.grad, d_paper.grad) * kDegPerRad;
      angles.push_back(a);
      csv << a << "," << angle(d_exact.grad.head<3>(), d_paper.grad.head<3>()) * kDegPerRad << ","
          << angle(d_exact.grad.tail<3>(), d_paper.grad.tail<3>()) * kDegPerRad;
    } else {
      csv << ",,";
    }
    csv << "\n";
  }
  writeFileAtomic(out + "/exp1/ablation.csv", csv.str());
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

/// The batches of experiment 2 on T1-T3: out/<sub>/T*, `trials` per path and condition; with
/// `video`, each trial rendered with it.
std::vector<StudyArgs> experiment2Batches(const std::string& dir, const std::string& out, const std::string& sub,
                                          int trials, std::uint64_t seed, bool traces,
                                          const TrialVideoConfig* video = nullptr) {
  std::vector<StudyArgs> batches;
  for (size_t i = 0; i < experiment(sub).scenarios.size(); ++i) {
    StudyArgs args = experimentBatch(dir, out, sub, i);
    args.trials = trials;
    args.seed = seed;
    args.traces = traces;
    args.render = video != nullptr;
    if (video != nullptr) args.video = *video;
    batches.push_back(args);
  }
  return batches;
}

/// Per path the summary of a finished experiment-2 batch set, and the object's path (centre,
/// world frame) beside each batch for the figures.
nlohmann::json experiment2Summary(const std::vector<StudyArgs>& batches, const std::vector<StudyOutcome>& outcomes,
                                  const std::string& sub) {
  nlohmann::json j;
  const Experiment& e = experiment(sub);
  for (size_t i = 0; i < batches.size(); ++i) {
    const std::string path(e.scenarios[i].label);
    const StudyOutcome& o = outcomes[i];
    std::cerr << "  " << sub << " " << path << ": " << o.records.size() << " trials (" << o.ran << " run, " << o.resumed
              << " resumed), done after " << o.wall_seconds << " s\n";
    nlohmann::json s = hapticSummaryJson(o.records);
    s["paper"] = paperNumbers(path);
    j[path] = s;
    const auto object_path = makeObjectPath(loadScenario(batches[i].scenario));
    std::ostringstream csv;
    csv.precision(10);
    csv << "s,x_m,y_m,z_m,qw,qx,qy,qz\n";
    for (int k = 0; k <= 100; ++k) {
      const Pose7 p = poseToArray(object_path->sample(k / 100.0).T_ro);
      csv << k / 100.0;
      for (double v : p) csv << "," << v;
      csv << "\n";
    }
    writeFileAtomic(batches[i].out_dir + "/path.csv", csv.str());
  }
  return j;
}

/// The scene identification's sweeps: the default grid, and a zoom of +-8 cm in 2 cm steps around
/// the exp2 scenarios' placement (which the identification chose: the zoom's best is that placement).
nlohmann::json sceneSweeps(const std::string& dir, const std::string& out, int threads, int points) {
  nlohmann::json j;
  // A range "lo:hi:n" with `points` in place of n (unchanged for 0).
  auto resampled = [points](const std::string& range) {
    return points > 0 ? range.substr(0, range.rfind(':') + 1) + std::to_string(points) : range;
  };
  SweepArgs args;
  args.x = resampled(args.x);
  args.y = resampled(args.y);
  const nlohmann::json coarse = {{"x", args.x}, {"y", args.y}};
  for (size_t i = 0; i < experiment("sweep").scenarios.size(); ++i)
    args.scenarios.push_back(scenarioFile(dir, "sweep", i));
  args.both_signs = {"T2"};
  args.threads = threads;
  args.out_dir = out + "/sweep/coarse";
  sweepPlacements(args);
  const Pose7 p = loadScenario(args.scenarios.front()).object.pose;
  auto range = [](double c, double half, int n) {
    std::ostringstream o;
    o << c - half << ":" << c + half << ":" << n;
    return o.str();
  };
  const int zoom_points = points > 0 ? points : 9;
  args.x = range(p[0], 0.08, zoom_points);
  args.y = range(p[1], 0.08, zoom_points);
  args.out_dir = out + "/sweep/zoom";
  sweepPlacements(args);
  j["scenario_placement"] = {p[0], p[1]};
  const Scenario t2 = loadScenario(args.scenarios[1]);
  j["scenario_T2"] = pathLabel(t2, 1, true);
  const fs::path handpicked = scenarioFile(dir, "handpicked");
  if (fs::exists(handpicked)) {
    const Pose7 h = loadScenario(handpicked.string()).object.pose;
    j["handpicked_placement"] = {h[0], h[1]};
  }
  j["coarse"] = coarse;
  j["zoom"] = {{"x", args.x}, {"y", args.y}};
  return j;
}

/// The admissible optimum (tovsim optimize) of each exp2 path: the best achievable reduction.
nlohmann::json optima(const std::string& dir) {
  nlohmann::json j;
  const Experiment& e = experiment("optimum");
  for (size_t i = 0; i < e.scenarios.size(); ++i) {
    const std::string path(e.scenarios[i].label);
    const TovSetup setup = makeTovSetup(loadScenario(scenarioFile(dir, "optimum", i)));
    const PlacedProblem p = makePlacedProblem(setup.chain, setup.scenario, setup.seed_q, setup.scenario);
    GraspOptimizerData data(setup.chain, p.model);
    const GraspScore start = scoreGrasp(setup.chain, p, data, p.T_og_intuitive);
    const GraspOptimum best = searchOptimum(setup.chain, p, data, p.T_og_intuitive);
    if (!best.found || !start.feasible) {
      j[path] = nullptr;
      continue;
    }
    const Pose7 g = poseToArray(best.T_og);
    j[path] = {
        {"H", best.H},
        {"joint_velocity_integral", best.joint_velocity_integral},
        {"min_singular_value", best.min_singular_value},
        {"grasp", std::vector<double>(g.begin(), g.end())},
        {"intuitive_H", start.H},
        {"intuitive_joint_velocity_integral", start.joint_velocity_integral},
        {"intuitive_min_singular_value", start.min_singular_value},
        {"H_reduction_pct", 100.0 * (1.0 - best.H / start.H)},
        {"jointvel_reduction_pct", 100.0 * (1.0 - best.joint_velocity_integral / start.joint_velocity_integral)}};
  }
  return j;
}

}  // namespace

void reproducePaper(const ReproduceArgs& args) {
  const std::string dir = args.scenarios_dir.empty() ? defaultScenariosDir() : args.scenarios_dir;
  const std::string& out = args.out_dir;
  if (args.trials < 1 || args.study_trials < 1 || args.cue_trials < 1)
    throw ConfigError("--trials, --study-trials and --cue-trials must be at least 1");
  if (args.sweep_points < 0 || args.sweep_points == 1)
    throw ConfigError("--sweep-points must be 0 (the default grids) or at least 2");
  fs::create_directories(out);
  nlohmann::json summary = intuitiveGrasps(dir, out);
  std::cerr << "reproduce: intuitive grasps done\n";
  summary["fig2"] = figure2(dir, out);
  summary["fig3"] = figure3(dir, out);
  std::cerr << "reproduce: figures 2 and 3 done\n";
  summary["exp1"] = experiment1(dir, out, args.threads);
  std::cerr << "reproduce: experiment 1 and the gradient ablation done\n";
  summary["sweep"] = sceneSweeps(dir, out, args.threads, args.sweep_points);
  summary["optimum"] = optima(dir);
  std::cerr << "reproduce: the placement sweeps and the admissible optima done\n";
  // Experiment 2, the larger study and the videos (trial 0 of experiment 2, rendered) through
  // one pool of workers: no core waits between paths or parts.
  const std::vector<StudyArgs> exp2 = experiment2Batches(dir, out, "exp2", args.trials, args.seed, true);
  const std::vector<StudyArgs> study =
      experiment2Batches(dir, out, "study", args.study_trials, args.seed + 1000, false);
  // The same study with the Panda: the same virtual people (seed), the Panda's scene.
  const std::vector<StudyArgs> panda =
      experiment2Batches(dir, out, "panda_study", args.study_trials, args.seed + 1000, false);
  // The cue-law study: the people and the passive followers meet the same persons (seed).
  const std::vector<StudyArgs> cues = experiment2Batches(dir, out, "cues", args.cue_trials, args.seed + 2000, false);
  const std::vector<StudyArgs> cues_passive =
      experiment2Batches(dir, out, "cues_passive", args.cue_trials, args.seed + 2000, false);
  std::vector<StudyArgs> all = exp2;
  all.insert(all.end(), study.begin(), study.end());
  all.insert(all.end(), cues.begin(), cues.end());
  all.insert(all.end(), cues_passive.begin(), cues_passive.end());
  all.insert(all.end(), panda.begin(), panda.end());
  if (args.video) {
    const std::vector<StudyArgs> videos =
        experiment2Batches(dir, out, "videos", 1, args.seed, true, &args.video_config);
    all.insert(all.end(), videos.begin(), videos.end());
  }
  const std::vector<StudyOutcome> outcomes = runStudies(all, args.threads);
  size_t trials = 0, resumed = 0;
  for (const StudyOutcome& o : outcomes) trials += o.records.size(), resumed += static_cast<size_t>(o.resumed);
  if (resumed > 0)
    std::cerr << "reproduce: " << resumed << " of " << trials << " trials resumed from an earlier run into " << out
              << "\n";
  summary["exp2"] = experiment2Summary(exp2, {outcomes.begin(), outcomes.begin() + 3}, "exp2");
  summary["study"] = experiment2Summary(study, {outcomes.begin() + 3, outcomes.begin() + 6}, "study");
  summary["cues"] = experiment2Summary(cues, {outcomes.begin() + 6, outcomes.begin() + 9}, "cues");
  summary["cues_passive"] =
      experiment2Summary(cues_passive, {outcomes.begin() + 9, outcomes.begin() + 12}, "cues_passive");
  summary["panda_study"] = experiment2Summary(panda, {outcomes.begin() + 12, outcomes.begin() + 15}, "panda_study");
  std::cerr << "reproduce: experiment 2, the larger study, the cue-law study, the Panda study"
            << (args.video ? " and the videos" : "") << " done\n";
  summary["settings"] = {{"trials", args.trials},
                         {"study_trials", args.study_trials},
                         {"cue_trials", args.cue_trials},
                         {"seed", args.seed},
                         {"sweep_points", args.sweep_points},
                         {"video", args.video},
                         {"video_fps", args.video_config.fps}};
  writeFileAtomic(out + "/summary.json", summary.dump(2) + "\n");
  // Figures and report.md from the files above.
  const std::string script = std::string(TOV_SOURCE_DIR) + "/renders/plot_figures.py";
  // Debian's interpreter, whose matplotlib / numpy / scipy scripts/install-deps.sh installs.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' '" + out + "'";
  const int status = std::system(cmd.c_str());
  if (status != 0) throw std::runtime_error("figures: '" + cmd + "' failed (results are in " + out + ")");
  std::cout << "wrote " << out
            << "/{report.md,summary.json,figures/,exp1/,exp2/,study/,cues/,cues_passive/,panda_study/"
            << (args.video ? ",videos/" : "") << "}\n";
}

}  // namespace tov
