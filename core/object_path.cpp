#include "core/object_path.hpp"

#include <algorithm>
#include <stdexcept>

namespace tov {

namespace {

constexpr double kMinMotion = 1e-12;

/// Pose and object-frame twist (per unit of the local parameter) of a uniform screw from T0.
PathSample screwSample(const Pose& T0, const Vec3& translation, const Vec3& rotation, double u, double du_ds) {
  PathSample out;
  const Mat3 R = so3Exp(u * rotation) * T0.linear();
  out.T_ro = makePose(T0.translation() + u * translation, R);
  out.V_o.head<3>() = du_ds * (R.transpose() * translation);
  out.V_o.tail<3>() = du_ds * (R.transpose() * rotation);
  return out;
}

}  // namespace

ScrewPath::ScrewPath(const Pose& T_ro_start, const Vec3& translation, const Vec3& axis, double angle)
    : T_ro_start_(T_ro_start), translation_(translation) {
  if (!(axis.norm() > 1e-9) && angle != 0.0) throw std::invalid_argument("rotation axis is zero");
  rotation_ = angle == 0.0 ? Vec3::Zero() : Vec3(axis.normalized() * angle);
  if (translation_.norm() < kMinMotion && rotation_.norm() < kMinMotion)
    throw std::invalid_argument("path does not move (zero translation and rotation)");
}

PathSample ScrewPath::sample(double s) const {
  return screwSample(T_ro_start_, translation_, rotation_, std::clamp(s, 0.0, 1.0), 1.0);
}

ArcPath::ArcPath(const Pose& T_ro_start, const Vec3& centre, const Vec3& axis, double angle)
    : T_ro_start_(T_ro_start), centre_(centre) {
  if (!(axis.norm() > 1e-9)) throw std::invalid_argument("arc axis is zero");
  rotation_ = axis.normalized() * angle;
  const Vec3 r = T_ro_start.translation() - centre;
  if (rotation_.cross(r).norm() < kMinMotion) throw std::invalid_argument("arc does not move the object");
}

PathSample ArcPath::sample(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  PathSample out;
  const Vec3 r = so3Exp(s * rotation_) * (T_ro_start_.translation() - centre_);
  out.T_ro = makePose(centre_ + r, T_ro_start_.linear());
  out.V_o.head<3>() = T_ro_start_.linear().transpose() * rotation_.cross(r);
  out.V_o.tail<3>().setZero();
  return out;
}

PiecewisePath::PiecewisePath(std::vector<Pose> waypoints, std::vector<double> knots)
    : waypoints_(std::move(waypoints)), knots_(std::move(knots)) {
  const size_t n = waypoints_.size();
  if (n < 2) throw std::invalid_argument("a piecewise path needs at least two waypoints");
  if (knots_.empty()) {
    for (size_t i = 0; i < n; ++i) knots_.push_back(static_cast<double>(i) / (n - 1));
  }
  if (knots_.size() != n) throw std::invalid_argument("need one knot per waypoint");
  if (knots_.front() != 0.0 || knots_.back() != 1.0) throw std::invalid_argument("knots must start at 0 and end at 1");
  for (size_t i = 0; i + 1 < n; ++i) {
    if (!(knots_[i + 1] > knots_[i])) throw std::invalid_argument("knots must increase strictly");
    const Vec3 rotation = so3Log(waypoints_[i + 1].linear() * waypoints_[i].linear().transpose());
    const Vec3 translation = waypoints_[i + 1].translation() - waypoints_[i].translation();
    if (translation.norm() < kMinMotion && rotation.norm() < kMinMotion)
      throw std::invalid_argument("segment " + std::to_string(i) + " does not move");
    rotations_.push_back(rotation);
  }
}

PathSample PiecewisePath::sample(double s) const {
  s = std::clamp(s, 0.0, 1.0);
  const size_t segments = waypoints_.size() - 1;
  size_t k = std::upper_bound(knots_.begin(), knots_.end(), s) - knots_.begin();
  k = std::min(std::max<size_t>(k, 1), segments) - 1;
  const double length = knots_[k + 1] - knots_[k];
  const Vec3 translation = waypoints_[k + 1].translation() - waypoints_[k].translation();
  return screwSample(waypoints_[k], translation, rotations_[k], (s - knots_[k]) / length, 1.0 / length);
}

}  // namespace tov
