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
