// Rotating vectors, many points, composition, the double cover and the lecture's statements
// about rotations (2.7.4), against Eigen and a long-double reference on the same inputs.
// Matrices: test_rotation_matrix.cpp; axis–angle and two vectors: test_rotation_axis_angle.cpp;
// autodiff: test_rotation_jet.cpp.
//
// Error budget used below (u = ε/2 the unit roundoff of T): an input quaternion is a long-double
// unit quaternion rounded to T, so | |q|² − 1 | ≤ ε (four relative errors ≤ u on squares summing
// to 1). rotate's matrix is I + |q|²(U − I) (U the rotation of q/|q|, ‖(U − I)v‖ ≤ 2|v|), so the
// non-unit input alone moves a rotated vector by ≤ 2ε|v|; the fast form's own rounding (each
// output is v + w t + r × t, three terms of size ≤ |v| after a few roundings each) adds ≤ 4ε|v|.

// This file checks the documented results for non-unit and zero quaternions (rotate, slerp),
// which the debug-mode unit check (detail/unit_check.hpp) would stop: it is off here.
#define HAMILTON_NO_UNIT_CHECK
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rotation_test_names.hpp"

namespace hamilton {
namespace {

template <class T>
class Rotation : public test::RotationSetsFixture<T> {};
#ifndef HAMILTON_ROTATION_SCALAR_TYPES
// float and double here; long double in test_rotation_long_double.cpp (a unit of its own for compile time; the test
// names are the same).
#define HAMILTON_ROTATION_SCALAR_TYPES float, double
#endif
using RotationScalarTypes = ::testing::Types<HAMILTON_ROTATION_SCALAR_TYPES>;
TYPED_TEST_SUITE(Rotation, RotationScalarTypes, test::ScalarNames);

template <class T>
Real rel_diff(const V3<T>& a, const V3R& b, Real scale) {
  return (a.template cast<Real>() - b).cwiseAbs().maxCoeff() / scale;
}

// --- rotate: against Eigen, the reference, the sandwich and the matrix ----------------------

TYPED_TEST(Rotation, RotateMatchesEigenTransformVector) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("rotate vs Eigen q*v, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const V3<T> a = rotate(q, v);
      const V3<T> b = to_eigen(q) * v;
      const Real e = (a - b).template cast<Real>().cwiseAbs().maxCoeff() / v.template cast<Real>().norm();
      err.add(e);
      // Same formula and operation order as Eigen's _transformVector: bitwise equal unless the
      // compiler contracts differently into FMAs (-march flags), which moves each output ≤ 2ε|v|.
      ASSERT_LE(e, tol<T>(2)) << q;
    }
  }
}

TYPED_TEST(Rotation, RotateAgainstLongDoubleReference) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("rotate vs long double R(q/|q|) v, ") + test::scalar_name<T>());
  MaxError<T> norm_err(std::string("| |rotate(q,v)| - |v| | / |v|, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const Real nv = v.template cast<Real>().norm();
      const V3R ref = test::reference_matrix(q) * v.template cast<Real>();
      const V3<T> r = rotate(q, v);
      const Real e = rel_diff(r, ref, nv);
      err.add(e);
      // 2ε from |q|² − 1 ≤ ε, ≤ 4ε rounding (file comment); for long double the reference's own
      // rounding (nine entries of ≤ 3 roundings, a division, a 3-term product: ≤ 4ε) adds.
      ASSERT_LE(e, tol<T>(6) + test::reference_slack<T>(4)) << q;
      const Real ne = std::abs(r.template cast<Real>().norm() - nv) / nv;
      norm_err.add(ne);
      ASSERT_LE(ne, tol<T>(6) + test::reference_slack<T>(4)) << q;  // one component of the same bound
    }
  }
}

