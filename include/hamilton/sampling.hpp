#pragma once
// Sets of rotations that cover SO(3) evenly, and measures of how evenly a set does.
//
// Conventions: unit quaternions, w x y z; every generator returns the canonical sign (w ≥ 0,
// canonical()), and q and −q are one rotation. Distances are rotation angles in [0, π],
// angular_distance(p, q) = 2 atan2(|vec(p* q)|, |w(p* q)|) (twice the geodesic on S³).
//   * uniform_random_rotation: Haar-uniform, Shoemake, "Uniform random rotations", Graphics
//     Gems III (1992): three uniforms, no rejection; the uniforms are built from the
//     generator's bits (not std::uniform_real_distribution, whose output is implementation-defined).
//   * super_fibonacci: Alexa, "Super-Fibonacci Spirals: Fast, Low-Discrepancy Sampling of
//     SO(3)", CVPR 2022, Algorithm 1 (φ = √2, ψ⁴ = ψ + 4), O(1) per index.
//   * hopf_grid: Yershova, Jain, LaValle, Mitchell, "Generating uniform incremental grids on SO(3)
//     using the Hopf fibration", IJRR 2010: HEALPix cells on S² × intervals on S¹, 72·8^r cells
//     at level r, each cell split into 8 at the next level; O(1) access to element i. The southern
//     HEALPix faces use the second Hopf chart so that every cell shrinks (see hopf_grid).
//   * covering_radius_lower_bound: the volume bound n(ρ − sin ρ) ≥ π that no set of n rotations beats.
//   * tetrahedral_group, octahedral_group, icosahedral_group: the finite rotation groups (12, 24,
//     60 rotations), exact to rounding.
//   * min_separation, covering_radius: the two quality measures of a set, on any range.
//
// Bad input: generators return an all-NaN quaternion for an index out of range; the measures
// normalise their inputs (any non-zero scale is fine) and return NaN if any input is zero or
// not finite. Nothing throws except the caller's generator and std::bad_alloc in the measures
// (which allocate O(N) working memory; they are not hot-path functions).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "hamilton/detail/constants.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"

namespace hamilton {

namespace detail {

/// Number of uniformly random bits one call of a generator G yields: ⌊log₂(G::max() − G::min() + 1)⌋,
/// capped at 64 (a full 64-bit range counts as 64).
template <class G>
constexpr int urbg_bits() noexcept {
  using U = typename G::result_type;
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<U>(G::max() - G::min()));
  if (range == std::numeric_limits<std::uint64_t>::max()) return 64;
  int b = 0;
  while (b < 63 && (std::uint64_t{1} << (b + 1)) - 1 <= range) ++b;
  return b;
}

/// True when the range of G is exactly 2^urbg_bits<G>() values (every draw is usable as it is).
template <class G>
constexpr bool urbg_is_power_of_two() noexcept {
  using U = typename G::result_type;
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<U>(G::max() - G::min()));
  constexpr int bits = urbg_bits<G>();
  if constexpr (bits == 64) {
    return true;
  } else {
    return range == (std::uint64_t{1} << bits) - 1;
  }
}

/// One draw of urbg_bits<G>() uniform bits. For a range that is not a power of two (e.g.
/// std::minstd_rand) draws at or above the largest multiple of 2^bits are redrawn (fewer than 2
/// draws on average); for a power-of-two range (mt19937, mt19937_64, ranlux) never.
template <class G>
std::uint64_t urbg_draw(G& g) noexcept(noexcept(g())) {
  constexpr int bits = urbg_bits<G>();
  if constexpr (urbg_is_power_of_two<G>()) {
    return static_cast<std::uint64_t>(static_cast<typename G::result_type>(g() - G::min()));
  } else {
    using U = typename G::result_type;
    constexpr std::uint64_t range = static_cast<std::uint64_t>(static_cast<U>(G::max() - G::min())) + 1;
    constexpr std::uint64_t block = std::uint64_t{1} << bits;
    constexpr std::uint64_t limit = (range / block) * block;
    for (;;) {
      const std::uint64_t v = static_cast<std::uint64_t>(static_cast<U>(g() - G::min()));
      if (v < limit) return v & (block - 1);
    }
  }
}

/// `count` ≤ 64 uniform bits from g, the first draw in the most significant bits.
template <class G>
std::uint64_t random_bits(G& g, int count) noexcept(noexcept(g())) {
  constexpr int per = urbg_bits<G>();
  std::uint64_t r = 0;
  int have = 0;
  while (have < count) {
    const std::uint64_t v = urbg_draw(g);
    const int take = std::min(per, count - have);
    r = (take == 64) ? v : ((r << take) | (v >> (per - take)));
    have += take;
  }
  return r;
}

/// Bits per uniform for T: its mantissa width, capped at 64 (float 24, double 53, x86 long double 64).
template <class T>
constexpr int uniform_bits() noexcept {
  return std::numeric_limits<T>::digits < 64 ? std::numeric_limits<T>::digits : 64;
}

/// k · 2^−b for b = uniform_bits<T>() and k uniform in [0, 2^b): a uniform on [0, 1), exact in T.
template <class T, class G>
T uniform01(G& g) noexcept(noexcept(g())) {
  constexpr int b = uniform_bits<T>();
  using std::ldexp;
  return ldexp(static_cast<T>(random_bits(g, b)), -b);
}

/// (hi, lo) of the 128-bit product a·b, portable (four 32×32 products).
constexpr std::pair<std::uint64_t, std::uint64_t> mul_64x64(std::uint64_t a, std::uint64_t b) noexcept {
  const std::uint64_t m = 0xffffffffu;
  const std::uint64_t a0 = a & m, a1 = a >> 32, b0 = b & m, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & m) + (p10 & m);
  const std::uint64_t lo = (mid << 32) | (p00 & m);
  const std::uint64_t hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  return {hi, lo};
}

