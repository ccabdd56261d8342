// Generic scalars: the algebra with autodiff scalars gives the right derivatives.
//
// Two scalars are used: ceres::Jet (when ceres/jet.h is available, HAMILTON_HAVE_CERES_JET) and
// Dual<T>, a minimal forward-mode dual number defined here (value + one directional derivative,
// with Eigen::NumTraits but *no* std::numeric_limits specialisation, like many user types), so
// that the test means something without Ceres.
//
// Reference: the analytic derivatives of lecture 2.7.2/2.7.3's operations, evaluated in long
// double —
//   d(pq) = ṗ q + p q̇                        d|q| = (q · q̇)/|q|
//   d(q/|q|) = q̇/|q| − q (q · q̇)/|q|³        d(q⁻¹) = −q⁻¹ q̇ q⁻¹
//   d(p/q) = ṗ q⁻¹ − p q⁻¹ q̇ q⁻¹              d(q⁻¹p) = q⁻¹ ṗ − q⁻¹ q̇ q⁻¹ p
// — and those formulas are themselves checked against Richardson-extrapolated central finite
// differences of the same operations in long double.
//
// Tolerances (k·ε of double, forward mode in double; u = ε/2, γₙ ≈ (n/2)ε; see test_algebra.cpp):
//   product: each derivative component is an 8-term sum ±(ṗ_a q_b + p_a q̇_b): γ₈ = 4ε relative to
//     S = |ṗ||q| + |p||q̇|.
//   norm: d|q|² = Σ2 q_i q̇_i is off by ≈ 2γ₄|q||q̇| = 4ε|q||q̇|; ·1/(2|q|) (1.5ε + 2u on |q̇|):
//     ≈ 4.5ε|q̇| → k = 5, relative to |q̇|.
//   normalized: q̇_i/|q| − q̂_i d|q|/|q| with d|q| off by 4.5ε|q̇|, q̂ by 2.5ε, the subtraction and the
//     final ·1/|q| (2ε on a value ≤ 2|q̇|/|q|): ≈ 12.5ε → k = 13, relative to |q̇|/|q|.
//   inverse: q̇*_i/|q|² − (q*_i/|q|²) d|q|²/|q|²: d|q|² off by 4ε|q||q̇|, q*_i/|q|² by 3ε, products,
//     subtraction, ·1/|q|²: ≈ 20ε → k = 20, relative to |q̇|/|q|².
//   p/q = (p q*)/|q|²: the product's 4εS on the derivative, then the division as for the inverse
//     with |p q*| ≤ |p||q|: ≈ 27ε → k = 27, relative to S/|q|²; the same for left_divide.
//   Values: exactly the double results, except where Jet divides by multiplying with a rounded
//     reciprocal (f·(1/g): one extra rounding, ≤ 1.5ε of the result).
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

// ---------------------------------------------------------------------------------------------
// A minimal dual number: x = a + d·δ with δ² = 0. Literal type, so the constexpr algebra is
// usable with it at compile time too.
namespace hamilton::test::ad {

template <class T>
struct Dual {
  T a;  // value
  T d;  // derivative

  constexpr Dual() : a(0), d(0) {}
  constexpr explicit Dual(T value, T derivative = T(0)) : a(value), d(derivative) {}

  constexpr Dual operator-() const { return Dual(-a, -d); }
  constexpr Dual& operator+=(const Dual& y) { return *this = *this + y; }
  constexpr Dual& operator-=(const Dual& y) { return *this = *this - y; }
  constexpr Dual& operator*=(const Dual& y) { return *this = *this * y; }
  constexpr Dual& operator/=(const Dual& y) { return *this = *this / y; }

