// LU factorisation with partial pivoting for the small square matrices of the hot loops (the
// K x K task Jacobian, K <= 6). With K fixed at compile time the loops unroll, which Eigen's
// general PartialPivLU (built for large blocked factorisations) does not do; it is several times
// faster at 6 x 6 and allocates nothing.
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace tov {

template <int K>
class SmallLu {
 public:
  static constexpr int kMax = K == Eigen::Dynamic ? 6 : K;
  using Matrix = Eigen::Matrix<double, K, K, 0, kMax, kMax>;
  using Vector = Eigen::Matrix<double, K, 1, 0, kMax, 1>;

  explicit SmallLu(int n) : lu_(n, n), n_(n) {}

  /// Row-major storage: elimination runs along rows.
  using Storage = Eigen::Matrix<double, K, K, Eigen::RowMajor, kMax, kMax>;

  /// Factorises A = P^T L U. Returns false if a pivot is zero against the largest one
  /// (numerically singular, relative tolerance `tol`).
  bool compute(const Matrix& A, double tol = 1e-14) {
    lu_ = A;
    const int n = size();
    double largest = 0.0;
    for (int k = 0; k < n; ++k) {
      int p = k;
      for (int r = k + 1; r < n; ++r)
        if (std::abs(lu_(r, k)) > std::abs(lu_(p, k))) p = r;
      perm_[k] = p;
      if (p != k) lu_.row(p).swap(lu_.row(k));
      const double pivot = lu_(k, k);
      largest = std::max(largest, std::abs(pivot));
      if (!(std::abs(pivot) > tol * largest) || pivot == 0.0) return false;
      const double inv_pivot = 1.0 / pivot;  // one division per column: they dominate the latency
      inv_diag_[k] = inv_pivot;
      for (int r = k + 1; r < n; ++r) {
        const double f = lu_(r, k) * inv_pivot;
        lu_(r, k) = f;
        for (int c = k + 1; c < n; ++c) lu_(r, c) -= f * lu_(k, c);
      }
    }
    return true;
  }

  /// x = A^-1 b.
  Vector solve(Vector b) const {
    const int n = size();
    for (int k = 0; k < n; ++k) std::swap(b[k], b[perm_[k]]);
    for (int r = 1; r < n; ++r)
      for (int c = 0; c < r; ++c) b[r] -= lu_(r, c) * b[c];
    for (int r = n - 1; r >= 0; --r) {
      for (int c = r + 1; c < n; ++c) b[r] -= lu_(r, c) * b[c];
      b[r] *= inv_diag_[r];
    }
    return b;
  }

  /// x = A^-T b.
  Vector solveTranspose(Vector b) const {
    // P A = L U, so A^T = U^T L^T P: solve U^T t = b, L^T v = t, then x = P^T v.
    const int n = size();
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < r; ++c) b[r] -= lu_(c, r) * b[c];
      b[r] *= inv_diag_[r];
    }
    for (int r = n - 2; r >= 0; --r)
      for (int c = r + 1; c < n; ++c) b[r] -= lu_(c, r) * b[c];
    for (int k = n - 1; k >= 0; --k) std::swap(b[k], b[perm_[k]]);
    return b;
  }

  /// A^-1, column by column.
  void inverse(Matrix& out) const {
    const int n = size();
    out.resize(n, n);
    for (int c = 0; c < n; ++c) out.col(c) = solve(Vector::Unit(n, c));
  }

  int size() const { return K == Eigen::Dynamic ? n_ : K; }

 private:
  Storage lu_;
  double inv_diag_[kMax] = {};
  int perm_[kMax] = {};
  int n_;
};

}  // namespace tov
