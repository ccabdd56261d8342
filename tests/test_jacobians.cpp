// Jacobians of the rotation operations (include/hamilton/jacobians.hpp).
//
// Every Jacobian is an Op below: the function it differentiates, written with the library's own
// operations and the perturbation of the convention (q ⊕ d for a quaternion argument, ⊖ on a
// quaternion result, + on vectors), and the analytic Jacobian. Each is checked
//   * against 6th-order central differences of that function evaluated in long double on the
//     T-rounded inputs (T = float, double; for long double the differences are the limit, about
//     1e-16), and
//   * against ceres::Jet<double, 4> forward-mode derivatives of the same function (double),
// on three input sets: uniform (random q, p, v; |q ⊖ p| and |δ| uniform below π − 0.02),
// tiny (q ⊖ p, δ and the angle of q below 1e-8) and near π (q ⊖ p, δ and the angle of q at
// π − 1e-6…3e-2; the central differences of ⊖ and Log use only those at least 1e-2 from π,
// where their steps do not cross the cut; Jet takes all). Errors are max |J − J_ref| over the entries, divided by ε ·
// max(1, max |J_ref|). The 4×3 / 3×4 coefficient Jacobians are checked the same way, plus their pseudo-inverse
// relation. Worst errors are printed as "[ max err ]" lines (units of the tested type's ε).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "error_in_eps.hpp"
#include "finite_differences.hpp"
#include "hamilton/jacobians.hpp"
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
using LD = long double;
template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

/// The inputs of one case: unit q and p with q ⊖ p = tau, a vector v, a rotation vector delta.
template <class S>
struct Case {
  Quaternion<S> q, p;
  V3<S> v, delta, tau;

  template <class U>
  Case<U> cast() const {
    return {q.template cast<U>(), p.template cast<U>(), v.template cast<U>(), delta.template cast<U>(),
            tau.template cast<U>()};
  }
};

enum class Set { uniform, tiny, near_pi };
const char* set_name(Set s) { return s == Set::uniform ? "uniform" : s == Set::tiny ? "tiny" : "near_pi"; }

/// A case built in long double and rounded to T (p from the rounded q, so that q ⊖ p is tau to
/// rounding; the references are evaluated on the rounded values anyway).
template <class T, class Rng>
Case<T> make_case(Rng& rng, Set set) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto angle = [&]() -> LD {
    switch (set) {
      case Set::uniform:
        return static_cast<LD>(u(rng)) * (kPiLD - 0.02L);
      case Set::tiny:
        return std::pow(10.0L, static_cast<LD>(-16.0 + 8.0 * u(rng)));
      default:
        return kPiLD - std::pow(10.0L, static_cast<LD>(-6.0 + 4.5 * u(rng)));
    }
  };
  Case<LD> c;
  // q: uniform rotation, or one of the set's angle (to_rotation_vector's Jacobian depends on it).
  c.q = set == Set::uniform ? test::random_unit_quaternion<LD>(rng)
                            : from_rotation_vector(V3<LD>(test::random_unit_vector<LD>(rng) * angle()));
  if (u(rng) < 0.5) c.q = -c.q;  // both signs
  c.tau = test::random_unit_vector<LD>(rng) * angle();
  c.delta = test::random_unit_vector<LD>(rng) * angle();
  c.v = test::random_vector<LD>(rng, 2.0);
  Case<T> t = c.template cast<T>();
  t.p = right_plus(c.q.template cast<T>().template cast<LD>(), V3<LD>(-c.tau)).normalized().template cast<T>();
  return t;
}

// --- The operations --------------------------------------------------------------------------
// f(c, d): the perturbed function; analytic(c): its Jacobian at d = 0. fd_safe(c): whether the
// central differences (steps up to 3h = 6e-3) stay on one side of Log's cut at π.

template <class S>
bool angle_below(const Quaternion<S>& q, LD limit) {
  return static_cast<LD>(to_rotation_vector(q).norm()) < limit;
}

