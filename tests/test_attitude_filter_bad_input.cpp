// attitude_filter.hpp, bad input: rejected updates leave the state untouched bytewise, with the
// documented status and status order; vectors of any finite non-zero length (rescaled where the
// squared norm over/underflows); σ ≤ 0 and singular R rejected; an unhealthy filter says so;
// dt = 0 changes nothing; any finite non-zero start q is normalised.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/attitude_filter.hpp"
#include "hamilton/perturbation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::tol;

// --- Bad input --------------------------------------------------------------------------------------

template <class T>
class FilterBadInput : public ::testing::Test {};
#ifndef HAMILTON_FILTER_SCALAR_TYPES
// float here; double and long double in test_attitude_filter_bad_input_{double,long_double}.cpp
// (each scalar's filter instantiations cost ≈ 13 CPU-s of compile time at -O2).
#define HAMILTON_FILTER_SCALAR_TYPES float
#endif
using FilterScalarTypes = ::testing::Types<HAMILTON_FILTER_SCALAR_TYPES>;
TYPED_TEST_SUITE(FilterBadInput, FilterScalarTypes, test::ScalarNames);

template <class F>
bool same_bytes(const F& a, const F& b) {
  return std::memcmp(static_cast<const void*>(&a), static_cast<const void*>(&b), sizeof(F)) == 0;
}

TYPED_TEST(FilterBadInput, RejectedUpdatesLeaveTheStateUntouched) {
  using T = TypeParam;
  using V = Vector3<T>;
  AttitudeFilter<T> f(Quaternion<T>(), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)), GyroNoise<T>{T(1e-3), T(1e-5)});
  f.propagate(V(T(0.1), T(0.2), T(0.3)), T(0.01));
  const AttitudeFilter<T> before = f;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const V up = V::UnitZ();
  EXPECT_EQ(f.update_direction(V(nan, T(0), T(1)), up, T(0.01)).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(V(inf, T(0), T(1)), up, T(0.01)).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(up, V(T(0), nan, T(1)), T(0.01)).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(up, up, nan).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(V::Zero(), up, T(0.01)).status, UpdateStatus::zero_vector);
  EXPECT_EQ(f.update_direction(up, V::Zero(), T(0.01)).status, UpdateStatus::zero_vector);
  EXPECT_EQ(f.update_direction(up, up, T(0)).status, UpdateStatus::not_positive_definite);
  EXPECT_EQ(f.update_direction(up, up, Matrix3<T>(-Matrix3<T>::Identity())).status, UpdateStatus::not_positive_definite);
  EXPECT_EQ(f.update_direction(up, up, T(-0.01)).status, UpdateStatus::not_positive_definite);  // σ < 0 is not |σ|
  EXPECT_EQ(f.update_direction(up, up, T(-0.0)).status, UpdateStatus::not_positive_definite);
  EXPECT_TRUE(same_bytes(f, before));
  // Any non-zero length is fine: the vectors are normalised.
  const auto ok = f.update_direction(V(T(0), T(0), T(9.81)), V(T(0), T(0), T(2)), T(0.01));
  EXPECT_EQ(ok.status, UpdateStatus::ok);
  EXPECT_TRUE(f.healthy());
}

TYPED_TEST(FilterBadInput, NonUnitStartIsNormalisedAndNanPropagationIsReported) {
  using T = TypeParam;
  using V = Vector3<T>;
  AttitudeFilter<T> f(Quaternion<T>(T(2), T(0), T(0), T(0)), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)),
                      GyroNoise<T>{T(1e-3), T(1e-5)});
  EXPECT_EQ(f.attitude(), Quaternion<T>::identity());
  AttitudeFilter<T> zero(Quaternion<T>::zero(), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)), GyroNoise<T>{});
  EXPECT_FALSE(zero.healthy());
  f.propagate(V(std::numeric_limits<T>::quiet_NaN(), T(0), T(0)), T(0.01));
  EXPECT_FALSE(f.healthy());
  f.reset(Quaternion<T>(), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)));
  EXPECT_TRUE(f.healthy());
  // dt = 0 changes nothing; dt < 0 steps the attitude back exactly (the covariance is not meaningful).
  const Quaternion<T> q0 = f.attitude();
  const auto p0 = f.covariance();
  f.propagate(V(T(0.3), T(-0.2), T(0.1)), T(0));
  EXPECT_EQ(f.covariance(), p0);
  f.propagate(V(T(0.3), T(-0.2), T(0.1)), T(0.01));
  f.propagate(V(T(0.3), T(-0.2), T(0.1)), T(-0.01));
  EXPECT_LE(angular_distance(f.attitude(), q0), tol<T>(8));  // two steps and one renormalisation: a few ε
}

