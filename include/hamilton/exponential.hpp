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

#include "hamilton/detail/config.hpp"  // first: the C++17 check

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
[[nodiscard]] constexpr T atan_ratio_series(const T& x_sq) noexcept {
  const T& y = x_sq;
  return T(1) + y * (T(-1) / T(3) + y * (T(1) / T(5) + y * (T(-1) / T(7) + y * (T(1) / T(9)))));
}


/// a² + b² + c², the squared norm of a vector part (written out: no Eigen temporaries, and
/// the same rounding for every storage).
template <class A>
[[nodiscard]] constexpr typename A::Scalar squared_norm_of_vec(const QuaternionBase<A>& q) noexcept {
  return q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
}

/// The rare branch of exp_half_angle_terms: θ² overflowing with finite components (θ from the
/// vector scaled by a power of two), or NaN/Inf components (NaN). Out of line on purpose.
template <class T>
[[nodiscard]] HalfAngleTerms<T> exp_half_angle_terms_overflow(const T& angle_sq, const T& x, const T& y, const T& z,
                                                              const T& k) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T m = max_magnitude(T(0), x, y, z);
  if (!(m > T(0) && m <= largest_finite<T>())) return half_angle_trig(angle_sq);  // NaN/Inf: NaN
  const Rescale<T> r = rescale_by(m);
  const T xs = r(x), ys = r(y), zs = r(z);
  const T half = r.up(sqrt(xs * xs + ys * ys + zs * zs)) * (k / T(2));  // θ/2 = (k/2)|(x, y, z)|
  return {cos(half), sin(half) / (T(2) * half)};
}

/// (cos(θ/2), sin(θ/2)/θ) for θ = k·|(x, y, z)|, θ² = angle_sq (k = 1: a rotation vector, k = 2:
/// exp's vector part): detail::half_angle_terms with two range fixes on the trigonometric
/// branch, which the step angles of a fast loop never take: cos(θ/2) ≥ 0 for θ ≤ π (raised to
/// +0 where it rounds negative, up to a rounding slack of 8ε on θ²: the computed θ² of a vector
/// with |φ| ≤ π can exceed π², and T's rounded π exceeds π in float), and θ² overflowing. The
/// polynomial and trigonometric branches are inline (uniformly random angles take the second
/// 94 % of the time); only the overflow is a call.
template <class T>
[[nodiscard]] inline HalfAngleTerms<T> exp_half_angle_terms(const T& angle_sq, const T& x, const T& y, const T& z,
                                                            const T& k) noexcept {
  if (angle_sq <= T(HalfAngleSeriesLimit<T>::value)) return half_angle_series(angle_sq);
  if (!(angle_sq <= largest_finite<T>())) return exp_half_angle_terms_overflow(angle_sq, x, y, z, k);
  HalfAngleTerms<T> h = half_angle_trig(angle_sq);
  const bool rounds_negative =
      h.cos_half < T(0) && angle_sq <= pi<T>() * pi<T>() * (T(1) + T(8) * T(Eigen::NumTraits<T>::epsilon()));
  h.cos_half = rounds_negative ? T(0) : h.cos_half;
  return h;
}

/// A quiet NaN made from the components, for any scalar: (w − w) + (x − x) + … is NaN
/// exactly when a component is NaN or Inf (callers pass only such quaternions).
template <class T>
[[nodiscard]] T nan_from(const T& w, const T& x, const T& y, const T& z) noexcept {
  return ((w - w) + (x - x)) + ((y - y) + (z - z));
}

