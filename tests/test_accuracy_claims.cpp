// Accuracy figures quoted in the headers and the README, measured over the fixed seed and
// pinned at the measured worst case (rounded up), with the worst inputs found by an independent
// measurement included explicitly:
//   * q → R → q round trip against canonical(q)/|q|, per component, in ε of the scalar;
//   * nlerp's output norm, | |nlerp(a, b, t)| − 1 |, for unit a, b and t ∈ [0, 1].
// References in long double (float, double); long double has no wider type here and is not
// part of these figures.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hamilton/interpolation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using LD = long double;

template <class T>
class AccuracyClaimTest : public ::testing::Test {};
using MeasuredTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AccuracyClaimTest, MeasuredTypes, test::ScalarNames);

template <class T>
LD eps_ld() {
  return LD(std::numeric_limits<T>::epsilon());
}

/// max |from_rotation_matrix(to_rotation_matrix(q)) − canonical(q)/|q|| / ε, the reference in
/// long double from the T-rounded q.
template <class T>
LD matrix_round_trip_error(const Quaternion<T>& q) {
  const Quaternion<T> back = from_rotation_matrix(to_rotation_matrix(q));
  const Quaternion<LD> ref = canonical(q.template cast<LD>()).normalized();
  return test::max_abs_diff(back.template cast<LD>(), ref) / eps_ld<T>();
}

// README said ≤ 1.5ε; independently measured 2.58ε (double) and 2.51ε (float). The error is that of the
// matrix (each entry a sum of two products, rounded: up to ~2ε) carried through Shepperd's
// square root and the off-diagonal quotients, plus q's own distance from unit norm.
TYPED_TEST(AccuracyClaimTest, QuaternionMatrixQuaternionRoundTrip) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst = 0;
  for (int n = 0; n < test::kRandomCases; ++n) worst = std::max(worst, matrix_round_trip_error(test::random_unit_quaternion<T>(rng)));
  // Near the identity and near half turns (Shepperd's other branches).
  for (int n = 0; n < 10000; ++n) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> near_id = (Quaternion<LD>(1, 0, 0, 0) + u.template cast<LD>() * 1e-6L).normalized().template cast<T>();
    const Quaternion<T> near_half =
        (Quaternion<LD>(LD(0), u.template cast<LD>().vec()) + Quaternion<LD>(1e-6L, 0, 0, 0)).normalized().template cast<T>();
    worst = std::max(worst, std::max(matrix_round_trip_error(near_id), matrix_round_trip_error(near_half)));
  }
  if constexpr (std::is_same_v<T, double>) {
    const Quaternion<T> found(0x1.4259e306270c2p-1, 0x1.7dbc4a7a037e5p-8, 0x1.04898979bd95ep-1, -0x1.2c9324ff0005p-1);
    const LD e = matrix_round_trip_error(found);
    std::printf("[ max err ] q -> R -> q at the independently found input %s: %.2Lf eps\n", test::scalar_name<T>(), e);
    worst = std::max(worst, e);
  }
  std::printf("[ max err ] q -> R -> q vs canonical(q)/|q| %s: %.2Lf eps\n", test::scalar_name<T>(), worst);
  // Measured here: 2.58ε double (at the found input), 1.22ε float; an
  // independent search found 2.51ε in float. The README figure is now ≤ 2.6ε; bound with margin.
  EXPECT_LE(worst, 2.75L);
}

// The header said unit "within an ulp"; measured here 1.32ε (double), 1.33ε (float); an
// independent search found 1.37ε (float).
TYPED_TEST(AccuracyClaimTest, NlerpOutputNorm) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  LD worst = 0;
  for (int n = 0; n < test::kRandomCases; ++n) {
    const Quaternion<T> a = test::random_unit_quaternion<T>(rng), b = test::random_unit_quaternion<T>(rng);
    const T t = n % 10 == 0 ? T(n % 20 == 0 ? 0 : 1) : T(uniform(rng));
    const LD e = std::fabs(nlerp(a, b, t).template cast<LD>().norm() - 1) / eps_ld<T>();
    worst = std::max(worst, e);
  }
  std::printf("[ max err ] | |nlerp(a, b, t)| - 1 | %s: %.2Lf eps\n", test::scalar_name<T>(), worst);
  EXPECT_LE(worst, 1.5L);  // the header's figure: a sqrt and four quotients rounded
}

}  // namespace
}  // namespace hamilton
