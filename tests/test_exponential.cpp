// exp, log, pow of general quaternions and rotation vectors (include/hamilton/exponential.hpp).
//
// References: Eigen::AngleAxis on the same inputs where Eigen has the operation (rotation
// vectors); otherwise the closed formulas evaluated in long double from the same rounded
// inputs (for float and double). For long double itself there is no wider type: it is held to
// the identities (round trips, exp of pure = from_rotation_vector, pow laws).
// Worst errors are printed as "[ max err ]" lines (units of the tested type's ε).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/exponential.hpp"
#include "hamilton/hamilton.hpp"
#include "test_support.hpp"
#include "error_in_eps.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using test::kRandomCases;
using test::make_rng;
using MaxError = test::MaxErrorInEps;
using test::ld_eps;
using test::max_diff_ld;
using test::max_abs_diff;
using test::seed_trace;
using test::scalar_name;
using test::tol;
using LD = long double;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

// --- long double references (trig formulas, guarded at zero) -----------------------------

template <class T>
Quaternion<LD> ref_exp(const Quaternion<T>& q_in) {
  const Quaternion<LD> q = q_in.template cast<LD>();
  const LD nv = q.vec().norm();
  const LD ew = std::exp(q.w());
  const LD s = nv == 0 ? 1.0L : std::sin(nv) / nv;
  return Quaternion<LD>(ew * std::cos(nv), (ew * s) * q.vec());
}

template <class T>
Quaternion<LD> ref_log(const Quaternion<T>& q_in) {
  const Quaternion<LD> q = q_in.template cast<LD>();
  const LD nv = q.vec().norm();
  const LD f = std::atan2(nv, q.w()) / nv;  // inputs here have v ≠ 0
  return Quaternion<LD>(std::log(q.norm()), f * q.vec());
}

template <class T>
V3<LD> ref_rotation_vector(const Quaternion<T>& q_in) {
  Quaternion<LD> q = q_in.template cast<LD>();
  if (q.w() < 0) q = -q;
  const LD nv = q.vec().norm();
  if (nv == 0) return V3<LD>::Zero();
  return (2 * std::atan2(nv, q.w()) / nv) * q.vec();
}

template <class T>
Quaternion<LD> ref_from_rotation_vector(const V3<T>& phi_in) {
  const V3<LD> phi = phi_in.template cast<LD>();
  const LD theta = phi.norm();
  const LD s = theta == 0 ? 0.5L : std::sin(theta / 2) / theta;
  return Quaternion<LD>(std::cos(theta / 2), s * phi);
}

/// A unit quaternion, rounded to T, of the rotation by theta about a random axis
/// (computed in long double).
template <class T, class Rng>
Quaternion<T> rotation_by(LD theta, Rng& rng) {
  const V3<LD> n = test::random_unit_vector<LD>(rng);
  return Quaternion<LD>(std::cos(theta / 2), std::sin(theta / 2) * n).template cast<T>();
}

/// A rotation vector θ n̂ with θ uniform in [lo, hi] and a random axis.
template <class T, class Rng>
V3<T> random_rotation_vector(Rng& rng, LD lo, LD hi) {
  std::uniform_real_distribution<LD> u(lo, hi);
  return (u(rng) * test::random_unit_vector<LD>(rng)).template cast<T>();
}

/// The rotation angle between unit p and q (in [0, π]), in long double.
template <class T>
LD rotation_angle_between(const Quaternion<T>& p, const Quaternion<T>& q) {
  const Quaternion<LD> d = p.template cast<LD>().conjugate() * q.template cast<LD>();
  return 2 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

template <class T>
LD rel_err_eps(const V3<T>& got, const V3<LD>& ref) {
  return (got.template cast<LD>() - ref).norm() / (ref.norm() * ld_eps<T>());
}

template <class T>
LD abs_err_eps(const Quaternion<T>& got, const Quaternion<LD>& ref) {
  return max_diff_ld(got.template cast<LD>(), ref) / ld_eps<T>();
}

template <class T>
bool all_nan(const Quaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}

template <class T>
class ExponentialTest : public ::testing::Test {};
TYPED_TEST_SUITE(ExponentialTest, test::ScalarTypes, test::ScalarNames);

// Float and double, which have a wider reference type.
template <class T>
class ExponentialAccuracyTest : public ::testing::Test {};
using ReferencedTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ExponentialAccuracyTest, ReferencedTypes, test::ScalarNames);

// --- exp and log of general quaternions ----------------------------------------------------

