// rotation.hpp with ceres::Jet scalars: everything compiles for autodiff, and the derivatives
// are right, checked against closed forms along one-parameter families of rotations
// q(θ) = cos(θ/2) + n̂ sin(θ/2), dq/dθ = ½ q ⊗ (0, n̂) = (−½ sin(θ/2), ½ n̂ cos(θ/2)), and against
// central differences in long double where there is no closed form (the nearest rotation off
// the rotation manifold). Every Shepperd branch of from_rotation_matrix and both forms of
// from_two_vectors are exercised.

#include <gtest/gtest.h>

#if HAMILTON_HAVE_CERES_JET

#include <ceres/jet.h>

#include <cmath>
#include <random>

#include <Eigen/Core>

#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using J = ceres::Jet<double, 1>;
using test::tol;

/// A jet holding θ with dθ/dθ = 1.
J variable(double theta) { return J(theta, 0); }

Eigen::Matrix<J, 3, 1> constant(const Eigen::Vector3d& v) { return v.cast<J>(); }

/// q(θ) about the unit n and its derivative, in closed form.
Quaternion<double> q_of(const Eigen::Vector3d& n, double theta) {
  return Quaternion<double>(std::cos(theta / 2), std::sin(theta / 2) * n);
}
Quaternion<double> dq_of(const Eigen::Vector3d& n, double theta) {
  return Quaternion<double>(-std::sin(theta / 2) / 2, std::cos(theta / 2) / 2 * n);
}

double value_diff(const Quaternion<J>& q, const Quaternion<double>& r) {
  return std::max(
      {std::abs(q.w().a - r.w()), std::abs(q.x().a - r.x()), std::abs(q.y().a - r.y()), std::abs(q.z().a - r.z())});
}
double derivative_diff(const Quaternion<J>& q, const Quaternion<double>& d) {
  return std::max({std::abs(q.w().v[0] - d.w()), std::abs(q.x().v[0] - d.x()), std::abs(q.y().v[0] - d.y()),
                   std::abs(q.z().v[0] - d.z())});
}

class RotationJet : public ::testing::Test {
 protected:
  std::mt19937_64 rng_ = test::make_rng();
  Eigen::Vector3d random_axis() { return test::random_unit_vector<double>(rng_); }
  double random_angle(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
};

// Derivatives below are sums of a handful of products of unit-sized terms: a few ε each; 16ε
// leaves room for sin/cos (1 ulp) and the chained normalisations.
constexpr double kDerivTol = 16;

TEST_F(RotationJet, FromAxisAngle) {
  SCOPED_TRACE(test::seed_trace());
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n = random_axis();
    const double theta = random_angle(-3.1, 3.1);
    const Quaternion<J> q = from_axis_angle(constant(n), variable(theta));
    ASSERT_LE(value_diff(q, q_of(n, theta)), tol<double>(4));
    ASSERT_LE(derivative_diff(q, dq_of(n, theta)), tol<double>(kDerivTol));
  }
  // Through the normalisation: d/dt of â(t) for axis a + t e is (I − ââᵀ) e / |a|.
  const Eigen::Vector3d a(1, -2, 2), e(0.3, 0.1, -0.7);  // |a| = 3
  Eigen::Matrix<J, 3, 1> axis = constant(a);
  for (int k = 0; k < 3; ++k) axis(k).v[0] = e(k);
  const Quaternion<J> q = from_axis_angle(axis, J(1.0));
  const Eigen::Vector3d ahat = a / 3;
  const Eigen::Vector3d dhat = (e - ahat * ahat.dot(e)) / 3;
  EXPECT_NEAR(q.w().v[0], 0, tol<double>(1));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(q.vec()(k).v[0], std::sin(0.5) * dhat(k), tol<double>(kDerivTol));
}

