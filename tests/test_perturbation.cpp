// ⊕ / ⊖ and the Jacobians of SO(3)'s Exp (include/hamilton/perturbation.hpp).
//
// References:
//   * values: the same functions evaluated in long double on the T-rounded inputs (for float and
//     double); the long double series are checked against the closed forms separately, and long
//     double itself is held to the identities and to finite differences;
//   * derivatives: 6th-order central differences of Exp and Log evaluated in long double, and
//     ceres::Jet<double, 3> forward-mode derivatives through from_rotation_vector,
//     to_rotation_vector and log (not through the Jacobian functions);
//   * identities: J_l(φ) = J_r(−φ) = J_r(φ)ᵀ, J_r J_r⁻¹ = I, and the first-order expansion
//     Exp(φ + δ) = Exp(φ) Exp(J_r(φ) δ) + O(δ²) with its second-order remainder.
// Angle sets (each φ = θ n̂, n̂ uniform on S²): uniform θ ∈ [0, π); tiny θ (0, and log-uniform in
// [1e-14, 1e-8]); θ across the series limit (θ ∈ [0.98, 1.02]); θ near π (π ± 1e-12…1e-6); θ in
// (π, 2π − 1e-3) (past the range of Log, where J_r⁻¹ grows like 4/(2π − θ)).
// Worst errors are printed as "[ max err ]" lines (units of the tested type's ε).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "error_in_eps.hpp"
#include "finite_differences.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using test::make_rng;
using MaxError = test::MaxErrorInEps;
using test::kPiLD;
using test::ld_eps;
using test::scalar_name;
using test::seed_trace;
using test::tol;
using LD = long double;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;

template <class T>
std::string label(const char* what) {
  return std::string(what) + " " + scalar_name<T>();
}

/// A rotation vector of length θ about a uniformly random axis, built in long double.
template <class Rng>
V3<LD> random_rotation_vector(Rng& rng, LD theta) {
  return test::random_unit_vector<LD>(rng) * theta;
}

/// The angle sets of the file comment, as long double vectors (round them to T before use).
struct AngleSet {
  const char* name;
  std::vector<V3<LD>> phi;
};

template <class Rng>
std::vector<AngleSet> angle_sets(Rng& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<AngleSet> sets = {
      {"uniform", {}}, {"tiny", {}}, {"series_limit", {}}, {"near_pi", {}}, {"beyond_pi", {}}};
  for (int i = 0; i < n; ++i) {
    sets[0].phi.push_back(random_rotation_vector(rng, static_cast<LD>(u(rng)) * kPiLD));
    const LD tiny = (i % 16 == 0) ? 0.0L : std::pow(10.0L, static_cast<LD>(-14.0 + 6.0 * u(rng)));
    sets[1].phi.push_back(random_rotation_vector(rng, tiny));
    sets[2].phi.push_back(random_rotation_vector(rng, 0.98L + 0.04L * static_cast<LD>(u(rng))));
    const LD d = std::pow(10.0L, static_cast<LD>(-12.0 + 6.0 * u(rng)));
    sets[3].phi.push_back(random_rotation_vector(rng, (i % 2 == 0) ? kPiLD - d : kPiLD + d));
    sets[4].phi.push_back(random_rotation_vector(rng, kPiLD + static_cast<LD>(u(rng)) * (kPiLD - 1e-3L)));
  }
  return sets;
}

template <class T>
LD max_abs(const M3<T>& m) {
  return static_cast<LD>(m.cwiseAbs().maxCoeff());
}

/// max |a − b| over the entries, in long double.
template <class A, class B>
LD max_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a.template cast<LD>() - b.template cast<LD>()).cwiseAbs().maxCoeff();
}

/// The unwrapped logarithm 2·vec(log q): continuous through θ = π along a path of quaternions
/// (hamilton::log keeps q's sign, so the angle runs on to 2π), unlike to_rotation_vector.
template <class T>
V3<T> unwrapped_log(const Quaternion<T>& q) {
  return T(2) * log(q).vec();
}

