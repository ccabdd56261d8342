#pragma once
// The bodies of the contract tests (test_contracts.cpp: float and double;
// test_contracts_long_double.cpp: long double), a typed-parameterised suite ContractTest<T>
// registered here and instantiated (names Scalars/ContractTest/<scalar>.<test>; gtest wants a prefix)
// by each of the two units. See test_contracts.cpp for what they pin.
// The including unit defines HAMILTON_NO_UNIT_CHECK first (some cases pass non-unit quaternions).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "hamilton/euler_angles.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::tol;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
using LD = long double;

template <class T>
class ContractTest : public ::testing::Test {};
TYPED_TEST_SUITE_P(ContractTest);

template <class T>
bool all_nan(const Quaternion<T>& q) {
  return std::isnan(q.w()) && std::isnan(q.x()) && std::isnan(q.y()) && std::isnan(q.z());
}
template <class T>
bool all_nan(const V3<T>& v) {
  return std::isnan(v.x()) && std::isnan(v.y()) && std::isnan(v.z());
}
template <class T>
bool bitwise_equal(const Quaternion<T>& p, const Quaternion<T>& q) {
  for (int i = 0; i < 4; ++i)
    if (std::memcmp(&p.data()[i], &q.data()[i], sizeof(T)) != 0) return false;  // long double: 10 value bytes of 16
  return true;
}
template <class T>
bool bitwise_equal_values(const Quaternion<T>& p, const Quaternion<T>& q) {
  // Compare value and sign bit without the padding bytes of long double.
  for (int i = 0; i < 4; ++i)
    if (!(p.data()[i] == q.data()[i]) || std::signbit(p.data()[i]) != std::signbit(q.data()[i])) return false;
  return true;
}
template <class T>
T pi_t() {
  return T(4) * std::atan(T(1));
}

/// Powers of two that keep a unit quaternion's components normal and its squares anywhere
/// from underflowing to overflowing: 2^k for k from min_exponent + digits to max_exponent − 3.
template <class T>
std::vector<int> scale_exponents() {
  const int lo = std::numeric_limits<T>::min_exponent + std::numeric_limits<T>::digits;
  const int hi = std::numeric_limits<T>::max_exponent - 3;
  std::vector<int> k{lo, lo + 1, lo / 2 - 3, lo / 2, lo / 2 + 3, -7, 0, 9, hi / 2 - 3, hi / 2, hi / 2 + 3, hi - 1, hi};
  return k;
}

template <class T>
Quaternion<T> scaled(const Quaternion<T>& q, int k) {
  return Quaternion<T>(std::ldexp(q.w(), k), std::ldexp(q.x(), k), std::ldexp(q.y(), k), std::ldexp(q.z(), k));
}

// =============================================================================================
// A. AttitudeLoop: start, reset and policy at any finite non-zero norm; the zero start
// =============================================================================================

template <class T>
void run_update(AttitudeLoop<T>& loop, int method, int step) {
  const V3<T> w(T(0.3) + T(0.01) * T(step % 7), T(-0.2), T(0.5));  // rad/s
  const T dt = T(1e-2);
  switch (method) {
    case 0:
      loop.update_rate(w, dt);
      break;
    case 1:
      loop.update_nav_rate(w, dt);
      break;
    case 2:
      loop.update_rate_first_order(w, dt);
      break;
    case 3:
      loop.update_increment(V3<T>(w * dt));
      break;
    case 4:
      loop.update_increments(V3<T>(w * dt), V3<T>(w * dt));
      break;
    case 5:
      loop.update_increments(V3<T>(w * dt), V3<T>(w * dt), V3<T>(w * dt));
      break;
    default:
      loop.update_rotation_vector(V3<T>(w * dt));
      break;
  }
}
constexpr int kUpdateMethods = 7;

