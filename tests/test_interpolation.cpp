// slerp and nlerp (include/hamilton/interpolation.hpp).
//
// References: Eigen::Quaternion::slerp on the same inputs (it also takes the shortest path),
// the textbook slerp [sin((1−t)θ) a + sin(tθ) c]/sin θ in long double with θ from atan2 of the
// chord lengths (for float and double), and the lecture-level identities: end points, unit
// norm, constant angular speed, slerp(a, b, t) = a ⊗ (a* ⊗ c)ᵗ.
// Worst errors are printed as "[ max err ]" lines (units of the tested type's ε).

// This file checks the documented results for non-unit and zero quaternions (rotate, slerp),
// which the debug-mode unit check (detail/unit_check.hpp) would stop: it is off here.
#define HAMILTON_NO_UNIT_CHECK
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/hamilton.hpp"
#include "hamilton/interpolation.hpp"
#include "error_in_eps.hpp"
#include "test_support.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using test::kRandomCases;
using test::make_rng;
using MaxError = test::MaxErrorInEps;
using test::ld_eps;
using test::max_diff_ld;
using test::max_abs_diff;
using test::seed_trace;
using test::scalar_name;
using test::tol;
using LD = long double;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

/// The end on a's side: b, or −b when a·b < 0.
template <class T>
Quaternion<T> near_end(const Quaternion<T>& a, const Quaternion<T>& b) {
  return a.dot(b) < T(0) ? Quaternion<T>(-b) : b;
}

/// Textbook slerp in long double, θ = 2 atan2(|c − a|, |c + a|) (accurate at every angle).
template <class T>
Quaternion<LD> ref_slerp(const Quaternion<T>& a_in, const Quaternion<T>& b_in, T t_in) {
  const Quaternion<LD> a = a_in.template cast<LD>();
  const Quaternion<LD> c = near_end(a, b_in.template cast<LD>());
  const LD t = static_cast<LD>(t_in);
  const LD theta = 2 * std::atan2((c - a).norm(), (c + a).norm());
  if (theta == 0) return a;
  return (a * std::sin((1 - t) * theta) + c * std::sin(t * theta)) / std::sin(theta);
}

