// RotationSpline (include/hamilton/rotation_spline.hpp): interpolation, analytic derivatives
// against long-double differences, C¹/C² continuity at the knots, end conditions, signs, edge
// cases, bad input, no allocation. SciPy's numbers: test_rotation_spline_scipy.cpp.
//
// Scales. Errors of rates are measured against S = max over the segments of |ωᵢ| and |φᵢ|/Δᵢ
// (rad/s), of accelerations against S/Δ_min + S² (rad/s²): the magnitudes the computation rounds.
// "[ max err ]" lines print the worst error in ε of the tested type times that scale.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "counting_allocator.hpp"
#include "error_in_eps.hpp"
#include "finite_differences.hpp"
#include "hamilton/hamilton.hpp"
#include "rotation_support.hpp"
#include "spline_support.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

/// The largest |component| of a vector (or vector expression), as a long double.
template <class V>
long double max_abs(const V& v) {
  return static_cast<long double>(v.cwiseAbs().maxCoeff());
}

using LD = long double;
using V3L = Eigen::Matrix<LD, 3, 1>;
using test::Keyframes;
using test::make_rng;
using test::MaxErrorInEps;
using test::seed_trace;

constexpr LD kEpsD = static_cast<LD>(std::numeric_limits<double>::epsilon());

template <class T>
struct Built {
  std::vector<RotationSplineKnot<T>> knots;
  RotationSplineFit<T> fit{};
  explicit Built(const Keyframes<T>& k, RotationSplineEnds ends = RotationSplineEnds::natural,
                 const Vector3<T>& w0 = Vector3<T>::Zero(), const Vector3<T>& w1 = Vector3<T>::Zero())
      : knots(k.keys.size()) {
    fit = make_rotation_spline(k.times, k.keys, knots, ends, w0, w1);
  }
  Built(const Built&) = delete;  // the spline views knots
  const RotationSpline<T>& spline() const { return fit.spline; }
};

template <class T>
Keyframes<LD> widen(const Keyframes<T>& k) {
  Keyframes<LD> w;
  for (const T t : k.times) w.times.push_back(static_cast<LD>(t));
  for (const auto& q : k.keys) w.keys.push_back(q.template cast<LD>());
  return w;
}

/// S of the header comment, and the acceleration scale.
template <class T>
std::pair<LD, LD> scales(const RotationSpline<T>& s) {
  LD rate = 0, dt_min = std::numeric_limits<LD>::max();
  const auto* k = s.knots();
  for (std::size_t i = 0; i < s.size(); ++i) {
    rate = std::max(rate, static_cast<LD>(k[i].omega_b.norm()));
    if (i + 1 < s.size()) {
      const LD dt = static_cast<LD>(k[i + 1].time - k[i].time);
      rate = std::max(rate, static_cast<LD>(k[i].phi.norm()) / dt);
      dt_min = std::min(dt_min, dt);
    }
  }
  rate = std::max(rate, 1e-3L);
  return {rate, rate / dt_min + rate * rate};
}

/// The left limits at knot i (end of segment i − 1, τ = Δ) of ω_b and ω̇_b, from the knots'
/// cubic: what the spline evaluates just before tᵢ, without rounding t.
template <class T>
std::pair<Vector3<T>, Vector3<T>> left_limit(const RotationSpline<T>& s, std::size_t i) {
  const RotationSplineKnot<T>& k = s.knots()[i - 1];
  const T tau = s.knots()[i].time - k.time;
  const Vector3<T> th = ((k.a * tau + k.b) * tau + k.omega_b) * tau;
  const Vector3<T> thd = (k.a * (T(3) * tau) + k.b * T(2)) * tau + k.omega_b;
  const Vector3<T> thdd = k.a * (T(6) * tau) + k.b * T(2);
  return {right_jacobian(th) * thd, right_jacobian(th) * thdd + detail::right_jacobian_rate_times(th, thd)};
}

