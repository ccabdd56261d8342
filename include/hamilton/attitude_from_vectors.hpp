#pragma once
// Attitude from vector observations (Wahba's problem): the q_nb minimising the loss
// L(q) = ½ Σ wᵢ |rᵢ − R(q_nb) bᵢ|² for unit body-frame observations bᵢ and their navigation-frame
// references rᵢ (v_n = R(q_nb) v_b). Davenport's q-method (Markley & Mortari, "Quaternion attitude
// estimation using vector observations", J. Astronaut. Sci. 48(2-3):359, 2000): q_nb is the
// dominant eigenvector of the traceless 4×4 K built from B = Σ wᵢ bᵢ rᵢᵀ, the same matrix as
// Horn's N (detail::horn_matrix), and L = Σ wᵢ − λ₁. TRIAD (Black 1964; Markley & Mortari 2000) for
// exactly two vectors, the first trusted exactly.
// Typical use: IMU initial alignment from the accelerometer (gravity) and the magnetometer (north).

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/detail/symmetric_eigen4.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// What attitude_from_vectors and triad found.
enum class AttitudeStatus {
  ok,               ///< a unique optimum
  size_mismatch,    ///< body and reference (or weights) differ in count, or a matrix is not 3×N; q_nb NaN
  too_few_vectors,  ///< fewer than 2 vectors (or fewer than 2 with positive weight): the rotation about a single vector is free; q_nb NaN (attitude_from_single_vector gives the minimal one by name)
  non_finite,       ///< a NaN/Inf component or weight; q_nb NaN
  invalid_weights,  ///< a negative weight, or all weights zero; q_nb NaN
  zero_vector,      ///< an observation or reference that is exactly zero (every finite non-zero length is normalised exactly, after a power-of-two rescaling); q_nb NaN
  parallel_vectors, ///< all observations (or all references) parallel or antiparallel, to √ε of the eigen-gap: the rotation about them is undetermined; q_nb is one of the minimisers
};

/// The result of attitude_from_vectors and triad.
template <class T>
struct AttitudeEstimate {
  Quaternion<T> q_nb;      ///< body → navigation, unit, canonical sign (w ≥ 0)
  AttitudeStatus status;   ///< see AttitudeStatus
  T loss;                  ///< Wahba's loss ½ Σ wᵢ |rᵢ − R bᵢ|² = Σ wᵢ − λ₁ at q_nb (0 for triad)
  T relative_gap;          ///< (λ₁ − λ₂)/‖K‖_F (1 for a successful triad): 0 means undetermined

  /// True for AttitudeStatus::ok.
  /// @return status == AttitudeStatus::ok
  [[nodiscard]] bool ok() const noexcept { return status == AttitudeStatus::ok; }
};

namespace detail {

template <class T>
[[nodiscard]] inline AttitudeEstimate<T> attitude_failure(AttitudeStatus status) noexcept {
  return {nan_quaternion<T>(), status, quiet_nan<T>(), quiet_nan<T>()};
}

/// v/|v| for a finite v ≠ 0 of any length: v is first scaled by a power of two (exact) so that
/// its largest component is in [1, 2), where |v|² neither over- nor underflows.
template <class T>
[[nodiscard]] inline Vector3<T> unit_direction(const Vector3<T>& v) noexcept {
  using std::abs;
  T m = abs(v.x());
  if (abs(v.y()) > m) m = abs(v.y());
  if (abs(v.z()) > m) m = abs(v.z());
  const Rescale<T> s = rescale_by(m);
  const Vector3<T> u(s(v.x()), s(v.y()), s(v.z()));
  return u / u.norm();
}

template <class T, class DB, class DR>
[[nodiscard]] inline AttitudeEstimate<T> q_method(const Eigen::MatrixBase<DB>& body, const Eigen::MatrixBase<DR>& reference,
                                                  const T* w) noexcept {
  using std::isfinite;
  using std::sqrt;
  const Eigen::Index n = body.cols();
  if (body.rows() != 3 || reference.rows() != 3 || reference.cols() != n)
    return attitude_failure<T>(AttitudeStatus::size_mismatch);
  if (n < 2) return attitude_failure<T>(AttitudeStatus::too_few_vectors);
  if (!all_finite(body) || !all_finite(reference)) return attitude_failure<T>(AttitudeStatus::non_finite);
  // Weights: checked, then scaled by a power of two so that the largest is in [1, 2): Σ wᵢ
  // cannot overflow for finite weights (at most N · 2), and the loss is scaled back at the end.
  T wmin(1), wmax(1);
  Eigen::Index positive = n;
  if (w) {
    wmax = T(0);
    positive = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!isfinite(w[i])) return attitude_failure<T>(AttitudeStatus::non_finite);
      wmin = w[i] < wmin ? w[i] : wmin;
      wmax = w[i] > wmax ? w[i] : wmax;
      positive += w[i] > T(0) ? 1 : 0;
    }
    if (wmin < T(0) || !(wmax > T(0))) return attitude_failure<T>(AttitudeStatus::invalid_weights);
  }
  const Rescale<T> ws = rescale_by(wmax);
  Matrix3<T> B = Matrix3<T>::Zero();
  T W(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vector3<T> b = body.col(i), r = reference.col(i);
    if ((b.array() == T(0)).all() || (r.array() == T(0)).all()) return attitude_failure<T>(AttitudeStatus::zero_vector);
    const T wi = w ? ws(w[i]) : T(1);
    W += wi;
    B.noalias() += (wi * unit_direction(b)) * unit_direction(r).transpose();  // w b̂ r̂ᵀ
  }
  if (positive < 2) return attitude_failure<T>(AttitudeStatus::too_few_vectors);
  const DominantEigen4<T> e = dominant_eigen4(horn_matrix(B), W);  // λ₁ ≤ Σ wᵢ for unit vectors
  AttitudeEstimate<T> r;
  r.q_nb = canonical(Quaternion<T>(e.vector(0), e.vector(1), e.vector(2), e.vector(3)));
  const T loss = W - e.value;
  r.loss = loss > T(0) ? (w ? ws.up(loss) : loss) : T(0);
  r.relative_gap = e.relative_gap;
  r.status = e.relative_gap <= sqrt(std::numeric_limits<T>::epsilon()) ? AttitudeStatus::parallel_vectors
                                                                        : AttitudeStatus::ok;
  return r;
}

}  // namespace detail

