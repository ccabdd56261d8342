// attitude_filter.hpp, the Jacobians of the update against central differences: the direction
// Jacobian [h]× and the two reset Jacobians (J_r for the residual placed as Exp(δθ̂ + ε), the
// filter's R(Exp(δθ̂))ᵀ for Exp(ε) ⊗ Exp(δθ̂); see the header's derivation), and the property
// that makes the filter's choice the consistent one: a residual along the update's null
// direction is a rotation about the reference at the new estimate.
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

// h(q ⊗ Exp(δ)) = R(q ⊗ Exp(δ))ᵀ r ≈ h + [h]× δ: the Jacobian sign for the right perturbation.
TEST(AttitudeFilterJacobians, DirectionJacobianIsPlusSkewOfH) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
    const Eigen::Vector3d r = test::random_unit_vector<double>(rng);
    const Eigen::Vector3d h = predict_direction(q, r);
    Eigen::Matrix3d numeric;
    const double e = 1e-6;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d d = e * Eigen::Vector3d::Unit(j);
      numeric.col(j) = (predict_direction(right_plus(q, d), r) - predict_direction(right_plus(q, -d), r)) / (2 * e);
    }
    worst = std::max(worst, (numeric - skew(h)).cwiseAbs().maxCoeff());
  }
  std::printf("[ max err ] direction Jacobian vs central differences: %.2e\n", worst);
  EXPECT_LE(worst, 1e-9);  // central differences at 1e-6: truncation ~1e-13, rounding ~1e-10
}

// Placement (a) of the header's derivation: after injecting δθ̂, the new error of
// q_true = q̂ ⊗ Exp(δθ̂ + ε) has ∂δθ⁺/∂ε = J_r(δθ̂) = I − ½[δθ̂]× + O(|δθ̂|²): G = I − ½[δθ̂]× is
// its first-order form (Sola §6.3), the reset the filter used before (it is not the one that
// keeps the unobservable yaw: see the next two tests).
TEST(AttitudeFilterJacobians, ResetJacobianIsFirstOrderInTheCorrection) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (const double size : {1e-3, 1e-2, 0.1}) {
    double worst = 0;
    for (int i = 0; i < 200; ++i) {
      const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
      const Eigen::Vector3d dhat = size * test::random_unit_vector<double>(rng);
      const Quaternion<double> q_plus = right_plus(q, dhat);
      Eigen::Matrix3d numeric;
      const double e = 1e-6;
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d d = e * Eigen::Vector3d::Unit(j);
        numeric.col(j) = (right_minus(right_plus(q, Eigen::Vector3d(dhat + d)), q_plus) -
                          right_minus(right_plus(q, Eigen::Vector3d(dhat - d)), q_plus)) / (2 * e);
      }
      const Eigen::Matrix3d g = Eigen::Matrix3d::Identity() - 0.5 * skew(dhat);
      worst = std::max(worst, (numeric - g).cwiseAbs().maxCoeff());
      EXPECT_LE((numeric - right_jacobian(dhat)).cwiseAbs().maxCoeff(), 1e-8);
    }
    std::printf("[ max err ] reset G = I - [dtheta]x/2 vs exact, |dtheta| = %.0e: %.2e (|dtheta|^2/6 = %.2e)\n", size,
                worst, size * size / 6);
    EXPECT_LE(worst, size * size / 6 + 1e-8);  // the dropped term is [δθ̂]×²/6
  }
}

// The filter's reset G = R(Exp(δθ̂))ᵀ is the exact Jacobian of the new error for the residual placed
// before the correction, q_true = q̂ ⊗ Exp(ε) ⊗ Exp(δθ̂): δθ⁺ = Log(Exp(−δθ̂) ⊗ Exp(ε) ⊗ Exp(δθ̂)),
// checked by central differences at ε = 0 for corrections up to 1 rad.
TEST(AttitudeFilterJacobians, FilterResetIsTheJacobianOfTheResidualBeforeTheCorrection) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  double worst = 0;
  for (const double size : {1e-3, 1e-2, 0.1, 1.0}) {
    for (int i = 0; i < 200; ++i) {
      const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
      const Eigen::Vector3d dhat = size * test::random_unit_vector<double>(rng);
      const Quaternion<double> q_plus = right_plus(q, dhat);
      Eigen::Matrix3d numeric;
      const double e = 1e-6;
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d d = e * Eigen::Vector3d::Unit(j);
        numeric.col(j) = (right_minus(right_plus(right_plus(q, d), dhat), q_plus) -
                          right_minus(right_plus(right_plus(q, Eigen::Vector3d(-d)), dhat), q_plus)) / (2 * e);
      }
      const Eigen::Matrix3d g = to_rotation_matrix(from_rotation_vector(dhat)).transpose();
      worst = std::max(worst, (numeric - g).cwiseAbs().maxCoeff());
    }
  }
  std::printf("[ max err ] reset G = R(Exp(dtheta))^T vs central differences: %.2e\n", worst);
  EXPECT_LE(worst, 1e-9);  // central differences at 1e-6 of a function with O(1) curvature: rounding ~1e-10
}

