// hamilton-bench: custom-main
// The algebra (quaternion.hpp) beside Eigen::Quaternion doing the same operation on the same
// pre-generated inputs, in the same binary: product p*q, conjugate, inverse, normalize and
// right division (Eigen: p * q.inverse()), float and double.
// Names are "<operation>/<scalar>/hamilton|eigen"; the ratio table at the end pairs them.
//
// What is measured: one operation per iteration on inputs cycled from 1024-entry tables (index
// masked, so nothing folds to a constant and everything stays in L1); the result goes through
// DoNotOptimize, so each iteration is loads + the operation + one store of the result, the same
// for both libraries. Iterations are independent: this is throughput, not latency.
// The "*_chain" variants feed each result into the next operation (r = r * q[i]; r = r / q[i]),
// which measures latency and keeps the compiler from overlapping iterations.
//
// Run: bench_algebra --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

#include "bench_support.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/quaternion.hpp"

namespace {

using hamilton::Quaternion;
using hamilton::bench::kInputMask;

template <class T>
using EigenQuaternions = std::vector<Eigen::Quaternion<T>, Eigen::aligned_allocator<Eigen::Quaternion<T>>>;

template <class T>
EigenQuaternions<T> eigen_copies(const std::vector<Quaternion<T>>& qs) {
  EigenQuaternions<T> out;
  out.reserve(qs.size());
  for (const auto& q : qs) out.push_back(hamilton::to_eigen(q));
  return out;
}

/// The same inputs for both libraries: unit quaternions (p, q) and general ones (g).
template <class T>
struct Inputs {
  std::vector<Quaternion<T>> p = hamilton::bench::random_unit_quaternions<T>(hamilton::bench::kSeed);
  std::vector<Quaternion<T>> q = hamilton::bench::random_unit_quaternions<T>(hamilton::bench::kSeed + 1);
  std::vector<Quaternion<T>> g = hamilton::bench::random_quaternions<T>(hamilton::bench::kSeed + 2);
  EigenQuaternions<T> ep = eigen_copies(p);
  EigenQuaternions<T> eq = eigen_copies(q);
  EigenQuaternions<T> eg = eigen_copies(g);
};

template <class T>
const Inputs<T>& inputs() {
  static const Inputs<T> in;
  return in;
}

// Every throughput benchmark: `op(in, k)` returns the result for input index k.
template <class T, class Op>
void run(benchmark::State& state, Op op) {
  const Inputs<T>& in = inputs<T>();
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = op(in, i & kInputMask);
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// --- product ---------------------------------------------------------------------------------
template <class T>
void product_hamilton(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return in.p[k] * in.q[k]; });
}
template <class T>
void product_eigen(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return Eigen::Quaternion<T>(in.ep[k] * in.eq[k]); });
}

// --- conjugate -------------------------------------------------------------------------------
template <class T>
void conjugate_hamilton(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return in.g[k].conjugate(); });
}
template <class T>
void conjugate_eigen(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return Eigen::Quaternion<T>(in.eg[k].conjugate()); });
}

// --- inverse (general, non-unit inputs: the division by |q|² is real work) ---------------------
template <class T>
void inverse_hamilton(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return in.g[k].inverse(); });
}
template <class T>
void inverse_eigen(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return Eigen::Quaternion<T>(in.eg[k].inverse()); });
}

// --- normalize -------------------------------------------------------------------------------
template <class T>
void normalize_hamilton(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return in.g[k].normalized(); });
}
template <class T>
void normalize_eigen(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return Eigen::Quaternion<T>(in.eg[k].normalized()); });
}

// --- right division p q⁻¹ ----------------------------------------------------------------------
template <class T>
void division_hamilton(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return in.p[k] / in.g[k]; });
}
template <class T>
void division_eigen(benchmark::State& s) {
  run<T>(s, [](const Inputs<T>& in, std::size_t k) { return Eigen::Quaternion<T>(in.ep[k] * in.eg[k].inverse()); });
}

// --- dependent chains (latency) ----------------------------------------------------------------
template <class T>
void product_chain_hamilton(benchmark::State& state) {
  const Inputs<T>& in = inputs<T>();
  Quaternion<T> r = in.p[0];
  std::size_t i = 0;
  for (auto _ : state) {
    r = r * in.q[i & kInputMask];
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
template <class T>
void product_chain_eigen(benchmark::State& state) {
  const Inputs<T>& in = inputs<T>();
  Eigen::Quaternion<T> r = in.ep[0];
  std::size_t i = 0;
  for (auto _ : state) {
    r = r * in.eq[i & kInputMask];
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
template <class T>
void normalize_chain_hamilton(benchmark::State& state) {
  // r ← normalize(r + g[i]): the sum keeps r from converging to a fixed point.
  const Inputs<T>& in = inputs<T>();
  Quaternion<T> r = in.p[0];
  std::size_t i = 0;
  for (auto _ : state) {
    r = (r + in.p[i & kInputMask]).normalized();
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
template <class T>
void normalize_chain_eigen(benchmark::State& state) {
  const Inputs<T>& in = inputs<T>();
  Eigen::Quaternion<T> r = in.ep[0];
  std::size_t i = 0;
  for (auto _ : state) {
    r = Eigen::Quaternion<T>(r.coeffs() + in.ep[i & kInputMask].coeffs()).normalized();
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

#define HAMILTON_BENCH_PAIR(op)                                   \
  BENCHMARK(op##_hamilton<float>)->Name(#op "/float/hamilton");   \
  BENCHMARK(op##_eigen<float>)->Name(#op "/float/eigen");         \
  BENCHMARK(op##_hamilton<double>)->Name(#op "/double/hamilton"); \
  BENCHMARK(op##_eigen<double>)->Name(#op "/double/eigen")

HAMILTON_BENCH_PAIR(product);
HAMILTON_BENCH_PAIR(conjugate);
HAMILTON_BENCH_PAIR(inverse);
HAMILTON_BENCH_PAIR(normalize);
HAMILTON_BENCH_PAIR(division);
HAMILTON_BENCH_PAIR(product_chain);
HAMILTON_BENCH_PAIR(normalize_chain);

}  // namespace

int main(int argc, char** argv) { return hamilton::bench::run_with_ratio_table(argc, argv); }
