// Point-set registration (registration.hpp) and the shared 4×4 eigen-solver
// (detail/symmetric_eigen4.hpp): exact recovery from noise-free points (random rotations, half
// turns, coplanar sets), agreement with Eigen::umeyama and with a long-double eigen-solve of the
// same N on noisy sets, scale, weights, and every degenerate class with its status.
//
// Error measures: rotation error = angular_distance(q, q_ref) in rad, divided by ε of T;
// translation error relative to the RMS spread of the target plus its centroid's norm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/registration.hpp"
#include "registration_support.hpp"
#include "rotation_support.hpp"
#include "test_support.hpp"

namespace {

using namespace hamilton;
using hamilton::test::eps;
using hamilton::test::tol;
using test::Points;
using test::Real;

template <class T>
class Registration : public ::testing::Test {};
#ifndef HAMILTON_REGISTRATION_SCALAR_TYPES
// float and double here; long double in test_registration_long_double.cpp (a unit of its own for
// compile time; the test names are the same).
#define HAMILTON_REGISTRATION_SCALAR_TYPES float, double
#define HAMILTON_REGISTRATION_UNTYPED_TESTS 1
#endif
using RegistrationScalarTypes = ::testing::Types<HAMILTON_REGISTRATION_SCALAR_TYPES>;
TYPED_TEST_SUITE(Registration, RegistrationScalarTypes, test::ScalarNames);

using test::print_max;

using test::coplanar_cloud;
using test::random_cloud;
using test::reference_rotation;
using test::transform_exact;

/// (λ₁ − λ₂)/‖N‖_F of Horn's N in long double.
template <class T>
Real reference_gap(const Points<T>& a, const Points<T>& b) {
  return test::reference_registration_gap(a, b);
}

template <class T>
T rotation_error(const Quaternion<T>& q, const Quaternion<Real>& ref) {
  return static_cast<T>(angular_distance(q.template cast<Real>(), ref));
}

// --- the 4×4 solver ----------------------------------------------------------------------------

TYPED_TEST(Registration, Adjugate4IsTheAdjugate) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  for (int c = 0; c < 1000; ++c) {
    Eigen::Matrix<T, 4, 4> m;
    for (int i = 0; i < 16; ++i) m(i) = static_cast<T>(std::normal_distribution<double>(0, 1)(rng));
    const Eigen::Matrix<T, 4, 4> p = m * detail::adjugate4(m);
    // Entries of m·adj(m) are sums of 4 products of 4 factors ~N(0,1): 64 ε of their magnitude (~30).
    EXPECT_LE((p - m.determinant() * Eigen::Matrix<T, 4, 4>::Identity()).cwiseAbs().maxCoeff(), tol<T>(64) * T(30));
  }
}

/// Random symmetric 4×4 with eigenvalues (λ, λ − gap, …) in a random basis, built in long double.
template <class T, class Rng>
Eigen::Matrix<T, 4, 4> symmetric_with_gap(Rng& rng, Real gap, Eigen::Matrix<Real, 4, 1>* v1) {
  const Eigen::Matrix<Real, 4, 4> Q = test::random_orthogonal4(rng);  // Haar on SO(4)
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<Real, 4, 1> d(1.0L, 1.0L - gap, static_cast<Real>(u(rng)) * (1.0L - gap), static_cast<Real>(u(rng)));
  d(3) = std::min(d(3), 1.0L - gap);
  *v1 = Q.col(0);
  return (Q * d.asDiagonal() * Q.transpose()).template cast<T>();
}

