#pragma once
// An interpolating C² rotation spline through keyframes (tᵢ, qᵢ), i = 0..n−1, unequal spacing:
// on [tᵢ, tᵢ₊₁], with τ = t − tᵢ and Δᵢ = tᵢ₊₁ − tᵢ,
//   q(t) = qᵢ ⊗ Exp(θᵢ(τ)),   θᵢ(τ) = aᵢτ³ + bᵢτ² + ωᵢτ,   θᵢ(Δᵢ) = φᵢ = Log(qᵢ* ⊗ qᵢ₊₁)
//   ω_b = J_r(θ) θ̇,   ω̇_b = J_r(θ) θ̈ + d/dt[J_r(θ)] θ̇   (body frame; ω_n = q ω_b q*, ω̇_n = q ω̇_b q*)
// (Exp, Log, J_r: perturbation.hpp; d/dt J_r: detail/right_jacobian_rate.hpp). Each cubic is the
// Hermite cubic with θ̇(0) = ωᵢ and θ̇(Δᵢ) = J_r⁻¹(φᵢ) ωᵢ₊₁, so the body rate ωᵢ at every knot is
// the same from both sides (C¹ by construction); ω̇ continuity at the interior knots is the
// block-tridiagonal system, for k = 1..n−2,
//   (2/Δₖ₋₁) J_r(φₖ₋₁) ωₖ₋₁ + 4(1/Δₖ₋₁ + 1/Δₖ) ωₖ + (2/Δₖ) J_r⁻¹(φₖ) ωₖ₊₁
//       = 6(φₖ₋₁/Δₖ₋₁² + φₖ/Δₖ²) − d/dt[J_r] θ̇ |end of segment k−1
// whose right side depends on ωₖ alone: solved by Newton's method (its Jacobian is block
// tridiagonal too: one block Thomas solve a sweep) to a change below 16ε of the largest rate.
// The construction is SciPy's RotationSpline (after the note "Smooth attitude interpolation" its
// documentation cites), which iterates that term as a fixed point instead; ends here: natural (ω̇_b = 0 at t₀ and
// tₙ₋₁) or given body rates (SciPy's are φ₀/Δ₀ and φₙ₋₂/Δₙ₋₂). Comparison: docs/trajectories.md.
//
// Signs: q and −q are one rotation. Keys are normalised and each is replaced by its negative
// when its dot product with the previous (resolved) key is negative, so every segment takes the
// short way (|φᵢ| ≤ π) and the output is continuous as a quaternion with q₀'s sign.
// Storage: no heap allocation. The caller provides n RotationSplineKnot<T> (a std::array, a
// buffer, a std::vector it owns); RotationSpline<T> is a view of them (trivially copyable) and
// is valid while they live. Evaluation: a binary search and one Exp, allocation- and
// exception-free.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "hamilton/detail/right_jacobian_rate.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// What make_rotation_spline found, in the order checked.
enum class RotationSplineStatus {
  ok,                    ///< built, C² to rounding
  size_mismatch,         ///< times and keys differ in count (std::vector form); the spline is empty (evaluates to NaN)
  too_few_keyframes,     ///< n < 2 (or null times or keys); empty
  storage_too_small,     ///< fewer than n knots of storage; empty
  non_finite,            ///< a NaN/Inf time, key component or given end rate; empty
  zero_quaternion,       ///< a key with zero (or under/overflowing) norm; empty
  non_increasing_times,  ///< tᵢ₊₁ ≤ tᵢ somewhere; empty
  near_half_turn,        ///< built, but two consecutive keys are within 2√ε rad of a half turn apart: the segment's direction (which way round) is decided by rounding or, exactly at π, by Log's sign rule
  not_converged,         ///< built and C¹, but the ω̇ iteration did not settle in 64 Newton sweeps: ω̇ may jump at knots
};

/// The end conditions of make_rotation_spline.
enum class RotationSplineEnds {
  natural,      ///< ω̇_b = 0 at the first and last key
  given_rates,  ///< ω_b at the first and last key given (body frame, rad/s)
};

