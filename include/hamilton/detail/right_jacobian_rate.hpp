#pragma once
// The time derivative of the right Jacobian along a rotation-vector curve θ(t), applied to θ̇:
//   d/dt[J_r(θ)] θ̇ = d (k₁ u + k₂ θ × u) + β θ̇ × u,   u = θ × θ̇,   d = θ·θ̇,   θ = |θ|
// from J_r = I − α[θ]× + β[θ]×² (perturbation.hpp), α = (1 − cos θ)/θ², β = (θ − sin θ)/θ³,
//   k₁ = −α′(θ)/θ = (2(1 − cos θ) − θ sin θ)/θ⁴ = Σₘ (−1)ᵐ 2(m+1) θ²ᵐ/(2m+4)!
//   k₂ =  β′(θ)/θ = (3 sin θ − θ cos θ − 2θ)/θ⁵ = Σₘ (−1)ᵐ⁺¹ 2(m+1) θ²ᵐ/(2m+5)!
// ([θ̇]×θ̇ = 0 and [θ]×[θ̇]×θ̇ = 0 drop out). The body angular acceleration of q ⊗ Exp(θ(t)) is
// ω̇_b = J_r(θ) θ̈ + d/dt[J_r(θ)] θ̇. SciPy's RotationSpline has the same three terms
// (_angular_acceleration_nonlinear_term; its k₂ series reads 1/12604 for 1/1260).
// The closed forms cancel ≈ 12ε/θ² (k₁) and 60ε/θ² (k₂) relative, so θ² ≤ 9 uses the series
// (14 terms: the first omitted one is below 4e-20 relative at θ² = 9, under long double's ε;
// past θ = 3 the closed forms lose at most a factor 2.3 to cancellation).

#include <cmath>

#include <Eigen/Core>

#include "hamilton/perturbation.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton::detail {

/// Largest θ² (rad²) at which k₁ and k₂ come from their series.
inline constexpr double kRightJacobianRateSeriesLimit = 9.0;

/// (k₁, k₂) of the header comment at θ² = theta_sq.
template <class T>
struct RightJacobianRateTerms {
  T k1;
  T k2;
};

template <class T>
[[nodiscard]] inline RightJacobianRateTerms<T> right_jacobian_rate_terms(const T& theta_sq) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (theta_sq <= T(kRightJacobianRateSeriesLimit)) {
    // Coefficients 2(m+1)/(2m+4)! and 2(m+1)/(2m+5)!, m = 0..13, alternating in sign.
    static constexpr long double c1[] = {
        8.33333333333333333333333333333E-2L,  5.55555555555555555555555555556E-3L,  1.48809523809523809523809523810E-4L,
        2.20458553791887125220458553792E-6L,  2.08767569878680989792100903212E-8L,  1.37648947172756696566220375744E-10L,
        6.69126826534233941641349048756E-13L,  2.49907311497379623395461829601E-15L,  7.39857172196189674526038311319E-18L,
        1.77935827849011465734977948850E-20L,  3.54582265641146036790716927056E-23L,  5.95103103173951390417986451004E-26L,
        8.52771201638157856639530849101E-29L,  1.05559653606845358027881802718E-31L,
    };
    static constexpr long double c2[] = {
        1.66666666666666666666666666667E-2L,  7.93650793650793650793650793651E-4L,  1.65343915343915343915343915344E-5L,
        2.00416867083533750200416867084E-7L,  1.60590438368216145993923771702E-9L,  9.17659647818377977108135838295E-12L,
        3.93604015608372906847852381621E-14L,  1.31530163945989275471295699790E-16L,  3.52312939141042702155256338723E-19L,
        7.73634034126136807543382386305E-22L,  1.41832906256458414716286770823E-24L,  2.20408556731093107562217204075E-27L,
        2.94059035047640640220527879000E-30L,  3.40515011634985025896392911994E-33L,
    };
    constexpr int n = static_cast<int>(sizeof(c1) / sizeof(c1[0]));
    T r1 = from_long_double<T>(c1[n - 1]), r2 = from_long_double<T>(c2[n - 1]);
    const T minus_x = -theta_sq;
    for (int i = n - 2; i >= 0; --i) {
      r1 = r1 * minus_x + from_long_double<T>(c1[i]);
      r2 = r2 * minus_x + from_long_double<T>(c2[i]);
    }
    return {r1, -r2};
  }
  const T theta = sqrt(theta_sq);
  const T s = sin(theta), c = cos(theta);
  const T t4 = theta_sq * theta_sq;
  return {(T(2) * (T(1) - c) - theta * s) / t4, (T(3) * s - theta * c - T(2) * theta) / (t4 * theta)};
}

/// d/dt[J_r(θ)] θ̇ (the header comment's formula) for a rotation vector θ and its rate θ̇.
template <class T>
[[nodiscard]] inline Vector3<T> right_jacobian_rate_times(const Vector3<T>& theta, const Vector3<T>& theta_dot) noexcept {
  const T theta_sq = theta.squaredNorm();
  const RightJacobianRateTerms<T> k = right_jacobian_rate_terms(theta_sq);
  const T beta = exp_jacobian_terms(theta_sq).b;
  const Vector3<T> u = theta.cross(theta_dot);
  const T d = theta.dot(theta_dot);
  return (k.k1 * d) * u + (k.k2 * d) * theta.cross(u) + beta * theta_dot.cross(u);
}

/// ∂/∂θ̇ of right_jacobian_rate_times(θ, θ̇) at fixed θ (the function is quadratic in θ̇): for
/// Newton's method on the spline's rate equations. Column j is the derivative along e_j:
///   (θ·δ)(k₁ u + k₂ θ × u) + d (k₁ θ × δ + k₂ θ × (θ × δ)) + β (δ × u + θ̇ × (θ × δ)).
template <class T>
[[nodiscard]] inline Matrix3<T> right_jacobian_rate_times_derivative(const Vector3<T>& theta,
                                                                     const Vector3<T>& theta_dot) noexcept {
  const T theta_sq = theta.squaredNorm();
  const RightJacobianRateTerms<T> k = right_jacobian_rate_terms(theta_sq);
  const T beta = exp_jacobian_terms(theta_sq).b;
  const Vector3<T> u = theta.cross(theta_dot);
  const Vector3<T> first = k.k1 * u + k.k2 * theta.cross(u);
  const T d = theta.dot(theta_dot);
  Matrix3<T> m;
  for (int j = 0; j < 3; ++j) {
    const Vector3<T> e = Vector3<T>::Unit(j);
    const Vector3<T> te = theta.cross(e);
    m.col(j) = theta(j) * first + d * (k.k1 * te + k.k2 * theta.cross(te)) + beta * (e.cross(u) + theta_dot.cross(te));
  }
  return m;
}

}  // namespace hamilton::detail