// Every start norm from 1e-3 to 1e3 (and the fuzzed |q₀|² = 5.25, 7 and |q₀| = 2.457), every
// policy and period, every update method: the loop stays healthy, on the trajectory of the loop
// started from q₀/|q₀|, and unit once the policy has applied (none keeps |q₀|). (Before: |q₀|² = 5.25 reached NaN by
// step 64 under the default policy, |q₀|² = 7 at once, |q₀| = 2.457 with update_nav_rate became unhealthy.)
TYPED_TEST_P(ContractTest, AttitudeLoopIsSafeFromAnyStartNorm) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const LD norms[] = {1e-3L, 1e-2L, 0.5L, 0.999L, 1.001L, 2.457L, std::sqrt(5.25L), std::sqrt(7.0L), 10.0L, 1e3L};
  const Renormalization methods[] = {Renormalization::none, Renormalization::exact, Renormalization::first_order};
  const std::uint32_t periods[] = {1, 8, 64};
  LD worst_norm = 0, worst_angle = 0;
  for (const LD n : norms) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> q0 = (u.template cast<LD>() * n).template cast<T>();
    for (const Renormalization m : methods)
      for (const std::uint32_t every : periods)
        for (int method = 0; method < kUpdateMethods; ++method) {
          AttitudeLoop<T> loop(q0, {m, every});
          AttitudeLoop<T> ref(q0.normalized(), {m, every});
          ASSERT_EQ(loop.attitude(), q0);  // a finite non-zero start is taken as given
          for (int k = 0; k < 200; ++k) {
            run_update(loop, method, k);
            run_update(ref, method, k);
          }
          ASSERT_TRUE(loop.healthy()) << "norm " << double(n) << " policy " << int(m) << " every " << every
                                      << " method " << method;
          // First-order steps grow |q| by θ²/8 ≤ 5.1e-6 per step (θ ≤ 6.4e-3) between corrections:
          // up to `every` (or all 200) steps of it at the end; all other paths stay at rounding.
          const LD steps = m == Renormalization::none ? 200.0L : LD(every);  // (first_order leaves ¾δ²)
          const LD allowed = method == 2 ? steps * 5.2e-6L + LD(tol<T>(64)) : LD(tol<T>(64));
          const LD target = m == Renormalization::none ? LD(q0.norm()) : 1.0L;
          const LD ne = std::fabs(loop.attitude().template cast<LD>().norm() / target - 1);
          EXPECT_LE(ne, allowed) << "norm " << double(n) << " policy " << int(m) << " every " << every << " method "
                                 << method;
          if (method != 2) worst_norm = std::max(worst_norm, ne / LD(tol<T>(1)));
          const LD a = LD(angular_distance(loop.attitude(), ref.attitude()));
          worst_angle = std::max(worst_angle, a / LD(tol<T>(1)));
          EXPECT_LE(a, LD(tol<T>(64)));  // the two starts differ by an ulp; 200 steps of rounding
          loop.reset(q0);
          EXPECT_TRUE(loop.healthy());
          EXPECT_EQ(loop.attitude(), q0);
        }
  }
  std::printf("[ max err ] AttitudeLoop from |q0| in [1e-3, 1e3], | |q| - 1 | after 200 steps %s: %.2Lf eps\n",
              test::scalar_name<T>(), worst_norm);
  std::printf("[ max err ] AttitudeLoop from |q0| in [1e-3, 1e3], angle to the unit start's loop %s: %.2Lf eps\n",
              test::scalar_name<T>(), worst_angle);
}

// Starts at the ends of T's range: the first application of either policy brings them to unit
// (exact: power-of-two rescale of 1/|q|; first_order: its exact fallback); a unit start is kept.
TYPED_TEST_P(ContractTest, AttitudeLoopStartAtTheEndsOfTheRange) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const V3<T> zero = V3<T>::Zero();
  for (const int k : scale_exponents<T>()) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    for (const Renormalization m : {Renormalization::exact, Renormalization::first_order}) {
      AttitudeLoop<T> loop(scaled(u, k), {m, 1});
      ASSERT_TRUE(loop.healthy()) << k;
      loop.update_rate(zero, T(0.01));
      ASSERT_TRUE(loop.healthy()) << k;
      if (k != 0) {
        EXPECT_LE(test::max_abs_diff(loop.attitude(), u), tol<T>(4)) << k;  // q/|q| of 2^k u
      }
    }
  }
  const Quaternion<T> exact(T(0.5), T(-0.5), T(0.5), T(0.5));
  EXPECT_TRUE(bitwise_equal_values(AttitudeLoop<T>(exact).attitude(), exact));
  EXPECT_TRUE(bitwise_equal_values(AttitudeLoop<T>().attitude(), Quaternion<T>::identity()));
}

// Steps that grow the norm a lot between corrections (first-order steps of 2 rad: |q|² doubles
// per step, ×256 before each correction under the default policy) meet the Newton factor's
// divergence (|q|² ≥ 3): the fallback to q/|q| keeps the loop healthy and unit.
TYPED_TEST_P(ContractTest, FirstOrderPolicyFallsBackToExactFarFromUnit) {
  using T = TypeParam;
  const V3<T> w(T(200), T(0), T(0));  // 2 rad per 10 ms step
  for (const std::uint32_t every : {1u, 8u, 20u}) {
    AttitudeLoop<T> loop(Quaternion<T>::identity(), {Renormalization::first_order, every});
    for (int k = 0; k < 1000; ++k) {
      loop.update_rate_first_order(w, T(1e-2));
      ASSERT_TRUE(loop.healthy()) << "every " << every << " step " << k;
    }
    // After the last correction at most `every − 1` steps of growth by √2 each remain.
    EXPECT_LE(LD(loop.attitude().norm()), std::pow(std::sqrt(2.0L), LD(every)) * (1 + LD(tol<T>(64))));
  }
  // The factors themselves, for |q| from 1e-3 to 1e3 and at the ends of T's range.
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  LD worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const LD s = std::pow(10.0L, -3 + 6 * LD(n) / 1999);
    const Quaternion<T> q = (u.template cast<LD>() * s).template cast<T>();
    for (const Renormalization m : {Renormalization::exact, Renormalization::first_order}) {
      const LD e = std::fabs(renormalized(q, m).template cast<LD>().norm() - 1);
      const bool newton = m == Renormalization::first_order && std::fabs(LD(q.squared_norm()) - 1) <= 1.0L / 16;
      // Newton at the bound leaves ¾δ² + ¼δ³ ≤ 3.2e-3 on |q|², ≤ 1.6e-3 on |q|.
      EXPECT_LE(e, newton ? 1.7e-3L : LD(tol<T>(3))) << double(s);
      if (!newton) worst = std::max(worst, e / LD(tol<T>(1)));
    }
  }
  for (const int k : scale_exponents<T>()) {
    const Quaternion<T> q = scaled(test::random_unit_quaternion<T>(rng), k);
    for (const Renormalization m : {Renormalization::exact, Renormalization::first_order}) {
      if (m == Renormalization::first_order && k == 0) continue;
      EXPECT_LE(std::fabs(renormalized(q, m).template cast<LD>().norm() - 1), LD(tol<T>(3))) << k;
    }
  }
  std::printf("[ max err ] renormalized(q, exact / first_order fallback), |q| in [1e-3, 1e3] %s: %.2Lf eps\n",
              test::scalar_name<T>(), worst);
}

