#pragma once
// Point-set registration in closed form (Horn, "Closed-form solution of absolute orientation
// using unit quaternions", J. Opt. Soc. Am. A 4(4):629, 1987): the rotation q, translation t
// and optional isotropic scale s minimising Σ wᵢ |targetᵢ − (s R(q) sourceᵢ + t)|².
//   * centroids ā, b̄ (weighted); S = Σ wᵢ (aᵢ − ā)(bᵢ − b̄)ᵀ (a source, b target);
//   * q = the eigenvector of the largest eigenvalue λ₁ of Horn's traceless symmetric 4×4 N(S)
//     (detail::horn_matrix), canonical sign: a rotation, never a reflection;
//   * s = λ₁ / Σ wᵢ |aᵢ − ā|² (the least-squares scale of the stated cost, as in Umeyama 1991;
//     1 for the rigid fit); t = b̄ − s R(q) ā.
// The transform is T_ts (source coordinates to target coordinates): p_t = s R(q_ts) p_s + t_ts.

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/detail/symmetric_eigen4.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

/// What register_points found. Every non-ok status is decided before or from the data's own
/// scale (thresholds relative to the data's spread, see register_points), never from absolute
/// numbers.
enum class RegistrationStatus {
  ok,                ///< a unique optimum; every field is valid
  size_mismatch,     ///< source and target (or weights) differ in number of columns, or a matrix is not 3×N; fields NaN
  too_few_points,    ///< fewer than 3 points (or, with valid weights, fewer than 3 positive ones); fields NaN
  non_finite,        ///< a NaN/Inf coordinate or weight (or the weighted sums overflow); fields NaN
  invalid_weights,   ///< a negative weight, or all weights zero; fields NaN
  coincident_points, ///< source or target points all coincide (spread ≤ 16 ε of the coordinates): rotation undetermined; rotation identity, scale 1, translation and rms valid for them
  collinear_points,  ///< the optimum rotation is not unique (source or target collinear, or the two largest eigenvalues of N within √ε ‖N‖): rotation is one of the minimisers
};

/// The result of register_points: the transform T_ts with p_t ≈ scale · R(rotation) p_s + translation.
template <class T>
struct Registration {
  Quaternion<T> rotation;    ///< q_ts, unit, canonical sign (w ≥ 0)
  Vector3<T> translation;    ///< t_ts = b̄ − s R ā
  T scale;                   ///< s (exactly 1 for the rigid fit)
  T rms;                     ///< √(Σ wᵢ |bᵢ − (s R aᵢ + t)|² / Σ wᵢ), the weighted RMS residual at the returned transform, summed from the residuals themselves: accurate to a few ε of (rms + the largest target coordinate), since each residual is rounded to ε of the coordinates
  RegistrationStatus status; ///< see RegistrationStatus
  T relative_gap;            ///< (λ₁ − λ₂)/‖N‖_F ∈ [0, 2/√3]: how well the rotation is determined (0: not at all)

  /// True for RegistrationStatus::ok.
  /// @return status == RegistrationStatus::ok
  [[nodiscard]] bool ok() const noexcept { return status == RegistrationStatus::ok; }

  /// Applies the transform to a source point.
  /// @param p a point in source coordinates
  /// @return scale · R(rotation) p + translation, the point in target coordinates
  [[nodiscard]] Vector3<T> apply(const Vector3<T>& p) const noexcept {
    return scale * rotate(rotation, p) + translation;
  }
};

