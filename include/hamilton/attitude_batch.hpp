#pragma once
/// @file
/// @brief Many attitudes integrated together: AttitudeLoop's step over structure-of-arrays storage.
//
// N attitudes q_nb updated together (structure of arrays: w[], x[], y[], z[]), one gyro sample
// each per call: the quaternion loop of AttitudeLoop (lecture 2.7.5) for many bodies at once.
//
// Each attitude takes exactly AttitudeLoop's step: Jordan's closed form q ⊗ exp(½ φ), φ = ω_b dt
// (update_rates) or φ = Δθ_k + (1/12) Δθ_{k−1} × Δθ_k (update_increments, "one plus previous"
// coning compensation, coning.hpp), exp(½ φ) = [cos(θ/2), (sin(θ/2)/θ) φ] from the even
// polynomial of detail/half_angle.hpp, the step associated as detail::multiply_step, and the
// renormalisation policy folded into the step (g d) on every `every`-th call. Results equal the
// scalar AttitudeLoop's to a few ε (tests/test_attitude_batch.cpp; bit for bit when the
// compiler contracts neither or both into FMAs alike).
//
// Vectorised for SSE2/NEON (16-byte lanes), AVX (32) and AVX-512 (64) with GCC/Clang vector
// extensions: plain loops are not vectorised at g++ -O2 (GCC 12's very-cheap cost model needs a
// trip count known to be a multiple of the vector width and no run-time alias checks). The
// vector pass keeps a lane's result only where its branch-free form is AttitudeLoop's: θ² within
// the polynomial's range (HalfAngleSeriesLimit, far beyond a fast gyro loop's step), and on a
// renormalising update | |q|² − 1 | ≤ 1/32 (inside first_order's Newton range, 1/16, and far
// from exact's over/underflow). Every other lane (large steps, NaN/Inf inputs, far-from-unit or
// over/underflowing |q|) is left unchanged, marked, and redone once by a scalar step that is
// AttitudeLoop's own code (sin and cos, first_order's exact fallback, the rescaled 1/|q|); so is
// a zero attitude. The marks are made once per lane in the vector pass and kept (no lane is
// stepped twice, and no lane depends on the others or on its position: updating slices equals
// updating the whole view, bit for bit without FMA contraction). HAMILTON_NO_SIMD selects the
// scalar code.
//
// Bad input: as AttitudeLoop, lane by lane (nothing throws; the data-dependent branches are
// one per block of 32 vector chunks, "are any lanes marked", and one per element of the scalar
// tail, as AttitudeLoop's own): a NaN/Inf rate or increment makes that attitude NaN from
// then on; any finite non-zero attitude, of any norm, is pulled back to 1 by the policy as
// AttitudeLoop does (none keeps the norm); a zero attitude in a view is no attitude and turns
// all-NaN at its first update (AttitudeLoop's zero start is all-NaN, healthy() false); a
// non-finite one stays non-finite. The arrays must not overlap one another.
// Views: AttitudeBatchView<T> has the previous-increment arrays (update_rates and
// update_increments); AttitudeRateBatchView<T> has not, and has no update_increments (a
// compile error, tests/consumer/compile_fail).
// Threads: views over disjoint contiguous ranges (AttitudeBatchView::slice) may be updated from
// different threads; each view keeps its own renormalisation count, so update every slice once
// per sample.

#include "hamilton/detail/config.hpp"  // first: the C++17 check

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "hamilton/coning.hpp"
#include "hamilton/detail/half_angle.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_loop.hpp"

#if !defined(HAMILTON_NO_SIMD) && (defined(__GNUC__) || defined(__clang__)) && \
    (defined(__SSE2__) || defined(__ARM_NEON))
#define HAMILTON_BATCH_SIMD 1
#endif

