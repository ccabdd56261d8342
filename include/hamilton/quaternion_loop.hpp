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
// NaN from that step on (it propagates; AttitudeLoop::healthy() reports it). A non-unit q is integrated as
// given: every step is a product, so |q| is carried along; the renormalisation policy pulls it back to 1.

#include <cstdint>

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
Quaternion<T> multiply_step(const QuaternionBase<A>& q, const Quaternion<T>& d) noexcept {
  return Quaternion<T>(q.w() * d.w() - (q.x() * d.x() + q.y() * d.y() + q.z() * d.z()),
                       q.x() * d.w() + (q.w() * d.x() + q.y() * d.z() - q.z() * d.y()),
                       q.y() * d.w() + (q.w() * d.y() - q.x() * d.z() + q.z() * d.x()),
                       q.z() * d.w() + (q.w() * d.z() + q.x() * d.y() - q.y() * d.x()));
}

/// d ⊗ q for a step d near the identity (navigation-frame steps), associated as multiply_step.
template <class T, class A>
Quaternion<T> multiply_step_nav(const Quaternion<T>& d, const QuaternionBase<A>& q) noexcept {
  return Quaternion<T>(d.w() * q.w() - (d.x() * q.x() + d.y() * q.y() + d.z() * q.z()),
                       d.w() * q.x() + (d.x() * q.w() + d.y() * q.z() - d.z() * q.y()),
                       d.w() * q.y() + (d.y() * q.w() - d.x() * q.z() + d.z() * q.x()),
                       d.w() * q.z() + (d.z() * q.w() + d.x() * q.y() - d.y() * q.x()));
}
}  // namespace detail

/// q + ½ q ⊗ (0 + ω_b) dt: one first-order (Euler) step, no normalisation.
template <class A, class VectorDerived>
typename A::PlainObject integrate_first_order(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& omega_b,
                                              const typename A::Scalar& dt) noexcept {
  using T = typename A::Scalar;
  // q ⊗ (0 + h⃗) written out without the products by the zero scalar: 3 + 12 multiplications, 12 additions.
  const Vector3<T> h = (T(0.5) * dt) * omega_b;
  return typename A::PlainObject(q.w() - (q.x() * h.x() + q.y() * h.y() + q.z() * h.z()),
                                 q.x() + (q.w() * h.x() + q.y() * h.z() - q.z() * h.y()),
                                 q.y() + (q.w() * h.y() - q.x() * h.z() + q.z() * h.x()),
                                 q.z() + (q.w() * h.z() + q.x() * h.y() - q.y() * h.x()));
}

/// q ⊗ exp(½ ω_b dt): Jordan's closed-form step, exact for ω_b constant over dt.
template <class A, class VectorDerived>
typename A::PlainObject integrate_exponential(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& omega_b,
                                              const typename A::Scalar& dt) noexcept {
  return detail::multiply_step(q, from_rotation_vector(dt * omega_b));
}

/// exp(½ ω_n dt) ⊗ q: the closed-form step for a navigation-frame rate constant over dt.
template <class A, class VectorDerived>
typename A::PlainObject integrate_exponential_nav(const QuaternionBase<A>& q,
                                                  const Eigen::MatrixBase<VectorDerived>& omega_n,
                                                  const typename A::Scalar& dt) noexcept {
  return detail::multiply_step_nav(from_rotation_vector(dt * omega_n), q);
}

/// q ⊗ exp(½ φ) for a body-frame rotation vector φ (rad) accumulated over the step.
template <class A, class VectorDerived>
typename A::PlainObject apply_rotation_vector(const QuaternionBase<A>& q,
                                              const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
  return detail::multiply_step(q, from_rotation_vector(phi));
}

// --- Renormalisation -----------------------------------------------------------------------

enum class Renormalization : std::uint8_t {
  none,         ///< never: |q| drifts, θ²/8 per step for first-order; for the exponential by |d| − 1, the
                ///< rounding of the step d, which is systematic for a steady rate (double: −6e-18 per
                ///< step, 6e-11 after 1e7 steps at 1 rad/s, 10 kHz). In float cos(θ/2) rounds to exactly 1
                ///< for θ < 4.9e-4 rad (θ²/8 < ε/4), so d = 1 + φ/2 and |q| grows θ²/8 per step as for
                ///< first-order (measured 1.42e-2 after those 1e7 steps)
  exact,        ///< q / |q| (a sqrt and a division)
  first_order,  ///< q (3 − |q|²) / 2: one Newton step towards |q| = 1, no sqrt or division;
                ///< leaves an error of order (|q|−1)², so it holds |q| at 1 to rounding when applied often
};

/// The default, a first-order correction every 8 updates, holds | |q| − 1 | at the rounding level
/// in float and double at a fraction of a sqrt per update (max over 1e7 steps at 1.06 rad/s,
/// 10 kHz: 3.3e-7 float, 7.8e-16 double, for the exponential loop; 3.0e-7 and 9.9e-9 for the
/// first-order loop, whose norm grows θ²/8 per step between corrections). Without it |q| drifts
/// (see Renormalization::none). Every policy's measured drift: test_quaternion_loop.cpp and the
/// README.
struct RenormalizationPolicy {
  Renormalization method = Renormalization::first_order;
  std::uint32_t every = 8;  ///< apply on every `every`-th update (0 is taken as 1)
};

/// The scalar g with |g q| ≈ 1: 1/|q| (exact), (3 − |q|²)/2 (first_order) or 1 (none).
template <class A>
typename A::Scalar renormalization_factor(const QuaternionBase<A>& q, Renormalization method) noexcept {
  using T = typename A::Scalar;
  switch (method) {
    case Renormalization::exact:
      return T(1) / q.norm();
    case Renormalization::first_order:
      return (T(3) - q.squared_norm()) * T(0.5);
    case Renormalization::none:
      break;
  }
  return T(1);
}

