// hamilton::CeresQuaternionManifold / CeresQuaternionManifoldLeft (include/hamilton/ceres.hpp).
//
//   * Ceres' own manifold invariants (ceres/manifold_test_utils.h: Plus(x, 0) = x,
//     Minus(Plus(x, δ), x) = δ, Plus(x, Minus(y, x)) = y, Plus/MinusJacobian against Ridders'
//     numeric differentiation, MinusJacobian · PlusJacobian = I, RightMultiplyByPlusJacobian),
//     with Ceres' tolerance for its numeric differentiation;
//   * the same properties measured in ε, and the Jacobians against ceres::Jet autodiff of Plus
//     and Minus (which run hamilton's own right_plus / right_minus on Jets);
//   * the relation to ceres::QuaternionManifold (left, half-angle) and EigenQuaternionManifold;
//   * real solves through ceres::Problem with AutoDiffCostFunction residuals on a quaternion
//     block with this manifold: point registration (noise-free, known rotation) and rotation
//     averaging (noise in symmetric pairs, so the known rotation is the exact minimiser).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ceres/autodiff_cost_function.h>
#include <ceres/jet.h>
#include <ceres/manifold.h>
#include <ceres/manifold_test_utils.h>
#include <ceres/problem.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hamilton/ceres.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/rigid_transform_map.hpp"
#include "hamilton/rotation.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::make_rng;
using test::seed_trace;
using Vec4 = Eigen::Vector4d;
using Vec3 = Eigen::Vector3d;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

struct MaxError {
  std::string what;
  double value = 0;
  void update(double e) {
    if (e > value || std::isnan(e)) value = e;
  }
  void print() const { std::printf("[ max err ] %-60s %8.3f eps\n", what.c_str(), value); }
};

template <class Manifold>
class CeresManifold : public ::testing::Test {};
using Manifolds = ::testing::Types<CeresQuaternionManifold, CeresQuaternionManifoldLeft>;
struct ManifoldNames {
  template <class M>
  static std::string GetName(int) {
    return std::is_same_v<M, CeresQuaternionManifold> ? "right" : "left";
  }
};
TYPED_TEST_SUITE(CeresManifold, Manifolds, ManifoldNames);

template <class M>
const char* side_name() {
  return std::is_same_v<M, CeresQuaternionManifold> ? "right" : "left";
}

template <class Rng>
Vec3 random_tangent(Rng& rng, double max_angle) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return test::random_unit_vector<double>(rng) * (u(rng) * max_angle);
}

/// Ceres' EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD, which names its matchers and ceres::Vector
/// unqualified.
void expect_ceres_invariants(const ceres::Manifold& manifold, const ceres::Vector& x, const ceres::Vector& delta,
                             const ceres::Vector& y, double tolerance) {
  using namespace ceres;  // NOLINT(google-build-using-namespace): for the macro's unqualified names
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, tolerance);
}

TYPED_TEST(CeresManifold, CeresInvariantsHold) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const TypeParam manifold;
  EXPECT_EQ(manifold.AmbientSize(), 4);
  EXPECT_EQ(manifold.TangentSize(), 3);
  for (int i = 0; i < 200; ++i) {
    const Vec4 x = test::random_unit_quaternion<double>(rng).coeffs();
    Vec4 y = test::random_unit_quaternion<double>(rng).coeffs();
    // Ceres compares Plus(x, Minus(y, x)) with y coefficient-wise, so y must be the sign that
    // ⊖ reaches (x* ⊗ y with w ≥ 0); the sign-free property is checked below.
    if (x.dot(y) < 0) y = -y;
    const ceres::Vector xv = x, yv = y;
    const ceres::Vector delta = random_tangent(rng, kPi - 0.01);
    // 1e-9: the accuracy Ceres' own manifold tests ask of Ridders' numeric differentiation.
    expect_ceres_invariants(manifold, xv, delta, yv, 1e-9);
  }
}

