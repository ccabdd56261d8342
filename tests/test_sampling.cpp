// Tests of hamilton/sampling.hpp: uniform random rotations, super-Fibonacci spirals, the Hopf grid,
// the finite rotation groups and the quality measures.
//
// Uniformity tests: Kolmogorov–Smirnov against the Haar measure, with a fixed threshold: a test
// fails when the asymptotic KS p-value is below 1e-3 (D·(√N + 0.12 + 0.11/√N) above ≈ 1.95).
// Haar marginals used: rotation angle θ = 2 atan2(|q⃗|, |w|) with density (1 − cos θ)/π on [0, π]
// (CDF (θ − sin θ)/π); axis q⃗/|q⃗| uniform on S², so its z and x components are uniform on
// [−1, 1] and its azimuth uniform on (−π, π]. Every seed is printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "hamilton/sampling.hpp"
#include "rotation_support.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::eps;
using test::Real;
using test::tol;

// ---------------------------------------------------------------------------------------------
// Kolmogorov–Smirnov
// ---------------------------------------------------------------------------------------------

/// KS statistic D of the samples against the CDF F.
template <class F>
double ks_statistic(std::vector<double> x, F cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

/// Asymptotic KS p-value (Kolmogorov distribution, Stephens' small-sample correction).
double ks_p_value(double d, std::size_t n) {
  const double sn = std::sqrt(static_cast<double>(n));
  const double lambda = (sn + 0.12 + 0.11 / sn) * d;
  double p = 0;
  for (int k = 1; k <= 100; ++k) p += 2 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::min(1.0, std::max(0.0, p));
}

constexpr double kPThreshold = 1e-3;  // fail below this p-value (fixed seeds: deterministic)

struct Uniformity {
  double d_angle, d_axis_z, d_axis_x, d_azimuth;
  double p_min;
};

template <class T>
Uniformity haar_uniformity(const std::vector<Quaternion<T>>& set) {
  std::vector<double> angle, az, ax, azim;
  for (const auto& q0 : set) {
    const Quaternion<double> q = q0.template cast<double>();
    const double v = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
    angle.push_back(2 * std::atan2(v, std::abs(q.w())));
    if (v > 0) {
      const double s = q.w() < 0 ? -1.0 : 1.0;  // the axis of the rotation by θ ∈ [0, π]
      az.push_back(s * q.z() / v);
      ax.push_back(s * q.x() / v);
      azim.push_back(std::atan2(s * q.y(), s * q.x()));
    }
  }
  const double pi = std::acos(-1.0);
  Uniformity u{};
  u.d_angle = ks_statistic(angle, [pi](double t) { return (t - std::sin(t)) / pi; });
  u.d_axis_z = ks_statistic(az, [](double z) { return (z + 1) / 2; });
  u.d_axis_x = ks_statistic(ax, [](double z) { return (z + 1) / 2; });
  u.d_azimuth = ks_statistic(azim, [pi](double a) { return (a + pi) / (2 * pi); });
  u.p_min = std::min({ks_p_value(u.d_angle, angle.size()), ks_p_value(u.d_axis_z, az.size()),
                      ks_p_value(u.d_axis_x, ax.size()), ks_p_value(u.d_azimuth, azim.size())});
  return u;
}

template <class T>
Real unit_error(const Quaternion<T>& q) {
  return std::abs(std::sqrt(q.template cast<Real>().squared_norm()) - 1);
}

/// Rotation angle between p and q computed in long double.
template <class T>
Real angle_ld(const Quaternion<T>& p, const Quaternion<T>& q) {
  return angular_distance(p.template cast<Real>(), q.template cast<Real>());
}

template <class T>
class Sampling : public ::testing::Test {};
TYPED_TEST_SUITE(Sampling, test::ScalarTypes, test::ScalarNames);

// ---------------------------------------------------------------------------------------------
// uniform_random_rotation
// ---------------------------------------------------------------------------------------------

TYPED_TEST(Sampling, UniformRandomRotationIsHaarUniformAndUnit) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::vector<Quaternion<T>> set;
  test::MaxError<T> norm("uniform_random_rotation | |q| - 1 |");
  for (int k = 0; k < test::kRandomCases; ++k) {
    const auto q = uniform_random_rotation<T>(rng);
    norm.add(unit_error(q));
    ASSERT_GE(q.w(), T(0));  // canonical sign
    set.push_back(q);
  }
  // |q|: r₁² + r₂² = 1 exactly (1 − u₁ is exact); two sqrt roundings, sin² + cos² ≈ 1 to 1 ulp each.
  EXPECT_LE(norm.value(), tol<T>(3));
  const auto u = haar_uniformity(set);
  std::printf("[ KS ] uniform_random_rotation<%s> N=%d seed=%llu: D angle %.3g, axis z %.3g, axis x %.3g, azimuth %.3g; min p %.3g\n",
              test::scalar_name<T>(), test::kRandomCases, static_cast<unsigned long long>(test::test_seed()), u.d_angle,
              u.d_axis_z, u.d_axis_x, u.d_azimuth, u.p_min);
  EXPECT_GE(u.p_min, kPThreshold);
}

