#pragma once
// The INS "quaternion loop" (lecture section 2.7.5): integrating q̇ = ½ q ⊗ ω_b at the gyro
// rate, e.g. 10 kHz, for the attitude q_nb (body → navigation).
//
// Step functions (free, pure):
//   integrate_first_order(q, ω_b, dt)   q + ½ q ⊗ ω_b dt: the lecture's 16·2 = 32-flop update. Its norm grows by
//                                       θ²/8 per step (θ = |ω| dt) and its angle error is θ³/12 per step
//                                       after normalisation, so it is always paired with a renormalisation.
//   integrate_exponential(q, ω_b, dt)   q ⊗ exp(½ ω_b dt): Jordan's trick, the closed-form exponential of the
//                                       lecture's 4×4 skew matrix. Exact for a rate constant over the step.
//   integrate_exponential_nav(q, ω_n, dt)  exp(½ ω_n dt) ⊗ q, the same for navigation-frame rates.
//   apply_rotation_vector(q, φ)         q ⊗ exp(½ φ) for a body rotation vector φ (e.g. coning-compensated).
// The exponential exp(½ φ) = [cos(θ/2), (sin(θ/2)/θ) φ], θ = |φ| (from_rotation_vector), is evaluated by an even polynomial in θ²
// exact to the last bit for the step angles of a fast loop (detail/half_angle.hpp: no sqrt, no trig call),
// and by sin/cos above it, so θ = 0 and θ > π are both exact.
//
// AttitudeLoop<T> owns the attitude, the previous gyro increment (for coning compensation) and the
// renormalisation policy, and is fed one sample at a time.
//
// Bad input: nothing branches on the data or throws. A NaN or Inf rate or increment makes the attitude
// NaN from that step on (it propagates; AttitudeLoop::healthy() reports it). The free step functions
// integrate a non-unit q as given (every step is a product, so |q| is carried along; a zero q stays 0).
// AttitudeLoop takes any finite non-zero start (a zero or non-finite start is all-NaN, healthy() false), and its
// first-order policy falls back to exact normalisation far from |q| = 1, so it is safe at any finite norm.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "hamilton/coning.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

namespace detail {
/// q ⊗ d for a step d near the identity: the Hamilton product with each component associated
/// as q_i d_w + (the three small terms), so that the step's increment is formed first and
/// rounded into q once, where operator* (p₀q₁ + p₁q₀ + p₂q₃ − p₃q₂, left to right) adds the
/// small terms one by one to the large one and rounds at the scale of q three times. Same 16
/// multiplications and 12 additions. For a constant rate the rounding pattern repeats with the
/// motion and accumulates instead of averaging out; measured over 1e7 steps at 10 kHz, |ω| =
/// 1.06 rad/s, default policy: float 1.0e-2 rad with operator*, 1.5e-3 rad with this order (the
/// first-order step's own order, integrate_first_order); double 3e-13 rad either way.
template <class A, class T>
[[nodiscard]] inline Quaternion<T> multiply_step(const QuaternionBase<A>& q, const Quaternion<T>& d) noexcept {
  return Quaternion<T>(q.w() * d.w() - (q.x() * d.x() + q.y() * d.y() + q.z() * d.z()),
                       q.x() * d.w() + (q.w() * d.x() + q.y() * d.z() - q.z() * d.y()),
                       q.y() * d.w() + (q.w() * d.y() - q.x() * d.z() + q.z() * d.x()),
                       q.z() * d.w() + (q.w() * d.z() + q.x() * d.y() - q.y() * d.x()));
}

/// d ⊗ q for a step d near the identity (navigation-frame steps), associated as multiply_step.
template <class T, class A>
[[nodiscard]] inline Quaternion<T> multiply_step_nav(const Quaternion<T>& d, const QuaternionBase<A>& q) noexcept {
  return Quaternion<T>(d.w() * q.w() - (d.x() * q.x() + d.y() * q.y() + d.z() * q.z()),
                       d.w() * q.x() + (d.x() * q.w() + d.y() * q.z() - d.z() * q.y()),
                       d.w() * q.y() + (d.y() * q.w() - d.x() * q.z() + d.z() * q.x()),
                       d.w() * q.z() + (d.z() * q.w() + d.x() * q.y() - d.y() * q.x()));
}
}  // namespace detail