TYPED_TEST(Rotation, SandwichFastFormAndMatrixAgree) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> sw(std::string("rotate_sandwich vs long double q v q*, ") + test::scalar_name<T>());
  MaxError<T> mv(std::string("to_rotation_matrix(q) v vs rotate(q, v), ") + test::scalar_name<T>());
  MaxError<T> fs(std::string("rotate vs rotate_sandwich, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const Real nv = v.template cast<Real>().norm();
      // The literal sandwich is |q|² R(q/|q|) v exactly; compare with that in long double.
      const V3R ref = q.template cast<Real>().squared_norm() * test::reference_matrix(q) * v.template cast<Real>();
      const V3<T> s = rotate_sandwich(q, v);
      const Real es = rel_diff(s, ref, nv);
      sw.add(es);
      // Two Hamilton products, each output a sum of four rounded products: ≤ 2ε|v| from the first,
      // carried and doubled by the second, ≤ 6ε in all (+ the long-double reference's ≤ 4ε).
      ASSERT_LE(es, tol<T>(6) + test::reference_slack<T>(4)) << q;
      const V3<T> f = rotate(q, v);
      const V3<T> m = to_rotation_matrix(q) * v;
      // The same matrix I + 2w[r]× + 2[r]×² evaluated two ways, each within 4ε|v| of it in rounding.
      const Real em = rel_diff(m, f.template cast<Real>(), nv);
      mv.add(em);
      ASSERT_LE(em, tol<T>(8)) << q;
      // Fast form vs sandwich: ≤ 6ε (rotate) + 6ε (sandwich) from the exact rotation, the |q|²
      // difference between them (≤ ε|v|) included in those.
      const Real ef = rel_diff(f, s.template cast<Real>(), nv);
      fs.add(ef);
      ASSERT_LE(ef, tol<T>(12)) << q;
    }
  }
}

TYPED_TEST(Rotation, RotateInverse) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> eig(std::string("rotate_inverse vs Eigen q.conjugate()*v, ") + test::scalar_name<T>());
  MaxError<T> rt(std::string("rotate_inverse(q, rotate(q, v)) - v, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const Real nv = v.template cast<Real>().norm();
      const V3<T> a = rotate_inverse(q, v);
      const Real e = rel_diff(a, (to_eigen(q).conjugate() * v).template cast<Real>(), nv);
      eig.add(e);
      ASSERT_LE(e, tol<T>(2)) << q;            // Eigen's formula on the conjugate: bitwise up to FMA contraction
      ASSERT_EQ(a, rotate(q.conjugate(), v));  // the definition, exactly (negation is exact)
      // (I + s²(Uᵀ − I))(I + s²(U − I)) = I + (s⁴ − s²)(2I − U − Uᵀ): ≤ 4ε|v| from |q|² − 1 ≤ ε,
      // plus the rounding of two rotations, ≤ 4ε|v| each.
      const Real er = rel_diff(rotate_inverse(q, rotate(q, v)), v.template cast<Real>(), nv);
      rt.add(er);
      ASSERT_LE(er, tol<T>(12)) << q;
    }
  }
}

TYPED_TEST(Rotation, RotateAcceptsExpressions) {
  using T = TypeParam;
  const Quaternion<T> q = Quaternion<T>(T(1), T(2), T(-1), T(0.5)).normalized();
  const V3<T> v(T(1), T(-2), T(3));
  Eigen::Matrix<T, 4, 1> buffer(T(9), v.x(), v.y(), v.z());
  EXPECT_EQ(rotate(q, buffer.template tail<3>()), rotate(q, v));
  EXPECT_EQ(rotate(q, Eigen::Map<const V3<T>>(buffer.data() + 1)), rotate(q, v));
  EXPECT_EQ(rotate(q, T(2) * v), rotate(q, V3<T>(T(2) * v)));
  EXPECT_EQ(rotate_inverse(q, v + v), rotate_inverse(q, V3<T>(v + v)));
}

// --- bad input and the non-unit behaviour documented in rotation.hpp ------------------------

