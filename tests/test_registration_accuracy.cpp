// Registration's accuracy against Eigen::umeyama on the same inputs, the rms field, and the
// reproducers of issue 17 (13, 13a, 14): collinear points with an attained eigenvalue bound,
// many coincident targets far from the origin, and the status order of bad weights.
// float and double only (the comparison is with umeyama's float and double SVD). Errors are
// measured against the long-double optimum on the same T-rounded data (registration_support.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/registration.hpp"
#include "registration_support.hpp"
#include "test_support.hpp"

namespace {

using namespace hamilton;
using test::eps;
using test::Points;
using test::Real;

template <class T>
class RegistrationAccuracy : public ::testing::Test {};
TYPED_TEST_SUITE(RegistrationAccuracy, test::FloatAndDouble, test::ScalarNames);

/// n points along a random line of length 2 with lateral half-widths `width` (one axis) and
/// `width`/3 (the other), centred at `center`; the points are random along the line.
template <class T, class Rng>
Points<T> thin_cloud(Rng& rng, Eigen::Index n, double width, const Eigen::Vector3d& center) {
  const Eigen::Matrix3d R = to_rotation_matrix(test::random_unit_quaternion<double>(rng));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points<T> p(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
    p.col(i) = (center + R * Eigen::Vector3d(u(rng), width * u(rng), width / 3 * u(rng))).template cast<T>();
  return p;
}

TYPED_TEST(RegistrationAccuracy, RotationAtLeastAsAccurateAsUmeyama) {
  // Thin (ill-conditioned) and well-spread sets, N = 3 … 10⁴, noisy targets, far from the origin
  // and near it; rigid and with scale. For each class, hamilton's worst and median rotation
  // errors against the long-double optimum must not exceed umeyama's by more than the slack.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.01);
  const bool is_float = std::is_same_v<T, float>;
  // Widths down to where the relative gap is still well above √ε (float: 3.5e-4).
  const std::vector<double> widths = is_float ? std::vector<double>{1.0, 0.3, 0.1} : std::vector<double>{1.0, 0.1, 0.01};
  std::printf("[ table   ] %s: N, width, with_scale, cases, max/median rotation error x relative gap (eps) hamilton | umeyama\n", test::scalar_name<T>());
  for (const Eigen::Index n : {Eigen::Index(3), Eigen::Index(10), Eigen::Index(100), Eigen::Index(1000), Eigen::Index(10000)}) {
    const int cases = n >= 10000 ? 20 : (n >= 1000 ? 100 : 1000);
    for (const double width : widths) {
      for (const bool with_scale : {false, true}) {
        std::vector<double> eh, eu;
        for (int c = 0; c < cases; ++c) {
          const Eigen::Vector3d center = c % 2 ? Eigen::Vector3d(30, -20, 50) : Eigen::Vector3d::Zero();
          const Points<T> a = thin_cloud<T>(rng, n, width, center);
          const T s = with_scale ? T(0.5) + T(c % 7) / T(4) : T(1);
          Points<T> b = test::transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng, 5.0), s);
          for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(width * noise(rng));
          const auto r = with_scale ? register_points_with_scale(a, b) : register_points(a, b);
          if (!r.ok()) continue;  // a random 3-point set can be nearly collinear (below √ε)
          const Quaternion<Real> ref = test::reference_rotation(a, b);
          const Eigen::Matrix<T, 4, 4> U = test::umeyama_transform(a, b, with_scale);
          Eigen::Matrix<T, 3, 3> Ru = U.template topLeftCorner<3, 3>();
          if (with_scale) Ru /= Ru.col(0).norm();
          const Quaternion<Real> qu = from_rotation_matrix(Ru).template cast<Real>();
          // × the long-double relative gap: the conditioning-free part of the error (a thin
          // triangle's error is ε/gap for either method; the maxima would compare only which
          // method happened to meet the thinnest one).
          const Real g = test::reference_registration_gap(a, b);
          eh.push_back(static_cast<double>(angular_distance(r.rotation.template cast<Real>(), ref) * g / static_cast<Real>(eps<T>())));
          eu.push_back(static_cast<double>(angular_distance(qu, ref) * g / static_cast<Real>(eps<T>())));
        }
        ASSERT_GE(eh.size(), static_cast<std::size_t>(cases) / 2);
        const auto median = [](std::vector<double> v) {
          std::sort(v.begin(), v.end());
          return v[v.size() / 2];
        };
        const double mh = *std::max_element(eh.begin(), eh.end()), mu = *std::max_element(eu.begin(), eu.end());
        const double dh = median(eh), du = median(eu);
        std::printf("[ table   ] %s %6ld %5.2f %d %5zu   %8.3g %8.3g | %8.3g %8.3g\n", test::scalar_name<T>(), static_cast<long>(n), width,
                    with_scale ? 1 : 0, eh.size(), mh, dh, mu, du);
        // Slack: hamilton's worst ≤ 1.25 × umeyama's + 0.5 ε, median ≤ 1.1 × + 0.25 ε. Both
        // methods start from the same T-rounded data and both centre and sum it in T, so what
        // remains after the eigenvector refinement is each one's own rounding of S (~ε |a'||b'|
        // per term, the same order for both but in different places): per case they differ by a
        // rounding either way, and a class's maximum over 20–1000 cases by a fraction of it.
        EXPECT_LE(mh, 1.25 * mu + 0.5) << "N " << n << " width " << width << " scale " << with_scale;
        EXPECT_LE(dh, 1.1 * du + 0.25) << "N " << n << " width " << width << " scale " << with_scale;
      }
    }
  }
}

