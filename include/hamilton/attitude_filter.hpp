#pragma once
// Error-state (multiplicative) Kalman filter for the attitude q_nb, optionally with a gyro bias:
// the propagation step of an INS around the quaternion loop, and direction-vector updates
// (accelerometer → gravity, magnetometer → north).
//
// Error state (right perturbation, body frame): q_true = q ⊗ Exp(δθ), b_true = b + δb, with
// Exp(φ) = from_rotation_vector(φ) = exp(φ/2). Gyro: ω_m = ω + b + n_g, ḃ = n_b, white n_g
// (σ_g, rad/√s: angle random walk) and n_b (σ_b, rad/s/√s: bias random walk). Linearised error
// dynamics δθ̇ = −[ω̂]× δθ − δb − n_g, δḃ = n_b with ω̂ = ω_m − b (Sola 2017, §5.3.3).
// Exact discretisation for ω̂ constant over dt (φ = ω̂ dt, θ = |φ|, K = [φ]×):
//   Φ_θθ = exp(−K) = R(Exp(φ))ᵀ,   Φ_θb = −dt J_r(φ)
//   Q_θθ = σ_g² dt I + σ_b² dt³ (I/3 + c₃ K²),   Q_θb = −σ_b² dt² (I/2 − c₁ K + c₂ K²),   Q_bb = σ_b² dt I
// (c₁, c₂, c₃ in detail/gyro_noise_integrals.hpp), the integral ∫₀^dt Φ(τ) G Q_c Gᵀ Φ(τ)ᵀ dτ in
// closed form. It has the form of the closed-form Q_d of Trawny & Roumeliotis, "Indirect Kalman
// Filter for 3D Attitude Estimation", TR 2005-002 (2005), section on the discrete propagation (JPL
// quaternions there, with an error that is also body-frame); Sola keeps its leading terms
// (Θ = σ_g² dt I, Ω = σ_b² dt I, Sola 2017 §5.4.3). tests/test_attitude_filter_pieces.cpp pins it by quadrature.
// Direction update: h = R(q)ᵀ r_n, H = [h]× (h(q ⊗ Exp(δθ)) ≈ h + [h]× δθ), Joseph form,
// injection q ← right_plus(q, δθ̂), reset P ← G P Gᵀ with G = R(Exp(δθ̂))ᵀ = exp(−[δθ̂]×).
//
// The reset, derived. The update estimates δθ in the prior's tangent space with a model linear
// in δθ (H evaluated at δθ = 0): posterior mean δθ̂, residual ε = δθ − δθ̂ with covariance P⁺.
// Which attitude a residual ε denotes is a choice the linear model does not make:
//   (a) q_true = q̂ ⊗ Exp(δθ̂ + ε): the new error δθ⁺ = Log(Exp(−δθ̂) ⊗ Exp(δθ̂ + ε)) has
//       ∂δθ⁺/∂ε = J_r(δθ̂) = I − ½[δθ̂]× + O(|δθ̂|²), Sola's G (2017, §6.3, eq. 287).
//   (b) q_true = q̂ ⊗ Exp(ε) ⊗ Exp(δθ̂): δθ⁺ = Log(Exp(−δθ̂) ⊗ Exp(ε) ⊗ Exp(δθ̂)) = R(Exp(δθ̂))ᵀ ε
//       exactly (conjugation), so G = R(Exp(δθ̂))ᵀ, the rotation by the full −δθ̂.
// Both agree with the update to its own (first) order, but only (b) keeps what the update could
// not observe unobservable: a residual along H's null direction, ε = α u with u = R(q̂)ᵀ r_n
// (for gravity: nav-up in body axes), is q̂ ⊗ Exp(α u) ⊗ Exp(δθ̂) = Exp_n(α r_n) ⊗ q̂⁺, the same
// rotation about r_n at the new estimate, and G maps u to the new null direction R(q̂⁺)ᵀ r_n
// exactly. (a) turns P's axes by only half of δθ̂ while the estimate turns by all of it: the
// misalignment is a tilt–yaw cross-covariance ≈ ½|δθ̂| σ², which the next gravity update reads
// as yaw information, and a gravity-only filter then grows confident about its unobservable yaw
// (σ_yaw 30° → 4° in two updates from a 22° tilt error). (b) is the body-frame form of the
// identity reset of the invariant EKF for the nav-frame error (Barrau & Bonnabel, "The Invariant
// Extended Kalman Filter as a Stable Observer", IEEE TAC 62(4), 2017) and respects the
// observability rule of Huang, Mourikis & Roumeliotis ("Observability-based rules for designing
// consistent EKF SLAM estimators", IJRR 29(5), 2010). tests/test_attitude_filter_jacobians.cpp
// checks both Jacobians against central differences; tests/test_attitude_filter_consistency.cpp
// checks that gravity-only updates never shrink the variance about nav-up.
// Sources: J. Sola, "Quaternion kinematics for the error-state Kalman filter", arXiv:1711.02508
// (2017); Trawny & Roumeliotis (above); Barrau & Bonnabel; Huang et al. (above).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/detail/cholesky3.hpp"
#include "hamilton/detail/gyro_noise_integrals.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// Continuous-time gyro noise densities of the filter's model ω_m = ω + b + n_g, ḃ = n_b.
/// Datasheet units convert as: ARW in °/√h → rad/√s: × (π/180)/60; rate random walk in °/h/√h →
/// rad/s/√s: × (π/180)/3600². A bias-instability figure (a flicker floor, not a random walk) has
/// to be mapped to σ_b by the user (e.g. σ_b ≈ B·√(2 ln 2 / (π τ_c)) for a correlation time τ_c).
template <class T>
struct GyroNoise {
  T angle_random_walk = T(0);  ///< σ_g in rad/√s: white rate noise, E[n_g n_gᵀ] = σ_g² δ(t) I
  T bias_random_walk = T(0);   ///< σ_b in rad/s/√s: E[n_b n_bᵀ] = σ_b² δ(t) I
};