/// The signed fractional part of m·c, in turns, in [−½, ½), for the constant c = (c_hi + c_lo·2⁻⁶⁴)·2⁻⁶⁴
/// (a 128-bit fixed-point fraction) and any m < 2⁶⁴: exact integer arithmetic modulo 1, so the
/// error is below m·2⁻¹²⁸ (< 2⁻⁶⁴ turns) however large m is, then one rounding to T.
template <class T>
T fractional_turns(std::uint64_t m, std::uint64_t c_hi, std::uint64_t c_lo) noexcept {
  const auto h = mul_64x64(m, c_hi);  // m·c_hi: its low word is the first 64 fraction bits
  const auto l = mul_64x64(m, c_lo);  // m·c_lo·2⁻⁶⁴: its high word adds to them
  const std::uint64_t f_hi = h.second + l.first;  // mod 2⁶⁴ drops the integer part
  const std::uint64_t f_lo = l.second;
  // f_hi as two's complement: the turn count reduced to [−½, ½).
  const bool negative = (f_hi >> 63) != 0;
  const std::uint64_t mag_hi = negative ? ~f_hi + (f_lo == 0 ? 1u : 0u) : f_hi;
  const std::uint64_t mag_lo = negative ? (~f_lo + 1) : f_lo;
  using std::ldexp;
  const T mag = ldexp(static_cast<T>(mag_hi), -64) + ldexp(static_cast<T>(mag_lo), -128);
  return negative ? -mag : mag;
}

/// A T constant from its float, double and long double literals (each correctly rounded by the
/// compiler; no double rounding through long double).
template <class T>
constexpr T literal(float f, double d, long double l) noexcept {
  if constexpr (std::is_same_v<T, float>) {
    static_cast<void>(d);
    static_cast<void>(l);
    return f;
  } else if constexpr (std::is_same_v<T, double>) {
    static_cast<void>(f);
    static_cast<void>(l);
    return d;
  } else {
    static_cast<void>(f);
    static_cast<void>(d);
    return static_cast<T>(l);
  }
}

/// True when (w, x, y, z) is already the canonical representative (w > 0, or w = 0 and the first
/// non-zero of x, y, z positive).
template <class T>
constexpr bool is_canonical(T w, T x, T y, T z) noexcept {
  if (w != T(0)) return w > T(0);
  if (x != T(0)) return x > T(0);
  if (y != T(0)) return y > T(0);
  return z > T(0);
}

}  // namespace detail

// =========================================================================================
// Uniform random rotations
// =========================================================================================

/// A Haar-uniform random rotation (Shoemake 1992, Graphics Gems III "Uniform random rotations"):
/// with u₁, u₂, u₃ uniform on [0, 1), r₁ = √(1 − u₁), r₂ = √u₁, θ₁ = 2πu₂, θ₂ = 2πu₃,
/// (x, y, z, w) = (r₁ sin θ₁, r₁ cos θ₁, r₂ sin θ₂, r₂ cos θ₂), then the canonical sign.
/// Each uᵢ is k·2⁻ᵇ with b = min(digits of T, 64) bits taken from the generator itself (first
/// draw most significant), so for a given engine and seed the uniforms are the same on every
/// platform and standard library; the result can differ between platforms by a few ulp (the
/// library's sin and cos, the compiler's contraction of a·b + c). Draws per call: 3·⌈b / bits per draw⌉ for a generator
/// whose range is a power of two (mt19937_64 with double: 3); other ranges (minstd_rand) redraw
/// values above the largest power-of-two block (fewer than twice as many draws on average).
/// @tparam T float, double or long double.
/// @param g any standard UniformRandomBitGenerator (passed in: no global state).
/// @return a unit quaternion, |q| = 1 to a few ε, w ≥ 0. Bad input: none (the generator is trusted).
template <class T, class G>
[[nodiscard]] Quaternion<T> uniform_random_rotation(G& g) noexcept(noexcept(g())) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T u1 = detail::uniform01<T>(g);
  const T u2 = detail::uniform01<T>(g);
  const T u3 = detail::uniform01<T>(g);
  const T two_pi = T(2) * detail::pi<T>();
  const T r1 = sqrt(T(1) - u1), r2 = sqrt(u1);  // 1 − u₁ is exact
  const T t1 = two_pi * u2, t2 = two_pi * u3;
  return canonical(Quaternion<T>(r2 * cos(t2), r1 * sin(t1), r1 * cos(t1), r2 * sin(t2)));
}

// =========================================================================================
// Super-Fibonacci spirals
// =========================================================================================

/// The largest n that super_fibonacci accepts: 2⁶² (2n and 2i + 1 are then exact in 64 bits).
inline constexpr std::uint64_t kSuperFibonacciMaxCount = std::uint64_t{1} << 62;

