// DualQuaternion (dual_quaternion.hpp): the algebra, the rigid-transform correspondence, screw
// parameters, ScLERP and DLB.
//
// References: 4×4 homogeneous matrix products in long double on the T-rounded inputs, the
// RigidTransform functions (tested against matrices in test_rigid_transform.cpp), and exact
// identities of the algebra. Units: ε of T; translations relative to the scale of the inputs.
// Tolerance model: a dual-quaternion product is 3 quaternion products and one sum per part
// (≈ 2γ₄ + γ₁ ≈ 5ε relative to |a||b|); from/to rigid transform add one product each
// (≈ 2ε relative to |t|, then ×2 exactly); so composition through dual quaternions ≈ 12ε.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/dual_quaternion.hpp"
#include "test_support.hpp"
#include "transform_support.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using test::random_transform;
using test::tol;
using Real = long double;
using M4R = Eigen::Matrix<Real, 4, 4>;

template <class T, class Rng>
DualQuaternion<T> random_dual_quaternion(Rng& rng) {
  return DualQuaternion<T>(test::random_quaternion<T>(rng), test::random_quaternion<T>(rng));
}

template <class T>
Real dq_diff(const DualQuaternion<T>& a, const DualQuaternion<T>& b) {
  return std::max(Real(test::max_abs_diff(a.real(), b.real())), Real(test::max_abs_diff(a.dual(), b.dual())));
}

/// Transform error of X against a long double matrix: max(|R − R_ref|, |t − t_ref|/scale), in ε.
template <class T>
Real transform_error(const RigidTransform<T>& X, const M4R& ref, Real scale) {
  const M4R h = to_homogeneous_matrix(X.template cast<Real>());
  const Real r = (h.template topLeftCorner<3, 3>() - ref.template topLeftCorner<3, 3>()).cwiseAbs().maxCoeff();
  const Real t = (h.template topRightCorner<3, 1>() - ref.template topRightCorner<3, 1>()).norm() / std::max(scale, Real(1));
  return std::max(r, t) / Real(test::eps<T>());
}

template <class T>
void print_max(const char* what, Real value) {
  std::printf("[ max err ] %s %s: %.3Lg eps\n", what, test::scalar_name<T>(), value);
}

template <class T>
class DualQuaternionTyped : public ::testing::Test {};
TYPED_TEST_SUITE(DualQuaternionTyped, test::ScalarTypes, test::ScalarNames);

TYPED_TEST(DualQuaternionTyped, Algebra) {
  using T = TypeParam;
  using DQ = DualQuaternion<T>;
  static_assert(std::is_trivially_copyable_v<DQ>);
  static_assert(sizeof(DQ) == 8 * sizeof(T));
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const DQ eps_unit(Quaternion<T>::zero(), Quaternion<T>());  // ε
  EXPECT_EQ(eps_unit * eps_unit, DQ(Quaternion<T>::zero(), Quaternion<T>::zero()));  // ε² = 0
  EXPECT_EQ(DQ() * eps_unit, eps_unit);
  Real worst_assoc = 0, worst_inv = 0, worst_conj = 0;
  for (int i = 0; i < test::transform_cases<T>() / 4; ++i) {
    const DQ a = random_dual_quaternion<T>(rng), b = random_dual_quaternion<T>(rng), c = random_dual_quaternion<T>(rng);
    worst_assoc = std::max(worst_assoc, dq_diff((a * b) * c, a * (b * c)) / Real(64) / Real(test::eps<T>()));
    worst_inv = std::max(worst_inv, dq_diff(a * a.inverse(), DQ()) / Real(16) / Real(test::eps<T>()));
    // (ab)* = b* a* for the quaternion and the combined conjugate; the dual conjugate too.
    worst_conj = std::max({worst_conj, dq_diff((a * b).quaternion_conjugate(), b.quaternion_conjugate() * a.quaternion_conjugate()) / Real(16),
                           dq_diff((a * b).combined_conjugate(), b.combined_conjugate() * a.combined_conjugate()) / Real(16),
                           dq_diff((a * b).dual_conjugate(), a.dual_conjugate() * b.dual_conjugate()) / Real(16)});
    // q q* = |q|² as a dual number (a real dual number, no vector part).
    const DQ n = a * a.quaternion_conjugate();
    const DualNumber<T> sq = a.squared_norm();
    ASSERT_NEAR(static_cast<double>(n.real().w()), static_cast<double>(sq.real), static_cast<double>(tol<T>(64)) * 16);
    ASSERT_NEAR(static_cast<double>(n.dual().w()), static_cast<double>(sq.dual), static_cast<double>(tol<T>(64)) * 16);
    // Normalisation: unit, and the dual norm is the one of the formula.
    const DQ u = a.normalized();
    ASSERT_TRUE(is_unit(u, tol<T>(16)));
    const DualNumber<T> nn = a.norm();
    ASSERT_NEAR(static_cast<double>(nn.real * nn.real), static_cast<double>(sq.real), 1e-4 * static_cast<double>(sq.real));
    ASSERT_NEAR(static_cast<double>(T(2) * nn.real * nn.dual), static_cast<double>(sq.dual),
                1e-4 * (1.0 + std::abs(static_cast<double>(sq.dual))));
  }
  worst_conj /= Real(test::eps<T>());
  print_max<T>("(ab)c - a(bc), N(0,1) inputs, /64", worst_assoc);
  print_max<T>("a a^-1 - 1, /16", worst_inv);
  print_max<T>("conjugates of products", worst_conj);
  // Components of N(0,1) inputs are up to ≈ 4 in magnitude, products of three up to ≈ 64 (the
  // divisors above); each coefficient of a triple product is a sum of ≈ 48 terms: γ₄₈ relative.
  EXPECT_LE(worst_assoc, 64);
  EXPECT_LE(worst_inv, 4096);  // r⁻¹ d r⁻¹ has condition |r|⁻²; a few inputs have |r| ≈ 0.1
  EXPECT_LE(worst_conj, 16);   // conjugation is exact; the products differ only in order of rounding
}

