// RotationBSpline (hamilton/rotation_bspline.hpp): the cumulative basis, the attitude, ω_b, ω_n and
// ω̇_b against long-double central differences of the attitude, C² continuity across knots, the
// time range and extrapolation, sign handling, general orders and bad input.
//
// Inputs: random walks on SO(3) (bspline_support.hpp) with Δt = 0.05 s and neighbour angles in
// [0.02, 0.6] rad (|ω| up to ≈ 10 rad/s), rounded to T; the reference is the long-double spline of
// the same rounded control points, differentiated by 6th-order central differences with step
// h = Δt/512 (first differences; Δt/128 for second differences) on the one-segment view of the
// segment that owns t (one analytic branch, also at knots).
// Error scales (what rounding in T is proportional to): Log of a product of unit quaternions is off
// by ≈ 2ε rad absolute, and ω_b = Σ A-rotated λ̇_j d_j /Δt with Σ|λ̇_j| ≤ 7/4, so
//   ω:  S₁ = |ω| + 1/Δt,      ω̇:  S₂ = |ω̇| + |ω|/Δt + 1/Δt²,
// and the tolerances are k·ε_T·S plus the reference's own error bound (bspline_support.hpp:
// rounding of the stencils plus twice the Richardson estimate of the truncation). Second differences
// of the attitude are poorly conditioned (≈ 200 ε_double·S₂ at best), so ω̇ is also checked against
// first differences of the long-double ω (itself checked against the attitude). The "[ max err ]"
// lines print the error in units of ε_T·S, "[ ref err ]" the references' bounds.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "bspline_support.hpp"
#include "error_in_eps.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/rotation_bspline.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::ld_eps;
using test::MaxErrorInEps;
using LVec = Eigen::Matrix<long double, 3, 1>;

constexpr long double kDt = 0.05L;
constexpr long double kT0 = 0.25L;
constexpr long double kStepRate = kDt / 512.0L;          // first differences: best near Δt/512
constexpr long double kStepAcceleration = kDt / 128.0L;  // second differences: best near Δt/128
constexpr std::size_t kPoints = 12;
constexpr int kSplines = 40;          // random splines per test
constexpr int kTimesPerSpline = 200;  // random times per spline


template <class T>
class RotationBSplineTest : public ::testing::Test {};
TYPED_TEST_SUITE(RotationBSplineTest, test::ScalarTypes, test::ScalarNames);

TEST(RotationBSplineBasis, CumulativeMatrixOfOrderFour) {
  // Sommer et al. 2020, eq. 8 (k = 4): M̃ = 1/6 [6 0 0 0; 5 3 −3 1; 1 3 3 −2; 0 0 0 1].
  constexpr detail::CumulativeBasis<4> b = detail::make_cumulative_basis<4>();
  const long long expected[4][4] = {{6, 0, 0, 0}, {5, 3, -3, 1}, {1, 3, 3, -2}, {0, 0, 0, 1}};
  EXPECT_EQ(b.denominator, 6);
  for (int j = 0; j < 4; ++j)
    for (int n = 0; n < 4; ++n) EXPECT_EQ(b.numerator[j][n], expected[j][n]) << j << " " << n;
}

template <int K>
void expect_basis_continuity() {
  // The end of a segment is the start of the next: λ_j(1) = λ_{j−1}(0) (λ₀ ≡ 1), and so for the
  // derivatives up to K − 2 (C^{K−2}); exact in double (small integers over (K−1)!).
  const auto b0 = detail::cumulative_basis_values<double, K>(0.0);
  const auto b1 = detail::cumulative_basis_values<double, K>(1.0);
  for (int j = 1; j < K; ++j) {
    const auto i = static_cast<std::size_t>(j - 1);
    const double prev0 = j == 1 ? 1.0 : b0.value[i - 1];
    const double prev1 = j == 1 ? 0.0 : b0.first[i - 1];
    const double prev2 = j == 1 ? 0.0 : b0.second[i - 1];
    EXPECT_NEAR(b1.value[i], prev0, 4e-16) << "order " << K << " j " << j;
    if (K >= 3) {
      EXPECT_NEAR(b1.first[i], prev1, 1e-15) << "order " << K << " j " << j;
    }
    if (K >= 4) {
      EXPECT_NEAR(b1.second[i], prev2, 1e-14) << "order " << K << " j " << j;
    }
  }
  EXPECT_EQ(b0.value[K - 2], 0.0) << "the last control point enters with λ = 0 at u = 0";
}