TYPED_TEST(Rotation, NonUnitQuaternionGivesTheDocumentedMatrix) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const V3<T> v = test::random_vector<T>(rng);
    for (const T s : {T(0.5), T(1.001), T(3)}) {
      const Quaternion<T> q = u * s;
      // rotate(s·u, v) = v + s²(R(u)v − v): the matrix I + s²(U − I), not a rotation.
      const V3<T> expected = v + s * s * (rotate(u, v) - v);
      // Both sides are ≤ 6ε|v|(1 + s²) from the exact value; s² ≤ 9.
      EXPECT_LE((rotate(q, v) - expected).norm(), tol<T>(60) * v.norm()) << q;
      // The literal sandwich is s² times the rotation.
      EXPECT_LE((rotate_sandwich(q, v) - s * s * rotate(u, v)).norm(), tol<T>(60) * v.norm()) << q;
    }
  }
}

TYPED_TEST(Rotation, CheckedRotate) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Quaternion<T> q = Quaternion<T>(T(1), T(2), T(-1), T(0.5)).normalized();
  const V3<T> v(T(1), T(-2), T(3));
  const auto ok = checked_rotate(q, v);
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, rotate(q, v));
  EXPECT_FALSE(checked_rotate(q * T(1.001), v).has_value());          // not unit
  EXPECT_TRUE(checked_rotate(q * T(1.001), v, T(0.01)).has_value());  // within a caller's tolerance
  EXPECT_FALSE(checked_rotate(Quaternion<T>::zero(), v).has_value());
  EXPECT_FALSE(checked_rotate(Quaternion<T>(nan, T(0), T(0), T(0)), v).has_value());
  EXPECT_FALSE(checked_rotate(Quaternion<T>(T(1), inf, T(0), T(0)), v).has_value());
  EXPECT_FALSE(checked_rotate(q, V3<T>(T(1), nan, T(0))).has_value());
  EXPECT_FALSE(checked_rotate(q, V3<T>(inf, T(0), T(0))).has_value());
}

TYPED_TEST(Rotation, ZeroAndNanQuaternions) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const V3<T> v(T(1), T(-2), T(3));
  // Zero q: the fast form's matrix is I + 0·(…) = I (documented: not an error, not a rotation).
  EXPECT_EQ(rotate(Quaternion<T>::zero(), v), v);
  EXPECT_EQ(rotate_sandwich(Quaternion<T>::zero(), v), V3<T>::Zero());
  // NaN anywhere propagates to every output component.
  for (int k = 0; k < 4; ++k) {
    Quaternion<T> q(T(1), T(0), T(0), T(0));
    q.coeffs()(k) = nan;
    EXPECT_FALSE(rotate(q, v).allFinite()) << k;
    EXPECT_FALSE(rotate_inverse(q, v).allFinite()) << k;
  }
  EXPECT_TRUE(rotate(Quaternion<T>(), V3<T>(nan, T(0), T(0))).array().isNaN().any());
}

// --- many points ------------------------------------------------------------------------------

TYPED_TEST(Rotation, RotatePointsMatchesPerPointAndEigen) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> per(std::string("rotate_points vs rotate per point, ") + test::scalar_name<T>());
  MaxError<T> eig(std::string("rotate_points vs Eigen q.toRotationMatrix()*P, ") + test::scalar_name<T>());
  constexpr int kPoints = 100;
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    const std::size_t count = std::min<std::size_t>(set->size(), 1000);  // 1000 × 100 points per set
    for (std::size_t c = 0; c < count; ++c) {
      const Quaternion<T>& q = (*set)[c];
      Eigen::Matrix<T, 3, Eigen::Dynamic> p(3, kPoints);
      for (int i = 0; i < kPoints; ++i) p.col(i) = test::random_vector<T>(rng, 100.0);
      const Eigen::Matrix<T, 3, Eigen::Dynamic> out = rotate_points(q, p);
      const Eigen::Matrix<T, 3, Eigen::Dynamic> eigen = to_eigen(q).toRotationMatrix() * p;
      for (int i = 0; i < kPoints; ++i) {
        const Real n = p.col(i).template cast<Real>().norm();
        const Real e1 = rel_diff<T>(out.col(i), rotate(q, p.col(i)).template cast<Real>(), n);
        per.add(e1);
        ASSERT_LE(e1, tol<T>(8)) << q;  // the same matrix two ways, ≤ 4ε|p| rounding each
        // Eigen's matrix is bitwise ours; the products differ only in summation order (≤ 2ε|p|).
        const Real e2 = rel_diff<T>(out.col(i), eigen.col(i).template cast<Real>(), n);
        eig.add(e2);
        ASSERT_LE(e2, tol<T>(2)) << q;
      }
    }
  }
}