/// Davenport's q-method with equal weights: the q_nb minimising ½ Σ |r̂ᵢ − R(q_nb) b̂ᵢ|².
/// Each column is normalised first (b̂ = b/|b|), so raw accelerometer (m/s²) and magnetometer
/// (µT) readings may be passed as they are; the weights alone set their relative trust.
/// Any finite non-zero length works (subnormal to the largest finite: each column is scaled by a
/// power of two before it is normalised).
/// Bad input (checked in this order; see AttitudeStatus): not 3×N or count mismatch →
/// size_mismatch; N < 2 → too_few_vectors; NaN/Inf → non_finite; a zero vector → zero_vector;
/// relative eigen-gap ≤ √ε (two vectors closer than about 2 ε^{1/4} rad to parallel or
/// antiparallel: 2.5e-4 rad double, 0.037 rad float) → parallel_vectors.
/// @param body 3×N observations in the body frame (any lengths but zero)
/// @param reference 3×N the same directions in the navigation frame
/// @return q_nb, the Wahba loss and a status
template <class DB, class DR>
[[nodiscard]] inline AttitudeEstimate<typename DB::Scalar> attitude_from_vectors(const Eigen::MatrixBase<DB>& body,
                                                                                 const Eigen::MatrixBase<DR>& reference) noexcept {
  static_assert(std::is_same_v<typename DB::Scalar, typename DR::Scalar>, "hamilton: same scalar type for body and reference");
  return detail::q_method<typename DB::Scalar>(body, reference, nullptr);
}

/// Davenport's q-method: the q_nb minimising Wahba's ½ Σ wᵢ |r̂ᵢ − R(q_nb) b̂ᵢ|² (Markley &
/// Mortari 2000). For independent sensors with angular noise σᵢ (rad) the
/// maximum-likelihood weights are wᵢ = 1/σᵢ² (any common factor cancels). Zero weights drop a
/// vector; at least two must be positive. Any finite weights work (they are scaled by a power of
/// two, so Σ wᵢ does not overflow; loss is in the caller's units and may itself overflow to Inf).
/// Order: NaN/Inf → non_finite; negative or all-zero weights → invalid_weights; a zero vector →
/// zero_vector; fewer than two positive weights → too_few_vectors; otherwise as the unweighted
/// overload.
/// @param body 3×N observations in the body frame
/// @param reference 3×N the same directions in the navigation frame
/// @param weights N non-negative weights (Eigen vector expression)
/// @return q_nb, the Wahba loss and a status
template <class DB, class DR, class DW>
[[nodiscard]] inline AttitudeEstimate<typename DB::Scalar> attitude_from_vectors(const Eigen::MatrixBase<DB>& body,
                                                                                 const Eigen::MatrixBase<DR>& reference,
                                                                                 const Eigen::MatrixBase<DW>& weights) {
  using T = typename DB::Scalar;
  static_assert(std::is_same_v<T, typename DR::Scalar> && std::is_same_v<T, typename DW::Scalar>,
                "hamilton: same scalar type for body, reference and weights");
  if (weights.size() != body.cols()) return detail::attitude_failure<T>(AttitudeStatus::size_mismatch);
  const Eigen::Matrix<T, Eigen::Dynamic, 1> w = weights;
  return detail::q_method<T>(body, reference, w.data());
}

