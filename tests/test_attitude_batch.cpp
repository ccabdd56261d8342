// AttitudeBatch / AttitudeBatchView (attitude_batch.hpp) against the scalar AttitudeLoop fed the
// same samples: every policy, rates and coning-compensated increments, batch sizes that are not
// multiples of the vector width, steps inside and outside the polynomial's range, views and
// slices, NaN isolation. Lane-by-lane checks from any start (issue 17): test_attitude_batch_lanes.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_batch.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "test_support.hpp"

namespace hamilton::test {
namespace {

template <class T>
class AttitudeBatchTest : public ::testing::Test {};
TYPED_TEST_SUITE(AttitudeBatchTest, ScalarTypes, ScalarNames);

const RenormalizationPolicy kPolicies[] = {
    {Renormalization::none, 1},        {Renormalization::exact, 1},       {Renormalization::exact, 3},
    {Renormalization::first_order, 1}, {Renormalization::first_order, 8}, {Renormalization::first_order, 0},
};

template <class T>
T max_component_error(const Quaternion<T>& a, const Quaternion<T>& b) {
  using std::abs;
  T e(0);
  for (int k = 0; k < 4; ++k) e = std::max(e, abs(a.data()[k] - b.data()[k]));
  return e;
}

/// Random per-axis samples: mostly gyro-sized (|x| ≤ small), every 7th element large (outside
/// the polynomial's range: the scalar fix-up pass).
template <class T>
std::vector<T> samples(std::mt19937_64& rng, std::size_t n, double small, double large) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<T> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<T>(u(rng) * (i % 7 == 3 ? large : small));
  return v;
}

// Worst difference from AttitudeLoop over 30 updates of 67 attitudes (67: no multiple of any
// vector width, so every build runs the vector pass, the scalar tail and the fix-up pass).
// Tolerance: without FMA contraction the batch performs AttitudeLoop's operations in its order
// and the results are identical; a compiler that contracts a·b + c into FMAs in one of the two
// and not in the other changes each step's rounding by ~1 ε, a random walk over 30 steps
// (measured ≤ 6 ε with g++ -O3 -march=native): 16 ε.
template <class T, bool kConing>
T worst_difference(const RenormalizationPolicy& policy, std::mt19937_64& rng) {
  constexpr std::size_t n = 67;
  constexpr int steps = 30;
  const T dt = T(1e-3);
  std::vector<T> w(n), x(n), y(n), z(n), px(n, T(0)), py(n, T(0)), pz(n, T(0));
  std::vector<AttitudeLoop<T>> loops;
  std::normal_distribution<double> nd(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    // Unit and slightly non-unit starts, kept as given by AttitudeLoop (its policy pulls them
    // to 1) and by the batch, which starts from the loop's attitude.
    Quaternion<T> q = random_unit_quaternion<T>(rng);
    if (i % 5 == 1) q = q * static_cast<T>(1.0 + 1e-3 * nd(rng));
    loops.emplace_back(q, policy);
    const Quaternion<T>& q0 = loops.back().attitude();
    w[i] = q0.w(), x[i] = q0.x(), y[i] = q0.y(), z[i] = q0.z();
  }
  AttitudeBatchView<T> batch(w.data(), x.data(), y.data(), z.data(), px.data(), py.data(), pz.data(), n, policy);
  T worst(0);
  for (int s = 0; s < steps; ++s) {
    const auto ax = kConing ? samples<T>(rng, n, 0.01, 1.5) : samples<T>(rng, n, 5.0, 1500.0);
    const auto ay = kConing ? samples<T>(rng, n, 0.01, 1.5) : samples<T>(rng, n, 5.0, 1500.0);
    const auto az = kConing ? samples<T>(rng, n, 0.01, 1.5) : samples<T>(rng, n, 5.0, 1500.0);
    if constexpr (kConing) {
      batch.update_increments(ax.data(), ay.data(), az.data());
    } else {
      batch.update_rates(ax.data(), ay.data(), az.data(), dt);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vector3<T> v(ax[i], ay[i], az[i]);
      if constexpr (kConing) {
        loops[i].update_increment(v);
      } else {
        loops[i].update_rate(v, dt);
      }
      worst = std::max(worst, max_component_error(batch.attitude(i), loops[i].attitude()));
    }
  }
  return worst;
}

TYPED_TEST(AttitudeBatchTest, RatesEqualAttitudeLoopForEveryPolicy) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  T worst(0);
  for (const auto& policy : kPolicies) worst = std::max(worst, worst_difference<T, false>(policy, rng));
  std::printf("[ max err ] batch update_rates vs AttitudeLoop::update_rate %s: %.3g eps\n", scalar_name<T>(),
              static_cast<double>(worst / eps<T>()));
  EXPECT_LE(worst, tol<T>(16));
}