TYPED_TEST(Registration, DominantEigenBothMethodsAgainstLongDouble) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst_poly = 0, worst_jacobi = 0, worst_value = 0;
  int poly_used = 0;
  const int cases = 20000;
  for (int c = 0; c < cases; ++c) {
    // gap from 1 down to 1e-3: the polynomial path runs down to its threshold, Jacobi below.
    const Real gap = std::pow(10.0L, -3.0L * static_cast<Real>(c % 100) / 99.0L);
    Eigen::Matrix<Real, 4, 1> v;
    const Eigen::Matrix<T, 4, 4> K = symmetric_with_gap<T>(rng, gap, &v);
    const test::Eigen4Reference es = test::eigen4_reference(K.template cast<Real>());
    // The referee checks itself: its residual must stay below the scalars under test's own
    // rounding (measured ≤ 5.1e-17 ≈ 470 ε_ld, an outlier to be understood; typically ~90 ε_ld):
    // ε_double / 2 keeps it below the ≥ 1 ε errors measured here in float and double.
    ASSERT_LE(es.residual, static_cast<Real>(eps<double>()) / 2);
    const Eigen::Matrix<Real, 4, 1> ref = es.vectors.col(3);
    const Real rgap = es.values(3) - es.values(2);
    const auto e = detail::dominant_eigen4<T>(K);
    const auto j = detail::dominant_eigen4<T>(K, std::numeric_limits<T>::infinity(), true);
    // Eigenvector error × gap / ‖K‖: the condition-free part (perturbation theory: ε ‖K‖ / gap).
    // The chord |x ∓ ref| (≈ the angle), not √(1 − (x·ref)²): that loses half the digits.
    const auto err = [&](const Eigen::Matrix<T, 4, 1>& x) {
      const Eigen::Matrix<Real, 4, 1> xl = x.template cast<Real>();
      const Real s = std::min((xl - ref).norm(), (xl + ref).norm());
      return static_cast<double>(s * rgap / static_cast<Real>(eps<T>()));
    };
    if (e.method == detail::Eigen4Method::characteristic_polynomial) {
      ++poly_used;
      worst_poly = std::max(worst_poly, err(e.vector));
    }
    worst_jacobi = std::max(worst_jacobi, err(j.vector));
    worst_value = std::max(worst_value, static_cast<double>(std::abs(static_cast<Real>(e.value) - es.values(3)) /
                                                          static_cast<Real>(eps<T>())));
    // λ₂ (only used for the reported gap): when λ₂ ≈ λ₃ ≈ λ₄ the deflated cubic has a near-
    // triple root, which Newton reaches only to ~ε^{1/3} ‖K‖ (‖K‖ = O(1) here); measured ≤ 3.4
    // ε^{1/3} in double. For float the cubic runs in double (symmetric_eigen4.hpp): measured
    // ≤ 5e-4 = 0.1 ε_float^{1/3} over this set (it was 12 ε^{1/3} in float).
    EXPECT_NEAR(static_cast<double>(e.second), static_cast<double>(es.values(2)), 8 * std::cbrt(static_cast<double>(eps<T>())));
  }
  print_max<T>("dominant eigenvector (polynomial path), sin(angle) x gap", worst_poly);
  print_max<T>("dominant eigenvector (Jacobi), sin(angle) x gap", worst_jacobi);
  print_max<T>("dominant eigenvalue, |K| = 1", worst_value);
  std::printf("[ info    ] polynomial path taken in %d of %d cases\n", poly_used, cases);
  // Eigenvector error × gap ≤ C ε ‖K‖ (perturbation theory, Golub & Van Loan Thm 8.1.12);
  // measured C ≤ 3 (both paths); 16 for margin. Eigenvalue: a few ε ‖K‖ from rounding K and
  // the polynomial's coefficients, measured ≤ 20; 32.
  EXPECT_LE(worst_poly, 16.0);
  EXPECT_LE(worst_jacobi, 16.0);
  EXPECT_LE(worst_value, 32.0);
}

// --- exact recovery ------------------------------------------------------------------------------

