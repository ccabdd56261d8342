// hamilton-bench: custom-main
// Micro-benchmarks of the quaternion-loop step functions (quaternion_loop.hpp) beside the Eigen
// code a user would otherwise write, float and double, then the ratio table hamilton / Eigen.
//
// Every benchmark carries its attitude from one iteration to the next, as the 10 kHz loop does,
// so what is measured is the latency of one update on the loop-carried chain through q (the
// work that depends on the gyro input alone overlaps with it). The state stays in registers
// as in a real loop: each iteration ends with ClobberMemory() and the final state goes through
// DoNotOptimize() after the loop; every iteration feeds the next, so none can be dropped.
// (Forcing the state through memory every iteration with DoNotOptimize adds a store-to-load
// round trip to the chain, 5-12 ns here, which measures the benchmark rather than the step.) Inputs are cycled from
// 1024 pre-generated random samples: body rates with components in ±10 rad/s at dt = 1e-4 s (the step angles of a 10
// kHz loop), and gyro increments with components in ±1e-3 rad.
//
//   first_order      integrate_first_order + normalized()   |  q.coeffs() += ½ dt (q ⊗ ω).coeffs(); q.normalize()
//   exponential      integrate_exponential (no normalisation)|  q * Quaternion(AngleAxis(|ω|dt, ω/|ω|))
//   exponential_nav  integrate_exponential_nav               |  Quaternion(AngleAxis(|ω|dt, ω/|ω|)) * q
//   update_rate      AttitudeLoop::update_rate (default policy: first-order renormalisation every 8)
//                                                            |  (q * Quaternion(AngleAxis(...))).normalized()
//   coning_one_plus_previous  AttitudeLoop::update_increment |  φ = Δθ + prev × Δθ / 12; prev = Δθ;
//                                                               (q * Quaternion(AngleAxis(|φ|, φ/|φ|))).normalized()
// The Eigen side of update_rate and coning_one_plus_previous is the idiomatic code with a
// normalisation every step (what a user writes); hamilton's loop object renormalises by its policy.

#include <benchmark/benchmark.h>

#include <string>

#include <Eigen/Geometry>

#include "bench_support.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/quaternion_loop.hpp"

