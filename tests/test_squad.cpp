// squad, squad_control_point and squad_control_points (include/hamilton/squad.hpp): end points,
// unit norm, Shoemake's points for equal spacing, C¹ continuity in time for unequal spacing
// (the derivation of the header, checked by one-sided long-double differences from both sides of
// each key), signs, edge cases.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "error_in_eps.hpp"
#include "finite_differences.hpp"
#include "hamilton/hamilton.hpp"
#include "rotation_support.hpp"
#include "spline_support.hpp"
#include "test_support.hpp"

#if defined(HAMILTON_HAVE_CERES_JET)
#include <ceres/jet.h>
#endif

namespace hamilton {
namespace {

/// The largest |component| of a vector (or vector expression), as a long double.
template <class V>
long double max_abs(const V& v) {
  return static_cast<long double>(v.cwiseAbs().maxCoeff());
}

using LD = long double;
using V3L = Eigen::Matrix<LD, 3, 1>;
using test::make_rng;
using test::MaxErrorInEps;
using test::seed_trace;
constexpr LD kEpsD = static_cast<LD>(std::numeric_limits<double>::epsilon());

/// A piecewise squad through keyframes with the unequal-spacing control points; the first and
/// last keys use s = q (their tangent is then the segment's own rotation vector per unit u).
template <class T>
struct SquadPath {
  std::vector<T> times;
  std::vector<Quaternion<T>> keys, before, after;
  std::vector<Vector3<T>> omega;
  std::vector<bool> continuous;

  SquadPath(const std::vector<T>& t, const std::vector<Quaternion<T>>& q, bool shoemake = false) : times(t), keys(q) {
    const std::size_t n = q.size();
    before = after = keys;
    omega.assign(n, Vector3<T>::Zero());
    continuous.assign(n, true);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (shoemake) {
        before[i] = after[i] = squad_control_point(q[i - 1], q[i], q[i + 1]);
      } else {
        const SquadControlPoints<T> s = squad_control_points(q[i - 1], q[i], q[i + 1], t[i] - t[i - 1], t[i + 1] - t[i]);
        before[i] = s.before;
        after[i] = s.after;
        omega[i] = s.omega_b;
        continuous[i] = s.continuous;
      }
    }
  }
  /// The attitude at time t on segment i (u = (t − tᵢ)/Δᵢ, not clamped).
  Quaternion<T> at(std::size_t i, const T& t) const {
    const T u = (t - times[i]) / (times[i + 1] - times[i]);
    return squad(keys[i], after[i], before[i + 1], keys[i + 1], u);
  }
};

template <class T>
std::vector<Quaternion<LD>> widen(const std::vector<Quaternion<T>>& q) {
  std::vector<Quaternion<LD>> w;
  for (const auto& p : q) w.push_back(p.template cast<LD>());
  return w;
}
template <class T>
std::vector<LD> widen(const std::vector<T>& t) {
  return std::vector<LD>(t.begin(), t.end());
}

TEST(Squad, EndPointsAndUnitNorm) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e1{"squad(…, 1) − q1 (q0's side)"}, en{"| |squad| − 1 | for u in [0, 1]"};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 10000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 4, 2.5);
    const SquadPath<double> p(k.times, k.keys);
    EXPECT_EQ(squad(p.keys[1], p.after[1], p.before[2], p.keys[2], 0.0), p.keys[1]);  // slerp at 0 is exact
    const Quaternion<double> q1 = p.keys[1].dot(p.keys[2]) < 0 ? -p.keys[2] : p.keys[2];
    e1.add(test::max_diff_ld(squad(p.keys[1], p.after[1], p.before[2], p.keys[2], 1.0), q1) / kEpsD);
    en.add(std::fabs(static_cast<LD>(squad(p.keys[1], p.after[1], p.before[2], p.keys[2], u(rng)).norm()) - 1) / kEpsD);
  }
  e1.print();
  en.print();
  EXPECT_LE(e1.value, 4.0L);  // slerp(q0, q1, 1): a few ε (interpolation.hpp), then exact outer slerp at h = 0
  EXPECT_LE(en.value, 12.0L);  // the control points' and three slerps' norm errors add, a few ε each (the fuzz target found 8.6 in float)
}