/// Whether the filter estimates the gyro bias (6 error states) or holds it fixed (3 states).
enum class GyroBias : std::uint8_t {
  fixed,      ///< 3×3 attitude covariance; the bias given at construction is subtracted, not estimated
  estimated,  ///< 6×6 covariance of [δθ, δb]; the bias is a random walk (GyroNoise::bias_random_walk)
};

/// Outcome of a measurement update. A rejected update changes nothing; when several reasons
/// apply, the status is the first in the order unhealthy, non_finite, zero_vector,
/// not_positive_definite.
enum class UpdateStatus : std::uint8_t {
  ok,                     ///< applied
  non_finite,             ///< a NaN/Inf in the measurement, the reference or the noise: nothing changed
  zero_vector,            ///< the measured or the reference vector is exactly zero: nothing changed
  not_positive_definite,  ///< σ ≤ 0 or σ² not a positive normal number, R not positive definite (or singular to within its rounding), or S not positive definite: nothing changed
  unhealthy,              ///< the filter's state holds a NaN/Inf (healthy() false, e.g. after a NaN gyro sample): nothing changed; reset() recovers
};

/// What a measurement update did.
template <class T>
struct UpdateResult {
  UpdateStatus status = UpdateStatus::ok;  ///< applied, or why not
  T nis = T(0);                            ///< normalised innovation squared yᵀ S⁻¹ y (0 when not applied)
};

// --- Free functions: the pieces, for filters with a larger state ---------------------------------

/// The attitude block of the discrete error transition, Φ_θθ = exp(−[ω dt]×) = R(Exp(ω dt))ᵀ:
/// δθ_{k+1} = Φ_θθ δθ_k for the right (body-frame) error under the exact step q ⊗ Exp(ω dt)
/// (Sola 2017, §5.4.3; closed form through the step quaternion of integrate_exponential).
/// @param omega_b the body rate ω̂ = ω_m − b held constant over the step (rad/s).
/// @param dt the step (s).
/// @return the 3×3 rotation matrix Φ_θθ.
/// Bad input: NaN/Inf propagate; dt < 0 gives the exact backward transition.
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> attitude_error_transition(
    const Eigen::MatrixBase<VectorDerived>& omega_b, const typename VectorDerived::Scalar& dt) noexcept {
  return to_rotation_matrix(from_rotation_vector(dt * omega_b)).transpose();
}

