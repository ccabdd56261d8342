// The attitude batch does not allocate, checked as in test_no_allocation.cpp (counting global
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
TYPED_TEST_SUITE(NoAllocation, test::ScalarTypes, test::ScalarNames);

TYPED_TEST(NoAllocation, AttitudeBatchOverPreallocatedStorage) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  constexpr std::size_t n = 37;  // not a multiple of any vector width: the scalar tail runs too
  AttitudeBatch<T> batch(n, test::random_unit_quaternion<T>(rng));  // allocates here, once
  std::vector<T> w(n, T(1)), x(n, T(0)), y(n, T(0)), z(n, T(0)), px(n, T(0)), py(n, T(0)), pz(n, T(0));
  AttitudeBatchView<T> view(w.data(), x.data(), y.data(), z.data(), px.data(), py.data(), pz.data(), n);
  Eigen::Matrix<T, Eigen::Dynamic, 3> omega(n, 3);
  for (int i = 0; i < kCases; ++i) {
    omega.setRandom();
    const T dt = T(1e-3);
    EXPECT_EQ(allocations_in([&] { batch.update_rates(omega, dt); }), 0) << "AttitudeBatch::update_rates";
    EXPECT_EQ(allocations_in([&] { batch.update_increments(omega.col(0).data(), omega.col(1).data(), omega.col(2).data()); }), 0)
        << "AttitudeBatch::update_increments";
    EXPECT_EQ(allocations_in([&] { view.update_rates(omega, dt); }), 0) << "AttitudeBatchView::update_rates";
    EXPECT_EQ(allocations_in([&] { view.update_increments(omega); }), 0) << "AttitudeBatchView::update_increments";
  }
  EXPECT_TRUE(is_finite(batch.attitude(n - 1)));
  EXPECT_TRUE(is_finite(view.attitude(n - 1)));
}

}  // namespace
}  // namespace hamilton
