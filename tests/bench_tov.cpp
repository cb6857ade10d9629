// Benchmarks of the TOV engine (Google Benchmark). Run with --benchmark_repetitions=N to get
// medians; JSON with --benchmark_out=FILE --benchmark_out_format=json. At the end the run prints
// the speed ratios the README's performance table quotes, from the same run's medians.
//
// Baseline: what a robotics user would write with Orocos KDL: a KDL chain of the same DH,
// ChainFkSolverPos_recursive, ChainJntToJacSolver, ChainIkSolverPos_LMA warm-started along the
// path, and a central finite-difference gradient.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "core/ik.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/execution.hpp"
#include "sim/haptic_loop.hpp"
#include "sim/trial_profile.hpp"
#include "study/haptic_batch.hpp"

namespace tov {
namespace {

/// Paper path T1 with the intuitive grasp, N = 100 samples. As in the haptic loop, the exact
/// minimum singular value is not reported (the singular threshold is still checked exactly)
/// unless `report_sigma`.
const TovSetup& viperT1(GradientMethod gradient = GradientMethod::kExact, bool report_sigma = false) {
  static std::map<std::pair<GradientMethod, bool>, TovSetup> setups;
  const auto key = std::make_pair(gradient, report_sigma);
  auto it = setups.find(key);
  if (it == setups.end()) {
    Scenario sc = loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/exp2_T1.yaml");
    sc.tov.gradient = gradient;
    sc.tov.report_min_singular_value = report_sigma;
    it = setups.emplace(key, makeTovSetup(sc)).first;
  }
  return it->second;
}

/// The haptic-loop case: the grasp moves by 0.1 mm and 0.01 rad between evaluations.
const Vec6 kTickMotion = (Vec6() << 1e-4, 0.0, 0.0, 0.0, 0.0, 1e-2).finished();

void BM_TovExactGradientCold(benchmark::State& state) {
  const TovSetup& s = viperT1();
  TovData data(s.chain, s.model);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  for (auto _ : state) {
    evaluateTov(s.chain, s.model, data, T_og, s.seed_q, Seeding::kContinuation);
    benchmark::DoNotOptimize(data.grad);
  }
  if (!data.feasible) state.SkipWithError("infeasible");
  state.counters["ik_iterations"] = data.ik_iterations;
}
BENCHMARK(BM_TovExactGradientCold)->Unit(benchmark::kMicrosecond);

void warmLoop(benchmark::State& state, const TovSetup& s) {
  TovData data(s.chain, s.model);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  const Pose grasps[2] = {T_og, perturbGrasp(T_og, kTickMotion)};
  evaluateTov(s.chain, s.model, data, T_og, s.seed_q);
  int k = 0;
  for (auto _ : state) {
    evaluateTov(s.chain, s.model, data, grasps[++k & 1], s.seed_q, Seeding::kWarm);
    benchmark::DoNotOptimize(data.grad);
  }
  if (!data.feasible) state.SkipWithError("infeasible");
  state.counters["ik_iterations"] = data.ik_iterations;
}

void BM_TovExactGradientWarm(benchmark::State& state) { warmLoop(state, viperT1()); }
BENCHMARK(BM_TovExactGradientWarm)->Unit(benchmark::kMicrosecond);

void BM_TovExactGradientWarmWithSigmaReport(benchmark::State& state) {
  warmLoop(state, viperT1(GradientMethod::kExact, true));
}
BENCHMARK(BM_TovExactGradientWarmWithSigmaReport)->Unit(benchmark::kMicrosecond);

/// The Panda (models/panda.xml, 7 joints: docs/redundant_tov.md) on a T1-like path (0.35 m along y,
/// 0.15 m up) from (0.45, -0.15, 0.15), the intuitive grasp from above, N = 100, kappa = 0, the
/// seed Franka's ready pose; the minimum singular value not reported, as for viperT1().
const TovSetup& pandaT1() {
  static TovSetup setup = [] {
    TovSetup s;
    MjModelPtr m = loadModel(std::string(TOV_SOURCE_DIR) + "/models/panda.xml");
    s.chain = chainFromMjcf(m.get(), "tcp", "flange");
    s.mj_model = std::move(m);
    const ScrewPath path(makePose(Vec3(0.45, -0.15, 0.15), Mat3::Identity()), Vec3(0.0, 0.35, 0.15), Vec3::UnitZ(),
                         0.0);
    TovOptions options;
    options.report_min_singular_value = false;
    s.model = makeTovModel(path, options);
    s.seed_q = VecQ(7);
    s.seed_q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
    s.scenario.grasp = poseToArray(makePose(Vec3::Zero(), Mat3(Eigen::AngleAxisd(M_PI, Vec3::UnitX()))));
    return s;
  }();
  return setup;
}

void BM_PandaTovExactGradientWarm(benchmark::State& state) { warmLoop(state, pandaT1()); }
BENCHMARK(BM_PandaTovExactGradientWarm)->Unit(benchmark::kMicrosecond);

void BM_TovPaperGradientWarm(benchmark::State& state) { warmLoop(state, viperT1(GradientMethod::kPaper)); }
BENCHMARK(BM_TovPaperGradientWarm)->Unit(benchmark::kMicrosecond);

void BM_TovHOnlyWarm(benchmark::State& state) { warmLoop(state, viperT1(GradientMethod::kNone)); }
BENCHMARK(BM_TovHOnlyWarm)->Unit(benchmark::kMicrosecond);

void BM_TovFiniteDifferenceGradient(benchmark::State& state) {
  const TovSetup& s = viperT1(GradientMethod::kNone);
  TovData data(s.chain, s.model), scratch(s.chain, s.model);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  const Pose grasps[2] = {T_og, perturbGrasp(T_og, kTickMotion)};
  evaluateTov(s.chain, s.model, data, T_og, s.seed_q);
  Vec6 grad;
  int k = 0;
  for (auto _ : state) {
    const Pose& g = grasps[++k & 1];
    evaluateTov(s.chain, s.model, data, g, s.seed_q, Seeding::kWarm);
    if (!finiteDifferenceGradient(s.chain, s.model, data, scratch, g, s.seed_q, 1e-5, grad))
      state.SkipWithError("infeasible");
    benchmark::DoNotOptimize(grad);
  }
}
BENCHMARK(BM_TovFiniteDifferenceGradient)->Unit(benchmark::kMicrosecond);

// ---- Torque effort (sim/torque_effort.hpp) ----

/// T1's effort model (200 time steps over the execution's 4 s, the scene's 0.3 kg box).
const EffortModel& effortT1() {
  static const EffortModel model = makeEffortModel(viperT1());
  return model;
}

/// E alone at the intuitive grasp of T1.
void BM_EffortOnly(benchmark::State& state) {
  const TovSetup& s = viperT1();
  const EffortModel& m = effortT1();
  EffortData data(s.chain, m);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  for (auto _ : state) {
    if (!evaluateEffort(s.chain, m, data, T_og, s.seed_q)) state.SkipWithError("infeasible");
    benchmark::DoNotOptimize(data.E);
  }
  state.counters["steps"] = m.options.steps;
  state.counters["ik_iterations"] = data.ik_iterations;
}
BENCHMARK(BM_EffortOnly)->Unit(benchmark::kMicrosecond);

/// E and dE/dx per iteration, the grasp alternating by the haptic tick's motion as in
/// BM_TovExactGradientWarm: the exact gradient (`exact` true) or central differences of step 1e-4
/// (12 evaluations of E more).
void effortGradientBench(benchmark::State& state, bool exact) {
  const TovSetup& s = viperT1();
  const EffortModel& m = effortT1();
  EffortData data(s.chain, m);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  const Pose grasps[2] = {T_og, perturbGrasp(T_og, kTickMotion)};
  int k = 0;
  Vec6 grad;
  for (auto _ : state) {
    const Pose& g = grasps[++k & 1];
    const bool ok = exact ? evaluateEffortGradient(s.chain, m, data, g, s.seed_q)
                          : effortFiniteDifferenceGradient(s.chain, m, data, g, s.seed_q, 1e-4, grad);
    if (!ok) state.SkipWithError("infeasible");
    benchmark::DoNotOptimize(exact ? data.grad : grad);
  }
  state.counters["steps"] = m.options.steps;
}
void BM_EffortAndGradient(benchmark::State& state) { effortGradientBench(state, true); }
BENCHMARK(BM_EffortAndGradient)->Unit(benchmark::kMicrosecond);
void BM_EffortCentralDifferences(benchmark::State& state) { effortGradientBench(state, false); }
BENCHMARK(BM_EffortCentralDifferences)->Unit(benchmark::kMicrosecond);

// ---- Orocos KDL baseline ----

/// The Viper s850 of docs/design.md section 5 as a KDL chain (standard DH), TCP 0.14 m past the flange.
KDL::Chain viperKdlChain() {
  KDL::Chain c;
  const double pi = M_PI;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.075, -pi / 2, 0.335, 0.0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.365, 0.0, 0.0, 0.0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.090, -pi / 2, 0.0, -pi)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.0, pi / 2, 0.405, 0.0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.0, -pi / 2, 0.0, 0.0)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(0.0, 0.0, 0.080, -pi)));
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(KDL::Vector(0.0, 0.0, 0.14))));
  return c;
}

