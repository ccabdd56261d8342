// kinematics.hpp: q̇ = ½ q ω_b = ½ ω_n q with ω_n = q ω_b q*, the inverses ω_b = 2 q* q̇ and
// ω_n = 2 q̇ q* (lecture 2.7.5), and the 4×4 matrices L(q), R(q), Ω(ω) (q̇ = ½ Ω(ω_b) q).
//
// References are computed in long double from the T-rounded inputs (so they measure the
// function's own rounding), with the literal Hamilton product and the literal sandwich. For
// T = long double the reference has the precision of the result, and the bounds add its own
// rounding (reference_error<T>(k): k for long double, 0 otherwise).
// Error bounds use u = ε/2 and γₙ = n u: a sum of n products is within γₙ Σ|terms| of exact.
//
// The analytic oracle: the coning attitude q(t) of tests/support/coning_oracle.hpp, whose derivative is
// known in closed form, q̇ = [0, 0, −bΩ sin Ωt, bΩ cos Ωt], and is checked against a central
// finite difference of q(t) in long double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coning_oracle.hpp"
#include "hamilton/kinematics.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using LD = long double;
using test::eps;
using test::kRandomCases;
using test::tol;

/// ε of T as a long double (for bounds computed in long double without implicit promotion).
template <class T>
constexpr LD eps_ld() {
  return static_cast<LD>(test::eps<T>());
}

template <class T>
Quaternion<LD> widen(const Quaternion<T>& q) {
  return q.template cast<LD>();
}
template <class T>
Vector3<LD> widen(const Vector3<T>& v) {
  return v.template cast<LD>();
}
LD diff_norm(const Quaternion<LD>& a, const Quaternion<LD>& b) { return (a.coeffs() - b.coeffs()).norm(); }

/// The reference's own error, in ε, when it is computed in the precision of the result.
template <class T>
constexpr LD reference_error(LD k) {
  return std::is_same_v<T, LD> ? k : 0.0L;
}

template <class T>
class KinematicsTest : public ::testing::Test {};
TYPED_TEST_SUITE(KinematicsTest, test::ScalarTypes, test::ScalarNames);

// q̇ = ½ q ω_b and q̇ = ½ ω_n q with ω_n = q ω_b q* are the same derivative.
TYPED_TEST(KinematicsTest, BodyAndNavigationRatesGiveTheSameDerivative) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_body = 0, worst_nav = 0, worst_rate = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Vector3<T> w_b = test::random_vector<T>(rng, 10.0);  // rad/s
    const Quaternion<LD> ref = (widen(q) * Quaternion<LD>::pure(widen(w_b))) * 0.5L;
    const Vector3<LD> w_n_ref = rotate_sandwich(widen(q), widen(w_b)) / widen(q).squared_norm();
    const Quaternion<T> dq_b = derivative_from_body_rate(q, w_b);
    const Vector3<T> w_n = body_rate_to_nav(q, w_b);
    const Quaternion<T> dq_n = derivative_from_nav_rate(q, w_n);
    const LD scale = widen(w_b).norm();
    worst_body = std::max(worst_body, diff_norm(widen(dq_b), ref) / (scale * eps_ld<T>()));
    worst_nav = std::max(worst_nav, diff_norm(widen(dq_n), ref) / (scale * eps_ld<T>()));
    worst_rate = std::max(worst_rate, (widen(w_n) - w_n_ref).norm() / (scale * eps_ld<T>()));
  }
  std::printf("[ kinematics ] max error / (eps |w|): q_dot body %.2Lf, nav rate %.2Lf, q_dot via nav %.2Lf\n",
              worst_body, worst_nav, worst_rate);
  // ½ q ⊗ (0 + ω): each component a 3-term sum of products, γ₃ = 1.5ε of |q||ω|/2 per component,
  // ≤ 1.5ε|ω| in norm over four components (Cauchy–Schwarz): k = 1.5.
  EXPECT_LE(worst_body, 1.5L);
  // ω_n by the fast sandwich v + 2w (r×v) + r×(2 r×v): ≤ 3 roundings on terms of size ≤ 2|v| per
  // component and |q|² = 1 ± ε, ≈ 5ε|ω| (test_rotation's bound): k = 5. The reference, a literal
  // sandwich q (0 + v) q* (γ₃ then γ₄ relative) divided by |q|²: 4.5ε.
  EXPECT_LE(worst_rate, 5.0L + reference_error<T>(4.5L));
  // ½ ω_n ⊗ q with ω_n carrying 5ε|ω|, plus the product's 1.5ε|ω|: k = 6.5; reference ½ q ⊗ ω: 1.5ε.
  EXPECT_LE(worst_nav, 6.5L + reference_error<T>(1.5L));
}

