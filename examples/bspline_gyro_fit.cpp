// Continuous-time attitude estimation: a cubic RotationBSpline fitted with Ceres to noisy gyro
// samples and a few noisy attitude observations, then compared with the truth.
//
// Truth: a spin about nav z at 0.5 rad/s composed with a 30° coning motion at 2 rad/s,
// q(t) = Exp(α t ẑ) ⊗ [cos β/2, 0, sin β/2 cos Ωt, sin β/2 sin Ωt], whose body rate is
// ω_b = q_c* (α ẑ) q_c + [−2Ω sin²(β/2), −Ω sin β sin Ωt, Ω sin β cos Ωt] (q_c the cone factor).
// Measurements over 6 s: gyro at 200 Hz with white noise 0.005 rad/s per axis; attitude every
// 0.5 s, perturbed in the body frame by 0.01 rad per axis.
// Model: knots every 0.1 s (63 control points); residuals
//   gyro      (ω_b(t_k) − ω̃_k)/σ_g                 Jacobian: angular_velocity_body_jacobians
//   attitude  (q(t_j) ⊖ q̃_j)/σ_a  (right_minus)     Jacobian: J_r⁻¹(r) · attitude_jacobians
// with the control points as 4-double blocks (w x y z) on CeresQuaternionManifold (right, body
// perturbation): the Jacobians of the spline are in that tangent space, and a block's ambient
// Jacobian is the tangent one times right_minus_coeffs_jacobian (its product with the manifold's
// PlusJacobian is the identity). Initial guess: the gyro integrated from the first observation.
// Needs Ceres (libceres-dev); examples/CMakeLists.txt builds it only when Ceres is found.

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/ceres.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/jacobians.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rotation_bspline.hpp"

using hamilton::Quaternion;
using hamilton::RotationBSpline;
using Eigen::Vector3d;

namespace {

constexpr double kSpin = 0.5;            // α, rad/s about nav z
constexpr double kConeRate = 2.0;        // Ω, rad/s
constexpr double kHalfAngle = 0.5236;    // β ≈ 30°
constexpr double kDuration = 6.0;        // s
constexpr double kGyroRate = 200.0;      // Hz
constexpr double kGyroNoise = 0.005;     // σ_g, rad/s
constexpr double kAttitudeEvery = 0.5;   // s
constexpr double kAttitudeNoise = 0.01;  // σ_a, rad
constexpr double kKnotSpacing = 0.1;     // Δt, s
constexpr unsigned kSeed = 20261218u;

Quaternion<double> cone(double t) {
  return Quaternion<double>(std::cos(kHalfAngle / 2), 0.0, std::sin(kHalfAngle / 2) * std::cos(kConeRate * t),
                            std::sin(kHalfAngle / 2) * std::sin(kConeRate * t));
}
Quaternion<double> true_attitude(double t) {
  return hamilton::from_rotation_vector(Vector3d(0, 0, kSpin * t)) * cone(t);
}
Vector3d true_rate(double t) {
  const double b = std::sin(kHalfAngle / 2);
  const Vector3d cone_rate(-2 * kConeRate * b * b, -kConeRate * std::sin(kHalfAngle) * std::sin(kConeRate * t),
                           kConeRate * std::sin(kHalfAngle) * std::cos(kConeRate * t));
  return hamilton::rotate_inverse(cone(t), Vector3d(0, 0, kSpin)) + cone_rate;
}

/// The segment's four control points from Ceres' parameter blocks, as a one-segment spline.
struct Segment {
  std::array<Quaternion<double>, 4> q;
  RotationBSpline<double> spline;
  Segment(double const* const* parameters, double t_start) {
    for (std::size_t m = 0; m < 4; ++m)
      q[m] = Quaternion<double>(parameters[m][0], parameters[m][1], parameters[m][2], parameters[m][3]);
    spline = RotationBSpline<double>(q.data(), 4, t_start, kKnotSpacing);
  }
};

/// Ambient (w x y z) Jacobian of a residual from its tangent Jacobian J (3×3), row-major 3×4.
void write_ambient(const Eigen::Matrix3d& j, const Quaternion<double>& q, double* out) {
  Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> m(out);
  m = j * hamilton::right_minus_coeffs_jacobian(q);
}

class GyroResidual final : public ceres::SizedCostFunction<3, 4, 4, 4, 4> {
 public:
  GyroResidual(double t, double t_start, const Vector3d& measured) : t_(t), t_start_(t_start), measured_(measured) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Segment s(parameters, t_start_);
    const auto j = s.spline.jacobians(t_);
    Eigen::Map<Vector3d> res(residuals);
    res = (j.angular_velocity_body - measured_) / kGyroNoise;
    if (jacobians != nullptr)
      for (std::size_t m = 0; m < 4; ++m)
        if (jacobians[m] != nullptr) write_ambient(j.angular_velocity_body_jacobians[m] / kGyroNoise, s.q[m], jacobians[m]);
    return true;
  }

