#pragma once
// Perturbations of unit quaternions (⊕, ⊖) and the Jacobians of SO(3)'s exponential map.
//
// With Exp(φ) = from_rotation_vector(φ) = exp(φ/2), the rotation by |φ| about φ/|φ|:
//   right_plus(q, δ)  = q ⊗ Exp(δ)          δ in the body frame (the library's default)
//   right_minus(q, p) = Log(p* ⊗ q)         so right_minus(right_plus(p, δ), p) = δ for |δ| < π
//   left_plus(q, δ)   = Exp(δ) ⊗ q          δ in the navigation (global) frame
//   left_minus(q, p)  = Log(q ⊗ p*)         so left_minus(left_plus(p, δ), p) = δ for |δ| < π
// Log = to_rotation_vector, which takes the shortest path: |q ⊖ p| ≤ π whatever the signs.
// These are Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in robotics"
// (2018), "plus and minus operators", and manif's rplus/rminus/lplus/lminus.
//
// The Jacobians of Exp (Sola eqs. 143–146; Barfoot, "State Estimation for Robotics", 2017,
// Sec. 7.1.5, whose J is J_l), with θ = |φ| and [φ]× the skew matrix:
//   Exp(φ + δ) ≈ Exp(φ) Exp(J_r(φ) δ) ≈ Exp(J_l(φ) δ) Exp(φ)
//   J_r(φ)   = I − (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×²,   J_l(φ) = J_r(−φ) = J_r(φ)ᵀ
//   J_r⁻¹(φ) = I + ½ [φ]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) [φ]×², J_l⁻¹(φ) = J_r⁻¹(−φ)
// Accuracy (tests/test_perturbation.cpp): J_r and J_l within 3ε of the exact matrix for every θ
// in [0, 2π]; J_r⁻¹ and J_l⁻¹ within 3ε relative to their largest entry for θ ≤ π, and past π
// within a few ε times the condition number 1 + θ/(2π − θ) of their pole at 2π.

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/half_angle.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// The skew-symmetric matrix [v]× with [v]× u = v × u.
/// @param v any Eigen 3-vector expression.
/// @return the 3×3 matrix [[0, −z, y], [z, 0, −x], [−y, x, 0]].
/// Bad input: NaN/Inf components are copied into the matrix (and their negations).
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> skew(const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: skew takes a 3-vector");
  using T = typename VectorDerived::Scalar;
  const auto& p = v.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  Matrix3<T> m;
  m << T(0), -z, y,  //
      z, T(0), -x,   //
      -y, x, T(0);
  return m;
}

/// Which side a tangent-space step multiplies a quaternion from.
enum class PerturbationSide {
  right,  ///< x ⊗ exp(δ/2): δ in the body frame (right_plus / right_minus)
  left,   ///< exp(δ/2) ⊗ x: δ in the navigation (global) frame (left_plus / left_minus)
};

// --- ⊕ and ⊖ ---------------------------------------------------------------------------------

/// The right (body-frame) perturbation q ⊕ δ = q ⊗ exp(δ/2) (Sola et al. 2018, "plus and minus
/// operators").
/// @param q a unit quaternion (the attitude q_nb).
/// @param delta the rotation vector δ in q's body frame (rad).
/// @return q ⊗ from_rotation_vector(δ), not normalised and not canonicalised (smooth in δ).
/// Bad input: a non-unit q scales the result by |q|; a zero q gives zero; NaN/Inf in q or δ
/// give NaN.
template <class A, class VectorDerived>
[[nodiscard]] Quaternion<typename A::Scalar> right_plus(const QuaternionBase<A>& q,
                                                        const Eigen::MatrixBase<VectorDerived>& delta) noexcept {
  return q * from_rotation_vector(delta);
}

