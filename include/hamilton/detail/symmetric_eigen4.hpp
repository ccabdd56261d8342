#pragma once
// The dominant eigenpair of a symmetric 4×4 matrix: the one eigenproblem behind Horn's point
// registration, Davenport's q-method and Markley's quaternion average.
//
// Fast path (Theobald, Acta Cryst. A 61:478, 2005, "QCP"; Liu, Agrafiotis & Theobald, J. Comput.
// Chem. 31:1561, 2010): shift K to the traceless A = K − (tr K / 4) I, whose characteristic
// polynomial is P(λ) = λ⁴ + c₂λ² + c₁λ + c₀ with c₂ = −tr(A²)/2, c₁ = −tr(A³)/3, c₀ = det A;
// Newton from an upper bound of the largest root (all roots are real, so P, P', P'' > 0 to the
// right of it and Newton descends monotonically); the eigenvector is the largest column of
// adj(A − λI) (rank one, Π_{j>1}(λ_j − λ) v vᵀ, at an exact λ), refined by one multiplication
// with that adjugate. Exact fallback: cyclic Jacobi (Golub & Van Loan, Matrix Computations,
// §8.5) when the eigenvalue is nearly repeated, where the fast path loses accuracy.

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Core>
#include <Eigen/LU>  // determinant() of the 4×4