/// One knot of a RotationSpline: the key and the cubic of the segment that starts there
/// (zero for the last knot). Filled by make_rotation_spline.
template <class T>
struct RotationSplineKnot {
  T time{};                ///< tᵢ (s)
  Quaternion<T> attitude;  ///< qᵢ, normalised, sign resolved (short way from qᵢ₋₁)
  Vector3<T> omega_b = Vector3<T>::Zero();  ///< ωᵢ, the body rate at tᵢ (rad/s)
  Vector3<T> phi = Vector3<T>::Zero();      ///< φᵢ = Log(qᵢ* ⊗ qᵢ₊₁) (rad)
  Vector3<T> a = Vector3<T>::Zero();        ///< the cubic coefficient: θ(τ) = ((aτ + b)τ + ωᵢ)τ
  Vector3<T> b = Vector3<T>::Zero();        ///< the quadratic coefficient
  Matrix3<T> work = Matrix3<T>::Zero();     ///< the construction's solver workspace
};

/// Attitude, body rate and body angular acceleration at one time (RotationSpline::evaluate).
template <class T>
struct RotationSplineState {
  Quaternion<T> attitude;  ///< q_nb(t)
  Vector3<T> omega_b;      ///< ω_b(t) (rad/s)
  Vector3<T> alpha_b;      ///< ω̇_b(t) (rad/s²)
};

/// The spline over caller-provided knots (see the header comment). Default: empty.
/// Times outside [t₀, tₙ₋₁] are clamped: the attitude holds the end key, and the rates are the
/// end values (zero with given zero end rates, a start or stop at rest; with natural ends ω
/// keeps its end value, so the attitude and ω disagree there). NaN t gives NaN. An empty
/// spline (failed construction) gives NaN everywhere.
template <class T>
class RotationSpline {
 public:
  RotationSpline() noexcept = default;
  /// A view of n ≥ 2 knots filled by make_rotation_spline (use that, not this).
  /// @param knots the knots
  /// @param n their number
  RotationSpline(const RotationSplineKnot<T>* knots, std::size_t n) noexcept : knots_(knots), n_(knots ? n : 0) {}

  /// Number of keyframes (0 when empty).
  /// @return n
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  /// @return t₀ (NaN when empty)
  [[nodiscard]] T start_time() const noexcept { return n_ >= 2 ? knots_[0].time : detail::quiet_nan<T>(); }
  /// @return tₙ₋₁ (NaN when empty)
  [[nodiscard]] T end_time() const noexcept { return n_ >= 2 ? knots_[n_ - 1].time : detail::quiet_nan<T>(); }
  /// @return the knots (nullptr when empty)
  [[nodiscard]] const RotationSplineKnot<T>* knots() const noexcept { return knots_; }

  /// q_nb(t); at t = tᵢ the resolved key qᵢ as stored, bit for bit (float, double, long double;
  /// other scalars such as ceres::Jet keep the formula, whose value is qᵢ to rounding and whose
  /// derivative is the rate there).
  /// @param t the time (s), clamped to [t₀, tₙ₋₁]
  /// @return the unit attitude
  [[nodiscard]] Quaternion<T> attitude(const T& t) const noexcept {
    if (n_ < 2) return detail::nan_quaternion<T>();
    return attitude_at(locate(t));
  }

  /// ω_b(t) = J_r(θ) θ̇, the body-frame rate (q̇ = ½ q ⊗ ω_b), rad/s.
  /// @param t the time (s), clamped
  /// @return ω_b
  [[nodiscard]] Vector3<T> angular_velocity_body(const T& t) const noexcept {
    if (n_ < 2) return nan_vector();
    const Local l = locate(t);
    return right_jacobian(theta(l)) * theta_dot(l);
  }