/// Davenport's q-method with the weights in a std::vector (see the Eigen overload).
/// @param body 3×N observations in the body frame
/// @param reference 3×N the same directions in the navigation frame
/// @param weights N non-negative weights
/// @return q_nb, the Wahba loss and a status
template <class DB, class DR>
[[nodiscard]] inline AttitudeEstimate<typename DB::Scalar> attitude_from_vectors(
    const Eigen::MatrixBase<DB>& body, const Eigen::MatrixBase<DR>& reference,
    const std::vector<typename DB::Scalar>& weights) noexcept {
  using T = typename DB::Scalar;
  static_assert(std::is_same_v<T, typename DR::Scalar>, "hamilton: same scalar type for body and reference");
  if (static_cast<Eigen::Index>(weights.size()) != body.cols()) return detail::attitude_failure<T>(AttitudeStatus::size_mismatch);
  return detail::q_method<T>(body, reference, weights.data());
}

/// TRIAD: the q_nb that maps b₁ exactly onto r₁ and b₂ as close to r₂ as that allows (Markley &
/// Mortari 2000): with t₁ = v₁/|v₁|, t₂ = (v₁ × v₂)/|v₁ × v₂|, t₃ = t₁ × t₂ in each frame,
/// R = [t₁ʳ t₂ʳ t₃ʳ][t₁ᵇ t₂ᵇ t₃ᵇ]ᵀ. Use it when the first sensor is much better than the second
/// (accelerometer at rest before magnetometer); the q-method weighs them instead.
/// Bad input: a non-finite or an exactly zero vector → non_finite / zero_vector (any other length
/// is normalised exactly, as in attitude_from_vectors); b₁ ∥ b₂ or r₁ ∥ r₂
/// (|t̂₁ × v̂₂| ≤ √ε, i.e. within √ε rad of parallel or antiparallel) → parallel_vectors; q_nb NaN.
/// @param b1 first observation, body frame (trusted exactly)
/// @param b2 second observation, body frame
/// @param r1 first reference, navigation frame
/// @param r2 second reference, navigation frame
/// @return q_nb (canonical sign), loss 0, relative_gap 1 when ok
template <class D1, class D2, class D3, class D4>
[[nodiscard]] inline AttitudeEstimate<typename D1::Scalar> triad(const Eigen::MatrixBase<D1>& b1,
                                                                 const Eigen::MatrixBase<D2>& b2,
                                                                 const Eigen::MatrixBase<D3>& r1,
                                                                 const Eigen::MatrixBase<D4>& r2) noexcept {
  using std::sqrt;
  using T = typename D1::Scalar;
  static_assert(D1::SizeAtCompileTime == 3 && D2::SizeAtCompileTime == 3 && D3::SizeAtCompileTime == 3 &&
                    D4::SizeAtCompileTime == 3,
                "hamilton: triad takes four 3-vectors");
  const Vector3<T> v[4] = {b1, b2, r1, r2};
  for (const auto& x : v)
    if (!detail::all_finite(x)) return detail::attitude_failure<T>(AttitudeStatus::non_finite);
  for (const auto& x : v)
    if ((x.array() == T(0)).all()) return detail::attitude_failure<T>(AttitudeStatus::zero_vector);
  const T lim = sqrt(std::numeric_limits<T>::epsilon());
  Matrix3<T> frame[2];
  for (int f = 0; f < 2; ++f) {
    const Vector3<T> t1 = detail::unit_direction(v[2 * f]);  // any finite non-zero length
    const Vector3<T> u2 = detail::unit_direction(v[2 * f + 1]);
    const Vector3<T> c = t1.cross(u2);
    const T nc = c.norm();
    if (!(nc > lim)) return detail::attitude_failure<T>(AttitudeStatus::parallel_vectors);
    const Vector3<T> t2 = c / nc;
    frame[f].col(0) = t1;
    frame[f].col(1) = t2;
    frame[f].col(2) = t1.cross(t2);
  }
  const Matrix3<T> R = frame[1] * frame[0].transpose();
  return {from_rotation_matrix(R).normalized(), AttitudeStatus::ok, T(0), T(1)};
}

/// The attitude from a single vector pair, with the rotation about that vector left free and
/// resolved by the minimal-rotation convention: from_two_vectors(b, r), the smallest rotation
/// taking b̂ to r̂ (antiparallel: a half turn about an axis ⟂ b). With gravity alone this fixes
/// roll and pitch while yaw is arbitrary (not zero in general): it is not a full attitude, hence the
/// explicit name. Zero or non-finite input: NaN (as from_two_vectors).
/// @param body the observation in the body frame
/// @param reference its direction in the navigation frame
/// @return a q_nb with R(q_nb) b̂ = r̂ (canonical sign)
template <class D1, class D2>
[[nodiscard]] inline Quaternion<typename D1::Scalar> attitude_from_single_vector(const Eigen::MatrixBase<D1>& body,
                                                                                const Eigen::MatrixBase<D2>& reference) noexcept {
  return canonical(from_two_vectors(body, reference));
}

}  // namespace hamilton
