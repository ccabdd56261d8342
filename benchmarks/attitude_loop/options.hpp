#pragma once
// attitude_loop: command-line options.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace attitude_loop {

/// The default spin before each paced deadline (µs): see the README's measurement of 0, 20, 50
/// and 100 µs on a shared VM.
inline constexpr double kDefaultSpinUs = 50.0;

struct Options {
  double duration_s = 10.0;
  double paced_s = 2.0;
  double spin_us = kDefaultSpinUs;
  int repeats = 11;
  bool use_float = false;
  std::string json_path;
  std::string csv_path;
  std::string scenario = "coning";
};

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: attitude_loop [--scenario coning|spline] [--duration S] [--paced S] [--spin-us N] [--float]\n"
               "                     [--json FILE] [--repeats N] [--write-csv FILE] [--help]\n"
               "Benchmarks hamilton's 10 kHz quaternion loop on a coning IMU (beta = 1 deg, cone 100 Hz)\n"
               "against the analytic attitude, then runs the exponential loop paced in real time.\n"
               "  --scenario NAME  coning (default) or spline: a generic smooth trajectory, a cubic\n"
               "                   RotationBSpline (knots every 0.1 s, |w| about 0.5-3 rad/s) whose attitude is\n"
               "                   the truth; rates at interval midpoints, increments by Gauss-Legendre\n"
               "                   quadrature of its rate in long double\n"
               "  --duration S     simulated seconds of gyro data (default 10; 0.01 to 1000)\n"
               "  --paced S        seconds of the real-time 10 kHz run (default 2; 0 skips it; at most 600)\n"
               "  --spin-us N      paced run: sleep until N us before each deadline, then spin (default %g;\n"
               "                   0 sleeps to the deadline, 100 or more spins the whole period)\n"
               "  --float          run everything in float instead of double\n"
               "  --json FILE      also write the results as JSON to FILE ('-': to stdout, instead of the table),\n"
               "                   with each method's error over time and the paced run's histogram and periods\n"
               "                   (the figures: bash scripts/bench.sh --plot)\n"
               "  --repeats N      timing repeats per method, the median is reported (default 11; 7 to 1001)\n"
               "  --write-csv FILE write the scenario's gyro rates (t, wx, wy, wz; --duration seconds) as CSV\n"
               "                   for examples/imu_csv and exit\n"
               "  --help           this text\n"
               "Columns: ns/update = thread CPU ns per 10 kHz gyro sample (median of the repeats), updates/s =\n"
               "samples per second, RTF = updates/s / 10 kHz; errors in rad against the analytic attitude;\n"
               "drift = growth of the error between whole cone periods, deg/h; theory = the exact coning drift\n"
               "of the method (tests/support/coning_oracle.hpp; n/a for spline); max norm err = max | |q| - 1 |.\n"
               "The exit status is 0 whether or not the targets are met, 2 on bad options.\n",
               kDefaultSpinUs);
}

bool parse_double(const char* text, double& out) {
  if (text == nullptr || *text == '\0') return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

/// Parses argv into `o`; returns 0 to run, 1 to exit successfully (--help), 2 on a bad option.
int parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    const std::size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    auto take_value = [&](std::string& dst) {
      if (has_value) {
        dst = value;
        return true;
      }
      if (i + 1 >= argc) return false;
      dst = argv[++i];
      return true;
    };
    auto fail = [&](const char* why) {
      std::fprintf(stderr, "attitude_loop: %s: %s\n", arg.c_str(), why);
      print_usage(stderr);
      return 2;
    };
    std::string v;
    if (arg == "--help" || arg == "-h") {
      if (has_value) return fail("takes no value");
      print_usage(stdout);
      return 1;
    } else if (arg == "--float") {
      if (has_value) return fail("takes no value");
      o.use_float = true;
    } else if (arg == "--duration") {
      if (!take_value(v)) return fail("needs a value in seconds");
      if (!parse_double(v.c_str(), o.duration_s) || o.duration_s < 0.01 || o.duration_s > 1000.0)
        return fail("expected seconds between 0.01 and 1000");
    } else if (arg == "--paced") {
      if (!take_value(v)) return fail("needs a value in seconds");
      if (!parse_double(v.c_str(), o.paced_s) || o.paced_s < 0.0 || o.paced_s > 600.0)
        return fail("expected seconds between 0 and 600");
    } else if (arg == "--spin-us") {
      if (!take_value(v)) return fail("needs a value in microseconds");
      if (!parse_double(v.c_str(), o.spin_us) || o.spin_us < 0.0 || o.spin_us > 1000.0)
        return fail("expected microseconds between 0 and 1000");
    } else if (arg == "--repeats") {
      double r = 0.0;
      if (!take_value(v)) return fail("needs a count");
      if (!parse_double(v.c_str(), r) || r < 7.0 || r > 1001.0 || r != std::floor(r))
        return fail("expected an integer between 7 and 1001");
      o.repeats = static_cast<int>(r);
    } else if (arg == "--scenario") {
      if (!take_value(o.scenario) || (o.scenario != "coning" && o.scenario != "spline"))
        return fail("expected coning or spline");
    } else if (arg == "--json") {
      if (!take_value(o.json_path) || o.json_path.empty()) return fail("needs a file name");
    } else if (arg == "--write-csv") {
      if (!take_value(o.csv_path) || o.csv_path.empty()) return fail("needs a file name");
    } else {
      return fail("unknown option");
    }
  }
  return 0;
}

}  // namespace attitude_loop
