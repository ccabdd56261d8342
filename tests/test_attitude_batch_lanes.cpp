// AttitudeBatch / AttitudeBatchView lane by lane against independent AttitudeLoops, from any start
// (issue 17, points 1-5): the scalar step runs each marked lane once (coning increments at the
// polynomial's limit), first_order's exact fallback and the rescaled 1/|q| (far-from-unit, huge
// and tiny starts), zero attitudes, the q0 kept by the constructor, the rates-only view type, and
// updating slices equals updating the whole view. The randomized property test mixes all of
// these in thousands of cases (seed printed: HAMILTON_TEST_SEED).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_batch.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "test_support.hpp"

namespace hamilton::test {
namespace {

template <class T>
class AttitudeBatchLanes : public ::testing::Test {};
TYPED_TEST_SUITE(AttitudeBatchLanes, ScalarTypes, ScalarNames);

const RenormalizationPolicy kLanePolicies[] = {
    {Renormalization::none, 1},        {Renormalization::exact, 1}, {Renormalization::exact, 3},
    {Renormalization::first_order, 1}, {Renormalization::first_order, 8},
};

template <class T>
T nan_value() {
  return std::numeric_limits<T>::quiet_NaN();
}

/// Component-wise: both NaN, or both Inf of one sign, or |a − b| ≤ k ε · max(1, |b|∞) (relative
/// for the huge starts that the none policy keeps).
template <class T>
bool lanes_agree(const Quaternion<T>& batch, const Quaternion<T>& loop, double k) {
  using std::abs;
  using std::isnan;
  T scale(1);
  for (int c = 0; c < 4; ++c)
    if (std::isfinite(loop.data()[c])) scale = std::max(scale, T(abs(loop.data()[c])));
  for (int c = 0; c < 4; ++c) {
    const T a = batch.data()[c], b = loop.data()[c];
    if (isnan(a) || isnan(b)) {
      if (isnan(a) != isnan(b)) return false;
    } else if (!(a == b) && !(abs(a - b) <= tol<T>(k) * scale)) {
      return false;
    }
  }
  return true;
}

// Point 1, the reproducer: lane 0's raw increment c has |c|² just above double's polynomial
// limit, its coning-corrected φ = c + (1/12) o × c just below; lane 1 (1.0 rad, or NaN) makes the
// call take the scalar step. Lane 0 must take one step, AttitudeLoop's (0.200 rad), not two.
TEST(AttitudeBatchLanesDouble, ConingIncrementAtTheLimitIsSteppedOnce) {
  const Vector3<double> o(-0x1.7fe1d5b00572p-48, -0x1.71f144abc6c43p-52, 0x1.d8aec76e92243p-47),
      c(0x1.2284ee8776ffbp-3, 0x1.fadee10a73fc8p-5, 0x1.0372bb3d5e646p-3);
  for (const double other : {1.0, std::numeric_limits<double>::quiet_NaN()}) {
    double w[2] = {1, 1}, x[2] = {}, y[2] = {}, z[2] = {}, px[2] = {o.x(), 0}, py[2] = {o.y(), 0}, pz[2] = {o.z(), 0};
    AttitudeBatchView<double> v(w, x, y, z, px, py, pz, 2, {Renormalization::none, 1});
    double dx[2] = {c.x(), other}, dy[2] = {c.y(), 0}, dz[2] = {c.z(), 0};
    v.update_increments(dx, dy, dz);
    // AttitudeLoop's step from the identity with previous increment o.
    const Quaternion<double> loop = apply_rotation_vector(Quaternion<double>::identity(), coning_one_plus_previous(o, c));
    EXPECT_NEAR(2.0 * std::acos(std::min(1.0, std::abs(v.attitude(0).w()))), 0.2, 1e-3) << other;
    EXPECT_TRUE(lanes_agree(v.attitude(0), loop, 4)) << other;  // a few ε: one step, FMA contraction aside
    EXPECT_EQ(px[0], c.x());
    EXPECT_EQ(py[0], c.y());
    EXPECT_EQ(pz[0], c.z());
  }
}

// Point 2: the figures, per type (1e200 is beyond float: a start whose |q|² overflows).
TYPED_TEST(AttitudeBatchLanes, FarFromUnitStartsFollowAttitudeLoopUnderEveryPolicy) {
  using T = TypeParam;
  using std::sqrt;
  const T huge = T(4) * sqrt(std::numeric_limits<T>::max());     // |q|² overflows
  const T tiny = sqrt(std::numeric_limits<T>::min()) / T(4);     // |q|² underflows
  const T zero_rates[4] = {T(0), T(0), T(0), T(0)};
  for (const T s : {T(3), T(2), T(1e-3), huge, tiny, std::numeric_limits<T>::max() / T(4)}) {
    for (const auto& policy : kLanePolicies) {
      AttitudeBatch<T> batch(4, Quaternion<T>(s, T(0), T(0), T(0)), policy);
      AttitudeLoop<T> loop(Quaternion<T>(s, T(0), T(0), T(0)), policy);
      for (int k = 1; k <= 64; ++k) {
        batch.update_rates(zero_rates, zero_rates, zero_rates, T(1e-3));
        loop.update_rate(Vector3<T>::Zero(), T(1e-3));
        for (std::size_t i = 0; i < 4; ++i)
          ASSERT_TRUE(lanes_agree(batch.attitude(i), loop.attitude(), 4))  // zero rates: same operations
              << "s " << static_cast<double>(s) << " step " << k << " method " << int(policy.method) << " every "
              << policy.every << ": " << batch.attitude(i) << " vs " << loop.attitude();
      }
      if (policy.method != Renormalization::none) {
        EXPECT_NEAR(static_cast<double>(batch.attitude(0).w()), 1.0, 1e-3);  // positive, unit: no sign flip
      }
    }
  }
}

// Point 3: a zero attitude in a view is AttitudeLoop's zero start: all-NaN, from the first update,
// under every policy; the other lanes (vector pass and scalar tail) are unaffected.
TYPED_TEST(AttitudeBatchLanes, ZeroAttitudeInAViewTurnsAllNan) {
  using T = TypeParam;
  constexpr std::size_t n = 19;
  for (const auto& policy : kLanePolicies) {
    std::vector<T> w(n, T(1)), x(n, T(0)), y(n, T(0)), z(n, T(0)), px(n, T(0)), py(n, T(0)), pz(n, T(0));
    w[3] = T(0), w[n - 1] = T(-0.0);  // one in a vector chunk, one in the scalar tail
    AttitudeBatchView<T> v(w.data(), x.data(), y.data(), z.data(), px.data(), py.data(), pz.data(), n, policy);
    const std::vector<T> d(n, T(1e-3));
    v.update_increments(d.data(), d.data(), d.data());
    AttitudeLoop<T> zero(Quaternion<T>::zero(), policy), unit(Quaternion<T>::identity(), policy);
    zero.update_increment(Vector3<T>::Constant(T(1e-3)));
    unit.update_increment(Vector3<T>::Constant(T(1e-3)));
    EXPECT_FALSE(zero.healthy());
    for (std::size_t i = 0; i < n; ++i) {
      const Quaternion<T> q = v.attitude(i);
      if (i == 3 || i == n - 1) {
        for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isnan(q.data()[c])) << i;
      } else {
        EXPECT_TRUE(lanes_agree(q, unit.attitude(), 4)) << i;
      }
    }
    // A rates-only view too.
    for (auto* a : {&w, &x, &y, &z}) std::fill(a->begin(), a->end(), T(0));
    AttitudeRateBatchView<T> r(w.data(), x.data(), y.data(), z.data(), n, policy);
    r.update_rates(d.data(), d.data(), d.data(), T(1e-3));
    for (std::size_t i = 0; i < n; ++i) EXPECT_FALSE(is_finite(r.attitude(i))) << i;
  }
  // The owning batch: zero start and set_attitude(zero) are all-NaN at once, as AttitudeLoop's
  // constructor and reset().
  AttitudeBatch<T> batch(3, Quaternion<T>::zero());
  EXPECT_FALSE(is_finite(batch.attitude(0)));
  AttitudeBatch<T> other(3);
  other.set_attitude(1, Quaternion<T>::zero());
  EXPECT_FALSE(is_finite(other.attitude(1)));
  EXPECT_EQ(other.attitude(0), Quaternion<T>::identity());
}

// Point 4: AttitudeBatch(n, q0) keeps q0 as AttitudeLoop(q0) does (not normalised; the policy
// pulls it to 1 at its first application).
TYPED_TEST(AttitudeBatchLanes, ConstructorKeepsQ0AsAttitudeLoop) {
  using T = TypeParam;
  const Quaternion<T> q0(T(1.5), T(-0.5), T(0.25), T(2));
  for (const auto& policy : kLanePolicies) {
    AttitudeBatch<T> batch(5, q0, policy);
    const AttitudeLoop<T> loop(q0, policy);
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(batch.attitude(i), loop.attitude());
      EXPECT_EQ(batch.attitude(i), q0);
    }
  }
}

