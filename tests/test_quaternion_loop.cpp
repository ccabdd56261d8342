// quaternion_loop.hpp: the step functions (first-order, Jordan's exponential for body and
// navigation rates, rotation vectors), the renormalisation policies and AttitudeLoop, against
// analytic oracles (lecture 2.7.5):
//   * a constant rate ω about a fixed axis has the closed-form attitude q(t) = q₀ ⊗ exp(½ ω t);
//   * the first-order step q (1 + ½ φ) turns by 2 atan(θ/2) = θ − θ³/12 + θ⁵/80 − … about the
//     same axis (θ = |φ|) and scales |q| by sqrt(1 + θ²/4), so after N steps about one axis its
//     error is exactly N (θ − 2 atan(θ/2)) ≈ N θ³/12 once normalised, and its norm (1 + θ²/4)^{N/2};
//   * the exponential step d = exp(½ φ) is the same every step for a constant rate, so its
//     rounding (computable: d in T against exp(½ φ) in long double) is a systematic error that
//     grows like N, and the rounding of the products q ⊗ d is a random walk that grows like √N.
// Coning (rotating rate vectors) is in test_coning.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/kinematics.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using LD = long double;
using test::scalar_name;
using test::eps;
using test::kRandomCases;
using test::tol;

// The long runs: 1e7 steps at 10 kHz (1000 s of gyro data) in optimised builds (NDEBUG), where
// all of this file takes ~6 s. Unoptimised builds (Debug, sanitizers: ~3-6 µs per step) run 1e6
// steps, and 1e5 for each of the 28 runs of the policy table. Every bound below is written as a
// function of the number of steps N, so the same assertions hold for both.
#if defined(NDEBUG)
constexpr std::int64_t kLongRunSteps = 10000000;
constexpr std::int64_t kPolicyTableSteps = 10000000;
#else
constexpr std::int64_t kLongRunSteps = 1000000;
constexpr std::int64_t kPolicyTableSteps = 100000;
#endif
constexpr double kLoopInterval = 1e-4;  // s, 10 kHz

/// ε of T as a long double (for bounds computed in long double without implicit promotion).
template <class T>
constexpr LD eps_ld() {
  return static_cast<LD>(test::eps<T>());
}

/// exp(½ φ) = [cos(θ/2), sin(θ/2) φ/θ] in long double (θ > 0).
Quaternion<LD> exact_half_exponential(const Vector3<LD>& phi) {
  const LD theta = phi.norm();
  if (theta == 0) return Quaternion<LD>::identity();
  return Quaternion<LD>(std::cos(theta / 2), (std::sin(theta / 2) / theta) * phi);
}

/// The rotation vector of p* ⊗ q (long double), i.e. the body-frame error of q against p; its
/// norm is the angle between the two rotations (sign of w folded, so q and −q agree).
template <class T>
Vector3<LD> error_vector(const Quaternion<LD>& p, const Quaternion<T>& q) {
  Quaternion<LD> e = p.conjugate() * q.template cast<LD>();
  if (e.w() < 0) e = -e;
  const LD s = e.vec().norm();
  if (s == 0) return Vector3<LD>::Zero();
  return (2 * std::atan2(s, e.w()) / s) * e.vec();
}
template <class T>
LD angle_between(const Quaternion<LD>& p, const Quaternion<T>& q) {
  return error_vector(p, q).norm();
}

template <class T>
LD norm_error(const Quaternion<T>& q) {
  return std::fabs(q.template cast<LD>().norm() - 1);
}

// =============================================================================================
// Step functions
// =============================================================================================

template <class T>
class LoopStepTest : public ::testing::Test {};
TYPED_TEST_SUITE(LoopStepTest, test::ScalarTypes, test::ScalarNames);

// θ = 0: every step is exactly the identity (the polynomial gives [1, 0] exactly, and the products
// by 1 and 0 are exact), for any q, unit or not.
TYPED_TEST(LoopStepTest, ZeroStepIsExactlyTheIdentity) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const Vector3<T> zero = Vector3<T>::Zero();
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = n % 2 ? test::random_unit_quaternion<T>(rng) : test::random_quaternion<T>(rng);
    ASSERT_EQ(integrate_exponential(q, zero, T(kLoopInterval)), q);
    ASSERT_EQ(integrate_exponential_nav(q, zero, T(kLoopInterval)), q);
    ASSERT_EQ(apply_rotation_vector(q, zero), q);
    ASSERT_EQ(integrate_first_order(q, zero, T(kLoopInterval)), q);
    ASSERT_EQ(integrate_exponential(q, Vector3<T>(1, -2, 3), T(0)), q);  // dt = 0 as well
  }
  // The loop without renormalisation keeps any q; with the default policy the identity stays
  // exact (|q|² = 1 exactly, so the correction factor (3 − 1)/2 is exactly 1).
  const Quaternion<T> q = Quaternion<T>(T(0.5), T(-0.5), T(0.5), T(0.5));  // unit, exactly
  AttitudeLoop<T> none(q, {Renormalization::none, 1});
  AttitudeLoop<T> def;
  AttitudeLoop<T> exact(q, {Renormalization::exact, 1});
  for (int k = 0; k < 1000; ++k) {
    none.update_rate(zero, T(kLoopInterval));
    none.update_nav_rate(zero, T(kLoopInterval));
    none.update_increment(zero);
    none.update_increments(zero, zero);
    none.update_increments(zero, zero, zero);
    none.update_rotation_vector(zero);
    def.update_rate(zero, T(kLoopInterval));
    def.update_rate_first_order(zero, T(kLoopInterval));
    exact.update_rate(zero, T(kLoopInterval));
  }
  EXPECT_EQ(none.attitude(), q);
  EXPECT_EQ(def.attitude(), Quaternion<T>::identity());
  EXPECT_EQ(exact.attitude(), q);  // |q| = 1 exactly: 1/sqrt(1) = 1
}