TYPED_TEST(ExponentialTest, ExpOfLogIsIdentityForGeneralQuaternions) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError err{std::string("exp(log q) - q, / |q|, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_quaternion<T>(rng);
    const LD e = max_abs_diff(exp(log(q)).template cast<LD>(), q.template cast<LD>()) /
                 (q.template cast<LD>().norm() * ld_eps<T>());
    err.add(e);
    // log: ~2ε in ln|q| and the angle α ≤ π; exp: e^(ln|q|) amplifies the absolute error of
    // ln|q| into a relative one, cos/sin of α ≤ π add ≈ πε. 8ε covers both with margin.
    ASSERT_LE(e, 8) << q;
  }
  err.print();
}

TYPED_TEST(ExponentialTest, LogOfExpIsIdentityBelowPi) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> uw(-3.0, 3.0);
  MaxError err{std::string("log(exp q) - q, |v| <= 3, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const V3<T> v = random_rotation_vector<T>(rng, 0.0L, 3.0L);
    const Quaternion<T> q(static_cast<T>(uw(rng)), v);
    const LD nv = v.template cast<LD>().norm();
    // Recovering the angle |v| from (cos|v|, sin|v|) after rounding is conditioned by
    // 1/sin|v| near π (≤ 7.1 at |v| = 3) and scales with |v|; the error is measured relative to
    // 1 + |v|/sin|v| (≈ 2 at small |v|).
    const LD scale = 1 + (nv == 0 ? 1.0L : nv / std::sin(nv));
    const LD e = max_abs_diff(log(exp(q)).template cast<LD>(), q.template cast<LD>()) / (scale * ld_eps<T>());
    err.add(e);
    ASSERT_LE(e, 4) << q;  // exp: ~2ε per coefficient, log: atan2 + division ~2ε
  }
  err.print();
}

TYPED_TEST(ExponentialTest, ExpOfPureIsFromRotationVectorBitForBit) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> log_angle(-12.0L, std::log10(10.0L));
  for (int n = 0; n < kRandomCases; ++n) {
    // angles from 1e-12 to 10 rad: both branches of half_angle_terms, and beyond π
    const V3<T> phi = (std::pow(10.0L, log_angle(rng)) * test::random_unit_vector<LD>(rng)).template cast<T>();
    // |φ/2|² = |φ|²/4 exactly (halving is exact), so both see the same θ²: identical results.
    const Quaternion<T> a = exp(Quaternion<T>::pure(phi / T(2)));
    const Quaternion<T> b = from_rotation_vector(phi);
    ASSERT_EQ(a, b) << phi.transpose();
  }
}

TYPED_TEST(ExponentialAccuracyTest, ExpAndLogAgainstLongDouble) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError exp_err{std::string("exp vs long double, / (|exp q| (1+|v|)), ") + scalar_name<T>()};
  MaxError log_scalar{std::string("log scalar part vs long double, / (1+|ln|q||), ") + scalar_name<T>()};
  MaxError log_vec{std::string("log vector part vs long double (rel), ") + scalar_name<T>()};
  std::uniform_real_distribution<LD> log_scale(-9.0L, 1.0L);
  for (int n = 0; n < kRandomCases; ++n) {
    Quaternion<T> q = test::random_quaternion<T>(rng);
    if (n % 2 == 1) {  // half of the cases with a small vector part: the series branches
      const T s = static_cast<T>(std::pow(10.0L, log_scale(rng)));
      q = Quaternion<T>(q.w(), s * q.vec());
    }
    const Quaternion<LD> re = ref_exp(q);
    const LD nv = q.vec().template cast<LD>().norm();
    // exp: cos and sin of |v| carry |v|·ε from the rounding of |v|; 3ε + |v|ε.
    const LD e_exp = max_abs_diff(exp(q).template cast<LD>(), re) / (re.norm() * ld_eps<T>());
    exp_err.add(e_exp / (1 + nv));
    ASSERT_LE(e_exp, 3 * (1 + nv)) << q;
    const Quaternion<LD> rl = ref_log(q);
    const Quaternion<T> l = log(q);
    // ln|q|: the ≤ 1.75ε relative error of |q|² (4 squares, 3 sums) is ≤ 0.9ε absolute after
    // halving; ln's own rounding is ½ ulp relative to ln|q|²: bounded by 1 + |ln|q|| in ε.
    const LD e_s = std::fabs(static_cast<LD>(l.w()) - rl.w()) / ((1 + std::fabs(rl.w())) * ld_eps<T>());
    const LD e_v = (l.vec().template cast<LD>() - rl.vec()).norm() / (rl.vec().norm() * ld_eps<T>());
    log_scalar.add(e_s);
    log_vec.add(e_v);
    ASSERT_LE(e_s, 2) << q;
    ASSERT_LE(e_v, 4) << q;  // |v|² (~2ε), sqrt, atan2 (~1ε), one division, one product
  }
  exp_err.print();
  log_scalar.print();
  log_vec.print();
}