/// Rotation angle between unit p and q, in [0, π], in long double.
template <class T>
LD rotation_angle_between(const Quaternion<T>& p, const Quaternion<T>& q) {
  const Quaternion<LD> d = p.template cast<LD>().conjugate() * q.template cast<LD>();
  return 2 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

template <class T>
LD norm_err_eps(const Quaternion<T>& q) {
  return std::fabs(q.template cast<LD>().norm() - 1) / ld_eps<T>();
}

/// b = a ⊗ exp(½ φ) with |φ| = angle about a random axis, computed in long double, rounded to T.
template <class T, class Rng>
Quaternion<T> rotated_by(const Quaternion<T>& a, LD angle, Rng& rng) {
  const V3<LD> n = test::random_unit_vector<LD>(rng);
  const Quaternion<LD> d(std::cos(angle / 2), std::sin(angle / 2) * n);
  return (a.template cast<LD>() * d).normalized().template cast<T>();
}

template <class T>
bool all_nan(const Quaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}

template <class T>
class InterpolationTest : public ::testing::Test {};
TYPED_TEST_SUITE(InterpolationTest, test::ScalarTypes, test::ScalarNames);

template <class T>
class InterpolationAccuracyTest : public ::testing::Test {};
using ReferencedTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(InterpolationAccuracyTest, ReferencedTypes, test::ScalarNames);

// --- slerp ---------------------------------------------------------------------------------------

TYPED_TEST(InterpolationTest, SlerpEndPointsNormAndSpeed) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  MaxError end1{std::string("slerp(a,b,1) - (+-b), ") + scalar_name<T>()};
  MaxError norm{std::string("slerp | |q| - 1 |, t in [0,1], ") + scalar_name<T>()};
  MaxError speed{std::string("slerp angle(a,q(t)) - t angle(a,b) (abs), ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> b = test::random_unit_quaternion<T>(rng);
    const T t = static_cast<T>(ut(rng));
    ASSERT_EQ(slerp(a, b, T(0)), a);  // cos 0 = 1, sin 0 = 0: exactly a
    const LD e1 = max_diff_ld(slerp(a, b, T(1)), near_end(a, b)) / ld_eps<T>();
    end1.add(e1);
    ASSERT_LE(e1, 3) << a << b;  // u = c − (a·c)a (~2ε), then cos θ·a + (sin θ/|u|)·u (~1ε)
    const Quaternion<T> q = slerp(a, b, t);
    const LD en = norm_err_eps(q);
    norm.add(en);
    // cos²(tθ)|a|² + sin²(tθ)|ê|² + 2 cos sin (a·ê): inputs ≤ ½ε off unit, |ê| and the
    // cross term (a·u ≈ 2ε, times sin(tθ)/|u| ≤ 1) about 1ε each.
    ASSERT_LE(en, 3) << a << b << " t=" << t;
    const LD es = std::fabs(rotation_angle_between(a, q) - static_cast<LD>(t) * rotation_angle_between(a, b)) / ld_eps<T>();
    speed.add(es);
    ASSERT_LE(es, 8) << a << b << " t=" << t;  // angles ≤ π, ~2ε each in q; the angle doubles it
  }
  end1.print();
  norm.print();
  speed.print();
}

TYPED_TEST(InterpolationTest, SlerpMatchesEigen) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  MaxError err{std::string("slerp vs Eigen::Quaternion::slerp, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> b = test::random_unit_quaternion<T>(rng);
    const T t = static_cast<T>(ut(rng));
    const Quaternion<T> eigen = from_eigen(to_eigen(a).slerp(t, to_eigen(b)));
    const LD e = max_diff_ld(slerp(a, b, t), eigen) / ld_eps<T>();
    err.add(e);
    // Eigen: acos(|a·b|), three sin, two divisions (~3ε); ours ~2ε.
    ASSERT_LE(e, 6) << a << b << " t=" << t;
  }
  err.print();
}

TYPED_TEST(InterpolationAccuracyTest, SlerpAgainstLongDouble) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  std::uniform_real_distribution<LD> log_angle(-9.0L, 0.5L);
  MaxError ours{std::string("slerp vs long double, ") + scalar_name<T>()};
  MaxError eigen{std::string("(Eigen slerp vs long double, same inputs), ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    // Half uniform pairs, half at rotation angles from 1e-9 to 3 rad (both slerp branches).
    Quaternion<T> b = (n % 2 == 0) ? test::random_unit_quaternion<T>(rng)
                                   : rotated_by(a, std::pow(10.0L, log_angle(rng)), rng);
    if (n % 4 == 3) b = -b;
    const T t = static_cast<T>(ut(rng));
    const Quaternion<LD> ref = ref_slerp(a, b, t);
    const LD e = max_diff_ld(slerp(a, b, t).template cast<LD>(), ref) / ld_eps<T>();
    ours.add(e);
    ASSERT_LE(e, 3) << a << b << " t=" << t;  // as the norm bound: ~1ε per term
    eigen.add(max_diff_ld(from_eigen(to_eigen(a).slerp(t, to_eigen(b))).template cast<LD>(), ref) / ld_eps<T>());
  }
  ours.print();
  eigen.print();
}

TYPED_TEST(InterpolationTest, SlerpNearlyEqualPairs) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  MaxError err{std::string("slerp pairs 1e-9 apart: vs long double / Eigen, ") + scalar_name<T>()};
  MaxError norm{std::string("slerp pairs 1e-9 apart: | |q| - 1 |, ") + scalar_name<T>()};
  for (int n = 0; n < 20000; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    Quaternion<T> b = rotated_by(a, 1e-9L, rng);  // for float: equal or one ulp apart
    if (n % 2 == 1) b = -b;                       // nearly antipodal: the flip makes them close
    const T t = static_cast<T>(ut(rng));
    const Quaternion<T> q = slerp(a, b, t);
    ASSERT_TRUE(is_finite(q)) << a << b;
    const LD en = norm_err_eps(q);
    norm.add(en);
    ASSERT_LE(en, 3) << a << b;  // as for uniform pairs
    // Reference: long double for float and double; Eigen (linear branch at this distance) for
    // long double. Both exact to ~1ε here: the weights are 1 − t and t to O(θ²) = O(1e-18).
    const LD e = std::is_same_v<T, LD>
                     ? static_cast<LD>(max_diff_ld(q, from_eigen(to_eigen(a).slerp(t, to_eigen(b))))) / ld_eps<T>()
                     : max_diff_ld(q.template cast<LD>(), ref_slerp(a, b, t)) / ld_eps<T>();
    err.add(e);
    ASSERT_LE(e, 3) << a << b << " t=" << t;
    ASSERT_LE(max_abs_diff(slerp(a, b, T(1)), near_end(a, b)), tol<T>(3)) << a << b;
  }
  err.print();
  norm.print();
}

