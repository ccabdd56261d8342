#pragma once
// Spherical quadrangle interpolation (Shoemake, "Animating rotation with quaternion curves",
// SIGGRAPH 1985, and his 1987 course notes "Quaternion calculus and fast animation"):
//   squad(q0, s0, s1, q1, u) = slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2u(1 − u)),  u ∈ [0, 1]
// between keys q0, q1 with inner control points s0 (after q0) and s1 (before q1). Uniform keys:
//   sᵢ = qᵢ ⊗ Exp(−(Lᵢ⁺ + Lᵢ⁻)/4),   Lᵢ⁺ = Log(qᵢ* ⊗ qᵢ₊₁),   Lᵢ⁻ = Log(qᵢ* ⊗ qᵢ₋₁)
// (Exp, Log: rotation vectors, from_rotation_vector / to_rotation_vector), which gives the body
// rate (Lᵢ⁺ − Lᵢ⁻)/2 per unit u on both sides of qᵢ: C¹ for equal key spacing only.
//
// Unequal key times (squad_control_points): the control points are derived here from squad's
// exact end derivatives, ω_b(u = 0) = L₀₁ + 2 Log(q0* ⊗ s0) and ω_b(u = 1) = L₀₁ − 2 Log(q1* ⊗ s1)
// per unit u (h(u) = 2u(1 − u) has h' = ±2 at the ends, and slerp(a, b, h) = a ⊗ (a* ⊗ b)^h), so
// that the body rate ωᵢ (rad/s) is the same on both sides of qᵢ. ωᵢ is the three-point (Bessel,
// parabolic) tangent, exact for a rotation about a fixed axis whose angle is quadratic in time:
//   ωᵢ = (Δᵢ₋ v⁺ + Δᵢ₊ v⁻)/(Δᵢ₋ + Δᵢ₊),   v⁺ = Lᵢ⁺/Δᵢ₊,   v⁻ = −Lᵢ⁻/Δᵢ₋
//   sᵢ⁺ = qᵢ ⊗ Exp((Δᵢ₊ ωᵢ − Lᵢ⁺)/2)      (s0 of the segment after qᵢ)
//   sᵢ⁻ = qᵢ ⊗ Exp(−(Δᵢ₋ ωᵢ + Lᵢ⁻)/2)     (s1 of the segment before qᵢ)
// For Δᵢ₋ = Δᵢ₊ both equal Shoemake's sᵢ. (Non-uniform variants in the literature weight the two
// logarithms differently; this one follows from squad's end derivatives, is C¹ in time by
// construction, and tests/test_squad.cpp checks that numerically and with exact derivatives.)
//
// Signs: q and −q are one rotation. The control-point helpers use only rotation vectors of
// relative rotations (sign-free, shortest path, |L| ≤ π) and return sᵢ on qᵢ's side of S³ (while
// the offset from qᵢ is below a half turn: always for Shoemake's points). squad
// takes q0's sign: when q0·q1 < 0 it uses −q1 and −s1 (s1 lies on q1's side), so the path is the
// short one whatever the keys' signs; the inner slerps then follow the great circles as given.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/constants.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

namespace detail {

/// a ⊗ (a* ⊗ b)^u along the great circle of the signs given (no shortest-path flip): the
/// library's slerp for a·b ≥ 0, the textbook formula on the long arc otherwise. b = −a exactly
/// (the same rotation; no circle is defined, reachable only through a half-turn segment) takes
/// slerp's short path, which stays at a.
template <class T>
[[nodiscard]] inline Quaternion<T> slerp_as_given(const Quaternion<T>& a, const Quaternion<T>& b, const T& u) noexcept {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T d = a.dot(b);
  if (!(d < T(0))) return slerp(a, b, u);  // no flip happens there (NaN too: propagates)
  Quaternion<T> v = b - a * d;             // sin θ ê, θ = atan2(|v|, d) ∈ (π/2, π]
  v = v - a * a.dot(v);                    // again: near b = −a, one pass leaves v ε/|v| off a's normal
  const T nv2 = v.squared_norm();
  if (!(nv2 > T(0))) return slerp(a, b, u);
  const T nv = sqrt(nv2);
  const T theta = atan2(nv, d);
  return a * cos(u * theta) + v * (sin(u * theta) / nv);
}

}  // namespace detail

/// Shoemake's squad between keys q0 (u = 0) and q1 (u = 1) with inner control points s0 and s1:
/// slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2u(1 − u)).
/// squad(…, 0) = q0 and squad(…, 1) = ±q1 (q0's side) within a few ε; the path is C^∞ in u.
/// Signs: when q0·q1 < 0, −q1 and −s1 are used (the short way; see the header comment).
/// @param q0 the key at u = 0 (unit)
/// @param s0 the control point after q0 (unit, on q0's side: squad_control_point)
/// @param s1 the control point before q1 (unit, on q1's side)
/// @param q1 the key at u = 1 (unit)
/// @param u the segment parameter, (t − t0)/(t1 − t0) for key times t0 < t1
/// @return the unit attitude at u.
/// Bad input: exact only for unit inputs. u outside [0, 1] extrapolates the polynomial blend
/// (2u(1 − u) turns negative): no longer near the keys; clamp u yourself. NaN anywhere gives
/// NaN; keys a half turn apart (q0·q1 = 0) take q1 as given.
template <class A, class B, class C, class D>
[[nodiscard]] inline Quaternion<typename A::Scalar> squad(const QuaternionBase<A>& q0, const QuaternionBase<B>& s0,
                                                          const QuaternionBase<C>& s1, const QuaternionBase<D>& q1,
                                                          const typename A::Scalar& u) noexcept {
  using T = typename A::Scalar;
  static_assert(std::is_same_v<T, typename B::Scalar> && std::is_same_v<T, typename C::Scalar> &&
                    std::is_same_v<T, typename D::Scalar>,
                "hamilton: mixed scalar types; use cast<T>()");
  const T sign = (q0.dot(q1) < T(0)) ? T(-1) : T(1);
  const Quaternion<T> a(q0), b(q1 * sign), c(s0), d(s1 * sign);
  const Quaternion<T> outer = detail::slerp_as_given(a, b, u);
  const Quaternion<T> inner = detail::slerp_as_given(c, d, u);
  return detail::slerp_as_given(outer, inner, T(2) * u * (T(1) - u));
}

