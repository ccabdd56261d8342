// RigidTransform, RigidTransformMap and the SE(3) exponential (rigid_transform.hpp,
// rigid_transform_map.hpp, se3_exponential.hpp).
//
// References are computed in long double on the T-rounded inputs: 4×4 homogeneous matrix
// products, Eigen::Isometry3 products, and for exp the matrix exponential of the 4×4 twist
// matrix [[φ]× ρ; 0 0] (Eigen's unsupported MatrixFunctions, Padé in long double), so the
// closed form is checked against an independent method.
// Error units: rotations as max |R − R_ref| entry-wise (= coefficient error of q after sign
// alignment, ×2), translations relative to the scale of the inputs (|t_a| + |t_b| or |ρ|, ≥ 1),
// both in ε of T.
//
// Tolerance model (u = ε/2): the quaternion product q_a q_b has ≤ 4 terms per component, error
// ≤ γ₄ ≈ 2ε; rotate()'s fast form adds ≈ 6ε relative to |t_b|; to_rotation_matrix 4ε; hence
// composition k = 10 (rotation) and 10 (translation). Exp/log: to_rotation_vector ≤ 3ε (README),
// V(φ)ρ: two cross products (3ε each, relative to θ|ρ| and θ²|ρ|), A, B to ≈ 3ε, the sum ≈ 4ε,
// the trig branch of B adds ≈ 1ε|ρ| (θ − sin θ rounding) → k = 16 for translations, 8 for
// rotations. These are bounds with margin; the measured worst values are printed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/rigid_transform.hpp"
#include "hamilton/rigid_transform_map.hpp"
#include "hamilton/se3_exponential.hpp"
#include "eigen_reference.hpp"
#include "test_support.hpp"
#include "transform_support.hpp"

#if HAMILTON_HAVE_CERES_JET
#include <ceres/jet.h>
#endif

// The library's debug-mode unit check (detail/config.hpp) aborts on a non-unit rotation; the
// Release behaviour for one is tested only when it is off.
#if defined(HAMILTON_UNIT_CHECK_ENABLED)
#if HAMILTON_UNIT_CHECK_ENABLED
#define RIGID_TEST_UNIT_CHECK 1
#endif
#endif

namespace hamilton {
namespace {

using test::print_max;
using test::random_transform;
using test::rotation_error;
using test::to_h_real;
using test::translation_error;
using test::tol;
using Real = long double;
using V3R = Eigen::Matrix<Real, 3, 1>;
using M4R = Eigen::Matrix<Real, 4, 4>;

template <class T>
class RigidTransformTyped : public ::testing::Test {};
TYPED_TEST_SUITE(RigidTransformTyped, test::ScalarTypes, test::ScalarNames);

TYPED_TEST(RigidTransformTyped, LayoutAndIdentity) {
  using T = TypeParam;
  static_assert(sizeof(RigidTransform<T>) == 7 * sizeof(T));
  static_assert(std::is_trivially_copyable_v<RigidTransform<T>>);
  const RigidTransform<T> I;
  EXPECT_EQ(I.rotation(), Quaternion<T>());
  EXPECT_EQ(I.translation(), Vector3<T>::Zero());
  const RigidTransform<T> X(Quaternion<T>(T(0.5), T(0.5), T(0.5), T(0.5)), Vector3<T>(T(1), T(2), T(3)));
  const T* c = X.data();
  EXPECT_EQ(c[0], T(0.5));  // w x y z, then t x y z
  EXPECT_EQ(c[4], T(1));
  EXPECT_EQ(c[6], T(3));
  EXPECT_EQ(RigidTransform<T>::from_translation(Vector3<T>(T(1), T(2), T(3))).rotation(), Quaternion<T>());
  const auto p = transform(X, Vector3<T>::UnitX());  // the quarter turn about (1,1,1)/√3 takes x to y
  EXPECT_NEAR(static_cast<double>(p.x()), 1.0, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.y()), 3.0, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.z()), 3.0, 1e-6);
}

