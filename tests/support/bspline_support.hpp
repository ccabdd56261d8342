#pragma once
// Inputs and references for the RotationBSpline tests (test_rotation_bspline*.cpp):
//   random_control_points   a random walk on SO(3): q_{i+1} = q_i ⊗ Exp(φ_i), |φ_i| uniform in
//                           [min_angle, max_angle] about a uniform axis, built in long double and
//                           rounded to T (q_0 uniform);
//   segment_view            the spline of one segment alone (its Order control points): the same
//                           formula as the full spline on that segment, extrapolated smoothly past
//                           its ends, so central differences at a knot see one analytic branch;
//   attitude_derivatives    q̇ and q̈ of a long-double spline by 6th-order central differences, the
//                           ω_b = 2 vec(q* q̇), ω_n = 2 vec(q̇ q*) and ω̇_b = 2 vec(q̇* q̇ + q* q̈)
//                           they give, and bounds on their own errors.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation_bspline.hpp"
#include "test_support.hpp"

namespace hamilton::test {

/// n control points of a random walk with neighbour angles in [min_angle, max_angle] (rad).
template <class T, class Rng>
std::vector<Quaternion<T>> random_control_points(Rng& rng, std::size_t n, long double min_angle,
                                                 long double max_angle) {
  std::uniform_real_distribution<long double> angle(min_angle, max_angle);
  std::vector<Quaternion<T>> out;
  out.reserve(n);
  Quaternion<long double> q = random_unit_quaternion<long double>(rng);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(q.template cast<T>());
    const Eigen::Matrix<long double, 3, 1> axis = random_unit_vector<long double>(rng);
    q = (q * from_rotation_vector((angle(rng) * axis).eval())).normalized();
  }
  return out;
}

/// The control points cast to long double (the reference sees exactly the rounded inputs).
template <class T>
std::vector<Quaternion<long double>> to_long_double(const std::vector<Quaternion<T>>& q) {
  std::vector<Quaternion<long double>> out;
  out.reserve(q.size());
  for (const auto& p : q) out.push_back(p.template cast<long double>());
  return out;
}

/// The one-segment spline of segment s of `spline` (same t0 + sΔt and Δt).
template <class T, int Order>
RotationBSpline<T, Order> segment_view(const RotationBSpline<T, Order>& spline, std::size_t s) {
  return RotationBSpline<T, Order>(spline.control_points() + s, static_cast<std::size_t>(Order),
                                   spline.t_begin() + T(static_cast<double>(s)) * spline.knot_spacing(),
                                   spline.knot_spacing());
}

/// Derivatives of a long-double spline's attitude by 6th-order central differences with step h,
/// each with a bound on its own error: rounding (the 7 attitudes are off by ≤ 8ε_ld each; the
/// stencils' Σ|cᵢ| are 110/60 for f' and 1088/180 for f'') plus twice the truncation estimated by
/// Richardson's rule from the same differences at 2h (truncation ∝ h⁶: |D(2h) − D(h)|/63).
struct AttitudeDerivatives {
  Quaternion<long double> q, q_dot, q_ddot;
  Eigen::Matrix<long double, 3, 1> omega_body, omega_dot_body, omega_nav;
  long double omega_error = 0, omega_dot_error = 0;  ///< bounds on the errors of omega_* and omega_dot_body
};

namespace detail_bspline {
struct Differences {
  Quaternion<long double> q, q_dot, q_ddot;
};
template <int Order>
Differences differences(const RotationBSpline<long double, Order>& s, long double t, long double h) {
  const auto at = [&](int k) { return s.attitude(t + static_cast<long double>(k) * h); };
  const Quaternion<long double> m3 = at(-3), m2 = at(-2), m1 = at(-1), p0 = at(0), p1 = at(1), p2 = at(2), p3 = at(3);
  Differences d;
  d.q = p0;
  // f' ≈ (−f₋₃ + 9f₋₂ − 45f₋₁ + 45f₁ − 9f₂ + f₃)/(60h)
  d.q_dot = ((p3 - m3) + (m2 - p2) * 9.0L + (p1 - m1) * 45.0L) / (60.0L * h);
  // f'' ≈ (2f₋₃ − 27f₋₂ + 270f₋₁ − 490f₀ + 270f₁ − 27f₂ + 2f₃)/(180h²)
  d.q_ddot = ((p3 + m3) * 2.0L - (p2 + m2) * 27.0L + (p1 + m1) * 270.0L - p0 * 490.0L) / (180.0L * h * h);
  return d;
}
}  // namespace detail_bspline

template <int Order>
AttitudeDerivatives attitude_derivatives(const RotationBSpline<long double, Order>& s, long double t, long double h) {
  const detail_bspline::Differences a = detail_bspline::differences(s, t, h), b = detail_bspline::differences(s, t, 2 * h);
  AttitudeDerivatives d;
  d.q = a.q;
  d.q_dot = a.q_dot;
  d.q_ddot = a.q_ddot;
  d.omega_body = 2.0L * (a.q.conjugate() * a.q_dot).vec();
  d.omega_nav = 2.0L * (a.q_dot * a.q.conjugate()).vec();
  d.omega_dot_body = 2.0L * (a.q_dot.conjugate() * a.q_dot + a.q.conjugate() * a.q_ddot).vec();
  const long double e = 8.0L * std::numeric_limits<long double>::epsilon();
  const long double round_dot = (110.0L / 60.0L) * e / h, round_ddot = (1088.0L / 180.0L) * e / (h * h);
  const long double trunc_dot = (a.q_dot - b.q_dot).norm() / 63.0L, trunc_ddot = (a.q_ddot - b.q_ddot).norm() / 63.0L;
  const long double err_dot = round_dot + 2.0L * trunc_dot, err_ddot = round_ddot + 2.0L * trunc_ddot;
  d.omega_error = 2.0L * err_dot;
  d.omega_dot_error = 2.0L * (err_ddot + 2.0L * a.q_dot.norm() * err_dot);
  return d;
}

/// ω̇_b by 6th-order central differences of the long-double spline's own ω_b (step h), with a
/// bound on its error: ω_b rounded to ≤ 16ε_ld·(|ω| + 1/Δt) per value, and the Richardson
/// truncation estimate as above. A second, independent reference for the acceleration that is
/// better conditioned (ε/h) than second differences of the attitude (ε/h²).
struct RateDerivative {
  Eigen::Matrix<long double, 3, 1> omega_dot_body;
  long double error = 0;
};

template <int Order>
RateDerivative rate_derivative(const RotationBSpline<long double, Order>& s, long double t, long double h) {
  const auto diff = [&](long double step) {
    const auto w = [&](int k) { return s.angular_velocity_body(t + static_cast<long double>(k) * step); };
    return Eigen::Matrix<long double, 3, 1>(((w(3) - w(-3)) + (w(-2) - w(2)) * 9.0L + (w(1) - w(-1)) * 45.0L) /
                                            (60.0L * step));
  };
  RateDerivative r;
  r.omega_dot_body = diff(h);
  const long double scale = s.angular_velocity_body(t).norm() + 1.0L / s.knot_spacing();
  r.error = (110.0L / 60.0L) * 16.0L * std::numeric_limits<long double>::epsilon() * scale / h +
            2.0L * (r.omega_dot_body - diff(2 * h)).norm() / 63.0L;
  return r;
}

}  // namespace hamilton::test