TYPED_TEST(Sampling, UniformRandomRotationWorksWithEveryStandardEngine) {
  using T = TypeParam;
  constexpr int kN = 20000;
  auto check = [](auto engine, const char* name) {
    std::vector<Quaternion<T>> set;
    Real worst = 0;
    for (int k = 0; k < kN; ++k) {
      set.push_back(uniform_random_rotation<T>(engine));
      worst = std::max(worst, unit_error(set.back()));
    }
    const auto u = haar_uniformity(set);
    std::printf("[ KS ] %s <%s> N=%d seed=12345: D angle %.3g; min p %.3g\n", name, test::scalar_name<T>(), kN, u.d_angle, u.p_min);
    EXPECT_GE(u.p_min, kPThreshold) << name;
    EXPECT_LE(worst, static_cast<Real>(tol<T>(3))) << name;
  };
  check(std::mt19937(12345u), "mt19937");
  check(std::mt19937_64(12345u), "mt19937_64");
  check(std::minstd_rand(12345u), "minstd_rand (range 2^31 - 2: redraws)");
  check(std::ranlux48(12345u), "ranlux48 (48 bits)");
  check(std::knuth_b(12345u), "knuth_b");
}

TYPED_TEST(Sampling, UniformRandomRotationIsDeterministicFromTheGeneratorBits) {
  using T = TypeParam;
  // Same seed, same sequence.
  std::mt19937_64 a(777u), b(777u);
  for (int k = 0; k < 1000; ++k) {
    const auto p = uniform_random_rotation<T>(a), q = uniform_random_rotation<T>(b);
    ASSERT_TRUE(p == q);
  }
  // The uniforms are the first b bits of each 64-bit draw (b = digits of T, at most 64): rebuild the
  // rotation in long double from the raw engine output and compare.
  constexpr int bits = std::numeric_limits<T>::digits < 64 ? std::numeric_limits<T>::digits : 64;
  std::mt19937_64 g(20261213u), raw(20261213u);
  test::MaxError<T> err("uniform_random_rotation vs rebuilt from raw mt19937_64 bits");
  for (int k = 0; k < 1000; ++k) {
    const auto q = uniform_random_rotation<T>(g);
    Real u[3];
    for (auto& x : u) x = std::ldexp(static_cast<Real>(raw() >> (64 - bits)), -bits);
    const Real pi = std::acos(-1.0L);
    const Real r1 = std::sqrt(1 - u[0]), r2 = std::sqrt(u[0]);
    const Quaternion<Real> ref = canonical(Quaternion<Real>(r2 * std::cos(2 * pi * u[2]), r1 * std::sin(2 * pi * u[1]),
                                                            r1 * std::cos(2 * pi * u[1]), r2 * std::sin(2 * pi * u[2])));
    err.add(test::max_abs_diff(q.template cast<Real>(), ref));
  }
  // sin/cos of 2πu: the rounding of 2πu (≤ 2π·½ulp(1)) and of the functions: ≤ 4 ε absolute.
  EXPECT_LE(err.value(), static_cast<Real>(tol<T>(4)) + static_cast<Real>(test::reference_slack<T>(4)));
}

TEST(SamplingBits, ThirtyTwoBitEngineFillsDoublesMostSignificantFirst) {
  std::mt19937 g(5u), raw(5u);
  for (int k = 0; k < 100; ++k) {
    const auto q = uniform_random_rotation<double>(g);
    Real u[3];
    for (auto& x : u) {
      const std::uint64_t hi = raw(), lo = raw();
      x = std::ldexp(static_cast<Real>((hi << 21) | (lo >> 11)), -53);
    }
    const Real pi = std::acos(-1.0L);
    const Real r1 = std::sqrt(1 - u[0]), r2 = std::sqrt(u[0]);
    const auto ref = canonical(Quaternion<Real>(r2 * std::cos(2 * pi * u[2]), r1 * std::sin(2 * pi * u[1]),
                                                r1 * std::cos(2 * pi * u[1]), r2 * std::sin(2 * pi * u[2])));
    ASSERT_LE(test::max_abs_diff(q.cast<Real>(), ref), 4 * eps<double>());
  }
}

// ---------------------------------------------------------------------------------------------
// super_fibonacci
// ---------------------------------------------------------------------------------------------

TYPED_TEST(Sampling, SuperFibonacciIsHaarUniformAndUnit) {
  using T = TypeParam;
  const std::size_t n = 100000;
  const auto set = super_fibonacci_set<T>(n);
  test::MaxError<T> norm("super_fibonacci | |q| - 1 |");
  for (const auto& q : set) {
    norm.add(unit_error(q));
    ASSERT_GE(q.w(), T(0));
  }
  // r² + R² = 1 to 2 roundings of the divisions, then 2 sqrt and sin² + cos²: ≤ 3 ε.
  EXPECT_LE(norm.value(), tol<T>(3));
  const auto u = haar_uniformity(set);
  std::printf("[ KS ] super_fibonacci<%s> N=%zu: D angle %.3g, axis z %.3g, axis x %.3g, azimuth %.3g; min p %.3g\n",
              test::scalar_name<T>(), n, u.d_angle, u.d_axis_z, u.d_axis_x, u.d_azimuth, u.p_min);
  EXPECT_GE(u.p_min, kPThreshold);
  // Low discrepancy: D far below that of a random set (√N·D ≈ 0.87 on average for random sets).
  EXPECT_LE(std::max({u.d_angle, u.d_axis_z, u.d_axis_x, u.d_azimuth}) * std::sqrt(static_cast<double>(n)), 0.3);
}