// The inverse maps: ω_b = vec(2 q* q̇), ω_n = vec(2 q̇ q*), and ω_n ↔ ω_b by rotation.
TYPED_TEST(KinematicsTest, InverseMapsRecoverTheRates) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_b = 0, worst_n = 0, worst_back = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Vector3<T> w = test::random_vector<T>(rng, 10.0);
    const LD scale = widen(w).norm();
    const Vector3<T> b = body_rate_from_derivative(q, derivative_from_body_rate(q, w));
    const Vector3<T> nv = nav_rate_from_derivative(q, derivative_from_nav_rate(q, w));
    const Vector3<T> back = nav_rate_to_body(q, body_rate_to_nav(q, w));
    worst_b = std::max(worst_b, (widen(b) - widen(w)).norm() / (scale * eps_ld<T>()));
    worst_n = std::max(worst_n, (widen(nv) - widen(w)).norm() / (scale * eps_ld<T>()));
    worst_back = std::max(worst_back, (widen(back) - widen(w)).norm() / (scale * eps_ld<T>()));
  }
  std::printf("[ kinematics ] round trips / (eps |w|): body %.2Lf, nav %.2Lf, nav->body %.2Lf\n", worst_b, worst_n,
              worst_back);
  // q̇ off by 1.5ε|ω|/2 (above), the second product 2 q* q̇ by γ₄ = 2ε of 2|q||q̇| = |ω|, and
  // |q|² = 1 ± 2ε scales the result: 0.75 + 2 + 2 → k = 5.
  EXPECT_LE(worst_b, 5.0L);
  EXPECT_LE(worst_n, 5.0L);
  // Two fast sandwiches, 5ε|ω| each for |q|² = 1 ± 2ε, and each scales by |q|²: the inputs come
  // from normalized() = q·(1/|q|), whose |q|² is 1 ± 3ε (one more rounding than q/|q|), so
  // 2 × (5 + 1): k = 12 (measured 10.89 in long double).
  EXPECT_LE(worst_back, 12.0L);

  // Documented for a non-unit q: the inverse maps return |q|² ω (the vector part of 2 q* (½ q ω)).
  const Quaternion<T> q2 = Quaternion<T>(1, 1, -1, 1);  // |q|² = 4, exact arithmetic below
  const Vector3<T> w(T(0.5), T(-0.25), T(2));
  EXPECT_EQ(body_rate_from_derivative(q2, derivative_from_body_rate(q2, w)), Vector3<T>(T(4) * w));
  EXPECT_EQ(nav_rate_from_derivative(q2, derivative_from_nav_rate(q2, w)), Vector3<T>(T(4) * w));
}

// L(q) p = q ⊗ p, R(q) p = p ⊗ q, Ω(ω) q = q ⊗ (0 + ω), ½ Ω(ω) q = q̇, L(0 + ω_n) q = ω_n ⊗ q.
TYPED_TEST(KinematicsTest, ProductMatricesMatchTheProduct) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_l = 0, worst_r = 0, worst_o = 0, worst_dot = 0, worst_lw = 0;
  int exact_l = 0, exact_r = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> p = test::random_quaternion<T>(rng), q = test::random_quaternion<T>(rng);
    const Vector3<T> w = test::random_vector<T>(rng, 10.0);
    const LD pq = widen(p).norm() * widen(q).norm();
    const Eigen::Matrix<T, 4, 1> lp = left_product_matrix(q) * p.coeffs();
    const Eigen::Matrix<T, 4, 1> rp = right_product_matrix(q) * p.coeffs();
    const Eigen::Matrix<T, 4, 1> op = omega_matrix(w) * q.coeffs();
    exact_l += (lp == (q * p).coeffs()) ? 1 : 0;
    exact_r += (rp == (p * q).coeffs()) ? 1 : 0;
    worst_l = std::max(worst_l, (lp.template cast<LD>() - (widen(q) * widen(p)).coeffs()).norm() / (pq * eps_ld<T>()));
    worst_r = std::max(worst_r, (rp.template cast<LD>() - (widen(p) * widen(q)).coeffs()).norm() / (pq * eps_ld<T>()));
    const LD wq = widen(w).norm() * widen(q).norm();
    worst_o = std::max(worst_o, (op.template cast<LD>() - (widen(q) * Quaternion<LD>::pure(widen(w))).coeffs()).norm() /
                                    (wq * eps_ld<T>()));
    const Eigen::Matrix<T, 4, 1> half_op = T(0.5) * op;
    worst_dot = std::max(worst_dot, (half_op - derivative_from_body_rate(q, w).coeffs()).template cast<LD>().norm() /
                                        (wq * eps_ld<T>()));
    const Eigen::Matrix<T, 4, 1> lw = T(0.5) * (left_product_matrix(Quaternion<T>::pure(w)) * q.coeffs());
    worst_lw = std::max(worst_lw, (lw - derivative_from_nav_rate(q, w).coeffs()).template cast<LD>().norm() /
                                      (wq * eps_ld<T>()));
  }
  std::printf("[ kinematics ] matrices vs product / (eps |p||q|): L %.2Lf (%d/%d bit-equal to q*p), R %.2Lf (%d/%d), "
              "Omega %.2Lf, Omega/2 vs q_dot %.2Lf, L(w)/2 vs nav q_dot %.2Lf\n",
              worst_l, exact_l, kRandomCases, worst_r, exact_r, kRandomCases, worst_o, worst_dot, worst_lw);
  // A 4-term sum of products per component, in whatever order Eigen's matrix-vector product sums:
  // γ₄ = 2ε of Σ|terms| ≤ |q||p| per component, ≤ 2ε |q||p| in norm: k = 2 (and 2 + 2 between two
  // such evaluations, the matrix one and the product one).
  EXPECT_LE(worst_l, 2.0L + reference_error<T>(2.0L));
  EXPECT_LE(worst_r, 2.0L + reference_error<T>(2.0L));
  EXPECT_LE(worst_o, 2.0L + reference_error<T>(2.0L));
  EXPECT_LE(worst_dot, 4.0L);
  EXPECT_LE(worst_lw, 4.0L);
}

