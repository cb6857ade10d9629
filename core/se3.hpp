// SE(3) helpers shared by the whole project.
//
// Conventions (docs/design.md section 1): a pose T_ab is frame b expressed in frame a; on every
// interface a pose is 7 numbers [x, y, z, qw, qx, qy, qz] (MuJoCo's quaternion order), lengths in
// metres, angles in radians. A twist is V = (v, w): linear part first, then angular.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tov {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;
/// A rigid transform T_ab (rotation R_ab, translation t_ab).
using Pose = Eigen::Isometry3d;
/// The interface form of a pose: [x, y, z, qw, qx, qy, qz].
using Pose7 = std::array<double, 7>;

/// Skew-symmetric matrix: skew(a) * b == a.cross(b).
Mat3 skew(const Vec3& a);

/// Rotation matrix of the rotation vector `w` (axis * angle, rad): exp([w]x).
Mat3 so3Exp(const Vec3& w);

/// Rotation vector (axis * angle, rad, angle in [0, pi]) of a rotation matrix: log(R).
Vec3 so3Log(const Mat3& R);

/// Lie bracket matrix of a twist V = (v, w): ad(V) = [[w]x, [v]x; 0, [w]x], so that
/// ad(A) * B is the bracket [A, B] of two twists.
Mat6 ad(const Vec6& V);

/// Pose from translation and rotation.
Pose makePose(const Vec3& t, const Mat3& R);

/// Pose from [x y z qw qx qy qz]. The quaternion is normalised (callers validate it first).
Pose poseFromArray(const Pose7& p);

/// [x y z qw qx qy qz] of a pose, with qw >= 0 (a unique representative).
Pose7 poseToArray(const Pose& T);

/// Body-frame pose error of T_target relative to T: (R^T (p_target - p), log(R^T R_target)).
/// Zero iff the poses coincide; its derivative w.r.t. a body twist of T is -I at the solution.
Vec6 bodyPoseError(const Pose& T, const Pose& T_target);

}  // namespace tov
