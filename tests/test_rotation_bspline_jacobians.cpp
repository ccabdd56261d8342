// RotationBSpline::jacobians: the attitude and body-rate Jacobians with respect to the control
// points, right (body) and left (navigation) conventions of perturbation.hpp, against long-double
// central differences (finite_differences.hpp) of the spline with one control point perturbed;
// their algebraic identities; and no heap allocation in evaluation (counting_allocator.hpp: this
// unit replaces the global allocation functions).
//
// Reference: f(δ) = right_minus(q(t; q_m ⊕ δ), q(t)) (resp. left_minus / left_plus), and ω_b(t; …),
// differentiated at δ = 0 by the 6th-order central difference with h = 2e-3 rad in long double, on
// the T-rounded control points. Its own error bound: rounding (110/60)·16ε_ld·S/h plus twice the
// Richardson truncation estimate |J(h) − J(2h)|/63.
// Error scales: attitude Jacobians S_q = 1 (entries ≤ 1 + Σ|D_j J⁻¹| ≈ a few), ω Jacobians
// S_ω = |ω| + 1/Δt. Tolerance k·ε_T·S with k = 32 (the D_j, E_j products: three 3×3 products of
// rotations and J_r, J_r⁻¹, each a few ε) plus the reference's bound.
#include "counting_allocator.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "bspline_support.hpp"
#include "error_in_eps.hpp"
#include "finite_differences.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/rotation_bspline.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::ld_eps;
using test::MaxErrorInEps;
using LVec = Eigen::Matrix<long double, 3, 1>;
using LMat = Eigen::Matrix<long double, 3, 3>;

constexpr long double kDt = 0.05L;
constexpr long double kH = test::kCentralDifferenceStep;

template <class T>
class RotationBSplineJacobianTest : public ::testing::Test {};
TYPED_TEST_SUITE(RotationBSplineJacobianTest, test::ScalarTypes, test::ScalarNames);

// The reference Jacobians of control point `index` at time t, and their error bounds.
struct ReferenceJacobians {
  LMat attitude, omega;
  long double attitude_error = 0, omega_error = 0;
};

ReferenceJacobians reference(const std::vector<Quaternion<long double>>& cp, long double t, std::size_t index,
                             PerturbationSide side) {
  const RotationBSpline<long double> base(cp, 0.0L, kDt);
  const Quaternion<long double> q0 = base.attitude(t);
  const LVec w0 = base.angular_velocity_body(t);
  const auto perturbed = [&](const LVec& d) {
    std::vector<Quaternion<long double>> p = cp;
    p[index] = side == PerturbationSide::right ? right_plus(cp[index], d) : left_plus(cp[index], d);
    return p;
  };
  const auto f_q = [&](const LVec& d) {
    const std::vector<Quaternion<long double>> p = perturbed(d);
    const Quaternion<long double> q = RotationBSpline<long double>(p, 0.0L, kDt).attitude(t);
    return LVec(side == PerturbationSide::right ? right_minus(q, q0) : left_minus(q, q0));
  };
  const auto f_w = [&](const LVec& d) {
    const std::vector<Quaternion<long double>> p = perturbed(d);
    return LVec(RotationBSpline<long double>(p, 0.0L, kDt).angular_velocity_body(t) - w0);
  };
  ReferenceJacobians r;
  r.attitude = test::central_difference<3, 3>(f_q, kH);
  r.omega = test::central_difference<3, 3>(f_w, kH);
  const LMat q2 = test::central_difference<3, 3>(f_q, 2 * kH), w2 = test::central_difference<3, 3>(f_w, 2 * kH);
  const long double round = (110.0L / 60.0L) * 16.0L * std::numeric_limits<long double>::epsilon() / kH;
  r.attitude_error = round + 2.0L * (r.attitude - q2).cwiseAbs().maxCoeff() / 63.0L;
  r.omega_error = round * (w0.norm() + 1.0L / kDt) + 2.0L * (r.omega - w2).cwiseAbs().maxCoeff() / 63.0L;
  return r;
}