TYPED_TEST(DualQuaternionTyped, RigidTransformCorrespondence) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_rt = 0, worst_comp = 0, worst_pt = 0, worst_sandwich = 0;
  for (int i = 0; i < test::transform_cases<T>(); ++i) {
    const auto a = random_transform<T>(rng), b = random_transform<T>(rng);
    const Vector3<T> p = test::random_vector<T>(rng, 10.0);
    const Real sa = Real(a.translation().norm()), sb = Real(b.translation().norm());
    const DualQuaternion<T> qa = from_rigid_transform(a), qb = from_rigid_transform(b);
    ASSERT_TRUE(is_unit(qa, tol<T>(64)));
    EXPECT_EQ(qa.real(), a.rotation());  // the sign is kept
    worst_rt = std::max(worst_rt, transform_error(to_rigid_transform(qa), to_homogeneous_matrix(a.template cast<Real>()), sa));
    const M4R ref = to_homogeneous_matrix(a.template cast<Real>()) * to_homogeneous_matrix(b.template cast<Real>());
    worst_comp = std::max(worst_comp, transform_error(to_rigid_transform(qa * qb), ref, sa + sb));
    worst_pt = std::max(worst_pt, Real((transform(qa, p) - transform(a, p)).norm()) / std::max(Real(1), sa + Real(p.norm())) /
                                      Real(test::eps<T>()));
    // The sandwich q̂ (1 + ε p⃗) q̂̄* = 1 + ε (R p + t) (Kavan et al. 2008 §3).
    const DualQuaternion<T> s = qa * DualQuaternion<T>(Quaternion<T>(), Quaternion<T>::pure(p)) * qa.combined_conjugate();
    worst_sandwich = std::max(worst_sandwich, Real((s.dual().vec() - transform(a, p)).norm()) /
                                                  std::max(Real(1), sa + Real(p.norm())) / Real(test::eps<T>()));
    ASSERT_NEAR(static_cast<double>(s.real().w()), 1.0, static_cast<double>(tol<T>(8)));
  }
  print_max<T>("to_rigid_transform(from_rigid_transform(T))", worst_rt);
  print_max<T>("dual quaternion product vs 4x4 product", worst_comp);
  print_max<T>("transform(dq, p) vs transform(T, p)", worst_pt);
  print_max<T>("sandwich q (1 + eps p) conj vs transform(T, p)", worst_sandwich);
  EXPECT_LE(worst_rt, 8);      // two products of ≈ 2ε each, ×2 exact
  EXPECT_LE(worst_comp, 16);   // the tolerance model: ≈ 12ε
  EXPECT_LE(worst_pt, 12);
  EXPECT_LE(worst_sandwich, 32);  // four products
}

