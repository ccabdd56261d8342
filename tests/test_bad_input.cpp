// The documented behaviour of the algebra on bad input (quaternion.hpp header comment and the
// README's bad-input table): zero, NaN, ±Inf, and norms whose square overflows or underflows.
// Nothing branches or throws on the hot path; the checked_ variants say std::nullopt.
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton::test {
namespace {

template <class T>
bool all_nan(const Quaternion<T>& q) {
  using std::isnan;
  return isnan(q.w()) && isnan(q.x()) && isnan(q.y()) && isnan(q.z());
}

template <class T>
bool any_nan(const Quaternion<T>& q) {
  using std::isnan;
  return isnan(q.w()) || isnan(q.x()) || isnan(q.y()) || isnan(q.z());
}

template <class T>
bool all_zero(const Quaternion<T>& q) {
  return q.w() == T(0) && q.x() == T(0) && q.y() == T(0) && q.z() == T(0);
}

/// q with value v at position i (w x y z) and the given finite values elsewhere.
template <class T>
Quaternion<T> with_component(int i, T v) {
  Quaternion<T> q(T(0.5), T(-0.5), T(0.25), T(0.75));
  q.data()[i] = v;
  return q;
}

template <class T>
class BadInput : public ::testing::Test {
 protected:
  static constexpr T kInf = std::numeric_limits<T>::infinity();
  static constexpr T kNaN = std::numeric_limits<T>::quiet_NaN();
  /// The documented range of |q| for which |q|² is a normal, finite number.
  static T sqrt_max() { return std::sqrt(std::numeric_limits<T>::max()); }
  static T sqrt_min() { return std::sqrt(std::numeric_limits<T>::min()); }
};
TYPED_TEST_SUITE(BadInput, ScalarTypes, test::ScalarNames);

TYPED_TEST(BadInput, ZeroGivesAllNaN) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const Q p(T(1), T(2), T(3), T(4));
  for (const Q& zero : {Q::zero(), Q(T(-0.0), T(0), T(-0.0), T(0))}) {
    EXPECT_TRUE(all_nan(zero.normalized())) << zero.normalized();
    EXPECT_TRUE(all_nan(zero.inverse())) << zero.inverse();
    EXPECT_TRUE(all_nan(p / zero)) << p / zero;
    EXPECT_TRUE(all_nan(left_divide(zero, p))) << left_divide(zero, p);
    EXPECT_TRUE(all_nan(zero / zero));
    Q in_place = zero;
    in_place.normalize();
    EXPECT_TRUE(all_nan(in_place));
    EXPECT_EQ(checked_normalized(zero), std::nullopt);
    EXPECT_EQ(checked_inverse(zero), std::nullopt);
    EXPECT_TRUE(is_finite(zero));
    EXPECT_FALSE(is_unit(zero));
    // Zero is harmless where nothing divides.
    EXPECT_EQ(zero.norm(), T(0));
    EXPECT_EQ(zero * p, Q::zero());
    EXPECT_EQ(zero.conjugate(), Q(zero.w(), -zero.x(), -zero.y(), -zero.z()));
  }
  // Division of zero by a good quaternion is zero.
  EXPECT_EQ(Q::zero() / p, Q::zero());
  EXPECT_EQ(left_divide(p, Q::zero()), Q::zero());
}

TYPED_TEST(BadInput, NaNComponentGivesAllNaN) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const Q p(T(1), T(2), T(3), T(4));
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    const Q q = with_component(i, this->kNaN);
    EXPECT_FALSE(is_finite(q));
    EXPECT_FALSE(is_unit(q));
    EXPECT_TRUE(all_nan(q.normalized()));
    EXPECT_TRUE(all_nan(q.inverse()));
    EXPECT_TRUE(all_nan(p / q));
    EXPECT_TRUE(all_nan(left_divide(q, p)));
    EXPECT_TRUE(all_nan(p * q)) << "every component of a product involves every component of both";
    EXPECT_TRUE(all_nan(q * p));
    EXPECT_EQ(checked_normalized(q), std::nullopt);
    EXPECT_EQ(checked_inverse(q), std::nullopt);
    EXPECT_FALSE(q == q) << "NaN != NaN, as for the scalars";
    EXPECT_FALSE(q.is_approx(q));
    EXPECT_FALSE(p.is_approx(q));
    // Through a view, the same.
    T buffer[4] = {q.w(), q.x(), q.y(), q.z()};
    const QuaternionMap<const T> view(buffer);
    EXPECT_FALSE(is_finite(view));
    EXPECT_EQ(checked_normalized(view), std::nullopt);
  }
}