TYPED_TEST(ExponentialTest, ExpAndLogSpecialValues) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T pi = detail::pi<T>();
  EXPECT_EQ(exp(Q::zero()), Q::identity());
  EXPECT_EQ(log(Q::identity()), Q::zero());
  // ½ ln(w²) against ln|w|: one rounding of ln apart.
  EXPECT_LE(max_abs_diff(log(Q(T(2), 0, 0, 0)), Q(std::log(T(2)), 0, 0, 0)), tol<T>(1));
  // The branch cut: negative reals get the axis i, as std::log of a complex w + 0i.
  EXPECT_EQ(log(Q(T(-1), 0, 0, 0)), Q(0, pi, 0, 0));
  const std::complex<T> c4 = std::log(std::complex<T>(T(-4), T(0)));
  EXPECT_LE(max_abs_diff(log(Q(T(-4), 0, 0, 0)), Q(c4.real(), c4.imag(), 0, 0)), tol<T>(2));
  // On the complex subfield w + x i, log is std::log (principal branch) everywhere.
  for (const T x : {T(-3), T(-1e-3), T(0.5), T(2)}) {
    for (const T w : {T(-2), T(-1e-4), T(0), T(1e-4), T(1.5)}) {
      const std::complex<T> c = std::log(std::complex<T>(w, x));
      // ln|q| from |q|² vs hypot: ~1ε; the angle through atan2(|x|, w)·sgn(x): one more rounding
      EXPECT_LE(max_abs_diff(log(Q(w, x, 0, 0)), Q(c.real(), c.imag(), 0, 0)), tol<T>(2) * (T(1) + std::fabs(c.real()))) << w << " " << x;
    }
  }
  // Pure unit quaternions are half turns: log(i) = π/2 i.
  EXPECT_EQ(log(Q::i()), Q(0, pi / T(2), 0, 0));
  EXPECT_EQ(log(Q::k()), Q(0, 0, 0, pi / T(2)));
  // exp(π/2 n̂) = n̂ (cos(π/2) is the rounding of π, below ε).
  EXPECT_LE(max_abs_diff(exp(Q(0, 0, pi / T(2), 0)), Q::j()), tol<T>(1));
  // exp(π i) = −1: Euler's identity.
  EXPECT_LE(max_abs_diff(exp(Q(0, pi, 0, 0)), Q(-1, 0, 0, 0)), tol<T>(1));
  // Zero: ln 0 = −Inf, no direction.
  const Q l0 = log(Q::zero());
  EXPECT_EQ(l0.w(), -inf);
  EXPECT_EQ(l0.vec(), V3<T>::Zero());
  EXPECT_FALSE(checked_log(Q::zero()).has_value());
  // NaN anywhere: all-NaN.
  for (int i = 0; i < 4; ++i) {
    Q q(1, T(0.5), -T(0.25), T(2));
    q.coeffs()[i] = nan;
    EXPECT_TRUE(all_nan(exp(q))) << i;
    EXPECT_TRUE(all_nan(log(q))) << i;
    EXPECT_FALSE(checked_log(q).has_value()) << i;
    Q r(1, 0, 0, 0);  // NaN next to a zero vector part
    r.coeffs()[i] = nan;
    EXPECT_TRUE(all_nan(log(r))) << i;
    r.coeffs()[0] = T(-1);
    if (i != 0) {
      EXPECT_TRUE(all_nan(log(r))) << i;
    }
  }
  EXPECT_EQ(exp(Q(-inf, 1, 2, 3)), Q::zero());
  EXPECT_EQ(log(Q(inf, 0, 0, 0)).w(), inf);
  EXPECT_FALSE(checked_log(Q(inf, 0, 0, 0)).has_value());
  const Q q(T(0.5), T(-1), T(2), T(0.25));
  ASSERT_TRUE(checked_log(q).has_value());
  EXPECT_EQ(*checked_log(q), log(q));
}

// --- pow ---------------------------------------------------------------------------------------