/// Long-double differences of the long-double spline at t: ω_b, ω_n and ω̇_b, central (side 0)
/// or one-sided (±1). Step h0/S: the rotation per step is h0 whatever the rates.
struct Differences {
  V3L omega_b, omega_n, alpha_b;
};
Differences differences(const RotationSpline<LD>& s, LD t, int side, LD h, LD h_rate) {
  const Quaternion<LD> q0 = s.attitude(t);
  const auto body = [&](LD d) { return V3L(to_rotation_vector(q0.conjugate() * s.attitude(t + d))); };
  const auto nav = [&](LD d) { return V3L(to_rotation_vector(s.attitude(t + d) * q0.conjugate())); };
  const auto rate = [&](LD d) { return V3L(s.angular_velocity_body(t + d)); };
  if (side == 0) {
    const auto wrap = [](const auto& f) { return [&f](const Eigen::Matrix<LD, 1, 1>& d) { return f(d(0)); }; };
    return {test::central_difference<3, 1>(wrap(body), h), test::central_difference<3, 1>(wrap(nav), h),
            test::central_difference<3, 1>(wrap(rate), h_rate)};
  }
  return {test::one_sided_difference<3>(body, side, h), test::one_sided_difference<3>(nav, side, h),
          test::one_sided_difference<3>(rate, side, h_rate)};
}

LD err(const Vector3<double>& got, const V3L& ref, LD scale) {
  return max_abs((got.cast<LD>() - ref)) / (scale * kEpsD);
}

// --- interpolation ---------------------------------------------------------------------------

static_assert(std::is_trivially_copyable_v<RotationSpline<double>>, "a view: copies share the knots");

TEST(RotationSpline, InterpolatesEveryKeyExactlyWithResolvedSigns) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_int_distribution<int> count(2, 12);
  MaxErrorInEps key_err{"|stored key − input key/|key|| (sign-free, eps)"};
  for (int c = 0; c < 2000; ++c) {
    const auto k = test::random_keyframes<double>(rng, static_cast<std::size_t>(count(rng)), 2.5);
    const Built<double> b(k);
    ASSERT_EQ(b.fit.status, RotationSplineStatus::ok);
    const auto& s = b.spline();
    for (std::size_t i = 0; i < k.keys.size(); ++i) {
      const Quaternion<double> q = s.attitude(k.times[i]);
      EXPECT_EQ(q, b.knots[i].attitude);  // bit for bit, also at the last key
      key_err.add(test::sign_free_diff(q, k.keys[i].normalized()) / kEpsD);
      if (i > 0) {
        EXPECT_GE(b.knots[i - 1].attitude.dot(b.knots[i].attitude), 0.0);
      }
    }
    EXPECT_GT(b.knots[0].attitude.dot(k.keys[0]), 0.0);  // q₀'s sign is kept
  }
  key_err.print();
  EXPECT_LE(key_err.value, 1.0L);  // one normalisation: ≤ 1 ε per component
}

// --- derivatives -------------------------------------------------------------------------------

