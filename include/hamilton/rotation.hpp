#pragma once
// Rotations as unit quaternions (lecture section 2.7.4 "Representing 3D Rotations").
//
// Conventions (docs/conventions.md):
//   * Active rotation by the sandwich v' = q v q*, with the vector "quaternionized" as the pure
//     quaternion 0 + v⃗ (lecture: "real vectors are just quaternions 0 + xi + yj + zk").
//   * A quaternion q_ab takes coordinates in frame b to frame a: v_a = rotate(q_ab, v_b).
//     Composition is multiplication, q_ac = q_ab ⊗ q_bc (lecture: "composition of operations
//     equals multiplication"), so rotate(p q, v) = rotate(p, rotate(q, v)). There is no
//     compose(): write p * q.
//   * Rotation matrices act on column vectors: to_rotation_matrix(q) v = q v q*.
//   * Double cover: q and −q are the same rotation. Functions that produce a quaternion from
//     another representation of a rotation (matrix, two vectors, axis–angle with |θ| ≤ π)
//     return the canonical sign: w ≥ 0, and when w = 0 the first non-zero of x, y, z positive.
//
// Unit quaternions. The rotation functions take a unit q and do not normalise it (that would
// cost a sqrt and a division on every call): rotate, rotate_inverse, rotate_points and
// to_rotation_matrix all evaluate the same matrix I + 2w[r]× + 2[r]×² (q = (w, r⃗)), which is
// the rotation only when |q| = 1. For q = s·u with u a unit quaternion it is I + s²(R(u) − I):
// not orthogonal, an error of up to 2|s² − 1| |v| in a rotated vector. checked_rotate tells
// whether q is unit; rotate_sandwich gives the literal q v q* (= |q|² R(u) v) for any q.
// Functions that read a rotation *out of* a quaternion (to_axis_angle, angular_distance,
// same_rotation) use only ratios of its components and are exact for any finite non-zero scale
// (where a square over/underflows they rescale by a power of two first: a well-predicted branch).
//
// Bad input: no function here throws, and none allocates except rotate_points with a dynamic
// number of points (it returns a new matrix; rotate_points_into writes into caller memory).
// NaN propagates to the output; a zero axis or vector gives NaN where the result would be
// meaningless; what a zero quaternion, a non-unit one and Inf give is stated at each function
// and collected in README "Bad input". The checked_ variants return std::optional or a status
// for callers that must know.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/detail/constants.hpp"
#include "hamilton/detail/unit_check.hpp"
#include "hamilton/quaternion.hpp"

namespace hamilton {

/// A 3-vector of T (column), the type of rotated vectors and rotation vectors.
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
/// A 3×3 matrix of T, the type of rotation matrices (R v = q v q*, column vectors).
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

namespace detail {
template <class T>
[[nodiscard]] inline T quiet_nan() noexcept {
  return std::numeric_limits<T>::quiet_NaN();
}

template <class T>
[[nodiscard]] inline Quaternion<T> nan_quaternion() noexcept {
  return Quaternion<T>(quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>(), quiet_nan<T>());
}

/// x² + y² + z² on scalars (not through vec(): reading a just-computed temporary back as an
/// Eigen vector makes the compiler store and reload it, a store-forwarding stall).
template <class A>
[[nodiscard]] constexpr typename A::Scalar vec_squared_norm(const QuaternionBase<A>& q) noexcept {
  return q.x() * q.x() + q.y() * q.y() + q.z() * q.z();
}

/// 2 atan2(|vec(p* q)|, |w(p* q)|) with p and q, then the vector part of p* q, scaled by
/// powers of two: the rare path of angular_distance.
template <class A, class B>
[[nodiscard]] typename A::Scalar angular_distance_rescaled(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  using T = typename A::Scalar;
  if (!is_finite(p) || !is_finite(q)) return quiet_nan<T>();
  const T mp = max_magnitude(p.w(), p.x(), p.y(), p.z());
  const T mq = max_magnitude(q.w(), q.x(), q.y(), q.z());
  if (mp == T(0) || mq == T(0)) return T(0);
  const Rescale<T> sp = rescale_by(mp), sq = rescale_by(mq);
  const Quaternion<T> ps(sp(p.w()), sp(p.x()), sp(p.y()), sp(p.z()));
  const Quaternion<T> qs(sq(q.w()), sq(q.x()), sq(q.y()), sq(q.z()));
  const Quaternion<T> d = ps.conjugate() * qs;  // |d| in [1, 4)
  const T mv = max_magnitude(T(0), d.x(), d.y(), d.z());
  if (mv == T(0)) return T(0);
  const Rescale<T> sv = rescale_by(mv);
  const T vx = sv(d.x()), vy = sv(d.y()), vz = sv(d.z());
  return T(2) * atan2(sqrt(vx * vx + vy * vy + vz * vz), sv(abs(d.w())));
}

/// Scales a finite non-zero v in place by the power of two that brings its largest component
/// to [1, 2) and returns its new squared norm; a zero or non-finite v is left as it is and its
/// squared norm returned. The rare path of the functions that normalise a vector argument.
template <class T>
T rescale_vector(Vector3<T>& v) noexcept {
  const T m = max_magnitude(T(0), v.x(), v.y(), v.z());
  if (m > T(0) && m <= largest_finite<T>()) {
    const Rescale<T> r = rescale_by(m);
    v = Vector3<T>(r(v.x()), r(v.y()), r(v.z()));
  }
  return v.squaredNorm();
}

/// Scales a finite 3×3 m in place by the power of two that brings its largest entry to
/// [1, 2); false (m unchanged) when m is all zero.
template <class T>
bool rescale_matrix(Matrix3<T>& m) noexcept {
  T mx(0);
  for (Eigen::Index j = 0; j < 3; ++j)
    for (Eigen::Index i = 0; i < 3; ++i)
      if (magnitude(m(i, j)) > mx) mx = magnitude(m(i, j));
  if (!(mx > T(0))) return false;
  const Rescale<T> r = rescale_by(mx);
  for (Eigen::Index j = 0; j < 3; ++j)
    for (Eigen::Index i = 0; i < 3; ++i) m(i, j) = r(m(i, j));
  return true;
}

/// The sign of det m for a finite 3×3 m whose determinant over- or underflows in T: each row,
/// then each column, is scaled by the power of two that brings its largest entry to [1, 2)
/// (exact; det changes by a positive factor), which brings a matrix that mixes huge, normal and
/// subnormal entries back to where det is representable. 0 when a row or column is zero.
template <class T>
T determinant_sign(Matrix3<T> m) noexcept {
  for (int pass = 0; pass < 2; ++pass) {
    for (Eigen::Index i = 0; i < 3; ++i) {
      T mx(0);
      for (Eigen::Index j = 0; j < 3; ++j) {
        const T e = pass == 0 ? m(i, j) : m(j, i);
        if (magnitude(e) > mx) mx = magnitude(e);
      }
      if (!(mx > T(0))) return T(0);
      const Rescale<T> r = rescale_by(mx);
      for (Eigen::Index j = 0; j < 3; ++j) {
        T& e = pass == 0 ? m(i, j) : m(j, i);
        e = r(e);
      }
    }
  }
  const T det = m.determinant();
  return det > T(0) ? T(1) : (det < T(0) ? T(-1) : T(0));
}

template <class Derived>
[[nodiscard]] inline bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  using std::isfinite;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!isfinite(m.coeff(i, j))) return false;
  return true;
}
}  // namespace detail