TYPED_TEST(Rotation, RotatePointsShapesViewsAndInPlace) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
  Eigen::Matrix<T, 3, 8> fixed;
  for (int i = 0; i < 8; ++i) fixed.col(i) = test::random_vector<T>(rng);
  // Fixed N stays fixed (no allocation), and every column is R p.
  const auto fixed_out = rotate_points(q, fixed);
  static_assert(std::is_same_v<std::decay_t<decltype(fixed_out)>, Eigen::Matrix<T, 3, 8>>);
  const Eigen::Matrix<T, 3, 3> r = to_rotation_matrix(q);
  for (int i = 0; i < 8; ++i) EXPECT_LE((fixed_out.col(i) - r * fixed.col(i)).norm(), tol<T>(2) * fixed.col(i).norm());

  // A Map over a padded x y z _ buffer, out into the top rows of a homogeneous 4×N matrix.
  std::vector<T> buffer(4 * 8, T(7));
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k) buffer[static_cast<std::size_t>(4 * i + k)] = fixed(k, i);
  const Eigen::Map<const Eigen::Matrix<T, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<4>> mapped(buffer.data(), 3, 8);
  Eigen::Matrix<T, 4, Eigen::Dynamic> homogeneous = Eigen::Matrix<T, 4, Eigen::Dynamic>::Ones(4, 8);
  rotate_points_into(q, mapped, homogeneous.template topRows<3>());
  EXPECT_TRUE((homogeneous.template topRows<3>() == fixed_out));
  EXPECT_TRUE((homogeneous.row(3).array() == T(1)).all());  // the fourth row untouched

  // In place.
  Eigen::Matrix<T, 3, Eigen::Dynamic> inplace = fixed;
  rotate_points_into(q, inplace, inplace);
  EXPECT_TRUE((inplace == fixed_out));

  // Below the break-even (N < 3) the per-point fast form: bitwise rotate().
  for (const int n : {1, 2}) {
    const Eigen::Matrix<T, 3, Eigen::Dynamic> few = fixed.leftCols(n);
    const Eigen::Matrix<T, 3, Eigen::Dynamic> few_out = rotate_points(q, few);
    for (int i = 0; i < n; ++i) EXPECT_EQ(few_out.col(i), rotate(q, few.col(i))) << n;
    Eigen::Matrix<T, 3, Eigen::Dynamic> few_inplace = few;
    rotate_points_into(q, few_inplace, few_inplace);
    EXPECT_TRUE((few_inplace == few_out)) << n;
  }

  // An expression (evaluated by the Ref), and zero points.
  const Eigen::Matrix<T, 3, Eigen::Dynamic> twice = rotate_points(q, T(2) * fixed);
  EXPECT_TRUE((twice == T(2) * fixed_out));  // ×2 is exact
  const Eigen::Matrix<T, 3, Eigen::Dynamic> none(3, 0);
  EXPECT_EQ(rotate_points(q, none).cols(), 0);
}

// --- composition (2.7.4 "Composite Rotations") ---------------------------------------------

TYPED_TEST(Rotation, CompositionOfOperationsEqualsMultiplication) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("rotate(p q, v) vs rotate(p, rotate(q, v)), ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const Real nv = v.template cast<Real>().norm();
      // Left: p q has |pq|² − 1 ≤ 2ε (inputs) + 2ε (product rounding), i.e. ≤ 8ε|v| through
      // I + |pq|²(U − I), plus 4ε rotation rounding. Right: two rotations, ≤ 6ε|v| each.
      const Real e = rel_diff<T>(rotate(p * q, v), rotate(p, rotate(q, v)).template cast<Real>(), nv);
      err.add(e);
      ASSERT_LE(e, tol<T>(24)) << p << " " << q;
    }
  }
}