// At random times inside the segments (at least 4 steps from a knot), the double spline's
// analytic ω_b, ω_n, ω̇_b against central differences (6th order; h = 3e-3/S for the attitude,
// 2e-3/S for the rate: the steps of least error, measured from 3e-4 to 3e-2) of the long-double
// spline built from the same keys. The difference's own error is measured by the same check on
// the long-double spline (≤ 5.7 ε·S, ≤ 3 ε·A): 1.8/h times the long-double evaluation's rounding,
// whose largest part is t + d rounding to ulp(t) (t ≤ 20 s). The double spline's error adds its
// construction (a block-tridiagonal solve, condition ≈ π) and its evaluation, whose θ̇ = 3aτ² +
// 2bτ + ωᵢ sums terms of up to ≈ 22 S (see the continuity test): bound 24 + 8 = 32 ε·S (the same
// reasoning for θ̈ = 6aτ + 2b in units of A).
TEST(RotationSpline, DerivativesMatchLongDoubleDifferences) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_int_distribution<int> count(2, 10);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MaxErrorInEps e_w{"ω_b double vs long-double difference (eps·S)"};
  MaxErrorInEps e_n{"ω_n double vs long-double difference (eps·S)"};
  MaxErrorInEps e_a{"ω̇_b double vs long-double difference (eps·A)"};
  MaxErrorInEps f_w{"ω_b long double (analytic) vs its difference (double eps·S)"};
  MaxErrorInEps f_a{"ω̇_b long double (analytic) vs its difference (double eps·A)"};
  for (int c = 0; c < 400; ++c) {
    const auto k = test::random_keyframes<double>(rng, static_cast<std::size_t>(count(rng)), 2.5);
    const Built<double> b(k);
    const Built<LD> bl(widen(k));
    ASSERT_EQ(bl.fit.status, RotationSplineStatus::ok);
    const auto [S, A] = scales(b.spline());
    const LD h = 3e-3L / S, h_rate = 2e-3L / S;
    for (int j = 0; j < 8; ++j) {
      const std::size_t i = static_cast<std::size_t>(u(rng) * static_cast<double>(k.times.size() - 1));
      const double t0 = k.times[i], t1 = k.times[i + 1];
      const double t = t0 + (t1 - t0) * (0.02 + 0.96 * u(rng));
      if (static_cast<LD>(std::min(t - t0, t1 - t)) < 4 * std::max(h, h_rate)) continue;
      const Differences d = differences(bl.spline(), static_cast<LD>(t), 0, h, h_rate);
      e_w.add(err(b.spline().angular_velocity_body(t), d.omega_b, S));
      e_n.add(err(b.spline().angular_velocity_nav(t), d.omega_n, S));
      e_a.add(err(b.spline().angular_acceleration_body(t), d.alpha_b, A));
      const LD tl = static_cast<LD>(t);
      f_w.add(max_abs((bl.spline().angular_velocity_body(tl) - d.omega_b)) / (S * kEpsD));
      f_a.add(max_abs((bl.spline().angular_acceleration_body(tl) - d.alpha_b)) / (A * kEpsD));
      // evaluate() is the three members in one pass.
      const RotationSplineState<double> st = b.spline().evaluate(t);
      EXPECT_EQ(st.attitude, b.spline().attitude(t));
      EXPECT_EQ(st.omega_b, b.spline().angular_velocity_body(t));
      EXPECT_EQ(st.alpha_b, b.spline().angular_acceleration_body(t));
    }
  }
  e_w.print();
  e_n.print();
  e_a.print();
  f_w.print();
  f_a.print();
  EXPECT_LE(e_w.value, 32.0L);  // measured 7.9 (g++ 12), 12.9 (clang++ 14)
  EXPECT_LE(e_n.value, 32.0L);  // 7.9, 10.9
  EXPECT_LE(e_a.value, 32.0L);  // 7.2, 7.1: the same at every step from 5e-4 to 3e-3, the spline's own
  EXPECT_LE(f_w.value, 8.0L);   // the formulas themselves: the difference's own error (5.7, 6.8)
  EXPECT_LE(f_a.value, 8.0L);   // 3.0, 2.5
}

