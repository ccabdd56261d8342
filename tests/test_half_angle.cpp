// detail/half_angle.hpp: cos(θ/2) and sin(θ/2)/θ from x = θ², an even polynomial below
// HalfAngleSeriesLimit<T> and sqrt/sin/cos above it (lecture 2.7.5, Jordan's step).
//
// Reference: the Taylor series of both functions summed to convergence in a wider type —
//   cos(θ/2)   = Σ (−x/4)ⁿ / (2n)!,   sin(θ/2)/θ = ½ Σ (−x/4)ⁿ / (2n+1)!
// — in long double for float and double, and for long double in __float128 arithmetic (113-bit
// mantissa; only +, ×, ÷ and conversions, which need no libquadmath) when the compiler has it.
// For the x used here (≤ 4 in the sweeps, ≤ 100 in the large-angle checks) the largest term is
// ≤ 26, so the sum is accurate to ~100 units of the wide type: ≤ 1e-3 ulp of the tested type.
//
// Errors are measured in ulps of T at the reference value: |f − ref| / ulp_T(ref), a real number
// (a correctly rounded result is ≤ ½). The distance between the two paths is counted in
// representable numbers of T (nextafter steps).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "hamilton/detail/half_angle.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using detail::HalfAngleSeriesLimit;
using detail::HalfAngleTerms;
using detail::half_angle_series;
using detail::half_angle_terms;
using detail::half_angle_trig;
using LD = long double;
using test::scalar_name;

#if defined(__SIZEOF_FLOAT128__) && !defined(__clang_analyzer__)
__extension__ typedef __float128 Wide;  // arithmetic only: no libquadmath function is called
constexpr const char* kWideName = "__float128";
#else
typedef long double Wide;
constexpr const char* kWideName = "long double";
#endif

/// ε of T as a long double (for bounds computed in long double without implicit promotion).
template <class T>
constexpr LD eps_ld() {
  return static_cast<LD>(test::eps<T>());
}

/// The reference's precision: long double for float and double (11 and 40 bits to spare), Wide
/// for long double.
template <class T>
using Ref = std::conditional_t<std::is_same_v<T, long double>, Wide, long double>;

/// Taylor coefficients aₙ = (−1/4)ⁿ/(2n)! (cos(θ/2)) and bₙ = ½ (−1/4)ⁿ/(2n+1)! (sin(θ/2)/θ) in R.
template <class R>
struct SeriesCoefficients {
  static constexpr int kTerms = 72;
  R cos_half[kTerms];
  R sin_half_over_angle[kTerms];
  SeriesCoefficients() {
    cos_half[0] = R(1);
    sin_half_over_angle[0] = R(1) / R(2);
    for (int n = 1; n < kTerms; ++n) {
      cos_half[n] = cos_half[n - 1] * R(-0.25L) / R((2 * n - 1) * (2 * n));
      sin_half_over_angle[n] = sin_half_over_angle[n - 1] * R(-0.25L) / R((2 * n) * (2 * n + 1));
    }
  }
};

/// cos(θ/2) and sin(θ/2)/θ at x = θ² (taken exactly), the series summed in R by Horner's rule
/// with enough terms that the first omitted one, (x/4)ⁿ/(2n)!, is below 1e-40 for x ≤ 100.
template <class R>
struct RefTerms {
  R cos_half;
  R sin_half_over_angle;
};
template <class R>
RefTerms<R> reference_terms(LD x_ld) {
  static const SeriesCoefficients<R> k;
  const R x = static_cast<R>(x_ld);
  const int n = x_ld <= 0.3L ? 14 : x_ld <= 4.0L ? 28 : SeriesCoefficients<R>::kTerms;
  R c = k.cos_half[n - 1], s = k.sin_half_over_angle[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    c = c * x + k.cos_half[i];
    s = s * x + k.sin_half_over_angle[i];
  }
  return {c, s};
}

/// The spacing of T at |y| (the gap to the next representable number away from zero).
template <class T>
LD ulp_at(LD y) {
  const T t = static_cast<T>(std::fabs(y));
  return static_cast<LD>(std::nextafter(t, std::numeric_limits<T>::infinity())) - static_cast<LD>(t);
}

/// |f − ref| in ulps of T at ref (a real number). The difference is taken in Wide.
template <class T, class R>
LD ulp_error(T f, R ref) {
  const R d = static_cast<R>(static_cast<LD>(f)) - ref;
  const LD ad = static_cast<LD>(d < 0 ? -d : d);
  return ad / ulp_at<T>(static_cast<LD>(ref));
}

