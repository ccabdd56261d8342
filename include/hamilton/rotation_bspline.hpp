#pragma once
// RotationBSpline<T, Order>: the uniform cumulative B-spline on SO(3) (Kim, Kim, Shin, "A general
// construction scheme for unit quaternion curves with simple high order derivatives", SIGGRAPH
// 1995), with the angular velocity and acceleration of Sommer, Usenko, Schubert, Demmel, Cremers,
// "Efficient Derivative Computation for Cumulative B-Splines on Lie Groups", CVPR 2020.
//
// Control points q_0 … q_{n−1} (attitudes q_nb), start time t0, knot spacing Δt, order k (degree
// k − 1, C^{k−2}; k = 4 is the cubic, C²). Segment s ∈ [0, n − k] covers t ∈ [t0 + sΔt, t0 +
// (s+1)Δt] and uses q_s … q_{s+k−1}; with u = (t − t0)/Δt − s ∈ [0, 1]:
//   q(t) = q_s ⊗ Π_{j=1}^{k−1} Exp(λ_j(u) d_j),   d_j = Log(q_{s+j−1}* ⊗ q_{s+j})      (Sommer eq. 16)
// Exp = from_rotation_vector, Log = to_rotation_vector (shortest path), λ_j(u) = Σ_n M̃_{j,n} uⁿ the
// cumulative basis (Sommer eqs. 6–8; k = 4: λ₁ = (5 + 3u − 3u² + u³)/6, λ₂ = (1 + 3u + 3u² − 2u³)/6,
// λ₃ = u³/6). With A_j = Exp(λ_j d_j), ω⁽¹⁾ = ω̇⁽¹⁾ = 0 and, for j = 1 … k − 1 (Sommer eqs. 35, 39),
//   ω⁽ʲ⁺¹⁾ = A_jᵀ ω⁽ʲ⁾ + λ̇_j d_j,   ω̇⁽ʲ⁺¹⁾ = A_jᵀ ω̇⁽ʲ⁾ + λ̈_j d_j + ω⁽ʲ⁺¹⁾ × (λ̇_j d_j),
// ω_b = ω⁽ᵏ⁾ is the body rate of q̇ = ½ q ⊗ ω_b (kinematics.hpp), ω̇_b = ω̇⁽ᵏ⁾ its time derivative in
// the body frame, ω_n = q ω_b q* and ω̇_n = q ω̇_b q* (the frame rotation adds ω_b × ω_b = 0).
//
// Control-point Jacobians (right convention of perturbation.hpp: control point q_m ⊕ δ_m = q_m ⊗
// Exp(δ_m), attitude differenced as q(t; δ) ⊖ q(t) = right_minus): with P_j = A_j ⋯ A_{k−1}
// (P_k = 1), D_j = R(P_{j+1})ᵀ λ_j J_r(λ_j d_j) and E_j = R(P_{j+1})ᵀ ([A_jᵀω⁽ʲ⁾]× λ_j J_r(λ_j d_j)
// + λ̇_j I) (D_k = E_k = 0):
//   ∂q/∂δ_s     = R(P_1)ᵀ − D_1 J_l⁻¹(d_1),          ∂ω_b/∂δ_s     = −E_1 J_l⁻¹(d_1)
//   ∂q/∂δ_{s+j} = D_j J_r⁻¹(d_j) − D_{j+1} J_l⁻¹(d_{j+1}),   ∂ω_b/∂δ_{s+j} likewise with E
// (Sommer Sec. 4 in these conventions). Left convention (Exp(δ_m) ⊗ q_m, left_minus): the right
// Jacobians times R(q_m)ᵀ on the right and, for the attitude, R(q(t)) on the left.
//
// Storage: a non-owning view of n contiguous Quaternion<T> in the caller's memory (a std::vector,
// std::array, or the parameter blocks a solver updates in place): no allocation anywhere, the
// object is a pointer, a count and three scalars, trivially copyable. The caller keeps the
// control points alive and unit while the spline is used.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "hamilton/exponential.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