// =========================================================================================
// Double cover (lecture 2.7.4: "Are quaternions unique for a given rotation?" No: q and −q)
// =========================================================================================

/// The representative of q's rotation with w ≥ 0; when w = 0, the first non-zero of x, y, z
/// is made positive (docs/conventions.md). Returns q or −q, nothing else: no normalisation.
/// Zero q: zero. A NaN component compares false, so the sign is decided by the components
/// before it in the order w, x, y, z as above (a NaN w: q as it is; q = (−1, NaN, 0, 0): −q);
/// the result is q or −q and still NaN. No branch is spent on telling NaN apart.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return q or −q, whichever has the canonical sign.
template <class A>
[[nodiscard]] constexpr typename A::PlainObject canonical(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  const bool flip =
      q.w() < T(0) ||
      (q.w() == T(0) && (q.x() < T(0) || (q.x() == T(0) && (q.y() < T(0) || (q.y() == T(0) && q.z() < T(0))))));
  return flip ? -q : typename A::PlainObject(q);
}

/// The angle of the rotation that takes p to q, i.e. of p* q, on the shortest path (of q and
/// −q the nearer one), in [0, π]:
///   angular_distance(p, q) = 2 atan2(|vec(p* q)|, |w(p* q)|).
/// atan2 of the vector part is accurate at small angles (acos(|p · q|) loses half the digits
/// there: acos(1 − δ) ≈ √(2δ)) and near π. Depends only on the directions of p and q, so any
/// non-zero finite scale is fine: when |vec(p* q)|² is not a normal number (p* q is exactly a
/// real number, or |p||q| over/underflows) p and q are rescaled by powers of two first (one
/// well-predicted branch). Zero p or q: 0 (meaningless; same_rotation rejects it). NaN or Inf
/// component: NaN.
/// @param p the first rotation
/// @param q the second rotation
/// @return the rotation angle between p and q in [0, π] (rad).
template <class A, class B>
[[nodiscard]] inline typename A::Scalar angular_distance(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  using T = typename A::Scalar;
  const Quaternion<T> d = p.conjugate() * q;
  const T v2 = detail::vec_squared_norm(d);
  const T aw = abs(d.w());
  if (detail::in_normal_range(v2) && aw <= detail::largest_finite<T>()) return T(2) * atan2(sqrt(v2), aw);
  return detail::angular_distance_rescaled(p, q);
}

/// True when p and q are the same rotation up to tol radians of angular_distance; q and −q
/// are the same rotation. Scale-free for any finite non-zero p and q (angular_distance
/// rescales where |p||q| over/underflows). False for a zero quaternion and for NaN/Inf.
/// @param p the first rotation
/// @param q the second rotation
/// @param tol the angle tolerance (rad)
/// @return true when angular_distance(p, q) ≤ tol.
template <class A, class B>
[[nodiscard]] inline bool same_rotation(
    const QuaternionBase<A>& p, const QuaternionBase<B>& q,
    const typename A::Scalar& tol = Eigen::NumTraits<typename A::Scalar>::dummy_precision()) noexcept {
  using T = typename A::Scalar;
  if (!is_finite(p) || !is_finite(q)) return false;
  if (detail::max_magnitude(p.w(), p.x(), p.y(), p.z()) == T(0) ||
      detail::max_magnitude(q.w(), q.x(), q.y(), q.z()) == T(0))
    return false;
  return angular_distance(p, q) <= tol;
}

// =========================================================================================
// Axis–angle (lecture 2.7.4: q = cos θ/2 + ŵ sin θ/2; θ = 2 atan2(|q⃗|, q), ŵ = q⃗/|q⃗|)
// =========================================================================================

/// A rotation by `angle` radians about the unit vector `axis` (right-hand rule).
template <class T>
struct AxisAngle {
  Vector3<T> axis;  ///< the unit rotation axis (from to_axis_angle; from_axis_angle accepts any non-zero length)
  T angle;          ///< the rotation angle in radians, right-hand rule about axis (to_axis_angle: in [0, π])
};