/// Number of representable T between a and b (0 when equal), capped at 64; NaN gives 1000.
template <class T>
int ulp_distance(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) return 1000;
  if (a == b) return 0;
  T lo = a < b ? a : b;
  const T hi = a < b ? b : a;
  int n = 0;
  while (lo < hi && n < 64) {
    lo = std::nextafter(lo, hi);
    ++n;
  }
  return n;
}

/// θ² grid on [0, limit]: `linear` evenly spaced points including 0 and the limit, `logs`
/// log-spaced points from 1e-30 (float: 1e-36) times the limit up to it, the 16 representable
/// values just below the limit and the limit itself; all rounded to T.
template <class T>
std::vector<T> series_range_grid(int linear, int logs) {
  const LD limit = static_cast<LD>(T(HalfAngleSeriesLimit<T>::value));
  std::vector<T> g;
  g.reserve(static_cast<std::size_t>(linear + logs + 32));
  for (int i = 0; i < linear; ++i) g.push_back(static_cast<T>(limit * static_cast<LD>(i) / static_cast<LD>(linear - 1)));
  const LD lo = std::is_same_v<T, float> ? -36.0L : -30.0L;
  for (int i = 0; i < logs; ++i) {
    const LD e = lo + (0.0L - lo) * static_cast<LD>(i) / static_cast<LD>(logs - 1);
    g.push_back(static_cast<T>(limit * std::pow(10.0L, e)));
  }
  T x = T(HalfAngleSeriesLimit<T>::value);
  g.push_back(x);
  for (int i = 0; i < 16; ++i) g.push_back(x = std::nextafter(x, T(0)));
  return g;
}

template <class T>
class HalfAngleTest : public ::testing::Test {};
TYPED_TEST_SUITE(HalfAngleTest, test::ScalarTypes, test::ScalarNames);

// The polynomial equals the trigonometric path to ≤ 1 ulp on its whole range, and both are within
// 1 ulp of the reference (the requirement, and what "exact to the last bit" can mean for
// a function evaluated with rounded operations: faithful rounding).
TYPED_TEST(HalfAngleTest, PolynomialEqualsTrigOnItsWholeRange) {
  using T = TypeParam;
  const std::vector<T> grid = series_range_grid<T>(900000, 100000);
  ASSERT_GE(grid.size(), 1000000u);
  int dist_c = 0, dist_s = 0;
  LD poly_c = 0, poly_s = 0, trig_c = 0, trig_s = 0;
  int branch_mismatch = 0;
  for (const T x : grid) {
    const HalfAngleTerms<T> p = half_angle_series(x);
    const HalfAngleTerms<T> used = half_angle_terms(x);
    if (!(used.cos_half == p.cos_half && used.sin_half_over_angle == p.sin_half_over_angle)) ++branch_mismatch;
    const RefTerms<Ref<T>> ref = reference_terms<Ref<T>>(static_cast<LD>(x));
    poly_c = std::max(poly_c, ulp_error<T>(p.cos_half, ref.cos_half));
    poly_s = std::max(poly_s, ulp_error<T>(p.sin_half_over_angle, ref.sin_half_over_angle));
    if (x > T(0)) {  // the trigonometric path divides by θ
      const HalfAngleTerms<T> t = half_angle_trig(x);
      dist_c = std::max(dist_c, ulp_distance(p.cos_half, t.cos_half));
      dist_s = std::max(dist_s, ulp_distance(p.sin_half_over_angle, t.sin_half_over_angle));
      trig_c = std::max(trig_c, ulp_error<T>(t.cos_half, ref.cos_half));
      trig_s = std::max(trig_s, ulp_error<T>(t.sin_half_over_angle, ref.sin_half_over_angle));
    }
  }
  std::printf("[ half_angle %-11s ] %zu points on [0, %.3g]: poly vs trig max %d ulp (cos), %d ulp (sinc); "
              "vs %s reference: poly %.3Lf / %.3Lf ulp, trig %.3Lf / %.3Lf ulp (cos / sinc)\n",
              scalar_name<T>(), grid.size(), HalfAngleSeriesLimit<T>::value, dist_c, dist_s,
              std::is_same_v<Ref<T>, LD> ? "long double" : kWideName, poly_c,
              poly_s, trig_c, trig_s);
  EXPECT_EQ(branch_mismatch, 0);  // half_angle_terms takes the polynomial on the whole grid
  EXPECT_LE(dist_c, 1);
  EXPECT_LE(dist_s, 1);
  // The polynomial: truncation ≤ ¼ ulp (half_angle.hpp) and the last Horner step's rounding ½ ulp,
  // the earlier steps' errors scaled down by x/8 and x/48: ≤ 0.75 + small, within the 1 ulp asked.
  EXPECT_LE(poly_c, 1.0L);
  EXPECT_LE(poly_s, 1.0L);
  // cos(sqrt(x)/2): cos correctly rounded (½ ulp) plus sqrt's ½ ulp on θ, which moves cos(θ/2) by
  // (θ²/4)·½ ulp ≤ 0.07 ulp here: ≤ 1 ulp.
  EXPECT_LE(trig_c, 1.0L);
  // sin(θ/2)/θ is two correctly rounded operations, sin (½ ulp of sin(θ/2)) and the division (½ ulp
  // of s): since s ∈ [0.25, 0.5) while sin(θ/2) = θ s sits anywhere in its own binade,
  // ½ ulp(sin(θ/2))/θ is up to 1 ulp(s), so the bound is 1.5 ulp, not 1 (measured 1.48–1.50: the
  // library's sin is correctly rounded here); θ's rounding adds (θ²/12)·½ ulp ≤ 0.02 ulp. This is the
  // trigonometric *reference* path: the polynomial, which is what the loop uses, is the better one.
  EXPECT_LE(trig_s, 1.52L);
}