namespace {

using hamilton::Quaternion;
using hamilton::Vector3;
namespace hb = hamilton::bench;

template <class T>
T step_dt() {
  return T(1e-4);
}

template <class T>
const std::vector<Vector3<T>>& rates() {
  static const std::vector<Vector3<T>> r = hb::random_vectors<T>(10.0);
  return r;
}

template <class T>
const std::vector<Vector3<T>>& increments() {
  static const std::vector<Vector3<T>> r = hb::random_vectors<T>(1e-3, hb::kSeed + 2);
  return r;
}

template <class T>
Quaternion<T> start_attitude() {
  return hb::random_unit_quaternions<T>().front();
}

// --- first_order -------------------------------------------------------------------------------

template <class T>
void first_order_hamilton(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Quaternion<T> q = start_attitude<T>();
  hb::carry_through(state, w,
                    [&](const Vector3<T>& in) { q = hamilton::integrate_first_order(q, in, dt).normalized(); });
  benchmark::DoNotOptimize(q);
}

template <class T>
void first_order_eigen(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Eigen::Quaternion<T> q = hamilton::to_eigen(start_attitude<T>());
  hb::carry_through(state, w, [&](const Vector3<T>& v) {
    q.coeffs() += (T(0.5) * dt) * (q * Eigen::Quaternion<T>(T(0), v.x(), v.y(), v.z())).coeffs();
    q.normalize();
  });
  benchmark::DoNotOptimize(q);
}

// --- exponential and exponential_nav -----------------------------------------------------------

template <class T>
void exponential_hamilton(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Quaternion<T> q = start_attitude<T>();
  hb::carry_through(state, w, [&](const Vector3<T>& in) { q = hamilton::integrate_exponential(q, in, dt); });
  benchmark::DoNotOptimize(q);
}

template <class T>
void exponential_eigen(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Eigen::Quaternion<T> q = hamilton::to_eigen(start_attitude<T>());
  hb::carry_through(state, w, [&](const Vector3<T>& v) {
    q = q * Eigen::Quaternion<T>(Eigen::AngleAxis<T>(v.norm() * dt, v / v.norm()));
  });
  benchmark::DoNotOptimize(q);
}

template <class T>
void exponential_nav_hamilton(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Quaternion<T> q = start_attitude<T>();
  hb::carry_through(state, w, [&](const Vector3<T>& in) { q = hamilton::integrate_exponential_nav(q, in, dt); });
  benchmark::DoNotOptimize(q);
}

template <class T>
void exponential_nav_eigen(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Eigen::Quaternion<T> q = hamilton::to_eigen(start_attitude<T>());
  hb::carry_through(state, w, [&](const Vector3<T>& v) {
    q = Eigen::Quaternion<T>(Eigen::AngleAxis<T>(v.norm() * dt, v / v.norm())) * q;
  });
  benchmark::DoNotOptimize(q);
}

// --- update_rate -------------------------------------------------------------------------------

template <class T>
void update_rate_hamilton(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  hamilton::AttitudeLoop<T> loop(start_attitude<T>());
  hb::carry_through(state, w, [&](const Vector3<T>& in) { loop.update_rate(in, dt); });
  benchmark::DoNotOptimize(loop);
}

template <class T>
void update_rate_eigen(benchmark::State& state) {
  const auto& w = rates<T>();
  const T dt = step_dt<T>();
  Eigen::Quaternion<T> q = hamilton::to_eigen(start_attitude<T>());
  hb::carry_through(state, w, [&](const Vector3<T>& v) {
    q = (q * Eigen::Quaternion<T>(Eigen::AngleAxis<T>(v.norm() * dt, v / v.norm()))).normalized();
  });
  benchmark::DoNotOptimize(q);
}

// --- coning_one_plus_previous -------------------------------------------------------------------

template <class T>
void coning_one_plus_previous_hamilton(benchmark::State& state) {
  const auto& d = increments<T>();
  hamilton::AttitudeLoop<T> loop(start_attitude<T>());
  hb::carry_through(state, d, [&](const Vector3<T>& in) { loop.update_increment(in); });
  benchmark::DoNotOptimize(loop);
}

template <class T>
void coning_one_plus_previous_eigen(benchmark::State& state) {
  const auto& d = increments<T>();
  Eigen::Quaternion<T> q = hamilton::to_eigen(start_attitude<T>());
  Vector3<T> previous = Vector3<T>::Zero();
  hb::carry_through(state, d, [&](const Vector3<T>& current) {
    const Vector3<T> phi = current + previous.cross(current) / T(12);
    previous = current;
    q = (q * Eigen::Quaternion<T>(Eigen::AngleAxis<T>(phi.norm(), phi / phi.norm()))).normalized();
  });
  benchmark::DoNotOptimize(q);
  benchmark::DoNotOptimize(previous);
}

template <class T>
void register_pair(const std::string& op, const char* scalar, void (*hamilton_fn)(benchmark::State&),
                   void (*eigen_fn)(benchmark::State&)) {
  benchmark::RegisterBenchmark((op + "/" + scalar + "/hamilton").c_str(), hamilton_fn);
  benchmark::RegisterBenchmark((op + "/" + scalar + "/eigen").c_str(), eigen_fn);
}

template <class T>
void register_all(const char* scalar) {
  register_pair<T>("first_order", scalar, first_order_hamilton<T>, first_order_eigen<T>);
  register_pair<T>("exponential", scalar, exponential_hamilton<T>, exponential_eigen<T>);
  register_pair<T>("exponential_nav", scalar, exponential_nav_hamilton<T>, exponential_nav_eigen<T>);
  register_pair<T>("update_rate", scalar, update_rate_hamilton<T>, update_rate_eigen<T>);
  register_pair<T>("coning_one_plus_previous", scalar, coning_one_plus_previous_hamilton<T>,
                   coning_one_plus_previous_eigen<T>);
}

}  // namespace

int main(int argc, char** argv) {
  register_all<float>("float");
  register_all<double>("double");
  return hamilton::bench::run_with_ratio_table(argc, argv);
}
