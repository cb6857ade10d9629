// What a grasp's TOV evaluation scores it by: the triple every result record (trial, grasp
// search, optimum) keeps of it.
#pragma once

#include "core/tov.hpp"

namespace tov {

/// The TOV of one grasp along its path, as TovData leaves it (core/tov.hpp).
struct TovScore {
  /// TOV cost H, the integral of h = |J^-1 u_bar|^2 over s in [0, 1]: dimensionless per the TOV.
  double H = 0.0;
  /// Integral of |dq/ds| ds over the path (rad).
  double joint_velocity_integral = 0.0;
  /// Smallest sigma_min(J) along the path, in the Jacobian's mixed units (m/rad and rad/rad rows).
  double min_singular_value = 0.0;
};

/// The score of the evaluation in `data` (meaningful where data.feasible).
inline TovScore tovScore(const TovData& data) {
  return {data.H, data.joint_velocity_integral, data.min_singular_value};
}

}  // namespace tov