/// log(q) for q = (w, x, y, z) with |q|² = n2 a normal number (n2v = |q⃗|², w2 = w²).
template <class T>
[[nodiscard]] inline Quaternion<T> log_of_normal(const T& w, const T& x, const T& y, const T& z, const T& n2v,
                                                 const T& w2, const T& n2) noexcept {
  using std::abs;
  using std::atan2;
  using std::log;
  using std::sqrt;
  const T scalar = log(n2) / T(2);  // ln|q| = ½ ln|q|², no sqrt
  T f;                              // atan2(|v|, w)/|v|
  if (w > T(0) && n2v <= T(AtanRatioSeriesLimit<T>::value) * w2) {
    const T r = T(1) / w;  // one division: x² = |v|² r², f = atan(x)/x · r
    f = atan_ratio_series(n2v * r * r) * r;
  } else if (n2v >= smallest_normal<T>()) {
    const T nv = sqrt(n2v);
    f = atan2(nv, w) / nv;
  } else {
    // Rare: w < 0 and |q⃗|² subnormal or zero (next to −|q|). Direction from q⃗ scaled by a
    // power of two; q⃗ = 0 is the branch cut, axis +i.
    const T m = max_magnitude(T(0), x, y, z);
    if (m == T(0)) return Quaternion<T>(scalar, pi<T>(), T(0), T(0));
    const Rescale<T> s = rescale_by(m);
    const T xs = s(x), ys = s(y), zs = s(z);
    const T ns = sqrt(xs * xs + ys * ys + zs * zs);  // in [1, √3)
    const T g = atan2(s.up(ns), w) / ns;              // the angle over |q⃗ scaled|
    return Quaternion<T>(scalar, g * xs, g * ys, g * zs);
  }
  return Quaternion<T>(scalar, f * x, f * y, f * z);
}

/// log(q) when |q|² is not a normal number: zero, NaN/Inf, or |q| beyond √max or below √min.
template <class T>
[[nodiscard]] Quaternion<T> log_rescaled(const T& w, const T& x, const T& y, const T& z) noexcept {
  using std::isfinite;
  using std::log;
  using std::sqrt;
  if (!isfinite(x) || !isfinite(y) || !isfinite(z) || !(isfinite(w) || w == w)) {  // NaN, or Inf in q⃗
    const T nan = nan_from(w, x, y, z);
    return Quaternion<T>(nan, nan, nan, nan);
  }
  if (!isfinite(w)) {  // ±Inf w, finite q⃗: the limits ln|q| = +Inf, angle atan2(|v|, ±Inf) = 0 or π
    const T inf = w > T(0) ? w : T(-w);
    if (w > T(0)) return Quaternion<T>(inf, T(0), T(0), T(0));
    const T mv = max_magnitude(T(0), x, y, z);
    if (mv == T(0)) return Quaternion<T>(inf, pi<T>(), T(0), T(0));  // the branch cut's axis
    const Rescale<T> s = rescale_by(mv);
    const T xs = s(x), ys = s(y), zs = s(z);
    const T g = pi<T>() / sqrt(xs * xs + ys * ys + zs * zs);
    return Quaternion<T>(inf, g * xs, g * ys, g * zs);
  }
  const T m = max_magnitude(w, x, y, z);
  if (m == T(0)) return Quaternion<T>(log(m), T(0), T(0), T(0));  // ln 0 = −Inf, no direction
  const Rescale<T> s = rescale_by(m);
  const T ws = s(w), xs = s(x), ys = s(y), zs = s(z);
  const T n2v = xs * xs + ys * ys + zs * zs, w2 = ws * ws;
  Quaternion<T> r = log_of_normal(ws, xs, ys, zs, n2v, w2, w2 + n2v);  // |q scaled|² in [1, 16)
  r.w() += s.log_scale();
  return r;
}