TYPED_TEST(InterpolationTest, SlerpEqualAntipodalAndOrthogonal) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int n = 0; n < 10000; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    // u = c − (a·c)a = a(1 − |a|²) plus the rounding of (a·c)a (≤ 1.5ε): the output is
    // a + t·u, rounded once more (½ε). (Inputs rounded from long double are within ½ε of
    // unit; long double's own are normalised in long double, up to ~2ε off.)
    const T unit_err = std::fabs(T(1) - a.squared_norm());
    for (const T t : {T(0), T(0.25), T(0.5), T(1), T(-1), T(3)}) {
      const T bound = tol<T>(0.5) + std::fabs(t) * (unit_err + tol<T>(1.5));
      ASSERT_LE(max_abs_diff(slerp(a, a, t), a), bound) << a << " t=" << t;
      ASSERT_LE(max_abs_diff(slerp(a, Quaternion<T>(-a), t), a), bound) << a << " t=" << t;
    }
  }
  // Exactly equal to the identity: bit-exact.
  const Quaternion<T> one = Quaternion<T>::identity();
  EXPECT_EQ(slerp(one, one, T(0.3)), one);
  EXPECT_EQ(slerp(one, Quaternion<T>(-1, 0, 0, 0), T(0.3)), one);
  // a·b = 0 (rotations π apart): both paths equally short, b is used as given; no NaN.
  const T pi = detail::pi<T>();
  for (const T t : {T(0), T(0.25), T(0.5), T(0.75), T(1)}) {
    const Quaternion<T> q = slerp(one, Quaternion<T>::i(), t);
    EXPECT_LE(max_abs_diff(q, Quaternion<T>(std::cos(t * pi / T(2)), std::sin(t * pi / T(2)), 0, 0)), tol<T>(2)) << t;
  }
}

TYPED_TEST(InterpolationTest, SlerpIsConstantSpeedPowerAndExtrapolates) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(-1.0, 2.0);
  MaxError err{std::string("slerp vs a*pow(a^* c, t), t in [-1,2], ") + scalar_name<T>()};
  MaxError norm{std::string("slerp | |q| - 1 |, t in [-1,2], ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> b = test::random_unit_quaternion<T>(rng);
    const T t = static_cast<T>(ut(rng));
    const Quaternion<T> q = slerp(a, b, t);
    // The constant-speed form through the exponential: a ⊗ exp(t log(a* ⊗ c)).
    const Quaternion<T> p = a * pow(a.conjugate() * near_end(a, b), t);
    const LD e = max_diff_ld(q, p) / ld_eps<T>();
    err.add(e);
    ASSERT_LE(e, 16) << a << b << " t=" << t;  // pow: log + exp (~8ε·|t|) and two products
    const LD en = norm_err_eps(q);
    norm.add(en);
    ASSERT_LE(en, 4) << a << b << " t=" << t;  // sin(tθ)/|u| ≤ 2.3 for t ∈ [−1, 2], θ ≤ π/2
  }
  err.print();
  norm.print();
}

