// attitude_filter.hpp, consistency on simulated data (fixed seeds):
//   * the NEES averaged over 50 Monte-Carlo runs (data simulated with the filter's own noise
//     model) inside its two-sided 95 % chi-square bounds for dof 6·runs (Wilson–Hilferty), at
//     ≥ 90 % of the update epochs, and the mean NEES near 6;
//   * Q against the Monte-Carlo covariance of the pure propagation of a gyro simulated in
//     sub-steps (continuous noise, bias walking within the step);
//   * convergence from 30° without a reset glitch; the covariance symmetric positive definite;
//   * gravity-only updates never shrink the variance about nav-up (the unobservable yaw), and
//     the yaw moves no more than the gyro noise explains (3- and 6-state, static and moving).
// Runs: 50 Monte-Carlo runs in every build (Release ≈ 0.2 s for the whole executable; Debug with
// ASan stays within a few seconds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_filter.hpp"
#include "hamilton/perturbation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::tol;

// --- Simulation with the filter's own noise model ---------------------------------------------------

/// Three N(0, σ²) draws in a fixed order (the order of evaluation of constructor arguments is
/// unspecified: g++ and clang++ differ, which would make the simulations compiler-dependent).
template <class T>
Vector3<T> gauss3(std::mt19937_64& rng, T sigma) {
  std::normal_distribution<T> n(T(0), sigma);
  const T x = n(rng);
  const T y = n(rng);
  const T z = n(rng);
  return Vector3<T>(x, y, z);
}

struct Scenario {
  double gyro_dt = 1.0 / 200;   // 200 Hz gyro (the example runs 1 kHz)
  int update_every = 20;        // 10 Hz accelerometer and magnetometer
  double duration = 60.0;
  GyroNoise<double> noise{1e-3, 3e-5};  // σ_g 3.4 °/√h, σ_b
  double sigma_accel = 0.02;            // direction 1σ per axis (≈ 1.1°)
  double sigma_mag = 0.03;
  Eigen::Vector3d up_n = Eigen::Vector3d::UnitZ();                      // ENU: specific force at rest points up
  Eigen::Vector3d north_n = Eigen::Vector3d(0.0, 0.5, -0.8660254037844386);  // 60° inclination
};

Eigen::Vector3d true_rate(double t) {
  return Eigen::Vector3d(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.1 + 0.05 * std::sin(0.7 * t));
}

Eigen::Vector3d noisy_direction(const Eigen::Vector3d& h, double sigma, std::mt19937_64& rng) {
  return Eigen::Vector3d(h + gauss3(rng, sigma)).normalized();
}

Eigen::Matrix<double, 6, 1> error_state(const AttitudeFilter<double>& f, const Quaternion<double>& q_true,
                                        const Eigen::Vector3d& b_true) {
  Eigen::Matrix<double, 6, 1> e;
  e << right_minus(q_true, f.attitude()), b_true - f.bias();
  return e;
}

/// eᵀ P⁻¹ e by an unblocked Cholesky factorisation written out (Eigen's LLT and eigensolvers
/// instantiate their blocked, dynamic-size machinery: seconds of compile time per type). NaN
/// when P is not positive definite.
template <class T, int N>
T inverse_quadratic_form(const Eigen::Matrix<T, N, N>& p, const Eigen::Matrix<T, N, 1>& e) {
  Eigen::Matrix<T, N, N> l = Eigen::Matrix<T, N, N>::Zero();
  Eigen::Matrix<T, N, 1> y;
  for (int j = 0; j < N; ++j) {
    T d = p(j, j);
    for (int k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > T(0))) return std::numeric_limits<T>::quiet_NaN();
    l(j, j) = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      T v = p(i, j);
      for (int k = 0; k < j; ++k) v -= l(i, k) * l(j, k);
      l(i, j) = v / l(j, j);
    }
    T v = e(j);
    for (int k = 0; k < j; ++k) v -= l(j, k) * y(k);
    y(j) = v / l(j, j);
  }
  return y.squaredNorm();
}