// One exponential step against the closed form q ⊗ [cos(θ/2), sin(θ/2) n̂] in long double, over
// step angles from 1e-9 rad to 20 rad (so both paths of half_angle_terms and θ > π, 2π).
TYPED_TEST(LoopStepTest, ExponentialStepIsTheClosedForm) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::uniform_real_distribution<double> log_angle(-9.0, std::log10(20.0));
  LD worst_small = 0, worst_large = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const T dt = T(kLoopInterval);
    const Vector3<T> w = (test::random_unit_vector<T>(rng) * static_cast<T>(std::pow(10.0, log_angle(rng)))) / dt;
    const Vector3<LD> phi = static_cast<LD>(dt) * w.template cast<LD>();  // the step the function forms: T(dt·ω)
    const Quaternion<LD> ref = q.template cast<LD>() * exact_half_exponential(phi);
    const Quaternion<T> got = integrate_exponential(q, w, dt);
    const LD theta = phi.norm();
    // The input φ = dt·ω is rounded in T (½ε relative: up to θε/2 of angle at large θ), the step's
    // terms are within 1.5 ulp (test_half_angle), the product is γ₄ = 2ε: k = 4 + θ/2, in norm.
    const LD err = (got.template cast<LD>().coeffs() - ref.coeffs()).norm() / ((4 + theta / 2) * eps_ld<T>());
    (theta < 0.2L ? worst_small : worst_large) = std::max(theta < 0.2L ? worst_small : worst_large, err);
  }
  std::printf("[ loop step %-11s ] exponential vs closed form: max %.3Lf of the bound (theta < 0.2), %.3Lf (theta up to 20)\n",
              scalar_name<T>(), worst_small, worst_large);
  EXPECT_LE(worst_small, 1.0L);
  EXPECT_LE(worst_large, 1.0L);
}

// update_increment is coning_one_plus_previous followed by the exponential step, bit for bit
// (the loop writes the formula out for inlining): compared with update_rate(φ, 1), whose step
// is from_rotation_vector(1 · φ) = from_rotation_vector(φ), under the same renormalisation policy.
TYPED_TEST(LoopStepTest, OnePlusPreviousIsTheFreeFunctionBitForBit) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  AttitudeLoop<T> with_increments(test::random_unit_quaternion<T>(rng));
  AttitudeLoop<T> with_rotation_vectors(with_increments.attitude());
  Vector3<T> previous = Vector3<T>::Zero();
  for (int k = 0; k < 10000; ++k) {
    const Vector3<T> d = test::random_unit_vector<T>(rng) * T(0.01) * T(k % 7);
    with_increments.update_increment(d);
    with_rotation_vectors.update_rate(coning_one_plus_previous(previous, d), T(1));
    previous = d;
    ASSERT_EQ(with_increments.attitude().coeffs(), with_rotation_vectors.attitude().coeffs()) << "step " << k;
  }
}

// Huge steps, θ > π: still the closed form (the trigonometric path), and the same rotation as
// Eigen's AngleAxis.
TYPED_TEST(LoopStepTest, HugeStepIsTheClosedForm) {
  using T = TypeParam;
  const LD pi = 3.141592653589793238462643383279502884L;
  const Quaternion<T> q = Quaternion<LD>(0.9L, 0.1L, -0.3L, 0.2L).normalized().template cast<T>();
  const Vector3<T> axis = Vector3<LD>(1, -2, 0.5L).normalized().template cast<T>();
  for (const LD theta : {pi + 0.1L, 2 * pi - 1e-3L, 2 * pi, 2 * pi + 1e-3L, 10.0L, 100.0L, 1e4L}) {
    const Vector3<T> phi = static_cast<T>(theta) * axis;
    const Quaternion<LD> ref = q.template cast<LD>() * exact_half_exponential(phi.template cast<LD>());
    const LD k = 4 + phi.template cast<LD>().norm() / 2;  // as above: the input's rounding grows with θ
    EXPECT_LE((apply_rotation_vector(q, phi).template cast<LD>().coeffs() - ref.coeffs()).norm(), k * eps_ld<T>())
        << "theta=" << static_cast<double>(theta);
    EXPECT_LE((integrate_exponential(q, phi, T(1)).template cast<LD>().coeffs() - ref.coeffs()).norm(), k * eps_ld<T>());
    if constexpr (std::is_same_v<T, double>) {
      const Eigen::Quaterniond e =
          Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()) * Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), axis));
      const Quaternion<double> got = apply_rotation_vector(q, phi);
      EXPECT_LE(std::fabs(std::fabs(got.dot(Quaternion<double>(e))) - 1.0), 2 * k * eps_ld<double>()) << theta;
    }
  }
}

