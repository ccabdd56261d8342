#pragma once
// Rigid transforms (rotation + translation) as a unit quaternion and a 3-vector: everything a
// 4×4 homogeneous transform (HT) of a rigid motion can represent, in 7 numbers instead of 16.
//
// Convention: T_ab maps coordinates in frame b to frame a,
//   p_a = R(q_ab) p_b + t_ab,   t_ab = b's origin in a's coordinates,
// composition T_ac = T_ab * T_bc, i.e. (q_ab q_bc, t_ab + R(q_ab) t_bc), and
// T⁻¹ = (q*, −R(q)ᵀ t). The homogeneous matrix is [R(q) t; 0 0 0 1].
// Memory layout (RigidTransform and RigidTransformMap alike): 7 scalars, q (w x y z) then
// t (x y z). ROS / tf2 order (x y z, qx qy qz qw) only through named functions
// (from_xyz_xyzw, to_xyz_xyzw, from_ros_pose, ...).
//
// One implementation, RigidTransformBase<Derived>, serves the owning RigidTransform<T> and the
// view RigidTransformMap<T> (rigid_transform_map.hpp), as QuaternionBase does for quaternions.
//
// Bad input: nothing here throws or allocates (except transform_points with a dynamic number
// of points, which returns a new matrix). The rotation must be a unit quaternion (as for
// rotate()); a non-unit one scales the rotated part (README "Bad input"). NaN propagates.
// Matrices and Eigen transforms are checked by checked_from_homogeneous_matrix /
// checked_from_eigen, which report scale, shear, singular and reflected linear parts,
// non-finite entries and a last row other than (0 0 0 1).

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/interpolation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

template <class T>
class RigidTransform;
template <class T>
class RigidTransformMap;

namespace detail {
/// Scalar type and writability of a rigid-transform storage (specialised below).
template <class Derived>
struct RigidTransformTraits;

/// The owning transform: writable.
template <class T>
struct RigidTransformTraits<RigidTransform<T>> {
  using Scalar = T;                        ///< the scalar
  static constexpr bool kWritable = true;  ///< always writable
};

/// The view: writable unless T is const.
template <class T>
struct RigidTransformTraits<RigidTransformMap<T>> {
  using Scalar = std::remove_const_t<T>;                 ///< the scalar without const
  static constexpr bool kWritable = !std::is_const_v<T>;  ///< false for RigidTransformMap<const T>
};
}  // namespace detail

/// The operations of a rigid transform T = (q, t), written once for every storage.
/// Derived provides data(): a pointer to 7 scalars, q (w x y z) then t (x y z).
template <class Derived>
class RigidTransformBase {
 public:
  /// The scalar type.
  using Scalar = typename detail::RigidTransformTraits<Derived>::Scalar;
  /// The owning transform type that every operation returns.
  using PlainObject = RigidTransform<Scalar>;
  /// False for a read-only view.
  static constexpr bool kWritable = detail::RigidTransformTraits<Derived>::kWritable;
  /// M, or const M for a read-only storage.
  template <class M>
  using MaybeConst = std::conditional_t<kWritable, M, const M>;

  /// The rotation q (a view of the first four scalars, w x y z), read-only.
  /// @return a QuaternionMap valid as long as this object's storage
  [[nodiscard]] QuaternionMap<const Scalar> rotation() const noexcept {
    return QuaternionMap<const Scalar>(derived().data());
  }
  /// The rotation q as a view that writes through (read-only for a const view).
  /// @return a QuaternionMap valid as long as this object's storage
  [[nodiscard]] QuaternionMap<MaybeConst<Scalar>> rotation() noexcept {
    return QuaternionMap<MaybeConst<Scalar>>(derived().data());
  }
  /// The translation t (b's origin in a for T_ab), a read-only Eigen view of scalars 4..6.
  /// @return an Eigen::Map valid as long as this object's storage
  [[nodiscard]] Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>> translation() const noexcept {
    return Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>>(derived().data() + 4);
  }
  /// The translation t as an Eigen view that writes through (read-only for a const view).
  /// @return an Eigen::Map valid as long as this object's storage
  [[nodiscard]] Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 3, 1>>> translation() noexcept {
    return Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 3, 1>>>(derived().data() + 4);
  }

  /// The 7 coefficients (qw qx qy qz tx ty tz) as a read-only Eigen view.
  /// @return an Eigen::Map over the storage
  [[nodiscard]] Eigen::Map<const Eigen::Matrix<Scalar, 7, 1>> coeffs() const noexcept {
    return Eigen::Map<const Eigen::Matrix<Scalar, 7, 1>>(derived().data());
  }

