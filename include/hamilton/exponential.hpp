#pragma once
// The exponential form of a quaternion (lecture 2.8.1 "Exponential", 2.7.4, 2.7.5) and
// rotation vectors.
//
// Every quaternion has the polar ("exponential") form q = |q| exp(α n̂), with n̂ a unit
// 3-vector and α = atan2(|q⃗|, q₀) ∈ [0, π]. For a unit q this is the lecture's
// cos(θ/2) + n̂ sin(θ/2) with θ = 2α: the rotation by θ about n̂ (2.7.4).
//
//   exp(q) = e^w (cos|v| + v̂ sin|v|)                     q = (w, v⃗), v̂ = v⃗/|v⃗|
//   log(q) = ln|q| + v̂ atan2(|v|, w)                     principal branch, |log(q)⃗| ∈ [0, π]
//   pow(q, t) = exp(t log q) = |q|ᵗ (cos tα + n̂ sin tα)
//   from_rotation_vector(φ) = exp(φ/2) = cos(θ/2) + (sin(θ/2)/θ) φ,   θ = |φ|
//   to_rotation_vector(q)   = θ n̂ = 2 log(q)⃗ after the canonical sign (w ≥ 0), θ ∈ [0, π]
//
// from_rotation_vector is the closed-form quaternion-loop step of 2.7.5 (Jordan's exp of the
// 4×4 skew matrix): q_{k+1} = q_k ⊗ from_rotation_vector(ω dt).
//
// Accuracy. Near |v| = 0 every quotient by |v| is replaced by an even polynomial in a squared
// quantity (no sqrt, no trig, exact at 0, smooth for autodiff scalars such as ceres::Jet):
// exp and from_rotation_vector use detail::half_angle_terms (cos|v| and sin|v|/|v| are
// half_angle_terms(4|v|²)); log and to_rotation_vector use detail::atan_ratio_series,
// atan(x)/x for x = |v|/|w|, below a per-type limit where the truncation is under a quarter
// ulp. Above the limits the trig forms are used; both sides agree to an ulp or two, so the
// functions are continuous across the switch. Near α = π (w → −|q|) atan2 is well conditioned;
// to_rotation_vector flips the sign first, so it never sees that case.
//
// Branch cut of log (and pow): for a negative real quaternion (v⃗ = 0, w < 0) the axis is
// arbitrary; log returns ln|w| + π i, the value of std::log for the complex number w + 0i
// (quaternions w + x i are the complex numbers, and log agrees with std::log on them).
//
// These are free functions in namespace hamilton named exp, log and pow: code inside the
// namespace that means the scalar functions must say `using std::exp;` (the usual ADL idiom).

#include <cmath>
#include <optional>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/constants.hpp"
#include "hamilton/detail/half_angle.hpp"
#include "hamilton/quaternion.hpp"

