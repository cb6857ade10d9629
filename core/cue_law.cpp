#include "core/cue_law.hpp"

#include <algorithm>
#include <cmath>

#include "core/tov.hpp"

namespace tov {

namespace {

double scaledNorm(const Vec6& x, double length_scale) {
  return std::sqrt((x.head<3>() / length_scale).squaredNorm() + x.tail<3>().squaredNorm());
}

/// b'(r) of the barrier b(r) = -log r - 1 + r (r < 1), 0 for r >= 1, held at r_min below it.
double barrierSlope(double r, double r_min) {
  if (r >= 1.0) return 0.0;
  return 1.0 - 1.0 / std::max(r, r_min);
}

double barrierValue(double r, double r_min) {
  if (r >= 1.0) return 0.0;
  if (r >= r_min) return -std::log(r) - 1.0 + r;
  return -std::log(r_min) - 1.0 + r_min + barrierSlope(r_min, r_min) * (r - r_min);
}

}  // namespace

const char* cueLawName(CueLaw law) { return nameIn(kCueLawNames, law); }

Vec6 graspDelta(const Pose& A, const Pose& B) {
  Vec6 x;
  x.head<3>() = B.translation() - A.translation();
  x.tail<3>() = so3Log(B.linear() * A.linear().transpose());
  return x;
}

GraspAdmissibility innerAdmissibility(const GraspAdmissibility& problem, const CueLawParams& params) {
  GraspAdmissibility p = problem;
  AdmissibilityLimits& l = p.limits;
  l.clearance += params.margin;
  l.contact_margin += params.margin;
  l.max_centre_offset = std::max(0.0, l.max_centre_offset - params.margin);
  l.closing_axis_tolerance = std::max(0.0, l.closing_axis_tolerance - params.margin_angle);
  l.max_approach_tilt = std::max(0.0, l.max_approach_tilt - params.margin_angle);
  return p;
}

Vec6 admissibleDirection(const GraspAdmissibility& problem, const Pose& T_og, const Vec6& d, double step,
                         double length_scale) {
  const double n = scaledNorm(d, length_scale);
  if (!(n > 0.0)) return Vec6::Zero();
  Pose T = T_og;
  if (!checkGrasp(problem, T).admissible()) {
    T = projectGrasp(problem, T);
    if (!checkGrasp(problem, T).admissible()) return d;  // no admissible grasp near: the raw direction
  }
  const double alpha = step / n;
  const Pose T_try = perturbGrasp(T, alpha * d);
  if (checkGrasp(problem, T_try).admissible()) return d;
  return graspDelta(T, projectGrasp(problem, T_try)) / alpha;
}

Vec6 restoringError(const GraspAdmissibility& problem, const Pose& T_og) {
  if (checkGrasp(problem, T_og).admissible()) return Vec6::Zero();
  return graspDelta(T_og, projectGrasp(problem, T_og));
}

bool barrierGradient(const GraspAdmissibility& problem, const Pose& T_og, const CueLawParams& params, double* phi,
                     Vec6* grad) {
  *phi = 0.0;
  grad->setZero();
  Vec6 s;
  if (!graspSlacks(problem, T_og, &s)) return false;
  const double band[6] = {params.barrier_band,       params.barrier_band,       params.barrier_band,
                          params.barrier_band_angle, params.barrier_band_angle, params.barrier_band};
  const double mu = params.barrier_weight, r_min = params.barrier_min_ratio;
  Vec6 slope;  // dphi/ds_i
  bool any = false;
  for (int i = 0; i < 6; ++i) {
    const double r = s[i] / band[i];
    *phi += mu * barrierValue(r, r_min);
    slope[i] = mu * barrierSlope(r, r_min) / band[i];
    any = any || slope[i] != 0.0;
  }
  if (!any) return true;
  constexpr double kH = 1e-6;  // m, rad
  for (int j = 0; j < 6; ++j) {
    Vec6 x = Vec6::Zero();
    x[j] = kH;
    Vec6 sp, sm;
    if (!graspSlacks(problem, perturbGrasp(T_og, x), &sp) || !graspSlacks(problem, perturbGrasp(T_og, -x), &sm))
      continue;
    (*grad)[j] = slope.dot(sp - sm) / (2.0 * kH);
  }
  return true;
}

Cue lawCue(const CueLawParams& params, const GraspAdmissibility* problem, const Pose& T_og, const Vec6& grad_o,
           const Mat3& R_mo, const CueGains& gains, const MasterDeviceParams& device) {
  if (params.law == CueLaw::kRaw || !problem) return tovCue(grad_o, R_mo, gains, device);
  if (params.law == CueLaw::kBarrier) {
    double phi = 0.0;
    Vec6 g_barrier;
    barrierGradient(*problem, T_og, params, &phi, &g_barrier);
    return tovCue(grad_o + g_barrier, R_mo, gains, device);
  }
  const GraspAdmissibility inner = innerAdmissibility(*problem, params);
  const Vec6 d = admissibleDirection(inner, T_og, -grad_o, params.step, params.length_scale);
  const Vec6 e = restoringError(inner, T_og);
  Vec6 raw;
  raw.head<3>() = R_mo * (gains.translation * d.head<3>() + params.restoring_translation * e.head<3>());
  raw.tail<3>() = R_mo * (gains.rotation * d.tail<3>() + params.restoring_rotation * e.tail<3>());
  return saturateCue(raw, device);
}

}  // namespace tov
