// Axis–angle both ways (lecture 2.7.4: q = cos θ/2 + ŵ sin θ/2, θ = 2 atan2(|q⃗|, q), ŵ = q⃗/|q⃗|),
// Eigen::AngleAxis interop, and the minimal rotation between two directions, against Eigen and
// long double on the same inputs.
//
// Error budget (u = ε/2): glibc's sin, cos, atan2 are within 1 ulp in float, double and long
// double; sqrt and the basic operations round correctly (½ ulp).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "eigen_reference.hpp"
#include "rotation_test_names.hpp"

namespace hamilton {
namespace {

template <class T>
class AxisAngleTest : public test::RotationSetsFixture<T> {};
TYPED_TEST_SUITE(AxisAngleTest, test::ScalarTypes, test::ScalarNames);

Real pi() { return std::acos(-1.0L); }

/// |v| without underflow of the squares (the reference for vectors near the smallest normal).
Real scaled_norm(const V3R& v) {
  const Real m = v.cwiseAbs().maxCoeff();
  return m == 0 ? 0 : m * (v / m).norm();
}

/// Angles for from_axis_angle: uniform in [−π, π], then the near-0 and near-π sets' angles.
template <class T, class Rng>
std::vector<T> test_angles(Rng& rng) {
  std::vector<T> a;
  std::uniform_real_distribution<double> u(-3.141592653589793, 3.141592653589793);
  for (int i = 0; i < test::kRandomCases; ++i) a.push_back(static_cast<T>(u(rng)));
  for (int i = 0; i < 10000; ++i) {
    a.push_back(static_cast<T>(test::small_angle(rng)));
    a.push_back(static_cast<T>(pi() - test::small_angle(rng)));
  }
  for (const T x : {T(0), T(-0.0), static_cast<T>(pi()), static_cast<T>(-pi()), static_cast<T>(pi() / 2)})
    a.push_back(x);
  return a;
}

// --- from_axis_angle -------------------------------------------------------------------------

TYPED_TEST(AxisAngleTest, FromAxisAngleMatchesEigenAndReference) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> eig(std::string("from_axis_angle vs Eigen Quaternion(AngleAxis), ") + test::scalar_name<T>());
  MaxError<T> ref(std::string("from_axis_angle vs long double, ") + test::scalar_name<T>());
  MaxError<T> unit(std::string("| |from_axis_angle| - 1 |, ") + test::scalar_name<T>());
  for (const T angle : test_angles<T>(rng)) {
    const V3<T> n = test::random_unit_vector<T>(rng);
    const Quaternion<T> q = from_axis_angle(n, angle);
    // Eigen: the same cos and sin of angle/2 (0.5·angle is angle/2 exactly); we also divide by
    // |n| = 1 ± ε/2, which moves the vector part by ≤ 1ε.
    const Real ee =
        static_cast<Real>(test::max_abs_diff(q, from_eigen(Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angle, n)))));
    eig.add(ee);
    ASSERT_LE(ee, tol<T>(2)) << angle << " " << n.transpose();
    // Reference: cos(θ/2), sin(θ/2) n/|n| in long double. cos ≤ 1 ulp; the vector part ≤ 1 ulp
    // (sin) + ½ (sqrt) + ½ (division) + ½ (product) relative: ≤ 3ε (+ the reference's own 3ε
    // for long double).
    const Real h = static_cast<Real>(angle) / 2;
    const V3R nr = n.template cast<Real>();
    const Quaternion<Real> r(std::cos(h), std::sin(h) * nr / nr.norm());
    const Real er = static_cast<Real>(test::max_abs_diff(q.template cast<Real>(), r));
    ref.add(er);
    ASSERT_LE(er, tol<T>(3) + test::reference_slack<T>(3)) << angle;
    const Real eu = std::abs(q.template cast<Real>().norm() - 1);
    unit.add(eu);
    ASSERT_LE(eu, tol<T>(3)) << angle;  // the same bound on each component
  }
}

