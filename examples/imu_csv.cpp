// An IMU attitude loop fed from a CSV file of gyro samples: the quaternion loop of lecture
// section 2.7.5 as robot code would run it, one sample at a time through hamilton::AttitudeLoop.
//
//   example_imu_csv FILE.csv
//
// Each line is   t, wx, wy, wz   : the time stamp (s) and the body angular rate (rad/s). As IMUs
// stamp their output, t is the end of the sample's interval: sample k is integrated over
// dt = t_k − t_{k−1} by Jordan's exact step, AttitudeLoop::update_rate; the first sample, which
// has no predecessor, gets the interval of the second. A header line (a first line whose first
// field is not a number, e.g. "t,wx,wy,wz"), blank lines and lines starting with '#' are
// skipped. Anything else that is not four finite numbers with increasing time stamps is an
// error: the program names the line and exits with status 1.
//
// Output: the attitude relative to the start, q = q_nb(t_end) for q_nb(t_0) = identity, in the
// order w x y z, its rotation angle, and the number of samples.
// examples/data/gyro_coning.csv is a sample: 525 samples of a 1° cone at 100 Hz from
// `attitude_loop --write-csv`; its comment lines give the true attitude change.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hamilton/hamilton.hpp"

namespace {

struct Sample {
  double t;
  Eigen::Vector3d rate;
};

/// Strips spaces, tabs and a trailing '\r' (files written on Windows).
std::string trim(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const std::size_t end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

/// Parses a whole field as a finite double.
bool parse_number(const std::string& field, double& out) {
  const std::string f = trim(field);
  if (f.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(f.c_str(), &end);
  if (errno == ERANGE || end != f.c_str() + f.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

/// Reads the samples of `path`; on a malformed line prints "path:line: why" and returns false.
bool read_samples(const std::string& path, std::vector<Sample>& samples) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "imu_csv: cannot open " << path << '\n';
    return false;
  }
  std::string line;
  std::size_t number = 0;
  bool first_content_line = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> fields = split(text);
    double first_value = 0.0;
    if (first_content_line && !parse_number(fields[0], first_value)) {
      first_content_line = false;  // the header line
      continue;
    }
    first_content_line = false;
    auto fail = [&](const std::string& why) {
      std::cerr << path << ':' << number << ": " << why << ": \"" << text << "\"\n";
      return false;
    };
    if (fields.size() != 4) return fail("expected 4 comma-separated fields (t, wx, wy, wz), got " + std::to_string(fields.size()));
    double v[4];
    for (std::size_t i = 0; i < 4; ++i) {
      static const char* const names[4] = {"t", "wx", "wy", "wz"};
      if (!parse_number(fields[i], v[i])) return fail(std::string("field ") + names[i] + " is not a finite number");
    }
    if (!samples.empty() && !(v[0] > samples.back().t)) return fail("time stamp does not increase");
    samples.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3])});
  }
  if (in.bad()) {
    std::cerr << "imu_csv: error reading " << path << '\n';
    return false;
  }
  if (samples.size() < 2) {
    std::cerr << path << ": need at least 2 samples (the sample interval comes from the time stamps), got "
              << samples.size() << '\n';
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << "usage: example_imu_csv FILE.csv   (lines: t, wx, wy, wz in s and rad/s)\n";
    return argc == 2 ? 0 : 2;
  }
  std::vector<Sample> samples;
  if (!read_samples(argv[1], samples)) return 1;

  // The exact step for each sample; the default renormalisation policy keeps |q| at 1.
  hamilton::AttitudeLoop<double> loop;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double dt = k == 0 ? samples[1].t - samples[0].t : samples[k].t - samples[k - 1].t;
    loop.update_rate(samples[k].rate, dt);
  }

  const hamilton::Quaternion<double>& q = loop.attitude();
  const double angle = hamilton::angular_distance(hamilton::Quaternion<double>::identity(), q);
  const double duration = samples.back().t - samples.front().t + (samples[1].t - samples[0].t);
  std::printf("samples: %zu over %.6g s\n", samples.size(), duration);
  std::printf("attitude (w x y z): %.12f %.12f %.12f %.12f\n", q.w(), q.x(), q.y(), q.z());
  std::printf("rotation angle: %.9g rad (%.9g deg)\n", angle, angle * 180.0 / 3.14159265358979323846);
  return 0;
}