/// ∂f/∂δ at δ = 0 (test::central_difference: 6th order, long double), through one
/// std::function so that it is instantiated once for all the lambdas below.
M3<LD> central_difference(const std::function<V3<LD>(const V3<LD>&)>& f, LD h) {
  return test::central_difference<3, 3>(f, h);
}

constexpr LD kStep = test::kCentralDifferenceStep;

template <class T>
class Perturbation : public ::testing::Test {};
TYPED_TEST_SUITE(Perturbation, test::ScalarTypes, test::ScalarNames);

// --- ⊕ / ⊖ --------------------------------------------------------------------------------------

TYPED_TEST(Perturbation, MinusUndoesPlusRightAndLeft) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError right{label<T>("right_minus(right_plus(q, d), q) - d (|d| < pi)")};
  MaxError left{label<T>("left_minus(left_plus(q, d), q) - d (|d| < pi)")};
  MaxError tiny{label<T>("right_minus(right_plus(q, d), q) - d, |d| < 1e-8")};
  MaxError tiny_identity{label<T>("right_minus(right_plus(1, d), 1) - d, |d| < 1e-8, rel")};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = std::is_same_v<T, long double> ? 20000 : 50000;
  for (int i = 0; i < n; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    // |δ| up to π − 1e-3: beyond that the canonical sign of the result may flip (|δ| = π is
    // both δ and −δ); the error near π is the atan's, which is well conditioned.
    const V3<T> d = random_rotation_vector(rng, static_cast<LD>(u(rng)) * (kPiLD - 1e-3L)).template cast<T>();
    right.add(max_diff(right_minus(right_plus(q, d), q), d) / ld_eps<T>());
    left.add(max_diff(left_minus(left_plus(q, d), q), d) / ld_eps<T>());
    const V3<T> s =
        random_rotation_vector(rng, std::pow(10.0L, static_cast<LD>(-20.0 + 12.0 * u(rng)))).template cast<T>();
    tiny.add(max_diff(right_minus(right_plus(q, s), q), s) / ld_eps<T>());
    if (s.norm() > T(0)) {
      const Quaternion<T> one;
      tiny_identity.add(max_diff(right_minus(right_plus(one, s), one), s) / (static_cast<LD>(s.norm()) * ld_eps<T>()));
    }
  }
  right.print();
  left.print();
  tiny.print();
  tiny_identity.print();
  // The product q ⊗ Exp(δ) rounds each component to ~2ε, and Log's atan amplifies an absolute
  // error in the quaternion by 2 (θ = 2 atan(...)) times |δ| ≤ π relative: 2·2·π ≈ 13, plus the
  // rounding of δ itself → 16.
  EXPECT_LE(right.value, 16.0L);
  EXPECT_LE(left.value, 16.0L);
  // Tiny δ: q* ⊗ (q ⊗ Exp δ) cancels in the vector part (terms of size 1 summing to δ/2), so the
  // error is absolute, a few ε (the products' rounding, times 2 for θ = 2·|vec|), not relative:
  // a unit quaternion cannot carry a rotation of 1e-12 rad to better than ε absolute unless it
  // is near the identity. Near the identity it does: relative error ≤ 2ε (Exp's and Log's
  // series are exact polynomials there).
  EXPECT_LE(tiny.value, 8.0L);
  EXPECT_LE(tiny_identity.value, 2.0L);
}

