// attitude_loop: hamilton's benchmark runner for the 10 kHz quaternion loop (issue 4, lecture
// section 2.7.5). It simulates a 10 kHz IMU on a coning motion whose attitude is known in
// closed form (DESIGN.md's oracle, tests/coning_oracle.hpp) and, for each way of integrating the
// gyro, measures the time per gyro sample and the accuracy against the analytic attitude; then it
// runs the exponential loop paced in real time at 10 kHz and reports its latencies.
//
// Methods (all start at the true attitude q(0)):
//   eigen                     the idiomatic Eigen step, exactly
//                               q = (q * Quaternion(AngleAxis(|ω|dt, ω/|ω|))).normalized()
//   first_order               AttitudeLoop::update_rate_first_order, q + ½ q ⊗ ω dt, with the
//                             normalisation a user must add: exact q/|q| after every step
//   exponential               AttitudeLoop::update_rate (Jordan's exact step), default policy
//                             (first-order renormalisation every 8 steps)
//   increments                exact gyro increments Δθ fed uncorrected as rotation vectors
//                             (AttitudeLoop::update_rotation_vector), for reference
//   coning_one_plus_previous  AttitudeLoop::update_increment, one update per sample
//   coning_two_sample         AttitudeLoop::update_increments(Δθ1, Δθ2), one update per 2 samples
//   coning_three_sample       AttitudeLoop::update_increments(Δθ1, Δθ2, Δθ3), one per 3 samples
// Rate-fed methods get ω at the midpoint of each sample interval, ω((k + ½) h) — the sampling
// under which the exact exponential step drifts β²Ω(Ωh)²/24 under coning (the coning error
// β²Ω(Ωh)²/12 of exact increments, partly offset by the midpoint rate's larger magnitude);
// increment-fed methods get the exact ∫ω over each interval.
//
// Timing: ns per gyro sample = the median over repeats (interleaved across methods) of the time
// of one pass over all precomputed samples divided by the number of samples; only the updates are
// inside the timed region, the attitude is consumed after it. The time is the thread's CPU time,
// which on a loaded machine leaves out the time slices given to other processes; the JSON also
// has the wall-clock median (wall_ns_per_update), equal to it on an idle machine. updates/s = 1e9 / that, the real-time
// factor = updates/s / 10 kHz. For the two- and three-sample methods one attitude update consumes
// two or three samples; the times are still per sample, so every row is comparable at 10 kHz.
// Accuracy, in a separate untimed pass, after every update: the angle of q ⊗ q_true* (nav frame),
// its final and maximum, max | |q| − 1 |, and the drift: the norm of the change of the nav-frame
// error rotation vector between two instants that are whole cone periods (and whole multiples of
// 2 and 3 samples) after start-up, over the time between them, in deg/h (DESIGN.md). The
// theory column is the exact drift of each algorithm from the oracle's coning_drift_of_update;
// the JSON also has the small-angle formula of the issue (drift_small_angle_deg_per_h).
// Paced mode: see run_paced().

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include "coning_oracle.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/quaternion_loop.hpp"

