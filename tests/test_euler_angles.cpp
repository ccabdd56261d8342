// Euler and Tait–Bryan angles: all 12 sequences × {intrinsic, extrinsic}, typed over float,
// double and long double. References: Eigen::AngleAxis compositions of the documented
// semantics (in long double), Eigen's Matrix::eulerAngles (compared as rotations: its ranges
// differ), the moving-axes construction written out with rotate(), and ROS tf2's setRPY /
// getEulerYPR formulas. Errors are measured in units of ε of the scalar under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <Eigen/Geometry>

#include "hamilton/euler_angles.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/quaternion_map.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET) && HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

using test::eps;
using test::make_rng;
using test::random_unit_quaternion;
using test::seed_trace;
using test::scalar_name;
using test::tol;

using LD = long double;
using Vec3L = Eigen::Matrix<LD, 3, 1>;

constexpr LD kPiL = 3.14159265358979323846264338327950288L;

constexpr std::array<EulerSequence, 12> kSequences = {EulerSequence::XYZ, EulerSequence::XZY, EulerSequence::YXZ,
                                                      EulerSequence::YZX, EulerSequence::ZXY, EulerSequence::ZYX,
                                                      EulerSequence::XYX, EulerSequence::XZX, EulerSequence::YXY,
                                                      EulerSequence::YZY, EulerSequence::ZXZ, EulerSequence::ZYZ};
constexpr std::array<EulerFrame, 2> kFrames = {EulerFrame::intrinsic, EulerFrame::extrinsic};

/// Random rotations per sequence × frame: 1e4 each, 2.4e5 per property and scalar type.
constexpr int kCasesPerCombo = test::kRandomCases / 10;

std::string combo_name(EulerSequence s, EulerFrame f) {
  return std::string(euler_sequence_name(s)) + " " + euler_frame_name(f);
}

/// The reversed sequence: extrinsic "ABC" is intrinsic "CBA".
EulerSequence reversed_sequence(EulerSequence s) {
  const auto a = euler_sequence_axes(s);
  for (EulerSequence r : kSequences) {
    const auto b = euler_sequence_axes(r);
    if (b[0] == a[2] && b[1] == a[1] && b[2] == a[0]) return r;
  }
  ADD_FAILURE() << "no reversed sequence";
  return s;
}

/// The documented semantics, composed from Eigen::AngleAxis: intrinsic "ABC" (a, b, c) is
/// R_A(a) R_B(b) R_C(c), extrinsic "ABC" is R_C(c) R_B(b) R_A(a).
template <class S>
Eigen::Quaternion<S> angle_axis_composition(EulerSequence s, EulerFrame f, const Eigen::Matrix<S, 3, 1>& a) {
  using V = Eigen::Matrix<S, 3, 1>;
  const auto ax = euler_sequence_axes(s);
  const Eigen::AngleAxis<S> r0(a[0], V::Unit(ax[0])), r1(a[1], V::Unit(ax[1])), r2(a[2], V::Unit(ax[2]));
  return f == EulerFrame::intrinsic ? Eigen::Quaternion<S>(r0 * r1 * r2) : Eigen::Quaternion<S>(r2 * r1 * r0);
}

/// Distance between two quaternions up to the double cover, max-norm, in long double.
template <class A, class B>
LD sign_free_diff(const QuaternionBase<A>& p, const QuaternionBase<B>& q) {
  const Quaternion<LD> pl = Quaternion<typename A::Scalar>(p).template cast<LD>();
  const Quaternion<LD> ql = Quaternion<typename B::Scalar>(q).template cast<LD>();
  return std::min(test::max_abs_diff(pl, ql), test::max_abs_diff(pl, -ql));
}

template <class T>
Vec3L to_ld(const Vector3<T>& v) {
  return v.template cast<LD>();
}

/// The rounding of a reference computed in long double, k · ε of long double. Negligible for
/// float and double (≈ 1/2048 of double's ε per unit); for T = long double the reference has
/// T's own precision, so every tolerance adds the reference's rounding this way.
LD ref_tol(double k) { return static_cast<LD>(k) * eps<LD>(); }

/// tol<T>(k) as a long double, for comparisons with the long double error measures.
template <class T>
LD ltol(double k) {
  return static_cast<LD>(tol<T>(k));
}

// Error budgets in ε of the scalar under test, from operation counts (the maxima measured over
// seven seeds with g++ and clang++ are quoted where each is used).
//
// to_euler_angles, as a change of the rotation it describes: each outer angle is a sum of two
// atan2 results (≤ 1 ulp each, i.e. ≤ 2ε for results up to π, plus ½ε of input rounding) rounded
// once more (≤ ε), so ≤ 6ε, the middle angle ≤ 2ε; q depends on each angle with slope ½:
// ½ (6 + 2 + 6) = 7.
constexpr double kDecompose = 7;
// from_euler_angles: sin and cos (≤ 1 ulp of values ≤ 1), two products (2 roundings) and one
// sum per component: ≤ 4ε per component.
constexpr double kCompose = 4;
// Snapping to the singular middle angle at gimbal lock moves q by ≤ sin(β'/2) ≤ ε.
constexpr double kSnap = 1;

/// T's rounded π, the bound of the documented ranges.
template <class T>
T pi_of() {
  return static_cast<T>(kPiL);
}

template <class T>
bool in_documented_range(const Vector3<T>& a, EulerSequence s) {
  const T pi = pi_of<T>();
  const bool outer = a[0] > -pi && a[0] <= pi && a[2] > -pi && a[2] <= pi;
  const bool middle = is_proper_euler(s) ? (a[1] >= T(0) && a[1] <= pi) : (a[1] >= -pi / T(2) && a[1] <= pi / T(2));
  return outer && middle;
}

/// Worst case of a property over a loop, reported once with its input.
struct Worst {
  LD value = 0;
  std::string where;
  /// describe() is called only when v is the new worst, keeping the loops cheap.
  template <class Describe>
  void update(LD v, Describe&& describe) {
    if (!(v <= value)) {  // NaN counts as worse than anything
      value = v;
      where = describe();
    }
  }
};

