#pragma once
// The quaternion type and its algebra (lecture sections 2.8.1, 2.7.2, 2.7.3).
//
// Conventions (docs/conventions.md, README "Conventions"):
//   * Hamilton algebra: i² = j² = k² = ijk = −1, hence ij = k, jk = i, ki = j.
//   * Scalar first, w x y z, in memory and in every constructor:
//     Quaternion<T>(w, x, y, z) is q = w + x i + y j + z k (the lecture's q₀ + q₁i + q₂j + q₃k).
//   * Quaternion<T>(s, v) is the scalar–vector sum s + v⃗.
//
// One implementation of the algebra, QuaternionBase<Derived>, is shared by the owning
// Quaternion<T> (four scalars by value) and QuaternionMap<T> (a view over caller memory,
// quaternion_map.hpp). Every operation returns an owning Quaternion<T>.
//
// Bad input (README "Bad input"): nothing here branches or throws. Operations that divide by
// the norm (normalized, inverse, operator/, left_divide) return all-NaN for a zero quaternion
// and for a NaN component, so the problem propagates visibly instead of producing a plausible
// wrong attitude. A ±Inf component makes normalized() and inverse() NaN at that component and
// ±0 elsewhere (Inf/Inf and finite/Inf): not finite, and all-NaN after any product; dividing
// by such a q gives all-NaN. checked_normalized / checked_inverse return std::nullopt instead.
// Squared norms overflow for |q| > sqrt(max()) (≈1.3e154 double, ≈1.8e19 float) although every
// component is finite: normalized() and inverse() then silently return ±0 in every component.
// For |q| < sqrt(min()) (≈1.5e-154 double, ≈1.1e-19 float) |q|² is subnormal (inaccurate
// results) or zero (±Inf/NaN). The checked variants report both ranges.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include <Eigen/Core>