/// The right (body-frame) difference q ⊖ p = Log(p* ⊗ q) = to_rotation_vector(p* ⊗ q)
/// (Sola et al. 2018, "plus and minus operators"): the δ with p ⊕ δ = q, on the shortest path
/// (|δ| ≤ π; q and −q give the same δ).
/// @param q the perturbed attitude.
/// @param p the reference attitude.
/// @return the rotation vector in p's body frame, |·| ∈ [0, π].
/// Bad input: q or p may have any non-zero scale (to_rotation_vector is scale-invariant);
/// zero q or p, or NaN anywhere, give all-NaN; Inf gives NaN (see to_rotation_vector). At
/// exactly π apart the sign of the axis follows the input's.
template <class A, class B>
[[nodiscard]] Vector3<typename A::Scalar> right_minus(const QuaternionBase<A>& q, const QuaternionBase<B>& p) noexcept {
  return to_rotation_vector(p.conjugate() * q);
}

/// The left (navigation-frame) perturbation δ ⊕ q = exp(δ/2) ⊗ q (Sola et al. 2018, "plus and
/// minus operators").
/// @param q a unit quaternion (the attitude q_nb).
/// @param delta the rotation vector δ in the navigation (global) frame (rad).
/// @return from_rotation_vector(δ) ⊗ q, not normalised and not canonicalised.
/// Bad input: as right_plus.
template <class A, class VectorDerived>
[[nodiscard]] Quaternion<typename A::Scalar> left_plus(const QuaternionBase<A>& q,
                                                       const Eigen::MatrixBase<VectorDerived>& delta) noexcept {
  return from_rotation_vector(delta) * q;
}

/// The left (navigation-frame) difference q ⊖ p = Log(q ⊗ p*) = to_rotation_vector(q ⊗ p*)
/// (Sola et al. 2018, "plus and minus operators"): the δ with left_plus(p, δ) = q, shortest path
/// (|δ| ≤ π).
/// @param q the perturbed attitude.
/// @param p the reference attitude.
/// @return the rotation vector in the navigation frame, |·| ∈ [0, π].
/// Bad input: as right_minus.
template <class A, class B>
[[nodiscard]] Vector3<typename A::Scalar> left_minus(const QuaternionBase<A>& q, const QuaternionBase<B>& p) noexcept {
  return to_rotation_vector(q * p.conjugate());
}

// --- Jacobians of SO(3)'s Exp -----------------------------------------------------------------

namespace detail {

/// A long double constant in T: static_cast for the built-in types, through double for
/// others (ceres::Jet is constructed from its own scalar; a long double argument would be an
/// implicit narrowing conversion).
template <class T>
constexpr T from_long_double(long double v) noexcept {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(v);
  } else {
    return T(static_cast<double>(v));
  }
}

/// Largest θ² (rad²) at which the coefficients b(θ) and c(θ) of the Exp Jacobians are taken
/// from their Taylor series. The closed forms subtract nearly equal numbers below it (θ − sin θ,
/// 1 − (θ/2)cot(θ/2): relative error ≈ 6ε/θ² and 12ε/θ²), so up to θ = 1 the series are used,
/// and above it those errors are at most 6ε and 12ε relative to the coefficient (an ε or two in
/// the matrix entries). The polynomials are long enough for long double at θ² = 1 (first
/// omitted term below 3e-22 relative), so one limit serves every scalar.
inline constexpr double kExpJacobianSeriesLimit = 1.0;

/// b(θ) = (θ − sin θ)/θ³ = Σₙ (−1)ⁿ θ²ⁿ/(2n+3)!, n = 0..9 (the first omitted term, θ²⁰/23!,
/// is 3.9e-23 at θ² = 1, 2.3e-22 relative to b ≈ 1/6).
template <class T>
T exp_jacobian_b_series(const T& theta_sq) noexcept {
  static constexpr long double k[] = {
      0.166666666666666666666666666667L,    -0.00833333333333333333333333333333L,
      0.000198412698412698412698412698413L, -0.00000275573192239858906525573192240L,
      2.50521083854417187750521083854E-8L,  -1.60590438368216145993923771702E-10L,
      7.64716373181981647590113198579E-13L, -2.81145725434552076319894558301E-15L,
      8.22063524662432971695598123687E-18L, -1.95729410633912612308475743735E-20L,
  };
  constexpr int n = static_cast<int>(sizeof(k) / sizeof(k[0]));
  T r = from_long_double<T>(k[n - 1]);
  for (int i = n - 2; i >= 0; --i) r = r * theta_sq + from_long_double<T>(k[i]);
  return r;
}