/// The i-th of n super-Fibonacci rotations (Alexa, CVPR 2022, Algorithm 1):
/// s = i + ½, r = √(s/n), R = √(1 − s/n), α = 2πs/φ, β = 2πs/ψ with φ = √2 and ψ ≈ 1.5337511687552
/// the real root of ψ⁴ = ψ + 4; (w, x, y, z) = (r sin α, r cos α, R sin β, R cos β), then the canonical sign.
/// O(1) and exact in the index for any n ≤ 2⁶²: s/φ and s/ψ are reduced modulo 1 in 128-bit integer
/// arithmetic (error < 2⁻⁶⁴ turns), and s/n, 1 − s/n are (2i + 1)/(2n) and (2n − 2i − 1)/(2n) from exact
/// integers, so i = n − 1 for n = 10⁹ or 10¹⁸ is as accurate as i = 0 (to a few ε of T).
/// @param i the index, 0 ≤ i < n.
/// @param n the number of rotations in the set, 1 ≤ n ≤ kSuperFibonacciMaxCount.
/// @return a unit quaternion, w ≥ 0. Bad input (n = 0, n > 2⁶², i ≥ n): all-NaN.
template <class T>
[[nodiscard]] Quaternion<T> super_fibonacci(std::uint64_t i, std::uint64_t n) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (n == 0 || n > kSuperFibonacciMaxCount || i >= n) return detail::nan_quaternion<T>();
  // 1/(2φ) = √2/4 and 1/(2ψ) as 128-bit binary fractions (truncated; computed to 60 digits).
  constexpr std::uint64_t kPhiHi = 0x5a827999fcef3242u, kPhiLo = 0x2cbec4d9baa55f4fu;
  constexpr std::uint64_t kPsiHi = 0x53749ce6c8dd0d0au, kPsiLo = 0xc146edb294550efau;
  const std::uint64_t m = 2 * i + 1;  // 2s
  const T two_pi = T(2) * detail::pi<T>();
  const T alpha = two_pi * detail::fractional_turns<T>(m, kPhiHi, kPhiLo);  // 2πs/φ mod 2π, in [−π, π)
  const T beta = two_pi * detail::fractional_turns<T>(m, kPsiHi, kPsiLo);
  const T two_n = static_cast<T>(2 * n);
  const T r = sqrt(static_cast<T>(m) / two_n);
  const T big_r = sqrt(static_cast<T>(2 * n - m) / two_n);
  return canonical(Quaternion<T>(r * sin(alpha), r * cos(alpha), big_r * sin(beta), big_r * cos(beta)));
}

/// Writes the n = distance(first, last) super-Fibonacci rotations super_fibonacci<T>(i, n) into
/// [first, last), T being the Scalar of the range's value type (a Quaternion<T> or a writable map).
/// No allocation. Bad input: an empty range writes nothing; n > 2⁶² writes all-NaN.
/// @param first, last a forward range of quaternions.
template <class ForwardIt>
void fill_super_fibonacci(ForwardIt first, ForwardIt last) noexcept {
  using Q = typename std::iterator_traits<ForwardIt>::value_type;
  using T = typename Q::Scalar;
  const auto n = static_cast<std::uint64_t>(std::distance(first, last));
  for (std::uint64_t i = 0; first != last; ++first, ++i) *first = super_fibonacci<T>(i, n);
}

/// The n super-Fibonacci rotations as a new vector (allocates n quaternions).
/// @param n the number of rotations; 0 gives an empty vector.
/// @return the vector q with q[i] = super_fibonacci<T>(i, n).
template <class T>
[[nodiscard]] std::vector<Quaternion<T>> super_fibonacci_set(std::size_t n) {
  std::vector<Quaternion<T>> out(n);
  fill_super_fibonacci(out.begin(), out.end());
  return out;
}

// =========================================================================================
// Hopf-fibration grid (Yershova, Jain, LaValle, Mitchell, IJRR 2010)
// =========================================================================================

/// The finest level hopf_grid supports: 19 (72·8¹⁹ ≈ 1.0·10¹⁸ rotations, indices fit in 64 bits).
inline constexpr int kHopfGridMaxLevel = 19;

/// Number of rotations at level r of the Hopf grid: 72·8^r (12·4^r HEALPix pixels × 6·2^r circle
/// intervals). Bad input: r < 0 or r > kHopfGridMaxLevel gives 0.
/// @param level r.
/// @return 72·8^r, or 0.
[[nodiscard]] constexpr std::uint64_t hopf_grid_size(int level) noexcept {
  if (level < 0 || level > kHopfGridMaxLevel) return 0;
  return std::uint64_t{72} << (3 * level);
}

