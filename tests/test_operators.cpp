// Virtual operators without MuJoCo: the scripted reach against an ideal slave (the gripper moves
// exactly by Lambda times the master twist), and the noise terms of the human one by one: reaction
// delay, tremor band and amplitude, per-trial spread, and seeding; and the operator registry: every
// entry builds the operator its name stands for, and names and kinds find their entries.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/grasp_admissibility.hpp"
#include "core/master_device.hpp"
#include "core/tov.hpp"
#include "core/units.hpp"
#include "operators/human_operator.hpp"
#include "operators/operator_registry.hpp"

namespace tov {
namespace {

constexpr double kDt = 0.001;

GraspAdmissibility boxProblem() {
  return makeGraspAdmissibility(Vec3(0.20, 0.05, 0.05), makePose(Vec3(0.45, -0.1, 0.025), Mat3::Identity()), 0.0);
}
Pose intuitive() { return makePose(Vec3::Zero(), so3Exp(Vec3(0, kPi, 0))); }

/// Master device + ideal slave: T_og advances by the coupled twist (object frame = world here).
struct IdealLoop {
  MasterDeviceParams device;
  Coupling coupling{1.5, 1.0};
  MasterDeviceState master;
  Pose T_og;
  double t = 0.0;
  Vec6 step(Operator& op, const Cue* cue = nullptr) {
    OperatorInput in;
    in.t = t;
    in.dt = kDt;
    in.master = &master;
    in.cue = cue;
    in.T_og = T_og;
    const Vec6 w = op.handWrench(in);
    stepMasterDevice(device, kDt, w + (cue ? cue->wrench : Vec6::Zero()), master);
    const Vec6 V = coupling.slaveTwist(master.twist);
    T_og = makePose(T_og.translation() + kDt * V.head<3>(), so3Exp(kDt * V.tail<3>()) * T_og.linear());
    t += kDt;
    return w;
  }
};

TEST(ScriptedOperator, ReachesItsGraspThroughThePreGraspAndCloses) {
  IdealLoop loop;
  loop.T_og = perturbGrasp(intuitive(), (Vec6() << 0.03, -0.02, 0.25, 0.05, -0.05, 0.2).finished());
  const Pose target = perturbGrasp(intuitive(), (Vec6() << 0.02, 0.0, 0.008, 0, -0.1, 0.05).finished());
  ASSERT_TRUE(checkGrasp(boxProblem(), target).admissible());
  ScriptedOperator op(target, boxProblem(), loop.device.coupling, kDt);
  const ReachPlan plan;
  Pose pre = target;
  pre.translation() -= plan.pre_grasp_distance * target.linear().col(2);
  double closest_to_pre = 1e9;
  while (!op.state().wants_to_close && loop.t < plan.max_time) {
    loop.step(op);
    if (std::abs(loop.t - plan.reach_time) < 0.3)
      closest_to_pre = std::min(closest_to_pre, (loop.T_og.translation() - pre.translation()).norm());
  }
  EXPECT_TRUE(op.state().wants_to_close) << "did not settle by " << loop.t << " s";
  EXPECT_LT(loop.t, plan.reach_time + plan.descend_time + 2.0);
  EXPECT_LT((loop.T_og.translation() - target.translation()).norm(), plan.position_tolerance);
  EXPECT_LT(so3Log(loop.T_og.linear() * target.linear().transpose()).norm(), plan.angle_tolerance);
  EXPECT_LT(closest_to_pre, 0.01) << "the reach should pass the pre-grasp pose";
  // No noise: the target is the one given.
  EXPECT_LT((op.state().T_og_target.matrix() - target.matrix()).norm(), 1e-15);
}

/// Runs a human from T_og = its own target (the reference is then constant after the reach) and
/// returns the hand force along x at every tick.
std::vector<double> handForces(const HumanParams& params, std::uint64_t seed, int ticks, int jump_tick = -1) {
  const GraspAdmissibility problem = boxProblem();
  HumanOperator op(params, intuitive(), problem, Coupling{}, kDt, seed);
  const Pose target = op.initialTarget();
  MasterDeviceState master;
  std::vector<double> fx;
  for (int k = 0; k < ticks; ++k) {
    OperatorInput in;
    in.t = k * kDt;
    in.dt = kDt;
    in.master = &master;
    in.T_og = target;
    if (k == jump_tick) in.T_og.translation().x() += 0.01;  // seen for one tick
    fx.push_back(op.handWrench(in).x());
  }
  return fx;
}

HumanParams quietHuman() {
  HumanParams p = scriptedParams();
  p.reach.reach_time = 0.05;
  p.reach.descend_time = 0.05;
  return p;
}

TEST(HumanOperator, ReactsToWhatItSeesOnlyAfterTheReactionDelay) {
  HumanParams p = quietHuman();
  p.noise.reaction_delay = 0.12;
  const int jump = 150;  // before it settles and closes (0.1 s of reach + 0.3 s still)
  const std::vector<double> a = handForces(p, 1, 1000), b = handForces(p, 1, 1000, jump);
  for (int k = 0; k < jump + 120; ++k) ASSERT_EQ(a[k], b[k]) << "tick " << k;
  EXPECT_NE(a[jump + 121], b[jump + 121]);
  // Without delay the response is immediate.
  p.noise.reaction_delay = 0.0;
  const std::vector<double> c = handForces(p, 1, 1000), d = handForces(p, 1, 1000, jump);
  EXPECT_EQ(c[jump - 1], d[jump - 1]);
  EXPECT_NE(c[jump + 1], d[jump + 1]);
}

TEST(HumanOperator, TremorHasItsAmplitudeAndBand) {
  HumanParams p = quietHuman();
  p.noise.tremor_amplitude = 0.0004;
  const int ticks = 20000;  // 20 s
  const std::vector<double> f = handForces(p, 5, ticks);
  // The hand holds still at the target, so the force is the stiffness times the tremor.
  double ss = 0.0;
  int crossings = 0;
  for (int k = 1000; k < ticks; ++k) {
    ss += f[k] * f[k];
    crossings += (f[k] > 0.0) != (f[k - 1] > 0.0);
  }
  const double rms = std::sqrt(ss / (ticks - 1000)) / p.hand.stiffness_translation;
  EXPECT_NEAR(rms, p.noise.tremor_amplitude, 0.15 * p.noise.tremor_amplitude);
  const double frequency = 0.5 * crossings / ((ticks - 1000) * kDt);  // zero crossings: 2 per period
  EXPECT_GT(frequency, p.noise.tremor_low_hz);
  EXPECT_LT(frequency, p.noise.tremor_high_hz);
}

TEST(HumanOperator, IntendedGraspsSpreadAsConfiguredAndStayAdmissible) {
  const HumanParams p;  // the defaults: the noise-modelled human
  const GraspAdmissibility problem = boxProblem();
  const int n = 400;
  double sx = 0.0, sxx = 0.0, sz = 0.0;
  for (int seed = 0; seed < n; ++seed) {
    HumanOperator op(p, intuitive(), problem, Coupling{}, kDt, static_cast<std::uint64_t>(seed));
    const Pose T = op.initialTarget();
    EXPECT_TRUE(checkGrasp(problem, T).admissible()) << "seed " << seed;
    sx += T.translation().x();
    sxx += T.translation().x() * T.translation().x();
    sz += so3Log(T.linear() * intuitive().linear().transpose()).z();
  }
  const double mean = sx / n, std = std::sqrt(sxx / n - mean * mean);
  // Along the box: 2 cm standard deviation (the +-4.5 cm aim limit trims the tails a little).
  EXPECT_NEAR(std, p.noise.grasp_spread_position.x(), 0.15 * p.noise.grasp_spread_position.x());
  EXPECT_LT(std::abs(mean), 4.0 * std / std::sqrt(n));
  EXPECT_LT(std::abs(sz / n), 4.0 * p.noise.grasp_spread_angle.z() / std::sqrt(n));
}

TEST(HumanOperator, TheSeedDeterminesEverything) {
  const HumanParams p;
  const std::vector<double> a = handForces(p, 42, 3000), b = handForces(p, 42, 3000), c = handForces(p, 43, 3000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

/// A quiet person who yields, perceiving forces above `force_threshold`, on the ideal loop with
/// unit coupling from its intended grasp, and a constant cue of `force` N along +x.
struct YieldingPerson {
  static HumanParams params(double force_threshold) {
    HumanParams p = quietHuman();
    p.noise.force_threshold = force_threshold;
    p.yield.enabled = true;
    return p;
  }
  YieldingPerson(double force_threshold, double force)
      : p(params(force_threshold)), op(p, intuitive(), boxProblem(), Coupling{}, kDt, 1) {
    loop.device.coupling = Coupling{};
    loop.T_og = op.initialTarget();
    cue.wrench << force, 0, 0, 0, 0, 0;
  }
  HumanParams p;
  IdealLoop loop;
  HumanOperator op;
  Cue cue;
};

TEST(HumanOperator, YieldsToAPerceivedCueAndIgnoresOneBelowThreshold) {
  // A constant cue along +x after the reach moves the intended grasp along +x when it is above
  // the force threshold (and the target stays admissible), and not at all below it.
  for (const double force : {0.2, 1.0}) {
    YieldingPerson y(0.3, force);
    auto& [p, loop, op, cue] = y;
    for (int k = 0; k < 2000; ++k) loop.step(op, &cue);
    const double moved = op.state().T_og_target.translation().x() - op.initialTarget().translation().x();
    EXPECT_TRUE(checkGrasp(boxProblem(), op.state().T_og_target).admissible());
    if (force < p.noise.force_threshold)
      EXPECT_EQ(moved, 0.0);
    else
      EXPECT_GT(moved, 0.02);  // 2 cm/s per N for ~1.9 s, less the aim limit at 4.5 cm
  }
}

TEST(HumanOperator, ReaimsEveryPhysicsStepByTheYieldOfItsTicks) {
  // A constant 1 N cue along +x, no threshold: the aim moves in steps of 4 ms (the re-aim period),
  // each exactly four ticks of the 2 cm/s yield, so it lags the per-tick integral by less than one
  // period. Pushed on into the aim limit (4.5 cm: 5 cm from the centre less the 5 mm tolerance),
  // it stays pinned there, counts as still, and the person closes.
  YieldingPerson y(0.0, 1.0);
  auto& [p, loop, op, cue] = y;
  const double x0 = op.initialTarget().translation().x(), step = p.yield.rate_translation * 1.0 * 0.004;
  int yield_ticks = 0, reaims = 0;
  double last = 0.0;
  for (int k = 0; k < 400; ++k) {
    loop.step(op, &cue);
    if (op.state().phase != kReach) ++yield_ticks;  // this tick yielded (no reaction delay)
    const double moved = op.state().T_og_target.translation().x() - x0;
    if (moved != last) {
      ++reaims;
      ASSERT_NEAR(moved - last, step, 1e-15) << "tick " << k;
      ASSERT_EQ(yield_ticks % 4, 0) << "tick " << k;
      last = moved;
    }
    ASSERT_LT(yield_ticks * kDt * p.yield.rate_translation - moved, step + 1e-15) << "tick " << k;
  }
  EXPECT_GT(reaims, 80);
  for (int k = 0; k < 6000 && op.state().phase != kClose; ++k) loop.step(op, &cue);
  EXPECT_EQ(op.state().phase, kClose);
  EXPECT_NEAR(op.state().T_og_target.translation().x() - x0, 0.045, 1e-12);
  EXPECT_LT(loop.t, 6.0);
}

/// A trial's context on the box problem, with the noise-modelled person `human`.
OperatorContext boxContext(const HumanParams& human, bool cues_on) {
  OperatorContext c;
  c.intended = intuitive();
  c.admissibility = boxProblem();
  c.coupling = Coupling{1.5, 1.0};
  c.dt = kDt;
  c.seed = 7;
  c.cues_on = cues_on;
  c.options = {&human, 4.0, 0.02};
  return c;
}

/// The hand wrenches of `op` over `ticks` ticks of the ideal loop, from a start off the grasp, with
/// a constant 1 N cue along x (above the person's threshold: a yielding person follows it).
std::vector<double> wrenches(Operator& op, const OperatorContext& c, int ticks) {
  IdealLoop loop;
  loop.device.coupling = c.coupling;
  loop.T_og = perturbGrasp(intuitive(), (Vec6() << 0.03, -0.02, 0.25, 0.05, -0.05, 0.2).finished());
  Cue cue;
  cue.wrench << 1.0, 0, 0, 0, 0, 0;
  std::vector<double> all;
  for (int k = 0; k < ticks; ++k) {
    const Vec6 w = loop.step(op, &cue);
    all.insert(all.end(), w.data(), w.data() + 6);
  }
  return all;
}

TEST(OperatorRegistry, EachEntryBuildsTheOperatorItsNameStandsFor) {
  const HumanParams human;  // noisy, so that the seed and the yielding show
  for (const bool cues_on : {false, true}) {
    SCOPED_TRACE(cues_on ? "cues on" : "cues off");
    const OperatorContext c = boxContext(human, cues_on);
    HumanParams still = human, yielding = human;
    still.yield.enabled = false;
    yielding.yield.enabled = cues_on;
    PassiveFollower passive(4.0, 0.02);
    HumanOperator scripted(still, c.intended, c.admissibility, c.coupling, c.dt, c.seed);
    HumanOperator person(yielding, c.intended, c.admissibility, c.coupling, c.dt, c.seed);
    const std::vector<double> expected_passive = wrenches(passive, c, 3000);
    const std::vector<double> expected_scripted = wrenches(scripted, c, 3000);
    const std::vector<double> expected_human = wrenches(person, c, 3000);
    // The references tell the kinds apart: the human yields to the cue where the scripted does not.
    EXPECT_EQ(cues_on, expected_human != expected_scripted);
    EXPECT_EQ(wrenches(*operatorEntry(OperatorKind::kPassive).make(c), c, 3000), expected_passive);
    EXPECT_EQ(wrenches(*operatorEntry(OperatorKind::kScripted).make(c), c, 3000), expected_scripted);
    EXPECT_EQ(wrenches(*operatorEntry(OperatorKind::kHuman).make(c), c, 3000), expected_human);
    // The person aims where a batch's start_at_intended starts: the context's person, spread and all.
    EXPECT_EQ(makePerson(c, false)->initialTarget().matrix(), scripted.initialTarget().matrix());
  }
}

TEST(OperatorRegistry, EveryEntryBuildsAnOperatorThatRuns) {
  const HumanParams human;
  for (const OperatorEntry& e : kOperators)
    for (const bool cues_on : {false, true}) {
      SCOPED_TRACE(e.name);
      const OperatorContext c = boxContext(human, cues_on);
      const std::unique_ptr<Operator> op = e.make(c);
      ASSERT_TRUE(op);
      const std::vector<double> w = wrenches(*op, c, 500);
      for (double x : w) ASSERT_TRUE(std::isfinite(x));
      EXPECT_GE(op->state().phase, -1);
    }
}

TEST(OperatorRegistry, NamesRoundTripAndEachKindFindsItsEntry) {
  ASSERT_EQ(std::size(kOperatorKindNames), std::size(kOperators));
  for (std::size_t i = 0; i < std::size(kOperators); ++i) {
    const OperatorEntry& e = kOperators[i];
    SCOPED_TRACE(e.name);
    EXPECT_EQ(&operatorEntry(e.kind), &e);
    EXPECT_EQ(static_cast<std::size_t>(e.kind), i);
    const OperatorKind* back = valueIn(kOperatorKindNames, e.name);
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(*back, e.kind);
    EXPECT_STREQ(nameIn(kOperatorKindNames, e.kind), e.name);
    EXPECT_NE(e.make, nullptr);
    for (std::size_t j = 0; j < i; ++j) EXPECT_STRNE(kOperators[j].name, e.name) << "a name twice";
  }
  EXPECT_THROW(operatorEntry(static_cast<OperatorKind>(std::size(kOperators))), std::invalid_argument);
}

}  // namespace
}  // namespace tov
