#pragma once
// attitude_loop: the paced real-time run at 10 kHz.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include "hamilton/quaternion_loop.hpp"
#include "scenario.hpp"
#include "timing.hpp"

namespace attitude_loop {

using hamilton::AttitudeLoop;

/// Why a period's deadline was missed, as run_paced classifies it.
enum class Miss : std::uint8_t {
  none = 0,         // the update completed within its period
  woke_late = 1,    // compute ≤ one period: the wake-up came late (the platform)
  over_budget = 2,  // compute > one period (the update, or a preemption inside it)
};

/// The compute-time histogram's bins: 10 ns to 10 ms, 40 a decade.
inline constexpr double kHistogramFirstEdgeNs = 10.0;
inline constexpr int kHistogramDecades = 6;
inline constexpr int kHistogramBinsPerDecade = 40;

struct PacedResult {
  bool ran = false;
  double seconds = 0.0;
  double spin_us = 0.0;           // the sleep ends this long before each deadline; the rest is spun
  std::size_t updates = 0;
  std::size_t deadline_misses = 0;
  std::size_t miss_episodes = 0;  // runs of consecutive misses (one stall of the thread makes a run)
  std::size_t missed_woke_late = 0;     // misses with compute ≤ one period: the wake-up came late (the platform)
  std::size_t missed_over_budget = 0;   // misses with compute > one period (the update, or a preemption inside it)
  Percentiles compute_ns;
  Percentiles wakeup_late_us;
  LogHistogram compute_histogram_ns;
  // One entry per period, in order: the wake-up's lateness past the deadline, the compute time
  // (wake-up to done, one clock read included), and the miss with its cause.
  std::vector<std::int64_t> late_per_period_ns, compute_per_period_ns;
  std::vector<Miss> miss_per_period;
  bool sched_fifo = false;
  int priority = 0;
  bool mlockall = false;
  int pinned_cpu = -1;            // the CPU the thread was pinned to, −1 when not allowed
  double clock_overhead_ns = 0.0;
};

inline std::int64_t now_ns() { return clock_ns(CLOCK_MONOTONIC); }

inline timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  return ts;
}

/// Waits until `deadline` (CLOCK_MONOTONIC ns): an absolute sleep to `spin_ns` before it, then a
/// spin on the clock, as real-time loops on non-real-time kernels do (a sleeping thread is woken
/// late by up to the scheduler's latency; a spinning one only loses the CPU to preemption).
/// Returns the time read when the wait ended.
inline std::int64_t wait_until(std::int64_t deadline, std::int64_t spin_ns) {
  const std::int64_t wake = deadline - spin_ns;
  if (now_ns() < wake) {
    const timespec ts = to_timespec(wake);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  std::int64_t t = now_ns();
  while (t < deadline) t = now_ns();
  return t;
}

/// The exponential loop (AttitudeLoop::update_rate, default policy) run at 10 kHz for `seconds`,
/// each update started by wait_until(deadline, spin). A deadline is missed when an update
/// completes after the start of the next period; each miss is put down to the platform (the
/// update itself took at most one period, so the wake-up came late) or to the compute (the update
/// took longer than a period, which includes a preemption in the middle of it). The inputs are
/// cycled. Real-time privileges (SCHED_FIFO, mlockall, pinning to the current CPU) are taken
/// where granted and reported.
template <class T>
PacedResult run_paced(const Inputs<T>& in, double seconds, double spin_us) {
  PacedResult r;
  r.ran = true;
  r.seconds = seconds;
  r.spin_us = spin_us;
  const std::int64_t period_ns = static_cast<std::int64_t>(std::llround(1e9L / kRateHz));
  const std::int64_t spin_ns = static_cast<std::int64_t>(std::llround(spin_us * 1e3));
  const std::size_t n = static_cast<std::size_t>(std::llround(static_cast<long double>(seconds) * kRateHz));
  r.updates = n;
  std::vector<std::int64_t> compute(n, 0), late(n, 0);  // allocated and touched before locking
  std::vector<Miss> miss(n, Miss::none);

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
  cpu_set_t old_affinity;
  CPU_ZERO(&old_affinity);
  const bool have_affinity = sched_getaffinity(0, sizeof old_affinity, &old_affinity) == 0;
  if (have_affinity) {
    const int cpu = sched_getcpu();
    cpu_set_t one;
    CPU_ZERO(&one);
    if (cpu >= 0) CPU_SET(static_cast<std::size_t>(cpu), &one);
    if (cpu >= 0 && sched_setaffinity(0, sizeof one, &one) == 0) r.pinned_cpu = cpu;
  }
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
  // After a late wake-up the loop catches up (the waits for past deadlines return at once), as
  // an IMU loop reading a sample FIFO would: every sample is integrated, each late one counted.
  bool previous_missed = false;
  std::int64_t deadline = now_ns() + 1000000;  // start 1 ms from now
  std::size_t sample = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3<T>& omega = rates[sample];
    sample = sample + 1 == m ? 0 : sample + 1;
    const std::int64_t woke = wait_until(deadline, spin_ns);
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
      if (compute[i] > period_ns) {
        ++r.missed_over_budget;
        miss[i] = Miss::over_budget;
      } else {
        ++r.missed_woke_late;
        miss[i] = Miss::woke_late;
      }
    }
    previous_missed = missed;
  }
  consume(loop.attitude());

  if (r.sched_fifo) pthread_setschedparam(pthread_self(), old_policy, &old_param);
  if (old_slack > 0) prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(old_slack), 0, 0, 0);
  if (r.pinned_cpu >= 0) sched_setaffinity(0, sizeof old_affinity, &old_affinity);
  if (r.mlockall) ::munlockall();

  r.compute_histogram_ns = log_histogram(compute, kHistogramFirstEdgeNs, kHistogramDecades, kHistogramBinsPerDecade);
  r.late_per_period_ns = late;  // copies: percentiles() sorts
  r.compute_per_period_ns = compute;
  r.miss_per_period = std::move(miss);
  r.compute_ns = percentiles(compute, 1.0);
  r.wakeup_late_us = percentiles(late, 1e-3);
  return r;
}

}  // namespace attitude_loop