TYPED_TEST(InterpolationTest, SlerpContinuousAcrossSeriesLimit) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const LD limit = static_cast<LD>(detail::AtanRatioSeriesLimit<T>::value);
  const LD theta0 = std::atan(std::sqrt(limit));  // 4-D angle at the switch
  int series = 0, trig = 0;
  MaxError err{std::string("slerp across the series switch (vs Eigen / ld), ") + scalar_name<T>()};
  for (int n = 0; n < 20000; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    // rotation angle 2θ with θ within ±1e-6 relative of the switch
    const LD theta = theta0 * (1 + 2e-6L * (static_cast<LD>(n % 201) - 100) / 100);
    const Quaternion<T> b = rotated_by(a, 2 * theta, rng);
    // Which branch slerp takes, with its own arithmetic:
    const T d = a.dot(b);
    const Quaternion<T> u = b - a * d;
    (u.squared_norm() <= T(limit) * d * d ? series : trig)++;
    const T t = static_cast<T>(n % 11) / T(10);
    const Quaternion<T> q = slerp(a, b, t);
    const LD e = std::is_same_v<T, LD>
                     ? static_cast<LD>(max_diff_ld(q, from_eigen(to_eigen(a).slerp(t, to_eigen(b))))) / ld_eps<T>()
                     : max_diff_ld(q.template cast<LD>(), ref_slerp(a, b, t)) / ld_eps<T>();
    err.add(e);
    ASSERT_LE(e, 3) << a << b << " t=" << t;  // the same bound on both sides: continuous
  }
  EXPECT_GT(series, 1000);
  EXPECT_GT(trig, 1000);
  err.print();
}

TYPED_TEST(InterpolationTest, SlerpBadInputs) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Q a(T(0.5), T(0.5), T(0.5), T(0.5));
  const Q b(T(0.5), T(-0.5), T(0.5), T(0.5));
  for (int i = 0; i < 4; ++i) {
    Q p = a;
    p.coeffs()[i] = nan;
    EXPECT_TRUE(all_nan(slerp(p, b, T(0.5)))) << i;
    EXPECT_TRUE(all_nan(slerp(a, p, T(0.5)))) << i;
    EXPECT_TRUE(all_nan(nlerp(p, b, T(0.5)))) << i;
    EXPECT_TRUE(all_nan(nlerp(a, p, T(0.5)))) << i;
  }
  EXPECT_TRUE(all_nan(slerp(a, b, nan)));
  EXPECT_TRUE(all_nan(slerp(a, b, inf)));
  EXPECT_TRUE(all_nan(nlerp(a, b, nan)));
  EXPECT_TRUE(all_nan(slerp(a, Q::zero(), T(0.5))));
  EXPECT_LE(max_abs_diff(slerp(Q::zero(), b, T(0.5)), b * std::sin(detail::pi<T>() / T(4))), tol<T>(1));  // documented
  EXPECT_TRUE(all_nan(nlerp(Q::zero(), Q::zero(), T(0.5))));
}

// --- nlerp ---------------------------------------------------------------------------------------

