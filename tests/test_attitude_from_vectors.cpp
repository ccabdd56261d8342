// Attitude from vector observations (attitude_from_vectors.hpp): Davenport's q-method against
// the exact attitude (noise-free), against a long-double eigen-solve of the same K and a local
// brute-force check of Wahba's loss (noisy), TRIAD, and every degenerate class.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_from_vectors.hpp"
#include "hamilton/exponential.hpp"
#include "registration_support.hpp"
#include "test_support.hpp"

namespace {

using namespace hamilton;
using hamilton::test::eps;
using hamilton::test::tol;
using test::Real;
template <class T>
using Vectors = test::Points<T>;

template <class T>
class AttitudeFromVectors : public ::testing::Test {};
TYPED_TEST_SUITE(AttitudeFromVectors, test::ScalarTypes, test::ScalarNames);

using test::print_max;

using test::random_directions;
using test::to_body;

/// Wahba's loss ½ Σ w |r̂ − R b̂|² in long double.
template <class T>
Real wahba_loss(const Quaternion<Real>& q, const Vectors<T>& b, const Vectors<T>& r, const std::vector<T>& w) {
  const Eigen::Matrix<Real, 3, 3> R = to_rotation_matrix(q.normalized());
  Real l = 0;
  for (Eigen::Index i = 0; i < b.cols(); ++i) {
    const Eigen::Matrix<Real, 3, 1> bb = b.col(i).template cast<Real>().normalized();
    const Eigen::Matrix<Real, 3, 1> rr = r.col(i).template cast<Real>().normalized();
    l += 0.5L * static_cast<Real>(w[static_cast<std::size_t>(i)]) * (rr - R * bb).squaredNorm();
  }
  return l;
}

/// The optimum on the T-rounded data: Davenport's K in long double, the support header's
/// long-double Jacobi.
template <class T>
Quaternion<Real> reference_attitude(const Vectors<T>& b, const Vectors<T>& r, const std::vector<T>& w) {
  return test::eigen4_reference(test::reference_davenport_matrix(b, r, w.data())).dominant_quaternion();
}

/// (λ₁ − λ₂)/‖K‖_F of Davenport's K in long double (equal weights).
template <class T>
Real reference_gap(const Vectors<T>& b, const Vectors<T>& r) {
  return test::reference_relative_gap(test::reference_davenport_matrix(b, r));
}

TYPED_TEST(AttitudeFromVectors, NoiseFreeIsExact) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0, worst_triad = 0, worst_half = 0;
  int parallel = 0;
  for (int c = 0; c < 5000; ++c) {
    const bool half = c % 5 == 0;
    const Quaternion<T> q = half ? Quaternion<T>(T(0), test::random_unit_vector<T>(rng)) : test::random_unit_quaternion<T>(rng);
    const Eigen::Index n = 2 + c % 8;
    const Vectors<T> r = random_directions<T>(rng, n);
    // Random lengths: the q-method normalises, so raw sensor magnitudes are fine.
    Vectors<T> b = to_body(q, r);
    for (Eigen::Index i = 0; i < n; ++i) b.col(i) *= static_cast<T>(0.1 + static_cast<double>(i));
    const auto e = attitude_from_vectors(b, r);
    if (e.status == AttitudeStatus::parallel_vectors) {
      // Only genuinely near-parallel random pairs (two random directions within ~2 ε^{1/4} rad).
      ++parallel;
      EXPECT_LE(static_cast<double>(reference_gap(b, r)), 2 * std::sqrt(static_cast<double>(eps<T>())));
      continue;
    }
    ASSERT_EQ(e.status, AttitudeStatus::ok);
    // × relative gap: near-parallel observations fix the rotation about them only to ε/gap.
    const double err = static_cast<double>(angular_distance(e.q_nb, q) * e.relative_gap / eps<T>());
    worst = std::max(worst, err);
    if (half) worst_half = std::max(worst_half, err);
    EXPECT_GE(e.q_nb.w(), T(0));
    EXPECT_LE(static_cast<double>(e.loss), 64 * static_cast<double>(eps<T>()) * static_cast<double>(n));
    const auto t = triad(b.col(0), b.col(1), r.col(0), r.col(1));
    if (t.status == AttitudeStatus::parallel_vectors) continue;
    ASSERT_TRUE(t.ok());
    // TRIAD's error grows as ε / sin(angle between b₁ and b₂): × that sine.
    const T sine = b.col(0).normalized().cross(b.col(1).normalized()).norm();
    worst_triad = std::max(worst_triad, static_cast<double>(angular_distance(t.q_nb, q) * sine / eps<T>()));
  }
  print_max<T>("q-method, noise-free, 2-9 vectors, x relative gap", worst);
  print_max<T>("q-method, noise-free, half turns, x relative gap", worst_half);
  print_max<T>("triad, noise-free, x sin(b1, b2)", worst_triad);
  std::printf("[ info    ] %d random sets reported parallel_vectors\n", parallel);
  // Perturbation bound C ε ‖K‖/gap for the q-method, C ε / sin for TRIAD; measured C ≤ 6; 16.
  EXPECT_LE(worst, 16.0);
  EXPECT_LE(worst_triad, 16.0);
}