TEST(Squad, EqualSpacingGivesShoemakesControlPoint) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e{"squad_control_points(dt, dt) − squad_control_point"};
  for (int c = 0; c < 10000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 3, 2.5);
    const double dt = 0.1 + 0.01 * (c % 100);
    const Quaternion<double> s = squad_control_point(k.keys[0], k.keys[1], k.keys[2]);
    const SquadControlPoints<double> p = squad_control_points(k.keys[0], k.keys[1], k.keys[2], dt, dt);
    e.add(test::max_diff_ld(p.before, s) / kEpsD);
    e.add(test::max_diff_ld(p.after, s) / kEpsD);
    EXPECT_GT(s.dot(k.keys[1]), 0.0);  // on q's side
  }
  e.print();
  EXPECT_LE(e.value, 8.0L);  // the same rotation vector −(L⁺ + L⁻)/4 formed two ways (through ω·dt)
}

// The time derivative of the body attitude from each side of every interior key: one-sided 6th-
// order differences of the long-double path built from the double keys; steps up to 1 rad,
// spacing ratios up to 4 (inside the C¹ range of squad_control_points; keys outside it would be
// counted and skipped). h = 3e-4/S (S the largest |L|/Δ) is the step of least error, scanned
// from 1e-4/S to 1e-2/S: truncation grows as h⁶ above it (×729 from 1e-3 to 3e-3), the rounding
// of three long-double slerps times the stencil's 28/h below it; the least is ≈ 60 ε·S, so the
// bound is 100 ε·S (1e-14 relative). Shoemake's points on the same unequal times jump by
// ≈ |1 − Δ₊/Δ₋| S (≥ 1e-2 S seen).
TEST(Squad, UnequalSpacingIsC1InTime) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps jump{"ω_b jump at keys, unequal spacing (eps·S)"}, tangent{"ω_b at keys − squad_control_points' ω (eps·S)"};
  LD shoemake_jump = std::numeric_limits<LD>::max();
  int outside = 0, keys = 0;
  for (int c = 0; c < 1000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 5, 1.0, 0.25, 1.0);
    const SquadPath<LD> p(widen(k.times), widen(k.keys));
    const SquadPath<LD> shoemake(widen(k.times), widen(k.keys), true);
    keys += 3;
    LD S = 1e-3L;
    for (std::size_t i = 0; i + 1 < p.keys.size(); ++i)
      S = std::max(S, to_rotation_vector(p.keys[i].conjugate() * p.keys[i + 1]).norm() / (p.times[i + 1] - p.times[i]));
    const LD h = 3e-4L / S;
    LD worst_shoemake = 0;
    for (std::size_t i = 1; i + 1 < p.keys.size(); ++i) {
      const LD ti = p.times[i];
      if (!p.continuous[i]) {
        ++outside;
        continue;
      }
      const auto side_rate = [&](const SquadPath<LD>& path, int side) {
        const std::size_t seg = side < 0 ? i - 1 : i;
        const Quaternion<LD> qi = path.at(seg, ti);
        return test::one_sided_difference<3>(
            [&](LD d) { return V3L(to_rotation_vector(qi.conjugate() * path.at(seg, ti + d))); }, side, h);
      };
      const V3L left = side_rate(p, -1), right = side_rate(p, 1);
      jump.add(max_abs((left - right)) / (S * kEpsD));
      tangent.add(max_abs((right - p.omega[i])) / (S * kEpsD));
      worst_shoemake = std::max(worst_shoemake, (side_rate(shoemake, -1) - side_rate(shoemake, 1)).norm() / S);
    }
    // Each case has some unequal spacing (dt in [0.25, 1]): Shoemake's points must show it.
    if (worst_shoemake > 0) shoemake_jump = std::min(shoemake_jump, worst_shoemake);
  }
  jump.print();
  tangent.print();
  std::printf("[ squad     ] keys outside the C¹ range (an offset past a half turn): %d of %d\n", outside, keys);
  std::printf("[ shoemake  ] smallest worst jump of Shoemake's points on the same times: %.3Le S\n", shoemake_jump);
  EXPECT_LE(jump.value, 100.0L);  // measured 67
  EXPECT_LE(tangent.value, 100.0L);  // measured 56
  EXPECT_GT(shoemake_jump, 1e-4L);  // the check sees a discontinuity when there is one
  EXPECT_LT(outside, keys / 100);    // the range excludes only extreme cases (Δ ratio near 10 at a fast key)
}