TYPED_TEST(Perturbation, MinusIsShortestPathAndSignFree) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int i = 0; i < 20000; ++i) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const V3<T> d = right_minus(q, p);
    const V3<T> e = left_minus(q, p);
    // |d| ≤ π up to the rounding of the angle (2 atan(...) rounds to within 2ε of π).
    ASSERT_LE(static_cast<LD>(d.norm()), kPiLD * (1 + 4 * ld_eps<T>()));
    ASSERT_LE(static_cast<LD>(e.norm()), kPiLD * (1 + 4 * ld_eps<T>()));
    // q and −q (and p and −p) give the same δ: the sign is taken before the log. Bitwise: the
    // product changes sign exactly and to_rotation_vector folds the sign of w into f.
    EXPECT_EQ(right_minus(Quaternion<T>(-q), p), d);
    EXPECT_EQ(right_minus(q, Quaternion<T>(-p)), d);
    EXPECT_EQ(left_minus(Quaternion<T>(-q), p), e);
    // p ⊕ (q ⊖ p) is q's rotation (Ceres' invariant Plus(x, Minus(y, x)) = y).
    EXPECT_LE(static_cast<LD>(angular_distance(right_plus(p, d), q)), 16 * ld_eps<T>());
    EXPECT_LE(static_cast<LD>(angular_distance(left_plus(p, e), q)), 16 * ld_eps<T>());
    // Left and right differences are related by the adjoint: q ⊖_L p = R(p) (q ⊖_R p).
    EXPECT_LE(max_diff(rotate(p, d), e), 16 * ld_eps<T>() * kPiLD);
  }
}

TYPED_TEST(Perturbation, PlusAtZeroIsTheIdentityMap) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    // from_rotation_vector(0) is exactly 1, so both products are exact.
    EXPECT_EQ(right_plus(q, V3<T>::Zero()), q);
    EXPECT_EQ(left_plus(q, V3<T>::Zero()), q);
    // q* ⊗ q rounds its vector part (4 products that cancel) to ≤ 2ε, doubled by Log: ≤ 4ε.
    EXPECT_LE(max_diff(right_minus(q, q), V3<T>::Zero()), 4 * ld_eps<T>());
  }
}

TYPED_TEST(Perturbation, BadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Quaternion<T> q(T(0.5), T(0.5), T(0.5), T(0.5));
  const Quaternion<T> zero = Quaternion<T>::zero();
  // Zero quaternion: ⊕ gives zero, ⊖ all-NaN.
  EXPECT_EQ(right_plus(zero, V3<T>(T(0.1), T(0), T(0))), zero);
  EXPECT_TRUE(right_minus(zero, q).array().isNaN().all());
  EXPECT_TRUE(left_minus(q, zero).array().isNaN().all());
  // Non-unit: ⊕ scales by |q|, ⊖ is scale-free.
  const V3<T> d(T(0.1), T(-0.2), T(0.3));
  EXPECT_LE(max_diff(right_minus(right_plus(q, d) * T(3), q * T(0.5)), d), 16 * ld_eps<T>());
  // NaN propagates.
  EXPECT_TRUE(right_plus(q, V3<T>(nan, T(0), T(0))).coeffs().array().isNaN().all());
  EXPECT_TRUE(right_minus(Quaternion<T>(nan, T(0), T(0), T(0)), q).array().isNaN().all());
  EXPECT_TRUE(right_jacobian(V3<T>(nan, T(0), T(0))).array().isNaN().any());
  EXPECT_TRUE(right_jacobian_inverse(V3<T>(nan, T(0), T(0))).array().isNaN().any());
  // J_r⁻¹ at exactly 2π (in T): the singularity shows as non-finite or huge entries.
  const M3<T> at_2pi = right_jacobian_inverse(V3<T>(T(2 * kPiLD), T(0), T(0)));
  EXPECT_TRUE(!at_2pi.allFinite() ||
              at_2pi.cwiseAbs().maxCoeff() > T(1) / (T(1000) * std::numeric_limits<T>::epsilon()));
  // J_r itself is finite everywhere, and singular at 2π (det = 2(1 − cos θ)/θ²).
  EXPECT_TRUE(right_jacobian(V3<T>(T(2 * kPiLD), T(0), T(0))).allFinite());
}

