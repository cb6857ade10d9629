#include "core/grasp_admissibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tov {

namespace {

/// The graspable box axis nearest the closing axis (or -1), and |cos| of the angle to it.
int nearestGraspableAxis(const GraspAdmissibility& p, const Vec3& closing_o, double* cosine) {
  int best = -1;
  double best_cos = -1.0;
  for (int a = 0; a < 3; ++a) {
    if (p.size[a] + 2.0 * p.limits.clearance > p.gripper.max_opening) continue;
    // The closing axis is perpendicular to the approach, so it cannot be steeper than the largest
    // approach tilt (plus the closing-axis tolerance): a vertical pair needs a sideways approach.
    const double steepest = std::min(p.limits.max_approach_tilt + p.limits.closing_axis_tolerance, 1.5707963267948966);
    if (std::abs(p.up_o[a]) > std::sin(steepest) + 1e-12) continue;
    const double c = std::abs(closing_o[a]);
    if (c > best_cos) {
      best = a;
      best_cos = c;
    }
  }
  if (cosine) *cosine = best_cos;
  return best;
}

double angleBetween(double cosine) { return std::acos(std::clamp(cosine, -1.0, 1.0)); }

/// Lowest height above the table of the open gripper's fingertip corners.
double lowestFingertip(const GraspAdmissibility& p, const Pose& T_og) {
  const ParallelGripper& g = p.gripper;
  const Mat3& R = T_og.linear();
  double lowest = std::numeric_limits<double>::infinity();
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double outer : {0.0, g.finger_thickness}) {
        const Vec3 corner_g(sx * g.finger_half_width, sy * (0.5 * g.max_opening + outer), g.tip_extension);
        lowest = std::min(lowest, p.table_offset + p.up_o.dot(T_og.translation() + R * corner_g));
      }
  return lowest;
}

/// Half-range of the TCP along each box axis, given the face axis.
Vec3 tcpHalfRange(const GraspAdmissibility& p, int face_axis) {
  Vec3 r;
  for (int b = 0; b < 3; ++b)
    r[b] = b == face_axis ? 0.5 * (p.gripper.max_opening - p.size[b]) - p.limits.clearance
                          : std::min(0.5 * p.size[b] - p.limits.contact_margin, p.limits.max_centre_offset);
  return r.cwiseMax(0.0);
}

/// Rotates R (left-multiplied, object frame) so that its column `col` comes within `max_angle` of
/// the unit vector `target`, about the axis perpendicular to both: the smallest such rotation.
void rotateIntoCone(Mat3& R, int col, const Vec3& target, double max_angle) {
  const Vec3 c = R.col(col);
  const double angle = angleBetween(c.dot(target));
  if (angle <= max_angle) return;
  Vec3 axis = c.cross(target);
  if (axis.norm() < 1e-12) axis = c.unitOrthogonal();  // opposite: any perpendicular axis
  R = so3Exp(axis.normalized() * (angle - max_angle)) * R;
}

}  // namespace

GraspAdmissibility makeGraspAdmissibility(const Vec3& size, const Pose& T_ro, double table_z,
                                          const ParallelGripper& gripper, const AdmissibilityLimits& limits) {
  GraspAdmissibility p;
  p.size = size;
  p.gripper = gripper;
  p.limits = limits;
  p.up_o = T_ro.linear().transpose() * Vec3::UnitZ();
  p.table_offset = T_ro.translation().z() - table_z;
  return p;
}

const char* graspFaultName(GraspFault fault) { return nameIn(kGraspFaultNames, fault); }

GraspCheck checkGrasp(const GraspAdmissibility& p, const Pose& T_og) {
  GraspCheck check;
  check.fault = GraspFault::kNone;
  const Mat3& R = T_og.linear();
  double cosine = 0.0;
  const int a = nearestGraspableAxis(p, R.col(1), &cosine);
  check.table_height = lowestFingertip(p, T_og);
  constexpr double kEps = 1e-9;  // projected grasps sit on the boundaries
  if (a < 0 || angleBetween(cosine) > p.limits.closing_axis_tolerance + kEps) {
    check.fault = GraspFault::kNoGraspableFaces;
    return check;
  }
  check.face_axis = a;
  const Vec3 range = tcpHalfRange(p, a);
  const Vec3 t = T_og.translation();
  if (std::abs(t[a]) > range[a] + kEps) {
    check.fault = GraspFault::kOpening;
  } else if ((t.cwiseAbs() - range).maxCoeff() > kEps) {
    check.fault = GraspFault::kOutsideExtent;
  } else if (angleBetween(R.col(2).dot(-p.up_o)) > p.limits.max_approach_tilt + kEps) {
    check.fault = GraspFault::kApproachTilt;
  } else if (check.table_height < p.limits.clearance - kEps) {
    check.fault = GraspFault::kTableCollision;
  }
  return check;
}