  /// The inverse T⁻¹ = (q*, −R(q)ᵀ t): T_ba from T_ab. Exact for unit q; for non-unit q the
  /// conjugate is not the inverse rotation (normalise first). NaN propagates.
  /// @return T⁻¹ as an owning RigidTransform
  [[nodiscard]] PlainObject inverse() const noexcept {
    const QuaternionMap<const Scalar> q = rotation();
    const Eigen::Matrix<Scalar, 3, 1> t = rotate_inverse(q, translation());
    return PlainObject(q.conjugate(), -t);
  }

  /// The same translation with the rotation normalised (q/|q|), e.g. after a filter update or
  /// a message whose quaternion is not quite unit. Zero or NaN rotation: all-NaN rotation.
  /// @return (q/|q|, t)
  [[nodiscard]] PlainObject normalized() const noexcept {
    return PlainObject(rotation().normalized(), translation());
  }

  /// The same transform with another scalar type (static_cast of each coefficient).
  /// @tparam NewScalar the target scalar
  /// @return the converted transform
  template <class NewScalar>
  [[nodiscard]] RigidTransform<NewScalar> cast() const noexcept {
    return RigidTransform<NewScalar>(rotation().template cast<NewScalar>(),
                                     translation().template cast<NewScalar>());
  }

  /// Closeness as transforms: the rotations are the same within `rotation_tol` radians
  /// (same_rotation: q and −q are equal here) and |t − t_other| ≤ translation_tol.
  /// @param other the transform to compare with
  /// @param rotation_tol angle tolerance in radians
  /// @param translation_tol distance tolerance in the translation's unit
  /// @return false for NaN, zero rotations and anything outside the tolerances
  template <class Other>
  [[nodiscard]] bool is_approx(const RigidTransformBase<Other>& other, const Scalar& rotation_tol,
                               const Scalar& translation_tol) const noexcept {
    return same_rotation(rotation(), other.rotation(), rotation_tol) &&
           (translation() - other.translation()).norm() <= translation_tol;
  }

  /// T ← T * other (composition on the right, T_ac = T_ab * T_bc).
  /// @param other the right factor
  /// @return *this
  template <class Other>
  Derived& operator*=(const RigidTransformBase<Other>& other) noexcept;

  /// This object as its derived type.
  /// @return the derived object
  [[nodiscard]] constexpr const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
  /// This object as its derived type.
  /// @return the derived object
  [[nodiscard]] constexpr Derived& derived() noexcept { return static_cast<Derived&>(*this); }

 protected:
  /// Only RigidTransform and RigidTransformMap derive from this.
  RigidTransformBase() = default;
  /// Copying the base alone is meaningless (only derived types copy).
  RigidTransformBase(const RigidTransformBase&) = default;
  /// Copying the base alone is meaningless (only derived types assign).
  /// @return *this
  RigidTransformBase& operator=(const RigidTransformBase&) = default;
  /// Non-virtual: never deleted through the base.
  ~RigidTransformBase() = default;
};

/// An owning rigid transform T_ab = (q_ab, t_ab): p_a = R(q_ab) p_b + t_ab. Seven scalars,
/// q (w x y z) then t (x y z), no padding (sizeof = 7 sizeof(T)), trivially copyable, never
/// allocates. Default: the identity. q is expected to be a unit quaternion (not enforced).
template <class T>
class RigidTransform : public RigidTransformBase<RigidTransform<T>> {
 public:
  /// The scalar type.
  using Scalar = T;

  /// The identity (q = 1, t = 0).
  constexpr RigidTransform() noexcept : c_{T(1), T(0), T(0), T(0), T(0), T(0), T(0)} {}

