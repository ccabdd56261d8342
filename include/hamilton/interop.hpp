#pragma once
// Explicit, named conversions to the orders other code uses. hamilton is w x y z everywhere;
// Eigen::Quaternion *stores* x y z w (its constructor is w x y z); ROS messages, SciPy and
// tf2 buffers are x y z w. Each conversion reads and writes by name, never by position, so
// the order mismatch cannot leak through.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/quaternion.hpp"

namespace hamilton {

/// The same quaternion as an Eigen::Quaternion (coefficients by name; no normalisation).
template <class A>
Eigen::Quaternion<typename A::Scalar> to_eigen(const QuaternionBase<A>& q) noexcept {
  return Eigen::Quaternion<typename A::Scalar>(q.w(), q.x(), q.y(), q.z());
}

/// The same quaternion from an Eigen::Quaternion (or Map<Eigen::Quaternion>).
template <class EigenDerived>
Quaternion<typename EigenDerived::Scalar> from_eigen(const Eigen::QuaternionBase<EigenDerived>& q) noexcept {
  return Quaternion<typename EigenDerived::Scalar>(q);
}

/// From coefficients given in x y z w order (geometry_msgs/Quaternion, SciPy, tf2).
template <class T>
constexpr Quaternion<T> from_xyzw(const T& x, const T& y, const T& z, const T& w) noexcept {
  return Quaternion<T>(w, x, y, z);
}

/// From a 4-vector (any Eigen expression, e.g. a buffer Map) in x y z w order.
template <class VectorDerived>
Quaternion<typename VectorDerived::Scalar> from_xyzw(const Eigen::MatrixBase<VectorDerived>& xyzw) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 4, "hamilton: from_xyzw takes 4 coefficients");
  const auto& c = xyzw.derived();
  return Quaternion<typename VectorDerived::Scalar>(c.coeff(3), c.coeff(0), c.coeff(1), c.coeff(2));
}

/// The coefficients in x y z w order, for ROS-order buffers and messages.
template <class A>
Eigen::Matrix<typename A::Scalar, 4, 1> to_xyzw(const QuaternionBase<A>& q) noexcept {
  return Eigen::Matrix<typename A::Scalar, 4, 1>(q.x(), q.y(), q.z(), q.w());
}

}  // namespace hamilton