TYPED_TEST(ExponentialTest, PowLaws) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> ut(0.0, 1.0);
  MaxError half{std::string("pow(q, 1/2)^2 - q, / |q|, ") + scalar_name<T>()};
  MaxError frac{std::string("angle(pow(q, t)) - t angle(q), unit q, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = (n % 2 == 0) ? test::random_quaternion<T>(rng) : test::random_unit_quaternion<T>(rng);
    const LD nq = q.template cast<LD>().norm();
    EXPECT_EQ(pow(q, T(0)), Quaternion<T>::identity());  // exp(0·log q) = exp(0) = 1 exactly
    // pow(q, ½)² = exp(½ log q)² = exp(log q): exp(log q)'s 8ε plus one product (2ε).
    const Quaternion<T> r = pow(q, T(0.5));
    const LD e = max_abs_diff((r * r).template cast<LD>(), q.template cast<LD>()) / (nq * ld_eps<T>());
    half.add(e);
    ASSERT_LE(e, 10) << q;
    ASSERT_LE(max_abs_diff(pow(q, T(1)), q), tol<T>(8) * static_cast<T>(nq)) << q;  // = exp(log q)
    ASSERT_LE(max_abs_diff(pow(q, T(-1)) * q, Quaternion<T>::identity()), tol<T>(10)) << q;
    if (n % 2 == 1) {
      // Fractional rotations: for the canonical q the rotation vector scales by t.
      const Quaternion<T> c = q.w() < 0 ? Quaternion<T>(-q) : q;
      const T t = static_cast<T>(ut(rng));
      const V3<LD> expect = ref_rotation_vector(c) * static_cast<LD>(t);
      const LD ef = (to_rotation_vector(pow(c, t)).template cast<LD>() - expect).norm() / ld_eps<T>();
      frac.add(ef);
      ASSERT_LE(ef, 8) << c << " t=" << t;  // |φ| ≤ π: log, t·, exp, to_rotation_vector ≈ 2ε·π
    }
  }
  half.print();
  frac.print();
  // The branch cut: pow(−1, ½) = i.
  EXPECT_LE(max_abs_diff(pow(Quaternion<T>(-1, 0, 0, 0), T(0.5)), Quaternion<T>::i()), tol<T>(1));
  // Zero: 0 for t > 0, NaN for t = 0.
  EXPECT_EQ(pow(Quaternion<T>::zero(), T(2)), Quaternion<T>::zero());
  EXPECT_TRUE(std::isnan(pow(Quaternion<T>::zero(), T(0)).w()));
}

// --- rotation vectors --------------------------------------------------------------------------

TYPED_TEST(ExponentialTest, FromRotationVectorMatchesEigenAngleAxis) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError err{std::string("from_rotation_vector vs Eigen AngleAxis, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const V3<T> phi = random_rotation_vector<T>(rng, 0.0L, static_cast<LD>(EIGEN_PI));
    const T theta = phi.norm();
    if (theta == T(0)) continue;
    const Quaternion<T> ours = from_rotation_vector(phi);
    const Quaternion<T> eigen = from_eigen(Eigen::Quaternion<T>(Eigen::AngleAxis<T>(theta, phi / theta)));
    const LD e = max_diff_ld(ours.template cast<LD>(), eigen.template cast<LD>()) / ld_eps<T>();
    err.add(e);
    ASSERT_LE(e, 4) << phi.transpose();  // each side ~1.5ε (Eigen also rounds |φ| and φ/|φ|)
  }
  err.print();
}

TYPED_TEST(ExponentialTest, ToRotationVectorMatchesEigenAngleAxis) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError err{std::string("to_rotation_vector vs Eigen angle*axis, / pi, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Eigen::AngleAxis<T> aa(to_eigen(q));
    const V3<T> eigen = aa.angle() * aa.axis();
    const LD e = (to_rotation_vector(q) - eigen).template cast<LD>().norm() / (EIGEN_PI * ld_eps<T>());
    err.add(e);
    ASSERT_LE(e, 4) << q;  // same formula in Eigen; the two differ by the roundings of |v|, atan2, /
  }
  err.print();
}

TYPED_TEST(ExponentialAccuracyTest, RotationVectorsAgainstLongDouble) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError to_err{std::string("to_rotation_vector uniform, rel, ") + scalar_name<T>()};
  MaxError from_err{std::string("from_rotation_vector |phi| <= 2pi, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const LD e = rel_err_eps(to_rotation_vector(q), ref_rotation_vector(q));
    to_err.add(e);
    ASSERT_LE(e, 4) << q;  // |v|² (~2ε), sqrt, atan2, division, product: ≤ 3.5ε
    const V3<T> phi = random_rotation_vector<T>(rng, 0.0L, 2 * static_cast<LD>(EIGEN_PI));
    const LD f = abs_err_eps(from_rotation_vector(phi), ref_from_rotation_vector(phi));
    from_err.add(f);
    ASSERT_LE(f, 3) << phi.transpose();  // θ² (~2ε) into cos, sin of θ/2 (≤ π·ε), one product
  }
  to_err.print();
  from_err.print();
}