namespace hamilton {

namespace detail {

/// Lane operations on one scalar (the tail of a batch and the HAMILTON_NO_SIMD build).
template <class T>
struct ScalarLanes {
  using V = T;
  using M = bool;
  static constexpr std::size_t width = 1;
  static V load(const T* p) noexcept { return *p; }
  static void store(T* p, const V& v) noexcept { *p = v; }
  static V splat(const T& s) noexcept { return s; }
  static V select(M m, const V& a, const V& b) noexcept { return m ? a : b; }
  static M not_small(const V& x2, const V& limit) noexcept { return !(x2 <= limit); }
  static M all_zero(const V& w, const V& x, const V& y, const V& z) noexcept {
    return w == T(0) && x == T(0) && y == T(0) && z == T(0);
  }
  static M either(M a, M b) noexcept { return a || b; }
  static M none() noexcept { return false; }
  static bool any(M a, M b) noexcept { return a || b; }
  static bool lane(M m, std::size_t) noexcept { return m; }
  static V inverse_sqrt(const V& v) noexcept {
    using std::sqrt;
    return T(1) / sqrt(v);
  }
};

#if defined(HAMILTON_BATCH_SIMD)
#if defined(__AVX512F__)
inline constexpr std::size_t kBatchBytes = 64;
#elif defined(__AVX__)
inline constexpr std::size_t kBatchBytes = 32;
#else
inline constexpr std::size_t kBatchBytes = 16;
#endif

template <class T>
struct BatchVector;
template <>
struct BatchVector<float> {
  typedef float type __attribute__((vector_size(kBatchBytes)));
  typedef std::int32_t mask __attribute__((vector_size(kBatchBytes)));
};
template <>
struct BatchVector<double> {
  typedef double type __attribute__((vector_size(kBatchBytes)));
  typedef std::int64_t mask __attribute__((vector_size(kBatchBytes)));
};

/// Lane operations on kBatchBytes of float or double (GCC/Clang vector extensions). Each lane
/// is the same IEEE operation as ScalarLanes does.
template <class T>
struct VectorLanes {
  using V = typename BatchVector<T>::type;
  using M = typename BatchVector<T>::mask;
  static constexpr std::size_t width = kBatchBytes / sizeof(T);
  static V load(const T* p) noexcept {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static void store(T* p, const V& v) noexcept { std::memcpy(p, &v, sizeof v); }
  static V splat(const T& s) noexcept {
    V v;
    for (std::size_t l = 0; l < width; ++l) v[l] = s;
    return v;
  }
  static V select(M m, const V& a, const V& b) noexcept {
    M ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    const M r = (m & ia) | (~m & ib);
    V v;
    std::memcpy(&v, &r, sizeof v);
    return v;
  }
  // ~(x2 <= limit): all ones where the step is outside the polynomial's range or NaN.
  static M not_small(const V& x2, const V& limit) noexcept { return ~(x2 <= limit); }
  // All ones where w = x = y = z = ±0: the OR of the four bit patterns is ±0 exactly then
  // (3 integer ORs and one compare; any other bit makes it a non-zero number, Inf or NaN).
  static M all_zero(const V& w, const V& x, const V& y, const V& z) noexcept {
    M iw, ix, iy, iz;
    std::memcpy(&iw, &w, sizeof iw);
    std::memcpy(&ix, &x, sizeof ix);
    std::memcpy(&iy, &y, sizeof iy);
    std::memcpy(&iz, &z, sizeof iz);
    const M bits = (iw | ix) | (iy | iz);
    V v;
    std::memcpy(&v, &bits, sizeof v);
    return v == V{};
  }
  static M either(const M& a, const M& b) noexcept { return a | b; }
  static M none() noexcept { return M{} & M{}; }
  // Any lane of a or b set: the OR of their 64-bit words (not lane by lane, and not a vector OR
  // of the two masks, which g++ lowers to scalar code for int64 lanes with SSE2).
  static bool any(const M& a, const M& b) noexcept {
    std::uint64_t ua[sizeof(M) / 8], ub[sizeof(M) / 8];
    std::memcpy(ua, &a, sizeof a);
    std::memcpy(ub, &b, sizeof b);
    std::uint64_t r = 0;
    for (std::size_t k = 0; k < sizeof(M) / 8; ++k) r |= ua[k] | ub[k];
    return r != 0;
  }
  static bool lane(const M& m, std::size_t l) noexcept { return m[l] != 0; }
  static V inverse_sqrt(const V& v) noexcept {
    V r = v;  // (initialised: g++ -O3 warns on a lane-by-lane fill of an uninitialised vector)
    for (std::size_t l = 0; l < width; ++l) r[l] = T(1) / std::sqrt(v[l]);
    return r;
  }
};
#endif

/// The arrays of one batch: attitudes (w x y z) and, for coning, the previous increments.
template <class T>
struct BatchArrays {
  T* w;
  T* x;
  T* y;
  T* z;
  T* px;
  T* py;
  T* pz;
};

/// Chunks (of L::width lanes) per block: the vector pass records each chunk's marks for a block
/// (2 × 32 masks, 1–4 KiB of stack), and the scalar step runs over the block's marked lanes
/// right after it, while they are in cache.
inline constexpr std::size_t kBatchBlockChunks = 32;

#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_BATCH_COLD __attribute__((noinline, cold))
#else
#define HAMILTON_BATCH_COLD
#endif

/// AttitudeLoop's step for attitude i, with sin and cos where needed: from_rotation_vector,
/// renormalization_factor (with first_order's exact fallback and the rescaled 1/|q|) and
/// multiply_step, exactly as AttitudeLoop::step_body. A zero attitude is no attitude (all NaN,
/// as AttitudeLoop's start). The previous increment read is the one before this call. Kept out
/// of the vector loop (noinline, cold: inlined, it costs the hot loop registers).
template <bool kConing, class T>
HAMILTON_BATCH_COLD void batch_scalar_step(const BatchArrays<T>& a, const T* in_x, const T* in_y, const T* in_z, const T& dt,
                       std::size_t i, Renormalization method, bool due) noexcept {
  Vector3<T> phi;
  if constexpr (kConing) {
    const Vector3<T> current(in_x[i], in_y[i], in_z[i]);
    const Vector3<T> previous(a.px[i], a.py[i], a.pz[i]);
    phi = coning_one_plus_previous(previous, current);
  } else {
    phi = Vector3<T>(dt * in_x[i], dt * in_y[i], dt * in_z[i]);
  }
  Quaternion<T> q(a.w[i], a.x[i], a.y[i], a.z[i]);
  if (q.w() == T(0) && q.x() == T(0) && q.y() == T(0) && q.z() == T(0)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    q = Quaternion<T>(nan, nan, nan, nan);
  }
  Quaternion<T> d = from_rotation_vector(phi);
  if (due) d = d * renormalization_factor(q, method);
  const Quaternion<T> r = multiply_step(q, d);
  a.w[i] = r.w(), a.x[i] = r.x(), a.y[i] = r.y(), a.z[i] = r.z();
  if constexpr (kConing) a.px[i] = in_x[i], a.py[i] = in_y[i], a.pz[i] = in_z[i];
}

/// One pass over [begin, end) in chunks of L::width (end − begin a multiple of it), block by
/// block. The vector code steps the lanes it can do exactly as AttitudeLoop (θ² within the
/// polynomial's range; when due, |q|² near 1) and leaves the others untouched; the decision is
/// made once per lane, from the vector pass's own φ and |q|², stored, and the scalar step then
/// redoes exactly the marked lanes from their unchanged inputs (previous increment included),
/// and turns zero attitudes all-NaN. No lane is stepped twice, and a lane's result does not
/// depend on the other lanes of the call.
template <class L, bool kConing, Renormalization kMethod, bool kDue, class T>
void batch_pass(const BatchArrays<T>& a, const T* __restrict in_x, const T* __restrict in_y,
                const T* __restrict in_z, const T& dt, std::size_t begin, std::size_t end) noexcept {
  using V = typename L::V;
  using M = typename L::M;
  T* __restrict qw = a.w;
  T* __restrict qx = a.x;
  T* __restrict qy = a.y;
  T* __restrict qz = a.z;
  T* __restrict px = a.px;
  T* __restrict py = a.py;
  T* __restrict pz = a.pz;
  const V limit = L::splat(T(HalfAngleSeriesLimit<T>::value));
  const V vdt = L::splat(dt);
  const V one_twelfth = L::splat(T(1) / T(12));
  // The coefficients of half_angle_series, in its order.
  const V c1 = L::splat(T(-1) / T(8)), c2 = L::splat(T(1) / T(384)), c3 = L::splat(T(-1) / T(46080)),
          c4 = L::splat(T(1) / T(10321920));
  const V s0 = L::splat(T(1) / T(2)), s1 = L::splat(T(-1) / T(48)), s2 = L::splat(T(1) / T(3840)),
          s3 = L::splat(T(-1) / T(645120)), s4 = L::splat(T(1) / T(185794560));
  const V one = L::splat(T(1)), three = L::splat(T(3)), half = L::splat(T(0.5));
  // A renormalising update takes the vector pass only where t = θ² + 1024·limit·(|q|² − 1)² ≤
  // limit: then θ² ≤ limit and | |q|² − 1 | ≤ 1/32 (to rounding), inside first_order's Newton
  // range (1/16) and far from exact's over/underflow, where AttitudeLoop uses the same
  // branch-free form (t = θ² exactly where |q|² = 1).
  // (One comparison for the select mask: g++ 12 lowers a select on the OR of two int64 masks
  // to scalar code with SSE2, 30 % slower in double.) Every other lane takes the scalar step:
  // AttitudeLoop's own code.
  const V norm_weight = L::splat(T(1024) * T(HalfAngleSeriesLimit<T>::value));
  // The marks of one block: left unchanged, and zero attitude (kept apart: g++ lowers the OR of
  // two int64 comparison masks to scalar code with SSE2, as it does a select on one).
  constexpr std::size_t block_lanes = kBatchBlockChunks * L::width;
  M unchanged[L::width == 1 ? 1 : kBatchBlockChunks], zero[L::width == 1 ? 1 : kBatchBlockChunks];
  for (std::size_t block = begin; block < end; block += block_lanes) {
    const std::size_t block_end = end - block < block_lanes ? end : block + block_lanes;
    M any_unchanged = L::none(), any_zero = L::none();
    for (std::size_t i = block, j = 0; i < block_end; i += L::width, ++j) {
      V fx, fy, fz;  // φ
      V cx{}, cy{}, cz{}, ox{}, oy{}, oz{};
      if constexpr (kConing) {
        cx = L::load(in_x + i), cy = L::load(in_y + i), cz = L::load(in_z + i);
        ox = L::load(px + i), oy = L::load(py + i), oz = L::load(pz + i);
        // coning_one_plus_previous: current + (1/12) (previous × current), Eigen's cross order.
        fx = cx + one_twelfth * (oy * cz - oz * cy);
        fy = cy + one_twelfth * (oz * cx - ox * cz);
        fz = cz + one_twelfth * (ox * cy - oy * cx);
      } else {
        fx = vdt * L::load(in_x + i);
        fy = vdt * L::load(in_y + i);
        fz = vdt * L::load(in_z + i);
      }
      const V x2 = fx * fx + fy * fy + fz * fz;
      const V c = one + x2 * (c1 + x2 * (c2 + x2 * (c3 + x2 * c4)));
      const V s = s0 + x2 * (s1 + x2 * (s2 + x2 * (s3 + x2 * s4)));
      V dw = c, dx = s * fx, dy = s * fy, dz = s * fz;
      const V w = L::load(qw + i), x = L::load(qx + i), y = L::load(qy + i), z = L::load(qz + i);
      V t = x2;
      if constexpr (kDue && kMethod != Renormalization::none) {
        const V n2 = w * w + x * x + y * y + z * z;
        V g;
        if constexpr (kMethod == Renormalization::exact) {
          g = L::inverse_sqrt(n2);
        } else {
          g = (three - n2) * half;
        }
        const V e = n2 - one;
        t = t + norm_weight * (e * e);
        dw = dw * g, dx = dx * g, dy = dy * g, dz = dz * g;
      }
      // multiply_step(q, d)
      const V nw = w * dw - (x * dx + y * dy + z * dz);
      const V nx = x * dw + (w * dx + y * dz - z * dy);
      const V ny = y * dw + (w * dy - x * dz + z * dx);
      const V nz = z * dw + (w * dz + x * dy - y * dx);
      // Left unchanged: outside the polynomial's (and the policy's) range, or NaN.
      const M out = L::not_small(t, limit);
      // Redone by the scalar step: those, and a zero attitude (AttitudeLoop's no-attitude: all
      // NaN), which the vector pass may step (0 stays 0, whatever φ: the scalar step gives NaN).
      const M is_zero = L::all_zero(w, x, y, z);
      L::store(qw + i, L::select(out, w, nw));
      L::store(qx + i, L::select(out, x, nx));
      L::store(qy + i, L::select(out, y, ny));
      L::store(qz + i, L::select(out, z, nz));
      if constexpr (kConing) {
        L::store(px + i, L::select(out, ox, cx));
        L::store(py + i, L::select(out, oy, cy));
        L::store(pz + i, L::select(out, oz, cz));
      }
      if constexpr (L::width == 1) {  // the scalar tail (and HAMILTON_NO_SIMD): right away
        if (L::lane(out, 0) || L::lane(is_zero, 0))
          batch_scalar_step<kConing>(a, in_x, in_y, in_z, dt, i, kMethod, kDue);
      } else {
        unchanged[j] = out;
        zero[j] = is_zero;
        any_unchanged = L::either(any_unchanged, out);
        any_zero = L::either(any_zero, is_zero);
      }
    }
    if constexpr (L::width > 1) {
      if (L::any(any_unchanged, any_zero)) {
        for (std::size_t i = block, j = 0; i < block_end; i += L::width, ++j)
          for (std::size_t l = 0; l < L::width; ++l)
            if (L::lane(unchanged[j], l) || L::lane(zero[j], l))
              batch_scalar_step<kConing>(a, in_x, in_y, in_z, dt, i + l, kMethod, kDue);
      }
    }
  }
}

template <bool kConing, Renormalization kMethod, bool kDue, class T>
void batch_update(const BatchArrays<T>& a, std::size_t n, const T* in_x, const T* in_y, const T* in_z,
                  const T& dt) noexcept {
  std::size_t vector_end = 0;
#if defined(HAMILTON_BATCH_SIMD)
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    using L = VectorLanes<T>;
    vector_end = n - n % L::width;
    batch_pass<L, kConing, kMethod, kDue>(a, in_x, in_y, in_z, dt, 0, vector_end);
  }
#endif
  batch_pass<ScalarLanes<T>, kConing, kMethod, kDue>(a, in_x, in_y, in_z, dt, vector_end, n);
}

template <bool kConing, class T>
void batch_dispatch(const BatchArrays<T>& a, std::size_t n, const T* in_x, const T* in_y, const T* in_z,
                    const T& dt, Renormalization method, bool due) noexcept {
  if (!due || method == Renormalization::none) {
    batch_update<kConing, Renormalization::none, false>(a, n, in_x, in_y, in_z, dt);
  } else if (method == Renormalization::exact) {
    batch_update<kConing, Renormalization::exact, true>(a, n, in_x, in_y, in_z, dt);
  } else {
    batch_update<kConing, Renormalization::first_order, true>(a, n, in_x, in_y, in_z, dt);
  }
}

}  // namespace detail

#undef HAMILTON_BATCH_COLD

template <class T>
class AttitudeBatch;

/// N attitudes in caller-provided arrays, updated together with AttitudeLoop's step and
/// renormalisation policy. Two kinds, told apart by the type so that a missing array is a
/// compile error, not a null dereference:
///   - AttitudeBatchView<T> (kIncrements = true): w[], x[], y[], z[] and the previous increments
///     px[], py[], pz[] for coning compensation; update_rates and update_increments.
///   - AttitudeRateBatchView<T> = AttitudeBatchView<T, false>: w[], x[], y[], z[] only;
///     update_rates only (update_increments and the 7-array constructor do not compile).
/// A view: copies share the arrays (each copy counts updates for the policy on its own). Never
/// allocates. The attitudes are the caller's, taken as they are at each update: a zero attitude
/// (w = x = y = z = 0) is no attitude, as AttitudeLoop's zero start, and turns all-NaN at its
/// first update, under every policy; a non-finite one stays non-finite (both: AttitudeLoop's
/// healthy() false). Any finite non-zero attitude is pulled to |q| = 1 as by AttitudeLoop.
/// @tparam T float, double or long double (long double: scalar code)
/// @tparam kIncrements true: with the previous-increment arrays (update_increments); false: rates only
template <class T, bool kIncrements = true>
class AttitudeBatchView {
 public:
  /// A rates-only view: AttitudeRateBatchView<T>(w, x, y, z, n) (AttitudeBatchView<T> needs px, py, pz).
  /// @param w the attitudes' w components, n of them, updated in place
  /// @param x the x components
  /// @param y the y components
  /// @param z the z components
  /// @param n           number of attitudes.
  /// @param policy      AttitudeLoop's renormalisation policy (every = 0 is taken as 1).
  template <bool kHasIncrements = kIncrements>
  AttitudeBatchView(T* w, T* x, T* y, T* z, std::size_t n, RenormalizationPolicy policy = RenormalizationPolicy{}) noexcept
      : a_{w, x, y, z, nullptr, nullptr, nullptr}, n_(n), policy_(policy) {
    static_assert(!kHasIncrements,
                  "hamilton: AttitudeBatchView<T> needs the previous-increment arrays (w, x, y, z, px, py, pz, n); "
                  "for update_rates only use AttitudeRateBatchView<T>(w, x, y, z, n)");
    if (policy_.every == 0) policy_.every = 1;
  }