TYPED_TEST(Sampling, SuperFibonacciMatchesAlgorithm1) {
  using T = TypeParam;
  // Alexa's Algorithm 1 literally, in long double, for small n (2πs/φ < 4500 rad, so the long double
  // argument is accurate to ≈ 5e-16 rad: a reference for float and double).
  if (std::is_same_v<T, long double>) GTEST_SKIP() << "long double is checked against the 50-digit values below";
  const Real pi = std::acos(-1.0L), phi = std::sqrt(2.0L), psi = 1.533751168755204288118041L;
  test::MaxError<T> err("super_fibonacci vs Algorithm 1 (long double), n = 1000");
  const std::uint64_t n = 1000;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Real s = static_cast<Real>(i) + 0.5L, t = s / static_cast<Real>(n);
    const Real r = std::sqrt(t), rr = std::sqrt(1 - t), a = 2 * pi * s / phi, b = 2 * pi * s / psi;
    const auto ref = canonical(Quaternion<Real>(r * std::sin(a), r * std::cos(a), rr * std::sin(b), rr * std::cos(b)));
    err.add(test::max_abs_diff(super_fibonacci<T>(i, n).template cast<Real>(), ref));
  }
  EXPECT_LE(err.value(), static_cast<Real>(tol<T>(3)) + 1e-15L);  // +1e-15: the reference's own argument error
}

TYPED_TEST(Sampling, SuperFibonacciHugeCountsKeepFullPrecision) {
  using T = TypeParam;
  struct Case {
    std::uint64_t i, n;
    Real q[4];
  };
  // Computed with 50-digit arithmetic (mpmath) from Algorithm 1, ψ the root of ψ⁴ = ψ + 4.
  const Case cases[] = {
      {999999999ull, 1000000000ull,
       {0.8670890626517130625422535L, -0.4981531460602990303967831L, 0.0000178276631129451707002885L, -0.00001349720074427783361917508L}},
      {123456789ull, 1000000000ull,
       {0.08517676540206790858420385L, 0.3408837164424858345470384L, -0.2951414324938908693509576L, 0.8885014042338110221137429L}},
      {4611686018427387903ull, 4611686018427387904ull,
       {0.9948493400142504329953308L, 0.1013646421253995853673188L, -1.046900285091079368980781e-10L, -3.121861867208615154485871e-10L}},
      {0ull, 1ull, {0.5626400585724001505635697L, -0.4282944833752194476749508L, 0.6280111409814839496658202L, -0.324964623925643159835902L}},
      {0ull, 4611686018427387904ull,
       {2.619996939657256708310776e-10L, -1.994401604753078183508249e-10L, 0.888141872897416439747073L, -0.4595693784471169284099132L}},
      {777ull, 1000ull, {0.8704462566445899878536862L, -0.1407952921564516674157447L, 0.208638485604598543858316L, -0.4230484396905627711227336L}},
  };
  test::MaxError<T> err("super_fibonacci vs 50-digit values, n up to 2^62");
  for (const auto& c : cases) {
    const auto q = super_fibonacci<T>(c.i, c.n).template cast<Real>();
    const Quaternion<Real> ref(c.q[0], c.q[1], c.q[2], c.q[3]);
    err.add(test::max_abs_diff(q, ref));
  }
  // The angle is exact to 2⁻⁶⁴ turns before rounding to T; then 2π·f (1 rounding), sin/cos
  // (≤ 1 ulp) and the radius (≤ 1.5 ulp): 3 ε.
  EXPECT_LE(err.value(), static_cast<Real>(tol<T>(3)));
}

TYPED_TEST(Sampling, SuperFibonacciEdgeCasesAndBadInput) {
  using T = TypeParam;
  // n = 1: one rotation, finite and unit.
  EXPECT_LE(unit_error(super_fibonacci<T>(0, 1)), static_cast<Real>(tol<T>(3)));
  // i = 0 and i = n − 1 for many n are unit and distinct.
  for (std::uint64_t n : {2ull, 3ull, 10ull, 1000ull, 1000000000ull, 1ull << 40, 1ull << 62}) {
    const auto a = super_fibonacci<T>(0, n), b = super_fibonacci<T>(n - 1, n);
    EXPECT_LE(unit_error(a), static_cast<Real>(tol<T>(3))) << n;
    EXPECT_LE(unit_error(b), static_cast<Real>(tol<T>(3))) << n;
    EXPECT_GT(angle_ld(a, b), 0.1L) << n;  // the two ends of the spiral are far apart
  }
  // Bad input: all-NaN.
  for (auto q : {super_fibonacci<T>(0, 0), super_fibonacci<T>(5, 5), super_fibonacci<T>(6, 5),
                 super_fibonacci<T>(0, kSuperFibonacciMaxCount + 1)})
    EXPECT_TRUE(std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z()));
  // fill_super_fibonacci and super_fibonacci_set agree with the indexed function.
  std::vector<Quaternion<T>> v(37);
  fill_super_fibonacci(v.begin(), v.end());
  const auto s = super_fibonacci_set<T>(37);
  for (std::uint64_t i = 0; i < 37; ++i) {
    EXPECT_TRUE(v[i] == super_fibonacci<T>(i, 37));
    EXPECT_TRUE(s[i] == v[i]);
  }
  EXPECT_TRUE(super_fibonacci_set<T>(0).empty());
}

