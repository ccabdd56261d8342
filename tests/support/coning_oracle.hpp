#pragma once
// The coning-motion test oracle (docs/conventions.md, "Coning"): a body whose
// attitude is known in closed form while its angular velocity vector rotates, which is what
// makes a strapdown quaternion loop drift. Header-only; depends on hamilton and Eigen only.
// Used by tests/test_coning.cpp, tests/test_kinematics.cpp and benchmarks/attitude_loop.cpp.
//
// Half-angle β, cone rate Ω, a = cos(β/2), b = sin(β/2), phase ψ = Ωt:
//   attitude q_nb(t) = [a, 0, b cos ψ, b sin ψ]                (a tilt by β about an axis that
//                                                                turns about x_n at the rate Ω)
//   body rate ω_b(t) = [−2Ω b², −Ω sin β sin ψ, Ω sin β cos ψ]  (= vec(2 q* q̇))
//   increment Δθ over [t₀, t₁] = ∫ ω_b dt
//            = [−2Ω b² (t₁ − t₀), sin β (cos ψ₁ − cos ψ₀), sin β (sin ψ₁ − sin ψ₀)].
// The differences of cosines and sines are evaluated as products,
//   cos ψ₁ − cos ψ₀ = −2 sin(ψ̄) sin(Δψ/2),  sin ψ₁ − sin ψ₀ = 2 cos(ψ̄) sin(Δψ/2),
// ψ̄ = (ψ₀ + ψ₁)/2, Δψ = ψ₁ − ψ₀, which is the same function without the cancellation of the
// literal form (an increment keeps its relative accuracy however short the interval).
//
// The truth is periodic: q(t + 2π/Ω) = q(t). Evaluate it by phase when a test needs its sampled
// instants to be exact, e.g. ψ_k = 2π (k mod M)/M for a cone period of M samples: the *_at_phase
// functions take ψ directly, the others take t and use ψ = Ω t.
//
// Drift theory (the rate of the navigation-frame attitude error about the cone axis x_n; the
// small-angle forms of Ignagni 1990 quoted in docs/conventions.md, T the update interval, h the sample
// interval) and an exact oracle for it (coning_drift_of_update) are at the end of the file.

#include <cmath>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton::test {

template <class T>
struct ConingMotion {
  T half_angle;  ///< β (rad)
  T cone_rate;   ///< Ω (rad/s)

  /// q_nb at phase ψ = Ωt: [cos(β/2), 0, sin(β/2) cos ψ, sin(β/2) sin ψ] (unit).
  Quaternion<T> attitude_at_phase(const T& psi) const {
    using std::cos;
    using std::sin;
    const T a = cos(half_angle / T(2)), b = sin(half_angle / T(2));
    return Quaternion<T>(a, T(0), b * cos(psi), b * sin(psi));
  }

  /// ω_b at phase ψ: [−2Ω sin²(β/2), −Ω sin β sin ψ, Ω sin β cos ψ] (rad/s).
  Vector3<T> body_rate_at_phase(const T& psi) const {
    using std::cos;
    using std::sin;
    const T b = sin(half_angle / T(2)), sb = sin(half_angle);
    return Vector3<T>(T(-2) * cone_rate * b * b, -cone_rate * sb * sin(psi), cone_rate * sb * cos(psi));
  }

  /// ∫ ω_b dt from phase ψ₀ to phase ψ₁ (rad); the x component is −2 sin²(β/2) (ψ₁ − ψ₀).
  Vector3<T> increment_between_phases(const T& psi0, const T& psi1) const {
    using std::cos;
    using std::sin;
    const T b = sin(half_angle / T(2)), sb = sin(half_angle);
    const T mid = (psi0 + psi1) / T(2), half_span = sin((psi1 - psi0) / T(2));
    return Vector3<T>(T(-2) * b * b * (psi1 - psi0), T(-2) * sb * sin(mid) * half_span,
                      T(2) * sb * cos(mid) * half_span);
  }

  /// The same three functions of time t (s), ψ = Ω t.
  Quaternion<T> attitude(const T& t) const { return attitude_at_phase(cone_rate * t); }
  Vector3<T> body_rate(const T& t) const { return body_rate_at_phase(cone_rate * t); }
  Vector3<T> increment(const T& t0, const T& t1) const {
    return increment_between_phases(cone_rate * t0, cone_rate * t1);
  }

  /// ω_n = q ω_b q* at phase ψ (navigation-frame rate).
  Vector3<T> nav_rate_at_phase(const T& psi) const {
    return rotate(attitude_at_phase(psi), body_rate_at_phase(psi));
  }
};

// --- Drift theory ---------------------------------------------------------------------------
// Small-angle forms (docs/conventions.md, "Coning"), magnitudes in rad/s. In the conventions of the oracle above the
// drift is negative about x_n for all of them (the computed attitude turns backwards about the
// cone axis) where the leading β² term dominates; see test_coning.cpp for the derivations and
// for the cone angles at which each holds to 3 %.