  /// A view for update_rates and update_increments: AttitudeBatchView<T>(w, x, y, z, px, py, pz, n).
  /// @param w the attitudes' w components, n of them, updated in place
  /// @param x the x components
  /// @param y the y components
  /// @param z the z components
  /// @param px the previous increments' x components, for coning compensation (zero them at start)
  /// @param py their y components
  /// @param pz their z components
  /// @param n              number of attitudes.
  /// @param policy         AttitudeLoop's renormalisation policy (every = 0 is taken as 1).
  template <bool kHasIncrements = kIncrements>
  AttitudeBatchView(T* w, T* x, T* y, T* z, T* px, T* py, T* pz, std::size_t n,
                    RenormalizationPolicy policy = RenormalizationPolicy{}) noexcept
      : a_{w, x, y, z, px, py, pz}, n_(n), policy_(policy) {
    static_assert(kHasIncrements,
                  "hamilton: AttitudeRateBatchView<T> takes no previous-increment arrays; "
                  "use AttitudeBatchView<T>(w, x, y, z, px, py, pz, n) for update_increments");
    if (policy_.every == 0) policy_.every = 1;
  }

  /// One sample per attitude: body rates ω_b (rad/s, one array per axis, n each), held constant
  /// over dt (s). Attitude i becomes AttitudeLoop::update_rate's result for (ωx[i], ωy[i], ωz[i]).
  /// @param omega_x body rates about x (rad/s), n of them
  /// @param omega_y body rates about y
  /// @param omega_z body rates about z
  /// @param dt the sample interval (s)
  void update_rates(const T* omega_x, const T* omega_y, const T* omega_z, const T& dt) noexcept {
    detail::batch_dispatch<false>(a_, n_, omega_x, omega_y, omega_z, dt, policy_.method, renormalization_due());
  }

