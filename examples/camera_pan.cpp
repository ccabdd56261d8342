// A keyframed camera pan with angular-velocity feed-forward (RotationSpline).
//
// Five keyframes (time, camera attitude q_nc from roll/pitch/yaw) at unequal times; the spline
// starts and stops at rest (given zero end rates). A rate-controlled gimbal is commanded at
// 200 Hz with the spline's body rate ω_b(t) as feed-forward plus a small correction on the
// attitude error, and its attitude is integrated exactly (AttitudeLoop). Feed-forward alone
// already tracks the path closely because ω_b is the exact derivative of the spline's attitude.
//
// Build: cmake --build <dir> --target example_camera_pan

#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/Core>

#include "hamilton/hamilton.hpp"
#include "hamilton/units.hpp"

int main() {
  using namespace hamilton;
  using namespace hamilton::literals;
  const std::array<double, 5> times{0.0, 1.5, 2.5, 4.5, 6.0};  // s
  const std::array<Quaternion<double>, 5> keys{
      from_roll_pitch_yaw(0.0, 0.0, 0.0),           from_roll_pitch_yaw(0.0, -10.0_deg, 30.0_deg),
      from_roll_pitch_yaw(0.0, -15.0_deg, 60.0_deg), from_roll_pitch_yaw(5.0_deg, -5.0_deg, 120.0_deg),
      from_roll_pitch_yaw(0.0, 0.0, 135.0_deg)};

  // No heap: the spline views caller storage, one knot per keyframe.
  std::array<RotationSplineKnot<double>, 5> knots;
  const RotationSplineFit<double> fit = make_rotation_spline(times.data(), keys.data(), keys.size(), knots.data(),
                                                             knots.size(), RotationSplineEnds::given_rates);
  if (!fit.ok()) {
    std::printf("spline: status %d\n", static_cast<int>(fit.status));
    return 1;
  }
  const RotationSpline<double>& pan = fit.spline;

  const double dt = 0.005;  // 200 Hz
  const double gain = 2.0;  // 1/s, on the attitude error (body frame)
  AttitudeLoop<double> open_loop(pan.attitude(0.0)), closed_loop(pan.attitude(0.0));
  double worst_open = 0, worst_closed = 0, peak_rate = 0;
  std::printf("   t (s)   yaw (deg)  |w_b| (deg/s)  |dw_b/dt| (deg/s^2)\n");
  for (int k = 0; k * dt < times.back(); ++k) {
    const double t = k * dt;
    const RotationSplineState<double> s = pan.evaluate(t);
    if (k % 100 == 0)
      std::printf("%8.2f %11.2f %14.2f %20.2f\n", t, to_deg(to_roll_pitch_yaw(s.attitude).z()), to_deg(s.omega_b.norm()),
                  to_deg(s.alpha_b.norm()));
    peak_rate = std::max(peak_rate, s.omega_b.norm());
    // The command over [t, t + dt]: the rate at mid-interval (feed-forward), plus the correction.
    const Eigen::Vector3d ff = pan.angular_velocity_body(t + dt / 2);
    const Eigen::Vector3d correction = gain * right_minus(s.attitude, closed_loop.attitude());
    open_loop.update_rate(ff, dt);
    closed_loop.update_rate(Eigen::Vector3d(ff + correction), dt);
    worst_open = std::max(worst_open, angular_distance(open_loop.attitude(), pan.attitude(t + dt)));
    worst_closed = std::max(worst_closed, angular_distance(closed_loop.attitude(), pan.attitude(t + dt)));
  }
  std::printf("peak rate %.1f deg/s; end rate %.2g rad/s (given: 0)\n", to_deg(peak_rate),
              pan.angular_velocity_body(times.back()).norm());
  std::printf("tracking error, feed-forward only: %.2e rad; with correction: %.2e rad\n", worst_open, worst_closed);
  return 0;
}