// Identities of the product matrices: associativity (q x) p = q (x p) ⇔ L(q) R(p) = R(p) L(q);
// conjugation transposes them; a unit q makes them orthogonal; Ω(ω) is skew.
TYPED_TEST(KinematicsTest, ProductMatrixIdentities) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst_comm = 0, worst_orth = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng), q = test::random_unit_quaternion<T>(rng);
    const Matrix4<T> lq = left_product_matrix(q), rp = right_product_matrix(p);
    worst_comm = std::max(worst_comm, static_cast<LD>((lq * rp - rp * lq).cwiseAbs().maxCoeff()) / eps_ld<T>());
    worst_orth = std::max(worst_orth, static_cast<LD>((lq.transpose() * lq - Matrix4<T>::Identity()).cwiseAbs().maxCoeff()) /
                                          eps_ld<T>());
    ASSERT_EQ(left_product_matrix(q.conjugate()), lq.transpose());
    ASSERT_EQ(right_product_matrix(p.conjugate()), rp.transpose());
    const Vector3<T> w = test::random_vector<T>(rng, 10.0);
    const Matrix4<T> om = omega_matrix(w);
    ASSERT_EQ(om.transpose(), Matrix4<T>(-om));
  }
  std::printf("[ kinematics ] |L(q)R(p) - R(p)L(q)| max %.2Lf eps, |L^T L - I| max %.2Lf eps (unit q)\n", worst_comm,
              worst_orth);
  // Entries are 4-term sums of products of components ≤ 1: γ₄·(sum of |terms| ≤ 1) = 2ε each, two of
  // them subtracted: k = 4. L^T L − I: |q|² − 1 on the diagonal: the input's rounding to T of a
  // long double unit quaternion (≤ ε) plus γ₄ = 2ε: k = 3; for long double the input is normalised
  // in its own precision (sqrt and four divisions, |q|² = 1 ± 3ε): k = 5.
  EXPECT_LE(worst_comm, 4.0L);
  EXPECT_LE(worst_orth, 3.0L + reference_error<T>(2.0L));
}

// The lecture's matrix (2.7.5, "Define the skew matrix of a quaternion"), literally, and L, R on
// the units i, j, k (exact).
TEST(Kinematics, OmegaIsTheLectureMatrix) {
  const Vector3<double> w(1, 2, 3);
  Matrix4<double> lecture;
  lecture << 0, -1, -2, -3,  //
      1, 0, 3, -2,           //
      2, -3, 0, 1,           //
      3, 2, -1, 0;
  EXPECT_EQ(omega_matrix(w), lecture);
  EXPECT_EQ(omega_matrix(Eigen::Vector3d(1, 2, 3) * 2.0), Matrix4<double>(2.0 * lecture));  // an expression argument
  const Quaternion<double> units[] = {Quaternion<double>::identity(), Quaternion<double>::i(), Quaternion<double>::j(),
                                      Quaternion<double>::k()};
  for (const auto& a : units) {
    for (const auto& b : units) {
      EXPECT_EQ(Eigen::Vector4d(left_product_matrix(a) * b.coeffs()), (a * b).coeffs());
      EXPECT_EQ(Eigen::Vector4d(right_product_matrix(a) * b.coeffs()), (b * a).coeffs());
    }
  }
}