TEST(RotationBSplineBasis, SegmentsJoinForOrdersTwoToSix) {
  expect_basis_continuity<2>();
  expect_basis_continuity<3>();
  expect_basis_continuity<4>();
  expect_basis_continuity<5>();
  expect_basis_continuity<6>();
}

TYPED_TEST(RotationBSplineTest, IdentityControlPointsGiveTheIdentityExactly) {
  using T = TypeParam;
  const std::vector<Quaternion<T>> cp(6, Quaternion<T>::identity());
  const RotationBSpline<T> s(cp, T(0), T(0.1));
  for (const T t : {T(0), T(0.05), T(0.1), T(0.25), T(0.3), T(-0.1), T(0.5)}) {
    const RotationBSplineSample<T> r = s.evaluate(t);
    EXPECT_EQ(r.attitude.coeffs(), Quaternion<T>::identity().coeffs()) << t;
    EXPECT_EQ(r.angular_velocity_body, Vector3<T>::Zero()) << t;
    EXPECT_EQ(r.angular_acceleration_body, Vector3<T>::Zero()) << t;
    const auto j = s.jacobians(t);
    // All control points equal: d = 0, A_j = 1, so ∂q/∂δ_{s+m} = B_m(u) I (the B-spline basis
    // functions, λ_m − λ_{m+1}), which sum to I, and the ω Jacobians telescope to 0.
    Matrix3<T> sum = Matrix3<T>::Zero(), wsum = Matrix3<T>::Zero();
    for (int m = 0; m < 4; ++m) {
      sum += j.attitude_jacobians[static_cast<std::size_t>(m)];
      wsum += j.angular_velocity_body_jacobians[static_cast<std::size_t>(m)];
    }
    EXPECT_LE((sum - Matrix3<T>::Identity()).cwiseAbs().maxCoeff(), test::tol<T>(2)) << t;
    EXPECT_LE(wsum.cwiseAbs().maxCoeff(), test::tol<T>(2) / T(0.1)) << t;
  }
}

// Compares one spline in T against the long-double references at time t (the T-rounded t, so that
// the time's own rounding is not counted), adding the errors in units of ε_T·S.
template <class T>
struct DerivativeErrors {
  MaxErrorInEps omega{"omega_body vs differences of the attitude (eps*S1)"};
  MaxErrorInEps omega_nav{"omega_nav vs differences of the attitude (eps*S1)"};
  MaxErrorInEps omega_dot{"omega_dot_body vs second differences of the attitude (eps*S2)"};
  MaxErrorInEps omega_dot_rate{"omega_dot_body vs differences of long-double omega (eps*S2)"};
  MaxErrorInEps attitude{"attitude vs long double (eps)"};
  MaxErrorInEps unit{"| |q| - 1 | (eps)"};
  long double worst_ref[3] = {0, 0, 0};  // the references' error bounds, in ε_T·S