// A finite φ whose θ² overflows (issue: J_r was NaN there): the axis form, J_r → u uᵀ + O(1/θ).
TYPED_TEST(Perturbation, JacobiansOfAHugeFiniteRotationVectorAreFinite) {
  using T = TypeParam;
  const T big = std::numeric_limits<T>::max() / T(4);  // θ² overflows in T for each φ below
  for (const V3<T>& phi : {V3<T>(std::sqrt(big), T(-2) * std::sqrt(big), T(3) * std::sqrt(big)),
                           V3<T>(big, T(-0.5) * big, T(0.25) * big), V3<T>(T(0), big * T(3), T(0))}) {
    SCOPED_TRACE(::testing::Message() << "phi " << phi.transpose());
    const M3<T> jr = right_jacobian(phi), jl = left_jacobian(phi);
    ASSERT_TRUE(jr.allFinite() && jl.allFinite());
    EXPECT_EQ(jl, jr.transpose());  // J_l(φ) = J_r(φ)ᵀ, exactly (the same terms, ± the skew part)
    // u uᵀ from the long-double direction; the O(1/θ) terms are far below ε at these θ.
    const V3<long double> u = phi.template cast<long double>() / phi.template cast<long double>().stableNorm();
    const M3<long double> uut = u * u.transpose();
    EXPECT_LE((jr.template cast<long double>() - uut).cwiseAbs().maxCoeff(), 4 * ld_eps<T>());
  }
}

// --- Coefficients: series against closed forms (long double) ------------------------------------

TEST(ExpJacobianTerms, SeriesAgreeWithClosedFormsAndAreContinuous) {
  MaxError b_err{"series b vs closed form, theta^2 in [0.25, 4], rel, long double"};
  MaxError c_err{"series c vs closed form, theta^2 in [0.25, 4], rel, long double"};
  MaxError jump{"branch jump at the series limit (b, c), rel, long double"};
  for (int i = 0; i <= 2000; ++i) {
    const LD x = 0.25L + 3.75L * static_cast<LD>(i) / 2000.0L;  // θ² (the series stay valid: b's
    const LD t = std::sqrt(x);                                  // converges everywhere, c's for θ < 2π)
    const LD b_closed = (t - std::sin(t)) / (x * t);
    const LD c_closed = (1.0L - (t / 2) * std::cos(t / 2) / std::sin(t / 2)) / x;
    // Above θ² = 1 the polynomials are truncated beyond their accuracy: compare only below 1.
    if (x <= 1.0L) {
      // The closed forms cancel: relative error ≈ 6ε/θ² (b) and 12ε/θ² (c); divided out here.
      b_err.add(std::abs(detail::exp_jacobian_b_series(x) - b_closed) / b_closed / ld_eps<LD>() * x / 6);
      c_err.add(std::abs(detail::exp_jacobian_c_series(x) - c_closed) / c_closed / ld_eps<LD>() * x / 12);
    }
  }
  const LD below = std::nextafter(1.0L, 0.0L), above = std::nextafter(1.0L, 2.0L);
  const auto b_lo = detail::exp_jacobian_terms(below).b, b_hi = detail::exp_jacobian_terms(above).b;
  const auto c_lo = detail::exp_jacobian_inverse_term(below), c_hi = detail::exp_jacobian_inverse_term(above);
  jump.add(std::abs(b_lo - b_hi) / b_lo / ld_eps<LD>());
  jump.add(std::abs(c_lo - c_hi) / c_lo / ld_eps<LD>());
  b_err.print();
  c_err.print();
  jump.print();
  // In units of the closed form's own cancellation error (6ε/θ², 12ε/θ²): below 2 means the
  // series are at least as accurate as the closed forms (their own error is under 1ε).
  EXPECT_LE(b_err.value, 2.0L);
  EXPECT_LE(c_err.value, 2.0L);
  // The two branches meet within the closed forms' error at θ = 1 (6ε and 12ε): continuity.
  EXPECT_LE(jump.value, 16.0L);
  // Exact values at zero.
  EXPECT_EQ(detail::exp_jacobian_terms(0.0L).a, 0.5L);
  EXPECT_EQ(detail::exp_jacobian_terms(0.0L).b, 1.0L / 6.0L);
  EXPECT_EQ(detail::exp_jacobian_inverse_term(0.0L), 1.0L / 12.0L);
}