// Above the limit the trigonometric path is used, and stays within 1 ulp of the reference up to
// θ = 2 (x = 4), beyond which only the argument's conditioning limits it (next test).
TYPED_TEST(HalfAngleTest, TrigPathAboveTheLimit) {
  using T = TypeParam;
  const LD limit = static_cast<LD>(T(HalfAngleSeriesLimit<T>::value));
  LD err_c = 0, err_s = 0;
  int branch_mismatch = 0;
  const int n = 100000;
  for (int i = 1; i <= n; ++i) {
    const T x = static_cast<T>(limit + (4.0L - limit) * static_cast<LD>(i) / static_cast<LD>(n));
    if (!(static_cast<LD>(x) > limit)) continue;
    const HalfAngleTerms<T> used = half_angle_terms(x);
    const HalfAngleTerms<T> t = half_angle_trig(x);
    if (!(used.cos_half == t.cos_half && used.sin_half_over_angle == t.sin_half_over_angle)) ++branch_mismatch;
    const RefTerms<Ref<T>> ref = reference_terms<Ref<T>>(static_cast<LD>(x));
    err_c = std::max(err_c, ulp_error<T>(t.cos_half, ref.cos_half));
    err_s = std::max(err_s, ulp_error<T>(t.sin_half_over_angle, ref.sin_half_over_angle));
  }
  std::printf("[ half_angle %-11s ] trig path on (limit, 4]: %.3Lf / %.3Lf ulp (cos / sinc)\n", scalar_name<T>(), err_c,
              err_s);
  EXPECT_EQ(branch_mismatch, 0);
  // cos: its own ½ ulp, plus sqrt's relative ½ε on θ moving cos(θ/2) by (θ/2) sin(θ/2)·ε/2 ≤
  // 0.42 ε = 0.84 ulp (cos(θ/2) ≥ cos 1 > ½, where an ulp is ε/2): ≤ 1.34 ulp.
  EXPECT_LE(err_c, 1.35L);
  // sin(θ/2)/θ: sin and the division give ≤ 1.5 ulp (previous test); θ's rounding moves s by the
  // relative slope |(θ/2)cot(θ/2) − 1| ≤ 0.36 times ε/2, ≤ 0.3 ulp of s ≥ sin(1)/2: ≤ 1.8 ulp.
  EXPECT_LE(err_s, 1.8L);
}

TYPED_TEST(HalfAngleTest, ZeroIsExact) {
  using T = TypeParam;
  const HalfAngleTerms<T> z = half_angle_terms(T(0));
  EXPECT_EQ(z.cos_half, T(1));
  EXPECT_EQ(z.sin_half_over_angle, T(0.5));
  // The smallest positive and subnormal θ² stay on the polynomial and give the limits exactly.
  for (const T x : {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(), T(1e-30f)}) {
    const HalfAngleTerms<T> t = half_angle_terms(x);
    EXPECT_EQ(t.cos_half, T(1)) << x;
    EXPECT_EQ(t.sin_half_over_angle, T(0.5)) << x;
  }
}

