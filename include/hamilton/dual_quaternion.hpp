#pragma once
// Dual quaternions q̂ = q_r + ε q_d (ε² = 0) for rigid transforms, screw motion and skinning.
//
// Algebra: (a_r + ε a_d)(b_r + ε b_d) = a_r b_r + ε (a_r b_d + a_d b_r) (Hamilton products).
// A unit dual quaternion (|q_r| = 1, q_r · q_d = 0) is the rigid transform T = (q, t) as
//   q_r = q,   q_d = ½ t q   (t the pure quaternion 0 + t⃗),   t = 2 q_d q_r*,
// with the library's convention (T_ab maps b to a, T_ac = T_ab * T_bc ↔ q̂_ac = q̂_ab q̂_bc) and
// point action p_a = R(q) p_b + t. q̂ and −q̂ are the same transform.
// Conjugates (Kavan, Collins, Žára, O'Sullivan 2008, "Geometric skinning with approximate dual
// quaternion blending", ACM TOG 27(4), §3): quaternion q̂* = q_r* + ε q_d*, dual
// q̂̄ = q_r − ε q_d, combined q̂̄* = q_r* − ε q_d*.
// Screw form: q̂ = cos(θ̂/2) + ŝ sin(θ̂/2), θ̂ = θ + ε d, ŝ = l + ε m (Kavan et al. 2008 §3):
// a rotation by θ about the line with direction l and moment m = p × l (p a point on it) and
// a translation d along it.
// ScLERP(a, b, s) = a (a* b)ˢ (Kavan et al. 2008 eq. 3): computed as the SE(3) exponential of
// s times the logarithm of a* b (se3_exponential.hpp), which is the same one-parameter screw
// motion (θ → sθ, d → s d, same l and m) without the division by sin(θ/2) that the screw
// parameters need near θ = 0. DLB(w, q̂) = Σ wᵢ q̂ᵢ / |Σ wᵢ q̂ᵢ| (Kavan et al. 2008 eq. 4), each
// q̂ᵢ with the sign of the first's hemisphere (shortest path).

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"
#include "hamilton/rigid_transform.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/se3_exponential.hpp"

namespace hamilton {

/// A dual number a + ε b (ε² = 0): the norm of a dual quaternion.
template <class T>
struct DualNumber {
  T real;  ///< a
  T dual;  ///< b
};

/// The dual quaternion q̂ = q_r + ε q_d. Two Quaternion<T> (real first), 8 scalars, trivially
/// copyable; default: the identity 1 + ε 0. Any q̂ has the algebra; the rigid-transform
/// functions need a unit one (normalized()).
template <class T>
class DualQuaternion {
 public:
  /// The scalar type.
  using Scalar = T;

  /// The identity 1 + ε 0.
  constexpr DualQuaternion() noexcept : r_(), d_(T(0), T(0), T(0), T(0)) {}

  /// q̂ = real + ε dual.
  /// @param real the real part q_r
  /// @param dual the dual part q_d
  template <class R, class D>
  constexpr DualQuaternion(const QuaternionBase<R>& real, const QuaternionBase<D>& dual) noexcept
      : r_(real), d_(dual) {}

  /// The identity 1 + ε 0.
  /// @return the identity
  [[nodiscard]] static constexpr DualQuaternion identity() noexcept { return DualQuaternion(); }

  /// The real part q_r (the rotation of a unit q̂).
  /// @return q_r
  [[nodiscard]] constexpr const Quaternion<T>& real() const noexcept { return r_; }
  /// The real part q_r, writable.
  /// @return q_r
  [[nodiscard]] constexpr Quaternion<T>& real() noexcept { return r_; }
  /// The dual part q_d (½ t q_r for a unit q̂).
  /// @return q_d
  [[nodiscard]] constexpr const Quaternion<T>& dual() const noexcept { return d_; }
  /// The dual part q_d, writable.
  /// @return q_d
  [[nodiscard]] constexpr Quaternion<T>& dual() noexcept { return d_; }

  /// Quaternion conjugate q̂* = q_r* + ε q_d*; (â b̂)* = b̂* â*. For a unit q̂ this is the inverse.
  /// @return q̂*
  [[nodiscard]] constexpr DualQuaternion quaternion_conjugate() const noexcept {
    return DualQuaternion(r_.conjugate(), d_.conjugate());
  }
  /// Dual conjugate q̂̄ = q_r − ε q_d.
  /// @return q̂̄
  [[nodiscard]] constexpr DualQuaternion dual_conjugate() const noexcept { return DualQuaternion(r_, -d_); }
  /// Combined conjugate q̂̄* = q_r* − ε q_d*; for a unit q̂, q̂ (1 + ε p⃗) q̂̄* = 1 + ε (R p + t).
  /// @return q̂̄*
  [[nodiscard]] constexpr DualQuaternion combined_conjugate() const noexcept {
    return DualQuaternion(r_.conjugate(), -d_.conjugate());
  }