TYPED_TEST(Registration, RecoversNoiseFreeTransforms) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const auto sets = test::make_rotation_sets<T>(rng, 2000);
  double worst_rot = 0, worst_t = 0;
  int thin = 0;
  std::uniform_int_distribution<int> count(3, 40);
  for (const auto& [name, qs] : sets.all()) {
    double set_worst = 0;
    for (std::size_t c = 0; c < std::min<std::size_t>(qs->size(), 2000); ++c) {
      const Quaternion<T> q = (*qs)[c];
      const bool planar = c % 3 == 0;
      const Points<T> a = planar ? coplanar_cloud<T>(rng, count(rng)) : random_cloud<T>(rng, count(rng));
      const Eigen::Matrix<T, 3, 1> t = test::random_vector<T>(rng, 10.0);
      const Points<T> b = transform_exact(a, q, t);
      const auto r = register_points(a, b);
      if (r.status == RegistrationStatus::collinear_points) {
        // Only a genuinely thin random triangle/cloud may be called collinear: its long-double
        // relative gap must be at the threshold √ε (to the rounding of the gap itself).
        ++thin;
        EXPECT_LE(static_cast<double>(reference_gap(a, b)), 2 * std::sqrt(static_cast<double>(eps<T>()))) << name << " case " << c;
        continue;
      }
      ASSERT_EQ(r.status, RegistrationStatus::ok) << name << " case " << c;
      // × relative gap: a thin set determines the rotation only to ε/gap; this is the
      // conditioning-free part of the error.
      const double e = static_cast<double>(static_cast<Real>(rotation_error(r.rotation, canonical(q).template cast<Real>())) *
                                           static_cast<Real>(r.relative_gap) / static_cast<Real>(eps<T>()));
      set_worst = std::max(set_worst, e);
      worst_t = std::max(worst_t, static_cast<double>((r.translation - t).norm() / (T(10) * eps<T>())));
      EXPECT_EQ(r.scale, T(1));
      EXPECT_GE(r.rotation.w(), T(0));
      EXPECT_NEAR(static_cast<double>(r.rotation.norm()), 1.0, 4 * static_cast<double>(eps<T>()));
    }
    std::printf("[ max err ] rotation recovery x relative gap (%s) %s: %.3g eps\n", name, test::scalar_name<T>(), set_worst);
    worst_rot = std::max(worst_rot, set_worst);
  }
  print_max<T>("translation recovery / 10", worst_t);
  std::printf("[ info    ] %d thin random sets reported collinear_points\n", thin);
  // Rounding N's entries moves its eigenvector by ≤ C ε ‖N‖/gap; measured C ≤ 4 over all sets; 16.
  EXPECT_LE(worst_rot, 16.0);
  // Translation: t = b̄ − R ā with |ā| ≤ 1, |t| ≤ 10√3, plus the rotation error × |ā| on thin sets.
  EXPECT_LE(worst_t, 1e4);
}

TYPED_TEST(Registration, WellSpreadCloudsAreRecoveredToFewEps) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0, worst_planar = 0, worst_half = 0;
  for (int c = 0; c < 3000; ++c) {
    const Quaternion<T> q = c % 4 == 0 ? Quaternion<T>(T(0), test::random_unit_vector<T>(rng)) : test::random_unit_quaternion<T>(rng);
    const bool planar = c % 2 == 1;
    const Points<T> a = planar ? coplanar_cloud<T>(rng, 200) : random_cloud<T>(rng, 200);
    const Points<T> b = transform_exact(a, q, test::random_vector<T>(rng, 2.0));
    const auto r = register_points(a, b);
    ASSERT_TRUE(r.ok());
    const double e = static_cast<double>(rotation_error(r.rotation, canonical(q).template cast<Real>()) / eps<T>());
    (planar ? worst_planar : worst) = std::max(planar ? worst_planar : worst, e);
    if (c % 4 == 0) worst_half = std::max(worst_half, e);
  }
  print_max<T>("rotation recovery, 200 points in a box", worst);
  print_max<T>("rotation recovery, 200 coplanar points", worst_planar);
  print_max<T>("rotation recovery, half turns", worst_half);
  // 200 well-spread points: the rotation is determined to ~ε; measured ≤ 4 ε, bound 8.
  EXPECT_LE(worst, 8.0);
  EXPECT_LE(worst_planar, 8.0);
}

// --- against Eigen::umeyama and a long-double optimum on noisy data -------------------------------