struct RotateRotation {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "rotate / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return rotate(right_plus(c.q, d), c.v);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return rotate_jacobian_rotation(c.q, c.v);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RotateVector {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "rotate / v";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return rotate(c.q, Vec<S, 3>(c.v + d));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return rotate_jacobian_vector(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RotateInverseRotation {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "rotate_inverse / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return rotate_inverse(right_plus(c.q, d), c.v);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return rotate_inverse_jacobian_rotation(c.q, c.v);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RotateInverseVector {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "rotate_inverse / v";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return rotate_inverse(c.q, Vec<S, 3>(c.v + d));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return rotate_inverse_jacobian_vector(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct ComposeLhs {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "p * q / p";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(c.p, d) * c.q, c.p * c.q);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return compose_jacobian_lhs(c.p, c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct ComposeRhs {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "p * q / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(c.p * right_plus(c.q, d), c.p * c.q);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return compose_jacobian_rhs(c.p, c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct Conjugate {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "conjugate / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(c.q, d).conjugate(), c.q.conjugate());
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return conjugate_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct Inverse {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "inverse / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(c.q, d).inverse(), c.q.inverse());
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return inverse_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RightPlusRotation {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "right_plus / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(right_plus(c.q, d), c.delta), right_plus(c.q, c.delta));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_plus_jacobian_rotation(c.q, c.delta);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RightPlusDelta {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "right_plus / delta";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(c.q, Vec<S, 3>(c.delta + d)), right_plus(c.q, c.delta));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_plus_jacobian_delta(c.q, c.delta);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RightMinusLhs {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "right_minus / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(right_plus(c.q, d), c.p);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_minus_jacobian_lhs(c.q, c.p);
  }
  template <class T>
  static bool fd_safe(const Case<T>& c) {
    return angle_below(c.p.conjugate() * c.q, kPiLD - 0.01L);
  }
};
struct RightMinusRhs {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "right_minus / p";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(c.q, right_plus(c.p, d));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_minus_jacobian_rhs(c.q, c.p);
  }
  template <class T>
  static bool fd_safe(const Case<T>& c) {
    return angle_below(c.p.conjugate() * c.q, kPiLD - 0.01L);
  }
};
struct ToRotationVector {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "to_rotation_vector / q";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return to_rotation_vector(right_plus(c.q, d));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return to_rotation_vector_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>& c) {
    return angle_below(c.q, kPiLD - 0.01L);
  }
};
struct FromRotationVector {
  static constexpr int rows = 3, cols = 3;
  static constexpr const char* name = "from_rotation_vector / phi";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_minus(from_rotation_vector(Vec<S, 3>(c.delta + d)), from_rotation_vector(c.delta));
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return from_rotation_vector_jacobian(c.delta);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RightPlusCoeffs {
  static constexpr int rows = 4, cols = 3;
  static constexpr const char* name = "coeffs(q + d) / d (right, 4x3)";
  template <class S>
  static Vec<S, 4> f(const Case<S>& c, const Vec<S, 3>& d) {
    return right_plus(c.q, d).coeffs();
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_plus_coeffs_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct LeftPlusCoeffs {
  static constexpr int rows = 4, cols = 3;
  static constexpr const char* name = "coeffs(d + q) / d (left, 4x3)";
  template <class S>
  static Vec<S, 4> f(const Case<S>& c, const Vec<S, 3>& d) {
    return left_plus(c.q, d).coeffs();
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return left_plus_coeffs_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct RightMinusCoeffs {
  static constexpr int rows = 3, cols = 4;
  static constexpr const char* name = "(p - q) / coeffs(p) at p = q (right, 3x4)";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 4>& d) {
    return right_minus(Quaternion<S>(c.q.w() + d(0), c.q.x() + d(1), c.q.y() + d(2), c.q.z() + d(3)), c.q);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return right_minus_coeffs_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};
struct LeftMinusCoeffs {
  static constexpr int rows = 3, cols = 4;
  static constexpr const char* name = "(p - q) / coeffs(p) at p = q (left, 3x4)";
  template <class S>
  static Vec<S, 3> f(const Case<S>& c, const Vec<S, 4>& d) {
    return left_minus(Quaternion<S>(c.q.w() + d(0), c.q.x() + d(1), c.q.y() + d(2), c.q.z() + d(3)), c.q);
  }
  template <class T>
  static auto analytic(const Case<T>& c) {
    return left_minus_coeffs_jacobian(c.q);
  }
  template <class T>
  static bool fd_safe(const Case<T>&) {
    return true;
  }
};

// --- References -----------------------------------------------------------------------------------

/// ∂f/∂d at d = 0 by test::central_difference (6th order, long double, step 2e-3).
template <class Op>
Eigen::Matrix<LD, Op::rows, Op::cols> central_difference(const Case<LD>& c) {
  return test::central_difference<Op::rows, Op::cols>([&](const Vec<LD, Op::cols>& d) { return Op::f(c, d); });
}

template <class A, class B>
LD scaled_error(const Eigen::MatrixBase<A>& analytic, const Eigen::MatrixBase<B>& reference, LD e) {
  const auto ref = reference.template cast<LD>().eval();
  const LD scale = std::max(1.0L, ref.cwiseAbs().maxCoeff());
  return (analytic.template cast<LD>() - ref).cwiseAbs().maxCoeff() / (scale * e);
}

template <class T, class Op>
void check_central_differences(LD bound) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const int n = std::is_same_v<T, long double> ? 500 : 1500;
  for (Set set : {Set::uniform, Set::tiny, Set::near_pi}) {
    MaxError err{std::string(Op::name) + " vs central diff., " + set_name(set) + " " + scalar_name<T>()};
    for (int i = 0; i < n; ++i) {
      const Case<T> c = make_case<T>(rng, set);
      if (!Op::fd_safe(c)) continue;
      err.add(scaled_error(Op::analytic(c), central_difference<Op>(c.template cast<LD>()), ld_eps<T>()));
    }
    err.print();
    EXPECT_LE(err.value, bound) << Op::name << ", " << set_name(set);
  }
}

#if HAMILTON_HAVE_CERES_JET
using J4 = ceres::Jet<double, 4>;

template <class Op>
Eigen::Matrix<double, Op::rows, Op::cols> jet_jacobian(const Case<double>& c) {
  const Case<J4> cj = c.template cast<J4>();
  Vec<J4, Op::cols> d;
  for (int k = 0; k < Op::cols; ++k) d(k) = J4(0.0, k);
  const Vec<J4, Op::rows> y = Op::f(cj, d);
  Eigen::Matrix<double, Op::rows, Op::cols> j;
  for (int r = 0; r < Op::rows; ++r) j.row(r) = y(r).v.template head<Op::cols>().transpose();
  return j;
}

template <class Op>
void check_jet(LD bound) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (Set set : {Set::uniform, Set::tiny, Set::near_pi}) {
    MaxError err{std::string(Op::name) + " vs Jet, " + set_name(set) + " double"};
    for (int i = 0; i < 2000; ++i) {
      const Case<double> c = make_case<double>(rng, set);
      err.add(scaled_error(Op::analytic(c), jet_jacobian<Op>(c), ld_eps<double>()));
    }
    err.print();
    EXPECT_LE(err.value, bound) << Op::name << ", " << set_name(set);
  }
}
#endif

template <class Op>
class Jacobians : public ::testing::Test {};
using Ops = ::testing::Types<RotateRotation, RotateVector, RotateInverseRotation, RotateInverseVector, ComposeLhs,
                             ComposeRhs, Conjugate, Inverse, RightPlusRotation, RightPlusDelta, RightMinusLhs,
                             RightMinusRhs, ToRotationVector, FromRotationVector, RightPlusCoeffs, LeftPlusCoeffs,
                             RightMinusCoeffs, LeftMinusCoeffs>;
struct OpNames {
  template <class Op>
  static std::string GetName(int) {
    std::string s = Op::name;
    std::replace_if(
        s.begin(), s.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
    return s;
  }
};
TYPED_TEST_SUITE(Jacobians, Ops, OpNames);

// float: the analytic Jacobian's own rounding (a rotation matrix, a product with [v]×, J_r's few ε)
// measured ≤ 6; bound 16. double: the same plus the differences' own ≈ 1e-16 (≈ 0.5 ε): bound 16.
// long double: the differences are the limit (≈ 1e-16 ≈ 1000 ε_ld, up to 4e-16 for the 3×4
// Jacobians whose entries are 2|q⃗| in size): bound 8192 ε_ld.
TYPED_TEST(Jacobians, FloatAgainstCentralDifferences) { check_central_differences<float, TypeParam>(16); }
TYPED_TEST(Jacobians, DoubleAgainstCentralDifferences) { check_central_differences<double, TypeParam>(16); }
TYPED_TEST(Jacobians, LongDoubleAgainstCentralDifferences) { check_central_differences<long double, TypeParam>(8192); }
#if HAMILTON_HAVE_CERES_JET
// Jet differentiates the same chain of library operations exactly, so the difference is the
// rounding of both sides: measured ≤ 6; bound 16.
TYPED_TEST(Jacobians, DoubleAgainstJet) { check_jet<TypeParam>(16); }
#endif

// --- Structure -----------------------------------------------------------------------------------

template <class T>
class CoeffsJacobians : public ::testing::Test {};
TYPED_TEST_SUITE(CoeffsJacobians, test::ScalarTypes, test::ScalarNames);

TYPED_TEST(CoeffsJacobians, MinusIsThePseudoInverseOfPlus) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxError right{std::string("right minus * plus - I ") + scalar_name<T>()};
  MaxError left{std::string("left minus * plus - I ") + scalar_name<T>()};
  MaxError projector{std::string("right plus * minus - (I - q q^T/|q|^2) ") + scalar_name<T>()};
  for (int i = 0; i < 20000; ++i) {
    // Any non-zero scale: the pseudo-inverse holds for every q (the 2/|q|² factor).
    const Quaternion<T> q = test::random_quaternion<T>(rng);
    const Eigen::Matrix<T, 3, 3> mp = right_minus_coeffs_jacobian(q) * right_plus_coeffs_jacobian(q);
    const Eigen::Matrix<T, 3, 3> lp = left_minus_coeffs_jacobian(q) * left_plus_coeffs_jacobian(q);
    right.add((mp - Eigen::Matrix<T, 3, 3>::Identity()).template cast<LD>().cwiseAbs().maxCoeff() / ld_eps<T>());
    left.add((lp - Eigen::Matrix<T, 3, 3>::Identity()).template cast<LD>().cwiseAbs().maxCoeff() / ld_eps<T>());
    const Eigen::Matrix<T, 4, 4> pm = right_plus_coeffs_jacobian(q) * right_minus_coeffs_jacobian(q);
    const Eigen::Matrix<T, 4, 1> c = q.coeffs();
    const Eigen::Matrix<T, 4, 4> proj = Eigen::Matrix<T, 4, 4>::Identity() - c * c.transpose() / q.squared_norm();
    projector.add((pm - proj).template cast<LD>().cwiseAbs().maxCoeff() / ld_eps<T>());
  }
  right.print();
  left.print();
  projector.print();
  // Each entry sums 4 products of halved and scaled coefficients (exact halving, one rounding
  // for 2/|q|², |q|² itself ≤ 2ε): measured ≤ 3; bound 8.
  EXPECT_LE(right.value, 8.0L);
  EXPECT_LE(left.value, 8.0L);
  EXPECT_LE(projector.value, 8.0L);
}

TYPED_TEST(CoeffsJacobians, BadInput) {
  using T = TypeParam;
  // Zero q: the lift is zero, its pseudo-inverse non-finite (division by |q|² = 0).
  EXPECT_TRUE(right_plus_coeffs_jacobian(Quaternion<T>::zero()).isZero());
  EXPECT_FALSE(right_minus_coeffs_jacobian(Quaternion<T>::zero()).allFinite());
  // NaN propagates into the matrices.
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Quaternion<T> q(nan, T(0), T(0), T(0));
  EXPECT_TRUE(right_plus_coeffs_jacobian(q).array().isNaN().any());
  EXPECT_TRUE(rotate_jacobian_rotation(q, V3<T>(T(1), T(2), T(3))).array().isNaN().any());
  EXPECT_TRUE(right_minus_jacobian_lhs(q, Quaternion<T>()).array().isNaN().any());
}

}  // namespace
}  // namespace hamilton