template <class T>
std::string describe(const Quaternion<T>& q, const Vector3<T>& a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "q = (%.21Lg, %.21Lg, %.21Lg, %.21Lg), angles = (%.21Lg, %.21Lg, %.21Lg)",
                static_cast<LD>(q.w()), static_cast<LD>(q.x()), static_cast<LD>(q.y()), static_cast<LD>(q.z()),
                static_cast<LD>(a[0]), static_cast<LD>(a[1]), static_cast<LD>(a[2]));
  return buf;
}


template <class T>
void report(const char* what, LD worst) {
  std::printf("[ measured ] %-11s %-44s max %.2Lf eps\n", scalar_name<T>(), what, worst / static_cast<LD>(eps<T>()));
}

template <class T>
class EulerAngles : public ::testing::Test {};
TYPED_TEST_SUITE(EulerAngles, test::ScalarTypes, test::ScalarNames);

// --- The sequence table --------------------------------------------------------------------

static_assert(euler_sequence_axes(EulerSequence::ZYX)[0] == 2 && euler_sequence_axes(EulerSequence::ZYX)[2] == 0);
static_assert(is_proper_euler(EulerSequence::ZXZ) && !is_proper_euler(EulerSequence::XYZ));
static_assert(detail::euler_plan(EulerSequence::XYZ, EulerFrame::extrinsic).i == 2, "extrinsic XYZ = intrinsic ZYX");

TEST(EulerSequenceTable, AxesMatchTheNamesAndThereAreTwelveDistinctSequences) {
  int proper = 0;
  for (std::size_t n = 0; n < kSequences.size(); ++n) {
    const EulerSequence s = kSequences[n];
    const auto ax = euler_sequence_axes(s);
    const std::string name = euler_sequence_name(s);
    ASSERT_EQ(name.size(), 3u);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(name[static_cast<std::size_t>(k)], "XYZ"[ax[static_cast<std::size_t>(k)]]) << name;
    EXPECT_NE(ax[0], ax[1]) << name;
    EXPECT_NE(ax[1], ax[2]) << name;
    EXPECT_EQ(static_cast<std::size_t>(s), n) << "kSequences lists the enumerators in order";
    proper += is_proper_euler(s) ? 1 : 0;
  }
  EXPECT_EQ(proper, 6);
  EXPECT_STREQ(euler_frame_name(EulerFrame::intrinsic), "intrinsic");
  EXPECT_STREQ(euler_frame_name(EulerFrame::extrinsic), "extrinsic");
}

// --- Round trip q -> angles -> q, for uniform random rotations -------------------------------

TYPED_TEST(EulerAngles, RoundTripAllSequencesUniformRotations) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  Worst worst_roundtrip, worst_decompose;
  int out_of_range = 0;
  std::string first_out_of_range;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < kCasesPerCombo; ++n) {
        const Quaternion<T> q = random_unit_quaternion<T>(rng);
        const Vector3<T> a = to_euler_angles(q, s, f);
        if (!in_documented_range(a, s) && out_of_range++ == 0)
          first_out_of_range = combo_name(s, f) + ": " + describe(q, a);
        // The whole round trip in T.
        worst_roundtrip.update(sign_free_diff(from_euler_angles(s, f, a), q),
                               [&] { return combo_name(s, f) + ": " + describe(q, a); });
        // to_euler_angles alone: its angles, rebuilt exactly (long double), against q.
        worst_decompose.update(sign_free_diff(from_euler_angles(s, f, to_ld(a)), q),
                               [&] { return combo_name(s, f) + ": " + describe(q, a); });
      }
    }
  }
  EXPECT_EQ(out_of_range, 0) << first_out_of_range;
  // to_euler_angles alone, rebuilt in long double (reference: ≤ kCompose of long double):
  // measured ≤ 3.3 ε.
  EXPECT_LE(worst_decompose.value, ltol<T>(kDecompose) + ref_tol(kCompose)) << worst_decompose.where;
  // Both conversions in T: measured ≤ 3.5 ε.
  EXPECT_LE(worst_roundtrip.value, ltol<T>(kDecompose + kCompose)) << worst_roundtrip.where;
  report<T>("round trip q -> angles -> q (in T)", worst_roundtrip.value);
  report<T>("to_euler_angles alone (rebuilt in long double)", worst_decompose.value);
}

// --- from_euler_angles against Eigen::AngleAxis compositions --------------------------------

TYPED_TEST(EulerAngles, FromEulerAnglesMatchesAngleAxisComposition) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> wide(-2.0 * 3.141592653589793, 2.0 * 3.141592653589793);
  Worst worst_ld, worst_eigen_t, worst_norm;
  int wrong_sign = 0;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < kCasesPerCombo; ++n) {
        // Inputs are unrestricted: draw from (−2π, 2π), twice the documented ranges.
        const Vector3<T> a = Eigen::Vector3d(wide(rng), wide(rng), wide(rng)).cast<T>();
        const Quaternion<T> q = from_euler_angles(s, f, a);
        const auto where = [&] { return combo_name(s, f) + ": " + describe(q, a); };
        worst_ld.update(sign_free_diff(q, from_eigen(angle_axis_composition<LD>(s, f, to_ld(a)))), where);
        worst_eigen_t.update(sign_free_diff(q, from_eigen(angle_axis_composition<T>(s, f, a))), where);
        worst_norm.update(std::abs(static_cast<LD>(q.template cast<LD>().norm()) - 1.0L), where);
        if (q.w() < T(0)) ++wrong_sign;
      }
    }
  }
  // Reference: 3 sincos and two quaternion products in long double (≤ 2 kCompose): measured ≤ 1.5 ε.
  EXPECT_LE(worst_ld.value, ltol<T>(kCompose) + ref_tol(2 * kCompose)) << worst_ld.where;
  // Against Eigen in T: ours plus Eigen's own (3 sincos, two products: ≤ 2 kCompose): measured ≤ 1.5 ε.
  EXPECT_LE(worst_eigen_t.value, ltol<T>(3 * kCompose)) << worst_eigen_t.where;
  // |q| − 1 ≤ the sum of the four component errors weighted by |q_i| ≤ 2 kCompose: measured in the report.
  EXPECT_LE(worst_norm.value, ltol<T>(2 * kCompose) + ref_tol(1)) << worst_norm.where;
  EXPECT_EQ(wrong_sign, 0) << "from_euler_angles must return the canonical sign w >= 0";
  report<T>("from_euler_angles vs AngleAxis (long double)", worst_ld.value);
  report<T>("from_euler_angles vs AngleAxis (in T)", worst_eigen_t.value);
  report<T>("| |from_euler_angles| - 1 |", worst_norm.value);
}