  friend constexpr Dual operator+(const Dual& x, const Dual& y) { return Dual(x.a + y.a, x.d + y.d); }
  friend constexpr Dual operator-(const Dual& x, const Dual& y) { return Dual(x.a - y.a, x.d - y.d); }
  friend constexpr Dual operator*(const Dual& x, const Dual& y) { return Dual(x.a * y.a, x.a * y.d + x.d * y.a); }
  /// (x/y)' = (x' − (x/y) y')/y, the value being the IEEE quotient.
  friend constexpr Dual operator/(const Dual& x, const Dual& y) {
    const T q = x.a / y.a;
    return Dual(q, (x.d - q * y.d) / y.a);
  }
  friend constexpr bool operator==(const Dual& x, const Dual& y) { return x.a == y.a; }
  friend constexpr bool operator!=(const Dual& x, const Dual& y) { return x.a != y.a; }
  friend constexpr bool operator<(const Dual& x, const Dual& y) { return x.a < y.a; }
  friend constexpr bool operator<=(const Dual& x, const Dual& y) { return x.a <= y.a; }
  friend constexpr bool operator>(const Dual& x, const Dual& y) { return x.a > y.a; }
  friend constexpr bool operator>=(const Dual& x, const Dual& y) { return x.a >= y.a; }
};

template <class T>
std::ostream& operator<<(std::ostream& os, const Dual<T>& x) {
  return os << x.a << " + " << x.d << " d";
}
template <class T>
Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.a);
  return Dual<T>(s, x.d / (T(2) * s));
}
template <class T>
Dual<T> abs(const Dual<T>& x) {
  return x.a < T(0) ? -x : x;
}
template <class T>
bool isfinite(const Dual<T>& x) {
  using std::isfinite;
  return isfinite(x.a);
}
template <class T>
bool isnan(const Dual<T>& x) {
  using std::isnan;
  return isnan(x.a);
}
template <class T>
bool isinf(const Dual<T>& x) {
  using std::isinf;
  return isinf(x.a);
}

}  // namespace hamilton::test::ad