double nees(const AttitudeFilter<double>& f, const Eigen::Matrix<double, 6, 1>& e) {
  return inverse_quadratic_form(f.covariance(), e);
}

/// Symmetric, and positive definite (its Cholesky factorisation succeeds).
template <class T, int N>
bool symmetric_positive_definite(const Eigen::Matrix<T, N, N>& p) {
  if (!(p == p.transpose())) return false;
  return std::isfinite(inverse_quadratic_form(p, Eigen::Matrix<T, N, 1>::Ones().eval()));
}

/// The largest eigenvalue of a symmetric 3×3 matrix, closed form (Smith 1961: the trigonometric
/// solution of the characteristic cubic; accurate to ~1e-8 relative, plenty for a 3σ bound).
double largest_eigenvalue(const Eigen::Matrix3d& a) {
  const double p1 = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const double q = a.trace() / 3;
  const double p2 = (a(0, 0) - q) * (a(0, 0) - q) + (a(1, 1) - q) * (a(1, 1) - q) + (a(2, 2) - q) * (a(2, 2) - q) + 2 * p1;
  const double pp = std::sqrt(p2 / 6);
  if (pp == 0) return q;
  const Eigen::Matrix3d b = (a - q * Eigen::Matrix3d::Identity()) / pp;
  const double r = std::clamp(b.determinant() / 2, -1.0, 1.0);
  return q + 2 * pp * std::cos(std::acos(r) / 3);
}

/// χ²_k quantile by Wilson–Hilferty: k (1 − 2/(9k) + z √(2/(9k)))³, accurate to < 0.1 % for k ≥ 100.
double chi_square_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

TEST(AttitudeFilterConsistency, MonteCarloNeesInsideChiSquareBounds) {
  const Scenario sc;
  const int runs = 50;
  const int epochs = static_cast<int>(sc.duration / sc.gyro_dt + 0.5) / sc.update_every;
  std::vector<double> nees_sum(static_cast<std::size_t>(epochs), 0.0);
  double nees_attitude = 0, nees_bias = 0;  // the 3-dof marginals, summed over runs and epochs
  const double sigma_theta0 = 0.05, sigma_b0 = 0.005;  // 2.9° per axis, 0.29 °/s
  bool spd = true;
  std::printf("Monte-Carlo seeds: 1000 .. %d (std::mt19937_64(1000 + run))\n", 1000 + runs - 1);
  for (int run = 0; run < runs; ++run) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(1000 + run));
    auto draw3 = [&](double s) { return gauss3(rng, s); };
    Quaternion<double> q_true = test::random_unit_quaternion<double>(rng);
    Eigen::Vector3d b_true = draw3(0.01);
    // Initial estimate drawn from the prior: q_true = q_est ⊗ Exp(δθ₀), b_true = b_est + δb₀.
    const Eigen::Vector3d dtheta0 = draw3(sigma_theta0), db0 = draw3(sigma_b0);
    AttitudeFilter<double> f(right_plus(q_true, Eigen::Vector3d(-dtheta0)),
                             AttitudeFilter<double>::diagonal_covariance(sigma_theta0, sigma_b0), sc.noise,
                             Eigen::Vector3d(b_true - db0));
    const double dt = sc.gyro_dt;
    for (int k = 0, epoch = 0; epoch < epochs; ++k) {
      const Eigen::Vector3d w = true_rate(k * dt);
      const Eigen::Vector3d w_m = w + b_true + draw3(sc.noise.angle_random_walk / std::sqrt(dt));
      q_true = right_plus(q_true, Eigen::Vector3d(w * dt));
      b_true += draw3(sc.noise.bias_random_walk * std::sqrt(dt));
      f.propagate(w_m, dt);
      if ((k + 1) % sc.update_every == 0) {
        const auto ra = f.update_direction(noisy_direction(predict_direction(q_true, sc.up_n), sc.sigma_accel, rng),
                                           sc.up_n, sc.sigma_accel);
        const auto rm = f.update_direction(noisy_direction(predict_direction(q_true, sc.north_n), sc.sigma_mag, rng),
                                           sc.north_n, sc.sigma_mag);
        ASSERT_EQ(ra.status, UpdateStatus::ok);
        ASSERT_EQ(rm.status, UpdateStatus::ok);
        spd = spd && symmetric_positive_definite(f.covariance());
        const Eigen::Matrix<double, 6, 1> e = error_state(f, q_true, b_true);
        nees_sum[static_cast<std::size_t>(epoch)] += nees(f, e);
        const Eigen::Matrix<double, 6, 6> p = f.covariance();
        nees_attitude += inverse_quadratic_form(Eigen::Matrix3d(p.topLeftCorner<3, 3>()), Eigen::Vector3d(e.head<3>()));
        nees_bias += inverse_quadratic_form(Eigen::Matrix3d(p.bottomRightCorner<3, 3>()), Eigen::Vector3d(e.tail<3>()));
        ++epoch;
      }
    }
  }
  const double dof = 6.0 * runs;
  const double lo = chi_square_quantile(dof, -1.959963984540054) / runs;
  const double hi = chi_square_quantile(dof, 1.959963984540054) / runs;
  int inside = 0;
  double mean = 0;
  for (const double s : nees_sum) {
    const double avg = s / runs;
    inside += (avg >= lo && avg <= hi) ? 1 : 0;
    mean += avg;
  }
  mean /= epochs;
  const double fraction = double(inside) / epochs;
  std::printf("[ NEES ] %d runs x %d epochs, 6 dof: bounds [%.3f, %.3f] (Wilson-Hilferty, 95%% two-sided, dof %g), "
              "inside %.1f%%, mean NEES %.3f (attitude marginal %.3f, bias marginal %.3f; 3 expected)\n", runs, epochs, lo,
              hi, dof, 100 * fraction, mean, nees_attitude / (runs * epochs), nees_bias / (runs * epochs));
  EXPECT_TRUE(spd) << "covariance lost symmetry or positive definiteness";
  EXPECT_GE(fraction, 0.90);
  EXPECT_GT(mean, 0.9 * 6.0);
  EXPECT_LT(mean, 1.1 * 6.0);
}