TYPED_TEST(CeresManifold, InvariantsInEpsilon) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const TypeParam m;
  const std::string side = side_name<TypeParam>();
  MaxError minus_plus{"Minus(Plus(x, d), x) - d, |d| < pi, " + side};
  MaxError plus_minus{"angle(Plus(x, Minus(y, x)), y), " + side};
  MaxError jac_identity{"MinusJacobian * PlusJacobian - I, " + side};
  for (int i = 0; i < 20000; ++i) {
    const Quaternion<double> x = test::random_unit_quaternion<double>(rng);
    const Quaternion<double> y = test::random_unit_quaternion<double>(rng);
    const Vec3 d = random_tangent(rng, kPi - 1e-3);
    Vec4 xd;
    Vec3 back, ymx;
    ASSERT_TRUE(m.Plus(x.data(), d.data(), xd.data()));
    ASSERT_TRUE(m.Minus(xd.data(), x.data(), back.data()));
    minus_plus.update((back - d).cwiseAbs().maxCoeff() / kEps);
    ASSERT_TRUE(m.Minus(y.data(), x.data(), ymx.data()));
    ASSERT_LE(ymx.norm(), kPi * (1 + 4 * kEps));  // shortest path
    Vec4 again;
    ASSERT_TRUE(m.Plus(x.data(), ymx.data(), again.data()));
    plus_minus.update(angular_distance(QuaternionMap<const double>(again.data()), y) / kEps);
    // Plus(x, 0) = x bit for bit: exp(0) is exactly 1.
    Vec4 same;
    const Vec3 zero = Vec3::Zero();
    ASSERT_TRUE(m.Plus(x.data(), zero.data(), same.data()));
    ASSERT_EQ(same, x.coeffs());
    double plus_j[12], minus_j[12];
    ASSERT_TRUE(m.PlusJacobian(x.data(), plus_j));
    ASSERT_TRUE(m.MinusJacobian(x.data(), minus_j));
    const Eigen::Map<const Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> pj(plus_j);
    const Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> mj(minus_j);
    jac_identity.update((mj * pj - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() / kEps);
  }
  minus_plus.print();
  plus_minus.print();
  jac_identity.print();
  // As right_minus(right_plus(q, d), q) in test_perturbation (product rounding ×2 by Log, ×π): 16.
  EXPECT_LE(minus_plus.value, 16);
  // The angle between Plus(x, Minus(y, x)) and y: the rounding of the product and the Log, 16.
  EXPECT_LE(plus_minus.value, 16);
  // Four products per entry of halved and 2/|x|²-scaled coefficients: measured 2; bound 8.
  EXPECT_LE(jac_identity.value, 8);
}

/// Plus and Minus as templates, so that ceres::Jet can differentiate exactly what the manifold
/// computes (the manifold's own Plus and Minus run right_plus / left_plus on doubles).
template <class M, class T>
Quaternion<T> plus_t(const Quaternion<T>& x, const Eigen::Matrix<T, 3, 1>& d) {
  return std::is_same_v<M, CeresQuaternionManifold> ? right_plus(x, d) : left_plus(x, d);
}
template <class M, class T>
Eigen::Matrix<T, 3, 1> minus_t(const Quaternion<T>& y, const Quaternion<T>& x) {
  return std::is_same_v<M, CeresQuaternionManifold> ? right_minus(y, x) : left_minus(y, x);
}

