// RotationBSpline (hamilton/rotation_bspline.hpp): the attitude, ω_b, ω_n and ω̇_b against
// long-double central differences of the attitude, also next to a half turn, and C² continuity
// across knots. The basis, range, signs, orders 2–6 and bad input: test_rotation_bspline_properties.cpp.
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

}  // namespace
}  // namespace hamilton