TYPED_TEST(Registration, NoisyMatchesUmeyamaAndLongDouble) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.05);
  double worst_ref = 0, worst_umeyama = 0, worst_scale = 0, worst_rms = 0;
  for (int c = 0; c < 2000; ++c) {
    const Eigen::Index n = 5 + c % 100;
    const Points<T> a = random_cloud<T>(rng, n, 1.0, Eigen::Vector3d(3, -2, 5));
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const T s = static_cast<T>(0.5 + 0.01 * (c % 150));
    Points<T> b = transform_exact(a, q, test::random_vector<T>(rng, 5.0), s);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(noise(rng));
    const auto r = register_points(a, b);
    ASSERT_TRUE(r.ok());
    const Quaternion<Real> ref = reference_rotation(a, b);
    const Eigen::Matrix<T, 4, 4> U = test::umeyama_transform(a, b, false);
    const Quaternion<Real> qu = from_rotation_matrix(Eigen::Matrix<T, 3, 3>(U.template topLeftCorner<3, 3>())).template cast<Real>();
    const double e_ref = static_cast<double>(rotation_error(r.rotation, ref) / eps<T>());
    const double e_um = static_cast<double>(angular_distance(r.rotation.template cast<Real>(), qu) / static_cast<Real>(eps<T>()));
    worst_ref = std::max(worst_ref, e_ref);
    worst_umeyama = std::max(worst_umeyama, e_um);
    // RMS against a direct long-double evaluation of the residual at our transform.
    const Points<Real> res = b.template cast<Real>() -
                             ((static_cast<Real>(r.scale) * to_rotation_matrix(r.rotation.template cast<Real>()) * a.template cast<Real>()).colwise() +
                              r.translation.template cast<Real>());
    const Real rms = std::sqrt(res.colwise().squaredNorm().mean());
    worst_rms = std::max(worst_rms, static_cast<double>(std::abs(static_cast<Real>(r.rms) - rms) / rms / static_cast<Real>(eps<T>())));
    // Scale against umeyama's with_scaling.
    const auto rs = register_points_with_scale(a, b);
    ASSERT_TRUE(rs.ok());
    const Eigen::Matrix<T, 4, 4> Us = test::umeyama_transform(a, b, true);
    const T su = Us.template topLeftCorner<3, 3>().col(0).norm();
    worst_scale = std::max(worst_scale, static_cast<double>(std::abs(rs.scale - su) / su / eps<T>()));
    EXPECT_LE(static_cast<double>(rotation_error(rs.rotation, ref) / eps<T>()), 64.0);  // same rotation as the rigid fit
  }
  print_max<T>("noisy rotation vs long-double optimum", worst_ref);
  print_max<T>("noisy rotation vs Eigen::umeyama", worst_umeyama);
  print_max<T>("scale vs Eigen::umeyama(with_scaling)", worst_scale);
  print_max<T>("rms vs direct long-double residual (relative)", worst_rms);
  // Noise 0.05 on unit clouds, 5–104 points: gaps ≳ 0.1 ‖N‖; the optimum is determined to
  // ε ‖N‖/gap. Measured ≤ ~20 ε vs the reference; umeyama carries its own SVD rounding.
  EXPECT_LE(worst_ref, 64.0);
  EXPECT_LE(worst_umeyama, 128.0);
  EXPECT_LE(worst_scale, 128.0);
  // rms is summed from the residuals (registration.hpp): a few ε of (rms + coordinates), and the
  // coordinates here are ≤ ~10 × rms: measured ≤ 43 ε (long double), ≤ 4 ε (float); 256.
  EXPECT_LE(worst_rms, 256.0);
}

TYPED_TEST(Registration, ScaleIsRecoveredExactly) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0;
  for (int c = 0; c < 1000; ++c) {
    const Points<T> a = random_cloud<T>(rng, 30);
    const T s = static_cast<T>(std::pow(10.0, (c % 9) - 4.0));  // 1e-4 … 1e4
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    // t scaled with s: a translation much larger than the scaled cloud would round its points
    // away (that is the data's conditioning, not the method's).
    const Eigen::Matrix<T, 3, 1> t = s * test::random_vector<T>(rng);
    const auto r = register_points_with_scale(a, transform_exact(a, q, t, s));
    ASSERT_TRUE(r.ok());
    worst = std::max(worst, static_cast<double>(std::abs(r.scale - s) / s / eps<T>()));
    // 30 random points: rotation to ε/gap as in RecoversNoiseFreeTransforms.
    EXPECT_LE(static_cast<double>(static_cast<Real>(rotation_error(r.rotation, canonical(q).template cast<Real>())) * static_cast<Real>(r.relative_gap) /
                                  static_cast<Real>(eps<T>())),
              16.0);
  }
  print_max<T>("scale recovery (relative)", worst);
  EXPECT_LE(worst, 64.0);  // λ₁/Σ|a'|², both sums of N = 30 terms: measured ≤ ~10 ε
}