// --- Values against long double ---------------------------------------------------------------

template <class T>
void check_against_long_double() {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const auto sets = angle_sets(rng, 5000);
  for (const auto& set : sets) {
    MaxError jr{label<T>((std::string("J_r vs long double, ") + set.name).c_str())};
    MaxError jri{label<T>((std::string("J_r^-1 vs long double (rel., per condition), ") + set.name).c_str())};
    for (const auto& p : set.phi) {
      const V3<T> phi = p.cast<T>();
      const V3<LD> phi_ld = phi.template cast<LD>();
      jr.add(max_diff(right_jacobian(phi), right_jacobian(phi_ld)) / ld_eps<T>());
      const M3<LD> ref = right_jacobian_inverse(phi_ld);
      // Past π the error is divided by the condition number 1 + θ/(2π − θ): J_r⁻¹ has a pole at
      // 2π, so the rounding of θ itself (≥ ½ε relative, from the norm of φ) moves the result by
      // that factor; no evaluation in T can do better. Below π the factor is at most 2.
      const LD theta = phi_ld.norm();
      const LD kappa = theta > kPiLD ? 1 + theta / (2 * kPiLD - theta) : 1;
      jri.add(max_diff(right_jacobian_inverse(phi), ref) / (max_abs(ref) * kappa * ld_eps<T>()));
    }
    jr.print();
    jri.print();
    // Entries of J_r are at most 1 in size for θ ≤ 2π; the coefficients a, b carry a few ε (a
    // from half_angle_terms, b from the series or sin's rounding amplified by ≤ 6 above θ = 1),
    // and the matrix assembly adds 3 roundings: 8.
    EXPECT_LE(jr.value, 8.0L) << set.name;
    // J_r⁻¹: c carries up to 12ε relative above θ = 1 ((θ/2)cot(θ/2) cancels against 1), but its
    // term c[φ]×² is then a fraction of the largest entry: measured ≤ 2; bound 12.
    EXPECT_LE(jri.value, 12.0L) << set.name;
  }
}

TEST(PerturbationValues, FloatAgainstLongDouble) { check_against_long_double<float>(); }
TEST(PerturbationValues, DoubleAgainstLongDouble) { check_against_long_double<double>(); }

// --- Derivatives: central differences -----------------------------------------------------------

