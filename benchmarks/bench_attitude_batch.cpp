// hamilton-bench: custom-main
// AttitudeBatch (attitude_batch.hpp): ns per attitude update for N = 1, 16, 1024, 10⁶, float and
// double, beside
//   (a) N scalar AttitudeLoop::update_rate calls on the same rates (array of loops, AoS rates);
//   (b) the arithmetic bound: a register-resident kernel of the same multiply/add mix per
//       attitude (33 multiplications, 22 additions, written as 22 a·b + c and 11 a·b, so a
//       compiler that contracts into FMAs contracts both alike), on the same vector width;
//   (c) the memory bandwidth measured by a STREAM-like triad a[i] = b[i] + s·c[i] in this binary,
//       beside the batch's traffic (4 attitude components read and written, 3 rates read).
// Then two std::threads, each updating a contiguous half through AttitudeBatchView::slice.
//
// Each figure is the median over repetitions of (time of a repetition) / (updates in it), in
// thread CPU time (wall time for the two-thread scaling, against one thread's wall time).
// Run: bench_attitude_batch [--quick] [--sweep] [--json FILE]
//   --sweep: N = 1, 2, 4, …, 65536 instead of 1, 16, 1024, 10⁶ (the figure's x axis);
//   --json:  also write every row, both scalars, and the machine as JSON.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <time.h>

#include <Eigen/Core>

#include "hamilton/attitude_batch.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "machine.hpp"