 private:
  double t_, t_start_;
  Vector3d measured_;
};

class AttitudeResidual final : public ceres::SizedCostFunction<3, 4, 4, 4, 4> {
 public:
  AttitudeResidual(double t, double t_start, const Quaternion<double>& measured)
      : t_(t), t_start_(t_start), measured_(measured) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Segment s(parameters, t_start_);
    const auto j = s.spline.jacobians(t_);
    const Vector3d r = hamilton::right_minus(j.attitude, measured_);
    Eigen::Map<Vector3d> res(residuals);
    res = r / kAttitudeNoise;
    if (jacobians != nullptr) {
      const Eigen::Matrix3d jr_inv = hamilton::right_jacobian_inverse(r) / kAttitudeNoise;
      for (std::size_t m = 0; m < 4; ++m)
        if (jacobians[m] != nullptr) write_ambient(jr_inv * j.attitude_jacobians[m], s.q[m], jacobians[m]);
    }
    return true;
  }

 private:
  double t_, t_start_;
  Quaternion<double> measured_;
};

struct Errors {
  double attitude_rms = 0, attitude_max = 0, rate_rms = 0, rate_max = 0;
};

/// Errors of the spline against the truth on a 1 ms grid over [0, kDuration].
Errors errors_of(const RotationBSpline<double>& s) {
  Errors e;
  const int n = static_cast<int>(kDuration * 1000);
  for (int i = 0; i <= n; ++i) {
    const double t = kDuration * i / n;
    const double a = hamilton::right_minus(s.attitude(t), true_attitude(t)).norm();
    const double w = (s.angular_velocity_body(t) - true_rate(t)).norm();
    e.attitude_rms += a * a;
    e.rate_rms += w * w;
    e.attitude_max = std::max(e.attitude_max, a);
    e.rate_max = std::max(e.rate_max, w);
  }
  e.attitude_rms = std::sqrt(e.attitude_rms / (n + 1));
  e.rate_rms = std::sqrt(e.rate_rms / (n + 1));
  return e;
}

void print(const char* what, const Errors& e) {
  constexpr double deg = 180.0 / 3.14159265358979323846;
  std::printf("%-28s attitude rms %.4f deg, max %.4f deg; rate rms %.5f rad/s, max %.5f rad/s\n", what,
              e.attitude_rms * deg, e.attitude_max * deg, e.rate_rms, e.rate_max);
}

}  // namespace