/// φ = Δθ (no coning correction), update interval T: β² Ω (ΩT)² / 12.
template <class T>
T coning_drift_uncorrected(const T& beta, const T& cone_rate, const T& interval) {
  const T wt = cone_rate * interval;
  return beta * beta * cone_rate * wt * wt / T(12);
}

/// The exact exponential step fed with the sampled rate ω(t_k + τh) h (any fixed τ): β² Ω (Ωh)² / 24.
template <class T>
T coning_drift_rate_sampled(const T& beta, const T& cone_rate, const T& sample_interval) {
  const T wh = cone_rate * sample_interval;
  return beta * beta * cone_rate * wh * wh / T(24);
}

/// One plus previous, φ_k = Δθ_k + (1/12) Δθ_{k−1} × Δθ_k: β² Ω (Ωh)⁴ / 60.
template <class T>
T coning_drift_one_plus_previous(const T& beta, const T& cone_rate, const T& sample_interval) {
  const T wh = cone_rate * sample_interval, wh2 = wh * wh;
  return beta * beta * cone_rate * wh2 * wh2 / T(60);
}

/// Two-sample, update interval T = 2h: β² Ω (ΩT)⁴ / 960.
template <class T>
T coning_drift_two_sample(const T& beta, const T& cone_rate, const T& interval) {
  const T wt = cone_rate * interval, wt2 = wt * wt;
  return beta * beta * cone_rate * wt2 * wt2 / T(960);
}

/// Three-sample, update interval T = 3h: β² Ω (ΩT)⁶ / 204120 (small β only: see below).
template <class T>
T coning_drift_three_sample(const T& beta, const T& cone_rate, const T& interval) {
  const T wt = cone_rate * interval, wt2 = wt * wt;
  return beta * beta * cone_rate * wt2 * wt2 * wt2 / T(204120);
}

/// Three-sample drift with its leading β⁴ terms, signed (about x_n), x = Ωh = ΩT/3:
///   ε/Ω = −β² x⁶/280 + β⁴ x⁴/160 − (71/320) β⁴ x⁶ + O(β² x⁸, β⁶ x⁴).
/// (β² x⁶/280 = β²(ΩT)⁶/204120.) The β⁴ x⁴ term is not reduced by the three-sample correction,
/// so it overtakes the β² term unless β ≪ x: at β = 1°, 100 Hz, 10 kHz it is 13.5 % of it, at
/// 10 Hz 13 times it. Coefficients from the series expansion of coning_drift_of_update for this
/// algorithm in β and x (derivation in test_coning.cpp).
template <class T>
T coning_drift_three_sample_signed_beta4(const T& beta, const T& cone_rate, const T& sample_interval) {
  const T x = cone_rate * sample_interval, x2 = x * x, b2 = beta * beta;
  return cone_rate * (-b2 * x2 * x2 * x2 / T(280) + b2 * b2 * x2 * x2 / T(160) -
                      T(71) / T(320) * b2 * b2 * x2 * x2 * x2);
}

/// The exact drift rate (signed, about the cone axis) of any rotation-vector algorithm whose
/// updates are equivariant under the cone's symmetry, from its first (steady-state) update alone.
/// Coning is a rotation about x: the increments of the interval starting at phase ψ + Δ are those
/// at ψ turned about x by Δ, so an algorithm built from increments (or sampled rates) produces
/// φ_{j+1} = R_x(Δ) φ_j, Δ = Ω T per update. With e = exp(½ φ₀) and r = [cos(Δ/2), sin(Δ/2), 0, 0],
///   e₀ e₁ ⋯ e_{n−1} = (e r)ⁿ r⁻ⁿ,
/// and the truth has the same form with the exact step, for which e r is a rotation by exactly Δ
/// (q(0)* r q(0)). So the error after n updates is a rotation about the cone axis by n (α − Δ),
/// α = angle(e r), plus a bounded part that vanishes at whole cone periods:
///   drift = (α − Δ) / T.
/// (Evaluate in long double: α − Δ is ~1e-14 of α for the three-sample algorithm at 100 Hz.)
template <class T>
T coning_drift_of_update(const Vector3<T>& phi_first, const T& angle_per_update, const T& update_interval) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta = phi_first.norm();
  const Quaternion<T> e(cos(theta / T(2)), (sin(theta / T(2)) / theta) * phi_first);
  const Quaternion<T> r(cos(angle_per_update / T(2)), sin(angle_per_update / T(2)), T(0), T(0));
  const Quaternion<T> er = e * r;
  const T alpha = T(2) * atan2(er.vec().norm(), er.w());
  return (alpha - angle_per_update) / update_interval;
}

}  // namespace hamilton::test