// The zero start (and NaN/Inf starts): not an attitude. The loop holds all-NaN and reports
// unhealthy under every policy and update; reset() with a valid attitude recovers. (Before,
// "stays 0" held for some policies and not others: the exact policy made update_increments NaN.)
TYPED_TEST_P(ContractTest, AttitudeLoopZeroStartIsUnhealthy) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const Quaternion<T> bad[] = {Quaternion<T>::zero(), Quaternion<T>(T(1), inf, T(0), T(0)),
                               Quaternion<T>(nan, T(0), T(0), T(0))};
  for (const Quaternion<T>& q0 : bad)
    for (const Renormalization m : {Renormalization::none, Renormalization::exact, Renormalization::first_order})
      for (int method = 0; method < kUpdateMethods; ++method) {
        AttitudeLoop<T> loop(q0, {m, 1});
        EXPECT_FALSE(loop.healthy());
        EXPECT_TRUE(all_nan(loop.attitude()));
        for (int k = 0; k < 10; ++k) run_update(loop, method, k);
        EXPECT_FALSE(loop.healthy());
        EXPECT_TRUE(all_nan(loop.attitude()));
        loop.reset();
        EXPECT_TRUE(loop.healthy());
        EXPECT_EQ(loop.attitude(), Quaternion<T>::identity());
        loop.reset(q0);
        EXPECT_FALSE(loop.healthy());
      }
  // The free step functions keep a zero quaternion zero (every step is a product).
  const V3<T> w(T(0.1), T(0.2), T(0.3));
  EXPECT_EQ(integrate_exponential(Quaternion<T>::zero(), w, T(0.01)).squared_norm(), T(0));
  EXPECT_EQ(integrate_first_order(Quaternion<T>::zero(), w, T(0.01)).squared_norm(), T(0));
}

// =============================================================================================
// B. Valid input: w ≥ 0 up to π, log next to −1, exact slerp end point
// =============================================================================================

// w = cos(θ/2) ≥ 0 for |φ| ≤ π, also where cos rounds negative: the fuzzed double vector (its
// computed |φ| is 3.1415926535897936, one ulp above the rounded π), float's rounded π (above π),
// and random directions at and just below the rounded π. Round trips keep the vector's direction.
TYPED_TEST_P(ContractTest, RotationVectorUpToPiHasNonNegativeW) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T pi = pi_t<T>();
  std::vector<V3<T>> phis;
  if constexpr (std::is_same_v<T, double>)
    phis.push_back(V3<T>(0x1.acef7bb28d375p+0, -0x1.5427f6c722052p+1, -0x1.0107acb1e3babp-7));
  for (int n = 0; n < 20000; ++n) {
    const V3<T> u = test::random_unit_vector<T>(rng);
    const T f = T(1) - T(n % 4) * std::numeric_limits<T>::epsilon();  // π, and 1 – 3 ulps below
    phis.push_back(V3<T>(u * (pi * f)));
  }
  phis.push_back(V3<T>(pi, T(0), T(0)));
  phis.push_back(V3<T>(T(0), -pi, T(0)));
  LD worst = 0;
  for (const V3<T>& phi : phis) {
    const Quaternion<T> q = from_rotation_vector(phi);
    ASSERT_FALSE(std::signbit(q.w())) << phi.transpose();
    EXPECT_TRUE(bitwise_equal_values(exp(Quaternion<T>(T(0), V3<T>(phi / T(2)))), q));  // exp(φ/2) bit for bit
    const V3<T> back = to_rotation_vector(q);
    const LD e = LD((back - phi).norm());
    worst = std::max(worst, e / LD(tol<T>(1)));
    EXPECT_LE(e, LD(tol<T>(8))) << phi.transpose();  // not flipped to −φ
  }
  std::printf("[ max err ] to_rotation_vector(from_rotation_vector(phi)), |phi| at pi %s: %.2Lf eps\n",
              test::scalar_name<T>(), worst);
  if constexpr (std::is_same_v<T, float>) {
    EXPECT_EQ(from_rotation_vector(V3<T>(0x1.921fb6p+1f, 0, 0)).w(), 0.0f);  // was −0x1.777a5cp−25
  }
  // from_axis_angle at ±(rounded π) about any axis.
  for (int n = 0; n < 1000; ++n) {
    const V3<T> u = test::random_vector<T>(rng);
    EXPECT_FALSE(std::signbit(from_axis_angle(u, pi).w()));
    EXPECT_FALSE(std::signbit(from_axis_angle(u, -pi).w()));
  }
}