TYPED_TEST(AxisAngleTest, FromAxisAngleNormalisesTheAxisAndWrapsByTwoPi) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 10000; ++i) {
    const V3<T> n = test::random_unit_vector<T>(rng);
    const T angle = static_cast<T>(u(rng));
    const T scale = static_cast<T>(std::pow(10.0, u(rng)));  // |axis| from 1e-3 to 1e3
    // Normalising a scaled axis: the quotient n·s/|n·s| differs from n/|n| by ≤ 2 roundings.
    ASSERT_LE(test::max_abs_diff(from_axis_angle(V3<T>(scale * n), angle), from_axis_angle(n, angle)), tol<T>(3));
    // θ + 2π is the other sign of the same rotation. θ + 2π rounds with ≤ 3π u absolute error, the
    // 2π constant adds ≤ π u; halved, ≤ 2π u ≈ 3ε on the argument of sin/cos, + their 1 ulp.
    const T wrapped = angle + static_cast<T>(2 * pi());
    ASSERT_LE(test::max_abs_diff(from_axis_angle(n, wrapped), -from_axis_angle(n, angle)), tol<T>(5));
    ASSERT_TRUE(same_rotation(from_axis_angle(n, wrapped), from_axis_angle(n, angle), tol<T>(16)));
    // (−n, −θ) is the same quaternion.
    ASSERT_LE(test::max_abs_diff(from_axis_angle(V3<T>(-n), -angle), from_axis_angle(n, angle)), tol<T>(1));
  }
}

TYPED_TEST(AxisAngleTest, FromAxisAngleBadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const V3<T> x = V3<T>::UnitX();
  // Zero axis: 0/0 in the vector part (documented), however small the angle.
  for (const T angle : {T(0), T(1), T(-2)}) {
    const Quaternion<T> q = from_axis_angle(V3<T>::Zero(), angle);
    EXPECT_FALSE(is_finite(q)) << angle;
    EXPECT_TRUE(std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z())) << angle;
    EXPECT_FALSE(checked_from_axis_angle(V3<T>::Zero(), angle).has_value());
  }
  EXPECT_FALSE(is_finite(from_axis_angle(x, nan)));
  EXPECT_FALSE(is_finite(from_axis_angle(x, inf)));
  EXPECT_FALSE(is_finite(from_axis_angle(V3<T>(nan, T(0), T(0)), T(1))));
  EXPECT_FALSE(checked_from_axis_angle(x, nan).has_value());
  EXPECT_FALSE(checked_from_axis_angle(x, inf).has_value());
  EXPECT_FALSE(checked_from_axis_angle(V3<T>(inf, T(0), T(0)), T(1)).has_value());
  EXPECT_FALSE(checked_from_axis_angle(V3<T>(nan, T(0), T(0)), T(1)).has_value());
  const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);  // |axis|² underflows
  EXPECT_FALSE(checked_from_axis_angle(V3<T>(tiny, T(0), T(0)), T(1)).has_value());
  const auto ok = checked_from_axis_angle(V3<T>(T(0), T(2), T(0)), T(1));
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, from_axis_angle(V3<T>(T(0), T(2), T(0)), T(1)));
  // Angle 0 with a good axis is exactly the identity.
  EXPECT_EQ(from_axis_angle(x, T(0)), Quaternion<T>::identity());
}

// --- to_axis_angle ---------------------------------------------------------------------------