// --- The semantics written out: fixed axes, moving axes -------------------------------------

TYPED_TEST(EulerAngles, IntrinsicMeansMovingAxesExtrinsicMeansFixedAxes) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> u(-kPiL, kPiL);
  Worst worst_fixed, worst_moving;
  for (EulerSequence s : kSequences) {
    const auto ax = euler_sequence_axes(s);
    for (int n = 0; n < kCasesPerCombo; ++n) {
      const Vec3L a(u(rng), u(rng), u(rng));
      const Vec3L v = test::random_vector<LD>(rng);
      const Vec3L e0 = Vec3L::Unit(ax[0]), e1 = Vec3L::Unit(ax[1]), e2 = Vec3L::Unit(ax[2]);
      const auto about = [](const Vec3L& axis, LD angle) {
        return Quaternion<LD>(std::cos(angle / 2), std::sin(angle / 2) * axis);
      };
      // Extrinsic: rotate v about the fixed first axis, then the fixed second, then the fixed third.
      const Vec3L fixed = rotate(about(e2, a[2]), rotate(about(e1, a[1]), rotate(about(e0, a[0]), v)));
      // Intrinsic: the second axis is the first rotation's image of e1, the third the image of
      // e2 under the first two rotations; the body turns about those moved axes.
      const Quaternion<LD> r0 = about(e0, a[0]);
      const Quaternion<LD> r1 = about(rotate(r0, e1), a[1]);
      const Quaternion<LD> r2 = about(rotate(r1 * r0, e2), a[2]);
      const Vec3L moving = rotate(r2, rotate(r1, rotate(r0, v)));
      const Vector3<T> at = a.template cast<T>();
      const Vec3L got_fixed = to_ld(Vector3<T>(rotate(from_euler_angles(s, EulerFrame::extrinsic, at), v.cast<T>())));
      const Vec3L got_moving = to_ld(Vector3<T>(rotate(from_euler_angles(s, EulerFrame::intrinsic, at), v.cast<T>())));
      worst_fixed.update((got_fixed - fixed).cwiseAbs().maxCoeff(),
                         [&] { return std::string(euler_sequence_name(s)); });
      worst_moving.update((got_moving - moving).cwiseAbs().maxCoeff(),
                          [&] { return std::string(euler_sequence_name(s)); });
    }
  }
  // |v| ≤ √3: the quaternion's error (≤ kCompose, plus ½ε from rounding the angles to T) through
  // |∂(q v q*)/∂q| ≤ 2|v|, rotate in T (15 mul, 15 add: ≤ 4ε|v|), v rounded to T (½ε): ≤ 26ε.
  // The references run in long double; for T = long double their own rounding adds: three
  // rotations of v (≤ 4√3 ε each) and, for the moving axes, two rotated axes feeding the next
  // quaternion (≤ 4 ε each, felt twice through |v|): at most ≈ 45 ε of long double.
  const LD ref_fixed = ref_tol(24), ref_moving = ref_tol(64);
  // Measured ≤ 7.3 ε (float), 38.5 ε of long double for the moving-axes reference.
  EXPECT_LE(worst_fixed.value, ltol<T>(26) + ref_fixed) << worst_fixed.where;
  EXPECT_LE(worst_moving.value, ltol<T>(26) + ref_moving) << worst_moving.where;
  report<T>("extrinsic = fixed axes (|v| <= sqrt 3)", worst_fixed.value);
  report<T>("intrinsic = moving axes (|v| <= sqrt 3)", worst_moving.value);
}