/// hamilton: header-only quaternions for robot code. Hamilton algebra (ij = k), scalar first
/// (w x y z) everywhere, active rotations q v q*, q_ab maps frame b to frame a, body rates
/// q̇ = ½ q ⊗ ω_b, radians (docs/conventions.md). Internals are in hamilton::detail.
namespace hamilton {

template <class T>
class Quaternion;
template <class T>
class QuaternionMap;

// Run-time fast path for the float product (GCC/Clang vector extensions: SSE on x86, NEON on
// ARM). Neither compiler vectorises the scalar product formula well for float at -O2 (x86-64:
// GCC 12 emits 48 instructions, Clang 14 39; this form 25-26, Eigen's SSE product 19-23), and
// the product is the inner operation of every attitude update. It is the column form
//   p q = p₀ (q₀, q₁, q₂, q₃) + p₁ (−q₁, q₀, −q₃, q₂) + p₂ (−q₂, q₃, q₀, −q₁) + p₃ (−q₃, −q₂, q₁, q₀),
// summed pairwise, (p₀·a + p₁·b) + (p₂·c + p₃·d), for a shorter dependency chain. Rounding
// contract: each component is a four-term sum of exact-sign products with three roundings, as in
// the scalar formula, but associated differently, so the float product is NOT bit for bit the
// scalar formula: both are within γ₃|p||q| (3.0e-7 relative) of the exact product
// (tests/test_algebra.cpp measures the error). Constant evaluation and every other scalar type
// take the scalar formula. For double the compilers' scalar product is within ~15% of Eigen's
// SSE2 one and a two-lane version gained nothing. The conjugate, inverse, normalized() and
// division by a scalar are plain scalar code for every type (a four-lane form read the operand
// through memory, a store-forwarding stall when it had just been computed lane by lane).
// HAMILTON_NO_SIMD disables the fast path.
#if !defined(HAMILTON_NO_SIMD) && (defined(__GNUC__) || defined(__clang__)) && defined(__has_builtin) && \
    (defined(__SSE2__) || defined(__ARM_NEON))
#if __has_builtin(__builtin_is_constant_evaluated) && __has_builtin(__builtin_shufflevector)
#define HAMILTON_SIMD_FLOAT 1
#endif
#endif

#if defined(HAMILTON_SIMD_FLOAT)
namespace detail {
typedef float Float4 __attribute__((vector_size(16)));
typedef std::uint32_t Uint4 __attribute__((vector_size(16)));

/// v with the sign bits in `mask` flipped: exact negation of the selected lanes.
[[nodiscard]] inline Float4 flip_signs(Float4 v, Uint4 mask) noexcept {
  Uint4 bits;
  std::memcpy(&bits, &v, sizeof bits);
  bits ^= mask;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// out = p q for four floats at p, q and out (w x y z, any alignment; out may alias p or q).
inline void product_float4(const float* p, const float* q, float* out) noexcept {
  constexpr std::uint32_t s = 0x80000000u;  // the sign bit
  Float4 a, pv;
  std::memcpy(&a, q, sizeof a);
  std::memcpy(&pv, p, sizeof pv);
  const Float4 b = flip_signs(__builtin_shufflevector(a, a, 1, 0, 3, 2), Uint4{s, 0, s, 0});  // (−q₁, q₀, −q₃, q₂)
  const Float4 c = flip_signs(__builtin_shufflevector(a, a, 2, 3, 0, 1), Uint4{s, 0, 0, s});  // (−q₂, q₃, q₀, −q₁)
  const Float4 d = flip_signs(__builtin_shufflevector(a, a, 3, 2, 1, 0), Uint4{s, s, 0, 0});  // (−q₃, −q₂, q₁, q₀)
  // The broadcasts of p₀..p₃ come from one vector load (fewer instructions than four scalar loads).
  const Float4 p0 = __builtin_shufflevector(pv, pv, 0, 0, 0, 0), p1 = __builtin_shufflevector(pv, pv, 1, 1, 1, 1);
  const Float4 p2 = __builtin_shufflevector(pv, pv, 2, 2, 2, 2), p3 = __builtin_shufflevector(pv, pv, 3, 3, 3, 3);
  // Summed pairwise, not left to right: three dependent operations (mul, add, add) instead of
  // four on a chain q ← q ⊗ d. Not bit-identical to the scalar formula; the same error bound.
  const Float4 r = (p0 * a + p1 * b) + (p2 * c + p3 * d);
  std::memcpy(out, &r, sizeof r);
}

}  // namespace detail
#endif

namespace detail {
/// The smallest positive normal number of T's real type (0 for a scalar without a
/// std::numeric_limits specialisation): below it a square loses accuracy or underflows.
template <class T>
constexpr T smallest_normal() noexcept {
  using Real = typename Eigen::NumTraits<T>::Real;
  if constexpr (std::numeric_limits<Real>::is_specialized) {
    return T(std::numeric_limits<Real>::min());
  } else {
    return T(0);
  }
}

/// The largest finite number of T's real type (Eigen's NumTraits<T>::highest()).
template <class T>
constexpr T largest_finite() noexcept {
  return T(Eigen::NumTraits<T>::highest());
}

/// True for a positive, normal, finite s (false for NaN): a squared norm that can be used as is.
template <class T>
constexpr bool in_normal_range(const T& s) noexcept {
  return s >= smallest_normal<T>() && s <= largest_finite<T>();
}

/// |x| by comparison (constexpr, and the same for every scalar).
template <class T>
constexpr T magnitude(const T& x) noexcept {
  return x < T(0) ? T(-x) : x;
}

/// max(|a|, |b|, |c|, |d|) for finite arguments (a NaN argument is not reported reliably).
template <class T>
constexpr T max_magnitude(const T& a, const T& b, const T& c, const T& d) noexcept {
  T m = magnitude(a);
  if (magnitude(b) > m) m = magnitude(b);
  if (magnitude(c) > m) m = magnitude(c);
  if (magnitude(d) > m) m = magnitude(d);
  return m;
}

/// x ↦ x / 2^e with 2^e ≤ m < 2^(e+1) for floating-point T (exact unless the result is
/// subnormal), x ↦ x / m for other scalars (autodiff Jets). Scaling by a power of two keeps
/// ratios exact, which is what the scale-free functions rely on; for a finite m > 0 the scaled
/// m is in [1, 2).
template <class T>
struct Rescale {
  T m;    ///< the scale
  int e;  ///< its binary exponent (floating-point T)
  /// x scaled down by m (see the struct).
  T operator()(const T& x) const noexcept {
    using std::ldexp;
    if constexpr (std::is_floating_point_v<T>) {
      return ldexp(x, -e);
    } else {
      return x / m;
    }
  }
  /// x scaled back up: the inverse of operator().
  T up(const T& x) const noexcept {
    using std::ldexp;
    if constexpr (std::is_floating_point_v<T>) {
      return ldexp(x, e);
    } else {
      return x * m;
    }
  }
  /// The natural logarithm of the scale: e ln 2 (floating-point T) or ln m.
  T log_scale() const noexcept {
    using std::log;
    if constexpr (std::is_floating_point_v<T>) {
      return T(e) * log(T(2));
    } else {
      return log(m);
    }
  }
};

/// The Rescale for a finite m > 0.
template <class T>
Rescale<T> rescale_by(const T& m) noexcept {
  using std::ilogb;
  if constexpr (std::is_floating_point_v<T>) {
    return Rescale<T>{m, ilogb(m)};
  } else {
    return Rescale<T>{m, 0};
  }
}

template <class Derived>
struct QuaternionTraits;

// Each storage says its scalar, whether it is writable, and whether it stores w first (w x y z,
// kScalarFirst) or last (x y z w, QuaternionMapXyzw in quaternion_map.hpp).
template <class T>
struct QuaternionTraits<Quaternion<T>> {
  using Scalar = T;
  static constexpr bool kWritable = true;
  static constexpr bool kScalarFirst = true;
};

template <class T>
struct QuaternionTraits<QuaternionMap<T>> {
  using Scalar = std::remove_const_t<T>;
  static constexpr bool kWritable = !std::is_const_v<T>;
  static constexpr bool kScalarFirst = true;
};

/// Scalars hamilton accepts: not integers (Eigen::NumTraits<T>::IsInteger is false), so float,
/// double, long double, ceres::Jet and other NumTraits-enabled floating types.
template <class T>
inline constexpr bool kIsFloatingScalar = !Eigen::NumTraits<T>::IsInteger;

/// True when A and B are two different built-in floating types (float and double, …): the
/// mixes that hamilton rejects with "mixed scalar types" where one argument is a plain scalar.
/// Integers (literals such as 0) and autodiff scalars mixed with their constants are allowed.
template <class A, class B>
inline constexpr bool mixes_floating_types_v =
    std::is_floating_point_v<A> && std::is_floating_point_v<B> && !std::is_same_v<A, B>;
}  // namespace detail

namespace detail {
/// (c₀, ±c₁, ±c₂, ±c₃) / s for the four coefficients at c, as a Q (the vector part negated when
/// `conjugate`): the divisions of inverse(), normalized() and division by a scalar.
template <class Q, class S>
[[nodiscard]] constexpr Q divided(const S* c, const S& s, bool conjugate) noexcept {
  // Scalar divisions for every type: the compilers pair or vectorise them where it pays, and
  // operands held in registers stay there.
  return conjugate ? Q(c[0] / s, -c[1] / s, -c[2] / s, -c[3] / s) : Q(c[0] / s, c[1] / s, c[2] / s, c[3] / s);
}
}  // namespace detail

/// The algebra of a quaternion q = w + x i + y j + z k, written once for every storage.
/// Derived provides data(): a pointer to four scalars, in w x y z order (Quaternion,
/// QuaternionMap) or x y z w order (QuaternionMapXyzw), as detail::QuaternionTraits says; the
/// coefficients are only ever read through w(), x(), y(), z(), so the algebra is the same.
template <class Derived>
class QuaternionBase {
 public:
  /// The scalar type of the four coefficients.
  using Scalar = typename detail::QuaternionTraits<Derived>::Scalar;
  /// The owning quaternion type that every operation returns.
  using PlainObject = Quaternion<Scalar>;
  /// True unless the storage is read-only (QuaternionMap<const T>).
  static constexpr bool kWritable = detail::QuaternionTraits<Derived>::kWritable;
  /// True when the storage holds w first (w x y z); false for x y z w storage.
  static constexpr bool kScalarFirst = detail::QuaternionTraits<Derived>::kScalarFirst;
  static_assert(detail::kIsFloatingScalar<Scalar>,
                "hamilton: the scalar type must be floating-point (float, double, long double, ceres::Jet), "
                "not an integer; use Quaternion<double>(1, 0, 0, 0) or 1.0 literals");

