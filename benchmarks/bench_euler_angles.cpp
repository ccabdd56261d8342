// hamilton-bench: custom-main
// Euler angles both ways, hamilton beside the Eigen code a user would otherwise write:
//   angles -> quaternion: Quaternion(AngleAxis(a0, e0) * AngleAxis(a1, e1) * AngleAxis(a2, e2));
//   quaternion -> angles: q.toRotationMatrix().eulerAngles(i0, i1, i2).
// "ZYX" / "ZYZ": the sequence fixed at compile time (template form); "runtime": the sequence is
// read per call from a random table of the 12 sequences (run-time argument; Eigen gets the
// same axes at run time). Inputs cycle through 1024 pre-generated entries.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "bench_support.hpp"
#include "hamilton/euler_angles.hpp"
#include "hamilton/interop.hpp"

namespace {

using hamilton::EulerFrame;
using hamilton::EulerSequence;
using hamilton::Quaternion;
using hamilton::bench::kInputMask;
using hamilton::bench::kInputs;

std::vector<EulerSequence> random_sequences() {
  std::mt19937_64 rng(hamilton::bench::kSeed + 7);
  std::uniform_int_distribution<int> pick(0, 11);
  std::vector<EulerSequence> out(kInputs);
  for (auto& s : out) s = static_cast<EulerSequence>(pick(rng));
  return out;
}

template <class T>
std::vector<Eigen::Matrix<T, 3, 1>> random_angles() {
  return hamilton::bench::random_vectors<T>(3.0);  // components uniform in [−3, 3] rad
}

template <class T>
std::vector<Eigen::Quaternion<T>> to_eigen_all(const std::vector<Quaternion<T>>& qs) {
  std::vector<Eigen::Quaternion<T>> out;
  out.reserve(qs.size());
  for (const auto& q : qs) out.push_back(hamilton::to_eigen(q));
  return out;
}

// --- angles -> quaternion ---------------------------------------------------------------------

template <class T>
void from_euler_ZYX_hamilton(benchmark::State& state) {
  const auto angles = random_angles<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    auto q = hamilton::from_euler_angles<EulerSequence::ZYX, EulerFrame::intrinsic>(angles[i++ & kInputMask]);
    benchmark::DoNotOptimize(q);
  }
}

template <class T>
void from_euler_ZYX_eigen(benchmark::State& state) {
  using V = Eigen::Matrix<T, 3, 1>;
  const auto angles = random_angles<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    const V& a = angles[i++ & kInputMask];
    Eigen::Quaternion<T> q(Eigen::AngleAxis<T>(a[0], V::UnitZ()) * Eigen::AngleAxis<T>(a[1], V::UnitY()) *
                           Eigen::AngleAxis<T>(a[2], V::UnitX()));
    benchmark::DoNotOptimize(q);
  }
}

template <class T>
void from_euler_runtime_hamilton(benchmark::State& state) {
  const auto angles = random_angles<T>();
  const auto seqs = random_sequences();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kInputMask;
    auto q = hamilton::from_euler_angles(seqs[k], EulerFrame::intrinsic, angles[k]);
    benchmark::DoNotOptimize(q);
  }
}

template <class T>
void from_euler_runtime_eigen(benchmark::State& state) {
  using V = Eigen::Matrix<T, 3, 1>;
  const auto angles = random_angles<T>();
  const auto seqs = random_sequences();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kInputMask;
    const auto ax = hamilton::euler_sequence_axes(seqs[k]);
    const V& a = angles[k];
    Eigen::Quaternion<T> q(Eigen::AngleAxis<T>(a[0], V::Unit(ax[0])) * Eigen::AngleAxis<T>(a[1], V::Unit(ax[1])) *
                           Eigen::AngleAxis<T>(a[2], V::Unit(ax[2])));
    benchmark::DoNotOptimize(q);
  }
}

// --- quaternion -> angles ---------------------------------------------------------------------