#if defined(HAMILTON_HAVE_CERES_JET)
// The analytic ω_b and ω̇_b against exact derivatives: the double spline's knots lifted to
// ceres::Jet and evaluated at t + δ (dt/dδ = 1), so ω_b = 2 vec(q* dq/dt) and ω̇_b = d/dt of the
// Jet rate come out to rounding, with no difference step. Knots and ends included (the Jet sees
// the segment the time falls in). Both sides evaluate the same cubic, so θ̇'s rounding (the 24 ε·S
// budget of the continuity test) largely cancels; what is left is J_r's and Exp's rounding and
// the Jet's chain rule through them: bound 12 ε·S and 12 ε·A.
TEST(RotationSpline, DerivativesMatchAutodiff) {
  using J = ceres::Jet<double, 1>;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_int_distribution<int> count(2, 10);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  MaxErrorInEps e_w{"ω_b vs ceres::Jet d/dt of the attitude (eps·S)"};
  MaxErrorInEps e_a{"ω̇_b vs ceres::Jet d/dt of ω_b (eps·A)"};
  const auto lift = [](const Vector3<double>& v) { return Vector3<J>(J(v.x()), J(v.y()), J(v.z())); };
  for (int c = 0; c < 1000; ++c) {
    const auto k = test::random_keyframes<double>(rng, static_cast<std::size_t>(count(rng)), 2.5);
    const Built<double> b(k);
    std::vector<RotationSplineKnot<J>> jk(b.knots.size());
    for (std::size_t i = 0; i < jk.size(); ++i) {
      const RotationSplineKnot<double>& d = b.knots[i];
      jk[i].time = J(d.time);
      jk[i].attitude = Quaternion<J>(J(d.attitude.w()), J(d.attitude.x()), J(d.attitude.y()), J(d.attitude.z()));
      jk[i].omega_b = lift(d.omega_b);
      jk[i].phi = lift(d.phi);
      jk[i].a = lift(d.a);
      jk[i].b = lift(d.b);
    }
    const RotationSpline<J> js(jk.data(), jk.size());
    const auto [S, A] = scales(b.spline());
    std::vector<double> times(k.times);
    for (int j = 0; j < 10; ++j) times.push_back(k.times.front() + (k.times.back() - k.times.front()) * u(rng));
    for (const double t : times) {
      if (t == k.times.back()) continue;  // the last key is returned as stored: a constant, no derivative
      const J tj(t, 0);
      const Quaternion<J> q = js.attitude(tj);
      const Quaternion<double> qv(q.w().a, q.x().a, q.y().a, q.z().a), dq(q.w().v(0), q.x().v(0), q.y().v(0), q.z().v(0));
      const Vector3<double> w_ad = 2.0 * (qv.conjugate() * dq).vec();
      const Vector3<J> wj = js.angular_velocity_body(tj);
      const Vector3<double> a_ad(wj.x().v(0), wj.y().v(0), wj.z().v(0));
      e_w.add(max_abs(b.spline().angular_velocity_body(t) - w_ad) / (S * kEpsD));
      e_a.add(max_abs(b.spline().angular_acceleration_body(t) - a_ad) / (A * kEpsD));
    }
  }
  e_w.print();
  e_a.print();
  EXPECT_LE(e_w.value, 12.0L);  // measured 4.8 (g++ 12), 3.7 (clang++ 14)
  EXPECT_LE(e_a.value, 12.0L);  // 1.7, 1.5
}
#endif

// At the knots and ends, one-sided differences (6th order, h = 3e-3/S and 2e-3/S, again the
// steps of least error) from each side against the analytic value at the knot: both sides agree
// with it, which is C¹ and C² seen from outside. The stencil's rounding gain is 28/h, 15× the
// central one's 1.8/h, so its own error is up to 15× the central check's (measured ≤ 43 ε); the
// bound is 64, the spline's own ≤ 24 included.
TEST(RotationSpline, DerivativesAtKnotsAndEndsFromBothSides) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_int_distribution<int> count(2, 8);
  MaxErrorInEps e_w{"ω_b at knots vs one-sided differences (eps·S)"};
  MaxErrorInEps e_n{"ω_n at knots vs one-sided differences (eps·S)"};
  MaxErrorInEps e_a{"ω̇_b at knots vs one-sided differences (eps·A)"};
  for (int c = 0; c < 200; ++c) {
    const auto k = test::random_keyframes<double>(rng, static_cast<std::size_t>(count(rng)), 2.0);
    const Built<double> b(k);
    const Built<LD> bl(widen(k));
    const auto [S, A] = scales(b.spline());
    const LD h = 3e-3L / S, h_rate = 2e-3L / S;
    for (std::size_t i = 0; i < k.times.size(); ++i) {
      const double t = k.times[i];
      for (const int side : {-1, 1}) {
        if ((side < 0 && i == 0) || (side > 0 && i + 1 == k.times.size())) continue;
        const Differences d = differences(bl.spline(), static_cast<LD>(t), side, h, h_rate);
        e_w.add(err(b.spline().angular_velocity_body(t), d.omega_b, S));
        e_n.add(err(b.spline().angular_velocity_nav(t), d.omega_n, S));
        e_a.add(err(b.spline().angular_acceleration_body(t), d.alpha_b, A));
      }
    }
  }
  e_w.print();
  e_n.print();
  e_a.print();
  EXPECT_LE(e_w.value, 64.0L);  // measured 26 (g++), 27 (clang++)
  EXPECT_LE(e_n.value, 64.0L);  // 30, 24
  EXPECT_LE(e_a.value, 64.0L);  // 25, 43
}