namespace {

using hamilton::AttitudeLoop;
using hamilton::Quaternion;
using hamilton::Vector3;

// --- The scenario -------------------------------------------------------------------------------

constexpr long double kPi = 3.141592653589793238462643383279502884L;
constexpr long double kRateHz = 10000.0L;          // IMU rate
constexpr long double kSampleInterval = 1.0L / kRateHz;
constexpr long double kConeHz = 100.0L;            // cone frequency: the top of the 10–100 Hz
constexpr long double kHalfAngle = kPi / 180.0L;   // β = 1°
constexpr std::size_t kSamplesPerPeriod = 100;     // kRateHz / kConeHz, exactly
// Drift instants must be whole cone periods and whole multiples of the 2- and 3-sample updates.
constexpr std::size_t kDriftGrid = 300;  // lcm(100, 2, 3)

long double cone_rate() { return 2.0L * kPi * kConeHz; }

hamilton::test::ConingMotion<long double> make_motion() {
  return hamilton::test::ConingMotion<long double>{kHalfAngle, cone_rate()};
}

/// The cone phase Ωt after `samples` samples, evaluated as 2π (samples mod M)/M (M samples per
/// cone period) so that every sampled instant is exact and the input repeats exactly.
long double phase_after(std::size_t samples) {
  return 2.0L * kPi * static_cast<long double>(samples % kSamplesPerPeriod) /
         static_cast<long double>(kSamplesPerPeriod);
}
constexpr long double kPhasePerSample = 2.0L * kPi / static_cast<long double>(kSamplesPerPeriod);

// --- Options ------------------------------------------------------------------------------------

struct Options {
  double duration_s = 10.0;
  double paced_s = 2.0;
  int repeats = 11;
  bool use_float = false;
  std::string json_path;
  std::string csv_path;
};

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: attitude_loop [--duration S] [--paced S] [--float] [--json FILE] [--repeats N]\n"
               "                     [--write-csv FILE] [--help]\n"
               "Benchmarks hamilton's 10 kHz quaternion loop on a coning IMU (beta = 1 deg, cone 100 Hz)\n"
               "against the analytic attitude, then runs the exponential loop paced in real time.\n"
               "  --duration S     simulated seconds of gyro data (default 10; 0.01 to 1000)\n"
               "  --paced S        seconds of the real-time 10 kHz run (default 2; 0 skips it; at most 600)\n"
               "  --float          run everything in float instead of double\n"
               "  --json FILE      also write the results as JSON to FILE ('-': to stdout, instead of the table)\n"
               "  --repeats N      timing repeats per method, the median is reported (default 11; 7 to 1001)\n"
               "  --write-csv FILE write the scenario's gyro rates (t, wx, wy, wz; --duration seconds) as CSV\n"
               "                   for examples/imu_csv and exit\n"
               "  --help           this text\n"
               "Columns: ns/update = thread CPU ns per 10 kHz gyro sample (median of the repeats), updates/s =\n"
               "samples per second, RTF = updates/s / 10 kHz; errors in rad against the analytic attitude;\n"
               "drift = growth of the error between whole cone periods, deg/h; theory = the exact coning drift\n"
               "of the method (tests/coning_oracle.hpp); max norm err = max | |q| - 1 |.\n"
               "The exit status is 0 whether or not the targets are met, 2 on bad options.\n");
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
    } else if (arg == "--repeats") {
      double r = 0.0;
      if (!take_value(v)) return fail("needs a count");
      if (!parse_double(v.c_str(), r) || r < 7.0 || r > 1001.0 || r != std::floor(r))
        return fail("expected an integer between 7 and 1001");
      o.repeats = static_cast<int>(r);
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

// --- Inputs -------------------------------------------------------------------------------------

/// The precomputed gyro data of the whole run, in the scalar under test.
template <class T>
struct Inputs {
  std::vector<Vector3<T>> rates;       // ω at the midpoint of each sample interval (rad/s)
  std::vector<Vector3<T>> increments;  // exact ∫ω over each sample interval (rad)
  T dt;                                // the sample interval (s)
  Quaternion<T> q0;                    // the true attitude at t = 0
  std::size_t size() const { return rates.size(); }
};

template <class T>
Inputs<T> make_inputs(std::size_t samples) {
  const auto motion = make_motion();
  Inputs<T> in;
  in.rates.resize(samples);
  in.increments.resize(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const long double psi0 = phase_after(k);
    in.rates[k] = motion.body_rate_at_phase(psi0 + 0.5L * kPhasePerSample).template cast<T>();
    in.increments[k] = motion.increment_between_phases(psi0, psi0 + kPhasePerSample).template cast<T>();
  }
  in.dt = static_cast<T>(kSampleInterval);
  in.q0 = motion.attitude_at_phase(0.0L).template cast<T>();
  return in;
}

// --- The methods --------------------------------------------------------------------------------
// Each has reset(q0), step(rates, increments, k, dt) consuming samples k .. k + kSamples − 1,
// and attitude(). step() is what the timed loop calls, inlined.

template <class T>
struct EigenMethod {
  static constexpr const char* kName = "eigen";
  static constexpr std::size_t kSamples = 1;
  Eigen::Quaternion<T> q;
  void reset(const Quaternion<T>& q0) { q = hamilton::to_eigen(q0); }
  void step(const Vector3<T>* rates, const Vector3<T>*, std::size_t k, T dt) {
    const Vector3<T>& w = rates[k];
    q = (q * Eigen::Quaternion<T>(Eigen::AngleAxis<T>(w.norm() * dt, w / w.norm()))).normalized();
  }
  Quaternion<T> attitude() const { return hamilton::from_eigen(q); }
};

template <class T>
struct FirstOrderMethod {
  static constexpr const char* kName = "first_order";
  static constexpr std::size_t kSamples = 1;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) {
    loop = AttitudeLoop<T>(q0, hamilton::RenormalizationPolicy{hamilton::Renormalization::exact, 1});
  }
  void step(const Vector3<T>* rates, const Vector3<T>*, std::size_t k, T dt) {
    loop.update_rate_first_order(rates[k], dt);
  }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

template <class T>
struct ExponentialMethod {
  static constexpr const char* kName = "exponential";
  static constexpr std::size_t kSamples = 1;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) { loop = AttitudeLoop<T>(q0); }
  void step(const Vector3<T>* rates, const Vector3<T>*, std::size_t k, T dt) { loop.update_rate(rates[k], dt); }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

template <class T>
struct IncrementsMethod {
  static constexpr const char* kName = "increments";
  static constexpr std::size_t kSamples = 1;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) { loop = AttitudeLoop<T>(q0); }
  void step(const Vector3<T>*, const Vector3<T>* inc, std::size_t k, T) { loop.update_rotation_vector(inc[k]); }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

template <class T>
struct OnePlusPreviousMethod {
  static constexpr const char* kName = "coning_one_plus_previous";
  static constexpr std::size_t kSamples = 1;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) { loop = AttitudeLoop<T>(q0); }
  void step(const Vector3<T>*, const Vector3<T>* inc, std::size_t k, T) { loop.update_increment(inc[k]); }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

template <class T>
struct TwoSampleMethod {
  static constexpr const char* kName = "coning_two_sample";
  static constexpr std::size_t kSamples = 2;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) { loop = AttitudeLoop<T>(q0); }
  void step(const Vector3<T>*, const Vector3<T>* inc, std::size_t k, T) { loop.update_increments(inc[k], inc[k + 1]); }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

template <class T>
struct ThreeSampleMethod {
  static constexpr const char* kName = "coning_three_sample";
  static constexpr std::size_t kSamples = 3;
  AttitudeLoop<T> loop;
  void reset(const Quaternion<T>& q0) { loop = AttitudeLoop<T>(q0); }
  void step(const Vector3<T>*, const Vector3<T>* inc, std::size_t k, T) {
    loop.update_increments(inc[k], inc[k + 1], inc[k + 2]);
  }
  Quaternion<T> attitude() const { return loop.attitude(); }
};

/// The drift each method should show (rad/s, magnitudes): `exact` from the oracle's
/// coning_drift_of_update (the method's first steady-state rotation vector, evaluated in long
/// double), `small_angle` from the formulas of DESIGN.md / the issue (coning_drift_*).
struct Theory {
  double exact = 0.0;
  double small_angle = 0.0;
};

Theory theory_drift(const std::string& name) {
  namespace ht = hamilton::test;
  const auto motion = make_motion();
  const long double beta = kHalfAngle, omega = cone_rate(), h = kSampleInterval, step = kPhasePerSample;
  // Increments of the three intervals after t = 0 and of the one before (the "previous" one).
  const Vector3<long double> before = motion.increment_between_phases(-step, 0.0L);
  const Vector3<long double> d1 = motion.increment_between_phases(0.0L, step);
  const Vector3<long double> d2 = motion.increment_between_phases(step, 2.0L * step);
  const Vector3<long double> d3 = motion.increment_between_phases(2.0L * step, 3.0L * step);
  const Vector3<long double> rate_phi = motion.body_rate_at_phase(0.5L * step) * h;
  Vector3<long double> phi = Vector3<long double>::Zero();
  std::size_t samples = 1;
  long double small = 0.0L;
  if (name == "eigen" || name == "exponential") {
    phi = rate_phi;
    small = ht::coning_drift_rate_sampled(beta, omega, h);
  } else if (name == "first_order") {
    // q (1 + φ/2), normalised, is the rotation by 2 atan(θ/2) about φ.
    const long double theta = rate_phi.norm();
    phi = rate_phi * (2.0L * std::atan(theta / 2.0L) / theta);
    small = ht::coning_drift_rate_sampled(beta, omega, h);
  } else if (name == "increments") {
    phi = d1;
    small = ht::coning_drift_uncorrected(beta, omega, h);
  } else if (name == "coning_one_plus_previous") {
    phi = hamilton::coning_one_plus_previous(before, d1);
    small = ht::coning_drift_one_plus_previous(beta, omega, h);
  } else if (name == "coning_two_sample") {
    phi = hamilton::coning_two_sample(d1, d2);
    samples = 2;
    small = ht::coning_drift_two_sample(beta, omega, 2.0L * h);
  } else if (name == "coning_three_sample") {
    phi = hamilton::coning_three_sample(d1, d2, d3);
    samples = 3;
    small = ht::coning_drift_three_sample(beta, omega, 3.0L * h);
  } else {
    return {std::nan(""), std::nan("")};
  }
  const long double n = static_cast<long double>(samples);
  const long double exact = ht::coning_drift_of_update(phi, n * step, n * h);
  return {static_cast<double>(std::fabs(exact)), static_cast<double>(small)};
}

// --- Timing -------------------------------------------------------------------------------------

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

/// One timed pass over all samples. Timed twice: by the thread's CPU clock, which does not
/// count the time the thread spends preempted by other processes (on a loaded machine a 1 ms
/// pass is often cut by a time slice), and by the wall clock; on an idle machine they agree.
template <class Method, class T>
PassTime time_pass(const Inputs<T>& in) {
  Method m;
  m.reset(in.q0);
  const std::size_t n = (in.size() / Method::kSamples) * Method::kSamples;
  const Vector3<T>* rates = in.rates.data();
  const Vector3<T>* increments = in.increments.data();
  const T dt = in.dt;
  escape(&m);
  const std::int64_t wall0 = clock_ns(CLOCK_MONOTONIC);
  const std::int64_t cpu0 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
  for (std::size_t k = 0; k < n; k += Method::kSamples) m.step(rates, increments, k, dt);
  escape(&m);
  const std::int64_t cpu1 = clock_ns(CLOCK_THREAD_CPUTIME_ID);
  const std::int64_t wall1 = clock_ns(CLOCK_MONOTONIC);
  consume(m.attitude());
  return {static_cast<double>(cpu1 - cpu0) / static_cast<double>(n),
          static_cast<double>(wall1 - wall0) / static_cast<double>(n)};
}

// --- Accuracy -----------------------------------------------------------------------------------

struct Accuracy {
  double final_error_rad = 0.0;
  double max_error_rad = 0.0;
  double drift_rad_s = std::nan("");
  double max_norm_error = 0.0;
};

/// The nav-frame error rotation vector of q against the truth, log(q ⊗ q_true*) · 2.
Vector3<long double> error_vector(const Quaternion<long double>& q, const Quaternion<long double>& truth) {
  Quaternion<long double> e = q * truth.conjugate();
  if (e.w() < 0.0L) e = -e;
  const long double s = e.vec().norm();
  if (s == 0.0L) return Vector3<long double>::Zero();
  return (2.0L * std::atan2(s, e.w()) / s) * e.vec();
}

/// Whole-period instants (in samples) for the drift slope: the first grid point after start-up
/// and the last one of the run; {0, 0} when the run is too short for two.
std::pair<std::size_t, std::size_t> drift_instants(std::size_t samples) {
  const std::size_t first = kDriftGrid;
  const std::size_t last = (samples / kDriftGrid) * kDriftGrid;
  if (last <= first) return {0, 0};
  return {first, last};
}

template <class Method, class T>
Accuracy measure_accuracy(const Inputs<T>& in) {
  const auto motion = make_motion();
  Method m;
  m.reset(in.q0);
  const std::size_t n = (in.size() / Method::kSamples) * Method::kSamples;
  const auto [i1, i2] = drift_instants(in.size());
  Vector3<long double> e1 = Vector3<long double>::Zero(), e2 = Vector3<long double>::Zero();
  Accuracy a;
  for (std::size_t k = 0; k < n; k += Method::kSamples) {
    m.step(in.rates.data(), in.increments.data(), k, in.dt);
    const std::size_t done = k + Method::kSamples;  // samples integrated so far
    const Quaternion<long double> q = m.attitude().template cast<long double>();
    const Quaternion<long double> truth = motion.attitude_at_phase(phase_after(done));
    const Vector3<long double> e = error_vector(q, truth);
    const double angle = static_cast<double>(e.norm());
    a.max_error_rad = std::max(a.max_error_rad, angle);
    a.final_error_rad = angle;
    a.max_norm_error = std::max(a.max_norm_error, static_cast<double>(std::fabs(q.norm() - 1.0L)));
    if (done == i1) e1 = e;
    if (done == i2) e2 = e;
  }
  if (i2 > i1) {
    a.drift_rad_s = static_cast<double>((e2 - e1).norm() / (static_cast<long double>(i2 - i1) * kSampleInterval));
  }
  return a;
}

// --- The method table ---------------------------------------------------------------------------

struct MethodResult {
  std::string name;
  std::size_t samples_per_update = 1;
  const char* input = "rates";
  std::vector<double> cpu_ns, wall_ns;
  double ns_per_update = 0.0;       // median thread CPU time per gyro sample
  double wall_ns_per_update = 0.0;  // median wall time per gyro sample
  Accuracy accuracy;
  Theory theory;
};

struct MethodEntry {
  MethodResult result;
  std::function<PassTime()> time;
  std::function<Accuracy()> accuracy;
};

template <class Method, class T>
MethodEntry make_entry(const Inputs<T>& in, const char* input) {
  MethodEntry e;
  e.result.name = Method::kName;
  e.result.samples_per_update = Method::kSamples;
  e.result.input = input;
  e.result.theory = theory_drift(e.result.name);
  e.time = [&in] { return time_pass<Method>(in); };
  e.accuracy = [&in] { return measure_accuracy<Method>(in); };
  return e;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <class T>
std::vector<MethodResult> run_methods(const Inputs<T>& in, int repeats) {
  std::vector<MethodEntry> entries;
  entries.push_back(make_entry<EigenMethod<T>>(in, "rates"));
  entries.push_back(make_entry<FirstOrderMethod<T>>(in, "rates"));
  entries.push_back(make_entry<ExponentialMethod<T>>(in, "rates"));
  entries.push_back(make_entry<IncrementsMethod<T>>(in, "increments"));
  entries.push_back(make_entry<OnePlusPreviousMethod<T>>(in, "increments"));
  entries.push_back(make_entry<TwoSampleMethod<T>>(in, "increments"));
  entries.push_back(make_entry<ThreeSampleMethod<T>>(in, "increments"));

  for (auto& e : entries) e.time();  // warm-up: caches, page faults, branch predictors
  // Repeats interleaved across methods, so that a burst of load from other processes
  // spreads over all methods instead of falling on one.
  for (int r = 0; r < repeats; ++r)
    for (auto& e : entries) {
      const PassTime t = e.time();
      e.result.cpu_ns.push_back(t.cpu_ns);
      e.result.wall_ns.push_back(t.wall_ns);
    }

  std::vector<MethodResult> out;
  for (auto& e : entries) {
    e.result.ns_per_update = median(e.result.cpu_ns);
    e.result.wall_ns_per_update = median(e.result.wall_ns);
    e.result.accuracy = e.accuracy();
    out.push_back(e.result);
  }
  return out;
}

// --- Paced mode ---------------------------------------------------------------------------------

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

struct PacedResult {
  bool ran = false;
  double seconds = 0.0;
  std::size_t updates = 0;
  std::size_t deadline_misses = 0;
  std::size_t miss_episodes = 0;  // runs of consecutive misses (one stall of the thread makes a run)
  Percentiles compute_ns;
  Percentiles wakeup_late_us;
  bool sched_fifo = false;
  int priority = 0;
  bool mlockall = false;
  double clock_overhead_ns = 0.0;
};

inline std::int64_t now_ns() { return clock_ns(CLOCK_MONOTONIC); }

timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  return ts;
}

/// The exponential loop (AttitudeLoop::update_rate, default policy) run at 10 kHz for `seconds`,
/// each update started by an absolute-deadline sleep on CLOCK_MONOTONIC. A deadline is missed
/// when an update completes after the start of the next period. The inputs are cycled.
template <class T>
PacedResult run_paced(const Inputs<T>& in, double seconds) {
  PacedResult r;
  r.ran = true;
  r.seconds = seconds;
  const std::int64_t period_ns = static_cast<std::int64_t>(std::llround(1e9L / kRateHz));
  const std::size_t n = static_cast<std::size_t>(std::llround(static_cast<long double>(seconds) * kRateHz));
  r.updates = n;
  std::vector<std::int64_t> compute(n, 0), late(n, 0);  // allocated and touched before locking

  // The cost of one clock read, for reading the compute times (they include one).
  {
    std::vector<double> d;
    for (int i = 0; i < 1001; ++i) {
      const std::int64_t a = now_ns();
      const std::int64_t b = now_ns();
      d.push_back(static_cast<double>(b - a));
    }
    r.clock_overhead_ns = median(d);
  }

  // Real-time privileges where granted, silently without them otherwise.
  r.mlockall = ::mlockall(MCL_CURRENT) == 0;
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  pthread_getschedparam(pthread_self(), &old_policy, &old_param);
  sched_param rt{};
  rt.sched_priority = std::min(80, sched_get_priority_max(SCHED_FIFO));
  r.sched_fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &rt) == 0;
  r.priority = r.sched_fifo ? rt.sched_priority : 0;
  // Without SCHED_FIFO the kernel may defer a wake-up by the timer slack (50 µs by default).
  const int old_slack = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);

  AttitudeLoop<T> loop(in.q0);
  const std::size_t m = in.size();
  const Vector3<T>* rates = in.rates.data();
  const T dt = in.dt;
  // After a late wake-up the loop catches up (the sleeps for past deadlines return at once), as
  // an IMU loop reading a sample FIFO would: every sample is integrated, each late one counted.
  bool previous_missed = false;
  std::int64_t deadline = now_ns() + 1000000;  // start 1 ms from now
  std::size_t sample = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3<T>& omega = rates[sample];
    sample = sample + 1 == m ? 0 : sample + 1;
    const timespec ts = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    const std::int64_t woke = now_ns();
    escape(&loop);
    loop.update_rate(omega, dt);
    escape(&loop);
    const std::int64_t done = now_ns();
    compute[i] = done - woke;
    late[i] = woke - deadline;
    deadline += period_ns;
    const bool missed = done > deadline;
    if (missed) {
      ++r.deadline_misses;
      if (!previous_missed) ++r.miss_episodes;
    }
    previous_missed = missed;
  }
  consume(loop.attitude());

  if (r.sched_fifo) pthread_setschedparam(pthread_self(), old_policy, &old_param);
  if (old_slack > 0) prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(old_slack), 0, 0, 0);
  if (r.mlockall) ::munlockall();

  r.compute_ns = percentiles(compute, 1.0);
  r.wakeup_late_us = percentiles(late, 1e-3);
  return r;
}