TYPED_TEST(DualQuaternionTyped, ScrewParameters) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  // A known screw: a quarter turn about z through (1, 0, 0), 2 along z.
  ScrewParameters<T> s{Vector3<T>::UnitZ(), Vector3<T>(T(1), T(0), T(0)).cross(Vector3<T>::UnitZ()), detail::pi<T>() / T(2), T(2)};
  const RigidTransform<T> X = to_rigid_transform(from_screw(s));
  EXPECT_TRUE(transform(X, Vector3<T>(T(1), T(0), T(0))).isApprox(Vector3<T>(T(1), T(0), T(2)), tol<T>(8)));  // on the axis
  EXPECT_TRUE(transform(X, Vector3<T>::Zero()).isApprox(Vector3<T>(T(1), T(-1), T(2)), tol<T>(8)));
  Real worst = 0;
  for (int i = 0; i < test::transform_cases<T>() / 4; ++i) {
    const auto a = random_transform<T>(rng);
    const DualQuaternion<T> q = from_rigid_transform(a);
    const ScrewParameters<T> sp = to_screw(q);
    ASSERT_GE(sp.angle, T(0));
    ASSERT_LE(sp.angle, detail::pi<T>() + tol<T>(4));
    ASSERT_NEAR(static_cast<double>(sp.axis.norm()), 1.0, static_cast<double>(tol<T>(4)));
    ASSERT_LE(std::abs(static_cast<double>(sp.axis.dot(sp.moment))), static_cast<double>(tol<T>(64)) * (1 + static_cast<double>(sp.moment.norm())));
    const RigidTransform<T> b = to_rigid_transform(from_screw(sp));
    const M4R ref = to_homogeneous_matrix(a.template cast<Real>());
    // Small angles amplify (the axis is far away, |p| ≈ |t⊥|/θ): weight by sin(θ/2).
    worst = std::max(worst, transform_error(b, ref, Real(a.translation().norm())) * Real(std::sin(sp.angle / 2)));
  }
  print_max<T>("from_screw(to_screw(q)) (x sin(theta/2))", worst);
  EXPECT_LE(worst, 32);  // cot(θ/2)·|t| in the moment, then sin and cos of θ/2 back
  // Pure translation and identity.
  const auto pt = to_screw(from_rigid_transform(RigidTransform<T>::from_translation(Vector3<T>(T(0), T(3), T(4)))));
  EXPECT_EQ(pt.angle, T(0));
  EXPECT_NEAR(static_cast<double>(pt.pitch), 5.0, static_cast<double>(tol<T>(8)));
  EXPECT_TRUE(pt.axis.isApprox(Vector3<T>(T(0), T(3) / T(5), T(4) / T(5)), tol<T>(4)));
  EXPECT_EQ(pt.moment, Vector3<T>::Zero());
  const auto id = to_screw(DualQuaternion<T>());
  EXPECT_EQ(id.axis, Vector3<T>::UnitX());
  EXPECT_EQ(id.pitch, T(0));
  // q̂ and −q̂ give the same screw.
  const auto a = random_transform<T>(rng);
  const auto s1 = to_screw(from_rigid_transform(a)), s2 = to_screw(-from_rigid_transform(a));
  EXPECT_EQ(s1.angle, s2.angle);
  EXPECT_EQ(s1.axis, s2.axis);
}