/// The bias block of the discrete error transition, Φ_θb = −dt J_r(ω dt) = −∫₀^dt exp(−[ω]× τ) dτ,
/// exact for ω constant over the step (J_r: right_jacobian).
/// @param omega_b the bias-corrected body rate (rad/s).
/// @param dt the step (s).
/// @return the 3×3 matrix Φ_θb.
/// Bad input: NaN/Inf propagate.
template <class VectorDerived>
[[nodiscard]] Matrix3<typename VectorDerived::Scalar> bias_error_transition(
    const Eigen::MatrixBase<VectorDerived>& omega_b, const typename VectorDerived::Scalar& dt) noexcept {
  return -dt * right_jacobian(dt * omega_b);
}

namespace detail {
/// The three distinct 3×3 blocks of the discrete process noise (see gyro_process_noise).
template <class T>
struct GyroProcessNoiseBlocks {
  Matrix3<T> attitude;  ///< Q_θθ
  Matrix3<T> cross;     ///< Q_θb (Q_bθ = Q_θbᵀ)
  T bias;               ///< Q_bb = bias · I
};

template <class T>
GyroProcessNoiseBlocks<T> gyro_process_noise_blocks(const Vector3<T>& phi, const T& dt,
                                                    const GyroNoise<T>& noise) noexcept {
  const T x = phi.x(), y = phi.y(), z = phi.z();
  const GyroNoiseCoefficients<T> c = gyro_noise_coefficients(x * x + y * y + z * z);
  const T sg2 = noise.angle_random_walk * noise.angle_random_walk;
  const T sb2 = noise.bias_random_walk * noise.bias_random_walk;
  const T qb = sb2 * dt;         // σ_b² dt
  const T q3 = qb * dt * dt / T(3);  // σ_b² dt³ / 3
  GyroProcessNoiseBlocks<T> q;
  q.attitude = q3 * identity_plus_skew_terms(x, y, z, T(0), T(3) * c.c3);
  q.attitude.diagonal().array() += sg2 * dt;
  q.cross = (T(-0.5) * qb * dt) * identity_plus_skew_terms(x, y, z, T(-2) * c.c1, T(2) * c.c2);
  q.bias = qb;
  return q;
}
}  // namespace detail

/// The discrete process noise of [δθ, δb] over one step with ω constant (rad/s), φ = ω dt,
/// θ = |φ|, K = [φ]×: Q = ∫₀^dt Φ(τ) G Q_c Gᵀ Φ(τ)ᵀ dτ in closed form,
///   Q_θθ = σ_g² dt I + σ_b² dt³ (I/3 + c₃ K²),  Q_θb = −σ_b² dt² (I/2 − c₁ K + c₂ K²),  Q_bb = σ_b² dt I,
/// c₁ = (θ − sin θ)/θ³, c₂ = (θ²/2 − 1 + cos θ)/θ⁴, c₃ = (θ³/3 − 2θ + 2 sin θ)/θ⁵ (series for small θ).
/// Trawny & Roumeliotis TR 2005-002 (closed-form Q_d, JPL translated); for an attitude-only
/// state use the upper-left block with σ_b = 0, i.e. σ_g² dt I.
/// @param omega_b the bias-corrected body rate (rad/s).
/// @param dt the step (s), ≥ 0.
/// @param noise σ_g and σ_b.
/// @return the symmetric 6×6 Q, positive semidefinite for dt ≥ 0.
/// Bad input: NaN/Inf propagate; dt < 0 gives a negative definite Q (not a covariance).
template <class VectorDerived>
[[nodiscard]] Eigen::Matrix<typename VectorDerived::Scalar, 6, 6> gyro_process_noise(
    const Eigen::MatrixBase<VectorDerived>& omega_b, const typename VectorDerived::Scalar& dt,
    const GyroNoise<typename VectorDerived::Scalar>& noise) noexcept {
  using T = typename VectorDerived::Scalar;
  const detail::GyroProcessNoiseBlocks<T> b = detail::gyro_process_noise_blocks(Vector3<T>(dt * omega_b), dt, noise);
  Eigen::Matrix<T, 6, 6> q;
  q.template topLeftCorner<3, 3>() = b.attitude;
  q.template topRightCorner<3, 3>() = b.cross;
  q.template bottomLeftCorner<3, 3>() = b.cross.transpose();
  q.template bottomRightCorner<3, 3>() = b.bias * Matrix3<T>::Identity();
  return q;
}