namespace detail {

/// A 3×N block of points with contiguous columns (Matrix3X, Map with an outer stride, the top
/// rows of a 4×N matrix): bound without a copy.
template <class T>
using Points3Ref = Eigen::Ref<const Eigen::Matrix<T, 3, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;

template <class T>
[[nodiscard]] inline Registration<T> registration_failure(RegistrationStatus status) noexcept {
  const T nan = quiet_nan<T>();
  return {nan_quaternion<T>(), Vector3<T>::Constant(nan), nan, nan, status, nan};
}

/// s += x with the rounding error accumulated in c (Knuth's TwoSum, branch-free): the outer
/// level of the blocked sums, so a sum of N terms in blocks of 32 is off by ~32 ε, not N/32 ε.
template <class T>
inline void compensated_add(T& s, T& c, const T& x) noexcept {
  const T t = s + x;
  const T z = t - s;
  c += (s - (t - z)) + (x - z);
  s = t;
}

/// Horn's method on 3×N a (source) and b (target) with weights w (nullptr: all 1).
template <class T>
[[nodiscard]] inline Registration<T> register_points_impl(const Points3Ref<T>& a, const Points3Ref<T>& b,
                                                          const T* w, bool with_scale) noexcept {
  using std::isfinite;
  using std::sqrt;
  const Eigen::Index n = a.cols();
  if (b.cols() != n) return registration_failure<T>(RegistrationStatus::size_mismatch);
  if (n < 3) return registration_failure<T>(RegistrationStatus::too_few_points);
  const T eps = std::numeric_limits<T>::epsilon();

  // Pass 1: weighted centroids. Non-finite input shows up in the sums (NaN and Inf propagate,
  // 0 · Inf is NaN), so the loop has no branch on it.
  T W(0), wmin(1);
  Eigen::Index positive = 0;
  Vector3<T> sa = Vector3<T>::Zero(), sb = Vector3<T>::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const T wi = w ? w[i] : T(1);
    if (w) {
      wmin = wi < wmin ? wi : wmin;
      positive += wi > T(0) ? 1 : 0;
    }
    W += wi;
    sa += wi * a.col(i);
    sb += wi * b.col(i);
  }
  if (!isfinite(W) || !all_finite(sa) || !all_finite(sb))
    return registration_failure<T>(RegistrationStatus::non_finite);
  // Weights before their count: a negative weight is wrong whatever the count, and "3 positive"
  // only means something once every weight is valid (so adding points is never the advice for it).
  if (w && (wmin < T(0) || !(W > T(0)))) return registration_failure<T>(RegistrationStatus::invalid_weights);
  if (w && positive < 3) return registration_failure<T>(RegistrationStatus::too_few_points);
  Vector3<T> ca = sa / W, cb = sb / W;

  // Pass 2: centred correlation and spreads (two passes: raw moments minus centroid products
  // would lose ε |ā|² / spread² to cancellation for clouds far from the origin), corrected
  // (Chan, Golub & LeVeque, Am. Stat. 37:242, 1983): the pass also sums the centred points, whose
  // weighted mean δ is the first pass's rounding of the centroid (~N ε |ā| for a plain sum), and
  // S, the spreads and the centroids are corrected by it. Sums in blocks of 32, the blocks'
  // sums compensated: rounding ~32 ε of the sum at any N instead of N ε.
  Matrix3<T> S = Matrix3<T>::Zero(), Sc = Matrix3<T>::Zero();  // sums and their compensations
  Vector3<T> da_sum = Vector3<T>::Zero(), db_sum = Vector3<T>::Zero(), dac = Vector3<T>::Zero(), dbc = Vector3<T>::Zero();
  T ga(0), gb(0), gac(0), gbc(0);
  for (Eigen::Index i0 = 0; i0 < n; i0 += 32) {
    const Eigen::Index i1 = i0 + 32 < n ? i0 + 32 : n;
    Matrix3<T> Sk = Matrix3<T>::Zero();
    Vector3<T> dak = Vector3<T>::Zero(), dbk = Vector3<T>::Zero();
    T gak(0), gbk(0);
    for (Eigen::Index i = i0; i < i1; ++i) {
      const T wi = w ? w[i] : T(1);
      const Vector3<T> da = a.col(i) - ca, db = b.col(i) - cb;
      const Vector3<T> wda = wi * da, wdb = wi * db;
      Sk.noalias() += wda * db.transpose();
      dak += wda;
      dbk += wdb;
      gak += wda.dot(da);
      gbk += wdb.dot(db);
    }
    for (int k = 0; k < 9; ++k) compensated_add(S(k), Sc(k), Sk(k));
    for (int k = 0; k < 3; ++k) {
      compensated_add(da_sum(k), dac(k), dak(k));
      compensated_add(db_sum(k), dbc(k), dbk(k));
    }
    compensated_add(ga, gac, gak);
    compensated_add(gb, gbc, gbk);
  }
  S += Sc;
  da_sum += dac;
  db_sum += dbc;
  ga += gac;
  gb += gbc;
  if (!isfinite(ga) || !isfinite(gb)) return registration_failure<T>(RegistrationStatus::non_finite);
  {
    const Vector3<T> dla = da_sum / W, dlb = db_sum / W;  // Σ w (p − c) = W (p̄ − c)
    S.noalias() -= dla * db_sum.transpose();
    ga -= dla.dot(da_sum);
    gb -= dlb.dot(db_sum);
    ga = ga > T(0) ? ga : T(0);
    gb = gb > T(0) ? gb : T(0);
    ca += dla;
    cb += dlb;
  }