TYPED_TEST(AttitudeBatchTest, IncrementsEqualAttitudeLoopForEveryPolicy) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  T worst(0);
  for (const auto& policy : kPolicies) worst = std::max(worst, worst_difference<T, true>(policy, rng));
  std::printf("[ max err ] batch update_increments vs AttitudeLoop::update_increment %s: %.3g eps\n",
              scalar_name<T>(), static_cast<double>(worst / eps<T>()));
  EXPECT_LE(worst, tol<T>(16));  // as for the rates
}

TYPED_TEST(AttitudeBatchTest, OwningBatchSlicesAndMatrixInputAgree) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  constexpr std::size_t n = 41;
  const Quaternion<T> q0 = random_unit_quaternion<T>(rng);
  AttitudeBatch<T> owning(n, q0);
  AttitudeBatch<T> sliced(n, q0);
  Eigen::Matrix<T, Eigen::Dynamic, 3> rates(n, 3);
  // Two threads over contiguous ranges [0, 17) and [17, n), each with its own slice, kept for
  // the whole run so that each counts its updates for the policy (every 8: due twice).
  AttitudeBatchView<T> all = sliced.view();
  AttitudeBatchView<T> lo = all.slice(0, 17), hi = all.slice(17, n - 17);
  for (int s = 0; s < 20; ++s) {
    for (std::size_t i = 0; i < n; ++i) rates.row(static_cast<Eigen::Index>(i)) = random_vector<T>(rng, 3.0).transpose();
    owning.update_rates(rates, T(1e-3));
    std::thread t([&] { lo.update_rates(rates.col(0).data(), rates.col(1).data(), rates.col(2).data(), T(1e-3)); });
    hi.update_rates(rates.col(0).data() + 17, rates.col(1).data() + 17, rates.col(2).data() + 17, T(1e-3));
    t.join();
  }
  // The same operations per lane, bit for bit; except that a lane in the scalar tail of a slice
  // and in a vector chunk of the whole (or the reverse) may differ where the compiler contracts
  // the two differently into FMAs (-march=native), ~1 ε per step, a random walk over 20: 16 ε.
  for (std::size_t i = 0; i < n; ++i) {
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__aarch64__)
    EXPECT_TRUE(owning.attitude(i).is_approx(sliced.attitude(i), tol<T>(16))) << i;
#else
    EXPECT_EQ(owning.attitude(i), sliced.attitude(i)) << i;
#endif
  }
  // A copy owns its arrays.
  AttitudeBatch<T> copy = owning;
  copy.set_attitude(0, Quaternion<T>::zero());
  EXPECT_NE(copy.attitude(0), owning.attitude(0));
  EXPECT_EQ(copy.attitude(1), owning.attitude(1));
  EXPECT_EQ(copy.size(), n);
}

TYPED_TEST(AttitudeBatchTest, NanInputStaysInItsAttitude) {
  using T = TypeParam;
  constexpr std::size_t n = 19;
  AttitudeBatch<T> batch(n, Quaternion<T>::identity(), RenormalizationPolicy{Renormalization::exact, 1});
  std::vector<T> wx(n, T(0.1)), wy(n, T(-0.2)), wz(n, T(0.3));
  wy[5] = std::numeric_limits<T>::quiet_NaN();
  wz[11] = std::numeric_limits<T>::infinity();
  for (int s = 0; s < 3; ++s) batch.update_rates(wx.data(), wy.data(), wz.data(), T(1e-3));
  AttitudeLoop<T> loop(Quaternion<T>::identity(), RenormalizationPolicy{Renormalization::exact, 1});
  for (int s = 0; s < 3; ++s) loop.update_rate(Vector3<T>(T(0.1), T(-0.2), T(0.3)), T(1e-3));
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 5 || i == 11) {
      EXPECT_FALSE(is_finite(batch.attitude(i))) << i;
    } else {
      EXPECT_TRUE(batch.attitude(i).is_approx(loop.attitude(), tol<T>(16))) << i;
    }
  }
}

TYPED_TEST(AttitudeBatchTest, EmptyBatchIsANoOp) {
  using T = TypeParam;
  AttitudeBatch<T> batch(0);
  batch.update_rates(static_cast<const T*>(nullptr), nullptr, nullptr, T(1e-3));
  batch.update_increments(static_cast<const T*>(nullptr), nullptr, nullptr);
  EXPECT_EQ(batch.size(), 0u);
}

}  // namespace
}  // namespace hamilton::test
