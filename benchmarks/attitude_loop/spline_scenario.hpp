#pragma once
// attitude_loop: the spline scenario (--scenario spline), a generic smooth trajectory: a cubic
// RotationBSpline in long double with knots every 0.1 s (1000 samples, so every sample interval
// lies inside one segment, where ω_b is analytic), control points a seeded random walk with
// neighbours 0.05–0.3 rad apart about uniform axes (|ω_b| ≈ 0.5–3 rad/s, changing direction on
// the scale of the knot spacing).
//   truth       the spline's attitude at each sample instant (long double);
//   rates       ω_b at each interval's midpoint (as in the coning scenario);
//   increments  ∫ω_b over each 100 µs interval by 5-point Gauss–Legendre quadrature of the
//               spline's own ω_b, in long double. Its truncation, h¹¹·(5!)⁴/(11·(10!)³)·|ω⁽¹⁰⁾|,
//               is below 1e-40 rad for this spline (ω varies on the 0.1 s knot scale). What is
//               left is rounding: of the sum (≈ ε_ld |Δθ| ≈ 3e-23 rad) and of the nodes' times
//               (ulp(t)·|ω̇|·h, ≈ 1e-21 rad at t = 10 s). The runner prints the largest |GL5 − GL7|
//               over every 16th interval, which measures both (1.2e-21 rad for the default 10 s):
//               eight orders of magnitude below the double loop's own error per step.

#include <cmath>
#include <cstddef>
#include <memory>
#include <random>
#include <vector>

#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation_bspline.hpp"

namespace attitude_loop {

using hamilton::Quaternion;
using hamilton::Vector3;

constexpr long double kSplineKnotSpacing = 0.1L;  // s
constexpr long double kSplineMinStep = 0.05L;     // rad between neighbouring control points
constexpr long double kSplineMaxStep = 0.3L;
constexpr unsigned long long kSplineSeed = 20261218ull;

/// The trajectory: the control points and the spline viewing them (kept together, not copied).
struct SplineTrajectory {
  std::vector<Quaternion<long double>> control_points;
  hamilton::RotationBSpline<long double> spline;
  SplineTrajectory(const SplineTrajectory&) = delete;
  SplineTrajectory& operator=(const SplineTrajectory&) = delete;
  explicit SplineTrajectory(std::size_t samples, long double sample_interval) {
    const long double duration = static_cast<long double>(samples) * sample_interval;
    const std::size_t segments = static_cast<std::size_t>(std::ceil(duration / kSplineKnotSpacing)) + 1;
    std::mt19937_64 rng(kSplineSeed);
    std::normal_distribution<long double> n(0.0L, 1.0L);
    std::uniform_real_distribution<long double> step(kSplineMinStep, kSplineMaxStep);
    Quaternion<long double> q(n(rng), n(rng), n(rng), n(rng));
    q = q.normalized();
    for (std::size_t i = 0; i < segments + 3; ++i) {
      control_points.push_back(q);
      Vector3<long double> axis(n(rng), n(rng), n(rng));
      axis.normalize();
      q = (q * hamilton::from_rotation_vector((step(rng) * axis).eval())).normalized();
    }
    spline = hamilton::RotationBSpline<long double>(control_points, 0.0L, kSplineKnotSpacing);
  }
};

/// ∫ ω_b dt over [a, b] by n-point Gauss–Legendre quadrature (n = 5 or 7), long double.
inline Vector3<long double> gauss_legendre_increment(const hamilton::RotationBSpline<long double>& s, long double a,
                                                     long double b, int n) {
  // Nodes x_i and weights w_i on [−1, 1] (Abramowitz & Stegun, Table 25.4), the symmetric halves.
  static constexpr long double x5[] = {0.0L, 0.538469310105683091036314420700L, 0.906179845938663992797626878299L};
  static constexpr long double w5[] = {0.568888888888888888888888888889L, 0.478628670499366468041291514836L,
                                       0.236926885056189087514264040720L};
  static constexpr long double x7[] = {0.0L, 0.405845151377397166906606412077L, 0.741531185599394439863864773281L,
                                       0.949107912342758524526189684048L};
  static constexpr long double w7[] = {0.417959183673469387755102040816L, 0.381830050505118944950369775489L,
                                       0.279705391489276667901467771424L, 0.129484966168869693270611432679L};
  const long double* x = n == 7 ? x7 : x5;
  const long double* w = n == 7 ? w7 : w5;
  const int half = n == 7 ? 4 : 3;
  const long double c = 0.5L * (a + b), r = 0.5L * (b - a);
  Vector3<long double> sum = w[0] * s.angular_velocity_body(c);
  for (int i = 1; i < half; ++i)
    sum += w[i] * (s.angular_velocity_body(c - r * x[i]) + s.angular_velocity_body(c + r * x[i]));
  return r * sum;
}

}  // namespace attitude_loop
