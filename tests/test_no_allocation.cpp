// One TOV evaluation (the work of a haptic tick) allocates nothing: every heap allocation made
// by the process is counted by replacing the global operator new.
#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "config/tov_setup.hpp"
#include "core/ik.hpp"
#include "core/joint_path.hpp"
#include "core/tov_redundant.hpp"
#include "live/udp_bridge.hpp"
#include "mujoco_test.hpp"
#include "sim/haptic_loop.hpp"
#include "sim/trial_loop.hpp"
#include "study/grasp_search.hpp"
#include "study/haptic_batch.hpp"

namespace tov {
namespace {

class NoAllocation : public ::testing::TestWithParam<GradientMethod> {};

TEST_P(NoAllocation, EvaluateTovAllocatesNothing) {
  Scenario scenario = loadScenario(test::sourcePath("scenarios/exp2_T1.yaml"));
  scenario.tov.gradient = GetParam();
  const TovSetup setup = makeTovSetup(scenario);
  TovData data(setup.chain, setup.model);
  const Pose T_og = poseFromArray(setup.scenario.grasp);
  const Pose T_og_moved = perturbGrasp(T_og, (Vec6() << 1e-4, 0, 0, 0, 0, 1e-2).finished());

  const long before = test::heapAllocations();
  evaluateTov(setup.chain, setup.model, data, T_og, setup.seed_q, Seeding::kContinuation);
  evaluateTov(setup.chain, setup.model, data, T_og_moved, setup.seed_q, Seeding::kWarm);
  const long after = test::heapAllocations();
  ASSERT_TRUE(data.feasible);
  EXPECT_EQ(after - before, 0) << "heap allocations during two evaluations";
}

TEST(NoAllocationJointPath, FollowingTheJointPathAllocatesNothing) {
  // The continuation of core/joint_path.hpp, square (the Viper) and redundant (the Panda): cold,
  // then warm from it with the grasp moved, with the resolution's dq/ds at every sample.
  for (const char* name : {"scenarios/exp2_T1.yaml", "scenarios/panda_exp2_T1.yaml"}) {
    const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath(name)));
    JointPathData data(setup.chain, setup.model);
    const Pose T_og = poseFromArray(setup.scenario.grasp);
    const Pose T_og_moved = perturbGrasp(T_og, (Vec6() << 1e-4, 0, 0, 0, 0, 1e-2).finished());
    const long before = test::heapAllocations();
    const bool cold = followJointPath(setup.chain, setup.model, data, T_og, setup.seed_q);
    const bool warm = followJointPath(setup.chain, setup.model, data, T_og_moved, setup.seed_q, Seeding::kWarm);
    const long after = test::heapAllocations();
    EXPECT_TRUE(cold && warm) << name;
    EXPECT_EQ(after - before, 0) << name << ": heap allocations while following the joint path";
  }
}

TEST(NoAllocationOptimizer, LocalDescentAllocatesNothing) {
  // The optimiser's inner loop (projection, warm evaluations, line search) on preallocated data.
  const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath("scenarios/exp2_T2.yaml")));
  const PlacedProblem p = makePlacedProblem(setup.chain, setup.scenario, setup.seed_q, setup.scenario);
  ASSERT_TRUE(p.seeded);
  GraspOptimizerData data(setup.chain, p.model);
  // A start a little off the intuitive grasp (feasible wherever the scene identification puts the box).
  const Pose start = perturbGrasp(p.T_og_intuitive, (Vec6() << 0.005, 0, 0.002, 0, 0.05, 0).finished());
  VecQ q = p.q_seed;
  const long before = test::heapAllocations();
  ASSERT_TRUE(
      seedTowardGrasp(setup.chain, data.chain, p.model.options, p.model.path.front().T_ro, p.T_og_intuitive, start, q));
  const GraspOptimum r = optimizeGraspLocal(setup.chain, p.model, p.admissibility, data, start, q);
  const long after = test::heapAllocations();
  ASSERT_TRUE(r.found);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(after - before, 0) << "heap allocations during a local descent";
}

TEST(NoAllocationEffort, TorqueEffortAndItsGradientAllocateNothing) {
  const TovSetup setup = makeTovSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")));
  const EffortModel model = makeEffortModel(setup);
  EffortData data(setup.chain, model);
  const Pose T_og = poseFromArray(setup.scenario.grasp);
  ASSERT_TRUE(evaluateEffort(setup.chain, model, data, T_og, setup.seed_q));
  const long before = test::heapAllocations();
  const bool ok = evaluateEffortGradient(setup.chain, model, data, T_og, setup.seed_q);
  const long after = test::heapAllocations();
  ASSERT_TRUE(ok);
  EXPECT_EQ(after - before, 0) << "heap allocations during E and its gradient";
}

