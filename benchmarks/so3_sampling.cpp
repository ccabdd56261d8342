// so3_sampling: how evenly each method of hamilton/sampling.hpp covers SO(3), and how fast it is.
//
// For N = 10², 10³, …, 10⁶ (random and super-Fibonacci) and Hopf-grid levels 0–3 (N = 72·8^r), and
// the three finite groups, prints
//   * gen ns/rot: CPU ns (std::clock: the process's CPU time, which leaves out time the single
//     thread was preempted on a shared machine) per generated rotation, median (and min–max) of 11
//     timed runs, each filling a preallocated vector (repeated to ≥ 10⁵ rotations per run for small N);
//   * covering: covering_radius, the probe estimate (a lower bound) over P uniform probes
//     (default 10⁵, --probes P) from a fixed seed; for the groups also the exact value;
//   * min sep: min_separation, exact (all pairs up to 2048 rotations, the cell grid above);
//   * bound: covering_radius_lower_bound(N), the volume bound no set of N rotations can beat
//     (covering ≥ bound, min sep ≤ 2·bound).
// --json FILE writes the same rows as JSON (each with its family: random, super_fibonacci,
// hopf_grid, group), the machine, and the volume bound at 4 N a decade from 10 to the largest N
// (the figure's curve); --quick (CI smoke) stops at N = 10⁴ and level 2 with 10⁴ probes.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "hamilton/sampling.hpp"
#include "machine.hpp"