  /// Body rates as an n × 3 column-major matrix (each column one axis: the arrays above).
  /// @param omega_b the rates (rad/s), row i for attitude i
  /// @param dt the sample interval (s)
  void update_rates(const Eigen::Ref<const Eigen::Matrix<T, Eigen::Dynamic, 3>>& omega_b, const T& dt) noexcept {
    update_rates(omega_b.col(0).data(), omega_b.col(1).data(), omega_b.col(2).data(), dt);
  }

  /// One gyro delta-angle increment Δθ (rad) per attitude, coning-compensated by "one plus
  /// previous" as AttitudeLoop::update_increment. Only on AttitudeBatchView<T> (with the
  /// previous-increment arrays): on AttitudeRateBatchView<T> it does not compile.
  /// @param delta_x the increments about x (rad), n of them
  /// @param delta_y the increments about y
  /// @param delta_z the increments about z
  template <bool kHasIncrements = kIncrements>
  void update_increments(const T* delta_x, const T* delta_y, const T* delta_z) noexcept {
    static_assert(kHasIncrements,
                  "hamilton: update_increments needs the previous-increment arrays: "
                  "use AttitudeBatchView<T>(w, x, y, z, px, py, pz, n), not AttitudeRateBatchView<T>");
    detail::batch_dispatch<true>(a_, n_, delta_x, delta_y, delta_z, T(0), policy_.method, renormalization_due());
  }