TYPED_TEST(AxisAngleTest, ToAxisAngleMatchesEigenAndReference) {
  using T = TypeParam;
  MaxError<T> eig_angle(std::string("to_axis_angle angle vs Eigen AngleAxis(q), relative, ") + test::scalar_name<T>());
  MaxError<T> eig_axis(std::string("to_axis_angle axis vs Eigen AngleAxis(q), ") + test::scalar_name<T>());
  MaxError<T> ref_angle(std::string("to_axis_angle angle vs long double, relative, ") + test::scalar_name<T>());
  MaxError<T> ref_axis(std::string("to_axis_angle axis vs long double, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const AxisAngle<T> aa = to_axis_angle(q);
      ASSERT_GE(aa.angle, T(0));
      ASSERT_LE(aa.angle, static_cast<T>(pi()));  // ≤ the rounded π of T, which atan2 returns at most
      const Eigen::AngleAxis<T> e(to_eigen(q));
      const Real angle = static_cast<Real>(aa.angle);
      // Eigen: the same 2 atan2(|q⃗|, |w|), but with stableNorm below |q⃗| < ε (≤ 1 ulp apart).
      const Real ea =
          angle == 0 ? static_cast<Real>(e.angle()) : std::abs(angle - static_cast<Real>(e.angle())) / angle;
      eig_angle.add(ea);
      ASSERT_LE(ea, tol<T>(2)) << q;
      // Eigen's axis is q⃗/|q⃗| with the sign of w; at w = 0 it keeps q⃗'s sign where we take the
      // canonical one: compare up to sign there. Same quotient otherwise (≤ 1 ulp from stableNorm).
      const Real ex = q.w() == T(0) ? std::min((aa.axis - e.axis()).template cast<Real>().cwiseAbs().maxCoeff(),
                                               (aa.axis + e.axis()).template cast<Real>().cwiseAbs().maxCoeff())
                                    : (aa.axis - e.axis()).template cast<Real>().cwiseAbs().maxCoeff();
      eig_axis.add(ex);
      ASSERT_LE(ex, tol<T>(2)) << q;
      // Long double reference on the same q. The angle's relative error is ≤ that of |q⃗|
      // (x/(1 + x²)/atan x ≤ 1), i.e. ≤ 1.5ε from the norm, + 1 ulp (atan2) + ½ (doubling is exact).
      const Quaternion<Real> qr = canonical(q.template cast<Real>());
      const Real n = qr.vec().norm();
      const Real ref = n == 0 ? 0 : 2 * std::atan2(n, qr.w());
      const Real rel = ref == 0 ? angle : std::abs(angle - ref) / ref;
      ref_angle.add(rel);
      ASSERT_LE(rel, tol<T>(3) + test::reference_slack<T>(3)) << q;
      if (n != 0) {
        // The axis q⃗/|q⃗|: ≤ 1.5ε (norm) + ½ε (division) per component.
        const Real ax = (aa.axis.template cast<Real>() - qr.vec() / n).cwiseAbs().maxCoeff();
        ref_axis.add(ax);
        ASSERT_LE(ax, tol<T>(2) + test::reference_slack<T>(2)) << q;
      }
      // A unit axis: the quotient of a vector by its computed norm, ≤ 2ε from unit length.
      ASSERT_LE(std::abs(aa.axis.template cast<Real>().norm() - 1), tol<T>(2)) << q;
    }
  }
}

TYPED_TEST(AxisAngleTest, RoundTripQuaternionAxisAngleQuaternion) {
  using T = TypeParam;
  MaxError<T> err(std::string("from_axis_angle(to_axis_angle(q)) vs canonical(q), ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> back = from_axis_angle(to_axis_angle(q));
      // θ relative ≤ 3ε and the axis ≤ 2ε (above) give ≤ 1.5ε·θ/2·… ≤ 3ε in cos(θ/2) and sin(θ/2)â,
      // plus from_axis_angle's 3ε; q is ½ε from the unit quaternion both represent.
      // At w = 0 from_axis_angle(π_T) has w = cos(π_T/2) = ±(π_T − π)/2, either sign (float's π_T
      // is above π): up to sign where |w| is at that level.
      const Quaternion<T> c = canonical(q);
      const Real e =
          std::abs(c.w()) > tol<T>(8) ? static_cast<Real>(test::max_abs_diff(back, c)) : test::sign_free_diff(back, c);
      err.add(e);
      ASSERT_LE(e, tol<T>(7)) << q << " -> " << back;
    }
  }
}

TYPED_TEST(AxisAngleTest, ToAxisAngleIsAccurateAndContinuousForTinyAngles) {
  using T = TypeParam;
  MaxError<T> err(std::string("to_axis_angle relative angle error, theta = 1 .. min normal, ") +
                  test::scalar_name<T>());
  // θ from 1 down past the point where |q⃗|² underflows (|q⃗| < √min: the rescaled branch) to
  // near the smallest normal number of T. An axis with no small component keeps every component
  // of q⃗ a normal number down there.
  const V3R n = V3R(1, -2, 3).normalized();
  const Real smallest = static_cast<Real>(std::numeric_limits<T>::min()) * 1e3L;
  for (Real theta = 1; theta > smallest; theta /= 3.7L) {
    const Quaternion<T> q = test::axis_angle_quaternion<T>(n, theta);
    const AxisAngle<T> aa = to_axis_angle(q);
    const Quaternion<Real> qr = q.template cast<Real>();
    const Real norm = scaled_norm(qr.vec());
    const Real ref = 2 * std::atan2(norm, qr.w());
    const Real rel = std::abs(static_cast<Real>(aa.angle) - ref) / ref;
    err.add(rel);
    ASSERT_LE(rel, tol<T>(3) + test::reference_slack<T>(3)) << theta;  // the bound above, at every scale
    ASSERT_LE((aa.axis.template cast<Real>() - qr.vec() / norm).cwiseAbs().maxCoeff(),
              tol<T>(2) + test::reference_slack<T>(2))
        << theta;
    // And against the true θ: ≤ the input's rounding (½ε relative in sin(θ/2)) more.
    ASSERT_LE(std::abs(static_cast<Real>(aa.angle) - theta) / theta, tol<T>(4) + test::reference_slack<T>(3)) << theta;
  }
}