  /// From a rotation and a translation: p_a = R(q) p_b + t. q is stored as given (not normalised).
  /// @param q the rotation q_ab, a unit quaternion (Quaternion or QuaternionMap)
  /// @param t the translation t_ab (any Eigen 3-vector expression)
  template <class QuaternionDerived, class VectorDerived>
  RigidTransform(const QuaternionBase<QuaternionDerived>& q, const Eigen::MatrixBase<VectorDerived>& t) noexcept
      : c_{q.w(), q.x(), q.y(), q.z(), T(t.derived().coeff(0)), T(t.derived().coeff(1)), T(t.derived().coeff(2))} {
    static_assert(std::is_same_v<T, typename QuaternionDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: a translation has 3 components");
  }

  /// Copies any rigid transform of the same scalar, e.g. a RigidTransformMap.
  /// @param other the transform to copy
  template <class Other>
  RigidTransform(const RigidTransformBase<Other>& other) noexcept  // NOLINT(google-explicit-constructor)
      : RigidTransform(other.rotation(), other.translation()) {}

  /// Not a conversion: `RigidTransform(iso)` from an Eigen::Isometry3 / Affine3 is a compile
  /// error that names from_eigen (unchecked) and checked_from_eigen (an Isometry3 does not
  /// guarantee that its linear part is a rotation).
  template <class S, int Mode, int Options>
  RigidTransform(const Eigen::Transform<S, 3, Mode, Options>&) noexcept  // NOLINT(google-explicit-constructor)
      : RigidTransform() {
    static_assert(detail::kRejected<S>,
                  "hamilton: RigidTransform(iso) is not a conversion; use from_eigen(iso), or "
                  "checked_from_eigen(iso) to check that the linear part is a rotation");
  }

  /// The identity transform.
  /// @return (1, 0)
  [[nodiscard]] static constexpr RigidTransform identity() noexcept { return RigidTransform(); }

  /// A pure rotation (q, 0).
  /// @param q the rotation
  /// @return (q, 0)
  template <class QuaternionDerived>
  [[nodiscard]] static RigidTransform from_rotation(const QuaternionBase<QuaternionDerived>& q) noexcept {
    return RigidTransform(q, Eigen::Matrix<T, 3, 1>::Zero());
  }

  /// A pure translation (1, t).
  /// @param t the translation
  /// @return (1, t)
  template <class VectorDerived>
  [[nodiscard]] static RigidTransform from_translation(const Eigen::MatrixBase<VectorDerived>& t) noexcept {
    return RigidTransform(Quaternion<T>(), t);
  }

  /// Pointer to the 7 coefficients (qw qx qy qz tx ty tz).
  /// @return the storage
  [[nodiscard]] constexpr T* data() noexcept { return c_; }
  /// Pointer to the 7 coefficients (qw qx qy qz tx ty tz).
  /// @return the storage
  [[nodiscard]] constexpr const T* data() const noexcept { return c_; }

 private:
  T c_[7];
};

/// Deduces RigidTransform<T> from a quaternion and a vector.
template <class QuaternionDerived, class VectorDerived>
RigidTransform(const QuaternionBase<QuaternionDerived>&, const Eigen::MatrixBase<VectorDerived>&)
    -> RigidTransform<typename QuaternionDerived::Scalar>;

// --- Composition and action -------------------------------------------------------------

/// Composition T_ac = T_ab * T_bc = (q_ab q_bc, t_ab + R(q_ab) t_bc), the product of the
/// homogeneous matrices. For unit rotations; q_ac is not renormalised (its norm error grows by
/// about ε per product; call normalized() in long chains). NaN propagates.
/// @param ab the left factor T_ab
/// @param bc the right factor T_bc
/// @return T_ac
template <class A, class B>
[[nodiscard]] inline RigidTransform<typename A::Scalar> operator*(const RigidTransformBase<A>& ab,
                                                                  const RigidTransformBase<B>& bc) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename B::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  const QuaternionMap<const typename A::Scalar> q = ab.rotation();
  return RigidTransform<typename A::Scalar>(q * bc.rotation(), ab.translation() + rotate(q, bc.translation()));
}

template <class Derived>
template <class Other>
Derived& RigidTransformBase<Derived>::operator*=(const RigidTransformBase<Other>& other) noexcept {
  return derived() = *this * other;
}

/// `T * p` (Eigen's Isometry3 and Sophus' spelling) is not defined here: a compile error whose
/// message names transform(T, p) and transform_points(T, points).
/// @return nothing: any use fails to compile.
template <class A, class MatrixDerived>
auto operator*(const RigidTransformBase<A>&, const Eigen::MatrixBase<MatrixDerived>&) noexcept {  // auto: the message comes first
  static_assert(detail::kRejected<A, MatrixDerived>,
                "hamilton: T * p is not defined; use transform(T, p) for a point (R p + t), "
                "rotate(T.rotation(), v) for a direction, transform_points(T, points) for a 3xN set");
}