  Registration<T> r;
  // Coincident: centring rounds each coordinate to ε |p|, so a spread below (16 ε)² of the mean
  // square coordinate magnitude (W |c|² + spread) is rounding, not geometry. (With the corrected
  // centroid the rounding left in a coincident set is ~ε |c| per point at every N; a plain sum's
  // centroid was off by ~N ε |c|, beyond 16 ε from N ≈ 200 on.)
  const T k2 = T(256) * eps * eps;
  const bool coincident = ga <= k2 * (W * ca.squaredNorm() + ga) || gb <= k2 * (W * cb.squaredNorm() + gb);
  if (coincident) {
    r.rotation = Quaternion<T>::identity();
    r.scale = T(1);
    r.status = RegistrationStatus::coincident_points;
    r.relative_gap = T(0);
  } else {
    // The eigenproblem in E (double for float: N formed in double from S costs N's own float
    // rounding nothing, and the solver runs in double anyway).
    using E = std::conditional_t<std::is_same_v<T, float>, double, T>;
    const Eigen::Matrix<E, 4, 4> N = horn_matrix(Eigen::Matrix<E, 3, 3>(S.template cast<E>()));
    detail::DominantEigen4<E> e = dominant_eigen4(N, E(sqrt(ga * gb)));
    // A nearly repeated λ₁ (thin or nearly collinear sets): one refinement step in long double
    // brings the solver's rounding (up to ~10 ε/gap) under N's own; a well-separated λ₁
    // (gap ≥ ‖N‖/4) is within a few ε without it.
    if constexpr (std::is_same_v<E, double>) {
      if (e.relative_gap < 0.25) refine_dominant_eigenvector<long double>(N, e.vector);
    }
    r.rotation = canonical(Quaternion<T>(T(e.vector(0)), T(e.vector(1)), T(e.vector(2)), T(e.vector(3))));
    r.scale = with_scale ? T(e.value / E(ga)) : T(1);
    r.relative_gap = T(e.relative_gap);
    r.status = r.relative_gap <= sqrt(eps) ? RegistrationStatus::collinear_points : RegistrationStatus::ok;
  }
  // Pass 3: the residuals themselves (the closed form Σ w |b'|² − 2 s λ₁ + s² Σ w |a'|² loses
  // ε Σ w |b'|² / E of E to cancellation, and λ₁ carries the eigen-solver's rounding: √ε-relative
  // for a good fit). Blocked as pass 2.
  const Matrix3<T> sR = r.scale * to_rotation_matrix(r.rotation);
  T e2(0), e2c(0);
  for (Eigen::Index i0 = 0; i0 < n; i0 += 32) {
    const Eigen::Index i1 = i0 + 32 < n ? i0 + 32 : n;
    T ek(0);
    for (Eigen::Index i = i0; i < i1; ++i) {
      const T wi = w ? w[i] : T(1);
      ek += wi * ((b.col(i) - cb) - sR * (a.col(i) - ca)).squaredNorm();
    }
    compensated_add(e2, e2c, ek);
  }
  e2 += e2c;
  r.rms = sqrt(e2 / W);
  r.translation = cb - sR * ca;
  return r;
}