// --- Machine ------------------------------------------------------------------------------------

struct Machine {
  std::string cpu = "unknown";
  long cpus = 0;
  std::string kernel = "unknown";
  std::string compiler;
  std::string build;
};

Machine describe_machine() {
  Machine m;
  if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      if (std::strncmp(line, "model name", 10) == 0) {
        const char* colon = std::strchr(line, ':');
        if (colon != nullptr) {
          std::string s = colon + 1;
          while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.erase(s.begin());
          while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
          m.cpu = s;
        }
        break;
      }
    }
    std::fclose(f);
  }
  m.cpus = sysconf(_SC_NPROCESSORS_ONLN);
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
#if defined(__clang__)
  m.compiler = std::string("clang++ ") + __clang_version__;
#elif defined(__GNUC__)
  m.compiler = std::string("g++ ") + __VERSION__;
#else
  m.compiler = "unknown compiler";
#endif
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  m.build = "optimised, NDEBUG";
#elif defined(__OPTIMIZE__)
  m.build = "optimised, assertions on";
#else
  m.build = "NOT OPTIMISED (timings meaningless; build with -DCMAKE_BUILD_TYPE=Release)";
#endif
  while (!m.compiler.empty() && m.compiler.back() == ' ') m.compiler.pop_back();
  return m;
}

