// RotationBSpline evaluation per sample (hamilton/rotation_bspline.hpp), float and double:
//   attitude               q(t) alone, order 4
//   attitude_rate          ω_b(t) (and the attitude it needs), order 4
//   evaluate               q, ω_b, ω̇_b in one pass, order 4
//   jacobians              q, ω_b and their 2·4 control-point Jacobians (right convention), order 4
//   *_dense                the same on dense control points (every Log/Exp on its series branch)
//   attitude_order6        q(t) alone, order 6 (5 Log/Exp pairs instead of 3)
// Inputs: a random walk of 64 control points (neighbours 0.05–0.5 rad apart, Δt = 0.1 s, so
// |ω| up to ≈ 5 rad/s: Log on its atan branch, Exp on its series and sin/cos branches; dense:
// 0.005–0.04 rad) and 1024 random times over the whole range, cycled by a mask: every sample a
// different segment, nothing cached between samples (the view stores no d_j).

#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "bench_support.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/rotation_bspline.hpp"

namespace hamilton::bench {
namespace {

constexpr std::size_t kControlPoints = 64;
constexpr double kKnotSpacing = 0.1;

/// Neighbour angles: 0.05–0.5 rad ("wide": Log's atan branch, Exp's series or sin/cos) or
/// 0.005–0.04 rad ("dense": the series branches of both, no sqrt or trig call).
template <class T>
std::vector<Quaternion<T>> control_points(bool dense = false) {
  std::mt19937_64 rng(kSeed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(dense ? 0.005 : 0.05, dense ? 0.04 : 0.5);
  std::vector<Quaternion<T>> out;
  Quaternion<double> q = Quaternion<double>(n(rng), n(rng), n(rng), n(rng)).normalized();
  for (std::size_t i = 0; i < kControlPoints; ++i) {
    out.push_back(q.cast<T>());
    const Eigen::Vector3d axis = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    q = (q * from_rotation_vector((angle(rng) * axis).eval())).normalized();
  }
  return out;
}

template <class T, int Order>
std::vector<T> times(const RotationBSpline<T, Order>& s) {
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> u(static_cast<double>(s.t_begin()), static_cast<double>(s.t_end()));
  std::vector<T> out(kInputs);
  for (auto& t : out) t = static_cast<T>(u(rng));
  return out;
}

template <class T>
void attitude(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>();
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<Quaternion<T>>(state, [&](std::size_t i) { return s.attitude(ts[i]); });
}

template <class T>
void attitude_rate(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>();
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<Eigen::Matrix<T, 3, 1>>(state, [&](std::size_t i) { return s.angular_velocity_body(ts[i]); });
}

template <class T>
void evaluate(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>();
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<RotationBSplineSample<T>>(state, [&](std::size_t i) { return s.evaluate(ts[i]); });
}

template <class T>
void jacobians(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>();
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<RotationBSplineJacobians<T, 4>>(state, [&](std::size_t i) { return s.jacobians(ts[i]); });
}

template <class T>
void attitude_dense(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>(true);
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<Quaternion<T>>(state, [&](std::size_t i) { return s.attitude(ts[i]); });
}

template <class T>
void evaluate_dense(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>(true);
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<RotationBSplineSample<T>>(state, [&](std::size_t i) { return s.evaluate(ts[i]); });
}

template <class T>
void jacobians_dense(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>(true);
  const RotationBSpline<T> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<RotationBSplineJacobians<T, 4>>(state, [&](std::size_t i) { return s.jacobians(ts[i]); });
}

template <class T>
void attitude_order6(benchmark::State& state) {
  const std::vector<Quaternion<T>> cp = control_points<T>();
  const RotationBSpline<T, 6> s(cp, T(0), T(kKnotSpacing));
  const std::vector<T> ts = times(s);
  cycle_inputs<Quaternion<T>>(state, [&](std::size_t i) { return s.attitude(ts[i]); });
}

BENCHMARK_TEMPLATE(attitude, float);
BENCHMARK_TEMPLATE(attitude, double);
BENCHMARK_TEMPLATE(attitude_rate, float);
BENCHMARK_TEMPLATE(attitude_rate, double);
BENCHMARK_TEMPLATE(evaluate, float);
BENCHMARK_TEMPLATE(evaluate, double);
BENCHMARK_TEMPLATE(jacobians, float);
BENCHMARK_TEMPLATE(jacobians, double);
BENCHMARK_TEMPLATE(attitude_dense, float);
BENCHMARK_TEMPLATE(attitude_dense, double);
BENCHMARK_TEMPLATE(evaluate_dense, float);
BENCHMARK_TEMPLATE(evaluate_dense, double);
BENCHMARK_TEMPLATE(jacobians_dense, double);
BENCHMARK_TEMPLATE(attitude_order6, double);

}  // namespace
}  // namespace hamilton::bench