TEST(NoAllocationGraspCosts, EveryRegisteredCostEvaluatesWithoutAllocating) {
  // Every cost of the registry (sim/grasp_costs.hpp), value and gradient at exp2_T1's intuitive
  // grasp, after one evaluation that sizes nothing further (the data is preallocated).
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")));
  const Scenario& sc = ex.scenario();
  const GraspCostContext context = graspCostContext(ex.tov, *ex.path, ex.tov.model, ex.scene.model.get(), sc.effort);
  const Pose T_og = poseFromArray(sc.grasp);
  for (const GraspCostEntry& entry : kGraspCosts) {
    const std::unique_ptr<GraspCost> cost = entry.make(context);
    const std::unique_ptr<GraspCostData> data = cost->makeData();
    cost->evaluate(*data, T_og, ex.tov.seed_q, CostOrder::kGradient);
    ASSERT_TRUE(data->feasible && data->grad_valid) << entry.name;
    const long before = test::heapAllocations();
    cost->evaluate(*data, T_og, ex.tov.seed_q, CostOrder::kGradient, Seeding::kWarm);
    cost->evaluate(*data, T_og, ex.tov.seed_q, CostOrder::kValue);
    EXPECT_EQ(test::heapAllocations() - before, 0) << entry.name << ": heap allocations during its evaluation";
  }
}

TEST(NoAllocationPanda, RedundantIkResolutionSlaveAndEffortAllocateNothing) {
  // The 7-joint paths of IK (the resolution's projection), the resolution's joint velocity, the
  // slave's null-space term and the torque effort's joint path (docs/design.md section 5).
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath("scenarios/panda_exp2_T1.yaml")));
  const TovSetup& setup = ex.tov;
  ASSERT_EQ(setup.chain.dof(), 7);
  const EffortModel model = makeEffortModel(setup, ex.scene.model.get());
  EffortData data(setup.chain, model);
  const Pose T_og = poseFromArray(setup.scenario.grasp);
  const Pose T_w_tcp = setup.model.path.front().T_ro * T_og;
  ChainData cd(setup.chain);
  SlaveController slave(ex.scene, setup.scenario.execution.controller);
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  slave.reset(ex.data.get());
  VecQ q = setup.seed_q, dq(7);
  const long before = test::heapAllocations();
  const IkResult ik = solveIk(setup.chain, cd, TaskSpace::spatial(), IkOptions{}, T_w_tcp, q);
  const bool resolved = redundantJointVelocity(setup.chain, cd, 5.0, q, Vec6::UnitY(), dq);
  slave.commandTwist(Vec6::UnitX() * 0.01, 0.004);
  const bool ok = evaluateEffortGradient(setup.chain, model, data, T_og, setup.seed_q);
  const long after = test::heapAllocations();
  EXPECT_EQ(ik.status, IkStatus::kConverged);
  EXPECT_TRUE(resolved);
  ASSERT_TRUE(ok);
  EXPECT_EQ(after - before, 0) << "heap allocations in the 7-joint IK, resolution, slave and effort";
}

class NoAllocationHaptic : public test::MujocoTest {};

TEST_F(NoAllocationHaptic, HapticTickAllocatesNothing) {
  // A whole haptic tick: TOV + gradient, cue, operator, master device, coupling, slave control
  // and the MuJoCo step when due.
  Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T1.yaml"));
  sc.tov.report_min_singular_value = false;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  const Pose T_og0 = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.05, 0, 0.06, 0, 0, 0).finished());
  ASSERT_TRUE(placeArm(ex.scene, ex.data.get(), ex.path->sample(0).T_ro * T_og0, ex.tov.seed_q));
  PassiveFollower follower;
  HapticLoop loop(ex.scene, ex.data.get(), *ex.path, ex.tov.model, follower, HapticLoopConfig{},
                  sc.execution.controller);
  loop.tick();  // first tick: cold IK
  const long before = test::heapAllocations();
  for (int k = 0; k < 500; ++k) loop.tick();
  EXPECT_EQ(test::heapAllocations() - before, 0) << "heap allocations during 500 haptic ticks";
  EXPECT_TRUE(loop.tov().feasible);
}