/// q = cos(θ/2) + â sin(θ/2), â = axis/|axis|: the rotation by θ = angle about axis.
/// The axis is normalised here (one sqrt and one division; like tf2's setRotation, unlike
/// Eigen::AngleAxis which requires a unit axis), so any non-zero finite length is fine: an
/// axis whose squared norm is not a normal number (|axis| above √max ≈ 1.3e154 or below
/// √min ≈ 1.5e-154 in double) is first scaled by a power of two (a well-predicted branch).
/// Sign: not canonicalised, so q is a smooth function of θ; for |θ| ≤ π (T's rounded π
/// included), w = cos(θ/2) ≥ 0 (in float the rounded π exceeds π and cos(π/2) would round to
/// −4.4e-8: w is +0 there); canonical except at θ = ±π exactly; θ + 2π gives −q, the same
/// rotation.
/// Zero axis: the vector part is NaN (0/0). NaN/Inf axis or angle: NaN components.
/// checked_from_axis_angle reports both.
/// The angle's type must be the axis's scalar (or an integer, or any type convertible to a
/// non-built-in scalar such as ceres::Jet): a float axis with a double angle does not compile.
/// @param axis the rotation axis, any non-zero length (normalised here)
/// @param angle the rotation angle in radians (right-hand rule)
/// @return cos(θ/2) + â sin(θ/2).
template <class VectorDerived, class Angle>
[[nodiscard]] inline Quaternion<typename VectorDerived::Scalar> from_axis_angle(
    const Eigen::MatrixBase<VectorDerived>& axis, const Angle& angle) noexcept {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using T = typename VectorDerived::Scalar;
  static_assert(!detail::mixes_floating_types_v<Angle, T>, "hamilton: mixed scalar types; use cast<T>()");
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: from_axis_angle takes a 3-vector axis");
  Vector3<T> a = axis;
  const T half = T(angle) / T(2);
  T c = cos(half);
  if (c < T(0) && abs(T(angle)) <= detail::pi<T>()) c = T(0);  // |θ| ≤ π: w ≥ 0 (float's π > π)
  T n2 = a.squaredNorm();
  if (!detail::in_normal_range(n2)) n2 = detail::rescale_vector(a);  // rare: |axis|² over/underflows
  const T s = sin(half) / sqrt(n2);
  return Quaternion<T>(c, s * a.x(), s * a.y(), s * a.z());
}

/// from_axis_angle(aa.axis, aa.angle): the inverse of to_axis_angle.
/// @param aa the axis–angle pair
/// @return from_axis_angle(aa.axis, aa.angle).
template <class T>
[[nodiscard]] inline Quaternion<T> from_axis_angle(const AxisAngle<T>& aa) noexcept {
  return from_axis_angle(aa.axis, aa.angle);
}

/// From Eigen's axis–angle (its axis should be unit; here it is normalised anyway).
/// @param aa Eigen's axis–angle
/// @return from_axis_angle(aa.axis(), aa.angle()).
template <class T>
[[nodiscard]] inline Quaternion<T> from_axis_angle(const Eigen::AngleAxis<T>& aa) noexcept {
  return from_axis_angle(aa.axis(), aa.angle());
}

/// from_axis_angle(axis, angle), or std::nullopt when the axis is zero, underflows or
/// overflows in its squared norm, or anything is non-finite.
/// @param axis the rotation axis, any non-zero length (normalised here)
/// @param angle_in the rotation angle in radians (right-hand rule)
/// @return the quaternion, or std::nullopt.
template <class VectorDerived, class Angle>
[[nodiscard]] inline std::optional<Quaternion<typename VectorDerived::Scalar>> checked_from_axis_angle(
    const Eigen::MatrixBase<VectorDerived>& axis, const Angle& angle_in) noexcept {
  using std::isfinite;
  using T = typename VectorDerived::Scalar;
  static_assert(!detail::mixes_floating_types_v<Angle, T>, "hamilton: mixed scalar types; use cast<T>()");
  const T angle(angle_in);
  const Vector3<T> a = axis;
  const T n2 = a.squaredNorm();
  if (!isfinite(angle) || !isfinite(n2) || !(n2 >= std::numeric_limits<T>::min())) return std::nullopt;
  return from_axis_angle(a, angle);
}

/// The axis and angle of q's rotation, θ ∈ [0, π]: after the canonical sign (w ≥ 0, so the
/// shorter of the two ways round),
///   θ = 2 atan2(|q⃗|, w),   â = q⃗ / |q⃗|.
/// Accurate to a few ε over the whole range: atan2 has no cancellation near θ = 0 (where
/// acos(w) would lose half the digits) nor near π, and â is a plain quotient, so θ < 1e-8 is as
/// accurate as θ = 1; when |q⃗|² would underflow (|q⃗| < 1e-154 in double, 1e-19 in float) or
/// overflow (|q⃗| > 1.3e154, 1.8e19) q⃗ is rescaled first, so this holds down to the smallest
/// representable angles and for every finite scale. At θ = π, â is the canonical one (first
/// non-zero component positive).
/// Identity (q⃗ = 0): axis +x, angle 0. Non-unit q: only ratios are used, so the result is that
/// of q/|q|, for any finite non-zero scale. Zero q: +x and 0, i.e. identity
/// (checked_to_axis_angle reports it). NaN: NaN axis and angle. Inf in q⃗: NaN axis and angle;
/// Inf w with finite q⃗: angle 0 (checked_to_axis_angle reports both).
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return the unit axis and the angle θ ∈ [0, π].
template <class A>
[[nodiscard]] inline AxisAngle<typename A::Scalar> to_axis_angle(const QuaternionBase<A>& q) noexcept {
  using std::abs;
  using std::atan2;
  using std::isnan;
  using std::sqrt;
  using T = typename A::Scalar;
  const Quaternion<T> c = canonical(q);
  if (isnan(c.w())) return {Vector3<T>::Constant(c.w()), c.w()};  // a NaN w: no axis either (all-NaN)
  const T n2 = detail::vec_squared_norm(c);
  if (!(n2 < detail::smallest_normal<T>()) && !(n2 > detail::largest_finite<T>())) {  // usual; NaN too
    const T n = sqrt(n2);
    return {Vector3<T>(c.x() / n, c.y() / n, c.z() / n), T(2) * atan2(n, c.w())};
  }
  // |q⃗|² is subnormal, zero or overflows: rescale by the largest component (an Inf component
  // gives NaN here: Inf/Inf).
  T m = abs(c.x());
  if (abs(c.y()) > m) m = abs(c.y());
  if (abs(c.z()) > m) m = abs(c.z());
  if (m == T(0)) return {Vector3<T>::UnitX(), T(0)};
  const Vector3<T> s = c.vec() / m;
  const T ns = s.norm();  // in [1, √3]
  return {s / ns, T(2) * atan2(m * ns, c.w())};
}

/// to_axis_angle(q), or std::nullopt when q is zero, non-finite, or |q|² over/underflows.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return to_axis_angle(q), or std::nullopt.
template <class A>
[[nodiscard]] inline std::optional<AxisAngle<typename A::Scalar>> checked_to_axis_angle(const QuaternionBase<A>& q) noexcept {
  if (!detail::has_invertible_norm(q)) return std::nullopt;
  return to_axis_angle(q);
}