// Jumps of ω_b and ω̇_b at the interior knots: the left limit (segment i − 1 at τ = Δ) against
// the value at tᵢ. ω is continuous by construction up to the rounding of θ̇ at τ = Δ, whose
// terms 3aΔ², 2bΔ, ωᵢ add up to ≈ 22 S in magnitude (so ≤ 24 ε·S); ω̇ also carries Newton's stop
// (a rate change ≤ 16 ε of the largest rate; after its quadratic step the residual is far below).
TEST(RotationSpline, RateAndAccelerationContinuousAtKnots) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_int_distribution<int> count(3, 12);
  MaxErrorInEps j_w{"jump of ω_b at knots (eps·S)"};
  MaxErrorInEps j_a{"jump of ω̇_b at knots (eps·A)"};
  int max_sweeps = 0;
  for (int c = 0; c < 3000; ++c) {
    const auto k = test::random_keyframes<double>(rng, static_cast<std::size_t>(count(rng)), 2.5);
    const Built<double> b(k);
    ASSERT_EQ(b.fit.status, RotationSplineStatus::ok);
    max_sweeps = std::max(max_sweeps, b.fit.iterations);
    const auto [S, A] = scales(b.spline());
    for (std::size_t i = 1; i + 1 < k.times.size(); ++i) {
      const auto [w, a] = left_limit(b.spline(), i);
      j_w.add(max_abs((w - b.spline().angular_velocity_body(k.times[i]))) / (S * kEpsD));
      j_a.add(max_abs((a - b.spline().angular_acceleration_body(k.times[i]))) / (A * kEpsD));
    }
  }
  j_w.print();
  j_a.print();
  std::printf("[ sweeps    ] most ω̇ iterations over 3000 splines: %d\n", max_sweeps);
  EXPECT_LE(j_w.value, 24.0L);  // measured 13.3 (g++), 10.2 (clang++)
  EXPECT_LE(j_a.value, 16.0L);  // 10.0, 11.3
}

// --- end conditions ------------------------------------------------------------------------

TEST(RotationSpline, NaturalEndsHaveZeroAcceleration) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e{"|ω̇_b| at the ends, natural (eps·A)"};
  for (int c = 0; c < 1000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 2 + static_cast<std::size_t>(c % 9), 2.5);
    const Built<double> b(k);
    const auto [S, A] = scales(b.spline());
    e.add(max_abs(b.spline().angular_acceleration_body(k.times.front())) / (A * kEpsD));
    e.add(max_abs(b.spline().angular_acceleration_body(k.times.back())) / (A * kEpsD));
  }
  e.print();
  EXPECT_LE(e.value, 16.0L);  // the stop of the iteration, as for the jumps
}

TEST(RotationSpline, GivenEndRatesAreMet) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e{"ω_b at the last key − given (eps·S)"};
  for (int c = 0; c < 1000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 2 + static_cast<std::size_t>(c % 9), 2.5);
    const Vector3<double> w0 = test::random_vector<double>(rng, 2.0), w1 = test::random_vector<double>(rng, 2.0);
    const Built<double> b(k, RotationSplineEnds::given_rates, w0, w1);
    ASSERT_EQ(b.fit.status, RotationSplineStatus::ok);
    EXPECT_EQ(b.spline().angular_velocity_body(k.times.front()), w0);  // θ = 0: J_r = I exactly
    const auto [S, A] = scales(b.spline());
    e.add(max_abs((b.spline().angular_velocity_body(k.times.back()) - w1)) / (S * kEpsD));
  }
  e.print();
  EXPECT_LE(e.value, 24.0L);  // J_r(φ) J_r⁻¹(φ) ω and θ̇ at τ = Δ, as the jumps (measured 8.0)
}