TYPED_TEST(EulerAngles, ExtrinsicIsIntrinsicOfTheReversedSequence) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> u(-3.141592653589793, 3.141592653589793);
  int mismatches = 0;
  std::string first;
  for (EulerSequence s : kSequences) {
    const EulerSequence r = reversed_sequence(s);
    for (int n = 0; n < kCasesPerCombo; ++n) {
      const Vector3<T> a = Eigen::Vector3d(u(rng), u(rng), u(rng)).cast<T>();
      // extrinsic "ABC" (a, b, c) = intrinsic "CBA" (c, b, a): the same formula, bit for bit.
      const Quaternion<T> qe = from_euler_angles(s, EulerFrame::extrinsic, a);
      const Quaternion<T> qi = from_euler_angles(r, EulerFrame::intrinsic, Vector3<T>(a[2], a[1], a[0]));
      // And back: away from gimbal lock the reversed triples are identical too.
      const Quaternion<T> q = random_unit_quaternion<T>(rng);
      const Vector3<T> ae = to_euler_angles(q, s, EulerFrame::extrinsic);
      const Vector3<T> ai = to_euler_angles(q, r, EulerFrame::intrinsic);
      if ((qe != qi || ae != Vector3<T>(ai[2], ai[1], ai[0])) && mismatches++ == 0) {
        first = euler_sequence_name(s) + std::string(": ") + describe(q, ae);
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << first;
  // A fixed example: extrinsic XYZ (a, b, c) = intrinsic ZYX (c, b, a).
  const Vector3<T> abc(T(0.3), T(-1.1), T(2.5));
  const Quaternion<T> q_extrinsic = from_euler_angles<EulerSequence::XYZ, EulerFrame::extrinsic>(abc);
  const Quaternion<T> q_intrinsic =
      from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(Vector3<T>(abc[2], abc[1], abc[0]));
  EXPECT_EQ(q_extrinsic, q_intrinsic);
}

TYPED_TEST(EulerAngles, CompileTimeAndRunTimeSequencesAgreeBitForBit) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  int mismatches = 0;
  for (int n = 0; n < test::kRandomCases / 10; ++n) {
    const Quaternion<T> q = random_unit_quaternion<T>(rng);
    const auto check = [&](auto seq_tag, auto frame_tag) {
      constexpr EulerSequence S = decltype(seq_tag)::value;
      constexpr EulerFrame F = decltype(frame_tag)::value;
      const Vector3<T> a = to_euler_angles<S, F>(q);
      if (a != to_euler_angles(q, S, F) || from_euler_angles<S, F>(a) != from_euler_angles(S, F, a)) ++mismatches;
    };
    using I = std::integral_constant<EulerFrame, EulerFrame::intrinsic>;
    using E = std::integral_constant<EulerFrame, EulerFrame::extrinsic>;
    check(std::integral_constant<EulerSequence, EulerSequence::ZYX>{}, I{});
    check(std::integral_constant<EulerSequence, EulerSequence::XYZ>{}, E{});
    check(std::integral_constant<EulerSequence, EulerSequence::YZX>{}, I{});
    check(std::integral_constant<EulerSequence, EulerSequence::ZXZ>{}, E{});
    check(std::integral_constant<EulerSequence, EulerSequence::YXY>{}, I{});
  }
  EXPECT_EQ(mismatches, 0);
}

// --- to_euler_angles against Eigen's eulerAngles (as rotations) -----------------------------

TYPED_TEST(EulerAngles, ToEulerAnglesMatchesEigenEulerAnglesAsRotations) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  Worst worst_ours, worst_eigen, worst_between;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      // Eigen's eulerAngles(a0, a1, a2) is intrinsic (R = R_a0 R_a1 R_a2) with ranges
      // [0, π] × [−π, π] × [−π, π]; the extrinsic triple is Eigen's of the reversed sequence, reversed.
      const EulerSequence eigen_seq = f == EulerFrame::intrinsic ? s : reversed_sequence(s);
      const auto ax = euler_sequence_axes(eigen_seq);
      for (int n = 0; n < kCasesPerCombo; ++n) {
        const Quaternion<T> q = random_unit_quaternion<T>(rng);
        const Vector3<T> ours = to_euler_angles(q, s, f);
        Vector3<T> theirs = to_eigen(q).toRotationMatrix().eulerAngles(ax[0], ax[1], ax[2]);
        if (f == EulerFrame::extrinsic) theirs = Vector3<T>(theirs[2], theirs[1], theirs[0]);
        const Eigen::Matrix<LD, 3, 3> R = to_eigen(q.template cast<LD>()).toRotationMatrix();
        const Eigen::Matrix<LD, 3, 3> R_ours = angle_axis_composition<LD>(s, f, to_ld(ours)).toRotationMatrix();
        const Eigen::Matrix<LD, 3, 3> R_theirs = angle_axis_composition<LD>(s, f, to_ld(theirs)).toRotationMatrix();
        const auto where = [&] { return combo_name(s, f) + ": " + describe(q, ours); };
        worst_ours.update((R_ours - R).cwiseAbs().maxCoeff(), where);
        worst_eigen.update((R_theirs - R).cwiseAbs().maxCoeff(), where);
        worst_between.update((R_ours - R_theirs).cwiseAbs().maxCoeff(), where);
      }
    }
  }
  // Each entry of R(q) is a quadratic form with gradient 2-norm 2|q|, so |δR| ≤ 2|δq|₂ ≤
  // 4|δq|∞ = 4 kDecompose; the references R(q) and R(angles) in long double add ≤ 4 (kCompose + 2)
  // of long double. Measured ≤ 6.6 ε (float), 9 ε of long double.
  EXPECT_LE(worst_ours.value, ltol<T>(4 * kDecompose) + ref_tol(4 * (kCompose + 2))) << worst_ours.where;
  // Ours and Eigen's (its angles come from the matrix rounded in T; measured ≤ 3.3 ε alone):
  // measured ≤ 7.3 ε, 10 ε of long double.
  EXPECT_LE(worst_between.value, ltol<T>(8 * kDecompose) + ref_tol(8 * (kCompose + 2))) << worst_between.where;
  report<T>("to_euler_angles -> R vs R(q)", worst_ours.value);
  report<T>("Eigen eulerAngles -> R vs R(q)", worst_eigen.value);
  report<T>("R(ours) vs R(Eigen)", worst_between.value);
}

// --- Gimbal lock: near and at the singular middle angle --------------------------------------

/// The intrinsic product axes (i, j, k) of a sequence and frame, and e = sign of (i, j, l).
struct Axes {
  int i, j, l;
  LD e;
};
Axes product_axes(EulerSequence s, EulerFrame f) {
  const auto a = euler_sequence_axes(s);
  const int i = f == EulerFrame::intrinsic ? a[0] : a[2];
  const int j = a[1];
  const int l = 3 - i - j;
  return {i, j, l, (j - i + 3) % 3 == 1 ? 1.0L : -1.0L};
}

/// The two singular middle angles: ±π/2 (Tait–Bryan), 0 and π (proper Euler).
std::array<LD, 2> singular_middles(EulerSequence s) {
  return is_proper_euler(s) ? std::array<LD, 2>{0.0L, kPiL} : std::array<LD, 2>{-kPiL / 2, kPiL / 2};
}

