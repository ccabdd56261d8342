#pragma once
// Shared pieces of hamilton's micro-benchmarks:
//   * pre-generated random inputs, cycled through a power-of-two table so that nothing folds
//     to a constant and the working set stays in L1;
//   * a reporter that prints Google Benchmark's usual table and then, for every pair of
//     benchmarks named "<operation>/<scalar>/hamilton" and "<operation>/<scalar>/eigen",
//     the median time of each and the ratio hamilton / eigen (below 1: hamilton is faster).
// A bench file using run_with_ratio_table() defines its own main and carries the marker
// "hamilton-bench: custom-main" so that CMake does not link benchmark_main.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"

namespace hamilton::bench {

/// Inputs per table; a power of two so that `i & kInputMask` cycles through them.
inline constexpr std::size_t kInputs = 1024;
inline constexpr std::size_t kInputMask = kInputs - 1;
inline constexpr unsigned kSeed = 20261213u;

template <class T>
std::vector<Quaternion<T>> random_unit_quaternions(unsigned seed = kSeed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Quaternion<T>> out;
  out.reserve(kInputs);
  while (out.size() < kInputs) {
    const Quaternion<double> q(n(rng), n(rng), n(rng), n(rng));
    if (q.squared_norm() > 1e-6) out.push_back(q.normalized().cast<T>());
  }
  return out;
}

/// General (non-unit) quaternions with N(0, 1) components.
template <class T>
std::vector<Quaternion<T>> random_quaternions(unsigned seed = kSeed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Quaternion<T>> out(kInputs);
  for (auto& q : out) q = Quaternion<double>(n(rng), n(rng), n(rng), n(rng)).cast<T>();
  return out;
}

/// Vectors with components uniform in [−scale, scale].
template <class T>
std::vector<Eigen::Matrix<T, 3, 1>> random_vectors(double scale = 1.0, unsigned seed = kSeed + 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Eigen::Matrix<T, 3, 1>> out(kInputs);
  for (auto& v : out) v = Eigen::Vector3d(u(rng), u(rng), u(rng)).cast<T>();
  return out;
}

/// The loop of a per-input benchmark: r = op(i & kInputMask) on the i-th iteration, r kept
/// alive by DoNotOptimize (R: the type the result is stored as, so that Eigen evaluates it).
template <class R, class Op>
void cycle_inputs(benchmark::State& state, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    R r = op(i & kInputMask);
    benchmark::DoNotOptimize(r);
    ++i;
  }
}

/// The loop of a benchmark that writes `out` in place: op(i & kInputMask) on the i-th iteration,
/// then out's data escapes and memory is clobbered.
template <class Out, class Op>
void cycle_inputs_into(benchmark::State& state, Out& out, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    op(i & kInputMask);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    ++i;
  }
}

/// The loop of a carried-state benchmark: step(inputs[i & kInputMask]) on the i-th iteration,
/// then memory is clobbered (the caller lets its state escape after the loop).
template <class Inputs, class Step>
void carry_through(benchmark::State& state, const Inputs& inputs, Step step) {
  std::size_t i = 0;
  for (auto _ : state) {
    step(inputs[i++ & kInputMask]);
    benchmark::ClobberMemory();
  }
}

/// Console output as usual, plus the medians (or the single run without repetitions) kept
/// per benchmark name (CPU time in ns), for the table a bench file prints after Google's.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool is_median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool is_single = run.run_type == Run::RT_Iteration;
      if (!is_median && !is_single) continue;
      const std::string name = run.run_name.str();
      if (is_single && medians_.count(name) != 0) continue;  // a median, once reported, wins
      // CPU time: on a shared machine it excludes the time the benchmark thread was preempted.
      medians_[name] = run.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
  }

 protected:
  std::map<std::string, double> medians_;
};

/// MedianReporter with the hamilton / eigen ratio table.
class RatioReporter : public MedianReporter {
 public:
  /// Prints "operation/scalar  hamilton ns  eigen ns  ratio" for every complete pair.
  void print_ratio_table() const {
    std::printf("\n%-36s %12s %12s %8s\n", "operation/scalar (median CPU)", "hamilton ns", "eigen ns", "ratio");
    for (const auto& [name, ns] : medians_) {
      const std::string suffix = "/hamilton";
      if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      const std::string op = name.substr(0, name.size() - suffix.size());
      const auto eigen = medians_.find(op + "/eigen");
      if (eigen == medians_.end()) continue;
      std::printf("%-36s %12.2f %12.2f %8.2f\n", op.c_str(), ns, eigen->second, ns / eigen->second);
    }
  }
};

/// main() for a bench file: runs the registered benchmarks, then prints the ratio table.
inline int run_with_ratio_table(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratio_table();
  benchmark::Shutdown();
  return 0;
}

}  // namespace hamilton::bench