  /// Increments as an n × 3 column-major matrix (AttitudeBatchView<T> only, as above).
  /// @param delta the increments (rad), row i for attitude i
  template <bool kHasIncrements = kIncrements>
  void update_increments(const Eigen::Ref<const Eigen::Matrix<T, Eigen::Dynamic, 3>>& delta) noexcept {
    update_increments<kHasIncrements>(delta.col(0).data(), delta.col(1).data(), delta.col(2).data());
  }

  /// The attitudes [begin, begin + count) as a view of the same kind, with this view's policy
  /// and update count (for splitting a batch across threads over contiguous ranges). Updating
  /// the slices of a view gives the same attitudes as updating the whole view (bit for bit
  /// without FMA contraction; with it, within a few ε where a lane moves between a vector
  /// chunk and the scalar tail).
  /// @param begin the first attitude of the slice
  /// @param count the number of attitudes in it (begin + count ≤ size())
  /// @return the view of the slice
  [[nodiscard]] AttitudeBatchView slice(std::size_t begin, std::size_t count) const noexcept {
    AttitudeBatchView v = *this;
    v.a_ = {a_.w + begin, a_.x + begin, a_.y + begin, a_.z + begin,
            a_.px ? a_.px + begin : nullptr, a_.py ? a_.py + begin : nullptr, a_.pz ? a_.pz + begin : nullptr};
    v.n_ = count;
    return v;
  }

