#include "core/master_device.hpp"

#include <algorithm>
#include <cmath>

namespace tov {

void stepMasterDevice(const MasterDeviceParams& p, double dt, const Vec6& wrench, MasterDeviceState& s,
                      MasterEnergy* energy) {
  const double m[2] = {p.mass, p.inertia};
  const double b[2] = {p.damping_translation, p.damping_rotation};
  Vec6 v1;
  for (int part = 0; part < 2; ++part) {
    // Implicit in the damping: (M + dt B) v1 = M v0 + dt F.
    v1.segment<3>(3 * part) =
        (m[part] * s.twist.segment<3>(3 * part) + dt * wrench.segment<3>(3 * part)) / (m[part] + dt * b[part]);
  }
  // Workspace: stop at the walls (removing velocity only ever removes kinetic energy).
  Vec3 p_next = s.T_mh.translation() + dt * v1.head<3>();
  for (int i = 0; i < 3; ++i) {
    const double lim = p.workspace_half_extent[i];
    if (std::abs(p_next[i]) > lim) {
      p_next[i] = std::clamp(p_next[i], -lim, lim);
      v1[i] = 0.0;
    }
  }
  Mat3 R_next = so3Exp(dt * v1.tail<3>()) * s.T_mh.linear();
  if (so3Log(R_next).norm() > p.workspace_angle) {
    R_next = s.T_mh.linear();
    v1.tail<3>().setZero();
  }
  if (energy) {
    const double e0 = 0.5 * (m[0] * s.twist.head<3>().squaredNorm() + m[1] * s.twist.tail<3>().squaredNorm());
    const double e1 = 0.5 * (m[0] * v1.head<3>().squaredNorm() + m[1] * v1.tail<3>().squaredNorm());
    const double work = dt * wrench.dot(v1);
    energy->external_work += work;
    energy->dissipated += work - (e1 - e0);
    energy->kinetic = e1;
  }
  s.twist = v1;
  s.T_mh.translation() = p_next;
  s.T_mh.linear() = R_next;
}

}  // namespace tov