// Convergence from 30° (about a mixed axis: tilt and yaw) with σ_θ₀ = 30° per axis. Criterion
// ("no reset glitch"): after the first update, the error at every update epoch is at most its best
// value so far plus the filter's own 3σ (largest eigenvalue of P_θθ); it is below 3σ from 5 s on;
// and the error right after the first update is below the initial 30°.
TEST(AttitudeFilterConsistency, ConvergesFrom30DegreesWithoutResetGlitch) {
  const Scenario sc;
  const double deg = 3.14159265358979323846 / 180;
  for (const std::uint64_t seed : {11u, 12u, 13u}) {
    std::mt19937_64 rng(seed);
    auto draw3 = [&](double s) { return gauss3(rng, s); };
    Quaternion<double> q_true = test::random_unit_quaternion<double>(rng);
    Eigen::Vector3d b_true = draw3(0.005);
    const Eigen::Vector3d err0 = 30 * deg * Eigen::Vector3d(1, 1, 1).normalized();
    AttitudeFilter<double> f(right_plus(q_true, Eigen::Vector3d(-err0)),
                             AttitudeFilter<double>::diagonal_covariance(30 * deg, 0.01), sc.noise);
    double best = 30 * deg, first = -1, t_1deg = -1;
    int glitches = 0, outside_after_5s = 0;
    const double dt = sc.gyro_dt;
    for (int k = 0; k < static_cast<int>(20.0 / dt); ++k) {
      const Eigen::Vector3d w = true_rate(k * dt);
      q_true = right_plus(q_true, Eigen::Vector3d(w * dt));
      b_true += draw3(sc.noise.bias_random_walk * std::sqrt(dt));
      f.propagate(Eigen::Vector3d(w + b_true + draw3(sc.noise.angle_random_walk / std::sqrt(dt))), dt);
      if ((k + 1) % sc.update_every != 0) continue;
      ASSERT_EQ(f.update_direction(noisy_direction(predict_direction(q_true, sc.up_n), sc.sigma_accel, rng), sc.up_n,
                                   sc.sigma_accel).status, UpdateStatus::ok);
      ASSERT_EQ(f.update_direction(noisy_direction(predict_direction(q_true, sc.north_n), sc.sigma_mag, rng),
                                   sc.north_n, sc.sigma_mag).status, UpdateStatus::ok);
      const double t = (k + 1) * dt;
      const double e = angular_distance(f.attitude(), q_true);
      const double three_sigma =
          3 * std::sqrt(largest_eigenvalue(f.covariance().topLeftCorner<3, 3>()));
      if (first < 0) first = e;
      if (e > best + three_sigma) ++glitches;
      if (t >= 5.0 && e > three_sigma) ++outside_after_5s;
      if (t_1deg < 0 && e < 1 * deg) t_1deg = t;
      best = std::min(best, e);
    }
    std::printf("[ converge ] seed %llu: 30.0 deg -> %.2f deg after the first update, < 1 deg at t = %.1f s, "
                "final %.3f deg; glitches %d, epochs outside 3 sigma after 5 s: %d\n",
                static_cast<unsigned long long>(seed), first / deg, t_1deg, angular_distance(f.attitude(), q_true) / deg,
                glitches, outside_after_5s);
    EXPECT_LT(first, 30 * deg);
    EXPECT_EQ(glitches, 0);
    EXPECT_GE(t_1deg, 0.0);
    EXPECT_LE(outside_after_5s, 5);  // 3σ on the largest axis: ≤ 3 % of the 150 epochs after 5 s
  }
}