/// to_rotation_vector for q = (w, x, y, z) with |q|² a normal number (n2v = |q⃗|², w2 = w²).
template <class T>
[[nodiscard]] inline Eigen::Matrix<T, 3, 1> rotation_vector_of_normal(const T& w, const T& x, const T& y, const T& z,
                                                                      const T& n2v, const T& w2) noexcept {
  using std::abs;
  using std::atan;
  using std::sqrt;
  T f;  // φ = f v⃗
  if (n2v <= T(AtanRatioSeriesLimit<T>::value) * w2) {
    const T r = T(2) / w;  // one division: x² = |v|²/w² = |v|² r²/4, f = 2 atan(x)/x / w
    f = atan_ratio_series(n2v * r * r / T(4)) * r;
  } else {
    const T nv = sqrt(n2v);
    // atan2(|v|, |w|) = atan(|v|/|w|) (|v|/0 = +Inf gives π/2): one rounding more in the
    // ratio, not amplified by atan (condition ≤ 1), and 1.5–2× cheaper than atan2 in glibc.
    const T sign = (w < T(0)) ? T(-1) : T(1);
    f = sign * T(2) * atan(nv / abs(w)) / nv;
  }
  return Eigen::Matrix<T, 3, 1>(f * x, f * y, f * z);
}

/// to_rotation_vector when |q|² is not a normal number: zero or NaN/Inf (all-NaN), else q
/// scaled by a power of two (the rotation vector is scale-free).
template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> rotation_vector_rescaled(const T& w, const T& x, const T& y, const T& z) noexcept {
  using std::isfinite;
  const T m = max_magnitude(w, x, y, z);
  if (!isfinite(x) || !isfinite(y) || !isfinite(z) || !(w == w) || m == T(0)) {  // NaN, Inf in q⃗, zero
    const T nan = nan_from(w, x, y, z) + (m == T(0) ? T(0) / m : T(0));  // zero: 0/0
    return Eigen::Matrix<T, 3, 1>(nan, nan, nan);
  }
  if (!isfinite(w)) return Eigen::Matrix<T, 3, 1>::Zero();  // ±Inf w, finite q⃗: the identity's direction
  const Rescale<T> s = rescale_by(m);
  const T ws = s(w), xs = s(x), ys = s(y), zs = s(z);
  return rotation_vector_of_normal(ws, xs, ys, zs, xs * xs + ys * ys + zs * zs, ws * ws);
}

}  // namespace detail

// --- exp and log of general quaternions (2.8.1, exponential form) -----------------------

/// exp(q) = e^w (cos|v| + v̂ sin|v|) for any quaternion q = (w, v⃗); |exp(q)| = e^w.
/// For a pure q = (0, φ/2) this is from_rotation_vector(φ), bit for bit.
/// Near v⃗ = 0 (|v| ≤ 0.1 for double) cos|v| and sin|v|/|v| come from the polynomial of
/// detail::half_angle_terms: exact at v⃗ = 0, no sqrt or trig.
/// Range: every finite v⃗ (when 4|v|² overflows, |v| comes from v⃗ scaled by a power of two;
/// cos|v| and sin|v| of such arguments are exact but meaningless as rotations). cos|v| is
/// raised to +0 where it rounds negative for |v| ≤ π/2, as in from_rotation_vector.
/// Bad input: zero q gives 1 (exp(0) = 1). NaN anywhere gives all-NaN. w > ln(max) (≈ 709.8
/// double, 88.7 float) overflows to ±Inf/NaN; w = −Inf gives 0; an infinite component of v⃗
/// gives NaN.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return exp(q).
template <class A>
[[nodiscard]] inline Quaternion<typename A::Scalar> exp(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  using std::exp;
  // (cos(θ/2), sin(θ/2)/θ) with θ = 2|v|: (cos|v|, sin|v|/(2|v|)).
  const detail::HalfAngleTerms<T> h =
      detail::exp_half_angle_terms(T(4) * detail::squared_norm_of_vec(q), q.x(), q.y(), q.z(), T(2));
  const T ew = exp(q.w());
  const T s = T(2) * h.sin_half_over_angle * ew;  // e^w sin|v|/|v|
  return Quaternion<T>(ew * h.cos_half, s * q.x(), s * q.y(), s * q.z());
}

