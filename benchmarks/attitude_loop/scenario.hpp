#pragma once
// attitude_loop: the scenarios (coning, the default: the analytic truth of tests/support/coning_oracle.hpp;
// spline: spline_scenario.hpp), the precomputed gyro inputs, and each method's theoretical drift
// under the cone.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coning_oracle.hpp"
#include "hamilton/coning.hpp"
#include "hamilton/quaternion.hpp"
#include "spline_scenario.hpp"

namespace attitude_loop {

using hamilton::Quaternion;
using hamilton::Vector3;

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kRateHz = 10000.0L;          // IMU rate
constexpr long double kSampleInterval = 1.0L / kRateHz;
constexpr long double kConeHz = 100.0L;            // cone frequency: the top of a typical 10–100 Hz vibration band
constexpr long double kHalfAngle = kPi / 180.0L;   // β = 1°
constexpr std::size_t kSamplesPerPeriod = 100;     // kRateHz / kConeHz, exactly
// Drift instants must be whole cone periods and whole multiples of the 2- and 3-sample updates.
constexpr std::size_t kDriftGrid = 300;  // lcm(100, 2, 3)

long double cone_rate() { return 2.0L * kPi * kConeHz; }

hamilton::test::ConingMotion<long double> make_motion() {
  return hamilton::test::ConingMotion<long double>{kHalfAngle, cone_rate()};
}

/// The cone phase Ωt after `samples` samples, evaluated as 2π (samples mod M)/M (M samples per
/// cone period) so that every sampled instant is exact and the input repeats exactly.
long double phase_after(std::size_t samples) {
  return 2.0L * kPi * static_cast<long double>(samples % kSamplesPerPeriod) /
         static_cast<long double>(kSamplesPerPeriod);
}
constexpr long double kPhasePerSample = 2.0L * kPi / static_cast<long double>(kSamplesPerPeriod);

/// The precomputed gyro data of the whole run, in the scalar under test, and the truth.
template <class T>
struct Inputs {
  std::string scenario = "coning";     // "coning" or "spline"
  std::vector<Vector3<T>> rates;       // ω at the midpoint of each sample interval (rad/s)
  std::vector<Vector3<T>> increments;  // ∫ω over each sample interval (rad): exact (coning), quadrature (spline)
  T dt;                                // the sample interval (s)
  Quaternion<T> q0;                    // the true attitude at t = 0
  std::function<Quaternion<long double>(std::size_t)> truth;  // the true attitude after n samples
  long double quadrature_error = 0.0L;  // spline: max |GL5 − GL7| of an increment (rad), every 16th interval
  long double max_rate = 0.0L;          // spline: max |ω_b| at the interval midpoints (rad/s)
  std::size_t size() const { return rates.size(); }
};

template <class T>
Inputs<T> make_coning_inputs(std::size_t samples) {
  const auto motion = make_motion();
  Inputs<T> in;
  in.rates.resize(samples);
  in.increments.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const long double psi0 = phase_after(k);
    in.rates[k] = motion.body_rate_at_phase(psi0 + 0.5L * kPhasePerSample).template cast<T>();
    in.increments[k] = motion.increment_between_phases(psi0, psi0 + kPhasePerSample).template cast<T>();
  }
  in.dt = static_cast<T>(kSampleInterval);
  in.q0 = motion.attitude_at_phase(0.0L).template cast<T>();
  in.truth = [motion](std::size_t n) { return motion.attitude_at_phase(phase_after(n)); };
  return in;
}

