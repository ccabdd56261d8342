// attitude_filter.hpp, the filter in every scalar type: the 3-state filter is the 6-state
// filter's attitude block (split from test_attitude_filter_propagation.cpp for compile time).
#include <gtest/gtest.h>

#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/attitude_filter.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::tol;

static_assert(std::is_trivially_copyable_v<AttitudeFilter<double>>);
static_assert(std::is_trivially_copyable_v<AttitudeFilter<float, GyroBias::fixed>>);

template <class T>
class FilterPieces : public ::testing::Test {};
#ifndef HAMILTON_FILTER_SCALAR_TYPES
// float and double here; long double in test_attitude_filter_fixed_bias_long_double.cpp (each
// scalar's 3- and 6-state update costs ≈ 10 CPU-s of compile time at -O2).
#define HAMILTON_FILTER_SCALAR_TYPES float, double
#endif
using FilterScalarTypes = ::testing::Types<HAMILTON_FILTER_SCALAR_TYPES>;
TYPED_TEST_SUITE(FilterPieces, FilterScalarTypes, test::ScalarNames);

// With σ_b = 0 and P_bb = 0 the 6-state filter's attitude block is the 3-state filter's.
TYPED_TEST(FilterPieces, FixedBiasFilterIsTheAttitudeBlock) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const Quaternion<T> q0 = test::random_unit_quaternion<T>(rng);
  AttitudeFilter<T> six(q0, AttitudeFilter<T>::diagonal_covariance(T(0.2), T(0)), GyroNoise<T>{T(1e-3), T(0)});
  AttitudeFilter<T, GyroBias::fixed> three(q0, AttitudeFilter<T, GyroBias::fixed>::diagonal_covariance(T(0.2)),
                                           GyroNoise<T>{T(1e-3), T(0)});
  for (int i = 0; i < 2000; ++i) {
    const Vector3<T> w = test::random_vector<T>(rng, 1.0);
    six.propagate(w, T(1e-3));
    three.propagate(w, T(1e-3));
    if (i % 10 == 9) {
      const Vector3<T> z = test::random_unit_vector<T>(rng);
      const Vector3<T> r = test::random_unit_vector<T>(rng);
      EXPECT_EQ(six.update_direction(z, r, T(0.05)).status, UpdateStatus::ok);
      EXPECT_EQ(three.update_direction(z, r, T(0.05)).status, UpdateStatus::ok);
    }
  }
  const Matrix3<T> p6 = six.covariance().template topLeftCorner<3, 3>();
  // k = 64: 200 updates and 2000 propagations of the same arithmetic in a different order
  // (block products versus 3×3 products), relative to the covariance's scale.
  EXPECT_LE((p6 - three.covariance()).cwiseAbs().maxCoeff(), tol<T>(64) * three.covariance().cwiseAbs().maxCoeff());
  EXPECT_LE(angular_distance(six.attitude(), three.attitude()), tol<T>(64));
  EXPECT_EQ(six.bias(), Vector3<T>::Zero());
}
}  // namespace
}  // namespace hamilton