TEST(SamplingFloat, SuperFibonacciFloatAtOneBillionMatchesDouble) {
  // float at n = 10⁹: the index arithmetic is integer, so float is as accurate as its ε allows.
  Real worst = 0;
  const std::uint64_t n = 1000000000ull;
  for (std::uint64_t i = n - 1000; i < n; ++i)
    worst = std::max(worst, test::max_abs_diff(super_fibonacci<float>(i, n).cast<Real>(), super_fibonacci<double>(i, n).cast<Real>()));
  std::printf("[ max err ] super_fibonacci<float> vs double, i in [n-1000, n), n = 1e9: %.3Lg eps\n", worst / static_cast<Real>(eps<float>()));
  EXPECT_LE(worst, static_cast<Real>(tol<float>(3)));
}

// ---------------------------------------------------------------------------------------------
// Quality measures
// ---------------------------------------------------------------------------------------------

/// Brute-force reference: min over all pairs of angular_distance (atan2 form; the library compares
/// chords and takes one angular_distance at the end).
Real brute_min_separation(const std::vector<Quaternion<double>>& s) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) best = std::min(best, angular_distance(s[i], s[j]));
  return static_cast<Real>(best);
}

template <class T>
std::vector<Quaternion<T>> random_set(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Quaternion<T>> s(n);
  for (auto& q : s) q = uniform_random_rotation<T>(g);
  return s;
}

TEST(SamplingMeasures, MinSeparationCellGridIsExact) {
  // Above 2048 rotations the cell grid is used; it must agree with all pairs.
  for (const auto& [name, set] : {std::pair<const char*, std::vector<Quaternion<double>>>{"random 2300", random_set<double>(2300, 99)},
                                  {"super_fibonacci 2300", super_fibonacci_set<double>(2300)},
                                  {"hopf_grid level 1 + random 1800", [] {
                                     auto s = hopf_grid_set<double>(1);
                                     const auto r = random_set<double>(1800, 7);
                                     s.insert(s.end(), r.begin(), r.end());
                                     return s;
                                   }()}}) {
    const Real ref = brute_min_separation(set);
    const double got = min_separation(set);
    std::printf("[ value ] min_separation %s: %.6g (all pairs %.6Lg)\n", name, got, ref);
    EXPECT_LE(std::abs(static_cast<Real>(got) - ref), static_cast<Real>(8 * eps<double>()) + 1e-9L * ref) << name;
  }
}

TEST(SamplingMeasures, MinSeparationSeesTheDoubleCoverAndTinyGaps) {
  // q and −q are one rotation; a near pair across the double cover (w ≈ 0) inside a large set.
  auto s = super_fibonacci_set<double>(3000);
  const auto q = from_axis_angle(Eigen::Vector3d(0.3, -0.5, 0.8), 3.14159);
  const auto p = -(q * from_axis_angle(Eigen::Vector3d(1, 2, 3), 1e-7));
  s.push_back(q);
  s.push_back(p);  // sign flipped and 1e-7 rad away
  const double sep = min_separation(s);
  std::printf("[ value ] min_separation with a 1e-7 rad pair across the cover: %.10g\n", sep);
  EXPECT_NEAR(sep, 1e-7, 1e-7 * 1e-6);
  const std::vector<Quaternion<double>> two = {q, -q};
  EXPECT_EQ(min_separation(two), 0.0);
  // Scale-free: 3 q is the rotation of q.
  const std::vector<Quaternion<double>> scaled = {3.0 * q, p};
  EXPECT_NEAR(min_separation(scaled), 1e-7, 1e-13);
  // Iterator pair and container overloads agree (covering: the same probe seed).
  EXPECT_EQ(min_separation(s.begin(), s.end()), min_separation(s));
  std::mt19937_64 g1(3u), g2(3u);
  EXPECT_EQ(covering_radius(s.begin(), s.end(), 500, g1), covering_radius(s, 500, g2));
  const auto cube = octahedral_group<double>();  // std::array works as a range
  EXPECT_DOUBLE_EQ(min_separation(cube), group_min_separation<double>(RotationGroup::octahedral));
}