  void add(const RotationBSpline<T>& s, const RotationBSpline<long double>& ref, long double t_in) {
    const T t = static_cast<T>(t_in);
    const long double tt = static_cast<long double>(t);
    const RotationBSpline<long double> one = test::segment_view(ref, ref.segment(tt).first_control_point);
    const test::AttitudeDerivatives d1 = test::attitude_derivatives(one, tt, kStepRate);
    const test::AttitudeDerivatives d2 = test::attitude_derivatives(one, tt, kStepAcceleration);
    const test::RateDerivative d3 = test::rate_derivative(one, tt, kStepRate);
    const RotationBSplineSample<T> r = s.evaluate(t);
    const Vector3<T> wn = s.angular_velocity_nav(t);
    const long double eps = ld_eps<T>();
    const long double s1 = d1.omega_body.norm() + 1.0L / kDt;
    const long double s2 = d3.omega_dot_body.norm() + d1.omega_body.norm() / kDt + 1.0L / (kDt * kDt);
    const long double e_w = (r.angular_velocity_body.template cast<long double>() - d1.omega_body).norm();
    const long double e_wn = (wn.template cast<long double>() - d1.omega_nav).norm();
    const long double e_a = (r.angular_acceleration_body.template cast<long double>() - d2.omega_dot_body).norm();
    const long double e_a3 = (r.angular_acceleration_body.template cast<long double>() - d3.omega_dot_body).norm();
    const long double e_q = test::max_diff_ld(r.attitude.template cast<long double>(), ref.attitude(tt));
    omega.add(e_w / (eps * s1));
    omega_nav.add(e_wn / (eps * s1));
    omega_dot.add(e_a / (eps * s2));
    omega_dot_rate.add(e_a3 / (eps * s2));
    attitude.add(e_q / eps);
    unit.add(std::fabs(r.attitude.template cast<long double>().norm() - 1.0L) / eps);
    worst_ref[0] = std::max(worst_ref[0], d1.omega_error / (eps * s1));
    worst_ref[1] = std::max(worst_ref[1], d2.omega_dot_error / (eps * s2));
    worst_ref[2] = std::max(worst_ref[2], d3.error / (eps * s2));
    // k = 16 for ω (Log: 2ε, Exp and the rotations A_jᵀ: 2ε each, three levels, summed over
    // k − 1 = 3 terms) and 48 for ω̇ (the same terms and the cross products ω × λ̇d, whose two
    // factors carry the ω error); plus each reference's own error bound.
    EXPECT_LE(e_w, 16.0L * eps * s1 + d1.omega_error) << "t = " << static_cast<double>(tt);
    EXPECT_LE(e_wn, 16.0L * eps * s1 + d1.omega_error) << "t = " << static_cast<double>(tt);
    EXPECT_LE(e_a, 48.0L * eps * s2 + d2.omega_dot_error) << "t = " << static_cast<double>(tt);
    EXPECT_LE(e_a3, 48.0L * eps * s2 + d3.error) << "t = " << static_cast<double>(tt);
    // The attitude: Log 2ε, Exp and the three products 2ε each.
    EXPECT_LE(e_q, 16.0L * eps) << "t = " << static_cast<double>(tt);
  }
  void print() const {
    omega.print();
    omega_nav.print();
    omega_dot.print();
    omega_dot_rate.print();
    attitude.print();
    unit.print();
    std::printf("[ ref err ] bounds of the references, largest, in eps_T*S: omega %.3g, omega_dot (attitude) %.3g, "
                "omega_dot (rate) %.3g\n",
                static_cast<double>(worst_ref[0]), static_cast<double>(worst_ref[1]), static_cast<double>(worst_ref[2]));
  }
};

TYPED_TEST(RotationBSplineTest, DerivativesMatchCentralDifferencesAtRandomTimesKnotsAndEnds) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  DerivativeErrors<T> errors;
  for (int n = 0; n < kSplines; ++n) {
    const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, kPoints, 0.02L, 0.6L);
    const std::vector<Quaternion<long double>> cp_ld = test::to_long_double(cp);
    const RotationBSpline<T> s(cp, static_cast<T>(kT0), static_cast<T>(kDt));
    const RotationBSpline<long double> ref(cp_ld, kT0, kDt);
    std::uniform_real_distribution<long double> when(ref.t_begin(), ref.t_end());
    for (int i = 0; i < kTimesPerSpline; ++i) errors.add(s, ref, when(rng));
    for (std::size_t k = 0; k <= ref.segment_count(); ++k) {  // every knot, the two ends included
      errors.add(s, ref, kT0 + static_cast<long double>(k) * kDt);
    }
  }
  errors.print();
  EXPECT_LE(errors.unit.value, 4.0L);
}

TYPED_TEST(RotationBSplineTest, NeighboursNearAHalfTurn) {
  // Neighbours π − 1e-3 to π − 0.1 apart: d_j next to π, where Log is still well conditioned
  // (the direction is decided by w = cos(|d|/2) ≥ 5e-4 ≫ ε). The spline is as accurate as elsewhere.
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  DerivativeErrors<T> errors;
  for (int n = 0; n < kSplines; ++n) {
    const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, kPoints, test::kPiLD - 0.1L, test::kPiLD - 1e-3L);
    const std::vector<Quaternion<long double>> cp_ld = test::to_long_double(cp);
    const RotationBSpline<T> s(cp, static_cast<T>(kT0), static_cast<T>(kDt));
    const RotationBSpline<long double> ref(cp_ld, kT0, kDt);
    EXPECT_EQ(s.status(), RotationBSplineStatus::ok);
    std::uniform_real_distribution<long double> when(ref.t_begin(), ref.t_end());
    for (int i = 0; i < kTimesPerSpline / 4; ++i) errors.add(s, ref, when(rng));
  }
  errors.print();
}

