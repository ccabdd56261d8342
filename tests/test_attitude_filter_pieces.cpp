// attitude_filter.hpp, the discrete pieces against independent long-double references:
// Φ_θθ = exp(−[ω dt]×) against 4 Taylor-series steps multiplied out (scaling and squaring),
// Φ_θb = −∫ exp(−[ω]×τ) dτ and Q = ∫ Φ(τ) G Q_c Gᵀ Φ(τ)ᵀ dτ against composite 5-point
// Gauss–Legendre quadrature of Rodrigues' formula.
// (Split from test_attitude_filter.cpp to keep each translation unit's compile time low; the
// other parts: _propagation, _jacobians, _consistency, _bad_input.)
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
#include "hamilton/quaternion_loop.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using LD = long double;
using test::scalar_name;
using test::tol;

static_assert(std::is_trivially_copyable_v<AttitudeFilter<double>>);
static_assert(std::is_trivially_copyable_v<AttitudeFilter<float, GyroBias::fixed>>);
static_assert(AttitudeFilter<double>::kStates == 6 && AttitudeFilter<double, GyroBias::fixed>::kStates == 3);

// --- Long-double references ------------------------------------------------------------------------

Matrix3<LD> skew_ld(const Vector3<LD>& v) {
  Matrix3<LD> m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// exp(A) as the product of 4 equal steps, each a 30-term Taylor series (|A|/4 ≤ 0.75 here: the
/// first omitted term is below 1e-37, no term exceeds 1, and two squarings double the rounding twice).
Matrix3<LD> expm_small_steps(const Matrix3<LD>& a) {
  const Matrix3<LD> s = a / LD(4);
  Matrix3<LD> term = Matrix3<LD>::Identity(), e = Matrix3<LD>::Identity();
  for (int k = 1; k <= 30; ++k) {
    term = term * s / LD(k);
    e += term;
  }
  for (int k = 0; k < 2; ++k) e = e * e;
  return e;
}

/// exp(−[ω]× τ) by Rodrigues in long double.
Matrix3<LD> rodrigues_ld(const Vector3<LD>& omega, LD tau) {
  const Vector3<LD> phi = -omega * tau;
  const LD t = phi.norm();
  const Matrix3<LD> k = skew_ld(phi);
  if (t == 0) return Matrix3<LD>::Identity();
  return Matrix3<LD>::Identity() + (std::sin(t) / t) * k + ((1 - std::cos(t)) / (t * t)) * k * k;
}

/// ∫₀^T f(τ) dτ by composite 5-point Gauss–Legendre over 64 panels (exact to long double for the
/// trigonometric polynomials here, whose period is far longer than a panel).
template <class F>
Eigen::Matrix<LD, 6, 6> gauss_legendre(F f, LD t_end) {
  static const LD x[5] = {-0.906179845938663992797626878299L, -0.538469310105683091036314420700L, 0.0L,
                          0.538469310105683091036314420700L, 0.906179845938663992797626878299L};
  static const LD w[5] = {0.236926885056189087514264040720L, 0.478628670499366468041291514836L,
                          0.568888888888888888888888888889L, 0.478628670499366468041291514836L,
                          0.236926885056189087514264040720L};
  const int panels = 64;
  const LD h = t_end / panels;
  // Kahan-compensated: 320 terms summed plainly would lose ≈ √320 ε of long double.
  Eigen::Matrix<LD, 6, 6> sum = Eigen::Matrix<LD, 6, 6>::Zero(), c = Eigen::Matrix<LD, 6, 6>::Zero();
  for (int p = 0; p < panels; ++p) {
    const LD mid = (LD(p) + LD(0.5)) * h;
    for (int i = 0; i < 5; ++i) {
      const Eigen::Matrix<LD, 6, 6> y = (w[i] * h / 2) * f(mid + x[i] * h / 2) - c;
      const Eigen::Matrix<LD, 6, 6> t = sum + y;
      c = (t - sum) - y;
      sum = t;
    }
  }
  return sum;
}

/// Φ_θb(τ) = −∫₀^τ exp(−[ω]×s) ds by quadrature (the reference for bias_error_transition).
Matrix3<LD> bias_transition_quadrature(const Vector3<LD>& omega, LD tau) {
  const Eigen::Matrix<LD, 6, 6> integral = gauss_legendre(
      [&](LD s) {
        Eigen::Matrix<LD, 6, 6> m = Eigen::Matrix<LD, 6, 6>::Zero();
        m.topLeftCorner<3, 3>() = rodrigues_ld(omega, s);
        return m;
      },
      tau);
  return -integral.topLeftCorner<3, 3>();
}

/// Φ(τ) of the continuous error model [[exp(−[ω]×τ), −∫₀^τ exp(−[ω]×s) ds], [0, I]], the integral
/// in closed form, τ I − (1 − cos x)/w² [ω]× + (x − sin x)/w³ [ω]×² (x = wτ, w = |ω|), its two
/// coefficients by 20-term series below x = 0.5 (no cancellation).
Eigen::Matrix<LD, 6, 6> transition_ld(const Vector3<LD>& omega, LD tau) {
  Eigen::Matrix<LD, 6, 6> phi = Eigen::Matrix<LD, 6, 6>::Identity();
  phi.topLeftCorner<3, 3>() = rodrigues_ld(omega, tau);
  const Vector3<LD> v = omega * tau;
  const LD x = v.norm();
  LD a, b;  // (1 − cos x)/x², (x − sin x)/x³
  if (x < 0.5L) {
    a = 0, b = 0;
    LD term_a = 0.5L, term_b = 1.0L / 6;
    for (int k = 0; k < 20; ++k) {
      a += term_a, b += term_b;
      term_a *= -x * x / LD((2 * k + 3) * (2 * k + 4));
      term_b *= -x * x / LD((2 * k + 4) * (2 * k + 5));
    }
  } else {
    a = (1 - std::cos(x)) / (x * x), b = (x - std::sin(x)) / (x * x * x);
  }
  const Matrix3<LD> k = skew_ld(v);
  phi.topRightCorner<3, 3>() = -tau * (Matrix3<LD>::Identity() - a * k + b * k * k);
  return phi;
}

/// Q = ∫₀^T Φ(τ) G Q_c Gᵀ Φ(τ)ᵀ dτ with G = diag(−I, I), Q_c = diag(σ_g² I, σ_b² I).
Eigen::Matrix<LD, 6, 6> process_noise_ld(const Vector3<LD>& omega, LD dt, LD sg, LD sb) {
  Eigen::Matrix<LD, 6, 6> gqg = Eigen::Matrix<LD, 6, 6>::Zero();
  gqg.topLeftCorner<3, 3>().diagonal().setConstant(sg * sg);
  gqg.bottomRightCorner<3, 3>().diagonal().setConstant(sb * sb);
  return gauss_legendre(
      [&](LD tau) {
        const Eigen::Matrix<LD, 6, 6> phi = transition_ld(omega, tau);
        return Eigen::Matrix<LD, 6, 6>(phi * gqg * phi.transpose());
      },
      dt);
}

/// The rotation angles θ = |ω| dt exercised by the closed forms: tiny, the series range, both
/// sides of the series limits (θ² = 0.2 and 0.5), large.
const std::vector<double>& test_angles() {
  static const std::vector<double> a = {0.0, 1e-12, 1e-8, 1e-4, 1e-3, 0.01, 0.1, 0.3, 0.447, 0.448, 0.7071, 0.7072, 1.0, 2.0, 3.0};
  return a;
}

template <class T>
class FilterPieces : public ::testing::Test {};
TYPED_TEST_SUITE(FilterPieces, test::ScalarTypes, test::ScalarNames);

// Φ_θθ = R(Exp(ω dt))ᵀ against exp(−[ω dt]×) multiplied out from 2²⁰ small steps in long double.
TYPED_TEST(FilterPieces, AttitudeTransitionMatchesProductOfSmallSteps) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst = 0;
  for (const double angle : test_angles()) {
    for (int rep = 0; rep < 20; ++rep) {
      const Vector3<LD> axis = test::random_unit_vector<LD>(rng);
      const T dt = T(1e-3);
      const Vector3<T> omega = (axis * (LD(angle) / LD(dt))).template cast<T>();
      const Matrix3<T> phi = attitude_error_transition(omega, dt);
      const Matrix3<LD> ref = expm_small_steps(-skew_ld(omega.template cast<LD>() * LD(dt)));
      worst = std::max(worst, (phi.template cast<LD>() - ref).cwiseAbs().maxCoeff());
    }
  }
  std::printf("[ max err ] attitude_error_transition %s: %.2Lf eps\n", scalar_name<T>(), worst / LD(test::eps<T>()));
  // k = 8: from_rotation_vector (≤ 2.7 ε) and to_rotation_matrix (sums of three products) measured ≤ 4 ε.
  EXPECT_LE(worst, LD(tol<T>(8)));
}