// The navigation-rate step is the body-rate step with ω_b = q* ω_n q: exp(½ ω_n dt) q = q exp(½ q*ω_n q dt).
TYPED_TEST(LoopStepTest, NavStepIsBodyStepWithConjugatedRate) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Vector3<T> w_n = test::random_vector<T>(rng, 20.0);
    const T dt = T(kLoopInterval) * T(n % 100 + 1);
    const Quaternion<T> a = integrate_exponential_nav(q, w_n, dt);
    const Quaternion<T> b = integrate_exponential(q, nav_rate_to_body(q, w_n), dt);
    worst = std::max(worst, (a.template cast<LD>().coeffs() - b.template cast<LD>().coeffs()).norm() / eps_ld<T>());
  }
  std::printf("[ loop step %-11s ] nav step vs body step with q* w_n q: max %.2Lf eps\n", scalar_name<T>(), worst);
  // Both are within 4ε of the exact product (previous test, θ ≤ 0.04 rad here), and ω_b = q* ω_n q
  // carries 5ε|ω| (test_kinematics), which moves the step by ½·5ε·θ ≤ 0.1ε: k = 8.2 → 9.
  EXPECT_LE(worst, 9.0L);
}

// The first-order step is the lecture's q + ½ q ⊗ ω dt (here against the literal product).
TYPED_TEST(LoopStepTest, FirstOrderStepIsTheLectureFormula) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_quaternion<T>(rng);
    const Vector3<T> w = test::random_vector<T>(rng, 20.0);
    const T dt = T(kLoopInterval);
    const Quaternion<LD> ql = q.template cast<LD>();
    const Vector3<LD> h = (static_cast<LD>(T(T(0.5) * dt))) * w.template cast<LD>();
    const Quaternion<LD> ref = ql + ql * Quaternion<LD>::pure(h);
    worst = std::max(worst, (integrate_first_order(q, w, dt).template cast<LD>().coeffs() - ref.coeffs()).norm() /
                                (ql.norm() * eps_ld<T>()));
  }
  std::printf("[ loop step %-11s ] first-order step vs q + q (0, w dt/2): max %.2Lf eps |q|\n", scalar_name<T>(), worst);
  // h = (dt/2)·ω rounded (½ε of a term ≤ |q||h|), a 3-term sum (γ₃) and the final addition (½ε of
  // |q_i|): ½ε|q| per component dominates, ≈ 0.5·2 (four components in norm) + small: k = 1.5.
  EXPECT_LE(worst, 1.5L);
}

// renormalization_factor / renormalized: exact gives |q| = 1 to rounding; first_order is one
// Newton step, |g q|² − 1 = −¾δ² + ¼δ³ for |q|² = 1 + δ; none is the identity. Zero quaternion:
// exact gives NaN (0 · 1/0), first_order gives 0 (0 · 3/2), none 0.
TYPED_TEST(LoopStepTest, RenormalizationFactors) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_exact = 0, worst_newton = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const LD delta = std::ldexp(1.0L, -(n % 12) - 6);  // |q|² − 1 from 2^-6 to 2^-17
    const Quaternion<T> q = (u.template cast<LD>() * std::sqrt(1 + delta)).template cast<T>();
    const LD d = q.template cast<LD>().squared_norm() - 1;
    EXPECT_EQ(renormalized(q, Renormalization::none), q);
    worst_exact = std::max(worst_exact, norm_error(renormalized(q, Renormalization::exact)) / eps_ld<T>());
    const LD newton = renormalized(q, Renormalization::first_order).template cast<LD>().squared_norm() - 1;
    const LD predicted = -0.75L * d * d + 0.25L * d * d * d;
    // The factor (3 − |q|²)/2 is formed with |q|² (γ₄ = 2ε) and the product rounds: ≈ 4ε on |q|².
    worst_newton = std::max(worst_newton, std::fabs(newton - predicted) / eps_ld<T>());
  }
  std::printf("[ loop step %-11s ] renormalized: exact | |q|-1 | max %.2Lf eps; first_order |q|^2-1 vs -3d^2/4+d^3/4: max %.2Lf eps\n",
              scalar_name<T>(), worst_exact, worst_newton);
  EXPECT_LE(worst_exact, 1.5L);   // sqrt (½ε), the division by it (½ε), the components' rounding (½ε)
  EXPECT_LE(worst_newton, 5.0L);  // 4ε (above) plus the long-double evaluation of the prediction
  const Quaternion<T> zero = Quaternion<T>::zero();
  EXPECT_TRUE(std::isnan(renormalized(zero, Renormalization::exact).w()));
  EXPECT_EQ(renormalized(zero, Renormalization::first_order), zero);
  EXPECT_EQ(renormalized(zero, Renormalization::none), zero);
}

// =============================================================================================
// The loop, long runs (1e7 steps at 10 kHz)
// =============================================================================================

const Vector3<double> kRate(0.3, -0.2, 1.0);  // rad/s, the lead's case: |ω| = 1.063 rad/s

Quaternion<LD> start_attitude() { return Quaternion<LD>(0.9L, 0.1L, -0.3L, 0.2L).normalized(); }

/// q₀ ⊗ exp(½ ω k dt), ω and dt exactly the rounded values the loop uses.
template <class T>
Quaternion<LD> constant_rate_truth(const Quaternion<T>& q0, const Vector3<T>& w, T dt, std::int64_t k) {
  return q0.template cast<LD>() * exact_half_exponential((static_cast<LD>(dt) * static_cast<LD>(k)) * w.template cast<LD>());
}

