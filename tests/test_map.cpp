// QuaternionMap: a zero-copy view with the algebra of Quaternion<T> (one implementation,
// QuaternionBase). The view here sits inside an EKF-style state vector
// [p(3), q_nb(4, w x y z), v(3)] at offset 3, which is not 16-byte aligned for double (24 bytes)
// nor for float (12 bytes). The view and the owning type run the same code, so every result is
// compared for exact equality with the owning computation.
#include <cstdint>
#include <optional>
#include <random>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "test_support.hpp"

namespace hamilton::test {
namespace {

template <class T>
using State = Eigen::Matrix<T, 10, 1>;

template <class T>
State<T> make_state(const Quaternion<T>& q) {
  State<T> x;
  x << T(-1), T(-2), T(-3), q.w(), q.x(), q.y(), q.z(), T(-4), T(-5), T(-6);
  return x;
}

/// The coefficients outside the quaternion are untouched by anything done through the view.
template <class T>
void expect_neighbours_untouched(const State<T>& x) {
  EXPECT_EQ(x(0), T(-1));
  EXPECT_EQ(x(1), T(-2));
  EXPECT_EQ(x(2), T(-3));
  EXPECT_EQ(x(7), T(-4));
  EXPECT_EQ(x(8), T(-5));
  EXPECT_EQ(x(9), T(-6));
}

template <class T>
Quaternion<T> at_offset_3(const State<T>& x) {
  return Quaternion<T>(x(3), x(4), x(5), x(6));
}

template <class T>
class Map : public ::testing::Test {};
TYPED_TEST_SUITE(Map, ScalarTypes, test::ScalarNames);

TYPED_TEST(Map, TypeTraits) {
  using T = TypeParam;
  static_assert(sizeof(QuaternionMap<T>) == sizeof(T*), "a view is one pointer");
  static_assert(std::is_same_v<typename QuaternionMap<T>::Scalar, T>);
  static_assert(std::is_same_v<typename QuaternionMap<const T>::Scalar, T>);
  static_assert(std::is_same_v<typename QuaternionMap<const T>::PlainObject, Quaternion<T>>);
  static_assert(QuaternionMap<T>::kWritable && !QuaternionMap<const T>::kWritable);
  // Construction from a pointer is explicit; a const pointer gives only a const view.
  static_assert(std::is_constructible_v<QuaternionMap<T>, T*>);
  static_assert(!std::is_convertible_v<T*, QuaternionMap<T>>);
  static_assert(!std::is_constructible_v<QuaternionMap<T>, const T*>);
  static_assert(std::is_constructible_v<QuaternionMap<const T>, const T*>);
  // Mutable → const view is implicit; const → mutable is impossible.
  static_assert(std::is_convertible_v<QuaternionMap<T>, QuaternionMap<const T>>);
  static_assert(!std::is_constructible_v<QuaternionMap<T>, QuaternionMap<const T>>);
  // A view converts to an owning value (a copy of the coefficients).
  static_assert(std::is_convertible_v<QuaternionMap<T>, Quaternion<T>>);
  static_assert(std::is_convertible_v<QuaternionMap<const T>, Quaternion<T>>);
  // Accessors of a const view are read-only, of a mutable view writable.
  QuaternionMap<T>* m = nullptr;
  QuaternionMap<const T>* c = nullptr;
  static_assert(std::is_same_v<decltype(m->w()), T&>);
  static_assert(std::is_same_v<decltype(c->w()), const T&>);
  static_assert(std::is_same_v<decltype(std::as_const(*m).w()), const T&>);
  static_assert(std::is_same_v<decltype(c->vec()), Eigen::Map<const Eigen::Matrix<T, 3, 1>>>);
  static_assert(std::is_same_v<decltype(c->coeffs()), Eigen::Map<const Eigen::Matrix<T, 4, 1>>>);
  static_assert(std::is_same_v<decltype(m->vec()), Eigen::Map<Eigen::Matrix<T, 3, 1>>>);
  static_assert(std::is_same_v<decltype(m->coeffs()), Eigen::Map<Eigen::Matrix<T, 4, 1>>>);
  // Every operation returns an owning quaternion.
  static_assert(std::is_same_v<decltype(*m * *c), Quaternion<T>>);
  static_assert(std::is_same_v<decltype(*c + *m), Quaternion<T>>);
  static_assert(std::is_same_v<decltype(-*c), Quaternion<T>>);
  static_assert(std::is_same_v<decltype(c->conjugate()), Quaternion<T>>);
  static_assert(std::is_same_v<decltype(*m *= *c), QuaternionMap<T>&>);
  (void)m;
  (void)c;
}

TYPED_TEST(Map, ReadsAndWritesLandInTheStateVector) {
  using T = TypeParam;
  const Quaternion<T> q0(T(0.5), T(-0.5), T(0.25), T(0.75));
  State<T> x = make_state(q0);
  if constexpr (sizeof(T) < 16) {  // (a long double is 16 bytes: every offset is aligned)
    ASSERT_NE(reinterpret_cast<std::uintptr_t>(x.data() + 3) % 16, 0u) << "the test wants an unaligned view";
  }

  QuaternionMap<T> m(x.data() + 3);
  EXPECT_EQ(m.data(), x.data() + 3);
  EXPECT_EQ(&m.w(), x.data() + 3);
  EXPECT_EQ(&m.z(), x.data() + 6);
  EXPECT_EQ(m, q0);
  EXPECT_EQ(m.w(), T(0.5));
  EXPECT_EQ(m.x(), T(-0.5));
  EXPECT_EQ(m.y(), T(0.25));
  EXPECT_EQ(m.z(), T(0.75));

  m.w() = T(1);
  m.x() = T(2);
  m.y() = T(3);
  m.z() = T(4);
  EXPECT_EQ(x.template segment<4>(3), (Eigen::Matrix<T, 4, 1>(T(1), T(2), T(3), T(4))));
  expect_neighbours_untouched(x);

  // Assigning an owning quaternion copies its coefficients into the vector.
  const Quaternion<T> q1(T(-1), T(0), T(2), T(0.5));
  m = q1;
  EXPECT_EQ(at_offset_3(x), q1);
  expect_neighbours_untouched(x);

  // In-place arithmetic writes through.
  const Quaternion<T> d(T(0.25), T(1), T(-1), T(2));
  m += d;
  EXPECT_EQ(at_offset_3(x), q1 + d);
  m -= d;
  EXPECT_EQ(at_offset_3(x), q1 + d - d);
  m = q1;
  m *= d;
  EXPECT_EQ(at_offset_3(x), q1 * d);
  m = q1;
  m *= T(3);
  EXPECT_EQ(at_offset_3(x), q1 * T(3));
  m /= T(3);
  EXPECT_EQ(at_offset_3(x), q1 * T(3) / T(3));
  m = q1;
  m.normalize();
  EXPECT_EQ(at_offset_3(x), q1.normalized());
  expect_neighbours_untouched(x);

  // Writing to the vector is seen through the view.
  x(4) = T(9);
  EXPECT_EQ(m.x(), T(9));
}

TYPED_TEST(Map, ConstViewReadsAndComputes) {
  using T = TypeParam;
  const Quaternion<T> q0(T(0.5), T(-0.5), T(0.25), T(0.75)), d(T(1), T(2), T(-1), T(0.5));
  const State<T> x = make_state(q0);
  const QuaternionMap<const T> c(x.data() + 3);
  EXPECT_EQ(c, q0);
  EXPECT_EQ(c.data(), x.data() + 3);
  EXPECT_EQ(c * d, q0 * d);
  EXPECT_EQ(d * c, d * q0);
  EXPECT_EQ(c.conjugate(), q0.conjugate());
  EXPECT_EQ(c.inverse(), q0.inverse());
  EXPECT_EQ(c.normalized(), q0.normalized());
  EXPECT_EQ(c.norm(), q0.norm());
  EXPECT_EQ(c.vec(), q0.vec());
  EXPECT_EQ(c.coeffs(), q0.coeffs());
  const Quaternion<T> copy = c;  // a value, independent of x from now on
  EXPECT_EQ(copy, q0);
}

TYPED_TEST(Map, ConstViewFromMutableSharesMemory) {
  using T = TypeParam;
  State<T> x = make_state(Quaternion<T>(T(1), T(2), T(3), T(4)));
  QuaternionMap<T> m(x.data() + 3);
  const QuaternionMap<const T> c = m;
  EXPECT_EQ(c.data(), m.data());
  m = Quaternion<T>(T(5), T(6), T(7), T(8));
  EXPECT_EQ(c, Quaternion<T>(T(5), T(6), T(7), T(8)));
}

TYPED_TEST(Map, CopyOfAViewSharesMemoryAssignmentCopiesValues) {
  using T = TypeParam;
  State<T> x = make_state(Quaternion<T>(T(1), T(2), T(3), T(4)));
  QuaternionMap<T> m(x.data() + 3);
  QuaternionMap<T> alias = m;  // copy construction copies the view
  EXPECT_EQ(alias.data(), m.data());
  alias.w() = T(-7);
  EXPECT_EQ(m.w(), T(-7));
  EXPECT_EQ(x(3), T(-7));

  // Assignment between views copies coefficients (like Eigen::Map), it does not rebind.
  T block[4] = {T(0.5), T(0.5), T(-0.5), T(0.5)};  // e.g. a Ceres parameter block
  QuaternionMap<T> other(block);
  m = other;
  EXPECT_EQ(m.data(), x.data() + 3);
  EXPECT_EQ(other.data(), block);
  EXPECT_EQ(at_offset_3(x), Quaternion<T>(T(0.5), T(0.5), T(-0.5), T(0.5)));
  m.x() = T(3);
  EXPECT_EQ(block[1], T(0.5)) << "the source of an assignment is not modified";
  // From a const view, too.
  const QuaternionMap<const T> c(block);
  m = c;
  EXPECT_EQ(at_offset_3(x), Quaternion<T>(T(0.5), T(0.5), T(-0.5), T(0.5)));
  expect_neighbours_untouched(x);
}

TYPED_TEST(Map, VecAndCoeffsViewsWriteThrough) {
  using T = TypeParam;
  using V3 = Eigen::Matrix<T, 3, 1>;
  State<T> x = make_state(Quaternion<T>(T(1), T(2), T(3), T(4)));
  QuaternionMap<T> m(x.data() + 3);
  m.vec() = V3(T(-1), T(-2), T(-3));
  EXPECT_EQ(x.template segment<3>(4), V3(T(-1), T(-2), T(-3)));
  EXPECT_EQ(x(3), T(1));
  m.vec() *= T(2);
  EXPECT_EQ(at_offset_3(x), Quaternion<T>(T(1), T(-2), T(-4), T(-6)));
  m.coeffs() = Eigen::Matrix<T, 4, 1>(T(4), T(3), T(2), T(1));  // w x y z
  EXPECT_EQ(x.template segment<4>(3), (Eigen::Matrix<T, 4, 1>(T(4), T(3), T(2), T(1))));
  m.coeffs().normalize();
  EXPECT_EQ(at_offset_3(x).coeffs(), (Eigen::Matrix<T, 4, 1>(T(4), T(3), T(2), T(1))).normalized());
  EXPECT_EQ(m.vec().data(), x.data() + 4);
  EXPECT_EQ(m.coeffs().data(), x.data() + 3);
  expect_neighbours_untouched(x);
}

TYPED_TEST(Map, AliasingIsSafe) {
  using T = TypeParam;
  const Quaternion<T> q0(T(0.5), T(-1), T(0.25), T(2));
  State<T> x = make_state(q0);
  QuaternionMap<T> m(x.data() + 3);

  m = m * m;
  EXPECT_EQ(at_offset_3(x), q0 * q0);
  m = q0;
  m *= m;
  EXPECT_EQ(at_offset_3(x), q0 * q0);
  m = q0;
  m += m;
  EXPECT_EQ(at_offset_3(x), q0 + q0);
  QuaternionMap<T>& same = m;  // (spelled through a reference: Clang warns on a literal m -= m)
  m = q0;
  m -= same;
  EXPECT_EQ(at_offset_3(x), Quaternion<T>::zero());
  m = q0;
  m = same;  // self-assignment through the view
  EXPECT_EQ(at_offset_3(x), q0);
  m = m.conjugate() * m;
  EXPECT_EQ(at_offset_3(x), q0.conjugate() * q0);
  m = q0;
  m = m / m;
  EXPECT_EQ(at_offset_3(x), q0 / q0);

  // Overlapping views: shifted by one scalar. The assignment reads all four coefficients
  // before it writes any of them.
  m = q0;
  QuaternionMap<T> shifted(x.data() + 4);  // (x, y, z, x(7))
  const Quaternion<T> before = shifted;
  m = shifted;
  EXPECT_EQ(at_offset_3(x), before);
  m = q0;
  shifted = m;  // writes x(4..7) from x(3..6)
  EXPECT_EQ(Quaternion<T>(x(4), x(5), x(6), x(7)), q0);
  x = make_state(q0);  // restore (the views still point into x)
  m *= shifted;        // m ← m · shifted, operands overlap the destination
  EXPECT_EQ(at_offset_3(x), q0 * Quaternion<T>(q0.x(), q0.y(), q0.z(), T(-4)));
  expect_neighbours_untouched(x);
}

TYPED_TEST(Map, MixesWithOwningQuaternionsInEveryOperator) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> scalar(-4.0, 4.0);
  for (int n = 0; n < kRandomCases; ++n) {
    const Q p = random_quaternion<T>(rng), q = random_quaternion<T>(rng);
    const T s = static_cast<T>(scalar(rng));
    State<T> x = make_state(p);
    T block[4] = {q.w(), q.x(), q.y(), q.z()};
    const QuaternionMap<T> mp(x.data() + 3);  // a (const object of a) mutable view of p
    const QuaternionMap<const T> cq(block);   // a const view of q
    const QuaternionMap<T> mq(block);         // a mutable view of q

    // Binary operators, every pairing of view and value; the same code, so bit-identical.
    ASSERT_EQ(mp * q, p * q);
    ASSERT_EQ(p * cq, p * q);
    ASSERT_EQ(mp * cq, p * q);
    ASSERT_EQ(cq * mp, q * p);
    ASSERT_EQ(mp * mq, p * q);
    ASSERT_EQ(mp + q, p + q);
    ASSERT_EQ(p + cq, p + q);
    ASSERT_EQ(mp + cq, p + q);
    ASSERT_EQ(mp - q, p - q);
    ASSERT_EQ(p - cq, p - q);
    ASSERT_EQ(mp - cq, p - q);
    ASSERT_EQ(mp / q, p / q);
    ASSERT_EQ(p / cq, p / q);
    ASSERT_EQ(mp / cq, p / q);
    ASSERT_EQ(left_divide(mp, q), left_divide(p, q));
    ASSERT_EQ(left_divide(p, cq), left_divide(p, q));
    ASSERT_EQ(left_divide(mp, cq), left_divide(p, q));
    ASSERT_EQ(mp.dot(cq), p.dot(q));
    ASSERT_EQ(p.dot(cq), p.dot(q));
    ASSERT_EQ(cq.dot(p), q.dot(p));
    // Scalars, unary minus and the members.
    ASSERT_EQ(mp * s, p * s);
    ASSERT_EQ(s * cq, s * q);
    ASSERT_EQ(mp / s, p / s);
    ASSERT_EQ(-cq, -q);
    ASSERT_EQ(-mp, -p);
    ASSERT_EQ(mp.conjugate(), p.conjugate());
    ASSERT_EQ(cq.inverse(), q.inverse());
    ASSERT_EQ(cq.normalized(), q.normalized());
    ASSERT_EQ(mp.squared_norm(), p.squared_norm());
    ASSERT_EQ(cq.norm(), q.norm());
    // Comparisons in both directions.
    ASSERT_TRUE(mp == p && p == mp && cq == q && q == cq && mq == cq);
    ASSERT_FALSE(mp != p || cq != q);
    ASSERT_TRUE(mp != q && q != mp);
    ASSERT_TRUE(mp.is_approx(p) && p.is_approx(mp) && cq.is_approx(mq));
    ASSERT_EQ(is_finite(cq), true);
    ASSERT_EQ(is_unit(mp), is_unit(p));
    ASSERT_EQ(checked_normalized(cq), std::optional<Q>(q.normalized()));
    ASSERT_EQ(checked_inverse(mp), std::optional<Q>(p.inverse()));
    // Compound assignment into a view with a value or a view on the right.
    State<T> y = make_state(p);
    QuaternionMap<T> my(y.data() + 3);
    my *= cq;
    ASSERT_EQ(at_offset_3(y), p * q);
    my = mp;
    my += q;
    ASSERT_EQ(at_offset_3(y), p + q);
    my = p;
    my -= cq;
    ASSERT_EQ(at_offset_3(y), p - q);
    // And into a value with a view on the right.
    Q v = p;
    v *= cq;
    ASSERT_EQ(v, p * q);
    v = p;
    v += mq;
    ASSERT_EQ(v, p + q);
    v = mp;  // view → value
    ASSERT_EQ(v, p);
    expect_neighbours_untouched(x);
  }
}

}  // namespace
}  // namespace hamilton::test