// Φ_θb = −dt J_r(ω dt) and Q against quadrature of the continuous model, for every test angle.
TYPED_TEST(FilterPieces, BiasTransitionAndProcessNoiseMatchQuadrature) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_b = 0, worst_q = 0;
  const LD sg = 0.7L, sb = 1.3L;  // both parts visible at dt = 1
  for (const double angle : test_angles()) {
    for (int rep = 0; rep < 3; ++rep) {
      const Vector3<LD> axis = test::random_unit_vector<LD>(rng);
      const T dt = T(rep == 0 ? 1.0 : 0.25);
      const Vector3<T> omega = (axis * (LD(angle) / LD(dt))).template cast<T>();
      const Vector3<LD> omega_ld = omega.template cast<LD>();
      const Matrix3<T> b = bias_error_transition(omega, dt);
      const Matrix3<LD> b_ref = bias_transition_quadrature(omega_ld, LD(dt));
      worst_b = std::max(worst_b, (b.template cast<LD>() - b_ref).cwiseAbs().maxCoeff() / LD(dt));
      const Eigen::Matrix<T, 6, 6> q = gyro_process_noise(omega, dt, GyroNoise<T>{T(sg), T(sb)});
      const Eigen::Matrix<LD, 6, 6> q_ref = process_noise_ld(omega_ld, LD(dt), LD(T(sg)), LD(T(sb)));
      // Each block relative to its own scale: σ_g² dt + σ_b² dt³/3, σ_b² dt²/2, σ_b² dt.
      const LD d = LD(dt);
      const LD s_tt = LD(T(sg)) * LD(T(sg)) * d + LD(T(sb)) * LD(T(sb)) * d * d * d / 3;
      const LD s_tb = LD(T(sb)) * LD(T(sb)) * d * d / 2, s_bb = LD(T(sb)) * LD(T(sb)) * d;
      const Eigen::Matrix<LD, 6, 6> e = (q.template cast<LD>() - q_ref).cwiseAbs();
      worst_q = std::max({worst_q, e.topLeftCorner<3, 3>().maxCoeff() / s_tt, e.topRightCorner<3, 3>().maxCoeff() / s_tb,
                          e.bottomLeftCorner<3, 3>().maxCoeff() / s_tb, e.bottomRightCorner<3, 3>().maxCoeff() / s_bb});
      EXPECT_EQ(q, q.transpose());
    }
  }
  std::printf("[ max err ] bias_error_transition %s: %.2Lf eps\n", scalar_name<T>(), worst_b / LD(test::eps<T>()));
  std::printf("[ max err ] gyro_process_noise %s: %.2Lf eps\n", scalar_name<T>(), worst_q / LD(test::eps<T>()));
  // k = 8 for J_r (right_jacobian a few ε, one scaling); k = 16 for Q: products of the J_r-like
  // matrices with coefficients whose trigonometric forms lose ≈ 2ε/θ² at the series limit.
  EXPECT_LE(worst_b, LD(tol<T>(8)));
  EXPECT_LE(worst_q, LD(tol<T>(16)));
}