  // --- Coefficients, w x y z -------------------------------------------------------------
  /// @return the scalar part w (q₀).
  [[nodiscard]] constexpr const Scalar& w() const noexcept { return derived().data()[kW]; }
  /// @return the i coefficient x (q₁).
  [[nodiscard]] constexpr const Scalar& x() const noexcept { return derived().data()[kV]; }
  /// @return the j coefficient y (q₂).
  [[nodiscard]] constexpr const Scalar& y() const noexcept { return derived().data()[kV + 1]; }
  /// @return the k coefficient z (q₃).
  [[nodiscard]] constexpr const Scalar& z() const noexcept { return derived().data()[kV + 2]; }
  /// @return the scalar part w, writable (read-only through QuaternionMap<const T>).
  [[nodiscard]] constexpr decltype(auto) w() noexcept { return derived().data()[kW]; }
  /// @return the i coefficient x, writable (read-only through QuaternionMap<const T>).
  [[nodiscard]] constexpr decltype(auto) x() noexcept { return derived().data()[kV]; }
  /// @return the j coefficient y, writable (read-only through QuaternionMap<const T>).
  [[nodiscard]] constexpr decltype(auto) y() noexcept { return derived().data()[kV + 1]; }
  /// @return the k coefficient z, writable (read-only through QuaternionMap<const T>).
  [[nodiscard]] constexpr decltype(auto) z() noexcept { return derived().data()[kV + 2]; }

  /// The vector part q⃗ = (x, y, z) as an Eigen view (writable unless the storage is const).
  /// @return a read-only Eigen map of x, y, z.
  [[nodiscard]] Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>> vec() const noexcept {
    return Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>>(derived().data() + kV);
  }
  /// The vector part q⃗ = (x, y, z) as an Eigen view, writable unless the storage is const.
  /// @return an Eigen map of x, y, z (writable unless the storage is const).
  [[nodiscard]] auto vec() noexcept { return Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 3, 1>>>(derived().data() + kV); }

  /// The four coefficients (w, x, y, z) as an Eigen view. Note: w first, unlike Eigen::Quaternion::coeffs().
  /// For x y z w storage (QuaternionMapXyzw) this is a read-only copy in w x y z order.
  /// @return a read-only Eigen map of (w, x, y, z), or a copy for x y z w storage.
  [[nodiscard]] std::conditional_t<kScalarFirst, Eigen::Map<const Eigen::Matrix<Scalar, 4, 1>>,
                                   const Eigen::Matrix<Scalar, 4, 1>>
  coeffs() const noexcept {
    if constexpr (kScalarFirst) {
      return Eigen::Map<const Eigen::Matrix<Scalar, 4, 1>>(derived().data());
    } else {
      return Eigen::Matrix<Scalar, 4, 1>(w(), x(), y(), z());
    }
  }
  /// The four coefficients (w, x, y, z) as an Eigen view, writable unless the storage is const.
  /// For x y z w storage (QuaternionMapXyzw) a read-only copy in w x y z order (assigning to it
  /// does not compile; write through w() x() y() z() or assign a quaternion).
  /// @return an Eigen map of (w, x, y, z), or a read-only copy for x y z w storage.
  [[nodiscard]] std::conditional_t<kScalarFirst,
                                   Eigen::Map<std::conditional_t<kWritable, Eigen::Matrix<Scalar, 4, 1>,
                                                                 const Eigen::Matrix<Scalar, 4, 1>>>,
                                   const Eigen::Matrix<Scalar, 4, 1>>
  coeffs() noexcept {
    if constexpr (kScalarFirst) {
      return Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 4, 1>>>(derived().data());
    } else {
      return Eigen::Matrix<Scalar, 4, 1>(w(), x(), y(), z());
    }
  }