/// The predicted body-frame direction of a navigation-frame reference, h = R(q_nb)ᵀ r_n = q* r_n q.
/// Its Jacobian with respect to the right error δθ is +[h]× = skew(h): h(q ⊗ Exp(δθ)) = Exp(δθ)ᵀ h
/// ≈ h + h × δθ (Sola 2017, §6.1, for the local error).
/// @param q_nb the unit attitude.
/// @param reference_n the reference direction in the navigation frame.
/// @return h in the body frame.
/// Bad input: as rotate_inverse (exact only for unit q; NaN propagates).
template <class A, class VectorDerived>
[[nodiscard]] Vector3<typename A::Scalar> predict_direction(const QuaternionBase<A>& q_nb,
                                                           const Eigen::MatrixBase<VectorDerived>& reference_n) noexcept {
  return rotate_inverse(q_nb, reference_n);
}

// --- The filter ---------------------------------------------------------------------------------------

/// Error-state attitude filter around the quaternion loop: the nominal attitude is integrated by
/// an AttitudeLoop (the same exact step q ⊗ Exp((ω_m − b) dt) and renormalisation policy) and
/// the error covariance by the exact Φ and Q above; direction measurements update it.
/// State: q_nb, the gyro bias b (held fixed for GyroBias::fixed) and the covariance P of
/// [δθ, δb] (3×3 for GyroBias::fixed). Allocation-free, exception-free, trivially copyable
/// (float, double): P and b are kept as plain arrays.
/// @tparam T the scalar (float, double, long double).
/// @tparam Bias whether the gyro bias is estimated (6 error states) or fixed (3).
template <class T, GyroBias Bias = GyroBias::estimated>
class AttitudeFilter {
 public:
  /// The number of error states: 6 (δθ, δb) or 3 (δθ).
  static constexpr int kStates = Bias == GyroBias::estimated ? 6 : 3;
  /// The covariance type, kStates × kStates.
  using StateMatrix = Eigen::Matrix<T, kStates, kStates>;

  /// Starts from q_nb / |q_nb|, the covariance p0 and the bias estimate.
  /// @param q_nb the initial attitude (any finite non-zero scale, e.g. |q| = 1e200 or 1e-200: 1/|q|
  ///   is taken with a power-of-two rescale where |q|² over/underflows; zero or NaN gives an all-NaN
  ///   attitude and healthy() false).
  /// @param p0 the initial covariance of [δθ, δb] (rad², (rad/s)²), symmetric positive definite.
  /// @param noise the gyro noise densities.
  /// @param bias the initial (or, for GyroBias::fixed, the known) gyro bias (rad/s).
  /// @param policy the AttitudeLoop renormalisation policy between updates.
  AttitudeFilter(const Quaternion<T>& q_nb, const StateMatrix& p0, const GyroNoise<T>& noise,
                 const Vector3<T>& bias = Vector3<T>::Zero(), RenormalizationPolicy policy = RenormalizationPolicy{}) noexcept
      : loop_(unit(q_nb), policy), noise_(noise) {
    set_covariance(p0);
    set_bias(bias);
  }

  /// A diagonal initial covariance: σ_θ² for the attitude, σ_b² for the bias (ignored for GyroBias::fixed).
  /// @param sigma_attitude the 1σ attitude error per axis (rad).
  /// @param sigma_bias the 1σ bias error per axis (rad/s).
  /// @return diag(σ_θ² I₃, σ_b² I₃) (or σ_θ² I₃).
  [[nodiscard]] static StateMatrix diagonal_covariance(const T& sigma_attitude, const T& sigma_bias = T(0)) noexcept {
    StateMatrix p = StateMatrix::Zero();
    p.template topLeftCorner<3, 3>().diagonal().setConstant(sigma_attitude * sigma_attitude);
    if constexpr (kStates == 6) p.template bottomRightCorner<3, 3>().diagonal().setConstant(sigma_bias * sigma_bias);
    return p;
  }