/// The point p_b in frame a: p_a = R(q) p_b + t (rotate()'s fast form plus t).
/// @param T the transform T_ab (unit rotation; see rotate for non-unit q)
/// @param p the point in b (any Eigen 3-vector expression)
/// @return p_a
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> transform(const RigidTransformBase<A>& T,
                                                           const Eigen::MatrixBase<VectorDerived>& p) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: transform takes a 3-vector point");
  using S = typename A::Scalar;
  static_assert(std::is_same_v<S, typename VectorDerived::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  detail::check_unit(T.rotation(), "transform");
  // rotate()'s fast form with t added in the same scalar expressions (the same roundings as
  // rotate(q, p) + t): built as one Vector3 from scalars, so no compiler splits it into a
  // partial vector op fed by scalar stores (a store-forwarding stall per point at -march=native).
  const auto& pv = p.eval();
  const S* c = T.coeffs().data();  // w x y z, then t
  const S w = c[0], rx = c[1], ry = c[2], rz = c[3];
  const S vx = pv.coeff(0), vy = pv.coeff(1), vz = pv.coeff(2);
  const S tx = S(2) * (ry * vz - rz * vy);
  const S ty = S(2) * (rz * vx - rx * vz);
  const S tz = S(2) * (rx * vy - ry * vx);
  return Vector3<S>((vx + w * tx + (ry * tz - rz * ty)) + c[4], (vy + w * ty + (rz * tx - rx * tz)) + c[5],
                    (vz + w * tz + (rx * ty - ry * tx)) + c[6]);
}

/// A direction (free vector: velocity, normal, axis) d_b in frame a: d_a = R(q) d_b, no translation.
/// @param T the transform T_ab (unit rotation)
/// @param d the direction in b
/// @return d_a
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> transform_direction(const RigidTransformBase<A>& T,
                                                                     const Eigen::MatrixBase<VectorDerived>& d) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: transform_direction takes a 3-vector");
  return rotate(T.rotation(), d);
}

/// The point p_a in frame b: p_b = R(q)ᵀ (p_a − t), i.e. transform(T.inverse(), p_a) without
/// forming the inverse.
/// @param T the transform T_ab (unit rotation)
/// @param p the point in a
/// @return p_b
template <class A, class VectorDerived>
[[nodiscard]] inline Vector3<typename A::Scalar> inverse_transform(const RigidTransformBase<A>& T,
                                                                   const Eigen::MatrixBase<VectorDerived>& p) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: inverse_transform takes a 3-vector point");
  return rotate_inverse(T.rotation(), Vector3<typename A::Scalar>(p - T.translation()));
}

/// Writes R(q) p + t for every column p of the 3×N `points` into `out` (caller memory, no
/// allocation): R is formed once (12 multiplications), then 9 multiplications and 9 additions
/// per point. Eigen::Ref with contiguous columns and any column stride, as rotate_points_into;
/// out may be the same memory as points (in place), no other overlap. For N < 3 it uses
/// transform() per point. Unit rotation required; NaN propagates.
/// @param T the transform T_ab
/// @param points 3×N points in b
/// @param out 3×N points in a (same N)
template <class A>
inline void transform_points_into(
    const RigidTransformBase<A>& T,
    const Eigen::Ref<const Eigen::Matrix<typename A::Scalar, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<>>& points,
    Eigen::Ref<Eigen::Matrix<typename A::Scalar, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<>> out) noexcept {
  using S = typename A::Scalar;
  eigen_assert(out.cols() == points.cols());
  const Eigen::Index n = points.cols();
  const S tx = T.translation().x(), ty = T.translation().y(), tz = T.translation().z();
  if (n < 3) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const Vector3<S> p = transform(T, points.col(i));
      out.coeffRef(0, i) = p.x();
      out.coeffRef(1, i) = p.y();
      out.coeffRef(2, i) = p.z();
    }
    return;
  }
  const Matrix3<S> r = to_rotation_matrix(T.rotation());
  const S r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2);
  const S r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const S r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  if (points.outerStride() == 3 && out.outerStride() == 3) {
    // Packed x y z x y z …: plain pointers with a constant stride, which clang 14 vectorises
    // (through Ref's run-time stride it does not: 2.2 ns against 0.75 ns per float point).
    const S* src = points.data();
    S* dst = out.data();
    for (Eigen::Index i = 0; i < 3 * n; i += 3) {
      const S x = src[i], y = src[i + 1], z = src[i + 2];
      dst[i] = r00 * x + r01 * y + r02 * z + tx;
      dst[i + 1] = r10 * x + r11 * y + r12 * z + ty;
      dst[i + 2] = r20 * x + r21 * y + r22 * z + tz;
    }
    return;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const S x = points.coeff(0, i), y = points.coeff(1, i), z = points.coeff(2, i);
    out.coeffRef(0, i) = r00 * x + r01 * y + r02 * z + tx;
    out.coeffRef(1, i) = r10 * x + r11 * y + r12 * z + ty;
    out.coeffRef(2, i) = r20 * x + r21 * y + r22 * z + tz;
  }
}

