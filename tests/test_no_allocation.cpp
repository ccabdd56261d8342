// The hot paths do not allocate: global operator new/delete (every form: plain, array, nothrow,
// sized, aligned) are replaced by counting versions that forward to malloc/free, and the count
// is compared before and after each call, over a few hundred random inputs per function.
// Forwarding to malloc/free keeps this compatible with ASan, which intercepts those.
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

TYPED_TEST(NoAllocation, CounterSeesHeapAllocations) {
  // The replacement is active: a std::vector and an aligned new are counted (else the other
  // tests would pass vacuously).
  const long n = allocations_in([] {
    std::vector<TypeParam> v(100);
    v[0] = TypeParam(1);
    auto* p = new Eigen::Matrix<TypeParam, 4, 4>;  // may use aligned new
    delete p;
  });
  EXPECT_GE(n, 2);
}

TYPED_TEST(NoAllocation, RotationsAndConversions) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  Sink<T> sink;
  Eigen::Matrix<T, 3, Eigen::Dynamic> points(3, 16), out(3, 16);  // preallocated
  points.setRandom();
  for (int i = 0; i < kCases; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng), p = test::random_unit_quaternion<T>(rng);
    const Vector3<T> v = test::random_vector<T>(rng);
    const T t = T(i) / T(kCases);
    EXPECT_EQ(allocations_in([&] { sink(rotate(q, v)); }), 0) << "rotate";
    EXPECT_EQ(allocations_in([&] { sink(rotate_inverse(q, v)); }), 0) << "rotate_inverse";
    EXPECT_EQ(allocations_in([&] { rotate_points_into(q, points, out); }), 0) << "rotate_points_into";
    EXPECT_EQ(allocations_in([&] { sink(to_rotation_matrix(q)); }), 0) << "to_rotation_matrix";
    const Matrix3<T> r = to_rotation_matrix(q);
    EXPECT_EQ(allocations_in([&] { sink(from_rotation_matrix(r)); }), 0) << "from_rotation_matrix";
    EXPECT_EQ(allocations_in([&] { sink(checked_from_rotation_matrix(r).quaternion); }), 0)
        << "checked_from_rotation_matrix";
    EXPECT_EQ(allocations_in([&] { sink(exp(q)); }), 0) << "exp";
    EXPECT_EQ(allocations_in([&] { sink(log(q)); }), 0) << "log";
    EXPECT_EQ(allocations_in([&] { sink(slerp(p, q, t)); }), 0) << "slerp";
    EXPECT_EQ(allocations_in([&] { sink(nlerp(p, q, t)); }), 0) << "nlerp";
    EXPECT_EQ(allocations_in([&] { sink(from_rotation_vector(v)); }), 0) << "from_rotation_vector";
    EXPECT_EQ(allocations_in([&] { sink(to_rotation_vector(q)); }), 0) << "to_rotation_vector";
    EXPECT_EQ(allocations_in([&] { sink(from_two_vectors(v, rotate(q, v))); }), 0) << "from_two_vectors";
    EXPECT_EQ(allocations_in([&] { sink(to_euler_angles(q, EulerSequence::ZYX, EulerFrame::intrinsic)); }), 0)
        << "to_euler_angles";
    EXPECT_EQ(allocations_in([&] { sink(from_euler_angles(EulerSequence::ZYX, EulerFrame::intrinsic, v)); }), 0)
        << "from_euler_angles";
    EXPECT_EQ(allocations_in([&] { sink(to_roll_pitch_yaw(q)); }), 0) << "to_roll_pitch_yaw";
    EXPECT_EQ(allocations_in([&] { sink(from_roll_pitch_yaw(v)); }), 0) << "from_roll_pitch_yaw";
  }
  sink(out);
  EXPECT_TRUE(std::isfinite(static_cast<double>(sink.sum)));
}