  /// One gyro sample: q ← q ⊗ Exp((ω_m − b) dt) (AttitudeLoop::update_rate) and P ← Φ P Φᵀ + Q
  /// with the exact Φ and Q for a rate constant over dt (see the file comment), symmetrised.
  /// @param omega_measured_b the gyro reading ω_m in the body frame (rad/s).
  /// @param dt the sample interval (s).
  /// Bad input: no checks (the hot path). NaN/Inf make the state NaN from then on (healthy()
  /// turns false; reset() recovers). dt = 0 changes nothing, bit for bit (no renormalisation
  /// either); dt < 0 steps the attitude back but subtracts process noise, so P may lose positive
  /// definiteness: not a valid use. A vector of another scalar type is a compile error naming
  /// the fix (cast<T>()).
  template <class VectorDerived>
  void propagate(const Eigen::MatrixBase<VectorDerived>& omega_measured_b, const T& dt) noexcept {
    static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    if constexpr (std::is_same_v<T, typename VectorDerived::Scalar>) {  // else only the static_assert's message
      if (dt == T(0)) return;  // the loop's renormalisation schedule would otherwise still tick
      const Vector3<T> w = omega_measured_b - bias();
      loop_.update_rate(w, dt);
      const Vector3<T> phi = dt * w;
      const Matrix3<T> a = to_rotation_matrix(from_rotation_vector(phi)).transpose();
      Eigen::Map<StateMatrix> p(p_);
      if constexpr (kStates == 3) {
        const T sg2 = noise_.angle_random_walk * noise_.angle_random_walk;
        StateMatrix pn = a * p * a.transpose();
        pn.diagonal().array() += sg2 * dt;
        p = T(0.5) * (pn + pn.transpose());
      } else {
        const Matrix3<T> b = -dt * right_jacobian(phi);
        const detail::GyroProcessNoiseBlocks<T> q = detail::gyro_process_noise_blocks(phi, dt, noise_);
        // Φ = [[A, B], [0, I]]: Φ P Φᵀ by blocks, 6 products of 3×3 instead of 2 of 6×6.
        const Matrix3<T> ptb = p.template topRightCorner<3, 3>();
        const Matrix3<T> pbb = p.template bottomRightCorner<3, 3>();
        const Matrix3<T> m = a * ptb + b * pbb;                                   // new P_θb − Q_θb
        const Matrix3<T> n = a * p.template topLeftCorner<3, 3>() + b * ptb.transpose();
        Matrix3<T> ptt = n * a.transpose() + m * b.transpose() + q.attitude;
        ptt = T(0.5) * (ptt + ptt.transpose()).eval();
        const Matrix3<T> cross = m + q.cross;
        p.template topLeftCorner<3, 3>() = ptt;
        p.template topRightCorner<3, 3>() = cross;
        p.template bottomLeftCorner<3, 3>() = cross.transpose();
        p.template bottomRightCorner<3, 3>().diagonal().array() += q.bias;
      }
    }
  }