TYPED_TEST(RigidTransformTyped, CompositionMatchesMatrixAndEigenIsometry) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_r = 0, worst_t = 0, worst_eigen = 0, worst_point = 0, worst_dir = 0;
  for (int i = 0; i < test::transform_cases<T>(); ++i) {
    const auto a = random_transform<T>(rng), b = random_transform<T>(rng);
    const Vector3<T> p = test::random_vector<T>(rng, 10.0);
    const M4R ref = to_h_real(a) * to_h_real(b);
    const Real scale = a.translation().template cast<Real>().norm() + b.translation().template cast<Real>().norm();
    const RigidTransform<T> c = a * b;
    const M4R h = to_h_real(c);
    worst_r = std::max(worst_r, rotation_error<T>(h, ref));
    worst_t = std::max(worst_t, translation_error<T>(h, ref, scale));
    // Eigen::Isometry3 of the same inputs, in T.
    const Eigen::Transform<T, 3, Eigen::Isometry> e = to_eigen(a) * to_eigen(b);
    const M4R he = e.matrix().template cast<Real>();
    worst_eigen = std::max(worst_eigen, translation_error<T>(h, he, scale));
    // Points: transform against H [p; 1] in long double.
    const Eigen::Matrix<Real, 4, 1> ph = to_h_real(a) * Eigen::Matrix<Real, 4, 1>(Real(p.x()), Real(p.y()), Real(p.z()), 1);
    const Real pscale = a.translation().template cast<Real>().norm() + p.template cast<Real>().norm();
    worst_point = std::max(worst_point, (transform(a, p).template cast<Real>() - ph.template head<3>()).norm() /
                                            std::max(pscale, Real(1)) / static_cast<Real>(test::eps<T>()));
    const V3R dref = to_h_real(a).template topLeftCorner<3, 3>() * p.template cast<Real>();
    worst_dir = std::max(worst_dir, (transform_direction(a, p).template cast<Real>() - dref).norm() /
                                        std::max(p.template cast<Real>().norm(), Real(1)) / static_cast<Real>(test::eps<T>()));
  }
  print_max<T>("compose rotation vs 4x4", worst_r);
  print_max<T>("compose translation vs 4x4", worst_t);
  print_max<T>("compose vs Eigen::Isometry3 (both in T)", worst_eigen);
  print_max<T>("transform point vs 4x4", worst_point);
  print_max<T>("transform_direction vs R", worst_dir);
  EXPECT_LE(worst_r, 10);      // see the tolerance model at the top
  EXPECT_LE(worst_t, 10);
  EXPECT_LE(worst_eigen, 20);  // both sides carry their own rounding (≤ 10 each)
  EXPECT_LE(worst_point, 8);   // rotate (6ε) + the addition
  EXPECT_LE(worst_dir, 6);     // rotate's fast form
}