namespace {

using hamilton::Quaternion;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kRandomSeed = 20261213u;  // the random sets
constexpr std::uint64_t kProbeSeed = 424242u;     // the covering-radius probes

struct Row {
  std::string method;
  std::string family;  // random, super_fibonacci, hopf_grid or group
  int level = -1;      // the Hopf grid's level
  std::size_t n = 0;
  double ns_median = 0, ns_min = 0, ns_max = 0;
  double covering = 0, exact_covering = -1, min_sep = 0, bound = 0;
  double measure_seconds = 0;
};

/// Median, min and max ns per rotation of `gen(out)` filling out (size n), over 11 runs.
template <class F>
void time_generation(std::vector<Quaternion<double>>& out, F gen, Row& row) {
  const std::size_t n = out.size();
  const std::size_t reps = std::max<std::size_t>(1, 100000 / n);
  std::vector<double> ns;
  for (int run = 0; run < 11; ++run) {
    const std::clock_t t0 = std::clock();
    for (std::size_t k = 0; k < reps; ++k) {
      gen(out);
      // Keep the result observable so the loop is not removed.
      if (out[k % n].w() < -1) std::puts("impossible");
    }
    const double s = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    ns.push_back(s * 1e9 / static_cast<double>(reps * n));
  }
  std::sort(ns.begin(), ns.end());
  row.ns_median = ns[ns.size() / 2];
  row.ns_min = ns.front();
  row.ns_max = ns.back();
}

void measure(const std::vector<Quaternion<double>>& set, std::size_t probes, Row& row) {
  const auto t0 = Clock::now();
  std::mt19937_64 probe_rng(kProbeSeed);
  row.covering = hamilton::covering_radius(set, probes, probe_rng);
  row.min_sep = hamilton::min_separation(set);
  row.bound = hamilton::covering_radius_lower_bound<double>(set.size());
  row.measure_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
}

void print_row(const Row& r) {
  char exact[32] = "";
  if (r.exact_covering >= 0) std::snprintf(exact, sizeof exact, "%.5f", r.exact_covering);
  std::printf("%-16s %9zu %9.1f %8.1f-%-8.1f %9.5f %9s %10.4g %9.5f %8.3f %8.3f %7.1f\n", r.method.c_str(), r.n, r.ns_median,
              r.ns_min, r.ns_max, r.covering, exact, r.min_sep, r.bound, r.covering / r.bound, r.min_sep / r.bound,
              r.measure_seconds);
  std::fflush(stdout);
}

void write_json(const char* path, const std::vector<Row>& rows, std::size_t probes, bool quick, std::size_t max_n,
                const hamilton_bench::Machine& machine) {
  FILE* f = std::fopen(path, "w");
  if (!f) {
    std::fprintf(stderr, "so3_sampling: cannot write %s\n", path);
    std::exit(1);
  }
  std::fprintf(f, "{\n  \"probes\": %zu,\n  \"probe_seed\": %llu,\n  \"random_seed\": %llu,\n  \"quick\": %s,\n",
               probes, static_cast<unsigned long long>(kProbeSeed), static_cast<unsigned long long>(kRandomSeed),
               quick ? "true" : "false");
  std::fprintf(f, "  \"machine\": {%s},\n", hamilton_bench::machine_json_members(machine).c_str());
  // The volume bound as a curve: N = 10^(k/4), rounded, from 10 to max_n.
  std::fprintf(f, "  \"volume_bound_curve\": [");
  for (int k = 4;; ++k) {
    const auto n = static_cast<std::size_t>(std::llround(std::pow(10.0, k / 4.0)));
    if (n > max_n) break;
    std::fprintf(f, "%s{\"n\": %zu, \"volume_bound\": %.8g}", k == 4 ? "" : ", ", n,
                 hamilton::covering_radius_lower_bound<double>(n));
  }
  std::fprintf(f, "],\n  \"rows\": [\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    std::fprintf(f,
                 "    {\"method\": \"%s\", \"family\": \"%s\", \"n\": %zu, \"gen_ns_per_rotation_median\": %.4g, "
                 "\"gen_ns_min\": %.4g, \"gen_ns_max\": %.4g, \"covering_radius_estimate\": %.8g, ",
                 r.method.c_str(), r.family.c_str(), r.n, r.ns_median, r.ns_min, r.ns_max, r.covering);
    if (r.level >= 0) std::fprintf(f, "\"level\": %d, ", r.level);
    if (r.exact_covering >= 0) std::fprintf(f, "\"covering_radius_exact\": %.10g, ", r.exact_covering);
    std::fprintf(f, "\"min_separation\": %.8g, \"volume_bound\": %.8g, \"measure_seconds\": %.3g}%s\n", r.min_sep, r.bound,
                 r.measure_seconds, i + 1 < rows.size() ? "," : "");
  }
  std::fprintf(f, "  ]\n}\n");
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  const char* json = nullptr;
  std::size_t probes = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) {
      json = argv[++i];
    } else if (!std::strcmp(argv[i], "--probes") && i + 1 < argc) {
      probes = static_cast<std::size_t>(std::strtoull(argv[++i], nullptr, 10));
    } else {
      std::printf("usage: so3_sampling [--quick] [--probes P] [--json FILE]\n"
                  "  --quick   N up to 1e4, grid levels 0-2, 1e4 probes (CI smoke, a few seconds)\n"
                  "  --probes  uniform probes for the covering-radius estimate (default 1e5, quick 1e4)\n"
                  "  --json    also write the rows as JSON\n");
      return std::strcmp(argv[i], "--help") ? 1 : 0;
    }
  }
  if (probes == 0) probes = quick ? 10000 : 100000;
  const std::size_t max_n = quick ? 10000 : 1000000;
  const int max_level = quick ? 2 : 3;
  const hamilton_bench::Machine machine = hamilton_bench::describe_machine();

  std::printf("so3_sampling: covering radius = probe estimate over %zu Haar probes (seed %llu), a lower bound;\n"
              "min sep exact; bound = volume bound on the covering radius (no set of N beats it); angles in rad\n\n",
              probes, static_cast<unsigned long long>(kProbeSeed));
  std::printf("%-16s %9s %9s %17s %9s %9s %10s %9s %8s %8s %7s\n", "method", "N", "gen ns", "(min-max)", "covering", "exact",
              "min sep", "bound", "cov/bnd", "sep/bnd", "meas s");
  std::vector<Row> rows;
  std::vector<Quaternion<double>> set;

  for (std::size_t n = 100; n <= max_n; n *= 10) {
    set.assign(n, Quaternion<double>());
    Row r;
    r.method = "random";
    r.family = "random";
    r.n = n;
    std::mt19937_64 rng(kRandomSeed);
    time_generation(set, [&rng](std::vector<Quaternion<double>>& out) {
      for (auto& q : out) q = hamilton::uniform_random_rotation<double>(rng);
    }, r);
    std::mt19937_64 fixed(kRandomSeed);  // the measured set: the first n draws of the seed
    for (auto& q : set) q = hamilton::uniform_random_rotation<double>(fixed);
    measure(set, probes, r);
    print_row(r);
    rows.push_back(r);

    Row s;
    s.method = "super_fibonacci";
    s.family = "super_fibonacci";
    s.n = n;
    time_generation(set, [](std::vector<Quaternion<double>>& out) { hamilton::fill_super_fibonacci(out.begin(), out.end()); }, s);
    measure(set, probes, s);
    print_row(s);
    rows.push_back(s);
  }
  for (int level = 0; level <= max_level; ++level) {
    const auto n = static_cast<std::size_t>(hamilton::hopf_grid_size(level));
    set.assign(n, Quaternion<double>());
    Row g;
    g.method = "hopf_grid L" + std::to_string(level);
    g.family = "hopf_grid";
    g.level = level;
    g.n = n;
    time_generation(set, [level](std::vector<Quaternion<double>>& out) { hamilton::fill_hopf_grid<double>(level, out.begin()); }, g);
    measure(set, probes, g);
    print_row(g);
    rows.push_back(g);
  }
  auto group_row = [&](const char* name, const auto& group, hamilton::RotationGroup which) {
    set.assign(group.begin(), group.end());
    Row r;
    r.method = name;
    r.family = "group";
    r.n = set.size();
    // constexpr tables: nothing to generate, gen ns stays 0.
    measure(set, probes, r);
    r.exact_covering = hamilton::group_covering_radius<double>(which);
    print_row(r);
    rows.push_back(r);
  };
  group_row("tetrahedral", hamilton::tetrahedral_group<double>(), hamilton::RotationGroup::tetrahedral);
  group_row("octahedral", hamilton::octahedral_group<double>(), hamilton::RotationGroup::octahedral);
  group_row("icosahedral", hamilton::icosahedral_group<double>(), hamilton::RotationGroup::icosahedral);

  std::printf("\n(gen ns: CPU ns per rotation, median of 11 runs; the groups are constexpr tables, 0.\n"
              " meas s: wall seconds to measure covering and min separation of that set.)\n");
  if (json) write_json(json, rows, probes, quick, max_n, machine);
  return 0;
}