template <class DS, class DT>
[[nodiscard]] inline bool registration_shapes_ok(const Eigen::MatrixBase<DS>& source,
                                                 const Eigen::MatrixBase<DT>& target) noexcept {
  return source.rows() == 3 && target.rows() == 3 && source.cols() == target.cols();
}

template <class DS, class DT>
inline void registration_static_checks() noexcept {
  static_assert(std::is_same_v<typename DS::Scalar, typename DT::Scalar>,
                "hamilton: register_points takes source and target of the same scalar type");
  static_assert(DS::RowsAtCompileTime == 3 || DS::RowsAtCompileTime == Eigen::Dynamic,
                "hamilton: register_points takes 3xN point matrices");
  static_assert(DT::RowsAtCompileTime == 3 || DT::RowsAtCompileTime == Eigen::Dynamic,
                "hamilton: register_points takes 3xN point matrices");
}

template <class DS, class DT, class DW>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points_weighted(const Eigen::MatrixBase<DS>& source,
                                                                                const Eigen::MatrixBase<DT>& target,
                                                                                const Eigen::MatrixBase<DW>& weights,
                                                                                bool with_scale) {
  using T = typename DS::Scalar;
  registration_static_checks<DS, DT>();
  static_assert(std::is_same_v<typename DW::Scalar, T>, "hamilton: weights must have the points' scalar type");
  if (!registration_shapes_ok(source, target) || weights.size() != source.cols())
    return registration_failure<T>(RegistrationStatus::size_mismatch);
  const Eigen::Matrix<T, Eigen::Dynamic, 1> w = weights;  // one copy: weights are read twice
  return register_points_impl<T>(source, target, w.data(), with_scale);
}

}  // namespace detail

/// Rigid registration (Horn 1987): the unit q_ts and t_ts minimising Σ |bᵢ − (R(q) aᵢ + t)|²
/// for the columns aᵢ of `source` and bᵢ of `target`.
///
/// Cost: three passes over the points (centroids; the centred 3×3 correlation S, which also
/// corrects the centroids' rounding; the residuals, for rms), one 4×4 eigenproblem
/// (detail::dominant_eigen4: Newton on the characteristic polynomial, Jacobi when the top
/// eigenvalue is within 1/64 of another in the polynomial's measure). No
/// allocation for a Matrix3X, a Map or a 3-row block (any other expression is evaluated into a
/// temporary). Coplanar points are fine (a unique optimum); collinear ones are not.
///
/// Bad input (see RegistrationStatus; checked in this order): a matrix not 3×N or a column count
/// mismatch → size_mismatch; N < 3 → too_few_points; NaN/Inf → non_finite; (weighted overloads)
/// a negative weight or all zero → invalid_weights, then fewer than 3 positive → too_few_points;
/// spread of source or
/// target ≤ 16 ε of its coordinates' RMS magnitude → coincident_points; relative eigen-gap
/// (λ₁ − λ₂)/‖N‖_F ≤ √ε (for noise-free points (σ₂ + σ₃)/|σ| with σ the source's principal
/// second moments: a lateral width below about ε^{1/4} of the length, 1.2e-4 in double, 0.018
/// in float; below it the arithmetic alone leaves the rotation about the line uncertain by more
/// than √ε rad) → collinear_points.
/// @param source 3×N points a (any Eigen expression; 3×N with contiguous columns binds without a copy)
/// @param target 3×N points b, same N and scalar type
/// @return the transform, its RMS residual and a status
template <class DS, class DT>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points(const Eigen::MatrixBase<DS>& source,
                                                                       const Eigen::MatrixBase<DT>& target) {
  using T = typename DS::Scalar;
  detail::registration_static_checks<DS, DT>();
  if (!detail::registration_shapes_ok(source, target))
    return detail::registration_failure<T>(RegistrationStatus::size_mismatch);
  return detail::register_points_impl<T>(source, target, nullptr, false);
}