/// log(q) = ln|q| + v̂ atan2(|v|, w), the principal logarithm of any non-zero quaternion:
/// exp(log q) = q, and log(exp q) = q when |v| < π. The vector part has length in [0, π].
/// For a unit q it is the pure quaternion (0, θ/2 n̂) of the rotation by θ about n̂.
/// Near v⃗ = 0 with w > 0 the factor atan2(|v|, w)/|v| is (1/w)·atan_ratio_series(|v|²/w²):
/// exact at v⃗ = 0, no sqrt or trig, finite derivatives.
/// Range: every finite non-zero q. Two rare, well-predicted branches keep it accurate at the
/// ends of the range: |q|² not a normal number (|q| above √max ≈ 1.3e154 or below √min ≈
/// 1.5e-154 in double; 1.8e19 and 1.1e-19 in float): q is scaled by a power of two 2^e and
/// e ln 2 added to the scalar part; w < 0 with |q⃗|² subnormal or zero (q next to −|q|, e.g.
/// (−1, 1e-22, 0, 0) in float): the direction comes from q⃗ scaled by a power of two, so the
/// vector part is π along q⃗'s own direction.
/// Branch cut: a negative real q = (w < 0, 0⃗) gives (ln|w|, π, 0, 0) (axis i, as std::log of
/// the complex w + 0i). Bad input: zero q gives (−Inf, 0, 0, 0) (ln 0 = −Inf, no direction);
/// a NaN anywhere, or an Inf in q⃗, gives all-NaN; an infinite w with finite q⃗ gives the
/// limits: (+Inf, 0, 0, 0) for +Inf, (+Inf, π q⃗/|q⃗|) for −Inf (π i for q⃗ = 0).
/// checked_log reports these, and also |q|² over/underflowing, instead.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return log(q).
template <class A>
[[nodiscard]] inline Quaternion<typename A::Scalar> log(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  const T w = q.w();
  const T n2v = detail::squared_norm_of_vec(q);
  const T w2 = w * w;
  const T n2 = w2 + n2v;
  if (detail::in_normal_range(n2)) return detail::log_of_normal(w, q.x(), q.y(), q.z(), n2v, w2, n2);
  return detail::log_rescaled(w, q.x(), q.y(), q.z());
}

/// log(q), or std::nullopt when q is zero, non-finite, or |q|² over/underflows (then ln|q|
/// would be ±Inf or NaN). The branch cut (negative real q) is not an error: see log.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return log(q), or std::nullopt.
template <class A>
[[nodiscard]] std::optional<Quaternion<typename A::Scalar>> checked_log(const QuaternionBase<A>& q) noexcept {
  if (!is_finite(q) || !detail::has_invertible_norm(q)) return std::nullopt;
  return log(q);
}

/// pow(q, t) = exp(t log q), the principal power: |q|ᵗ (cos tα + n̂ sin tα), α = atan2(|v|, w).
/// For a unit q, the fractional rotation: by t·θ about the same axis n̂, following q's own
/// sign. For the shortest-path fraction of a rotation pass the canonical q (w ≥ 0, θ ≤ π);
/// pow(−q, t) turns the other way round (by t(2π − θ) about −n̂).
/// pow(q, 0) = 1 exactly, pow(q, 1) = q and pow(q, −1) = q⁻¹ up to rounding.
/// Non-unit q: the norm is raised to the power t as well (|pow(q, t)| = |q|ᵗ).
/// pow(q, 0) = 1 for every finite non-zero q (log q is finite there, however large or small q).
/// Bad input: negative real q follows log's branch cut (pow(−1, ½) = i). Zero q: 0 for t > 0,
/// NaN for t = 0 (0·ln 0), all-Inf/NaN for t < 0. NaN or Inf in q, NaN in t: NaN.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @param t the real exponent
/// @return q^t = exp(t log q).
template <class A>
[[nodiscard]] inline Quaternion<typename A::Scalar> pow(const QuaternionBase<A>& q, const typename A::Scalar& t) noexcept {
  return exp(log(q) * t);
}