  /// ω_n(t) = q ω_b q*, the navigation-frame rate (q̇ = ½ ω_n ⊗ q), rad/s.
  /// @param t the time (s), clamped
  /// @return ω_n
  [[nodiscard]] Vector3<T> angular_velocity_nav(const T& t) const noexcept {
    const RotationSplineState<T> s = evaluate_rate(t);
    return rotate(s.attitude, s.omega_b);
  }

  /// ω̇_b(t) = J_r(θ) θ̈ + d/dt[J_r(θ)] θ̇, rad/s² (the nav-frame one is q ω̇_b q*).
  /// @param t the time (s), clamped
  /// @return ω̇_b
  [[nodiscard]] Vector3<T> angular_acceleration_body(const T& t) const noexcept {
    if (n_ < 2) return nan_vector();
    const Local l = locate(t);
    const Vector3<T> th = theta(l), thd = theta_dot(l);
    return right_jacobian(th) * theta_ddot(l) + detail::right_jacobian_rate_times(th, thd);
  }

  /// Attitude, ω_b and ω̇_b at t in one pass (one search, one Exp, one J_r).
  /// @param t the time (s), clamped
  /// @return the state
  [[nodiscard]] RotationSplineState<T> evaluate(const T& t) const noexcept {
    if (n_ < 2) return {detail::nan_quaternion<T>(), nan_vector(), nan_vector()};
    const Local l = locate(t);
    const Vector3<T> th = theta(l), thd = theta_dot(l);
    const Matrix3<T> jr = right_jacobian(th);
    return {attitude_at(l), jr * thd, jr * theta_ddot(l) + detail::right_jacobian_rate_times(th, thd)};
  }

 private:
  struct Local {
    std::size_t i;  // segment
    T tau;          // t − tᵢ
    bool at_end;    // t ≥ tₙ₋₁: the last key exactly
  };

  static Vector3<T> nan_vector() noexcept {
    const T n = detail::quiet_nan<T>();
    return Vector3<T>(n, n, n);
  }

  // Largest i ≤ n − 2 with tᵢ ≤ t (t clamped to [t₀, tₙ₋₁]; NaN stays NaN and gives NaN τ).
  Local locate(const T& t_in) const noexcept {
    const T t0 = knots_[0].time, t1 = knots_[n_ - 1].time;
    T t = t_in;
    if (t < t0) t = t0;
    const bool at_end = !(t < t1) && !(t != t);  // t ≥ tₙ₋₁, false for NaN
    if (t > t1) t = t1;
    std::size_t lo = 0, hi = n_ - 1;  // invariant: t_lo ≤ t < t_hi (or t = tₙ₋₁)
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (knots_[mid].time <= t) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return {lo, t - knots_[lo].time, at_end};
  }
  Quaternion<T> attitude_at(const Local& l) const noexcept {
    if constexpr (std::is_floating_point_v<T>) {
      // The keys as stored (q ⊗ Exp(0) may turn a −0 component into +0); one predictable test.
      if (l.at_end) return knots_[n_ - 1].attitude;
      if (l.tau == T(0)) return knots_[l.i].attitude;
    }
    return knots_[l.i].attitude * from_rotation_vector(theta(l));
  }
  Vector3<T> theta(const Local& l) const noexcept {
    const RotationSplineKnot<T>& k = knots_[l.i];
    return ((k.a * l.tau + k.b) * l.tau + k.omega_b) * l.tau;
  }
  Vector3<T> theta_dot(const Local& l) const noexcept {
    const RotationSplineKnot<T>& k = knots_[l.i];
    return (k.a * (T(3) * l.tau) + k.b * T(2)) * l.tau + k.omega_b;
  }
  Vector3<T> theta_ddot(const Local& l) const noexcept {
    const RotationSplineKnot<T>& k = knots_[l.i];
    return k.a * (T(6) * l.tau) + k.b * T(2);
  }
  RotationSplineState<T> evaluate_rate(const T& t) const noexcept {
    if (n_ < 2) return {detail::nan_quaternion<T>(), nan_vector(), nan_vector()};
    const Local l = locate(t);
    return {attitude_at(l), right_jacobian(theta(l)) * theta_dot(l), Vector3<T>::Zero()};
  }