TYPED_TEST(Registration, AnyDataScale) {
  // Coordinates from 1e-12 to 1e12 (float: 1e-6 to 1e6): N's entries span the square of that and
  // its characteristic polynomial the 4th power; the solver works on N/‖N‖, so nothing over- or
  // underflows (float overflowed at 1e4-point clouds of unit size before that normalisation).
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const int top = std::is_same_v<T, float> ? 6 : 12;
  double worst = 0;
  for (int e = -top; e <= top; e += 2) {
    const T scale = static_cast<T>(std::pow(10.0, e));
    for (int c = 0; c < 20; ++c) {
      const Points<T> a = scale * random_cloud<T>(rng, 1000);
      const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
      const auto r = register_points(a, transform_exact(a, q, Eigen::Matrix<T, 3, 1>(scale * test::random_vector<T>(rng))));
      ASSERT_TRUE(r.ok()) << "scale 1e" << e;
      worst = std::max(worst, static_cast<double>(rotation_error(r.rotation, canonical(q).template cast<Real>()) / eps<T>()));
    }
  }
  print_max<T>("rotation recovery, 1000 points, scales 1e-12..1e12", worst);
  EXPECT_LE(worst, 8.0);  // well-spread clouds: a few ε, as in WellSpreadCloudsAreRecoveredToFewEps
}

TYPED_TEST(Registration, WeightsActLikeRepetition) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int c = 0; c < 200; ++c) {
    const Points<T> a = random_cloud<T>(rng, 8);
    Points<T> b = transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng));
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(noise(rng));
    std::vector<T> w(8);
    Points<T> ar(3, 0), br(3, 0);
    for (int i = 0; i < 8; ++i) {
      const int k = i % 3;  // 0, 1 or 2 copies
      w[static_cast<std::size_t>(i)] = static_cast<T>(k);
      for (int j = 0; j < k; ++j) {
        ar.conservativeResize(3, ar.cols() + 1);
        br.conservativeResize(3, br.cols() + 1);
        ar.col(ar.cols() - 1) = a.col(i);
        br.col(br.cols() - 1) = b.col(i);
      }
    }
    const auto rw = register_points(a, b, w);
    const auto rr = register_points(ar, br);
    ASSERT_TRUE(rw.ok());
    ASSERT_TRUE(rr.ok());
    // Same sums up to summation order: a few ε / gap.
    EXPECT_LE(static_cast<double>(angular_distance(rw.rotation, rr.rotation)), 64 * static_cast<double>(eps<T>()));
    EXPECT_LE(static_cast<double>((rw.translation - rr.translation).norm()), 64 * static_cast<double>(eps<T>()));
    // rms from the residuals, summed in a different order and at a rotation a few ε/gap apart:
    // a few ε of (rms + coordinates); coordinates ≤ ~20 rms here, so well inside 1024 ε.
    // (compared in T: rounded to double, long double's 1024 ε would be below double's resolution)
    using std::abs;
    EXPECT_LE(abs(rw.rms - rr.rms), T(1024) * eps<T>() * rr.rms) << rw.rms << " vs " << rr.rms;
    // An Eigen vector of weights gives the same as the std::vector.
    const Eigen::Matrix<T, Eigen::Dynamic, 1> we = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>(w.data(), 8);
    EXPECT_EQ(register_points(a, b, we).rotation, rw.rotation);
  }
}