/// Element i of level r of the Hopf-fibration grid (Yershova et al. 2010), in O(r) bit operations
/// and no allocation: the centre of cell i in Hopf coordinates (θ, φ) ∈ S², ψ ∈ [0, 2π), with
/// (θ, φ) the centre of a HEALPix pixel at N_side = 2^r (Górski et al. 2005, ApJ 622, nested scheme)
/// and ψ = (j + ½)·2π/(6·2^r), then the canonical sign. The paper's coordinates
/// q = (cos(θ/2) cos(ψ/2), cos(θ/2) sin(ψ/2), sin(θ/2) cos(φ + ψ/2), sin(θ/2) sin(φ + ψ/2)) are used on
/// the northern and equatorial HEALPix faces 0–7; on the southern faces 8–11 the other chart of the
/// Hopf bundle, q = (cos(θ/2) cos(ψ/2 − φ), cos(θ/2) sin(ψ/2 − φ), sin(θ/2) cos(ψ/2), sin(θ/2) sin(ψ/2))
/// (the substitution ψ ↦ ψ + 2φ, which preserves volume and the nesting). Why: in the single chart a
/// cell touching θ = π keeps a φ-extent of π/2 at every level, and φ + ψ/2 is what moves the
/// rotation there, so those cells never shrink (measured: the largest child-to-parent angle stays
/// 0.85–0.96 rad at levels 1–3 while the covering radius halves). With the two charts every cell's
/// size halves with the level. Index layout (hierarchical): i = c·8^r + Σ digits, c = 6·f + k the
/// level-0 cell (HEALPix base face f ∈ [0, 12), circle interval k ∈ [0, 6)), then one octal digit per
/// level whose two high bits pick the nested HEALPix child and whose low bit the circle half. So the
/// cells 8i … 8i + 7 of level r + 1 partition cell i of level r (each level refines the previous one;
/// an index prefix is the coarser cell), and all cells have the same volume. Covering radius
/// (tests/test_sampling.cpp, probe estimates): ≈ 0.98 rad at level 0, halving with every level.
/// @param level r, 0 ≤ r ≤ kHopfGridMaxLevel.
/// @param i the index, 0 ≤ i < hopf_grid_size(r).
/// @return a unit quaternion, w ≥ 0. Bad input (level or index out of range): all-NaN.
template <class T>
[[nodiscard]] Quaternion<T> hopf_grid(int level, std::uint64_t i) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (i >= hopf_grid_size(level)) return detail::nan_quaternion<T>();
  const int r = level;
  const std::uint64_t base = i >> (3 * r);
  const std::int64_t face = static_cast<std::int64_t>(base / 6);
  std::uint64_t pix = 0, psi = base % 6;  // in-face nested pixel index, circle interval index
  for (int l = r - 1; l >= 0; --l) {
    const std::uint64_t digit = (i >> (3 * l)) & 7u;
    pix = (pix << 2) | (digit >> 1);
    psi = (psi << 1) | (digit & 1u);
  }
  // Nested in-face index → (ix, iy): x in the even bits, y in the odd bits.
  std::int64_t ix = 0, iy = 0;
  for (int b = 0; b < r; ++b) {
    ix |= static_cast<std::int64_t>((pix >> (2 * b)) & 1u) << b;
    iy |= static_cast<std::int64_t>((pix >> (2 * b + 1)) & 1u) << b;
  }
  constexpr std::int64_t kRing[12] = {2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4};
  constexpr std::int64_t kPhase[12] = {1, 3, 5, 7, 0, 2, 4, 6, 1, 3, 5, 7};
  const std::int64_t nside = std::int64_t{1} << r;
  const std::int64_t jr = kRing[face] * nside - ix - iy - 1;  // ring number, 1 … 4 N_side − 1
  std::int64_t nr;
  std::int64_t kshift = 0;
  T one_minus_z, one_plus_z;  // 1 ∓ cos θ, each from exact integers (no cancellation at the poles)
  const T three_n2 = T(3) * static_cast<T>(nside) * static_cast<T>(nside);
  if (jr < nside) {  // north polar cap: z = 1 − nr²/(3 N²)
    nr = jr;
    one_minus_z = static_cast<T>(nr) * static_cast<T>(nr) / three_n2;
    one_plus_z = T(2) - one_minus_z;
  } else if (jr > 3 * nside) {  // south polar cap
    nr = 4 * nside - jr;
    one_plus_z = static_cast<T>(nr) * static_cast<T>(nr) / three_n2;
    one_minus_z = T(2) - one_plus_z;
  } else {  // equatorial belt: z = 2(2N − jr)/(3N)
    nr = nside;
    kshift = (jr - nside) & 1;
    const T z = T(2) * static_cast<T>(2 * nside - jr) / (T(3) * static_cast<T>(nside));
    one_minus_z = T(1) - z;
    one_plus_z = T(1) + z;
  }
  std::int64_t jp = (kPhase[face] * nr + ix - iy + 1 + kshift) / 2;  // the numerator is even
  if (jp > 4 * nside) jp -= 4 * nside;
  if (jp < 1) jp += 4 * nside;
  const T half_pi = detail::pi<T>() / T(2);
  const T phi = (static_cast<T>(jp) - static_cast<T>(kshift + 1) / T(2)) * (half_pi / static_cast<T>(nr));
  const T half_psi = (static_cast<T>(psi) + T(0.5)) * detail::pi<T>() / static_cast<T>(6 * (std::int64_t{1} << r));
  const T c = sqrt(one_plus_z / T(2)), s = sqrt(one_minus_z / T(2));  // cos θ/2, sin θ/2
  if (face < 8) {  // the chart regular at the north pole: phases (ψ/2, φ + ψ/2)
    const T a = phi + half_psi;
    return canonical(Quaternion<T>(c * cos(half_psi), c * sin(half_psi), s * cos(a), s * sin(a)));
  }
  // Southern faces: the chart regular at the south pole, phases (ψ/2 − φ, ψ/2) (ψ ↦ ψ + 2φ).
  const T a = half_psi - phi;
  return canonical(Quaternion<T>(c * cos(a), c * sin(a), s * cos(half_psi), s * sin(half_psi)));
}

/// Writes the hopf_grid_size(level) rotations of a grid level, in index order, to out.
/// No allocation. Bad input: a level out of range writes nothing.
/// @param level r, 0 ≤ r ≤ kHopfGridMaxLevel.
/// @param out an output iterator accepting Quaternion<T>.
/// @return out advanced past the last rotation written.
template <class T, class OutputIt>
OutputIt fill_hopf_grid(int level, OutputIt out) noexcept {
  const std::uint64_t n = hopf_grid_size(level);
  for (std::uint64_t i = 0; i < n; ++i, ++out) *out = hopf_grid<T>(level, i);
  return out;
}

/// A grid level as a new vector (allocates 72·8^r quaternions: level 5 is 2.4·10⁶).
/// @param level r; out of range gives an empty vector.
/// @return the vector q with q[i] = hopf_grid<T>(level, i).
template <class T>
[[nodiscard]] std::vector<Quaternion<T>> hopf_grid_set(int level) {
  std::vector<Quaternion<T>> out;
  out.reserve(static_cast<std::size_t>(hopf_grid_size(level)));
  fill_hopf_grid<T>(level, std::back_inserter(out));
  return out;
}

// =========================================================================================
// Finite rotation groups
// =========================================================================================

/// The rotation group of the regular tetrahedron (12 rotations; the binary tetrahedral group's 24
/// unit quaternions up to sign): 1, i, j, k and the eight (1 ± i ± j ± k)/2, canonical sign,
/// identity first. Exact: every component is 0, ±½ or 1. constexpr.
/// @return the 12 rotations.
template <class T>
[[nodiscard]] constexpr std::array<Quaternion<T>, 12> tetrahedral_group() noexcept {
  std::array<Quaternion<T>, 12> g{};
  g[0] = Quaternion<T>(T(1), T(0), T(0), T(0));
  g[1] = Quaternion<T>(T(0), T(1), T(0), T(0));
  g[2] = Quaternion<T>(T(0), T(0), T(1), T(0));
  g[3] = Quaternion<T>(T(0), T(0), T(0), T(1));
  std::size_t n = 4;
  const T h = T(0.5);
  for (int s = 0; s < 8; ++s)
    g[n++] = Quaternion<T>(h, (s & 1) ? -h : h, (s & 2) ? -h : h, (s & 4) ? -h : h);
  return g;
}