template <class T, EulerSequence S>
void to_euler_fixed_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    auto a = hamilton::to_euler_angles<S, EulerFrame::intrinsic>(qs[i++ & kInputMask]);
    benchmark::DoNotOptimize(a);
  }
}

template <class T, EulerSequence S>
void to_euler_fixed_eigen(benchmark::State& state) {
  constexpr auto ax = hamilton::euler_sequence_axes(S);
  const auto qs = to_eigen_all(hamilton::bench::random_unit_quaternions<T>());
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Matrix<T, 3, 1> a = qs[i++ & kInputMask].toRotationMatrix().eulerAngles(ax[0], ax[1], ax[2]);
    benchmark::DoNotOptimize(a);
  }
}

template <class T>
void to_euler_runtime_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const auto seqs = random_sequences();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kInputMask;
    auto a = hamilton::to_euler_angles(qs[k], seqs[k], EulerFrame::intrinsic);
    benchmark::DoNotOptimize(a);
  }
}

template <class T>
void to_euler_runtime_eigen(benchmark::State& state) {
  const auto qs = to_eigen_all(hamilton::bench::random_unit_quaternions<T>());
  const auto seqs = random_sequences();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & kInputMask;
    const auto ax = hamilton::euler_sequence_axes(seqs[k]);
    Eigen::Matrix<T, 3, 1> a = qs[k].toRotationMatrix().eulerAngles(ax[0], ax[1], ax[2]);
    benchmark::DoNotOptimize(a);
  }
}

#define HAMILTON_EULER_BENCH_PAIR(op, fn, T, name)                      \
  BENCHMARK_TEMPLATE(fn##_hamilton, T)->Name(#op "/" name "/hamilton"); \
  BENCHMARK_TEMPLATE(fn##_eigen, T)->Name(#op "/" name "/eigen")

HAMILTON_EULER_BENCH_PAIR(from_euler_ZYX, from_euler_ZYX, float, "float");
HAMILTON_EULER_BENCH_PAIR(from_euler_ZYX, from_euler_ZYX, double, "double");
HAMILTON_EULER_BENCH_PAIR(from_euler_runtime, from_euler_runtime, float, "float");
HAMILTON_EULER_BENCH_PAIR(from_euler_runtime, from_euler_runtime, double, "double");
BENCHMARK_TEMPLATE(to_euler_fixed_hamilton, float, EulerSequence::ZYX)->Name("to_euler_ZYX/float/hamilton");
BENCHMARK_TEMPLATE(to_euler_fixed_eigen, float, EulerSequence::ZYX)->Name("to_euler_ZYX/float/eigen");
BENCHMARK_TEMPLATE(to_euler_fixed_hamilton, double, EulerSequence::ZYX)->Name("to_euler_ZYX/double/hamilton");
BENCHMARK_TEMPLATE(to_euler_fixed_eigen, double, EulerSequence::ZYX)->Name("to_euler_ZYX/double/eigen");
BENCHMARK_TEMPLATE(to_euler_fixed_hamilton, float, EulerSequence::ZYZ)->Name("to_euler_ZYZ/float/hamilton");
BENCHMARK_TEMPLATE(to_euler_fixed_eigen, float, EulerSequence::ZYZ)->Name("to_euler_ZYZ/float/eigen");
BENCHMARK_TEMPLATE(to_euler_fixed_hamilton, double, EulerSequence::ZYZ)->Name("to_euler_ZYZ/double/hamilton");
BENCHMARK_TEMPLATE(to_euler_fixed_eigen, double, EulerSequence::ZYZ)->Name("to_euler_ZYZ/double/eigen");
HAMILTON_EULER_BENCH_PAIR(to_euler_runtime, to_euler_runtime, float, "float");
HAMILTON_EULER_BENCH_PAIR(to_euler_runtime, to_euler_runtime, double, "double");

}  // namespace

int main(int argc, char** argv) { return hamilton::bench::run_with_ratio_table(argc, argv); }