  /// Number of attitudes.
  /// @return n
  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  /// Attitude i (a copy).
  /// @param i the index, below size()
  /// @return q_nb of attitude i
  [[nodiscard]] Quaternion<T> attitude(std::size_t i) const noexcept {
    return Quaternion<T>(a_.w[i], a_.x[i], a_.y[i], a_.z[i]);
  }
  /// The renormalisation policy.
  /// @return the policy every update applies
  [[nodiscard]] const RenormalizationPolicy& policy() const noexcept { return policy_; }

 private:
  template <class>
  friend class AttitudeBatch;

  bool renormalization_due() noexcept {
    if (++since_renormalization_ < policy_.every) return false;
    since_renormalization_ = 0;
    return true;
  }

  detail::BatchArrays<T> a_;
  std::size_t n_;
  RenormalizationPolicy policy_;
  std::uint32_t since_renormalization_ = 0;
};

/// A view over caller arrays for update_rates only (no previous-increment arrays, so no
/// update_increments): AttitudeRateBatchView<T> v(w, x, y, z, n).
template <class T>
using AttitudeRateBatchView = AttitudeBatchView<T, false>;

/// Deduction: `AttitudeBatchView v(w, x, y, z, n)` is a rates-only view.
template <class T>
AttitudeBatchView(T*, T*, T*, T*, std::size_t) -> AttitudeBatchView<T, false>;
/// Deduction: `AttitudeBatchView v(w, x, y, z, n, policy)` is a rates-only view.
template <class T>
AttitudeBatchView(T*, T*, T*, T*, std::size_t, RenormalizationPolicy) -> AttitudeBatchView<T, false>;
/// Deduction: `AttitudeBatchView v(w, x, y, z, px, py, pz, n)` has the previous increments.
template <class T>
AttitudeBatchView(T*, T*, T*, T*, T*, T*, T*, std::size_t) -> AttitudeBatchView<T, true>;
/// Deduction: `AttitudeBatchView v(w, x, y, z, px, py, pz, n, policy)` has the previous increments.
template <class T>
AttitudeBatchView(T*, T*, T*, T*, T*, T*, T*, std::size_t, RenormalizationPolicy) -> AttitudeBatchView<T, true>;

/// N attitudes with their own storage (std::vector, allocated at construction only), updated
/// as AttitudeBatchView does. Copyable; a copy owns its own arrays.
template <class T>
class AttitudeBatch {
 public:
  /// n attitudes, all starting from q0 (default the identity) exactly as AttitudeLoop(q0, policy)
  /// starts: q0 is kept as given, not normalised (a non-unit q0 is pulled to |q| = 1 by the
  /// policy at its first application, from any finite non-zero norm; `none` keeps |q0|), and a
  /// zero or non-finite q0 gives all-NaN attitudes; previous increments zero.
  /// @param n the number of attitudes
  /// @param q0 the start attitude of every one
  /// @param policy AttitudeLoop's renormalisation policy
  explicit AttitudeBatch(std::size_t n, const Quaternion<T>& q0 = Quaternion<T>::identity(),
                         RenormalizationPolicy policy = RenormalizationPolicy{})
      : AttitudeBatch(n, AttitudeLoop<T>(q0, policy).attitude(), policy, 0) {}