// Jordan's exponential loop, constant rate about a fixed axis, 1e7 steps (kLongRunSteps), double, default policy:
// matches the closed form to the roundoff floor.
//
// Error model (a-priori, checked by the printout): the step d = exp(½ ω dt) is recomputed
// identically every step, so its rounding ξ (d in double against exp in long double, as a
// rotation vector) is a systematic error N ξ∥ along the axis (ξ⊥ only tilts the axis: bounded);
// the rounding of each product q ⊗ d' (d' = d scaled by the policy's factor) rounds the four
// components of q twice at their own scale, a random rotation of RMS ≈ 2·√(2/12)·(√3/2)·ε·… ≈ ε/2
// per step, a random walk of RMS (ε/2)√N. Bound asserted at every 1e5-step checkpoint k:
//   error(k) ≤ k |ξ∥| + 2|ξ⊥|/θ + 4 (ε/2) √k      (4σ of the random walk)
// which is 1.4e-12 rad at k = 1e7 (3e-14 of it systematic); the lead measured ~2e-13.
TEST(AttitudeLoopLongRun, ExponentialMatchesClosedFormToRoundoff) {
  using T = double;
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const T dt = T(kLoopInterval);
  const Vector3<T> w = kRate;
  const Quaternion<T> d = from_rotation_vector(dt * w);
  const Vector3<LD> phi = static_cast<LD>(dt) * w.cast<LD>();
  const LD theta = phi.norm();
  const Vector3<LD> axis = phi / theta;
  const Vector3<LD> xi = error_vector(exact_half_exponential(phi), d);
  const LD xi_par = std::fabs(xi.dot(axis)), xi_perp = (xi - xi.dot(axis) * axis).norm();
  AttitudeLoop<T> loop(q0);
  LD worst_ratio = 0, worst = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t k = 1; k <= kLongRunSteps; ++k) {
    loop.update_rate(w, dt);
    if (k % 100000 == 0) {
      const LD err = angle_between(constant_rate_truth(q0, w, dt, k), loop.attitude());
      const LD bound = static_cast<LD>(k) * xi_par + 2 * xi_perp / theta + 4 * (eps_ld<T>() / 2) * std::sqrt(static_cast<LD>(k));
      worst = std::max(worst, err);
      worst_ratio = std::max(worst_ratio, err / bound);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LD final_err = angle_between(constant_rate_truth(q0, w, dt, kLongRunSteps), loop.attitude());
  const LD final_bound = static_cast<LD>(kLongRunSteps) * xi_par + 2 * xi_perp / theta +
                         4 * (eps_ld<T>() / 2) * std::sqrt(static_cast<LD>(kLongRunSteps));
  std::printf("[ loop double ] exponential, w = (0.3, -0.2, 1.0) rad/s, %.0e steps at 10 kHz, default policy: "
              "final error %.3Le rad, max %.3Le rad (bound at the end: %.3Le; step rounding xi_par %.2Le, xi_perp %.2Le); "
              "| |q|-1 | = %.2Le; %.2f s\n",
              static_cast<double>(kLongRunSteps), final_err, worst, final_bound, xi_par, xi_perp,
              norm_error(loop.attitude()), seconds);
  EXPECT_LE(worst_ratio, 1.0L);
  EXPECT_TRUE(loop.healthy());
}

// The first-order loop with normalisation, same motion: error N (θ − 2 atan(θ/2)) ≈ N θ³/12.
TEST(AttitudeLoopLongRun, FirstOrderErrorMatchesTheory) {
  using T = double;
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const T dt = T(kLoopInterval);
  const Vector3<T> w = kRate;
  // The step the function takes: h = (½ dt) ω in double; its angle is 2 atan(|h|), θ = 2|h|.
  const Vector3<LD> h = static_cast<LD>(T(T(0.5) * dt)) * w.cast<LD>();
  const LD theta = 2 * h.norm();
  for (const RenormalizationPolicy policy :
       {RenormalizationPolicy{}, RenormalizationPolicy{Renormalization::exact, 1}}) {
    AttitudeLoop<T> loop(q0, policy);
    for (std::int64_t k = 1; k <= kLongRunSteps; ++k) loop.update_rate_first_order(w, dt);
    const LD n = static_cast<LD>(kLongRunSteps);
    // Error against the exact rotation by N θ about the axis (signed: the first-order step lags).
    const Vector3<LD> e = error_vector(constant_rate_truth(q0, w, dt, kLongRunSteps), loop.attitude());
    const LD err = -e.dot(h.normalized());
    const LD leading = n * theta * theta * theta / 12;
    const LD exact = n * (theta - 2 * std::atan(theta / 2));
    std::printf("[ loop double ] first order (%s every %u), %.0e steps: error %.6Le rad, theory N theta^3/12 = %.6Le "
                "(ratio %.9Lf), exact N(theta - 2 atan(theta/2)) = %.6Le (diff %.2Le rad)\n",
                policy.method == Renormalization::exact ? "exact" : "first_order", policy.every,
                static_cast<double>(kLongRunSteps), err, leading,
                err / leading, exact, err - exact);
    EXPECT_NEAR(static_cast<double>(err / leading), 1.0, 0.01);  // the 1 %
    // Beyond the issue: against the exact series the difference is the roundoff of the run, which
    // is bounded as for the exponential loop (random walk 4 (ε/2) √N = 1.4e-12 rad) plus the
    // rounding of the normalisation's scaling of q, ≤ ε per renormalisation (it scales
    // components of different sizes, which turns q by up to ε): N/every · ε.
    const LD bound = 4 * (eps_ld<T>() / 2) * std::sqrt(n) + n / policy.every * eps_ld<T>();
    EXPECT_LE(std::fabs(err - exact), bound);
    EXPECT_TRUE(is_unit(loop.attitude(), 1e-12));
  }
}

// Float with the default renormalisation keeps | |q| − 1 | ≤ 1e-6 over 1e7 steps (the issue), for
// both integrators; measured at every step.
TEST(AttitudeLoopLongRun, FloatDefaultPolicyHoldsTheNorm) {
  using T = float;
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const Vector3<T> w = kRate.cast<T>();
  const T dt = T(kLoopInterval);
  AttitudeLoop<T> exp_loop(q0), fo_loop(q0);
  double worst_exp = 0, worst_fo = 0;
  for (std::int64_t k = 1; k <= kLongRunSteps; ++k) {
    exp_loop.update_rate(w, dt);
    fo_loop.update_rate_first_order(w, dt);
    const Quaternion<double> a = exp_loop.attitude().cast<double>(), b = fo_loop.attitude().cast<double>();
    worst_exp = std::max(worst_exp, std::fabs(std::sqrt(a.squared_norm()) - 1));
    worst_fo = std::max(worst_fo, std::fabs(std::sqrt(b.squared_norm()) - 1));
  }
  const LD err_exp = angle_between(constant_rate_truth(q0, w, dt, kLongRunSteps), exp_loop.attitude());
  const LD err_fo = angle_between(constant_rate_truth(q0, w, dt, kLongRunSteps), fo_loop.attitude());
  std::printf("[ loop float ] default policy (first_order every 8), %.0e steps: max | |q|-1 | %.3e (exponential), "
              "%.3e (first order); angle error %.3Le rad (exponential), %.3Le rad (first order)\n",
              static_cast<double>(kLongRunSteps), worst_exp, worst_fo, err_exp, err_fo);
  EXPECT_LE(worst_exp, 1e-6);
  EXPECT_LE(worst_fo, 1e-6);
}

// Each renormalisation policy's norm drift, max over 1e7 steps (kPolicyTableSteps) of | |q| − 1 |, for both
// integrators in float and double (printed for the README). Predictions:
//   * none, first order: |q| = (1 + |h|²)^{N/2} exactly (|1 + h| = sqrt(1 + |h|²), h = ½ φ), up to
//     the products' rounding, a random walk ≤ 4 (ε/2) √N relative;
//   * none, exponential: |q| = |d|^N (d in T is not exactly unit; |d| − 1 computed in long double
//     from the same d) plus the same random walk;
//   * exact or first_order every n: a sawtooth. A correction leaves ≤ 2ε (the factor's rounding and
//     the product's), then n − 1 steps each add the systematic growth s (|h|²/2 or |d| − 1) and
//     ≤ 2ε of rounding (worst case, not random): max ≤ n (|s| + 2ε) + 2ε. (first_order's own
//     residual −¾δ² with δ ≤ 2n(|s| + 2ε) is below ε here.)
template <class T>
struct PolicyRun {
  double max_norm_error;
  double final_norm_error;
};
enum class Integrator { exponential, first_order };

template <class T>
PolicyRun<T> run_policy(Integrator integrator, RenormalizationPolicy policy, std::int64_t steps) {
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const Vector3<T> w = kRate.cast<T>();
  const T dt = T(kLoopInterval);
  AttitudeLoop<T> loop(q0, policy);
  double worst = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    if (integrator == Integrator::exponential) {
      loop.update_rate(w, dt);
    } else {
      loop.update_rate_first_order(w, dt);
    }
    const Quaternion<double> a = loop.attitude().template cast<double>();
    worst = std::max(worst, std::fabs(std::sqrt(a.squared_norm()) - 1));
  }
  return {worst, static_cast<double>(loop.attitude().template cast<LD>().norm() - 1)};
}