TYPED_TEST(RotationBSplineTest, TwiceContinuousAcrossKnots) {
  // At knot t_k the end (u = 1) of segment k − 1 and the start (u = 0) of segment k: the same
  // rotation, rate and acceleration. Differences in units of ε_T (attitude, after matching the
  // sign), ε_T·S₁ and ε_T·S₂; the two sides are separate computations, each within the
  // tolerances of the derivative test, so the bound is their sum.
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxErrorInEps jump_q{"attitude jump at knots (eps)"}, jump_w{"omega_body jump at knots (eps*S1)"},
      jump_a{"angular_acceleration_body jump at knots (eps*S2)"};
  for (int n = 0; n < kSplines; ++n) {
    const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, kPoints, 0.02L, 0.6L);
    const RotationBSpline<T> s(cp, static_cast<T>(kT0), static_cast<T>(kDt));
    for (std::size_t k = 1; k < s.segment_count(); ++k) {
      const RotationBSpline<T> left = test::segment_view(s, k - 1), right = test::segment_view(s, k);
      const T tk = right.t_begin();
      const RotationBSplineSample<T> a = left.evaluate(tk), b = right.evaluate(tk);
      EXPECT_EQ(right.segment(tk).u, T(0));
      Quaternion<T> qa = a.attitude;
      if (qa.dot(b.attitude) < T(0)) qa = -qa;
      const long double w = b.angular_velocity_body.template cast<long double>().norm();
      const long double s1 = w + 1.0L / kDt;
      const long double s2 = b.angular_acceleration_body.template cast<long double>().norm() + w / kDt + 1.0L / (kDt * kDt);
      const long double eps = ld_eps<T>();
      jump_q.add(test::max_diff_ld(qa, b.attitude) / eps);
      jump_w.add((a.angular_velocity_body - b.angular_velocity_body).template cast<long double>().norm() / (eps * s1));
      jump_a.add((a.angular_acceleration_body - b.angular_acceleration_body).template cast<long double>().norm() /
                 (eps * s2));
    }
  }
  jump_q.print();
  jump_w.print();
  jump_a.print();
  EXPECT_LE(jump_q.value, 32.0L);
  EXPECT_LE(jump_w.value, 32.0L);
  EXPECT_LE(jump_a.value, 96.0L);
}

TYPED_TEST(RotationBSplineTest, TimeRangeSegmentsAndExtrapolation) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 7, 0.1L, 0.4L);
  const RotationBSpline<T> s(cp, T(1), T(0.5));
  EXPECT_TRUE(s.valid());
  EXPECT_EQ(s.segment_count(), 4u);
  EXPECT_EQ(s.t_begin(), T(1));
  EXPECT_EQ(s.t_end(), T(3));
  EXPECT_EQ(s.segment(T(1)).first_control_point, 0u);
  EXPECT_EQ(s.segment(T(1.5)).first_control_point, 1u);
  EXPECT_EQ(s.segment(T(2.75)).first_control_point, 3u);
  EXPECT_EQ(s.segment(T(2.75)).u, T(0.5));
  EXPECT_EQ(s.segment(T(3)).first_control_point, 3u) << "t_end belongs to the last segment";
  EXPECT_EQ(s.segment(T(3)).u, T(1));
  // Outside: the end segments' formulas, extrapolated (u < 0 and u > 1), not clamped.
  EXPECT_EQ(s.segment(T(0)).first_control_point, 0u);
  EXPECT_EQ(s.segment(T(0)).u, T(-2));
  EXPECT_EQ(s.segment(T(4)).first_control_point, 3u);
  EXPECT_EQ(s.segment(T(4)).u, T(3));
  EXPECT_EQ(s.segment(T(1e30)).first_control_point, 3u);
  EXPECT_NE(s.attitude(T(0.9)).coeffs(), s.attitude(T(1)).coeffs()) << "not clamped";
  const RotationBSpline<T> first = test::segment_view(s, 0), last = test::segment_view(s, 3);
  EXPECT_EQ(s.evaluate(T(0.9)).angular_velocity_body, first.evaluate(T(0.9)).angular_velocity_body);
  EXPECT_EQ(s.evaluate(T(3.2)).angular_acceleration_body, last.evaluate(T(3.2)).angular_acceleration_body);
  // Unit attitude while extrapolating (a product of unit factors).
  EXPECT_LE(std::fabs(static_cast<long double>(s.attitude(T(4)).norm()) - 1.0L), 8.0L * ld_eps<T>());
  // At the knots of the control points: u = 0 gives q_s ⊗ Exp(λ₁(0) d₁) ⊗ Exp(λ₂(0) d₂), and
  // for order 2 the control points themselves.
  const RotationBSpline<T, 2> polyline(cp, T(1), T(0.5));
  for (std::size_t k = 0; k + 1 < cp.size(); ++k)
    EXPECT_EQ(polyline.attitude(T(1) + T(0.5) * static_cast<T>(k)).coeffs(), cp[k].coeffs()) << k;
}

