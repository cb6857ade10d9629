// Timing laws s(t) for executing a path s in [0, 1] over a duration T.
#pragma once

namespace tov {

/// s, ds/dt and d2s/dt2 at time t.
struct TimingSample {
  double s = 0.0;
  double s_dot = 0.0;   ///< 1/s
  double s_ddot = 0.0;  ///< 1/s^2
};

/// Minimum-jerk law s = 10 r^3 - 15 r^4 + 6 r^5, r = t / T (clamped to [0, 1]): starts and ends
/// at rest with zero acceleration.
inline TimingSample minimumJerk(double t, double T) {
  TimingSample out;
  if (t <= 0.0) return out;
  if (t >= T) {
    out.s = 1.0;
    return out;
  }
  const double r = t / T;
  const double r2 = r * r, r3 = r2 * r;
  out.s = r3 * (10.0 - 15.0 * r + 6.0 * r2);
  out.s_dot = 30.0 * r2 * (1.0 - r) * (1.0 - r) / T;
  out.s_ddot = 60.0 * r * (1.0 - r) * (1.0 - 2.0 * r) / (T * T);
  return out;
}

}  // namespace tov