// --- Targets ------------------------------------------------------------------------------------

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

std::vector<Target> evaluate_targets(const std::vector<MethodResult>& rs, const PacedResult& paced) {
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
    Target t{"paced 10 kHz: 0 deadline misses", "skipped (--paced 0)", 0.0, 0.0, paced.ran, false};
    if (paced.ran) {
      t.value = static_cast<double>(paced.deadline_misses);
      t.pass = paced.deadline_misses == 0;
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
    if (best != nullptr && std::isfinite(e->accuracy.drift_rad_s)) {
      t.evaluated = true;
      t.value = best->accuracy.drift_rad_s > 0.0 ? e->accuracy.drift_rad_s / best->accuracy.drift_rad_s : std::numeric_limits<double>::infinity();
      t.pass = t.value >= t.limit;
      t.shown = format("%.3gx", t.value) + " (" + best->name + ")";
    }
    ts.push_back(t);
  }
  return ts;
}

// --- Output -------------------------------------------------------------------------------------

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
double deg_per_h(double rad_per_s) { return rad_per_s * kRadToDeg * 3600.0; }

void print_table(const Options& o, std::size_t samples, const std::vector<MethodResult>& rs, const PacedResult& paced,
                 const std::vector<Target>& ts, const Machine& m) {
  const char* scalar = o.use_float ? "float" : "double";
  std::printf("hamilton attitude_loop: the 10 kHz quaternion loop on a coning IMU (%s)\n", scalar);
  std::printf("scenario: coning, half-angle beta = 1 deg (%.6g rad), cone %.0f Hz (Omega = %.6g rad/s), %g s = %zu samples\n",
              static_cast<double>(kHalfAngle), static_cast<double>(kConeHz), static_cast<double>(cone_rate()),
              o.duration_s, samples);
  std::printf("inputs: rates at interval midpoints, exact increments; truth: analytic attitude (long double)\n");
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
    std::printf("%-25s %9.2f %11.3e %8.0f %11.3e %11.3e %12s %12.3e %12.3e\n", r.name.c_str(), r.ns_per_update, ups,
                ups / static_cast<double>(kRateHz), r.accuracy.final_error_rad, r.accuracy.max_error_rad, drift,
                deg_per_h(r.theory.exact), r.accuracy.max_norm_error);
  }
  std::printf("(first_order normalises exactly, q/|q|, after every step; exponential and the increment methods use\n"
              " the default policy, a first-order renormalisation every 8 updates; eigen normalises every step.)\n");
  if (paced.ran) {
    std::printf("\npaced: exponential loop at 10 kHz for %g s, absolute-deadline sleeps on CLOCK_MONOTONIC\n",
                paced.seconds);
    if (paced.sched_fifo)
      std::printf("  SCHED_FIFO granted (priority %d); ", paced.priority);
    else
      std::printf("  SCHED_FIFO not granted (SCHED_OTHER, timer slack 1 ns); ");
    std::printf("mlockall %s\n", paced.mlockall ? "granted" : "not granted");
    std::printf("  updates %zu, deadline misses %zu (in %zu runs of consecutive misses)\n", paced.updates,
                paced.deadline_misses, paced.miss_episodes);
    std::printf("  compute ns:     p50 %.0f  p99 %.0f  p99.9 %.0f  max %.0f  (includes one clock read, %.0f ns)\n",
                paced.compute_ns.p50, paced.compute_ns.p99, paced.compute_ns.p999, paced.compute_ns.max,
                paced.clock_overhead_ns);
    std::printf("  wake-up late us: p50 %.1f  p99 %.1f  max %.1f\n", paced.wakeup_late_us.p50, paced.wakeup_late_us.p99,
                paced.wakeup_late_us.max);
  }
  std::printf("\ntargets (issue 4%s):\n", o.use_float ? "; they are stated for double" : "");
  for (const auto& t : ts)
    std::printf("  %-50s %s %s\n", (t.name + ":").c_str(), t.shown.c_str(),
                t.evaluated ? (t.pass ? "PASS" : "MISS") : "");
  std::printf("\nmachine: %s, %ld CPUs, %s; compiler: %s (%s)\n", m.cpu.c_str(), m.cpus, m.kernel.c_str(),
              m.compiler.c_str(), m.build.c_str());
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string json_percentiles(const Percentiles& p, bool with_p999) {
  std::string s = "{\"p50\": " + json_number(p.p50) + ", \"p99\": " + json_number(p.p99);
  if (with_p999) s += ", \"p999\": " + json_number(p.p999);
  return s + ", \"max\": " + json_number(p.max) + "}";
}

