// The SE(3) exponential and logarithm, pose integration and screw interpolation
// (se3_exponential.hpp); RigidTransform itself is tested in test_rigid_transform.cpp.
//
// References are computed in long double on the T-rounded inputs: 4×4 homogeneous matrix
// products, Eigen::Isometry3 products, and for exp the matrix exponential of the 4×4 twist
// matrix [[φ]× ρ; 0 0] (Eigen's unsupported MatrixFunctions, Padé in long double), so the
// closed form is checked against an independent method.
// Error units: rotations as max |R − R_ref| entry-wise (= coefficient error of q after sign
// alignment, ×2), translations relative to the scale of the inputs (|t_a| + |t_b| or |ρ|, ≥ 1),
// both in ε of T.
//
// Tolerance model (u = ε/2): the quaternion product q_a q_b has ≤ 4 terms per component, error
// ≤ γ₄ ≈ 2ε; rotate()'s fast form adds ≈ 6ε relative to |t_b|; to_rotation_matrix 4ε; hence
// composition k = 10 (rotation) and 10 (translation). Exp/log: to_rotation_vector ≤ 3ε (README),
// V(φ)ρ: two cross products (3ε each, relative to θ|ρ| and θ²|ρ|), A, B to ≈ 3ε, the sum ≈ 4ε,
// the trig branch of B adds ≈ 1ε|ρ| (θ − sin θ rounding) → k = 16 for translations, 8 for
// rotations. These are bounds with margin; the measured worst values are printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/rigid_transform.hpp"
#include "hamilton/rigid_transform_map.hpp"
#include "hamilton/se3_exponential.hpp"
#include "eigen_reference.hpp"
#include "test_support.hpp"
#include "transform_support.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

// The library's debug-mode unit check (detail/config.hpp) aborts on a non-unit rotation; the
// Release behaviour for one is tested only when it is off.
#if defined(HAMILTON_UNIT_CHECK_ENABLED)
#if HAMILTON_UNIT_CHECK_ENABLED
#define RIGID_TEST_UNIT_CHECK 1
#endif
#endif

namespace hamilton {
namespace {

using test::random_transform;
using test::tol;
using Real = long double;
using V3R = Eigen::Matrix<Real, 3, 1>;
using M4R = Eigen::Matrix<Real, 4, 4>;

using test::print_max;
using test::rotation_error;
using test::to_h_real;
using test::translation_error;

template <class T>
class RigidTransformTyped : public ::testing::Test {};
TYPED_TEST_SUITE(RigidTransformTyped, test::ScalarTypes, test::ScalarNames);

// --- SE(3) exponential ---------------------------------------------------------------------

/// exp of the 4×4 twist matrix in long double (Padé, independent of the closed form).
M4R expm_reference(const Eigen::Matrix<Real, 6, 1>& xi) {
  M4R X = M4R::Zero();
  const V3R phi = xi.tail<3>();
  X(0, 1) = -phi.z();
  X(0, 2) = phi.y();
  X(1, 0) = phi.z();
  X(1, 2) = -phi.x();
  X(2, 0) = -phi.y();
  X(2, 1) = phi.x();
  X.topRightCorner<3, 1>() = xi.head<3>();
  return test::eigen_matrix_exp(X);
}

/// The twist (ρ, φ) by coefficients.
template <class T>
Twist<T> make_twist(const Vector3<T>& rho, const Vector3<T>& phi) {
  Twist<T> xi;
  for (int k = 0; k < 3; ++k) {
    xi(k) = rho(k);
    xi(k + 3) = phi(k);
  }
  return xi;
}

/// Twists with θ spread over (0, π): log-uniform in [1e-12, 1e-2], uniform in [0, π), and π − δ.
template <class T, class Rng>
Twist<T> random_twist(Rng& rng, int i) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double theta;
  switch (i % 4) {
    case 0: theta = std::pow(10.0, -12.0 + 10.0 * u(rng)); break;
    case 1: theta = 3.14159265358979 * u(rng); break;
    case 2: theta = 3.14159265358979 - std::pow(10.0, -8.0 + 7.0 * u(rng)); break;
    default: theta = 0.5 * u(rng); break;  // around the series limits
  }
  const Eigen::Vector3d n = test::random_unit_vector<double>(rng);
  return make_twist<T>(test::random_vector<T>(rng, 5.0), (theta * n).cast<T>());
}

TYPED_TEST(RigidTransformTyped, ExpMatchesMatrixExponentialAndLogInverts) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_r = 0, worst_t = 0, worst_log = 0, worst_rt = 0;
  const int n = std::is_same_v<T, long double> ? 2000 : 8000;  // expm in long double is the cost
  for (int i = 0; i < n; ++i) {
    const Twist<T> xi = random_twist<T>(rng, i);
    const Real scale = xi.template head<3>().template cast<Real>().norm();
    const M4R ref = expm_reference(xi.template cast<Real>());
    const RigidTransform<T> X = from_twist(xi);
    const M4R h = to_h_real(X);
    worst_r = std::max(worst_r, rotation_error<T>(h, ref));
    worst_t = std::max(worst_t, translation_error<T>(h, ref, scale));
    // log: the twist back (θ < π, so unique); error relative to |ξ|.
    const Twist<T> back = to_twist(X);
    // Only below π: in float π − δ may round above π, where log is the principal branch (−(2π − θ) n̂).
    if (xi.template tail<3>().template cast<Real>().norm() < Real(3.14159265358979323846L) * (Real(1) - Real(test::eps<T>())))
      worst_log = std::max(worst_log, (back - xi).template cast<Real>().norm() /
                                        std::max(Real(1), xi.template cast<Real>().norm()) / Real(test::eps<T>()));
    // exp ∘ log on random transforms.
    const auto Y = random_transform<T>(rng, 5.0);
    const M4R hy = to_h_real(from_twist(to_twist(Y)));
    const M4R ry = to_h_real(Y);
    worst_rt = std::max({worst_rt, rotation_error<T>(hy, ry), translation_error<T>(hy, ry, Real(Y.translation().norm()))});
  }
  print_max<T>("from_twist rotation vs expm", worst_r);
  print_max<T>("from_twist translation vs expm (rel. |rho|)", worst_t);
  print_max<T>("to_twist(from_twist(xi)) - xi (rel. |xi|)", worst_log);
  print_max<T>("from_twist(to_twist(T)) vs T", worst_rt);
  EXPECT_LE(worst_r, 8);   // see the tolerance model
  EXPECT_LE(worst_t, 16);
  // log: to_rotation_vector ≤ 3ε (README), then V⁻¹ t as V ρ above, on exp's own rounding.
  EXPECT_LE(worst_log, 16);
  EXPECT_LE(worst_rt, 16);
  // Exact values.
  EXPECT_EQ(from_twist(Twist<T>::Zero()).coeffs(), RigidTransform<T>().coeffs());
  Twist<T> pure_translation;
  pure_translation << T(1), T(-2), T(3), T(0), T(0), T(0);
  EXPECT_EQ(from_twist(pure_translation).translation(), Vector3<T>(T(1), T(-2), T(3)));
  EXPECT_EQ(to_twist(from_twist(pure_translation)), pure_translation);
}