// log next to −1: the vector part is π along q⃗'s own direction however small q⃗ (it was
// +x·π for |q⃗|² underflowing to 0, and inaccurate for |q⃗|² subnormal); pow and exp∘log agree.
TYPED_TEST_P(ContractTest, LogNextToMinusOneFollowsTheVectorPart) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T pi = pi_t<T>();
  if constexpr (std::is_same_v<T, double>) {
    const Quaternion<T> l = log(Quaternion<T>(-1, -0.0, -0x1.3695e97c19778p-728, -0.0));
    EXPECT_EQ(l, Quaternion<T>(0, 0, -pi, 0));
    EXPECT_TRUE(std::signbit(l.x()) && std::signbit(l.z()));  // (−0, −π, −0): q⃗'s own signs
    EXPECT_EQ(log(Quaternion<T>(-1, 0, 1e-170, 0)), Quaternion<T>(0, 0, pi, 0));
  }
  if constexpr (std::is_same_v<T, float>) {
    EXPECT_EQ(log(Quaternion<T>(-1, 1e-22f, 0, 0)), Quaternion<T>(0, pi, 0, 0));
    EXPECT_EQ(log(Quaternion<T>(-1, 0, 3e-23f, 0)), Quaternion<T>(0, 0, pi, 0));
    EXPECT_LE(test::max_abs_diff(pow(Quaternion<T>(-1, 0, 3e-23f, 0), 0.5f), Quaternion<T>(0, 0, 1, 0)), tol<T>(2));
  }
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits + 1;  // smallest subnormal
  LD worst = 0;
  for (int n = 0; n < 5000; ++n) {
    const V3<T> u = test::random_unit_vector<T>(rng);
    const int k = lo + (n % (-lo - 20));  // |q⃗| from the smallest subnormal to 2^-20
    const V3<T> v(std::ldexp(u.x(), k), std::ldexp(u.y(), k), std::ldexp(u.z(), k));
    if (v.squaredNorm() == T(0) && v.cwiseAbs().maxCoeff() == T(0)) continue;  // the whole vector underflowed
    const Quaternion<T> q(T(-1), v);
    const Quaternion<T> l = log(q);
    // The exact log has scalar ½ln(1 + |v|²) ≈ 0 and vector atan2(|v|, −1) v̂ = (π − |v|) v̂.
    const LD mv = LD(v.cwiseAbs().maxCoeff());
    const V3<LD> vl = v.template cast<LD>() / mv;  // v's direction, computed in long double
    const LD nv = vl.norm() * mv;                  // |v|
    const LD angle = std::atan2(nv, -1.0L);
    const LD e = (l.vec().template cast<LD>() - vl.normalized() * angle).norm();
    worst = std::max(worst, e / LD(tol<T>(1)));
    // Absolute, at |vec| ≈ π (ulp 2ε): atan2 ½ ulp (ε), |q⃗ scaled| by sqrt (≈ ½ε relative, 1.6ε),
    // the quotient and the product (½ ulp each, 2ε): 4.6ε; measured 4.3ε.
    // long double: the reference is computed in the same precision (its own ≈ 2ε): 8ε.
    ASSERT_LE(e, LD(tol<T>(std::is_same_v<T, LD> ? 8 : 6))) << k;
    EXPECT_LE(test::max_abs_diff(exp(l), q), tol<T>(6)) << k;  // the same error through sin/cos
    const V3<LD> half_dir = vl.normalized() * std::sin(angle / 2);
    const LD root_norm = std::pow(1 + nv * nv, 0.25L);  // |q|^½
    const Quaternion<LD> sqrt_q =
        Quaternion<LD>(std::cos(angle / 2), half_dir.x(), half_dir.y(), half_dir.z()) * root_norm;
    EXPECT_LE(test::max_abs_diff(pow(q, T(0.5)).template cast<LD>(), sqrt_q), LD(tol<T>(4))) << k;
  }
  std::printf("[ max err ] log(-1 + tiny v): |vec - pi v_hat| %s: %.2Lf eps\n", test::scalar_name<T>(), worst);
}

// slerp(a, b, 0) is a bit for bit, signed zeros included, for any b.
TYPED_TEST_P(ContractTest, SlerpStartIsBitExact) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  if constexpr (std::is_same_v<T, double>) {
    const Quaternion<T> a(-1, -0x1.5a27f8f53b6d7p-57, -0x1.f664c9cde093ap-62, -0.0);
    EXPECT_TRUE(bitwise_equal_values(slerp(a, a, 0.0), a));
  }
  for (int n = 0; n < 20000; ++n) {
    Quaternion<T> a = test::random_unit_quaternion<T>(rng);
    if (n % 3 == 0) a.data()[1 + n % 3] = -T(0);  // signed zero components
    if (n % 5 == 0) a.z() = T(0) * -a.z();
    const Quaternion<T> b = n % 4 == 0 ? a : (n % 4 == 1 ? Quaternion<T>(-a) : test::random_unit_quaternion<T>(rng));
    ASSERT_TRUE(bitwise_equal_values(slerp(a, b, T(0)), a)) << n;
    ASSERT_TRUE(bitwise_equal_values(slerp(a, b, -T(0)), a)) << n;
  }
}

// =============================================================================================
// C. Scale-freedom at every finite scale (powers of two from the subnormal edge to overflow)
// =============================================================================================

