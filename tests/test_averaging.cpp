// Quaternion averaging (averaging.hpp, Markley et al. 2007): sign-insensitivity, symmetric
// spreads average to their centre, agreement with a long-double eigen-solve, the chordal L2
// property, weights, and every bad-input status.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/averaging.hpp"
#include "hamilton/exponential.hpp"
#include "registration_support.hpp"
#include "test_support.hpp"

namespace {

using namespace hamilton;
using hamilton::test::eps;
using hamilton::test::tol;
using test::Real;

template <class T>
class Averaging : public ::testing::Test {};
TYPED_TEST_SUITE(Averaging, test::ScalarTypes, test::ScalarNames);

using test::print_max;

/// A cluster of n rotations within `spread` rad of a random centre (random signs).
template <class T, class Rng>
std::vector<Quaternion<T>> cluster(Rng& rng, int n, double spread, Quaternion<T>* centre) {
  *centre = test::random_unit_quaternion<T>(rng);
  std::vector<Quaternion<T>> out;
  std::bernoulli_distribution flip(0.5);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix<Real, 3, 1> d = test::random_vector<Real>(rng, spread);
    const Quaternion<T> q = (centre->template cast<Real>() * from_rotation_vector(d)).template cast<T>();
    out.push_back(flip(rng) ? -q : q);
  }
  return out;
}

/// The average on the T-rounded inputs: Markley's M in long double, the support header's Jacobi.
template <class T>
Quaternion<Real> reference_average(const std::vector<Quaternion<T>>& qs, const std::vector<T>& w) {
  return test::eigen4_reference(test::reference_average_matrix(qs, w)).dominant_quaternion();
}

TYPED_TEST(Averaging, SignFlipsDoNotChangeTheResult) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  for (int c = 0; c < 2000; ++c) {
    Quaternion<T> centre;
    std::vector<Quaternion<T>> qs = cluster<T>(rng, 2 + c % 20, 0.5, &centre);
    const Quaternion<T> m = average(qs);
    for (auto& q : qs) q = -q;
    // Bitwise: q qᵀ = (−q)(−q)ᵀ exactly in floating point.
    EXPECT_EQ(average(qs), m);
    EXPECT_GE(m.w(), T(0));
  }
}

TYPED_TEST(Averaging, SymmetricSpreadAveragesToTheCentre) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0;
  for (int c = 0; c < 2000; ++c) {
    const Quaternion<Real> centre = test::random_unit_quaternion<Real>(rng);
    std::vector<Quaternion<T>> qs;
    const int pairs = 1 + c % 10;
    for (int k = 0; k < pairs; ++k) {
      // q ⊗ exp(±δ/2): Σ over ± of e eᵀ has no cross terms, so M = L(q) diag(…) L(q)ᵀ.
      const Eigen::Matrix<Real, 3, 1> d = test::random_vector<Real>(rng, 0.7);
      qs.push_back((centre * from_rotation_vector(d)).template cast<T>());
      qs.push_back((centre * from_rotation_vector(Eigen::Matrix<Real, 3, 1>(-d))).template cast<T>());
    }
    const auto r = checked_average(qs);
    ASSERT_TRUE(r.ok());
    worst = std::max(worst, static_cast<double>(angular_distance(r.mean.template cast<Real>(), centre) / static_cast<Real>(eps<T>())));
  }
  print_max<T>("symmetric spread -> centre", worst);
  // Inputs rounded to T (ε each), sums of ≤ 20 terms, gap ≥ cos²(0.6) − sin²(0.6) ≈ 0.36:
  // measured ≤ ~10 ε, bound 64.
  EXPECT_LE(worst, 64.0);
}

TYPED_TEST(Averaging, AgreesWithLongDoubleEigenSolve) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::uniform_real_distribution<double> uw(0.0, 5.0);
  double worst = 0, worst_uniform = 0;
  for (int c = 0; c < 5000; ++c) {
    const bool uniform = c % 5 == 0;  // rotations spread over all of SO(3): small gaps
    std::vector<Quaternion<T>> qs;
    const int n = 1 + c % 30;
    if (uniform) {
      for (int i = 0; i < n; ++i) qs.push_back(test::random_unit_quaternion<T>(rng));
    } else {
      Quaternion<T> centre;
      qs = cluster<T>(rng, n, 1.0, &centre);
    }
    std::vector<T> w(qs.size());
    for (auto& x : w) x = static_cast<T>(uw(rng));
    w[0] = T(1);
    const auto r = checked_average(qs, w);
    if (r.status == AverageStatus::ambiguous) continue;
    ASSERT_TRUE(r.ok());
    const Quaternion<Real> ref = reference_average(qs, w);
    // × relative gap: the conditioning-free part of the error.
    const double e = static_cast<double>(angular_distance(r.mean.template cast<Real>(), ref) * static_cast<Real>(r.relative_gap) /
                                         static_cast<Real>(eps<T>()));
    (uniform ? worst_uniform : worst) = std::max(uniform ? worst_uniform : worst, e);
  }
  print_max<T>("average vs long double (clusters), x relative gap", worst);
  print_max<T>("average vs long double (uniform sets), x relative gap", worst_uniform);
  EXPECT_LE(worst, 16.0);  // perturbation bound ε ‖M‖/gap times a small constant; measured ≤ ~4
  EXPECT_LE(worst_uniform, 16.0);
}