// Q against the sample covariance of the pure propagation: 4000 runs of 50 filter steps, the truth
// simulated in 16 sub-steps per filter step (the bias walks within the step), starting from zero error.
TEST(AttitudeFilterConsistency, ProcessNoiseMatchesMonteCarloPropagation) {
  const GyroNoise<double> noise{0.02, 0.05};  // large σ_b so that the dt² and dt³ terms show
  const double dt = 0.02;
  const int steps = 50, sub = 16, runs = 4000;
  const Eigen::Vector3d w_true(0.8, -0.5, 1.2);
  std::mt19937_64 rng(test::test_seed());
  SCOPED_TRACE(test::seed_trace());
  Eigen::Matrix<double, 6, 6> scatter = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> p_filter;
  for (int run = 0; run < runs; ++run) {
    Quaternion<double> q_true = Quaternion<double>::identity();
    Eigen::Vector3d b_true = Eigen::Vector3d::Zero();
    AttitudeFilter<double> f(q_true, Eigen::Matrix<double, 6, 6>::Zero(), noise);
    const double h = dt / sub;
    for (int k = 0; k < steps; ++k) {
      Eigen::Vector3d sum_m = Eigen::Vector3d::Zero();  // the gyro's average over the filter step
      for (int s = 0; s < sub; ++s) {
        const Eigen::Vector3d n = gauss3(rng, 1.0);
        sum_m += w_true + b_true + noise.angle_random_walk / std::sqrt(h) * n;
        q_true = right_plus(q_true, Eigen::Vector3d(w_true * h));
        b_true += noise.bias_random_walk * std::sqrt(h) * gauss3(rng, 1.0);
      }
      f.propagate(Eigen::Vector3d(sum_m / sub), dt);
    }
    const Eigen::Matrix<double, 6, 1> e = error_state(f, q_true, b_true);
    scatter += e * e.transpose();
    if (run == 0) p_filter = f.covariance();
  }
  const Eigen::Matrix<double, 6, 6> sample = scatter / runs;
  double worst_z = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double sd = std::sqrt((p_filter(i, i) * p_filter(j, j) + p_filter(i, j) * p_filter(i, j)) / runs);
      worst_z = std::max(worst_z, std::abs(sample(i, j) - p_filter(i, j)) / sd);
    }
  std::printf("[ max err ] process noise vs %d-run sample covariance: %.2f standard errors (36 entries)\n", runs, worst_z);
  EXPECT_LE(worst_z, 4.0);  // 36 entries: the largest of 36 |N(0,1)| exceeds 4 with probability 0.2 %
}