bool write_json(std::FILE* out, const Options& o, std::size_t samples, const std::vector<MethodResult>& rs,
                const PacedResult& paced, const std::vector<Target>& ts, const Machine& m) {
  std::string j;
  j += "{\"rate_hz\": " + json_number(static_cast<double>(kRateHz)) + ", \"duration_s\": " + json_number(o.duration_s) +
       ", \"scalar\": " + json_string(o.use_float ? "float" : "double") + ",\n";
  j += " \"scenario\": {\"name\": \"coning\", \"half_angle_rad\": " + json_number(static_cast<double>(kHalfAngle)) +
       ", \"cone_rate_rad_s\": " + json_number(static_cast<double>(cone_rate())) +
       ", \"cone_hz\": " + json_number(static_cast<double>(kConeHz)) +
       ", \"samples\": " + std::to_string(samples) +
       ", \"rate_sampling\": \"midpoint\", \"increments\": \"exact\"},\n";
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
         ", \"input\": " + json_string(r.input) +
         ", \"samples_per_update\": " + std::to_string(r.samples_per_update) + "}";
  }
  j += "],\n";
  if (paced.ran) {
    j += " \"paced\": {\"seconds\": " + json_number(paced.seconds) + ", \"updates\": " + std::to_string(paced.updates) +
         ", \"deadline_misses\": " + std::to_string(paced.deadline_misses) +
         ", \"miss_episodes\": " + std::to_string(paced.miss_episodes) +
         ",\n           \"compute_ns\": " + json_percentiles(paced.compute_ns, true) +
         ", \"wakeup_late_us\": " + json_percentiles(paced.wakeup_late_us, false) +
         ",\n           \"sched_fifo\": " + (paced.sched_fifo ? "true" : "false") +
         ", \"priority\": " + std::to_string(paced.priority) + ", \"mlockall\": " + (paced.mlockall ? "true" : "false") +
         ", \"clock_overhead_ns\": " + json_number(paced.clock_overhead_ns) + "},\n";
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
  j += " \"machine\": {\"cpu\": " + json_string(m.cpu) + ", \"cpus\": " + std::to_string(m.cpus) +
       ", \"kernel\": " + json_string(m.kernel) + ", \"compiler\": " + json_string(m.compiler) +
       ", \"build\": " + json_string(m.build) + ", \"repeats\": " + std::to_string(o.repeats) + "}}\n";

  const bool ok = std::fputs(j.c_str(), out) >= 0;
  return (out == stdout ? std::fflush(out) == 0 : std::fclose(out) == 0) && ok;
}