TYPED_TEST_P(ContractTest, RotationReadoutsAreScaleFreeAtEveryScale) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T angle_tol = tol<T>(8);  // atan2 of exactly scaled arguments; a few ε on angles ≤ π
  LD worst = 0;
  for (int n = 0; n < 300; ++n) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
    Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    if (n % 10 == 0) q = p * from_rotation_vector(V3<T>(test::random_unit_vector<T>(rng) * T(1e-3)));  // near
    const AxisAngle<T> aa = to_axis_angle(q);
    const V3<T> rv = to_rotation_vector(q);
    const T ad = angular_distance(p, q);
    for (const int k : scale_exponents<T>()) {
      const Quaternion<T> qs = scaled(q, k);
      const AxisAngle<T> aas = to_axis_angle(qs);
      ASSERT_LE(std::fabs(aas.angle - aa.angle), angle_tol) << k;
      ASSERT_LE((aas.axis - aa.axis).cwiseAbs().maxCoeff(), tol<T>(4)) << k;
      const V3<T> rvs = to_rotation_vector(qs);
      worst = std::max(worst, LD((rvs - rv).cwiseAbs().maxCoeff()) / LD(tol<T>(1)));
      ASSERT_LE((rvs - rv).cwiseAbs().maxCoeff(), angle_tol) << k;
      for (const int j : {k, -k / 2, 0}) {
        const Quaternion<T> ps = scaled(p, j);
        ASSERT_LE(std::fabs(angular_distance(ps, qs) - ad), angle_tol) << k << " " << j;
        ASSERT_TRUE(same_rotation(ps, qs, ad + tol<T>(16)));
        ASSERT_TRUE(same_rotation(qs, Quaternion<T>(-scaled(q, j)), tol<T>(16)));
      }
      for (int s = 0; s < 12; ++s)
        for (const EulerFrame f : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
          const auto seq = static_cast<EulerSequence>(s);
          const V3<T> e = to_euler_angles(q, seq, f), es = to_euler_angles(qs, seq, f);
          ASSERT_LE((e - es).cwiseAbs().maxCoeff(), angle_tol) << k << " " << euler_sequence_name(seq);
        }
      const T l = log(q).w(), ls = log(qs).w();  // ln|qs| = ln|q| + k ln 2
      ASSERT_LE(std::fabs(LD(ls) - (LD(l) + LD(k) * std::log(2.0L))),
                LD(tol<T>(4)) * std::max(1.0L, std::fabs(LD(ls))));
      ASSERT_LE(test::max_abs_diff(Quaternion<T>(0, log(qs).vec()), Quaternion<T>(0, log(q).vec())), angle_tol);
      ASSERT_EQ(pow(qs, T(0)), Quaternion<T>::identity()) << k;  // was NaN (0 · ±Inf) for huge/tiny q
    }
  }
  std::printf("[ max err ] to_rotation_vector(2^k q) - to_rotation_vector(q), all finite k %s: %.2Lf eps\n",
              test::scalar_name<T>(), worst);
  // The fuzzed inputs (double).
  if constexpr (std::is_same_v<T, double>) {
    const Quaternion<T> p(0x1p-512, -0x1.024b5208a5d7fp-561, 0x1.1e83d40e84b01p-559, 0);
    const LD exact =
        2 * std::atan2(std::hypot(LD(p.y()), LD(p.z())), LD(p.w()));  // p.x is 0 after scaling? no: its own
    const LD ref =
        2 * std::atan2(std::sqrt(LD(p.x()) * LD(p.x()) + LD(p.y()) * LD(p.y()) + LD(p.z()) * LD(p.z())) * 0x1p512L,
                       LD(p.w()) * 0x1p512L);
    (void)exact;
    EXPECT_LE(std::fabs(LD(angular_distance(p, Quaternion<T>::identity())) - ref), ref * LD(tol<T>(4)));
    const Quaternion<T> e(-0x1.fdfdf5c5c5c5cp+510, -0x1.fdfdfdfdfdfdfp+510, -0x1.fdfdfdfdfdfdfp+510,
                          -0x1.fdfdfdfdfdfdfp+510);
    const V3<T> a = to_euler_angles(e, EulerSequence::YXZ, EulerFrame::extrinsic);
    const V3<T> b = to_euler_angles(scaled(e, -511), EulerSequence::YXZ, EulerFrame::extrinsic);
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol<T>(4));
    const Quaternion<T> big(0x1.61de55e16104ap+43, 1, 1, -0x1.0bbf3f5af7d7cp+897);
    EXPECT_LE(std::fabs(to_rotation_vector(big).norm() - pi_t<T>()), tol<T>(4));  // was 0
    EXPECT_FALSE(same_rotation(Quaternion<T>(0, 0, 0, 2e-154), Quaternion<T>(2e-154, 0, 0, 0)));
    EXPECT_LE(std::fabs(angular_distance(Quaternion<T>(0, 0, 0, 2e-154), Quaternion<T>(2e-154, 0, 0, 0)) - pi_t<T>()),
              tol<T>(4));
  }
  if constexpr (std::is_same_v<T, float>) {
    EXPECT_FALSE(same_rotation(Quaternion<T>(0, 0, 0, 2e-19f), Quaternion<T>(2e-19f, 0, 0, 0)));
  }
}

