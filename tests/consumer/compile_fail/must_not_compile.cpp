// Code that must not compile, one case per HAMILTON_COMPILE_FAIL_CASE (see CMakeLists.txt here).
// Case 0 is the positive control: the valid counterpart of every case, which must compile, so a
// failing case fails for its own reason and not because of a typo or a missing include.
#include <hamilton/hamilton.hpp>
#include <hamilton/rigid_transform_map.hpp>

#ifndef HAMILTON_COMPILE_FAIL_CASE
#error "define HAMILTON_COMPILE_FAIL_CASE"
#endif

namespace {

double takes_quaternion(const hamilton::Quaternion<double>& q) { return q.w(); }

}  // namespace

int main() {
  double buffer[4] = {1.0, 0.0, 0.0, 0.0};
  const hamilton::Quaternion<double> qd(0.5, 0.5, 0.5, 0.5);
  const hamilton::Quaternion<float> qf(0.5F, 0.5F, 0.5F, 0.5F);
  hamilton::QuaternionMap<const double> read_only(buffer);
  hamilton::QuaternionMap<double> writable(buffer);
  double sink = read_only.w() + takes_quaternion(qd);  // every case uses every name: no unused-* warning

#if HAMILTON_COMPILE_FAIL_CASE == 0
  writable = qd;  // assigning through a mutable view
  writable.w() = 2.0;
  hamilton::Quaternion<float> pf = qf * qd.cast<float>();  // explicit cast to one scalar type
  sink += static_cast<double>(pf.w());
  const hamilton::Quaternion<double> scalar(2.0, 0.0, 0.0, 0.0);  // a real quaternion, spelled out
  sink += takes_quaternion(scalar);
  sink += qd.normalized().w();  // a result that is used
  const hamilton::Quaternion<double> from_doubles(1.0, 0.0, 0.0, 0.0);  // 1.0 literals: double
  sink += from_doubles.w();
  const Eigen::Vector3f vf(1.0F, 0.0F, 0.0F);
  sink += static_cast<double>(hamilton::rotate(qf.normalized(), vf).x());  // one scalar type
  sink += static_cast<double>(hamilton::integrate_exponential(qf, vf, 0.01F).w());
  sink += static_cast<double>(hamilton::from_axis_angle(vf, 0.5F).w());
  hamilton::AttitudeLoop<float> loop;
  loop.update_rate(vf, 0.01F);
  sink += static_cast<double>(loop.attitude().w());
  double xyzw[4] = {0.0, 0.0, 0.0, 1.0};
  hamilton::QuaternionMapXyzw<double> xyzw_view(xyzw);  // explicit, named x y z w view
  xyzw_view = qd;                                       // by name
  hamilton::Quaternion<double> copied(xyzw_view);       // by name
  sink += copied.w() + xyzw_view.w();
  double pose_buffer[7] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // a transform view, q (w x y z) then t
  hamilton::RigidTransformMap<double> writable_pose(pose_buffer);
  writable_pose = hamilton::RigidTransform<double>();  // assigning through a mutable transform view
  const hamilton::RigidTransformMap<const double> read_only_pose(pose_buffer);
  sink += read_only_pose.translation().x();
  double bw[2] = {1.0, 1.0}, bx[2] = {}, by[2] = {}, bz[2] = {}, bp[2] = {}, bq[2] = {}, br[2] = {};
  hamilton::AttitudeRateBatchView<double> rates_view(bw, bx, by, bz, 2);  // rates only
  rates_view.update_rates(bx, by, bz, 0.01);
  hamilton::AttitudeBatchView<double> full_view(bw, bx, by, bz, bp, bq, br, 2);  // with previous increments
  full_view.update_increments(bx, by, bz);
  sink += bw[1];
  hamilton::AttitudeFilter<double> filter(qd, hamilton::AttitudeFilter<double>::diagonal_covariance(0.1, 0.01),
                                          hamilton::GyroNoise<double>{1e-3, 1e-5});
  filter.propagate(Eigen::Vector3f(0.1F, 0.0F, 0.0F).cast<double>(), 0.01);  // the fix the message names
  sink += filter.update_direction(Eigen::Vector3f(0.0F, 0.0F, 1.0F).cast<double>(), Eigen::Vector3d::UnitZ(), 0.01).nis;
  // Eigen / Sophus habits and the functions their messages name (issue 17, point 18).
  const Eigen::Vector3d vd(1.0, 2.0, 3.0);
  sink += hamilton::rotate(qd.normalized(), vd).x() + (qd * hamilton::Quaternion<double>::pure(vd)).w();
  const hamilton::RigidTransform<double> pose(qd.normalized(), vd);
  sink += hamilton::transform(pose, vd).x();
  const Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  sink += hamilton::from_eigen(iso).translation().x();
#elif HAMILTON_COMPILE_FAIL_CASE == 1
  read_only = qd;  // assigning through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 2
  read_only.w() = 2.0;  // writing one coefficient through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 3
  read_only *= qd;  // in-place product through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 4
  const auto p = qf * qd;  // Quaternion<float> * Quaternion<double>
  sink += static_cast<double>(p.w());
#elif HAMILTON_COMPILE_FAIL_CASE == 5
  const hamilton::Quaternion<double> q = 2.0;  // implicit double -> Quaternion
  sink += q.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 6
  sink += takes_quaternion(2.0);  // implicit double -> Quaternion in a call
#elif HAMILTON_COMPILE_FAIL_CASE == 7
  qd.normalized();  // result discarded: [[nodiscard]] (built with -Werror=unused-result)
#elif HAMILTON_COMPILE_FAIL_CASE == 8
  const hamilton::Quaternion q(1, 0, 0, 0);  // CTAD deduces Quaternion<int>
  sink += q.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 9
  const Eigen::Vector3d v(1.0, 0.0, 0.0);
  sink += static_cast<double>(hamilton::rotate(qf, v).x());  // Quaternion<float>, Vector3d
#elif HAMILTON_COMPILE_FAIL_CASE == 10
  const Eigen::Vector3d w(0.0, 0.0, 1.0);
  sink += static_cast<double>(hamilton::integrate_exponential(qf, w, 0.01F).w());  // float q, double rate
#elif HAMILTON_COMPILE_FAIL_CASE == 11
  const Eigen::Vector3f axis(0.0F, 0.0F, 1.0F);
  const double angle = 0.5;
  sink += static_cast<double>(hamilton::from_axis_angle(axis, angle).w());  // float axis, double angle
#elif HAMILTON_COMPILE_FAIL_CASE == 12
  hamilton::AttitudeLoop<float> loop;
  loop.update_rate(Eigen::Vector3d(0.0, 0.0, 1.0), 0.01F);  // float loop, double rate
  sink += static_cast<double>(loop.attitude().w());
#elif HAMILTON_COMPILE_FAIL_CASE == 13
  double xyzw[4] = {0.0, 0.0, 0.0, 1.0};
  hamilton::QuaternionMapXyzw<double> xyzw_view = xyzw;  // implicit view of raw memory: order unnamed
  sink += xyzw_view.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 14
  double xyzw[4] = {0.0, 0.0, 0.0, 1.0};
  hamilton::QuaternionMapXyzw<double> xyzw_view(xyzw);
  hamilton::QuaternionMap<double> wxyz_view(xyzw_view);  // re-viewing x y z w memory as w x y z
  sink += wxyz_view.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 15
  double xyzw[4] = {0.0, 0.0, 0.0, 1.0};
  hamilton::QuaternionMapXyzw<double> xyzw_view(xyzw);
  xyzw_view = buffer;  // assigning raw (unnamed-order) memory to the view
  sink += xyzw_view.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 30
  double pose_buffer[7] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  hamilton::RigidTransformMap<const double> read_only_pose(pose_buffer);
  read_only_pose = hamilton::RigidTransform<double>();  // assigning through RigidTransformMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 31
  double bw[2] = {1.0, 1.0}, bx[2] = {}, by[2] = {}, bz[2] = {};
  hamilton::AttitudeRateBatchView<double> rates_view(bw, bx, by, bz, 2);
  rates_view.update_increments(bx, by, bz);  // no previous-increment arrays: coning needs them
  sink += bw[1];
#elif HAMILTON_COMPILE_FAIL_CASE == 50
  hamilton::AttitudeFilter<double> filter(qd, hamilton::AttitudeFilter<double>::diagonal_covariance(0.1, 0.01),
                                          hamilton::GyroNoise<double>{1e-3, 1e-5});
  filter.propagate(Eigen::Vector3f(0.1F, 0.0F, 0.0F), 0.01);  // a float rate into a double filter
#elif HAMILTON_COMPILE_FAIL_CASE == 51
  hamilton::AttitudeFilter<double> filter(qd, hamilton::AttitudeFilter<double>::diagonal_covariance(0.1, 0.01),
                                          hamilton::GyroNoise<double>{1e-3, 1e-5});
  sink += filter.update_direction(Eigen::Vector3f(0.0F, 0.0F, 1.0F), Eigen::Vector3d::UnitZ(), 0.01).nis;
#elif HAMILTON_COMPILE_FAIL_CASE == 52
  const Eigen::Vector3d v = qd.normalized() * Eigen::Vector3d(1.0, 2.0, 3.0);  // Eigen's q * v
  sink += v.x();
#elif HAMILTON_COMPILE_FAIL_CASE == 53
  const hamilton::RigidTransform<double> pose(qd.normalized(), Eigen::Vector3d(1.0, 2.0, 3.0));
  const Eigen::Vector3d p = pose * Eigen::Vector3d(1.0, 0.0, 0.0);  // Sophus' T * p
  sink += p.x();
#elif HAMILTON_COMPILE_FAIL_CASE == 54
  const hamilton::RigidTransform<double> pose(Eigen::Isometry3d::Identity());  // a conversion in Eigen's habit
  sink += pose.translation().x();
#else
#error "unknown HAMILTON_COMPILE_FAIL_CASE"
#endif
  return sink > 0.0 ? 0 : 1;
}