TYPED_TEST(AttitudeFromVectors, OrthogonalPairIsExactToFewEps) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  double worst = 0, worst_triad = 0;
  for (int c = 0; c < 5000; ++c) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    Vectors<T> r(3, 2);
    r.col(0) = test::random_unit_vector<T>(rng);
    const Eigen::Matrix<T, 3, 1> o = test::random_unit_vector<T>(rng);
    r.col(1) = r.col(0).cross(o).normalized();
    const Vectors<T> b = to_body(q, r);
    worst = std::max(worst, static_cast<double>(angular_distance(attitude_from_vectors(b, r).q_nb, q) / eps<T>()));
    worst_triad = std::max(worst_triad, static_cast<double>(angular_distance(triad(b.col(0), b.col(1), r.col(0), r.col(1)).q_nb, q) / eps<T>()));
  }
  print_max<T>("q-method, orthogonal pair", worst);
  print_max<T>("triad, orthogonal pair", worst_triad);
  // Well-conditioned: the inputs' own rounding (≈ ε per component) and the solver: measured ≤ 4 ε.
  EXPECT_LE(worst, 8.0);
  EXPECT_LE(worst_triad, 8.0);
}

TYPED_TEST(AttitudeFromVectors, NoisyMatchesLongDoubleOptimum) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> uw(0.1, 10.0);
  double worst = 0, worst_loss = 0;
  for (int c = 0; c < 3000; ++c) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const Eigen::Index n = 2 + c % 10;
    const Vectors<T> r = random_directions<T>(rng, n);
    Vectors<T> b = to_body(q, r);
    for (Eigen::Index i = 0; i < b.size(); ++i) b(i) += static_cast<T>(noise(rng));
    std::vector<T> w(static_cast<std::size_t>(n));
    for (auto& x : w) x = static_cast<T>(uw(rng));
    const auto e = attitude_from_vectors(b, r, w);
    if (e.status == AttitudeStatus::parallel_vectors) continue;  // two nearly parallel random vectors (rare)
    ASSERT_TRUE(e.ok());
    const Quaternion<Real> ref = reference_attitude(b, r, w);
    // Error × relative gap: the conditioning-free part (ε ‖K‖ / gap is the perturbation bound).
    worst = std::max(worst, static_cast<double>(angular_distance(e.q_nb.template cast<Real>(), ref) *
                                                static_cast<Real>(e.relative_gap) / static_cast<Real>(eps<T>())));
    const Real l_ref = wahba_loss(ref, b, r, w);
    const Real W = std::accumulate(w.begin(), w.end(), 0.0L);
    worst_loss = std::max(worst_loss, static_cast<double>(std::abs(static_cast<Real>(e.loss) - l_ref) / W / static_cast<Real>(eps<T>())));
    // Local brute force: no small rotation of the answer lowers the loss (beyond rounding).
    const Real l = wahba_loss(e.q_nb.template cast<Real>(), b, r, w);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<Real, 3, 1> d = Eigen::Matrix<Real, 3, 1>::Zero();
      d(k / 2) = (k % 2 ? 1 : -1) * 1e-3L;
      EXPECT_LE(l, wahba_loss(e.q_nb.template cast<Real>() * from_rotation_vector(d), b, r, w) + W * 64 * static_cast<Real>(eps<T>()));
    }
  }
  print_max<T>("q-method vs long-double optimum, x relative gap", worst);
  print_max<T>("Wahba loss vs long double, / sum w", worst_loss);
  EXPECT_LE(worst, 16.0);       // measured ≤ ~4
  EXPECT_LE(worst_loss, 64.0);  // Σw − λ₁, both ~Σw: a few ε of Σw
}