// Cross-check against Eigen on the same inputs: L(q) p against Eigen's Hamilton product.
TEST(Kinematics, LeftProductMatrixAgreesWithEigen) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  double worst = 0;
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<double> p = test::random_quaternion<double>(rng), q = test::random_quaternion<double>(rng);
    const Eigen::Quaterniond e = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()) * Eigen::Quaterniond(p.w(), p.x(), p.y(), p.z());
    const Eigen::Vector4d lp = left_product_matrix(q) * p.coeffs();
    const Eigen::Vector4d rp = right_product_matrix(p) * q.coeffs();
    const Eigen::Vector4d ev(e.w(), e.x(), e.y(), e.z());
    const double s = p.norm() * q.norm();
    worst = std::max(worst, std::max((lp - ev).norm(), (rp - ev).norm()) / (s * eps<double>()));
  }
  std::printf("[ kinematics ] L(q)p and R(p)q vs Eigen q*p: max %.2f eps |p||q|\n", worst);
  EXPECT_LE(worst, 4.0);  // two evaluations of the same 4-term sums, γ₄ = 2ε each: k = 4
}

// The analytic coning attitude: q̇ = ½ q ω_b(t) = ½ ω_n(t) q equals the closed-form derivative of
// q(t), and both equal a central difference of q(t) (long double), which checks the oracle's
// ω(t) and the kinematics together.
TEST(Kinematics, ConingDerivativeMatchesFiniteDifference) {
  const LD pi = 3.141592653589793238462643383279502884L;
  // A large cone (β = 30°) so that every term of ω(t) matters, at 10 Hz.
  const test::ConingMotion<LD> cone{pi / 6, 2 * pi * 10};
  const LD b = std::sin(cone.half_angle / 2), W = cone.cone_rate;
  const LD delta = 1e-7L;  // s
  // Central difference error: truncation |q'''| δ²/6 = bΩ³δ²/6 (q''' = bΩ³ (0, 0, sin, −cos)),
  // plus the rounding of q(t ± δ): each component within (1 + Ωt) ε of exact (the phase Ωt is
  // rounded relative to itself, cos/sin add ½ ulp), divided by 2δ, two of them.
  const LD bound_fd = b * W * W * W * delta * delta / 6 + 2 * (1 + W * 0.1L) * eps<LD>() / delta;
  LD worst_fd = 0, worst_closed = 0, worst_nav = 0, worst_w = 0;
  for (int i = 0; i <= 1000; ++i) {
    const LD t = 0.1L * static_cast<LD>(i) / 1000;  // [0, 0.1] s: one cone period
    const Quaternion<LD> q = cone.attitude(t);
    const Vector3<LD> w_b = cone.body_rate(t);
    const Quaternion<LD> closed(0, 0, -b * W * std::sin(W * t), b * W * std::cos(W * t));
    const Quaternion<LD> fd = (cone.attitude(t + delta) - cone.attitude(t - delta)) / (2 * delta);
    const Quaternion<LD> dq = derivative_from_body_rate(q, w_b);
    const Quaternion<LD> dq_n = derivative_from_nav_rate(q, cone.nav_rate_at_phase(W * t));
    worst_fd = std::max(worst_fd, diff_norm(dq, fd));
    worst_closed = std::max(worst_closed, diff_norm(dq, closed) / (b * W));
    worst_nav = std::max(worst_nav, diff_norm(dq_n, closed) / (b * W));
    worst_w = std::max(worst_w, (body_rate_from_derivative(q, closed) - w_b).norm() / W);
  }
  std::printf("[ kinematics ] coning (beta 30 deg, 10 Hz): |q_dot - central difference| max %.3Le (bound %.3Le); "
              "vs closed form %.2Lf eps (body), %.2Lf eps (nav); omega_b from q_dot %.2Lf eps\n",
              worst_fd, bound_fd, worst_closed / eps<LD>(), worst_nav / eps<LD>(), worst_w / eps<LD>());
  EXPECT_LE(worst_fd, bound_fd);
  // The closed form and ½ q ω_b(t) in long double: ω's components carry a few roundings (sin β,
  // sin²(β/2), the phase), each ≤ (1 + Ωt) ε relative with Ωt ≤ 2π, and the product 1.5ε: k = 16.
  EXPECT_LE(worst_closed, tol<LD>(16));
  EXPECT_LE(worst_nav, tol<LD>(24));  // plus ω_n = q ω_b q* (5ε)
  EXPECT_LE(worst_w, tol<LD>(16));
}

}  // namespace
}  // namespace hamilton