/// The rotation group of the cube and the octahedron (24 rotations): the tetrahedral group and the
/// twelve (±1 ± 1)/√2 quaternions with two non-zero components (quarter turns about the axes, half
/// turns about the face diagonals), canonical sign, identity first. Exact to rounding (1/√2 is the
/// correctly rounded T literal). constexpr.
/// @return the 24 rotations.
template <class T>
[[nodiscard]] constexpr std::array<Quaternion<T>, 24> octahedral_group() noexcept {
  std::array<Quaternion<T>, 24> g{};
  const auto t = tetrahedral_group<T>();
  std::size_t n = 0;
  for (const auto& q : t) g[n++] = q;
  const T r = detail::literal<T>(0.70710678118654752440f, 0.70710678118654752440, 0.70710678118654752440084436210484903928L);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      for (int s = 0; s < 2; ++s) {
        T c[4] = {T(0), T(0), T(0), T(0)};
        c[a] = r;  // the first non-zero is positive: canonical
        c[b] = s ? -r : r;
        g[n++] = Quaternion<T>(c[0], c[1], c[2], c[3]);
      }
  return g;
}

/// The rotation group of the icosahedron and the dodecahedron (60 rotations): the tetrahedral
/// group and the 48 rotations given, up to sign, by the even permutations of (0, ±1, ±ϕ, ±1/ϕ)/2
/// (ϕ = (1 + √5)/2; the 120 unit quaternions up to sign are the vertices of the 600-cell),
/// canonical sign, identity first. Exact to rounding (ϕ/2 and 1/(2ϕ) are correctly rounded T literals). constexpr.
/// @return the 60 rotations.
template <class T>
[[nodiscard]] constexpr std::array<Quaternion<T>, 60> icosahedral_group() noexcept {
  std::array<Quaternion<T>, 60> g{};
  const auto t = tetrahedral_group<T>();
  std::size_t n = 0;
  for (const auto& q : t) g[n++] = q;
  const T half = T(0.5);
  const T big = detail::literal<T>(0.80901699437494742410f, 0.80901699437494742410, 0.80901699437494742410229341718281905886L);
  const T small = detail::literal<T>(0.30901699437494742410f, 0.30901699437494742410, 0.30901699437494742410229341718281905886L);
  // The 12 even permutations of positions (0 1 2 3).
  constexpr int kEven[12][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 3, 2, 0},
                                {2, 0, 1, 3}, {2, 1, 3, 0}, {2, 3, 0, 1}, {3, 0, 2, 1}, {3, 1, 0, 2}, {3, 2, 1, 0}};
  for (const auto& p : kEven)
    for (int s = 0; s < 8; ++s) {
      T c[4] = {T(0), T(0), T(0), T(0)};
      c[p[0]] = T(0);
      c[p[1]] = (s & 1) ? -half : half;
      c[p[2]] = (s & 2) ? -big : big;
      c[p[3]] = (s & 4) ? -small : small;
      if (detail::is_canonical(c[0], c[1], c[2], c[3])) g[n++] = Quaternion<T>(c[0], c[1], c[2], c[3]);
    }
  return g;
}

/// The finite rotation groups with exact quality measures.
enum class RotationGroup {
  tetrahedral,  ///< 12 rotations, tetrahedral_group()
  octahedral,   ///< 24 rotations, octahedral_group()
  icosahedral   ///< 60 rotations, icosahedral_group()
};

/// Exact covering radius of a finite rotation group: the largest rotation angle from any rotation to
/// the nearest group element, the angle from a group element to the vertices of its Voronoi cell
/// (on S³: the circumcentres of the Delaunay cells of the unit quaternions ±g).
/// Tetrahedral: π/2 (the 24-cell; the holes are the 24 points (±1, ±1, 0, 0)/√2).
/// Octahedral: arccos((2√2 − 1)/4) ≈ 1.0960568 rad (62.80°), cos(ρ/2) = (2 + √2)/4.
/// Icosahedral: arccos((3√5 − 1)/8) ≈ 0.7762790 rad (44.48°): the 600-cell's tetrahedral cells
/// with edge 1/ϕ have circumradius √6/(4ϕ), so cos(ρ/2) = √(1 − 3/(8ϕ²)) = √(7 + 3√5)/4.
/// Derived here; pinned by tests/test_sampling.cpp against an enumeration of Voronoi vertices.
/// @param group the group.
/// @return the covering radius in radians, correctly rounded T literal.
template <class T>
[[nodiscard]] constexpr T group_covering_radius(RotationGroup group) noexcept {
  switch (group) {
    case RotationGroup::tetrahedral:
      return detail::literal<T>(1.57079632679489661923f, 1.57079632679489661923, 1.57079632679489661923132169163975144210L);
    case RotationGroup::octahedral:
      return detail::literal<T>(1.09605681524062548906f, 1.09605681524062548906, 1.09605681524062548906172656564125735696L);
    case RotationGroup::icosahedral:
    default:
      return detail::literal<T>(0.77627903074037752656f, 0.77627903074037752656, 0.77627903074037752656276466754029478629L);
  }
}