/// The same axis and angle as an Eigen::AngleAxis.
/// @param aa the axis–angle pair
/// @return the same axis and angle as an Eigen::AngleAxis.
template <class T>
[[nodiscard]] inline Eigen::AngleAxis<T> to_eigen(const AxisAngle<T>& aa) noexcept {
  return Eigen::AngleAxis<T>(aa.angle, aa.axis);
}

/// The same axis and angle from an Eigen::AngleAxis (as is: no normalisation, no wrapping).
/// @param aa Eigen's axis–angle
/// @return the same axis and angle as an AxisAngle.
template <class T>
[[nodiscard]] inline AxisAngle<T> from_eigen(const Eigen::AngleAxis<T>& aa) noexcept {
  return {aa.axis(), aa.angle()};
}

namespace detail {
/// The fast sandwich on components: t = 2 r⃗ × v, v' = v + w t + r⃗ × t. Written on scalars so that
/// nothing goes through a stack temporary; the operation order is Eigen's _transformVector, so
/// the results are bitwise those of Eigen's q * v.
template <class T>
[[nodiscard]] inline Vector3<T> fast_rotate(const T& w, const T& rx, const T& ry, const T& rz, const T& vx, const T& vy,
                              const T& vz) noexcept {
  const T tx = T(2) * (ry * vz - rz * vy);
  const T ty = T(2) * (rz * vx - rx * vz);
  const T tz = T(2) * (rx * vy - ry * vx);
  return Vector3<T>(vx + w * tx + (ry * tz - rz * ty), vy + w * ty + (rz * tx - rx * tz),
                    vz + w * tz + (rx * ty - ry * tx));
}
}  // namespace detail

// =========================================================================================
// Rotating vectors (lecture 2.7.4 "Rotating a Vector (Point)": x' = q x q*)
// =========================================================================================

/// v' = q v q* for a unit q, by the fast form (docs/conventions.md, "Rotations")
///   q v q* = v + 2w (r⃗ × v) + 2 r⃗ × (r⃗ × v),   q = (w, r⃗),
/// 15 multiplications and 15 additions (the formula of Eigen's q * v). Exact only for |q| = 1:
/// for a non-unit q the result is (I + s²(R(u) − I)) v, not q v q*/|q|² (see the file
/// comment; use checked_rotate, rotate_sandwich, or normalise first). NaN/Inf propagate.
/// @param q the unit rotation quaternion
/// @param v the vector to rotate (same scalar type)
/// @return q v q*.
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> rotate(const QuaternionBase<A>& q,
                                          const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: rotate takes a 3-vector");
  detail::check_unit(q, "rotate");
  const auto& vv = v.eval();  // a reference for a plain vector, one evaluation for an expression
  return detail::fast_rotate(q.w(), q.x(), q.y(), q.z(), vv.coeff(0), vv.coeff(1), vv.coeff(2));
}

/// The lecture's literal sandwich q x q* with x = 0 + v⃗ (two Hamilton products), for
/// verification and teaching. For a non-unit q this is |q|² times the rotation.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @param v the vector to rotate (same scalar type)
/// @return the vector part of q (0 + v) q*.
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> rotate_sandwich(const QuaternionBase<A>& q,
                                                   const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  using T = typename A::Scalar;
  static_assert(std::is_same_v<T, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  return (q * Quaternion<T>::pure(v) * q.conjugate()).vec();
}

/// The inverse rotation v' = q* v q (= rotate(q.conjugate(), v)) for a unit q: takes v_a back
/// to v_b for q = q_ab. Fast form with r⃗ → −r⃗: v − 2w (r⃗ × v) + 2 r⃗ × (r⃗ × v).
/// Same non-unit and NaN behaviour as rotate.
/// @param q the unit rotation quaternion
/// @param v the vector to rotate back (same scalar type)
/// @return q* v q.
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> rotate_inverse(const QuaternionBase<A>& q,
                                                  const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: rotate_inverse takes a 3-vector");
  detail::check_unit(q, "rotate_inverse");
  const auto& vv = v.eval();
  return detail::fast_rotate(q.w(), -q.x(), -q.y(), -q.z(), vv.coeff(0), vv.coeff(1), vv.coeff(2));
}

/// rotate(q, v), or std::nullopt when q is not a unit quaternion within tol (|q|² − 1| ≤ tol,
/// as is_unit) or q or v has a NaN/Inf component.
/// @param q the rotation quaternion, checked to be unit
/// @param v the vector to rotate
/// @param tol the tolerance on | |q|² − 1 |
/// @return rotate(q, v), or std::nullopt.
template <class A, class VectorDerived>
[[nodiscard]] inline std::optional<Vector3<typename A::Scalar>> checked_rotate(
    const QuaternionBase<A>& q, const Eigen::MatrixBase<VectorDerived>& v,
    const typename A::Scalar& tol = Eigen::NumTraits<typename A::Scalar>::dummy_precision()) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  if (!is_finite(q) || !is_unit(q, tol) || !detail::all_finite(v)) return std::nullopt;
  // The caller's tol decides here, not the debug unit check (which is tighter than some tols).
  const auto& vv = v.eval();
  return detail::fast_rotate(q.w(), q.x(), q.y(), q.z(), vv.coeff(0), vv.coeff(1), vv.coeff(2));
}

// =========================================================================================
// Rotation matrices (lecture 2.7.4 "Quaternion to Rot() Matrix", "Rot() Matrix to Quaternion")
// =========================================================================================

/// The rotation matrix of a unit q = (w, x, y, z), R v = q v q* (column vectors):
/// \f[ R(q) = \begin{pmatrix} 1 - 2(y^2 + z^2) & 2(xy - wz) & 2(xz + wy) \\ 2(xy + wz) & 1 - 2(x^2 + z^2) & 2(yz - wx) \\ 2(xz - wy) & 2(yz + wx) & 1 - 2(x^2 + y^2) \end{pmatrix} \f]
/// (the same entries as Eigen's toRotationMatrix). This is I + 2w[r]× + 2[r]×², the matrix of
/// rotate()'s fast form, so R v = rotate(q, v) for every q. Non-unit q = s·u: I + s²(R(u) − I),
/// which is not orthogonal (normalise first). Zero q: the identity. NaN/Inf propagate.
/// q and −q give the same matrix (the entries are quadratic in q).
/// @param q the unit rotation quaternion
/// @return R(q), with R v = q v q*.
template <class A>
[[nodiscard]] inline Matrix3<typename A::Scalar> to_rotation_matrix(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  detail::check_unit(q, "to_rotation_matrix");
  const T tx = T(2) * q.x(), ty = T(2) * q.y(), tz = T(2) * q.z();
  const T twx = tx * q.w(), twy = ty * q.w(), twz = tz * q.w();
  const T txx = tx * q.x(), txy = ty * q.x(), txz = tz * q.x();
  const T tyy = ty * q.y(), tyz = tz * q.y(), tzz = tz * q.z();
  Matrix3<T> r;
  r.coeffRef(0, 0) = T(1) - (tyy + tzz);
  r.coeffRef(0, 1) = txy - twz;
  r.coeffRef(0, 2) = txz + twy;
  r.coeffRef(1, 0) = txy + twz;
  r.coeffRef(1, 1) = T(1) - (txx + tzz);
  r.coeffRef(1, 2) = tyz - twx;
  r.coeffRef(2, 0) = txz - twy;
  r.coeffRef(2, 1) = tyz + twx;
  r.coeffRef(2, 2) = T(1) - (txx + tyy);
  return r;
}