TYPED_TEST(EulerAngles, NearGimbalLockTheDecompositionReproducesTheRotation) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> outer(-kPiL, kPiL);
  std::uniform_real_distribution<LD> exponent(-20.0L, -7.0L);
  std::bernoulli_distribution coin(0.5);
  Worst worst;
  int out_of_range = 0;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (LD singular : singular_middles(s)) {
        for (int n = 0; n < kCasesPerCombo / 2; ++n) {
          // Middle angle within 1e-7 of the singular value, log-uniform down to 1e-20 (below
          // and above the lock threshold), one in ten exactly singular; only the side inside
          // the documented range for the middle angle of a proper sequence (0⁺, π⁻) matters,
          // but both sides are valid inputs.
          const LD delta = n % 10 == 0 ? 0.0L : (coin(rng) ? 1 : -1) * std::pow(10.0L, exponent(rng));
          const Vec3L a(outer(rng), singular + delta, outer(rng));
          // The rotation is built exactly (long double) and rounded once to T.
          const Quaternion<T> q = from_euler_angles(s, f, a).template cast<T>();
          const Vector3<T> got = to_euler_angles(q, s, f);
          if (!in_documented_range(got, s)) ++out_of_range;
          worst.update(sign_free_diff(from_euler_angles(s, f, to_ld(got)), q),
                       [&] { return combo_name(s, f) + ": " + describe(q, got); });
        }
      }
    }
  }
  EXPECT_EQ(out_of_range, 0);
  // The generic path, or the snapped one (≤ kSnap more); rebuilt in long double: measured ≤ 3 ε.
  EXPECT_LE(worst.value, ltol<T>(kDecompose + kSnap) + ref_tol(kCompose)) << worst.where;
  report<T>("near gimbal lock (|d middle| <= 1e-7)", worst.value);
}

TYPED_TEST(EulerAngles, ExactlyAtGimbalLockTheThirdAngleIsZero) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> phase(-kPiL, kPiL);
  Worst worst;
  int not_locked = 0, wrong_middle = 0;
  std::string first;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      const Axes ax = product_axes(s, f);
      for (int side = 0; side < 2; ++side) {
        for (int n = 0; n < kCasesPerCombo / 2; ++n) {
          // Quaternions exactly at the singularity in T (the combinations that must vanish do
          // so exactly): only the rotation about the locked axis, angle 2φ, remains.
          const LD phi = phase(rng);
          T c[4] = {T(0), T(0), T(0), T(0)};
          if (is_proper_euler(s)) {
            if (side == 0) {  // middle 0: q = (cos φ, sin φ e_i)
              c[0] = static_cast<T>(std::cos(phi));
              c[1 + ax.i] = static_cast<T>(std::sin(phi));
            } else {  // middle π: q = (0, cos φ e_j + sin φ e_l)
              c[1 + ax.j] = static_cast<T>(std::cos(phi));
              c[1 + ax.l] = static_cast<T>(std::sin(phi));
            }
          } else {
            // middle −π/2: w + q_j = 0 and q_i + e q_l = 0; middle +π/2: w − q_j = 0 and q_i − e q_l = 0.
            const T u = static_cast<T>(std::cos(phi) / std::sqrt(2.0L));
            const T v = static_cast<T>(std::sin(phi) / std::sqrt(2.0L));
            const T sign = side == 0 ? T(-1) : T(1);
            c[0] = u;
            c[1 + ax.j] = sign * u;
            c[1 + ax.i] = v;
            c[1 + ax.l] = sign * static_cast<T>(ax.e) * v;
          }
          const Quaternion<T> q(c[0], c[1], c[2], c[3]);
          const Vector3<T> got = to_euler_angles(q, s, f);
          const T expected_middle = is_proper_euler(s) ? (side == 0 ? T(0) : pi_of<T>())
                                                       : (side == 0 ? -pi_of<T>() / T(2) : pi_of<T>() / T(2));
          if (got[2] != T(0) && not_locked++ == 0) first = combo_name(s, f) + ": " + describe(q, got);
          if (got[1] != expected_middle) ++wrong_middle;
          worst.update(sign_free_diff(from_euler_angles(s, f, to_ld(got)), q),
                       [&] { return combo_name(s, f) + ": " + describe(q, got); });
        }
      }
    }
  }
  EXPECT_EQ(not_locked, 0) << first;
  EXPECT_EQ(wrong_middle, 0);
  // Exact lock: one atan2 doubled (≤ 2 (2 + ½) ε) at slope ½, and the input's own rounding
  // (½ε per component): ≤ 3ε; rebuilt in long double: measured ≤ 2.6 ε.
  EXPECT_LE(worst.value, ltol<T>(3) + ref_tol(kCompose)) << worst.where;
  report<T>("exactly at gimbal lock", worst.value);
}

TYPED_TEST(EulerAngles, GimbalLockLosesOneDegreeOfFreedom) {
  using T = TypeParam;
  // At pitch = +π/2 in intrinsic ZYX only yaw − roll matters: two different triples, one rotation.
  const T half_pi = pi_of<T>() / T(2);
  // (yaw, roll) = (0.5, 0.25) and (0.875, 0.625): binary fractions, so yaw − roll = 0.25 exactly in every T.
  const Quaternion<T> q1 =
      from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(Vector3<T>(T(0.5), half_pi, T(0.25)));
  const Quaternion<T> q2 =
      from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(Vector3<T>(T(0.875), half_pi, T(0.625)));
  EXPECT_LE(sign_free_diff(q1, q2), ltol<T>(2 * kCompose));  // two conversions
  // Whether or not the rounded input falls inside the lock threshold, the determined
  // combination yaw − roll comes back (an atan2 doubled: 2 ulp of the angle, plus the input's
  // rounding amplified by 2), and the triple rebuilds the rotation.
  const Vector3<T> a = to_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(q1);
  // (the input's kCompose, doubled through the half angle, plus the atan2 doubled: ≤ 2·4 + 5)
  EXPECT_LE(std::abs(static_cast<LD>(a[0] - a[2]) - 0.25L), ltol<T>(2 * kCompose + 5));
  EXPECT_LE(sign_free_diff(from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(a), q1),
            ltol<T>(kDecompose + kSnap + kCompose));
}

// --- Roll, pitch, yaw against ROS tf2 -------------------------------------------------------

/// tf2::Quaternion::setRPY(roll, pitch, yaw), written out (tf2/LinearMath/Quaternion.h).
Quaternion<LD> tf2_set_rpy(LD roll, LD pitch, LD yaw) {
  const LD hr = roll / 2, hp = pitch / 2, hy = yaw / 2;
  const LD cr = std::cos(hr), sr = std::sin(hr), cp = std::cos(hp), sp = std::sin(hp), cy = std::cos(hy),
           sy = std::sin(hy);
  return Quaternion<LD>(cr * cp * cy + sr * sp * sy,   // w
                        sr * cp * cy - cr * sp * sy,   // x
                        cr * sp * cy + sr * cp * sy,   // y
                        cr * cp * sy - sr * sp * cy);  // z
}