  // --- 2.7.3 Other quaternion operations ------------------------------------------------
  /// p · q = p₀q₀ + p⃗ · q⃗, the Euclidean inner product of the coefficients.
  /// @param q the other quaternion (same scalar type)
  /// @return p₀q₀ + p₁q₁ + p₂q₂ + p₃q₃.
  template <class Other>
  [[nodiscard]] constexpr Scalar dot(const QuaternionBase<Other>& q) const noexcept {
    static_assert(std::is_same_v<Scalar, typename Other::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    return w() * q.w() + x() * q.x() + y() * q.y() + z() * q.z();
  }

  /// |q|² = q · q = q q*.
  /// @return w² + x² + y² + z².
  [[nodiscard]] constexpr Scalar squared_norm() const noexcept { return dot(*this); }

  /// |q| = sqrt(q · q). Overflows to +Inf for |q| > sqrt(numeric_limits<T>::max()).
  /// @return √(w² + x² + y² + z²).
  [[nodiscard]] Scalar norm() const noexcept {
    using std::sqrt;
    return sqrt(squared_norm());
  }

  /// q* = q₀ − q⃗.
  /// @return (w, −x, −y, −z).
  [[nodiscard]] constexpr PlainObject conjugate() const noexcept {
    // Plain negations for every scalar: the compilers emit one xor per lane (or one vector xor)
    // from this, and a value held in registers stays there (a four-lane form read q through
    // memory, which costs a store-forwarding stall when q was just computed lane by lane).
    return PlainObject(w(), -x(), -y(), -z());
  }

  /// q⁻¹ = q* / |q|², so that q q⁻¹ = q⁻¹ q = 1. For a unit quaternion prefer conjugate().
  /// Zero or NaN q: all-NaN; ±Inf component: NaN there, ±0 elsewhere; |q|² overflowing: ±0
  /// (checked_inverse reports all of these).
  /// @return q* / |q|² (all-NaN for a zero quaternion).
  [[nodiscard]] constexpr PlainObject inverse() const noexcept {
    return detail::divided<PlainObject>(wxyz().c, squared_norm(), true);
  }

  /// q / |q|. Zero or NaN q: all-NaN; ±Inf component: NaN there, ±0 elsewhere; |q|²
  /// overflowing: ±0 (checked_normalized reports all of these).
  /// Computed as q · (1/|q|): one division and four multiplications, not four divisions (as
  /// GLM does); each component is within 1 ulp of q/|q| (two roundings instead of one) and the
  /// result is unit to 1.5 ε (tests/test_algebra.cpp). The bad-input results are the same.
  /// @return q / |q| (all-NaN for a zero quaternion).
  [[nodiscard]] PlainObject normalized() const noexcept {
    const Scalar r = Scalar(1) / norm();
    return PlainObject(w() * r, x() * r, y() * r, z() * r);
  }

  /// Normalises in place (same bad-input behaviour as normalized()).
  void normalize() noexcept { derived() = normalized(); }

  /// The same quaternion with another scalar type (static_cast of each coefficient).
  /// @return the quaternion with NewScalar coefficients.
  template <class NewScalar>
  [[nodiscard]] constexpr Quaternion<NewScalar> cast() const noexcept {
    return Quaternion<NewScalar>(static_cast<NewScalar>(w()), static_cast<NewScalar>(x()),
                                 static_cast<NewScalar>(y()), static_cast<NewScalar>(z()));
  }

  /// Coefficient-wise closeness in Eigen's sense: |p − q| ≤ tol · min(|p|, |q|).
  /// This compares quaternions, not rotations: q and −q are far apart here (see same_rotation).
  /// Evaluated after scaling both operands by the same power of two (their largest component
  /// to [1, 2)), so it holds for every finite p, q, however large, small or different in
  /// magnitude. Both zero: true; exactly one zero: false; any NaN or Inf component: false
  /// (also for p = q).
  /// @param q the quaternion to compare with
  /// @param tol the relative tolerance (default: Eigen's dummy_precision, 1e-12 double, 1e-5 float)
  /// @return true when |p − q| ≤ tol · min(|p|, |q|).
  template <class Other>
  [[nodiscard]] bool is_approx(const QuaternionBase<Other>& q,
                 const Scalar& tol = Eigen::NumTraits<Scalar>::dummy_precision()) const noexcept {
    using std::isfinite;
    using std::sqrt;
    const Scalar a[4] = {w(), x(), y(), z()};
    const Scalar b[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int i = 0; i < 4; ++i)
      if (!isfinite(a[i]) || !isfinite(b[i])) return false;
    const Scalar ma = detail::max_magnitude(a[0], a[1], a[2], a[3]);
    const Scalar mb = detail::max_magnitude(b[0], b[1], b[2], b[3]);
    const Scalar m = ma > mb ? ma : mb;
    if (m == Scalar(0)) return true;  // both zero
    const detail::Rescale<Scalar> s = detail::rescale_by(m);
    Scalar d2(0), n2p(0), n2q(0);
    for (int i = 0; i < 4; ++i) {
      const Scalar ai = s(a[i]), bi = s(b[i]);  // |ai|, |bi| < 2: nothing below overflows
      d2 += (ai - bi) * (ai - bi);
      n2p += ai * ai;
      n2q += bi * bi;
    }
    return sqrt(d2) <= tol * sqrt(n2p < n2q ? n2p : n2q);
  }

  // --- In-place arithmetic (writable storage only) ----------------------------------------
  /// In-place sum: this ← this + q (coefficient-wise; writable storage only).
  /// @param q the quaternion to add (same scalar type).
  /// @return this quaternion.
  template <class Other>
  constexpr Derived& operator+=(const QuaternionBase<Other>& q) noexcept {
    return derived() = PlainObject(w() + q.w(), x() + q.x(), y() + q.y(), z() + q.z());
  }
  /// In-place difference: this ← this − q (coefficient-wise; writable storage only).
  /// @param q the quaternion to subtract (same scalar type).
  /// @return this quaternion.
  template <class Other>
  constexpr Derived& operator-=(const QuaternionBase<Other>& q) noexcept {
    return derived() = PlainObject(w() - q.w(), x() - q.x(), y() - q.y(), z() - q.z());
  }
  /// q ← q p (right multiplication, the order of composition q_ac = q_ab ⊗ q_bc).
  /// @param p the right factor (same scalar type; may alias this quaternion).
  /// @return this quaternion.
  template <class Other>
  constexpr Derived& operator*=(const QuaternionBase<Other>& p) noexcept;
  /// In-place scalar multiple: q ← s q.
  /// @param s the scalar factor.
  /// @return this quaternion.
  constexpr Derived& operator*=(const Scalar& s) noexcept {
    return derived() = PlainObject(w() * s, x() * s, y() * s, z() * s);
  }
  /// In-place scalar division: q ← q / s (s = 0 gives IEEE ±Inf/NaN, no check).
  /// @param s the scalar divisor.
  /// @return this quaternion.
  constexpr Derived& operator/=(const Scalar& s) noexcept {
    return derived() = detail::divided<PlainObject>(wxyz().c, s, false);
  }

  /// @return this object as its storage type (CRTP).
  [[nodiscard]] constexpr const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
  /// @return this object as its storage type (CRTP), writable.
  [[nodiscard]] constexpr Derived& derived() noexcept { return static_cast<Derived&>(*this); }

 protected:
  /// @cond HAMILTON_INTERNAL
  template <class M>
  using MaybeConst = std::conditional_t<kWritable, M, const M>;

  // Storage index of w and of x (y, z follow x).
  static constexpr int kW = kScalarFirst ? 0 : 3;
  static constexpr int kV = kScalarFirst ? 1 : 0;

  // The four coefficients in w x y z order, contiguous: the storage itself when it is w first,
  // else a copy (the divisions read them as one array).
  struct Wxyz {
    const Scalar* c;
  };
  struct WxyzCopy {
    Scalar c[4];
  };
  constexpr auto wxyz() const noexcept {
    if constexpr (kScalarFirst) {
      return Wxyz{&w()};
    } else {
      return WxyzCopy{{w(), x(), y(), z()}};
    }
  }

  // Only Quaternion and QuaternionMap derive from this; copying the base alone is meaningless.
  QuaternionBase() = default;
  QuaternionBase(const QuaternionBase&) = default;
  QuaternionBase& operator=(const QuaternionBase&) = default;
  ~QuaternionBase() = default;
  /// @endcond
};

/// The owning quaternion q = w + x i + y j + z k. Four scalars, w first, no padding:
/// sizeof(Quaternion<T>) == 4 * sizeof(T), trivially copyable when T is, never allocates.
/// Not required to be a unit quaternion; functions that need one say so.
template <class T>
class Quaternion : public QuaternionBase<Quaternion<T>> {
 public:
  /// The scalar type of the coefficients (floating-point; integers are rejected).
  using Scalar = T;