TYPED_TEST(Rotation, ConjugateOfAProductWorksLikeMatrices) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> conj(std::string("(p q)* vs q* p*, ") + test::scalar_name<T>());
  MaxError<T> mats(std::string("R(p q) vs R(p) R(q), ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
      // The same four products per component, summed in another order: ≤ 3 roundings of terms ≤ 1.
      const Real ec = static_cast<Real>(test::max_abs_diff((p * q).conjugate(), q.conjugate() * p.conjugate()));
      conj.add(ec);
      ASSERT_LE(ec, tol<T>(3)) << p << " " << q;
      // R(p q) = R(p) R(q). Each factor's entries are within 4ε of its exact rotation (2ε from
      // |q|² − 1 ≤ ε through I + |q|²(U − I), 2ε rounding), so R(p)R(q) is within 4ε + 4ε + 2ε
      // (product rounding); R(pq) within 8ε (|pq|² − 1 ≤ 4ε) + 2ε: ≤ 20ε apart.
      const Eigen::Matrix<T, 3, 3> a = to_rotation_matrix(p * q);
      const Eigen::Matrix<T, 3, 3> b = to_rotation_matrix(p) * to_rotation_matrix(q);
      const Real em = (a - b).template cast<Real>().cwiseAbs().maxCoeff();
      mats.add(em);
      ASSERT_LE(em, tol<T>(20)) << p << " " << q;
    }
  }
}

TYPED_TEST(Rotation, RelativeRotationBetweenAttitudes) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("q_na (q_na* q_nb) vs q_nb, ") + test::scalar_name<T>());
  for (int i = 0; i < test::kRandomCases; ++i) {
    const Quaternion<T> q_na = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> q_nb = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> q_ab = relative_rotation(q_na, q_nb);
    ASSERT_EQ(q_ab, q_na.conjugate() * q_nb);
    // q_na q_na* q_nb = |q_na|² q_nb: ≤ ε from |q_na|² − 1, two products ≤ 2ε each.
    const Real e = static_cast<Real>(test::max_abs_diff(q_na * q_ab, q_nb));
    err.add(e);
    ASSERT_LE(e, tol<T>(6));
    // v_a = q_ab v_b, and through the navigation frame: v_a = q_na* (q_nb v_b).
    const V3<T> v_b = test::random_vector<T>(rng);
    ASSERT_LE((rotate(q_ab, v_b) - rotate_inverse(q_na, rotate(q_nb, v_b))).norm(), tol<T>(24) * v_b.norm());
    // Its angle is the angular distance of the two attitudes.
    ASSERT_LE(std::abs(static_cast<Real>(angular_distance(q_na, q_nb)) - static_cast<Real>(to_axis_angle(q_ab).angle)),
              tol<T>(16));
  }
}

// --- the lecture's statements -----------------------------------------------------------------

TYPED_TEST(Rotation, RealVectorsAreJustPureQuaternions) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("real part of q (0 + v) q*, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const V3<T> v = test::random_vector<T>(rng, 10.0);
      const Quaternion<T> x = Quaternion<T>::pure(v);
      ASSERT_EQ(x, Quaternion<T>(T(0), v.x(), v.y(), v.z()));  // 0 + xi + yj + zk
      const Quaternion<T> xp = q * x * q.conjugate();
      // The sandwich of a pure quaternion is pure: its real part is 0 up to rounding, which is
      // the cancellation of two products of size ≤ |v| with ≤ 3ε error each.
      const Real e = std::abs(static_cast<Real>(xp.w())) / v.template cast<Real>().norm();
      err.add(e);
      ASSERT_LE(e, tol<T>(6)) << q;
      ASSERT_EQ(xp.vec(), rotate_sandwich(q, v));
    }
  }
}