TYPED_TEST(Registration, InputKinds) {
  using T = TypeParam;
  auto rng = test::make_rng();
  const Points<T> a = random_cloud<T>(rng, 6);
  const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
  const Points<T> b = transform_exact(a, q, test::random_vector<T>(rng));
  const auto r = register_points(a, b);
  // Fixed-size 3×6, dynamic MatrixX (runtime 3 rows), the top of a 4×N homogeneous matrix, a Map with stride.
  const Eigen::Matrix<T, 3, 6> af = a, bf = b;
  EXPECT_EQ(register_points(af, bf).rotation, r.rotation);
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ad = a, bd = b;
  EXPECT_EQ(register_points(ad, bd).rotation, r.rotation);
  Eigen::Matrix<T, 4, Eigen::Dynamic> ah(4, 6), bh(4, 6);
  ah.template topRows<3>() = a;
  bh.template topRows<3>() = b;
  ah.row(3).setOnes();
  bh.row(3).setOnes();
  EXPECT_EQ(register_points(ah.template topRows<3>(), bh.template topRows<3>()).rotation, r.rotation);
  const Eigen::Map<const Points<T>, 0, Eigen::OuterStride<>> am(ah.data(), 3, 6, Eigen::OuterStride<>(4));
  EXPECT_EQ(register_points(am, bh.template topRows<3>()).rotation, r.rotation);
  const Eigen::Matrix<T, 3, 1> p = a.col(2);
  EXPECT_LE(static_cast<double>((r.apply(p) - b.col(2)).norm()), 1e3 * static_cast<double>(eps<T>()));
  // A dynamic-size matrix with 4 rows is not 3×N (a fixed 4-row one does not compile).
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ahd = ah, bhd = bh;
  EXPECT_EQ(register_points(ahd, bhd).status, RegistrationStatus::size_mismatch);
}

// --- degenerate input -----------------------------------------------------------------------------