TYPED_TEST(Averaging, IsTheChordalL2Mean) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  // Σ ‖R(q̄) − R(qᵢ)‖²_F is not lowered by any small rotation of q̄.
  for (int c = 0; c < 200; ++c) {
    Quaternion<T> centre;
    const auto qs = cluster<T>(rng, 10, 1.0, &centre);
    const Quaternion<Real> m = average(qs).template cast<Real>();
    const auto cost = [&](const Quaternion<Real>& q) {
      Real s = 0;
      for (const auto& p : qs) s += (to_rotation_matrix(q) - to_rotation_matrix(p.template cast<Real>().normalized())).squaredNorm();
      return s;
    };
    const Real c0 = cost(m);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<Real, 3, 1> d = Eigen::Matrix<Real, 3, 1>::Zero();
      d(k / 2) = (k % 2 ? 1 : -1) * 1e-3L;
      EXPECT_LE(c0, cost(m * from_rotation_vector(d)) + 1e3L * static_cast<Real>(eps<T>()));
    }
  }
}

TYPED_TEST(Averaging, WeightsAndSingleInput) {
  using T = TypeParam;
  auto rng = test::make_rng();
  const Quaternion<T> a = test::random_unit_quaternion<T>(rng), b = test::random_unit_quaternion<T>(rng);
  // One input: itself (canonical sign), also non-unit.
  EXPECT_LE(static_cast<double>(angular_distance(average(std::vector<Quaternion<T>>{T(3) * a}), a)), 8 * static_cast<double>(eps<T>()));
  // A zero weight drops an input; integer weights act as repetition.
  EXPECT_LE(static_cast<double>(angular_distance(average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(1), T(0)}), a)),
            8 * static_cast<double>(eps<T>()));
  EXPECT_LE(static_cast<double>(angular_distance(average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(2), T(1)}),
                                                 average(std::vector<Quaternion<T>>{a, a, b}))),
            64 * static_cast<double>(eps<T>()));
  // Two rotations: the average lies halfway on the geodesic (the chordal and geodesic means agree for two).
  const Quaternion<T> m = average(std::vector<Quaternion<T>>{a, b});
  EXPECT_NEAR(static_cast<double>(angular_distance(m, a)), static_cast<double>(angular_distance(m, b)), 1e3 * static_cast<double>(eps<T>()));
}

TYPED_TEST(Averaging, BadInputGetsAStatus) {
  using T = TypeParam;
  auto rng = test::make_rng();
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Quaternion<T> a = test::random_unit_quaternion<T>(rng), b = test::random_unit_quaternion<T>(rng);
  EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{}).status, AverageStatus::empty);
  EXPECT_TRUE(std::isnan(average(std::vector<Quaternion<T>>{}).w()));
  EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(1)}).status, AverageStatus::size_mismatch);
  for (const T bad : {nan, inf}) {
    EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, Quaternion<T>(T(1), bad, T(0), T(0))}).status, AverageStatus::non_finite);
    EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(1), bad}).status, AverageStatus::non_finite);
  }
  EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(1), T(-1)}).status, AverageStatus::invalid_weights);
  EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, b}, std::vector<T>{T(0), T(0)}).status, AverageStatus::invalid_weights);
  EXPECT_EQ(checked_average(std::vector<Quaternion<T>>{a, Quaternion<T>::zero()}).status, AverageStatus::zero_quaternion);
  // Half a turn apart with equal weights: M = ½(a aᵀ + b bᵀ) with a ⟂ b, a double top eigenvalue.
  const Quaternion<T> i = Quaternion<T>::i();
  const auto r = checked_average(std::vector<Quaternion<T>>{Quaternion<T>::identity(), i});
  EXPECT_EQ(r.status, AverageStatus::ambiguous);
  EXPECT_FALSE(std::isnan(r.mean.w()));  // one of the maximisers
}

}  // namespace