// Float: a 10-minute run stays symmetric positive definite and bounded (rounding of P ~ 1e-7 relative).
TEST(AttitudeFilterConsistency, FloatCovarianceStaysPositiveDefinite) {
  std::mt19937_64 rng(7);
  AttitudeFilter<float> f(Quaternion<float>(), AttitudeFilter<float>::diagonal_covariance(0.5f, 0.01f),
                          GyroNoise<float>{1e-3f, 3e-5f});
  Quaternion<float> q_true;
  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ(), north(0.0f, 0.5f, -0.8660254f);
  bool spd = true;
  for (int k = 0; k < 600 * 200; ++k) {
    const Eigen::Vector3f w = true_rate(k / 200.0).cast<float>();
    q_true = right_plus(q_true, Eigen::Vector3f(w / 200.0f)).normalized();
    f.propagate(Eigen::Vector3f(w + gauss3(rng, 0.014f)), 1.0f / 200.0f);
    if (k % 20 == 19) {
      const Eigen::Vector3f a = predict_direction(q_true, up) + gauss3(rng, 0.02f);
      const Eigen::Vector3f m = predict_direction(q_true, north) + gauss3(rng, 0.03f);
      spd = spd && f.update_direction(a, up, 0.02f).status == UpdateStatus::ok;
      spd = spd && f.update_direction(m, north, 0.03f).status == UpdateStatus::ok;
      const Eigen::Matrix<float, 6, 6> p = f.covariance();
      spd = spd && symmetric_positive_definite(p);
    }
  }
  EXPECT_TRUE(spd);
  EXPECT_TRUE(f.healthy());
  EXPECT_LT(angular_distance(f.attitude(), q_true), 0.05f);
}
// --- The unobservable yaw: gravity-only updates ------------------------------------------------------

/// u_bᵀ P_θθ u_b with u_b = R(q̂)ᵀ e_up: the filter's variance of the rotation about nav-up.
template <class F>
double variance_about_up(const F& f) {
  const Eigen::Vector3d u = predict_direction(f.attitude(), Eigen::Vector3d::UnitZ());
  return u.dot(f.covariance().template topLeftCorner<3, 3>() * u);
}

struct GravityOnlyOutcome {
  double sigma_up0 = 0, sigma_up_min = 0, sigma_up_max = 0;  // rad
  double worst_drop = 0;       // largest relative decrease of the variance about up in one update
  double yaw_from_updates = 0;  // Σ nav-up component of the updates' corrections (rad)
  double yaw_error_change = 0;  // |change of the true heading error| from 1 s to the end (rad)
};

/// 10 s at 200 Hz gyro, 10 Hz gravity updates, no magnetometer; the estimate starts 22° off in
/// tilt and 40° in yaw (nav frame), σ 30° per axis. Moving: the body turns at true_rate(t).
template <GyroBias Bias>
GravityOnlyOutcome gravity_only(bool moving, std::uint64_t seed) {
  using F = AttitudeFilter<double, Bias>;
  const double deg = 3.14159265358979323846 / 180, dt = 1.0 / 200, sigma_a = 0.02;
  const GyroNoise<double> noise{1e-3, Bias == GyroBias::estimated ? 3e-5 : 0.0};
  std::mt19937_64 rng(seed);
  Quaternion<double> q_true = test::random_unit_quaternion<double>(rng);
  const Eigen::Vector3d err_n = Eigen::Vector3d(22 * deg, 0, 40 * deg);  // tilt about nav-x, yaw about nav-up
  const Quaternion<double> q0 = from_rotation_vector(Eigen::Vector3d(-err_n)) * q_true;
  F f(q0, F::diagonal_covariance(30 * deg, 0.01), noise);
  Eigen::Vector3d b_true = Eigen::Vector3d::Zero();
  GravityOnlyOutcome out;
  out.sigma_up0 = out.sigma_up_min = out.sigma_up_max = std::sqrt(variance_about_up(f));
  // Heading error: the nav-up component of Log(q_true ⊗ q̂*) (pure yaw once the tilt has converged).
  auto heading_error = [&] { return to_rotation_vector(Quaternion<double>(q_true * f.attitude().conjugate())).z(); };
  double heading_at_1s = 0;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d w = moving ? true_rate(k * dt) : Eigen::Vector3d::Zero();
    q_true = right_plus(q_true, Eigen::Vector3d(w * dt));
    if (Bias == GyroBias::estimated) b_true += gauss3(rng, noise.bias_random_walk * std::sqrt(dt));
    f.propagate(Eigen::Vector3d(w + b_true + gauss3(rng, noise.angle_random_walk / std::sqrt(dt))), dt);
    if ((k + 1) % 20 != 0) continue;
    const double v_before = variance_about_up(f);
    const Quaternion<double> q_before = f.attitude();
    const auto r = f.update_direction(noisy_direction(predict_direction(q_true, up), sigma_a, rng), up, sigma_a);
    EXPECT_EQ(r.status, UpdateStatus::ok);
    const double v_after = variance_about_up(f);
    out.worst_drop = std::max(out.worst_drop, (v_before - v_after) / v_before);
    out.sigma_up_min = std::min(out.sigma_up_min, std::sqrt(v_after));
    out.sigma_up_max = std::max(out.sigma_up_max, std::sqrt(v_after));
    out.yaw_from_updates += to_rotation_vector(Quaternion<double>(f.attitude() * q_before.conjugate())).z();
    if (k + 1 == 200) heading_at_1s = heading_error();
  }
  out.yaw_error_change = std::abs(heading_error() - heading_at_1s);
  return out;
}