TYPED_TEST(RigidTransformTyped, InverseAndRelative) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst_inv = 0, worst_rel = 0, worst_pt = 0;
  for (int i = 0; i < test::transform_cases<T>(); ++i) {
    const auto a = random_transform<T>(rng), b = random_transform<T>(rng);
    const Vector3<T> p = test::random_vector<T>(rng, 10.0);
    const Real sa = a.translation().template cast<Real>().norm(), sb = b.translation().template cast<Real>().norm();
    M4R ref_inv = M4R::Identity();  // [Rᵀ −Rᵀt; 0 1] in long double (a general 4×4 inverse would add its own error)
    ref_inv.topLeftCorner<3, 3>() = to_h_real(a).template topLeftCorner<3, 3>().transpose();
    ref_inv.topRightCorner<3, 1>() = -(ref_inv.topLeftCorner<3, 3>() * a.translation().template cast<Real>());
    const M4R h_inv = to_h_real(a.inverse());
    worst_inv = std::max({worst_inv, rotation_error<T>(h_inv, ref_inv), translation_error<T>(h_inv, ref_inv, sa)});
    const M4R ref_rel = ref_inv * to_h_real(b);
    const M4R h_rel = to_h_real(relative_transform(a, b));
    worst_rel = std::max({worst_rel, rotation_error<T>(h_rel, ref_rel), translation_error<T>(h_rel, ref_rel, sa + sb)});
    const Vector3<T> back = inverse_transform(a, transform(a, p));
    worst_pt = std::max(worst_pt, (back - p).template cast<Real>().norm() / std::max(Real(1), sa + Real(p.norm())) /
                                      static_cast<Real>(test::eps<T>()));
  }
  print_max<T>("inverse vs 4x4 inverse", worst_inv);
  print_max<T>("relative_transform vs 4x4", worst_rel);
  print_max<T>("inverse_transform(transform(p)) - p", worst_pt);
  EXPECT_LE(worst_inv, 8);   // conjugate exact; rotate_inverse 6ε + rounding of the reference matrix
  EXPECT_LE(worst_rel, 12);  // difference (1ε) + rotate_inverse + product
  EXPECT_LE(worst_pt, 16);   // two rotations and two additions
  const RigidTransform<T> I = random_transform<T>(rng) * RigidTransform<T>();
  EXPECT_TRUE((I * I.inverse()).is_approx(RigidTransform<T>(), tol<T>(20), tol<T>(200)));
}

TYPED_TEST(RigidTransformTyped, PointBatches) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const auto X = random_transform<T>(rng);
  for (const Eigen::Index n : {Eigen::Index(0), Eigen::Index(1), Eigen::Index(2), Eigen::Index(3), Eigen::Index(1000)}) {
    Eigen::Matrix<T, 3, Eigen::Dynamic> P(3, n);
    for (Eigen::Index i = 0; i < n; ++i) P.col(i) = test::random_vector<T>(rng, 10.0);
    const Eigen::Matrix<T, 3, Eigen::Dynamic> Q = transform_points(X, P);
    Real worst = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      worst = std::max(worst, Real((Q.col(i) - transform(X, P.col(i))).norm()) / Real(20) / Real(test::eps<T>()));
    EXPECT_LE(worst, 8) << n;  // matrix path vs fast form: both ≈ 4ε off the exact rotation, per point
    Eigen::Matrix<T, 3, Eigen::Dynamic> in_place = P;
    transform_points_into(X, in_place, in_place);
    EXPECT_EQ(in_place, Q) << n;
  }
  // A strided buffer (x y z pad) through a Map, no copy.
  std::vector<T> buffer(4 * 8, T(1));
  Eigen::Map<Eigen::Matrix<T, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<4>> view(buffer.data(), 3, 8);
  transform_points_into(X, view, view);
  EXPECT_EQ(buffer[3], T(1));  // the pad is untouched
  EXPECT_TRUE(view.col(0).isApprox(transform(X, Vector3<T>::Ones()), tol<T>(16)));
}

TYPED_TEST(RigidTransformTyped, HomogeneousAndEigenRoundTrips) {
  using T = TypeParam;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  Real worst = 0;
  for (int i = 0; i < test::transform_cases<T>(); ++i) {
    const auto a = random_transform<T>(rng);
    const auto b = from_homogeneous_matrix(to_homogeneous_matrix(a));
    EXPECT_GE(b.rotation().w(), T(0));  // canonical sign
    worst = std::max(worst, Real(angular_distance(a.rotation(), b.rotation())) / Real(test::eps<T>()));
    ASSERT_EQ(b.translation(), a.translation());
    const auto chk = checked_from_eigen(to_eigen(a));
    ASSERT_TRUE(chk.ok());
    ASSERT_EQ(chk.transform.rotation(), from_eigen(to_eigen(a)).rotation());
  }
  print_max<T>("from_homogeneous_matrix(to_homogeneous_matrix(T)) angle", worst);
  EXPECT_LE(worst, 8);  // to_rotation_matrix (4ε) then from_rotation_matrix (2ε, README), as an angle ≈ 2× coefficient error
}