TYPED_TEST(BadInput, InfComponentGivesNonFiniteResults) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const Q p(T(1), T(2), T(3), T(4));
  for (int i = 0; i < 4; ++i) {
    for (const T inf : {this->kInf, -this->kInf}) {
      SCOPED_TRACE(testing::Message() << "component " << i << " = " << inf);
      const Q q = with_component(i, inf);
      EXPECT_FALSE(is_finite(q));
      EXPECT_FALSE(is_unit(q));
      // normalized() and inverse(): |q| = Inf, so ±Inf/Inf = NaN at the infinite component and
      // finite/Inf = ±0 elsewhere: not all-NaN, but never finite.
      const Q n = q.normalized(), v = q.inverse();
      EXPECT_FALSE(is_finite(n)) << n;
      EXPECT_FALSE(is_finite(v)) << v;
      EXPECT_TRUE(std::isnan(n.data()[i])) << n;
      EXPECT_TRUE(std::isnan(v.data()[i])) << v;
      for (int k = 0; k < 4; ++k)
        if (k != i) {
          EXPECT_EQ(n.data()[k], T(0)) << n;
          EXPECT_EQ(v.data()[k], T(0)) << v;
        }
      // One NaN component makes every later product all-NaN.
      EXPECT_TRUE(all_nan(p * n));
      // Division by it: every component of p q* meets the infinite coefficient, then / Inf.
      EXPECT_TRUE(all_nan(p / q)) << p / q;
      EXPECT_TRUE(all_nan(left_divide(q, p))) << left_divide(q, p);
      EXPECT_EQ(checked_normalized(q), std::nullopt);
      EXPECT_EQ(checked_inverse(q), std::nullopt);
      EXPECT_TRUE(q == q) << "exact comparison of equal infinities";
      EXPECT_FALSE(q.is_approx(q)) << "Inf − Inf is NaN";
    }
  }
}

TYPED_TEST(BadInput, SquaredNormOverflowBeyondDocumentedRange) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  // |q| > sqrt(max): |q|² overflows to +Inf although every component is finite.
  const T big = T(2) * this->sqrt_max();
  for (const Q& q : {Q(big, T(0), T(0), T(0)), Q(T(0), T(0), -big, T(1)),
                     Q(T(0.8) * this->sqrt_max(), T(0.8) * this->sqrt_max(), T(0), T(0))}) {
    SCOPED_TRACE(testing::Message() << q);
    EXPECT_TRUE(is_finite(q));
    EXPECT_EQ(q.squared_norm(), this->kInf);
    EXPECT_EQ(q.norm(), this->kInf);
    // The unchecked forms divide by Inf: a finite, all-zero result. This is the case that
    // only the checked variants report.
    EXPECT_TRUE(all_zero(q.normalized())) << q.normalized();
    EXPECT_TRUE(all_zero(q.inverse())) << q.inverse();
    EXPECT_EQ(checked_normalized(q), std::nullopt);
    EXPECT_EQ(checked_inverse(q), std::nullopt);
    EXPECT_FALSE(is_unit(q));
  }
  // Just inside the range: fine, and the checked variants agree with the unchecked ones.
  const Q inside(T(0.5) * this->sqrt_max(), T(0), T(0), T(0));
  ASSERT_TRUE(checked_normalized(inside).has_value());
  EXPECT_EQ(*checked_normalized(inside), inside.normalized());
  EXPECT_EQ(inside.normalized(), Q::identity());
  ASSERT_TRUE(checked_inverse(inside).has_value());
  EXPECT_EQ(*checked_inverse(inside), inside.inverse());
  EXPECT_TRUE(is_finite(inside.inverse()));
  EXPECT_GT(inside.inverse().w(), T(0));
}