namespace Eigen {
template <class T>
struct NumTraits<hamilton::test::ad::Dual<T>> : GenericNumTraits<hamilton::test::ad::Dual<T>> {
  using D = hamilton::test::ad::Dual<T>;
  using Real = D;
  using NonInteger = D;
  using Literal = D;
  using Nested = D;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 4
  };
  static inline D epsilon() { return D(NumTraits<T>::epsilon()); }
  static inline D dummy_precision() { return D(NumTraits<T>::dummy_precision()); }
  static inline D highest() { return D(NumTraits<T>::highest()); }
  static inline D lowest() { return D(NumTraits<T>::lowest()); }
  static inline int digits10() { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen

// ---------------------------------------------------------------------------------------------
// Every member compiled with the autodiff scalars (explicit instantiation; member templates and
// free functions are exercised in InstantiatesTheWholeApi below). QuaternionMap<const S> is not
// instantiated: its copy assignment and the base's normalize()/operator*=(s)/operator/=(s) are
// ordinary members that cannot compile for read-only storage (they fail with a static_assert
// when used, as they should); the read-only members are called in the tests instead.
template class hamilton::Quaternion<hamilton::test::ad::Dual<double>>;
template class hamilton::QuaternionBase<hamilton::Quaternion<hamilton::test::ad::Dual<double>>>;
template class hamilton::QuaternionMap<hamilton::test::ad::Dual<double>>;
template class hamilton::QuaternionBase<hamilton::QuaternionMap<hamilton::test::ad::Dual<double>>>;
#if defined(HAMILTON_HAVE_CERES_JET)
template class hamilton::Quaternion<ceres::Jet<double, 4>>;
template class hamilton::QuaternionBase<hamilton::Quaternion<ceres::Jet<double, 4>>>;
template class hamilton::QuaternionMap<ceres::Jet<double, 4>>;
template class hamilton::QuaternionBase<hamilton::QuaternionMap<ceres::Jet<double, 4>>>;
#endif

namespace hamilton::test {
namespace {

using ad::Dual;
using D = Dual<double>;
using LQ = Quaternion<long double>;

// The constexpr algebra works with a literal autodiff scalar at compile time.
constexpr Quaternion<D> kP(D(1, 1), D(2), D(3), D(4));  // d/dt of (1 + t, 2, 3, 4)
constexpr Quaternion<D> kQ(D(-2), D(0.5), D(4), D(-1));
static_assert((kP * kQ).w() == D(-2 - 1 - 12 + 4));
static_assert((kP * kQ).w().d == -2.0 && (kP * kQ).x().d == 0.5 && (kP * kQ).y().d == 4.0 && (kP * kQ).z().d == -1.0,
              "d(pq)/dt = ṗ q with ṗ = 1");
static_assert(kP.squared_norm().d == 2.0, "d|p|²/dt = 2 p · ṗ = 2");
static_assert(kP.conjugate().x().a == -2.0);
constexpr bool close(double a, double b) { return a - b <= 4 * eps<double>() && b - a <= 4 * eps<double>(); }
static_assert(close(kP.inverse().w().d, (30.0 - 2.0) / 900.0), "d(w/|p|²)/dt = (|p|² − 2w²)/|p|⁴, to a few ulps");

// ---------------------------------------------------------------------------------------------
// The operations under test, generic in the scalar; each takes (p, q) and returns a quaternion
// (a scalar result goes into w).

template <class S>
Quaternion<S> as_quaternion(const Quaternion<S>& q) {
  return q;
}
template <class S>
Quaternion<S> as_quaternion(const S& s) {
  return Quaternion<S>(s, S(0), S(0), S(0));
}

struct Product {
  static constexpr const char* name = "p * q";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>& p, const Quaternion<S>& q) {
    return p * q;
  }
  static LQ derivative(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) { return dp * q + p * dq; }
  static long double scale(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) {
    return dp.norm() * q.norm() + p.norm() * dq.norm();
  }
  static constexpr double k = 4;  // γ₈
};
struct Norm {
  static constexpr const char* name = "|q|";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>&, const Quaternion<S>& q) {
    return as_quaternion(q.norm());
  }
  static LQ derivative(const LQ&, const LQ& q, const LQ&, const LQ& dq) { return LQ(q.dot(dq) / q.norm(), 0, 0, 0); }
  static long double scale(const LQ&, const LQ&, const LQ&, const LQ& dq) { return dq.norm(); }
  static constexpr double k = 5;
};
struct Normalized {
  static constexpr const char* name = "q / |q|";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>&, const Quaternion<S>& q) {
    return q.normalized();
  }
  static LQ derivative(const LQ&, const LQ& q, const LQ&, const LQ& dq) {
    const long double n = q.norm();
    return dq / n - q * (q.dot(dq) / (n * n * n));
  }
  static long double scale(const LQ&, const LQ& q, const LQ&, const LQ& dq) { return dq.norm() / q.norm(); }
  static constexpr double k = 13;
};
struct Inverse {
  static constexpr const char* name = "q^-1";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>&, const Quaternion<S>& q) {
    return q.inverse();
  }
  static LQ derivative(const LQ&, const LQ& q, const LQ&, const LQ& dq) { return -(q.inverse() * dq * q.inverse()); }
  static long double scale(const LQ&, const LQ& q, const LQ&, const LQ& dq) { return dq.norm() / q.squared_norm(); }
  static constexpr double k = 20;
};
struct Division {
  static constexpr const char* name = "p / q";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>& p, const Quaternion<S>& q) {
    return p / q;
  }
  static LQ derivative(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) {
    return dp * q.inverse() - p * q.inverse() * dq * q.inverse();
  }
  static long double scale(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) {
    return (dp.norm() * q.norm() + p.norm() * dq.norm()) / q.squared_norm();
  }
  static constexpr double k = 27;
};
struct LeftDivision {
  static constexpr const char* name = "left_divide(q, p)";
  template <class S>
  static Quaternion<S> f(const Quaternion<S>& p, const Quaternion<S>& q) {
    return left_divide(q, p);
  }
  static LQ derivative(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) {
    return q.inverse() * dp - q.inverse() * dq * q.inverse() * p;
  }
  static long double scale(const LQ& p, const LQ& q, const LQ& dp, const LQ& dq) {
    return Division::scale(p, q, dp, dq);
  }
  static constexpr double k = 27;
};