TEST(SamplingMeasures, MeasuresBadInput) {
  const std::vector<Quaternion<double>> empty, one = {Quaternion<double>()};
  EXPECT_EQ(min_separation(empty), std::numeric_limits<double>::infinity());
  EXPECT_EQ(min_separation(one), std::numeric_limits<double>::infinity());
  std::mt19937_64 g(1);
  EXPECT_DOUBLE_EQ(covering_radius(empty, 10, g), std::acos(-1.0));
  EXPECT_EQ(covering_radius(one, 0, g), 0.0);
  // One rotation: every rotation within π of it; the estimate approaches π from below.
  const double one_cov = covering_radius(one, 10000, g);
  EXPECT_GT(one_cov, 2.8);
  EXPECT_LE(one_cov, std::acos(-1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Quaternion<double>> with_zero = {Quaternion<double>(), Quaternion<double>::zero()};
  const std::vector<Quaternion<double>> with_nan = {Quaternion<double>(), Quaternion<double>(nan, 0, 0, 0)};
  const std::vector<Quaternion<double>> with_inf = {Quaternion<double>(), Quaternion<double>(std::numeric_limits<double>::infinity(), 0, 0, 0)};
  for (const auto* s : {&with_zero, &with_nan, &with_inf}) {
    EXPECT_TRUE(std::isnan(min_separation(*s)));
    EXPECT_TRUE(std::isnan(covering_radius(*s, 10, g)));
  }
}

TEST(SamplingMeasures, CoveringRadiusFindsEachProbesNearestExactly) {
  // The estimate equals max over the same probes of the brute-force nearest angle (cell grid path: N > 256).
  for (const std::size_t n : {200u, 2500u}) {
    const auto set = super_fibonacci_set<double>(n);
    std::mt19937_64 g(4242u), h(4242u);
    const std::size_t probes = 1000;
    const double got = covering_radius(set, probes, g);
    Real ref = 0;
    for (std::size_t k = 0; k < probes; ++k) {
      const auto x = uniform_random_rotation<double>(h);
      double nearest = 10;
      for (const auto& q : set) nearest = std::min(nearest, angular_distance(x, q));
      ref = std::max(ref, static_cast<Real>(nearest));
    }
    std::printf("[ value ] covering_radius super_fibonacci %zu, %zu probes seed 4242: %.8g (brute %.8Lg)\n", n, probes, got, ref);
    EXPECT_LE(std::abs(static_cast<Real>(got) - ref), 1e-12L) << n;  // chord → 4 asin(c/2): ≈ 1e-16/c relative
  }
}

TEST(SamplingMeasures, SuperFibonacciCoversBetterThanRandom) {
  for (const std::size_t n : {100u, 1000u, 10000u}) {
    const auto sf = super_fibonacci_set<double>(n);
    const auto rnd = random_set<double>(n, 2026u + n);
    std::mt19937_64 g1(31337u), g2(31337u);  // the same probes for both
    const std::size_t probes = 20000;
    const double c_sf = covering_radius(sf, probes, g1), c_rnd = covering_radius(rnd, probes, g2);
    const double lb = covering_radius_lower_bound<double>(n);
    const double s_sf = min_separation(sf), s_rnd = min_separation(rnd);
    std::printf("[ value ] N=%5zu (probes %zu, seed 31337; random seed %zu): covering super_fibonacci %.4f random %.4f "
                "(volume bound %.4f); min separation super_fibonacci %.4f random %.3g\n",
                n, probes, static_cast<std::size_t>(2026u + n), c_sf, c_rnd, lb, s_sf, s_rnd);
    EXPECT_LT(c_sf, c_rnd) << n;
    EXPECT_GT(s_sf, s_rnd) << n;
    EXPECT_GE(c_sf, lb) << n;               // no set beats the volume bound
    EXPECT_LE(s_sf, 2 * lb) << n;           // nor the packing bound
    EXPECT_LE(c_sf, 1.6 * lb) << n;         // measured 1.44-1.47
  }
}

TYPED_TEST(Sampling, CoveringRadiusLowerBoundSolvesTheVolumeEquation) {
  using T = TypeParam;
  const Real pi = std::acos(-1.0L);
  EXPECT_EQ(covering_radius_lower_bound<T>(0), detail::pi<T>());
  EXPECT_EQ(covering_radius_lower_bound<T>(1), detail::pi<T>());
  test::MaxError<T> err("covering_radius_lower_bound: relative residual of n(rho - sin rho) = pi");
  for (const std::uint64_t n : {2ull, 3ull, 72ull, 1000ull, 1000000ull, 1000000000000ull, 1000000000000000000ull}) {
    const Real rho = static_cast<Real>(covering_radius_lower_bound<T>(n));
    // ρ − sin ρ in long double via its series where it cancels.
    const Real r2 = rho * rho;
    Real f = rho - std::sin(rho);
    if (rho < 2) {
      f = 0;
      Real term = rho * r2 / 6;
      for (int k = 0; k < 20; ++k) {
        f += term;
        term *= -r2 / static_cast<Real>((2 * k + 4) * (2 * k + 5));
      }
    }
    // Relative error of ρ from the residual: d(ρ − sin ρ)/dρ · ρ / (ρ − sin ρ) ≈ 3 at small ρ.
    err.add(std::abs(static_cast<Real>(n) * f - pi) / pi / 3);
  }
  // Newton stops when ρ no longer changes: ρ to ≈ 1 ulp (series rounding), so the residual/3 ≤ 2 ε.
  EXPECT_LE(err.value(), static_cast<Real>(tol<T>(2)) + static_cast<Real>(test::reference_slack<T>(2)));
}

// ---------------------------------------------------------------------------------------------
// Finite rotation groups
// ---------------------------------------------------------------------------------------------

/// The exact covering radius by enumerating Voronoi vertices of the identity's cell: for each triple
/// of group quaternions (±) the point of S³ equidistant from 1 and the three, kept when no group
/// quaternion is nearer; the largest angle to 1. Long double.
Real voronoi_covering_radius(const std::vector<Quaternion<Real>>& g) {
  std::vector<Eigen::Matrix<Real, 4, 1>> pts;
  for (const auto& q : g) {
    pts.push_back(q.coeffs());
    pts.push_back(-q.coeffs());
  }
  const Eigen::Matrix<Real, 4, 1> e(1, 0, 0, 0);
  std::vector<Eigen::Matrix<Real, 4, 1>> nb;
  for (const auto& p : pts)
    if (p(0) > 0.3L && (p - e).norm() > 1e-9L) nb.push_back(p);
  Real best = 0;
  for (std::size_t a = 0; a < nb.size(); ++a)
    for (std::size_t b = a + 1; b < nb.size(); ++b)
      for (std::size_t c = b + 1; c < nb.size(); ++c) {
        Eigen::Matrix<Real, 3, 4> m;
        m.row(0) = (e - nb[a]).transpose();
        m.row(1) = (e - nb[b]).transpose();
        m.row(2) = (e - nb[c]).transpose();
        Eigen::Matrix<Real, 4, 1> x;  // the null vector: signed 3×3 minors
        for (int k = 0; k < 4; ++k) {
          Eigen::Matrix<Real, 3, 3> mk;
          int col = 0;
          for (int j = 0; j < 4; ++j)
            if (j != k) mk.col(col++) = m.col(j);
          x(k) = ((k % 2) ? -1 : 1) * mk.determinant();
        }
        if (x.norm() < 1e-12L) continue;
        x.normalize();
        if (x(0) < 0) x = -x;
        bool empty = true;
        for (const auto& p : pts) empty = empty && p.dot(x) <= x(0) + 1e-15L;
        if (empty) best = std::max(best, 2 * std::acos(std::min<Real>(1, x(0))));
      }
  return best;
}

template <class T, std::size_t N>
void check_group(const std::array<Quaternion<T>, N>& g, RotationGroup which, const char* name) {
  SCOPED_TRACE(name);
  // Unit, canonical, identity first.
  EXPECT_TRUE(g[0] == Quaternion<T>::identity());
  Real norm = 0;
  for (const auto& q : g) {
    norm = std::max(norm, unit_error(q));
    EXPECT_TRUE(canonical(q) == q);
  }
  EXPECT_LE(norm, static_cast<Real>(tol<T>(1.5)));  // components are correctly rounded: ≤ ~1 ulp of |q|
  // Closed: every product is one element up to sign, and the elements are distinct rotations.
  Real closure = 0;
  for (const auto& a : g)
    for (const auto& b : g) {
      const auto p = a * b;
      int matches = 0;
      Real nearest = 10;
      for (const auto& c : g) {
        const Real d = test::sign_free_diff(p, c);
        nearest = std::min(nearest, d);
        if (d <= static_cast<Real>(tol<T>(4))) ++matches;
      }
      closure = std::max(closure, nearest);
      EXPECT_EQ(matches, 1);
    }
  std::printf("[ max err ] %s<%s> closure (product to nearest element, up to sign): %.3Lg eps\n", name, test::scalar_name<T>(),
              closure / static_cast<Real>(eps<T>()));
  // Products of correctly rounded components: 4 products summed, ≤ 2 ε.
  EXPECT_LE(closure, static_cast<Real>(tol<T>(2)));
  // Separation and covering radius: the analytic values.
  const std::vector<Quaternion<T>> v(g.begin(), g.end());
  const Real sep = static_cast<Real>(min_separation(v));
  // angular_distance's atan2 on products of correctly rounded components: ≤ 8 ε.
  EXPECT_LE(std::abs(sep - static_cast<Real>(group_min_separation<T>(which))), static_cast<Real>(tol<T>(8)));
  std::vector<Quaternion<Real>> gl;
  for (const auto& q : g) gl.push_back(q.template cast<Real>());
  const Real exact = voronoi_covering_radius(gl);
  std::printf("[ value ] %s<%s>: covering radius %.19Lg (Voronoi enumeration %.19Lg), min separation %.10Lg\n", name,
              test::scalar_name<T>(), static_cast<Real>(group_covering_radius<T>(which)), exact, sep);
  // The enumeration on T-rounded components: acos near the hole loses √ε; 1e-7 for float.
  const Real enum_tol = std::is_same_v<T, float> ? 1e-6L : 1e-12L;
  EXPECT_LE(std::abs(static_cast<Real>(group_covering_radius<T>(which)) - exact), enum_tol);
  std::mt19937_64 rng(test::test_seed());
  const std::size_t probes = std::is_same_v<T, long double> ? 30000 : 100000;
  const T est = covering_radius(v, probes, rng);
  std::printf("[ value ] %s<%s>: covering estimate over %zu probes (seed %llu) %.3f %% below the exact value\n", name,
              test::scalar_name<T>(), probes, static_cast<unsigned long long>(test::test_seed()),
              static_cast<double>(100 * (1 - est / group_covering_radius<T>(which))));
  EXPECT_LE(est, group_covering_radius<T>(which) * (T(1) + tol<T>(16)));
  EXPECT_GE(est, group_covering_radius<T>(which) * T(0.97));  // a lower bound: measured 0.1-1.5 % low
}

// The measures normalise their inputs first, at any scale: |q|² overflowing or underflowing
// (components still normal numbers, scaled by powers of two) gives the unit set's answers.
TYPED_TEST(Sampling, MeasuresAreScaleFreeOverTheWholeRange) {
  using T = TypeParam;
  const auto unit = icosahedral_group<T>();
  const T unit_sep = min_separation(unit);
  std::mt19937_64 g0(test::test_seed());
  const T unit_cov = covering_radius(unit, 2000, g0);
  const int big = std::numeric_limits<T>::max_exponent - 2;                           // |q|² overflows
  const int small = std::numeric_limits<T>::min_exponent + std::numeric_limits<T>::digits;  // |q|² underflows
  for (const int e : {big, small}) {
    SCOPED_TRACE(::testing::Message() << "scale 2^" << e);
    std::vector<Quaternion<T>> scaled;
    for (const auto& q : unit) scaled.push_back(q * std::ldexp(T(1), e));
    EXPECT_EQ(min_separation(scaled), unit_sep);
    std::mt19937_64 g(test::test_seed());
    EXPECT_EQ(covering_radius(scaled, 2000, g), unit_cov);
  }
}

TYPED_TEST(Sampling, FiniteGroupsAreClosedDistinctAndExact) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  check_group(tetrahedral_group<T>(), RotationGroup::tetrahedral, "tetrahedral_group");
  check_group(octahedral_group<T>(), RotationGroup::octahedral, "octahedral_group");
  check_group(icosahedral_group<T>(), RotationGroup::icosahedral, "icosahedral_group");
}

TYPED_TEST(Sampling, FiniteGroupConstantsAreCorrectlyRounded) {
  using T = TypeParam;
  const Real sqrt5 = std::sqrt(5.0L);
  const auto ico = icosahedral_group<T>();
  const auto oct = octahedral_group<T>();
  // Largest component magnitudes: ϕ/2, 1/(2ϕ), 1/√2.
  T big = 0, small = 1;
  for (const auto& q : ico)
    for (int k = 0; k < 4; ++k) {
      const T c = std::abs(q.coeffs()(k));
      if (c > T(0.6) && c < T(0.9)) big = c;
      if (c > T(0.2) && c < T(0.4)) small = c;
    }
  const T half_ulp = tol<T>(0.5);
  EXPECT_LE(std::abs(static_cast<Real>(big) - (1 + sqrt5) / 4), static_cast<Real>(half_ulp) + static_cast<Real>(test::reference_slack<T>(0.5)));
  EXPECT_LE(std::abs(static_cast<Real>(small) - (sqrt5 - 1) / 4), static_cast<Real>(half_ulp / 2) + static_cast<Real>(test::reference_slack<T>(0.5)));
  EXPECT_EQ(oct[12].w(), std::sqrt(T(0.5)));  // correctly rounded sqrt
}

// constexpr: the tables are compile-time constants.
static_assert(tetrahedral_group<double>()[4].w() == 0.5);
static_assert(icosahedral_group<double>().size() == 60);
static_assert(octahedral_group<float>()[23].w() == 0.0f);
static_assert(hopf_grid_size(0) == 72 && hopf_grid_size(3) == 36864 && hopf_grid_size(20) == 0);

// ---------------------------------------------------------------------------------------------
// Hopf grid
// ---------------------------------------------------------------------------------------------

TYPED_TEST(Sampling, HopfGridLevelsAreUnitAndRefine) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  test::MaxError<T> norm("hopf_grid | |q| - 1 |, levels 0-3");
  double prev_cov = 0, prev_sep = 0;
  // Level 3 (36864 rotations) in double only; float and long double repeat the same arithmetic at
  // levels 0-2 (keeps the sanitizer run short).
  const int max_level = std::is_same_v<T, double> ? 3 : 2;
  for (int r = 0; r <= max_level; ++r) {
    const auto set = hopf_grid_set<T>(r);
    ASSERT_EQ(set.size(), hopf_grid_size(r));
    for (const auto& q : set) {
      norm.add(unit_error(q));
      ASSERT_GE(q.w(), T(0));
    }
    std::mt19937_64 rng(test::test_seed());
    const std::size_t probes = std::is_same_v<T, double> ? 50000 : 20000;
    const double cov = static_cast<double>(covering_radius(set, probes, rng));
    const double sep = static_cast<double>(min_separation(set));
    const double lb = covering_radius_lower_bound<double>(set.size());
    std::printf("[ value ] hopf_grid<%s> level %d (N = %zu): covering %.5f (%zu probes), min separation %.5f, volume bound %.5f\n",
                test::scalar_name<T>(), r, set.size(), cov, probes, sep, lb);
    EXPECT_GT(sep, 0.8 * lb);     // distinct and well separated (measured sep ≈ 1.3-1.6 × bound)
    EXPECT_GE(cov, lb);           // no set beats the volume bound
    EXPECT_LE(cov, 1.6 * lb);     // measured 1.42-1.51
    if (r > 0) {
      EXPECT_GT(prev_cov / cov, 1.8) << r;  // halves with every level (measured 2.05, 2.08, 1.99)
      EXPECT_LT(prev_cov / cov, 2.25) << r;
      EXPECT_GT(prev_sep / sep, 1.8) << r;
      EXPECT_LT(prev_sep / sep, 2.4) << r;
      // The 8 children of cell i are cells 8i … 8i + 7: each child centre lies near its parent's centre.
      const auto parent = hopf_grid_set<T>(r - 1);
      double worst = 0;
      for (std::size_t c = 0; c < set.size(); ++c)
        worst = std::max(worst, static_cast<double>(angle_ld(set[c], parent[c / 8])));
      std::printf("[ value ] hopf_grid level %d: max child-to-parent angle %.5f (parent covering %.5f)\n", r, worst, prev_cov);
      EXPECT_LE(worst, prev_cov);
    }
    prev_cov = cov;
    prev_sep = sep;
  }
  // Components: products of sqrt and sin/cos of exact-ish angles: ≤ 3 ε.
  EXPECT_LE(norm.value(), tol<T>(3));
}