TYPED_TEST(CeresManifold, JacobiansMatchJetAutodiff) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  using J = ceres::Jet<double, 4>;
  const TypeParam m;
  const std::string side = side_name<TypeParam>();
  MaxError plus_err{"PlusJacobian vs Jet, " + side};
  MaxError minus_err{"MinusJacobian vs Jet, " + side};
  for (int i = 0; i < 5000; ++i) {
    const Quaternion<double> x = test::random_unit_quaternion<double>(rng);
    // Plus: seed δ.
    const Eigen::Matrix<J, 3, 1> d(J(0.0, 0), J(0.0, 1), J(0.0, 2));
    const Quaternion<J> xp = plus_t<TypeParam>(x.cast<J>(), d);
    Eigen::Matrix<double, 4, 3> plus_ad;
    for (int r = 0; r < 4; ++r) plus_ad.row(r) = xp.coeffs()(r).v.template head<3>().transpose();
    // Minus: seed y = x + ε in the four coefficients.
    const Quaternion<J> y(J(x.w(), 0), J(x.x(), 1), J(x.y(), 2), J(x.z(), 3));
    const Eigen::Matrix<J, 3, 1> ym = minus_t<TypeParam>(y, x.cast<J>());
    Eigen::Matrix<double, 3, 4> minus_ad;
    for (int r = 0; r < 3; ++r) minus_ad.row(r) = ym(r).v.transpose();
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> pj;
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> mj;
    ASSERT_TRUE(m.PlusJacobian(x.data(), pj.data()));
    ASSERT_TRUE(m.MinusJacobian(x.data(), mj.data()));
    plus_err.update((pj - plus_ad).cwiseAbs().maxCoeff() / kEps);
    minus_err.update((mj - minus_ad).cwiseAbs().maxCoeff() / kEps);
  }
  plus_err.print();
  minus_err.print();
  // At δ = 0 the Jet derivative of x ⊗ exp(δ/2) is exactly ½ x ⊗ [0; I] (exp's series gives the
  // exact ½); the Minus derivative rounds 2/|x|² and |x|² once each: 4.
  EXPECT_LE(plus_err.value, 1);
  EXPECT_LE(minus_err.value, 4);
}

TEST(CeresManifoldRelations, CeresQuaternionManifoldIsLeftAndHalfAngle) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  const ceres::QuaternionManifold ceres_wxyz;
  const ceres::EigenQuaternionManifold ceres_xyzw;
  const CeresQuaternionManifoldLeft left;
  MaxError plus{"ceres::QuaternionManifold::Plus(x, d) vs left Plus(x, 2d)"};
  MaxError minus{"ceres::QuaternionManifold::Minus(y, x) vs left Minus(y, x) / 2"};
  MaxError eigen_plus{"ceres::EigenQuaternionManifold::Plus on xyzw vs left Plus(2d)"};
  int long_way = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quaternion<double> x = test::random_unit_quaternion<double>(rng);
    const Quaternion<double> y = test::random_unit_quaternion<double>(rng);
    const Vec3 d = random_tangent(rng, 1.5);
    const Vec3 d2 = 2 * d;
    Vec4 a, b;
    ASSERT_TRUE(ceres_wxyz.Plus(x.data(), d.data(), a.data()));
    ASSERT_TRUE(left.Plus(x.data(), d2.data(), b.data()));
    plus.update((a - b).cwiseAbs().maxCoeff() / kEps);
    // Eigen's manifold: the same map on x y z w storage.
    const Vec4 x_xyzw(x.x(), x.y(), x.z(), x.w());
    Vec4 e;
    ASSERT_TRUE(ceres_xyzw.Plus(x_xyzw.data(), d.data(), e.data()));
    eigen_plus.update((Vec4(e(3), e(0), e(1), e(2)) - b).cwiseAbs().maxCoeff() / kEps);
    Vec3 mc, ml;
    ASSERT_TRUE(ceres_wxyz.Minus(y.data(), x.data(), mc.data()));
    ASSERT_TRUE(left.Minus(y.data(), x.data(), ml.data()));
    if ((y * x.conjugate()).w() >= 0) {
      minus.update((mc - ml / 2).cwiseAbs().maxCoeff() / kEps);
    } else {
      // Ceres' Minus does not take the shorter way: it returns the rotation by 2π − θ about
      // the opposite axis, of length (2π − |ml|)/2 > π/2.
      ++long_way;
      EXPECT_NEAR(mc.norm(), (2 * kPi - ml.norm()) / 2, 1e-12);
    }
  }
  plus.print();
  minus.print();
  eigen_plus.print();
  std::printf("[ ceres ] ceres::QuaternionManifold::Minus took the long way round in %d of 10000 pairs\n", long_way);
  // Two different evaluations of the same product (Ceres' cos/sin against hamilton's exp(δ/2)):
  // a few roundings each.
  EXPECT_LE(plus.value, 8);
  EXPECT_LE(minus.value, 8);
  EXPECT_LE(eigen_plus.value, 8);
  EXPECT_GT(long_way, 0);
}