// Why the filter uses it: a residual along the update's null direction u = R(q̂)ᵀ r (gravity: the
// rotation about nav-up) is, after the correction, exactly the same rotation about r applied to
// the new estimate, q̂ ⊗ Exp(α u) ⊗ Exp(δθ̂) = Exp_n(α r) ⊗ q̂⁺, and G carries u to the new
// estimate's null direction R(q̂⁺)ᵀ r. J_r(δθ̂) (Sola's G to first order) does not: it turns u by
// half the correction, and the difference is first order in δθ̂.
TEST(AttitudeFilterJacobians, FilterResetKeepsTheUnobservableDirection) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  double worst_q = 0, worst_u = 0, least_jr = 1e300;
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
    const Eigen::Vector3d r = test::random_unit_vector<double>(rng);
    const Eigen::Vector3d dhat = 0.5 * test::random_unit_vector<double>(rng);
    const double alpha = std::uniform_real_distribution<double>(-3, 3)(rng);
    const Eigen::Vector3d u = predict_direction(q, r);
    const Quaternion<double> q_plus = right_plus(q, dhat);
    const Quaternion<double> lhs = right_plus(right_plus(q, Eigen::Vector3d(alpha * u)), dhat);
    const Quaternion<double> rhs = from_rotation_vector(Eigen::Vector3d(alpha * r)) * q_plus;
    worst_q = std::max(worst_q, angular_distance(lhs, rhs));
    const Eigen::Matrix3d g = to_rotation_matrix(from_rotation_vector(dhat)).transpose();
    const Eigen::Vector3d u_plus = predict_direction(q_plus, r);
    worst_u = std::max(worst_u, (g * u - u_plus).norm());
    least_jr = std::min(least_jr, (right_jacobian(dhat) * u - u_plus).norm() / dhat.cross(u).norm());
  }
  std::printf("[ max err ] residual about r after the correction: %.2e rad; |G u - u+| %.2e; "
              "J_r misses u+ by >= %.3f |dtheta x u|\n", worst_q, worst_u, least_jr);
  EXPECT_LE(worst_q, 1e-14);  // four products and two exponentials: a few tens of ε
  EXPECT_LE(worst_u, 1e-14);  // the same rotation computed two ways
  EXPECT_GT(least_jr, 0.3);   // ½|δθ̂ × u| to first order
}

// The filter applies that reset: one 3-state update against the Kalman update written out
// (S⁻¹ by the adjugate, Joseph form), then P ← G P Gᵀ with G = R(Exp(δθ̂))ᵀ, δθ̂ read back from
// the estimate.
TEST(AttitudeFilterJacobians, UpdateCovarianceIsJosephThenFilterReset) {
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const Quaternion<double> q = test::random_unit_quaternion<double>(rng);
    Eigen::Matrix3d a;
    a << test::random_vector<double>(rng), test::random_vector<double>(rng), test::random_vector<double>(rng);
    const Eigen::Matrix3d p0 = 0.1 * (a * a.transpose() + 0.1 * Eigen::Matrix3d::Identity());
    AttitudeFilter<double, GyroBias::fixed> f(q, p0, GyroNoise<double>{});
    const Eigen::Vector3d r = test::random_unit_vector<double>(rng);
    const Eigen::Vector3d z = (predict_direction(q, r) + 0.2 * test::random_unit_vector<double>(rng)).normalized();
    const double sigma = 0.05;
    ASSERT_EQ(f.update_direction(z, r, sigma).status, UpdateStatus::ok);
    const Eigen::Vector3d h = predict_direction(q, r);
    const Eigen::Matrix3d hm = skew(h), rm = sigma * sigma * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d k = p0 * hm.transpose() * (hm * p0 * hm.transpose() + rm).inverse();
    const Eigen::Matrix3d ikh = Eigen::Matrix3d::Identity() - k * hm;
    const Eigen::Matrix3d pj = ikh * p0 * ikh.transpose() + k * rm * k.transpose();
    const Eigen::Vector3d dhat = k * (z - h);
    EXPECT_LE((right_minus(f.attitude(), q) - dhat).norm(), 1e-12);
    const Eigen::Matrix3d g = to_rotation_matrix(from_rotation_vector(dhat)).transpose();
    worst = std::max(worst, (f.covariance() - g * pj * g.transpose()).cwiseAbs().maxCoeff() / pj.cwiseAbs().maxCoeff());
  }
  std::printf("[ max err ] update covariance vs Joseph + R(Exp(dtheta))^T reset: %.2e relative\n", worst);
  // The adjugate inverse and the Cholesky solve of S round differently: S's condition number (up
  // to ~1e3 here) times a few ε.
  EXPECT_LE(worst, 1e-11);
}

}  // namespace
}  // namespace hamilton