TYPED_TEST(DualQuaternionTyped, ScLerpEndpointsConstantScrewAndSign) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_end = 0, worst_axis = 0, worst_speed = 0, worst_sign = 0;
  for (int i = 0; i < 500; ++i) {
    const auto A = random_transform<T>(rng, 2.0), B = random_transform<T>(rng, 2.0);
    const DualQuaternion<T> a = from_rigid_transform(A), b = from_rigid_transform(B);
    // The ends are exact: a, and b in a's hemisphere (the shortest path's end).
    const DualQuaternion<T> e0 = sclerp(a, b, T(0)), e1 = sclerp(a, b, T(1));
    EXPECT_TRUE(e0.real() == a.real() && e0.dual() == a.dual());
    const DualQuaternion<T> b_near = a.real().dot(b.real()) < T(0) ? -b : b;
    EXPECT_TRUE(e1.real() == b_near.real() && e1.dual() == b_near.dual());
    const DualQuaternion<T> e1m = sclerp(a, -b, T(1));
    EXPECT_TRUE(e1m.real() == b_near.real() && e1m.dual() == b_near.dual());
    // Next to the ends: within the log/exp rounding of the ends (the bounds of test_rigid_transform.cpp).
    const T just_in = T(1) - std::numeric_limits<T>::epsilon();
    worst_end = std::max(worst_end, dq_diff(sclerp(a, b, std::numeric_limits<T>::epsilon()), a) / Real(4) / Real(test::eps<T>()));
    worst_end = std::max(worst_end, dq_diff(sclerp(a, b, just_in), b_near) / Real(4) / Real(test::eps<T>()));
    // Constant screw: the relative motion a* sclerp(s) has the axis of a* b and angle, pitch ∝ s.
    const ScrewParameters<T> total = to_screw(a.quaternion_conjugate() * b);
    if (total.angle < T(0.1)) continue;  // the axis is ill-conditioned at small angles (to_screw)
    for (const T s : {T(0.25), T(0.5), T(0.75)}) {
      const ScrewParameters<T> part = to_screw(a.quaternion_conjugate() * sclerp(a, b, s));
      worst_axis = std::max({worst_axis, Real((part.axis - total.axis).norm()), Real((part.moment - total.moment).norm()) / Real(4)});
      worst_speed = std::max({worst_speed, Real(std::abs(part.angle - s * total.angle)),
                              Real(std::abs(part.pitch - s * total.pitch)) / Real(4)});
    }
    // Antipodal input: −b is the same transform, and sclerp takes the same (shortest) path.
    const DualQuaternion<T> m1 = sclerp(a, b, T(0.3)), m2 = sclerp(a, -b, T(0.3));
    worst_sign = std::max(worst_sign, dq_diff(m1, m2) / Real(test::eps<T>()));
  }
  worst_axis /= Real(test::eps<T>());
  worst_speed /= Real(test::eps<T>());
  print_max<T>("sclerp next to the endpoints", worst_end);
  print_max<T>("sclerp screw axis / moment vs the total's", worst_axis);
  print_max<T>("sclerp angle, pitch vs s * total", worst_speed);
  print_max<T>("sclerp(a, -b) vs sclerp(a, b)", worst_sign);
  EXPECT_LE(worst_end, 16);    // log, exp and products (the bounds of test_rigid_transform.cpp)
  EXPECT_LE(worst_axis, 512);  // to_screw divides by sin(θ/2) ≥ 0.05 here: ≈ 20× the transform's error
  EXPECT_LE(worst_speed, 16);  // θ = 2 atan2 and d = l·t of the same rounding as the endpoints
  EXPECT_LE(worst_sign, 1);    // identical up to the sign of a* b's real part, which log removes
}

TYPED_TEST(DualQuaternionTyped, LinearBlending) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_single = 0, worst_sign = 0;
  for (int i = 0; i < 1000; ++i) {
    const DualQuaternion<T> q = from_rigid_transform(random_transform<T>(rng));
    const T w1 = T(0.7);
    // Relative to the size of the dual part (≈ |t|/2): the normalisation rounds every coefficient.
    worst_single = std::max(worst_single, dq_diff(dlb(&q, &w1, 1), q) / (Real(1) + Real(q.dual().norm())) / Real(test::eps<T>()));
    // Several transforms; flipping the sign of any input changes nothing.
    std::vector<DualQuaternion<T>> qs;
    std::vector<T> ws;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 4; ++k) {
      qs.push_back(from_rigid_transform(random_transform<T>(rng, 1.0)));
      ws.push_back(static_cast<T>(u(rng)));
    }
    const DualQuaternion<T> blend = dlb(qs, ws);
    ASSERT_TRUE(is_unit(blend, tol<T>(16)));
    std::vector<DualQuaternion<T>> flipped = qs;
    flipped[2] = -flipped[2];
    flipped[3] = -flipped[3];
    worst_sign = std::max(worst_sign, dq_diff(dlb(flipped, ws), blend) / Real(test::eps<T>()));
    // Weights scale-free.
    std::vector<T> scaled = ws;
    for (auto& w : scaled) w *= T(3);
    ASSERT_LE(dq_diff(dlb(qs, scaled), blend), Real(tol<T>(16)));
  }
  print_max<T>("dlb of one transform vs it", worst_single);
  print_max<T>("dlb with antipodal inputs", worst_sign);
  EXPECT_LE(worst_single, 4);  // w q normalised: |q| is 1 within ≈ 2ε
  EXPECT_LE(worst_sign, 1);    // the flipped inputs are negated back exactly
  // Antipodal pair q and −q: the blend is q, not the zero that a sign-blind sum would give.
  const DualQuaternion<T> q = from_rigid_transform(random_transform<T>(rng));
  const DualQuaternion<T> pair[2] = {q, -q};
  const T w[2] = {T(0.5), T(0.5)};
  EXPECT_LE(dq_diff(dlb(pair, w, 2), q), Real(tol<T>(4)));
  // Two rotations about z by 0 and 1 rad (no translation), equal weights: the midpoint, 0.5 rad.
  const DualQuaternion<T> r0, r1 = from_rigid_transform(RigidTransform<T>::from_rotation(from_axis_angle(Vector3<T>::UnitZ(), T(1))));
  const DualQuaternion<T> two[2] = {r0, r1};
  const auto mid = to_rigid_transform(dlb(two, w, 2));
  EXPECT_NEAR(static_cast<double>(to_axis_angle(mid.rotation()).angle), 0.5, static_cast<double>(tol<T>(8)));
}