// --- edge cases ----------------------------------------------------------------------------

TEST(RotationSpline, TwoKeysTurnAtConstantRate) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e_w{"two keys: ω_b − φ/Δ (eps·S)"}, e_q{"two keys: attitude − slerp (eps)"};
  for (int c = 0; c < 2000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 2, 3.0);
    const Built<double> b(k);
    const Vector3<double> phi = b.knots[0].phi;
    const double dt = k.times[1] - k.times[0];
    const double t = k.times[0] + dt * (c % 17) / 16.0;
    const auto [S, A] = scales(b.spline());
    e_w.add(max_abs((b.spline().angular_velocity_body(t) - phi / dt)) / (S * kEpsD));
    e_w.add(max_abs(b.spline().angular_acceleration_body(t)) / (A * kEpsD));
    e_q.add(test::sign_free_diff(b.spline().attitude(t), slerp(b.knots[0].attitude, b.knots[1].attitude,
                                                                (t - k.times[0]) / dt)) / kEpsD);
  }
  e_w.print();
  e_q.print();
  EXPECT_LE(e_w.value, 24.0L);  // θ̇ and θ̈ from the cubic's terms, as the jumps (measured 11.8)
  EXPECT_LE(e_q.value, 8.0L);   // measured 3.5
}

TEST(RotationSpline, ZeroRotationsAndAntipodalKeysStandStill) {
  const Quaternion<double> q = Quaternion<double>(0.5, -0.5, 0.5, 0.5);
  const Keyframes<double> k{{0.0, 0.3, 1.0, 2.5}, {q, -q, q, -q}};
  const Built<double> b(k);
  ASSERT_EQ(b.fit.status, RotationSplineStatus::ok);
  for (const double t : {0.0, 0.1, 0.3, 0.77, 2.5, 3.0, -1.0}) {
    EXPECT_EQ(b.spline().attitude(t), q) << t;
    EXPECT_EQ(b.spline().angular_velocity_body(t), Vector3<double>::Zero()) << t;
    EXPECT_EQ(b.spline().angular_acceleration_body(t), Vector3<double>::Zero()) << t;
  }
}

TEST(RotationSpline, NearHalfTurnSegments) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const LD pi = test::kPiLD;
  MaxErrorInEps j_w{"near-π segments: jump of ω_b (eps·S)"}, j_a{"near-π segments: jump of ω̇_b (eps·A)"};
  int not_converged = 0, cases = 0;
  for (const LD gap : {1e-1L, 1e-3L, 1e-6L}) {
    for (int c = 0; c < 200; ++c) {
      // Keys: random, then one segment of π − gap about a random axis, then random again.
      Keyframes<double> k = test::random_keyframes<double>(rng, 5, 1.0);
      const Quaternion<LD> q2 = k.keys[2].cast<LD>() *
                                from_rotation_vector(V3L(test::random_unit_vector<LD>(rng) * (pi - gap)));
      const Quaternion<LD> rel = k.keys[2].cast<LD>().conjugate() * k.keys[3].cast<LD>();
      k.keys[3] = q2.cast<double>();
      k.keys[4] = (q2 * rel).normalized().cast<double>();
      const Built<double> b(k);
      ++cases;
      ASSERT_TRUE(b.fit.usable());
      EXPECT_NE(b.fit.status, RotationSplineStatus::near_half_turn);  // 1e-6 > 2√ε
      if (b.fit.status == RotationSplineStatus::not_converged) {
        ++not_converged;
        continue;
      }
      const auto [S, A] = scales(b.spline());
      for (std::size_t i = 1; i + 1 < k.times.size(); ++i) {
        const auto [w, a] = left_limit(b.spline(), i);
        j_w.add(max_abs((w - b.spline().angular_velocity_body(k.times[i]))) / (S * kEpsD));
        j_a.add(max_abs((a - b.spline().angular_acceleration_body(k.times[i]))) / (A * kEpsD));
      }
      EXPECT_EQ(b.spline().attitude(k.times[3]), b.knots[3].attitude);
    }
  }
  j_w.print();
  j_a.print();
  std::printf("[ near π    ] not converged: %d of %d\n", not_converged, cases);
  EXPECT_LE(j_w.value, 24.0L);  // as RateAndAccelerationContinuousAtKnots
  EXPECT_LE(j_a.value, 16.0L);
  EXPECT_EQ(not_converged, 0);
}

