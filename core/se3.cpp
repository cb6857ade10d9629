#include "core/se3.hpp"

#include <cmath>

namespace tov {

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Mat3 so3Exp(const Vec3& w) {
  const double theta = w.norm();
  if (theta < 1e-12) return Mat3::Identity() + skew(w);
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

Vec3 so3Log(const Mat3& R) {
  // Through the quaternion: accurate near 0 and near pi alike.
  Quat q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small-angle limit, second-order accurate
  const double theta = 2.0 * std::atan2(s, q.w());
  return (theta / s) * v;
}

Mat6 ad(const Vec6& V) {
  Mat6 A = Mat6::Zero();
  const Mat3 W = skew(V.tail<3>());
  A.topLeftCorner<3, 3>() = W;
  A.topRightCorner<3, 3>() = skew(V.head<3>());
  A.bottomRightCorner<3, 3>() = W;
  return A;
}

Pose makePose(const Vec3& t, const Mat3& R) {
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

Pose poseFromArray(const Pose7& p) {
  Quat q(p[3], p[4], p[5], p[6]);
  q.normalize();
  return makePose(Vec3(p[0], p[1], p[2]), q.toRotationMatrix());
}

Pose7 poseToArray(const Pose& T) {
  Quat q(T.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3& t = T.translation();
  return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

Vec6 bodyPoseError(const Pose& T, const Pose& T_target) {
  Vec6 e;
  const Mat3 Rt = T.linear().transpose();
  e.head<3>() = Rt * (T_target.translation() - T.translation());
  e.tail<3>() = so3Log(Rt * T_target.linear());
  return e;
}

}  // namespace tov