  /// A direction measurement with isotropic noise σ per axis (rad, ≈ the angular 1σ of the direction).
  /// @param measured_b the measured direction in the body frame (any finite non-zero length:
  ///   normalised here), e.g. the accelerometer's specific force at rest (points up) or the magnetometer's field.
  /// @param reference_n the same direction in the navigation frame (normalised here), e.g. up or magnetic north.
  /// @param sigma the noise 1σ of the unit measured direction per axis, > 0, with σ² a normal
  ///   number (√min ≤ σ ≤ √max: 1.5e-154 … 1.3e154 in double, 1.1e-19 … 1.8e19 in float).
  /// @return the status and the NIS; see the matrix overload.
  /// Bad input (checked, state unchanged; first match in this order): healthy() false → unhealthy;
  /// NaN/Inf in a vector or σ → non_finite; an exactly zero vector → zero_vector; σ ≤ 0 (also −0),
  /// or σ² overflowing or below the smallest normal number → not_positive_definite. A vector of
  /// another scalar type is a compile error naming the fix (cast<T>()).
  template <class D1, class D2>
  UpdateResult<T> update_direction(const Eigen::MatrixBase<D1>& measured_b, const Eigen::MatrixBase<D2>& reference_n,
                                   const T& sigma) noexcept {
    static_assert(std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar>,
                  "hamilton: mixed scalar types; use cast<T>()");
    const T s2 = sigma * sigma;
    // σ itself decides: σ² = +Inf from a finite σ is not non_finite, and (−σ)² must not pass.
    const bool sigma_valid = sigma > T(0) && s2 >= std::numeric_limits<T>::min() && s2 <= std::numeric_limits<T>::max();
    const bool sigma_finite = detail::all_finite(Eigen::Matrix<T, 1, 1>(sigma));
    if constexpr (std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar>) {
      return update(measured_b, reference_n, Matrix3<T>(s2 * Matrix3<T>::Identity()), sigma_finite,
                    sigma_valid ? RCheck::valid : RCheck::invalid);
    } else {
      return {UpdateStatus::non_finite, T(0)};  // not reached: the static_assert fails
    }
  }

  /// A direction measurement z = normalise(measured_b) against h = R(q)ᵀ r̂_n, H = [[h]×, 0]:
  /// S = H P Hᵀ + R, K = P Hᵀ S⁻¹, δx = K (z − h), Joseph form P ← (I − KH) P (I − KH)ᵀ + K R Kᵀ;
  /// injection q ← right_plus(q, δθ̂) (then normalised exactly), b ← b + δb̂; reset P ← G P Gᵀ
  /// with G = diag(R(Exp(δθ̂))ᵀ, I), the rotation that carries the update's unobservable
  /// direction to the new estimate's (derivation in the file comment). For an isotropic R the
  /// radial component of z − h is ignored exactly (h is an eigenvector of S and Hᵀ h = 0).
  /// @param measured_b the measured direction in the body frame (any finite non-zero length: a
  ///   vector whose squared norm over- or underflows is rescaled by a power of two first).
  /// @param reference_n the reference direction in the navigation frame (any finite non-zero length, likewise).
  /// @param noise_covariance R, the 3×3 covariance of the unit measured direction, symmetric positive
  ///   definite and not singular to within its rounding: rejected when 1/tr(R⁻¹) < 32 ε · max diag R
  ///   (tr(R⁻¹) is between 1/λ_min and 3/λ_min, so a condition number λ_max/λ_min below about
  ///   1/(96 ε), 4.7e13 in double and 8.7e4 in float, is always accepted; above 1/(32 ε), never).
  ///   A rank-2 tangent-plane R, e.g.
  ///   σ² (I − ĥĥᵀ), is rejected in every orientation: give the radial direction a variance, e.g. σ².
  /// @return ok and the NIS yᵀ S⁻¹ y (≈ χ² with 2 degrees of freedom for a consistent filter).
  /// Bad input (checked; the state is left unchanged and the status says why, the first that
  /// applies in this order): healthy() false → unhealthy; NaN/Inf in any argument → non_finite;
  /// an exactly zero vector → zero_vector; R not positive definite as above (e.g. σ = 0), or S
  /// not positive definite or overflowing → not_positive_definite. A vector or matrix of another
  /// scalar type is a compile error naming the fix (cast<T>()).
  template <class D1, class D2, class D3>
  UpdateResult<T> update_direction(const Eigen::MatrixBase<D1>& measured_b, const Eigen::MatrixBase<D2>& reference_n,
                                   const Eigen::MatrixBase<D3>& noise_covariance) noexcept {
    static_assert(std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar> &&
                      std::is_same_v<T, typename D3::Scalar>,
                  "hamilton: mixed scalar types; use cast<T>()");
    if constexpr (std::is_same_v<T, typename D1::Scalar> && std::is_same_v<T, typename D2::Scalar> &&
                  std::is_same_v<T, typename D3::Scalar>) {
      return update(measured_b, reference_n, Matrix3<T>(noise_covariance), true, RCheck::factorise);
    } else {
      return {UpdateStatus::non_finite, T(0)};  // not reached: the static_assert fails
    }
  }