TYPED_TEST(RotationBSplineTest, SignsOfControlPointsDoNotChangeTheRotation) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 9, 0.1L, 0.8L);
  std::vector<Quaternion<T>> flipped = cp;
  for (std::size_t i = 1; i < flipped.size(); i += 2) flipped[i] = -flipped[i];
  const RotationBSpline<T> s(cp, T(0), T(0.1)), f(flipped, T(0), T(0.1));
  std::uniform_real_distribution<double> when(0.0, 0.6);
  MaxErrorInEps err{"sign-flipped control points: attitude difference up to sign (eps)"};
  for (int i = 0; i < 1000; ++i) {
    const T t = static_cast<T>(when(rng));
    const RotationBSplineSample<T> a = s.evaluate(t), b = f.evaluate(t);
    Quaternion<T> qb = b.attitude;
    if (qb.dot(a.attitude) < T(0)) qb = -qb;
    err.add(test::max_diff_ld(a.attitude, qb) / ld_eps<T>());
    // The d_j are the same vectors up to the rounding of −q (exact) in the products: equal.
    EXPECT_EQ(a.angular_velocity_body, b.angular_velocity_body);
    EXPECT_EQ(a.angular_acceleration_body, b.angular_acceleration_body);
  }
  err.print();
  EXPECT_EQ(err.value, 0.0L) << "negation is exact, and so is every product with it";
  align_control_point_signs(flipped.data(), flipped.size());
  for (std::size_t i = 0; i < cp.size(); ++i) EXPECT_EQ(flipped[i].coeffs(), cp[i].coeffs()) << i;
}

TEST(RotationBSplineOrders, DerivativesMatchCentralDifferencesForOrdersTwoToSix) {
  // Long-double splines of orders 2 to 6 against the references; the error over the bound (k = 16
  // and 48 in ε_ld, as for order 4, plus the reference's own error) is printed.
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const auto check = [&](auto order_tag) {
    constexpr int K = decltype(order_tag)::value;
    const std::vector<Quaternion<long double>> cp = test::random_control_points<long double>(rng, 10, 0.05L, 0.5L);
    const RotationBSpline<long double, K> s(cp, 0.0L, kDt);
    std::uniform_real_distribution<long double> when(s.t_begin(), s.t_end());
    long double worst_w = 0, worst_a = 0;
    const long double eps = ld_eps<long double>();
    for (int i = 0; i < 300; ++i) {
      const long double t = when(rng);
      const std::size_t seg = s.segment(t).first_control_point;
      const RotationBSpline<long double, K> one = test::segment_view(s, seg);
      const test::AttitudeDerivatives d = test::attitude_derivatives(one, t, kStepRate);
      const test::RateDerivative a = test::rate_derivative(one, t, kStepRate);
      const RotationBSplineSample<long double> r = s.evaluate(t);
      const long double s1 = d.omega_body.norm() + 1.0L / kDt;
      const long double s2 = a.omega_dot_body.norm() + d.omega_body.norm() / kDt + 1.0L / (kDt * kDt);
      worst_w = std::max(worst_w, (r.angular_velocity_body - d.omega_body).norm() / (16.0L * eps * s1 + d.omega_error));
      worst_a = std::max(worst_a, (r.angular_acceleration_body - a.omega_dot_body).norm() / (48.0L * eps * s2 + a.error));
    }
    std::printf("[ max err ] order %d: omega %.3f, omega_dot %.3f of the bound\n", K, static_cast<double>(worst_w),
                static_cast<double>(worst_a));
    EXPECT_LE(worst_w, 1.0L) << "order " << K;
    EXPECT_LE(worst_a, 1.0L) << "order " << K;
  };
  check(std::integral_constant<int, 2>{});
  check(std::integral_constant<int, 3>{});
  check(std::integral_constant<int, 4>{});
  check(std::integral_constant<int, 5>{});
  check(std::integral_constant<int, 6>{});
}

