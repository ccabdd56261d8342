// angular_velocity_from_samples (include/hamilton/angular_velocity_from_samples.hpp) on the
// coning motion (tests/support/coning_oracle.hpp: attitude and body rate in closed form), sampled
// at unequal times: the error's order (halving every interval divides it by ≈ 4 resp. 16),
// its size against the leading truncation term, body and nav frames, sign independence, the
// manifold form against naive differences of components, exactness for constant rates, bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "coning_oracle.hpp"
#include "error_in_eps.hpp"
#include "hamilton/hamilton.hpp"
#include "rotation_support.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

/// The largest |component| of a vector (or vector expression), as a long double.
template <class V>
long double max_abs(const V& v) {
  return static_cast<long double>(v.cwiseAbs().maxCoeff());
}

using LD = long double;
using test::make_rng;
using test::MaxErrorInEps;
using test::seed_trace;

const test::ConingMotion<double> kCone{0.3, 2.0};  // β = 0.3 rad, Ω = 2 rad/s: |ω| ≈ 0.6 rad/s

struct Series {
  std::vector<double> t;
  std::vector<Quaternion<double>> q;
};

/// Samples of the cone from t = 0 with intervals h·(1 + jitter·r), r uniform in [−1, 1] (the same
/// r sequence for every h: the grid is scaled), random signs.
Series sample(double h, double jitter, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  std::bernoulli_distribution flip(0.5);
  Series s;
  double t = 0;
  for (std::size_t k = 0; k < n; ++k) {
    s.t.push_back(t);
    const Quaternion<double> q = kCone.attitude(t);
    s.q.push_back(flip(rng) ? -q : q);
    t += h * (1 + jitter * r(rng));
  }
  return s;
}

/// Largest error against the cone's ω over the samples k in [skip, n − skip).
double max_error(const Series& s, DifferenceOrder order, RateFrame frame, std::size_t skip = 0) {
  std::vector<Vector3<double>> w(s.t.size());
  EXPECT_EQ(angular_velocity_from_samples(s.t.data(), s.q.data(), s.t.size(), w.data(), order, frame),
            SampledRateStatus::ok);
  double e = 0;
  for (std::size_t k = skip; k + skip < s.t.size(); ++k) {
    const Vector3<double> ref =
        frame == RateFrame::body ? kCone.body_rate(s.t[k]) : kCone.nav_rate_at_phase(kCone.cone_rate * s.t[k]);
    e = std::max(e, (w[k] - ref).cwiseAbs().maxCoeff());
  }
  return e;
}

// Halving the mean interval (±30 % jitter, the same seed) divides the largest error, one-sided
// ends included, by 2^order: log₂ of the ratio within 0.35 of the order (measured 4.00, 15.98).
TEST(AngularVelocityFromSamples, OrderOfAccuracyOnUnequalSpacing) {
  for (const RateFrame frame : {RateFrame::body, RateFrame::nav}) {
    for (const auto& [order, p] : {std::pair{DifferenceOrder::second, 2}, std::pair{DifferenceOrder::fourth, 4}}) {
      const double h = order == DifferenceOrder::second ? 2e-3 : 2e-2;
      const double span = 2.0;  // s, the same interval of time at both steps
      const auto n = [&](double step) { return static_cast<std::size_t>(span / step); };
      const double e1 = max_error(sample(h, 0.3, n(h), 7), order, frame);
      const double e2 = max_error(sample(h / 2, 0.3, n(h / 2), 7), order, frame);
      const double ratio = e1 / e2;
      std::printf("[ order     ] %s, order %d: max error %.3e at h = %.0e, %.3e at h/2: ratio %.2f (2^%d = %d)\n",
                  frame == RateFrame::body ? "body" : "nav ", p, e1, h, e2, ratio, p, 1 << p);
      EXPECT_NEAR(std::log2(ratio), p, 0.35);
    }
  }
}