/// Attitude, covariance and bias equal bit for bit (for two separately built filters, whose
/// padding bytes may differ, unlike a copy's).
template <class T>
bool same_state(const AttitudeFilter<T>& a, const AttitudeFilter<T>& b) {
  return a.attitude().coeffs() == b.attitude().coeffs() && a.covariance() == b.covariance() && a.bias() == b.bias();
}

template <class T>
AttitudeFilter<T> moved_filter() {
  AttitudeFilter<T> f(Quaternion<T>(T(0.9), T(0.1), T(-0.3), T(0.2)), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)),
                      GyroNoise<T>{T(1e-3), T(1e-5)});
  f.propagate(Vector3<T>(T(0.1), T(0.2), T(0.3)), T(0.01));
  return f;
}

// Issue 17.6: after a NaN gyro sample the filter is unhealthy, and an update says so (it used to
// return ok with a NaN NIS). The unhealthy check comes first in the status order.
TYPED_TEST(FilterBadInput, UnhealthyFilterReportsUnhealthy) {
  using T = TypeParam;
  using V = Vector3<T>;
  AttitudeFilter<T> f = moved_filter<T>();
  AttitudeFilter<T, GyroBias::fixed> g(Quaternion<T>(), AttitudeFilter<T, GyroBias::fixed>::diagonal_covariance(T(0.1)),
                                       GyroNoise<T>{T(1e-3), T(0)});
  const T nan = std::numeric_limits<T>::quiet_NaN();
  f.propagate(V(nan, T(0), T(0)), T(0.01));
  g.propagate(V(T(0), nan, T(0)), T(0.01));
  ASSERT_FALSE(f.healthy());
  ASSERT_FALSE(g.healthy());
  const AttitudeFilter<T> before = f;
  const V up = V::UnitZ();
  EXPECT_EQ(f.update_direction(V(T(0.1), T(0), T(1)), up, T(0.01)).status, UpdateStatus::unhealthy);
  EXPECT_EQ(g.update_direction(V(T(0.1), T(0), T(1)), up, T(0.01)).status, UpdateStatus::unhealthy);
  EXPECT_EQ(f.update_direction(V(nan, T(0), T(1)), V::Zero(), T(-1)).status, UpdateStatus::unhealthy);  // first in the order
  EXPECT_EQ(f.update_direction(up, up, Matrix3<T>(T(1e-4) * Matrix3<T>::Identity())).status, UpdateStatus::unhealthy);
  EXPECT_EQ(f.update_direction(up, up, T(0.01)).nis, T(0));
  EXPECT_TRUE(same_bytes(f, before));
  f.reset(Quaternion<T>(), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)));
  EXPECT_EQ(f.update_direction(V(T(0.1), T(0), T(1)), up, T(0.01)).status, UpdateStatus::ok);
}

// The documented status order: unhealthy, non_finite, zero_vector, not_positive_definite.
TYPED_TEST(FilterBadInput, StatusOrderIsTheDocumentedOne) {
  using T = TypeParam;
  using V = Vector3<T>;
  AttitudeFilter<T> f = moved_filter<T>();
  const AttitudeFilter<T> before = f;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const V up = V::UnitZ();
  const Matrix3<T> bad_r = -Matrix3<T>::Identity();
  EXPECT_EQ(f.update_direction(V::Zero(), up, bad_r).status, UpdateStatus::zero_vector);
  EXPECT_EQ(f.update_direction(V::Zero(), up, T(-1)).status, UpdateStatus::zero_vector);
  EXPECT_EQ(f.update_direction(up, V::Zero(), T(0)).status, UpdateStatus::zero_vector);
  EXPECT_EQ(f.update_direction(V(nan, T(0), T(0)), V::Zero(), bad_r).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(V::Zero(), up, nan).status, UpdateStatus::non_finite);
  EXPECT_EQ(f.update_direction(V::Zero(), up, std::numeric_limits<T>::infinity()).status, UpdateStatus::non_finite);
  EXPECT_TRUE(same_bytes(f, before));
}