/// R(q) p + t for every column of `points` (any 3×N expression), as a new 3×N matrix (fixed N
/// does not allocate; dynamic N allocates the result). See transform_points_into.
/// @param T the transform T_ab
/// @param points 3×N points in b
/// @return 3×N points in a
template <class A, class PointsDerived>
[[nodiscard]] inline Eigen::Matrix<typename A::Scalar, 3, PointsDerived::ColsAtCompileTime> transform_points(
    const RigidTransformBase<A>& T, const Eigen::MatrixBase<PointsDerived>& points) {
  static_assert(PointsDerived::RowsAtCompileTime == 3, "hamilton: transform_points takes a 3xN matrix of points");
  Eigen::Matrix<typename A::Scalar, 3, PointsDerived::ColsAtCompileTime> out(3, points.cols());
  transform_points_into(T, points, out);
  return out;
}

/// The transform between two poses given in a common frame n (left_divide's analogue):
///   T_ab = T_na⁻¹ T_nb = (q_na* q_nb, R(q_na)ᵀ (t_nb − t_na)),
/// computed without forming T_na⁻¹ (the difference t_nb − t_na is taken first). Unit
/// rotations; NaN propagates.
/// @param T_na pose of a in n
/// @param T_nb pose of b in n
/// @return T_ab, so that T_na * T_ab = T_nb
template <class A, class B>
[[nodiscard]] inline RigidTransform<typename A::Scalar> relative_transform(const RigidTransformBase<A>& T_na,
                                                                           const RigidTransformBase<B>& T_nb) noexcept {
  using S = typename A::Scalar;
  static_assert(std::is_same_v<S, typename B::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  const Vector3<S> d = T_nb.translation() - T_na.translation();
  return RigidTransform<S>(relative_rotation(T_na.rotation(), T_nb.rotation()), rotate_inverse(T_na.rotation(), d));
}

/// Decoupled interpolation: slerp of the rotations (shortest path, constant angular speed)
/// and linear interpolation of the translations, (slerp(q_a, q_b, s), (1 − s) t_a + s t_b).
/// The origin moves on a straight line; for motion along a constant screw (the helical path
/// of a rigid body with constant twist) use sclerp (se3_exponential.hpp). s = 0 gives a,
/// s = 1 gives b (rotation possibly −q_b). Unit rotations; bad input as slerp.
/// @param a the transform at s = 0
/// @param b the transform at s = 1
/// @param s the interpolation parameter
/// @return the interpolated transform
template <class A, class B>
[[nodiscard]] inline RigidTransform<typename A::Scalar> interpolate(const RigidTransformBase<A>& a,
                                                                    const RigidTransformBase<B>& b,
                                                                    const typename A::Scalar& s) noexcept {
  using S = typename A::Scalar;
  return RigidTransform<S>(slerp(a.rotation(), b.rotation(), s),
                           a.translation() + s * Vector3<S>(b.translation() - a.translation()));
}

// --- Homogeneous matrices and Eigen ------------------------------------------------------

/// The 4×4 homogeneous matrix [R(q) t; 0 0 0 1] (R as to_rotation_matrix).
/// @param T the transform
/// @return the matrix H with H [p; 1] = [transform(T, p); 1]
template <class A>
[[nodiscard]] inline Eigen::Matrix<typename A::Scalar, 4, 4> to_homogeneous_matrix(const RigidTransformBase<A>& T) noexcept {
  using S = typename A::Scalar;
  Eigen::Matrix<S, 4, 4> h;
  h.template topLeftCorner<3, 3>() = to_rotation_matrix(T.rotation());
  h.template topRightCorner<3, 1>() = T.translation();
  h.row(3) << S(0), S(0), S(0), S(1);
  return h;
}

/// From a 4×4 homogeneous matrix [R t; 0 0 0 1], unchecked: q = from_rotation_matrix(R)
/// (canonical sign, w ≥ 0) and t the last column. The last row is ignored. R must be a
/// rotation: for scale, shear or reflection the result is meaningless (from_rotation_matrix's
/// bad-input behaviour); use checked_from_homogeneous_matrix when the input is not trusted.
/// @param M the 4×4 matrix (any Eigen expression)
/// @return T with to_homogeneous_matrix(T) ≈ M
template <class MatrixDerived>
[[nodiscard]] inline RigidTransform<typename MatrixDerived::Scalar> from_homogeneous_matrix(
    const Eigen::MatrixBase<MatrixDerived>& M) noexcept {
  static_assert(MatrixDerived::RowsAtCompileTime == 4 && MatrixDerived::ColsAtCompileTime == 4,
                "hamilton: from_homogeneous_matrix takes a 4x4 matrix");
  return RigidTransform<typename MatrixDerived::Scalar>(from_rotation_matrix(M.template topLeftCorner<3, 3>()),
                                                        M.template topRightCorner<3, 1>());
}

/// What checked_from_homogeneous_matrix and checked_from_eigen found, in the order checked.
enum class RigidTransformStatus {
  ok,            ///< a rigid transform within tol: [R t; 0 0 0 1] with R a rotation
  non_finite,    ///< a NaN or Inf entry; transform all-NaN
  bad_last_row,  ///< last row not (0 0 0 1) within tol (projective); transform all-NaN
  singular,      ///< |det R| ≤ tol (e.g. a zero linear part); transform all-NaN
  reflection,    ///< det R < 0; transform all-NaN
  sheared,       ///< the columns of R are not orthogonal (max off-diagonal |RᵀR| > tol); rotation of the nearest rotation matrix
  scaled,        ///< the columns are orthogonal but not unit (max |diag(RᵀR) − 1| > tol); rotation of the nearest rotation matrix
};

/// The result of checked_from_homogeneous_matrix / checked_from_eigen.
template <class T>
struct RigidTransformCheck {
  RigidTransform<T> transform;  ///< see status; for sheared / scaled the translation is the matrix's
  RigidTransformStatus status;  ///< what was found
  T orthonormality_error;       ///< max |RᵀR − I| (NaN for non-finite input)
  T determinant;                ///< det R (NaN for non-finite input)
  /// True when status is ok.
  /// @return status == ok
  [[nodiscard]] bool ok() const noexcept { return status == RigidTransformStatus::ok; }
};

namespace detail {
/// The all-NaN transform.
template <class T>
[[nodiscard]] RigidTransform<T> nan_transform() noexcept {
  return RigidTransform<T>(nan_quaternion<T>(), Vector3<T>::Constant(quiet_nan<T>()));
}
}  // namespace detail

/// from_homogeneous_matrix with the input checked, in this order: non-finite entries, last row
/// (0 0 0 1) within tol, |det R| > tol, det R > 0, orthogonal columns (the cosine between any two
/// within tol), unit columns (entry-wise on RᵀR − I within tol). Entries so large that det R or
/// RᵀR overflow are still classified (reflection by the sign of det R, scaled or sheared). For
/// ok the rotation is from_rotation_matrix(R) (canonical);
/// for sheared or scaled it is nearest_rotation_quaternion(R) (a repair the caller may accept or
/// not) with the matrix's translation; otherwise all-NaN. The default tol (Eigen's
/// dummy_precision: 1e-12 double, 1e-5 float) accepts any matrix built in T arithmetic from a
/// unit quaternion.
/// @param M the 4×4 matrix
/// @param tol the tolerance of every test
/// @return transform, status, orthonormality error and determinant
template <class MatrixDerived>
[[nodiscard]] inline RigidTransformCheck<typename MatrixDerived::Scalar> checked_from_homogeneous_matrix(
    const Eigen::MatrixBase<MatrixDerived>& M,
    const typename MatrixDerived::Scalar& tol = Eigen::NumTraits<typename MatrixDerived::Scalar>::dummy_precision()) noexcept {
  using S = typename MatrixDerived::Scalar;
  using std::abs;
  static_assert(MatrixDerived::RowsAtCompileTime == 4 && MatrixDerived::ColsAtCompileTime == 4,
                "hamilton: checked_from_homogeneous_matrix takes a 4x4 matrix");
  const Eigen::Matrix<S, 4, 4> m = M;
  const S nan = detail::quiet_nan<S>();
  if (!detail::all_finite(m)) return {detail::nan_transform<S>(), RigidTransformStatus::non_finite, nan, nan};
  const Matrix3<S> r = m.template topLeftCorner<3, 3>();
  const Vector3<S> t = m.template topRightCorner<3, 1>();
  const Matrix3<S> g = r.transpose() * r - Matrix3<S>::Identity();
  const S orth = g.cwiseAbs().maxCoeff();
  const S det = r.determinant();
  const S last = (m.row(3) - Eigen::Matrix<S, 1, 4>(S(0), S(0), S(0), S(1))).cwiseAbs().maxCoeff();
  if (!(last <= tol)) return {detail::nan_transform<S>(), RigidTransformStatus::bad_last_row, orth, det};
  // Finite entries whose determinant overflows (±Inf, or NaN from Inf − Inf) are far from
  // singular; the sign then comes from a copy scaled by powers of two, row and column.
  const bool det_overflows = !(abs(det) <= detail::largest_finite<S>());
  if (!det_overflows && !(abs(det) > tol)) return {detail::nan_transform<S>(), RigidTransformStatus::singular, orth, det};
  const S det_sign = det_overflows ? detail::determinant_sign(r) : det;
  if (det_sign < S(0)) return {detail::nan_transform<S>(), RigidTransformStatus::reflection, orth, det};
  // Shear: the cosines between columns, |cᵢ·cⱼ| / (|cᵢ||cⱼ|), so a uniform scale of any size is
  // "scaled", never "sheared" (from a copy scaled by a power of two when RᵀR overflows).
  using std::sqrt;
  Matrix3<S> rs = r;
  if (!(orth <= detail::largest_finite<S>())) detail::rescale_matrix(rs);
  const Matrix3<S> gs = rs.transpose() * rs;
  const S n0 = sqrt(gs(0, 0)), n1 = sqrt(gs(1, 1)), n2 = sqrt(gs(2, 2));  // column lengths (no product overflows)
  const S off = std::max({abs(gs(0, 1)) / (n0 * n1), abs(gs(0, 2)) / (n0 * n2), abs(gs(1, 2)) / (n1 * n2)});
  if (!(off <= tol)) return {RigidTransform<S>(nearest_rotation_quaternion(r), t), RigidTransformStatus::sheared, orth, det};
  if (!(orth <= tol)) return {RigidTransform<S>(nearest_rotation_quaternion(r), t), RigidTransformStatus::scaled, orth, det};
  return {RigidTransform<S>(from_rotation_matrix(r), t), RigidTransformStatus::ok, orth, det};
}

namespace detail {
/// The 4×4 matrix of an Eigen transform of any mode (Affine / Isometry / AffineCompact get the
/// last row (0 0 0 1), Projective its stored one).
template <class S, int Mode, int Options>
[[nodiscard]] Eigen::Matrix<S, 4, 4> full_matrix(const Eigen::Transform<S, 3, Mode, Options>& x) noexcept {
  Eigen::Matrix<S, 4, 4> m;
  if constexpr (Mode == Eigen::Projective) {
    m = x.matrix();
  } else {
    m.template topRows<3>() = x.affine();
    m.row(3) << S(0), S(0), S(0), S(1);
  }
  return m;
}
}  // namespace detail

/// The same transform as an Eigen::Isometry3 (Transform<S, 3, Isometry>): linear part
/// to_rotation_matrix(q), translation t.
/// @param T the transform
/// @return the Eigen isometry
template <class A>
[[nodiscard]] inline Eigen::Transform<typename A::Scalar, 3, Eigen::Isometry> to_eigen(const RigidTransformBase<A>& T) noexcept {
  Eigen::Transform<typename A::Scalar, 3, Eigen::Isometry> x;
  x.matrix() = to_homogeneous_matrix(T);
  return x;
}

/// From an Eigen::Isometry3 / Affine3 / Projective3 / AffineCompact3, unchecked (as
/// from_homogeneous_matrix: the linear part must be a rotation; checked_from_eigen checks).
/// @param x the Eigen transform
/// @return the rigid transform (canonical rotation sign)
template <class S, int Mode, int Options>
[[nodiscard]] inline RigidTransform<S> from_eigen(const Eigen::Transform<S, 3, Mode, Options>& x) noexcept {
  return RigidTransform<S>(from_rotation_matrix(x.linear()), x.translation());
}

/// From an Eigen transform of any mode, checked as checked_from_homogeneous_matrix (for a
/// Projective transform the last row is checked too). Note that an Eigen::Isometry3 does not
/// guarantee its linear part is a rotation: whatever was stored is checked.
/// @param x the Eigen transform
/// @param tol the tolerance of every test
/// @return transform, status, orthonormality error and determinant
template <class S, int Mode, int Options>
[[nodiscard]] inline RigidTransformCheck<S> checked_from_eigen(
    const Eigen::Transform<S, 3, Mode, Options>& x, const S& tol = Eigen::NumTraits<S>::dummy_precision()) noexcept {
  return checked_from_homogeneous_matrix(detail::full_matrix(x), tol);
}

// --- ROS / tf2 order, by name --------------------------------------------------------------

/// From a pose in ROS order: position (px, py, pz), orientation (qx, qy, qz, qw)
/// (geometry_msgs/Pose, geometry_msgs/Transform, tf2). The quaternion is stored as given (call
/// normalized() if the source may be off unit).
/// @param px position x
/// @param py position y
/// @param pz position z
/// @param qx orientation x
/// @param qy orientation y
/// @param qz orientation z
/// @param qw orientation w (the scalar part)
/// @return the transform (q = qw + qx i + qy j + qz k, t = (px, py, pz))
template <class T>
[[nodiscard]] inline RigidTransform<T> from_xyz_xyzw(const T& px, const T& py, const T& pz, const T& qx, const T& qy,
                                                     const T& qz, const T& qw) noexcept {
  return RigidTransform<T>(Quaternion<T>(qw, qx, qy, qz), Vector3<T>(px, py, pz));
}

/// From a tf2-style 7-vector (x y z, qx qy qz qw), any Eigen expression (e.g. a Map over a buffer).
/// @param v the 7 coefficients in ROS order
/// @return the transform
template <class VectorDerived>
[[nodiscard]] inline RigidTransform<typename VectorDerived::Scalar> from_xyz_xyzw(
    const Eigen::MatrixBase<VectorDerived>& v) noexcept {
  static_assert(VectorDerived::SizeAtCompileTime == 7, "hamilton: from_xyz_xyzw takes 7 coefficients");
  const auto& c = v.derived();
  return from_xyz_xyzw(c.coeff(0), c.coeff(1), c.coeff(2), c.coeff(3), c.coeff(4), c.coeff(5), c.coeff(6));
}

/// The coefficients in tf2 / ROS order (x y z, qx qy qz qw).
/// @param T the transform
/// @return the 7-vector
template <class A>
[[nodiscard]] inline Eigen::Matrix<typename A::Scalar, 7, 1> to_xyz_xyzw(const RigidTransformBase<A>& T) noexcept {
  Eigen::Matrix<typename A::Scalar, 7, 1> v;
  v << T.translation().x(), T.translation().y(), T.translation().z(), T.rotation().x(), T.rotation().y(),
      T.rotation().z(), T.rotation().w();
  return v;
}

/// From any message with members `position.x`, `.y`, `.z` and `orientation.x`, `.y`, `.z`, `.w` by name
/// (geometry_msgs::msg::Pose and look-alikes; no ROS dependency). No normalisation.
/// @tparam T the scalar of the result (default double)
/// @param pose the message
/// @return the transform
template <class T = double, class Pose>
[[nodiscard]] inline RigidTransform<T> from_ros_pose(const Pose& pose) noexcept {
  return from_xyz_xyzw(T(pose.position.x), T(pose.position.y), T(pose.position.z), T(pose.orientation.x),
                       T(pose.orientation.y), T(pose.orientation.z), T(pose.orientation.w));
}

/// From any message with members `translation.x`, `.y`, `.z` and `rotation.x`, `.y`, `.z`, `.w` by name
/// (geometry_msgs::msg::Transform; TransformStamped's `.transform`). No normalisation.
/// @tparam T the scalar of the result (default double)
/// @param msg the message
/// @return the transform
template <class T = double, class TransformMsg>
[[nodiscard]] inline RigidTransform<T> from_ros_transform(const TransformMsg& msg) noexcept {
  return from_xyz_xyzw(T(msg.translation.x), T(msg.translation.y), T(msg.translation.z), T(msg.rotation.x),
                       T(msg.rotation.y), T(msg.rotation.z), T(msg.rotation.w));
}

/// Fills a message of type Pose (members `position.x`, `.y`, `.z`, `orientation.x`, `.y`, `.z`, `.w`) by name.
/// @tparam Pose the message type (default-constructible)
/// @param T the transform
/// @return the message
template <class Pose, class A>
[[nodiscard]] inline Pose to_ros_pose(const RigidTransformBase<A>& T) {
  Pose m{};
  using P = decltype(m.position.x);
  using O = decltype(m.orientation.x);
  m.position.x = static_cast<P>(T.translation().x());
  m.position.y = static_cast<P>(T.translation().y());
  m.position.z = static_cast<P>(T.translation().z());
  m.orientation.x = static_cast<O>(T.rotation().x());
  m.orientation.y = static_cast<O>(T.rotation().y());
  m.orientation.z = static_cast<O>(T.rotation().z());
  m.orientation.w = static_cast<O>(T.rotation().w());
  return m;
}

/// Fills a message of type TransformMsg (members `translation.x`, `.y`, `.z`, `rotation.x`, `.y`, `.z`, `.w`) by name.
/// @tparam TransformMsg the message type (default-constructible)
/// @param T the transform
/// @return the message
template <class TransformMsg, class A>
[[nodiscard]] inline TransformMsg to_ros_transform(const RigidTransformBase<A>& T) {
  TransformMsg m{};
  using P = decltype(m.translation.x);
  using O = decltype(m.rotation.x);
  m.translation.x = static_cast<P>(T.translation().x());
  m.translation.y = static_cast<P>(T.translation().y());
  m.translation.z = static_cast<P>(T.translation().z());
  m.rotation.x = static_cast<O>(T.rotation().x());
  m.rotation.y = static_cast<O>(T.rotation().y());
  m.rotation.z = static_cast<O>(T.rotation().z());
  m.rotation.w = static_cast<O>(T.rotation().w());
  return m;
}

}  // namespace hamilton