TYPED_TEST(ExponentialTest, RotationVectorRoundTripsUniform) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError q_err{std::string("from(to(q)) - canonical q, ") + scalar_name<T>()};
  MaxError phi_err{std::string("to(from(phi)) - phi, |phi| < pi, ") + scalar_name<T>()};
  MaxError norm_err{std::string("| |from_rotation_vector(phi)| - 1 |, ") + scalar_name<T>()};
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const V3<T> phi = to_rotation_vector(q);
    ASSERT_LE(static_cast<LD>(phi.norm()), static_cast<LD>(EIGEN_PI) * (1 + 2 * ld_eps<T>())) << q;  // θ ∈ [0, π]
    const Quaternion<T> c = q.w() < 0 ? Quaternion<T>(-q) : q;
    const LD e = max_diff_ld(from_rotation_vector(phi), c) / ld_eps<T>();
    q_err.add(e);
    ASSERT_LE(e, 6) << q;  // the 4ε of to_rotation_vector (|φ| ≤ π) through from's 3ε
    const V3<T> psi = random_rotation_vector<T>(rng, 0.0L, 3.1L);
    const LD f = (to_rotation_vector(from_rotation_vector(psi)) - psi).template cast<LD>().norm() /
                 (psi.template cast<LD>().norm() * ld_eps<T>());
    phi_err.add(f);
    ASSERT_LE(f, 8) << psi.transpose();  // 3ε into q, recovered through atan2 (≤ 4ε)
    const LD en = std::fabs(from_rotation_vector(psi).template cast<LD>().norm() - 1) / ld_eps<T>();
    norm_err.add(en);
    ASSERT_LE(en, 2) << psi.transpose();  // cos² + (s|φ|)²: each term ~1ε, and they sum to 1
  }
  q_err.print();
  phi_err.print();
  norm_err.print();
}

TYPED_TEST(ExponentialTest, RotationVectorsNearIdentity) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> log_angle(-12.0L, -6.0L);
  MaxError to_err{std::string("to_rotation_vector theta in [1e-12, 1e-6], rel, ") + scalar_name<T>()};
  MaxError from_err{std::string("from_rotation_vector theta in [1e-12, 1e-6], ") + scalar_name<T>()};
  for (int n = 0; n < 20000; ++n) {
    const LD theta = std::pow(10.0L, log_angle(rng));
    Quaternion<T> q = rotation_by<T>(theta, rng);
    if (n % 2 == 1) q = -q;  // both signs: the small-angle branch canonicalises through 1/w
    const V3<T> phi = to_rotation_vector(q);
    // Relative to the long double formula on the same rounded q (which also holds for long
    // double: at these angles the trig reference and the series agree far below its ε).
    const LD e = rel_err_eps(phi, ref_rotation_vector(q));
    to_err.add(e);
    ASSERT_LE(e, 3) << q;  // 2v/w: one division; the series is 1 − θ²/12 ≈ 1
    const Quaternion<T> back = from_rotation_vector(phi);
    const LD f = abs_err_eps(back, ref_from_rotation_vector(phi));
    from_err.add(f);
    ASSERT_LE(f, 1) << phi.transpose();  // polynomial, last-bit exact: cos = 1, s·φ one product
    ASSERT_LE(max_abs_diff(back, q.w() < 0 ? Quaternion<T>(-q) : q), tol<T>(2)) << q;
  }
  to_err.print();
  from_err.print();
  // Exact zero both ways.
  EXPECT_EQ(to_rotation_vector(Quaternion<T>::identity()), V3<T>::Zero());
  EXPECT_EQ(to_rotation_vector(Quaternion<T>(-1, 0, 0, 0)), V3<T>::Zero());
  EXPECT_EQ(from_rotation_vector(V3<T>::Zero()), Quaternion<T>::identity());
  // 1e-12 rad about z: the rotation vector is exactly recovered to the last bit.
  const V3<T> tiny(0, 0, T(1e-12));
  EXPECT_EQ(from_rotation_vector(tiny), Quaternion<T>(1, 0, 0, T(5e-13)));
  EXPECT_LE(std::fabs(to_rotation_vector(from_rotation_vector(tiny)).z() - T(1e-12)), T(1e-12) * tol<T>(1));
}