KDL::Frame toKdl(const Pose& T) {
  const Mat3& R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

/// H by KDL: LMA IK warm-started from `q_path` (updated), JntToJac, h = |J^-1 u_bar|^2.
struct KdlTov {
  KDL::Chain chain = viperKdlChain();
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainJntToJacSolver jac{chain};
  KDL::ChainIkSolverPos_LMA ik{chain, Eigen::Matrix<double, 6, 1>::Ones(), 1e-12, 500, 1e-15};
  std::vector<KDL::JntArray> q_path;
  KDL::JntArray q_out{6};
  KDL::Jacobian J{6};

  double H(const TovModel& model, const Pose& T_og, std::vector<KDL::JntArray>& seeds) {
    double H = 0.0;
    for (size_t i = 0; i < model.s.size(); ++i) {
      const KDL::Frame target = toKdl(model.path[i].T_ro * T_og);
      if (ik.CartToJnt(seeds[i], target, q_out) < 0) return -1.0;
      seeds[i] = q_out;
      KDL::Frame tcp;
      fk.JntToCart(q_out, tcp);
      jac.JntToJac(q_out, J);
      // KDL's Jacobian is in the base frame at the TCP point: rotate into the TCP frame.
      Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(tcp.M.data);
      Mat6 Jb;
      Jb.topRows<3>() = R.transpose() * J.data.topRows<3>();
      Jb.bottomRows<3>() = R.transpose() * J.data.bottomRows<3>();
      const Vec3 v_o = model.path[i].V_o.head<3>(), w_o = model.path[i].V_o.tail<3>();
      Vec6 u;
      u.head<3>() = T_og.linear().transpose() * (v_o + w_o.cross(T_og.translation()));
      u.tail<3>() = T_og.linear().transpose() * w_o;
      const Vec6 w = Jb.partialPivLu().solve(u.normalized());
      H += model.weight[i] * w.squaredNorm();
    }
    return H;
  }
};

void BM_KdlBaselineHAndFiniteDifferenceGradient(benchmark::State& state) {
  const TovSetup& s = viperT1(GradientMethod::kNone);
  TovData data(s.chain, s.model);
  const Pose T_og = poseFromArray(s.scenario.grasp);
  evaluateTov(s.chain, s.model, data, T_og, s.seed_q);
  KdlTov kdl;
  std::vector<KDL::JntArray> seeds(s.model.s.size(), KDL::JntArray(6));
  for (size_t i = 0; i < seeds.size(); ++i) seeds[i].data = data.q[i];
  std::vector<KDL::JntArray> probe = seeds;
  const Pose grasps[2] = {T_og, perturbGrasp(T_og, kTickMotion)};
  Vec6 grad;
  int k = 0;
  double H = 0.0;
  for (auto _ : state) {
    const Pose& g = grasps[++k & 1];
    H = kdl.H(s.model, g, seeds);
    for (int j = 0; j < 6; ++j) {
      Vec6 x = Vec6::Zero();
      x[j] = 1e-5;
      probe = seeds;
      const double Hp = kdl.H(s.model, perturbGrasp(g, x), probe);
      probe = seeds;
      const double Hm = kdl.H(s.model, perturbGrasp(g, -x), probe);
      grad[j] = (Hp - Hm) / 2e-5;
    }
    benchmark::DoNotOptimize(grad);
  }
  if (H < 0) state.SkipWithError("KDL IK failed");
  state.counters["H_kdl_minus_H_tov"] = H - data.H;
}
BENCHMARK(BM_KdlBaselineHAndFiniteDifferenceGradient)->Unit(benchmark::kMicrosecond);

// ---- MuJoCo execution ----

/// One execution trial of T1 with the intuitive grasp (approach, close, 4 s path, hold: 6.5 s of
/// simulated time), no rendering. `real_time_factor` = simulated seconds per wall-clock second.
void BM_ExecutionTrialT1(benchmark::State& state) {
  const ExecutionSetup ex =
      makeExecutionSetup(loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/execute_T1.yaml"));
  const Scenario& sc = ex.scenario();
  double sim_time = 0.0;
  for (auto _ : state) {
    const ExecutionResult r = runExecution(ex.scene, ex.data.get(), *ex.path, ex.tov.model, poseFromArray(sc.grasp),
                                           ex.tov.seed_q, sc.execution.config, sc.execution.controller, nullptr);
    if (!r.arrived) state.SkipWithError("trial failed");
    sim_time += r.sim_time;
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_time, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExecutionTrialT1)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- haptic loop ----

/// One whole haptic tick (TOV N = 100 + exact gradient at the current relative pose, cue,
/// passive-follower hand, master device, coupling, slave control, and every second tick a
/// MuJoCo step), the gripper moving about near the object under the cue.
void BM_HapticTick(benchmark::State& state) {
  Scenario sc = loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/execute_T1.yaml");
  sc.tov.report_min_singular_value = false;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  const Pose T_og0 = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.05, 0, 0.06, 0, 0, 0).finished());
  if (!placeArm(ex.scene, ex.data.get(), ex.path->sample(0).T_ro * T_og0, ex.tov.seed_q))
    state.SkipWithError("IK failed");
  PassiveFollower follower;
  HapticLoop loop(ex.scene, ex.data.get(), *ex.path, ex.tov.model, follower, HapticLoopConfig{},
                  sc.execution.controller);
  for (auto _ : state) {
    loop.tick();
    if (loop.time() > 20.0) state.SkipWithError("ran past 20 s of haptic time");
  }
  if (!loop.tov().feasible) state.SkipWithError("infeasible");
}
BENCHMARK(BM_HapticTick)->Unit(benchmark::kMicrosecond)->Iterations(4000)->Repetitions(5)->ReportAggregatesOnly(true);

/// One haptic tick of a guided trial as exp2_T1.yaml runs it: the noise-modelled human yielding
/// to the cue (delay line, tremor, drift, admissibility projection), the cue's TOV with N = 50,
/// master, coupling, slave control and a MuJoCo step every second tick; from the home pose
/// through the reach, the descent and the settling.
void BM_HapticTickGuidedHuman(benchmark::State& state) {
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/exp2_T1.yaml"));
  const Scenario& sc = ex.scenario();
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  const std::unique_ptr<Operator> op = makeOperator(ex, HapticJob{0, CueCondition::kGuided}, 1);
  HapticLoop loop(ex.scene, ex.data.get(), *ex.path, cue_model, *op, sc.haptic.loop, sc.execution.controller);
  for (auto _ : state) loop.tick();
}
BENCHMARK(BM_HapticTickGuidedHuman)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(6000)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The guided trial of `scenario` (exp2_T*.yaml) that the trial benchmarks run: person 0 of seed 1.
HapticTrialResult guidedTrial(const ExecutionSetup& ex, const TovModel& cue_model, CueCondition condition,
                              TrialProfile* profile = nullptr) {
  const std::unique_ptr<Operator> op = makeOperator(ex, HapticJob{0, condition}, 1);
  return runHapticTrial(hapticTrialSetup(ex), ex.data.get(), cue_model, *op, condition, nullptr, profile);
}

/// A whole guided trial without rendering: the haptic approach from home until the person closes,
/// the closing and the post-grasp execution. real_time_factor = simulated / wall. The phase
/// counters are the per-trial wall milliseconds of a profiled run of the same trial (the timed
/// runs are not profiled); `other_ms` is what no phase covers (state reads, checks, set-up).
void guidedTrialBench(benchmark::State& state, const std::string& scenario,
                      CueCondition condition = CueCondition::kGuided) {
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/" + scenario));
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  double sim_time = 0.0;
  for (auto _ : state) {
    const HapticTrialResult r = guidedTrial(ex, cue_model, condition);
    if (!r.executed && condition == CueCondition::kGuided) state.SkipWithError("trial not executed");
    sim_time += r.approach_time + r.execution.sim_time;
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_time, benchmark::Counter::kIsRate);
  TrialProfile profile;
  const auto start = std::chrono::steady_clock::now();
  guidedTrial(ex, cue_model, condition, &profile);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double covered = 0.0;
  for (int p = 0; p < static_cast<int>(TrialPhase::kCount); ++p) {
    state.counters[std::string(trialPhaseName(static_cast<TrialPhase>(p))) + "_ms"] = 1e3 * profile.seconds[p];
    covered += profile.seconds[p];
  }
  state.counters["other_ms"] = 1e3 * (total - covered);
  state.counters["cue_evaluations"] = static_cast<double>(profile.cue_evaluations);
  state.counters["physics_steps"] = static_cast<double>(profile.physics_steps);
}

void BM_GuidedTrialT1(benchmark::State& state) { guidedTrialBench(state, "exp2_T1.yaml"); }
BENCHMARK(BM_GuidedTrialT1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
void BM_GuidedTrialT2(benchmark::State& state) { guidedTrialBench(state, "exp2_T2.yaml"); }
BENCHMARK(BM_GuidedTrialT2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
/// The same person on T1 under the cue-law study's guided_effort condition (cues_T1.yaml): the
/// admissible law on the torque effort, whose central-difference gradient (13 inverse-dynamics
/// passes of the path, 50 steps) runs 10 times a second (the cue_costs_ms counter). The trial's
/// grasp may not execute (an effort cue leads past the TOV's singularity threshold on T1).
void BM_GuidedEffortTrialT1(benchmark::State& state) {
  guidedTrialBench(state, "cues_T1.yaml", CueCondition::kGuidedEffort);
}
BENCHMARK(BM_GuidedEffortTrialT1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The physics floor of a guided trial: the same scene and number of MuJoCo steps as the guided
/// trial of `scenario` (measured once, untimed), from the home keyframe with the object at T_ro(0)
/// and the arm held by a fixed control (gravity torques at home); no TOV, no operator, no IK.
void physicsOnlyBench(benchmark::State& state, const std::string& scenario) {
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/" + scenario));
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  TrialProfile profile;
  guidedTrial(ex, cue_model, CueCondition::kGuided, &profile);
  const mjModel* m = ex.scene.model.get();
  mjData* d = ex.data.get();
  const Pose7 p = poseToArray(ex.path->sample(0.0).T_ro);
  auto reset = [&] {
    mj_resetDataKeyframe(m, d, ex.scene.home_key);
    for (int i = 0; i < 7; ++i) d->qpos[ex.scene.object_qpos + i] = p[i];
    mj_forward(m, d);
  };
  reset();
  std::vector<double> hold(m->nu, 0.0);
  for (int i = 0; i < ex.scene.chain.dof(); ++i) hold[ex.scene.arm_actuator[i]] = d->qfrc_bias[ex.scene.arm_dof[i]];
  double sim_time = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    reset();
    state.ResumeTiming();
    for (long k = 0; k < profile.physics_steps; ++k) {
      mj_step1(m, d);
      std::copy(hold.begin(), hold.end(), d->ctrl);
      mj_step2(m, d);
    }
    sim_time += profile.physics_steps * m->opt.timestep;
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_time, benchmark::Counter::kIsRate);
  state.counters["physics_steps"] = static_cast<double>(profile.physics_steps);
  // Seconds per step (printed with an SI prefix: 12u = 12 us).
  state.counters["time_per_step"] = benchmark::Counter(static_cast<double>(profile.physics_steps) * state.iterations(),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_PhysicsOnlyT1(benchmark::State& state) { physicsOnlyBench(state, "exp2_T1.yaml"); }
BENCHMARK(BM_PhysicsOnlyT1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
void BM_PhysicsOnlyT2(benchmark::State& state) { physicsOnlyBench(state, "exp2_T2.yaml"); }
BENCHMARK(BM_PhysicsOnlyT2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// The controls of one recorded trial: per MuJoCo step, the d->ctrl its actuation used.
struct ControlRecording {
  std::vector<double> time;               // s
  std::vector<std::vector<double>> ctrl;  // size nu each
};
ControlRecording* g_recording = nullptr;

/// mjcb_control runs at the end of every mj_step1 and every mj_forward, before the trial sets
/// the step's controls; the first call at a new time sees the controls the step that advanced the
/// time to it used (nothing writes d->ctrl between mj_step2 and the next call).
void recordControl(const mjModel* m, mjData* d) {
  ControlRecording& r = *g_recording;
  if (!r.time.empty() && r.time.back() == d->time) return;
  r.time.push_back(d->time);
  r.ctrl.emplace_back(d->ctrl, d->ctrl + m->nu);
}

/// The physics of a guided trial alone: the guided trial of `scenario` runs once (untimed) with
/// every step's controls recorded (mjcb_control); the timed loop resets to the trial's start (home
/// keyframe, object at T_ro(0), fingers open) and replays those controls through mj_step1 /
/// mj_step2, so the arm, the gripper and the object meet the same contacts as in the trial. The
/// trial's overhead over its own physics is BM_GuidedTrial / BM_PhysicsReplay. `replay_error_m`
/// is the largest |qpos| difference from the trial's final state (the replay's fidelity).
void physicsReplayBench(benchmark::State& state, const std::string& scenario) {
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(std::string(TOV_SOURCE_DIR) + "/scenarios/" + scenario));
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  const mjModel* m = ex.scene.model.get();
  mjData* d = ex.data.get();
  ControlRecording rec;
  TrialProfile profile;
  g_recording = &rec;
  mjcb_control = recordControl;
  guidedTrial(ex, cue_model, CueCondition::kGuided, &profile);
  mjcb_control = nullptr;
  g_recording = nullptr;
  // Entry 0 is the start's (no step before it); step k's controls are entry k + 1, and the last
  // step's are still in d->ctrl if no call followed it.
  if (static_cast<long>(rec.ctrl.size()) == profile.physics_steps) rec.ctrl.emplace_back(d->ctrl, d->ctrl + m->nu);
  rec.ctrl.erase(rec.ctrl.begin());
  rec.ctrl.resize(static_cast<size_t>(profile.physics_steps));
  const std::vector<double> trial_qpos(d->qpos, d->qpos + m->nq);
  const Pose7 p = poseToArray(ex.path->sample(0.0).T_ro);
  auto reset = [&] {
    mj_resetDataKeyframe(m, d, ex.scene.home_key);
    for (int i = 0; i < 7; ++i) d->qpos[ex.scene.object_qpos + i] = p[i];
    for (int k = 0; k < 2; ++k) d->qpos[ex.scene.finger_qpos[k]] = 0.0;
    mj_forward(m, d);
  };
  double sim_time = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    reset();
    state.ResumeTiming();
    for (const std::vector<double>& u : rec.ctrl) {
      mj_step1(m, d);
      std::copy(u.begin(), u.end(), d->ctrl);
      mj_step2(m, d);
    }
    sim_time += static_cast<double>(rec.ctrl.size()) * m->opt.timestep;
  }
  double error = 0.0;
  for (int i = 0; i < m->nq; ++i) error = std::max(error, std::abs(d->qpos[i] - trial_qpos[i]));
  state.counters["real_time_factor"] = benchmark::Counter(sim_time, benchmark::Counter::kIsRate);
  state.counters["physics_steps"] = static_cast<double>(rec.ctrl.size());
  state.counters["replay_error_m"] = error;
}
void BM_PhysicsReplayT1(benchmark::State& state) { physicsReplayBench(state, "exp2_T1.yaml"); }
BENCHMARK(BM_PhysicsReplayT1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
void BM_PhysicsReplayT2(benchmark::State& state) { physicsReplayBench(state, "exp2_T2.yaml"); }
BENCHMARK(BM_PhysicsReplayT2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

/// Console output as usual, and a record of each benchmark's median (or only) real time.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const std::string name = run.run_name.function_name;
      if (run.aggregate_name == "median" || (run.aggregate_name.empty() && !medians_.count(name + "#median")))
        times_[name] = run.GetAdjustedRealTime();
      if (run.aggregate_name == "median") medians_.insert(name + "#median");
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void printRatios() const {
    auto ratio = [&](const char* a, const char* b) {
      if (times_.count(a) && times_.count(b))
        std::printf("  %-44s / %-44s = %8.2f\n", a, b, times_.at(a) / times_.at(b));
    };
    std::printf("\nRatios of real times (medians when repetitions were requested):\n");
    ratio("BM_TovFiniteDifferenceGradient", "BM_TovExactGradientWarm");
    ratio("BM_KdlBaselineHAndFiniteDifferenceGradient", "BM_TovExactGradientWarm");
    ratio("BM_TovExactGradientWarm", "BM_TovHOnlyWarm");
    ratio("BM_TovExactGradientCold", "BM_TovExactGradientWarm");
    ratio("BM_EffortAndGradient", "BM_TovExactGradientWarm");
    ratio("BM_EffortAndGradient", "BM_EffortOnly");
    ratio("BM_EffortCentralDifferences", "BM_EffortAndGradient");
    ratio("BM_PandaTovExactGradientWarm", "BM_TovExactGradientWarm");
    // A guided trial against the bare physics of the same steps (the floor): at most 2.
    ratio("BM_GuidedTrialT1", "BM_PhysicsOnlyT1");
    ratio("BM_GuidedTrialT2", "BM_PhysicsOnlyT2");
    // The trial's overhead over its own physics (the same steps, controls and contacts): at most 1.3.
    ratio("BM_GuidedTrialT1", "BM_PhysicsReplayT1");
    ratio("BM_GuidedTrialT2", "BM_PhysicsReplayT2");
    ratio("BM_PhysicsReplayT2", "BM_PhysicsOnlyT2");
  }

 private:
  std::map<std::string, double> times_;
  std::set<std::string> medians_;
};

}  // namespace
}  // namespace tov

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  tov::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