/// tf2::Matrix3x3(q).getRPY(roll, pitch, yaw) away from |m20| = 1 (tf2's non-singular branch).
Vec3L tf2_get_rpy(const Quaternion<LD>& q) {
  const Eigen::Matrix<LD, 3, 3> m = to_eigen(q).toRotationMatrix();
  const LD pitch = -std::asin(m(2, 0));
  const LD roll = std::atan2(m(2, 1) / std::cos(pitch), m(2, 2) / std::cos(pitch));
  const LD yaw = std::atan2(m(1, 0) / std::cos(pitch), m(0, 0) / std::cos(pitch));
  return Vec3L(roll, pitch, yaw);
}

TYPED_TEST(EulerAngles, RollPitchYawMatchesTf2) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> u(-3.141592653589793, 3.141592653589793);
  Worst worst_from, worst_to;
  int mismatches = 0;
  for (int n = 0; n < test::kRandomCases; ++n) {
    const Vector3<T> rpy = Eigen::Vector3d(u(rng), u(rng) / 2, u(rng)).cast<T>();
    const Quaternion<T> q = from_roll_pitch_yaw(rpy[0], rpy[1], rpy[2]);
    const Vec3L rpy_l = to_ld(rpy);
    worst_from.update(sign_free_diff(q, tf2_set_rpy(rpy_l[0], rpy_l[1], rpy_l[2])), [&] { return describe(q, rpy); });
    // The named alias is exactly intrinsic ZYX (yaw, pitch, roll) and extrinsic XYZ (roll, pitch, yaw).
    if (q != from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(Vector3<T>(rpy[2], rpy[1], rpy[0])) ||
        q != from_euler_angles(EulerSequence::XYZ, EulerFrame::extrinsic, rpy) || q != from_roll_pitch_yaw(rpy)) {
      ++mismatches;
    }
    const Quaternion<T> r = random_unit_quaternion<T>(rng);
    const Vector3<T> got = to_roll_pitch_yaw(r);
    if (got != to_euler_angles(r, EulerSequence::XYZ, EulerFrame::extrinsic)) ++mismatches;
    const Vec3L ref = tf2_get_rpy(r.template cast<LD>());
    // Roll and yaw are ill-conditioned near the lock, like 1/cos(pitch); stay where
    // cos(pitch) ≥ 0.1 and compare the angles scaled by it (tf2's range is ours).
    // tf2's pitch = −asin(m20) has the same 1/cos(pitch) amplification of m20's rounding, which
    // matters when the reference runs in T's precision (long double), so pitch is scaled too.
    const LD c = std::cos(ref[1]);
    if (c < 0.1L) continue;
    LD d = 0;
    for (int k : {0, 1, 2}) {
      LD dk = std::abs(static_cast<LD>(got[k]) - ref[k]);
      dk = std::min(dk, std::abs(dk - 2 * kPiL));  // ±π are the same angle
      d = std::max(d, dk * c);
    }
    worst_to.update(d, [&] { return describe(r, got); });
  }
  EXPECT_EQ(mismatches, 0);
  // setRPY: the same products as ours in another order; reference in long double: measured ≤ 1.4 ε.
  EXPECT_LE(worst_from.value, ltol<T>(kCompose) + ref_tol(kCompose)) << worst_from.where;
  // Angles times cos(pitch): the sum's rounding (≤ ε at |angle| ≤ π), two atan2 results (≤ 2ε
  // each) and the inputs' ½ε amplified by ≤ 2/cos(pitch) in each atan2 (≤ 2ε after scaling):
  // ≤ 9ε; the reference (matrix, asin, atan2 in long double) adds ≤ 8 of long double's.
  // Measured ≤ 6.4 ε.
  EXPECT_LE(worst_to.value, ltol<T>(9) + ref_tol(8)) << worst_to.where;
  report<T>("from_roll_pitch_yaw vs tf2 setRPY", worst_from.value);
  report<T>("to_roll_pitch_yaw vs tf2 getRPY (x cos pitch)", worst_to.value);
}

TYPED_TEST(EulerAngles, RollPitchYawAtLockPutsEverythingInRoll) {
  using T = TypeParam;
  // Pitch exactly ±π/2 (built in long double, rounded once to T): like tf2 at |m20| = 1, yaw = 0
  // and roll carries the rotation about the locked axis: Rz(y) Ry(π/2) Rx(r) = Rz(0) Ry(π/2) Rx(r − y)
  // and Rz(y) Ry(−π/2) Rx(r) = Rz(0) Ry(−π/2) Rx(r + y).
  const LD roll = 0.7L, yaw = -0.4L;
  for (LD sign : {1.0L, -1.0L}) {
    const Quaternion<T> q = tf2_set_rpy(roll, sign * kPiL / 2, yaw).template cast<T>();
    const Vector3<T> rpy = to_roll_pitch_yaw(q);
    EXPECT_EQ(rpy[2], T(0));
    EXPECT_EQ(rpy[1], static_cast<T>(sign) * pi_of<T>() / T(2));
    // An atan2 doubled (≤ 2 (2 + ½) ε) and the input's rounding (½ε, doubled through the half angle).
    EXPECT_LE(std::abs(static_cast<LD>(rpy[0]) - (sign > 0 ? roll - yaw : roll + yaw)), ltol<T>(6) + ref_tol(kCompose));
    EXPECT_LE(sign_free_diff(from_roll_pitch_yaw(rpy), q), ltol<T>(3 + kCompose));  // exact lock + rebuilt in T
  }
}

// --- Edge inputs ---------------------------------------------------------------------------