TYPED_TEST(ExponentialTest, RotationVectorsNearHalfTurn) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> off(0.0L, 1e-6L);
  const LD pi = static_cast<LD>(EIGEN_PI);
  MaxError err{std::string("to_rotation_vector within 1e-6 of pi, rel, ") + scalar_name<T>()};
  MaxError rt{std::string("from(to(q)) within 1e-6 of pi, ") + scalar_name<T>()};
  for (int n = 0; n < 20000; ++n) {
    Quaternion<T> q = rotation_by<T>(pi - off(rng), rng);
    if (n % 2 == 1) q = -q;  // w of both signs around 0
    const V3<T> phi = to_rotation_vector(q);
    if constexpr (!std::is_same_v<T, LD>) {
      const LD e = rel_err_eps(phi, ref_rotation_vector(q));
      err.add(e);
      ASSERT_LE(e, 4) << q;  // as for uniform rotations: atan2 near π/2 is well conditioned
    }
    ASSERT_LE(static_cast<LD>(phi.norm()), pi * (1 + 2 * ld_eps<T>())) << q;
    const Quaternion<T> c = q.w() < 0 ? Quaternion<T>(-q) : q;
    const LD e2 = max_diff_ld(from_rotation_vector(phi), c) / ld_eps<T>();
    rt.add(e2);
    ASSERT_LE(e2, 6) << q;  // as in the uniform round trip
  }
  if (!std::is_same_v<T, LD>) err.print();
  rt.print();
  // Exact half turns about random axes and about the axes themselves: θ = π, axis as given.
  for (int n = 0; n < 1000; ++n) {
    const V3<T> a = test::random_unit_vector<T>(rng);
    const V3<T> phi = to_rotation_vector(Quaternion<T>(0, a));
    ASSERT_LE(rel_err_eps(phi, (pi / a.template cast<LD>().norm()) * a.template cast<LD>()), 3) << a;  // π/|a|·a: 3 roundings
  }
  const T pi_t = detail::pi<T>();
  EXPECT_EQ(to_rotation_vector(Quaternion<T>::i()), V3<T>(pi_t, 0, 0));
  EXPECT_EQ(to_rotation_vector(Quaternion<T>::j()), V3<T>(0, pi_t, 0));
  EXPECT_EQ(to_rotation_vector(-Quaternion<T>::k()), V3<T>(0, 0, -pi_t));  // w = −0 < 0 is false: axis as v gives
  EXPECT_LE(max_abs_diff(from_rotation_vector(V3<T>(pi_t, 0, 0)), Quaternion<T>::i()), tol<T>(1));
}

TYPED_TEST(ExponentialTest, ContinuousAcrossSeriesLimits) {
  using T = TypeParam;
  const LD limit_atan = static_cast<LD>(detail::AtanRatioSeriesLimit<T>::value);
  const LD limit_half = static_cast<LD>(detail::HalfAngleSeriesLimit<T>::value);
  MaxError err{std::string("series/trig switch: neighbours' difference, ") + scalar_name<T>()};
  auto ulps = [](T a, T b) { return std::fabs(static_cast<LD>(a) - static_cast<LD>(b)) / (std::fabs(static_cast<LD>(a)) * ld_eps<T>()); };
  // to_rotation_vector and log on q = (1, x, 0, 0): the series for x² ≤ limit (w = 1).
  {
    const T x0 = static_cast<T>(std::sqrt(limit_atan));
    T below = x0, above = x0;
    while (!(below * below <= T(limit_atan))) below = std::nextafter(below, T(0));
    above = std::nextafter(below, T(1));
    ASSERT_GT(above * above, T(limit_atan));  // the two neighbours take different branches
    const T f_below = to_rotation_vector(Quaternion<T>(1, below, 0, 0)).x();
    const T f_above = to_rotation_vector(Quaternion<T>(1, above, 0, 0)).x();
    // The function itself moves by (1 − O(x²))·1 ulp of x between them: ≤ 1 ulp; allow 2.
    err.add(ulps(f_below, f_above));
    EXPECT_LE(ulps(f_below, f_above), 2);
    const T l_below = log(Quaternion<T>(1, below, 0, 0)).x();
    const T l_above = log(Quaternion<T>(1, above, 0, 0)).x();
    err.add(ulps(l_below, l_above));
    EXPECT_LE(ulps(l_below, l_above), 2);
    // Both branches against the reference, over a window of ±64 ulps around the switch.
    T x = below;
    for (int k = 0; k < 64; ++k) x = std::nextafter(x, T(0));
    for (int k = 0; k < 128; ++k, x = std::nextafter(x, T(1))) {
      const Quaternion<T> q(1, x, 0, 0);
      const LD ref = ref_rotation_vector(q).x();
      ASSERT_LE(std::fabs(static_cast<LD>(to_rotation_vector(q).x()) - ref) / (ref * ld_eps<T>()), 2) << x;
    }
  }
  // from_rotation_vector and exp: the polynomial for θ² ≤ limit.
  {
    const T t0 = static_cast<T>(std::sqrt(limit_half));
    T below = t0;
    while (!(below * below <= T(limit_half))) below = std::nextafter(below, T(0));
    const T above = std::nextafter(below, T(1));
    ASSERT_GT(above * above, T(limit_half));
    const Quaternion<T> qb = from_rotation_vector(V3<T>(0, below, 0));
    const Quaternion<T> qa = from_rotation_vector(V3<T>(0, above, 0));
    err.add(ulps(qb.w(), qa.w()));
    err.add(ulps(qb.y(), qa.y()));
    EXPECT_LE(ulps(qb.w(), qa.w()), 2);
    EXPECT_LE(ulps(qb.y(), qa.y()), 2);
    const Quaternion<T> eb = exp(Quaternion<T>(0, 0, below / T(2), 0));
    const Quaternion<T> ea = exp(Quaternion<T>(0, 0, above / T(2), 0));
    EXPECT_LE(ulps(eb.w(), ea.w()), 2);
    EXPECT_LE(ulps(eb.y(), ea.y()), 2);
  }
  err.print();
}