/// J_r, J_l, J_r⁻¹, J_l⁻¹ in T against 6th-order central differences of Exp / Log in long double.
template <class T>
void check_against_central_differences(LD bound_jac, LD bound_inverse) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const auto sets = angle_sets(rng, 1000);
  for (const auto& set : sets) {
    MaxError jr{label<T>((std::string("J_r vs central diff., ") + set.name).c_str())};
    MaxError jl{label<T>((std::string("J_l vs central diff., ") + set.name).c_str())};
    MaxError jri{label<T>((std::string("J_r^-1 vs central diff. (rel), ") + set.name).c_str())};
    MaxError jli{label<T>((std::string("J_l^-1 vs central diff. (rel), ") + set.name).c_str())};
    for (const auto& p : set.phi) {
      const V3<T> phi = p.cast<T>();
      const V3<LD> x = phi.template cast<LD>();
      const Quaternion<LD> qx = from_rotation_vector(x);
      // J_r: Exp(x + δ) ⊖ Exp(x), J_l: Exp(x + δ) ⊖_L Exp(x).
      const M3<LD> fd_r = central_difference(
          [&](const V3<LD>& d) { return right_minus(from_rotation_vector(V3<LD>(x + d)), qx); }, kStep);
      const M3<LD> fd_l = central_difference(
          [&](const V3<LD>& d) { return left_minus(from_rotation_vector(V3<LD>(x + d)), qx); }, kStep);
      // J_r⁻¹: the unwrapped Log of Exp(x) ⊕ ε (continuous through π, so valid up to 2π).
      const M3<LD> fd_ri = central_difference([&](const V3<LD>& d) { return unwrapped_log(right_plus(qx, d)); }, kStep);
      const M3<LD> fd_li = central_difference([&](const V3<LD>& d) { return unwrapped_log(left_plus(qx, d)); }, kStep);
      jr.add(max_diff(right_jacobian(phi), fd_r) / ld_eps<T>());
      jl.add(max_diff(left_jacobian(phi), fd_l) / ld_eps<T>());
      // The inverses only where the differences are accurate: their truncation error grows like
      // (h/(2π − θ))⁶ near the pole at 2π, so θ ≤ 2π − 2 here (the Jet test covers the rest).
      if (2 * kPiLD - x.norm() < 2) continue;
      jri.add(max_diff(right_jacobian_inverse(phi), fd_ri) / (max_abs(fd_ri) * ld_eps<T>()));
      jli.add(max_diff(left_jacobian_inverse(phi), fd_li) / (max_abs(fd_li) * ld_eps<T>()));
    }
    jr.print();
    jl.print();
    jri.print();
    jli.print();
    EXPECT_LE(jr.value, bound_jac) << set.name;
    EXPECT_LE(jl.value, bound_jac) << set.name;
    EXPECT_LE(jri.value, bound_inverse) << set.name;
    EXPECT_LE(jli.value, bound_inverse) << set.name;
  }
}

// float: the Jacobian's own error (≤ 8ε, above) plus the rounding of φ to float, which the
// differences see exactly: 10. double: the differences themselves are accurate to about
// 1e-16 (ε_ld/h · 4 ≈ 2e-16 rounding, h⁶ truncation below that): bound 16 double-ε. long double:
// the differences are not more accurate than ≈ 1e-16, i.e. ≈ 2000 ε_ld; the bound is on them.
TEST(PerturbationDerivatives, FloatAgainstCentralDifferences) { check_against_central_differences<float>(10, 16); }
TEST(PerturbationDerivatives, DoubleAgainstCentralDifferences) { check_against_central_differences<double>(16, 16); }
TEST(PerturbationDerivatives, LongDoubleAgainstCentralDifferences) {
  check_against_central_differences<long double>(4096, 4096);
}

// --- Derivatives: ceres::Jet ----------------------------------------------------------------------

#if HAMILTON_HAVE_CERES_JET
using J3 = ceres::Jet<double, 3>;

/// The 3×3 derivative of f at δ = 0, with δ seeded as the three infinitesimal parts.
template <class F>
M3<double> jet_jacobian(F f) {
  V3<J3> d;
  for (int i = 0; i < 3; ++i) d(i) = J3(0.0, i);
  const V3<J3> y = f(d);
  M3<double> j;
  for (int r = 0; r < 3; ++r) j.row(r) = y(r).v.transpose();
  return j;
}