#if defined(HAMILTON_HAVE_CERES_JET)
// The same continuity without differences: squad through ceres::Jet gives dq/du exactly (to
// rounding), so the body rate ω = 2 vec(q* q̇) from each side of every key, divided by the
// segment's Δ, is compared in plain ε·S. Steps up to 2 rad, spacing ratios up to 10 (keys outside
// the C¹ range are counted and skipped). Bound 32: each side's rate is (L + 2 Log(q* s))/Δ, whose
// terms reach 2S and whose offsets (up to a half turn) pass through Exp and Log, a few ε each.
TEST(Squad, UnequalSpacingIsC1InTimeByAutodiff) {
  using J = ceres::Jet<double, 1>;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps jump{"ω_b jump at keys by ceres::Jet (eps·S)"}, tangent{"ω_b at keys − ω by ceres::Jet (eps·S)"};
  int keys = 0, outside = 0;
  for (int c = 0; c < 3000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 5, 2.0, 0.2, 2.0);
    const SquadPath<double> p(k.times, k.keys);
    double S = 1e-3;
    for (std::size_t i = 0; i + 1 < p.keys.size(); ++i)
      S = std::max(S, to_rotation_vector(p.keys[i].conjugate() * p.keys[i + 1]).norm() / (p.times[i + 1] - p.times[i]));
    const auto lift = [](const Quaternion<double>& q) { return Quaternion<J>(J(q.w()), J(q.x()), J(q.y()), J(q.z())); };
    // Body rate at u (segment i) per second: 2 vec(q* dq/du) / Δᵢ.
    const auto rate = [&](std::size_t i, double u) {
      const Quaternion<J> q = squad(lift(p.keys[i]), lift(p.after[i]), lift(p.before[i + 1]), lift(p.keys[i + 1]), J(u, 0));
      const Quaternion<double> value(q.w().a, q.x().a, q.y().a, q.z().a), dq(q.w().v(0), q.x().v(0), q.y().v(0), q.z().v(0));
      return Vector3<double>(2.0 * (value.conjugate() * dq).vec() / (p.times[i + 1] - p.times[i]));
    };
    for (std::size_t i = 1; i + 1 < p.keys.size(); ++i) {
      ++keys;
      if (!p.continuous[i]) {
        ++outside;
        continue;
      }
      const Vector3<double> left = rate(i - 1, 1.0), right = rate(i, 0.0);
      jump.add(max_abs(left - right) / (static_cast<LD>(S) * kEpsD));
      tangent.add(max_abs(right - p.omega[i]) / (static_cast<LD>(S) * kEpsD));
    }
  }
  jump.print();
  tangent.print();
  std::printf("[ squad     ] keys outside the C¹ range (steps ≤ 2 rad, spacing ratio ≤ 10): %d of %d\n", outside, keys);
  EXPECT_LE(jump.value, 32.0L);     // measured 17.6
  EXPECT_LE(tangent.value, 32.0L);  // measured 13.2
}
#endif

// For a rotation about a fixed axis with angle ψ(t) = ψ₀ + ψ₁t + ψ₂t², the three-point tangent
// is exact: ωᵢ = ψ′(tᵢ) n̂.
TEST(Squad, TangentIsExactForQuadraticAngle) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  // |ψ′| ≤ 2.5 rad/s over t ∈ [−0.5, 2.5]: every step below π (no aliasing of Log).
  std::uniform_real_distribution<double> dt(0.1, 1.0), coef(-1.0, 1.0), curv(-0.3, 0.3), start(-0.5, 0.5);
  MaxErrorInEps e{"ωᵢ − ψ′(tᵢ) n̂, quadratic angle (eps·S)"};
  for (int c = 0; c < 10000; ++c) {
    const Vector3<LD> n = test::random_unit_vector<LD>(rng);
    const LD a = static_cast<LD>(coef(rng)), b = static_cast<LD>(curv(rng)), t0 = static_cast<LD>(start(rng));
    const LD t1 = t0 + static_cast<LD>(dt(rng)), t2 = t1 + static_cast<LD>(dt(rng));
    const auto psi = [&](LD t) { return a * t + b * t * t; };
    const auto q = [&](LD t) { return from_rotation_vector(V3L(n * psi(t))).cast<double>(); };
    const SquadControlPoints<double> s = squad_control_points(q(t0), q(t1), q(t2), static_cast<double>(t1 - t0),
                                                              static_cast<double>(t2 - t1));
    const LD S = std::max(std::fabs(psi(t1) - psi(t0)) / (t1 - t0), std::fabs(psi(t2) - psi(t1)) / (t2 - t1)) + 1e-3L;
    e.add(max_abs((s.omega_b.cast<LD>() - n * (a + 2 * b * t1))) / (S * kEpsD));
  }
  e.print();
  EXPECT_LE(e.value, 16.0L);  // measured 7.7: the keys are rounded to double, their Logs carry a few ε/Δ each
}