// Functions that take vectors and matrices of any length: axis, two vectors, nearest rotation
// and the checked matrix conversion (reflections found at every scale).
TYPED_TEST_P(ContractTest, VectorAndMatrixArgumentsAtEveryScale) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (int n = 0; n < 100; ++n) {
    const V3<T> axis = test::random_unit_vector<T>(rng), a = test::random_vector<T>(rng),
                b = test::random_vector<T>(rng);
    const T angle = T(3) * (T(n) / T(100)) - T(1);
    const Quaternion<T> q_aa = from_axis_angle(axis, angle), q_ab = from_two_vectors(a, b);
    const Quaternion<T> u = test::random_unit_quaternion<T>(rng);
    const Matrix3<T> R = to_rotation_matrix(u);
    const Quaternion<T> q_r = nearest_rotation_quaternion(R);
    for (const int k : scale_exponents<T>()) {
      auto sv = [k](const V3<T>& v) { return V3<T>(std::ldexp(v.x(), k), std::ldexp(v.y(), k), std::ldexp(v.z(), k)); };
      ASSERT_LE(test::max_abs_diff(from_axis_angle(sv(axis), angle), q_aa), tol<T>(2)) << k;
      ASSERT_LE(test::max_abs_diff(from_two_vectors(sv(a), b), q_ab), tol<T>(4)) << k;
      ASSERT_LE(test::max_abs_diff(from_two_vectors(a, sv(b)), q_ab), tol<T>(4)) << k;
      Matrix3<T> Rs;
      for (int i = 0; i < 9; ++i) Rs.data()[i] = std::ldexp(R.data()[i], k);
      ASSERT_LE(test::max_abs_diff(nearest_rotation_quaternion(Rs), q_r), tol<T>(4)) << k;  // exact scaling
      const RotationMatrixCheck<T> c = checked_from_rotation_matrix(Rs);
      if (k != 0) {
        ASSERT_EQ(c.status, RotationMatrixStatus::not_orthonormal) << k;
        ASSERT_TRUE(is_finite(c.quaternion)) << k;
        ASSERT_LE(test::max_abs_diff(c.quaternion, q_r), tol<T>(4)) << k;
      }
      ASSERT_EQ(checked_from_rotation_matrix(Matrix3<T>(-Rs)).status, RotationMatrixStatus::reflection) << k;
    }
  }
  // Fuzzed: an axis whose squared norm underflows (was Inf/NaN).
  if constexpr (std::is_same_v<T, double>) {
    const Quaternion<T> q = from_axis_angle(V3<T>(0x1.ca743f800bbf3p-757, 0, 0), T(1));
    EXPECT_LE(test::max_abs_diff(q, from_axis_angle(V3<T>(1, 0, 0), T(1))), tol<T>(1));
  }
  // not_orthonormal comes with a finite unit quaternion for every matrix with a non-zero entry.
  for (int n = 0; n < 200; ++n) {
    Matrix3<T> m;
    for (int i = 0; i < 9; ++i) m.data()[i] = test::random_vector<T>(rng).x();
    if (m.determinant() < T(0)) m.col(0) = -m.col(0);
    const RotationMatrixCheck<T> c = checked_from_rotation_matrix(m);
    ASSERT_EQ(c.status, RotationMatrixStatus::not_orthonormal);
    ASSERT_TRUE(is_finite(c.quaternion));
    ASSERT_LE(std::fabs(c.quaternion.norm() - T(1)), tol<T>(4));
  }
  const RotationMatrixCheck<T> z = checked_from_rotation_matrix(Matrix3<T>::Zero());
  EXPECT_EQ(z.status, RotationMatrixStatus::not_orthonormal);
  EXPECT_TRUE(all_nan(z.quaternion));  // every rotation is equally near: no answer
}

// exp for any finite vector part; division where |q|² over/underflows.
TYPED_TEST_P(ContractTest, ExpAndDivisionAtTheEndsOfTheRange) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T big = std::sqrt(std::numeric_limits<T>::max()) * T(4);
  for (int n = 0; n < 100; ++n) {
    const V3<T> u = test::random_unit_vector<T>(rng);
    const Quaternion<T> e = exp(Quaternion<T>(T(0), V3<T>(u * big)));
    ASSERT_TRUE(is_finite(e));
    ASSERT_LE(std::fabs(e.norm() - T(1)), tol<T>(4));
    EXPECT_TRUE(bitwise_equal_values(e, from_rotation_vector(V3<T>(u * (big * T(2))))));
  }
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_LE(std::fabs((Quaternion<T>(1e300, 0, 0, 0) / Quaternion<T>(1e200, 0, 0, 0)).w() / 1e100 - 1), tol<T>(2));
    EXPECT_LE(std::fabs(left_divide(Quaternion<T>(1e200, 0, 0, 0), Quaternion<T>(1e300, 0, 0, 0)).w() / 1e100 - 1),
              tol<T>(2));
  }
  LD worst = 0;
  for (int n = 0; n < 200; ++n) {
    const Quaternion<T> p = test::random_quaternion<T>(rng), q = test::random_quaternion<T>(rng);
    const Quaternion<T> r = p / q, l = left_divide(q, p);
    for (const int k : scale_exponents<T>()) {
      const Quaternion<T> rs = scaled(p, k) / scaled(q, k), ls = left_divide(scaled(q, k), scaled(p, k));
      const LD e = LD(std::max(test::max_abs_diff(rs, r), test::max_abs_diff(ls, l))) / LD(r.norm());
      worst = std::max(worst, e / LD(tol<T>(1)));
      ASSERT_LE(e, LD(tol<T>(8))) << k;  // the rescaled product rounds differently: a few ε relative
    }
  }
  std::printf("[ max err ] (2^k p)/(2^k q) - p/q relative, all finite k %s: %.2Lf eps\n", test::scalar_name<T>(),
              worst);
  EXPECT_TRUE(all_nan(Quaternion<T>(1, 2, 3, 4) / Quaternion<T>::zero()));
  EXPECT_TRUE(all_nan(left_divide(Quaternion<T>::zero(), Quaternion<T>(1, 2, 3, 4))));
  const T inf = std::numeric_limits<T>::infinity();
  EXPECT_FALSE(is_finite(Quaternion<T>(1, 2, 3, 4) / Quaternion<T>(inf, 0, 0, 0)));
}