TYPED_TEST(AxisAngleTest, ToAxisAngleSpecialAndBadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (const Quaternion<T>& q : {Quaternion<T>(), -Quaternion<T>(), Quaternion<T>(T(5), T(0), T(0), T(0))}) {
    const AxisAngle<T> aa = to_axis_angle(q);
    EXPECT_EQ(aa.axis, V3<T>::UnitX());  // the documented axis at the identity
    EXPECT_EQ(aa.angle, T(0));
  }
  // Zero: identity, documented; the checked variant reports it.
  EXPECT_EQ(to_axis_angle(Quaternion<T>::zero()).angle, T(0));
  EXPECT_FALSE(checked_to_axis_angle(Quaternion<T>::zero()).has_value());
  // Half turns: π and the canonical axis.
  const AxisAngle<T> half = to_axis_angle(Quaternion<T>(T(0), T(0), T(-1), T(0)));
  EXPECT_EQ(half.angle, static_cast<T>(2 * std::atan2(1.0L, 0.0L)));
  EXPECT_EQ(half.axis, V3<T>::UnitY());
  // The shorter way round: −q gives the same axis and angle.
  const Quaternion<T> q = Quaternion<T>(T(-0.9), T(0.1), T(-0.3), T(0.2)).normalized();
  EXPECT_EQ(to_axis_angle(q).angle, to_axis_angle(-q).angle);
  EXPECT_EQ(to_axis_angle(q).axis, to_axis_angle(-q).axis);
  EXPECT_LE(to_axis_angle(q).angle, static_cast<T>(pi()));
  // Non-unit: only ratios matter.
  EXPECT_LE(std::abs(to_axis_angle(q * T(7)).angle - to_axis_angle(q).angle), tol<T>(4));
  // NaN: NaN axis and angle; Inf: rejected by the checked variant.
  const AxisAngle<T> bad = to_axis_angle(Quaternion<T>(T(1), nan, T(0), T(0)));
  EXPECT_TRUE(std::isnan(bad.angle));
  EXPECT_TRUE(bad.axis.array().isNaN().any());
  EXPECT_TRUE(std::isnan(to_axis_angle(Quaternion<T>(nan, T(0), T(0), T(0))).angle));
  EXPECT_FALSE(checked_to_axis_angle(Quaternion<T>(nan, T(0), T(0), T(0))).has_value());
  EXPECT_FALSE(checked_to_axis_angle(Quaternion<T>(T(1), inf, T(0), T(0))).has_value());
  const auto ok = checked_to_axis_angle(q);
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(ok->angle, to_axis_angle(q).angle);
}

TYPED_TEST(AxisAngleTest, EigenAngleAxisInterop) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (int i = 0; i < 10000; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const AxisAngle<T> aa = to_axis_angle(q);
    const Eigen::AngleAxis<T> e = to_eigen(aa);
    ASSERT_EQ(e.angle(), aa.angle);
    ASSERT_EQ(e.axis(), aa.axis);
    const AxisAngle<T> back = from_eigen(e);
    ASSERT_EQ(back.angle, aa.angle);
    ASSERT_EQ(back.axis, aa.axis);
    ASSERT_EQ(from_axis_angle(e), from_axis_angle(aa));
    // Through Eigen's own conversion: the same rotation (≤ 7ε, the round-trip bound, + Eigen's 2ε).
    ASSERT_LE(test::sign_free_diff(from_eigen(Eigen::Quaternion<T>(e)), q), tol<T>(9));
    ASSERT_LE(test::sign_free_diff(Quaternion<T>(Eigen::Quaternion<T>(e)), from_axis_angle(aa)), tol<T>(2));
  }
}

// --- from_two_vectors --------------------------------------------------------------------------

template <class T>
Real mapping_error(const Quaternion<T>& q, const V3<T>& a, const V3<T>& b) {
  const V3R ar = a.template cast<Real>(), br = b.template cast<Real>();
  const V3R rotated = test::reference_matrix(q) * (ar / ar.norm());
  return (rotated - br / br.norm()).cwiseAbs().maxCoeff();
}

