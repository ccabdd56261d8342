// Conversions to the orders other code uses (interop.hpp): Eigen::Quaternion (constructed
// w x y z, *stored* x y z w) and ROS/SciPy/tf2 x y z w buffers, plus stream output (io.hpp).
// Every conversion must move coefficients by name; the tests use distinct coefficients so that
// any permutation shows.
#include <sstream>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/interop.hpp"
#include "hamilton/io.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "test_support.hpp"

namespace hamilton::test {
namespace {

template <class T>
class Interop : public ::testing::Test {};
TYPED_TEST_SUITE(Interop, ScalarTypes, test::ScalarNames);

TYPED_TEST(Interop, ConversionsAreExplicitOnly) {
  using T = TypeParam;
  static_assert(!std::is_convertible_v<Eigen::Quaternion<T>, Quaternion<T>>, "no silent Eigen → hamilton");
  static_assert(!std::is_convertible_v<Quaternion<T>, Eigen::Quaternion<T>>, "no silent hamilton → Eigen");
  static_assert(std::is_constructible_v<Quaternion<T>, Eigen::Quaternion<T>>, "explicit construction exists");
  static_assert(!std::is_convertible_v<Eigen::Matrix<T, 4, 1>, Quaternion<T>>, "a 4-vector has no implied order");
  static_assert(!std::is_constructible_v<Quaternion<T>, Eigen::Matrix<T, 4, 1>>, "use from_xyzw for a buffer");
  static_assert(std::is_same_v<decltype(to_eigen(std::declval<Quaternion<T>>())), Eigen::Quaternion<T>>);
  static_assert(std::is_same_v<decltype(from_eigen(std::declval<Eigen::Quaternion<T>>())), Quaternion<T>>);
  static_assert(std::is_same_v<decltype(to_xyzw(std::declval<Quaternion<T>>())), Eigen::Matrix<T, 4, 1>>);
  SUCCEED();
}

TYPED_TEST(Interop, EigenCoefficientsByName) {
  using T = TypeParam;
  const Quaternion<T> q(T(1), T(2), T(3), T(4));  // w = 1, x = 2, y = 3, z = 4
  const Eigen::Quaternion<T> e = to_eigen(q);
  EXPECT_EQ(e.w(), T(1));
  EXPECT_EQ(e.x(), T(2));
  EXPECT_EQ(e.y(), T(3));
  EXPECT_EQ(e.z(), T(4));
  // The storage orders differ: Eigen's coeffs() is x y z w, ours w x y z.
  EXPECT_EQ(e.coeffs(), (Eigen::Matrix<T, 4, 1>(T(2), T(3), T(4), T(1))));
  EXPECT_EQ(q.coeffs(), (Eigen::Matrix<T, 4, 1>(T(1), T(2), T(3), T(4))));
  EXPECT_EQ(e.vec(), q.vec());
  // Back, by name, from an Eigen quaternion built with its own (w, x, y, z) constructor.
  EXPECT_EQ(from_eigen(Eigen::Quaternion<T>(T(1), T(2), T(3), T(4))), q);
  EXPECT_EQ(Quaternion<T>(Eigen::Quaternion<T>(T(1), T(2), T(3), T(4))), q);
  // From an Eigen::Map<Eigen::Quaternion> over an x y z w buffer.
  T xyzw[4] = {T(2), T(3), T(4), T(1)};
  const Eigen::Map<const Eigen::Quaternion<T>> mapped(xyzw);
  EXPECT_EQ(from_eigen(mapped), q);
  // No normalisation on the way.
  const Quaternion<T> big(T(10), T(0), T(0), T(0));
  EXPECT_EQ(from_eigen(to_eigen(big)), big);
}

TYPED_TEST(Interop, EigenRoundTripsAndProductsAgree) {
  using T = TypeParam;
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  for (int n = 0; n < kRandomCases; ++n) {
    const Quaternion<T> p = random_quaternion<T>(rng), q = random_unit_quaternion<T>(rng);
    ASSERT_EQ(from_eigen(to_eigen(p)), p);  // exact: coefficients are copied
    const Eigen::Quaternion<T> ep = to_eigen(p), eq = to_eigen(q);
    ASSERT_TRUE(to_eigen(from_eigen(ep)).coeffs() == ep.coeffs());
    // The product after conversion: both are 4-term sums of products, each within γ₄|p||q| ≈ 2ε
    // of the exact value per component, so within 2γ₄ = 4ε of each other, relative to |p||q|.
    const Quaternion<T> diff = from_eigen(ep * eq) - p * q;
    ASSERT_LE(diff.coeffs().cwiseAbs().maxCoeff(), tol<T>(4) * p.norm() * q.norm()) << p << " * " << q;
    // The conjugate is exact in both.
    ASSERT_EQ(from_eigen(eq.conjugate()), q.conjugate());
  }
}

TYPED_TEST(Interop, XyzwScalarsAndBuffers) {
  using T = TypeParam;
  const Quaternion<T> q(T(1), T(2), T(3), T(4));
  // Scalars in x y z w order.
  EXPECT_EQ(from_xyzw(T(2), T(3), T(4), T(1)), q);
  static_assert(from_xyzw(T(2), T(3), T(4), T(1)) == Quaternion<T>(T(1), T(2), T(3), T(4)), "constexpr");
  // A 4-vector in x y z w order, and back.
  const Eigen::Matrix<T, 4, 1> v(T(2), T(3), T(4), T(1));
  EXPECT_EQ(from_xyzw(v), q);
  EXPECT_EQ(to_xyzw(q), v);
  EXPECT_EQ(from_xyzw(to_xyzw(q)), q);
  // Any Eigen expression: a block of a larger vector, a sum.
  const Eigen::Matrix<T, 6, 1> s = (Eigen::Matrix<T, 6, 1>() << T(9), T(2), T(3), T(4), T(1), T(9)).finished();
  EXPECT_EQ(from_xyzw(s.template segment<4>(1)), q);
  EXPECT_EQ(from_xyzw(v + v), T(2) * q);
  // The layout of Eigen::Quaternion's storage is the ROS order.
  EXPECT_EQ(to_xyzw(q), to_eigen(q).coeffs());
}

TEST(Interop, RosOrderDoubleBuffer) {
  // geometry_msgs/Quaternion-like storage: double[4] = {x, y, z, w}.
  double msg[4] = {0.0, 0.0, 0.7071067811865476, 0.7071067811865476};  // 90° about z
  const Quaternion<double> q = from_xyzw(Eigen::Map<const Eigen::Vector4d>(msg));
  EXPECT_EQ(q, Quaternion<double>(0.7071067811865476, 0.0, 0.0, 0.7071067811865476));
  EXPECT_EQ(q.w(), msg[3]);
  EXPECT_EQ(q.z(), msg[2]);
  // Writing back into the buffer through a Map.
  double out[4] = {0, 0, 0, 0};
  Eigen::Map<Eigen::Vector4d> out_map(out);
  out_map = to_xyzw(q * Quaternion<double>::i());
  const Quaternion<double> r = q * Quaternion<double>::i();
  EXPECT_EQ(out[0], r.x());
  EXPECT_EQ(out[1], r.y());
  EXPECT_EQ(out[2], r.z());
  EXPECT_EQ(out[3], r.w());
  // The same buffer read as an Eigen quaternion agrees by name.
  const Eigen::Map<const Eigen::Quaterniond> e(msg);
  EXPECT_EQ(from_eigen(e), q);
  // A hamilton view over a w x y z block converts to the ROS order.
  double wxyz[4] = {1, 2, 3, 4};
  EXPECT_EQ(to_xyzw(QuaternionMap<const double>(wxyz)), Eigen::Vector4d(2, 3, 4, 1));
  EXPECT_EQ(to_eigen(QuaternionMap<double>(wxyz)).coeffs(), Eigen::Vector4d(2, 3, 4, 1));
}

TEST(Interop, EigenVectorConstructorIsTheTrap) {
  // Documents the trap the named conversions avoid: Eigen::Quaternion built from a 4-vector
  // reads it as x y z w, so feeding it hamilton's w x y z coeffs() permutes the quaternion.
  const Quaternion<double> q(1, 2, 3, 4);
  const Eigen::Quaterniond wrong(q.coeffs());
  EXPECT_EQ(wrong.w(), 4.0);
  EXPECT_NE(from_eigen(wrong), q);
  EXPECT_EQ(from_eigen(to_eigen(q)), q);
}

TEST(Interop, StreamOutputIsScalarFirst) {
  std::ostringstream os;
  os << Quaternion<double>(1, -2, 3.5, 4);
  EXPECT_EQ(os.str(), "(1, -2, 3.5, 4)");
  double data[4] = {0.5, 0, 0, -0.5};
  std::ostringstream view;
  view << QuaternionMap<const double>(data);
  EXPECT_EQ(view.str(), "(0.5, 0, 0, -0.5)");
}

}  // namespace
}  // namespace hamilton::test