namespace hamilton::detail {

/// Which algorithm produced a DominantEigen4.
enum class Eigen4Method {
  characteristic_polynomial,  ///< Newton on the characteristic polynomial + adjugate column
  jacobi,                     ///< cyclic Jacobi rotations (the exact fallback)
};

/// The largest eigenvalue of a symmetric 4×4 matrix, its unit eigenvector and the gap to the
/// second largest.
template <class T>
struct DominantEigen4 {
  Eigen::Matrix<T, 4, 1> vector;  ///< unit eigenvector of `value` (sign arbitrary)
  T value;                        ///< the largest eigenvalue λ₁
  T second;                       ///< the second largest eigenvalue λ₂
  T relative_gap;                 ///< (λ₁ − λ₂) / ‖K − (tr K/4) I‖_F, in [0, 2/√3]; 0 for a multiple of I
  Eigen4Method method;            ///< the algorithm that was used
};

/// Characteristic-polynomial path taken when P'(λ₁) = Π_{j>1}(λ₁ − λ_j) ≥ this times ‖A‖_F³ (A = K − (tr K/4) I).
/// Below it (the largest eigenvalue within about this fraction of ‖A‖_F of another) the adjugate
/// column loses digits in proportion (its error is a few ε ‖A‖_F³ / P'(λ₁)), so Jacobi takes over.
template <class T>
inline T characteristic_polynomial_threshold() noexcept {
  return T(1) / T(64);
}

/// Cyclic Jacobi on the symmetric 4×4 K: all eigenvalues to a few ε ‖K‖, eigenvectors to a few
/// ε ‖K‖ / gap. Sweeps until the off-diagonal part is below ε² of the whole (at most 16).
template <class T>
[[nodiscard]] inline DominantEigen4<T> dominant_eigen4_jacobi(const Eigen::Matrix<T, 4, 4>& K) noexcept {
  using std::abs;
  using std::sqrt;
  Eigen::Matrix<T, 4, 4> a = K;
  Eigen::Matrix<T, 4, 4> v = Eigen::Matrix<T, 4, 4>::Identity();
  const T eps = std::numeric_limits<T>::epsilon();
  for (int sweep = 0; sweep < 16; ++sweep) {
    T off(0), all(0);
    for (int i = 0; i < 4; ++i) {
      all += a(i, i) * a(i, i);
      for (int j = i + 1; j < 4; ++j) off += a(i, j) * a(i, j);
    }
    if (!(off > eps * eps * (all + off))) break;  // also stops on NaN
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        const T apq = a(p, q);
        if (apq == T(0)) continue;
        // Rotation angle that zeroes a(p, q): t = tan θ, the smaller root of t² + 2τt − 1 = 0.
        const T tau = (a(q, q) - a(p, p)) / (T(2) * apq);
        const T t = (tau >= T(0) ? T(1) : T(-1)) / (abs(tau) + sqrt(T(1) + tau * tau));
        const T c = T(1) / sqrt(T(1) + t * t);
        const T s = t * c;
        for (int k = 0; k < 4; ++k) {  // columns p, q of a
          const T akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // rows p, q of a
          const T apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const T vkp = v(k, p), vkq = v(k, q);
          v(k, p) = c * vkp - s * vkq;
          v(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  int i1 = 0;
  for (int i = 1; i < 4; ++i)
    if (a(i, i) > a(i1, i1)) i1 = i;
  int i2 = i1 == 0 ? 1 : 0;
  for (int i = 0; i < 4; ++i)
    if (i != i1 && a(i, i) > a(i2, i2)) i2 = i;
  const T mu = K.trace() / T(4);
  const T fro = sqrt((K - mu * Eigen::Matrix<T, 4, 4>::Identity()).squaredNorm());
  DominantEigen4<T> r;
  r.vector = v.col(i1).normalized();
  r.value = a(i1, i1);
  r.second = a(i2, i2);
  r.relative_gap = fro > T(0) ? (r.value - r.second) / fro : T(0);
  r.method = Eigen4Method::jacobi;
  return r;
}

/// adj(B) of a 4×4 matrix B (B adj(B) = det(B) I), by the 2×2 minors of rows 0–1 and 2–3.
template <class T>
[[nodiscard]] inline Eigen::Matrix<T, 4, 4> adjugate4(const Eigen::Matrix<T, 4, 4>& m) noexcept {
  const T s0 = m(0, 0) * m(1, 1) - m(1, 0) * m(0, 1);
  const T s1 = m(0, 0) * m(1, 2) - m(1, 0) * m(0, 2);
  const T s2 = m(0, 0) * m(1, 3) - m(1, 0) * m(0, 3);
  const T s3 = m(0, 1) * m(1, 2) - m(1, 1) * m(0, 2);
  const T s4 = m(0, 1) * m(1, 3) - m(1, 1) * m(0, 3);
  const T s5 = m(0, 2) * m(1, 3) - m(1, 2) * m(0, 3);
  const T c5 = m(2, 2) * m(3, 3) - m(3, 2) * m(2, 3);
  const T c4 = m(2, 1) * m(3, 3) - m(3, 1) * m(2, 3);
  const T c3 = m(2, 1) * m(3, 2) - m(3, 1) * m(2, 2);
  const T c2 = m(2, 0) * m(3, 3) - m(3, 0) * m(2, 3);
  const T c1 = m(2, 0) * m(3, 2) - m(3, 0) * m(2, 2);
  const T c0 = m(2, 0) * m(3, 1) - m(3, 0) * m(2, 1);
  Eigen::Matrix<T, 4, 4> r;
  r(0, 0) = m(1, 1) * c5 - m(1, 2) * c4 + m(1, 3) * c3;
  r(0, 1) = -m(0, 1) * c5 + m(0, 2) * c4 - m(0, 3) * c3;
  r(0, 2) = m(3, 1) * s5 - m(3, 2) * s4 + m(3, 3) * s3;
  r(0, 3) = -m(2, 1) * s5 + m(2, 2) * s4 - m(2, 3) * s3;
  r(1, 0) = -m(1, 0) * c5 + m(1, 2) * c2 - m(1, 3) * c1;
  r(1, 1) = m(0, 0) * c5 - m(0, 2) * c2 + m(0, 3) * c1;
  r(1, 2) = -m(3, 0) * s5 + m(3, 2) * s2 - m(3, 3) * s1;
  r(1, 3) = m(2, 0) * s5 - m(2, 2) * s2 + m(2, 3) * s1;
  r(2, 0) = m(1, 0) * c4 - m(1, 1) * c2 + m(1, 3) * c0;
  r(2, 1) = -m(0, 0) * c4 + m(0, 1) * c2 - m(0, 3) * c0;
  r(2, 2) = m(3, 0) * s4 - m(3, 1) * s2 + m(3, 3) * s0;
  r(2, 3) = -m(2, 0) * s4 + m(2, 1) * s2 - m(2, 3) * s0;
  r(3, 0) = -m(1, 0) * c3 + m(1, 1) * c1 - m(1, 2) * c0;
  r(3, 1) = m(0, 0) * c3 - m(0, 1) * c1 + m(0, 2) * c0;
  r(3, 2) = -m(3, 0) * s3 + m(3, 1) * s1 - m(3, 2) * s0;
  r(3, 3) = m(2, 0) * s3 - m(2, 1) * s1 + m(2, 2) * s0;
  return r;
}

/// The dominant eigenpair of the symmetric 4×4 K (only its values are read, not assumed
/// symmetric beyond that). `upper` is an optional upper bound of λ₁ (pass +Inf if none): Newton
/// starts from min(upper, μ + √(3/4) ‖A‖_F) — the latter holds for every symmetric matrix, since
/// a traceless A has λ₁² ≤ (3/4) Σλ² — and converges in 1–2 steps when the bound is tight.
/// Characteristic polynomial + adjugate when P'(λ₁) ≥ characteristic_polynomial_threshold()
/// ‖A‖_F³; Jacobi otherwise, or when `force_jacobi`. NaN/Inf entries: NaN result (no loop runs away:
/// both paths have fixed iteration caps).
template <class T>
[[nodiscard]] inline DominantEigen4<T> dominant_eigen4(const Eigen::Matrix<T, 4, 4>& K,
                                                       const T& upper = std::numeric_limits<T>::infinity(),
                                                       bool force_jacobi = false) noexcept {
  using std::abs;
  using std::sqrt;
  if constexpr (std::is_same_v<T, float>) {
    // float is solved in double: in float the deflated cubic's λ₂ (relative_gap, which decides
    // the degenerate statuses) was off by up to 0.16 ‖A‖ for some gaps; the 4×4 costs ~60 ns more.
    const DominantEigen4<double> d = dominant_eigen4<double>(K.template cast<double>(), double(upper), force_jacobi);
    return {d.vector.template cast<float>(), float(d.value), float(d.second), float(d.relative_gap), d.method};
  }
  const T mu = K.trace() / T(4);
  Eigen::Matrix<T, 4, 4> A = K;
  A.diagonal().array() -= mu;
  const T fro = sqrt(A.squaredNorm());
  if (force_jacobi || !(fro > T(0)) || !(fro < std::numeric_limits<T>::infinity())) return dominant_eigen4_jacobi(K);
  // Work on A/‖A‖_F: the polynomial's coefficients (up to ‖A‖⁴) and the adjugate (‖A‖³, squared
  // in its norm) stay O(1), so no data scale over- or underflows them (float overflowed at
  // ‖A‖ ≈ 1e6 before).
  A /= fro;
  const Eigen::Matrix<T, 4, 4> A2 = A * A;
  const T trA2 = A2.trace();  // 1 to rounding
  const T trA3 = (A2.cwiseProduct(A)).sum();
  const T c2 = -trA2 / T(2);
  const T c1 = -trA3 / T(3);
  const T c0 = A.determinant();
  const T eps = std::numeric_limits<T>::epsilon();
  T x = sqrt(T(3) / T(4) * trA2);
  const T ub = (upper - mu) / fro;
  if (ub < x) x = ub;
  // Safeguard: λ₁ lies in [lo, hi] with hi the start (an upper bound) and lo = √(tr A²/12) (a
  // traceless A's largest eigenvalue is smallest for the spectrum (a, a, a, −3a)). Exact Newton
  // from above never leaves it; a step that does is rounding noise (p and P' both ~ε at a start
  // that is a multiple root, e.g. a caller's bound that is attained by collinear points or
  // parallel vectors: the first step once jumped to 1.3e7), so the iteration stops there.
  const T hi = x, lo = sqrt(trA2 / T(12));
  for (int it = 0; it < 64; ++it) {
    const T x2 = x * x;
    const T p = (x2 + c2) * x2 + c1 * x + c0;
    const T dp = (T(4) * x2 + T(2) * c2) * x + c1;
    if (!(dp > T(0))) break;
    const T dx = p / dp;
    const T xn = x - dx;
    if (!(xn >= lo && xn <= hi)) break;
    x = xn;
    if (!(abs(dx) > T(2) * eps)) break;
  }
  const T x2 = x * x;
  const T dp = (T(4) * x2 + T(2) * c2) * x + c1;  // Π_{j>1}(λ₁ − λ_j), in units of ‖A‖³
  if (!(dp >= characteristic_polynomial_threshold<T>() * trA2)) return dominant_eigen4_jacobi(K);
  Eigen::Matrix<T, 4, 4> B = A;
  B.diagonal().array() -= x;
  const Eigen::Matrix<T, 4, 4> adj = adjugate4(B);
  Eigen::Index best = 0;
  const T best2 = adj.colwise().squaredNorm().maxCoeff(&best);
  Eigen::Matrix<T, 4, 1> v = adj.col(best) / sqrt(best2);
  v = adj * v;  // one power step with the (nearly rank-one) adjugate
  DominantEigen4<T> r;
  r.vector = v.normalized();
  r.value = x * fro + mu;
  // λ₂: the largest root of the deflated cubic P(λ)/(λ − λ₁) = λ³ + λ₁λ² + (c₂ + λ₁²)λ + (c₁ + c₂λ₁ + λ₁³),
  // by Newton from λ₁ (an upper bound of it). Accurate to a few ε unless λ₂ ≈ λ₃ ≈ λ₄ (a
  // near-triple root: then ~ε^{1/3}); it only feeds relative_gap.
  const T d2 = x, d1 = c2 + x2, d0 = c1 + c2 * x + x2 * x;
  T y = x;
  for (int it = 0; it < 64; ++it) {
    const T p = ((y + d2) * y + d1) * y + d0;
    const T q = (T(3) * y + T(2) * d2) * y + d1;
    if (!(q > T(0))) break;
    const T dy = p / q;
    y -= dy;
    if (!(abs(dy) > T(2) * eps)) break;
  }
  r.second = y * fro + mu;
  r.relative_gap = x - y;
  r.method = Eigen4Method::characteristic_polynomial;
  return r;
}

/// One step of iterative refinement of an approximate dominant unit eigenvector v of the
/// symmetric K (Wilkinson; Dongarra, Moler & Wilkinson, SIAM J. Numer. Anal. 20:23, 1983): the
/// residual r = K v − θ v with θ = vᵀ K v in the wider type W, then the correction t ⟂ v from the
/// bordered system [K − θI, v; vᵀ, 0] [t; μ] = [−r; 0] in T (Gaussian elimination with partial
/// pivoting), v ← (v + t)/|v + t|. The eigen-solvers' eigenvector carries their own rounding,
/// ~C ε ‖K‖/gap with C up to ~10 for nearly repeated λ₁ (the adjugate's minors cancel to the
/// gap); after the step what is left is the perturbation from K's own rounding, plus ε² ‖K‖²/gap²
/// from the correction solve. Costs ~100 ns in double with an x87 long double (a software quad
/// long double, e.g. aarch64 Linux, costs more); a no-op when W is not wider than T.
/// @param K the symmetric 4×4 whose dominant eigenvector v approximates
/// @param v a unit approximation of the dominant eigenvector (overwritten with the refined one)
template <class W, class T>
inline void refine_dominant_eigenvector(const Eigen::Matrix<T, 4, 4>& K, Eigen::Matrix<T, 4, 1>& v) noexcept {
  if constexpr (std::numeric_limits<W>::digits > std::numeric_limits<T>::digits) {
    using std::abs;
    using std::sqrt;
    W kv[4];
    W theta(0);
    for (int i = 0; i < 4; ++i) {
      kv[i] = W(0);
      for (int j = 0; j < 4; ++j) kv[i] += W(K(i, j)) * W(v(j));
      theta += W(v(i)) * kv[i];
    }
    const W vv = W(v(0)) * W(v(0)) + W(v(1)) * W(v(1)) + W(v(2)) * W(v(2)) + W(v(3)) * W(v(3));
    theta /= vv;
    // Bordered 5×5 system in T, augmented with the right-hand side.
    T m[5][6];
    const T th = T(theta);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] = K(i, j);
      m[i][i] -= th;
      m[i][4] = v(i);
      m[4][i] = v(i);
      m[i][5] = -T(kv[i] - theta * W(v(i)));
    }
    m[4][4] = T(0);
    m[4][5] = T(0);
    for (int c = 0; c < 5; ++c) {
      int piv = c;
      for (int i = c + 1; i < 5; ++i)
        if (abs(m[i][c]) > abs(m[piv][c])) piv = i;
      if (!(abs(m[piv][c]) > T(0))) return;  // singular (or NaN): keep v
      if (piv != c)
        for (int j = c; j < 6; ++j) std::swap(m[c][j], m[piv][j]);
      for (int i = c + 1; i < 5; ++i) {
        const T f = m[i][c] / m[c][c];
        for (int j = c; j < 6; ++j) m[i][j] -= f * m[c][j];
      }
    }
    T t[5];
    for (int i = 4; i >= 0; --i) {
      T x = m[i][5];
      for (int j = i + 1; j < 5; ++j) x -= m[i][j] * t[j];
      t[i] = x / m[i][i];
    }
    const Eigen::Matrix<T, 4, 1> u(v(0) + t[0], v(1) + t[1], v(2) + t[2], v(3) + t[3]);
    const T n2 = u.squaredNorm();
    // Accept only a small correction (|t| ≤ 1/4): a large one means the gap is at rounding
    // level and the system is noise; the solvers' vector is as good as any then.
    if (n2 > T(0) && (u - v).squaredNorm() <= T(1) / T(16)) v = u / sqrt(n2);
  } else {
    (void)K;
    (void)v;
  }
}

/// Horn's 4×4 symmetric N for the correlation S = Σ wᵢ aᵢ bᵢᵀ (S(i, j) = Σ w a_i b_j): for a unit
/// q = (w, x, y, z), qᵀ N q = Σ wᵢ bᵢ · R(q) aᵢ = tr(R(q) S), so the rotation taking the a's
/// closest to the b's is N's dominant eigenvector (Horn, J. Opt. Soc. Am. A 4(4):629, 1987;
/// the same matrix is Davenport's K, Markley & Mortari 2000). Traceless.
template <class T>
[[nodiscard]] inline Eigen::Matrix<T, 4, 4> horn_matrix(const Eigen::Matrix<T, 3, 3>& S) noexcept {
  const T sxx = S(0, 0), sxy = S(0, 1), sxz = S(0, 2);
  const T syx = S(1, 0), syy = S(1, 1), syz = S(1, 2);
  const T szx = S(2, 0), szy = S(2, 1), szz = S(2, 2);
  Eigen::Matrix<T, 4, 4> n;
  n(0, 0) = sxx + syy + szz;
  n(1, 1) = sxx - syy - szz;
  n(2, 2) = -sxx + syy - szz;
  n(3, 3) = -sxx - syy + szz;
  n(0, 1) = n(1, 0) = syz - szy;
  n(0, 2) = n(2, 0) = szx - sxz;
  n(0, 3) = n(3, 0) = sxy - syx;
  n(1, 2) = n(2, 1) = sxy + syx;
  n(1, 3) = n(3, 1) = szx + sxz;
  n(2, 3) = n(3, 2) = syz + szy;
  return n;
}

}  // namespace hamilton::detail