TYPED_TEST(AxisAngleTest, FromTwoVectorsRandomDirections) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> map(std::string("from_two_vectors: R(q) a/|a| - b/|b|, ") + test::scalar_name<T>());
  MaxError<T> angle_err(std::string("from_two_vectors: angle vs long double angle(a, b), ") + test::scalar_name<T>());
  MaxError<T> eig(std::string("from_two_vectors vs Eigen FromTwoVectors (angle < pi - 0.1), ") +
                  test::scalar_name<T>());
  std::uniform_real_distribution<double> e(-3.0, 3.0);
  for (int i = 0; i < test::kRandomCases; ++i) {
    const V3<T> a = static_cast<T>(std::pow(10.0, e(rng))) * test::random_unit_vector<T>(rng);
    const V3<T> b = static_cast<T>(std::pow(10.0, e(rng))) * test::random_unit_vector<T>(rng);
    const Quaternion<T> q = from_two_vectors(a, b);
    ASSERT_GE(q.w(), T(0));
    ASSERT_LE(std::abs(q.template cast<Real>().norm() - 1), tol<T>(2));  // normalised last: ≤ 1.5ε
    // â, b̂: ≤ 2ε each; h and â × h: ≤ 2ε relative; the quaternion's normalisation ≤ 1.5ε; R(q)â
    // then carries ≤ 2× the quaternion's error: ≤ 8ε.
    const Real m = mapping_error(q, a, b);
    map.add(m);
    ASSERT_LE(m, tol<T>(8)) << a.transpose() << " | " << b.transpose();
    // The minimal rotation: its angle is the angle between a and b, its axis along a × b.
    const V3R ar = a.template cast<Real>(), br = b.template cast<Real>();
    const Real ref = std::atan2(ar.cross(br).norm(), ar.dot(br));
    const Real ea = std::abs(static_cast<Real>(to_axis_angle(q).angle) - ref);
    angle_err.add(ea);
    ASSERT_LE(ea, tol<T>(8)) << a.transpose() << " | " << b.transpose();  // the mapping bound, in angle
    // q⃗ ∥ a × b: the plane of a and b is known to the rounding of â, b̂ (≤ 2ε in c = â × h),
    // i.e. to 2ε/|h| = ε/cos(φ/2) in direction (ill-conditioned towards antiparallel).
    const V3R c = ar.cross(br).normalized();
    ASSERT_LE(q.vec().template cast<Real>().cross(c).norm(), static_cast<Real>(tol<T>(4)) / std::cos(ref / 2));
    if (ref < pi() - 0.1L) {
      // Eigen's FromTwoVectors: w = s/2, q⃗ = (â × b̂)/s with s = √(2(1 + â·b̂)) and no final
      // normalisation, so the ≤ 2ε error of â·b̂ becomes ≤ ε/(1 + cos φ) in its components;
      // ours is within 8ε (above).
      const Real ee = static_cast<Real>(test::max_abs_diff(q, from_eigen(test::eigen_from_two_vectors<T>(a, b))));
      eig.add(ee);
      ASSERT_LE(ee, static_cast<Real>(tol<T>(8)) + static_cast<Real>(tol<T>(2)) / (1 + std::cos(ref)));
    }
  }
}

TYPED_TEST(AxisAngleTest, FromTwoVectorsNearlyParallelAndAntiparallel) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> anti(std::string("from_two_vectors near antiparallel (1e-12..1e-6): mapping, ") + test::scalar_name<T>());
  MaxError<T> para(std::string("from_two_vectors near parallel (1e-12..1e-6): mapping, ") + test::scalar_name<T>());
  MaxError<T> anti_angle(std::string("from_two_vectors near antiparallel: angle vs long double, ") +
                         test::scalar_name<T>());
  std::uniform_real_distribution<double> e(-2.0, 2.0);
  for (int i = 0; i < 20000; ++i) {
    const V3R a = test::random_unit_vector<Real>(rng);
    const V3R perp = a.cross(test::random_unit_vector<Real>(rng)).normalized();
    const Real delta = test::small_angle(rng);
    const V3R near_anti = -std::cos(delta) * a + std::sin(delta) * perp;  // angle π − δ from a
    const V3R near_para = std::cos(delta) * a + std::sin(delta) * perp;   // angle δ from a
    const V3<T> at = (static_cast<Real>(std::pow(10.0, e(rng))) * a).template cast<T>();
    const V3<T> bt = (static_cast<Real>(std::pow(10.0, e(rng))) * near_anti).template cast<T>();
    const V3<T> pt = (static_cast<Real>(std::pow(10.0, e(rng))) * near_para).template cast<T>();
    const Quaternion<T> qa = from_two_vectors(at, bt);
    // Near antiparallel the plane of a and b is known only to the rounding of â and b̂ (≈ 3ε
    // in c = â × h); the obtuse form of 1 + cos φ keeps w = cos(φ/2) to that, so the mapping and
    // the angle stay within the random-direction bound of 8ε all the way to antiparallel.
    const Real ma = mapping_error(qa, at, bt);
    anti.add(ma);
    ASSERT_LE(ma, tol<T>(8)) << delta;
    const V3R ar = at.template cast<Real>(), br = bt.template cast<Real>();
    const Real ref = std::atan2(ar.cross(br).norm(), ar.dot(br));
    const Real ea = std::abs(static_cast<Real>(to_axis_angle(qa).angle) - ref);
    anti_angle.add(ea);
    ASSERT_LE(ea, tol<T>(8)) << delta;
    const Real mp = mapping_error(from_two_vectors(at, pt), at, pt);
    para.add(mp);
    ASSERT_LE(mp, tol<T>(8)) << delta;
  }
}