// Point 5: the kind of view is in its type (the misuse, update_increments on a rates-only view,
// is a compile error: tests/consumer/compile_fail, case batch_rates_view_update_increments).
TEST(AttitudeBatchLanesDouble, ViewKindsAndDeduction) {
  double w[3] = {1, 1, 1}, x[3] = {}, y[3] = {}, z[3] = {}, px[3] = {}, py[3] = {}, pz[3] = {};
  AttitudeBatchView rates(w, x, y, z, 3);
  AttitudeBatchView full(w, x, y, z, px, py, pz, 3);
  static_assert(std::is_same_v<decltype(rates), AttitudeRateBatchView<double>>);
  static_assert(std::is_same_v<decltype(full), AttitudeBatchView<double>>);
  static_assert(std::is_same_v<decltype(rates.slice(0, 1)), AttitudeRateBatchView<double>>);
  const double r[3] = {0.1, 0.2, 0.3};
  rates.update_rates(r, r, r, 1e-3);
  full.update_increments(r, r, r);
  EXPECT_TRUE(is_finite(full.attitude(2)));
  EXPECT_EQ(px[2], 0.3);
}

// --- The randomized property test -----------------------------------------------------------

/// A start attitude of one of the kinds of the property test.
template <class T>
Quaternion<T> random_start(std::mt19937_64& rng) {
  using std::sqrt;
  const Quaternion<T> u = random_unit_quaternion<T>(rng);
  switch (std::uniform_int_distribution<int>(0, 11)(rng)) {
    case 0:
      return Quaternion<T>::zero();
    case 1:
      return u * (T(4) * sqrt(std::numeric_limits<T>::max()));  // |q|² overflows
    case 2:
      return u * (sqrt(std::numeric_limits<T>::min()) / T(4));  // |q|² underflows
    case 3:
      return u * T(1e3);
    case 4:
      return u * T(1e-3);
    case 5:
      return u * T(3);  // first_order's fallback
    case 6:
      return u * T(1.2);  // | |q|² − 1 | between 1/32 and 1/16: first_order's Newton step, scalar step
    default:
      return u * static_cast<T>(1.0 + 1e-4 * std::normal_distribution<double>(0.0, 1.0)(rng));
  }
}

