// Task-space selection: which components of a TCP twist (v, w in the TCP frame) a task uses.
//
// The spatial arm uses all six; the paper's planar arms (Figs. 2-3) use the two in-plane linear
// components, so the same TOV code runs with a K x K Jacobian (K = selected rows = joints).
#pragma once

#include <array>
#include <string>

#include "core/chain.hpp"
#include "core/enum_names.hpp"

namespace tov {

/// Matrices with at most 6 rows and kMaxDof columns, without heap allocation.
using MatKQ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxDof>;

struct TaskSpace {
  /// Number of selected components, 1..6.
  int size = 6;
  /// Selected row indices into (vx, vy, vz, wx, wy, wz), increasing.
  std::array<int, 6> rows{0, 1, 2, 3, 4, 5};

  /// All six components.
  static TaskSpace spatial() { return TaskSpace{}; }
  /// Linear velocity in the TCP frame's x-z plane: a planar arm moving in the world x-z plane.
  static TaskSpace planarXZ() { return TaskSpace{2, {0, 2, 0, 0, 0, 0}}; }
  bool isSpatial() const { return size == 6; }
  bool operator==(const TaskSpace& other) const { return size == other.size && rows == other.rows; }
  /// True if the selection touches only linear components.
  bool positionOnly() const {
    for (int i = 0; i < size; ++i)
      if (rows[i] >= 3) return false;
    return true;
  }
};

/// The selections a file (tov.task) names.
inline const Named<TaskSpace> kTaskSpaceNames[] = {{TaskSpace::spatial(), "spatial"},
                                                   {TaskSpace::planarXZ(), "planar_xz"}};

}  // namespace tov