  /// The floor of 1/(tr(R⁻¹) · max diag R) below which R is taken as singular (see update_direction).
  static constexpr T kNoiseConditionFloor = T(32) * std::numeric_limits<T>::epsilon();

 private:
  enum class RCheck : std::uint8_t { factorise, valid, invalid };

  /// R positive definite with 1/(tr(R⁻¹) max diag R) ≥ 32 ε. tr(R⁻¹) ∈ [1/λ_min, 3/λ_min] whatever
  /// the orientation (a pivot test alone is not: with the null vector's last component small,
  /// the last pivot of a rounded singular R is λ_min / v₂², far above rounding).
  [[nodiscard]] static bool noise_well_conditioned(const Matrix3<T>& r) noexcept {
    const detail::Cholesky3<T> c = detail::cholesky3(r);
    if (!c.ok) return false;
    T dmax = r(0, 0);
    if (r(1, 1) > dmax) dmax = r(1, 1);
    if (r(2, 2) > dmax) dmax = r(2, 2);
    return c.inverse_trace() * dmax * kNoiseConditionFloor <= T(1);  // NaN, Inf: false
  }

  /// q / |q| for any finite non-zero scale: where |q|² over/underflows, q is first scaled by the
  /// power of two that brings its largest component to [1, 2) (exact, also for subnormal
  /// components, whose 1/|q| itself would overflow). Zero, NaN, Inf: as normalized().
  [[nodiscard]] static Quaternion<T> unit(const Quaternion<T>& q) noexcept {
    if (detail::in_normal_range(q.squared_norm())) return q.normalized();
    const T m = detail::max_magnitude(q.w(), q.x(), q.y(), q.z());
    if (!(m > T(0) && m <= detail::largest_finite<T>())) return q.normalized();
    const detail::Rescale<T> r = detail::rescale_by(m);
    return Quaternion<T>(r(q.w()), r(q.x()), r(q.y()), r(q.z())).normalized();
  }

  /// v / |v| into `out`; false for an exactly zero v (v finite).
  [[nodiscard]] static bool unit_vector(Vector3<T> v, Vector3<T>& out) noexcept {
    using std::sqrt;
    T n2 = v.squaredNorm();
    if (!(n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max())) {
      n2 = detail::rescale_vector(v);  // rare: brings the largest component to [1, 2)
      if (!(n2 > T(0))) return false;
    }
    out = v / sqrt(n2);
    return true;
  }

  UpdateResult<T> update(const Vector3<T>& zm, const Vector3<T>& rn, const Matrix3<T>& r, bool noise_finite,
                         RCheck r_check) noexcept {
    if (!healthy()) return {UpdateStatus::unhealthy, T(0)};
    // The isotropic overload checks σ itself (noise_finite): its σ² may overflow from a finite σ.
    if (!noise_finite || !detail::all_finite(zm) || !detail::all_finite(rn) ||
        (r_check == RCheck::factorise && !detail::all_finite(r))) {
      return {UpdateStatus::non_finite, T(0)};
    }
    Vector3<T> z, rhat;
    if (!unit_vector(zm, z) || !unit_vector(rn, rhat)) return {UpdateStatus::zero_vector, T(0)};
    // R itself must be positive definite, with a margin: a singular R (e.g. rank 2 in the tangent
    // plane) makes S singular along h in exact arithmetic, yet both factorisations may succeed on
    // rounding-level pivots.
    if (r_check == RCheck::invalid || (r_check == RCheck::factorise && !noise_well_conditioned(r))) {
      return {UpdateStatus::not_positive_definite, T(0)};
    }
    const Vector3<T> h = predict_direction(attitude(), rhat);
    const Matrix3<T> ht = skew(h);  // H = [ht, 0]
    Eigen::Map<StateMatrix> p(p_);
    const Eigen::Matrix<T, kStates, 3> pht = p.template leftCols<3>() * ht.transpose();
    const Matrix3<T> s = ht * pht.template topRows<3>() + r;
    const detail::Cholesky3<T> llt = detail::cholesky3(s);
    if (!llt.ok) return {UpdateStatus::not_positive_definite, T(0)};
    Eigen::Matrix<T, 3, kStates> kt = pht.transpose();
    llt.solve_in_place(kt);  // Kᵀ = S⁻¹ H P (S symmetric)
    const Eigen::Matrix<T, kStates, 3> k = kt.transpose();
    const Vector3<T> y = z - h;
    const T nis = llt.inverse_quadratic_form(y);
    const Eigen::Matrix<T, kStates, 1> dx = k * y;
    StateMatrix ikh = StateMatrix::Identity();
    ikh.template leftCols<3>() -= k * ht;
    StateMatrix pn = ikh * p * ikh.transpose() + k * r * k.transpose();
    // Injection and reset (G = R(Exp(δθ̂))ᵀ: see the file comment).
    const Vector3<T> dtheta = dx.template head<3>();
    const Quaternion<T> step = from_rotation_vector(dtheta);
    loop_.reset((attitude() * step).normalized());  // right_plus(q, δθ̂)
    if constexpr (kStates == 6) set_bias(Vector3<T>(bias() + dx.template tail<3>()));
    const Matrix3<T> g = to_rotation_matrix(step).transpose();
    pn.template topLeftCorner<3, 3>() = (g * pn.template topLeftCorner<3, 3>() * g.transpose()).eval();
    if constexpr (kStates == 6) {
      pn.template topRightCorner<3, 3>() = (g * pn.template topRightCorner<3, 3>()).eval();
      pn.template bottomLeftCorner<3, 3>() = pn.template topRightCorner<3, 3>().transpose();
    }
    p = T(0.5) * (pn + pn.transpose());
    return {UpdateStatus::ok, nis};
  }