  /// q̂ q̂* = |q_r|² + ε 2 q_r · q_d, a dual number (its dual part is 0 for a unit q̂).
  /// @return the squared norm
  [[nodiscard]] constexpr DualNumber<T> squared_norm() const noexcept {
    return {r_.squared_norm(), T(2) * r_.dot(d_)};
  }

  /// |q̂| = |q_r| + ε (q_r · q_d)/|q_r| (Kavan et al. 2008 §3). Zero real part: dual part NaN.
  /// @return the norm
  [[nodiscard]] DualNumber<T> norm() const noexcept {
    const T n = r_.norm();
    return {n, r_.dot(d_) / n};
  }

  /// The inverse q̂⁻¹ = q_r⁻¹ − ε q_r⁻¹ q_d q_r⁻¹, so that q̂ q̂⁻¹ = 1. Exists iff q_r ≠ 0;
  /// zero or NaN real part: all-NaN. For a unit q̂ prefer quaternion_conjugate().
  /// @return q̂⁻¹
  [[nodiscard]] constexpr DualQuaternion inverse() const noexcept {
    const Quaternion<T> ri = r_.inverse();
    return DualQuaternion(ri, -(ri * d_ * ri));
  }

  /// The unit dual quaternion q̂/|q̂|: q_r/|q_r| + ε (q_d/|q_r| − q_r (q_r · q_d)/|q_r|³), with
  /// |q_r| = 1 and q_r · q_d = 0 to rounding (the nearest rigid transform's dual quaternion).
  /// Zero or NaN real part: all-NaN.
  /// @return the normalised dual quaternion
  [[nodiscard]] DualQuaternion normalized() const noexcept {
    const T n2 = r_.squared_norm();
    const T inv = T(1) / sqrt_(n2);
    const Quaternion<T> r = r_ * inv;
    return DualQuaternion(r, d_ * inv - r * (r_.dot(d_) * inv * inv));
  }

  /// Normalises in place (as normalized()).
  void normalize() noexcept { *this = normalized(); }

  /// The same dual quaternion with another scalar type.
  /// @return the converted dual quaternion
  template <class NewScalar>
  [[nodiscard]] constexpr DualQuaternion<NewScalar> cast() const noexcept {
    return DualQuaternion<NewScalar>(r_.template cast<NewScalar>(), d_.template cast<NewScalar>());
  }

 private:
  static T sqrt_(const T& x) noexcept {
    using std::sqrt;
    return sqrt(x);
  }
  Quaternion<T> r_;
  Quaternion<T> d_;
};

/// The dual-quaternion product (a_r b_r) + ε (a_r b_d + a_d b_r): composition T_ac = T_ab T_bc.
/// @param a left factor
/// @param b right factor
/// @return a b
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
  return DualQuaternion<T>(a.real() * b.real(), a.real() * b.dual() + a.dual() * b.real());
}
/// Sum (a_r + b_r) + ε (a_d + b_d).
/// @param a first term
/// @param b second term
/// @return a + b
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator+(const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
  return DualQuaternion<T>(a.real() + b.real(), a.dual() + b.dual());
}
/// Difference (a_r − b_r) + ε (a_d − b_d).
/// @param a first term
/// @param b second term
/// @return a − b
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator-(const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
  return DualQuaternion<T>(a.real() - b.real(), a.dual() - b.dual());
}
/// Negation −q̂ (the same rigid transform).
/// @param a the dual quaternion
/// @return −a
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator-(const DualQuaternion<T>& a) noexcept {
  return DualQuaternion<T>(-a.real(), -a.dual());
}
/// Real scalar multiple s q̂.
/// @param s the scalar
/// @param a the dual quaternion
/// @return s a
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(const T& s, const DualQuaternion<T>& a) noexcept {
  return DualQuaternion<T>(a.real() * s, a.dual() * s);
}
/// Real scalar multiple q̂ s.
/// @param a the dual quaternion
/// @param s the scalar
/// @return a s
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(const DualQuaternion<T>& a, const T& s) noexcept {
  return s * a;
}
/// Exact equality of all 8 coefficients (q̂ ≠ −q̂ although the transform is the same).
/// @param a first
/// @param b second
/// @return true when every coefficient is equal
template <class T>
[[nodiscard]] constexpr bool operator==(const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
  return a.real() == b.real() && a.dual() == b.dual();
}
/// Negation of operator==.
/// @param a first
/// @param b second
/// @return !(a == b)
template <class T>
[[nodiscard]] constexpr bool operator!=(const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
  return !(a == b);
}

