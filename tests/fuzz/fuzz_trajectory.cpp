// Fuzz target: rotation_spline.hpp, squad.hpp, angular_velocity_from_samples.hpp (the checked
// construction's statuses and their order, the spline's exact keys, unit attitudes and NaN rules,
// squad's unit output and sign rule, the sampled rates' statuses).
#include <array>
#include <cmath>
#include <cstring>

#include "fuzz_support.hpp"
#include "hamilton/angular_velocity_from_samples.hpp"
#include "hamilton/rotation_spline.hpp"
#include "hamilton/squad.hpp"

namespace hf = hamilton::fuzz;
using hamilton::Quaternion;

namespace {

template <class T>
void check_trajectory(hf::Bytes& b, hf::Mode m) {
  using V = Eigen::Matrix<T, 3, 1>;
  using Status = hamilton::RotationSplineStatus;
  constexpr std::size_t kMax = 6;
  const std::size_t n = b.u8() % (kMax + 1);  // 0..6 keyframes
  std::array<T, kMax> t{};
  std::array<Quaternion<T>, kMax> q{};
  T time = m == hf::Mode::valid ? hf::moderate<T>(b) : hf::scalar<T>(b, m);
  for (std::size_t i = 0; i < kMax; ++i) {
    t[i] = time;
    q[i] = hf::quaternion<T>(b, m);
    // Valid mode: strictly increasing times, steps in [2^-6, 2).
    time = m == hf::Mode::valid ? time + std::ldexp(T(1) + hf::unit_interval<T>(b), -int(b.u8() % 6)) : hf::scalar<T>(b, m);
  }
  const bool given = (b.u8() & 1u) != 0;
  const V w0 = m == hf::Mode::valid ? V::Zero().eval() : hf::vec3<T>(b, m), w1 = hf::vec3<T>(b, m);
  std::array<hamilton::RotationSplineKnot<T>, kMax> knots;
  const std::size_t storage = (b.u8() & 7u) == 0 ? n / 2 : kMax;
  const auto ends = given ? hamilton::RotationSplineEnds::given_rates : hamilton::RotationSplineEnds::natural;
  const hamilton::RotationSplineFit<T> fit = hamilton::make_rotation_spline(t.data(), q.data(), n, knots.data(), storage,
                                                                            ends, w0, w1);

  // The documented status, first match in order.
  bool samples_finite = true, zero = false, increasing = true;
  for (std::size_t i = 0; i < n; ++i) samples_finite = samples_finite && std::isfinite(t[i]) && hf::finite(q[i]);
  const bool finite = samples_finite && (!given || (w0.allFinite() && w1.allFinite()));
  for (std::size_t i = 0; i < n; ++i) {
    const T n2 = q[i].squared_norm();
    zero = zero || !(n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max());
  }
  for (std::size_t i = 0; i + 1 < n; ++i) increasing = increasing && t[i + 1] > t[i];
  Status expected = Status::ok;
  if (n < 2) {
    expected = Status::too_few_keyframes;
  } else if (storage < n) {
    expected = Status::storage_too_small;
  } else if (!finite) {
    expected = Status::non_finite;
  } else if (zero) {
    expected = Status::zero_quaternion;
  } else if (!increasing) {
    expected = Status::non_increasing_times;
  }
  if (expected != Status::ok) {
    HAMILTON_FUZZ_CHECK(fit.status == expected && !fit.usable(), "make_rotation_spline", "the first failing check's status, empty spline",
                        "status %d, expected %d", int(fit.status), int(expected));
    const T at = fit.spline.attitude(T(0)).w();
    HAMILTON_FUZZ_CHECK(std::isnan(at), "RotationSpline (empty)", "NaN everywhere", "attitude w %a", double(at));
    return;
  }
  HAMILTON_FUZZ_CHECK(fit.usable() && (fit.status == Status::ok || fit.status == Status::near_half_turn ||
                                       fit.status == Status::not_converged),
                      "make_rotation_spline", "valid input is built", "status %d", int(fit.status));
  const hamilton::RotationSpline<T>& s = fit.spline;
  for (std::size_t i = 0; i < n; ++i) {
    const Quaternion<T> a = s.attitude(t[i]);
    HAMILTON_FUZZ_CHECK(std::memcmp(&a, &knots[i].attitude, sizeof a) == 0, "RotationSpline::attitude", "the stored key at t_i, bit for bit",
                        "key %d", int(i));
    if (i > 0) {
      HAMILTON_FUZZ_CHECK(!(knots[i - 1].attitude.dot(knots[i].attitude) < T(0)), "make_rotation_spline",
                          "consecutive keys on the same side", "key %d", int(i));
    }
  }
  const T nan = std::numeric_limits<T>::quiet_NaN();
  HAMILTON_FUZZ_CHECK(std::isnan(s.attitude(nan).w()) && std::isnan(s.angular_velocity_body(nan).x()) &&
                          std::isnan(s.angular_acceleration_body(nan).y()),
                      "RotationSpline", "NaN t gives NaN", "finite output");
  if (m == hf::Mode::valid && fit.status == Status::ok) {
    // Between the keys (and clamped outside): unit attitudes, finite rates.
    const T tx = t[0] + (t[n - 1] - t[0]) * (hf::unit_interval<T>(b) * T(0.75) + T(0.5));
    const hamilton::RotationSplineState<T> st = s.evaluate(tx);
    const hf::LD ue = hf::unit_error_eps(st.attitude);
    hf::record(sizeof(T) == 4 ? "RotationSpline | |q| - 1 | float" : "RotationSpline | |q| - 1 | double", ue);
    HAMILTON_FUZZ_CHECK(ue <= 8 && st.omega_b.allFinite() && st.alpha_b.allFinite(), "RotationSpline::evaluate",
                        "unit attitude (8 eps), finite rates", "| |q| - 1 | %Lg eps", ue);
  }

  // squad: unit on valid inputs, q0's sign rule (−q1, −s1 give the same rotation).
  if (n >= 3 && m == hf::Mode::valid) {
    const auto cp = hamilton::squad_control_points(q[0], q[1], q[2], t[1] - t[0], t[2] - t[1]);
    const T u = hf::unit_interval<T>(b) * T(0.5) + T(0.5);
    const Quaternion<T> r1 = hamilton::squad(q[0], q[0], cp.before, q[1], u);
    const Quaternion<T> r2 = hamilton::squad(q[0], q[0], Quaternion<T>(-cp.before), Quaternion<T>(-q[1]), u);
    const hf::LD ue = hf::unit_error_eps(r1);
    // Norm errors add up through the control point (q ⊗ Exp) and three slerps, each a few ε.
    HAMILTON_FUZZ_CHECK(ue <= 12, "squad", "unit output for unit inputs (12 eps)", "%Lg eps", ue);
    if (q[0].dot(q[1]) != T(0)) {  // exactly a half turn apart: q1 is taken as given (documented)
      HAMILTON_FUZZ_CHECK(std::memcmp(&r1, &r2, sizeof r1) == 0, "squad", "-q1 and -s1 give the same result", "differs");
    }
  }

  // angular_velocity_from_samples: the statuses, NaN outputs on failure.
  std::array<V, kMax> w;
  const auto order = (b.u8() & 1u) ? hamilton::DifferenceOrder::fourth : hamilton::DifferenceOrder::second;
  const hamilton::SampledRateStatus rs = hamilton::angular_velocity_from_samples(t.data(), q.data(), n, w.data(), order);
  const std::size_t need = order == hamilton::DifferenceOrder::fourth ? 5 : 3;
  hamilton::SampledRateStatus rexp = hamilton::SampledRateStatus::ok;
  if (n < need) {
    rexp = hamilton::SampledRateStatus::too_few_samples;
  } else if (!samples_finite) {
    rexp = hamilton::SampledRateStatus::non_finite;
  } else {
    bool z = false;
    for (std::size_t i = 0; i < n; ++i) z = z || !(q[i].squared_norm() >= std::numeric_limits<T>::min());
    if (z) {
      rexp = hamilton::SampledRateStatus::zero_quaternion;
    } else if (!increasing) {
      rexp = hamilton::SampledRateStatus::non_increasing_times;
    }
  }
  HAMILTON_FUZZ_CHECK(rs == rexp, "angular_velocity_from_samples", "the first failing check's status", "status %d, expected %d",
                      int(rs), int(rexp));
  if (rs != hamilton::SampledRateStatus::ok) {
    for (std::size_t i = 0; i < n; ++i)
      HAMILTON_FUZZ_CHECK(std::isnan(w[i].x()), "angular_velocity_from_samples", "all outputs NaN on failure", "output %d", int(i));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hf::run(data, size, [](hf::Bytes& b, hf::Mode m, auto tag) { check_trajectory<decltype(tag)>(b, m); });
}