template <class T>
Inputs<T> make_spline_inputs(std::size_t samples) {
  const auto trajectory = std::make_shared<const SplineTrajectory>(samples, kSampleInterval);
  const hamilton::RotationBSpline<long double>& s = trajectory->spline;
  Inputs<T> in;
  in.scenario = "spline";
  in.rates.resize(samples);
  in.increments.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const long double t0 = static_cast<long double>(k) * kSampleInterval;
    const long double t1 = static_cast<long double>(k + 1) * kSampleInterval;
    const Vector3<long double> w = s.angular_velocity_body(0.5L * (t0 + t1));
    const Vector3<long double> d = gauss_legendre_increment(s, t0, t1, 5);
    if (k % 16 == 0)
      in.quadrature_error = std::max(in.quadrature_error, (d - gauss_legendre_increment(s, t0, t1, 7)).norm());
    in.max_rate = std::max(in.max_rate, w.norm());
    in.rates[k] = w.template cast<T>();
    in.increments[k] = d.template cast<T>();
  }
  in.dt = static_cast<T>(kSampleInterval);
  in.q0 = s.attitude(0.0L).template cast<T>();
  in.truth = [trajectory](std::size_t n) {
    return trajectory->spline.attitude(static_cast<long double>(n) * kSampleInterval);
  };
  return in;
}

template <class T>
Inputs<T> make_inputs(std::size_t samples, const std::string& scenario) {
  return scenario == "spline" ? make_spline_inputs<T>(samples) : make_coning_inputs<T>(samples);
}

/// The drift each method should show (rad/s, magnitudes): `exact` from the oracle's
/// coning_drift_of_update (the method's first steady-state rotation vector, evaluated in long
/// double), `small_angle` from the small-angle drift formulas of docs/conventions.md (coning_drift_*).
struct Theory {
  double exact = 0.0;
  double small_angle = 0.0;
};

Theory theory_drift(const std::string& name) {
  namespace ht = hamilton::test;
  const auto motion = make_motion();
  const long double beta = kHalfAngle, omega = cone_rate(), h = kSampleInterval, step = kPhasePerSample;
  // Increments of the three intervals after t = 0 and of the one before (the "previous" one).
  const Vector3<long double> before = motion.increment_between_phases(-step, 0.0L);
  const Vector3<long double> d1 = motion.increment_between_phases(0.0L, step);
  const Vector3<long double> d2 = motion.increment_between_phases(step, 2.0L * step);
  const Vector3<long double> d3 = motion.increment_between_phases(2.0L * step, 3.0L * step);
  const Vector3<long double> rate_phi = motion.body_rate_at_phase(0.5L * step) * h;
  Vector3<long double> phi = Vector3<long double>::Zero();
  std::size_t samples = 1;
  long double small = 0.0L;
  if (name == "eigen" || name == "exponential") {
    phi = rate_phi;
    small = ht::coning_drift_rate_sampled(beta, omega, h);
  } else if (name == "first_order") {
    // q (1 + φ/2), normalised, is the rotation by 2 atan(θ/2) about φ.
    const long double theta = rate_phi.norm();
    phi = rate_phi * (2.0L * std::atan(theta / 2.0L) / theta);
    small = ht::coning_drift_rate_sampled(beta, omega, h);
  } else if (name == "increments") {
    phi = d1;
    small = ht::coning_drift_uncorrected(beta, omega, h);
  } else if (name == "coning_one_plus_previous") {
    phi = hamilton::coning_one_plus_previous(before, d1);
    small = ht::coning_drift_one_plus_previous(beta, omega, h);
  } else if (name == "coning_two_sample") {
    phi = hamilton::coning_two_sample(d1, d2);
    samples = 2;
    small = ht::coning_drift_two_sample(beta, omega, 2.0L * h);
  } else if (name == "coning_three_sample") {
    phi = hamilton::coning_three_sample(d1, d2, d3);
    samples = 3;
    small = ht::coning_drift_three_sample(beta, omega, 3.0L * h);
  } else {
    return {std::nan(""), std::nan("")};
  }
  const long double n = static_cast<long double>(samples);
  const long double exact = ht::coning_drift_of_update(phi, n * step, n * h);
  return {static_cast<double>(std::fabs(exact)), static_cast<double>(small)};
}

}  // namespace attitude_loop