/// Largest coefficient difference between a double quaternion (4 components) and a long double one.
inline long double diff(const std::array<double, 4>& a, const LQ& b) {
  long double m = 0;
  for (int i = 0; i < 4; ++i)
    m = std::max(m, std::fabs(static_cast<long double>(a[static_cast<std::size_t>(i)]) - b.data()[i]));
  return m;
}

struct WorstSeen {
  double derivative = 0;
  double value = 0;
  void print(const char* scalar, const char* op, double k) const {
    std::printf("[  worst   ] %-10s %-20s derivative %7.3f eps (tol %.0f)   value %6.3f eps\n", scalar, op, derivative,
                k, value);
  }
};

template <class Op, class Rng>
void random_case(Rng& rng, Quaternion<double>& p, Quaternion<double>& q, Quaternion<double>& dp,
                 Quaternion<double>& dq) {
  p = random_quaternion<double>(rng);
  q = random_quaternion<double>(rng);
  dp = random_quaternion<double>(rng);
  dq = random_quaternion<double>(rng);
}

/// Derivative of Op by the Dual scalar along (dp, dq), against the long double formula.
template <class Op>
void check_dual() {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  WorstSeen worst;
  for (int n = 0; n < kRandomCases; ++n) {
    Quaternion<double> p, q, dp, dq;
    random_case<Op>(rng, p, q, dp, dq);
    const Quaternion<D> P(D(p.w(), dp.w()), D(p.x(), dp.x()), D(p.y(), dp.y()), D(p.z(), dp.z()));
    const Quaternion<D> Q(D(q.w(), dq.w()), D(q.x(), dq.x()), D(q.y(), dq.y()), D(q.z(), dq.z()));
    const Quaternion<D> r = Op::f(P, Q);
    const std::array<double, 4> value{r.w().a, r.x().a, r.y().a, r.z().a};
    const std::array<double, 4> derivative{r.w().d, r.x().d, r.y().d, r.z().d};
    // The value path is the double computation, operation for operation.
    const Quaternion<double> plain = Op::f(p, q);
    ASSERT_TRUE(value[0] == plain.w() && value[1] == plain.x() && value[2] == plain.y() && value[3] == plain.z())
        << Op::name << " " << p << " " << q;
    const LQ lp = p.cast<long double>(), lq = q.cast<long double>(), ldp = dp.cast<long double>(),
             ldq = dq.cast<long double>();
    const long double e = diff(derivative, Op::derivative(lp, lq, ldp, ldq)) /
                          (static_cast<long double>(eps<double>()) * Op::scale(lp, lq, ldp, ldq));
    worst.derivative = std::max(worst.derivative, static_cast<double>(e));
    ASSERT_LE(e, Op::k) << Op::name << " p = " << p << " q = " << q << " dp = " << dp << " dq = " << dq;
  }
  worst.print("Dual", Op::name, Op::k);
}

template <class T>
class DualDerivatives : public ::testing::Test {};
using Operations = ::testing::Types<Product, Norm, Normalized, Inverse, Division, LeftDivision>;
// The empty third argument selects gtest's default names and keeps clang -Wpedantic quiet in C++17.
TYPED_TEST_SUITE(DualDerivatives, Operations, );

TYPED_TEST(DualDerivatives, MatchAnalyticDerivatives) { check_dual<TypeParam>(); }

