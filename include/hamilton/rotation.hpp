#pragma once
// Rotations as unit quaternions (lecture section 2.7.4).
//
// Convention: active rotation by the sandwich v' = q v q*. A quaternion q_ab takes
// coordinates in frame b to frame a: v_a = rotate(q_ab, v_b); composition q_ac = q_ab ⊗ q_bc.

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"

namespace hamilton {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// v' = q v q* for a unit q, by the fast form (DESIGN.md)
///   q v q* = v + 2w (r⃗ × v) + 2 r⃗ × (r⃗ × v),   q = (w, r⃗),
/// 15 multiplications and 15 additions. Exact only for |q| = 1: for a non-unit q the result
/// is not q v q*/|q|² (use rotate_sandwich for the literal product, or normalise first).
template <class A, class VectorDerived>
Vector3<typename A::Scalar> rotate(const QuaternionBase<A>& q, const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  using T = typename A::Scalar;
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: rotate takes a 3-vector");
  const Vector3<T> r = q.vec();
  const Vector3<T> vv = v;
  const Vector3<T> t = T(2) * r.cross(vv);
  return vv + q.w() * t + r.cross(t);
}

/// The lecture's literal sandwich q x q* with x = 0 + v⃗ (two Hamilton products), for
/// verification and teaching. For a non-unit q this is |q|² times the rotation.
template <class A, class VectorDerived>
Vector3<typename A::Scalar> rotate_sandwich(const QuaternionBase<A>& q,
                                            const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  using T = typename A::Scalar;
  return (q * Quaternion<T>::pure(v) * q.conjugate()).vec();
}

}  // namespace hamilton