template <class T>
void check_against_differences(PerturbationSide side, long double min_angle, long double max_angle, const char* what) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxErrorInEps eq{std::string(what) + ": attitude Jacobians (eps)"},
      ew{std::string(what) + ": omega_body Jacobians (eps*S)"};
  long double worst_ref = 0;
  const long double eps = ld_eps<T>();
  for (int n = 0; n < 12; ++n) {
    const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 8, min_angle, max_angle);
    const std::vector<Quaternion<long double>> cp_ld = test::to_long_double(cp);
    const RotationBSpline<T> s(cp, T(0), static_cast<T>(kDt));
    std::uniform_real_distribution<long double> when(0.0L, static_cast<long double>(s.t_end()));
    for (int i = 0; i < 12; ++i) {
      // Random times, and the knots (u = 0) of segments 1 and 3.
      const T t = i == 0 ? T(0.05) : i == 1 ? T(0.15) : static_cast<T>(when(rng));
      const long double tt = static_cast<long double>(t);
      const RotationBSplineJacobians<T, 4> j = s.jacobians(t, side);
      const RotationBSplineSample<T> v = s.evaluate(t);
      EXPECT_EQ(j.attitude.coeffs(), v.attitude.coeffs()) << "the same attitude as evaluate()";
      EXPECT_LE((j.angular_velocity_body - v.angular_velocity_body).cwiseAbs().maxCoeff(),
                test::tol<T>(4) * (v.angular_velocity_body.norm() + T(1) / static_cast<T>(kDt)));
      const long double sw = static_cast<long double>(v.angular_velocity_body.norm()) + 1.0L / kDt;
      for (std::size_t m = 0; m < 4; ++m) {
        const ReferenceJacobians r = reference(cp_ld, tt, j.first_control_point + m, side);
        const long double e_q = (j.attitude_jacobians[m].template cast<long double>() - r.attitude).cwiseAbs().maxCoeff();
        const long double e_w =
            (j.angular_velocity_body_jacobians[m].template cast<long double>() - r.omega).cwiseAbs().maxCoeff();
        eq.add(e_q / eps);
        ew.add(e_w / (eps * sw));
        worst_ref = std::max({worst_ref, r.attitude_error / eps, r.omega_error / (eps * sw)});
        EXPECT_LE(e_q, 32.0L * eps + r.attitude_error) << "m = " << m << ", t = " << static_cast<double>(tt);
        EXPECT_LE(e_w, 32.0L * eps * sw + r.omega_error) << "m = " << m << ", t = " << static_cast<double>(tt);
      }
    }
  }
  eq.print();
  ew.print();
  std::printf("[ ref err ] %s: largest reference bound %.3g eps_T*S\n", what, static_cast<double>(worst_ref));
}

TYPED_TEST(RotationBSplineJacobianTest, RightJacobiansMatchCentralDifferences) {
  check_against_differences<TypeParam>(PerturbationSide::right, 0.02L, 0.6L, "right");
}

TYPED_TEST(RotationBSplineJacobianTest, LeftJacobiansMatchCentralDifferences) {
  check_against_differences<TypeParam>(PerturbationSide::left, 0.02L, 0.6L, "left");
}

TYPED_TEST(RotationBSplineJacobianTest, RightJacobiansNearHalfTurnNeighbours) {
  // |d_j| ∈ [π − 0.1, π − 0.02]: J_r⁻¹(d_j) has entries up to π²/4, still accurate. The stencil
  // reaches 3h = 6e-3 rad, so neighbours closer to π would be pushed across it (where Log turns
  // the other way round) by the reference itself; test_rotation_bspline_jet.cpp goes to π − 1e-4.
  check_against_differences<TypeParam>(PerturbationSide::right, test::kPiLD - 0.1L, test::kPiLD - 0.02L, "near pi");
}