// --- Rotation vectors (2.7.4, 2.7.5) -------------------------------------------------------

/// The unit quaternion of the rotation vector φ = θ n̂ (rotation by θ = |φ| about n̂):
///   exp(φ/2) = cos(θ/2) + (sin(θ/2)/θ) φ,
/// the quaternion-loop step q_{k+1} = q_k ⊗ from_rotation_vector(ω dt) (lecture 2.7.5).
/// Through detail::half_angle_terms: for θ below 0.2 rad (double; 0.5 float, 0.09 long double)
/// both terms are a polynomial in θ², exact to the last bit, no sqrt or trig, and the Jacobian
/// at φ = 0 is the exact ½[0; I]. Unit to within 2ε for every θ (tests/test_exponential.cpp).
/// The sign is exp's: w = cos(θ/2) ≥ 0 for θ ≤ π (the range to_rotation_vector returns, T's
/// rounded π included), w < 0 for π < θ < 3π (still the same rotation; canonicalise if needed).
/// Where cos(θ/2) rounds negative for θ ≤ π (the computed θ² of a vector with |φ| ≤ π can
/// exceed π² by a few ε; float's rounded π exceeds π) w is +0: within 8ε of π² on θ², one
/// test on the slow branch only. Not wrapped, so the map is smooth for every φ.
/// Range: every finite φ (|φ|² overflowing: θ from φ scaled by a power of two).
/// Bad input: φ = 0 gives the identity exactly; NaN or Inf components give all-NaN.
/// Declared `inline` so that g++ inlines it into the quaternion loop: as a plain template it was
/// sometimes called out of line there, with φ passed through memory (measured 2.6x slower float
/// coning updates in bench_quaternion_loop).
/// @param phi the rotation vector φ (rad): axis times angle
/// @return exp(φ/2), a unit quaternion.
template <class VectorDerived>
[[nodiscard]] inline Quaternion<typename VectorDerived::Scalar> from_rotation_vector(
    const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  using T = typename VectorDerived::Scalar;
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: a rotation vector has 3 components");
  const auto& p = phi.derived();
  const T x = p.coeff(0), y = p.coeff(1), z = p.coeff(2);
  const detail::HalfAngleTerms<T> h = detail::exp_half_angle_terms(x * x + y * y + z * z, x, y, z, T(1));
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
/// q/|q| (no normalisation needed), for every finite non-zero scale: when |q|² is not a normal
/// number (|q| above √max ≈ 1.3e154 or below √min ≈ 1.5e-154 in double) q is first scaled by a
/// power of two (one well-predicted branch). Bad input: zero q, a NaN anywhere and an Inf in q⃗
/// give all-NaN; an infinite w with finite q⃗ (the identity's direction) gives 0.
/// checked_to_rotation_vector reports all of these instead.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return φ = θ â with θ ∈ [0, π] (rad).
template <class A>
[[nodiscard]] inline Eigen::Matrix<typename A::Scalar, 3, 1> to_rotation_vector(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  const T w = q.w();
  const T n2v = detail::squared_norm_of_vec(q);
  const T w2 = w * w;
  if (detail::in_normal_range(w2 + n2v)) return detail::rotation_vector_of_normal(w, q.x(), q.y(), q.z(), n2v, w2);
  return detail::rotation_vector_rescaled(w, q.x(), q.y(), q.z());
}

/// to_rotation_vector(q), or std::nullopt when q is zero, non-finite, or |q|² over/underflows.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return to_rotation_vector(q), or std::nullopt.
template <class A>
[[nodiscard]] std::optional<Eigen::Matrix<typename A::Scalar, 3, 1>> checked_to_rotation_vector(const QuaternionBase<A>& q) noexcept {
  if (!is_finite(q) || !detail::has_invertible_norm(q)) return std::nullopt;
  return to_rotation_vector(q);
}

}  // namespace hamilton
