// The cue laws of core/cue_law on the paper's box, without MuJoCo: the admissible law's direction
// is the projection of -dH/dx onto the tangent cone of the admissible set (against a brute-force
// projection onto the linearised cone, at interior, boundary, corner and outside grasps), it
// vanishes at an admissible KKT point and restores outside; following it ends admissible where the
// raw cue leaves the set; the barrier is zero away from the edges and pushes back before them.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/cue_law.hpp"
#include "core/tov.hpp"
#include "core/units.hpp"

namespace tov {
namespace {

constexpr double kDeg = degToRad(1.0);
constexpr double kL = 0.1;  // m per rad, the law's default length scale

GraspAdmissibility boxProblem() {
  return makeGraspAdmissibility(Vec3(0.20, 0.05, 0.05), makePose(Vec3(0.6, -0.1, 0.025), Mat3::Identity()), 0.0);
}
/// Top-down (R_y(pi)), tilted by `tilt` about the closing axis, TCP at t (object frame).
Pose grasp(const Vec3& t, double tilt = 0.0) { return makePose(t, so3Exp(Vec3(0, kPi, 0)) * so3Exp(Vec3(0, tilt, 0))); }
double scaledNorm(const Vec6& x) { return std::sqrt((x.head<3>() / kL).squaredNorm() + x.tail<3>().squaredNorm()); }

/// Brute force: the projection of d onto the linearised tangent cone {v : n_i . v >= 0} of the
/// active limits (slack within 1e-9; normals n_i by central differences of graspSlacks), in the
/// scaled metric, by enumerating every subset of active limits held as equalities and keeping the
/// nearest point that satisfies all of them.
Vec6 bruteForceProjection(const GraspAdmissibility& p, const Pose& T, const Vec6& d) {
  Vec6 s;
  EXPECT_TRUE(graspSlacks(p, T, &s));
  std::vector<Vec6> normals;
  for (int i = 0; i < 6; ++i) {
    if (std::abs(s[i]) > 1e-9) continue;
    Vec6 n;
    for (int j = 0; j < 6; ++j) {
      Vec6 x = Vec6::Zero();
      x[j] = 1e-7;
      Vec6 sp, sm;
      graspSlacks(p, perturbGrasp(T, x), &sp);
      graspSlacks(p, perturbGrasp(T, -x), &sm);
      n[j] = (sp[i] - sm[i]) / 2e-7;
    }
    normals.push_back(n);
  }
  // Metric W = diag(I / L^2, I): min (v - d)' W (v - d) s.t. N_S v = 0 -> v = d - W^-1 N' (N W^-1 N')^-1 N d.
  Vec6 Winv;
  Winv << kL * kL, kL * kL, kL * kL, 1, 1, 1;
  Vec6 best = d;
  double best_dist = 1e300;
  const int k = static_cast<int>(normals.size());
  for (int mask = 0; mask < (1 << k); ++mask) {
    Eigen::MatrixXd N(0, 6);
    for (int i = 0; i < k; ++i)
      if (mask & (1 << i)) {
        N.conservativeResize(N.rows() + 1, 6);
        N.row(N.rows() - 1) = normals[i].transpose();
      }
    Vec6 v = d;
    if (N.rows() > 0) {
      const Eigen::MatrixXd A = N * Winv.asDiagonal() * N.transpose();
      v = d - Winv.asDiagonal() * N.transpose() * A.ldlt().solve(N * d);
    }
    bool ok = true;
    for (const Vec6& n : normals) ok = ok && n.dot(v) >= -1e-9 * scaledNorm(d);
    const double dist = scaledNorm(v - d);
    if (ok && dist < best_dist) {
      best = v;
      best_dist = dist;
    }
  }
  return best;
}

struct Case {
  const char* name;
  Pose T;
  Vec6 d;
};

/// The tilt limit itself (1.0472 rad, not exactly 60 deg).
const double kTiltLimit = boxProblem().limits.max_approach_tilt;

std::vector<Case> boundaryCases() {
  const Vec6 outward_x = (Vec6() << 5.0, 1.0, -2.0, 0.3, -0.4, 0.2).finished();
  const Vec6 tilt_more = (Vec6() << 1.0, -1.0, 0.5, 0.2, 1.5, -0.3).finished();
  return {
      {"interior", grasp(Vec3(0.01, 0.0, 0.01)), outward_x},
      {"x edge, outward", grasp(Vec3(0.05, 0.0, 0.01)), outward_x},
      {"x edge, inward", grasp(Vec3(0.05, 0.0, 0.01)), -outward_x},
      {"tilt edge", grasp(Vec3(0.0, 0.0, 0.01), kTiltLimit), tilt_more},
      {"tilt edge and x edge", grasp(Vec3(0.05, 0.0, 0.01), kTiltLimit), outward_x + tilt_more},
      {"x and y edges", grasp(Vec3(0.05, 0.01, 0.01)), outward_x},
  };
}

TEST(AdmissibleCueLaw, DirectionIsTheTangentConeProjection) {
  const GraspAdmissibility p = boxProblem();
  for (const Case& c : boundaryCases()) {
    ASSERT_TRUE(checkGrasp(p, c.T).admissible()) << c.name;
    const Vec6 expected = bruteForceProjection(p, c.T, c.d);
    double previous = 1e300;
    for (double step : {1e-2, 1e-3, 1e-4}) {
      const Vec6 v = admissibleDirection(p, c.T, c.d, step, kL);
      const double err = scaledNorm(v - expected) / scaledNorm(c.d);
      EXPECT_LT(err, 20.0 * step + 1e-6) << c.name << " step " << step;
      EXPECT_LE(err, previous + 1e-9) << c.name << ": no closer as the step shrinks";
      previous = err;
    }
    std::printf("[ %s ] |d| %.3f, |d_P| %.3f, error at alpha 1e-3: %.2e\n", c.name, scaledNorm(c.d),
                scaledNorm(admissibleDirection(p, c.T, c.d, 1e-3, kL)),
                scaledNorm(admissibleDirection(p, c.T, c.d, 1e-3, kL) - expected) / scaledNorm(c.d));
  }
  // In the interior the direction is d itself, exactly.
  const Case interior = boundaryCases()[0];  // a copy: the vector is a temporary
  EXPECT_EQ(admissibleDirection(p, interior.T, interior.d, 1e-3, kL), interior.d);
}

TEST(AdmissibleCueLaw, OutsideTheDirectionIsTakenAtTheProjectionAndTheCueRestores) {
  const GraspAdmissibility p = boxProblem();
  const Pose outside = grasp(Vec3(0.06, 0.0, 0.01), 70.0 * kDeg);  // 1 cm past the x edge, 10 deg past the tilt
  ASSERT_FALSE(checkGrasp(p, outside).admissible());
  const Pose back = projectGrasp(p, outside);
  ASSERT_TRUE(checkGrasp(p, back).admissible());
  const Vec6 d = (Vec6() << 5.0, 1.0, -2.0, 0.3, 1.5, 0.2).finished();
  EXPECT_LT(scaledNorm(admissibleDirection(p, outside, d, 1e-4, kL) - bruteForceProjection(p, back, d)),
            1e-2 * scaledNorm(d));
  const Vec6 e = restoringError(p, outside);
  EXPECT_NEAR(e[0], -0.01, 1e-12);
  EXPECT_NEAR(e.tail<3>().norm(), 70.0 * kDeg - kTiltLimit, 1e-12);
  EXPECT_TRUE(checkGrasp(p, perturbGrasp(outside, e)).admissible());
  EXPECT_EQ(restoringError(p, back), Vec6::Zero());

  // The cue with a zero gradient is the restoring wrench alone: k_t e_t (N/m), k_r e_r (N m/rad),
  // rotated into the master frame.
  CueLawParams law;
  law.law = CueLaw::kAdmissible;
  law.margin = 0.0;
  law.margin_angle = 0.0;
  const Mat3 R_mo = so3Exp(Vec3(0, 0, 0.3));
  const Cue cue = lawCue(law, &p, outside, Vec6::Zero(), R_mo, CueGains{}, MasterDeviceParams{});
  EXPECT_LT((cue.raw.head<3>() - law.restoring_translation * (R_mo * e.head<3>())).norm(), 1e-12);
  EXPECT_LT((cue.raw.tail<3>() - law.restoring_rotation * (R_mo * e.tail<3>())).norm(), 1e-12);
  EXPECT_LT(cue.raw.head<3>().dot(R_mo * Vec3::UnitX()), 0.0);  // back towards the set along -x
}

TEST(AdmissibleCueLaw, ZeroAtAnAdmissibleKktPointAndRawInTheInterior) {
  const GraspAdmissibility p = boxProblem();
  CueLawParams law;
  law.law = CueLaw::kAdmissible;
  law.margin = 0.0;
  law.margin_angle = 0.0;
  const CueGains gains;
  const MasterDeviceParams device;
  // On the x edge with H falling outwards (d = -grad along +x): the gradient is normal to the
  // set, a KKT point; the cue is zero.
  const Pose edge = grasp(Vec3(0.05, 0.0, 0.01));
  const Vec6 grad = (Vec6() << -8.0, 0, 0, 0, 0, 0).finished();
  const Cue kkt = lawCue(law, &p, edge, grad, Mat3::Identity(), gains, device);
  EXPECT_LT(kkt.raw.norm(), 1e-12);
  // At the tilt edge with H falling with more tilt: zero too.
  const Pose tilted = grasp(Vec3(0.0, 0.0, 0.01), kTiltLimit);
  Vec6 s;
  ASSERT_TRUE(graspSlacks(p, tilted, &s));
  const Vec6 grad_tilt = (Vec6() << 0, 0, 0, 0, -2.0, 0).finished();  // d = +theta_y: more tilt
  EXPECT_LT(lawCue(law, &p, tilted, grad_tilt, Mat3::Identity(), gains, device).raw.norm(), 1e-9);
  // In the interior: the raw cue exactly.
  const Pose inside = grasp(Vec3(0.01, 0.0, 0.01));
  const Vec6 g = (Vec6() << 1.0, -2.0, 3.0, 0.1, 0.2, -0.3).finished();
  const Mat3 R_mo = so3Exp(Vec3(0.1, 0.2, 0.3));
  EXPECT_LT((lawCue(law, &p, inside, g, R_mo, gains, device).raw - tovCue(g, R_mo, gains, device).raw).norm(), 1e-15);
  // The raw law is tovCue whatever the grasp.
  CueLawParams raw;
  EXPECT_EQ(lawCue(raw, &p, edge, g, R_mo, gains, device).raw, tovCue(g, R_mo, gains, device).raw);
  EXPECT_STREQ(cueLawName(CueLaw::kAdmissible), "admissible");
}

/// Follows a cue law's direction (as displacement per unit time, d = cue / gains) on
/// H = c/2 |t - t*|^2 whose minimum t* lies 5 cm outside the x edge.
Pose follow(const CueLawParams& law, const GraspAdmissibility& p, Pose T, int steps) {
  const Vec3 t_star(0.10, 0.0, 0.01);
  const double c = 100.0, h = 1e-3;
  CueGains unit_gains;
  unit_gains.translation = unit_gains.rotation = 1.0;
  MasterDeviceParams device;
  device.max_force = device.max_torque = 1e9;
  for (int k = 0; k < steps; ++k) {
    Vec6 grad = Vec6::Zero();
    grad.head<3>() = c * (T.translation() - t_star);
    const Cue cue = lawCue(law, &p, T, grad, Mat3::Identity(), unit_gains, device);
    Vec6 x = h * cue.raw;
    x.head<3>() *= kL * kL;  // the scaled metric (m per rad)^2
    T = perturbGrasp(T, x);
  }
  return T;
}

TEST(AdmissibleCueLaw, FollowingItEndsAtAnAdmissibleOptimumWhereTheRawCueLeavesTheSet) {
  const GraspAdmissibility p = boxProblem();
  CueLawParams adm;
  adm.law = CueLaw::kAdmissible;
  adm.restoring_translation = 2000.0;  // with the step above: e shrinks by 2 % a step
  CueLawParams raw;
  for (const Pose& start : {grasp(Vec3(0.0, 0.0, 0.01)), grasp(Vec3(0.07, 0.005, 0.01), 5 * kDeg)}) {
    const Pose end_adm = follow(adm, p, start, 3000);
    const Pose end_raw = follow(raw, p, start, 10000);
    EXPECT_TRUE(checkGrasp(p, end_adm).admissible()) << graspFaultName(checkGrasp(p, end_adm).fault);
    EXPECT_NEAR(end_adm.translation().x(), 0.05 - adm.margin, 1e-6);  // the (inner) edge: the KKT point
    EXPECT_NEAR(end_raw.translation().x(), 0.10, 1e-3);               // the unconstrained minimum
    EXPECT_FALSE(checkGrasp(p, end_raw).admissible());
  }
}

TEST(BarrierCueLaw, ZeroAwayFromTheEdgesAndPushingBackBeforeThem) {
  const GraspAdmissibility p = boxProblem();
  CueLawParams law;
  law.law = CueLaw::kBarrier;
  law.barrier_band = 0.009;  // the y, z and table slacks at the grasps below are 1 cm: beyond the band
  double phi = 0.0;
  Vec6 g;
  // Deep inside (every slack beyond its band): no barrier, the raw cue.
  const Pose inside = grasp(Vec3(0.0, 0.0, 0.01));
  ASSERT_TRUE(barrierGradient(p, inside, law, &phi, &g));
  EXPECT_EQ(phi, 0.0);
  EXPECT_EQ(g, Vec6::Zero());
  const Vec6 grad = (Vec6() << 1.0, -2.0, 3.0, 0.1, 0.2, -0.3).finished();
  EXPECT_EQ(lawCue(law, &p, inside, grad, Mat3::Identity(), CueGains{}, MasterDeviceParams{}).raw,
            tovCue(grad, Mat3::Identity(), CueGains{}, MasterDeviceParams{}).raw);
  // Nearing the x edge: the barrier's gradient points outwards (its cue inwards), as
  // mu (band / s - 1) / band, growing as the slack s shrinks.
  double previous = 0.0;
  for (double s : {0.008, 0.004, 0.002, 0.001}) {
    ASSERT_TRUE(barrierGradient(p, grasp(Vec3(0.05 - s, 0.0, 0.01)), law, &phi, &g));
    const double expected = law.barrier_weight * (law.barrier_band / s - 1.0) / law.barrier_band;
    EXPECT_NEAR(g[0], expected, 1e-6 * expected) << "slack " << s;
    EXPECT_LT(g.tail<5>().norm(), 1e-6 * expected);
    EXPECT_GT(g[0], previous);
    EXPECT_GT(phi, 0.0);
    previous = g[0];
  }
  // Outside the set the barrier's slope is held (finite) and still points back.
  ASSERT_TRUE(barrierGradient(p, grasp(Vec3(0.06, 0.0, 0.01)), law, &phi, &g));
  EXPECT_TRUE(std::isfinite(g[0]));
  EXPECT_GT(g[0], 0.0);
  // Following raw + barrier on H falling outwards ends strictly inside, where the barrier balances
  // the gradient: mu (1 / s - 1 / band) = |dH/dx| (here c (t* - t) ~ 5.5 / m, s ~ 4.6 mm).
  const Pose end = follow(law, p, grasp(Vec3(0.0, 0.0, 0.01)), 4000);
  ASSERT_TRUE(checkGrasp(p, end).admissible());
  const double s = 0.05 - end.translation().x();
  const double pull = 100.0 * (0.10 - end.translation().x());
  EXPECT_NEAR(law.barrier_weight * (1.0 / s - 1.0 / law.barrier_band), pull, 1e-3 * pull);
  std::printf("[ barrier ] settles %.2f mm inside the x edge\n", 1e3 * s);
}

}  // namespace
}  // namespace tov