bool graspSlacks(const GraspAdmissibility& p, const Pose& T_og, Vec6* slacks) {
  const Mat3& R = T_og.linear();
  double cosine = 0.0;
  const int a = nearestGraspableAxis(p, R.col(1), &cosine);
  if (a < 0) return false;
  const Vec3 range = tcpHalfRange(p, a);
  Vec6& s = *slacks;
  s.head<3>() = range - T_og.translation().cwiseAbs();
  s[3] = p.limits.closing_axis_tolerance - angleBetween(cosine);
  s[4] = p.limits.max_approach_tilt - angleBetween(R.col(2).dot(-p.up_o));
  s[5] = lowestFingertip(p, T_og) - p.limits.clearance;
  return true;
}

Pose projectGrasp(const GraspAdmissibility& p, const Pose& T_og) {
  if (checkGrasp(p, T_og).admissible()) return T_og;
  double cosine = 0.0;
  const int a = nearestGraspableAxis(p, T_og.linear().col(1), &cosine);
  if (a < 0) return T_og;
  const Vec3 down = -p.up_o;

  // Orientation: alternate the two cone projections (closing axis, approach), each the smallest
  // rotation into its cone; a top-down grasp lies in both, and in practice a few rounds reach
  // both (the result is checked below, with a fallback).
  Mat3 R = T_og.linear();
  const Vec3 face = Vec3::Unit(a) * (R.col(1)[a] >= 0.0 ? 1.0 : -1.0);
  for (int it = 0; it < 20; ++it) {
    rotateIntoCone(R, 1, face, p.limits.closing_axis_tolerance);
    rotateIntoCone(R, 2, down, p.limits.max_approach_tilt);
    if (angleBetween(R.col(1).dot(face)) <= p.limits.closing_axis_tolerance + 1e-10) break;
  }
  // Orthonormalise against rounding.
  const Eigen::Quaterniond q(R);
  R = q.normalized().toRotationMatrix();

  const Vec3 range = tcpHalfRange(p, a);
  Pose out = makePose(T_og.translation().cwiseMax(-range).cwiseMin(range), R);
  // Off the table: raise the TCP within its range; if that is not enough, tilt towards straight
  // down (about the axis that brings z_g down) by the least fraction that clears the table.
  auto raise = [&](Pose& T) {
    const double lowest = lowestFingertip(p, T);
    if (lowest >= p.limits.clearance) return true;
    const Vec3 t = T.translation() + (p.limits.clearance - lowest) * p.up_o;
    T.translation() = t.cwiseMax(-range).cwiseMin(range);
    return lowestFingertip(p, T) >= p.limits.clearance - 1e-12;
  };
  if (!raise(out)) {
    const Vec3 z = out.linear().col(2);
    const Vec3 axis = z.cross(down);
    const double tilt = angleBetween(z.dot(down));
    if (axis.norm() > 1e-12 && tilt > 1e-9) {
      const Vec3 u = axis.normalized();
      const Pose tilted = out;
      double lo = 0.0, hi = 1.0;  // fraction of the tilt removed: lo fails, hi (straight down) is tried
      Pose best = tilted;
      best.linear() = so3Exp(u * tilt) * tilted.linear();
      if (raise(best)) {
        for (int it = 0; it < 40; ++it) {
          const double mid = 0.5 * (lo + hi);
          Pose trial = tilted;
          trial.linear() = so3Exp(u * (mid * tilt)) * tilted.linear();
          if (raise(trial)) {
            hi = mid;
            best = trial;
          } else {
            lo = mid;
          }
        }
      }
      out = best;
    }
  }
  if (checkGrasp(p, out).admissible()) return out;
  // Fallback: straight down, fingers across the face pair, the TCP as high as its range allows.
  const Vec3 approach = down - down.dot(face) * face;
  if (approach.norm() < 1e-9) return out;  // a vertical face pair: no top-down grasp exists
  Mat3 R_down;
  R_down.col(1) = face;
  R_down.col(2) = approach.normalized();
  R_down.col(0) = R_down.col(1).cross(R_down.col(2));
  const Vec3 t = out.translation() + 2.0 * range.cwiseProduct(p.up_o);  // up, to the top of its range
  return makePose(t.cwiseMax(-range).cwiseMin(range), R_down);
}

}  // namespace tov