// Issue 17.7 and 17.8: any finite non-zero length works. A vector whose squared norm overflows
// (1e160 in double) or underflows (1e-160, and subnormal components) is rescaled by a power of
// two before it is normalised, so a power-of-two multiple gives the unit-length result bit for
// bit. It used to give ok with NIS 1/σ² and a covariance that shrank (overflow), or zero_vector.
TYPED_TEST(FilterBadInput, VectorsOfAnyFiniteLengthAreNormalised) {
  using T = TypeParam;
  using V = Vector3<T>;
  using Lim = std::numeric_limits<T>;
  const V z(T(0.1), T(0), T(1)), r(T(0.1), T(-0.2), T(1));
  AttitudeFilter<T> reference = moved_filter<T>();
  const UpdateResult<T> expected = reference.update_direction(z, r, T(0.01));
  ASSERT_EQ(expected.status, UpdateStatus::ok);
  const T huge = std::ldexp(T(1), Lim::max_exponent - 4);     // |v|² overflows
  const T tiny = std::ldexp(T(1), Lim::min_exponent + 4);     // normal, |v|² underflows
  for (const T scale : {huge, tiny, T(1) / std::sqrt(std::sqrt(Lim::max())), T(2)}) {
    for (int which = 0; which < 3; ++which) {
      AttitudeFilter<T> f = moved_filter<T>();
      const V zs = which == 1 ? z : V(z * scale), rs = which == 0 ? r : V(r * scale);
      const UpdateResult<T> got = f.update_direction(zs, rs, T(0.01));
      EXPECT_EQ(got.status, UpdateStatus::ok) << scale << " " << which;
      EXPECT_EQ(got.nis, expected.nis) << scale << " " << which;
      EXPECT_TRUE(same_state(f, reference)) << scale << " " << which;
    }
  }
  // Subnormal components (exact multiples of the smallest subnormal): the direction survives.
  AttitudeFilter<T> axis_ref = moved_filter<T>(), axis = moved_filter<T>();
  const T sub = Lim::denorm_min();
  ASSERT_EQ(axis_ref.update_direction(V(T(1), T(0), T(4)), V::UnitZ(), T(0.01)).status, UpdateStatus::ok);
  ASSERT_EQ(axis.update_direction(V(sub, T(0), T(4) * sub), V::UnitZ(), T(0.01)).status, UpdateStatus::ok);
  EXPECT_TRUE(same_state(axis, axis_ref));
  // The reproducer (double): the trace must not drop as for a 1/σ² information gain.
  if constexpr (std::is_same_v<T, double>) {
    AttitudeFilter<double> a(Quaternion<double>(), AttitudeFilter<double>::diagonal_covariance(0.1, 0.01), GyroNoise<double>{});
    AttitudeFilter<double> b = a;
    const auto ra = a.update_direction(Eigen::Vector3d(0.1, 0, 1e160), Eigen::Vector3d::UnitZ(), 0.01);
    const auto rb = b.update_direction(Eigen::Vector3d(0.1e-160, 0, 1), Eigen::Vector3d::UnitZ(), 0.01);
    EXPECT_EQ(ra.status, UpdateStatus::ok);
    // The two inputs are the same direction to within 1 ulp of each component.
    EXPECT_NEAR(ra.nis, rb.nis, 1e-12 * rb.nis + 1e-300);
    EXPECT_NEAR(a.covariance().trace(), b.covariance().trace(), 1e-14);
    EXPECT_LE(angular_distance(a.attitude(), b.attitude()), tol<double>(8));
    AttitudeFilter<double> c(Quaternion<double>(), AttitudeFilter<double>::diagonal_covariance(0.1, 0.01), GyroNoise<double>{});
    // An over-long reference 45° from the measurement: applied (it used to be dropped silently).
    const auto rc = c.update_direction(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1e160, 0, 1e160), 0.01);
    EXPECT_EQ(rc.status, UpdateStatus::ok);
    EXPECT_GT(angular_distance(c.attitude(), Quaternion<double>()), 0.1);
  }
}

// Issue 17.9 and the fuzz finding on σ²: σ ≤ 0 (also −0) and a σ whose square over- or
// underflows are not_positive_definite (σ used to be applied as |σ|, and σ² = Inf from a finite σ
// gave non_finite); the boundaries √min and √max themselves are valid.
TYPED_TEST(FilterBadInput, SigmaMustBePositiveWithANormalSquare) {
  using T = TypeParam;
  using V = Vector3<T>;
  using Lim = std::numeric_limits<T>;
  AttitudeFilter<T> f = moved_filter<T>();
  const AttitudeFilter<T> before = f;
  const V z(T(0.1), T(0), T(1)), up = V::UnitZ();
  for (const T sigma : {T(-0.01), T(-1e-30), -Lim::max(), T(0), T(-0.0), Lim::denorm_min(),
                        T(std::sqrt(Lim::min()) / T(2)), T(std::sqrt(Lim::max()) * T(2)), Lim::max()}) {
    EXPECT_EQ(f.update_direction(z, up, sigma).status, UpdateStatus::not_positive_definite) << sigma;
  }
  EXPECT_TRUE(same_bytes(f, before));
  // Valid extremes: applied (a huge σ leaves the state nearly unchanged, a tiny one is rejected by
  // S only if S itself fails; here S ≈ H P Hᵀ + σ² I stays positive definite).
  EXPECT_EQ(f.update_direction(z, up, T(std::sqrt(Lim::max()) / T(2))).status, UpdateStatus::ok);
}

