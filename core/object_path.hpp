// Object paths T_ro(s), s in [0, 1], with their exact twist per unit s (no finite differences).
//
// docs/design.md section 2: the object twist is V_o(s) = (v_o, w_o) in the object frame, with
// v_o = R_ro^T dp_ro/ds and [w_o]x = R_ro^T dR_ro/ds.
#pragma once

#include <memory>
#include <vector>

#include "core/se3.hpp"

namespace tov {

/// One point of an object path.
struct PathSample {
  /// Object pose in the robot base (world) frame.
  Pose T_ro = Pose::Identity();
  /// Object twist per unit s in the object frame: (v_o [m], w_o [rad]).
  Vec6 V_o = Vec6::Zero();
};

class ObjectPath {
 public:
  virtual ~ObjectPath() = default;
  /// Pose and twist at s in [0, 1] (clamped).
  virtual PathSample sample(double s) const = 0;
};

/// The paper's paths (experiment 2): from T_ro(0), a straight-line translation of the object's
/// centre by `translation` (world frame, m) and, simultaneously and uniformly in s, a rotation by
/// `angle` (rad) about the world-fixed direction `axis` through the object's centre.
class ScrewPath final : public ObjectPath {
 public:
  /// Throws std::invalid_argument if the path does not move or the axis is not a direction.
  ScrewPath(const Pose& T_ro_start, const Vec3& translation, const Vec3& axis, double angle);
  PathSample sample(double s) const override;

 private:
  Pose T_ro_start_;
  Vec3 translation_;
  Vec3 rotation_;  // axis * angle, world frame
};

/// The object's centre moves along a circular arc: rotated by `angle` (rad) about the world-fixed
/// line through `centre` along `axis`, uniformly in s, while the object keeps its orientation
/// (paper Fig. 3: a half circle).
class ArcPath final : public ObjectPath {
 public:
  /// Throws std::invalid_argument if the arc does not move the object.
  ArcPath(const Pose& T_ro_start, const Vec3& centre, const Vec3& axis, double angle);
  PathSample sample(double s) const override;

 private:
  Pose T_ro_start_;
  Vec3 centre_;
  Vec3 rotation_;  // axis * angle, world frame
};

/// A piecewise path through several poses: between consecutive waypoints the object moves as a
/// ScrewPath (straight line for the centre, geodesic rotation). Knots are at given s values
/// (strictly increasing from 0 to 1), by default uniform. At a knot, the twist is the one of the
/// segment that starts there.
class PiecewisePath final : public ObjectPath {
 public:
  /// Throws std::invalid_argument on fewer than two waypoints, bad knots or a segment that does
  /// not move.
  explicit PiecewisePath(std::vector<Pose> waypoints, std::vector<double> knots = {});
  PathSample sample(double s) const override;

 private:
  std::vector<Pose> waypoints_;
  std::vector<double> knots_;
  std::vector<Vec3> rotations_;  // per segment, world frame axis * angle
};

}  // namespace tov