/// A rotation vector for one lane and step: mostly gyro-sized, some with θ² = limit·(1 + δ) for
/// δ = ±1e-6 or a few ε (the polynomial's boundary), some large (beyond π), a few NaN.
template <class T>
Vector3<T> random_step(std::mt19937_64& rng) {
  const int kind = std::uniform_int_distribution<int>(0, 19)(rng);
  const Vector3<T> axis = random_unit_vector<T>(rng);
  if (kind == 0) return Vector3<T>(nan_value<T>(), T(0), T(0));
  if (kind <= 2) return axis * static_cast<T>(std::uniform_real_distribution<double>(0.5, 4.0)(rng));
  if (kind <= 7) {
    const auto limit = static_cast<long double>(detail::HalfAngleSeriesLimit<T>::value);
    const long double deltas[] = {1e-6L, -1e-6L, 0.0L};
    long double delta = deltas[std::uniform_int_distribution<int>(0, 2)(rng)];
    delta += static_cast<long double>(std::uniform_int_distribution<int>(-8, 8)(rng)) *
             static_cast<long double>(eps<T>());
    const long double theta = std::sqrt(limit * (1.0L + delta));
    return (axis.template cast<long double>() * theta).template cast<T>();
  }
  return random_vector<T>(rng, 0.02);
}

struct LaneStats {
  int cases = 0;
  long compared = 0;
  long failures = 0;
};