TYPED_TEST(Rotation, QuaternionsAreNotUniqueForARotation) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      // Products of two negated numbers are exact: −q gives bitwise the same matrix and vectors.
      ASSERT_EQ(to_rotation_matrix(q), to_rotation_matrix(-q)) << q;
      const V3<T> v = test::random_vector<T>(rng);
      ASSERT_EQ(rotate(q, v), rotate(-q, v)) << q;
      ASSERT_TRUE(same_rotation(q, -q)) << q;
      // angle of q* (−q) = −|q|²: the vector part is rounding (≤ 2ε), so the angle is ≤ 4ε.
      ASSERT_LE(angular_distance(q, -q), tol<T>(4)) << q;
      ASSERT_EQ(canonical(q), canonical(-q)) << q;
    }
  }
}

// --- double cover: canonical, angular_distance, same_rotation --------------------------------

TYPED_TEST(Rotation, CanonicalSignAndTieRule) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  EXPECT_EQ(canonical(Q(T(-0.5), T(0.5), T(-0.5), T(0.5))), Q(T(0.5), T(-0.5), T(0.5), T(-0.5)));
  EXPECT_EQ(canonical(Q(T(0.5), T(-0.5), T(-0.5), T(-0.5))), Q(T(0.5), T(-0.5), T(-0.5), T(-0.5)));
  EXPECT_EQ(canonical(Q(T(0), T(-1), T(2), T(3))), Q(T(0), T(1), T(-2), T(-3)));  // first non-zero: x
  EXPECT_EQ(canonical(Q(T(0), T(0), T(-1), T(0))), Q(T(0), T(0), T(1), T(0)));    // then y
  EXPECT_EQ(canonical(Q(T(0), T(0), T(0), T(-1))), Q(T(0), T(0), T(0), T(1)));    // then z
  EXPECT_EQ(canonical(Q(T(0), T(0), T(1), T(-1))), Q(T(0), T(0), T(1), T(-1)));   // already
  EXPECT_EQ(canonical(Q(T(-1), T(0), T(0), T(0))), Q::identity());
  EXPECT_EQ(canonical(Q::zero()), Q::zero());
  EXPECT_EQ(canonical(Q(-T(0), T(1), T(0), T(0))), Q(T(0), T(1), T(0), T(0)));  // −0 counts as 0
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(std::isnan(canonical(Q(nan, T(1), T(0), T(0))).w()));
  // On every test rotation: ±q, w ≥ 0, idempotent, the tie rule when w = 0.
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Q c = canonical(q);
      ASSERT_TRUE(c == q || c == -q) << q;
      ASSERT_GE(c.w(), T(0)) << q;
      ASSERT_EQ(canonical(c), c) << q;
      if (c.w() == T(0)) {
        const T first = c.x() != T(0) ? c.x() : (c.y() != T(0) ? c.y() : c.z());
        ASSERT_GT(first, T(0)) << q;
      }
    }
  }
}