/// Exact minimum separation of a finite rotation group: the smallest rotation angle between two
/// distinct elements, 2π/m for the largest rotation order m: tetrahedral 2π/3 (third turns),
/// octahedral π/2 (quarter turns), icosahedral 2π/5 (fifth turns).
/// @param group the group.
/// @return the angle in radians, correctly rounded T literal.
template <class T>
[[nodiscard]] constexpr T group_min_separation(RotationGroup group) noexcept {
  switch (group) {
    case RotationGroup::tetrahedral:
      return detail::literal<T>(2.09439510239319549231f, 2.09439510239319549231, 2.09439510239319549230842892218633525613L);
    case RotationGroup::octahedral:
      return detail::literal<T>(1.57079632679489661923f, 1.57079632679489661923, 1.57079632679489661923132169163975144210L);
    case RotationGroup::icosahedral:
    default:
      return detail::literal<T>(1.25663706143591729539f, 1.25663706143591729539, 1.25663706143591729538505735331180115368L);
  }
}

// =========================================================================================
// Quality measures
// =========================================================================================

/// The smallest covering radius any set of n rotations can have (volume bound): n balls of radius ρ
/// must cover SO(3), and a ball has Haar measure (ρ − sin ρ)/π, so n(ρ − sin ρ) ≥ π. Also, twice it
/// bounds any set's min_separation from above (balls of radius s/2 are disjoint). Solved by Newton
/// (the series of ρ − sin ρ below 2 rad, so no cancellation).
/// @param n the number of rotations.
/// @return ρ with n(ρ − sin ρ) = π, in (0, π]; π for n ≤ 1.
template <class T>
[[nodiscard]] T covering_radius_lower_bound(std::uint64_t n) noexcept {
  using std::cbrt;
  using std::sin;
  const T pi = detail::pi<T>();
  if (n <= 1) return pi;
  const T target = pi / static_cast<T>(n);
  T rho = std::min(pi, cbrt(T(6) * target));  // ρ³/6 ≈ target
  for (int it = 0; it < 60; ++it) {
    const T r2 = rho * rho;
    T f = rho - sin(rho);
    if (rho < T(2)) {  // ρ − sin ρ = Σ (−1)ᵏ ρ^(2k+3)/(2k+3)!: no cancellation (16 terms: < 1e-22 at ρ = 2)
      f = T(0);
      T term = rho * r2 / T(6);
      for (int k = 0; k < 16; ++k) {
        f += term;
        term *= -r2 / (T(2 * k + 4) * T(2 * k + 5));
      }
    }
    const T sh = sin(rho / T(2));
    const T d = T(2) * sh * sh;  // 1 − cos ρ without cancellation
    const T next = std::min(pi, std::max(rho / T(2), rho - (f - target) / d));
    if (next == rho) break;
    rho = next;
  }
  return rho;
}

namespace detail {

/// Normalised canonical 4-vectors of a range of quaternions; `ok` false if any is zero or not finite.
template <class T>
struct PointCloud {
  std::vector<std::array<T, 4>> p;
  bool ok = true;
};

template <class T, class InputIt>
PointCloud<T> normalized_points(InputIt first, InputIt last) {
  using std::isfinite;
  PointCloud<T> c;
  for (; first != last; ++first) {
    Quaternion<T> in(*first);
    if (!in_normal_range(in.squared_norm())) {  // rare: |q|² over/underflows; scale by a power of two first
      const T m = max_magnitude(in.w(), in.x(), in.y(), in.z());
      if (m > T(0) && m <= largest_finite<T>()) {
        const Rescale<T> r = rescale_by(m);
        in = Quaternion<T>(r(in.w()), r(in.x()), r(in.y()), r(in.z()));
      }
    }
    const Quaternion<T> q = canonical(in.normalized());
    if (!isfinite(q.w()) || !isfinite(q.x()) || !isfinite(q.y()) || !isfinite(q.z())) c.ok = false;
    c.p.push_back({q.w(), q.x(), q.y(), q.z()});
  }
  return c;
}

template <class T>
T chord2(const std::array<T, 4>& a, const std::array<T, 4>& b) noexcept {
  const T d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2], d3 = a[3] - b[3];
  return d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
}