TYPED_TEST(NoAllocation, PerturbationsAndJacobians) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  Sink<T> sink;
  for (int i = 0; i < kCases; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng), p = test::random_unit_quaternion<T>(rng);
    const Vector3<T> v = test::random_vector<T>(rng);
    EXPECT_EQ(allocations_in([&] { sink(right_plus(q, v)); }), 0) << "right_plus";
    EXPECT_EQ(allocations_in([&] { sink(right_minus(q, p)); }), 0) << "right_minus";
    EXPECT_EQ(allocations_in([&] { sink(left_plus(q, v)); }), 0) << "left_plus";
    EXPECT_EQ(allocations_in([&] { sink(left_minus(q, p)); }), 0) << "left_minus";
    EXPECT_EQ(allocations_in([&] { sink(right_jacobian(v)); }), 0) << "right_jacobian";
    EXPECT_EQ(allocations_in([&] { sink(right_jacobian_inverse(v)); }), 0) << "right_jacobian_inverse";
    EXPECT_EQ(allocations_in([&] { sink(rotate_jacobian_rotation(q, v)); }), 0) << "rotate_jacobian_rotation";
    EXPECT_EQ(allocations_in([&] { sink(right_minus_jacobian_lhs(q, p)); }), 0) << "right_minus_jacobian_lhs";
    EXPECT_EQ(allocations_in([&] { sink(right_plus_coeffs_jacobian(q)); }), 0) << "right_plus_coeffs_jacobian";
  }
  EXPECT_TRUE(std::isfinite(static_cast<double>(sink.sum)));
}

TYPED_TEST(NoAllocation, RigidTransforms) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  Sink<T> sink;
  Eigen::Matrix<T, 3, Eigen::Dynamic> points(3, 16), out(3, 16);
  points.setRandom();
  for (int i = 0; i < kCases; ++i) {
    const RigidTransform<T> a(test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng));
    const RigidTransform<T> b(test::random_unit_quaternion<T>(rng), test::random_vector<T>(rng));
    const Vector3<T> p = test::random_vector<T>(rng);
    EXPECT_EQ(allocations_in([&] { sink((a * b).coeffs()); }), 0) << "operator*";
    EXPECT_EQ(allocations_in([&] { sink(a.inverse().coeffs()); }), 0) << "inverse";
    EXPECT_EQ(allocations_in([&] { sink(transform(a, p)); }), 0) << "transform";
    EXPECT_EQ(allocations_in([&] { sink(inverse_transform(a, p)); }), 0) << "inverse_transform";
    EXPECT_EQ(allocations_in([&] { transform_points_into(a, points, out); }), 0) << "transform_points_into";
    EXPECT_EQ(allocations_in([&] { sink(relative_transform(a, b).coeffs()); }), 0) << "relative_transform";
  }
  sink(out);
  EXPECT_TRUE(std::isfinite(static_cast<double>(sink.sum)));
}

TYPED_TEST(NoAllocation, AttitudeLoopUpdates) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  AttitudeLoop<T> loop(test::random_unit_quaternion<T>(rng));
  const T dt = T(1e-3);
  for (int i = 0; i < kCases; ++i) {
    const Vector3<T> w = test::random_vector<T>(rng), d1 = w * dt, d2 = test::random_vector<T>(rng) * dt,
                     d3 = test::random_vector<T>(rng) * dt;
    EXPECT_EQ(allocations_in([&] { loop.update_rate(w, dt); }), 0) << "update_rate";
    EXPECT_EQ(allocations_in([&] { loop.update_nav_rate(w, dt); }), 0) << "update_nav_rate";
    EXPECT_EQ(allocations_in([&] { loop.update_rate_first_order(w, dt); }), 0) << "update_rate_first_order";
    EXPECT_EQ(allocations_in([&] { loop.update_increment(d1); }), 0) << "update_increment";
    EXPECT_EQ(allocations_in([&] { loop.update_increments(d1, d2); }), 0) << "update_increments (2)";
    EXPECT_EQ(allocations_in([&] { loop.update_increments(d1, d2, d3); }), 0) << "update_increments (3)";
    EXPECT_EQ(allocations_in([&] { loop.update_rotation_vector(d2); }), 0) << "update_rotation_vector";
  }
  EXPECT_TRUE(loop.healthy());
  EXPECT_EQ(allocations_in([&] { loop.reset(); }), 0) << "reset";
}

}  // namespace
}  // namespace hamilton