/// q + ½ q ⊗ (0 + ω_b) dt: one first-order (Euler) step, no normalisation.
/// @param q the attitude q_nb
/// @param omega_b the body-frame angular rate ω_b (rad/s)
/// @param dt the time step (s), the rate held constant over it
/// @return q + ½ q ⊗ (0 + ω_b) dt (not normalised).
template <class A, class VectorDerived>
[[nodiscard]] inline typename A::PlainObject integrate_first_order(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& omega_b,
                                              const typename A::Scalar& dt) noexcept {
  using T = typename A::Scalar;
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  // q ⊗ (0 + h⃗) written out without the products by the zero scalar: 3 + 12 multiplications, 12 additions.
  const Vector3<T> h = (T(0.5) * dt) * omega_b;
  return typename A::PlainObject(q.w() - (q.x() * h.x() + q.y() * h.y() + q.z() * h.z()),
                                 q.x() + (q.w() * h.x() + q.y() * h.z() - q.z() * h.y()),
                                 q.y() + (q.w() * h.y() - q.x() * h.z() + q.z() * h.x()),
                                 q.z() + (q.w() * h.z() + q.x() * h.y() - q.y() * h.x()));
}

/// q ⊗ exp(½ ω_b dt): Jordan's closed-form step, exact for ω_b constant over dt.
/// @param q the attitude q_nb
/// @param omega_b the body-frame angular rate ω_b (rad/s)
/// @param dt the time step (s), the rate held constant over it
/// @return q ⊗ exp(½ ω_b dt).
template <class A, class VectorDerived>
[[nodiscard]] inline typename A::PlainObject integrate_exponential(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& omega_b,
                                              const typename A::Scalar& dt) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  return detail::multiply_step(q, from_rotation_vector(dt * omega_b));
}

/// exp(½ ω_n dt) ⊗ q: the closed-form step for a navigation-frame rate constant over dt.
/// @param q the attitude q_nb
/// @param omega_n the navigation-frame angular rate ω_n (rad/s)
/// @param dt the time step (s), the rate held constant over it
/// @return exp(½ ω_n dt) ⊗ q.
template <class A, class VectorDerived>
[[nodiscard]] inline typename A::PlainObject integrate_exponential_nav(const QuaternionBase<A>& q,
                                                  const Eigen::MatrixBase<VectorDerived>& omega_n,
                                                  const typename A::Scalar& dt) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  return detail::multiply_step_nav(from_rotation_vector(dt * omega_n), q);
}

/// q ⊗ exp(½ φ) for a body-frame rotation vector φ (rad) accumulated over the step.
/// @param q the attitude q_nb
/// @param phi the rotation vector φ (rad): axis times angle
/// @return q ⊗ exp(½ φ).
template <class A, class VectorDerived>
[[nodiscard]] inline typename A::PlainObject apply_rotation_vector(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  return detail::multiply_step(q, from_rotation_vector(phi));
}

// --- Renormalisation -----------------------------------------------------------------------

/// How AttitudeLoop pulls |q| back to 1 (applied every RenormalizationPolicy::every updates).
enum class Renormalization : std::uint8_t {
  none,         ///< never: |q| drifts, θ²/8 per step for first-order; for the exponential by |d| − 1, the
                ///< rounding of the step d, which is systematic for a steady rate (double: −6e-18 per
                ///< step, 6e-11 after 1e7 steps at 1 rad/s, 10 kHz). In float cos(θ/2) rounds to exactly 1
                ///< for θ < 4.9e-4 rad (θ²/8 < ε/4), so d = 1 + φ/2 and |q| grows θ²/8 per step as for
                ///< first-order (measured 1.42e-2 after those 1e7 steps)
  exact,        ///< q / |q| (a sqrt and a division)
  first_order,  ///< q (3 − |q|²) / 2: one Newton step towards |q| = 1, no sqrt or division;
                ///< leaves an error of order (|q|−1)², so it holds |q| at 1 to rounding when applied often.
                ///< The step converges only for |q|² < 3 and is accurate near 1, so where | |q|² − 1 | >
                ///< 1/16 the exact q / |q| is used instead (one well-predicted branch; Newton leaves
                ///< | |q|² − 1 | ≤ 3.2e-3 at the bound)
};