template <class T>
void check_policies() {
  const T dt = T(kLoopInterval);
  const Vector3<T> w = kRate.cast<T>();
  const Quaternion<LD> d = from_rotation_vector(dt * w).template cast<LD>();
  const LD growth_exp = d.norm() - 1;  // per step, systematic
  const Vector3<LD> h = static_cast<LD>(T(T(0.5) * dt)) * w.template cast<LD>();
  const LD growth_fo = std::sqrt(1 + h.squaredNorm()) - 1;  // per step, exact
  const LD n = static_cast<LD>(kPolicyTableSteps);
  const LD walk = 4 * (eps_ld<T>() / 2) * std::sqrt(n);
  const RenormalizationPolicy policies[] = {
      {Renormalization::none, 1},        {Renormalization::exact, 1},       {Renormalization::exact, 8},
      {Renormalization::exact, 64},      {Renormalization::first_order, 1}, {Renormalization::first_order, 8},
      {Renormalization::first_order, 64}};
  for (const Integrator integrator : {Integrator::exponential, Integrator::first_order}) {
    const LD s = integrator == Integrator::exponential ? growth_exp : growth_fo;
    for (const RenormalizationPolicy& p : policies) {
      const PolicyRun<T> r = run_policy<T>(integrator, p, kPolicyTableSteps);
      const char* method = p.method == Renormalization::none    ? "none"
                           : p.method == Renormalization::exact ? "exact"
                                                                : "first_order";
      std::printf("[ policy %-6s ] %-11s %-11s every %2u: max | |q|-1 | over %.0e steps = %.3e (final %+.3e)",
                  scalar_name<T>(), integrator == Integrator::exponential ? "exponential" : "first-order", method,
                  p.every, static_cast<double>(kPolicyTableSteps), r.max_norm_error, r.final_norm_error);
      if (p.method == Renormalization::none) {
        const LD predicted = std::exp(n * std::log1p(s)) - 1;  // (1 + s)^N − 1
        std::printf("; predicted (1+s)^N - 1 = %+.3Le, s = %.3Le per step\n", predicted, s);
        // Relative to |q| the random walk is ≤ walk·(1 + predicted).
        EXPECT_LE(std::fabs(static_cast<LD>(r.final_norm_error) - predicted), walk * (2 + predicted));
      } else {
        const LD bound = static_cast<LD>(p.every) * (std::fabs(s) + 2 * eps_ld<T>()) + 2 * eps_ld<T>();
        std::printf("; bound n(|s| + 2eps) + 2eps = %.3Le\n", bound);
        EXPECT_LE(static_cast<LD>(r.max_norm_error), bound);
      }
    }
  }
}