/// Squared chord to the nearer of b and −b: the S³ distance of the rotations, as a chord.
template <class T>
T rotation_chord2(const std::array<T, 4>& a, const std::array<T, 4>& b) noexcept {
  const T s0 = a[0] + b[0], s1 = a[1] + b[1], s2 = a[2] + b[2], s3 = a[3] + b[3];
  return std::min(chord2(a, b), s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
}

/// Rotation angle from a chord c on S³ between unit quaternions: 4 asin(c/2).
template <class T>
T angle_from_chord(T c) noexcept {
  using std::asin;
  return T(4) * asin(std::min(T(1), c / T(2)));
}

/// A uniform grid of cells of side h over the points (canonical, w ≥ 0) and the mirrored −q of those
/// with w ≤ `mirror`, so that every rotation pair with S³ chord ≤ min(k·h, mirror) lies in cells at
/// Chebyshev distance ≤ k (two canonical points at chord ≤ c through −q both have w ≤ c).
/// Points sorted by cell; an open-addressing hash maps a cell key to its run of points.
template <class T>
class CellGrid {
 public:
  /// A run of points [begin, end) sharing one cell.
  struct Cell {
    std::uint64_t key;
    std::size_t begin, end;
  };

  CellGrid(const std::vector<std::array<T, 4>>& pts, T h, T mirror) : h_(h) {
    std::vector<std::pair<std::uint64_t, std::size_t>> order;  // (key, entry), entry ≥ n: mirrored
    const std::size_t n = pts.size();
    order.reserve(n + n / 2);
    for (std::size_t i = 0; i < n; ++i) {
      order.emplace_back(key_of(pts[i]), i);
      if (pts[i][0] <= mirror) order.emplace_back(key_of(negated(pts[i])), n + i);
    }
    std::sort(order.begin(), order.end());
    points_.reserve(order.size());
    index_.reserve(order.size());
    for (const auto& o : order) {
      const std::size_t i = o.second < n ? o.second : o.second - n;
      points_.push_back(o.second < n ? pts[i] : negated(pts[i]));
      index_.push_back(i);
    }
    for (std::size_t b = 0; b < order.size();) {
      std::size_t e = b;
      while (e < order.size() && order[e].first == order[b].first) ++e;
      cells_.push_back(Cell{order[b].first, b, e});
      b = e;
    }
    std::size_t cap = 16;
    while (cap < 2 * cells_.size()) cap *= 2;
    table_.assign(cap, kNone);
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      std::size_t s = hash(cells_[c].key) & (cap - 1);
      while (table_[s] != kNone) s = (s + 1) & (cap - 1);
      table_[s] = c;
    }
  }

  const std::vector<Cell>& cells() const noexcept { return cells_; }
  const std::array<T, 4>& point(std::size_t j) const noexcept { return points_[j]; }
  std::size_t index(std::size_t j) const noexcept { return index_[j]; }

  /// Calls f(cell id) for every non-empty cell within Chebyshev distance k of the cell with this key.
  template <class F>
  void for_each_cell_near(std::uint64_t key, int k, F&& f) const {
    const std::int64_t c[4] = {static_cast<std::int64_t>(key >> 48), static_cast<std::int64_t>((key >> 32) & 0xffffu),
                               static_cast<std::int64_t>((key >> 16) & 0xffffu), static_cast<std::int64_t>(key & 0xffffu)};
    for (std::int64_t a = c[0] - k; a <= c[0] + k; ++a)
      for (std::int64_t b = c[1] - k; b <= c[1] + k; ++b)
        for (std::int64_t d = c[2] - k; d <= c[2] + k; ++d)
          for (std::int64_t e = c[3] - k; e <= c[3] + k; ++e) {
            const std::int64_t cc[4] = {a, b, d, e};
            bool inside = true;
            for (const auto v : cc) inside = inside && v >= 0 && v < kCoordMax;
            if (!inside) continue;
            const std::uint64_t nk = pack(cc);
            std::size_t s = hash(nk) & (table_.size() - 1);
            while (table_[s] != kNone && cells_[table_[s]].key != nk) s = (s + 1) & (table_.size() - 1);
            if (table_[s] != kNone) f(table_[s]);
          }
  }

  std::uint64_t key_of(const std::array<T, 4>& p) const noexcept {
    using std::floor;
    std::int64_t c[4];
    for (std::size_t k = 0; k < 4; ++k) {
      const T v = floor((p[k] + T(1)) / h_);
      c[k] = std::min<std::int64_t>(kCoordMax - 1, std::max<std::int64_t>(0, static_cast<std::int64_t>(v)));
    }
    return pack(c);
  }

 private:
  static constexpr std::size_t kNone = ~std::size_t{0};
  static constexpr std::int64_t kCoordMax = 65535;

  static std::array<T, 4> negated(const std::array<T, 4>& p) noexcept { return {-p[0], -p[1], -p[2], -p[3]}; }
  static std::uint64_t pack(const std::int64_t* c) noexcept {
    return (static_cast<std::uint64_t>(c[0]) << 48) | (static_cast<std::uint64_t>(c[1]) << 32) |
           (static_cast<std::uint64_t>(c[2]) << 16) | static_cast<std::uint64_t>(c[3]);
  }
  static std::size_t hash(std::uint64_t k) noexcept {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdu;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }

  T h_;
  std::vector<std::array<T, 4>> points_;
  std::vector<std::size_t> index_;
  std::vector<Cell> cells_;
  std::vector<std::size_t> table_;
};

/// Mean S³ spacing of n rotations ((π²/n)^(1/3): the cube root of S³'s volume per point, counting ±q).
template <class T>
T mean_spacing(std::size_t n) noexcept {
  using std::cbrt;
  const T pi = detail::pi<T>();
  return cbrt(pi * pi / static_cast<T>(n));
}

/// Sets up to this size use the exact O(N²) pair loop; larger ones the cell grid (also exact).
inline constexpr std::size_t kBruteForceSeparation = 2048;

}  // namespace detail

/// The minimum separation of a set of rotations: the smallest rotation angle between two of them,
/// min over i < j of angular_distance(qᵢ, qⱼ), so q and −q are the same point (separation 0), in [0, π].
/// Exact (up to rounding of the final angle): N ≤ 2048 compares all N(N−1)/2 pairs (chords; one
/// angular_distance for the closest pair); larger sets hash the points into a grid of cells of twice
/// the mean spacing (π²/N)^(1/3) on S³ ⊂ ℝ⁴ and compare neighbouring cells only, doubling the cell
/// size until the closest pair found is provably the closest: O(N) expected for spread-out sets plus
/// an O(N log N) sort (measured, one core: 10⁴ rotations 0.01 s, 10⁶ rotations 1.3–1.4 s CPU). Inputs are normalised, so any non-zero scale is fine. Allocates O(N).
/// @param first, last an input range of quaternions (Quaternion<T> or maps).
/// @return the angle in radians; +∞ for fewer than two rotations. Bad input: NaN if any quaternion is
/// zero or not finite.
template <class InputIt>
[[nodiscard]] auto min_separation(InputIt first, InputIt last) {
  using Q = typename std::iterator_traits<InputIt>::value_type;
  using T = typename Q::Scalar;
  using std::sqrt;
  const auto cloud = detail::normalized_points<T>(first, last);
  const auto& p = cloud.p;
  if (!cloud.ok) return std::numeric_limits<T>::quiet_NaN();
  if (p.size() < 2) return std::numeric_limits<T>::infinity();
  T best = std::numeric_limits<T>::infinity();
  std::size_t bi = 0, bj = 1;
  auto brute = [&] {
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const T c = detail::rotation_chord2(p[i], p[j]);
        if (c < best) {
          best = c;
          bi = i;
          bj = j;
        }
      }
  };
  if (p.size() <= detail::kBruteForceSeparation) {
    brute();
  } else {
    // Cells of twice the mean spacing: ~10 points each, every pair of neighbouring cells compared once.
    for (T h = T(2) * detail::mean_spacing<T>(p.size());; h *= T(2)) {
      if (h > T(0.5)) {
        brute();
        break;
      }
      const detail::CellGrid<T> grid(p, h, h);
      const auto& cells = grid.cells();
      for (std::size_t ca = 0; ca < cells.size(); ++ca)
        grid.for_each_cell_near(cells[ca].key, 1, [&](std::size_t cb) {
          if (cb < ca) return;  // each unordered pair of cells once
          for (std::size_t x = cells[ca].begin; x < cells[ca].end; ++x) {
            const std::size_t y0 = (cb == ca) ? x + 1 : cells[cb].begin;
            for (std::size_t y = y0; y < cells[cb].end; ++y) {
              if (grid.index(x) == grid.index(y)) continue;  // a point and its own mirror
              const T c = detail::chord2(grid.point(x), grid.point(y));
              if (c < best) {
                best = c;
                bi = grid.index(x);
                bj = grid.index(y);
              }
            }
          }
        });
      if (best <= h * h * T(0.98)) break;  // every pair closer than h was compared: exact
      best = std::numeric_limits<T>::infinity();
    }
  }
  if (best == T(0)) return T(0);  // the same rotation twice (q and −q normalise to one point)
  const Quaternion<T> a(p[bi][0], p[bi][1], p[bi][2], p[bi][3]), b(p[bj][0], p[bj][1], p[bj][2], p[bj][3]);
  return angular_distance(a, b);
}