 public:
  /// Restarts from a new attitude (normalised), covariance and bias, keeping the noise model and policy.
  /// @param q_nb the attitude (any finite non-zero scale, as in the constructor).
  /// @param p0 the covariance.
  /// @param bias the bias (rad/s).
  void reset(const Quaternion<T>& q_nb, const StateMatrix& p0, const Vector3<T>& bias = Vector3<T>::Zero()) noexcept {
    loop_.reset(unit(q_nb));
    set_covariance(p0);
    set_bias(bias);
  }

  /// The attitude estimate q_nb (body → navigation).
  /// @return a reference to the loop's attitude.
  [[nodiscard]] const Quaternion<T>& attitude() const noexcept { return loop_.attitude(); }
  /// The covariance of [δθ, δb] (or δθ), δθ the body-frame rotation vector of q_true ⊖ q.
  /// @return a copy of P.
  [[nodiscard]] StateMatrix covariance() const noexcept { return Eigen::Map<const StateMatrix>(p_); }
  /// The gyro bias estimate (the fixed bias for GyroBias::fixed).
  /// @return b in rad/s.
  [[nodiscard]] Vector3<T> bias() const noexcept { return Eigen::Map<const Vector3<T>>(b_); }
  /// The gyro noise model.
  /// @return σ_g and σ_b.
  [[nodiscard]] const GyroNoise<T>& noise() const noexcept { return noise_; }
  /// The quaternion loop that integrates the nominal attitude.
  /// @return the loop (its policy, healthy()).
  [[nodiscard]] const AttitudeLoop<T>& loop() const noexcept { return loop_; }
  /// False once the attitude, the bias or the covariance holds a NaN or Inf; reset() recovers.
  /// @return whether every state component is finite.
  [[nodiscard]] bool healthy() const noexcept {
    return loop_.healthy() && detail::all_finite(Eigen::Map<const StateMatrix>(p_)) &&
           detail::all_finite(Eigen::Map<const Vector3<T>>(b_));
  }

 private:
  void set_covariance(const StateMatrix& p) noexcept {
    Eigen::Map<StateMatrix> m(p_);
    m = p;
  }
  void set_bias(const Vector3<T>& b) noexcept {
    Eigen::Map<Vector3<T>> m(b_);
    m = b;
  }

  AttitudeLoop<T> loop_;
  GyroNoise<T> noise_;
  T p_[static_cast<std::size_t>(kStates * kStates)] = {};
  T b_[3] = {T(0), T(0), T(0)};
};

}  // namespace hamilton