TYPED_TEST(EulerAngles, IdentityHalfTurnsAndSmallAngles) {
  using T = TypeParam;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      SCOPED_TRACE(combo_name(s, f));
      EXPECT_EQ(to_euler_angles(Quaternion<T>::identity(), s, f), Vector3<T>::Zero());
      EXPECT_EQ(from_euler_angles(s, f, Vector3<T>::Zero()), Quaternion<T>::identity());
      // A half turn about the first axis alone: (π, 0, 0), with +π (the range is (−π, π]).
      const auto ax = euler_sequence_axes(s);
      T c[4] = {T(0), T(0), T(0), T(0)};
      c[1 + ax[0]] = T(1);
      const Quaternion<T> half(c[0], c[1], c[2], c[3]);
      const Vector3<T> a = to_euler_angles(half, s, f);
      EXPECT_LE(sign_free_diff(from_euler_angles(s, f, to_ld(a)), half), ltol<T>(kDecompose) + ref_tol(kCompose));
      EXPECT_TRUE(in_documented_range(a, s)) << a.transpose();
      EXPECT_EQ(a, Vector3<T>(pi_of<T>(), T(0), T(0)));
    }
  }
  // Tiny angles (≤ 1e-8) come back with relative accuracy for Tait–Bryan sequences.
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> tiny(-1e-8, 1e-8);
  Worst worst;
  for (EulerSequence s : kSequences) {
    if (is_proper_euler(s)) continue;  // middle angle 0 is the proper sequences' lock
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < kCasesPerCombo; ++n) {
        const Vector3<T> a = Eigen::Vector3d(tiny(rng), tiny(rng), tiny(rng)).cast<T>();
        const Vector3<T> back = to_euler_angles(from_euler_angles(s, f, a), s, f);
        const LD scale = static_cast<LD>(a.cwiseAbs().maxCoeff());
        worst.update((to_ld(back) - to_ld(a)).cwiseAbs().maxCoeff() / scale,
                     [&] { return combo_name(s, f) + ": " + describe(Quaternion<T>(), a); });
      }
    }
  }
  // Relative to the largest angle (the outer angles are sums of two atan2 of comparable size,
  // each ≤ (1 + ½) ε relative, rounded once: ≤ 4ε; the inputs' kCompose relative): measured ≤ 3.1 ε.
  EXPECT_LE(worst.value, ltol<T>(4 + kCompose)) << worst.where;
  report<T>("tiny angles round trip (relative)", worst.value);
}

TYPED_TEST(EulerAngles, AnglesNearPiAndAntipodalQuaternions) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<LD> close(-1e-6L, 1e-6L), mid(0.2L, 1.3L);
  Worst worst_pi, worst_antipodal;
  int out_of_range = 0;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < kCasesPerCombo; ++n) {
        // First and third angles within 1e-6 of ±π (the wrap-around), middle well inside.
        const Vec3L a((n & 1 ? kPiL : -kPiL) + close(rng), mid(rng), (n & 2 ? kPiL : -kPiL) + close(rng));
        const Quaternion<T> q = from_euler_angles(s, f, a).template cast<T>();
        const Vector3<T> got = to_euler_angles(q, s, f);
        if (!in_documented_range(got, s)) ++out_of_range;
        worst_pi.update(sign_free_diff(from_euler_angles(s, f, to_ld(got)), q),
                        [&] { return combo_name(s, f) + ": " + describe(q, got); });
        // −q is the same rotation: its angles rebuild it too.
        const Vector3<T> neg = to_euler_angles(-q, s, f);
        if (!in_documented_range(neg, s)) ++out_of_range;
        worst_antipodal.update(sign_free_diff(from_euler_angles(s, f, to_ld(neg)), q),
                               [&] { return combo_name(s, f) + ": " + describe(q, neg); });
      }
    }
  }
  EXPECT_EQ(out_of_range, 0);
  // As the uniform case (negation is exact): measured ≤ 1.7 ε.
  EXPECT_LE(worst_pi.value, ltol<T>(kDecompose) + ref_tol(kCompose)) << worst_pi.where;
  EXPECT_LE(worst_antipodal.value, ltol<T>(kDecompose) + ref_tol(kCompose)) << worst_antipodal.where;
  report<T>("first/third angle within 1e-6 of pi", worst_pi.value);
}

TYPED_TEST(EulerAngles, NonUnitQuaternionsGiveTheAnglesOfTheNormalisedOne) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  int not_exact = 0;
  Worst worst;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < kCasesPerCombo / 10; ++n) {
        const Quaternion<T> q = random_unit_quaternion<T>(rng);
        const Vector3<T> a = to_euler_angles(q, s, f);
        // A power-of-two scale is exact in every operation (atan2 and the comparisons are scale-free).
        for (T scale : {T(1) / T(1 << 20), T(1 << 20)}) {
          if (to_euler_angles(q * scale, s, f) != a) ++not_exact;
        }
        // Any other scale in the range where |q|² neither over- nor underflows in float.
        for (T scale : {T(1e-15), T(0.37), T(7.5), T(1e15)}) {
          const Vector3<T> b = to_euler_angles(q * scale, s, f);
          worst.update(sign_free_diff(from_euler_angles(s, f, to_ld(b)), q),
                       [&] { return combo_name(s, f) + ": " + describe(q, b); });
        }
      }
    }
  }
  EXPECT_EQ(not_exact, 0);
  // The scaled input carries its own rounding (½ε per component) on top of kDecompose.
  EXPECT_LE(worst.value, ltol<T>(kDecompose + 1) + ref_tol(kCompose)) << worst.where;
}

