#pragma once
// Reference derivatives for the Jacobian tests: the 6th-order central difference, in long
// double, of f: R^Cols → R^Rows at 0 (truncation O(h⁶), rounding O(ε_ld/h); at h = 2e-3 both
// are near 1e-16).

#include <Eigen/Core>

namespace hamilton::test {

/// Step of the central differences: balances the truncation (h⁶) against the rounding of long
/// double (ε_ld/h); measured best around 2e-3 for the functions under test.
inline constexpr long double kCentralDifferenceStep = 2e-3L;

/// ∂f/∂d at d = 0 by the 6th-order central difference with step h, in long double:
/// f'(0) ≈ (−f(−3h) + 9f(−2h) − 45f(−h) + 45f(h) − 9f(2h) + f(3h)) / (60h), column by column.
/// f takes an Eigen::Matrix<long double, Cols, 1> and returns something convertible to
/// Eigen::Matrix<long double, Rows, 1>.
template <int Rows, int Cols, class F>
Eigen::Matrix<long double, Rows, Cols> central_difference(const F& f, long double h = kCentralDifferenceStep) {
  using In = Eigen::Matrix<long double, Cols, 1>;
  using Out = Eigen::Matrix<long double, Rows, 1>;
  Eigen::Matrix<long double, Rows, Cols> j;
  for (int k = 0; k < Cols; ++k) {
    const auto at = [&](long double s) {
      In d = In::Zero();
      d(k) = s * h;
      return Out(f(d));
    };
    j.col(k) = (-at(-3) + 9.0L * at(-2) - 45.0L * at(-1) + 45.0L * at(1) - 9.0L * at(2) + at(3)) / (60.0L * h);
  }
  return j;
}

}  // namespace hamilton::test

namespace hamilton::test {

/// f′(0) of a curve f: long double → Eigen::Matrix<long double, Rows, 1> by the 6th-order
/// one-sided difference on 0, s·h, …, 6s·h (s = +1: forward, −1: backward), in long double:
///   f′(0) ≈ s (−147f₀ + 360f₁ − 450f₂ + 400f₃ − 225f₄ + 72f₅ − 10f₆)/(60h),
/// truncation h⁶ f⁽⁷⁾/7, rounding ≈ 28 ε_ld |f|/h. For derivatives at a point where f is smooth on
/// one side only (a spline's knot).
template <int Rows, class F>
Eigen::Matrix<long double, Rows, 1> one_sided_difference(const F& f, int side, long double h = kCentralDifferenceStep) {
  static constexpr long double c[] = {-147, 360, -450, 400, -225, 72, -10};
  Eigen::Matrix<long double, Rows, 1> d = Eigen::Matrix<long double, Rows, 1>::Zero();
  const long double sh = static_cast<long double>(side) * h;
  for (int k = 0; k < 7; ++k) d += c[k] * Eigen::Matrix<long double, Rows, 1>(f(static_cast<long double>(k) * sh));
  return d / (60.0L * sh);
}

}  // namespace hamilton::test