// Issue 17.10: a rank-2 noise matrix in the tangent plane, R = s (I − ĥĥᵀ), is rejected in every
// orientation and at every scale (the h = (0.1, 0.2, 1)/‖·‖ at s = 1e-4 used to be accepted
// in double with NIS 40.8); a genuinely positive definite R at condition number 10³ is accepted.
TYPED_TEST(FilterBadInput, RankTwoTangentPlaneNoiseIsRejected) {
  using T = TypeParam;
  using V = Vector3<T>;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  AttitudeFilter<T> f = moved_filter<T>();
  const AttitudeFilter<T> before = f;
  const V hi = V(T(0.1), T(0.2), T(1)).normalized();
  int accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    const V h = i == 0 ? hi : test::random_unit_vector<T>(rng);
    const T s = i == 0 ? T(1e-4) : T(std::pow(10.0, std::uniform_real_distribution<double>(-8, 2)(rng)));
    const Matrix3<T> r = s * (Matrix3<T>::Identity() - h * h.transpose());
    accepted += f.update_direction(h, V::UnitZ(), r).status != UpdateStatus::not_positive_definite ? 1 : 0;
    const Matrix3<T> r_axis = s * (Matrix3<T>::Identity() - V::Unit(i % 3) * V::Unit(i % 3).transpose());
    accepted += f.update_direction(h, V::UnitZ(), r_axis).status != UpdateStatus::not_positive_definite ? 1 : 0;
  }
  EXPECT_EQ(accepted, 0);
  EXPECT_TRUE(same_bytes(f, before));
  // Positive definite, condition number 10³, rotated: accepted.
  const Quaternion<T> rot = test::random_unit_quaternion<T>(rng);
  const Matrix3<T> m = to_rotation_matrix(rot);
  const Matrix3<T> r_ok = m * Vector3<T>(T(1e-4), T(1e-4), T(1e-7)).asDiagonal() * m.transpose();
  EXPECT_EQ(f.update_direction(V(T(0.1), T(0), T(1)), V::UnitZ(), Matrix3<T>(T(0.5) * (r_ok + r_ok.transpose()))).status,
            UpdateStatus::ok);
}

// Fuzz finding: dt = 0 changes nothing, bit for bit (it used to tick the loop's renormalisation
// schedule, so the attitude could change at the next "due" renormalisation), for both filters.
TYPED_TEST(FilterBadInput, ZeroStepChangesNothing) {
  using T = TypeParam;
  using V = Vector3<T>;
  AttitudeFilter<T> f = moved_filter<T>();
  AttitudeFilter<T, GyroBias::fixed> g(Quaternion<T>(T(0.9), T(0.1), T(-0.3), T(0.2)),
                                       AttitudeFilter<T, GyroBias::fixed>::diagonal_covariance(T(0.1)),
                                       GyroNoise<T>{T(1e-3), T(0)}, V(T(0.01), T(0), T(0)),
                                       RenormalizationPolicy{Renormalization::exact, 1});
  g.propagate(V(T(0.1), T(0.2), T(0.3)), T(0.01));
  const AttitudeFilter<T> f0 = f;
  const AttitudeFilter<T, GyroBias::fixed> g0 = g;
  for (int i = 0; i < 5; ++i) {
    f.propagate(V(T(0.3), T(-0.2), T(0.1)), T(0));
    g.propagate(V(T(0.3), T(-0.2), T(0.1)), T(-0.0));
  }
  EXPECT_TRUE(same_bytes(f, f0));
  EXPECT_TRUE(same_bytes(g, g0));
}

// Fuzz finding: a start q with |q|² out of range (components 1e200 or 1e-200 in double, near the
// limits in float) is q/|q| (normalized() gave 0 or NaN), in the constructor and in reset().
TYPED_TEST(FilterBadInput, StartWithOutOfRangeNormIsNormalised) {
  using T = TypeParam;
  using Lim = std::numeric_limits<T>;
  const Quaternion<T> unit = Quaternion<T>(T(0.5), T(-0.5), T(0.5), T(0.5));
  for (const T scale : {std::ldexp(T(1), Lim::max_exponent - 3), std::ldexp(T(1), Lim::min_exponent + 3),
                        Lim::denorm_min() * T(8), Lim::max() / T(4)}) {
    const Quaternion<T> q(unit.w() * scale, unit.x() * scale, unit.y() * scale, unit.z() * scale);
    AttitudeFilter<T> f(q, AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)), GyroNoise<T>{});
    EXPECT_TRUE(f.healthy()) << scale;
    // k = 2: the power-of-two rescale is exact, then one 1/sqrt and one product per component.
    EXPECT_LE(test::max_abs_diff(f.attitude(), unit), tol<T>(2)) << scale;
    f.reset(Quaternion<T>(), AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)));
    f.reset(q, AttitudeFilter<T>::diagonal_covariance(T(0.1), T(0.01)));
    EXPECT_LE(test::max_abs_diff(f.attitude(), unit), tol<T>(2)) << scale;
  }
}

}  // namespace
}  // namespace hamilton