/// g q with g = renormalization_factor(q, method).
template <class A>
typename A::PlainObject renormalized(const QuaternionBase<A>& q, Renormalization method) noexcept {
  return q * renormalization_factor(q, method);
}

// --- The loop object ------------------------------------------------------------------------

/// The attitude q_nb integrated one gyro sample at a time. Each update_* call is one step of the
/// quaternion loop followed by the renormalisation policy. Trivially copyable (for float and
/// double), no allocation.
template <class T>
class AttitudeLoop {
 public:
  explicit AttitudeLoop(const Quaternion<T>& q_nb = Quaternion<T>::identity(),
                        RenormalizationPolicy policy = RenormalizationPolicy{}) noexcept
      : q_(q_nb), policy_(policy) {
    if (policy_.every == 0) policy_.every = 1;
  }

  /// Body rate ω_b (rad/s) held constant over dt (s): Jordan's exact step.
  template <class VectorDerived>
  void update_rate(const Eigen::MatrixBase<VectorDerived>& omega_b, const T& dt) noexcept {
    step_body(from_rotation_vector(dt * omega_b));
  }

  /// Navigation-frame rate ω_n (rad/s) held constant over dt: exp(½ ω_n dt) ⊗ q.
  template <class VectorDerived>
  void update_nav_rate(const Eigen::MatrixBase<VectorDerived>& omega_n, const T& dt) noexcept {
    step_nav(from_rotation_vector(dt * omega_n));
  }

  /// Body rate with the lecture's first-order step (pair it with a renormalisation policy).
  template <class VectorDerived>
  void update_rate_first_order(const Eigen::MatrixBase<VectorDerived>& omega_b, const T& dt) noexcept {
    q_ = integrate_first_order(q_, omega_b, dt);
    if (renormalization_due()) q_ = renormalized(q_, policy_.method);
  }

  /// One gyro delta-angle increment Δθ (rad), coning-compensated by "one plus previous"
  /// (the first increment after construction or reset() has no previous one: zero is used).
  template <class VectorDerived>
  void update_increment(const Eigen::MatrixBase<VectorDerived>& delta_theta) noexcept {
    // delta_theta is used in place, not copied (see coning.hpp: a local copy costs a stall in g++).
    step_body(from_rotation_vector(coning_one_plus_previous(previous_increment(), delta_theta)));
    set_previous_increment(delta_theta);
  }

  /// Two consecutive increments, one two-sample coning-compensated update.
  template <class D1, class D2>
  void update_increments(const Eigen::MatrixBase<D1>& first, const Eigen::MatrixBase<D2>& second) noexcept {
    step_body(from_rotation_vector(coning_two_sample(first, second)));
    set_previous_increment(second);
  }

  /// Three consecutive increments, one three-sample coning-compensated update.
  template <class D1, class D2, class D3>
  void update_increments(const Eigen::MatrixBase<D1>& first, const Eigen::MatrixBase<D2>& second,
                         const Eigen::MatrixBase<D3>& third) noexcept {
    step_body(from_rotation_vector(coning_three_sample(first, second, third)));
    set_previous_increment(third);
  }

  /// A body rotation vector φ (rad) computed by the caller (e.g. its own coning algorithm).
  template <class VectorDerived>
  void update_rotation_vector(const Eigen::MatrixBase<VectorDerived>& phi) noexcept {
    step_body(from_rotation_vector(phi));
  }

  /// Restarts from q_nb, forgetting the previous increment.
  void reset(const Quaternion<T>& q_nb = Quaternion<T>::identity()) noexcept {
    q_ = q_nb;
    set_previous_increment(Vector3<T>::Zero());
    since_renormalization_ = 0;
  }

  const Quaternion<T>& attitude() const noexcept { return q_; }
  const RenormalizationPolicy& policy() const noexcept { return policy_; }
  /// False once the attitude holds a NaN or Inf (from bad input); reset() recovers.
  bool healthy() const noexcept { return is_finite(q_); }

 private:
  // Renormalisation scales the (near-identity) step quaternion rather than the attitude:
  // |q ⊗ g d| = g |q| |d|, the same norm correction, but the rounding of g d falls on d's
  // scalar part (≈ 1, where it only changes the norm) instead of on every component of q,
  // where a factor within an ulp of 1 rounds small and large components differently and
  // turns the attitude by ~ε per step (measured: 1.5e-11 rad after 1e7 steps when scaling q,
  // 5e-14 when scaling d, double, constant rate).
  bool renormalization_due() noexcept {
    if (++since_renormalization_ < policy_.every) return false;
    since_renormalization_ = 0;
    return true;
  }
  void step_body(const Quaternion<T>& d) noexcept {
    q_ = detail::multiply_step(q_, renormalization_due() ? d * renormalization_factor(q_, policy_.method) : d);
  }
  void step_nav(const Quaternion<T>& d) noexcept {
    q_ = detail::multiply_step_nav(renormalization_due() ? d * renormalization_factor(q_, policy_.method) : d, q_);
  }

  // The previous increment is kept as three scalars viewed through a Map, not as a Vector3:
  // Eigen's matrices have a user-provided copy constructor, which would make the loop not
  // trivially copyable (the state could not be memcpy'd, e.g. into a telemetry or shared buffer).
  Eigen::Map<const Vector3<T>> previous_increment() const noexcept { return Eigen::Map<const Vector3<T>>(previous_); }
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
