// attitude_filter.hpp, the filter in every scalar type: its nominal attitude is the
// AttitudeLoop's bit for bit (the 3-state filter against the 6-state filter's attitude block is in
// test_attitude_filter_fixed_bias.cpp: each filter instantiation costs seconds of compile time).
#include <gtest/gtest.h>

#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/attitude_filter.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::tol;

static_assert(std::is_trivially_copyable_v<AttitudeFilter<double>>);
static_assert(std::is_trivially_copyable_v<AttitudeFilter<float, GyroBias::fixed>>);

template <class T>
class FilterPieces : public ::testing::Test {};
TYPED_TEST_SUITE(FilterPieces, test::ScalarTypes, test::ScalarNames);

// The filter's nominal attitude is the AttitudeLoop's, bit for bit (same step, same policy).
TYPED_TEST(FilterPieces, PropagationPairsWithAttitudeLoop) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const Quaternion<T> q0 = test::random_unit_quaternion<T>(rng);
  AttitudeFilter<T> filter(q0, AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)), GyroNoise<T>{T(1e-3), T(1e-5)});
  AttitudeFilter<T, GyroBias::fixed> fixed(q0, AttitudeFilter<T, GyroBias::fixed>::diagonal_covariance(T(0.1)),
                                           GyroNoise<T>{T(1e-3), T(0)});
  AttitudeLoop<T> loop(q0.normalized());  // the filter starts from q0 / |q0|
  for (int i = 0; i < 1000; ++i) {
    const Vector3<T> w = test::random_vector<T>(rng, 3.0);
    filter.propagate(w, T(1e-3));
    fixed.propagate(w, T(1e-3));
    loop.update_rate(w, T(1e-3));
  }
  EXPECT_EQ(filter.attitude(), loop.attitude());
  EXPECT_EQ(fixed.attitude(), loop.attitude());
}

}  // namespace
}  // namespace hamilton