// rotate_points: agrees with rotate where both are finite; a non-finite input is non-finite in
// both (which components are NaN or Inf may differ, as documented).
TYPED_TEST_P(ContractTest, RotatePointsAgreesWithRotateOnFiniteness) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T inf = std::numeric_limits<T>::infinity();
  for (int n = 0; n < 200; ++n) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    Eigen::Matrix<T, 3, 4> P;
    for (int c = 0; c < 4; ++c) P.col(c) = test::random_vector<T>(rng);
    P(n % 3, 1) = (n % 2) ? inf : -inf;
    P(n % 3, 2) = std::numeric_limits<T>::quiet_NaN();
    const Eigen::Matrix<T, 3, 4> R = rotate_points(q, P);
    for (int c = 0; c < 4; ++c) {
      const V3<T> r = rotate(q, V3<T>(P.col(c)));
      const bool fin_r = detail::all_finite(r), fin_p = detail::all_finite(V3<T>(R.col(c)));
      ASSERT_EQ(fin_r, fin_p) << c;
      if (fin_r) {
        ASSERT_LE((r - R.col(c)).cwiseAbs().maxCoeff(), tol<T>(8) * P.col(c).norm());
      }
    }
  }
}

// =============================================================================================
// D. Bad input
// =============================================================================================

TYPED_TEST_P(ContractTest, IsApproxAtEveryScaleAndForBadInput) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const Quaternion<T> z = Quaternion<T>::zero();
  EXPECT_TRUE(z.is_approx(z));
  const T tiny = std::numeric_limits<T>::denorm_min();
  EXPECT_FALSE(Quaternion<T>(tiny, 0, 0, 0).is_approx(z));  // "true only if both are zero"
  EXPECT_FALSE(z.is_approx(Quaternion<T>(0, 0, tiny, 0)));
  EXPECT_FALSE(Quaternion<T>(std::numeric_limits<T>::min(), 0, 0, 0).is_approx(z, T(1e30)));
  if constexpr (std::is_same_v<T, double>) {
    EXPECT_FALSE(Quaternion<T>(0x1.a2dfd25e9825ap-1011, 0, 0, 0).is_approx(z));
  }
  for (const Quaternion<T>& b :
       {Quaternion<T>(inf, 0, 0, 0), Quaternion<T>(1, nan, 0, 0), Quaternion<T>(1, 0, 0, -inf)}) {
    EXPECT_FALSE(b.is_approx(b));
    EXPECT_FALSE(b.is_approx(Quaternion<T>()));
    EXPECT_FALSE(Quaternion<T>().is_approx(b, inf));
  }
  // Very different magnitudes (was true: both squares underflowed to 0).
  const int lo = std::numeric_limits<T>::min_exponent;
  EXPECT_FALSE(
      scaled(Quaternion<T>(1, 0, 0, 0), lo / 2 - 20).is_approx(scaled(Quaternion<T>(1, 0, 0, 0), lo / 2 + 10)));
  // The relative definition at every scale: |p − q| against tol·min(|p|, |q|), just inside and outside.
  for (int n = 0; n < 500; ++n) {
    const Quaternion<T> p = test::random_unit_quaternion<T>(rng);
    const Quaternion<T> dq = test::random_unit_quaternion<T>(rng);
    const T t = T(1e-3);
    const Quaternion<T> inside = p + dq * (t * T(0.9)), outside = p + dq * (t * T(1.2));
    for (const int k : scale_exponents<T>()) {
      ASSERT_TRUE(scaled(p, k).is_approx(scaled(inside, k), t)) << k;
      ASSERT_FALSE(scaled(p, k).is_approx(scaled(outside, k), t)) << k;
      ASSERT_TRUE(scaled(p, k).is_approx(scaled(p, k), T(0))) << k;
    }
  }
}