TEST_F(RotationJet, RotateAndMatrix) {
  SCOPED_TRACE(test::seed_trace());
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n = random_axis();
    const double theta = random_angle(-3.1, 3.1);
    const Eigen::Vector3d v = test::random_vector<double>(rng_, 2.0);
    const Quaternion<J> q = from_axis_angle(constant(n), variable(theta));
    // d/dθ R(θ) v = n × R(θ) v, for every way of applying the rotation.
    const Eigen::Vector3d rv = rotate(q_of(n, theta), v);
    const Eigen::Vector3d expected = n.cross(rv);
    const Eigen::Matrix<J, 3, 1> a = rotate(q, constant(v));
    const Eigen::Matrix<J, 3, 1> b = to_rotation_matrix(q) * constant(v);
    const Eigen::Matrix<J, 3, 1> c = rotate_inverse(q.conjugate(), constant(v));
    Eigen::Matrix<J, 3, Eigen::Dynamic> points(3, 1);
    points.col(0) = constant(v);
    const Eigen::Matrix<J, 3, Eigen::Dynamic> d = rotate_points(q, points);
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(a(k).v[0], expected(k), tol<double>(kDerivTol) * 2) << k;
      ASSERT_NEAR(b(k).v[0], expected(k), tol<double>(kDerivTol) * 2) << k;
      ASSERT_NEAR(c(k).v[0], expected(k), tol<double>(kDerivTol) * 2) << k;
      ASSERT_NEAR(d(k, 0).v[0], expected(k), tol<double>(kDerivTol) * 2) << k;
    }
  }
}

TEST_F(RotationJet, FromRotationMatrixEveryBranch) {
  SCOPED_TRACE(test::seed_trace());
  // Largest component w (small θ), x, y or z (θ near π about an axis near x, y or z).
  const Eigen::Vector3d near_axes[3] = {Eigen::Vector3d(0.9, 0.3, -0.3).normalized(),
                                        Eigen::Vector3d(0.2, -0.9, 0.3).normalized(),
                                        Eigen::Vector3d(-0.3, 0.2, 0.9).normalized()};
  for (int i = 0; i < 1000; ++i) {
    const int branch = i % 4;
    const Eigen::Vector3d n = branch == 0 ? random_axis() : near_axes[branch - 1];
    const double theta = branch == 0 ? random_angle(0.01, 1.5) : random_angle(2.8, 3.1);
    const Quaternion<J> q = from_axis_angle(constant(n), variable(theta));
    const Quaternion<J> back = from_rotation_matrix(to_rotation_matrix(q));
    ASSERT_LE(value_diff(back, q_of(n, theta)), tol<double>(8)) << branch;  // θ < π: already canonical
    ASSERT_LE(derivative_diff(back, dq_of(n, theta)), tol<double>(kDerivTol)) << branch;
    // The nearest rotation of an exact rotation moves along the same curve.
    const Quaternion<J> nearest = nearest_rotation_quaternion(to_rotation_matrix(q));
    ASSERT_LE(value_diff(nearest, q_of(n, theta)), tol<double>(8)) << branch;
    ASSERT_LE(derivative_diff(nearest, dq_of(n, theta)), tol<double>(kDerivTol)) << branch;
  }
}

TEST_F(RotationJet, NearestRotationOffTheManifoldMatchesCentralDifferences) {
  SCOPED_TRACE(test::seed_trace());
  for (int i = 0; i < 200; ++i) {
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng_);
    Eigen::Matrix3d a = to_rotation_matrix(q), e;
    for (int k = 0; k < 9; ++k) {
      a(k) += random_angle(-1e-2, 1e-2);  // a drifted matrix
      e(k) = random_angle(-1, 1);         // a direction of change
    }
    Eigen::Matrix<J, 3, 3> aj = a.cast<J>();
    for (int k = 0; k < 9; ++k) aj(k).v[0] = e(k);
    const Quaternion<J> h = nearest_rotation_quaternion(aj);
    // Central difference in long double: step 1e-6, truncation ~1e-12 · |d³q|, rounding 1e-19/1e-6.
    const long double step = 1e-6L;
    const Eigen::Matrix<long double, 3, 3> al = a.cast<long double>(), el = e.cast<long double>();
    const Quaternion<long double> plus = nearest_rotation_quaternion(Eigen::Matrix<long double, 3, 3>(al + step * el));
    const Quaternion<long double> minus = nearest_rotation_quaternion(Eigen::Matrix<long double, 3, 3>(al - step * el));
    const auto fd = ((plus - minus) / (2 * step)).cast<double>();
    ASSERT_LE(derivative_diff(h, fd), 1e-9);  // the difference quotient's own error, ≈ 1e-12
  }
}