TYPED_TEST(Registration, DegenerateInputGetsAStatus) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Points<T> a = random_cloud<T>(rng, 10);
  const Points<T> b = transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng));
  const auto is_nan = [](const Quaternion<T>& q) { return std::isnan(q.w()) && std::isnan(q.x()); };

  EXPECT_EQ(register_points(a, Points<T>(b.leftCols(9))).status, RegistrationStatus::size_mismatch);
  EXPECT_EQ(register_points(Points<T>(a.leftCols(2)), Points<T>(b.leftCols(2))).status, RegistrationStatus::too_few_points);
  EXPECT_EQ(register_points(Points<T>(3, 0), Points<T>(3, 0)).status, RegistrationStatus::too_few_points);
  for (const T bad : {nan, inf, -inf}) {
    Points<T> an = a;
    an(1, 4) = bad;
    const auto r = register_points(an, b);
    EXPECT_EQ(r.status, RegistrationStatus::non_finite);
    EXPECT_TRUE(is_nan(r.rotation));
    EXPECT_EQ(register_points(a, an).status, RegistrationStatus::non_finite);
    std::vector<T> w(10, T(1));
    w[3] = bad;
    EXPECT_EQ(register_points(a, b, w).status, RegistrationStatus::non_finite);
  }
  {
    std::vector<T> w(10, T(1));
    w[5] = T(-1);
    EXPECT_EQ(register_points(a, b, w).status, RegistrationStatus::invalid_weights);
    EXPECT_EQ(register_points(a, b, std::vector<T>(10, T(0))).status, RegistrationStatus::invalid_weights);
    std::vector<T> w2(10, T(0));
    w2[0] = w2[1] = T(1);  // only two points count
    EXPECT_EQ(register_points(a, b, w2).status, RegistrationStatus::too_few_points);
    EXPECT_EQ(register_points(a, b, std::vector<T>(9, T(1))).status, RegistrationStatus::size_mismatch);
    EXPECT_EQ(register_points(a, b, w2).status, RegistrationStatus::too_few_points);
  }
  // Coincident source (far from the origin, so the threshold must be relative), and coincident target.
  for (const double at : {0.0, 1.0, 1e6}) {
    Points<T> c(3, 7);
    c.colwise() = Eigen::Matrix<T, 3, 1>(T(at), T(-at), T(2 * at));
    const auto r = register_points(c, b.leftCols(7));
    EXPECT_EQ(r.status, RegistrationStatus::coincident_points) << at;
    EXPECT_EQ(r.rotation, Quaternion<T>::identity());
    EXPECT_EQ(register_points(a.leftCols(7), c).status, RegistrationStatus::coincident_points) << at;
  }
  // Collinear source (exact in long double, then rounded; also far from the origin and huge/tiny scale).
  for (const double scale : {1e-6, 1.0, 1e6}) {
    const Eigen::Matrix<Real, 3, 1> d = test::random_unit_vector<Real>(rng);
    Points<T> l(3, 12);
    for (Eigen::Index i = 0; i < 12; ++i)
      l.col(i) = (static_cast<Real>(scale) * (Eigen::Matrix<Real, 3, 1>(5, 5, 5) + static_cast<Real>(i) * d)).template cast<T>();
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Points<T> lt = transform_exact(l, q, Eigen::Matrix<T, 3, 1>(T(scale) * test::random_vector<T>(rng)));
    const auto r = register_points(l, lt);
    EXPECT_EQ(r.status, RegistrationStatus::collinear_points) << scale;
    // The result is still one of the minimisers: it maps the line onto the line.
    EXPECT_LE(static_cast<double>(r.rms / (T(20) * T(scale))), 64 * static_cast<double>(eps<T>()));  // |p| ≤ 20 scale; rounding
    // Collinear target from a spread source: the rotation is as undetermined.
    EXPECT_EQ(register_points(a.leftCols(10), Points<T>(lt.leftCols(10))).status, RegistrationStatus::collinear_points);
  }
  // Three points: a triangle is fine; a degenerate (collinear) triangle is not.
  {
    Points<T> tri(3, 3);
    tri << 0, 1, 0, 0, 0, 1, 0, 0, 0;
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    EXPECT_TRUE(register_points(tri, transform_exact(tri, q, test::random_vector<T>(rng))).ok());
    tri.col(2) = Eigen::Matrix<T, 3, 1>(T(2), T(0), T(0));
    EXPECT_EQ(register_points(tri, transform_exact(tri, q, test::random_vector<T>(rng))).status,
              RegistrationStatus::collinear_points);
  }
  // A reflected target is never answered with a reflection: the result is a proper rotation.
  {
    Points<T> m = b;
    m.row(0) *= T(-1);
    const auto r = register_points(a, m);
    EXPECT_NEAR(static_cast<double>(r.rotation.norm()), 1.0, 8 * static_cast<double>(eps<T>()));
    EXPECT_GT(static_cast<double>(to_rotation_matrix(r.rotation).determinant()), 0.0);
  }
}

#if defined(HAMILTON_REGISTRATION_UNTYPED_TESTS)
TEST(RegistrationThresholds, NearlyCollinearDoubleIsSolved) {
  // Widths 1e-1 … 1e-3 of a 19-long line in double: relative gaps ≈ 3e-5 … 3e-9 straddle
  // √ε = 1.5e-8; above it solved, with the rotation error within the ε/gap bound.
  auto rng = test::make_rng();
  for (const double width : {1e-1, 1e-2, 1e-3}) {
    Points<double> l(3, 20);
    for (int i = 0; i < 20; ++i) l.col(i) = Eigen::Vector3d(i, width * std::sin(i), width * std::cos(3 * i));
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
    const auto r = register_points(l, transform_exact(l, q, Eigen::Vector3d(1, 2, 3)));
    std::printf("[ info    ] width %.0e: relative gap %.3g, rotation error %.3g rad\n", width, r.relative_gap, angular_distance(r.rotation, q));
    EXPECT_EQ(r.ok(), r.relative_gap > std::sqrt(eps<double>()));
    EXPECT_LE(angular_distance(r.rotation, q), 16 * eps<double>() / r.relative_gap);  // the ε/gap bound, C = 16 as above
  }
}
#endif  // HAMILTON_REGISTRATION_UNTYPED_TESTS

}  // namespace