  const RotationSplineKnot<T>* knots_ = nullptr;
  std::size_t n_ = 0;
};

/// The result of make_rotation_spline.
template <class T>
struct RotationSplineFit {
  RotationSpline<T> spline;     ///< the spline (empty unless status is ok, near_half_turn or not_converged)
  RotationSplineStatus status;  ///< see RotationSplineStatus
  int iterations;               ///< sweeps of the ω̇ iteration (0 when nothing was solved)

  /// True for RotationSplineStatus::ok.
  /// @return status == RotationSplineStatus::ok
  [[nodiscard]] bool ok() const noexcept { return status == RotationSplineStatus::ok; }
  /// True when the spline was built (ok, near_half_turn, not_converged).
  /// @return whether spline is usable
  [[nodiscard]] bool usable() const noexcept { return spline.size() >= 2; }
};

namespace detail {

/// One block row k of the rate system: lower·ωₖ₋₁ + diag·ωₖ + upper·ωₖ₊₁ = rhs.
template <class T>
struct SplineRow {
  Matrix3<T> lower, upper;
  T diag;
  Vector3<T> rhs;
  Matrix3<T> newton;  // the Jacobian of the rate term of rhs in ωₖ (Newton's method)
};

template <class T>
[[nodiscard]] inline SplineRow<T> rotation_spline_row(const RotationSplineKnot<T>* k, std::size_t i, std::size_t n,
                                                      RotationSplineEnds ends, const Vector3<T>& omega_start,
                                                      const Vector3<T>& omega_end) noexcept {
  SplineRow<T> r{Matrix3<T>::Zero(), Matrix3<T>::Zero(), T(0), Vector3<T>::Zero(), Matrix3<T>::Zero()};
  const bool given = ends == RotationSplineEnds::given_rates;
  if (i == 0 && given) return {r.lower, r.upper, T(1), omega_start, r.newton};
  if (i == n - 1 && given) return {r.lower, r.upper, T(1), omega_end, r.newton};
  if (i > 0) {  // the end of segment i − 1
    const RotationSplineKnot<T>& p = k[i - 1];
    const T dt = k[i].time - p.time;
    const Matrix3<T> jinv = right_jacobian_inverse(p.phi);
    const Vector3<T> v = jinv * k[i].omega_b;  // θ̇ at the end of segment i − 1
    r.lower = right_jacobian(p.phi) * (T(2) / dt);
    r.diag += T(4) / dt;
    r.rhs += p.phi * (T(6) / (dt * dt)) - right_jacobian_rate_times(p.phi, v);
    r.newton = right_jacobian_rate_times_derivative(p.phi, v) * jinv;  // ∂(rate term)/∂ωᵢ
  }
  if (i + 1 < n) {  // the start of segment i
    const T dt = k[i + 1].time - k[i].time;
    r.upper = right_jacobian_inverse(k[i].phi) * (T(2) / dt);
    r.diag += T(4) / dt;
    r.rhs += k[i].phi * (T(6) / (dt * dt));
  }
  return r;
}

template <class T>
[[nodiscard]] inline RotationSplineFit<T> rotation_spline_failure(RotationSplineStatus s) noexcept {
  return {RotationSpline<T>(), s, 0};
}

}  // namespace detail

