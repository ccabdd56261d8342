#pragma once
// attitude_loop: the integration methods under test, their timed pass, their accuracy pass, and the
// interleaved run over all of them.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "hamilton/interop.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "scenario.hpp"
#include "timing.hpp"

namespace attitude_loop {

using hamilton::AttitudeLoop;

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

struct Accuracy {
  double final_error_rad = 0.0;
  double max_error_rad = 0.0;
  double drift_rad_s = std::nan("");
  double max_norm_error = 0.0;
  std::vector<double> error_t_s, error_rad;  // the error angle over time, at error_instants()
};

/// The instants (in samples) at which each method's error is kept, for the figures: spaced
/// geometrically from the first 6 samples to the end of the run (a log time axis shows them
/// evenly), rounded to multiples of 6 so that the 1-, 2- and 3-sample methods are all recorded
/// at the same instants; every 6th sample early on, a few thousand in all.
constexpr std::size_t kErrorInstantsRaw = 6000;

std::vector<std::size_t> error_instants(std::size_t samples) {
  std::vector<std::size_t> at;
  const double units = static_cast<double>(samples / 6);
  for (std::size_t j = 0; j < kErrorInstantsRaw && units >= 1.0; ++j) {
    const double u = std::round(std::pow(units, static_cast<double>(j) / static_cast<double>(kErrorInstantsRaw - 1)));
    const std::size_t k = 6 * static_cast<std::size_t>(u);
    if (at.empty() || k > at.back()) at.push_back(k);
  }
  return at;
}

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
  Method m;
  m.reset(in.q0);
  const std::size_t n = (in.size() / Method::kSamples) * Method::kSamples;
  const auto [i1, i2] = drift_instants(in.size());
  const std::vector<std::size_t> instants = error_instants(in.size());
  std::size_t next_instant = 0;
  Vector3<long double> e1 = Vector3<long double>::Zero(), e2 = Vector3<long double>::Zero();
  Accuracy a;
  for (std::size_t k = 0; k < n; k += Method::kSamples) {
    m.step(in.rates.data(), in.increments.data(), k, in.dt);
    const std::size_t done = k + Method::kSamples;  // samples integrated so far
    const Quaternion<long double> q = m.attitude().template cast<long double>();
    const Quaternion<long double> truth = in.truth(done);
    const Vector3<long double> e = error_vector(q, truth);
    const double angle = static_cast<double>(e.norm());
    a.max_error_rad = std::max(a.max_error_rad, angle);
    a.final_error_rad = angle;
    a.max_norm_error = std::max(a.max_norm_error, static_cast<double>(std::fabs(q.norm() - 1.0L)));
    if (done == i1) e1 = e;
    if (done == i2) e2 = e;
    if (next_instant < instants.size() && done == instants[next_instant]) {
      a.error_t_s.push_back(static_cast<double>(static_cast<long double>(done) * kSampleInterval));
      a.error_rad.push_back(angle);
      ++next_instant;
    }
  }
  if (i2 > i1) {
    a.drift_rad_s = static_cast<double>((e2 - e1).norm() / (static_cast<long double>(i2 - i1) * kSampleInterval));
  }
  return a;
}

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
  // The theory is the cone's; a generic trajectory has none.
  e.result.theory = in.scenario == "coning" ? theory_drift(e.result.name) : Theory{std::nan(""), std::nan("")};
  e.time = [&in] { return time_pass<Method>(in); };
  e.accuracy = [&in] { return measure_accuracy<Method>(in); };
  return e;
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

}  // namespace attitude_loop