TYPED_TEST(EulerAngles, NanPropagatesAndCheckedVariantReportsBadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const auto all_nan_q = [](const Quaternion<T>& q) {
    return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
  };
  const auto all_nan_v = [](const Vector3<T>& v) { return std::isnan(v[0]) && std::isnan(v[1]) && std::isnan(v[2]); };
  const Quaternion<T> good = Quaternion<T>(T(0.5), T(-0.1), T(0.7), T(0.3)).normalized();
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      SCOPED_TRACE(combo_name(s, f));
      for (int k = 0; k < 3; ++k) {
        Vector3<T> a(T(0.1), T(0.2), T(0.3));
        a[k] = nan;
        EXPECT_TRUE(all_nan_q(from_euler_angles(s, f, a))) << "NaN angle " << k;
        a[k] = inf;
        EXPECT_TRUE(all_nan_q(from_euler_angles(s, f, a))) << "Inf angle " << k;
      }
      for (int k = 0; k < 4; ++k) {
        Quaternion<T> q = good;
        q.coeffs()[k] = nan;
        EXPECT_TRUE(all_nan_v(to_euler_angles(q, s, f))) << "NaN component " << k;
        EXPECT_FALSE(checked_to_euler_angles(q, s, f).has_value());
        q.coeffs()[k] = inf;
        EXPECT_FALSE(checked_to_euler_angles(q, s, f).has_value());
      }
      // Zero: a finite, meaningless triple (documented); the checked variant refuses it, and
      // a quaternion whose |q|² underflows.
      const Vector3<T> z = to_euler_angles(Quaternion<T>::zero(), s, f);
      EXPECT_TRUE(std::isfinite(z[0]) && std::isfinite(z[1]) && std::isfinite(z[2]));
      EXPECT_FALSE(checked_to_euler_angles(Quaternion<T>::zero(), s, f).has_value());
      const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);
      EXPECT_FALSE(checked_to_euler_angles(good * tiny, s, f).has_value());
      const auto ok = checked_to_euler_angles(good, s, f);
      ASSERT_TRUE(ok.has_value());
      EXPECT_EQ(*ok, to_euler_angles(good, s, f));
    }
  }
}

TYPED_TEST(EulerAngles, WorksThroughAQuaternionMapAndEigenExpressions) {
  using T = TypeParam;
  T storage[4] = {T(0.5), T(0.5), T(-0.5), T(0.5)};
  const QuaternionMap<const T> view(storage);
  const Quaternion<T> value(storage[0], storage[1], storage[2], storage[3]);
  EXPECT_EQ(to_euler_angles(view, EulerSequence::ZYZ, EulerFrame::intrinsic),
            to_euler_angles(value, EulerSequence::ZYZ, EulerFrame::intrinsic));
  const Vector3<T> a(T(0.1), T(0.2), T(0.3));
  EXPECT_EQ(from_euler_angles(EulerSequence::YXZ, EulerFrame::extrinsic, T(2) * a),
            from_euler_angles(EulerSequence::YXZ, EulerFrame::extrinsic, Vector3<T>(T(2) * a)));
}

// --- Automatic differentiation --------------------------------------------------------------

#if defined(HAMILTON_HAVE_CERES_JET) && HAMILTON_HAVE_CERES_JET
TEST(EulerAnglesJet, DerivativesMatchFiniteDifferencesAndTheRoundTripJacobianIsIdentity) {
  using J = ceres::Jet<double, 3>;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  std::uniform_real_distribution<double> outer(-3.0, 3.0), tb_mid(-1.4, 1.4), pe_mid(0.2, 2.9);
  double worst_identity = 0, worst_fd = 0;
  const LD h_fd = 1e-5L;
  for (EulerSequence s : kSequences) {
    for (EulerFrame f : kFrames) {
      for (int n = 0; n < 200; ++n) {
        const Eigen::Vector3d a(outer(rng), is_proper_euler(s) ? pe_mid(rng) : tb_mid(rng), outer(rng));
        const Vector3<J> aj(J(a[0], 0), J(a[1], 1), J(a[2], 2));
        const Quaternion<J> qj = from_euler_angles(s, f, aj);
        const Vector3<J> back = to_euler_angles(qj, s, f);
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(back[r].a, a[r], 1e-12);
          for (int c = 0; c < 3; ++c)
            worst_identity = std::max(worst_identity, std::abs(back[r].v[c] - (r == c ? 1.0 : 0.0)));
        }
        // d q / d angles against central differences in long double.
        const LD h = h_fd;
        for (int c = 0; c < 3; ++c) {
          Vec3L ap = a.cast<LD>(), am = a.cast<LD>();
          ap[c] += h;
          am[c] -= h;
          // The canonical sign (w ≥ 0) flips the output where w crosses 0: difference the two
          // neighbours on the same sheet as the Jet's value.
          const Eigen::Matrix<LD, 4, 1> q0 = Eigen::Vector4d(qj.w().a, qj.x().a, qj.y().a, qj.z().a).cast<LD>();
          const auto aligned = [&](const Quaternion<LD>& p) {
            const Eigen::Matrix<LD, 4, 1> coeffs = p.coeffs();
            return coeffs.dot(q0) < 0 ? Eigen::Matrix<LD, 4, 1>(-coeffs) : coeffs;
          };
          const Eigen::Matrix<LD, 4, 1> fd =
              (aligned(from_euler_angles(s, f, ap)) - aligned(from_euler_angles(s, f, am))) / (2 * h);
          const Eigen::Matrix<LD, 4, 1> jet =
              Eigen::Vector4d(qj.w().v[c], qj.x().v[c], qj.y().v[c], qj.z().v[c]).cast<LD>();
          worst_fd = std::max(worst_fd, static_cast<double>((fd - jet).cwiseAbs().maxCoeff()));
        }
      }
    }
  }
  // Away from gimbal lock the round trip is the identity map; its Jacobian is I up to rounding
  // amplified by the conditioning of the angles (≤ 1/cos(1.4) ≈ 6.2 for Tait–Bryan, ≤ 1/sin(0.2)
  // ≈ 5 for proper Euler) over ~20 operations of ≤ 1 ulp: ≤ 128ε. Measured ≤ 6.4e-15 (29 ε).
  EXPECT_LE(worst_identity, static_cast<double>(tol<double>(128)));
  // Central differences: truncation ≤ h²/6 · max|∂³q/∂a³| ≤ h²/6 · (½)³ = h²/48 (each component
  // is a product of sines and cosines of half angles), plus long double rounding / h (≈ 1e-14)
  // and the Jet's own (≈ 1e-16). Measured 2.08e-12 = h²/48 to 3 digits.
  EXPECT_LE(worst_fd, static_cast<double>(h_fd * h_fd / 48) + 1e-13);
  std::printf("[ measured ] Jet round-trip Jacobian - I: %.3g, dq/da vs finite differences: %.3g\n", worst_identity,
              worst_fd);
}
#endif

}  // namespace
}  // namespace hamilton
