// RotationBSpline (hamilton/rotation_bspline.hpp), the properties that need no differentiation:
// the cumulative basis, identity control points, the time range and extrapolation, sign handling,
// general orders 2–6 against central differences (long double) and bad input. The order-4
// derivatives against long-double references are in test_rotation_bspline.cpp (the same inputs
// and error scales, described there); this unit shares its constants.
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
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

constexpr long double kDt = 0.05L;
constexpr long double kStepRate = kDt / 512.0L;  // first differences: best near Δt/512

template <class T>
class RotationBSplineProperties : public ::testing::Test {};
TYPED_TEST_SUITE(RotationBSplineProperties, test::ScalarTypes, test::ScalarNames);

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

TYPED_TEST(RotationBSplineProperties, IdentityControlPointsGiveTheIdentityExactly) {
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

TYPED_TEST(RotationBSplineProperties, TimeRangeSegmentsAndExtrapolation) {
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

TYPED_TEST(RotationBSplineProperties, SignsOfControlPointsDoNotChangeTheRotation) {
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

TYPED_TEST(RotationBSplineProperties, BadInput) {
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