/// The unit quaternion of a rotation matrix R (R v = q v q*), canonical sign (w ≥ 0, ties:
/// first non-zero of x, y, z positive).
///
/// Method: the lecture's diagonal relations
///   r11 + r22 + r33 = 4w² − 1,   r11 − r22 − r33 = 4x² − 1,
///  −r11 + r22 − r33 = 4y² − 1,  −r11 − r22 + r33 = 4z² − 1,
/// give one component from a square root; the other three follow from the off-diagonal sums
/// and differences (r32 − r23 = 4wx, r13 − r31 = 4wy, r21 − r12 = 4wz, r12 + r21 = 4xy,
/// r13 + r31 = 4xz, r23 + r32 = 4yz) divided by 4 times it. Taking the largest of the four
/// (Shepperd 1978) makes that component ≥ 1/2 — never a square root near 0 and never a
/// division by a small number — so every component is accurate to a few ε absolute everywhere,
/// including within 1e-9 of a half turn (where w → 0 and the trace method alone fails).
///
/// R must be a rotation: for a matrix off orthonormality by δ the result is off unit norm and
/// off the nearest rotation by O(δ) (use nearest_rotation_quaternion); a reflection gives a
/// meaningless quaternion; NaN/Inf entries give non-finite components (not necessarily all).
/// checked_from_rotation_matrix reports all three.
/// @param R the 3×3 rotation matrix (R v = q v q*)
/// @return the unit quaternion of R, w ≥ 0.
template <class MatrixDerived>
[[nodiscard]] inline Quaternion<typename MatrixDerived::Scalar> from_rotation_matrix(
    const Eigen::MatrixBase<MatrixDerived>& R) noexcept {
  using std::copysign;
  using std::sqrt;
  using T = typename MatrixDerived::Scalar;
  static_assert(MatrixDerived::RowsAtCompileTime == 3 && MatrixDerived::ColsAtCompileTime == 3,
                "hamilton: from_rotation_matrix takes a 3x3 matrix");
  const auto& m = R.derived();
  const T r11 = m.coeff(0, 0), r12 = m.coeff(0, 1), r13 = m.coeff(0, 2);
  const T r21 = m.coeff(1, 0), r22 = m.coeff(1, 1), r23 = m.coeff(1, 2);
  const T r31 = m.coeff(2, 0), r32 = m.coeff(2, 1), r33 = m.coeff(2, 2);
  const T d0 = r11 + r22 + r33;   // 4w² − 1
  const T d1 = r11 - r22 - r33;   // 4x² − 1
  const T d2 = -r11 + r22 - r33;  // 4y² − 1
  const T d3 = -r11 - r22 + r33;  // 4z² − 1
  const T half(T(1) / T(2));
  if (d0 >= d1 && d0 >= d2 && d0 >= d3) {
    const T s = sqrt(T(1) + d0);  // 2w, w ≥ 1/2: already canonical
    const T f = half / s;         // 1 / (4w)
    return Quaternion<T>(half * s, (r32 - r23) * f, (r13 - r31) * f, (r21 - r12) * f);
  }
  // Another component is the largest. Its square root is given the sign of 4w·(it) (the
  // difference t), which makes w = t·f ≥ 0 without a data-dependent branch; canonical() then
  // only settles the tie w = 0 (half turns), a predictable test.
  Quaternion<T> q;
  if (d1 >= d2 && d1 >= d3) {
    const T t = r32 - r23;  // 4wx
    const T s = copysign(sqrt(T(1) + d1), t);
    const T f = half / s;
    q = Quaternion<T>(t * f, half * s, (r12 + r21) * f, (r13 + r31) * f);
  } else if (d2 >= d3) {
    const T t = r13 - r31;  // 4wy
    const T s = copysign(sqrt(T(1) + d2), t);
    const T f = half / s;
    q = Quaternion<T>(t * f, (r12 + r21) * f, half * s, (r23 + r32) * f);
  } else {  // also the NaN path: every comparison above is false
    const T t = r21 - r12;  // 4wz
    const T s = copysign(sqrt(T(1) + d3), t);
    const T f = half / s;
    q = Quaternion<T>(t * f, (r13 + r31) * f, (r23 + r32) * f, half * s);
  }
  return canonical(q);
}