/// c(θ) = (1 − (θ/2)cot(θ/2))/θ² = 1/θ² − (1 + cos θ)/(2θ sin θ) = Σₙ |B₂ₙ₊₂| θ²ⁿ/(2n+2)!,
/// n = 0..13 (B the Bernoulli numbers; radius of convergence 2π; the first omitted term is
/// 2.3e-24 at θ² = 1, 3e-23 relative to c ≈ 1/12).
template <class T>
T exp_jacobian_c_series(const T& theta_sq) noexcept {
  static constexpr long double k[] = {
      0.0833333333333333333333333333333L,   0.00138888888888888888888888888889L,  0.0000330687830687830687830687830688L,
      8.26719576719576719576719576720E-7L,  2.08767569878680989792100903212E-8L,  5.28419013868749318484768220218E-10L,
      1.33825365306846788328269809751E-11L, 3.38968029632258286683019539125E-13L, 8.58606205627784456413590545043E-15L,
      2.17486869855806187304151642387E-16L, 5.50900282836022951520265260890E-18L, 1.39544646858125233407076862641E-19L,
      3.53470703962946747169322997780E-21L, 8.95351742703754685040261131811E-23L,
  };
  constexpr int n = static_cast<int>(sizeof(k) / sizeof(k[0]));
  T r = from_long_double<T>(k[n - 1]);
  for (int i = n - 2; i >= 0; --i) r = r * theta_sq + from_long_double<T>(k[i]);
  return r;
}

/// The three scalar functions of the Exp Jacobians at θ² = theta_sq:
///   a = (1 − cos θ)/θ² = 2 (sin(θ/2)/θ)²            (no cancellation: from half_angle_terms)
///   b = (θ − sin θ)/θ³                               (series for θ² ≤ kExpJacobianSeriesLimit)
///   c = 1/θ² − (1 + cos θ)/(2θ sin θ)
///     = (1 − cos(θ/2)/(2 sin(θ/2)/θ))/θ²             (series for θ² ≤ kExpJacobianSeriesLimit)
/// so J_r = I − a[φ]× + b[φ]×², J_l = I + a[φ]× + b[φ]×², J_r⁻¹ = I + ½[φ]× + c[φ]×²,
/// J_l⁻¹ = I − ½[φ]× + c[φ]×². a and b are finite for every θ; c has poles at θ = 2πk, k ≥ 1
/// (sin(θ/2) = 0: J_r⁻¹ does not exist there), and is accurate up to a few ε relative for
/// θ ∈ [0, 2π) away from the pole itself.
template <class T>
struct ExpJacobianTerms {
  T a;  ///< (1 − cos θ)/θ²
  T b;  ///< (θ − sin θ)/θ³
};

/// a and b at θ² = theta_sq (see ExpJacobianTerms).
template <class T>
ExpJacobianTerms<T> exp_jacobian_terms(const T& theta_sq) noexcept {
  using std::sin;
  using std::sqrt;
  const HalfAngleTerms<T> h = half_angle_terms(theta_sq);
  const T a = T(2) * h.sin_half_over_angle * h.sin_half_over_angle;
  if (theta_sq <= T(kExpJacobianSeriesLimit)) return {a, exp_jacobian_b_series(theta_sq)};
  const T theta = sqrt(theta_sq);
  return {a, (theta - sin(theta)) / (theta_sq * theta)};
}

/// c at θ² = theta_sq (see ExpJacobianTerms).
template <class T>
T exp_jacobian_inverse_term(const T& theta_sq) noexcept {
  if (theta_sq <= T(kExpJacobianSeriesLimit)) return exp_jacobian_c_series(theta_sq);
  const HalfAngleTerms<T> h = half_angle_terms(theta_sq);  // (θ/2)cot(θ/2) = cos(θ/2)/(2 sin(θ/2)/θ)
  return (T(1) - h.cos_half / (T(2) * h.sin_half_over_angle)) / theta_sq;
}