namespace hamilton {

namespace detail {

/// Largest x² = |v|²/w² for which atan_ratio_series is used. The series is truncated after
/// x⁸/9, so the first omitted term x¹⁰/11 stays below a quarter ulp: x² ≤ 5e-4 for double
/// (x¹⁰/11 ≤ 2.9e-18), 1e-4 for long double (9.1e-22), 0.04 for float (9.3e-9). In rotation
/// angles θ = 2 atan x: θ < 0.045 (double), 0.02 (long double), 0.4 (float). Other scalars
/// (autodiff Jets over double) use double's limit.
template <class T>
struct AtanRatioSeriesLimit {
  static constexpr double value = 5e-4;
};
template <>
struct AtanRatioSeriesLimit<float> {
  static constexpr double value = 0.04;
};
template <>
struct AtanRatioSeriesLimit<long double> {
  static constexpr double value = 1e-4;
};

/// atan(x)/x from x² = x_sq, valid for x_sq ≤ AtanRatioSeriesLimit<T>::value:
///   atan(x)/x = Σ (−1)ⁿ x²ⁿ/(2n+1) = 1 − x²/3 + x⁴/5 − x⁶/7 + x⁸/9 − …
template <class T>
constexpr T atan_ratio_series(const T& x_sq) noexcept {
  const T& y = x_sq;
  return T(1) + y * (T(-1) / T(3) + y * (T(1) / T(5) + y * (T(-1) / T(7) + y * (T(1) / T(9)))));
}


/// a² + b² + c², the squared norm of a vector part (written out: no Eigen temporaries, and
/// the same rounding for every storage).
template <class A>
constexpr typename A::Scalar squared_norm_of_vec(const QuaternionBase<A>& q) noexcept {
  return q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
}

}  // namespace detail

// --- exp and log of general quaternions (2.8.1, exponential form) -----------------------

/// exp(q) = e^w (cos|v| + v̂ sin|v|) for any quaternion q = (w, v⃗); |exp(q)| = e^w.
/// For a pure q = (0, φ/2) this is from_rotation_vector(φ), bit for bit.
/// Near v⃗ = 0 (|v| ≤ 0.1 for double) cos|v| and sin|v|/|v| come from the polynomial of
/// detail::half_angle_terms: exact at v⃗ = 0, no sqrt or trig.
/// Bad input: zero q gives 1 (exp(0) = 1). NaN anywhere gives all-NaN. w > ln(max) (≈ 709.8
/// double, 88.7 float) overflows to ±Inf/NaN; w = −Inf gives 0; an infinite component of v⃗,
/// or |v| > sqrt(max) (|v|² overflows), gives NaN.
template <class A>
Quaternion<typename A::Scalar> exp(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  using std::exp;
  // half_angle_terms(θ²) = (cos(θ/2), sin(θ/2)/θ); with θ = 2|v|: (cos|v|, sin|v|/(2|v|)).
  const detail::HalfAngleTerms<T> h = detail::half_angle_terms(T(4) * detail::squared_norm_of_vec(q));
  const T ew = exp(q.w());
  const T s = T(2) * h.sin_half_over_angle * ew;  // e^w sin|v|/|v|
  return Quaternion<T>(ew * h.cos_half, s * q.x(), s * q.y(), s * q.z());
}

/// log(q) = ln|q| + v̂ atan2(|v|, w), the principal logarithm of any non-zero quaternion:
/// exp(log q) = q, and log(exp q) = q when |v| < π. The vector part has length in [0, π].
/// For a unit q it is the pure quaternion (0, θ/2 n̂) of the rotation by θ about n̂.
/// Near v⃗ = 0 with w > 0 the factor atan2(|v|, w)/|v| is (1/w)·atan_ratio_series(|v|²/w²):
/// exact at v⃗ = 0, no sqrt or trig, finite derivatives.
/// Branch cut: a negative real q = (w < 0, 0⃗) gives (ln|w|, π, 0, 0) (axis i, as std::log of
/// the complex w + 0i). Bad input: zero q gives (−Inf, 0, 0, 0) (ln 0 = −Inf, no direction);
/// NaN anywhere gives all-NaN; |q| > sqrt(max) or < sqrt(min) over/underflows |q|² so the
/// scalar part becomes ±Inf. checked_log reports these instead.
template <class A>
Quaternion<typename A::Scalar> log(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  using std::atan2;
  using std::log;
  using std::sqrt;
  const T w = q.w();
  const T n2v = detail::squared_norm_of_vec(q);
  const T w2 = w * w;
  const T scalar = log(w2 + n2v) / T(2);  // ln|q| = ½ ln|q|², no sqrt
  T f;                                    // atan2(|v|, w)/|v|
  if (w > T(0) && n2v <= T(detail::AtanRatioSeriesLimit<T>::value) * w2) {
    const T r = T(1) / w;  // one division: x² = |v|² r², f = atan(x)/x · r
    f = detail::atan_ratio_series(n2v * r * r) * r;
  } else if (n2v > T(0)) {
    const T nv = sqrt(n2v);
    f = atan2(nv, w) / nv;
  } else {
    // v⃗ = 0 with w ≤ 0 (the branch cut and the zero quaternion), or NaN.
    const T pad = n2v * T(0) + ((w < T(0)) ? T(0) : w * T(0));  // 0, or NaN when w or v⃗ is NaN
    const T angle = (w < T(0)) ? detail::pi<T>() : T(0);
    return Quaternion<T>(scalar, q.x() + pad + angle, q.y() + pad, q.z() + pad);
  }
  return Quaternion<T>(scalar, f * q.x(), f * q.y(), f * q.z());
}

/// log(q), or std::nullopt when q is zero, non-finite, or |q|² over/underflows (then ln|q|
/// would be ±Inf or NaN). The branch cut (negative real q) is not an error: see log.
template <class A>
std::optional<Quaternion<typename A::Scalar>> checked_log(const QuaternionBase<A>& q) noexcept {
  if (!is_finite(q) || !detail::has_invertible_norm(q)) return std::nullopt;
  return log(q);
}

/// pow(q, t) = exp(t log q), the principal power: |q|ᵗ (cos tα + n̂ sin tα), α = atan2(|v|, w).
/// For a unit q, the fractional rotation: by t·θ about the same axis n̂, following q's own
/// sign. For the shortest-path fraction of a rotation pass the canonical q (w ≥ 0, θ ≤ π);
/// pow(−q, t) turns the other way round (by t(2π − θ) about −n̂).
/// pow(q, 0) = 1 exactly, pow(q, 1) = q and pow(q, −1) = q⁻¹ up to rounding.
/// Non-unit q: the norm is raised to the power t as well (|pow(q, t)| = |q|ᵗ).
/// Bad input: negative real q follows log's branch cut (pow(−1, ½) = i). Zero q: 0 for t > 0,
/// NaN for t = 0 (0·ln 0), all-Inf/NaN for t < 0. NaN in q or t gives NaN.
template <class A>
Quaternion<typename A::Scalar> pow(const QuaternionBase<A>& q, const typename A::Scalar& t) noexcept {
  return exp(log(q) * t);
}

// --- Rotation vectors (2.7.4, 2.7.5) -------------------------------------------------------

/// The unit quaternion of the rotation vector φ = θ n̂ (rotation by θ = |φ| about n̂):
///   exp(φ/2) = cos(θ/2) + (sin(θ/2)/θ) φ,
/// the quaternion-loop step q_{k+1} = q_k ⊗ from_rotation_vector(ω dt) (lecture 2.7.5).
/// Through detail::half_angle_terms: for θ below 0.2 rad (double; 0.5 float, 0.09 long double)
/// both terms are a polynomial in θ², exact to the last bit, no sqrt or trig, and the Jacobian
/// at φ = 0 is the exact ½[0; I]. Unit to within 2ε for every θ (tests/test_exponential.cpp).
/// The sign is exp's: w = cos(θ/2) ≥ 0 for θ ≤ π (the range to_rotation_vector returns), w < 0
/// for π < θ < 3π (still the same rotation; canonicalise if needed). Not wrapped, so the map is
/// smooth for every φ.
/// Bad input: φ = 0 gives the identity exactly; NaN or Inf components give all-NaN;
/// |φ| > sqrt(max) (θ² overflows) gives NaN.
/// Declared `inline` so that g++ inlines it into the quaternion loop: as a plain template it was
/// sometimes called out of line there, with φ passed through memory (measured 2.6x slower float
/// coning updates in bench_quaternion_loop).
template <class VectorDerived>
inline Quaternion<typename VectorDerived::Scalar> from_rotation_vector(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  using T = typename VectorDerived::Scalar;
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: a rotation vector has 3 components");
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const detail::HalfAngleTerms<T> h = detail::half_angle_terms(x * x + y * y + z * z);
  const T& s = h.sin_half_over_angle;
  return Quaternion<T>(h.cos_half, s * x, s * y, s * z);
}

/// The rotation vector θ n̂ of a unit quaternion, with θ ∈ [0, π]: the canonical sign is taken
/// first (q and −q give the same vector), then θ = 2 atan2(|v|, |w|) and n̂ = sgn(w) v⃗/|v|
/// (sgn(±0) = +1).
/// Small angles (x = |v|/|w| with x² ≤ AtanRatioSeriesLimit: θ < 0.045 rad for double) use
///   φ = (2/w) v⃗ · atan_ratio_series(|v|²/w²)
/// (the sign of w does the canonicalisation): exact at the identity, relative accuracy of a
/// few ε down to θ = 0, finite derivatives there (∂φ/∂v⃗ = 2I at the identity). At exactly
/// θ = π (w = ±0) the axis sign is the one v⃗ has (π n̂ and −π n̂ are the same rotation).
/// Non-unit q: the angle and axis are scale-invariant, so the result is the rotation vector of
/// q/|q| (no normalisation needed). Bad input: zero q gives all-NaN; NaN anywhere gives
/// all-NaN; an infinite component of v⃗ gives NaN in that component (0 in the finite ones);
/// an infinite w with finite v⃗ (the identity's direction) gives 0.
/// checked_to_rotation_vector reports all of these instead.
template <class A>
Eigen::Matrix<typename A::Scalar, 3, 1> to_rotation_vector(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  using std::abs;
  using std::atan;
  using std::sqrt;
  const T w = q.w();
  const T n2v = detail::squared_norm_of_vec(q);
  const T w2 = w * w;
  T f;  // φ = f v⃗
  if (n2v <= T(detail::AtanRatioSeriesLimit<T>::value) * w2) {
    const T r = T(2) / w;  // one division: x² = |v|²/w² = |v|² r²/4, f = 2 atan(x)/x / w
    f = detail::atan_ratio_series(n2v * r * r / T(4)) * r;
  } else {
    const T nv = sqrt(n2v);
    // atan2(|v|, |w|) = atan(|v|/|w|) (|v|/0 = +Inf gives π/2): one rounding more in the
    // ratio, not amplified by atan (condition ≤ 1), and 1.5–2× cheaper than atan2 in glibc.
    const T sign = (w < T(0)) ? T(-1) : T(1);
    f = sign * T(2) * atan(nv / abs(w)) / nv;
  }
  return Eigen::Matrix<T, 3, 1>(f * q.x(), f * q.y(), f * q.z());
}

/// to_rotation_vector(q), or std::nullopt when q is zero, non-finite, or |q|² over/underflows.
template <class A>
std::optional<Eigen::Matrix<typename A::Scalar, 3, 1>> checked_to_rotation_vector(const QuaternionBase<A>& q) noexcept {
  if (!is_finite(q) || !detail::has_invertible_norm(q)) return std::nullopt;
  return to_rotation_vector(q);
}

}  // namespace hamilton