TYPED_TEST(RegistrationAccuracy, RmsIsTheResidualToFewEps) {
  // rms against the residual evaluated directly in long double at the returned transform, from
  // near-exact fits (noise 1e-5) to noise 1: a few ε of (rms + |b|_max) (sums of N squares in
  // blocks; each residual is computed in T from the coordinates). It was √ε-relative of
  // Σ|b'|² (6e-10 in double) when it came from λ₁ by Σ|b'|² − 2λ₁ + Σ|a'|².
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0;
  for (int c = 0; c < 3000; ++c) {
    const Eigen::Index n = 3 + c % 200;
    const double sigma = std::pow(10.0, -static_cast<double>(c % 6));  // 1 … 1e-5
    const Points<T> a = test::random_cloud<T>(rng, n);
    Points<T> b = test::transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng, 2.0));
    std::normal_distribution<double> noise(0.0, sigma);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(noise(rng));
    const auto r = c % 2 ? register_points_with_scale(a, b) : register_points(a, b);
    if (r.status == RegistrationStatus::collinear_points) continue;
    ASSERT_TRUE(r.ok());
    const Points<Real> res = b.template cast<Real>() -
                             ((static_cast<Real>(r.scale) * to_rotation_matrix(r.rotation.template cast<Real>()) * a.template cast<Real>()).colwise() +
                              r.translation.template cast<Real>());
    const Real rms = std::sqrt(res.colwise().squaredNorm().mean());
    // Each residual component is computed in T from coordinates of size ≤ |b|_max: its rounding
    // (~ε |b|_max) moves rms by up to about that much in absolute terms, whatever rms is (an exact
    // fit's rms is that rounding). So the error is measured in ε (rms + |b|_max): relative for a
    // residual above the coordinates' size, absolute at the data's rounding below it.
    const Real scale = rms + static_cast<Real>(b.cwiseAbs().maxCoeff());
    const double rel = static_cast<double>(std::abs(static_cast<Real>(r.rms) - rms) / scale / static_cast<Real>(eps<T>()));
    worst = std::max(worst, rel);
  }
  test::print_max<T>("rms vs direct long-double residual, / (rms + |b|max)", worst);
  EXPECT_LE(worst, 16.0);  // a few ε per residual component, sums in blocks
}

// --- issue 17, 13a: valid input, wrong answer with status ok --------------------------------------

TYPED_TEST(RegistrationAccuracy, SolverWithABoundAtADoubleTopRoot) {
  // The 4×4 solver's reproducer behind 13a (collinear points, parallel Wahba vectors): K with a
  // double top eigenvalue 1 in a random basis and the caller's bound exactly 1. p and P' are both
  // rounding noise there; the first Newton step jumped far (to 1.3e7 in the registration case)
  // and 51 of 10⁴ such K came back with λ₁ = −0.5 and gap 0. Now the step is rejected (it
  // leaves [√(tr A²/12), bound]) and the gap is reported as (numerically) zero.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0;
  for (int c = 0; c < 10000; ++c) {
    const test::Matrix4L Q = test::random_orthogonal4(rng);
    const test::Vector4L d(1.0L, 1.0L, -0.5L, -1.5L);
    const Eigen::Matrix<T, 4, 4> K = (Q * d.asDiagonal() * Q.transpose()).template cast<T>();
    const auto e = detail::dominant_eigen4<T>(K, T(1));
    worst = std::max(worst, static_cast<double>(std::abs(e.value - T(1)) / eps<T>()));
    EXPECT_LE(static_cast<double>(e.relative_gap), std::sqrt(static_cast<double>(eps<T>()))) << "case " << c;
  }
  test::print_max<T>("double top root, attained bound: |lambda1 - 1|", worst);
  EXPECT_LE(worst, 64.0);  // K rounded to T (ε per entry, ‖K‖ ≈ 2): a few ε; 64
}