// The analytic formulas used as the reference, against central differences of the operations
// themselves in long double with one Richardson step, R = (4 D(h/2) − D(h))/3 with
// D(h) = (f(x + h ẋ) − f(x − h ẋ))/2h, error O(h⁴). With h = 2⁻¹² relative to the inputs the
// truncation error is ≈ (h/|q|)⁴ ≈ 2⁻⁴⁸ ≈ 3.6e-15 times a modest constant, and the rounding
// error ≈ 3 ε_ld/h ≈ 1.3e-15, both relative to the scale of the derivative: tol<double>(1024)
// (2.3e-13) leaves room for the constant; a wrong formula would be off by O(1).
template <class T>
class AnalyticDerivatives : public ::testing::Test {};
TYPED_TEST_SUITE(AnalyticDerivatives, Operations, );

TYPED_TEST(AnalyticDerivatives, MatchFiniteDifferences) {
  using Op = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const long double kTol = static_cast<long double>(tol<double>(1024));
  long double worst = 0;
  for (int n = 0; n < kRandomCases;) {
    Quaternion<double> p0, q0, dp0, dq0;
    random_case<Op>(rng, p0, q0, dp0, dq0);
    const LQ p = p0.cast<long double>(), q = q0.cast<long double>();
    // Keep the difference step well inside the region where q is far from zero (redraw).
    if (q.norm() < 0.25L || p.norm() < 0.25L) continue;
    ++n;
    const LQ dp = dp0.cast<long double>().normalized(), dq = dq0.cast<long double>().normalized();
    const long double h = std::ldexp(1.0L, -12) * std::min(p.norm(), q.norm());
    const auto central = [&](long double step) {
      return (Op::f(p + step * dp, q + step * dq) - Op::f(p - step * dp, q - step * dq)) / (2 * step);
    };
    const LQ fd = (4.0L * central(h / 2) - central(h)) / 3.0L;
    const LQ analytic = Op::derivative(p, q, dp, dq);
    const long double e = (fd - analytic).coeffs().cwiseAbs().maxCoeff() / Op::scale(p, q, dp, dq);
    worst = std::max(worst, e);
    ASSERT_LE(e, kTol) << Op::name << " p = " << p << " q = " << q;
  }
  std::printf("[  worst   ] %-20s analytic vs finite differences: %.3Le relative (tol %.3Le)\n", Op::name, worst, kTol);
}

// ---------------------------------------------------------------------------------------------
// Generic-scalar behaviour that does not depend on Ceres.

TEST(DualScalar, CheckedVariantsReportZeroAndNonFinite) {
  // Dual has no std::numeric_limits specialisation: the checks must still reject zero.
  const Quaternion<D> zero(D(0), D(0), D(0), D(0));
  EXPECT_EQ(checked_normalized(zero), std::nullopt);
  EXPECT_EQ(checked_inverse(zero), std::nullopt);
  const Quaternion<D> inf(D(std::numeric_limits<double>::infinity()), D(0), D(0), D(0));
  EXPECT_EQ(checked_inverse(inf), std::nullopt);
  EXPECT_FALSE(is_finite(inf));
  const Quaternion<D> q(D(1, 1), D(2), D(3), D(4));
  ASSERT_TRUE(checked_normalized(q).has_value());
  EXPECT_EQ(checked_normalized(q)->w().d, q.normalized().w().d);
  EXPECT_TRUE(is_finite(q));
  EXPECT_TRUE(is_unit(q.normalized()));
  EXPECT_FALSE(is_unit(q));
}

TEST(DualScalar, ViewsOverDualStorage) {
  D storage[6] = {D(9), D(1, 1), D(2), D(3), D(4), D(9)};
  QuaternionMap<D> m(storage + 1);
  const QuaternionMap<const D> c(storage + 1);
  const Quaternion<D> q(D(0.5), D(-0.5), D(0.5), D(0.5));
  m *= q;
  EXPECT_EQ(Quaternion<D>(c), Quaternion<D>(D(1, 1), D(2), D(3), D(4)) * q);
  EXPECT_EQ(storage[1].d, q.w().a);  // d(w·q_w − ...)/dt with ẇ = 1
  EXPECT_EQ(c.norm().a, m.norm().a);
  EXPECT_EQ(storage[0].a, 9.0);
  EXPECT_EQ(storage[5].a, 9.0);
}

