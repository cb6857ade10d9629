// Shared test helpers (Eigen and core only): paths of the source tree, random configurations, and
// matrix comparisons that print both sides on failure.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "core/chain.hpp"
#include "core/tov.hpp"

namespace tov::test {

inline std::string sourcePath(const std::string& relative) { return std::string(TOV_SOURCE_DIR) + "/" + relative; }

/// Compares matrices elementwise to an absolute tolerance, printing both on failure.
template <typename A, typename B>
::testing::AssertionResult matricesNear(const A& a, const B& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x"
                                         << b.cols();
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  Eigen::IOFormat fmt(Eigen::FullPrecision, 0, ", ", "\n", "[", "]");
  return ::testing::AssertionFailure() << "max |a - b| = " << err << " > " << tol << "\na =\n"
                                       << a.format(fmt) << "\nb =\n"
                                       << b.format(fmt);
}

/// Uniform random configuration within the joint limits (shrunk by `margin`, clipped to +-pi).
inline VecQ randomConfiguration(const Chain& chain, std::mt19937& rng, double margin = 0.0) {
  VecQ q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const double lo = std::max(chain.joints[i].lower, -M_PI) + margin;
    const double hi = std::min(chain.joints[i].upper, M_PI) - margin;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

}  // namespace tov::test