TEST(RotationSpline, ExactHalfTurnIsReportedAndUsable) {
  const Quaternion<double> q0 = Quaternion<double>::identity();
  const Quaternion<double> q1(0.0, 0.0, 0.0, 1.0);  // π about z
  const Keyframes<double> k{{0.0, 1.0, 2.0}, {q0, q1, q1}};
  const Built<double> b(k);
  EXPECT_EQ(b.fit.status, RotationSplineStatus::near_half_turn);
  ASSERT_TRUE(b.fit.usable());
  EXPECT_EQ(b.spline().attitude(1.0), q1);
  EXPECT_TRUE(is_finite(b.spline().attitude(0.5)));
  EXPECT_TRUE(detail::all_finite(b.spline().angular_acceleration_body(0.5)));
}

// --- bad input -------------------------------------------------------------------------------

TEST(RotationSpline, BadInputStatuses) {
  using S = RotationSplineStatus;
  const Quaternion<double> a = Quaternion<double>::identity(), c(0.8, 0.6, 0.0, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::array<RotationSplineKnot<double>, 4> st;
  const auto fit = [&](std::vector<double> t, std::vector<Quaternion<double>> q, std::size_t storage = 4) {
    return make_rotation_spline(t.data(), q.data(), t.size(), st.data(), storage).status;
  };
  EXPECT_EQ(fit({0.0}, {a}), S::too_few_keyframes);
  EXPECT_EQ(fit({}, {}), S::too_few_keyframes);
  EXPECT_EQ(fit({0.0, 1.0, 2.0}, {a, c, a}, 2), S::storage_too_small);
  EXPECT_EQ(fit({0.0, nan, 2.0}, {a, c, a}), S::non_finite);
  EXPECT_EQ(fit({0.0, 1.0, inf}, {a, c, a}), S::non_finite);
  EXPECT_EQ(fit({0.0, 1.0, 2.0}, {a, Quaternion<double>(nan, 0, 0, 0), a}), S::non_finite);
  EXPECT_EQ(fit({0.0, 1.0, 2.0}, {a, Quaternion<double>(0, 0, 0, 0), a}), S::zero_quaternion);
  EXPECT_EQ(fit({0.0, 1.0, 1.0}, {a, c, a}), S::non_increasing_times);
  EXPECT_EQ(fit({0.0, 2.0, 1.0}, {a, c, a}), S::non_increasing_times);
  EXPECT_EQ(fit({0.0, 1.0, 2.0}, {a, c * 3.0, a}), S::ok);  // any non-zero scale
  {
    std::vector<RotationSplineKnot<double>> v(3);
    EXPECT_EQ(make_rotation_spline(std::vector<double>{0.0, 1.0}, std::vector<Quaternion<double>>{a, c, a}, v).status,
              S::size_mismatch);
    const Vector3<double> w(nan, 0, 0);
    EXPECT_EQ(make_rotation_spline(std::vector<double>{0.0, 1.0}, std::vector<Quaternion<double>>{a, c}, v,
                                   RotationSplineEnds::given_rates, w)
                  .status,
              S::non_finite);
  }
  // A failed construction is an empty spline: NaN everywhere.
  std::vector<double> t{0.0, 0.0};
  std::vector<Quaternion<double>> q{a, c};
  const auto bad = make_rotation_spline(t.data(), q.data(), 2, st.data(), 4);
  EXPECT_FALSE(bad.usable());
  EXPECT_TRUE(std::isnan(bad.spline.attitude(0.0).w()));
  EXPECT_TRUE(std::isnan(bad.spline.angular_velocity_nav(0.0).x()));
  EXPECT_TRUE(std::isnan(bad.spline.evaluate(0.0).alpha_b.z()));
  EXPECT_TRUE(std::isnan(bad.spline.start_time()));
}

TEST(RotationSpline, OutsideTheRangeClampsAndNaNTimeGivesNaN) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const auto k = test::random_keyframes<double>(rng, 5, 1.5);
  const Built<double> b(k);
  const auto& s = b.spline();
  EXPECT_EQ(s.attitude(-10.0), s.attitude(k.times.front()));
  EXPECT_EQ(s.attitude(1e9), b.knots.back().attitude);
  EXPECT_EQ(s.angular_velocity_body(-10.0), s.angular_velocity_body(k.times.front()));
  EXPECT_EQ(s.angular_acceleration_body(1e9), s.angular_acceleration_body(k.times.back()));
  EXPECT_EQ(s.angular_velocity_nav(std::numeric_limits<double>::infinity()), s.angular_velocity_nav(k.times.back()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(s.attitude(nan).w()));
  EXPECT_TRUE(std::isnan(s.angular_velocity_body(nan).x()));
  EXPECT_TRUE(std::isnan(s.angular_acceleration_body(nan).y()));
  EXPECT_TRUE(std::isnan(s.angular_velocity_nav(nan).z()));
}

// --- no allocation, float -----------------------------------------------------------------------

TEST(RotationSpline, NeitherConstructionNorEvaluationAllocates) {
  const std::array<double, 4> t{0.0, 0.4, 1.5, 2.0};
  const std::array<Quaternion<double>, 4> q{Quaternion<double>::identity(), Quaternion<double>(0.9, 0.1, 0.3, 0.3),
                                            Quaternion<double>(0.5, 0.5, 0.5, 0.5), Quaternion<double>(0.0, 1.0, 0.0, 0.0)};
  std::array<RotationSplineKnot<double>, 4> st;
  RotationSplineFit<double> fit{};
  EXPECT_EQ(test::allocations_in([&] { fit = make_rotation_spline(t.data(), q.data(), 4, st.data(), st.size()); }), 0);
  ASSERT_TRUE(fit.usable());
  double sink = 0;
  EXPECT_EQ(test::allocations_in([&] {
              for (int i = 0; i < 100; ++i) {
                const RotationSplineState<double> s = fit.spline.evaluate(0.021 * i);
                sink += s.attitude.w() + s.omega_b.x() + s.alpha_b.y() + fit.spline.angular_velocity_nav(0.02 * i).z();
              }
            }),
            0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(RotationSpline, FloatIsContinuousToItsOwnRounding) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const LD eps_f = static_cast<LD>(std::numeric_limits<float>::epsilon());
  MaxErrorInEps j_w{"float: jump of ω_b (float eps·S)"}, j_a{"float: jump of ω̇_b (float eps·A)"};
  for (int c = 0; c < 500; ++c) {
    const auto k = test::random_keyframes<float>(rng, 6, 2.0);
    const Built<float> b(k);
    ASSERT_EQ(b.fit.status, RotationSplineStatus::ok);
    const auto [S, A] = scales(b.spline());
    for (std::size_t i = 1; i + 1 < k.times.size(); ++i) {
      const auto [w, a] = left_limit(b.spline(), i);
      j_w.add(static_cast<LD>(max_abs((w - b.spline().angular_velocity_body(k.times[i])))) / (S * eps_f));
      j_a.add(static_cast<LD>(max_abs((a - b.spline().angular_acceleration_body(k.times[i])))) /
              (A * eps_f));
      EXPECT_EQ(b.spline().attitude(k.times[i]), b.knots[i].attitude);
    }
  }
  j_w.print();
  j_a.print();
  EXPECT_LE(j_w.value, 24.0L);  // as the double jumps: θ̇'s terms (measured 6.4, 8.2)
  EXPECT_LE(j_a.value, 16.0L);  // 8.6, 7.3
}

}  // namespace
}  // namespace hamilton