/// Builds the spline through n keyframes into caller storage (checked; see the header comment).
/// @param times the key times tᵢ (s), strictly increasing, n of them
/// @param keys the keys qᵢ (q_nb, any non-zero scale: normalised; any signs: resolved)
/// @param n the number of keyframes, ≥ 2
/// @param storage n knots, overwritten (the spline views them: keep them alive and unchanged)
/// @param storage_size the number of knots in storage
/// @param ends natural (ω̇_b = 0 at both ends, the default) or given_rates
/// @param omega_start ω_b at t₀ for given_rates (rad/s, body frame); ignored otherwise
/// @param omega_end ω_b at tₙ₋₁ for given_rates; ignored otherwise
/// @return the spline, the status and the number of sweeps.
/// Bad input: see RotationSplineStatus (checked in its order). No exception, no allocation.
template <class T>
[[nodiscard]] inline RotationSplineFit<T> make_rotation_spline(
    const T* times, const Quaternion<T>* keys, std::size_t n, RotationSplineKnot<T>* storage,
    std::size_t storage_size, RotationSplineEnds ends = RotationSplineEnds::natural,
    const Vector3<T>& omega_start = Vector3<T>::Zero(), const Vector3<T>& omega_end = Vector3<T>::Zero()) noexcept {
  using std::abs;
  using std::isfinite;
  using std::sqrt;
  using Status = RotationSplineStatus;
  if (n < 2 || times == nullptr || keys == nullptr) return detail::rotation_spline_failure<T>(Status::too_few_keyframes);
  if (storage == nullptr || storage_size < n) return detail::rotation_spline_failure<T>(Status::storage_too_small);
  for (std::size_t i = 0; i < n; ++i)
    if (!isfinite(times[i]) || !detail::all_finite(keys[i].coeffs())) return detail::rotation_spline_failure<T>(Status::non_finite);
  if (ends == RotationSplineEnds::given_rates && (!detail::all_finite(omega_start) || !detail::all_finite(omega_end)))
    return detail::rotation_spline_failure<T>(Status::non_finite);
  const T tiny = std::numeric_limits<T>::min(), huge = std::numeric_limits<T>::max();
  for (std::size_t i = 0; i < n; ++i) {
    const T n2 = keys[i].squared_norm();
    if (!(n2 >= tiny) || !(n2 <= huge)) return detail::rotation_spline_failure<T>(Status::zero_quaternion);
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(times[i + 1] > times[i])) return detail::rotation_spline_failure<T>(Status::non_increasing_times);

  RotationSplineKnot<T>* k = storage;
  Status status = Status::ok;
  const T half_turn_w = T(sqrt(std::numeric_limits<T>::epsilon()));  // cos(θ/2) ≤ √ε: π − θ ≤ 2√ε
  for (std::size_t i = 0; i < n; ++i) {
    k[i] = RotationSplineKnot<T>();
    k[i].time = times[i];
    Quaternion<T> q = keys[i].normalized();
    if (i > 0 && k[i - 1].attitude.dot(q) < T(0)) q = -q;
    k[i].attitude = q;
    if (i > 0) {
      const Quaternion<T> rel = k[i - 1].attitude.conjugate() * q;
      k[i - 1].phi = to_rotation_vector(rel);
      if (abs(rel.w()) <= half_turn_w) status = Status::near_half_turn;
    }
  }
  // Initial rates: the mean rates of the adjacent segments.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t s = i + 1 < n ? i : i - 1;
    k[i].omega_b = k[s].phi / (k[s + 1].time - k[s].time);
  }
  if (ends == RotationSplineEnds::given_rates) {
    k[0].omega_b = omega_start;
    k[n - 1].omega_b = omega_end;
  }

  // Newton's method on the rates (the rate term couples ωₖ to its own row only, so the
  // Jacobian stays block tridiagonal): block Thomas solve each sweep (the linear part is block
  // diagonally dominant: ‖J_r‖ ≤ 1, ‖J_r⁻¹‖ ≤ π/2 for |φ| ≤ π against the diagonal 4/Δ).
  // Stop: a change ≤ 16ε of the largest rate, or a change that no longer shrinks once below
  // √ε of it (rounding noise).
  const int max_sweeps = 64;
  int sweeps = 0;
  const bool solve = !(ends == RotationSplineEnds::given_rates && n == 2);
  bool converged = !solve;
  T last_change = std::numeric_limits<T>::infinity();
  while (solve && sweeps < max_sweeps && !converged) {
    ++sweeps;
    // Forward: work = D'ₖ⁻¹ Uₖ, a = D'ₖ⁻¹ (rhsₖ − Lₖ a_{k−1}).
    for (std::size_t i = 0; i < n; ++i) {
      const detail::SplineRow<T> r = detail::rotation_spline_row(k, i, n, ends, omega_start, omega_end);
      // Newton: M ω + R(ω) = b linearised at the last rates ω°, (M + R′) ω = b − R(ω°) + R′ ω°.
      Matrix3<T> d = Matrix3<T>::Identity() * r.diag + r.newton;
      Vector3<T> rhs = r.rhs + r.newton * k[i].omega_b;
      if (i > 0) {
        d -= r.lower * k[i - 1].work;
        rhs -= r.lower * k[i - 1].a;
      }
      const Matrix3<T> d_inv = d.inverse();
      k[i].work = d_inv * r.upper;
      k[i].a = d_inv * rhs;
    }
    // Back: ωₖ = aₖ − workₖ ωₖ₊₁; the change against the largest rate.
    T change(0), scale(0);
    for (std::size_t j = n; j-- > 0;) {
      Vector3<T> w = k[j].a;
      if (j + 1 < n) w -= k[j].work * k[j + 1].omega_b;
      const T dw = (w - k[j].omega_b).cwiseAbs().maxCoeff();
      const T mw = w.cwiseAbs().maxCoeff();
      if (dw > change || !(dw == dw)) change = dw;
      if (mw > scale) scale = mw;
      k[j].omega_b = w;
    }
    const T eps = std::numeric_limits<T>::epsilon();
    converged = change <= T(16) * eps * scale || (change >= last_change && change <= T(sqrt(eps)) * scale);
    last_change = change;
    if (!(change == change)) break;  // NaN: cannot happen for checked finite input
  }
  if (!converged && status == Status::ok) status = Status::not_converged;

  // Hermite cubics: θ(0) = 0, θ(Δ) = φ, θ̇(0) = ωᵢ, θ̇(Δ) = J_r⁻¹(φ) ωᵢ₊₁.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const T dt = k[i + 1].time - k[i].time;
    const Vector3<T> v0 = k[i].omega_b;
    const Vector3<T> v1 = right_jacobian_inverse(k[i].phi) * k[i + 1].omega_b;
    k[i].a = (k[i].phi * T(-2) + (v0 + v1) * dt) / (dt * dt * dt);
    k[i].b = (k[i].phi * T(3) - (v0 * T(2) + v1) * dt) / (dt * dt);
    k[i].work = Matrix3<T>::Zero();
  }
  k[n - 1].a = k[n - 1].b = k[n - 1].phi = Vector3<T>::Zero();
  k[n - 1].work = Matrix3<T>::Zero();
  return {RotationSpline<T>(k, n), status, sweeps};
}

/// make_rotation_spline over std::vectors (no resizing: storage.size() ≥ times.size()).
/// @param times the key times
/// @param keys the keys
/// @param storage the knots (size ≥ number of keys)
/// @param ends the end conditions
/// @param omega_start ω_b at t₀ for given_rates
/// @param omega_end ω_b at tₙ₋₁ for given_rates
/// @return as the pointer form; size_mismatch when times and keys differ in count.
template <class T>
[[nodiscard]] inline RotationSplineFit<T> make_rotation_spline(
    const std::vector<T>& times, const std::vector<Quaternion<T>>& keys, std::vector<RotationSplineKnot<T>>& storage,
    RotationSplineEnds ends = RotationSplineEnds::natural, const Vector3<T>& omega_start = Vector3<T>::Zero(),
    const Vector3<T>& omega_end = Vector3<T>::Zero()) noexcept {
  if (times.size() != keys.size()) return detail::rotation_spline_failure<T>(RotationSplineStatus::size_mismatch);
  return make_rotation_spline(times.data(), keys.data(), times.size(), storage.data(), storage.size(), ends, omega_start,
                              omega_end);
}

}  // namespace hamilton