TYPED_TEST(BadInput, SquaredNormUnderflowBelowDocumentedRange) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  // |q| < sqrt(min): |q|² is subnormal (few significant bits) or zero.
  const T subnormal_square = T(0.5) * this->sqrt_min();  // |q|² = min/4, subnormal
  const Q q(subnormal_square, T(0), T(0), T(0));
  EXPECT_GT(q.squared_norm(), T(0));
  EXPECT_LT(q.squared_norm(), std::numeric_limits<T>::min());
  EXPECT_EQ(checked_normalized(q), std::nullopt);
  EXPECT_EQ(checked_inverse(q), std::nullopt);
  // Far below, |q|² underflows to zero: the unchecked forms divide by zero.
  const T tiny = std::sqrt(std::numeric_limits<T>::denorm_min()) / T(4);
  const Q t(tiny, tiny, T(0), T(0));
  EXPECT_TRUE(is_finite(t));
  EXPECT_EQ(t.squared_norm(), T(0));
  EXPECT_FALSE(is_finite(t.normalized())) << t.normalized();
  EXPECT_FALSE(is_finite(t.inverse())) << t.inverse();
  EXPECT_EQ(checked_normalized(t), std::nullopt);
  EXPECT_EQ(checked_inverse(t), std::nullopt);
  // Just inside the range: the checked variants give the value, and it is accurate
  // (|q|² is normal: full precision).
  const Q inside(T(2) * this->sqrt_min(), T(0), T(0), T(0));
  ASSERT_TRUE(checked_normalized(inside).has_value());
  EXPECT_EQ(*checked_normalized(inside), Q::identity());
  ASSERT_TRUE(checked_inverse(inside).has_value());
  EXPECT_EQ(*checked_inverse(inside), inside.inverse());
  EXPECT_TRUE(is_finite(*checked_inverse(inside)));
  // The boundary itself: |q|² = min() exactly (sqrt(min) is a power of two) is accepted.
  const Q boundary(this->sqrt_min(), T(0), T(0), T(0));
  EXPECT_EQ(boundary.squared_norm(), std::numeric_limits<T>::min());
  EXPECT_TRUE(checked_normalized(boundary).has_value());
}

TYPED_TEST(BadInput, CheckedVariantsAgreeWithUncheckedOnGoodInput) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = random_quaternion<T>(rng);
    const auto cn = checked_normalized(q);
    const auto ci = checked_inverse(q);
    ASSERT_TRUE(cn.has_value() && ci.has_value()) << q;
    ASSERT_EQ(*cn, q.normalized());
    ASSERT_EQ(*ci, q.inverse());
    ASSERT_TRUE(is_finite(q));
    ASSERT_TRUE(is_unit(*cn, tol<T>(6)));  // 2·2ε (norm of q/|q|̂) + γ₄ (its squared norm in T)
  }
}

TYPED_TEST(BadInput, IsUnitAndIsFinite) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const T dp = Eigen::NumTraits<T>::dummy_precision();
  EXPECT_TRUE(is_unit(Q::identity()));
  EXPECT_TRUE(is_unit(Q::i()) && is_unit(Q::j()) && is_unit(Q::k()) && is_unit(-Q::identity()));
  EXPECT_TRUE(is_unit(Q(T(0.5), T(0.5), T(0.5), T(0.5))));
  // The default tolerance (Eigen's dummy_precision) bounds | |q|² − 1 |.
  EXPECT_TRUE(is_unit(Q(std::sqrt(T(1) + T(0.5) * dp), T(0), T(0), T(0))));
  EXPECT_FALSE(is_unit(Q(std::sqrt(T(1) + T(2) * dp), T(0), T(0), T(0))));
  EXPECT_FALSE(is_unit(Q(T(2), T(0), T(0), T(0))));
  EXPECT_FALSE(is_unit(Q::zero()));
  // A caller's tolerance.
  EXPECT_TRUE(is_unit(Q(T(1.1), T(0), T(0), T(0)), T(0.25)));
  EXPECT_FALSE(is_unit(Q(T(1.1), T(0), T(0), T(0)), T(0.2)));
  // is_finite looks at every component.
  EXPECT_TRUE(is_finite(
      Q(std::numeric_limits<T>::max(), -std::numeric_limits<T>::max(), std::numeric_limits<T>::denorm_min(), T(0))));
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(is_finite(with_component(i, this->kNaN)));
    EXPECT_FALSE(is_finite(with_component(i, this->kInf)));
    EXPECT_FALSE(is_finite(with_component(i, -this->kInf)));
    EXPECT_TRUE(is_finite(with_component(i, T(-1e30))));
  }
}