TEST(PerturbationDerivatives, DoubleAgainstJetAutodiff) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const auto sets = angle_sets(rng, 2000);
  for (const auto& set : sets) {
    MaxError jr{std::string("J_r vs Jet, ") + set.name + " double"};
    MaxError jl{std::string("J_l vs Jet, ") + set.name + " double"};
    MaxError jri{std::string("J_r^-1 vs Jet (rel), ") + set.name + " double"};
    MaxError jli{std::string("J_l^-1 vs Jet (rel), ") + set.name + " double"};
    for (const auto& p : set.phi) {
      const V3<double> phi = p.cast<double>();
      const V3<J3> x = phi.cast<J3>();
      const Quaternion<J3> qx = from_rotation_vector(x);
      const M3<double> a_r =
          jet_jacobian([&](const V3<J3>& d) { return right_minus(from_rotation_vector(V3<J3>(x + d)), qx); });
      const M3<double> a_l =
          jet_jacobian([&](const V3<J3>& d) { return left_minus(from_rotation_vector(V3<J3>(x + d)), qx); });
      const M3<double> a_ri = jet_jacobian([&](const V3<J3>& d) { return unwrapped_log(right_plus(qx, d)); });
      const M3<double> a_li = jet_jacobian([&](const V3<J3>& d) { return unwrapped_log(left_plus(qx, d)); });
      jr.add(max_diff(right_jacobian(phi), a_r) / ld_eps<double>());
      jl.add(max_diff(left_jacobian(phi), a_l) / ld_eps<double>());
      jri.add(max_diff(right_jacobian_inverse(phi), a_ri) / (max_abs(a_ri) * ld_eps<double>()));
      jli.add(max_diff(left_jacobian_inverse(phi), a_li) / (max_abs(a_li) * ld_eps<double>()));
    }
    jr.print();
    jl.print();
    jri.print();
    jli.print();
    // The Jet derivative of the chain Exp → product → Log carries its own rounding (a dozen
    // operations on O(1) values, each ≤ 1ε, and the derivative of atan2 near π): measured ≤ 3.2,
    // also up to 2π − 1e-3 (Jet and J_r⁻¹ see the same rounded angle, so the pole's conditioning
    // does not show between them); bound 16.
    EXPECT_LE(jr.value, 16.0L) << set.name;
    EXPECT_LE(jl.value, 16.0L) << set.name;
    EXPECT_LE(jri.value, 16.0L) << set.name;
    EXPECT_LE(jli.value, 16.0L) << set.name;
  }
}

TEST(PerturbationDerivatives, JacobiansThemselvesAreSmoothForJets) {
  // The Jacobian functions instantiate with Jets (a filter differentiating through J_r) and
  // their derivative at φ = 0 is that of the series: ∂J_r/∂φ_k at 0 is −½ [e_k]×.
  V3<J3> phi;
  for (int i = 0; i < 3; ++i) phi(i) = J3(0.0, i);
  const M3<J3> j = right_jacobian(phi);
  for (int k = 0; k < 3; ++k) {
    M3<double> dj;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) dj(r, c) = j(r, c).v(k);
    EXPECT_EQ(dj, (-0.5 * skew(V3<double>::Unit(k))).eval());
  }
  const M3<J3> ji = left_jacobian_inverse(phi);
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(ji(r, c).v(k), (-0.5 * skew(V3<double>::Unit(k)))(r, c));
}
#endif  // HAMILTON_HAVE_CERES_JET

// --- Identities ----------------------------------------------------------------------------------

TYPED_TEST(Perturbation, LeftIsRightOfMinusPhiAndTranspose) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (const auto& set : angle_sets(rng, 2000)) {
    for (const auto& p : set.phi) {
      const V3<T> phi = p.cast<T>();
      // Bitwise: the same products with the signs of s1 and φ both flipped.
      ASSERT_EQ(left_jacobian(phi), right_jacobian(V3<T>(-phi)));
      ASSERT_EQ(left_jacobian(phi), right_jacobian(phi).transpose());
      ASSERT_EQ(left_jacobian_inverse(phi), right_jacobian_inverse(V3<T>(-phi)));
      ASSERT_EQ(left_jacobian_inverse(phi), right_jacobian_inverse(phi).transpose());
    }
  }
}