  /// Number of attitudes.
  /// @return n
  [[nodiscard]] std::size_t size() const noexcept { return w_.size(); }

  /// See AttitudeBatchView::update_rates.
  /// @param omega_x body rates about x (rad/s), n of them
  /// @param omega_y body rates about y
  /// @param omega_z body rates about z
  /// @param dt the sample interval (s)
  void update_rates(const T* omega_x, const T* omega_y, const T* omega_z, const T& dt) noexcept {
    AttitudeBatchView<T> v = view();
    v.update_rates(omega_x, omega_y, omega_z, dt);
    since_renormalization_ = v.since_renormalization_;
  }
  /// See AttitudeBatchView::update_rates.
  /// @param omega_b the rates (rad/s), row i for attitude i
  /// @param dt the sample interval (s)
  void update_rates(const Eigen::Ref<const Eigen::Matrix<T, Eigen::Dynamic, 3>>& omega_b, const T& dt) noexcept {
    update_rates(omega_b.col(0).data(), omega_b.col(1).data(), omega_b.col(2).data(), dt);
  }
  /// See AttitudeBatchView::update_increments.
  /// @param delta_x the increments about x (rad), n of them
  /// @param delta_y the increments about y
  /// @param delta_z the increments about z
  void update_increments(const T* delta_x, const T* delta_y, const T* delta_z) noexcept {
    AttitudeBatchView<T> v = view();
    v.update_increments(delta_x, delta_y, delta_z);
    since_renormalization_ = v.since_renormalization_;
  }
  /// See AttitudeBatchView::update_increments.
  /// @param delta the increments (rad), row i for attitude i
  void update_increments(const Eigen::Ref<const Eigen::Matrix<T, Eigen::Dynamic, 3>>& delta) noexcept {
    update_increments(delta.col(0).data(), delta.col(1).data(), delta.col(2).data());
  }