/// The scenario's gyro rates as the CSV examples/imu_csv reads: t is the end of each sample
/// interval, the rate its midpoint value; the comment lines give the true attitude change.
bool write_csv(const std::string& path, std::size_t samples) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const auto motion = make_motion();
  const Quaternion<long double> change =
      motion.attitude_at_phase(0.0L).conjugate() * motion.attitude_at_phase(phase_after(samples));
  std::fprintf(f, "# hamilton coning scenario (benchmarks/attitude_loop --write-csv): beta = 1 deg, cone 100 Hz,\n");
  std::fprintf(f, "# 10 kHz gyro; each row: t = end of the sample interval (s), body rate at its midpoint (rad/s).\n");
  std::fprintf(f, "# true attitude change over the %zu samples, w x y z: %.12f %.12f %.12f %.12f\n", samples,
               static_cast<double>(change.w()), static_cast<double>(change.x()), static_cast<double>(change.y()),
               static_cast<double>(change.z()));
  std::fprintf(f, "t,wx,wy,wz\n");
  for (std::size_t k = 0; k < samples; ++k) {
    const long double t1 = static_cast<long double>(k + 1) * kSampleInterval;
    const Vector3<long double> w = motion.body_rate_at_phase(phase_after(k) + 0.5L * kPhasePerSample);
    std::fprintf(f, "%.4f,%.15g,%.15g,%.15g\n", static_cast<double>(t1), static_cast<double>(w.x()),
                 static_cast<double>(w.y()), static_cast<double>(w.z()));
  }
  return std::fclose(f) == 0;
}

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
  const std::size_t samples = static_cast<std::size_t>(std::llround(static_cast<long double>(o.duration_s) * kRateHz));
  const Inputs<T> in = make_inputs<T>(samples);
  const std::vector<MethodResult> rs = run_methods(in, o.repeats);
  PacedResult paced;
  if (o.paced_s > 0.0) paced = run_paced(in, o.paced_s);
  const std::vector<Target> ts = evaluate_targets(rs, paced);
  const Machine m = describe_machine();
  if (o.json_path != "-") print_table(o, samples, rs, paced, ts, m);
  if (json != nullptr && !write_json(json, o, samples, rs, paced, ts, m)) {
    std::fprintf(stderr, "attitude_loop: cannot write %s: %s\n", o.json_path.c_str(), std::strerror(errno));
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int parsed = parse_options(argc, argv, o);
  if (parsed == 1) return 0;
  if (parsed != 0) return parsed;
  if (!o.csv_path.empty()) {
    const std::size_t samples = static_cast<std::size_t>(std::llround(static_cast<long double>(o.duration_s) * kRateHz));
    if (!write_csv(o.csv_path, samples)) {
      std::fprintf(stderr, "attitude_loop: cannot write %s: %s\n", o.csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    return 0;
  }
  return o.use_float ? run<float>(o) : run<double>(o);
}