TEST_F(RotationJet, AxisAngleAndDistance) {
  SCOPED_TRACE(test::seed_trace());
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n = random_axis();
    const double theta = random_angle(1e-3, 3.1);
    const Quaternion<J> q = from_axis_angle(constant(n), variable(theta));
    const AxisAngle<J> aa = to_axis_angle(q);
    ASSERT_NEAR(aa.angle.a, theta, tol<double>(8));
    ASSERT_NEAR(aa.angle.v[0], 1.0, tol<double>(kDerivTol) / theta);  // dθ/dθ; 1/θ from |q⃗| ≈ θ/2
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(aa.axis(k).v[0], 0.0, tol<double>(kDerivTol) / theta);  // the axis is fixed
    // The angular distance from a fixed p to p ⊗ q(θ) grows at rate 1.
    const Quaternion<double> p = test::random_unit_quaternion<double>(rng_);
    const J d = angular_distance(p.cast<J>(), p.cast<J>() * q);
    ASSERT_NEAR(d.v[0], 1.0, tol<double>(kDerivTol) / theta);
  }
}

TEST_F(RotationJet, FromTwoVectorsBothForms) {
  SCOPED_TRACE(test::seed_trace());
  for (int i = 0; i < 1000; ++i) {
    // b(θ) = R(n, θ) a with n ⟂ a: the minimal rotation is q(θ) about n.
    const Eigen::Vector3d a = test::random_unit_vector<double>(rng_);
    const Eigen::Vector3d n = a.cross(random_axis()).normalized();
    const bool near_antiparallel = i % 2 == 1;  // θ > 151°: the 2|c|²/(d·d) form
    const double theta = near_antiparallel ? random_angle(2.7, 3.1) : random_angle(0.01, 2.5);
    const Quaternion<J> qt = from_axis_angle(constant(n), variable(theta));
    const Eigen::Matrix<J, 3, 1> b = J(2.5) * rotate(qt, constant(a));  // any length
    const Quaternion<J> q = from_two_vectors(constant(a), b);
    // Near antiparallel the plane of a and b, hence the axis, is known only to the rounding of b
    // divided by |h| = 2 cos(θ/2); the derivative is evaluated at that perturbed point, where the
    // second derivative is of order 1/|h|²: the tolerances scale with 1/cos and 1/cos².
    const double c = std::cos(theta / 2);
    ASSERT_LE(value_diff(q, q_of(n, theta)), tol<double>(8) / c) << theta;
    ASSERT_LE(derivative_diff(q, dq_of(n, theta)), tol<double>(kDerivTol) / (c * c)) << theta;
  }
}

TEST_F(RotationJet, EverythingElseCompiles) {
  const Quaternion<J> q = from_axis_angle(constant(Eigen::Vector3d::UnitZ()), variable(0.5));
  const Eigen::Matrix<J, 3, 1> v = constant(Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(checked_rotate(q, v).has_value());
  EXPECT_TRUE(checked_from_axis_angle(v, J(1.0)).has_value());
  EXPECT_TRUE(checked_to_axis_angle(q).has_value());
  EXPECT_TRUE(checked_from_two_vectors(v, rotate(q, v)).has_value());
  EXPECT_TRUE(checked_from_rotation_matrix(to_rotation_matrix(q)).ok());
  EXPECT_TRUE(same_rotation(q, -q));
  EXPECT_EQ(canonical(-q), q);
  const Quaternion<J> r = relative_rotation(q, q);
  EXPECT_NEAR(r.w().a, 1.0, tol<double>(2));
  EXPECT_NEAR(r.w().v[0], 0.0, tol<double>(2));  // d/dθ of q* q = 1
  const Eigen::Matrix<J, 3, 1> sw = rotate_sandwich(q, v), fast = rotate(q, v);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sw(k).a, fast(k).a, tol<double>(16));
    EXPECT_NEAR(sw(k).v[0], fast(k).v[0], tol<double>(16));
  }
}

}  // namespace
}  // namespace hamilton

#else
TEST(RotationJet, SkippedWithoutCeres) { GTEST_SKIP() << "ceres/jet.h not found"; }
#endif