// Continuity across the switch: the last polynomial value and the first trigonometric value differ
// by the function's change over one ulp of x (≈ 1/8 and 1/48 of an ulp of x relative: far below an
// ulp of the result) plus both paths' errors (≤ 1 ulp each, tested above): ≤ 2 ulps; and at the
// limit itself the two paths agree to ≤ 1 ulp.
TYPED_TEST(HalfAngleTest, ContinuousAtTheLimit) {
  using T = TypeParam;
  const T at = T(HalfAngleSeriesLimit<T>::value);
  const T above = std::nextafter(at, T(1));
  const HalfAngleTerms<T> below_terms = half_angle_terms(at), above_terms = half_angle_terms(above);
  const HalfAngleTerms<T> poly = half_angle_series(at), trig_at = half_angle_trig(at), trig_above = half_angle_trig(above);
  EXPECT_EQ(below_terms.cos_half, poly.cos_half);  // the limit itself is on the polynomial
  EXPECT_EQ(below_terms.sin_half_over_angle, poly.sin_half_over_angle);
  EXPECT_EQ(above_terms.cos_half, trig_above.cos_half);  // the next value is on the trig path
  EXPECT_EQ(above_terms.sin_half_over_angle, trig_above.sin_half_over_angle);
  EXPECT_LE(ulp_distance(below_terms.cos_half, above_terms.cos_half), 2);
  EXPECT_LE(ulp_distance(below_terms.sin_half_over_angle, above_terms.sin_half_over_angle), 2);
  EXPECT_LE(ulp_distance(poly.cos_half, trig_at.cos_half), 1);
  EXPECT_LE(ulp_distance(poly.sin_half_over_angle, trig_at.sin_half_over_angle), 1);
}

// θ > π and huge θ: the trigonometric path, where cos(θ/2) changes sign and sin(θ/2)/θ → 0. The
// conditioning of cos at a large argument is θ/2 · (relative error of θ): sqrt's ½ ulp on θ moves
// the result by up to θ/4 · ε absolutely, so the bound is (1 + θ/4) ε absolute (k = 1 + θ/4 plus
// one ulp of the function's own rounding); for sinc the same divided by θ, plus its 3 ulps.
TYPED_TEST(HalfAngleTest, LargeAnglesAndBeyondPi) {
  using T = TypeParam;
  const LD pi = 3.141592653589793238462643383279502884L;
  for (const LD theta : {pi - 1e-6L, pi, pi + 1e-6L, 4.0L, 2 * pi - 0.5L, 2 * pi, 7.0L, 3 * pi, 9.9L}) {
    const T x = static_cast<T>(theta * theta);
    const HalfAngleTerms<T> t = half_angle_terms(x);
    const RefTerms<Ref<T>> ref = reference_terms<Ref<T>>(static_cast<LD>(x));
    const LD th = std::sqrt(static_cast<LD>(x));
    const LD abs_c = std::fabs(static_cast<LD>(t.cos_half) - static_cast<LD>(ref.cos_half));
    const LD abs_s = std::fabs(static_cast<LD>(t.sin_half_over_angle) - static_cast<LD>(ref.sin_half_over_angle));
    EXPECT_LE(abs_c, (2.0L + th / 4) * eps_ld<T>()) << "theta=" << static_cast<double>(theta);
    EXPECT_LE(abs_s, (3.0L + th / 4) * eps_ld<T>() / th) << "theta=" << static_cast<double>(theta);
  }
  // Huge θ (up to θ² = max/2): finite, bounded, and still a unit quaternion's terms:
  // cos² + θ² (sin(θ/2)/θ)² = 1 to rounding (the product θ² s² is formed from x itself).
  for (const T x : {T(1e4f), T(1e12f), T(1e30f), std::numeric_limits<T>::max() / T(2)}) {
    const HalfAngleTerms<T> t = half_angle_terms(x);
    ASSERT_TRUE(std::isfinite(t.cos_half) && std::isfinite(t.sin_half_over_angle)) << x;
    EXPECT_LE(std::fabs(t.cos_half), T(1));
    const LD th = std::sqrt(static_cast<LD>(x));
    EXPECT_LE(std::fabs(static_cast<LD>(t.sin_half_over_angle)) * th, 1.0L + 2.0L * eps_ld<T>()) << x;
    const LD norm2 = static_cast<LD>(t.cos_half) * static_cast<LD>(t.cos_half) +
                     static_cast<LD>(x) * static_cast<LD>(t.sin_half_over_angle) * static_cast<LD>(t.sin_half_over_angle);
    EXPECT_NEAR(static_cast<double>(norm2), 1.0, static_cast<double>(8 * test::eps<T>())) << x;  // 4 roundings, doubled
  }
}