TYPED_TEST(InterpolationTest, NlerpProperties) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  MaxError norm{std::string("nlerp | |q| - 1 |, ") + scalar_name<T>()};
  MaxError mid{std::string("nlerp(a,b,1/2) - slerp(a,b,1/2), ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> b = (n % 2 == 0) ? test::random_unit_quaternion<T>(rng) : rotated_by(a, 0.6L, rng);
    const T t = static_cast<T>(ut(rng));
    const Quaternion<T> q = nlerp(a, b, t);
    const LD en = norm_err_eps(q);
    norm.add(en);
    ASSERT_LE(en, 2) << a << b;  // one normalisation: |q|² (~2ε), sqrt, four divisions
    ASSERT_LE(max_abs_diff(nlerp(a, b, T(0)), a), tol<T>(2)) << a << b;
    ASSERT_LE(max_abs_diff(nlerp(a, b, T(1)), near_end(a, b)), tol<T>(2)) << a << b;
    ASSERT_EQ(nlerp(a, b, t), nlerp(a, Quaternion<T>(-b), t)) << a << b;  // shortest path either way
    const LD em = max_diff_ld(nlerp(a, b, T(0.5)), slerp(a, b, T(0.5))) / ld_eps<T>();
    mid.add(em);
    ASSERT_LE(em, 4) << a << b;  // both ~2ε from the exact midpoint
    if (n % 2 == 1) {
      // The documented speed error: ≤ 0.15 % of the swept angle at 0.6 rad.
      const LD swept = rotation_angle_between(a, b);
      const LD dev = std::fabs(rotation_angle_between(a, q) - static_cast<LD>(t) * swept);
      ASSERT_LE(dev, 0.0015L * swept + 8 * ld_eps<T>()) << a << b << " t=" << t;
    }
  }
  norm.print();
  mid.print();
}

// --- derivatives through ceres::Jet ------------------------------------------------------------

#if HAMILTON_HAVE_CERES_JET
using J1 = ceres::Jet<double, 1>;

Quaternion<J1> constant(const Quaternion<double>& q) {
  return Quaternion<J1>(J1(q.w()), J1(q.x()), J1(q.y()), J1(q.z()));
}

TEST(InterpolationJet, SlerpTimeDerivativeIsTheAngularVelocity) {
  // d/dt slerp(a, b, t) = slerp ⊗ log(a* ⊗ c): at t = 0, a ⊗ log(a* ⊗ c).
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  std::uniform_real_distribution<LD> log_angle(-9.0L, 0.5L);
  for (int n = 0; n < 10000; ++n) {
    const Quaternion<double> a = test::random_unit_quaternion<double>(rng);
    const Quaternion<double> b = (n % 2 == 0) ? test::random_unit_quaternion<double>(rng)
                                              : rotated_by(a, std::pow(10.0L, log_angle(rng)), rng);
    const double t = ut(rng);
    const Quaternion<J1> q = slerp(constant(a), constant(b), J1(t, 0));
    const Quaternion<double> rate = slerp(a, b, t) * log(a.conjugate() * near_end(a, b));
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(q.coeffs()[i].v[0], rate.coeffs()[i], tol<double>(8)) << a << b << t;
  }
}

TEST(InterpolationJet, SlerpDerivativesFiniteForEqualInputs) {
  using J8 = ceres::Jet<double, 8>;
  const Quaternion<double> a = Quaternion<double>(1, 2, -3, 4).normalized();
  const Quaternion<J8> aj(J8(a.w(), 0), J8(a.x(), 1), J8(a.y(), 2), J8(a.z(), 3));
  for (const double sign : {1.0, -1.0}) {
    const Quaternion<J8> bj(J8(sign * a.w(), 4), J8(sign * a.x(), 5), J8(sign * a.y(), 6), J8(sign * a.z(), 7));
    const Quaternion<J8> q = slerp(aj, bj, J8(0.25));
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(q.coeffs()[i].a, a.coeffs()[i], tol<double>(2));
      for (int j = 0; j < 8; ++j) EXPECT_TRUE(std::isfinite(q.coeffs()[i].v[j])) << i << j;
    }
    // Along the sphere the map is the linear blend to first order: ∂q/∂b tangent part ≈ t·I.
    // Moving b by δ orthogonal to a moves q by t·δ.
    const Eigen::Vector4d delta(-a.x(), a.w(), -a.z(), a.y());  // a·δ = 0
    double dq[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) dq[i] += q.coeffs()[i].v[4 + j] * sign * delta[j];
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(dq[i], 0.25 * delta[i], tol<double>(4)) << i;
  }
}
#endif

}  // namespace
}  // namespace hamilton