TYPED_TEST(RegistrationAccuracy, CollinearWithAnAttainedBoundIsCollinear) {
  // Noise-free collinear points, 5 equal points plus 1 (any two distinct points are collinear):
  // S has rank one, λ₁ = √(Σ|a'|² Σ|b'|²) is exactly the upper bound handed to the solver, a
  // double root of P. Newton's first step from it was noise (to 1.3e7) and the answer came back
  // ok with relative gap 0.038, a wrong rotation and scale 1.037.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  int ok = 0;
  for (int c = 0; c < 2000; ++c) {
    Points<T> a(3, 6);
    const Eigen::Matrix<T, 3, 1> p = test::random_vector<T>(rng, 3.0), d = test::random_vector<T>(rng, 3.0);
    for (int i = 0; i < 5; ++i) a.col(i) = p;
    a.col(5) = c % 2 ? d : Eigen::Matrix<T, 3, 1>(p + T(2) * d);
    const Points<T> b = test::transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng, 5.0));
    for (const bool with_scale : {false, true}) {
      const auto r = with_scale ? register_points_with_scale(a, b) : register_points(a, b);
      ok += r.ok() ? 1 : 0;
      EXPECT_EQ(r.status, RegistrationStatus::collinear_points) << "case " << c << " gap " << r.relative_gap;
      // Still one of the minimisers: the line onto the line, scale 1 (noise-free, rigid data).
      // The residual is the data's rounding: coordinates ≤ ~20, 64 ε of them.
      EXPECT_LE(static_cast<double>(r.rms), 64 * 20 * static_cast<double>(eps<T>()));
      if (with_scale) {
        EXPECT_NEAR(static_cast<double>(r.scale), 1.0, 64 * static_cast<double>(eps<T>()));
      }
    }
  }
  EXPECT_EQ(ok, 0);
}

TYPED_TEST(RegistrationAccuracy, ManyCoincidentTargetsAreCoincident) {
  // N identical target points (coordinates ~1e7) from a spread source: the plain-sum centroid
  // was off by ~N ε |c|, beyond the 16 ε spread threshold from N ≈ 200 on (ok with an arbitrary
  // rotation in 200/200 float and 195/200 double trials at N = 1000). The corrected two-pass
  // centroid leaves ~ε |c| at every N.
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  for (const Eigen::Index n : {Eigen::Index(200), Eigen::Index(1000), Eigen::Index(10000)}) {
    int wrong = 0;
    const int trials = n >= 10000 ? 40 : 200;
    for (int c = 0; c < trials; ++c) {
      const Points<T> a = test::random_cloud<T>(rng, n);
      Points<T> b(3, n);
      b.colwise() = test::random_vector<T>(rng, 1e7);
      const auto r = register_points(a, b);
      wrong += r.status == RegistrationStatus::coincident_points ? 0 : 1;
      const auto rs = register_points_with_scale(b, a);  // coincident source
      wrong += rs.status == RegistrationStatus::coincident_points ? 0 : 1;
    }
    EXPECT_EQ(wrong, 0) << "N " << n;
  }
}

TYPED_TEST(RegistrationAccuracy, BadWeightsBeforeTheirCount) {
  // Order (registration.hpp): invalid_weights before too_few_points for the positive count: a
  // negative or all-zero weight is wrong whatever the count.
  using T = TypeParam;
  auto rng = test::make_rng();
  const Points<T> a = test::random_cloud<T>(rng, 5);
  const Points<T> b = test::transform_exact(a, test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng));
  EXPECT_EQ(register_points(a, b, std::vector<T>{T(1), T(1), T(-1), T(0), T(0)}).status, RegistrationStatus::invalid_weights);
  EXPECT_EQ(register_points(a, b, std::vector<T>(5, T(0))).status, RegistrationStatus::invalid_weights);
  EXPECT_EQ(register_points(a, b, std::vector<T>{T(1), T(1), T(0), T(0), T(0)}).status, RegistrationStatus::too_few_points);
  EXPECT_EQ(register_points(Points<T>(a.leftCols(2)), Points<T>(b.leftCols(2)), std::vector<T>{T(-1), T(1)}).status,
            RegistrationStatus::too_few_points);  // N < 3 is a shape error, checked first
}

}  // namespace