TEST(AttitudeLoopLongRun, RenormalizationPolicyNormDriftDouble) { check_policies<double>(); }
TEST(AttitudeLoopLongRun, RenormalizationPolicyNormDriftFloat) { check_policies<float>(); }

// =============================================================================================
// The loop object
// =============================================================================================

// Navigation-frame rates: a constant ω_n integrated by update_nav_rate equals the body-rate loop
// fed ω_b = q* ω_n q from its own current attitude, and both equal exp(½ ω_n t) ⊗ q₀.
TEST(AttitudeLoop, NavRateEqualsBodyRateWithConjugatedRate) {
  using T = double;
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const Vector3<T> w_n(-0.7, 0.4, 0.25);
  const T dt = T(kLoopInterval);
  AttitudeLoop<T> nav(q0), body(q0);
  const std::int64_t steps = kLongRunSteps / 10;  // 1e6 (1e5 unoptimised)
  LD worst_pair = 0, worst_truth = 0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    nav.update_nav_rate(w_n, dt);
    body.update_rate(nav_rate_to_body(body.attitude(), w_n), dt);
    if (k % 10000 == 0) {
      const Quaternion<LD> truth =
          exact_half_exponential((static_cast<LD>(dt) * static_cast<LD>(k)) * w_n.cast<LD>()) * q0.cast<LD>();
      worst_pair = std::max(worst_pair, angle_between(nav.attitude().cast<LD>(), body.attitude()));
      worst_truth = std::max(worst_truth, angle_between(truth, nav.attitude()));
    }
  }
  std::printf("[ loop double ] nav rate, %.0e steps: nav vs body-with-q*w_n*q max %.3Le rad; nav vs exp(w_n t/2) q0 max %.3Le rad\n",
              static_cast<double>(steps), worst_pair, worst_truth);
  // Roundoff random walks, 4 (ε/2) √N each (see ExponentialMatchesClosedFormToRoundoff); the body
  // loop's ω_b = q* ω_n q adds 5ε|ω| per step of rate error, i.e. 5ε θ of angle, random: 4·5εθ√N.
  const LD n = static_cast<LD>(steps);
  const LD theta = static_cast<LD>(dt) * w_n.cast<LD>().norm();
  const LD walk = 4 * (eps_ld<T>() / 2) * std::sqrt(n);
  EXPECT_LE(worst_truth, walk + n * 2 * eps_ld<T>() * theta);  // + systematic step rounding, ≤ 2εθ per step
  EXPECT_LE(worst_pair, 2 * walk + 4 * 5 * eps_ld<T>() * theta * std::sqrt(n) + 2 * n * 2 * eps_ld<T>() * theta);
}

// The increment paths on a fixed axis (all cross products vanish): every coning correction is
// zero, so one-plus-previous, two- and three-sample updates and rotation vectors all give the
// closed form; the first increment after construction or reset() has a zero previous increment.
TEST(AttitudeLoop, IncrementPathsOnAFixedAxisAreExact) {
  using T = double;
  const Quaternion<T> q0 = start_attitude().cast<T>();
  const Vector3<T> axis = Vector3<T>(0.6, 0.0, -0.8);
  const Vector3<T> inc = 1.5e-4 * axis;  // rad per sample
  AttitudeLoop<T> one(q0), two(q0), three(q0), rv(q0);
  const int samples = 60000;
  for (int k = 0; k < samples; ++k) one.update_increment(inc);
  for (int k = 0; k < samples; k += 2) two.update_increments(inc, inc);
  for (int k = 0; k < samples; k += 3) three.update_increments(inc, inc, inc);
  for (int k = 0; k < samples; ++k) rv.update_rotation_vector(inc);
  const Quaternion<LD> truth = q0.cast<LD>() * exact_half_exponential(static_cast<LD>(samples) * inc.cast<LD>());
  const LD walk = 4 * (eps_ld<T>() / 2) * std::sqrt(static_cast<LD>(samples));
  const LD systematic = samples * 2 * eps_ld<T>() * 1.5e-4L;  // the step's rounding, ≤ 2εθ
  EXPECT_LE(angle_between(truth, one.attitude()), walk + systematic);
  EXPECT_LE(angle_between(truth, two.attitude()), walk + systematic);
  EXPECT_LE(angle_between(truth, three.attitude()), walk + systematic);
  EXPECT_LE(angle_between(truth, rv.attitude()), walk + systematic);
  // update_increment(Δθ) is apply_rotation_vector(q, Δθ + (1/12) Δθ_prev × Δθ) and forgets Δθ_prev on
  // reset. The same formula on two code paths is compared to 4ε, not bit for bit: clang contracts
  // a·b + c into fmuladd, which it evaluates fused when it constant-folds and unfused at run time
  // (no FMA in baseline x86-64), ≤ 1 rounding per term apart. The coning terms are ~1e-6 here, far
  // above that, so a missing or wrong previous increment fails these.
  const Vector3<T> a(1e-3, -2e-3, 0.5e-3), b(-0.4e-3, 1e-3, 2e-3);
  const T near = tol<T>(4);
  AttitudeLoop<T> loop(q0, {Renormalization::none, 1});
  loop.update_increment(a);
  EXPECT_LE(test::max_abs_diff(loop.attitude(), apply_rotation_vector(q0, a)), near);  // zero previous increment
  const Quaternion<T> after_a = loop.attitude();
  loop.update_increment(b);
  EXPECT_LE(test::max_abs_diff(loop.attitude(), apply_rotation_vector(after_a, coning_one_plus_previous(a, b))), near);
  EXPECT_GT(test::max_abs_diff(loop.attitude(), apply_rotation_vector(after_a, b)), 100 * near);  // the correction matters
  loop.reset(q0);
  loop.update_increment(b);
  EXPECT_LE(test::max_abs_diff(loop.attitude(), apply_rotation_vector(q0, b)), near);
  loop.reset(q0);
  loop.update_increments(a, b);
  EXPECT_LE(test::max_abs_diff(loop.attitude(), apply_rotation_vector(q0, coning_two_sample(a, b))), near);
  loop.reset(q0);
  loop.update_increments(a, b, a);
  EXPECT_LE(test::max_abs_diff(loop.attitude(), apply_rotation_vector(q0, coning_three_sample(a, b, a))), near);
}