TEST_F(NoAllocationHaptic, RealMasterOverUdpAllocatesNothing) {
  // The live loop's tick with a real master (live/udp_bridge.hpp as the master source): receive,
  // validate, the cue back over the socket, and the rest of the tick; a datagram every tick.
  Scenario sc = loadScenario(test::sourcePath("scenarios/execute_T1.yaml"));
  sc.tov.report_min_singular_value = false;
  const ExecutionSetup ex = makeExecutionSetup(sc);
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  const Pose T_og0 = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.05, 0, 0.06, 0, 0, 0).finished());
  ASSERT_TRUE(placeArm(ex.scene, ex.data.get(), ex.path->sample(0).T_ro * T_og0, ex.tov.seed_q));
  UdpBridge bridge(0);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(bridge.port()));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  MasterPacket p;
  unsigned char buf[kMasterPacketSize];
  auto send = [&](std::uint32_t seq) {
    p.sequence = seq;
    p.twist << 0.01, 0, -0.01, 0, 0, 0;
    encodeMasterPacket(p, buf);
    ::sendto(fd, buf, sizeof buf, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  };
  PassiveFollower unused;
  HapticLoop loop(ex.scene, ex.data.get(), *ex.path, ex.tov.model, unused, HapticLoopConfig{}, sc.execution.controller);
  loop.setMasterSource(&bridge);
  send(1);
  loop.tick();
  const long before = test::heapAllocations();
  for (std::uint32_t k = 2; k < 502; ++k) {
    send(k);
    loop.tick();
  }
  EXPECT_EQ(test::heapAllocations() - before, 0) << "heap allocations during 500 ticks with a UDP master";
  EXPECT_GT(bridge.stats().accepted, 400);
  EXPECT_EQ(loop.master().twist, p.twist);
  ::close(fd);
}

TEST_F(NoAllocationHaptic, AdmissibleAndBarrierCueLawsAllocateNothing) {
  // The passive follower on exp2_T1 from 1 cm past the 5 cm centre-offset limit: the admissible
  // law's projection and restoring part, and the barrier's slacks, at every cue evaluation.
  Scenario sc = loadScenario(test::sourcePath("scenarios/exp2_T1.yaml"));
  const ExecutionSetup ex = makeExecutionSetup(sc);
  const GraspAdmissibility problem = makeAdmissibility(ex);
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  const Pose T_og0 = perturbGrasp(poseFromArray(sc.grasp), (Vec6() << 0.06, 0, 0.01, 0, 0, 0).finished());
  for (CueLaw law : {CueLaw::kAdmissible, CueLaw::kBarrier}) {
    mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
    ASSERT_TRUE(placeArm(ex.scene, ex.data.get(), ex.path->sample(0).T_ro * T_og0, ex.tov.seed_q));
    PassiveFollower follower;
    HapticLoopConfig cfg = sc.haptic.loop;
    cfg.cue_law.law = law;
    HapticLoop loop(ex.scene, ex.data.get(), *ex.path, cue_model, follower, cfg, sc.execution.controller, &problem);
    loop.tick();
    const long before = test::heapAllocations();
    for (int k = 0; k < 2000; ++k) loop.tick();
    EXPECT_EQ(test::heapAllocations() - before, 0) << cueLawName(law) << ": heap allocations during 2000 haptic ticks";
    EXPECT_TRUE(loop.tov().feasible) << cueLawName(law);
  }
}

TEST_F(NoAllocationHaptic, EffortObjectiveAllocatesNothing) {
  // The guided_effort condition's loop (the admissible law on the torque effort's gradient, 13
  // inverse-dynamics evaluations of the path every 1 / effort_rate) on exp2_T1 from the intuitive grasp.
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath("scenarios/cues_T1.yaml")));
  const Scenario& sc = ex.scenario();
  const HapticTrialSetup setup = hapticTrialSetup(ex);
  const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
  mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
  ASSERT_TRUE(placeArm(ex.scene, ex.data.get(), ex.path->sample(0).T_ro * poseFromArray(sc.grasp), ex.tov.seed_q));
  PassiveFollower follower;
  const HapticLoopConfig cfg = conditionLoop(sc.haptic.loop, CueCondition::kGuidedEffort);
  HapticLoop loop(ex.scene, ex.data.get(), *ex.path, cue_model, follower, cfg, sc.execution.controller,
                  &setup.admissibility, cueTerms(setup, cfg.cue_objective));
  loop.tick();
  const long before = test::heapAllocations();
  for (int k = 0; k < 500; ++k) loop.tick();  // 0.5 s: five effort gradients at 10 Hz
  EXPECT_EQ(test::heapAllocations() - before, 0) << "heap allocations during 500 haptic ticks";
  EXPECT_GT(loop.termGradient(0).norm(), 0.0);  // the effort, the objective's one term
}