// --- Real solves --------------------------------------------------------------------------------

/// r = R(q) p − b for one point pair (registration: b_i = R(q_true) p_i).
struct PointResidual {
  Vec3 p, b;
  template <class T>
  bool operator()(const T* q, T* r) const {
    const QuaternionMap<const T> qm(q);
    const Eigen::Matrix<T, 3, 1> rp = rotate(qm, p.cast<T>().eval());
    for (int i = 0; i < 3; ++i) r[i] = rp(i) - T(b(i));
    return true;
  }
};

/// r = q ⊖ qᵢ = right_minus(q, qᵢ), the geodesic residual of rotation averaging (|r| is the angle
/// between q and the measurement qᵢ, whatever the sign of either).
struct RotationResidual {
  Quaternion<double> measured;
  template <class T>
  bool operator()(const T* q, T* r) const {
    const QuaternionMap<const T> qm(q);
    const Eigen::Matrix<T, 3, 1> d = right_minus(qm, measured.cast<T>());
    for (int i = 0; i < 3; ++i) r[i] = d(i);
    return true;
  }
};

ceres::Solver::Options solver_options() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = 100;
  o.function_tolerance = 1e-16;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-16;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  return o;
}

template <class M>
void solve_registration(double start_angle, double* worst, int* worst_iterations) {
  auto rng = make_rng();
  for (int trial = 0; trial < 20; ++trial) {
    const Quaternion<double> truth = test::random_unit_quaternion<double>(rng);
    std::vector<PointResidual> data;
    for (int i = 0; i < 10; ++i) {
      const Vec3 p = test::random_vector<double>(rng, 1.0);
      data.push_back({p, rotate(truth, p)});
    }
    // Start start_angle away from the truth about a random axis.
    Quaternion<double> q = right_plus(truth, Vec3(test::random_unit_vector<double>(rng) * start_angle));
    ceres::Problem problem;
    for (const auto& d : data)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 3, 4>(new PointResidual(d)), nullptr,
                               q.data());
    problem.SetManifold(q.data(), new M);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(), &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
    *worst = std::max(*worst, angular_distance(q, truth));
    *worst_iterations = std::max(*worst_iterations, static_cast<int>(summary.iterations.size()));
    // The block stays unit: Plus does not renormalise, but each step keeps |q| to rounding.
    EXPECT_NEAR(q.norm(), 1.0, 64 * kEps);
  }
}

/// r = T p − b for one point pair, T over RigidTransform<T>::data() (q w x y z, then t).
struct PoseResidual {
  Vec3 p, b;
  template <class T>
  bool operator()(const T* pose, T* r) const {
    const RigidTransformMap<const T> tm(pose);
    const Eigen::Matrix<T, 3, 1> tp = transform(tm, p.cast<T>().eval());
    for (int i = 0; i < 3; ++i) r[i] = tp(i) - T(b(i));
    return true;
  }
};

// The README's pose recipe: a RigidTransform's 7 scalars as one block on
// ProductManifold<CeresQuaternionManifold, EuclideanManifold<3>>.
TEST(CeresPose, ProductManifoldOverRigidTransformDataConverges) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  double worst_angle = 0, worst_translation = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const RigidTransform<double> truth(test::random_unit_quaternion<double>(rng), test::random_vector<double>(rng, 10.0));
    std::vector<PoseResidual> data;
    for (int i = 0; i < 10; ++i) {
      const Vec3 p = test::random_vector<double>(rng, 1.0);
      data.push_back({p, transform(truth, p)});
    }
    RigidTransform<double> pose(right_plus(truth.rotation(), Vec3(test::random_unit_vector<double>(rng) * 1.0)),
                                truth.translation() + test::random_vector<double>(rng, 1.0));
    ceres::Problem problem;
    problem.AddParameterBlock(pose.data(), 7,
                              new ceres::ProductManifold<CeresQuaternionManifold, ceres::EuclideanManifold<3>>());
    for (const auto& d : data)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PoseResidual, 3, 7>(new PoseResidual(d)), nullptr,
                               pose.data());
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(), &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
    worst_angle = std::max(worst_angle, angular_distance(pose.rotation(), truth.rotation()));
    worst_translation = std::max(worst_translation, (pose.translation() - truth.translation()).norm() / 10.0);
  }
  std::printf("[ solve ] pose on ProductManifold: worst angle %.3g rad (%.1f eps), translation %.1f eps of |t| = 10\n",
              worst_angle, worst_angle / kEps, worst_translation / kEps);
  // Noise-free data, as the rotation-only solves: the solver stops a few ε from the truth (64 ε).
  EXPECT_LE(worst_angle, 64 * kEps);
  EXPECT_LE(worst_translation, 64 * kEps);
}