TYPED_TEST(Perturbation, JacobianTimesInverseIsIdentity) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (const auto& set : angle_sets(rng, 5000)) {
    MaxError err{label<T>((std::string("J_r J_r^-1 - I (rel. to |J_r^-1|), ") + set.name).c_str())};
    for (const auto& p : set.phi) {
      const V3<T> phi = p.cast<T>();
      const M3<T> inv = right_jacobian_inverse(phi);
      const M3<T> prod = right_jacobian(phi) * inv;
      err.add(max_diff(prod, M3<T>::Identity()) / (max_abs(inv) * ld_eps<T>()));
      const M3<T> prod_l = left_jacobian_inverse(phi) * left_jacobian(phi);
      err.add(max_diff(prod_l, M3<T>::Identity()) / (max_abs(inv) * ld_eps<T>()));
    }
    err.print();
    // Each entry of the product sums 3 terms of size ≤ |J_r⁻¹| with the few-ε errors of both
    // factors (8ε and 12ε, above): 3·(8 + 12)/… measured ≤ 8; bound 24.
    EXPECT_LE(err.value, 24.0L) << set.name;
  }
}

TYPED_TEST(Perturbation, FirstOrderExpansionHasSecondOrderRemainder) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Steps large enough that the O(h²) remainder dominates T's rounding (float: h ≥ 1e-2).
  const LD h = std::is_same_v<T, float> ? 3e-2L : 1e-3L;
  LD worst_ratio = 0, worst_ratio_inverse = 0;
  LD min_order = 10, max_order = 0;
  for (int i = 0; i < 5000; ++i) {
    const V3<T> phi = random_rotation_vector(rng, static_cast<LD>(u(rng)) * (kPiLD - 0.1L)).template cast<T>();
    const V3<T> n = test::random_unit_vector<T>(rng);
    const auto remainder = [&](LD step) {
      const V3<T> d = (n.template cast<LD>() * step).template cast<T>();
      const Quaternion<T> exact = from_rotation_vector(V3<T>(phi + d));
      const Quaternion<T> approx = right_plus(from_rotation_vector(phi), V3<T>(right_jacobian(phi) * d));
      return static_cast<LD>(right_minus(exact, approx).norm());
    };
    const auto remainder_inverse = [&](LD step) {
      const V3<T> e = (n.template cast<LD>() * step).template cast<T>();
      const V3<T> exact = to_rotation_vector(right_plus(from_rotation_vector(phi), e));
      return static_cast<LD>((exact - phi - right_jacobian_inverse(phi) * e).norm());
    };
    const LD r1 = remainder(h);
    worst_ratio = std::max(worst_ratio, r1 / (h * h));
    worst_ratio_inverse = std::max(worst_ratio_inverse, remainder_inverse(h) / (h * h));
    if constexpr (!std::is_same_v<T, float>) {
      // Halving the step divides a second-order remainder by 4.
      const LD order = std::log2(r1 / remainder(h / 2));
      min_order = std::min(min_order, order);
      max_order = std::max(max_order, order);
    }
  }
  std::printf("[ expansion ] %s: |Exp(phi+d) - Exp(phi)Exp(J_r d)| / |d|^2 <= %.3Lf, inverse %.3Lf (|d| = %.0Le)\n",
              scalar_name<T>(), worst_ratio, worst_ratio_inverse, h);
  if constexpr (!std::is_same_v<T, float>)
    std::printf("[ expansion ] %s: order of the remainder (log2 of r(h)/r(h/2)) in [%.3Lf, %.3Lf]\n", scalar_name<T>(),
                min_order, max_order);
  // The remainder is ½|[J_r δ]× …| terms of size ≤ |δ|²/2·(1 + |φ|)/… : measured ≤ 0.4 for |φ| < π
  // (the second derivatives of Exp and Log are bounded there); bound 1 (plus float rounding).
  EXPECT_LE(worst_ratio, 1.0L);
  EXPECT_LE(worst_ratio_inverse, 1.0L);
  if constexpr (!std::is_same_v<T, float>) {
    EXPECT_GE(min_order, 1.8L);
    EXPECT_LE(max_order, 2.2L);
  }
}

}  // namespace
}  // namespace hamilton