TYPED_TEST(AttitudeFromVectors, TriadTrustsTheFirstVector) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  std::normal_distribution<double> noise(0.0, 0.05);
  double worst = 0;
  for (int c = 0; c < 5000; ++c) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    Vectors<T> r = random_directions<T>(rng, 2);
    Vectors<T> b = to_body(q, r);
    for (Eigen::Index i = 3; i < 6; ++i) b(i) += static_cast<T>(noise(rng));  // second vector noisy
    const auto t = triad(b.col(0), b.col(1), r.col(0), r.col(1));
    if (t.status == AttitudeStatus::parallel_vectors) continue;
    ASSERT_TRUE(t.ok());
    worst = std::max(worst, static_cast<double>((rotate(t.q_nb, Eigen::Matrix<T, 3, 1>(b.col(0))) - r.col(0)).norm() / eps<T>()));
  }
  print_max<T>("triad |R b1 - r1|", worst);
  EXPECT_LE(worst, 16.0);  // b₁ maps onto r₁ to rounding (measured ≤ ~4 ε)
}

TYPED_TEST(AttitudeFromVectors, DegenerateInputGetsAStatus) {
  using T = TypeParam;
  auto rng = test::make_rng();
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
  const Vectors<T> r = random_directions<T>(rng, 3);
  const Vectors<T> b = to_body(q, r);
  EXPECT_EQ(attitude_from_vectors(b, Vectors<T>(r.leftCols(2))).status, AttitudeStatus::size_mismatch);
  EXPECT_EQ(attitude_from_vectors(b, r, std::vector<T>(2, T(1))).status, AttitudeStatus::size_mismatch);
  EXPECT_EQ(attitude_from_vectors(Vectors<T>(b.leftCols(1)), Vectors<T>(r.leftCols(1))).status, AttitudeStatus::too_few_vectors);
  EXPECT_EQ(attitude_from_vectors(b, r, std::vector<T>{T(1), T(0), T(0)}).status, AttitudeStatus::too_few_vectors);
  for (const T bad : {nan, inf}) {
    Vectors<T> bn = b;
    bn(2, 1) = bad;
    EXPECT_EQ(attitude_from_vectors(bn, r).status, AttitudeStatus::non_finite);
    EXPECT_EQ(attitude_from_vectors(b, r, std::vector<T>{T(1), bad, T(1)}).status, AttitudeStatus::non_finite);
    EXPECT_EQ(triad(bn.col(0), bn.col(1), r.col(0), r.col(1)).status, AttitudeStatus::non_finite);
  }
  EXPECT_EQ(attitude_from_vectors(b, r, std::vector<T>{T(1), T(-1), T(1)}).status, AttitudeStatus::invalid_weights);
  EXPECT_EQ(attitude_from_vectors(b, r, std::vector<T>(3, T(0))).status, AttitudeStatus::invalid_weights);
  {
    Vectors<T> bz = b;
    bz.col(1).setZero();
    const auto e = attitude_from_vectors(bz, r);
    EXPECT_EQ(e.status, AttitudeStatus::zero_vector);
    EXPECT_TRUE(std::isnan(e.q_nb.w()));
    EXPECT_EQ(triad(bz.col(0), bz.col(1), r.col(0), r.col(1)).status, AttitudeStatus::zero_vector);
  }
  // Parallel and antiparallel observations (and references): the rotation about them is free.
  for (const T sign : {T(1), T(-1)}) {
    Vectors<T> rp(3, 3);
    rp.col(0) = r.col(0);
    rp.col(1) = sign * T(3) * r.col(0);
    rp.col(2) = T(0.5) * r.col(0);
    const Vectors<T> bp = to_body(q, rp);
    const auto e = attitude_from_vectors(bp, rp);
    EXPECT_EQ(e.status, AttitudeStatus::parallel_vectors);
    EXPECT_LE(static_cast<double>((rotate(e.q_nb, Eigen::Matrix<T, 3, 1>(bp.col(0).normalized())) - rp.col(0)).norm()),
              64 * static_cast<double>(eps<T>()));  // still a minimiser: b₁ onto r₁
    EXPECT_EQ(triad(bp.col(0), bp.col(1), rp.col(0), rp.col(1)).status, AttitudeStatus::parallel_vectors);
    // Parallel references with spread observations: as undetermined.
    EXPECT_EQ(attitude_from_vectors(b, rp).status, AttitudeStatus::parallel_vectors);
  }
  // The single-vector answer, only by name: b̂ onto r̂, minimal rotation.
  const auto q1 = attitude_from_single_vector(b.col(0), r.col(0));
  EXPECT_LE(static_cast<double>((rotate(q1, Eigen::Matrix<T, 3, 1>(b.col(0))) - r.col(0)).norm()), 16 * static_cast<double>(eps<T>()));
  EXPECT_GE(q1.w(), T(0));
}

