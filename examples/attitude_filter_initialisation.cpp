// Starting the error-state attitude filter (hamilton/attitude_filter.hpp) far from the truth.
// The filter is an EKF: it linearises about its estimate and is consistent only while the error
// is small (about 30° per axis, docs/attitude_filter.md). Started 150° off with a matching σ it
// takes tens of seconds to recover, and its NEES is in the thousands after the first update.
// The recommended start is attitude_from_vectors (Davenport's q-method, Wahba's problem) on the
// first accelerometer and magnetometer samples: a few degrees off, with a P0 to match.
//
// Simulated at rest-ish (slow tumble), 200 Hz gyro, 10 Hz accelerometer and magnetometer, ENU.

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Core>

#include "hamilton/attitude_filter.hpp"
#include "hamilton/attitude_from_vectors.hpp"
#include "hamilton/perturbation.hpp"

int main() {
  using hamilton::AttitudeFilter;
  using hamilton::Quaternion;
  using Eigen::Vector3d;
  const double pi = 3.14159265358979323846, deg = pi / 180, dt = 1.0 / 200;
  const hamilton::GyroNoise<double> noise{1e-3, 3e-5};
  const double sigma_accel = 0.02, sigma_mag = 0.03;  // unit-direction noise per axis (rad)
  const Vector3d up_n = Vector3d::UnitZ(), north_n(0.0, 0.5, -0.8660254037844386);  // 60° inclination

  std::mt19937_64 rng(2027);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto gauss3 = [&](double s) {  // three draws in a fixed order
    const double x = n01(rng);
    const double y = n01(rng);
    const double z = n01(rng);
    return Vector3d(s * x, s * y, s * z);
  };

  Quaternion<double> q_true = hamilton::from_rotation_vector(Vector3d(0.3, -2.0, 1.1));
  Vector3d b_true(0.004, -0.003, 0.002);
  auto accel = [&] { return Vector3d(hamilton::predict_direction(q_true, up_n) + gauss3(sigma_accel)); };
  auto mag = [&] { return Vector3d(hamilton::predict_direction(q_true, north_n) + gauss3(sigma_mag)); };

  // (1) A guess 150° off, σ 150° per axis: outside the filter's domain.
  const Vector3d err0 = 150 * deg * Vector3d(1, -1, 1).normalized();
  AttitudeFilter<double> guessed(hamilton::right_plus(q_true, Vector3d(-err0)),
                                 AttitudeFilter<double>::diagonal_covariance(150 * deg, 0.01), noise);

  // (2) The recommended start: Wahba's problem on the first accelerometer and magnetometer
  // samples (raw lengths are fine; weights 1/σ²), and a P0 of a few degrees.
  Eigen::Matrix<double, 3, 2> body, reference;
  body << accel(), mag();
  reference << up_n, north_n;
  const Eigen::Vector2d weights(1 / (sigma_accel * sigma_accel), 1 / (sigma_mag * sigma_mag));
  const hamilton::AttitudeEstimate<double> wahba = hamilton::attitude_from_vectors(body, reference, weights);
  if (!wahba.ok()) {
    std::printf("attitude_from_vectors failed (parallel or bad vectors): fall back to a guess\n");
    return 1;
  }
  // 5° per axis: a few times the q-method's error for these noise levels (≈ σ/√2 per axis, 1°).
  AttitudeFilter<double> initialised(wahba.q_nb, AttitudeFilter<double>::diagonal_covariance(5 * deg, 0.01), noise);

  std::printf("start 150 deg off (sigma 150 deg)  vs  attitude_from_vectors (sigma 5 deg)\n");
  std::printf("%7s | %10s %12s | %10s %12s\n", "t [s]", "err [deg]", "NEES (6 dof)", "err [deg]", "NEES (6 dof)");
  auto nees = [&](const AttitudeFilter<double>& f) {
    Eigen::Matrix<double, 6, 1> e;
    e << hamilton::right_minus(q_true, f.attitude()), b_true - f.bias();
    const Eigen::Matrix<double, 6, 6> p = f.covariance();
    return e.dot(p.inverse() * e);
  };
  auto row = [&](double t) {
    std::printf("%7.1f | %10.3f %12.4g | %10.3f %12.4g\n", t, hamilton::angular_distance(guessed.attitude(), q_true) / deg,
                nees(guessed), hamilton::angular_distance(initialised.attitude(), q_true) / deg, nees(initialised));
  };
  row(0.0);
  const double print_times[] = {0.1, 1, 5, 10, 20, 30, 40, 60};
  std::size_t next = 0;
  for (int k = 0; k < static_cast<int>(60 / dt + 0.5); ++k) {
    const double t = k * dt;
    const Vector3d w(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.1);
    q_true = hamilton::right_plus(q_true, Vector3d(w * dt));
    b_true += gauss3(noise.bias_random_walk * std::sqrt(dt));
    const Vector3d w_measured = w + b_true + gauss3(noise.angle_random_walk / std::sqrt(dt));
    guessed.propagate(w_measured, dt);
    initialised.propagate(w_measured, dt);
    if ((k + 1) % 20 == 0) {
      const Vector3d a = accel(), m = mag();
      for (AttitudeFilter<double>* f : {&guessed, &initialised}) {
        (void)f->update_direction(a, up_n, sigma_accel);
        (void)f->update_direction(m, north_n, sigma_mag);
      }
    }
    if (next < sizeof(print_times) / sizeof(print_times[0]) && (k + 1) * dt >= print_times[next] - 1e-9) row(print_times[next++]);
  }
  return 0;
}