TEST(Squad, KeySignsDoNotMatter) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  MaxErrorInEps e{"squad with −q1, −s1 vs q1, s1 (sign-free)"};
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int c = 0; c < 10000; ++c) {
    const auto k = test::random_keyframes<double>(rng, 4, 2.5);
    const SquadPath<double> p(k.times, k.keys);
    const double x = u(rng);
    const Quaternion<double> a = squad(p.keys[1], p.after[1], p.before[2], p.keys[2], x);
    const Quaternion<double> b = squad(p.keys[1], p.after[1], Quaternion<double>(-p.before[2]), Quaternion<double>(-p.keys[2]), x);
    e.add(test::sign_free_diff(a, b) / kEpsD);
    // The control points do not depend on the neighbours' signs.
    const Quaternion<double> s1 = squad_control_point(k.keys[0], k.keys[1], k.keys[2]);
    const Quaternion<double> s2 = squad_control_point(Quaternion<double>(-k.keys[0]), k.keys[1], Quaternion<double>(-k.keys[2]));
    e.add(test::max_diff_ld(s1, s2) / kEpsD);
  }
  e.print();
  EXPECT_LE(e.value, 2.0L);  // only the flips differ, which are exact
}

TEST(Squad, EdgeCases) {
  const Quaternion<double> q(0.5, 0.5, -0.5, 0.5);
  // Zero rotations: every point is q.
  EXPECT_EQ(squad_control_point(q, q, q), q);
  for (const double u : {0.0, 0.25, 0.5, 1.0}) EXPECT_LE(test::max_abs_diff(squad(q, q, q, q, u), q), 2 * kEpsD);
  // Antipodal keys are one rotation: squad stays at q (up to sign).
  const Quaternion<double> s = squad_control_point(Quaternion<double>(-q), q, Quaternion<double>(-q));
  EXPECT_LE(test::max_abs_diff(s, q), 2 * kEpsD);
  for (const double u : {0.0, 0.3, 1.0}) EXPECT_LE(test::sign_free_diff(squad(q, s, Quaternion<double>(-s), Quaternion<double>(-q), u), q), 4 * kEpsD);
  // Near-π segment: finite and unit.
  const Quaternion<double> half = q * from_rotation_vector(Vector3<double>(0.0, 3.1415, 0.0));
  const Quaternion<double> sh = squad_control_point(q, half, q);
  for (const double u : {0.1, 0.5, 0.9}) {
    const Quaternion<double> r = squad(q, q, sh, half, u);
    EXPECT_TRUE(is_finite(r));
    EXPECT_NEAR(r.norm(), 1.0, 8 * kEpsD);
  }
  // NaN propagates.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(squad(q, q, q, q, nan).w()));
  EXPECT_TRUE(std::isnan(squad(q, Quaternion<double>(nan, 0, 0, 0), q, q, 0.5).w()));
  EXPECT_TRUE(std::isnan(squad_control_point(q, Quaternion<double>(nan, 0, 0, 0), q).w()));
  EXPECT_TRUE(std::isnan(squad_control_points(q, q, q, 0.0, 0.0).omega_b.x()));  // dt = 0: 0/0
}

TEST(Squad, FloatAndLongDoubleInstantiate) {
  const Quaternion<float> a = Quaternion<float>::identity(), b(0.8f, 0.6f, 0.0f, 0.0f);
  const SquadControlPoints<float> s = squad_control_points(a, b, a, 0.5f, 1.5f);
  EXPECT_NEAR(squad(a, a, s.before, b, 1.0f).dot(b), 1.0f, 4 * std::numeric_limits<float>::epsilon());
  const Quaternion<long double> c = Quaternion<long double>::identity(), d(0.8L, 0.0L, 0.6L, 0.0L);
  EXPECT_EQ(squad(c, squad_control_point(d, c, d), c, d, 0.0L), c);
}

}  // namespace
}  // namespace hamilton