/// The unit quaternion of the rotation nearest to a 3×3 matrix A in the Frobenius norm, for
/// matrices that drifted off orthonormality (a DCM integrated in a filter, a calibration
/// fit, a matrix rounded to float). Canonical sign.
///
/// Method (Bar-Itzhack 2000; the q-method of Davenport, Horn 1987): for unit q,
/// ‖R(q) − A‖²_F = 3 + ‖A‖²_F − 2 qᵀ K q with the symmetric 4×4 matrix (w x y z order)
/// \f[ K = \begin{pmatrix} r_{11}+r_{22}+r_{33} & r_{32}-r_{23} & r_{13}-r_{31} & r_{21}-r_{12} \\ r_{32}-r_{23} & r_{11}-r_{22}-r_{33} & r_{12}+r_{21} & r_{13}+r_{31} \\ r_{13}-r_{31} & r_{12}+r_{21} & -r_{11}+r_{22}-r_{33} & r_{23}+r_{32} \\ r_{21}-r_{12} & r_{13}+r_{31} & r_{23}+r_{32} & -r_{11}-r_{22}+r_{33} \end{pmatrix}, \f]
/// so the nearest rotation is the eigenvector of K's largest eigenvalue. K's diagonal is the
/// lecture's 4q_i² − 1; for an exact rotation K = 4qqᵀ − I and Shepperd's method (above) is one
/// power-iteration step from the basis vector with the largest diagonal. Here that step is the
/// start and power iteration on K + cI (c = ‖A‖_F/√3, 1 for a rotation) continues until the
/// iterate stops changing (at most 32 steps). Each step multiplies the error by about
/// (σ₁ − σ₃)/(σ₁ + 2σ₂ + σ₃) (σᵢ the singular values of A), ≈ δ/4 for a drift δ: an exact
/// rotation takes one step, δ = 1e-3 three or four.
/// Why this and not SVD or polar decomposition: it always returns a proper rotation (SVD's
/// nearest orthogonal matrix is a reflection when det A < 0 and needs a sign fix), gives the
/// quaternion directly, needs no library eigensolver (so it works with autodiff scalars),
/// and costs a few 4×4 matrix–vector products.
/// Reflections (det A < 0) and matrices far from any rotation: the result is some unit
/// quaternion, not meaningful (checked_from_rotation_matrix reports those). Scale: the
/// nearest rotation of s·A is that of A for s > 0; a matrix with ‖A‖²_F outside [1/256, 256]
/// is first scaled by a power of two (exact, one well-predicted branch), so every finite
/// non-zero scale works (the power iteration squares entries of K, ≈ 3‖A‖). All-zero A: NaN (every rotation is
/// equally near). NaN/Inf: NaN.
/// @param A any 3×3 matrix (ideally near a rotation)
/// @return the unit quaternion of the rotation nearest to A, w ≥ 0.
template <class MatrixDerived>
[[nodiscard]] inline Quaternion<typename MatrixDerived::Scalar> nearest_rotation_quaternion(
    const Eigen::MatrixBase<MatrixDerived>& A) noexcept {
  using std::abs;
  using std::sqrt;
  using T = typename MatrixDerived::Scalar;
  static_assert(MatrixDerived::RowsAtCompileTime == 3 && MatrixDerived::ColsAtCompileTime == 3,
                "hamilton: nearest_rotation_quaternion takes a 3x3 matrix");
  Matrix3<T> m = A;
  if (!detail::all_finite(m)) return detail::nan_quaternion<T>();
  const T frobenius_sq = m.squaredNorm();  // 3 for a rotation
  if (!(frobenius_sq >= T(1) / T(256) && frobenius_sq <= T(256))) {  // rare: far from unit scale, or zero
    if (!detail::rescale_matrix(m)) return detail::nan_quaternion<T>();  // all zero: no nearest rotation
  }
  const T r11 = m(0, 0), r12 = m(0, 1), r13 = m(0, 2);
  const T r21 = m(1, 0), r22 = m(1, 1), r23 = m(1, 2);
  const T r31 = m(2, 0), r32 = m(2, 1), r33 = m(2, 2);
  const T c = sqrt(m.squaredNorm() / T(3));
  Eigen::Matrix<T, 4, 4> k;
  k << r11 + r22 + r33, r32 - r23, r13 - r31, r21 - r12,  //
      r32 - r23, r11 - r22 - r33, r12 + r21, r13 + r31,   //
      r13 - r31, r12 + r21, -r11 + r22 - r33, r23 + r32,  //
      r21 - r12, r13 + r31, r23 + r32, -r11 - r22 + r33;
  k.diagonal().array() += c;
  Eigen::Index start = 0;
  for (Eigen::Index i = 1; i < 4; ++i)
    if (k(i, i) > k(start, start)) start = i;
  Eigen::Matrix<T, 4, 1> v = k.col(start);
  v /= v.norm();
  const T tol = T(2) * std::numeric_limits<T>::epsilon();
  for (int iteration = 0; iteration < 32; ++iteration) {
    Eigen::Matrix<T, 4, 1> next = k * v;
    const T next_norm = next.norm();
    if (!(next_norm > T(0))) break;  // v in the kernel of K + cI: keep it
    next /= next_norm;
    const T change = (next - v).cwiseAbs().maxCoeff();
    v = next;
    if (!(change > tol)) break;
  }
  return canonical(Quaternion<T>(v(0), v(1), v(2), v(3)));
}

/// What checked_from_rotation_matrix found.
enum class RotationMatrixStatus {
  ok,               ///< orthonormal within tol and det > 0: a rotation
  not_orthonormal,  ///< max |RᵀR − I| > tol (det > 0): quaternion is the nearest rotation's
  reflection,       ///< det R < 0 (an improper orthogonal matrix or worse): quaternion is NaN
  non_finite,       ///< a NaN or Inf entry: quaternion is NaN
};

/// The result of checked_from_rotation_matrix.
template <class T>
struct RotationMatrixCheck {
  Quaternion<T> quaternion;  ///< see status
  RotationMatrixStatus status;  ///< what the check found (ok, not_orthonormal, reflection, non_finite)
  T orthonormality_error;  ///< max |RᵀR − I| (NaN for non-finite input)
  T determinant;           ///< det R (NaN for non-finite input)
  /// @return true when status is RotationMatrixStatus::ok (R was a rotation within tol).
  [[nodiscard]] bool ok() const noexcept { return status == RotationMatrixStatus::ok; }
};

