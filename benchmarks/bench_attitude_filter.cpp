// hamilton-bench: custom-main
// The cost of the error-state attitude filter's propagation (attitude_filter.hpp) per gyro
// sample, beside the bare quaternion loop it wraps, float and double, in the same binary:
//
//   loop             AttitudeLoop::update_rate(ω, dt)                   (the attitude alone)
//   propagate_att    AttitudeFilter<T, GyroBias::fixed>::propagate     (attitude + 3×3 covariance)
//   propagate_bias   AttitudeFilter<T>::propagate                       (attitude + 6×6 covariance with bias)
//   update_direction AttitudeFilter<T>::update_direction (one unit-vector update, for scale)
//
// Each state is carried from one iteration to the next (ClobberMemory per iteration), inputs
// cycled from 1024 random body rates in ±1 rad/s at dt = 1e-3 s (a 1 kHz gyro). After Google
// Benchmark's table the program prints, per scalar, each median CPU time and its ratio to `loop`.
// Run with --benchmark_repetitions=N to get medians (and their spread in the table).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench_support.hpp"
#include "hamilton/attitude_filter.hpp"
#include "hamilton/quaternion_loop.hpp"

namespace {

using hamilton::AttitudeFilter;
using hamilton::GyroBias;
using hamilton::Quaternion;
using hamilton::Vector3;
namespace hb = hamilton::bench;

template <class T>
const std::vector<Vector3<T>>& rates() {
  static const std::vector<Vector3<T>> r = hb::random_vectors<T>(1.0);
  return r;
}

template <class T>
const std::vector<Vector3<T>>& directions() {
  static const std::vector<Vector3<T>> r = [] {
    std::vector<Vector3<T>> v = hb::random_vectors<T>(1.0, hb::kSeed + 3);
    for (auto& x : v) x = (x + Vector3<T>(T(0), T(0), T(3))).normalized();  // near "up"
    return v;
  }();
  return r;
}

template <class T>
hamilton::GyroNoise<T> noise() {
  return {T(2e-4), T(2e-5)};
}

template <class T>
void loop(benchmark::State& state) {
  const auto& w = rates<T>();
  hamilton::AttitudeLoop<T> l(hb::random_unit_quaternions<T>().front());
  std::size_t i = 0;
  for (auto _ : state) {
    l.update_rate(w[i++ & hb::kInputMask], T(1e-3));
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(l);
}

template <class T, GyroBias B>
void propagate(benchmark::State& state) {
  const auto& w = rates<T>();
  using F = AttitudeFilter<T, B>;
  F f(hb::random_unit_quaternions<T>().front(), F::diagonal_covariance(T(0.1), T(0.01)), noise<T>());
  std::size_t i = 0;
  for (auto _ : state) {
    f.propagate(w[i++ & hb::kInputMask], T(1e-3));
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(f);
}

template <class T>
void update_direction(benchmark::State& state) {
  const auto& z = directions<T>();
  using F = AttitudeFilter<T>;
  F f(Quaternion<T>(), F::diagonal_covariance(T(0.1), T(0.01)), noise<T>());
  const Vector3<T> up = Vector3<T>::UnitZ();
  std::size_t i = 0;
  for (auto _ : state) {
    // Re-inflate P now and then so that the gain does not decay to nothing (outside the update).
    if ((i & 255) == 0) f.reset(f.attitude(), F::diagonal_covariance(T(0.1), T(0.01)), f.bias());
    benchmark::DoNotOptimize(f.update_direction(z[i++ & hb::kInputMask], up, T(0.01)));
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(f);
}

/// hb::MedianReporter with the table of ratios to the bare loop.
class LoopRatioReporter : public hb::MedianReporter {
 public:
  /// "operation/scalar  ns  ratio to loop/scalar".
  void print_table() const {
    std::printf("\n%-28s %10s %14s\n", "operation/scalar (median CPU)", "ns", "ratio to loop");
    for (const char* scalar : {"float", "double"}) {
      const auto base = medians_.find(std::string("loop/") + scalar);
      if (base == medians_.end()) continue;
      for (const char* op : {"loop", "propagate_att", "propagate_bias", "update_direction"}) {
        const auto it = medians_.find(std::string(op) + "/" + scalar);
        if (it == medians_.end()) continue;
        std::printf("%-28s %10.2f %14.2f\n", it->first.c_str(), it->second, it->second / base->second);
      }
    }
  }
};

template <class T>
void register_all(const char* scalar) {
  const std::string s = scalar;
  benchmark::RegisterBenchmark(("loop/" + s).c_str(), loop<T>);
  benchmark::RegisterBenchmark(("propagate_att/" + s).c_str(), propagate<T, GyroBias::fixed>);
  benchmark::RegisterBenchmark(("propagate_bias/" + s).c_str(), propagate<T, GyroBias::estimated>);
  benchmark::RegisterBenchmark(("update_direction/" + s).c_str(), update_direction<T>);
}

}  // namespace

int main(int argc, char** argv) {
  register_all<float>("float");
  register_all<double>("double");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  LoopRatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_table();
  benchmark::Shutdown();
  return 0;
}