TYPED_TEST(BadInput, NonUnitInputsAreValidForTheAlgebra) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  // Nothing in the algebra assumes |q| = 1: the inverse is not the conjugate for |q| ≠ 1.
  const Q q(T(2), T(0), T(0), T(0));
  EXPECT_EQ(q.inverse(), Q(T(0.5), T(0), T(0), T(0)));
  EXPECT_EQ(q.conjugate(), q);
  EXPECT_EQ(q.normalized(), Q::identity());
  EXPECT_EQ(Q(T(0), T(0), T(3), T(4)).norm(), T(5));
  // normalized() is q · (1/|q|): two roundings per component, so within 1 ε of q/|q| (here |q| = 5
  // is exact and 1/5 rounds once, the product once).
  const Q n = Q(T(0), T(0), T(3), T(4)).normalized();
  EXPECT_LE(max_abs_diff(n, Q(T(0), T(0), T(3) / T(5), T(4) / T(5))), tol<T>(1.0)) << n;
}

// checked_from_rotation_matrix on matrices whose determinant underflows although its sign is
// clear: a uniform power-of-two scale cannot bring entries that span 1 and the subnormals back to
// a representable det, row and column scaling does. And the all-zero matrix: no nearest rotation.
TYPED_TEST(BadInput, RotationMatrixCheckFindsTheDeterminantSignOfMixedScales) {
  using T = TypeParam;
  using M = Eigen::Matrix<T, 3, 3>;
  const T tiny = std::numeric_limits<T>::denorm_min() * T(64);  // subnormal, exact
  const T huge = std::numeric_limits<T>::max() / T(4);
  // Each case: a diagonal or permuted matrix of mixed magnitudes, det sign ±1 (det itself rounds
  // to 0 or overflows in T).
  const std::vector<std::pair<M, int>> cases = {
      {(M() << T(1), T(0), T(0), T(0), tiny, T(0), T(0), T(0), -tiny).finished(), -1},
      {(M() << T(1), T(0), T(0), T(0), tiny, T(0), T(0), T(0), tiny).finished(), +1},
      {(M() << T(0), tiny, T(0), T(1), T(0), T(0), T(0), T(0), tiny).finished(), -1},  // a swap: reflection
      {(M() << huge, T(0), T(0), T(0), huge, T(0), T(0), T(0), -tiny).finished(), -1},
      {(M() << huge, T(0), T(0), T(0), tiny, T(0), T(0), T(0), T(2)).finished(), +1},
  };
  for (const auto& [m, sign] : cases) {
    const auto chk = checked_from_rotation_matrix(m);
    if (sign < 0) {
      EXPECT_EQ(chk.status, RotationMatrixStatus::reflection) << m;
      EXPECT_TRUE(all_nan(chk.quaternion)) << chk.quaternion;
    } else {
      EXPECT_EQ(chk.status, RotationMatrixStatus::not_orthonormal) << m;
      EXPECT_TRUE(is_unit(chk.quaternion, tol<T>(8))) << chk.quaternion;
      EXPECT_GE(chk.quaternion.w(), T(0)) << chk.quaternion;
    }
  }
  // All zero: det 0, not a reflection; the nearest rotation is undefined, so the quaternion is all-NaN.
  const auto zero = checked_from_rotation_matrix(M::Zero().eval());
  EXPECT_EQ(zero.status, RotationMatrixStatus::not_orthonormal);
  EXPECT_TRUE(all_nan(zero.quaternion)) << zero.quaternion;
  EXPECT_TRUE(all_nan(nearest_rotation_quaternion(M::Zero().eval())));
}

}  // namespace
}  // namespace hamilton::test