/// from_rotation_matrix with the input checked: non-finite entries, then det < 0 (reflection),
/// then orthonormality max |RᵀR − I| ≤ tol. For `ok` the quaternion is from_rotation_matrix(R);
/// for `not_orthonormal` it is nearest_rotation_quaternion(R) (a repair the caller may accept
/// or not; a unit quaternion for every finite R with a non-zero entry, at any scale; NaN for the
/// all-zero R); for
/// `reflection` and `non_finite` it is all-NaN. The sign of det R is taken from a copy whose
/// rows and columns are scaled by powers of two when det R over/underflows, so reflections are
/// found at every scale and in matrices that mix huge, normal and subnormal entries; the
/// reported determinant is det R as computed (±Inf or 0 there). The default tol
/// (Eigen's dummy_precision: 1e-12 double, 1e-5 float) accepts any matrix built in T arithmetic
/// from a unit quaternion (orthonormal to a few ε).
/// @param R the matrix to check and convert
/// @param tol the orthonormality tolerance on max |RᵀR − I|
/// @return the quaternion, the status, the orthonormality error and det R.
template <class MatrixDerived>
[[nodiscard]] inline RotationMatrixCheck<typename MatrixDerived::Scalar> checked_from_rotation_matrix(
    const Eigen::MatrixBase<MatrixDerived>& R,
    const typename MatrixDerived::Scalar& tol =
        Eigen::NumTraits<typename MatrixDerived::Scalar>::dummy_precision()) noexcept {
  using T = typename MatrixDerived::Scalar;
  static_assert(MatrixDerived::RowsAtCompileTime == 3 && MatrixDerived::ColsAtCompileTime == 3,
                "hamilton: checked_from_rotation_matrix takes a 3x3 matrix");
  const Matrix3<T> m = R;
  if (!detail::all_finite(m)) {
    return {detail::nan_quaternion<T>(), RotationMatrixStatus::non_finite, detail::quiet_nan<T>(),
            detail::quiet_nan<T>()};
  }
  using std::abs;
  const T det = m.determinant();
  const T orth = (m.transpose() * m - Matrix3<T>::Identity()).cwiseAbs().maxCoeff();
  // The sign of det R, from a copy with rows and columns scaled by powers of two when det
  // over/underflows (a uniform scale is not enough for a matrix that mixes normal and subnormal entries).
  const T det_sign = detail::in_normal_range(abs(det)) ? det : detail::determinant_sign(m);
  if (det_sign < T(0)) return {detail::nan_quaternion<T>(), RotationMatrixStatus::reflection, orth, det};
  if (!(orth <= tol)) return {nearest_rotation_quaternion(m), RotationMatrixStatus::not_orthonormal, orth, det};
  return {from_rotation_matrix(m), RotationMatrixStatus::ok, orth, det};
}

// =========================================================================================
// Many points
// =========================================================================================

/// Writes R(q) p for every column p of the 3×N `points` into `out` (3×N, caller memory: no
/// allocation). Both are Eigen::Ref with contiguous columns and any column stride, so a
/// Matrix3X, a Map over a point buffer (e.g. Map<Matrix3Xf, 0, OuterStride<4>> for x y z pad)
/// or the top three rows of a 4×N homogeneous matrix bind without a copy; any other
/// expression is evaluated into a temporary by the Ref (which allocates for dynamic N).
/// out may be the same memory as points (in place); no other overlap.
/// From N = 3 points on, the matrix path: R = to_rotation_matrix(q) once (12 multiplications),
/// then 9 multiplications and 6 additions per point against rotate()'s 15 and 15. Measured
/// (benchmarks/bench_rotation.cpp, points_break_even; g++ 12 -O3, SSE2, CPU-time medians):
/// for N = 1, 2 rotate() per point is faster (3 ns against 9 ns for N = 1 in double), the two
/// break even at N = 3–4, and from there this loop beats per-point rotate() by 1.6× (double)
/// and 2.7× (float) at N = 8 and 2.4× / 5.3× at N = 64. So N < 3 takes rotate() (bitwise its
/// result). It is the same matrix as rotate's fast form, so the results agree with rotate(q, p)
/// to rounding for every N and every q whenever both are finite; same non-unit behaviour as
/// rotate. Non-finite cases may differ from rotate's in which components are NaN or Inf: the
/// matrix path multiplies every coordinate by every entry (0 · Inf = NaN), so an Inf
/// coordinate, or a q or point with products beyond max() (|q|²|p| overflowing), can give NaN
/// where rotate gives ±Inf or a finite value, and vice versa. NaN in q: all-NaN either way.
/// For 10⁴ points it is 1.3× (double) and 2.5× (float) faster than Eigen's
/// q.toRotationMatrix() * P, which goes through the general matrix product.
/// @param q the unit rotation quaternion
/// @param points the points, one per column (3×N)
/// @param out where to write the rotated points (3×N, caller memory; may be points itself)
template <class A>
inline void rotate_points_into(
    const QuaternionBase<A>& q,
    const Eigen::Ref<const Eigen::Matrix<typename A::Scalar, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<>>& points,
    Eigen::Ref<Eigen::Matrix<typename A::Scalar, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<>> out) noexcept {
  using T = typename A::Scalar;
  eigen_assert(out.cols() == points.cols());
  detail::check_unit(q, "rotate_points");
  const Eigen::Index n = points.cols();
  if (n < 3) {  // below the measured break-even the matrix costs more than it saves
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vector3<T> p = detail::fast_rotate(q.w(), q.x(), q.y(), q.z(), points.coeff(0, i), points.coeff(1, i),
                                               points.coeff(2, i));
      out.coeffRef(0, i) = p.x();
      out.coeffRef(1, i) = p.y();
      out.coeffRef(2, i) = p.z();
    }
    return;
  }
  const Matrix3<T> r = to_rotation_matrix(q);
  const T r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2);
  const T r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const T r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T x = points.coeff(0, i), y = points.coeff(1, i), z = points.coeff(2, i);
    out.coeffRef(0, i) = r00 * x + r01 * y + r02 * z;
    out.coeffRef(1, i) = r10 * x + r11 * y + r12 * z;
    out.coeffRef(2, i) = r20 * x + r21 * y + r22 * z;
  }
}