/// The default, a first-order correction every 8 updates, holds | |q| − 1 | at the rounding level
/// in float and double at a fraction of a sqrt per update (max over 1e7 steps at 1.06 rad/s,
/// 10 kHz: 3.3e-7 float, 7.8e-16 double, for the exponential loop; 3.0e-7 and 9.9e-9 for the
/// first-order loop, whose norm grows θ²/8 per step between corrections). Without it |q| drifts
/// (see Renormalization::none). Every policy's measured drift: test_quaternion_loop.cpp and the
/// README.
struct RenormalizationPolicy {
  Renormalization method = Renormalization::first_order;  ///< the correction applied (default first_order)
  std::uint32_t every = 8;  ///< apply on every `every`-th update (0 is taken as 1)
};

namespace detail {
/// The factor of the first-order policy, (3 − |q|²)/2, applies where | |q|² − 1 | ≤ this.
inline constexpr double kNewtonRenormalizationBound = 1.0 / 16.0;

/// 1/|q|: 1/sqrt(|q|²) when |q|² is a normal number, else from q scaled by a power of two (so
/// every finite non-zero q works). Zero q: +Inf; Inf component: 0; NaN: NaN.
template <class A>
[[nodiscard]] inline typename A::Scalar inverse_norm(const QuaternionBase<A>& q) noexcept {
  using std::sqrt;
  using T = typename A::Scalar;
  const T n2 = q.squared_norm();
  if (in_normal_range(n2)) return T(1) / sqrt(n2);
  const T m = max_magnitude(q.w(), q.x(), q.y(), q.z());
  if (!(m > T(0) && m <= largest_finite<T>())) return T(1) / sqrt(n2);
  const Rescale<T> r = rescale_by(m);
  const T w = r(q.w()), x = r(q.x()), y = r(q.y()), z = r(q.z());
  return r(T(1) / sqrt(w * w + x * x + y * y + z * z));  // 1/|q| = 2^-e / |q scaled|
}
}  // namespace detail

/// The scalar g with |g q| ≈ 1: 1/|q| (exact), (3 − |q|²)/2 (first_order) or 1 (none).
/// first_order falls back to 1/|q| where | |q|² − 1 | > 1/16 (the Newton step diverges for
/// |q|² ≥ 3 and is inaccurate well before), so both are safe for every finite non-zero q
/// (1/|q| is evaluated with a power-of-two rescale when |q|² over/underflows).
/// Zero q: exact gives +Inf (so g q is NaN), first_order gives 3/2 (g q = 0), none 1.
/// NaN: NaN (exact, first_order).
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @param method the renormalisation method
/// @return the factor g.
template <class A>
[[nodiscard]] inline typename A::Scalar renormalization_factor(const QuaternionBase<A>& q, Renormalization method) noexcept {
  using std::abs;
  using T = typename A::Scalar;
  switch (method) {
    case Renormalization::exact:
      return detail::inverse_norm(q);
    case Renormalization::first_order: {
      const T n2 = q.squared_norm();
      if (abs(n2 - T(1)) <= T(detail::kNewtonRenormalizationBound)) return (T(3) - n2) * T(0.5);
      if (q.w() == T(0) && q.x() == T(0) && q.y() == T(0) && q.z() == T(0)) return T(1.5);  // zero stays 0
      return detail::inverse_norm(q);
    }
    case Renormalization::none:
      break;
  }
  return T(1);
}

/// g q with g = renormalization_factor(q, method).
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @param method the renormalisation method
/// @return g q with g the factor of the method (q itself for none).
template <class A>
[[nodiscard]] inline typename A::PlainObject renormalized(const QuaternionBase<A>& q, Renormalization method) noexcept {
  return q * renormalization_factor(q, method);
}

// The per-sample member functions of AttitudeLoop are forced inline with GCC and Clang: clang++
// -O2 otherwise keeps update_rate and step_body out of line (the renormalisation branch makes
// step_body look large), which passes the attitude through memory on every sample (measured
// 0.50x Eigen's idiom where the free integrate_exponential, inlined, is 0.33x).
#if !defined(HAMILTON_LOOP_INLINE)
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_LOOP_INLINE inline __attribute__((always_inline))
#else
#define HAMILTON_LOOP_INLINE inline
#endif
#endif

// --- The loop object ------------------------------------------------------------------------

