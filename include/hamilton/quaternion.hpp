#pragma once
// The quaternion type and its algebra (lecture sections 2.8.1, 2.7.2, 2.7.3).
//
// Conventions (../DESIGN.md, README "Conventions"):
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

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include <Eigen/Core>

namespace hamilton {

template <class T>
class Quaternion;
template <class T>
class QuaternionMap;

// Run-time fast paths for float (GCC/Clang vector extensions: SSE on x86, NEON on ARM).
// Neither compiler vectorises the scalar product formula well for float (x86-64 -O3: GCC 12
// emits 48 instructions, Clang 14 39; this form 25-26, Eigen's SSE product 19-23), and the
// product is the inner operation of every attitude update. It is the column form of the same
// formula, summed left to right,
//   p q = p₀ (q₀, q₁, q₂, q₃) + p₁ (−q₁, q₀, −q₃, q₂) + p₂ (−q₂, q₃, q₀, −q₁) + p₃ (−q₃, −q₂, q₁, q₀),
// and a − b·c is a + b·(−c) exactly in IEEE arithmetic, so every lane rounds exactly as the
// scalar formula does: the results are bit for bit the same. The conjugate flips three sign
// bits with one xor (3 instructions instead of 13); inverse(), normalized() and division by a
// scalar divide all four lanes at once (Clang 14 otherwise emits two half-used divps). Each lane
// is the same IEEE operation as in the scalar code. Constant evaluation and every other scalar
// type take the scalar formulas. For double the compilers' scalar product is already within
// ~15% of Eigen's SSE2 one and a two-lane version gained nothing. HAMILTON_NO_SIMD disables this.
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
inline Float4 flip_signs(Float4 v, Uint4 mask) noexcept {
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
  const Float4 r = ((p0 * a + p1 * b) + p2 * c) + p3 * d;
  std::memcpy(out, &r, sizeof r);
}

/// out = (q₀, ±q₁, ±q₂, ±q₃) / s lane by lane (the signs flipped when `conjugate`), for four
/// floats at q and out: one four-lane division where the compilers emit two or four.
inline void divide_float4(const float* q, float s, bool conjugate, float* out) noexcept {
  constexpr std::uint32_t m = 0x80000000u;
  Float4 a;
  std::memcpy(&a, q, sizeof a);
  if (conjugate) a = flip_signs(a, Uint4{0, m, m, m});
  a = a / Float4{s, s, s, s};
  std::memcpy(out, &a, sizeof a);
}

/// out = q* (sign bits of x, y, z flipped) for four floats at q and out.
inline void conjugate_float4(const float* q, float* out) noexcept {
  constexpr std::uint32_t s = 0x80000000u;
  Float4 a;
  std::memcpy(&a, q, sizeof a);
  a = flip_signs(a, Uint4{0, s, s, s});
  std::memcpy(out, &a, sizeof a);
}
}  // namespace detail
#endif

namespace detail {
template <class Derived>
struct QuaternionTraits;

template <class T>
struct QuaternionTraits<Quaternion<T>> {
  using Scalar = T;
  static constexpr bool kWritable = true;
};

template <class T>
struct QuaternionTraits<QuaternionMap<T>> {
  using Scalar = std::remove_const_t<T>;
  static constexpr bool kWritable = !std::is_const_v<T>;
};
}  // namespace detail

namespace detail {
/// (c₀, ±c₁, ±c₂, ±c₃) / s for the four coefficients at c, as a Q (the vector part negated when
/// `conjugate`): the divisions of inverse(), normalized() and division by a scalar.
template <class Q, class S>
constexpr Q divided(const S* c, const S& s, bool conjugate) noexcept {
#if defined(HAMILTON_SIMD_FLOAT)
  if constexpr (std::is_same_v<S, float>) {
    if (!__builtin_is_constant_evaluated()) {
      Q r;
      divide_float4(c, s, conjugate, r.data());
      return r;
    }
  }
#endif
  return conjugate ? Q(c[0] / s, -c[1] / s, -c[2] / s, -c[3] / s) : Q(c[0] / s, c[1] / s, c[2] / s, c[3] / s);
}
}  // namespace detail

/// The algebra of a quaternion q = w + x i + y j + z k, written once for every storage.
/// Derived provides data(): a pointer to four scalars in w x y z order.
template <class Derived>
class QuaternionBase {
 public:
  using Scalar = typename detail::QuaternionTraits<Derived>::Scalar;
  /// The owning quaternion type that every operation returns.
  using PlainObject = Quaternion<Scalar>;
  static constexpr bool kWritable = detail::QuaternionTraits<Derived>::kWritable;