/// R(q) p for every column p of `points` (any 3×N Eigen expression), as a new 3×N matrix
/// (fixed N stays fixed and does not allocate; dynamic N allocates the result). See
/// rotate_points_into.
/// @param q the unit rotation quaternion
/// @param points the points, one per column (3×N)
/// @return R(q) points, 3×N.
template <class A, class PointsDerived>
[[nodiscard]] inline Eigen::Matrix<typename A::Scalar, 3, PointsDerived::ColsAtCompileTime> rotate_points(
    const QuaternionBase<A>& q, const Eigen::MatrixBase<PointsDerived>& points) {
  static_assert(std::is_same_v<typename A::Scalar, typename PointsDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  static_assert(PointsDerived::RowsAtCompileTime == 3, "hamilton: rotate_points takes a 3xN matrix of points");
  Eigen::Matrix<typename A::Scalar, 3, PointsDerived::ColsAtCompileTime> out(3, points.cols());
  rotate_points_into(q, points, out);
  return out;
}

// =========================================================================================
// Composition (lecture 2.7.4 "Composite Rotations": x'' = (p q) x (q* p*))
// =========================================================================================

/// The rotation q_ab between two attitudes given in a common frame n:
///   q_ab = q_na* ⊗ q_nb   (q_an = q_na*, and q_an ⊗ q_nb = q_ab),
/// so v_a = rotate(q_ab, v_b) and q_na ⊗ q_ab = q_nb. For unit inputs; with non-unit inputs the
/// conjugate is not the inverse and the result is |q_na|² q_na⁻¹ q_nb (use left_divide for the
/// exact q_na⁻¹ q_nb). angular_distance(q_na, q_nb) is the angle of this rotation.
/// @param q_na the attitude of frame a in the common frame n
/// @param q_nb the attitude q_nb (body → navigation)
/// @return q_ab = q_na* ⊗ q_nb.
template <class A, class B>
[[nodiscard]] inline typename A::PlainObject relative_rotation(const QuaternionBase<A>& q_na,
                                                 const QuaternionBase<B>& q_nb) noexcept {
  return q_na.conjugate() * q_nb;
}

// =========================================================================================
// From two directions
// =========================================================================================

/// The minimal rotation taking the direction of a to the direction of b (any non-zero
/// lengths): about â × b̂ by the angle φ between them; canonical sign.
///
/// Method: with â, b̂ the unit vectors, h = â + b̂, d = â − b̂ and c = â × h (= â × b̂, |c| = sin φ),
///   q ∝ (1 + cos φ, c) = 2 cos(φ/2) (cos(φ/2), n̂ sin(φ/2)),   then normalised,
/// where 1 + cos φ = h·h/2, except near antiparallel (h·h < 1/4, φ > 151°) where it is taken as
/// 2|c|²/(d·d) (= sin²φ/(1 − cos φ)).
/// The second form matters near antiparallel: â and b̂ carry rounding of their lengths, which
/// puts an error of a few ε along â into h; h·h sees it (1 + â·b̂ or h·h/2 lose all accuracy
/// in w there, up to returning the identity for antiparallel input), c = â × h does not, and
/// d·d ≈ 4 is accurate. Both forms scale like c with |â| and |b̂| (≠ 1 by rounding), so the
/// ratio w/|q⃗| that fixes the angle does not see those lengths.
/// So R(q)â = b̂ and the angle are within a few ε for every pair of directions: near parallel,
/// near antiparallel, and exactly antiparallel, where c is rounding noise ⟂ â and q a half turn
/// about it. Only when c vanishes or underflows (antiparallel to the last bit) is the axis
/// chosen: â × e_k, e_k the coordinate axis along the smallest component of â
/// (|â × e_k| ≥ √(2/3), so n̂ is accurate); then q = (0, n̂). Parallel inputs give the identity.
/// Zero a or b, NaN/Inf: all-NaN (checked_from_two_vectors reports it). Any finite non-zero
/// lengths: a vector whose squared norm is not a normal number (|a| above √max ≈ 1.3e154 or
/// below √min ≈ 1.5e-154 in double) is first scaled by a power of two (a well-predicted branch).
/// @param a the direction to rotate from (any non-zero length)
/// @param b the direction to rotate to (any non-zero length)
/// @return the unit quaternion q with R(q) â = b̂, w ≥ 0.
template <class DerivedA, class DerivedB>
[[nodiscard]] inline Quaternion<typename DerivedA::Scalar> from_two_vectors(const Eigen::MatrixBase<DerivedA>& a,
                                                              const Eigen::MatrixBase<DerivedB>& b) noexcept {
  using std::abs;
  using std::isnan;
  using std::sqrt;
  using T = typename DerivedA::Scalar;
  static_assert(std::is_same_v<T, typename DerivedB::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  static_assert(DerivedA::SizeAtCompileTime == 3 && DerivedB::SizeAtCompileTime == 3,
                "hamilton: from_two_vectors takes two 3-vectors");
  Vector3<T> av = a, bv = b;
  T na2 = av.squaredNorm(), nb2 = bv.squaredNorm();
  if (!detail::in_normal_range(na2)) na2 = detail::rescale_vector(av);  // rare: |a|² over/underflows
  if (!detail::in_normal_range(nb2)) nb2 = detail::rescale_vector(bv);
  const Vector3<T> ua = av / sqrt(na2);
  const Vector3<T> ub = bv / sqrt(nb2);
  const Vector3<T> h = ua + ub;
  const Vector3<T> c = ua.cross(h);
  const T hh = h.squaredNorm();
  const T cc = c.squaredNorm();
  if (hh >= T(1) / T(4)) return Quaternion<T>(hh / T(2), c).normalized();
  if (cc >= std::numeric_limits<T>::min()) return Quaternion<T>(T(2) * cc / (ua - ub).squaredNorm(), c).normalized();
  if (isnan(hh)) return detail::nan_quaternion<T>();
  // Antiparallel to the last bit: half turn about an axis ⟂ â, from the coordinate axis least
  // aligned with â.
  const T ax = abs(ua.x()), ay = abs(ua.y()), az = abs(ua.z());
  const Vector3<T> e =
      (ax <= ay && ax <= az) ? Vector3<T>::UnitX() : (ay <= az ? Vector3<T>::UnitY() : Vector3<T>::UnitZ());
  const Vector3<T> n = ua.cross(e);
  return canonical(Quaternion<T>(T(0), n / n.norm()));
}

/// from_two_vectors(a, b), or std::nullopt when a or b is zero, non-finite, or its squared
/// norm over/underflows.
/// @param a the direction to rotate from
/// @param b the direction to rotate to
/// @return from_two_vectors(a, b), or std::nullopt.
template <class DerivedA, class DerivedB>
[[nodiscard]] inline std::optional<Quaternion<typename DerivedA::Scalar>> checked_from_two_vectors(
    const Eigen::MatrixBase<DerivedA>& a, const Eigen::MatrixBase<DerivedB>& b) noexcept {
  using std::isfinite;
  using T = typename DerivedA::Scalar;
  const T na = a.squaredNorm(), nb = b.squaredNorm();
  const T lo = std::numeric_limits<T>::min();
  if (!isfinite(na) || !isfinite(nb) || !(na >= lo) || !(nb >= lo)) return std::nullopt;
  return from_two_vectors(a, b);
}

}  // namespace hamilton