// Equal spacing, second order: the central difference of θ = Log(qₖ* q(t)) has the error
// −(h²/6) θ⃛(tₖ), and θ⃛ at θ = 0 is ω̈ + a term of ω × ω̇ (≈ |ω| |ω̇| / 2): bounded here by
// (h²/6)(|ω̈| + |ω||ω̇|) with |ω̇| = Ω |ω_⊥|, |ω̈| = Ω² |ω_⊥| for the cone.
TEST(AngularVelocityFromSamples, SecondOrderErrorWithinTheTruncationBound) {
  const double h = 1e-2;
  const Series s = sample(h, 0.0, 400, 1);
  const double w_perp = kCone.cone_rate * std::sin(kCone.half_angle);
  const double w_norm = kCone.body_rate(0.0).norm();
  const double bound = h * h / 6 * (kCone.cone_rate * kCone.cone_rate * w_perp + w_norm * kCone.cone_rate * w_perp);
  const double e = max_error(s, DifferenceOrder::second, RateFrame::body, 1);
  std::printf("[ max err ] second order, h = 1e-2: %.3e rad/s (truncation bound %.3e)\n", e, bound);
  EXPECT_LE(e, bound);
  EXPECT_GE(e, bound / 10);  // and not spuriously small: the bound is the actual leading term's size
}

// A constant body rate (q(t) = q₀ ⊗ Exp(ω t)): θ is linear in t, every stencil is exact up to
// rounding, whatever the spacing: ≈ (few ε)/h relative to |ω| from the rounded samples.
TEST(AngularVelocityFromSamples, ConstantRateIsExactToRounding) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e2{"constant rate, second order (eps·|ω|/(|ω|h))"}, e4{"constant rate, fourth order (eps·|ω|/(|ω|h))"};
  std::uniform_real_distribution<double> dt(0.01, 0.05);
  for (int c = 0; c < 1000; ++c) {
    const Vector3<LD> w = test::random_vector<LD>(rng, 3.0);
    const Quaternion<LD> q0 = test::random_unit_quaternion<LD>(rng);
    Series s;
    LD t = 0;
    LD h_min = 1;
    for (int k = 0; k < 9; ++k) {
      s.t.push_back(static_cast<double>(t));
      s.q.push_back((q0 * from_rotation_vector(Vector3<LD>(w * static_cast<LD>(s.t.back())))).cast<double>());
      const LD step = static_cast<LD>(dt(rng));
      h_min = std::min(h_min, step);
      t += step;
    }
    std::vector<Vector3<double>> out2(9), out4(9);
    ASSERT_EQ(angular_velocity_from_samples(s.t.data(), s.q.data(), 9, out2.data()), SampledRateStatus::ok);
    ASSERT_EQ(angular_velocity_from_samples(s.t.data(), s.q.data(), 9, out4.data(), DifferenceOrder::fourth),
              SampledRateStatus::ok);
    // Scale: a sample's rounding (≈ ε rad) over the smallest interval, times the stencil's gain.
    const LD scale = test::ld_eps<double>() / h_min;
    for (int k = 0; k < 9; ++k) {
      e2.add(max_abs((out2[static_cast<std::size_t>(k)].cast<LD>() - w)) / scale);
      e4.add(max_abs((out4[static_cast<std::size_t>(k)].cast<LD>() - w)) / scale);
    }
  }
  e2.print();
  e4.print();
  EXPECT_LE(e2.value, 16.0L);  // 3-point weights sum |w| ≤ 2/h_min (ratio ≤ 5), a few ε per Log
  EXPECT_LE(e4.value, 64.0L);  // 5-point one-sided end weights reach ≈ 8/h_min
}