TYPED_TEST(RotationBSplineTest, BadInput) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 8, 0.1L, 0.5L);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const auto all_nan = [](const RotationBSplineSample<T>& r) {
    return std::isnan(r.attitude.w()) && std::isnan(r.attitude.x()) && r.angular_velocity_body.hasNaN() &&
           r.angular_acceleration_body.hasNaN();
  };
  {
    const RotationBSpline<T> s(cp.data(), 3, T(0), T(0.1));
    EXPECT_FALSE(s.valid());
    EXPECT_EQ(s.status(), RotationBSplineStatus::too_few_control_points);
    EXPECT_EQ(s.segment_count(), 0u);
    EXPECT_TRUE(all_nan(s.evaluate(T(0))));
    EXPECT_TRUE(s.jacobians(T(0)).attitude_jacobians[0].hasNaN());
    EXPECT_TRUE(all_nan(RotationBSpline<T>().evaluate(T(0)))) << "default-constructed";
  }
  for (const T dt : {T(0), T(-0.1), nan, inf}) {
    const RotationBSpline<T> s(cp, T(0), dt);
    EXPECT_FALSE(s.valid()) << dt;
    EXPECT_EQ(s.status(), RotationBSplineStatus::bad_knot_spacing) << dt;
    EXPECT_TRUE(all_nan(s.evaluate(T(0.1)))) << dt;
  }
  {
    const RotationBSpline<T> s(cp, nan, T(0.1));
    EXPECT_EQ(s.status(), RotationBSplineStatus::bad_start_time);
    EXPECT_TRUE(all_nan(s.evaluate(T(0.1))));
  }
  {
    const RotationBSpline<T> s(cp, T(0), T(0.1));
    EXPECT_EQ(s.status(), RotationBSplineStatus::ok);
    EXPECT_TRUE(all_nan(s.evaluate(nan))) << "NaN t";
    EXPECT_EQ(s.segment(nan).first_control_point, 0u);
  }
  {
    // A NaN control point: only the Order segments that use it are NaN.
    std::vector<Quaternion<T>> bad = cp;
    bad[7] = Quaternion<T>(nan, T(0), T(0), T(0));
    const RotationBSpline<T> s(bad, T(0), T(0.1));
    EXPECT_EQ(s.status(), RotationBSplineStatus::non_finite_control_point);
    EXPECT_FALSE(s.evaluate(T(0.05)).attitude.coeffs().hasNaN()) << "segment 0 does not use q_7";
    EXPECT_FALSE(s.evaluate(T(0.35)).angular_velocity_body.hasNaN()) << "segment 3 does not use q_7";
    EXPECT_TRUE(all_nan(s.evaluate(T(0.45)))) << "segment 4 uses q_4 … q_7";
  }
  {
    std::vector<Quaternion<T>> bad = cp;
    bad[2] = bad[2] * T(1.01);
    EXPECT_EQ(RotationBSpline<T>(bad, T(0), T(0.1)).status(), RotationBSplineStatus::non_unit_control_point);
  }
  {
    // Exactly a half turn apart: q_3 = q_2 ⊗ i. Flagged; the spline takes d = π along i (the
    // vector part of q_2* ⊗ q_3 as given), so the value is finite and deterministic.
    std::vector<Quaternion<T>> half = cp;
    half[3] = half[2] * Quaternion<T>::i();
    const RotationBSpline<T> s(half, T(0), T(0.1));
    EXPECT_EQ(s.status(), RotationBSplineStatus::half_turn_neighbours);
    EXPECT_FALSE(s.evaluate(T(0.15)).attitude.coeffs().hasNaN());
  }
}

}  // namespace
}  // namespace hamilton
