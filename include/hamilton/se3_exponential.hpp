#pragma once
// The exponential map of SE(3) on (unit quaternion, translation), for pose integration from
// body twists, pose differences, and screw interpolation.
//
// Twist ordering: ξ = (ρ, φ), **linear first, then angular** (as Sophus and manif), a
// 6-vector. With θ = |φ| (Sola, Deray, Atchuthan 2018, "A micro Lie theory for state
// estimation in robotics", eqs. 172–174; Barfoot, "State Estimation for Robotics", §7.1.3):
//   exp(ξ) = (exp(φ/2), V(φ) ρ),   V(φ) = I + A [φ]× + B [φ]×²,
//   A = (1 − cos θ)/θ² = 2 (sin(θ/2)/θ)²,   B = (θ − sin θ)/θ³,
//   log(q, t) = (V(φ)⁻¹ t, φ),   φ = to_rotation_vector(q) (θ ∈ [0, π]),
//   V(φ)⁻¹ = I − ½ [φ]× + D [φ]×²,   D = (1 − (θ/2) cot(θ/2))/θ².
// For a body twist ξ_b (linear velocity v_b, angular velocity ω_b in the body frame, constant
// over dt) the pose T_nb advances as T_nb(t + dt) = T_nb(t) * exp(ξ_b dt): right_plus.
// Small angles: B and D are even polynomials in θ² below per-type limits (truncation below a
// quarter ulp), A comes from detail::half_angle_terms (exact, no cancellation); so both maps
// are accurate to a few ε (relative to |ρ| and |t|) from θ = 0 to π, exact at θ = 0, and smooth
// for autodiff scalars.

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/half_angle.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/rigid_transform.hpp"