// Gravity carries no information about the rotation about nav-up. A consistent filter keeps its
// variance about up (u_bᵀ P_θθ u_b, u_b = R(q̂)ᵀ e_up) at least where it started, and its updates
// do not turn the estimate about up beyond what the gyro noise (and, with a bias, the bias
// uncertainty) lets the filter attribute to it. With Sola's reset G = I − ½[δθ̂]× the variance fell
// 30° → 4.3° at the second update and the yaw moved by up to 15–20°.
TEST(AttitudeFilterConsistency, GravityOnlyUpdatesDoNotObserveYaw) {
  SCOPED_TRACE(test::seed_trace());
  const double deg = 3.14159265358979323846 / 180;
  for (const bool moving : {false, true}) {
    for (const std::uint64_t seed : {21u, 22u, 23u}) {
      const GravityOnlyOutcome o3 = gravity_only<GyroBias::fixed>(moving, test::test_seed() + seed);
      const GravityOnlyOutcome o6 = gravity_only<GyroBias::estimated>(moving, test::test_seed() + seed);
      for (const GravityOnlyOutcome* o : {&o3, &o6}) {
        const bool six = o == &o6;
        std::printf("[ yaw ] %s %d-state: sigma_up %.3f deg -> min %.6f max %.3f deg, worst one-update drop %.2e, "
                    "yaw turned by the updates %.2e deg, true heading error changed %.3f deg (1 s to 10 s)\n",
                    moving ? "moving" : "static", six ? 6 : 3, o->sigma_up0 / deg, o->sigma_up_min / deg,
                    o->sigma_up_max / deg, o->worst_drop, o->yaw_from_updates / deg, o->yaw_error_change / deg);
        // What the noise model adds about up beyond the start: σ_g² t (3-state), plus the bias's
        // integrated uncertainty (6-state). 4σ of that bounds the yaw the updates may move.
        const double added = std::sqrt(std::max(o->sigma_up_max * o->sigma_up_max - o->sigma_up0 * o->sigma_up0, 0.0));
        // k = 64: a variance through 100 Joseph updates and 2000 propagations of 3×3 products.
        EXPECT_GE(o->sigma_up_min, o->sigma_up0 * (1 - tol<double>(64)));
        EXPECT_LE(std::abs(o->yaw_from_updates), 4 * added);
        EXPECT_LE(o->yaw_error_change, 4 * added + 0.5 * deg);  // + the tilt's share of the heading measure
        if (!six) {
          EXPECT_LE(o->worst_drop, tol<double>(64));  // 3-state: u_b stays an eigenvector of P
        }
      }
    }
  }
}

}  // namespace
}  // namespace hamilton
