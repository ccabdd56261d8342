// RotationBSpline with ceres::Jet scalars (a unit of its own: Jet instantiations are heavy):
//   * the analytic control-point Jacobians (RotationBSpline<double>::jacobians, right and left)
//     against forward-mode autodiff of the spline evaluated in Jet<double, 12>, the 4 control
//     points of the segment perturbed as q_m ⊕ δ_m (resp. δ_m ⊕ q_m) with δ ∈ ℝ¹² the jet's
//     variables, the attitude differenced by right_minus (resp. left_minus) against its value;
//   * the time derivative: a Jet<double, 1> time t gives q̇ through the whole spline (its segment
//     lookup then runs on comparisons, the autodiff branch), and 2 vec(q* q̇) must be ω_b; the
//     same for ω̇_b from a Jet time through angular_velocity_body.
// Both sides are double computations of the same derivatives by different routes: the tolerance
// is k·ε·S with k = 32 (as in test_rotation_bspline_jacobians.cpp), S = 1 for the attitude and
// |ω| + 1/Δt for ω_b (|ω̇| + |ω|/Δt + 1/Δt² for ω̇_b).

#include <gtest/gtest.h>

#if HAMILTON_HAVE_CERES_JET

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "bspline_support.hpp"
#include "error_in_eps.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/rotation_bspline.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using J12 = ceres::Jet<double, 12>;
using J1 = ceres::Jet<double, 1>;
using test::MaxErrorInEps;

constexpr double kDt = 0.05;
constexpr double kEps = std::numeric_limits<double>::epsilon();

template <class Jet>
Quaternion<Jet> constant(const Quaternion<double>& q) {
  return Quaternion<Jet>(Jet(q.w()), Jet(q.x()), Jet(q.y()), Jet(q.z()));
}

void check_side(PerturbationSide side, const char* what, long double min_angle, long double max_angle) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxErrorInEps eq{std::string(what) + ": attitude Jacobians vs Jet (eps)"},
      ew{std::string(what) + ": omega_body Jacobians vs Jet (eps*S)"};
  for (int n = 0; n < 40; ++n) {
    const std::vector<Quaternion<double>> cp = test::random_control_points<double>(rng, 8, min_angle, max_angle);
    const RotationBSpline<double> s(cp, 0.0, kDt);
    std::uniform_real_distribution<double> when(0.0, s.t_end());
    for (int i = 0; i < 10; ++i) {
      const double t = i == 0 ? 0.1 : when(rng);  // a knot, then random times
      const RotationBSplineJacobians<double, 4> a = s.jacobians(t, side);
      const std::size_t first = a.first_control_point;
      // The segment's control points in Jet, perturbed by the 12 variables.
      std::array<Quaternion<J12>, 4> q;
      for (int m = 0; m < 4; ++m) {
        Eigen::Matrix<J12, 3, 1> d;
        for (int c = 0; c < 3; ++c) d(c) = J12(0.0, 3 * m + c);
        const Quaternion<J12> base = constant<J12>(cp[first + static_cast<std::size_t>(m)]);
        q[static_cast<std::size_t>(m)] = side == PerturbationSide::right ? right_plus(base, d) : left_plus(base, d);
      }
      const double t_local = t - static_cast<double>(first) * kDt;  // the view starts at the segment
      const RotationBSpline<J12> segment(q.data(), 4, J12(0.0), J12(kDt));
      const RotationBSplineSample<J12> v = segment.evaluate(J12(t_local));
      const Quaternion<J12> value = constant<J12>(a.attitude);
      const Eigen::Matrix<J12, 3, 1> diff =
          side == PerturbationSide::right ? right_minus(v.attitude, value) : left_minus(v.attitude, value);
      const double sw = a.angular_velocity_body.norm() + 1.0 / kDt;
      for (int m = 0; m < 4; ++m) {
        const auto im = static_cast<std::size_t>(m);
        Eigen::Matrix3d jq, jw;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            jq(r, c) = diff(r).v[3 * m + c];
            jw(r, c) = v.angular_velocity_body(r).v[3 * m + c];
          }
        const double e_q = (jq - a.attitude_jacobians[im]).cwiseAbs().maxCoeff();
        const double e_w = (jw - a.angular_velocity_body_jacobians[im]).cwiseAbs().maxCoeff();
        eq.add(static_cast<long double>(e_q / kEps));
        ew.add(static_cast<long double>(e_w / (kEps * sw)));
        EXPECT_LE(e_q, 32 * kEps) << "m = " << m << ", t = " << t;
        EXPECT_LE(e_w, 32 * kEps * sw) << "m = " << m << ", t = " << t;
      }
      // The values: the same operations, except that Jet divides by multiplying with a rounded
      // reciprocal (test_autodiff.cpp): one more rounding in each of Log's two divisions, so the
      // bound of the attitude against long double (16ε, test_rotation_bspline.cpp).
      EXPECT_LE(test::max_abs_diff(Quaternion<double>(v.attitude.w().a, v.attitude.x().a, v.attitude.y().a,
                                                      v.attitude.z().a),
                                   a.attitude),
                16 * kEps);
    }
  }
  eq.print();
  ew.print();
}

