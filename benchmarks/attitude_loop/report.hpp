#pragma once
// attitude_loop: the targets and the outputs (table, JSON, CSV); the machine is machine.hpp's.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "machine.hpp"
#include "methods.hpp"
#include "options.hpp"
#include "paced.hpp"

namespace attitude_loop {

using hamilton_bench::describe_machine;
using hamilton_bench::json_string;
using hamilton_bench::Machine;

/// What the outputs say about the scenario beyond its name (spline: the quadrature check and the
/// largest rate).
struct ScenarioInfo {
  std::string name = "coning";
  double quadrature_error_rad = 0.0;
  double max_rate_rad_s = 0.0;
};

struct Target {
  std::string name;   // e.g. "exponential <= 0.5x eigen"
  std::string shown;  // the measured value as printed
  double value = 0.0;
  double limit = 0.0;
  bool evaluated = false;
  bool pass = false;
};

const MethodResult* find(const std::vector<MethodResult>& rs, const std::string& name) {
  for (const auto& r : rs)
    if (r.name == name) return &r;
  return nullptr;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<Target> evaluate_targets(const std::vector<MethodResult>& rs, const PacedResult& paced,
                                     const std::string& scenario) {
  std::vector<Target> ts;
  const MethodResult* e = find(rs, "exponential");
  const MethodResult* eig = find(rs, "eigen");
  const MethodResult* fo = find(rs, "first_order");
  {
    Target t{"exponential <= 0.5x eigen (time)", "", e->ns_per_update / eig->ns_per_update, 0.5, true, false};
    t.pass = t.value <= t.limit;
    t.shown = format("%.2fx", t.value);
    ts.push_back(t);
  }
  {
    Target t{"exponential <= 1.0x first_order (time)", "", e->ns_per_update / fo->ns_per_update, 1.0, true, false};
    t.pass = t.value <= t.limit;
    t.shown = format("%.2fx", t.value);
    ts.push_back(t);
  }
  {
    Target t{"exponential real-time factor >= 1000", "", 1e9 / e->ns_per_update / static_cast<double>(kRateHz),
             1000.0, true, false};
    t.pass = t.value >= t.limit;
    t.shown = format("%.0f", t.value);
    ts.push_back(t);
  }
  {
    Target t{"paced 10 kHz: 0 misses from compute over budget", "skipped (--paced 0)", 0.0, 0.0, paced.ran, false};
    if (paced.ran) {
      t.value = static_cast<double>(paced.missed_over_budget);
      t.pass = paced.missed_over_budget == 0;
      t.shown = format("%.0f", t.value);
    }
    ts.push_back(t);
  }
  {
    Target t{"paced compute p99.9 <= 2 us", "skipped (--paced 0)", 0.0, 2.0, paced.ran, false};
    if (paced.ran) {
      t.value = paced.compute_ns.p999 * 1e-3;
      t.pass = t.value <= t.limit;
      t.shown = format("%.3f us", t.value);
    }
    ts.push_back(t);
  }
  {
    const MethodResult* best = nullptr;
    for (const auto& r : rs)
      if (r.name.rfind("coning", 0) == 0 && std::isfinite(r.accuracy.drift_rad_s) &&
          (best == nullptr || r.accuracy.drift_rad_s < best->accuracy.drift_rad_s))
        best = &r;
    Target t{"best coning drift >= 100x less than exponential", "not measurable (run too short)", 0.0, 100.0, false,
             false};
    if (scenario != "coning") t.shown = "not evaluated (stated for the coning scenario)";
    if (scenario == "coning" && best != nullptr && std::isfinite(e->accuracy.drift_rad_s)) {
      t.evaluated = true;
      t.value = best->accuracy.drift_rad_s > 0.0 ? e->accuracy.drift_rad_s / best->accuracy.drift_rad_s : std::numeric_limits<double>::infinity();
      t.pass = t.value >= t.limit;
      t.shown = format("%.3gx", t.value) + " (" + best->name + ")";
    }
    ts.push_back(t);
  }
  return ts;
}

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
double deg_per_h(double rad_per_s) { return rad_per_s * kRadToDeg * 3600.0; }

void print_table(const Options& o, std::size_t samples, const std::vector<MethodResult>& rs, const PacedResult& paced,
                 const std::vector<Target>& ts, const Machine& m, const ScenarioInfo& info) {
  const char* scalar = o.use_float ? "float" : "double";
  if (info.name == "spline") {
    std::printf("hamilton attitude_loop: the 10 kHz quaternion loop on a smooth B-spline trajectory (%s)\n", scalar);
    std::printf("scenario: spline, cubic RotationBSpline, knots every %.3g s, control points %.2g-%.2g rad apart (seed %llu),\n"
                "  max |w| %.3g rad/s, %g s = %zu samples\n",
                static_cast<double>(kSplineKnotSpacing), static_cast<double>(kSplineMinStep),
                static_cast<double>(kSplineMaxStep), kSplineSeed, info.max_rate_rad_s, o.duration_s, samples);
    std::printf("inputs: rates at interval midpoints, increments by 5-point Gauss-Legendre quadrature of the spline's\n"
                "  rate in long double (max |GL5 - GL7| %.3g rad); truth: the spline's attitude (long double)\n",
                info.quadrature_error_rad);
  } else {
    std::printf("hamilton attitude_loop: the 10 kHz quaternion loop on a coning IMU (%s)\n", scalar);
    std::printf("scenario: coning, half-angle beta = 1 deg (%.6g rad), cone %.0f Hz (Omega = %.6g rad/s), %g s = %zu samples\n",
                static_cast<double>(kHalfAngle), static_cast<double>(kConeHz), static_cast<double>(cone_rate()),
                o.duration_s, samples);
    std::printf("inputs: rates at interval midpoints, exact increments; truth: analytic attitude (long double)\n");
  }
  std::printf("timing: ns per gyro sample (thread CPU time), median of %d repeats over all samples\n\n", o.repeats);
  std::printf("%-25s %9s %11s %8s %11s %11s %12s %12s %12s\n", "method", "ns/update", "updates/s", "RTF", "final err",
              "max err", "drift deg/h", "theory deg/h", "max norm err");
  for (const auto& r : rs) {
    const double ups = 1e9 / r.ns_per_update;
    char drift[32];
    if (std::isfinite(r.accuracy.drift_rad_s))
      std::snprintf(drift, sizeof drift, "%.3e", deg_per_h(r.accuracy.drift_rad_s));
    else
      std::snprintf(drift, sizeof drift, "n/a");
    char theory[32];
    if (std::isfinite(r.theory.exact))
      std::snprintf(theory, sizeof theory, "%.3e", deg_per_h(r.theory.exact));
    else
      std::snprintf(theory, sizeof theory, "n/a");
    std::printf("%-25s %9.2f %11.3e %8.0f %11.3e %11.3e %12s %12s %12.3e\n", r.name.c_str(), r.ns_per_update, ups,
                ups / static_cast<double>(kRateHz), r.accuracy.final_error_rad, r.accuracy.max_error_rad, drift,
                theory, r.accuracy.max_norm_error);
  }
  std::printf("(first_order normalises exactly, q/|q|, after every step; exponential and the increment methods use\n"
              " the default policy, a first-order renormalisation every 8 updates; eigen normalises every step.)\n");
  if (paced.ran) {
    std::printf("\npaced: exponential loop at 10 kHz for %g s; absolute-deadline sleep on CLOCK_MONOTONIC to %g us\n"
                "  before each deadline, then a spin\n",
                paced.seconds, paced.spin_us);
    if (paced.sched_fifo)
      std::printf("  SCHED_FIFO granted (priority %d); ", paced.priority);
    else
      std::printf("  SCHED_FIFO not granted (SCHED_OTHER, timer slack 1 ns); ");
    std::printf("mlockall %s; ", paced.mlockall ? "granted" : "not granted");
    if (paced.pinned_cpu >= 0)
      std::printf("pinned to CPU %d\n", paced.pinned_cpu);
    else
      std::printf("not pinned\n");
    std::printf("  updates %zu, deadline misses %zu (in %zu runs of consecutive misses): %zu woke late (the\n"
                "  platform), %zu compute over one period (the update, or a preemption inside it)\n",
                paced.updates, paced.deadline_misses, paced.miss_episodes, paced.missed_woke_late,
                paced.missed_over_budget);
    std::printf("  compute ns:     p50 %.0f  p99 %.0f  p99.9 %.0f  max %.0f  (includes one clock read, %.0f ns)\n",
                paced.compute_ns.p50, paced.compute_ns.p99, paced.compute_ns.p999, paced.compute_ns.max,
                paced.clock_overhead_ns);
    std::printf("  wake-up late us: p50 %.1f  p99 %.1f  max %.1f\n", paced.wakeup_late_us.p50, paced.wakeup_late_us.p99,
                paced.wakeup_late_us.max);
    if (paced.missed_woke_late > 0)
      std::printf("  (late wake-ups are the kernel's: without a real-time kernel, SCHED_FIFO and an idle core a\n"
                  "  thread is woken up to milliseconds late; they say nothing about the library's compute time)\n");
  }
  std::printf("\ntargets of the quaternion loop (speed against the Eigen idiom and the first-order step,\n"
              "real-time headroom, coning accuracy%s):\n", o.use_float ? "; stated for double" : "");
  for (const auto& t : ts)
    std::printf("  %-50s %s %s\n", (t.name + ":").c_str(), t.shown.c_str(),
                t.evaluated ? (t.pass ? "PASS" : "MISS") : "");
  std::printf("\nmachine: %s, %ld CPUs, %s; compiler: %s (%s)\n", m.cpu.c_str(), m.cpus, m.kernel.c_str(),
              m.compiler.c_str(), m.build.c_str());
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// v as a JSON array, each element printed with `fmt` (non-finite values as null).
std::string json_array(const std::vector<double>& v, const char* fmt) {
  std::string s = "[";
  char buf[40];
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += ", ";
    if (std::isfinite(v[i])) {
      std::snprintf(buf, sizeof buf, fmt, v[i]);
      s += buf;
    } else {
      s += "null";
    }
  }
  return s + "]";
}

template <class Int>
std::string json_int_array(const std::vector<Int>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += ",";
    s += std::to_string(static_cast<long long>(v[i]));
  }
  return s + "]";
}

std::string json_histogram(const LogHistogram& h) {
  std::vector<double> edges;
  for (std::size_t i = 0; i <= h.counts.size(); ++i) edges.push_back(h.edge(i));
  return "{\"bins_per_decade\": " + std::to_string(h.bins_per_decade) + ", \"below\": " + std::to_string(h.below) +
         ", \"above\": " + std::to_string(h.above) + ",\n             \"edges\": " + json_array(edges, "%.6g") +
         ",\n             \"counts\": " + json_int_array(h.counts) + "}";
}

std::string json_percentiles(const Percentiles& p, bool with_p999) {
  std::string s = "{\"p50\": " + json_number(p.p50) + ", \"p99\": " + json_number(p.p99);
  if (with_p999) s += ", \"p999\": " + json_number(p.p999);
  return s + ", \"max\": " + json_number(p.max) + "}";
}

bool write_json(std::FILE* out, const Options& o, std::size_t samples, const std::vector<MethodResult>& rs,
                const PacedResult& paced, const std::vector<Target>& ts, const Machine& m, const ScenarioInfo& info) {
  std::string j;
  j += "{\"rate_hz\": " + json_number(static_cast<double>(kRateHz)) + ", \"duration_s\": " + json_number(o.duration_s) +
       ", \"scalar\": " + json_string(o.use_float ? "float" : "double") + ",\n";
  if (info.name == "spline") {
    j += " \"scenario\": {\"name\": \"spline\", \"knot_spacing_s\": " + json_number(static_cast<double>(kSplineKnotSpacing)) +
         ", \"control_point_step_rad\": [" + json_number(static_cast<double>(kSplineMinStep)) + ", " +
         json_number(static_cast<double>(kSplineMaxStep)) + "], \"seed\": " + std::to_string(kSplineSeed) +
         ", \"max_rate_rad_s\": " + json_number(info.max_rate_rad_s) + ", \"samples\": " + std::to_string(samples) +
         ", \"rate_sampling\": \"midpoint\", \"increments\": \"gauss-legendre-5\", \"quadrature_error_rad\": " +
         json_number(info.quadrature_error_rad) + "},\n";
  } else {
    j += " \"scenario\": {\"name\": \"coning\", \"half_angle_rad\": " + json_number(static_cast<double>(kHalfAngle)) +
         ", \"cone_rate_rad_s\": " + json_number(static_cast<double>(cone_rate())) +
         ", \"cone_hz\": " + json_number(static_cast<double>(kConeHz)) +
         ", \"samples\": " + std::to_string(samples) +
         ", \"rate_sampling\": \"midpoint\", \"increments\": \"exact\"},\n";
  }
  j += " \"methods\": [";
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const MethodResult& r = rs[i];
    const double ups = 1e9 / r.ns_per_update;
    j += std::string(i == 0 ? "" : ",\n             ") + "{\"name\": " + json_string(r.name) +
         ", \"ns_per_update\": " + json_number(r.ns_per_update) +
         ", \"wall_ns_per_update\": " + json_number(r.wall_ns_per_update) + ", \"updates_per_s\": " + json_number(ups) +
         ", \"realtime_factor\": " + json_number(ups / static_cast<double>(kRateHz)) +
         ", \"final_error_rad\": " + json_number(r.accuracy.final_error_rad) +
         ", \"max_error_rad\": " + json_number(r.accuracy.max_error_rad) +
         ", \"drift_deg_per_h\": " + json_number(deg_per_h(r.accuracy.drift_rad_s)) +
         ", \"max_norm_error\": " + json_number(r.accuracy.max_norm_error) +
         ", \"drift_theory_deg_per_h\": " + json_number(deg_per_h(r.theory.exact)) +
         ", \"drift_small_angle_deg_per_h\": " + json_number(deg_per_h(r.theory.small_angle)) +
         ", \"input\": " + json_string(r.input) + ", \"samples_per_update\": " + std::to_string(r.samples_per_update) +
         ",\n              \"error_series\": {\"instants\": \"geometric, multiples of 6 samples\", \"t_s\": " +
         json_array(r.accuracy.error_t_s, "%.9g") +
         ",\n                              \"error_rad\": " + json_array(r.accuracy.error_rad, "%.6g") + "}}";
  }
  j += "],\n";
  if (paced.ran) {
    j += " \"paced\": {\"seconds\": " + json_number(paced.seconds) + ", \"updates\": " + std::to_string(paced.updates) +
         ", \"spin_us\": " + json_number(paced.spin_us) +
         ", \"deadline_misses\": " + std::to_string(paced.deadline_misses) +
         ", \"missed_woke_late\": " + std::to_string(paced.missed_woke_late) +
         ", \"missed_over_budget\": " + std::to_string(paced.missed_over_budget) +
         ", \"pinned_cpu\": " + std::to_string(paced.pinned_cpu) +
         ", \"miss_episodes\": " + std::to_string(paced.miss_episodes) +
         ",\n           \"compute_ns\": " + json_percentiles(paced.compute_ns, true) +
         ", \"wakeup_late_us\": " + json_percentiles(paced.wakeup_late_us, false) +
         ",\n           \"sched_fifo\": " + (paced.sched_fifo ? "true" : "false") +
         ", \"priority\": " + std::to_string(paced.priority) +
         ", \"mlockall\": " + (paced.mlockall ? "true" : "false") +
         ", \"clock_overhead_ns\": " + json_number(paced.clock_overhead_ns) +
         ",\n           \"period_ns\": " + json_number(1e9 / static_cast<double>(kRateHz)) +
         ",\n           \"compute_histogram_ns\": " + json_histogram(paced.compute_histogram_ns) +
         ",\n           \"miss_codes\": {\"0\": \"met\", \"1\": \"woke late (platform)\", "
         "\"2\": \"compute over budget\"}" +
         ",\n           \"per_period\": {\"late_ns\": " + json_int_array(paced.late_per_period_ns) +
         ",\n                          \"compute_ns\": " + json_int_array(paced.compute_per_period_ns) +
         ",\n                          \"miss\": " + json_int_array(paced.miss_per_period) + "}},\n";
  } else {
    j += " \"paced\": null,\n";
  }
  j += " \"targets\": [";
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Target& t = ts[i];
    j += std::string(i == 0 ? "" : ",\n             ") + "{\"name\": " + json_string(t.name) +
         ", \"value\": " + (t.evaluated ? json_number(t.value) : "null") + ", \"limit\": " + json_number(t.limit) +
         ", \"pass\": " + (t.evaluated ? (t.pass ? "true" : "false") : "null") + "}";
  }
  j += "],\n";
  j += " \"machine\": {" + hamilton_bench::machine_json_members(m) + ", \"repeats\": " + std::to_string(o.repeats) +
       "}}\n";

  const bool ok = std::fputs(j.c_str(), out) >= 0;
  return (out == stdout ? std::fflush(out) == 0 : std::fclose(out) == 0) && ok;
}