// The manifold form against the naive 2 q* q̇ of component differences (same stencil), given its
// best case (canonical, continuous signs; with sign changes it is wrong by O(1/h)): the naive one
// also leaves the unit sphere, an O(h²|ω|³) error even at constant rate. Then sign flips of the
// samples leave the manifold form unchanged.
TEST(AngularVelocityFromSamples, ManifoldFormBeatsNaiveComponentDifferences) {
  const double h = 1e-2;
  Series s = sample(h, 0.0, 50, 3);
  for (std::size_t k = 0; k < s.q.size(); ++k) s.q[k] = canonical(s.q[k]);  // give the naive form its best case
  std::vector<Vector3<double>> w(s.q.size());
  ASSERT_EQ(angular_velocity_from_samples(s.t.data(), s.q.data(), s.q.size(), w.data()), SampledRateStatus::ok);
  double e_manifold = 0, e_naive = 0;
  for (std::size_t k = 1; k + 1 < s.q.size(); ++k) {
    const Quaternion<double> qdot = (s.q[k + 1] - s.q[k - 1]) / (2 * h);
    const Vector3<double> naive = body_rate_from_derivative(s.q[k], qdot);
    e_naive = std::max(e_naive, (naive - kCone.body_rate(s.t[k])).cwiseAbs().maxCoeff());
    e_manifold = std::max(e_manifold, (w[k] - kCone.body_rate(s.t[k])).cwiseAbs().maxCoeff());
  }
  std::printf("[ compare   ] h = 1e-2: manifold %.3e rad/s, naive 2 q* q̇ %.3e rad/s\n", e_manifold, e_naive);
  EXPECT_LT(e_manifold, e_naive);
  // With random signs the manifold form is unchanged (Log of relative rotations is sign-free).
  Series flipped = s;
  for (std::size_t k = 0; k < flipped.q.size(); k += 3) flipped.q[k] = -flipped.q[k];
  std::vector<Vector3<double>> wf(s.q.size());
  ASSERT_EQ(angular_velocity_from_samples(flipped.t.data(), flipped.q.data(), s.q.size(), wf.data()),
            SampledRateStatus::ok);
  for (std::size_t k = 0; k < s.q.size(); ++k) EXPECT_LE(max_abs((wf[k] - w[k])), 1e-15) << k;
}

TEST(AngularVelocityFromSamples, BadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Series s = sample(0.1, 0.0, 6, 5);
  std::vector<Vector3<double>> w(6);
  const auto status = [&](const Series& x, std::size_t n, DifferenceOrder o = DifferenceOrder::second) {
    return angular_velocity_from_samples(x.t.data(), x.q.data(), n, w.data(), o);
  };
  EXPECT_EQ(status(s, 2), SampledRateStatus::too_few_samples);
  EXPECT_TRUE(std::isnan(w[0].x()) && std::isnan(w[1].z()));
  EXPECT_EQ(status(s, 4, DifferenceOrder::fourth), SampledRateStatus::too_few_samples);
  EXPECT_EQ(status(s, 5, DifferenceOrder::fourth), SampledRateStatus::ok);
  Series bad = s;
  bad.t[3] = bad.t[2];
  EXPECT_EQ(status(bad, 6), SampledRateStatus::non_increasing_times);
  bad = s;
  bad.q[4] = Quaternion<double>(0, 0, 0, 0);
  EXPECT_EQ(status(bad, 6), SampledRateStatus::zero_quaternion);
  bad = s;
  bad.q[1].x() = nan;
  EXPECT_EQ(status(bad, 6), SampledRateStatus::non_finite);
  for (const auto& v : w) EXPECT_TRUE(std::isnan(v.y()));
  bad = s;
  bad.t[0] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(status(bad, 6), SampledRateStatus::non_finite);
  EXPECT_EQ(angular_velocity_from_samples<double>(nullptr, nullptr, 0, nullptr), SampledRateStatus::too_few_samples);
  // Non-unit samples: the rotation vectors are scale-free, the nav rotation uses q/|q|.
  Series scaled = s;
  for (auto& q : scaled.q) q = q * 3.0;
  std::vector<Vector3<double>> a(6), b(6);
  ASSERT_EQ(angular_velocity_from_samples(s.t.data(), s.q.data(), 6, a.data(), DifferenceOrder::second, RateFrame::nav),
            SampledRateStatus::ok);
  ASSERT_EQ(angular_velocity_from_samples(scaled.t.data(), scaled.q.data(), 6, b.data(), DifferenceOrder::second,
                                          RateFrame::nav),
            SampledRateStatus::ok);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_LE(max_abs((a[k] - b[k])), 1e-14) << k;
}

}  // namespace
}  // namespace hamilton