TYPED_TEST_P(ContractTest, BadInputResults) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  // canonical with a NaN: decided by the components before the NaN (documented), still NaN.
  const Quaternion<T> c1 = canonical(Quaternion<T>(T(-1), nan, T(2), T(0)));
  EXPECT_EQ(c1.w(), T(1));
  EXPECT_TRUE(std::isnan(c1.x()));
  EXPECT_EQ(c1.y(), T(-2));
  const Quaternion<T> c2 = canonical(Quaternion<T>(nan, T(-1), T(2), T(0)));
  EXPECT_TRUE(std::isnan(c2.w()));
  EXPECT_EQ(c2.x(), T(-1));  // a NaN w: as it is
  // log: an Inf or NaN component gives all-NaN; zero gives (−Inf, 0, 0, 0); tiny q is finite.
  // ±Inf w with finite q⃗: the limits (log: +Inf and angle 0 or π; rotation vector 0).
  EXPECT_EQ(log(Quaternion<T>(inf, 0, 0, 0)), Quaternion<T>(inf, 0, 0, 0));
  EXPECT_EQ(log(Quaternion<T>(-inf, 0, 0, 0)), Quaternion<T>(inf, pi_t<T>(), 0, 0));
  EXPECT_EQ(log(Quaternion<T>(-inf, 0, 2, 0)), Quaternion<T>(inf, 0, pi_t<T>(), 0));
  EXPECT_EQ(to_rotation_vector(Quaternion<T>(inf, 1, 0, 0)), V3<T>::Zero());
  EXPECT_EQ(to_rotation_vector(Quaternion<T>(-inf, 1, 0, 0)), V3<T>::Zero());
  for (const Quaternion<T>& b :
       {Quaternion<T>(1, inf, 0, 0), Quaternion<T>(-inf, 0, -inf, 0), Quaternion<T>(1, 0, inf, 0),
        Quaternion<T>(nan, 0, 0, 0), Quaternion<T>(1, 0, 0, nan)}) {
    EXPECT_TRUE(all_nan(log(b)));                 // decided: all-NaN for NaN anywhere or Inf in q⃗
    EXPECT_TRUE(all_nan(to_rotation_vector(b)));  // the same
    EXPECT_TRUE(std::isnan(angular_distance(b, Quaternion<T>())));
    EXPECT_TRUE(std::isnan(angular_distance(Quaternion<T>(), b)));
    EXPECT_FALSE(same_rotation(b, Quaternion<T>()));
  }
  EXPECT_TRUE(std::isnan(angular_distance(Quaternion<T>(inf, 0, 0, 0), Quaternion<T>())));  // was π/2 for Inf
  EXPECT_FALSE(same_rotation(Quaternion<T>(inf, 0, 0, 0), Quaternion<T>(inf, 0, 0, 0)));
  const Quaternion<T> l0 = log(Quaternion<T>::zero());
  EXPECT_EQ(l0.w(), -inf);
  EXPECT_EQ(l0.vec(), V3<T>::Zero());
  EXPECT_TRUE(all_nan(to_rotation_vector(Quaternion<T>::zero())));
  EXPECT_EQ(angular_distance(Quaternion<T>::zero(), Quaternion<T>()), T(0));
  EXPECT_FALSE(same_rotation(Quaternion<T>::zero(), Quaternion<T>::zero()));
  const T d = std::numeric_limits<T>::denorm_min();
  const Quaternion<T> lt = log(Quaternion<T>(d, d, T(0), T(0)));  // |q| = √2 · denorm_min
  EXPECT_TRUE(is_finite(lt));
  const LD expected = std::log(std::sqrt(2.0L)) + std::log(LD(d));
  EXPECT_LE(std::fabs(LD(lt.w()) - expected), std::fabs(expected) * LD(tol<T>(2)));
  EXPECT_LE(std::fabs(lt.x() - pi_t<T>() / T(4)), tol<T>(2));
  // The branch cut stays: (ln|w|, π, 0, 0), also at huge |w|.
  EXPECT_EQ(log(Quaternion<T>(-1, 0, 0, 0)), Quaternion<T>(0, pi_t<T>(), 0, 0));
  const Quaternion<T> lb = log(Quaternion<T>(-std::numeric_limits<T>::max(), 0, 0, 0));
  EXPECT_EQ(lb.x(), pi_t<T>());
  EXPECT_LE(std::fabs(LD(lb.w()) - std::log(LD(std::numeric_limits<T>::max()))), LD(tol<T>(4)) * std::fabs(LD(lb.w())));
  // pow(zero, 0) stays NaN (0 · ln 0).
  EXPECT_TRUE(std::isnan(pow(Quaternion<T>::zero(), T(0)).w()));
}

REGISTER_TYPED_TEST_SUITE_P(ContractTest, AttitudeLoopIsSafeFromAnyStartNorm, AttitudeLoopStartAtTheEndsOfTheRange,
                            FirstOrderPolicyFallsBackToExactFarFromUnit, AttitudeLoopZeroStartIsUnhealthy,
                            RotationVectorUpToPiHasNonNegativeW, LogNextToMinusOneFollowsTheVectorPart,
                            SlerpStartIsBitExact, RotationReadoutsAreScaleFreeAtEveryScale,
                            VectorAndMatrixArgumentsAtEveryScale, ExpAndDivisionAtTheEndsOfTheRange,
                            RotatePointsAgreesWithRotateOnFiniteness, IsApproxAtEveryScaleAndForBadInput,
                            BadInputResults);

}  // namespace
}  // namespace hamilton