/// Weighted rigid registration: minimises Σ wᵢ |bᵢ − (R(q) aᵢ + t)|² (Horn 1987, weights
/// in the centroids and in S). Zero weights drop points; at least 3 must be positive.
/// weights.size() ≠ N → size_mismatch; negative weights or all zero → invalid_weights (checked
/// before the count of positive ones: such weights are wrong whatever their number); fewer than
/// 3 positive → too_few_points; otherwise as the unweighted register_points.
/// @param source 3×N points a
/// @param target 3×N points b
/// @param weights N non-negative weights (an Eigen vector expression)
/// @return the transform, its weighted RMS residual and a status
template <class DS, class DT, class DW>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points(const Eigen::MatrixBase<DS>& source,
                                                                       const Eigen::MatrixBase<DT>& target,
                                                                       const Eigen::MatrixBase<DW>& weights) {
  return detail::register_points_weighted(source, target, weights, false);
}

/// Weighted rigid registration with the weights in a std::vector (see the Eigen overload).
/// @param source 3×N points a
/// @param target 3×N points b
/// @param weights N non-negative weights
/// @return the transform, its weighted RMS residual and a status
template <class DS, class DT>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points(
    const Eigen::MatrixBase<DS>& source, const Eigen::MatrixBase<DT>& target,
    const std::vector<typename DS::Scalar>& weights) {
  using T = typename DS::Scalar;
  const Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>> w(weights.data(), static_cast<Eigen::Index>(weights.size()));
  return detail::register_points_weighted(source, target, w, false);
}

/// Similarity registration: q, t and the isotropic scale s > 0 minimising Σ |bᵢ − (s R(q) aᵢ + t)|².
/// s = λ₁ / Σ|aᵢ − ā|², the least-squares scale of this cost (Horn's symmetric √(Σ|b'|²/Σ|a'|²)
/// minimises a different, symmetric cost); it equals Eigen::umeyama's with_scaling result.
/// Bad input as register_points.
/// @param source 3×N points a
/// @param target 3×N points b
/// @return the transform with scale, its RMS residual and a status
template <class DS, class DT>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points_with_scale(const Eigen::MatrixBase<DS>& source,
                                                                                  const Eigen::MatrixBase<DT>& target) {
  using T = typename DS::Scalar;
  detail::registration_static_checks<DS, DT>();
  if (!detail::registration_shapes_ok(source, target))
    return detail::registration_failure<T>(RegistrationStatus::size_mismatch);
  return detail::register_points_impl<T>(source, target, nullptr, true);
}

/// Weighted similarity registration: minimises Σ wᵢ |bᵢ − (s R(q) aᵢ + t)|². Bad input as the
/// weighted register_points.
/// @param source 3×N points a
/// @param target 3×N points b
/// @param weights N non-negative weights (an Eigen vector expression)
/// @return the transform with scale, its weighted RMS residual and a status
template <class DS, class DT, class DW>
[[nodiscard]] inline Registration<typename DS::Scalar> register_points_with_scale(const Eigen::MatrixBase<DS>& source,
                                                                                  const Eigen::MatrixBase<DT>& target,
                                                                                  const Eigen::MatrixBase<DW>& weights) {
  return detail::register_points_weighted(source, target, weights, true);
}

}  // namespace hamilton