TYPED_TEST(RigidTransformTyped, CheckedMatrixStatuses) {
  using T = TypeParam;
  using S = RigidTransformStatus;
  auto rng = test::make_rng();
  SCOPED_TRACE(test::seed_trace());
  const auto a = random_transform<T>(rng);
  const Eigen::Matrix<T, 4, 4> h = to_homogeneous_matrix(a);
  EXPECT_EQ(checked_from_homogeneous_matrix(h).status, S::ok);
  Eigen::Matrix<T, 4, 4> m = h;
  m.template topLeftCorner<3, 3>() *= T(2);  // uniform scale
  auto c = checked_from_homogeneous_matrix(m);
  EXPECT_EQ(c.status, S::scaled);
  EXPECT_LE(angular_distance(c.transform.rotation(), a.rotation()), tol<T>(64));  // the repair is the rotation
  m = h;
  m.col(0) *= T(1.5);  // non-uniform scale: columns still orthogonal
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::scaled);
  m = h;
  m.col(1) += T(0.1) * m.col(0);  // shear
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::sheared);
  m = h;
  m.template topLeftCorner<3, 3>().setZero();  // zero rotation part
  c = checked_from_homogeneous_matrix(m);
  EXPECT_EQ(c.status, S::singular);
  EXPECT_FALSE(is_finite(c.transform.rotation()));
  m = h;
  m.template block<3, 1>(0, 2) = m.template block<3, 1>(0, 0);  // rank 2: two equal columns
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::singular);
  m = h;
  m.col(2) *= T(-1);  // reflection
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::reflection);
  // A reflection and a rotation with entries so large that det R overflows (±Inf or NaN): the
  // sign still decides (reflection; scaled for the rotation), not "singular".
  const T huge = std::sqrt(std::numeric_limits<T>::max());
  m.template topLeftCorner<3, 3>() *= huge;
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::reflection);
  m = h;
  m.template topLeftCorner<3, 3>() *= huge;
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::scaled);
  m.col(1) += T(0.1) * m.col(0);  // and a shear of the same huge matrix
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::sheared);
  m = h;
  // Columns whose squared lengths are finite but whose products overflow: the cosines still hold.
  m.template topLeftCorner<3, 3>() *= std::pow(std::numeric_limits<T>::max(), T(0.3));
  m.col(1) += T(0.1) * m.col(0);
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::sheared);
  m = h;
  m(3, 0) = T(0.25);  // projective
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::bad_last_row);
  m = h;
  m(3, 3) = T(2);
  EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::bad_last_row);
  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    m = h;
    m(1, 3) = bad;
    c = checked_from_homogeneous_matrix(m);
    EXPECT_EQ(c.status, S::non_finite);
    EXPECT_FALSE(is_finite(c.transform.rotation()));
    m = h;
    m(0, 0) = bad;
    EXPECT_EQ(checked_from_homogeneous_matrix(m).status, S::non_finite);
  }
  // Eigen transforms: an Isometry3 holding a scaled linear part, an Affine3 with shear, a
  // Projective3 with a perspective row.
  Eigen::Transform<T, 3, Eigen::Isometry> iso = to_eigen(a);
  iso.linear() *= T(1.01);
  EXPECT_EQ(checked_from_eigen(iso).status, S::scaled);
  Eigen::Transform<T, 3, Eigen::Affine> aff(h);
  aff.linear()(0, 1) += T(0.2);
  EXPECT_EQ(checked_from_eigen(aff).status, S::sheared);
  Eigen::Transform<T, 3, Eigen::Projective> proj(h);
  EXPECT_EQ(checked_from_eigen(proj).status, S::ok);
  proj.matrix()(3, 1) = T(0.5);
  EXPECT_EQ(checked_from_eigen(proj).status, S::bad_last_row);
  Eigen::Transform<T, 3, Eigen::AffineCompact> compact(h.template topRows<3>());
  EXPECT_EQ(checked_from_eigen(compact).status, S::ok);
}