/// True when q̂ is a unit dual quaternion within tol: | |q_r|² − 1 | ≤ tol and |q_r · q_d| ≤ tol.
/// @param q the dual quaternion
/// @param tol the tolerance
/// @return false for NaN
template <class T>
[[nodiscard]] bool is_unit(const DualQuaternion<T>& q, const T& tol = Eigen::NumTraits<T>::dummy_precision()) noexcept {
  using std::abs;
  return abs(q.real().squared_norm() - T(1)) <= tol && abs(q.real().dot(q.dual())) <= tol;
}

/// The unit dual quaternion of a rigid transform: (q, ½ t q), t as the pure quaternion 0 + t⃗.
/// Its real part is q as stored (sign kept).
/// @param T the transform (unit rotation)
/// @return q̂ with to_rigid_transform(q̂) = T to rounding
template <class A>
[[nodiscard]] inline DualQuaternion<typename A::Scalar> from_rigid_transform(const RigidTransformBase<A>& T) noexcept {
  using S = typename A::Scalar;
  const Quaternion<S> q = T.rotation();
  return DualQuaternion<S>(q, Quaternion<S>::pure(T.translation()) * q * S(0.5));
}

/// The rigid transform of a unit dual quaternion: (q_r, vec(2 q_d q_r*)). For a non-unit q̂ the
/// result is not a rigid transform (normalise first); zero real part: t = 0 and a zero
/// rotation. NaN propagates.
/// @param q the unit dual quaternion
/// @return T = (q_r, t)
template <class T>
[[nodiscard]] inline RigidTransform<T> to_rigid_transform(const DualQuaternion<T>& q) noexcept {
  const Quaternion<T> t = q.dual() * q.real().conjugate();
  return RigidTransform<T>(q.real(), Vector3<T>(T(2) * t.x(), T(2) * t.y(), T(2) * t.z()));
}

/// The point p moved by a unit q̂: R(q_r) p + t, i.e. the dual part of q̂ (1 + ε p⃗) q̂̄*
/// (Kavan et al. 2008 §3), evaluated as transform(to_rigid_transform(q̂), p).
/// @param q the unit dual quaternion
/// @param p the point
/// @return the moved point
template <class T, class VectorDerived>
[[nodiscard]] inline Vector3<T> transform(const DualQuaternion<T>& q, const Eigen::MatrixBase<VectorDerived>& p) noexcept {
  return transform(to_rigid_transform(q), p);
}

/// The screw parameters of a rigid motion (Kavan et al. 2008 §3; Chasles): rotation by `angle`
/// about the line with unit direction `axis` and moment `moment` (= p × axis for any point p on
/// the line, so the closest point to the origin is axis × moment), and translation `pitch`
/// along it. Here "pitch" is that translation d (a length), the dual part of the dual angle
/// θ̂ = θ + ε d; the classical pitch of screw theory is d/θ.
template <class T>
struct ScrewParameters {
  Vector3<T> axis;    ///< l, unit direction of the screw axis
  Vector3<T> moment;  ///< m = p × l, p any point on the axis (m ⟂ l)
  T angle;            ///< θ ∈ [0, π], radians, right-handed about l
  T pitch;            ///< d, translation along l
};

/// The screw parameters of a unit q̂ (θ ∈ [0, π]: q̂ is first given w ≥ 0, so q̂ and −q̂ give the
/// same screw). With q_r = (cos(θ/2), l sin(θ/2)) and t = vec(2 q_d q_r*): d = l · t and the
/// point on the axis closest to the origin p = ½ (t⊥ + cot(θ/2) l × t⊥), t⊥ = t − d l, m = p × l.
/// Pure translation (q_r's vector part zero or underflowing): θ = 0, l = t/|t|, d = |t|, m = 0;
/// the identity gives l = +x, d = 0. The axis is ill-conditioned near θ = 0 with t⊥ ≠ 0 (it
/// moves off to infinity as θ → 0, |p| ≈ |t⊥|/θ): that is the geometry, not the method.
/// Non-unit q̂: meaningless (normalise first). NaN or Inf anywhere: all-NaN.
/// @param q the unit dual quaternion
/// @return axis, moment, angle, pitch
template <class T>
[[nodiscard]] inline ScrewParameters<T> to_screw(const DualQuaternion<T>& q) noexcept {
  using std::atan2;
  using std::sqrt;
  const RigidTransform<T> X = to_rigid_transform(q.real().w() < T(0) ? -q : q);
  const QuaternionMap<const T> r = X.rotation();
  const Vector3<T> t = X.translation();
  if (!is_finite(r) || !detail::all_finite(t)) {
    const T nan = detail::quiet_nan<T>();
    return {Vector3<T>::Constant(nan), Vector3<T>::Constant(nan), nan, nan};
  }
  const T nv2 = detail::vec_squared_norm(r);
  if (!(nv2 >= std::numeric_limits<T>::min())) {
    const T nt = t.norm();
    const Vector3<T> l = nt > T(0) ? Vector3<T>(t / nt) : Vector3<T>::UnitX();
    return {l, Vector3<T>::Zero(), T(0), nt};
  }
  const T nv = sqrt(nv2);
  const Vector3<T> l(r.x() / nv, r.y() / nv, r.z() / nv);
  const T angle = T(2) * atan2(nv, r.w());
  const T d = l.dot(t);
  const Vector3<T> t_perp = t - d * l;
  const Vector3<T> p = (t_perp + (r.w() / nv) * l.cross(t_perp)) / T(2);
  return {l, p.cross(l), angle, d};
}