TYPED_TEST(RigidTransformTyped, PoseIntegrationAndScrewInterpolation) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_int = 0, worst_end = 0, worst_speed = 0;
  for (int i = 0; i < 200; ++i) {
    // A constant body twist integrated in 100 steps equals one step of the whole twist.
    const Twist<T> xi = make_twist<T>(test::random_vector<T>(rng, 2.0), test::random_vector<T>(rng, 1.0));
    RigidTransform<T> X = random_transform<T>(rng, 2.0);
    const RigidTransform<T> X0 = X;
    const Twist<T> step = xi / T(100);
    for (int k = 0; k < 100; ++k) X = right_plus(X, step);
    const M4R ref = to_h_real(X0) * expm_reference(xi.template cast<Real>());
    worst_int = std::max({worst_int, rotation_error<T>(to_h_real(X), ref), translation_error<T>(to_h_real(X), ref, Real(4))});
    // sclerp: endpoints and constant twist: right_minus(sclerp(s + h), sclerp(s)) = h log(a⁻¹ b).
    const auto a = random_transform<T>(rng, 2.0), b = random_transform<T>(rng, 2.0);
    EXPECT_EQ(sclerp(a, b, T(0)).coeffs(), a.coeffs());
    EXPECT_EQ(sclerp(a, b, T(1)).coeffs(), b.coeffs());  // both ends exact
    // Next to the end: within the log/exp rounding.
    const auto e = sclerp(a, b, T(1) - std::numeric_limits<T>::epsilon());
    worst_end = std::max({worst_end, Real(angular_distance(e.rotation(), b.rotation())) / Real(test::eps<T>()),
                          Real((e.translation() - b.translation()).norm()) / Real(4) / Real(test::eps<T>())});
    const Twist<T> total = right_minus(b, a);
    for (const T s : {T(0.1), T(0.45), T(0.8)}) {
      const T s2 = s + T(1) / T(10);
      const Twist<T> d = right_minus(sclerp(a, b, s2), sclerp(a, b, s));
      worst_speed = std::max(worst_speed, Real((d - total * (s2 - s)).norm()) / Real(test::eps<T>()) / Real(4));
    }
    // The midpoint of interpolate and sclerp share the rotation; interpolate's origin is on the segment.
    const auto m = interpolate(a, b, T(0.5));
    EXPECT_TRUE(m.translation().isApprox((a.translation() + b.translation()) / T(2), tol<T>(8)));
    EXPECT_LE(angular_distance(m.rotation(), sclerp(a, b, T(0.5)).rotation()), tol<T>(64));
  }
  print_max<T>("100 right_plus steps vs exp of the whole twist", worst_int);
  print_max<T>("sclerp(a, b, 1 - eps) vs b", worst_end);
  print_max<T>("sclerp constant twist (increment vs total/10)", worst_speed);
  EXPECT_LE(worst_int, 400);  // 100 compositions, ≈ 2–4ε each, accumulating like a random walk or worse
  EXPECT_LE(worst_end, 16);    // log, exp and a product (≈ 16ε by the model above, with the same margins)
  EXPECT_LE(worst_speed, 16);  // two sclerps, a relative transform and a log: each a few ε
}