  // --- Coefficients, w x y z -------------------------------------------------------------
  constexpr const Scalar& w() const noexcept { return derived().data()[0]; }
  constexpr const Scalar& x() const noexcept { return derived().data()[1]; }
  constexpr const Scalar& y() const noexcept { return derived().data()[2]; }
  constexpr const Scalar& z() const noexcept { return derived().data()[3]; }
  constexpr decltype(auto) w() noexcept { return derived().data()[0]; }
  constexpr decltype(auto) x() noexcept { return derived().data()[1]; }
  constexpr decltype(auto) y() noexcept { return derived().data()[2]; }
  constexpr decltype(auto) z() noexcept { return derived().data()[3]; }

  /// The vector part q⃗ = (x, y, z) as an Eigen view (writable unless the storage is const).
  Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>> vec() const noexcept {
    return Eigen::Map<const Eigen::Matrix<Scalar, 3, 1>>(derived().data() + 1);
  }
  auto vec() noexcept { return Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 3, 1>>>(derived().data() + 1); }

  /// The four coefficients (w, x, y, z) as an Eigen view. Note: w first, unlike Eigen::Quaternion::coeffs().
  Eigen::Map<const Eigen::Matrix<Scalar, 4, 1>> coeffs() const noexcept {
    return Eigen::Map<const Eigen::Matrix<Scalar, 4, 1>>(derived().data());
  }
  auto coeffs() noexcept { return Eigen::Map<MaybeConst<Eigen::Matrix<Scalar, 4, 1>>>(derived().data()); }

  // --- 2.7.3 Other quaternion operations ------------------------------------------------
  /// p · q = p₀q₀ + p⃗ · q⃗, the Euclidean inner product of the coefficients.
  template <class Other>
  constexpr Scalar dot(const QuaternionBase<Other>& q) const noexcept {
    static_assert(std::is_same_v<Scalar, typename Other::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    return w() * q.w() + x() * q.x() + y() * q.y() + z() * q.z();
  }

  /// |q|² = q · q = q q*.
  constexpr Scalar squared_norm() const noexcept { return dot(*this); }

  /// |q| = sqrt(q · q). Overflows to +Inf for |q| > sqrt(numeric_limits<T>::max()).
  Scalar norm() const noexcept {
    using std::sqrt;
    return sqrt(squared_norm());
  }

  /// q* = q₀ − q⃗.
  constexpr PlainObject conjugate() const noexcept {
#if defined(HAMILTON_SIMD_FLOAT)
    if constexpr (std::is_same_v<Scalar, float>) {
      if (!__builtin_is_constant_evaluated()) {
        PlainObject r;
        detail::conjugate_float4(&w(), r.data());
        return r;
      }
    }
#endif
    return PlainObject(w(), -x(), -y(), -z());
  }

  /// q⁻¹ = q* / |q|², so that q q⁻¹ = q⁻¹ q = 1. For a unit quaternion prefer conjugate().
  /// Zero or NaN q: all-NaN; ±Inf component: NaN there, ±0 elsewhere; |q|² overflowing: ±0
  /// (checked_inverse reports all of these).
  constexpr PlainObject inverse() const noexcept {
    return detail::divided<PlainObject>(&w(), squared_norm(), true);
  }

  /// q / |q|. Zero or NaN q: all-NaN; ±Inf component: NaN there, ±0 elsewhere; |q|²
  /// overflowing: ±0 (checked_normalized reports all of these).
  PlainObject normalized() const noexcept {
    return detail::divided<PlainObject>(&w(), norm(), false);
  }

  /// Normalises in place (same bad-input behaviour as normalized()).
  void normalize() noexcept { derived() = normalized(); }

  /// The same quaternion with another scalar type (static_cast of each coefficient).
  template <class NewScalar>
  constexpr Quaternion<NewScalar> cast() const noexcept {
    return Quaternion<NewScalar>(static_cast<NewScalar>(w()), static_cast<NewScalar>(x()),
                                 static_cast<NewScalar>(y()), static_cast<NewScalar>(z()));
  }

  /// Coefficient-wise closeness in Eigen's sense: |p − q| ≤ tol · min(|p|, |q|).
  /// This compares quaternions, not rotations: q and −q are far apart here (see same_rotation).
  template <class Other>
  bool is_approx(const QuaternionBase<Other>& q,
                 const Scalar& tol = Eigen::NumTraits<Scalar>::dummy_precision()) const noexcept {
    using std::sqrt;
    const PlainObject d(w() - q.w(), x() - q.x(), y() - q.y(), z() - q.z());
    const Scalar n2p = squared_norm();
    const Scalar n2q = q.squared_norm();
    return d.squared_norm() <= tol * tol * (n2p < n2q ? n2p : n2q);
  }

  // --- In-place arithmetic (writable storage only) ----------------------------------------
  template <class Other>
  constexpr Derived& operator+=(const QuaternionBase<Other>& q) noexcept {
    return derived() = PlainObject(w() + q.w(), x() + q.x(), y() + q.y(), z() + q.z());
  }
  template <class Other>
  constexpr Derived& operator-=(const QuaternionBase<Other>& q) noexcept {
    return derived() = PlainObject(w() - q.w(), x() - q.x(), y() - q.y(), z() - q.z());
  }
  /// q ← q p (right multiplication, the order of composition q_ac = q_ab ⊗ q_bc).
  template <class Other>
  constexpr Derived& operator*=(const QuaternionBase<Other>& p) noexcept;
  constexpr Derived& operator*=(const Scalar& s) noexcept {
    return derived() = PlainObject(w() * s, x() * s, y() * s, z() * s);
  }
  constexpr Derived& operator/=(const Scalar& s) noexcept {
    return derived() = detail::divided<PlainObject>(&w(), s, false);
  }

  constexpr const Derived& derived() const noexcept { return static_cast<const Derived&>(*this); }
  constexpr Derived& derived() noexcept { return static_cast<Derived&>(*this); }

 protected:
  template <class M>
  using MaybeConst = std::conditional_t<kWritable, M, const M>;

  // Only Quaternion and QuaternionMap derive from this; copying the base alone is meaningless.
  QuaternionBase() = default;
  QuaternionBase(const QuaternionBase&) = default;
  QuaternionBase& operator=(const QuaternionBase&) = default;
  ~QuaternionBase() = default;
};

/// The owning quaternion q = w + x i + y j + z k. Four scalars, w first, no padding:
/// sizeof(Quaternion<T>) == 4 * sizeof(T), trivially copyable when T is, never allocates.
/// Not required to be a unit quaternion; functions that need one say so.
template <class T>
class Quaternion : public QuaternionBase<Quaternion<T>> {
 public:
  using Scalar = T;