TYPED_TEST(ExponentialTest, RotationVectorBadInputs) {
  using T = TypeParam;
  using Q = Quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  auto is_nan3 = [](const V3<T>& v) { return std::isnan(v.x()) && std::isnan(v.y()) && std::isnan(v.z()); };
  EXPECT_TRUE(is_nan3(to_rotation_vector(Q::zero())));
  EXPECT_FALSE(checked_to_rotation_vector(Q::zero()).has_value());
  for (int i = 0; i < 4; ++i) {
    Q q(T(0.5), T(0.5), T(-0.5), T(0.5));
    q.coeffs()[i] = nan;
    EXPECT_TRUE(is_nan3(to_rotation_vector(q))) << i;
    EXPECT_FALSE(checked_to_rotation_vector(q).has_value()) << i;
  }
  EXPECT_TRUE(std::isnan(to_rotation_vector(Q(1, inf, 0, 0)).x()));  // NaN where the Inf is
  EXPECT_FALSE(checked_to_rotation_vector(Q(1, inf, 0, 0)).has_value());
  EXPECT_EQ(to_rotation_vector(Q(inf, 1, 0, 0)), V3<T>::Zero());  // documented limit
  EXPECT_FALSE(checked_to_rotation_vector(Q(inf, 1, 0, 0)).has_value());
  for (int i = 0; i < 3; ++i) {
    V3<T> phi(T(0.1), T(-0.2), T(0.3));
    phi[i] = nan;
    EXPECT_TRUE(all_nan(from_rotation_vector(phi))) << i;
    phi[i] = inf;
    EXPECT_TRUE(all_nan(from_rotation_vector(phi))) << i;
  }
  // Non-unit q: scale-invariant, the rotation vector of q/|q|.
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int n = 0; n < 10000; ++n) {
    const Q q = test::random_unit_quaternion<T>(rng);
    const V3<T> phi = to_rotation_vector(q);
    for (const T s : {T(1e-3), T(7), T(-3), T(1e3)}) {
      // the scaled q is one rounding away from s·q: ~2ε relative on the angle and axis
      ASSERT_LE((to_rotation_vector(q * s) - phi).norm(), tol<T>(4) * static_cast<T>(EIGEN_PI)) << q << " s=" << s;
    }
  }
  const Q q(T(0.5), T(0.5), T(-0.5), T(0.5));
  ASSERT_TRUE(checked_to_rotation_vector(q).has_value());
  EXPECT_EQ(*checked_to_rotation_vector(q), to_rotation_vector(q));
  // Angles beyond π: not wrapped, w < 0 (same rotation as the wrapped vector).
  const Q big = from_rotation_vector(V3<T>(0, 0, T(4)));
  EXPECT_LT(big.w(), 0);
  EXPECT_LE(std::fabs(to_rotation_vector(big).z() - (T(4) - T(2) * detail::pi<T>())), tol<T>(8));
}

// --- derivatives through ceres::Jet ------------------------------------------------------------

#if HAMILTON_HAVE_CERES_JET
using J3 = ceres::Jet<double, 3>;
using J4 = ceres::Jet<double, 4>;

TEST(ExponentialJet, FromRotationVectorJacobianAtZero) {
  const V3<J3> phi(J3(0.0, 0), J3(0.0, 1), J3(0.0, 2));
  const Quaternion<J3> q = from_rotation_vector(phi);
  EXPECT_EQ(q.w().a, 1.0);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(q.w().v[j], 0.0) << j;  // ∂w/∂φ = 0
    for (int i = 0; i < 3; ++i) EXPECT_EQ(q.vec()[i].v[j], i == j ? 0.5 : 0.0) << i << j;  // ½ I
  }
}