// Huge translations: the relative twist overflows, yet both ends are returned as given.
TYPED_TEST(RigidTransformTyped, ScLerpEndsAreExactForHugeTranslations) {
  using T = TypeParam;
  const T huge = std::numeric_limits<T>::max() / T(2);
  const RigidTransform<T> a(Quaternion<T>(T(1), T(0), T(0), T(0)), Vector3<T>(huge, T(0), T(0)));
  const RigidTransform<T> b(Quaternion<T>(T(0), T(0), T(0), T(1)), Vector3<T>(-huge, T(1), T(0)));
  EXPECT_EQ(sclerp(a, b, T(0)).coeffs(), a.coeffs());
  EXPECT_EQ(sclerp(a, b, T(1)).coeffs(), b.coeffs());
}

TYPED_TEST(RigidTransformTyped, BadInputPropagates) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const RigidTransform<T> bad(Quaternion<T>(nan, T(0), T(0), T(0)), Vector3<T>::Zero());
  const RigidTransform<T> good;
  EXPECT_FALSE(is_finite((bad * good).rotation()));
  EXPECT_FALSE(is_finite(bad.inverse().rotation()));
  EXPECT_TRUE(transform(bad, Vector3<T>::Ones()).hasNaN());
  Twist<T> xi = Twist<T>::Zero();
  xi(4) = nan;
  EXPECT_FALSE(is_finite(from_twist(xi).rotation()));
  const RigidTransform<T> zero(Quaternion<T>::zero(), Vector3<T>::Ones());
  EXPECT_TRUE(to_twist(zero).hasNaN());  // zero rotation: to_rotation_vector is NaN
  EXPECT_FALSE(is_finite(zero.normalized().rotation()));
  const RigidTransform<T> scaled(Quaternion<T>(T(0), T(0), T(0), T(2)), Vector3<T>::Zero());
  EXPECT_TRUE(transform(scaled.normalized(), Vector3<T>::UnitX()).isApprox(-Vector3<T>::UnitX()));
#if !defined(RIGID_TEST_UNIT_CHECK)
  // Non-unit rotation (Release behaviour; debug builds abort in the library's unit check):
  // transform scales the rotated part (rotate's fast form, I + s²(R − I)).
  EXPECT_EQ(transform(scaled, Vector3<T>::UnitX()), Vector3<T>(T(-7), T(0), T(0)));
#endif
}

#if HAMILTON_HAVE_CERES_JET
// ceres::Jet: the algebra compiles and gives the double values; the derivative of exp at ξ = 0
// is the identity on the translation and ½ I on the quaternion's vector part.
TEST(RigidTransformJet, ValuesAndDerivativeOfExpAtZero) {
  using J = ceres::Jet<double, 6>;
  Twist<J> xi;
  for (int k = 0; k < 6; ++k) xi(k) = J(0.0, k);
  const RigidTransform<J> X = from_twist(xi);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(X.translation()(r).v[k], (k == r) ? 1.0 : 0.0) << r << k;
      EXPECT_EQ(X.rotation().vec()(r).v[k], (k == r + 3) ? 0.5 : 0.0) << r << k;
    }
  auto rng = test::make_rng();
  const auto a = random_transform<double>(rng), b = random_transform<double>(rng);
  const RigidTransform<J> aj = a.cast<J>(), bj = b.cast<J>();
  const auto cj = aj * bj.inverse();
  const auto c = a * b.inverse();
  for (int k = 0; k < 7; ++k) EXPECT_EQ(cj.coeffs()(k).a, c.coeffs()(k));
  const auto lj = to_twist(relative_transform(aj, bj));
  EXPECT_LE((lj.unaryExpr([](const J& j) { return j.a; }) - to_twist(relative_transform(a, b))).norm(), 1e-13);
  const auto p = transform(sclerp(aj, bj, J(0.3, 0)), Vector3<J>(J(1.0), J(2.0), J(3.0)));
  EXPECT_TRUE(std::isfinite(p.x().a) && std::isfinite(p.x().v[0]));
}
#endif

}  // namespace
}  // namespace hamilton
