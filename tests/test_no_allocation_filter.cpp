// The attitude filter does not allocate, checked as in test_no_allocation.cpp (counting global
// operator new/delete, tests/support/counting_allocator.hpp); a unit of its own for compile time.
#include "counting_allocator.hpp"
#include "test_support.hpp"

#include "hamilton/attitude_batch.hpp"
#include "hamilton/attitude_filter.hpp"
#include "hamilton/euler_angles.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/jacobians.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rigid_transform.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {
namespace {

using test::allocations_in;
using test::kCases;
using test::Sink;

template <class T>
class NoAllocation : public ::testing::Test {};
#ifndef HAMILTON_NO_ALLOCATION_SCALAR_TYPES
// float and double here; long double in test_no_allocation_filter_long_double.cpp (a unit of its own for compile time; the test
// names are the same).
#define HAMILTON_NO_ALLOCATION_SCALAR_TYPES float, double
#endif
using NoAllocationScalarTypes = ::testing::Types<HAMILTON_NO_ALLOCATION_SCALAR_TYPES>;
TYPED_TEST_SUITE(NoAllocation, NoAllocationScalarTypes, test::ScalarNames);

TYPED_TEST(NoAllocation, AttitudeFilterPropagateAndUpdate) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  using F = AttitudeFilter<T>;
  GyroNoise<T> noise;
  noise.angle_random_walk = T(1e-3);
  noise.bias_random_walk = T(1e-5);
  F filter(test::random_unit_quaternion<T>(rng), F::diagonal_covariance(T(0.1), T(0.01)), noise);
  AttitudeFilter<T, GyroBias::fixed> fixed(Quaternion<T>::identity(),
                                           AttitudeFilter<T, GyroBias::fixed>::diagonal_covariance(T(0.1)), noise);
  const Vector3<T> up(T(0), T(0), T(1));
  for (int i = 0; i < kCases; ++i) {
    const Vector3<T> w = test::random_vector<T>(rng, 0.1);
    const Vector3<T> meas = rotate_inverse(filter.attitude(), up) + test::random_vector<T>(rng, 0.01);
    EXPECT_EQ(allocations_in([&] { filter.propagate(w, T(1e-2)); }), 0) << "propagate";
    EXPECT_EQ(allocations_in([&] { static_cast<void>(filter.update_direction(meas, up, T(0.05))); }), 0)
        << "update_direction";
    EXPECT_EQ(allocations_in([&] { fixed.propagate(w, T(1e-2)); }), 0) << "propagate (fixed bias)";
    EXPECT_EQ(allocations_in([&] { static_cast<void>(fixed.update_direction(meas, up, T(0.05))); }), 0)
        << "update_direction (fixed bias)";
  }
  EXPECT_TRUE(filter.healthy());
}

}  // namespace
}  // namespace hamilton