TYPED_TEST(RigidTransformTyped, MapSharesMemoryAndAlgebra) {
  using T = TypeParam;
  auto rng = test::make_rng();
  const auto a = random_transform<T>(rng), b = random_transform<T>(rng);
  Eigen::Matrix<T, 13, 1> state = Eigen::Matrix<T, 13, 1>::Zero();  // [v(3), T_nb(7), b(3)]
  RigidTransformMap<T> m(state.data() + 3);
  m = a;
  EXPECT_EQ(state(3), a.rotation().w());  // w x y z, then t
  EXPECT_EQ(state(4), a.rotation().x());
  EXPECT_EQ(state(7), a.translation().x());
  EXPECT_EQ(state(9), a.translation().z());
  EXPECT_EQ(state(2), T(0));
  EXPECT_EQ(state(10), T(0));
  m *= b;
  const RigidTransform<T> ab = a * b;
  EXPECT_EQ(RigidTransform<T>(m).coeffs(), ab.coeffs());
  m = m * m;  // aliasing
  EXPECT_EQ(RigidTransform<T>(m).coeffs(), (ab * ab).coeffs());
  m.translation().x() = T(5);
  EXPECT_EQ(state(7), T(5));
  m.rotation() = Quaternion<T>();
  EXPECT_EQ(state(3), T(1));
  const RigidTransformMap<const T> ro(state.data() + 3);
  const RigidTransformMap<const T> ro2 = m;  // writable → read-only
  EXPECT_EQ(transform(ro, Vector3<T>::Zero()), ro2.translation());
  EXPECT_EQ((ro * a).coeffs(), (RigidTransform<T>(m) * a).coeffs());
  static_assert(!decltype(ro)::kWritable);
  static_assert(std::is_same_v<decltype(ro.translation()), Eigen::Map<const Vector3<T>>>);
}

// A message look-alike of geometry_msgs::msg::Pose and ::Transform (members by name only).
struct Point {
  double x, y, z;
};
struct QuaternionMsg {
  double x, y, z, w;
};
struct PoseMsg {
  Point position;
  QuaternionMsg orientation;
};
struct TransformMsg {
  Point translation;
  QuaternionMsg rotation;
};

TEST(RigidTransformInterop, RosOrderByName) {
  const PoseMsg pose{{1.0, 2.0, 3.0}, {0.5, -0.5, 0.5, -0.5}};
  const RigidTransform<double> X = from_ros_pose(pose);
  EXPECT_EQ(X.rotation(), Quaternion<double>(-0.5, 0.5, -0.5, 0.5));  // w from .orientation.w
  EXPECT_EQ(X.translation(), Eigen::Vector3d(1, 2, 3));
  const PoseMsg back = to_ros_pose<PoseMsg>(X);
  EXPECT_EQ(back.orientation.w, -0.5);
  EXPECT_EQ(back.position.z, 3.0);
  const TransformMsg tm = to_ros_transform<TransformMsg>(X);
  EXPECT_EQ(from_ros_transform<float>(tm).rotation(), X.rotation().cast<float>());
  Eigen::Matrix<double, 7, 1> v = to_xyz_xyzw(X);
  EXPECT_EQ(v(0), 1.0);
  EXPECT_EQ(v(3), 0.5);
  EXPECT_EQ(v(6), -0.5);
  EXPECT_EQ(from_xyz_xyzw(v).coeffs(), X.coeffs());
  EXPECT_EQ(from_xyz_xyzw(1.0, 2.0, 3.0, 0.5, -0.5, 0.5, -0.5).coeffs(), X.coeffs());
  const double buf[7] = {1, 2, 3, 0, 0, 0, 1};  // a tf2-style buffer
  EXPECT_EQ(from_xyz_xyzw(Eigen::Map<const Eigen::Matrix<double, 7, 1>>(buf)).rotation(), Quaternion<double>());
}

}  // namespace
}  // namespace hamilton
