#pragma once
// attitude_loop: clocks, optimisation barriers, medians and percentiles.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <time.h>

#include "hamilton/quaternion.hpp"

namespace attitude_loop {

using hamilton::Quaternion;

volatile double g_sink = 0.0;

template <class T>
void consume(const Quaternion<T>& q) {
  g_sink = g_sink + static_cast<double>(q.w() + q.x() + q.y() + q.z());
}

/// Makes the compiler assume that *p is read and written here: nothing is moved across it.
template <class P>
inline void escape(P* p) {
  asm volatile("" : : "r"(p) : "memory");
}

inline std::int64_t clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct PassTime {
  double cpu_ns = 0.0;   // per gyro sample, thread CPU time
  double wall_ns = 0.0;  // per gyro sample, CLOCK_MONOTONIC
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0;
};

/// Nearest-rank percentiles of v (sorted in place).
Percentiles percentiles(std::vector<std::int64_t>& v, double scale) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const double rank = std::ceil(q * static_cast<double>(v.size()));
    std::size_t i = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
    if (i >= v.size()) i = v.size() - 1;
    return static_cast<double>(v[i]) * scale;
  };
  p.p50 = at(0.50);
  p.p99 = at(0.99);
  p.p999 = at(0.999);
  p.max = static_cast<double>(v.back()) * scale;
  return p;
}

/// Counts of v in logarithmic bins: bin i holds [first_edge·10^(i/per_decade),
/// first_edge·10^((i+1)/per_decade)); `below` and `above` count what falls outside all bins, so
/// that the counts sum to v.size().
struct LogHistogram {
  double first_edge = 0.0;
  int bins_per_decade = 0;
  std::vector<std::size_t> counts;
  std::size_t below = 0, above = 0;
  double edge(std::size_t i) const {
    return first_edge * std::pow(10.0, static_cast<double>(i) / static_cast<double>(bins_per_decade));
  }
};

LogHistogram log_histogram(const std::vector<std::int64_t>& v, double first_edge, int decades, int per_decade) {
  LogHistogram h;
  h.first_edge = first_edge;
  h.bins_per_decade = per_decade;
  h.counts.assign(static_cast<std::size_t>(decades * per_decade), 0);
  for (const std::int64_t x : v) {
    const double bin = std::floor(static_cast<double>(per_decade) * std::log10(static_cast<double>(x) / first_edge));
    if (x <= 0 || bin < 0.0)
      ++h.below;
    else if (bin >= static_cast<double>(h.counts.size()))
      ++h.above;
    else
      ++h.counts[static_cast<std::size_t>(bin)];
  }
  return h;
}

}  // namespace attitude_loop