/// min_separation over a whole range (a std::vector<Quaternion<T>>, std::array, span…).
/// @param set the rotations.
/// @return min_separation(begin(set), end(set)).
template <class Range>
[[nodiscard]] auto min_separation(const Range& set) {
  using std::begin;
  using std::end;
  return min_separation(begin(set), end(set));
}

/// An estimate of the covering radius of a set of rotations: the largest rotation angle from any
/// rotation to its nearest member, max over rotations x of min over i of angular_distance(x, qᵢ).
/// Estimated as the maximum over `probes` Haar-uniform probes drawn with
/// uniform_random_rotation<T>(g), each probe's nearest member found exactly (cell grid of twice the
/// mean spacing, widened when needed; brute force for small sets). This is a lower bound on the
/// true covering radius that converges from below as the probes grow: near a deepest hole the
/// distance falls off linearly, so the deficit shrinks like probes^(−1/3) (measured for the
/// icosahedral group: 0.9 % low with 3·10⁴ probes, 0.25 % with 10⁵; the cube group 0.4 % with 10⁵).
/// For the finite groups use the exact group_covering_radius. Cost: O(N) to build the cells, then
/// O(1) per probe (10⁶ rotations with 10⁵ probes: 1.5–1.9 s CPU). Allocates O(N).
/// @param first, last an input range of quaternions.
/// @param probes the number of random probes (≥ 1).
/// @param g the generator for the probes (the same seed gives the same estimate).
/// @return the estimate in radians, in [0, π]; π for an empty set. Bad input: NaN if any quaternion
/// is zero or not finite; 0 for probes = 0.
template <class InputIt, class G>
[[nodiscard]] auto covering_radius(InputIt first, InputIt last, std::size_t probes, G& g) {
  using Q = typename std::iterator_traits<InputIt>::value_type;
  using T = typename Q::Scalar;
  using std::sqrt;
  const auto cloud = detail::normalized_points<T>(first, last);
  const auto& p = cloud.p;
  if (!cloud.ok) return std::numeric_limits<T>::quiet_NaN();
  if (p.empty()) return detail::pi<T>();
  auto nearest_brute = [&](const std::array<T, 4>& x) {
    T best = std::numeric_limits<T>::infinity();
    for (const auto& q : p) best = std::min(best, detail::rotation_chord2(x, q));
    return best;
  };
  T worst = T(0);
  if (p.size() <= 256) {
    for (std::size_t k = 0; k < probes; ++k) {
      const auto u = uniform_random_rotation<T>(g);
      worst = std::max(worst, nearest_brute({u.w(), u.x(), u.y(), u.z()}));
    }
  } else {
    constexpr int kMaxRing = 3;  // beyond 3 cells (81 → 2401 cells per probe) a full scan
    const T h = T(2) * detail::mean_spacing<T>(p.size());
    const detail::CellGrid<T> grid(p, h, T(kMaxRing) * h);
    for (std::size_t k = 0; k < probes; ++k) {
      const auto u = uniform_random_rotation<T>(g);
      const std::array<T, 4> x{u.w(), u.x(), u.y(), u.z()};
      const std::uint64_t key = grid.key_of(x);
      T best = std::numeric_limits<T>::infinity();
      for (int ring = 1;; ++ring) {
        if (ring > kMaxRing || T(ring) * h > T(0.5)) {
          best = nearest_brute(x);
          break;
        }
        grid.for_each_cell_near(key, ring, [&](std::size_t c) {
          const auto& cell = grid.cells()[c];
          for (std::size_t j = cell.begin; j < cell.end; ++j) best = std::min(best, detail::chord2(x, grid.point(j)));
        });
        const T reach = T(ring) * h;
        if (best <= reach * reach * T(0.98)) break;  // every member within the reach was seen
      }
      worst = std::max(worst, best);
    }
  }
  return detail::angle_from_chord(sqrt(worst));
}

/// covering_radius over a whole range.
/// @param set the rotations.
/// @param probes the number of random probes.
/// @param g the generator for the probes.
/// @return covering_radius(begin(set), end(set), probes, g).
template <class Range, class G>
[[nodiscard]] auto covering_radius(const Range& set, std::size_t probes, G& g) {
  using std::begin;
  using std::end;
  return covering_radius(begin(set), end(set), probes, g);
}

}  // namespace hamilton