TEST_F(NoAllocationHaptic, GuidedHumanTickAllocatesNothing) {
  // The noise-modelled human yielding to the cue (delay line, tremor, drift, admissibility
  // projection) from the home pose, through the reach, the descent and the settling, on T1 and on
  // T2 (soft joint limits and the limit penalty).
  for (const char* name : {"scenarios/exp2_T1.yaml", "scenarios/exp2_T2.yaml"}) {
    const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath(name)));
    const Scenario& sc = ex.scenario();
    mj_resetDataKeyframe(ex.scene.model.get(), ex.data.get(), ex.scene.home_key);
    const TovModel cue_model = makeTovModel(*ex.path, sc.haptic.cue_tov);
    const std::unique_ptr<Operator> op = makeOperator(ex, HapticJob{0, CueCondition::kGuided}, 3);
    HapticLoopConfig cfg = sc.haptic.loop;
    HapticLoop loop(ex.scene, ex.data.get(), *ex.path, cue_model, *op, cfg, sc.execution.controller);
    loop.tick();
    const long before = test::heapAllocations();
    int cue_ticks = 0;
    for (int k = 0; k < 5000; ++k) {
      loop.tick();
      cue_ticks += loop.cue().wrench.norm() > 0.0;
    }
    EXPECT_EQ(test::heapAllocations() - before, 0) << name << ": heap allocations during 5000 haptic ticks";
    EXPECT_GT(cue_ticks, 1000) << name << ": the cue was on for too few ticks to test its path";
    EXPECT_GE(op->state().phase, kSettle) << name;
  }
}

/// Counts the heap allocations of the approach's steps 2..`steps` on the trial loop, then quits.
class CountApproachAllocations final : public TrialHooks {
 public:
  explicit CountApproachAllocations(long steps) : steps_(steps) {}
  void afterStep(HapticTrial& trial) override {
    if (++k_ == 1) before_ = test::heapAllocations();
    if (k_ < steps_) return;
    allocations = test::heapAllocations() - before_;
    trace_rows = static_cast<long>(trial.result().trace.size());
    trial.press(TrialButton::kQuit);
  }
  long allocations = -1, trace_rows = 0;

 private:
  long steps_, k_ = 0, before_ = 0;
};

TEST_F(NoAllocationHaptic, TheTrialLoopsApproachAllocatesNothing) {
  // A guided passive follower from the home pose: the trial's steps on the loop (a tick, the
  // trace rows in the room reserved at begin, the hooks) allocate nothing.
  const ExecutionSetup ex = makeExecutionSetup(loadScenario(test::sourcePath("scenarios/exp2_T1.yaml")));
  const TovModel cue_model = makeTovModel(*ex.path, ex.scenario().haptic.cue_tov);
  const HapticTrialSetup setup = hapticTrialSetup(ex);
  PassiveFollower follower;
  HapticTrial trial(setup, ex.data.get(), cue_model, follower, CueCondition::kGuided);
  trial.begin();
  SimulatedClock clock;
  CountApproachAllocations hooks(2001);
  runTrialLoop(trial, clock, hooks);
  EXPECT_EQ(hooks.allocations, 0) << "heap allocations during 2000 steps of the approach";
  EXPECT_EQ(hooks.trace_rows, 2001 / ex.scenario().haptic.loop.trace_every + 1);
  EXPECT_EQ(trial.result().outcome, TrialOutcome::kAbandoned);
}

TEST(NoAllocationCounter, CountsAllocations) {
  // The counter works: a vector allocates.
  static int* volatile sink = nullptr;
  const long before = test::heapAllocations();
  sink = new int[100];
  EXPECT_GT(test::heapAllocations() - before, 0);
  delete[] sink;
}

INSTANTIATE_TEST_SUITE_P(Gradients, NoAllocation,
                         ::testing::Values(GradientMethod::kExact, GradientMethod::kPaper, GradientMethod::kNone),
                         [](const auto& info) {
                           return info.param == GradientMethod::kExact   ? std::string("exact")
                                  : info.param == GradientMethod::kPaper ? std::string("paper")
                                                                         : std::string("none");
                         });

}  // namespace
}  // namespace tov
