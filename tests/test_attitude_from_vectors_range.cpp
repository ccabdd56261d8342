// attitude_from_vectors and triad over the whole floating-point range (issue 17, 13a and the
// fuzz campaign): any finite non-zero vector length, weights up to the largest finite, and
// parallel pairs whose unit vectors have tiny components (the eigenvalue bound Σw is then
// attained: a double root of the characteristic polynomial).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_from_vectors.hpp"
#include "registration_support.hpp"
#include "test_support.hpp"

namespace {

using namespace hamilton;
using test::eps;
using test::Points;
using test::Real;

template <class T>
class AttitudeRange : public ::testing::Test {};
TYPED_TEST_SUITE(AttitudeRange, test::FloatAndDouble, test::ScalarNames);

TYPED_TEST(AttitudeRange, ParallelPairsWithTinyComponentsAreMinimisers) {
  // All observations along one direction whose components span 1 … 1e-20: λ₁ = Σw is the bound
  // handed to the solver and a double root; Newton's first step from it was noise, and q came
  // back with loss 1.2e-10 W and R b̂ 1.5e-5 rad off r̂. Now: parallel_vectors and a minimiser.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::uniform_int_distribution<int> expo(8, 20);
  std::uniform_real_distribution<double> u(0.5, 1.0);
  double worst_map = 0, worst_loss = 0;
  for (int c = 0; c < 3000; ++c) {
    Eigen::Matrix<T, 3, 1> d(T(u(rng)), static_cast<T>(u(rng) * std::pow(10.0, -expo(rng))), static_cast<T>(u(rng) * std::pow(10.0, -expo(rng))));
    if (c % 3 == 1) std::swap(d(0), d(2));
    if (c % 3 == 2) d(1) = T(0);
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Eigen::Index n = 2 + c % 4;
    Points<T> r(3, n);
    for (Eigen::Index i = 0; i < n; ++i) r.col(i) = (i % 2 ? T(-1.5) : T(1 + i)) * d;  // parallel and antiparallel
    // Observations along b = the T-rounded R(q)ᵀ d: exactly parallel among themselves.
    const Eigen::Matrix<T, 3, 1> b0 = test::to_body(q, Points<T>(d)).col(0);
    Points<T> b(3, n);
    for (Eigen::Index i = 0; i < n; ++i) b.col(i) = (i % 2 ? T(-1.5) : T(1 + i)) * b0;
    const auto e = attitude_from_vectors(b, r);
    EXPECT_EQ(e.status, AttitudeStatus::parallel_vectors) << "case " << c;
    const Eigen::Matrix<T, 3, 1> mapped = rotate(e.q_nb, Eigen::Matrix<T, 3, 1>(b0.normalized()));
    worst_map = std::max(worst_map, static_cast<double>((mapped - d.normalized()).norm() / eps<T>()));
    worst_loss = std::max(worst_loss, static_cast<double>(e.loss / static_cast<T>(n) / eps<T>()));
  }
  test::print_max<T>("parallel pairs, tiny components: |R b - r|", worst_map);
  test::print_max<T>("parallel pairs, tiny components: loss / W", worst_loss);
  // b₀ is R(q)ᵀ d rounded to T (ε per component) and the eigenvector is a few ε: 16; the loss
  // Σw − λ₁ is a difference of two ~W numbers: a few ε of W, 16.
  EXPECT_LE(worst_map, 16.0);
  EXPECT_LE(worst_loss, 16.0);
}

TYPED_TEST(AttitudeRange, AnyFiniteNonZeroLength) {
  // Columns scaled by 2^k over the whole exponent range (subnormal to near the largest finite):
  // the result must be the one for unit columns, bitwise (a power-of-two rescaling before
  // normalising is exact, so the unit vectors are the same), and so must triad's.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  // 2^lo keeps every component ≥ 2^(−1−2·digits) of a unit vector normal (random components
  // are never that small), so the scaling is exact; 2^hi keeps the largest below max/2.
  const int lo = std::numeric_limits<T>::min_exponent + 2 * std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent - 2;
  std::uniform_int_distribution<int> expo(lo, hi);
  int mismatched = 0;
  for (int c = 0; c < 3000; ++c) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Eigen::Index n = 2 + c % 5;
    const Points<T> r = test::random_directions<T>(rng, n);
    const Points<T> b = test::to_body(q, r);
    Points<T> bs = b, rs = r;
    for (Eigen::Index i = 0; i < n; ++i) {
      // Power-of-two scales in the normal range keep every bit; subnormal lengths (which drop
      // bits) are tested separately below.
      bs.col(i) *= std::ldexp(T(1), expo(rng));
      rs.col(i) *= std::ldexp(T(1), expo(rng));
    }
    const auto e = attitude_from_vectors(b, r), es = attitude_from_vectors(bs, rs);
    mismatched += (es.status == e.status && es.q_nb == e.q_nb) ? 0 : 1;
    const auto t = triad(b.col(0), b.col(1), r.col(0), r.col(1));
    const auto ts = triad(bs.col(0), bs.col(1), rs.col(0), rs.col(1));
    mismatched += (ts.status == t.status && (t.status != AttitudeStatus::ok || ts.q_nb == t.q_nb)) ? 0 : 1;
  }
  EXPECT_EQ(mismatched, 0);
  // Subnormal vectors: a direction still (fewer bits): ok, and near the unit-vector answer.
  {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    Points<T> r(3, 3);
    r << T(1), T(0), T(0.5), T(0), T(1), T(0.5), T(0), T(0), T(1);
    const Points<T> b = test::to_body(q, r);
    const T tiny = std::numeric_limits<T>::denorm_min() * T(1 << 20);  // 20 significant bits
    const auto e = attitude_from_vectors(Points<T>(tiny * b), r);
    ASSERT_EQ(e.status, AttitudeStatus::ok);
    EXPECT_LE(static_cast<double>(angular_distance(e.q_nb, q)), 64 * std::ldexp(1.0, -20));  // 2⁻²⁰ rounding of the components
    EXPECT_EQ(attitude_from_vectors(Points<T>(T(0) * b), r).status, AttitudeStatus::zero_vector);
  }
}

TYPED_TEST(AttitudeRange, WeightsUpToTheLargestFinite) {
  // Weights scaled by 2^k up to near the largest finite (Σw overflowed to Inf: non_finite):
  // q is bitwise that of the unscaled weights (they are rescaled by a power of two inside) and
  // loss scales by 2^k exactly.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> uw(0.1, 1.0);
  int mismatched = 0;
  for (int c = 0; c < 2000; ++c) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Eigen::Index n = 2 + c % 6;
    const Points<T> r = test::random_directions<T>(rng, n);
    Points<T> b = test::to_body(q, r);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(noise(rng));
    std::vector<T> w(static_cast<std::size_t>(n)), ws(w.size());
    const int k = std::numeric_limits<T>::max_exponent - 1 - c % 40;  // max weight ~ 2^k ≤ max/2
    for (std::size_t i = 0; i < w.size(); ++i) {
      w[i] = static_cast<T>(uw(rng));
      ws[i] = std::ldexp(w[i], k);
    }
    const auto e = attitude_from_vectors(b, r, w), es = attitude_from_vectors(b, r, ws);
    mismatched += (es.status == e.status && es.q_nb == e.q_nb) ? 0 : 1;
    // loss ≤ Σw ~ 2^k · n may overflow for the largest k: then +Inf, honestly.
    const T expected = std::ldexp(e.loss, k);
    EXPECT_TRUE(es.loss == expected) << es.loss << " vs " << expected;
  }
  EXPECT_EQ(mismatched, 0);
}

}  // namespace