TYPED_TEST(DualQuaternionTyped, BadInput) {
  using T = TypeParam;
  const DualQuaternion<T> zero_real(Quaternion<T>::zero(), Quaternion<T>(T(1), T(2), T(3), T(4)));
  EXPECT_FALSE(is_finite(zero_real.inverse().real()));
  EXPECT_FALSE(is_finite(zero_real.normalized().dual()));
  EXPECT_FALSE(is_unit(zero_real));
  EXPECT_FALSE(std::isfinite(zero_real.norm().dual));
  EXPECT_FALSE(is_finite(dlb<T>(nullptr, nullptr, 0).real()));  // empty blend
  const DualQuaternion<T> q = from_rigid_transform(RigidTransform<T>());
  const T zero_w[1] = {T(0)};
  EXPECT_FALSE(is_finite(dlb(&q, zero_w, 1).real()));  // all weights zero
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const DualQuaternion<T> bad(Quaternion<T>(nan, T(0), T(0), T(0)), Quaternion<T>::zero());
  EXPECT_TRUE(std::isnan(static_cast<double>(to_screw(bad).angle)));
  EXPECT_FALSE(is_finite(sclerp(q, bad, T(0.5)).real()));
  // Non-unit: normalisation recovers the transform of a scaled unit dual quaternion.
  auto rng = test::make_rng();
  const auto X = random_transform<T>(rng);
  const DualQuaternion<T> scaled = T(3) * from_rigid_transform(X);
  EXPECT_FALSE(is_unit(scaled));
  EXPECT_TRUE(to_rigid_transform(scaled.normalized()).is_approx(X, tol<T>(16), tol<T>(160)));
}

#if HAMILTON_HAVE_CERES_JET
TEST(DualQuaternionJet, AlgebraAndInterpolation) {
  using J = ceres::Jet<double, 2>;
  auto rng = test::make_rng();
  const auto A = random_transform<double>(rng), B = random_transform<double>(rng);
  const DualQuaternion<J> a = from_rigid_transform(A.cast<J>()), b = from_rigid_transform(B.cast<J>());
  const DualQuaternion<double> ad = from_rigid_transform(A), bd = from_rigid_transform(B);
  const auto p = a * b.inverse();
  const auto pd = ad * bd.inverse();
  EXPECT_NEAR(p.dual().x().a, pd.dual().x(), 1e-14);
  // d/ds of sclerp(a, b, s) at s = 0.5 against a central difference in double.
  const J s(0.5, 0);
  const auto m = sclerp(a, b, s);
  const double h = 1e-6;
  const auto fd = (sclerp(ad, bd, 0.5 + h).dual().x() - sclerp(ad, bd, 0.5 - h).dual().x()) / (2 * h);
  EXPECT_NEAR(m.dual().x().v[0], fd, 1e-7);
  const auto blend = dlb(std::vector<DualQuaternion<J>>{a, b}, std::vector<J>{J(0.3), J(0.7)});
  EXPECT_TRUE(std::isfinite(blend.real().w().a));
  EXPECT_NEAR(to_screw(a).angle.a, to_screw(ad).angle, 1e-14);
}
#endif

}  // namespace
}  // namespace hamilton