// ---------------------------------------------------------------------------------------------
// ceres::Jet

#if defined(HAMILTON_HAVE_CERES_JET)

using J8 = ceres::Jet<double, 8>;

/// The full 4×8 Jacobian of Op with respect to (p, q) by Jet<double, 8>, column by column
/// against the analytic directional derivative along each coordinate axis.
template <class Op>
void check_jet() {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  WorstSeen worst;
  for (int n = 0; n < kRandomCases; ++n) {
    Quaternion<double> p, q, dp, dq;
    random_case<Op>(rng, p, q, dp, dq);
    const Quaternion<J8> P(J8(p.w(), 0), J8(p.x(), 1), J8(p.y(), 2), J8(p.z(), 3));
    const Quaternion<J8> Q(J8(q.w(), 4), J8(q.x(), 5), J8(q.y(), 6), J8(q.z(), 7));
    const Quaternion<J8> r = Op::f(P, Q);
    const Quaternion<double> plain = Op::f(p, q);
    const LQ lp = p.cast<long double>(), lq = q.cast<long double>(), lplain = plain.cast<long double>();
    // Values: the double computation, up to Jet's reciprocal-multiply division (1.5ε).
    const std::array<double, 4> value{r.w().a, r.x().a, r.y().a, r.z().a};
    const long double value_scale = std::max(lplain.coeffs().cwiseAbs().maxCoeff(), 1e-300L);
    const double value_err =
        static_cast<double>(diff(value, lplain) / (static_cast<long double>(eps<double>()) * value_scale));
    worst.value = std::max(worst.value, value_err);
    ASSERT_LE(value_err, 1.5 + 0.01) << Op::name << " " << p << " " << q;
    for (int c = 0; c < 8; ++c) {
      LQ dp0 = LQ::zero(), dq0 = LQ::zero();
      (c < 4 ? dp0 : dq0).data()[c % 4] = 1;
      const std::array<double, 4> column{r.w().v[c], r.x().v[c], r.y().v[c], r.z().v[c]};
      // Along an input the operation does not depend on (p for |q|, q/|q|, q⁻¹) the scale is
      // zero and the column must be exactly zero.
      const long double scale = Op::scale(lp, lq, dp0, dq0);
      const long double d = diff(column, Op::derivative(lp, lq, dp0, dq0));
      const long double e = scale > 0 ? d / (static_cast<long double>(eps<double>()) * scale)
                                      : (d == 0 ? 0.0L : std::numeric_limits<long double>::infinity());
      worst.derivative = std::max(worst.derivative, static_cast<double>(e));
      ASSERT_LE(e, Op::k) << Op::name << " column " << c << " p = " << p << " q = " << q;
    }
  }
  worst.print("Jet<d,8>", Op::name, Op::k);
}

template <class T>
class JetDerivatives : public ::testing::Test {};
TYPED_TEST_SUITE(JetDerivatives, Operations, );

TYPED_TEST(JetDerivatives, JacobianMatchesAnalyticDerivatives) { check_jet<TypeParam>(); }