TYPED_TEST(CeresManifold, PointRegistrationConvergesToTheKnownRotation) {
  SCOPED_TRACE(seed_trace());
  for (double start : {0.5, 2.0, 3.0}) {
    double worst = 0;
    int iterations = 0;
    solve_registration<TypeParam>(start, &worst, &iterations);
    std::printf(
        "[ solve ] registration, %s, start %.1f rad away: worst angle error %.3g rad (%.1f eps), <= %d iterations\n",
        side_name<TypeParam>(), start, worst, worst / kEps, iterations);
    // Noise-free data: the minimum is the true rotation with zero cost; the solver stops when the
    // step is below parameter_tolerance, a few ε of rotation: 64 ε.
    EXPECT_LE(worst, 64 * kEps) << "start " << start;
  }
}

TYPED_TEST(CeresManifold, RotationAveragingConvergesToTheKnownMean) {
  SCOPED_TRACE(seed_trace());
  auto rng = make_rng();
  double worst = 0, worst_in_resolution = 0;
  int worst_iterations = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Quaternion<double> truth = test::random_unit_quaternion<double>(rng);
    // Measurements in symmetric pairs truth ⊕ ±n (n up to 0.5 rad, random sign of each
    // quaternion): the residuals at truth are ∓n, the gradient Σ J_r⁻¹(rᵢ)ᵀ rᵢ = Σ rᵢ = 0, so
    // truth is the exact minimiser (the Karcher mean), for either manifold.
    std::vector<Quaternion<double>> measured;
    for (int i = 0; i < 8; ++i) {
      const Vec3 n = random_tangent(rng, 0.5);
      measured.push_back(right_plus(truth, n));
      measured.push_back(-right_plus(truth, Vec3(-n)));
    }
    // Start 2 rad from the truth (the averaging cost is not convex over all of SO(3)).
    Quaternion<double> q = right_plus(truth, Vec3(test::random_unit_vector<double>(rng) * 2.0));
    ceres::Problem problem;
    for (const auto& mq : measured)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RotationResidual, 3, 4>(new RotationResidual{mq}),
                               nullptr, q.data());
    problem.SetManifold(q.data(), new TypeParam);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(), &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
    // The residuals do not vanish at the optimum (cost C ≈ ½ Σ|nᵢ|²), and a trust-region solver
    // accepts a step only when the cost it evaluates decreases: an error e raises the cost by
    // ½ N e² (Hessian ≈ N·I for N measurements), which rounding hides below ε·C. So the optimum
    // can be located only to e ≈ √(2εC/N) ≈ 5e-9 rad here, by any such solver; the error is
    // measured in that unit.
    const double resolution = std::sqrt(2 * kEps * summary.final_cost / static_cast<double>(measured.size()));
    worst_in_resolution = std::max(worst_in_resolution, angular_distance(q, truth) / resolution);
    worst = std::max(worst, angular_distance(q, truth));
    worst_iterations = std::max(worst_iterations, static_cast<int>(summary.iterations.size()));
  }
  std::printf(
      "[ solve ] rotation averaging, %s: worst angle error %.3g rad (%.2f x sqrt(2 eps C/N)), <= %d iterations\n",
      side_name<TypeParam>(), worst, worst_in_resolution, worst_iterations);
  // Within 4 resolutions (a few ulps of cost noise, e ∝ √k): measured 1.01 (right), 0.43 (left).
  EXPECT_LE(worst_in_resolution, 4);
  EXPECT_LE(worst, 1e-7);
}

}  // namespace
}  // namespace hamilton