  /// The identity 1 + 0i + 0j + 0k (never uninitialised).
  constexpr Quaternion() noexcept : c_{T(1), T(0), T(0), T(0)} {}

  /// q = w + x i + y j + z k, scalar first.
  constexpr Quaternion(const T& w, const T& x, const T& y, const T& z) noexcept : c_{w, x, y, z} {}

  /// The scalar–vector sum q = s + v⃗ (v any Eigen 3-vector expression).
  template <class VectorDerived>
  Quaternion(const T& s, const Eigen::MatrixBase<VectorDerived>& v) noexcept
      : c_{s, T(v.derived().coeff(0)), T(v.derived().coeff(1)), T(v.derived().coeff(2))} {
    static_assert(VectorDerived::SizeAtCompileTime == 3, "hamilton: the vector part has 3 components");
  }

  /// Copies any quaternion of the same scalar, e.g. a QuaternionMap.
  template <class Other>
  constexpr Quaternion(const QuaternionBase<Other>& q) noexcept  // NOLINT(google-explicit-constructor)
      : c_{q.w(), q.x(), q.y(), q.z()} {
    static_assert(std::is_same_v<T, typename Other::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
  }

  /// From an Eigen quaternion, reading it by name (Eigen stores x y z w). Explicit on purpose.
  template <class EigenDerived>
  explicit Quaternion(const Eigen::QuaternionBase<EigenDerived>& q) noexcept : c_{q.w(), q.x(), q.y(), q.z()} {}

  /// The pure quaternion 0 + v⃗ that "quaternionizes" a vector (lecture 2.7.4).
  template <class VectorDerived>
  static Quaternion pure(const Eigen::MatrixBase<VectorDerived>& v) noexcept {
    return Quaternion(T(0), v);
  }
  static constexpr Quaternion identity() noexcept { return Quaternion(); }
  static constexpr Quaternion zero() noexcept { return Quaternion(T(0), T(0), T(0), T(0)); }
  static constexpr Quaternion i() noexcept { return Quaternion(T(0), T(1), T(0), T(0)); }
  static constexpr Quaternion j() noexcept { return Quaternion(T(0), T(0), T(1), T(0)); }
  static constexpr Quaternion k() noexcept { return Quaternion(T(0), T(0), T(0), T(1)); }

  constexpr T* data() noexcept { return c_; }
  constexpr const T* data() const noexcept { return c_; }

 private:
  T c_[4];
};

template <class T>
Quaternion(T, T, T, T) -> Quaternion<T>;

// --- 2.7.2 Quaternion multiplication -----------------------------------------------------


/// The Hamilton product. In the lecture's vector form, for p = p + p⃗ and q = q + q⃗,
///   p q = p q − p⃗ · q⃗ + p q⃗ + q p⃗ + p⃗ × q⃗,
/// which in components is
///   w = p₀q₀ − p₁q₁ − p₂q₂ − p₃q₃
///   x = p₀q₁ + p₁q₀ + p₂q₃ − p₃q₂
///   y = p₀q₂ − p₁q₃ + p₂q₀ + p₃q₁
///   z = p₀q₃ + p₁q₂ − p₂q₁ + p₃q₀.
/// Associative, distributive, not commutative (p⃗ × q⃗ changes sign).
/// Each component is summed left to right as written; for float, at run time, the four
/// components are computed as four-lane vectors (detail::product_float4) with the same
/// operations in the same order, so the result is bit for bit the one of the formula.
template <class A, class B>
constexpr typename A::PlainObject operator*(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  static_assert(std::is_same_v<typename A::Scalar, typename B::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
#if defined(HAMILTON_SIMD_FLOAT)
  if constexpr (std::is_same_v<typename A::Scalar, float>) {
    if (!__builtin_is_constant_evaluated()) {
      typename A::PlainObject r;
      detail::product_float4(&p.w(), &q.w(), r.data());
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

template <class A, class B>
constexpr typename A::PlainObject operator+(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  typename A::PlainObject r(p);
  return r += q;
}

template <class A, class B>
constexpr typename A::PlainObject operator-(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  typename A::PlainObject r(p);
  return r -= q;
}

template <class A>
constexpr typename A::PlainObject operator-(const QuaternionBase<A>& q) noexcept {
  return typename A::PlainObject(-q.w(), -q.x(), -q.y(), -q.z());
}

template <class A>
constexpr typename A::PlainObject operator*(const QuaternionBase<A>& q, const typename A::Scalar& s) noexcept {
  typename A::PlainObject r(q);
  return r *= s;
}

template <class A>
constexpr typename A::PlainObject operator*(const typename A::Scalar& s, const QuaternionBase<A>& q) noexcept {
  return q * s;
}

template <class A>
constexpr typename A::PlainObject operator/(const QuaternionBase<A>& q, const typename A::Scalar& s) noexcept {
  typename A::PlainObject r(q);
  return r /= s;
}

// --- Division (2.7.3: "that's how you divide a vector by a vector") ----------------------

/// Right division p / q = p q⁻¹ = p q* / |q|², so that (p / q) q = p.
/// Zero or non-finite q: all-NaN.
template <class A, class B>
constexpr typename A::PlainObject operator/(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  return (p * q.conjugate()) / q.squared_norm();
}

/// Left division q⁻¹ p = q* p / |q|², so that q (left_divide(q, p)) = p.
/// With unit attitudes, left_divide(q_na, q_nb) is the relative rotation q_ab.
template <class A, class B>
constexpr typename A::PlainObject left_divide(const QuaternionBase<A>& q, const QuaternionBase<B>& p) noexcept {
  return (q.conjugate() * p) / q.squared_norm();
}

// --- Comparison ------------------------------------------------------------------------

/// Exact coefficient equality (so q != −q, and NaN != NaN). For tolerances use is_approx,
/// for rotations same_rotation.
template <class A, class B>
constexpr bool operator==(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  return p.w() == q.w() && p.x() == q.x() && p.y() == q.y() && p.z() == q.z();
}

template <class A, class B>
constexpr bool operator!=(const QuaternionBase<A>& p, const QuaternionBase<B>& q) noexcept {
  return !(p == q);
}

// --- Checks and checked variants --------------------------------------------------------

/// True when all four coefficients are finite.
template <class A>
bool is_finite(const QuaternionBase<A>& q) noexcept {
  using std::isfinite;
  return isfinite(q.w()) && isfinite(q.x()) && isfinite(q.y()) && isfinite(q.z());
}

/// True when | |q|² − 1 | ≤ tol. Since |q|² − 1 ≈ 2(|q| − 1), tol bounds twice the norm error.
template <class A>
bool is_unit(const QuaternionBase<A>& q,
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
bool has_invertible_norm(const QuaternionBase<A>& q) noexcept {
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
template <class A>
std::optional<typename A::PlainObject> checked_normalized(const QuaternionBase<A>& q) noexcept {
  if (!detail::has_invertible_norm(q)) return std::nullopt;
  return q.normalized();
}

/// q⁻¹, or std::nullopt when q is zero, non-finite, or its squared norm over/underflows.
template <class A>
std::optional<typename A::PlainObject> checked_inverse(const QuaternionBase<A>& q) noexcept {
  if (!detail::has_invertible_norm(q)) return std::nullopt;
  return q.inverse();
}

}  // namespace hamilton