namespace {

using hamilton::AttitudeBatch;
using hamilton::AttitudeBatchView;
using hamilton::AttitudeLoop;
using hamilton::Quaternion;

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// This thread's CPU time: on a shared machine it leaves out the time the thread was preempted.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Median over `reps` runs of f (after one warm-up run), in seconds of this thread's CPU time,
/// or of wall time when `wall` (for the multi-threaded runs).
template <class F>
double median_seconds(F&& f, int reps, bool wall = false) {
  std::vector<double> t;
  f();  // warm-up
  for (int r = 0; r < reps; ++r) {
    const double t0 = wall ? wall_s() : cpu_s();
    f();
    t.push_back((wall ? wall_s() : cpu_s()) - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// The memory at p is read and written as far as the compiler knows (no store to it is dead).
inline void clobber(const void* p) { asm volatile("" : : "r"(p) : "memory"); }

/// STREAM-like triad over three arrays of `n` doubles: bytes moved per second (reads of b and c
/// and the write of a, as STREAM counts them).
double triad_gbps(std::size_t n, int reps) {
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  const double t = median_seconds(
      [&] {
        double* __restrict pa = a.data();
        const double* __restrict pb = b.data();
        const double* __restrict pc = c.data();
        for (std::size_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
        clobber(pa);
      },
      reps);
  return 3.0 * sizeof(double) * static_cast<double>(n) / t * 1e-9;
}

/// The arithmetic bound: per attitude 22 a·b + c and 11 a·b on the batch's vector type, 8
/// independent accumulators (no dependency stalls), no memory traffic. Returns ns per attitude.
template <class T>
double arithmetic_bound_ns(int reps) {
#if defined(HAMILTON_BATCH_SIMD)
  using L = hamilton::detail::VectorLanes<T>;
#else
  using L = hamilton::detail::ScalarLanes<T>;
#endif
  using V = typename L::V;
  constexpr std::size_t groups = 1 << 14;  // vector groups per repetition
  // 12 independent accumulators: enough operations in flight to fill the FP pipes (4-cycle
  // latency × up to 3 operations per cycle) without spilling 16 SSE registers.
  V a[12];
  for (int k = 0; k < 12; ++k) a[k] = L::splat(T(1) + T(k) * T(1e-3));
  const V m = L::splat(T(0.999999)), c = L::splat(T(1e-7));
  const double t = median_seconds(
      [&] {
        // Each iteration: 12 vector groups (one per accumulator), 11 × (a·b + c, a·b, a·b + c)
        // = 22 multiply-adds and 11 multiplies per group, interleaved across the accumulators.
        V b0 = a[0], b1 = a[1], b2 = a[2], b3 = a[3], b4 = a[4], b5 = a[5];
        V b6 = a[6], b7 = a[7], b8 = a[8], b9 = a[9], b10 = a[10], b11 = a[11];
        for (std::size_t g = 0; g < groups; g += 12) {
          for (int j = 0; j < 11; ++j) {
            b0 = b0 * m + c, b1 = b1 * m + c, b2 = b2 * m + c, b3 = b3 * m + c, b4 = b4 * m + c, b5 = b5 * m + c;
            b6 = b6 * m + c, b7 = b7 * m + c, b8 = b8 * m + c, b9 = b9 * m + c, b10 = b10 * m + c, b11 = b11 * m + c;
            b0 = b0 * m, b1 = b1 * m, b2 = b2 * m, b3 = b3 * m, b4 = b4 * m, b5 = b5 * m;
            b6 = b6 * m, b7 = b7 * m, b8 = b8 * m, b9 = b9 * m, b10 = b10 * m, b11 = b11 * m;
            b0 = b0 * m + c, b1 = b1 * m + c, b2 = b2 * m + c, b3 = b3 * m + c, b4 = b4 * m + c, b5 = b5 * m + c;
            b6 = b6 * m + c, b7 = b7 * m + c, b8 = b8 * m + c, b9 = b9 * m + c, b10 = b10 * m + c, b11 = b11 * m + c;
          }
        }
        a[0] = b0, a[1] = b1, a[2] = b2, a[3] = b3, a[4] = b4, a[5] = b5;
        a[6] = b6, a[7] = b7, a[8] = b8, a[9] = b9, a[10] = b10, a[11] = b11;
        asm volatile("" : : "r"(&a[0]) : "memory");
      },
      reps);
  constexpr std::size_t done = (groups + 11) / 12 * 12;
  return t / static_cast<double>(done * L::width) * 1e9;
}

template <class T>
struct Inputs {
  std::vector<T> wx, wy, wz;
  std::vector<Eigen::Matrix<T, 3, 1>> aos;
  explicit Inputs(std::size_t n) : wx(n), wy(n), wz(n), aos(n) {
    std::mt19937_64 rng(20261215u);
    std::normal_distribution<double> nd(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      wx[i] = static_cast<T>(nd(rng)), wy[i] = static_cast<T>(nd(rng)), wz[i] = static_cast<T>(nd(rng));
      aos[i] = Eigen::Matrix<T, 3, 1>(wx[i], wy[i], wz[i]);
    }
  }
};

/// One N's figures (ns per attitude update; speedup 0 when not measured).
struct Row {
  std::size_t n = 0;
  double batch_ns = 0.0, scalar_ns = 0.0, gbps = 0.0, two_thread_speedup = 0.0;
};

/// One scalar type's results.
struct TypeResult {
  std::string scalar;
  std::size_t lanes = 1;
  double bound_ns = 0.0;
  std::vector<Row> rows;
};

template <class T>
constexpr std::size_t batch_lanes() {
#if defined(HAMILTON_BATCH_SIMD)
  return hamilton::detail::VectorLanes<T>::width;
#else
  return 1;
#endif
}

template <class T>
TypeResult run(const char* type, bool quick, double bandwidth_gbps, const std::vector<std::size_t>& sizes) {
  const T dt = T(1e-4);
  TypeResult result;
  result.scalar = type;
  result.lanes = batch_lanes<T>();
  const double bound = arithmetic_bound_ns<T>(quick ? 5 : 21);
  result.bound_ns = bound;
  std::printf("\n%s: arithmetic bound (33 mul + 22 add per update, %zu lanes): %.3f ns/update\n", type, result.lanes,
              bound);
  std::printf("%10s %12s %12s %10s %10s %10s %12s\n", "N", "batch ns", "scalar ns", "scalar/b", "b/bound",
              "GB/s", "2 threads x");
  for (const std::size_t n : sizes) {
    const Inputs<T> in(n);
    // Enough updates per repetition to time (~1e6 attitude updates, at least one pass).
    const std::size_t passes = std::max<std::size_t>(1, (quick ? 200000 : 2000000) / n);
    const int reps = quick ? 5 : (n >= 1000000 ? 11 : 21);
    AttitudeBatch<T> batch(n);
    const double tb = median_seconds(
                          [&] {
                            for (std::size_t p = 0; p < passes; ++p) {
                              batch.update_rates(in.wx.data(), in.wy.data(), in.wz.data(), dt);
                              clobber(batch.w());
                            }
                          },
                          reps) /
                      static_cast<double>(passes * n) * 1e9;
    std::vector<AttitudeLoop<T>> loops(n);
    const double ts = median_seconds(
                          [&] {
                            for (std::size_t p = 0; p < passes; ++p) {
                              for (std::size_t i = 0; i < n; ++i) loops[i].update_rate(in.aos[i], dt);
                              clobber(loops.data());
                            }
                          },
                          reps) /
                      static_cast<double>(passes * n) * 1e9;
    // Two threads over contiguous halves, each with its slice (created once, kept).
    double speedup = 0.0;
    if (n >= 1024) {
      AttitudeBatch<T> split(n);
      AttitudeBatchView<T> all = split.view();
      const std::size_t h = n / 2;
      AttitudeBatchView<T> lo = all.slice(0, h), hi = all.slice(h, n - h);
      const std::size_t tpasses = std::max<std::size_t>(passes, quick ? 2 : 20);  // ≥ 10 ms per run
      const double t2 = median_seconds(
                            [&] {
                              std::thread t([&] {
                                for (std::size_t p = 0; p < tpasses; ++p) {
                                  lo.update_rates(in.wx.data(), in.wy.data(), in.wz.data(), dt);
                                  clobber(split.w());
                                }
                              });
                              for (std::size_t p = 0; p < tpasses; ++p) {
                                hi.update_rates(in.wx.data() + h, in.wy.data() + h, in.wz.data() + h, dt);
                                clobber(split.w());
                              }
                              t.join();
                            },
                            reps, true) /
                        static_cast<double>(tpasses * n) * 1e9;
      const double t1 = median_seconds(
                            [&] {
                              for (std::size_t p = 0; p < tpasses; ++p) {
                                batch.update_rates(in.wx.data(), in.wy.data(), in.wz.data(), dt);
                                clobber(batch.w());
                              }
                            },
                            reps, true) /
                        static_cast<double>(tpasses * n) * 1e9;
      speedup = t1 / t2;  // wall time, one thread / two threads
    }
    const double bytes = 11.0 * sizeof(T);  // 4 read + 4 written + 3 read per update
    const double gbps = bytes / tb;         // bytes per ns = GB/s
    std::printf("%10zu %12.3f %12.3f %10.2f %10.2f %10.2f %12s\n", n, tb, ts, ts / tb, tb / bound, gbps,
                speedup > 0 ? (std::to_string(speedup).substr(0, 4) + "x").c_str() : "-");
    result.rows.push_back({n, tb, ts, gbps, speedup});
  }
  std::printf("(GB/s: the batch's traffic, %zu bytes per update, against the triad's %.1f GB/s)\n",
              11 * sizeof(T), bandwidth_gbps);
  return result;
}

bool write_json(const char* path, const std::vector<TypeResult>& types, bool quick, double bandwidth_gbps,
                const hamilton_bench::Machine& machine) {
  std::FILE* f = std::fopen(path, "w");
  if (f == nullptr) return false;
  std::fprintf(f, "{\"benchmark\": \"bench_attitude_batch\", \"quick\": %s, \"unit\": \"ns per attitude update\",\n",
               quick ? "true" : "false");
  std::fprintf(f, " \"timing\": \"thread CPU time, median of the repetitions\", \"triad_gbps\": %.4g,\n",
               bandwidth_gbps);
  std::fprintf(f, " \"machine\": {%s},\n \"types\": [", hamilton_bench::machine_json_members(machine).c_str());
  for (std::size_t t = 0; t < types.size(); ++t) {
    const TypeResult& r = types[t];
    std::fprintf(f, "%s{\"scalar\": \"%s\", \"lanes\": %zu, \"arithmetic_bound_ns\": %.6g, \"rows\": [",
                 t == 0 ? "" : ",\n  ", r.scalar.c_str(), r.lanes, r.bound_ns);
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      const Row& w = r.rows[i];
      std::fprintf(f, "%s\n    {\"n\": %zu, \"batch_ns\": %.6g, \"scalar_ns\": %.6g, \"batch_gbps\": %.4g",
                   i == 0 ? "" : ",", w.n, w.batch_ns, w.scalar_ns, w.gbps);
      if (w.two_thread_speedup > 0) std::fprintf(f, ", \"two_thread_speedup\": %.4g", w.two_thread_speedup);
      std::fprintf(f, "}");
    }
    std::fprintf(f, "]}");
  }
  std::fprintf(f, "]}\n");
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  bool sweep = false;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--sweep") == 0) {
      sweep = true;
    } else if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) {
      json = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--sweep] [--json FILE]\n", argv[0]);
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  std::vector<std::size_t> sizes = {1, 16, 1024, 1000000};
  if (sweep) {
    sizes.clear();
    for (std::size_t n = 1; n <= 65536; n *= 2) sizes.push_back(n);
  }
  const hamilton_bench::Machine machine = hamilton_bench::describe_machine();
  std::printf("compiler %s%s%s%s\n", __VERSION__,
#if defined(__AVX512F__)
              " AVX-512F",
#else
              "",
#endif
#if defined(__AVX2__)
              " AVX2",
#else
              "",
#endif
#if defined(HAMILTON_BATCH_SIMD)
              " (batch: vector extensions)"
#else
              " (batch: scalar)"
#endif
  );
  const double bw = triad_gbps(quick ? (1u << 22) : (1u << 24), quick ? 3 : 11);
  std::printf("memory bandwidth (triad, 3 x %d MiB): %.1f GB/s\n", quick ? 32 : 128, bw);
  const std::vector<TypeResult> types = {run<float>("float", quick, bw, sizes),
                                         run<double>("double", quick, bw, sizes)};
  if (json != nullptr && !write_json(json, types, quick, bw, machine)) {
    std::fprintf(stderr, "bench_attitude_batch: cannot write %s\n", json);
    return 1;
  }
  return 0;
}