TYPED_TEST(RotationBSplineJacobianTest, IdentitiesOfTheTwoConventions) {
  // Rotating every control point by the same navigation-frame δ rotates q(t) by δ and leaves ω_b
  // alone: Σ_m J^left_m = I for the attitude and 0 for ω_b. Right and left are related by
  // J^left_m = R(q(t)) J^right_m R(q_m)ᵀ (attitude) and J^right_m R(q_m)ᵀ (ω_b).
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxErrorInEps sum_q{"sum of left attitude Jacobians - I (eps)"}, sum_w{"sum of left omega Jacobians (eps/dt)"};
  for (int n = 0; n < 50; ++n) {
    const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 6, 0.02L, 1.0L);
    const RotationBSpline<T> s(cp, T(0), static_cast<T>(kDt));
    std::uniform_real_distribution<double> when(0.0, static_cast<double>(s.t_end()));
    for (int i = 0; i < 20; ++i) {
      const T t = static_cast<T>(when(rng));
      const auto l = s.jacobians(t, PerturbationSide::left);
      const auto r = s.jacobians(t, PerturbationSide::right);
      Matrix3<T> q = -Matrix3<T>::Identity(), w = Matrix3<T>::Zero();
      for (std::size_t m = 0; m < 4; ++m) {
        q += l.attitude_jacobians[m];
        w += l.angular_velocity_body_jacobians[m];
        const Matrix3<T> rm = to_rotation_matrix(cp[r.first_control_point + m]);
        EXPECT_LE((to_rotation_matrix(r.attitude) * r.attitude_jacobians[m] * rm.transpose() - l.attitude_jacobians[m])
                      .cwiseAbs()
                      .maxCoeff(),
                  test::tol<T>(16) * (T(1) + r.attitude_jacobians[m].cwiseAbs().maxCoeff()));
      }
      sum_q.add(static_cast<long double>(q.cwiseAbs().maxCoeff()) / ld_eps<T>());
      sum_w.add(static_cast<long double>(w.cwiseAbs().maxCoeff()) * kDt / ld_eps<T>());
    }
  }
  sum_q.print();
  sum_w.print();
  // The sums cancel terms of size up to a few (attitude) and 1/Δt (ω), each with a few ε.
  EXPECT_LE(sum_q.value, 32.0L);
  EXPECT_LE(sum_w.value, 64.0L);
}

TYPED_TEST(RotationBSplineJacobianTest, EvaluationDoesNotAllocate) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const std::vector<Quaternion<T>> cp = test::random_control_points<T>(rng, 20, 0.05L, 0.5L);
  const RotationBSpline<T> s(cp, T(0), T(0.1));
  test::Sink<T> sink;
  std::uniform_real_distribution<double> when(-0.1, 1.8);
  for (int i = 0; i < test::kCases; ++i) {
    const T t = static_cast<T>(when(rng));
    EXPECT_EQ(test::allocations_in([&] { sink(s.attitude(t).coeffs()); }), 0) << "attitude";
    EXPECT_EQ(test::allocations_in([&] { sink(s.angular_velocity_body(t)); }), 0) << "angular_velocity_body";
    EXPECT_EQ(test::allocations_in([&] { sink(s.angular_velocity_nav(t)); }), 0) << "angular_velocity_nav";
    EXPECT_EQ(test::allocations_in([&] { sink(s.angular_acceleration_body(t)); }), 0) << "angular_acceleration_body";
    EXPECT_EQ(test::allocations_in([&] { sink(s.jacobians(t).attitude_jacobians[1]); }), 0) << "jacobians";
    EXPECT_EQ(test::allocations_in([&] { sink(RotationBSpline<T>(cp, T(0), T(0.1)).evaluate(t).attitude.coeffs()); }), 0)
        << "construction";
  }
}

}  // namespace
}  // namespace hamilton