  /// The identity 1 + 0i + 0j + 0k (never uninitialised).
  constexpr Quaternion() noexcept : c_{T(1), T(0), T(0), T(0)} {}

  /// q = w + x i + y j + z k, scalar first.
  /// @param w the scalar part
  /// @param x the i coefficient
  /// @param y the j coefficient
  /// @param z the k coefficient
  constexpr Quaternion(const T& w, const T& x, const T& y, const T& z) noexcept : c_{w, x, y, z} {}

  /// The scalar–vector sum q = s + v⃗ (v any Eigen 3-vector expression).
  /// @param s the scalar part
  /// @param v the vector part (any Eigen 3-vector expression)
  template <class VectorDerived>
  Quaternion(const T& s, const Eigen::MatrixBase<VectorDerived>& v) noexcept
      : c_{s, T(v.derived().coeff(0)), T(v.derived().coeff(1)), T(v.derived().coeff(2))} {
    static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: the vector part has 3 components");
  }

  /// Copies any quaternion of the same scalar, e.g. a QuaternionMap.
  /// @param q the quaternion to copy (same scalar type)
  template <class Other>
  constexpr Quaternion(const QuaternionBase<Other>& q) noexcept  // NOLINT(google-explicit-constructor)
      : c_{q.w(), q.x(), q.y(), q.z()} {
    static_assert(std::is_same_v<T, typename Other::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  }

  /// From an Eigen quaternion, reading it by name (Eigen stores x y z w). Explicit on purpose.
  /// @param q the Eigen quaternion (read by name: w(), x(), y(), z())
  template <class EigenDerived>
  explicit Quaternion(const Eigen::QuaternionBase<EigenDerived>& q) noexcept : c_{q.w(), q.x(), q.y(), q.z()} {}

  /// The pure quaternion 0 + v⃗ that "quaternionizes" a vector (lecture 2.7.4).
  /// @param v the 3-vector (any Eigen expression)
  /// @return the pure quaternion (0, v).
  template <class VectorDerived>
  [[nodiscard]] static Quaternion pure(const Eigen::MatrixBase<VectorDerived>& v) noexcept {
    return Quaternion(T(0), v);
  }
  /// @return the identity 1 + 0i + 0j + 0k (the rotation by 0).
  [[nodiscard]] static constexpr Quaternion identity() noexcept { return Quaternion(); }
  /// @return the zero quaternion 0 + 0i + 0j + 0k (not a rotation).
  [[nodiscard]] static constexpr Quaternion zero() noexcept { return Quaternion(T(0), T(0), T(0), T(0)); }
  /// @return the principal imaginary i = (0, 1, 0, 0) (the half turn about x).
  [[nodiscard]] static constexpr Quaternion i() noexcept { return Quaternion(T(0), T(1), T(0), T(0)); }
  /// @return the principal imaginary j = (0, 0, 1, 0) (the half turn about y).
  [[nodiscard]] static constexpr Quaternion j() noexcept { return Quaternion(T(0), T(0), T(1), T(0)); }
  /// @return the principal imaginary k = (0, 0, 0, 1) (the half turn about z).
  [[nodiscard]] static constexpr Quaternion k() noexcept { return Quaternion(T(0), T(0), T(0), T(1)); }

  /// @return pointer to the four coefficients, w x y z.
  [[nodiscard]] constexpr T* data() noexcept { return c_; }
  /// @return pointer to the four coefficients, w x y z (read-only).
  [[nodiscard]] constexpr const T* data() const noexcept { return c_; }

 private:
  T c_[4];
};

/// Deduction guide: `Quaternion q(1.0, 0.0, 0.0, 0.0)` is a Quaternion<double>. Integer arguments
/// deduce an integer scalar, which does not compile (write Quaternion<double>(1, 0, 0, 0) or 1.0 literals).
template <class T>
Quaternion(T, T, T, T) -> Quaternion<T>;

// --- 2.7.2 Quaternion multiplication -----------------------------------------------------


/// The Hamilton product. In the lecture's vector form, for p = p + p⃗ and q = q + q⃗,
///   p q = p q − p⃗ · q⃗ + p q⃗ + q p⃗ + p⃗ × q⃗,
/// which in components is
/// - w = p₀q₀ − p₁q₁ − p₂q₂ − p₃q₃
/// - x = p₀q₁ + p₁q₀ + p₂q₃ − p₃q₂
/// - y = p₀q₂ − p₁q₃ + p₂q₀ + p₃q₁
/// - z = p₀q₃ + p₁q₂ − p₂q₁ + p₃q₀.
/// Associative, distributive, not commutative (p⃗ × q⃗ changes sign).
/// Each component is summed left to right as written; for float, at run time, the four
/// components are computed as four-lane vectors (detail::product_float4) summed pairwise,
/// (p₀q₁ + p₁q₀) + (p₂q₃ − p₃q₂): the same error bound (γ₃|p||q|), not the same bits.
/// @param p the left factor
/// @param q the right factor (same scalar type)
/// @return the Hamilton product p q.
template <class A, class B>
[[nodiscard]] constexpr typename A::PlainObject operator*(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename B::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
#if defined(HAMILTON_SIMD_FLOAT)
  if constexpr (std::is_same_v<typename A::Scalar, float>) {
    if (!__builtin_is_constant_evaluated()) {
      typename A::PlainObject r;
      if constexpr (QuaternionBase<A>::kScalarFirst && QuaternionBase<B>::kScalarFirst) {
        detail::product_float4(&p.w(), &q.w(), r.data());
      } else {  // x y z w storage (QuaternionMapXyzw): the same lanes from a w x y z copy, same bits
        const float pc[4] = {p.w(), p.x(), p.y(), p.z()};
        const float qc[4] = {q.w(), q.x(), q.y(), q.z()};
        detail::product_float4(pc, qc, r.data());
      }
      return r;
    }
  }
#endif
  return typename A::PlainObject(p.w() * q.w() - p.x() * q.x() - p.y() * q.y() - p.z() * q.z(),
                                 p.w() * q.x() + p.x() * q.w() + p.y() * q.z() - p.z() * q.y(),
                                 p.w() * q.y() - p.x() * q.z() + p.y() * q.w() + p.z() * q.x(),
                                 p.w() * q.z() + p.x() * q.y() - p.y() * q.x() + p.z() * q.w());
}

template <class Derived>
template <class Other>
constexpr Derived& QuaternionBase<Derived>::operator*=(const QuaternionBase<Other>& p) noexcept {
  return derived() = *this * p;
}

// --- Addition and scalar multiples (2.7.3) -----------------------------------------------

/// The sum p + q, coefficient-wise (lecture 2.7.3). NaN/Inf propagate.
/// @param p the first quaternion.
/// @param q the second quaternion (same scalar type).
/// @return p + q.
template <class A, class B>
[[nodiscard]] constexpr typename A::PlainObject operator+(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  typename A::PlainObject r(p);
  return r += q;
}

/// The difference p − q, coefficient-wise. NaN/Inf propagate.
/// @param p the first quaternion.
/// @param q the quaternion to subtract (same scalar type).
/// @return p − q.
template <class A, class B>
[[nodiscard]] constexpr typename A::PlainObject operator-(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  typename A::PlainObject r(p);
  return r -= q;
}

/// The negation −q (the same rotation as q: double cover).
/// @param q the quaternion.
/// @return (−w, −x, −y, −z).
template <class A>
[[nodiscard]] constexpr typename A::PlainObject operator-(const QuaternionBase<A>& q) noexcept {
  return typename A::PlainObject(-q.w(), -q.x(), -q.y(), -q.z());
}

/// The scalar multiple q s (= s q: a real scalar commutes with every quaternion).
/// @param q the quaternion.
/// @param s the scalar.
/// @return (s w, s x, s y, s z).
template <class A>
[[nodiscard]] constexpr typename A::PlainObject operator*(const QuaternionBase<A>& q, const typename A::Scalar& s) noexcept {
  typename A::PlainObject r(q);
  return r *= s;
}

/// The scalar multiple s q.
/// @param s the scalar.
/// @param q the quaternion.
/// @return (s w, s x, s y, s z).
template <class A>
[[nodiscard]] constexpr typename A::PlainObject operator*(const typename A::Scalar& s, const QuaternionBase<A>& q) noexcept {
  return q * s;
}

namespace detail {
/// false, but only when instantiated: the condition of a static_assert that names the fix for a
/// call that must not compile (an Eigen or Sophus habit).
template <class...>
inline constexpr bool kRejected = false;
}  // namespace detail

/// `q * v` (Eigen's and Sophus' spelling of a rotation) is not defined here: a quaternion acts on
/// a vector by the sandwich q v q*, which is rotate(q, v). Using it is a compile error whose
/// message names rotate (rotation.hpp) and Quaternion<T>::pure(v), instead of the ~140 lines of
/// Eigen's scalar-product candidates.
/// @return nothing: any use fails to compile.
template <class A, class VectorDerived>
auto operator*(const QuaternionBase<A>&, const Eigen::MatrixBase<VectorDerived>&) noexcept {  // auto: the message comes first
  static_assert(detail::kRejected<A, VectorDerived>,
                "hamilton: q * v is not a rotation; use rotate(q, v) (hamilton/rotation.hpp), or "
                "q * Quaternion<T>::pure(v) for the product with the pure quaternion (0, v)");
}

/// Division by a scalar, q / s (s = 0: IEEE ±Inf/NaN, no check).
/// @param q the quaternion.
/// @param s the scalar divisor.
/// @return (w/s, x/s, y/s, z/s).
template <class A>
[[nodiscard]] constexpr typename A::PlainObject operator/(const QuaternionBase<A>& q, const typename A::Scalar& s) noexcept {
  typename A::PlainObject r(q);
  return r /= s;
}

// --- Division (2.7.3: "that's how you divide a vector by a vector") ----------------------

namespace detail {
/// True when the four components of q are finite, tested on their sum (a sum that overflows
/// reports false too, which only sends the caller to its rescaled path).
template <class A>
[[nodiscard]] constexpr bool finite_sum(const QuaternionBase<A>& q) noexcept {
  using T = typename A::Scalar;
  const T s = (q.w() + q.x()) + (q.y() + q.z());
  return s - s == T(0);
}

/// p / q (right, or left when `left`) with p and q scaled by the power of two that brings q's
/// largest component to [1, 2): the rare path of the divisions, taken when |q|² is not a
/// normal number. Zero or non-finite q: the unscaled formula (all-NaN).
template <class A, class B>
typename A::PlainObject divide_rescaled(const QuaternionBase<A>& p, const QuaternionBase<B>& q, bool left) noexcept {
  using T = typename A::Scalar;
  using Q = typename A::PlainObject;
  const T m = max_magnitude(q.w(), q.x(), q.y(), q.z());
  if (!(m > T(0) && m <= largest_finite<T>())) {
    return left ? Q((q.conjugate() * p) / q.squared_norm()) : Q((p * q.conjugate()) / q.squared_norm());
  }
  const Rescale<T> s = rescale_by(m);
  const Q ps(s(p.w()), s(p.x()), s(p.y()), s(p.z()));
  const Q qs(s(q.w()), s(q.x()), s(q.y()), s(q.z()));
  const T n2 = qs.squared_norm();  // in [1, 16)
  return left ? Q((qs.conjugate() * ps) / n2) : Q((ps * qs.conjugate()) / n2);
}
}  // namespace detail

/// Right division p / q = p q⁻¹ = p q* / |q|², so that (p / q) q = p.
/// When |q|² is not a normal number (|q| above √max ≈ 1.3e154 or below √min ≈ 1.5e-154 in
/// double; 1.8e19 and 1.1e-19 in float), or p q* overflows (|p||q| > max), p and q are first
/// scaled by the same power of two (a well-predicted branch on |q|² and one on the result's
/// finiteness), so the quotient is finite and accurate whenever it is representable; it loses
/// digits only where p q* or the quotient is subnormal.
/// Zero or non-finite q: all-NaN.
/// @param p the dividend
/// @param q the divisor
/// @return p q⁻¹.
template <class A, class B>
[[nodiscard]] constexpr typename A::PlainObject operator/(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  const typename A::Scalar n2 = q.squared_norm();
  if (detail::in_normal_range(n2)) {
    const typename A::PlainObject r = (p * q.conjugate()) / n2;
    if (detail::finite_sum(r)) return r;
  }
  return detail::divide_rescaled(p, q, false);
}

/// Left division q⁻¹ p = q* p / |q|², so that q (left_divide(q, p)) = p.
/// With unit attitudes, left_divide(q_na, q_nb) is the relative rotation q_ab.
/// Range and bad input as operator/ (rescaled when |q|² is not normal; zero or non-finite q:
/// all-NaN).
/// @param q the divisor (applied on the left)
/// @param p the dividend
/// @return q⁻¹ p.
template <class A, class B>
[[nodiscard]] constexpr typename A::PlainObject left_divide(const QuaternionBase<A>& q, const QuaternionBase<B>& p) noexcept {
  const typename A::Scalar n2 = q.squared_norm();
  if (detail::in_normal_range(n2)) {
    const typename A::PlainObject r = (q.conjugate() * p) / n2;
    if (detail::finite_sum(r)) return r;
  }
  return detail::divide_rescaled(p, q, true);
}

// --- Comparison ------------------------------------------------------------------------

/// Exact coefficient equality (so q != −q, and NaN != NaN). For tolerances use is_approx,
/// for rotations same_rotation.
/// @param p the first quaternion
/// @param q the second quaternion
/// @return true when all four coefficients are equal.
template <class A, class B>
[[nodiscard]] constexpr bool operator==(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  return p.w() == q.w() && p.x() == q.x() && p.y() == q.y() && p.z() == q.z();
}

/// Exact coefficient inequality, !(p == q).
/// @param p the first quaternion.
/// @param q the second quaternion.
/// @return true when any coefficient differs (or is NaN).
template <class A, class B>
[[nodiscard]] constexpr bool operator!=(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  return !(p == q);
}

// --- Checks and checked variants --------------------------------------------------------

/// True when all four coefficients are finite.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return true when no coefficient is NaN or ±Inf.
template <class A>
[[nodiscard]] bool is_finite(const QuaternionBase<A>& q) noexcept {
  using std::isfinite;
  return isfinite(q.w()) && isfinite(q.x()) && isfinite(q.y()) && isfinite(q.z());
}

/// True when | |q|² − 1 | ≤ tol. Since |q|² − 1 ≈ 2(|q| − 1), tol bounds twice the norm error.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @param tol the tolerance on | |q|² − 1 | (default: Eigen's dummy_precision)
/// @return true when | |q|² − 1 | ≤ tol.
template <class A>
[[nodiscard]] bool is_unit(const QuaternionBase<A>& q,
             const typename A::Scalar& tol = Eigen::NumTraits<typename A::Scalar>::dummy_precision()) noexcept {
  using std::abs;
  using Scalar = typename A::Scalar;
  return abs(q.squared_norm() - Scalar(1)) <= tol;
}

namespace detail {
/// |q|² is a usable divisor: positive, normal (no underflow to denormal or zero), finite.
/// A scalar without a std::numeric_limits specialisation (whose min() would be a
/// value-initialised 0) gets the weaker test: finite and positive.
template <class A>
[[nodiscard]] bool has_invertible_norm(const QuaternionBase<A>& q) noexcept {
  using std::isfinite;
  using Scalar = typename A::Scalar;
  using Real = typename Eigen::NumTraits<Scalar>::Real;
  const Scalar n2 = q.squared_norm();
  if constexpr (std::numeric_limits<Real>::is_specialized) {
    return isfinite(n2) && n2 >= std::numeric_limits<Real>::min();
  } else {
    return isfinite(n2) && n2 > Scalar(0);
  }
}
}  // namespace detail

/// q / |q|, or std::nullopt when q is zero, non-finite, or its squared norm over/underflows.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return q / |q|, or std::nullopt.
template <class A>
[[nodiscard]] std::optional<typename A::PlainObject> checked_normalized(const QuaternionBase<A>& q) noexcept {
  if (!detail::has_invertible_norm(q)) return std::nullopt;
  return q.normalized();
}

/// q⁻¹, or std::nullopt when q is zero, non-finite, or its squared norm over/underflows.
/// @param q the quaternion (any storage: Quaternion, QuaternionMap, QuaternionMapXyzw)
/// @return q⁻¹, or std::nullopt.
template <class A>
[[nodiscard]] std::optional<typename A::PlainObject> checked_inverse(const QuaternionBase<A>& q) noexcept {
  if (!detail::has_invertible_norm(q)) return std::nullopt;
  return q.inverse();
}

}  // namespace hamilton