TEST(RotationBSplineJet, RightJacobiansMatchAutodiff) { check_side(PerturbationSide::right, "right", 0.02L, 1.0L); }

TEST(RotationBSplineJet, LeftJacobiansMatchAutodiff) { check_side(PerturbationSide::left, "left", 0.02L, 1.0L); }

TEST(RotationBSplineJet, RightJacobiansNearHalfTurnNeighbours) {
  // Neighbours π − 1e-2 to π − 1e-4 apart: J_r⁻¹(d_j) near its largest (π²/4 entries), Log's
  // direction still decided (w ≥ 5e-5 ≫ ε).
  check_side(PerturbationSide::right, "near pi", test::kPiLD - 1e-2L, test::kPiLD - 1e-4L);
}

TEST(RotationBSplineJet, TimeDerivativesThroughTheWholeSpline) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxErrorInEps ew{"omega_body vs 2 vec(q* dq/dt) by autodiff in t (eps*S1)"},
      ea{"omega_dot_body vs d(omega_body)/dt by autodiff in t (eps*S2)"};
  for (int n = 0; n < 20; ++n) {
    const std::vector<Quaternion<double>> cp = test::random_control_points<double>(rng, 16, 0.02L, 0.6L);
    std::vector<Quaternion<J1>> cp_jet;
    for (const auto& p : cp) cp_jet.push_back(constant<J1>(p));
    const RotationBSpline<double> s(cp, 0.3, kDt);
    const RotationBSpline<J1> sj(cp_jet, J1(0.3), J1(kDt));
    std::uniform_real_distribution<double> when(s.t_begin(), s.t_end());
    for (int i = 0; i < 100; ++i) {
      const double t = when(rng);
      const RotationBSplineSample<double> r = s.evaluate(t);
      EXPECT_EQ(sj.segment(J1(t, 0)).first_control_point, s.segment(t).first_control_point) << t;
      const Quaternion<J1> q = sj.attitude(J1(t, 0));
      const Quaternion<double> qv(q.w().a, q.x().a, q.y().a, q.z().a), qd(q.w().v[0], q.x().v[0], q.y().v[0], q.z().v[0]);
      const Eigen::Vector3d w_ad = 2.0 * (qv.conjugate() * qd).vec();
      const Eigen::Matrix<J1, 3, 1> wj = sj.angular_velocity_body(J1(t, 0));
      const Eigen::Vector3d a_ad(wj(0).v[0], wj(1).v[0], wj(2).v[0]);
      const double s1 = r.angular_velocity_body.norm() + 1.0 / kDt;
      const double s2 = r.angular_acceleration_body.norm() + r.angular_velocity_body.norm() / kDt + 1.0 / (kDt * kDt);
      const double e_w = (w_ad - r.angular_velocity_body).norm(), e_a = (a_ad - r.angular_acceleration_body).norm();
      ew.add(static_cast<long double>(e_w / (kEps * s1)));
      ea.add(static_cast<long double>(e_a / (kEps * s2)));
      EXPECT_LE(e_w, 32 * kEps * s1) << t;
      EXPECT_LE(e_a, 32 * kEps * s2) << t;
    }
  }
  ew.print();
  ea.print();
}

}  // namespace
}  // namespace hamilton

#else
TEST(RotationBSplineJet, SkippedWithoutCeres) { GTEST_SKIP() << "ceres/jet.h not found"; }
#endif