/// Shoemake's control point for equally spaced keys, qᵢ ⊗ Exp(−(Log(qᵢ* qᵢ₊₁) + Log(qᵢ* qᵢ₋₁))/4),
/// on q's side of S³ (any signs of the neighbours).
/// At the first or last key pass the key itself as the missing neighbour (s = q ⊗ Exp(−L/4)), or
/// use s = q (zero tangent correction).
/// @param q_prev the previous key
/// @param q the key
/// @param q_next the next key
/// @return sᵢ, unit.
/// Bad input: neighbours exactly a half turn from q: Log's axis sign follows the input's
/// (to_rotation_vector). Zero or NaN input gives NaN.
template <class A, class B, class C>
[[nodiscard]] inline Quaternion<typename A::Scalar> squad_control_point(const QuaternionBase<A>& q_prev,
                                                                        const QuaternionBase<B>& q,
                                                                        const QuaternionBase<C>& q_next) noexcept {
  using T = typename A::Scalar;
  const Vector3<T> l_next = to_rotation_vector(q.conjugate() * q_next);
  const Vector3<T> l_prev = to_rotation_vector(q.conjugate() * q_prev);
  return q * from_rotation_vector(Vector3<T>((l_next + l_prev) * T(-0.25)));
}

/// The two control points of a key with unequal spacing (squad_control_points).
template <class T>
struct SquadControlPoints {
  Quaternion<T> before;  ///< sᵢ⁻: s1 of the segment ending at qᵢ
  Quaternion<T> after;   ///< sᵢ⁺: s0 of the segment starting at qᵢ
  Vector3<T> omega_b;    ///< the body rate ωᵢ (rad/s) squad then has at qᵢ on both sides
  bool continuous;       ///< both offsets |Δ₊ωᵢ − Lᵢ⁺|/2 and |Δ₋ωᵢ + Lᵢ⁻|/2 below π: only then is the rate ωᵢ on both sides (Log aliases past a half turn)
};

/// Control points of key qᵢ for unequal key times (see the header comment): with these, squad
/// over [tᵢ₋₁, tᵢ] (u = (t − tᵢ₋₁)/dt_prev) and over [tᵢ, tᵢ₊₁] (u = (t − tᵢ)/dt_next) has the
/// same body rate ωᵢ at tᵢ, the three-point tangent. dt_prev = dt_next gives Shoemake's point twice.
/// @param q_prev the previous key qᵢ₋₁
/// @param q the key qᵢ
/// @param q_next the next key qᵢ₊₁
/// @param dt_prev tᵢ − tᵢ₋₁ (s, > 0)
/// @param dt_next tᵢ₊₁ − tᵢ (s, > 0)
/// @return sᵢ⁻, sᵢ⁺ (unit, on q's side) and ωᵢ.
/// Range: C¹ while the offsets (Δ₊ωᵢ − Lᵢ⁺)/2 and (Δ₋ωᵢ + Lᵢ⁻)/2 are below a half turn (the
/// `continuous` flag): squad's tangent L + 2 Log(q* s) cannot exceed it. Very unequal spacing
/// around a fast key (ωᵢ set by the short side, times the long side's Δ) breaks it; add keys.
/// Bad input: dt ≤ 0, NaN or Inf give meaningless or NaN points (not checked: no branch);
/// neighbours a half turn away as squad_control_point.
template <class A, class B, class C>
[[nodiscard]] inline SquadControlPoints<typename A::Scalar> squad_control_points(
    const QuaternionBase<A>& q_prev, const QuaternionBase<B>& q, const QuaternionBase<C>& q_next,
    const typename A::Scalar& dt_prev, const typename A::Scalar& dt_next) noexcept {
  using T = typename A::Scalar;
  const Vector3<T> l_next = to_rotation_vector(q.conjugate() * q_next);
  const Vector3<T> l_prev = to_rotation_vector(q.conjugate() * q_prev);
  const Vector3<T> omega = (l_next * (dt_prev / dt_next) - l_prev * (dt_next / dt_prev)) / (dt_prev + dt_next);
  const Vector3<T> v_before = (omega * dt_prev + l_prev) * T(-0.5), v_after = (omega * dt_next - l_next) * T(0.5);
  const T pi_sq = detail::pi<T>() * detail::pi<T>();
  const bool continuous = v_before.squaredNorm() < pi_sq && v_after.squaredNorm() < pi_sq;
  return {q * from_rotation_vector(v_before), q * from_rotation_vector(v_after), omega, continuous};
}

}  // namespace hamilton