TYPED_TEST(Sampling, HopfGridEdgeCasesAndBadInput) {
  using T = TypeParam;
  for (const int r : {0, 5, 12, kHopfGridMaxLevel}) {
    const std::uint64_t n = hopf_grid_size(r);
    for (const std::uint64_t i : {std::uint64_t{0}, n / 3, n - 1}) {
      const auto q = hopf_grid<T>(r, i);
      EXPECT_LE(unit_error(q), static_cast<Real>(tol<T>(3))) << r << " " << i;
    }
  }
  // The finest level's neighbours in index order are distinct rotations (double: cells ≈ 2e-6 rad).
  if (!std::is_same_v<T, float>) {
    const std::uint64_t n = hopf_grid_size(kHopfGridMaxLevel);
    EXPECT_GT(angle_ld(hopf_grid<T>(kHopfGridMaxLevel, n - 1), hopf_grid<T>(kHopfGridMaxLevel, n - 2)), 1e-7L);
  }
  EXPECT_EQ(hopf_grid_size(-1), 0u);
  EXPECT_EQ(hopf_grid_size(kHopfGridMaxLevel + 1), 0u);
  for (const auto q : {hopf_grid<T>(-1, 0), hopf_grid<T>(20, 0), hopf_grid<T>(0, 72), hopf_grid<T>(1, 576)})
    EXPECT_TRUE(std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z()));
  EXPECT_TRUE(hopf_grid_set<T>(20).empty());
  std::vector<Quaternion<T>> v(72);
  EXPECT_EQ(fill_hopf_grid<T>(0, v.begin()), v.end());
  for (std::uint64_t i = 0; i < 72; ++i) EXPECT_TRUE(v[i] == hopf_grid<T>(0, i));
}