TYPED_TEST(Rotation, AngularDistanceAgainstReferenceAndEigen) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> ref_err(std::string("angular_distance vs long double, ") + test::scalar_name<T>());
  MaxError<T> eig_err(std::string("angular_distance vs Eigen angularDistance, ") + test::scalar_name<T>());
  MaxError<T> small_err(std::string("angular_distance(p, p dq), angle <= 1e-6, vs long double, ") +
                        test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
      const auto pr = p.template cast<Real>(), qr = q.template cast<Real>();
      const auto d = pr.conjugate() * qr;
      const Real ref = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
      // p* q in T: each component ≤ 2ε absolute (four products of unit-sized numbers); the angle
      // 2 atan2(n, |w|) has derivative ≤ 2 in n and w (n² + w² ≈ 1): ≤ 8ε, plus 2ε for atan2/norm.
      const Real e = std::abs(static_cast<Real>(angular_distance(p, q)) - ref);
      ref_err.add(e);
      ASSERT_LE(e, tol<T>(10)) << p << " " << q;
      // Eigen computes the angle of p q* (the same angle for unit p, q): both ≤ 10ε from it.
      const Real ee = std::abs(static_cast<Real>(angular_distance(p, q)) -
                               static_cast<Real>(to_eigen(p).angularDistance(to_eigen(q))));
      eig_err.add(ee);
      ASSERT_LE(ee, tol<T>(20)) << p << " " << q;
      // Symmetric (|vec| and |w| of q* p are those of p* q up to the order of the sums).
      ASSERT_LE(std::abs(angular_distance(p, q) - angular_distance(q, p)), tol<T>(8));
    }
  }
  // Small distances: q = p ⊗ δq with δ ≤ 1e-6 (the near-identity set), accurate in absolute terms
  // where acos(|p · q|) would be off by ~√ε.
  for (const auto& dq : this->sets().near_identity) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> q = (p.template cast<Real>() * dq.template cast<Real>()).template cast<T>();
    const auto d = p.template cast<Real>().conjugate() * q.template cast<Real>();
    const Real ref = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
    const Real e = std::abs(static_cast<Real>(angular_distance(p, q)) - ref);
    small_err.add(e);
    ASSERT_LE(e, tol<T>(10)) << p << " " << q;  // the bound above
  }
}

TYPED_TEST(Rotation, AtanFormIsAccurateWhereAcosIsNot) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  // At an angle of 16√ε, acos(|p·q|) has error ≈ 4ε/sin(θ/2) ≈ √ε/2 ≫ ε; angular_distance stays
  // within its 10ε bound. The largest acos error over the cases shows the difference.
  const Real angle = 16 * std::sqrt(static_cast<Real>(eps<T>()));
  Real worst_acos = 0;
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
    const auto n = test::random_unit_vector<Real>(rng);
    const Quaternion<T> q = (p.template cast<Real>() * test::axis_angle_quaternion<Real>(n, angle)).template cast<T>();
    const auto d = p.template cast<Real>().conjugate() * q.template cast<Real>();
    const Real ref = 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
    using std::acos;
    const T dot = std::abs(p.dot(q));
    const Real via_acos = 2 * static_cast<Real>(acos(dot < T(1) ? dot : T(1)));
    worst_acos = std::max(worst_acos, std::abs(via_acos - ref));
    ASSERT_LE(std::abs(static_cast<Real>(angular_distance(p, q)) - ref), tol<T>(10));
  }
  EXPECT_GT(worst_acos, 100 * static_cast<Real>(eps<T>()));
}

TYPED_TEST(Rotation, SameRotation) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T tol_rad = Eigen::NumTraits<T>::dummy_precision();
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const auto n = test::random_unit_vector<Real>(rng);
    const auto turn = [&](Real angle) {
      return (q.template cast<Real>() * test::axis_angle_quaternion<Real>(n, angle)).template cast<T>();
    };
    EXPECT_TRUE(same_rotation(q, q));
    EXPECT_TRUE(same_rotation(q, -q));
    EXPECT_TRUE(same_rotation(q, q * T(3)));                                           // scale does not matter
    EXPECT_TRUE(same_rotation(q, turn(0.25L * static_cast<Real>(tol_rad)), tol_rad));  // inside the tolerance
    EXPECT_FALSE(same_rotation(q, turn(4.0L * static_cast<Real>(tol_rad)), tol_rad));  // outside it
    EXPECT_TRUE(same_rotation(q, -turn(0.1L), T(0.11)));
    EXPECT_FALSE(same_rotation(q, -turn(0.1L), T(0.09)));
    EXPECT_FALSE(same_rotation(q, Quaternion<T>::zero()));
    EXPECT_FALSE(same_rotation(Quaternion<T>::zero(), Quaternion<T>::zero()));
    EXPECT_FALSE(same_rotation(q, Quaternion<T>(nan, T(0), T(0), T(0))));
  }
}

}  // namespace
}  // namespace hamilton
