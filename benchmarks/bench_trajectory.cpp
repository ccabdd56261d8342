// Attitude trajectories through the same 16 keyframes (unequal spacing, steps up to 1.5 rad),
// evaluated at 1024 pre-generated random times (cycled by a mask), per sample:
//   spline_attitude     RotationSpline::attitude(t)
//   spline_rate         RotationSpline::angular_velocity_body(t)
//   spline_state        RotationSpline::evaluate(t): attitude, ω_b and ω̇_b in one pass
//   squad               the key's segment (binary search), u, squad with precomputed
//                       unequal-spacing control points (squad_control_points)
//   slerp_chain         the key's segment (binary search), u, slerp between its keys
//   spline_build        make_rotation_spline over the 16 keys (natural ends), per spline
// SciPy's RotationSpline.__call__ on the same kind of keys is measured by a Python timeit
// (docs/performance.md has both figures).
// Run: bench_trajectory --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "bench_support.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/rotation_spline.hpp"
#include "hamilton/squad.hpp"

namespace hamilton::bench {
namespace {

constexpr std::size_t kKeys = 16;

template <class T>
struct Trajectory {
  std::vector<T> times;
  std::vector<Quaternion<T>> keys, before, after;
  std::vector<T> samples;
  std::array<RotationSplineKnot<T>, kKeys> knots;
  RotationSpline<T> spline;

  Trajectory() {
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> dt(0.2, 2.0), step(-0.85, 0.85);
    Quaternion<double> q = Quaternion<double>::identity();
    double t = 0;
    for (std::size_t i = 0; i < kKeys; ++i) {
      times.push_back(static_cast<T>(t));
      keys.push_back(q.cast<T>());
      q = (q * from_rotation_vector(Eigen::Vector3d(step(rng), step(rng), step(rng)))).normalized();
      t += dt(rng);
    }
    before = after = keys;
    for (std::size_t i = 1; i + 1 < kKeys; ++i) {
      const SquadControlPoints<T> s =
          squad_control_points(keys[i - 1], keys[i], keys[i + 1], times[i] - times[i - 1], times[i + 1] - times[i]);
      before[i] = s.before;
      after[i] = s.after;
    }
    std::uniform_real_distribution<double> u(static_cast<double>(times.front()), static_cast<double>(times.back()));
    for (std::size_t i = 0; i < kInputs; ++i) samples.push_back(static_cast<T>(u(rng)));
    spline = make_rotation_spline(times.data(), keys.data(), kKeys, knots.data(), knots.size()).spline;
  }
  /// The segment of t and its parameter u ∈ [0, 1].
  std::pair<std::size_t, T> segment(const T& t) const {
    const auto it = std::upper_bound(times.begin() + 1, times.end() - 1, t);
    const std::size_t i = static_cast<std::size_t>(it - times.begin()) - 1;
    return {i, (t - times[i]) / (times[i + 1] - times[i])};
  }
};

template <class T>
const Trajectory<T>& trajectory() {
  static const Trajectory<T> t;
  return t;
}

template <class T>
void spline_attitude(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.spline.attitude(tr.samples[i++ & kInputMask]));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void spline_rate(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.spline.angular_velocity_body(tr.samples[i++ & kInputMask]));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void spline_state(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tr.spline.evaluate(tr.samples[i++ & kInputMask]));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void squad_sample(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto [k, u] = tr.segment(tr.samples[i++ & kInputMask]);
    benchmark::DoNotOptimize(squad(tr.keys[k], tr.after[k], tr.before[k + 1], tr.keys[k + 1], u));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void slerp_chain(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto [k, u] = tr.segment(tr.samples[i++ & kInputMask]);
    benchmark::DoNotOptimize(slerp(tr.keys[k], tr.keys[k + 1], u));
  }
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void spline_build(benchmark::State& state) {
  const auto& tr = trajectory<T>();
  std::array<RotationSplineKnot<T>, kKeys> knots;
  for (auto _ : state) {
    benchmark::DoNotOptimize(make_rotation_spline(tr.times.data(), tr.keys.data(), kKeys, knots.data(), knots.size()));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(spline_attitude<double>)->Name("spline_attitude/double");
BENCHMARK(spline_rate<double>)->Name("spline_rate/double");
BENCHMARK(spline_state<double>)->Name("spline_state/double");
BENCHMARK(squad_sample<double>)->Name("squad/double");
BENCHMARK(slerp_chain<double>)->Name("slerp_chain/double");
BENCHMARK(spline_build<double>)->Name("spline_build_16_keys/double");
BENCHMARK(spline_attitude<float>)->Name("spline_attitude/float");
BENCHMARK(spline_state<float>)->Name("spline_state/float");
BENCHMARK(squad_sample<float>)->Name("squad/float");
BENCHMARK(slerp_chain<float>)->Name("slerp_chain/float");

}  // namespace
}  // namespace hamilton::bench