// At ω = 0 the closed form is the textbook polynomial: σ_g² dt + σ_b² dt³/3, −σ_b² dt²/2, σ_b² dt.
TYPED_TEST(FilterPieces, ProcessNoiseAtZeroRateIsThePolynomial) {
  using T = TypeParam;
  const T dt = T(0.01), sg = T(2e-3), sb = T(5e-4);
  const Eigen::Matrix<T, 6, 6> q = gyro_process_noise(Vector3<T>::Zero(), dt, GyroNoise<T>{sg, sb});
  Eigen::Matrix<T, 6, 6> ref = Eigen::Matrix<T, 6, 6>::Zero();
  ref.template topLeftCorner<3, 3>().diagonal().setConstant(sg * sg * dt + sb * sb * dt * dt * dt / T(3));
  ref.template topRightCorner<3, 3>().diagonal().setConstant(-sb * sb * dt * dt / T(2));
  ref.template bottomLeftCorner<3, 3>().diagonal().setConstant(-sb * sb * dt * dt / T(2));
  ref.template bottomRightCorner<3, 3>().diagonal().setConstant(sb * sb * dt);
  // k = 2: one or two roundings per entry.
  EXPECT_LE((q - ref).cwiseAbs().maxCoeff(), tol<T>(2) * ref.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace hamilton
