// The force manipulability cost (sim/force_cost.hpp): its exact gradient against central
// differences on exp2_T1-T3, its integrand against MuJoCo's own Jacobian and kinematics, and its
// invariance to the object's mass where the wrench is the load's weight alone.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "config/execution_setup.hpp"
#include "config/scenario.hpp"
#include "mujoco_test.hpp"
#include "sim/chain_from_mjcf.hpp"
#include "sim/force_cost.hpp"

namespace tov {
namespace {

class ForceCostTest : public test::MujocoTest {
 protected:
  static ExecutionSetup setup(const char* name) {
    return makeExecutionSetup(loadScenario(test::sourcePath(std::string("scenarios/") + name)));
  }
  static GraspCostContext context(const ExecutionSetup& ex) {
    return graspCostContext(ex.tov, *ex.path, ex.tov.model, ex.scene.model.get(), ex.scenario().effort);
  }
  /// Central differences of F, each side warm-seeded from `base` (so it stays on its branch).
  static bool centralDifferences(const ForceCost& cost, const ForceCostData& base, ForceCostData& scratch,
                                 const Pose& T_og, const VecQ& q_start, double step, Vec6& g) {
    for (int k = 0; k < 6; ++k) {
      double F[2];
      for (int side = 0; side < 2; ++side) {
        Vec6 x = Vec6::Zero();
        x[k] = side == 0 ? step : -step;
        scratch.tov.q = base.tov.q;
        scratch.tov.prev_evaluated = base.tov.evaluated;
        scratch.tov.prev_feasible = base.tov.feasible;
        cost.evaluate(scratch, perturbGrasp(T_og, x), q_start, CostOrder::kValue, Seeding::kWarm);
        if (!scratch.feasible) return false;
        F[side] = scratch.value;
      }
      g[k] = (F[0] - F[1]) / (2.0 * step);
    }
    return true;
  }
};

// 20 random feasible grasps per path around the intuitive one (up to 4 cm and 0.2-0.35 rad off),
// step 1e-6 m / rad. The exp2 paths' wrench is the weight alone (see DependsOnTheWrenchDirectionOnly);
// the last case gives T2's box tilted principal axes and a thousandfold inertia, so that a
// gyroscopic torque tau_c enters w_g too.
TEST_F(ForceCostTest, ExactGradientMatchesCentralDifferencesOnT1ToT3) {
  constexpr double kStep = 1e-6, kRelTol = 1e-5;
  const Vec6 spread = (Vec6() << 0.04, 0.02, 0.04, 0.2, 0.2, 0.35).finished();
  struct Case {
    const char* name;
    bool tilted;
  };
  for (const Case& cs : {Case{"exp2_T1.yaml", false}, Case{"exp2_T2.yaml", false}, Case{"exp2_T3.yaml", false},
                         Case{"exp2_T2.yaml", true}}) {
    const std::string name = std::string(cs.name) + (cs.tilted ? " (tilted inertia x1000)" : "");
    const ExecutionSetup ex = setup(cs.name);
    GraspCostContext c = context(ex);
    if (cs.tilted) {
      c.object->inertia *= 1e3;
      c.object->R_principal = so3Exp(Vec3(0.5, 0.0, 0.3)) * c.object->R_principal;
    }
    const std::unique_ptr<GraspCost> cost = makeForceCost(c);
    const auto& force = static_cast<const ForceCost&>(*cost);
    const std::unique_ptr<GraspCostData> base = cost->makeData(), scratch = cost->makeData();
    auto& b = static_cast<ForceCostData&>(*base);
    auto& s = static_cast<ForceCostData&>(*scratch);
    const Pose centre = poseFromArray(ex.scenario().grasp);
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0, tried = 0;
    double worst = 0.0;
    while (checked < 20 && tried < 400) {
      ++tried;
      Vec6 x;
      for (int k = 0; k < 6; ++k) x[k] = spread[k] * u(rng);
      const Pose T_og = perturbGrasp(centre, x);
      cost->evaluate(b, T_og, ex.tov.seed_q, CostOrder::kGradient);
      if (!b.feasible) continue;
      ASSERT_TRUE(b.grad_valid);
      Vec6 fd;
      if (!centralDifferences(force, b, s, T_og, ex.tov.seed_q, kStep, fd)) continue;
      const double rel = (b.grad - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
      worst = std::max(worst, rel);
      EXPECT_LT(rel, kRelTol) << name << " grasp " << checked << "\nexact " << b.grad.transpose() << "\nfd    "
                              << fd.transpose();
      if (checked == 0)
        std::printf("%s: F = %.6g, dF/dx = [%.5g %.5g %.5g | %.5g %.5g %.5g]\n", name.c_str(), b.value, b.grad[0],
                    b.grad[1], b.grad[2], b.grad[3], b.grad[4], b.grad[5]);
      ++checked;
    }
    EXPECT_EQ(checked, 20) << name << ": too few feasible grasps among " << tried;
    std::printf("%s: worst relative error |g - g_fd|_inf / |g_fd|_inf over %d grasps (%d tried): %.3g\n", name.c_str(),
                checked, tried, worst);
  }
}

// The integrand at a sample from MuJoCo alone: the TCP's pose and its Jacobian by mj_kinematics
// and mj_jacSite at the cost's q(s_i), the load's wrench in the world (T1 is a uniform
// translation: f = -m g, moment (p_com - p_tcp) x f about the TCP), both turned into the TCP frame.
TEST_F(ForceCostTest, IntegrandMatchesMujocosJacobianAndKinematics) {
  const ExecutionSetup ex = setup("exp2_T1.yaml");
  const GraspCostContext c = context(ex);
  const std::unique_ptr<GraspCost> cost = makeForceCost(c);
  const std::unique_ptr<GraspCostData> data = cost->makeData();
  auto& f = static_cast<ForceCostData&>(*data);
  const Pose T_og =
      perturbGrasp(poseFromArray(ex.scenario().grasp), (Vec6() << 0.03, -0.01, 0.02, 0.1, -0.15, 0.3).finished());
  cost->evaluate(f, T_og, ex.tov.seed_q, CostOrder::kValue);
  ASSERT_TRUE(f.feasible);
  const mjModel* m = ex.tov.mj_model.get();
  MjDataPtr d = makeData(m);
  const std::vector<int> adr = chainQposAddresses(m, ex.tov.chain);
  const int site = mj_name2id(m, mjOBJ_SITE, ex.scenario().robot.tcp_site.c_str());
  ASSERT_GE(site, 0);
  const Vec3 g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  double worst = 0.0;
  for (int i : {0, 37, static_cast<int>(ex.tov.model.s.size()) - 1}) {
    for (int j = 0; j < ex.tov.chain.dof(); ++j) d->qpos[adr[j]] = f.tov.q[i][j];
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_jacSite(m, d.get(), jacp.data(), jacr.data(), site);
    const Vec3 p_tcp = Eigen::Map<const Vec3>(d->site_xpos + 3 * site);
    const Mat3 R_tcp = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
    Mat6 J;
    for (int j = 0; j < ex.tov.chain.dof(); ++j) {
      const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, ex.tov.chain.joints[j].name.c_str())];
      J.col(j).head<3>() = R_tcp.transpose() * Vec3(jacp[dof], jacp[m->nv + dof], jacp[2 * m->nv + dof]);
      J.col(j).tail<3>() = R_tcp.transpose() * Vec3(jacr[dof], jacr[m->nv + dof], jacr[2 * m->nv + dof]);
    }
    const Pose& T_ro = ex.tov.model.path[i].T_ro;
    const Vec3 p_com = T_ro * c.object->com;
    const Vec3 force = -c.object->mass * g;
    Vec6 w;
    w.head<3>() = R_tcp.transpose() * force;
    w.tail<3>() = R_tcp.transpose() * (p_com - p_tcp).cross(force);
    const double h = (J.transpose() * w.normalized()).squaredNorm();
    // The force ellipsoid's radius along d from an SVD of J^T: |J^T d| = |Sigma V^T d|.
    Eigen::JacobiSVD<Mat6> svd(J.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const double h_svd = (svd.singularValues().asDiagonal() * svd.matrixV().transpose() * w.normalized()).squaredNorm();
    EXPECT_NEAR(f.h[i], h, 1e-9 * h) << "sample " << i;
    EXPECT_NEAR(h_svd, h, 1e-12 * h);
    EXPECT_TRUE(test::matricesNear(f.wrench_g[i], w, 1e-9 * w.norm())) << f.wrench_g[i].transpose() << "\n"
                                                                       << w.transpose();
    worst = std::max(worst, std::abs(f.h[i] - h) / h);
    std::printf("sample %d: h_f = %.12g, from MuJoCo %.12g (force radius %.6g)\n", i, f.h[i], h, 1.0 / std::sqrt(h));
  }
  std::printf("h_f against MuJoCo's Jacobian: worst relative difference %.3g\n", worst);
  expectNoDataWarnings(d.get());
}

// On the exp2 paths the box's centre moves uniformly along a line and the box turns uniformly about
// one of its principal axes (T2: y, T3: z), so the wrench is the load's weight alone: proportional
// to the mass, its direction d free of it, and F changes with neither the mass nor the inertia.
// With the principal axes tilted off the rotation axis, T2's gyroscopic torque omega x I omega
// enters (here with the inertia raised a thousandfold to make it felt): F then changes with the
// inertia, but not when mass and inertia scale together (the wrench scales, its direction does not).
TEST_F(ForceCostTest, DependsOnTheWrenchDirectionOnly) {
  for (const char* name : {"exp2_T1.yaml", "exp2_T2.yaml", "exp2_T3.yaml"}) {
    const ExecutionSetup ex = setup(name);
    const GraspCostContext c = context(ex);
    const Pose T_og = poseFromArray(ex.scenario().grasp);
    auto valueWith = [&](double mass_scale, double inertia_scale, bool tilted) {
      GraspCostContext k = c;
      k.object->mass *= mass_scale;
      k.object->inertia *= inertia_scale;
      if (tilted) k.object->R_principal = so3Exp(Vec3(0.5, 0.0, 0.3)) * k.object->R_principal;
      const std::unique_ptr<GraspCost> cost = makeForceCost(k);
      const std::unique_ptr<GraspCostData> data = cost->makeData();
      cost->evaluate(*data, T_og, ex.tov.seed_q, CostOrder::kGradient);
      EXPECT_TRUE(data->feasible && data->grad_valid) << name;
      return std::make_pair(data->value, data->grad);
    };
    const auto [F, g] = valueWith(1.0, 1.0, false);
    const auto [Fm, gm] = valueWith(5.0, 1.0, false);
    const auto [Fi, gi] = valueWith(1.0, 1e3, true);
    EXPECT_NEAR(Fm, F, 1e-12 * F) << name;
    EXPECT_TRUE(test::matricesNear(gm, g, 1e-10 * g.norm())) << name;
    std::printf("%s: F = %.12g; mass x5: %.12g; inertia x1000, axes tilted: %.12g\n", name, F, Fm, Fi);
    if (std::string(name) != "exp2_T2.yaml") continue;
    EXPECT_GT(std::abs(Fi - F), 1e-6 * F) << "the gyroscopic torque should count on T2 with tilted axes";
    const auto [Fs, gs] = valueWith(3.0, 3e3, true);
    EXPECT_NEAR(Fs, Fi, 1e-12 * Fi);
    EXPECT_TRUE(test::matricesNear(gs, gi, 1e-10 * gi.norm()));
    std::printf("%s: inertia x1000, axes tilted, mass and inertia x3 more: %.12g\n", name, Fs);
  }
}

TEST_F(ForceCostTest, RefusesAContextWithoutTheObjectOrARedundantArm) {
  const ExecutionSetup ex = setup("exp2_T1.yaml");
  GraspCostContext c = context(ex);
  c.object.reset();
  EXPECT_THROW(makeForceCost(c), std::invalid_argument);
  const ExecutionSetup panda = setup("panda_exp2_T1.yaml");
  EXPECT_THROW(makeForceCost(context(panda)), std::invalid_argument);
}

}  // namespace
}  // namespace tov