namespace hamilton {

/// A twist ξ = (ρ, φ): linear part first (ρ, in the translation's unit), angular part second
/// (φ, rad).
template <class T>
using Twist = Eigen::Matrix<T, 6, 1>;

namespace detail {

/// Largest θ² below which B(θ) = (θ − sin θ)/θ³ is the polynomial (7 terms; the first omitted
/// term θ¹⁴/17! stays under a quarter ulp of B ≥ 1/6 − θ²/120): 0.25 double, 0.1 long double,
/// 1 float. Other scalars use double's limit.
template <class T>
struct Se3SeriesLimit {
  static constexpr double b = 0.25;   ///< limit for B
  static constexpr double d = 0.25;   ///< limit for D (6 terms; omitted ≈ 1.3e-11 θ¹²)
};
/// Limits for float.
template <>
struct Se3SeriesLimit<float> {
  static constexpr double b = 1.0;  ///< limit for B
  static constexpr double d = 1.0;  ///< limit for D
};
/// Limits for long double (64-bit mantissa).
template <>
struct Se3SeriesLimit<long double> {
  static constexpr double b = 0.1;   ///< limit for B
  static constexpr double d = 0.02;  ///< limit for D
};

/// B(θ) = (θ − sin θ)/θ³ = Σ (−1)ⁿ θ²ⁿ/(2n + 3)! from x = θ² (polynomial below the limit).
template <class T>
[[nodiscard]] T se3_b(const T& x) noexcept {
  using std::sin;
  using std::sqrt;
  if (x <= T(Se3SeriesLimit<T>::b)) {
    return T(1) / T(6) +
           x * (T(-1) / T(120) +
                x * (T(1) / T(5040) +
                     x * (T(-1) / T(362880) +
                          x * (T(1) / T(39916800) + x * (T(-1) / T(6227020800.0) + x * (T(1) / T(1307674368000.0)))))));
  }
  const T theta = sqrt(x);
  return (theta - sin(theta)) / (x * theta);
}

/// D(θ) = (1 − (θ/2) cot(θ/2))/θ² = Σ |B₂ₙ| θ²ⁿ⁻²/(2n)! (Bernoulli numbers), from x = θ² and
/// the half-angle cosine and sine (w = cos(θ/2) ≥ 0, s = sin(θ/2) > 0) in the trig branch.
template <class T>
[[nodiscard]] T se3_d(const T& x, const T& theta, const T& w, const T& s) noexcept {
  if (x <= T(Se3SeriesLimit<T>::d)) {
    return T(1) / T(12) +
           x * (T(1) / T(720) +
                x * (T(1) / T(30240) + x * (T(1) / T(1209600) + x * (T(1) / T(47900160) + x * (T(691) / T(1307674368000.0))))));
  }
  return (T(1) - (theta / T(2)) * (w / s)) / x;
}

}  // namespace detail

/// exp(ξ): the rigid transform of the twist ξ = (ρ, φ) (linear first), (exp(φ/2), V(φ) ρ), with
/// V(φ) ρ = ρ + A φ × ρ + B φ × (φ × ρ) (Sola et al. 2018 eq. 174, Barfoot §7.1.3). The
/// rotation is from_rotation_vector(φ) (not canonicalised, smooth for every φ).
/// Accuracy: a few ε from θ = 0 to beyond π (tests/test_se3_exponential.cpp). ξ = 0 gives the
/// identity exactly. NaN/Inf: NaN.
/// @param xi the twist (any Eigen 6-vector expression)
/// @return exp(ξ)
template <class VectorDerived>
[[nodiscard]] inline RigidTransform<typename VectorDerived::Scalar> from_twist(
    const Eigen::MatrixBase<VectorDerived>& xi) noexcept {
  using T = typename VectorDerived::Scalar;
  static_assert(VectorDerived::SizeAtCompileTime == 6, "hamilton: a twist has 6 components (rho, phi)");
  const Twist<T> x = xi;
  const Vector3<T> rho = x.template head<3>();
  const Vector3<T> phi = x.template tail<3>();
  const T theta_sq = phi.squaredNorm();
  const detail::HalfAngleTerms<T> h = detail::half_angle_terms(theta_sq);
  const T& s = h.sin_half_over_angle;
  const T a = T(2) * s * s;
  const T b = detail::se3_b(theta_sq);
  const Vector3<T> c1 = phi.cross(rho);
  const Vector3<T> c2 = phi.cross(c1);
  return RigidTransform<T>(Quaternion<T>(h.cos_half, s * phi.x(), s * phi.y(), s * phi.z()), rho + a * c1 + b * c2);
}

/// log(T): the twist ξ = (ρ, φ) (linear first) with from_twist(ξ) = T, φ = to_rotation_vector(q)
/// (θ ∈ [0, π], the canonical sign: q and −q give the same twist) and ρ = V(φ)⁻¹ t =
/// t − ½ φ × t + D φ × (φ × t) (Sola et al. 2018 eq. 173; Barfoot §7.1.3). At θ = π exactly
/// the sign of φ is the one of q's vector part (both are the same rotation).
/// Non-unit q: the rotation vector is scale-free (that of q/|q|). Zero q or NaN: NaN.
/// @param T the transform
/// @return the twist
template <class A>
[[nodiscard]] inline Twist<typename A::Scalar> to_twist(const RigidTransformBase<A>& T) noexcept {
  using S = typename A::Scalar;
  using std::abs;
  using std::sqrt;
  const QuaternionMap<const S> q = T.rotation();
  const Vector3<S> phi = to_rotation_vector(q);
  const S theta_sq = phi.squaredNorm();
  const S d = detail::se3_d(theta_sq, sqrt(theta_sq), abs(q.w()), sqrt(detail::vec_squared_norm(q)));
  const Vector3<S> t = T.translation();
  const Vector3<S> c1 = phi.cross(t);
  const Vector3<S> c2 = phi.cross(c1);
  const Vector3<S> rho = t - c1 / S(2) + d * c2;
  Twist<S> xi;  // by coefficient: a comma initializer from 3-vectors trips g++ 12's -Warray-bounds for float
  xi(0) = rho.x();
  xi(1) = rho.y();
  xi(2) = rho.z();
  xi(3) = phi.x();
  xi(4) = phi.y();
  xi(5) = phi.z();
  return xi;
}

/// Pose integration with a body twist: T ⊕ ξ = T * exp(ξ) (right perturbation, the library's
/// default). For T_nb and ξ = (v_b, ω_b) dt with v_b, ω_b constant in the body frame over dt,
/// this is the exact pose after dt.
/// @param T the pose (unit rotation)
/// @param xi the body-frame twist increment (ρ, φ)
/// @return T * from_twist(xi)
template <class A, class VectorDerived>
[[nodiscard]] inline RigidTransform<typename A::Scalar> right_plus(const RigidTransformBase<A>& T,
                                                                   const Eigen::MatrixBase<VectorDerived>& xi) noexcept {
  return T * from_twist(xi);
}

/// The body-frame difference Y ⊖ X = log(X⁻¹ Y), so that right_plus(X, right_minus(Y, X)) = Y.
/// @param Y the later / target pose
/// @param X the reference pose
/// @return the twist (ρ, φ), θ ∈ [0, π]
template <class A, class B>
[[nodiscard]] inline Twist<typename A::Scalar> right_minus(const RigidTransformBase<A>& Y,
                                                           const RigidTransformBase<B>& X) noexcept {
  return to_twist(relative_transform(X, Y));
}

/// Screw linear interpolation on transforms: a * exp(s log(a⁻¹ b)), the constant-twist
/// (helical) motion from a (s = 0) to b (s = 1): the rotation turns about a fixed screw axis
/// while translating along it, both at constant speed (Kavan et al. 2008's ScLERP, which is
/// this on dual quaternions). Shortest path (the relative rotation angle is in [0, π]).
/// The ends are exact: s = 0 returns a and s = 1 returns b, bit for bit (also when the twist of a
/// huge relative translation overflows). At a relative half turn the screw direction is the one
/// of the relative quaternion's vector part. Unit rotations; NaN propagates. Range: the relative
/// twist must be finite (translations below about max/4 of T); beyond it, and for s so large that
/// s·twist overflows, the result is non-finite.
/// @param a the transform at s = 0
/// @param b the transform at s = 1
/// @param s the interpolation parameter (outside [0, 1]: extrapolation along the same screw)
/// @return the interpolated transform
template <class A, class B>
[[nodiscard]] inline RigidTransform<typename A::Scalar> sclerp(const RigidTransformBase<A>& a,
                                                               const RigidTransformBase<B>& b,
                                                               const typename A::Scalar& s) noexcept {
  using S = typename A::Scalar;
  if constexpr (std::is_floating_point_v<S>) {  // not for autodiff scalars: d/ds must survive at the ends
    if (s == S(0)) return RigidTransform<S>(a);
    if (s == S(1)) return RigidTransform<S>(b);
  }
  return a * from_twist(Twist<S>(s * to_twist(relative_transform(a, b))));
}

}  // namespace hamilton