/// I + s1 [φ]× + s2 [φ]×², written out ([φ]×² = φφᵀ − θ² I).
template <class T>
Matrix3<T> identity_plus_skew_terms(const T& x, const T& y, const T& z, const T& s1, const T& s2) noexcept {
  const T xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z;
  Matrix3<T> m;
  m << T(1) - s2 * (yy + zz), s2 * xy - s1 * z, s2 * xz + s1 * y,  //
      s2 * xy + s1 * z, T(1) - s2 * (xx + zz), s2 * yz - s1 * x,   //
      s2 * xz - s1 * y, s2 * yz + s1 * x, T(1) - s2 * (xx + yy);
  return m;
}

/// J_r (sign = −1) or J_l (sign = +1) when θ² = |φ|² overflows (|φ| ≳ 1.3e154 in double, 1.8e19
/// in float): the axis form I + sign ((1 − cos θ)/θ) [u]× + (1 − sin θ/θ) [u]×² with u = φ/θ,
/// from φ rescaled by a power of two (θ itself may still be finite). θ = +Inf gives the limit
/// u uᵀ. The rare path of right_jacobian / left_jacobian; floating-point scalars only.
template <class T>
Matrix3<T> exp_jacobian_overflow(const T& x, const T& y, const T& z, const T& sign) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  Vector3<T> u(x, y, z);
  const T largest = max_magnitude(T(0), x, y, z);
  const T r = sqrt(rescale_vector(u));       // u's largest component now in [1, 2)
  const T theta = largest * (r / max_magnitude(T(0), u.x(), u.y(), u.z()));
  u /= r;
  const bool limit = !(theta <= largest_finite<T>());
  const T a = limit ? T(0) : (T(1) - cos(theta)) / theta;
  const T b = limit ? T(1) : T(1) - sin(theta) / theta;
  return identity_plus_skew_terms(u.x(), u.y(), u.z(), sign * a, b);
}

}  // namespace detail

/// The right Jacobian of SO(3), J_r(φ), with Exp(φ + δ) ≈ Exp(φ) Exp(J_r(φ) δ) for small δ
/// (Sola et al. 2018, eq. 143; Barfoot 2017, Sec. 7.1.5, with its J = J_l and J_r(φ) = J_l(−φ)):
///   J_r(φ) = I − (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×²,   θ = |φ|.
/// In hamilton's terms: from_rotation_vector(φ + δ) ≈ right_plus(from_rotation_vector(φ), J_r(φ) δ).
/// Series below θ = 1 (detail::kExpJacobianSeriesLimit): exact I at φ = 0, a few ε for every θ.
/// @param phi a rotation vector (rad), any finite length.
/// @return the 3×3 matrix J_r(φ); det J_r = 2(1 − cos θ)/θ², zero at θ = 2πk (k ≥ 1).
/// Bad input: NaN/Inf components give NaN entries. A finite φ whose θ² overflows takes the axis
/// form (finite, → u uᵀ as θ grows), not NaN.
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> right_jacobian(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: right_jacobian takes a 3-vector");
  using T = typename VectorDerived::Scalar;
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const T theta_sq = x * x + y * y + z * z;
  if constexpr (std::is_floating_point_v<T>) {
    if (theta_sq > detail::largest_finite<T>() && detail::max_magnitude(T(0), x, y, z) <= detail::largest_finite<T>()) {
      return detail::exp_jacobian_overflow(x, y, z, T(-1));  // rare: θ² overflows, φ finite
    }
  }
  const detail::ExpJacobianTerms<T> t = detail::exp_jacobian_terms(theta_sq);
  return detail::identity_plus_skew_terms(x, y, z, T(-t.a), t.b);
}

