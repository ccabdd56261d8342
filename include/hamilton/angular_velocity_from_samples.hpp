#pragma once
// Angular velocity of a sampled attitude series (tₖ, qₖ) by central differences on the manifold:
// in qₖ's body frame the curve θ(t) = Log(qₖ* ⊗ q(t)) has θ(tₖ) = 0 and θ̇(tₖ) = ω_b(tₖ) exactly
// (J_r(0) = I), and its samples θⱼ = Log(qₖ* ⊗ qⱼ) are rotation vectors of relative rotations,
// not the naive 2 q* q̇ of differenced components (which leaves the unit sphere and mixes the
// signs of q and −q). ω_b(tₖ) is the derivative at tₖ of the Lagrange polynomial through the
// stencil's (tⱼ − tₖ, θⱼ), any spacing:
//   ω_b(tₖ) ≈ Σ_{j≠k} wⱼ θⱼ,   wⱼ = ∏_{m≠j,k} (tₖ − tₘ) / ((tⱼ − tₖ) ∏_{m≠j,k} (tⱼ − tₘ))
// second order: stencil k−1, k, k+1,  ω_b = (h₋² θₖ₊₁ − h₊² θₖ₋₁)/(h₊ h₋ (h₊ + h₋)), error
//   −(h₊h₋/6) θ⃛ + O(h³) (h₋ = tₖ − tₖ₋₁, h₊ = tₖ₊₁ − tₖ; (θₖ₊₁ − θₖ₋₁)/2h when equal);
// fourth order: stencil k−2 … k+2, error O(h⁴) (equal spacing: (8(θ₊₁ − θ₋₁) − (θ₊₂ − θ₋₂))/12h).
// At the ends the stencil is the 3 (5) samples nearest, one-sided: the same orders, larger
// constants. The navigation-frame rate is ω_n(tₖ) = qₖ ω_b(tₖ) qₖ*.
// Samples must be less than π apart in rotation (shortest-path Log: faster motion aliases).

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// The order of the differences of angular_velocity_from_samples.
enum class DifferenceOrder {
  second = 2,  ///< 3-sample stencils
  fourth = 4,  ///< 5-sample stencils
};

/// The frame of a returned angular velocity.
enum class RateFrame {
  body,  ///< ω_b: q̇ = ½ q ⊗ ω_b
  nav,   ///< ω_n = q ω_b q*: q̇ = ½ ω_n ⊗ q
};

/// What angular_velocity_from_samples found, in the order checked.
enum class SampledRateStatus {
  ok,                    ///< rates written
  too_few_samples,       ///< fewer than 3 (second order) or 5 (fourth order) samples; every output NaN
  non_finite,            ///< a NaN/Inf time or component; every output NaN
  zero_quaternion,       ///< a sample with zero norm; every output NaN
  non_increasing_times,  ///< tₖ₊₁ ≤ tₖ somewhere; every output NaN
};

/// ω at every sample of (times[k], attitudes[k]), k < n (see the header comment).
/// @param times the sample times (s), strictly increasing
/// @param attitudes the attitudes q_nb (any signs, any non-zero scale: Log of relative rotations)
/// @param n the number of samples
/// @param omega the output, n vectors (rad/s), in `frame`
/// @param order second (3 samples per stencil) or fourth (5)
/// @param frame body (default) or nav
/// @return the status; on failure all n outputs are NaN. No allocation, no exception.
template <class T>
[[nodiscard]] inline SampledRateStatus angular_velocity_from_samples(const T* times, const Quaternion<T>* attitudes,
                                                                     std::size_t n, Vector3<T>* omega,
                                                                     DifferenceOrder order = DifferenceOrder::second,
                                                                     RateFrame frame = RateFrame::body) noexcept {
  using std::isfinite;
  const std::size_t m = order == DifferenceOrder::fourth ? 5 : 3;
  SampledRateStatus status = SampledRateStatus::ok;
  if (n < m || times == nullptr || attitudes == nullptr) {
    status = SampledRateStatus::too_few_samples;
  } else {
    for (std::size_t k = 0; k < n && status == SampledRateStatus::ok; ++k)
      if (!isfinite(times[k]) || !detail::all_finite(attitudes[k].coeffs())) status = SampledRateStatus::non_finite;
    for (std::size_t k = 0; k < n && status == SampledRateStatus::ok; ++k)
      if (!(attitudes[k].squared_norm() >= std::numeric_limits<T>::min())) status = SampledRateStatus::zero_quaternion;
    for (std::size_t k = 0; k + 1 < n && status == SampledRateStatus::ok; ++k)
      if (!(times[k + 1] > times[k])) status = SampledRateStatus::non_increasing_times;
  }
  if (status != SampledRateStatus::ok) {
    const T nan = detail::quiet_nan<T>();
    if (omega != nullptr)
      for (std::size_t k = 0; k < n; ++k) omega[k] = Vector3<T>(nan, nan, nan);
    return status;
  }
  for (std::size_t k = 0; k < n; ++k) {
    // The m samples nearest k: centred, shifted inward at the ends.
    const std::size_t half = m / 2;
    const std::size_t first = k < half ? 0 : (k + half >= n ? n - m : k - half);
    const Quaternion<T> qk_conj = attitudes[k].conjugate();
    Vector3<T> w = Vector3<T>::Zero();
    for (std::size_t j = first; j < first + m; ++j) {
      if (j == k) continue;
      const T hj = times[j] - times[k];
      T num(1), den = hj;
      for (std::size_t l = first; l < first + m; ++l) {
        if (l == j || l == k) continue;
        num *= times[k] - times[l];
        den *= times[j] - times[l];
      }
      w += to_rotation_vector(qk_conj * attitudes[j]) * (num / den);
    }
    omega[k] = frame == RateFrame::nav ? Vector3<T>(rotate(attitudes[k].normalized(), w)) : w;
  }
  return status;
}

}  // namespace hamilton