// The policy schedule: with first_order every 8 from a non-unit start, the 8th update applies the
// correction (to the step, with the factor of the attitude before it) and the others do not.
TEST(AttitudeLoop, PolicyIsAppliedEveryNthUpdate) {
  using T = double;
  const Quaternion<T> q0 = Quaternion<T>(1.01, 0, 0, 0);  // |q| = 1.01
  const Vector3<T> zero = Vector3<T>::Zero();
  AttitudeLoop<T> loop(q0);  // default: first_order every 8
  EXPECT_EQ(loop.policy().method, Renormalization::first_order);
  EXPECT_EQ(loop.policy().every, 8u);
  for (int k = 1; k <= 7; ++k) {
    loop.update_rate(zero, 1.0);
    ASSERT_EQ(loop.attitude(), q0) << k;
  }
  loop.update_rate(zero, 1.0);
  // q0 ⊗ (d g) with d = 1 exactly: q0 g, to the rounding of the product (4ε, as above).
  EXPECT_LE(test::max_abs_diff(loop.attitude(), q0 * renormalization_factor(q0, Renormalization::first_order)),
            tol<double>(4));
  EXPECT_LT(loop.attitude().norm(), 1.0001);  // (3 − 1.0201)/2 · 1.01 = 0.99985
  AttitudeLoop<T> zero_every(q0, {Renormalization::exact, 0});  // 0 is taken as 1
  EXPECT_EQ(zero_every.policy().every, 1u);
  zero_every.update_rate(zero, 1.0);
  EXPECT_NEAR(zero_every.attitude().norm(), 1.0, tol<double>(2));
}

// Bad input: a NaN or Inf rate, dt or increment makes the attitude non-finite from that step on,
// healthy() reports it, and reset() recovers (attitude and previous increment).
template <class T>
class LoopBadInputTest : public ::testing::Test {};
using FloatDouble = ::testing::Types<float, double>;
TYPED_TEST_SUITE(LoopBadInputTest, FloatDouble, test::ScalarNames);

TYPED_TEST(LoopBadInputTest, NonFiniteInputMakesItUnhealthyAndResetRecovers) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Vector3<T> good(T(0.1), T(-0.2), T(0.3));
  const T dt = T(kLoopInterval);
  const Quaternion<T> q0 = start_attitude().cast<T>();
  for (const T bad : {nan, inf, -inf}) {
    for (int path = 0; path < 9; ++path) {
      AttitudeLoop<T> loop(q0);
      for (int k = 0; k < 5; ++k) loop.update_increment(good * dt);
      ASSERT_TRUE(loop.healthy());
      Vector3<T> v = good;
      v[path % 3] = bad;
      switch (path) {
        case 0: loop.update_rate(v, dt); break;
        case 1: loop.update_nav_rate(v, dt); break;
        case 2: loop.update_rate_first_order(v, dt); break;
        case 3: loop.update_increment(v * dt); break;
        case 4: loop.update_increments(good * dt, v * dt); break;
        case 5: loop.update_increments(v * dt, good * dt, good * dt); break;
        case 6: loop.update_rotation_vector(v); break;
        case 7: loop.update_rate(good, bad); break;  // a bad dt
        default: loop.update_rate_first_order(good, bad); break;
      }
      // One more good step cannot bring it back: NaN propagates (Inf becomes NaN through the trig
      // path or Inf − Inf in the products).
      loop.update_rate(good, dt);
      EXPECT_FALSE(loop.healthy()) << "path " << path << " bad " << bad;
      loop.reset(q0);
      EXPECT_TRUE(loop.healthy());
      EXPECT_EQ(loop.attitude(), q0);
      // The previous increment was forgotten: the first increment after reset is uncorrected (a
      // NaN previous increment would make it NaN).
      loop.update_increment(good * dt);
      EXPECT_TRUE(loop.healthy());
      AttitudeLoop<T> fresh(q0);
      fresh.update_increment(good * dt);
      EXPECT_LE(test::max_abs_diff(loop.attitude(), fresh.attitude()), tol<T>(4));  // 4ε: see IncrementPaths
    }
  }
  // reset() to a non-finite attitude is reported too.
  AttitudeLoop<T> loop;
  loop.reset(Quaternion<T>(nan, 0, 0, 0));
  EXPECT_FALSE(loop.healthy());
  loop.reset();
  EXPECT_TRUE(loop.healthy());
  EXPECT_EQ(loop.attitude(), Quaternion<T>::identity());
}