/// The scenario's gyro rates as the CSV examples/imu_csv reads: t is the end of each sample
/// interval, the rate its midpoint value; the comment lines give the true attitude change.
bool write_csv(const std::string& path, std::size_t samples, const std::string& scenario) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const Inputs<long double> in = make_inputs<long double>(samples, scenario);
  const Quaternion<long double> change = in.truth(0).conjugate() * in.truth(samples);
  if (scenario == "spline")
    std::fprintf(f, "# hamilton spline scenario (benchmarks/attitude_loop --scenario spline --write-csv): cubic B-spline,\n");
  else
    std::fprintf(f, "# hamilton coning scenario (benchmarks/attitude_loop --write-csv): beta = 1 deg, cone 100 Hz,\n");
  std::fprintf(f, "# 10 kHz gyro; each row: t = end of the sample interval (s), body rate at its midpoint (rad/s).\n");
  std::fprintf(f, "# true attitude change over the %zu samples, w x y z: %.12f %.12f %.12f %.12f\n", samples,
               static_cast<double>(change.w()), static_cast<double>(change.x()), static_cast<double>(change.y()),
               static_cast<double>(change.z()));
  std::fprintf(f, "t,wx,wy,wz\n");
  for (std::size_t k = 0; k < samples; ++k) {
    const long double t1 = static_cast<long double>(k + 1) * kSampleInterval;
    const Vector3<long double>& w = in.rates[k];
    std::fprintf(f, "%.4f,%.15g,%.15g,%.15g\n", static_cast<double>(t1), static_cast<double>(w.x()),
                 static_cast<double>(w.y()), static_cast<double>(w.z()));
  }
  return std::fclose(f) == 0;
}

}  // namespace attitude_loop