// One case: n lanes (1-40: every vector width's chunks and tail), a random policy, rates or
// increments, up to 16 updates, against n AttitudeLoops and against the same arrays updated
// through 1-4 kept slices.
template <class T>
void property_case(std::mt19937_64& rng, LaneStats& stats) {
  const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 40)(rng);
  const RenormalizationPolicy policy = kLanePolicies[std::uniform_int_distribution<int>(0, 4)(rng)];
  const bool coning = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  const int steps = std::uniform_int_distribution<int>(1, 16)(rng);
  const T dt = T(1e-2);
  std::vector<T> w(n), x(n), y(n), z(n), px(n, T(0)), py(n, T(0)), pz(n, T(0));
  std::vector<AttitudeLoop<T>> loops;
  for (std::size_t i = 0; i < n; ++i) {
    const Quaternion<T> q0 = random_start<T>(rng);
    loops.emplace_back(q0, policy);
    w[i] = q0.w(), x[i] = q0.x(), y[i] = q0.y(), z[i] = q0.z();  // as given: a zero stays in the view
  }
  std::vector<T> sw = w, sx = x, sy = y, sz = z, spx = px, spy = py, spz = pz;
  AttitudeBatchView<T> whole(w.data(), x.data(), y.data(), z.data(), px.data(), py.data(), pz.data(), n, policy);
  AttitudeBatchView<T> split(sw.data(), sx.data(), sy.data(), sz.data(), spx.data(), spy.data(), spz.data(), n, policy);
  std::vector<AttitudeBatchView<T>> slices;
  std::vector<std::size_t> starts;
  for (std::size_t b = 0; b < n;) {
    const std::size_t count = std::min(n - b, std::uniform_int_distribution<std::size_t>(1, 17)(rng));
    slices.push_back(split.slice(b, count));
    starts.push_back(b);
    b += count;
  }
  std::vector<T> ax(n), ay(n), az(n);
  for (int s = 0; s < steps; ++s) {
    for (std::size_t i = 0; i < n; ++i) {
      Vector3<T> v = random_step<T>(rng);
      if (!coning) v /= dt;  // a rate: ω dt at the boundary to rounding
      ax[i] = v.x(), ay[i] = v.y(), az[i] = v.z();
    }
    if (coning) {
      whole.update_increments(ax.data(), ay.data(), az.data());
      for (std::size_t k = 0; k < slices.size(); ++k)
        slices[k].update_increments(ax.data() + starts[k], ay.data() + starts[k], az.data() + starts[k]);
    } else {
      whole.update_rates(ax.data(), ay.data(), az.data(), dt);
      for (std::size_t k = 0; k < slices.size(); ++k)
        slices[k].update_rates(ax.data() + starts[k], ay.data() + starts[k], az.data() + starts[k], dt);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3<T> v(ax[i], ay[i], az[i]);
      if (coning) {
        loops[i].update_increment(v);
      } else {
        loops[i].update_rate(v, dt);
      }
      ++stats.compared;
      // Against AttitudeLoop: without FMA contraction the same operations in the same order
      // (bit for bit); a compiler that contracts a·b + c in one and not in the other changes a
      // step by ~1 ε, a random walk over ≤ 16 steps, and may pick the other branch of the
      // polynomial's limit for a lane at it (both within an ulp): 16 ε, as test_attitude_batch.
      const bool loop_ok = lanes_agree(whole.attitude(i), loops[i].attitude(), 16);
      // Slices against the whole view: the same lane takes the same decisions; only vector pass
      // against scalar tail differ, by contraction alone (bit for bit without FMA): 16 ε.
      const bool slice_ok = lanes_agree(split.attitude(i), whole.attitude(i), 16);
      if (!loop_ok || !slice_ok) {
        if (++stats.failures <= 5) {
          ADD_FAILURE() << "lane " << i << " of " << n << ", step " << s << ", coning " << coning << ", method "
                        << int(policy.method) << " every " << policy.every << ": batch " << whole.attitude(i)
                        << ", AttitudeLoop " << loops[i].attitude() << ", slices " << split.attitude(i);
        }
      }
      if (coning) {  // the previous increment is this step's, in every lane
        EXPECT_TRUE((px[i] == ax[i] || (std::isnan(px[i]) && std::isnan(ax[i]))) && py[i] == ay[i] && pz[i] == az[i]);
      }
    }
  }
  ++stats.cases;
}

TYPED_TEST(AttitudeBatchLanes, LanesEqualIndependentAttitudeLoopsFromAnyStart) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  LaneStats stats;
  const int cases = std::max(200, kRandomCases / 25);  // 4000 cases, ~ 1.4e5 lane updates
  for (int c = 0; c < cases; ++c) property_case<T>(rng, stats);
  std::printf("[ lanes   ] %s: %d cases, %ld lane updates vs AttitudeLoop and slices, %ld differ\n", scalar_name<T>(),
              stats.cases, stats.compared, stats.failures);
  EXPECT_EQ(stats.failures, 0);
}

}  // namespace
}  // namespace hamilton::test