/// The attitude q_nb integrated one gyro sample at a time. Each update_* call is one step of the
/// quaternion loop followed by the renormalisation policy. Trivially copyable (for float and
/// double), no allocation.
template <class T>
class AttitudeLoop {
 public:
  /// Starts from q_nb as given, for any finite non-zero q_nb: the policy pulls a non-unit start
  /// to |q| = 1 at its first application (first_order through its exact fallback when
  /// | |q|² − 1 | > 1/16, so any finite non-zero norm is safe; none keeps the norm). A zero or
  /// non-finite q_nb is no attitude: the attitude is then all-NaN and healthy() false, under
  /// every policy and update, until reset() with a valid one.
  /// @param q_nb the initial attitude q_nb (default: identity)
  /// @param policy the renormalisation policy (method and period)
  explicit AttitudeLoop(const Quaternion<T>& q_nb = Quaternion<T>::identity(),
                        RenormalizationPolicy policy = RenormalizationPolicy{}) noexcept
      : q_(start_attitude(q_nb)), policy_(policy) {
    if (policy_.every == 0) policy_.every = 1;
  }

  /// Body rate ω_b (rad/s) held constant over dt (s): Jordan's exact step.
  /// @param omega_b the body-frame angular rate ω_b (rad/s)
  /// @param dt the time step (s), the rate held constant over it
  template <class VectorDerived>
  HAMILTON_LOOP_INLINE void update_rate(const Eigen::MatrixBase<VectorDerived>& omega_b, const T& dt) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    step_body(from_rotation_vector(dt * omega_b));
  }

  /// Navigation-frame rate ω_n (rad/s) held constant over dt: exp(½ ω_n dt) ⊗ q.
  /// @param omega_n the navigation-frame angular rate ω_n (rad/s)
  /// @param dt the time step (s), the rate held constant over it
  template <class VectorDerived>
  void update_nav_rate(const Eigen::MatrixBase<VectorDerived>& omega_n, const T& dt) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    step_nav(from_rotation_vector(dt * omega_n));
  }

  /// Body rate with the lecture's first-order step (pair it with a renormalisation policy).
  /// @param omega_b the body-frame angular rate ω_b (rad/s)
  /// @param dt the time step (s), the rate held constant over it
  template <class VectorDerived>
  void update_rate_first_order(const Eigen::MatrixBase<VectorDerived>& omega_b, const T& dt) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    q_ = integrate_first_order(q_, omega_b, dt);
    if (renormalization_due()) q_ = renormalized(q_, policy_.method);
  }

  /// One gyro delta-angle increment Δθ (rad), coning-compensated by "one plus previous"
  /// (the first increment after construction or reset() has no previous one: zero is used).
  /// @param delta_theta the gyro increment Δθ = ∫ ω_b dt over the sample (rad)
  template <class VectorDerived>
  HAMILTON_LOOP_INLINE void update_increment(const Eigen::MatrixBase<VectorDerived>& delta_theta) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    // coning_one_plus_previous(previous, Δθ) = Δθ + (1/12) previous × Δθ, written out here: g++
    // -O2 kept the free function out of line (its Vector3 result returned through memory and
    // reloaded, 25 ns per update against 8 for update_increment without coning). The same
    // expression, so the same rounding, as the free function (tests/test_coning.cpp compares them).
    // delta_theta is read in place, not copied (a local copy costs a stall in g++).
    const T k = T(1) / T(12);
    const T px = previous_[0], py = previous_[1], pz = previous_[2];
    const T cx = delta_theta.coeff(0), cy = delta_theta.coeff(1), cz = delta_theta.coeff(2);
    step_body(from_rotation_vector(Vector3<T>(cx + k * (py * cz - pz * cy), cy + k * (pz * cx - px * cz),
                                              cz + k * (px * cy - py * cx))));
    previous_[0] = cx;
    previous_[1] = cy;
    previous_[2] = cz;
  }

  /// Two consecutive increments, one two-sample coning-compensated update.
  /// @param first the first gyro increment Δθ₁ (rad)
  /// @param second the second gyro increment Δθ₂ (rad)
  template <class D1, class D2>
  void update_increments(const Eigen::MatrixBase<D1>& first, const Eigen::MatrixBase<D2>& second) noexcept {
    static_assert(std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    step_body(from_rotation_vector(coning_two_sample(first, second)));
    set_previous_increment(second);
  }

  /// Three consecutive increments, one three-sample coning-compensated update.
  /// @param first the first gyro increment Δθ₁ (rad)
  /// @param second the second gyro increment Δθ₂ (rad)
  /// @param third the third gyro increment Δθ₃ (rad)
  template <class D1, class D2, class D3>
  void update_increments(const Eigen::MatrixBase<D1>& first, const Eigen::MatrixBase<D2>& second,
                         const Eigen::MatrixBase<D3>& third) noexcept {
    static_assert(std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar> &&
                      std::is_same_v<T, typename D3::Scalar>,
                  "hamilton: mixed scalar types; use cast<T>()");
    step_body(from_rotation_vector(coning_three_sample(first, second, third)));
    set_previous_increment(third);
  }

  /// A body rotation vector φ (rad) computed by the caller (e.g. its own coning algorithm).
  /// @param phi the rotation vector φ (rad): axis times angle
  template <class VectorDerived>
  void update_rotation_vector(const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    step_body(from_rotation_vector(phi));
  }

  /// Restarts from q_nb (as the constructor: a zero or non-finite q_nb gives an all-NaN,
  /// unhealthy attitude), forgetting the previous increment.
  /// @param q_nb the new attitude (default: identity)
  void reset(const Quaternion<T>& q_nb = Quaternion<T>::identity()) noexcept {
    q_ = start_attitude(q_nb);
    set_previous_increment(Vector3<T>::Zero());
    since_renormalization_ = 0;
  }

  /// @return the current attitude q_nb (body → navigation), unit to the policy's tolerance.
  [[nodiscard]] const Quaternion<T>& attitude() const noexcept { return q_; }
  /// @return the renormalisation policy in use.
  [[nodiscard]] const RenormalizationPolicy& policy() const noexcept { return policy_; }
  /// False once the attitude holds a NaN or Inf (from bad input); reset() recovers.
  /// @return true while every coefficient of the attitude is finite.
  [[nodiscard]] bool healthy() const noexcept { return is_finite(q_); }

 private:
  // Renormalisation scales the (near-identity) step quaternion rather than the attitude:
  // |q ⊗ g d| = g |q| |d|, the same norm correction, but the rounding of g d falls on d's
  // scalar part (≈ 1, where it only changes the norm) instead of on every component of q,
  // where a factor within an ulp of 1 rounds small and large components differently and
  // turns the attitude by ~ε per step (measured: 1.5e-11 rad after 1e7 steps when scaling q,
  // 5e-14 when scaling d, double, constant rate).
  static Quaternion<T> start_attitude(const Quaternion<T>& q) noexcept {
    const bool zero = q.w() == T(0) && q.x() == T(0) && q.y() == T(0) && q.z() == T(0);
    if (zero || !is_finite(q)) {  // no attitude
      const T nan = std::numeric_limits<T>::quiet_NaN();
      return Quaternion<T>(nan, nan, nan, nan);
    }
    return q;
  }
  HAMILTON_LOOP_INLINE bool renormalization_due() noexcept {
    if (++since_renormalization_ < policy_.every) return false;
    since_renormalization_ = 0;
    return true;
  }
  HAMILTON_LOOP_INLINE void step_body(const Quaternion<T>& d) noexcept {
    q_ = detail::multiply_step(q_, renormalization_due() ? d * renormalization_factor(q_, policy_.method) : d);
  }
  HAMILTON_LOOP_INLINE void step_nav(const Quaternion<T>& d) noexcept {
    q_ = detail::multiply_step_nav(renormalization_due() ? d * renormalization_factor(q_, policy_.method) : d, q_);
  }

  // The previous increment is kept as three scalars viewed through a Map, not as a Vector3:
  // Eigen's matrices have a user-provided copy constructor, which would make the loop not
  // trivially copyable (the state could not be memcpy'd, e.g. into a telemetry or shared buffer).
  [[nodiscard]] Eigen::Map<const Vector3<T>> previous_increment() const noexcept { return Eigen::Map<const Vector3<T>>(previous_); }
  template <class VectorDerived>
  void set_previous_increment(const Eigen::MatrixBase<VectorDerived>& v) noexcept {
    Eigen::Map<Vector3<T>> previous(previous_);
    previous = v;
  }

  Quaternion<T> q_;
  T previous_[3] = {T(0), T(0), T(0)};
  RenormalizationPolicy policy_;
  std::uint32_t since_renormalization_ = 0;
};

}  // namespace hamilton