/// The unit dual quaternion of a screw (Kavan et al. 2008 §3):
///   q_r = (cos(θ/2), sin(θ/2) l),   q_d = (−(d/2) sin(θ/2), sin(θ/2) m + (d/2) cos(θ/2) l).
/// l must be unit and m ⟂ l (as to_screw returns); otherwise the result is not unit.
/// @param s the screw parameters
/// @return the unit dual quaternion
template <class T>
[[nodiscard]] inline DualQuaternion<T> from_screw(const ScrewParameters<T>& s) noexcept {
  using std::cos;
  using std::sin;
  const T c = cos(s.angle / T(2)), sn = sin(s.angle / T(2)), h = s.pitch / T(2);
  return DualQuaternion<T>(Quaternion<T>(c, sn * s.axis),
                           Quaternion<T>(-h * sn, Vector3<T>(sn * s.moment + (h * c) * s.axis)));
}

/// Screw linear interpolation a (a* b)ˢ of unit dual quaternions (Kavan et al. 2008 eq. 3) on
/// the shortest path (b is taken with the sign of a's hemisphere): the motion at constant
/// speed about and along one screw axis. Evaluated as from_rigid_transform(sclerp(A, B, s)) on
/// the transforms (a exp(s log(a⁻¹ b)) in SE(3), the same screw motion), accurate for any
/// relative angle including 0. The ends are exact: s = 0 returns a, and s = 1 returns b, or −b
/// when b's real part lies in the other hemisphere from a's (the shortest path's end: the same
/// transform). Unit inputs; NaN propagates.
/// @param a the dual quaternion at s = 0
/// @param b the dual quaternion at s = 1
/// @param s the interpolation parameter
/// @return the interpolated unit dual quaternion
template <class T>
[[nodiscard]] inline DualQuaternion<T> sclerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                              const T& s) noexcept {
  if constexpr (std::is_floating_point_v<T>) {  // not for autodiff scalars: d/ds must survive at the ends
    if (s == T(0)) return a;
    if (s == T(1)) return a.real().dot(b.real()) < T(0) ? -b : b;
  }
  return from_rigid_transform(sclerp(to_rigid_transform(a), to_rigid_transform(b), s));
}

/// Dual-quaternion linear blending (DLB, Kavan et al. 2008 eq. 4): Σ wᵢ σᵢ q̂ᵢ normalised, σᵢ = ±1
/// so that every real part lies in the hemisphere of the first (q_r,0 · σᵢ q_r,i ≥ 0): shortest
/// path, and the sign of the inputs does not matter. The weights need not sum to 1 (only their
/// ratios matter; negative weights are allowed but not meaningful for skinning). A single input
/// with w > 0 gives that q̂ back (normalised). No allocation.
/// Bad input: n = 0, all weights 0 or a cancelling blend: all-NaN (zero real part); NaN: NaN.
/// @param q pointer to n unit dual quaternions
/// @param w pointer to n weights
/// @param n the count
/// @return the blended unit dual quaternion
template <class T>
[[nodiscard]] inline DualQuaternion<T> dlb(const DualQuaternion<T>* q, const T* w, std::size_t n) noexcept {
  DualQuaternion<T> sum(Quaternion<T>::zero(), Quaternion<T>::zero());
  if (n == 0) return sum.normalized();
  const Quaternion<T>& pivot = q[0].real();
  for (std::size_t i = 0; i < n; ++i) {
    const T sw = pivot.dot(q[i].real()) < T(0) ? T(-w[i]) : w[i];
    sum = sum + sw * q[i];
  }
  return sum.normalized();
}

/// dlb over two vectors of the same length (no copy, no allocation).
/// @param q the unit dual quaternions
/// @param w the weights (w.size() == q.size())
/// @return the blended unit dual quaternion
template <class T>
[[nodiscard]] inline DualQuaternion<T> dlb(const std::vector<DualQuaternion<T>>& q, const std::vector<T>& w) noexcept {
  eigen_assert(q.size() == w.size());
  return dlb(q.data(), w.data(), q.size() < w.size() ? q.size() : w.size());
}

}  // namespace hamilton