  /// A view over all attitudes with this batch's policy and update count. Updates through it
  /// are not counted by the batch itself.
  /// @return the view
  [[nodiscard]] AttitudeBatchView<T> view() noexcept {
    AttitudeBatchView<T> v(w_.data(), x_.data(), y_.data(), z_.data(), px_.data(), py_.data(), pz_.data(),
                           w_.size(), policy_);
    v.since_renormalization_ = since_renormalization_;
    return v;
  }

  /// Attitude i (a copy).
  /// @param i the index, below size()
  /// @return q_nb of attitude i
  [[nodiscard]] Quaternion<T> attitude(std::size_t i) const noexcept {
    return Quaternion<T>(w_[i], x_[i], y_[i], z_[i]);
  }
  /// Sets attitude i as AttitudeLoop::reset(q) sets its attitude: as given, no normalisation (a
  /// non-unit q is pulled to 1 by the policy), all-NaN for a zero or non-finite q. Unlike
  /// reset(), the previous increment and the update count are kept.
  /// @param i the index, below size()
  /// @param q the attitude
  void set_attitude(std::size_t i, const Quaternion<T>& q) noexcept {
    const Quaternion<T> s = AttitudeLoop<T>(q, policy_).attitude();
    w_[i] = s.w(), x_[i] = s.x(), y_[i] = s.y(), z_[i] = s.z();
  }
  /// The w components (n of them).
  /// @return a pointer to the array
  [[nodiscard]] const T* w() const noexcept { return w_.data(); }
  /// The x components (n of them).
  /// @return a pointer to the array
  [[nodiscard]] const T* x() const noexcept { return x_.data(); }
  /// The y components (n of them).
  /// @return a pointer to the array
  [[nodiscard]] const T* y() const noexcept { return y_.data(); }
  /// The z components (n of them).
  /// @return a pointer to the array
  [[nodiscard]] const T* z() const noexcept { return z_.data(); }

 private:
  AttitudeBatch(std::size_t n, const Quaternion<T>& q0, RenormalizationPolicy policy, int /*tag*/)
      : w_(n, q0.w()), x_(n, q0.x()), y_(n, q0.y()), z_(n, q0.z()), px_(n, T(0)), py_(n, T(0)), pz_(n, T(0)),
        policy_(policy) {
    if (policy_.every == 0) policy_.every = 1;
  }

  std::vector<T> w_, x_, y_, z_, px_, py_, pz_;
  RenormalizationPolicy policy_;
  std::uint32_t since_renormalization_ = 0;
};

}  // namespace hamilton