// AttitudeLoop is a plain value: trivially copyable, noexcept updates, no allocation.
TEST(AttitudeLoop, IsAPlainValue) {
  static_assert(std::is_trivially_copyable_v<AttitudeLoop<float>>);
  static_assert(std::is_trivially_copyable_v<AttitudeLoop<double>>);
  using V = const Vector3<double>&;
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_rate(std::declval<V>(), 1.0)));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_nav_rate(std::declval<V>(), 1.0)));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_rate_first_order(std::declval<V>(), 1.0)));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_increment(std::declval<V>())));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_increments(std::declval<V>(), std::declval<V>())));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_increments(std::declval<V>(), std::declval<V>(),
                                                                                 std::declval<V>())));
  static_assert(noexcept(std::declval<AttitudeLoop<double>&>().update_rotation_vector(std::declval<V>())));
  // Copies (and memcpy) carry the whole state, the previous increment included: after u1, a copy
  // fed u2 matches the original fed u2, where a lost u1 would differ by (1/12) u1 × u2 ≈ 1e-5.
  const Vector3<double> u1(1e-2, -2e-2, 0.5e-2), u2(-0.4e-2, 1e-2, 2e-2);
  AttitudeLoop<double> a;
  a.update_rate(Vector3<double>(1, 2, 3), 0.01);
  a.update_increment(u1);
  const AttitudeLoop<double> b = a;
  AttitudeLoop<double> c;
  std::memcpy(static_cast<void*>(&c), &b, sizeof b);
  a.update_increment(u2);
  c.update_increment(u2);
  AttitudeLoop<double> lost(b.attitude());
  lost.update_increment(u2);
  EXPECT_LE(test::max_abs_diff(a.attitude(), c.attitude()), tol<double>(4));  // 4ε: see IncrementPaths
  EXPECT_GT(test::max_abs_diff(a.attitude(), lost.attitude()), 1e-6);
}

#if defined(HAMILTON_HAVE_CERES_JET)
// Autodiff through the step: d/dω of q ⊗ exp(½ ω dt) at ω = 0 is q ⊗ (0, ½ dt eᵢ) (finite, from
// the polynomial), and at ω ≠ 0 it matches a central difference in long double.
TEST(AttitudeLoopJet, StepDerivatives) {
  using J = ceres::Jet<double, 3>;
  const Quaternion<double> q = start_attitude().cast<double>();
  const Quaternion<J> qj(J(q.w()), J(q.x()), J(q.y()), J(q.z()));
  const double dt = 0.01;
  for (const Vector3<double>& w0 : {Vector3<double>(0, 0, 0), Vector3<double>(0.3, -0.2, 1.0), Vector3<double>(30, 40, -10)}) {
    const Vector3<J> wj(J(w0.x(), 0), J(w0.y(), 1), J(w0.z(), 2));
    AttitudeLoop<J> loop(qj, {Renormalization::none, 1});
    loop.update_rate(wj, J(dt));
    ASSERT_TRUE(loop.healthy());
    const Quaternion<J> got = loop.attitude();
    for (int i = 0; i < 3; ++i) {
      const long double hstep = 1e-6L;
      Vector3<LD> wp = w0.cast<LD>(), wm = w0.cast<LD>();
      wp[i] += hstep;
      wm[i] -= hstep;
      const Quaternion<LD> fd = (q.cast<LD>() * exact_half_exponential(static_cast<LD>(dt) * wp) -
                                 q.cast<LD>() * exact_half_exponential(static_cast<LD>(dt) * wm)) /
                                (2 * hstep);
      const Eigen::Vector4d jd(got.w().v[i], got.x().v[i], got.y().v[i], got.z().v[i]);
      // Central difference: truncation |∂³| h²/6 ≤ dt³ h² (the step's third derivative in ω is
      // O(dt³)) ≈ 1e-18, rounding ε_ld/h ≈ 1e-13; the Jet is exact to a few ε·dt (polynomial
      // path: its truncated derivative, ≤ 125ε relative at θ² = 0.04, test_half_angle): 1e-12·dt.
      EXPECT_LE((jd.cast<LD>() - fd.coeffs()).norm(), 1e-12L * static_cast<LD>(dt) + 1e-12L) << "w0 " << w0.transpose() << " i " << i;
      if (w0.isZero()) {  // exactly q ⊗ (0, ½ dt eᵢ)
        Vector3<double> e = Vector3<double>::Zero();
        e[i] = 0.5 * dt;
        const Quaternion<double> expect = q * Quaternion<double>::pure(e);
        EXPECT_LE((jd - expect.coeffs()).norm(), tol<double>(2) * dt);
      }
    }
  }
}
#endif

}  // namespace
}  // namespace hamilton