/// Analytic Jacobian of exp(φ/2): ∂w/∂φ = −(s/2) φᵀ, ∂(sφ)/∂φ = s I + φ (ds/dθ) φᵀ/θ with
/// s = sin(θ/2)/θ, ds/dθ = (θ cos(θ/2)/2 − sin(θ/2))/θ², in long double.
Eigen::Matrix<LD, 4, 3> analytic_jacobian(const V3<LD>& phi) {
  const LD th = phi.norm();
  const LD s = std::sin(th / 2) / th;
  const LD ds = (th * std::cos(th / 2) / 2 - std::sin(th / 2)) / (th * th);
  Eigen::Matrix<LD, 4, 3> jac;
  jac.row(0) = -(s / 2) * phi.transpose();
  jac.bottomRows<3>() = s * Eigen::Matrix<LD, 3, 3>::Identity() + (ds / th) * phi * phi.transpose();
  return jac;
}

TEST(ExponentialJet, FromRotationVectorJacobianBothBranches) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (const LD theta : {1e-6L, 1e-3L, 0.1L, 0.19L, 0.21L, 1.0L, 3.0L}) {
    for (int n = 0; n < 100; ++n) {
      const V3<double> phi = (theta * test::random_unit_vector<LD>(rng)).cast<double>();
      const V3<J3> pj(J3(phi.x(), 0), J3(phi.y(), 1), J3(phi.z(), 2));
      const Quaternion<J3> q = from_rotation_vector(pj);
      const Eigen::Matrix<LD, 4, 3> ref = analytic_jacobian(phi.cast<LD>());
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
          // Jet arithmetic through the polynomial or sin/cos: a few roundings per entry; the
          // cancellation in ds/dθ for small θ is in the reference only (long double).
          ASSERT_NEAR(q.coeffs()[i].v[j], static_cast<double>(ref(i, j)), tol<double>(8)) << theta << " " << i << j;
    }
  }
}

TEST(ExponentialJet, ToRotationVectorLogExpJacobiansAtIdentity) {
  const Quaternion<J4> one(J4(1.0, 0), J4(0.0, 1), J4(0.0, 2), J4(0.0, 3));
  const V3<J4> phi = to_rotation_vector(one);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(phi[i].a, 0.0);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(phi[i].v[j], j == i + 1 ? 2.0 : 0.0) << i << j;  // [0 | 2I]
  }
  const Quaternion<J4> l = log(one);  // d log at 1 is the identity map
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(l.coeffs()[i].v[j], i == j ? 1.0 : 0.0) << i << j;
  const Quaternion<J4> zero(J4(0.0, 0), J4(0.0, 1), J4(0.0, 2), J4(0.0, 3));
  const Quaternion<J4> e = exp(zero);  // d exp at 0 is the identity map
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(e.coeffs()[i].v[j], i == j ? 1.0 : 0.0) << i << j;
}

TEST(ExponentialJet, RotationVectorRoundTripJacobianIsIdentity) {
  // d(to ∘ from) = I for |φ| < π, through both branches of each (and the sign flip of
  // to_rotation_vector is not met: w = cos(θ/2) > 0).
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> log_angle(-8.0L, std::log10(3.0L));
  for (int n = 0; n < 10000; ++n) {
    const V3<double> phi = (std::pow(10.0L, log_angle(rng)) * test::random_unit_vector<LD>(rng)).cast<double>();
    const V3<J3> pj(J3(phi.x(), 0), J3(phi.y(), 1), J3(phi.z(), 2));
    const V3<J3> back = to_rotation_vector(from_rotation_vector(pj));
    const double theta = phi.norm();
    // Jacobian entries of each map are O(1) except ~1/sin(θ/2) growth towards π: 16ε·(1 + θ/sin(π−θ)).
    const double bound = tol<double>(16) * (1.0 + theta / std::sin(static_cast<double>(EIGEN_PI) - theta));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) ASSERT_NEAR(back[i].v[j], i == j ? 1.0 : 0.0, bound) << phi.transpose() << " " << i << j;
  }
}

TEST(ExponentialJet, LogExpChainRuleIsIdentity) {
  // d(exp∘log) = I wherever both are smooth, on both branches of each.
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int n = 0; n < 1000; ++n) {
    Quaternion<double> q = test::random_quaternion<double>(rng);
    if (n % 2) q = Quaternion<double>(std::fabs(q.w()) + 0.5, 1e-3 * q.vec());  // series branches
    const Quaternion<J4> qj(J4(q.w(), 0), J4(q.x(), 1), J4(q.y(), 2), J4(q.z(), 3));
    const Quaternion<J4> r = exp(log(qj));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        ASSERT_NEAR(r.coeffs()[i].v[j], i == j ? 1.0 : 0.0, tol<double>(32)) << q << " " << i << j;  // Jacobians of a 4ε map
  }
}
#endif

}  // namespace
}  // namespace hamilton