TEST(SamplingHopfGrid, LevelZeroHasTheHealpixAndCircleStructure) {
  // Level 0: 12 HEALPix base pixels (z = ±2/3 at φ = π/4 + kπ/2, z = 0 at φ = kπ/2) × 6 circle points.
  // The Hopf map q ↦ (θ, φ) recovers the pixel: cos θ = w² + x² − y² − z².
  std::vector<double> zs;
  for (std::uint64_t i = 0; i < 72; ++i) {
    const auto q = hopf_grid<double>(0, i);
    zs.push_back(q.w() * q.w() + q.x() * q.x() - q.y() * q.y() - q.z() * q.z());
  }
  int north = 0, equator = 0, south = 0;
  for (const double z : zs) {
    if (std::abs(z - 2.0 / 3) < 1e-14) ++north;
    if (std::abs(z) < 1e-14) ++equator;
    if (std::abs(z + 2.0 / 3) < 1e-14) ++south;
  }
  EXPECT_EQ(north, 24);
  EXPECT_EQ(equator, 24);
  EXPECT_EQ(south, 24);
  // Equal areas at every level: each HEALPix ring band holds its share; the mean of z over a level is 0
  // and the mean of z² is 1/3 up to the pixelisation (z uniform on [−1, 1] for an equal-area grid).
  for (int r = 1; r <= 3; ++r) {
    double m1 = 0, m2 = 0;
    const std::uint64_t n = hopf_grid_size(r);
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto q = hopf_grid<double>(r, i);
      const double z = q.w() * q.w() + q.x() * q.x() - q.y() * q.y() - q.z() * q.z();
      m1 += z;
      m2 += z * z;
    }
    m1 /= static_cast<double>(n);
    m2 /= static_cast<double>(n);
    std::printf("[ value ] hopf_grid level %d: mean z %.3g, mean z^2 - 1/3 %.3g\n", r, m1, m2 - 1.0 / 3);
    EXPECT_NEAR(m1, 0.0, 1e-12);
    EXPECT_NEAR(m2, 1.0 / 3, 0.2 / std::pow(4.0, r));
  }
}

}  // namespace
}  // namespace hamilton