/// The left Jacobian of SO(3), J_l(φ) = J_r(−φ) = J_r(φ)ᵀ, with
/// Exp(φ + δ) ≈ Exp(J_l(φ) δ) Exp(φ) (Sola et al. 2018, eq. 145; Barfoot 2017, Sec. 7.1.5):
///   J_l(φ) = I + (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×².
/// In hamilton's terms: from_rotation_vector(φ + δ) ≈ left_plus(from_rotation_vector(φ), J_l(φ) δ).
/// @param phi a rotation vector (rad), any finite length.
/// @return the 3×3 matrix J_l(φ).
/// Bad input: NaN/Inf components give NaN entries; a finite φ whose θ² overflows: as right_jacobian.
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> left_jacobian(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: left_jacobian takes a 3-vector");
  using T = typename VectorDerived::Scalar;
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const T theta_sq = x * x + y * y + z * z;
  if constexpr (std::is_floating_point_v<T>) {
    if (theta_sq > detail::largest_finite<T>() && detail::max_magnitude(T(0), x, y, z) <= detail::largest_finite<T>()) {
      return detail::exp_jacobian_overflow(x, y, z, T(1));  // rare: θ² overflows, φ finite
    }
  }
  const detail::ExpJacobianTerms<T> t = detail::exp_jacobian_terms(theta_sq);
  return detail::identity_plus_skew_terms(x, y, z, t.a, t.b);
}

/// The inverse right Jacobian of SO(3) (Sola et al. 2018, eq. 144; Barfoot 2017, Sec. 7.1.5,
/// with φ → −φ): Log(Exp(φ) Exp(ε)) ≈ φ + J_r⁻¹(φ) ε, in hamilton's terms
/// to_rotation_vector(right_plus(from_rotation_vector(φ), ε)) ≈ φ + J_r⁻¹(φ) ε for |φ| < π:
///   J_r⁻¹(φ) = I + ½ [φ]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) [φ]×².
/// Series below θ = 1; above, the coefficient is (1 − (θ/2)cot(θ/2))/θ². Within 3ε of the exact
/// matrix (relative to its largest entry) for θ ≤ π; past π the pole at 2π amplifies the rounding
/// of θ = |φ| by the condition number 1 + θ/(2π − θ) (≈ 6000 at 2π − 1e-3).
/// @param phi a rotation vector (rad), |φ| < 2π.
/// @return the 3×3 matrix J_r⁻¹(φ) = J_r(φ)⁻¹.
/// Bad input: J_r is singular at θ = 2πk (k ≥ 1): there the result is ±Inf/NaN, and near it
/// the entries grow like 4/(2π − θ) (the matrix is ill-conditioned, not inaccurate). NaN/Inf
/// components give NaN entries, and so does a finite φ whose θ² overflows (far outside |φ| < 2π).
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> right_jacobian_inverse(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: right_jacobian_inverse takes a 3-vector");
  using T = typename VectorDerived::Scalar;
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const T c = detail::exp_jacobian_inverse_term(x * x + y * y + z * z);
  return detail::identity_plus_skew_terms(x, y, z, T(0.5), c);
}

/// The inverse left Jacobian of SO(3), J_l⁻¹(φ) = J_r⁻¹(−φ) (Sola et al. 2018, eq. 146;
/// Barfoot 2017, Sec. 7.1.5): Log(Exp(ε) Exp(φ)) ≈ φ + J_l⁻¹(φ) ε for |φ| < π:
///   J_l⁻¹(φ) = I − ½ [φ]× + (1/θ² − (1 + cos θ)/(2θ sin θ)) [φ]×².
/// @param phi a rotation vector (rad), |φ| < 2π.
/// @return the 3×3 matrix J_l⁻¹(φ) = J_l(φ)⁻¹.
/// Bad input: singular at θ = 2πk (k ≥ 1), as right_jacobian_inverse. NaN/Inf give NaN.
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> left_jacobian_inverse(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: left_jacobian_inverse takes a 3-vector");
  using T = typename VectorDerived::Scalar;
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const T c = detail::exp_jacobian_inverse_term(x * x + y * y + z * z);
  return detail::identity_plus_skew_terms(x, y, z, T(-0.5), c);
}

}  // namespace hamilton
