#pragma once
// A 3×3 Cholesky factorisation S = L Lᵀ for the filter's innovation covariance (and the check of
// a user's noise matrix), written out: Eigen::LLT<Matrix3<T>> instantiates the blocked, dynamic-
// size machinery (triangular solvers, GEMM kernels), ≈ 3.5 s of compile time per scalar type and
// slower at run time than these three square roots and a few divisions. Any scalar with sqrt and
// ordered comparisons (float, double, long double).

#include <Eigen/Core>

#include <cmath>

namespace hamilton::detail {

/// The lower factor L of a symmetric 3×3 S = L Lᵀ and whether the factorisation succeeded.
template <class T>
struct Cholesky3 {
  T l00, l10, l11, l20, l21, l22;  ///< the lower triangle of L, row-major
  bool ok;                         ///< every pivot passed the test of cholesky3

  /// Solves S X = B in place for a 3×N right-hand side (forward, then back substitution).
  /// @param b the right-hand side, overwritten with S⁻¹ B.
  template <int N>
  void solve_in_place(Eigen::Matrix<T, 3, N>& b) const noexcept {
    for (Eigen::Index j = 0; j < b.cols(); ++j) {
      const T y0 = b(0, j) / l00;
      const T y1 = (b(1, j) - l10 * y0) / l11;
      const T y2 = (b(2, j) - l20 * y0 - l21 * y1) / l22;
      const T x2 = y2 / l22;
      const T x1 = (y1 - l21 * x2) / l11;
      b(0, j) = (y0 - l10 * x1 - l20 * x2) / l00;
      b(1, j) = x1;
      b(2, j) = x2;
    }
  }

  /// tr(S⁻¹) = ‖L⁻¹‖²_F, between 1/λ_min(S) and 3/λ_min(S): a conditioning test that does not
  /// depend on the orientation of S (a single pivot does).
  /// @return the trace of S⁻¹ (+Inf or NaN when it overflows).
  [[nodiscard]] T inverse_trace() const noexcept {
    const T m00 = T(1) / l00, m11 = T(1) / l11, m22 = T(1) / l22;
    const T m10 = -l10 * m00 * m11, m21 = -l21 * m11 * m22;
    const T m20 = -(l20 * m00 + l21 * m10) * m22;
    return m00 * m00 + m11 * m11 + m22 * m22 + m10 * m10 + m21 * m21 + m20 * m20;
  }

  /// vᵀ S⁻¹ v = |L⁻¹ v|² (forward substitution only).
  /// @param v the vector.
  /// @return the quadratic form.
  [[nodiscard]] T inverse_quadratic_form(const Eigen::Matrix<T, 3, 1>& v) const noexcept {
    const T y0 = v(0) / l00;
    const T y1 = (v(1) - l10 * y0) / l11;
    const T y2 = (v(2) - l20 * y0 - l21 * y1) / l22;
    return y0 * y0 + y1 * y1 + y2 * y2;
  }
};

/// Cholesky factorisation of the symmetric 3×3 s (only its lower triangle is read), with an
/// explicit positive-pivot test: ok is false when a pivot (the squared diagonal of L before its
/// square root) is ≤ 0 or NaN, as Eigen::LLT's info().
/// @param s the symmetric matrix.
/// @return L and ok; L is meaningless when !ok.
template <class T>
[[nodiscard]] Cholesky3<T> cholesky3(const Eigen::Matrix<T, 3, 3>& s) noexcept {
  using std::sqrt;
  Cholesky3<T> c{T(0), T(0), T(0), T(0), T(0), T(0), false};
  const T d0 = s(0, 0);
  if (!(d0 > T(0))) return c;
  c.l00 = sqrt(d0);
  c.l10 = s(1, 0) / c.l00;
  c.l20 = s(2, 0) / c.l00;
  const T d1 = s(1, 1) - c.l10 * c.l10;
  if (!(d1 > T(0))) return c;
  c.l11 = sqrt(d1);
  c.l21 = (s(2, 1) - c.l20 * c.l10) / c.l11;
  const T d2 = s(2, 2) - c.l20 * c.l20 - c.l21 * c.l21;
  if (!(d2 > T(0))) return c;
  c.l22 = sqrt(d2);
  c.ok = true;
  return c;
}

}  // namespace hamilton::detail