TEST(AttitudeFromVectorsImu, AccelerometerAndMagnetometer) {
  // NED navigation frame: at rest the accelerometer reads f_b = R(q_nb)ᵀ (0, 0, −g); the
  // magnetometer reads m_b = R(q_nb)ᵀ m_n with m_n = (cos I, 0, sin I), inclination I = 1.1 rad.
  auto rng = test::make_rng();
  std::normal_distribution<double> na(0.0, 0.02), nm(0.0, 0.5);
  const Eigen::Vector3d g_ref(0, 0, -1), m_ref(std::cos(1.1), 0, std::sin(1.1));
  double worst = 0;
  for (int c = 0; c < 1000; ++c) {
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
    Eigen::Matrix<double, 3, 2> b, r;
    r << g_ref, m_ref;
    b.col(0) = rotate_inverse(q, Eigen::Vector3d(0, 0, -9.81)) + Eigen::Vector3d(na(rng), na(rng), na(rng));
    b.col(1) = rotate_inverse(q, 48.0 * m_ref) + Eigen::Vector3d(nm(rng), nm(rng), nm(rng));
    // Angular noise ≈ 0.02/9.81 and 0.5/48 rad: weights 1/σ².
    const std::vector<double> w = {1.0 / std::pow(0.02 / 9.81, 2), 1.0 / std::pow(0.5 / 48.0, 2)};
    const auto e = attitude_from_vectors(b, r, w);
    ASSERT_TRUE(e.ok());
    worst = std::max(worst, angular_distance(e.q_nb, q));
  }
  std::printf("[ info    ] IMU alignment, worst attitude error over 1000 cases: %.3g rad\n", worst);
  EXPECT_LE(worst, 0.1);  // noise-limited: a few σ of the magnetometer's 0.01 rad, far from wrong
}

}  // namespace