TEST(Jet, InstantiatesTheWholeApi) {
  using J = ceres::Jet<double, 4>;
  using Q = Quaternion<J>;
  using V3 = Eigen::Matrix<J, 3, 1>;
  // Member templates and free functions (explicit instantiation covers the ordinary members).
  const Q p(J(1.0, 0), J(2.0, 1), J(3.0, 2), J(4.0, 3));
  const Q q(J(0.5), J(-0.5), J(0.5), J(0.5));
  const Q s(J(2.0), V3(J(1.0), J(0.0), J(0.0)));
  const Q v = Q::pure(V3::UnitZ());
  EXPECT_EQ(s, Q(J(2.0), J(1.0), J(0.0), J(0.0)));
  EXPECT_EQ(v, Q::k());
  EXPECT_EQ(p.dot(q), p.w() * q.w() + p.x() * q.x() + p.y() * q.y() + p.z() * q.z());
  EXPECT_TRUE(p.is_approx(p));
  EXPECT_FALSE(p.is_approx(q, J(1e-3)));
  EXPECT_EQ((p + q) - q, p);
  EXPECT_EQ(-(-p), p);
  EXPECT_EQ(p * J(2.0), J(2.0) * p);
  EXPECT_EQ(p / J(2.0), p * J(0.5));
  EXPECT_TRUE((p / q).is_approx(p * q.inverse()));
  EXPECT_TRUE(left_divide(q, p).is_approx(q.inverse() * p));
  EXPECT_TRUE(p != q);
  Q r = p;
  r += q;
  r -= q;
  r *= q;
  r *= J(2.0);
  r /= J(2.0);
  EXPECT_TRUE(r.is_approx(p * q));
  EXPECT_TRUE(is_finite(p));
  EXPECT_TRUE(is_unit(q));
  EXPECT_TRUE(is_unit(p.normalized()));
  ASSERT_TRUE(checked_normalized(p).has_value());
  ASSERT_TRUE(checked_inverse(p).has_value());
  EXPECT_EQ(checked_normalized(Q::zero()), std::nullopt);
  EXPECT_EQ(checked_inverse(Q::zero()), std::nullopt);
  EXPECT_EQ(p.cast<J>(), p);
  // Views over Jet storage (a Ceres parameter block of Jets), mutable and const.
  J block[4] = {p.w(), p.x(), p.y(), p.z()};
  QuaternionMap<J> m(block);
  const QuaternionMap<const J> c(block);
  m *= q;
  EXPECT_EQ(Q(c), p * q);
  EXPECT_EQ(c.conjugate(), (p * q).conjugate());
  EXPECT_EQ(c.inverse(), (p * q).inverse());
  EXPECT_EQ(c.normalized(), (p * q).normalized());
  EXPECT_EQ(c.squared_norm(), (p * q).squared_norm());
  EXPECT_EQ(c.vec(), (p * q).vec());
  EXPECT_EQ(c.coeffs(), (p * q).coeffs());
  EXPECT_EQ(c * q, p * q * q);
  EXPECT_TRUE(c.is_approx(m));
  EXPECT_TRUE(checked_normalized(c).has_value());
  // rotate() through a view (rotation.hpp): R(q) v for a unit q.
  const Eigen::Matrix<J, 3, 1> rotated = rotate(q, V3(J(1.0), J(0.0), J(0.0)));
  EXPECT_TRUE(is_finite(Q::pure(rotated)));
}

TEST(Jet, DerivativeOfNormalizeAtIdentityIsTheTangentProjection) {
  // d(q/|q|) at q = 1 is the projection of q̇ onto the tangent space {0} × ℝ³: the w-row is zero.
  using J = ceres::Jet<double, 4>;
  const Quaternion<J> q(J(1.0, 0), J(0.0, 1), J(0.0, 2), J(0.0, 3));
  const Quaternion<J> n = q.normalized();
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(n.w().v[c], 0.0);
    EXPECT_EQ(n.x().v[c], c == 1 ? 1.0 : 0.0);
    EXPECT_EQ(n.y().v[c], c == 2 ? 1.0 : 0.0);
    EXPECT_EQ(n.z().v[c], c == 3 ? 1.0 : 0.0);
  }
}

#endif  // HAMILTON_HAVE_CERES_JET

}  // namespace
}  // namespace hamilton::test