int main() {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto noise = [&](double sigma) -> Vector3d { return Vector3d(normal(rng), normal(rng), normal(rng)) * sigma; };

  // Measurements.
  const int gyro_count = static_cast<int>(kDuration * kGyroRate) + 1;
  std::vector<double> gyro_t;
  std::vector<Vector3d> gyro;
  for (int k = 0; k < gyro_count; ++k) {
    gyro_t.push_back(k / kGyroRate);
    gyro.push_back(true_rate(gyro_t.back()) + noise(kGyroNoise));
  }
  std::vector<double> att_t;
  std::vector<Quaternion<double>> att;
  for (double t = 0; t <= kDuration + 1e-9; t += kAttitudeEvery) {
    att_t.push_back(t);
    att.push_back(hamilton::right_plus(true_attitude(t), noise(kAttitudeNoise)).normalized());
  }

  // Control point i sits near t = (i − 1)Δt (the cubic's weights at a knot are 1/6, 2/3, 1/6):
  // initialise it from the gyro integrated from the first attitude observation.
  const std::size_t segments = static_cast<std::size_t>(std::lround(kDuration / kKnotSpacing));
  std::vector<Quaternion<double>> cp(segments + 3);
  hamilton::AttitudeLoop<double> loop(att[0]);
  std::size_t k = 0;
  for (std::size_t i = 0; i < cp.size(); ++i) {
    const double t_i = std::clamp((static_cast<double>(i) - 1.0) * kKnotSpacing, 0.0, kDuration);
    while (k + 1 < gyro_t.size() && gyro_t[k + 1] <= t_i + 1e-12) {
      loop.update_rate(gyro[k], gyro_t[k + 1] - gyro_t[k]);
      ++k;
    }
    cp[i] = loop.attitude();
  }
  hamilton::align_control_point_signs(cp.data(), cp.size());
  const RotationBSpline<double> spline(cp, 0.0, kKnotSpacing);
  std::printf("hamilton bspline_gyro_fit: cubic RotationBSpline, %zu control points every %.2f s over %.1f s\n",
              cp.size(), kKnotSpacing, kDuration);
  std::printf("measurements: %d gyro samples (%.0f Hz, sigma %.3f rad/s), %zu attitudes (every %.1f s, sigma %.3f "
              "rad); seed %u\n",
              gyro_count, kGyroRate, kGyroNoise, att.size(), kAttitudeEvery, kAttitudeNoise, kSeed);
  print("initial (gyro integrated):", errors_of(spline));

  ceres::Problem problem;
  for (auto& q : cp) problem.AddParameterBlock(q.data(), 4, new hamilton::CeresQuaternionManifold);
  const auto blocks = [&](double t) {
    const std::size_t s = spline.segment(t).first_control_point;
    return std::array<double*, 4>{cp[s].data(), cp[s + 1].data(), cp[s + 2].data(), cp[s + 3].data()};
  };
  const auto segment_start = [&](double t) {
    return static_cast<double>(spline.segment(t).first_control_point) * kKnotSpacing;
  };
  for (std::size_t j = 0; j < gyro.size(); ++j) {
    const auto b = blocks(gyro_t[j]);
    problem.AddResidualBlock(new GyroResidual(gyro_t[j], segment_start(gyro_t[j]), gyro[j]), nullptr, b[0], b[1], b[2],
                             b[3]);
  }
  for (std::size_t j = 0; j < att.size(); ++j) {
    const auto b = blocks(att_t[j]);
    problem.AddResidualBlock(new AttitudeResidual(att_t[j], segment_start(att_t[j]), att[j]), nullptr, b[0], b[1], b[2],
                             b[3]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  std::printf("ceres: %s, %d iterations, cost %.6g -> %.6g (%zu residuals of 3)\n",
              summary.termination_type == ceres::CONVERGENCE ? "converged" : "NOT converged",
              static_cast<int>(summary.iterations.size()) - 1, summary.initial_cost, summary.final_cost,
              gyro.size() + att.size());
  for (auto& q : cp) q = q.normalized();  // the manifold keeps |q| = 1 to rounding; exact for the report
  print("fitted spline:", errors_of(spline));
  // With an unbiased gyro the attitude observations fix one common rotation; its error is about
  // that of their mean, σ_a √(3/N) (3 axes, N observations).
  std::printf("(noise floors: attitude sigma_a sqrt(3/N) = %.4f deg for N = %zu; gyro sigma_g sqrt(3) = %.5f rad/s per sample)\n",
              kAttitudeNoise * std::sqrt(3.0 / static_cast<double>(att.size())) * 180.0 / 3.14159265358979323846,
              att.size(), kGyroNoise * std::sqrt(3.0));
  return summary.termination_type == ceres::CONVERGENCE ? 0 : 1;
}
