// attitude_loop: hamilton's benchmark runner for the 10 kHz quaternion loop (the lecture's
// section 2.7.5). It simulates a 10 kHz IMU on a coning motion whose attitude is known in closed
// form (docs/conventions.md, tests/support/coning_oracle.hpp), integrates the same precomputed gyro data
// with each method (methods.hpp) and measures the time per gyro sample and the error against the
// analytic attitude; then it runs the exponential loop paced in real time at 10 kHz (paced.hpp).
// --scenario spline replaces the cone by a generic smooth trajectory, a long-double cubic
// RotationBSpline whose attitude is the truth (spline_scenario.hpp).
//
// Timing: thread CPU ns per gyro sample, the median over repeats interleaved across methods.
// Accuracy, in a separate untimed pass: the error angle of q ⊗ q_true*, max | |q| − 1 |, and the
// drift, the growth of the nav-frame error rotation vector between two whole-cone-period instants
// after start-up (a method that uses the previous increment has a one-time start-up error there
// that is not drift). The theory column is each algorithm's exact drift under this cone.
// Files: options.hpp, scenario.hpp (truth, inputs, theory), spline_scenario.hpp (the --scenario
// spline trajectory), timing.hpp (clocks, percentiles, histogram), methods.hpp, paced.hpp,
// report.hpp (targets, table, JSON, CSV), and ../machine.hpp (the machine, shared with the other
// benchmark programs). The JSON (--json) carries what scripts/plot_runner.py draws.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "methods.hpp"
#include "options.hpp"
#include "paced.hpp"
#include "report.hpp"

namespace attitude_loop {
namespace {

template <class T>
int run(const Options& o) {
  // The JSON file is opened first, so that a bad path fails before the measurement, not after.
  std::FILE* json = nullptr;
  if (!o.json_path.empty()) {
    json = o.json_path == "-" ? stdout : std::fopen(o.json_path.c_str(), "w");
    if (json == nullptr) {
      std::fprintf(stderr, "attitude_loop: cannot write %s: %s\n", o.json_path.c_str(), std::strerror(errno));
      return 1;
    }
  }
  const Machine m = describe_machine();  // first: its date is the run's start
  const std::size_t samples = static_cast<std::size_t>(std::llround(static_cast<long double>(o.duration_s) * kRateHz));
  const Inputs<T> in = make_inputs<T>(samples, o.scenario);
  const std::vector<MethodResult> rs = run_methods(in, o.repeats);
  PacedResult paced;
  if (o.paced_s > 0.0) paced = run_paced(in, o.paced_s, o.spin_us);
  const std::vector<Target> ts = evaluate_targets(rs, paced, in.scenario);
  const ScenarioInfo info{in.scenario, static_cast<double>(in.quadrature_error), static_cast<double>(in.max_rate)};
  if (o.json_path != "-") print_table(o, samples, rs, paced, ts, m, info);
  if (json != nullptr && !write_json(json, o, samples, rs, paced, ts, m, info)) {
    std::fprintf(stderr, "attitude_loop: cannot write %s: %s\n", o.json_path.c_str(), std::strerror(errno));
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace attitude_loop

using namespace attitude_loop;

int main(int argc, char** argv) {
  Options o;
  const int parsed = parse_options(argc, argv, o);
  if (parsed == 1) return 0;
  if (parsed != 0) return parsed;
  if (!o.csv_path.empty()) {
    const std::size_t samples = static_cast<std::size_t>(std::llround(static_cast<long double>(o.duration_s) * kRateHz));
    if (!write_csv(o.csv_path, samples, o.scenario)) {
      std::fprintf(stderr, "attitude_loop: cannot write %s: %s\n", o.csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    return 0;
  }
  return o.use_float ? run<float>(o) : run<double>(o);
}