TYPED_TEST(HalfAngleTest, NaNAndInfinity) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const HalfAngleTerms<T> n = half_angle_terms(nan);
  EXPECT_TRUE(std::isnan(n.cos_half));
  EXPECT_TRUE(std::isnan(n.sin_half_over_angle));
  const HalfAngleTerms<T> i = half_angle_terms(inf);  // documented: +Inf gives NaN (cos ∞)
  EXPECT_TRUE(std::isnan(i.cos_half));
  EXPECT_TRUE(std::isnan(i.sin_half_over_angle));
}

#if defined(HAMILTON_HAVE_CERES_JET)
// Derivatives with respect to x = θ², through ceres::Jet: finite at x = 0 (the polynomial, no
// sqrt), with the series' values −1/8 and −1/48; and right on both paths against the analytic
//   d cos(θ/2)/dx = −s/2,   d s/dx = (c − 2s)/(4x),   c = cos(θ/2), s = sin(θ/2)/θ,
// evaluated in Wide from the reference series (the second form cancels: its reference is the
// derivative of the series, Σ n (−1/4)ⁿ xⁿ⁻¹ / (2 (2n+1)!), summed directly).
TEST(HalfAngleJet, DerivativesFiniteAtZeroAndRight) {
  using J = ceres::Jet<double, 1>;
  const HalfAngleTerms<J> z = half_angle_terms(J(0.0, 0));
  EXPECT_EQ(z.cos_half.a, 1.0);
  EXPECT_EQ(z.sin_half_over_angle.a, 0.5);
  EXPECT_EQ(z.cos_half.v[0], -1.0 / 8);
  EXPECT_EQ(z.sin_half_over_angle.v[0], -1.0 / 48);
  const double limit = HalfAngleSeriesLimit<J>::value;
  double worst_poly = 0, worst_trig = 0;
  for (int i = 1; i <= 2000; ++i) {
    const double x = 4.0 * i / 2000.0 * (i <= 1000 ? limit / 2.0 : 1.0);  // 1000 points on (0, 2·limit], 1000 on (0, 4]
    const HalfAngleTerms<J> t = half_angle_terms(J(x, 0));
    // Reference derivatives.
    Wide dc = 0, ds = 0, term_c = Wide(1), term_s = Wide(1);
    const Wide xw = static_cast<Wide>(static_cast<LD>(x));
    // d/dx Σ aₙ xⁿ = Σ n aₙ xⁿ⁻¹ with a₀ = 1, aₙ = aₙ₋₁ (−1/4)/((2n−1)2n) (cos); for s, /((2n)(2n+1)) and ½.
    Wide pow_prev = Wide(1);  // xⁿ⁻¹
    for (int k = 1; k < 200; ++k) {
      term_c = term_c * Wide(-0.25L) / Wide((2 * k - 1) * (2 * k));
      term_s = term_s * Wide(-0.25L) / Wide((2 * k) * (2 * k + 1));
      dc += Wide(k) * term_c * pow_prev;
      ds += Wide(k) * term_s * pow_prev;
      pow_prev *= xw;
      const Wide mag = term_c * pow_prev;
      if (k > 6 && (mag < 0 ? -mag : mag) < Wide(1e-40L)) break;
    }
    ds /= Wide(2);
    const double rel_c = std::fabs(t.cos_half.v[0] - static_cast<double>(static_cast<LD>(dc))) /
                         std::fabs(static_cast<double>(static_cast<LD>(dc)));
    const double rel_s = std::fabs(t.sin_half_over_angle.v[0] - static_cast<double>(static_cast<LD>(ds))) /
                         std::fabs(static_cast<double>(static_cast<LD>(ds)));
    double& worst = x <= limit ? worst_poly : worst_trig;
    worst = std::max(worst, std::max(rel_c, rel_s) / test::eps<double>());
  }
  std::printf("[ half_angle Jet         ] derivative d/d(theta^2): polynomial path max %.1f eps, trig path max %.1f eps\n",
              worst_poly, worst_trig);
  // Polynomial: the derivative of the truncated series misses 5·x⁴/(4⁵·10!) (cos) relative to 1/8,
  // ≤ 5·0.04⁴·2.7e-10·8 = 2.8e-14 = 125 ε at the limit, plus a few roundings: k = 150.
  EXPECT_LE(worst_poly, 150.0);
  // Trig: Jet's chain rule through sqrt, sin/cos and the division by θ: each term ≤ a few ε, but
  // ds/dx = (c − 2s)/(4x) is formed as a difference that cancels to x/12 of its terms near the
  // limit: 12/x · few ε ≤ 12/0.04 · 4 ε = 1200 ε at the switch, shrinking as x grows: k = 1500.
  EXPECT_LE(worst_trig, 1500.0);
}
#endif

}  // namespace
}  // namespace hamilton