TYPED_TEST(AxisAngleTest, FromTwoVectorsExactCases) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (int i = 0; i < 10000; ++i) {
    const V3<T> a = test::random_vector<T>(rng, 10.0);
    for (const T k : {T(1), T(2), T(0.5), T(3), T(1e-3), T(1e3)}) {
      // Parallel: the identity (the vector part is â × 2â rounding, ≤ 2ε).
      const Quaternion<T> p = from_two_vectors(a, V3<T>(k * a));
      ASSERT_LE(test::max_abs_diff(p, Quaternion<T>()), tol<T>(2)) << k;
      // Antiparallel: a half turn about an axis ⟂ a, canonical, taking â to −â.
      const Quaternion<T> h = from_two_vectors(a, V3<T>(-k * a));
      ASSERT_LE(std::abs(h.w()), tol<T>(4)) << k;  // w = cos(φ/2) ≈ |c|/2, c = â × h rounding noise ≤ 3ε
      ASSERT_EQ(h, canonical(h));
      ASSERT_LE(mapping_error(h, a, V3<T>(-k * a)), tol<T>(8)) << k;
      ASSERT_LE(std::abs(static_cast<Real>(h.vec().dot(a)) / static_cast<Real>(a.norm())), tol<T>(8)) << k;
    }
  }
  // The coordinate axes to each other, both signs.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (const T s : {T(1), T(-1)}) {
        const V3<T> a = V3<T>::Unit(i), b = s * V3<T>::Unit(j);
        const Quaternion<T> q = from_two_vectors(a, b);
        EXPECT_LE((rotate(q, a) - b).norm(), tol<T>(4)) << i << j << s;
        EXPECT_EQ(q, canonical(q));
      }
  // x → −x exactly: the half turn about z (axis from the least aligned coordinate axis, y).
  EXPECT_EQ(from_two_vectors(V3<T>::UnitX(), V3<T>(-V3<T>::UnitX())), Quaternion<T>(T(0), T(0), T(0), T(1)));
}

TYPED_TEST(AxisAngleTest, FromTwoVectorsBadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const V3<T> x = V3<T>::UnitX(), zero = V3<T>::Zero();
  const auto all_nan = [](const Quaternion<T>& q) {
    return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
  };
  EXPECT_TRUE(all_nan(from_two_vectors(zero, x)));
  EXPECT_TRUE(all_nan(from_two_vectors(x, zero)));
  EXPECT_TRUE(all_nan(from_two_vectors(zero, zero)));
  EXPECT_TRUE(all_nan(from_two_vectors(V3<T>(nan, T(0), T(0)), x)));
  EXPECT_TRUE(all_nan(from_two_vectors(x, V3<T>(T(0), inf, T(0)))));
  EXPECT_FALSE(checked_from_two_vectors(zero, x).has_value());
  EXPECT_FALSE(checked_from_two_vectors(x, zero).has_value());
  EXPECT_FALSE(checked_from_two_vectors(V3<T>(nan, T(0), T(0)), x).has_value());
  EXPECT_FALSE(checked_from_two_vectors(x, V3<T>(inf, T(0), T(0))).has_value());
  const T tiny = std::sqrt(std::numeric_limits<T>::min()) / T(4);
  EXPECT_FALSE(checked_from_two_vectors(V3<T>(tiny, T(0), T(0)), x).has_value());
  const auto ok = checked_from_two_vectors(x, V3<T>(T(0), T(3), T(0)));
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, from_two_vectors(x, V3<T>(T(0), T(3), T(0))));
}

}  // namespace
}  // namespace hamilton