namespace detail {

/// C(n, k) for small n.
constexpr long long binomial(int n, int k) noexcept {
  if (k < 0 || k > n) return 0;
  long long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

/// bᵉ for e ≥ 0 (0⁰ = 1).
constexpr long long integer_power(long long b, int e) noexcept {
  long long r = 1;
  for (int i = 0; i < e; ++i) r *= b;
  return r;
}

/// The cumulative basis matrix of the uniform B-spline of order K times (K − 1)!, an integer
/// matrix: M̃_{j,n} = Σ_{s≥j} M_{s,n}, with the blending matrix (Sommer et al. 2020, eq. 6; Qin 2000)
///   M_{s,n} = C(K−1, n)/(K−1)! Σ_{l=s}^{K−1} (−1)^{l−s} C(K, l−s) (K−1−l)^{K−1−n}.
/// Row j is λ_j(u) = Σ_n M̃_{j,n} uⁿ; row 0 is (K−1)!·(1, 0, …, 0) (partition of unity).
template <int K>
struct CumulativeBasis {
  long long numerator[static_cast<std::size_t>(K)][static_cast<std::size_t>(K)] = {};
  long long denominator = 1;  ///< (K − 1)!
};

template <int K>
constexpr CumulativeBasis<K> make_cumulative_basis() noexcept {
  CumulativeBasis<K> b;
  for (int i = 2; i < K; ++i) b.denominator *= i;
  long long m[static_cast<std::size_t>(K)][static_cast<std::size_t>(K)] = {};
  for (int s = 0; s < K; ++s)
    for (int n = 0; n < K; ++n) {
      long long sum = 0;
      for (int l = s; l < K; ++l) {
        const long long sign = ((l - s) % 2 == 0) ? 1 : -1;
        sum += sign * binomial(K, l - s) * integer_power(K - 1 - l, K - 1 - n);
      }
      m[s][n] = binomial(K - 1, n) * sum;
    }
  for (int j = 0; j < K; ++j)
    for (int n = 0; n < K; ++n)
      for (int s = j; s < K; ++s) b.numerator[j][n] += m[s][n];
  return b;
}

/// λ_j(u), λ̇_j = dλ_j/du, λ̈_j = d²λ_j/du² for j = 1 … K − 1 (index j − 1), by Horner's rule on
/// the integer numerators, divided by (K − 1)! once.
template <class T, int K>
struct CumulativeBasisValues {
  std::array<T, static_cast<std::size_t>(K - 1)> value, first, second;
};

template <class T, int K>
[[nodiscard]] inline CumulativeBasisValues<T, K> cumulative_basis_values(const T& u) noexcept {
  static constexpr CumulativeBasis<K> b = make_cumulative_basis<K>();
  const T inv = T(1) / T(static_cast<double>(b.denominator));
  CumulativeBasisValues<T, K> r;
  for (int j = 1; j < K; ++j) {
    T v = T(static_cast<double>(b.numerator[j][K - 1]));
    T d1 = T(static_cast<double>((K - 1) * b.numerator[j][K - 1]));
    T d2 = T(static_cast<double>((K - 1) * (K - 2) * b.numerator[j][K - 1]));
    for (int n = K - 2; n >= 0; --n) v = v * u + T(static_cast<double>(b.numerator[j][n]));
    for (int n = K - 2; n >= 1; --n) d1 = d1 * u + T(static_cast<double>(n * b.numerator[j][n]));
    for (int n = K - 2; n >= 2; --n) d2 = d2 * u + T(static_cast<double>(n * (n - 1) * b.numerator[j][n]));
    const auto i = static_cast<std::size_t>(j - 1);
    r.value[i] = v * inv;
    r.first[i] = d1 * inv;
    r.second[i] = d2 * inv;
  }
  return r;
}

/// 16ε of T, the half-turn test of RotationBSpline::status (double's ε for autodiff scalars).
template <class T>
[[nodiscard]] inline T bspline_half_turn_tolerance() noexcept {
  if constexpr (std::is_floating_point_v<T>) {
    return T(16) * std::numeric_limits<T>::epsilon();
  } else {
    return T(16.0 * std::numeric_limits<double>::epsilon());
  }
}

/// A quiet NaN of any scalar (ceres::Jet: NaN value, zero derivative).
template <class T>
[[nodiscard]] inline T bspline_nan() noexcept {
  return T(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace detail

/// Which control points and which local parameter a time t uses.
template <class T>
struct RotationBSplineSegment {
  std::size_t first_control_point = 0;  ///< s: the segment uses q_s … q_{s+Order−1}
  T u = T(0);                           ///< (t − t0)/Δt − s: in [0, 1] inside the range, outside it when extrapolating
};

/// The attitude and its first two derivatives at one time (RotationBSpline::evaluate).
template <class T>
struct RotationBSplineSample {
  Quaternion<T> attitude;              ///< q_nb(t)
  Vector3<T> angular_velocity_body;    ///< ω_b(t) (rad/s), q̇ = ½ q ⊗ ω_b
  Vector3<T> angular_acceleration_body;  ///< ω̇_b(t) (rad/s²), the time derivative of ω_b's components
};

/// The attitude, the body rate and their Jacobians with respect to the Order control points of
/// the segment (RotationBSpline::jacobians). Entry m is for control point first_control_point + m.
template <class T, int Order>
struct RotationBSplineJacobians {
  std::size_t first_control_point = 0;                  ///< s
  Quaternion<T> attitude;                               ///< q_nb(t)
  Vector3<T> angular_velocity_body;                     ///< ω_b(t) (rad/s)
  std::array<Matrix3<T>, static_cast<std::size_t>(Order)> attitude_jacobians;     ///< ∂(q(t) ⊖ q̂(t))/∂δ_{s+m} (3×3)
  std::array<Matrix3<T>, static_cast<std::size_t>(Order)> angular_velocity_body_jacobians;  ///< ∂ω_b(t)/∂δ_{s+m} (rad/s per rad)
};

/// What RotationBSpline::status() finds wrong with a spline's inputs, the first in this order.
enum class RotationBSplineStatus {
  ok,                        ///< no problem found
  too_few_control_points,    ///< fewer than Order: every evaluation is NaN
  bad_knot_spacing,          ///< Δt ≤ 0, NaN or Inf: every evaluation is NaN
  bad_start_time,            ///< t0 NaN or Inf: every evaluation is NaN
  non_finite_control_point,  ///< NaN/Inf in a control point: the Order segments using it are NaN
  non_unit_control_point,    ///< | |q|² − 1 | above 2e-4 (the library's unit trap tolerance)
  half_turn_neighbours,      ///< |q_i · q_{i+1}| ≤ 16ε: the direction of d_i is decided by rounding
};

/// The uniform cumulative B-spline of order Order (default 4, cubic, C²) on unit quaternions, a
/// view of caller-owned control points (see the file comment for the formulas and frames).
///
/// Time range: [t_begin(), t_end()] = [t0, t0 + (n − Order + 1)Δt]; segment s covers [t0 + sΔt,
/// t0 + (s+1)Δt] with control points s … s + Order − 1 (t_end() belongs to the last segment).
/// Outside the range the first or last segment's formula is extrapolated (u < 0 or u > 1): the
/// attitude, rate and acceleration stay consistent (each the derivative of the previous), smooth,
/// but polynomial in u, so only meaningful a fraction of Δt beyond the ends. Not clamped.
///
/// Sign: every d_j is taken on the shortest path, so q_i and −q_i give the same rotations; the
/// attitude's sign follows q_s of the current segment, so it flips at a knot where neighbours have
/// opposite signs (align_control_point_signs makes them consistent). Neighbours exactly a half
/// turn apart (q_i · q_{i+1} = 0): d is π along the vector part of q_i* ⊗ q_{i+1} as given;
/// within a few ε of that the direction, and so the curve, jumps with the rounding
/// (status() reports half_turn_neighbours). Keep neighbours well below π apart.
///
/// Bad input (status() reports it; nothing throws or branches on the control points): fewer than
/// Order control points, Δt ≤ 0, NaN or Inf, or a non-finite t0 make valid() false and every
/// evaluation all-NaN; NaN/Inf in a control point makes the segments that use it NaN; a non-unit
/// control point scales the attitude of the segments based at it (and breaks continuity there);
/// NaN t gives NaN.
/// @tparam T the scalar (float, double, long double, ceres::Jet: math through ADL)
/// @tparam Order the order k ≥ 2 (degree k − 1); 4 is the cubic
template <class T, int Order = 4>
class RotationBSpline {
  static_assert(Order >= 2 && Order <= 8, "hamilton: RotationBSpline supports orders 2 to 8");

 public:
  using Scalar = T;                     ///< the scalar type
  static constexpr int kOrder = Order;  ///< the order k (degree k − 1)

  /// An invalid, empty spline (valid() false, evaluations NaN).
  RotationBSpline() noexcept = default;

  /// A view of `count` control points at `control_points` (not copied: they must outlive the
  /// spline; changes to them are seen by later evaluations).
  /// @param control_points q_0 … q_{count−1}, unit attitudes q_nb
  /// @param count n, at least Order
  /// @param t0 the start time (s): segment 0 begins here
  /// @param dt the knot spacing Δt (s), > 0
  RotationBSpline(const Quaternion<T>* control_points, std::size_t count, const T& t0, const T& dt) noexcept
      : points_(control_points), count_(count), t0_(t0), dt_(dt), inv_dt_(T(1) / dt) {
    using std::isfinite;
    valid_ = points_ != nullptr && count_ >= static_cast<std::size_t>(Order) && dt_ > T(0) && isfinite(dt_) &&
             isfinite(t0_) && isfinite(inv_dt_);
  }

  /// A view of a contiguous container of Quaternion<T> (std::vector, std::array): data(), size().
  /// @param control_points the container (not copied: it must outlive the spline and keep its storage)
  /// @param t0 the start time (s)
  /// @param dt the knot spacing Δt (s), > 0
  template <class Container, class = decltype(std::declval<const Container&>().data())>
  RotationBSpline(const Container& control_points, const T& t0, const T& dt) noexcept
      : RotationBSpline(control_points.data(), control_points.size(), t0, dt) {}

  /// @return true when there are at least Order control points and Δt, t0 are finite, Δt > 0.
  [[nodiscard]] bool valid() const noexcept { return valid_; }
  /// @return the control points' memory.
  [[nodiscard]] const Quaternion<T>* control_points() const noexcept { return points_; }
  /// @return n.
  [[nodiscard]] std::size_t control_point_count() const noexcept { return count_; }
  /// @return the number of segments n − Order + 1 (0 when invalid).
  [[nodiscard]] std::size_t segment_count() const noexcept { return valid_ ? count_ - Order + 1 : 0; }
  /// @return Δt (s).
  [[nodiscard]] const T& knot_spacing() const noexcept { return dt_; }
  /// @return t_begin() = t0 (s).
  [[nodiscard]] const T& t_begin() const noexcept { return t0_; }
  /// @return t_end() = t0 + (n − Order + 1)Δt (s).
  [[nodiscard]] T t_end() const noexcept { return t0_ + T(static_cast<double>(segment_count())) * dt_; }

  /// Checks the inputs (scans all control points: O(n)); see RotationBSplineStatus.
  /// @return the first problem found, or ok.
  [[nodiscard]] RotationBSplineStatus status() const noexcept {
    using std::abs;
    using std::isfinite;
    if (points_ == nullptr || count_ < static_cast<std::size_t>(Order)) return RotationBSplineStatus::too_few_control_points;
    if (!(dt_ > T(0)) || !isfinite(dt_) || !isfinite(inv_dt_)) return RotationBSplineStatus::bad_knot_spacing;
    if (!isfinite(t0_)) return RotationBSplineStatus::bad_start_time;
    for (std::size_t i = 0; i < count_; ++i)
      if (!is_finite(points_[i])) return RotationBSplineStatus::non_finite_control_point;
    for (std::size_t i = 0; i < count_; ++i)
      if (!(abs(points_[i].squared_norm() - T(1)) <= T(2e-4))) return RotationBSplineStatus::non_unit_control_point;
    const T half_turn = detail::bspline_half_turn_tolerance<T>();
    for (std::size_t i = 0; i + 1 < count_; ++i)
      if (abs(points_[i].dot(points_[i + 1])) <= half_turn) return RotationBSplineStatus::half_turn_neighbours;
    return RotationBSplineStatus::ok;
  }

  /// The segment and local parameter of time t: s = ⌊(t − t0)/Δt⌋ clamped to [0, n − Order],
  /// u = (t − t0)/Δt − s (so u < 0 before t_begin(), u > 1 after t_end()). NaN t gives s = 0,
  /// u = NaN.
  /// @param t the time (s)
  /// @return {s, u}.
  [[nodiscard]] RotationBSplineSegment<T> segment(const T& t) const noexcept {
    const T x = (t - t0_) * inv_dt_;
    const std::size_t last = valid_ ? count_ - Order : 0;
    std::size_t s = 0;
    if (x >= T(static_cast<double>(last))) {
      s = last;
    } else if (x >= T(1)) {
      if constexpr (std::is_floating_point_v<T>) {
        s = static_cast<std::size_t>(x);  // truncation is ⌊x⌋ for 1 ≤ x < n − Order (no libm floor call)
      } else {  // autodiff scalars: a binary search on comparisons (they compare by value)
        std::size_t lo = 1, hi = last;
        while (lo < hi) {
          const std::size_t mid = lo + (hi - lo + 1) / 2;
          if (x >= T(static_cast<double>(mid))) lo = mid; else hi = mid - 1;
        }
        s = lo;
      }
    }
    return {s, x - T(static_cast<double>(s))};
  }

  /// q_nb(t), the attitude (body → navigation).
  /// @param t the time (s); outside [t_begin(), t_end()] extrapolated (see the class)
  /// @return the attitude, unit to a few ε for unit control points; sign as q_s's.
  [[nodiscard]] Quaternion<T> attitude(const T& t) const noexcept { return evaluate_impl<0>(t).attitude; }

  /// ω_b(t), the body-frame angular velocity (rad/s): q̇ = ½ q ⊗ ω_b.
  /// @param t the time (s)
  /// @return ω_b (rad/s).
  [[nodiscard]] Vector3<T> angular_velocity_body(const T& t) const noexcept {
    return evaluate_impl<1>(t).angular_velocity_body;
  }

  /// ω_n(t) = q ω_b q*, the navigation-frame angular velocity (rad/s): q̇ = ½ ω_n ⊗ q.
  /// @param t the time (s)
  /// @return ω_n (rad/s).
  [[nodiscard]] Vector3<T> angular_velocity_nav(const T& t) const noexcept {
    const RotationBSplineSample<T> r = evaluate_impl<1>(t);
    return rotate(r.attitude, r.angular_velocity_body);
  }

  /// ω̇_b(t), the time derivative of the body-frame angular velocity's components (rad/s²).
  /// @param t the time (s)
  /// @return ω̇_b (rad/s²).
  [[nodiscard]] Vector3<T> angular_acceleration_body(const T& t) const noexcept {
    return evaluate_impl<2>(t).angular_acceleration_body;
  }

  /// ω̇_n(t) = q ω̇_b q*, the time derivative of ω_n (rad/s²).
  /// @param t the time (s)
  /// @return ω̇_n (rad/s²).
  [[nodiscard]] Vector3<T> angular_acceleration_nav(const T& t) const noexcept {
    const RotationBSplineSample<T> r = evaluate_impl<2>(t);
    return rotate(r.attitude, r.angular_acceleration_body);
  }

  /// The attitude, ω_b and ω̇_b in one pass (cheaper than the three calls).
  /// @param t the time (s)
  /// @return the sample at t.
  [[nodiscard]] RotationBSplineSample<T> evaluate(const T& t) const noexcept { return evaluate_impl<2>(t); }

  /// The attitude, ω_b and their Jacobians with respect to the segment's control points
  /// q_s … q_{s+Order−1} (the file comment gives the formulas).
  /// Right (default): δ_m in q_m's body frame (q_m ⊗ Exp(δ_m), ceres.hpp's CeresQuaternionManifold),
  /// attitude differenced in q(t)'s body frame (right_minus). Left: δ_m in the navigation frame
  /// (Exp(δ_m) ⊗ q_m, CeresQuaternionManifoldLeft), attitude differenced by left_minus. ω_b is a
  /// plain vector in both. Control points outside the segment have zero Jacobians.
  /// @param t the time (s)
  /// @param side the perturbation convention
  /// @return the values and the 2·Order 3×3 Jacobians.
  [[nodiscard]] RotationBSplineJacobians<T, Order> jacobians(const T& t,
                                                             PerturbationSide side = PerturbationSide::right) const noexcept;

 private:
  template <int Derivatives>
  [[nodiscard]] RotationBSplineSample<T> evaluate_impl(const T& t) const noexcept;

  const Quaternion<T>* points_ = nullptr;
  std::size_t count_ = 0;
  T t0_ = T(0);
  T dt_ = T(0);
  T inv_dt_ = T(0);
  bool valid_ = false;
};

template <class T, int Order>
template <int Derivatives>
RotationBSplineSample<T> RotationBSpline<T, Order>::evaluate_impl(const T& t) const noexcept {
  RotationBSplineSample<T> r;
  if (!valid_) {
    const T nan = detail::bspline_nan<T>();
    r.attitude = Quaternion<T>(nan, nan, nan, nan);
    r.angular_velocity_body = Vector3<T>::Constant(nan);
    r.angular_acceleration_body = Vector3<T>::Constant(nan);
    return r;
  }
  const RotationBSplineSegment<T> seg = segment(t);
  const Quaternion<T>* q = points_ + seg.first_control_point;
  const detail::CumulativeBasisValues<T, Order> b = detail::cumulative_basis_values<T, Order>(seg.u);
  Quaternion<T> attitude = q[0];
  Vector3<T> w = Vector3<T>::Zero(), wdot = Vector3<T>::Zero();
  for (int j = 1; j < Order; ++j) {
    const auto i = static_cast<std::size_t>(j - 1);
    const Vector3<T> d = to_rotation_vector(q[j - 1].conjugate() * q[j]);
    const Quaternion<T> a = from_rotation_vector((b.value[i] * d).eval());
    attitude = attitude * a;
    if constexpr (Derivatives >= 1) {
      const Vector3<T> v = (b.first[i] * inv_dt_) * d;  // λ̇_j d_j
      if (j > 1) w = rotate_inverse(a, w);
      w += v;
      if constexpr (Derivatives >= 2) {
        if (j > 1) wdot = rotate_inverse(a, wdot);
        wdot += (b.second[i] * inv_dt_ * inv_dt_) * d + w.cross(v);
      }
    }
  }
  r.attitude = attitude;
  r.angular_velocity_body = w;
  r.angular_acceleration_body = wdot;
  return r;
}

template <class T, int Order>
RotationBSplineJacobians<T, Order> RotationBSpline<T, Order>::jacobians(const T& t, PerturbationSide side) const noexcept {
  constexpr int K = Order;
  RotationBSplineJacobians<T, Order> r;
  if (!valid_) {
    const T nan = detail::bspline_nan<T>();
    r.attitude = Quaternion<T>(nan, nan, nan, nan);
    r.angular_velocity_body = Vector3<T>::Constant(nan);
    for (auto& m : r.attitude_jacobians) m = Matrix3<T>::Constant(nan);
    for (auto& m : r.angular_velocity_body_jacobians) m = Matrix3<T>::Constant(nan);
    return r;
  }
  const RotationBSplineSegment<T> seg = segment(t);
  r.first_control_point = seg.first_control_point;
  const Quaternion<T>* q = points_ + seg.first_control_point;
  const detail::CumulativeBasisValues<T, K> b = detail::cumulative_basis_values<T, K>(seg.u);

  // Forward pass: d_j, A_j, ω⁽ʲ⁾ (before step j), and J_r(λ_j d_j). Index j − 1 for j = 1 … K − 1.
  std::array<Vector3<T>, static_cast<std::size_t>(K - 1)> d;
  std::array<Quaternion<T>, static_cast<std::size_t>(K - 1)> a;
  std::array<Vector3<T>, static_cast<std::size_t>(K - 1)> a_t_w;  // A_jᵀ ω⁽ʲ⁾
  Quaternion<T> attitude = q[0];
  Vector3<T> w = Vector3<T>::Zero();
  for (int j = 1; j < K; ++j) {
    const auto i = static_cast<std::size_t>(j - 1);
    d[i] = to_rotation_vector(q[j - 1].conjugate() * q[j]);
    a[i] = from_rotation_vector((b.value[i] * d[i]).eval());
    attitude = attitude * a[i];
    a_t_w[i] = j > 1 ? rotate_inverse(a[i], w) : Vector3<T>::Zero();
    w = a_t_w[i] + (b.first[i] * inv_dt_) * d[i];
  }
  r.attitude = attitude;
  r.angular_velocity_body = w;

  // Backward pass: R(P_{j+1})ᵀ, D_j and E_j, then the chain through d_j(q_{j−1}, q_j).
  std::array<Matrix3<T>, static_cast<std::size_t>(K)> dq, dw;  // D_j, E_j at index j − 1; index K − 1 holds D_K = E_K = 0
  dq[K - 1] = Matrix3<T>::Zero();
  dw[K - 1] = Matrix3<T>::Zero();
  Matrix3<T> suffix_t = Matrix3<T>::Identity();  // R(P_{j+1})ᵀ
  for (int j = K - 1; j >= 1; --j) {
    const auto i = static_cast<std::size_t>(j - 1);
    const Matrix3<T> jr = right_jacobian((b.value[i] * d[i]).eval()) * b.value[i];
    dq[i] = suffix_t * jr;
    dw[i] = suffix_t * (skew(a_t_w[i]) * jr + Matrix3<T>::Identity() * (b.first[i] * inv_dt_));
    suffix_t = suffix_t * to_rotation_matrix(a[i]).transpose();
  }
  // suffix_t is now R(P_1)ᵀ.
  for (int m = 0; m < K; ++m) {
    const auto im = static_cast<std::size_t>(m);
    Matrix3<T> jq = m == 0 ? suffix_t : Matrix3<T>(dq[im - 1] * right_jacobian_inverse(d[im - 1]));
    Matrix3<T> jw = m == 0 ? Matrix3<T>::Zero() : Matrix3<T>(dw[im - 1] * right_jacobian_inverse(d[im - 1]));
    if (m + 1 < K) {
      const Matrix3<T> jl_inv = left_jacobian_inverse(d[im]);
      jq -= dq[im] * jl_inv;
      jw -= dw[im] * jl_inv;
    }
    if (side == PerturbationSide::left) {
      const Matrix3<T> rm_t = to_rotation_matrix(q[m]).transpose();
      jq = to_rotation_matrix(attitude) * jq * rm_t;
      jw = jw * rm_t;
    }
    r.attitude_jacobians[im] = jq;
    r.angular_velocity_body_jacobians[im] = jw;
  }
  return r;
}

/// Flips control points so that neighbours have q_i · q_{i+1} ≥ 0 (q_0 is kept): the same
/// rotations, and a spline attitude whose sign does not jump at knots.
/// @param control_points q_0 … q_{count−1}, modified in place
/// @param count n
/// Bad input: NaN dot products leave the point as it is.
template <class T>
void align_control_point_signs(Quaternion<T>* control_points, std::size_t count) noexcept {
  for (std::size_t i = 1; i < count; ++i)
    if (control_points[i - 1].dot(control_points[i]) < T(0)) control_points[i] = -control_points[i];
}

}  // namespace hamilton
