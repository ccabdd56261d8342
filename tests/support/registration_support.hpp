#pragma once
// Shared helpers for the tests of the 4×4 quaternion eigenproblem's three users
// (registration.hpp, attitude_from_vectors.hpp, averaging.hpp): random point sets and
// directions, exact transforms in long double, and the long-double references.
//
// The reference eigen-solver is a cyclic Jacobi written here in long double (Rutishauser's
// formulation, run to convergence, all four pairs sorted ascending): an implementation
// independent of the library's (which runs in T, Newton on the characteristic polynomial with a
// Jacobi fallback), and cheap to compile. Eigen's SelfAdjointEigenSolver<Matrix<long double, 4, 4>>
// and HouseholderQR were the references before; their Householder back-transformation
// instantiates the blocked long-double GEMM kernels, 3–5 CPU-s of every test TU that used them.
// Each reference also returns its own residual max_k ‖K v_k − λ_k v_k‖ / ‖K‖_F, so a test can
// check the referee (a few ε of long double, 1e-19) instead of trusting it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/detail/symmetric_eigen4.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rotation.hpp"
#include "eigen_reference.hpp"
#include "test_support.hpp"

namespace hamilton::test {

using Real = long double;
template <class T>
using Points = Eigen::Matrix<T, 3, Eigen::Dynamic>;
using Matrix4L = Eigen::Matrix<Real, 4, 4>;
using Vector4L = Eigen::Matrix<Real, 4, 1>;
using Matrix3L = Eigen::Matrix<Real, 3, 3>;
using Vector3L = Eigen::Matrix<Real, 3, 1>;

/// The scalars of the comparisons with Eigen's float and double code (umeyama) and of the
/// range tests, where long double adds compile time and no information.
using FloatAndDouble = ::testing::Types<float, double>;

/// Prints a measured worst case in the tests' common format ("[ max err ] what scalar: x eps").
template <class T>
void print_max(const char* what, double value_eps) {
  std::printf("[ max err ] %s %s: %.3g eps\n", what, scalar_name<T>(), value_eps);
}

/// All eigenpairs of a symmetric 4×4 in long double, ascending (as Eigen's SelfAdjointEigenSolver).
struct Eigen4Reference {
  Vector4L values;   ///< ascending
  Matrix4L vectors;  ///< column k: the unit eigenvector of values(k)
  Real residual;     ///< max_k ‖K v_k − λ_k v_k‖ / ‖K‖_F: the referee's own check

  /// The dominant eigenvector as a canonical (w ≥ 0) quaternion.
  [[nodiscard]] Quaternion<Real> dominant_quaternion() const {
    return canonical(Quaternion<Real>(vectors(0, 3), vectors(1, 3), vectors(2, 3), vectors(3, 3)));
  }
};

/// Cyclic Jacobi on the symmetric K (long double; sweeps until every off-diagonal entry is below
/// ε ‖K‖_F, the rounding level, at most 64). Not a template: instantiated once per test TU.
inline Eigen4Reference eigen4_reference(const Matrix4L& K) {
  Matrix4L a = K, v = Matrix4L::Identity();
  const Real small = K.norm() * std::numeric_limits<Real>::epsilon();
  for (int sweep = 0; sweep < 64; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        const Real apq = a(p, q);
        // Negligible (below ε_ld ‖K‖, the rotations' own rounding): the pair has converged.
        if (!(std::abs(apq) > small)) continue;
        rotated = true;
        const Real tau = (a(q, q) - a(p, p)) / (2.0L * apq);
        const Real t = (tau >= 0.0L ? 1.0L : -1.0L) / (std::abs(tau) + std::sqrt(1.0L + tau * tau));
        const Real c = 1.0L / std::sqrt(1.0L + t * t), s = t * c;
        for (int k = 0; k < 4; ++k) {
          const Real akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const Real apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const Real vkp = v(k, p), vkq = v(k, q);
          v(k, p) = c * vkp - s * vkq;
          v(k, q) = s * vkp + c * vkq;
        }
        a(p, q) = a(q, p) = 0.0L;  // what the rotation was chosen to do (rounding aside)
      }
    }
    if (!rotated) break;
  }
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, [&](int i, int j) { return a(i, i) < a(j, j); });
  Eigen4Reference r;
  for (int k = 0; k < 4; ++k) {
    r.values(k) = a(order[k], order[k]);
    r.vectors.col(k) = v.col(order[k]).normalized();
  }
  const Real fro = K.norm();
  r.residual = 0.0L;
  for (int k = 0; k < 4; ++k)
    r.residual = std::max(r.residual, (K * r.vectors.col(k) - r.values(k) * r.vectors.col(k)).norm() / (fro > 0.0L ? fro : 1.0L));
  return r;
}

/// (λ₁ − λ₂)/‖K − (tr K/4) I‖_F in long double.
inline Real reference_relative_gap(const Matrix4L& K) {
  const Eigen4Reference e = eigen4_reference(K);
  const Matrix4L A = K - (K.trace() / 4.0L) * Matrix4L::Identity();
  const Real fro = A.norm();
  return fro > 0.0L ? (e.values(3) - e.values(2)) / fro : 0.0L;
}

/// A uniformly distributed (Haar) 4×4 rotation: x ↦ p x q for independent uniform unit
/// quaternions p, q (SO(4) = (S³ × S³)/±1), as the matrix L(p) R(q), in long double.
template <class Rng>
Matrix4L random_orthogonal4(Rng& rng) {
  const Quaternion<Real> p = random_unit_quaternion<Real>(rng), q = random_unit_quaternion<Real>(rng);
  Matrix4L m;
  for (int k = 0; k < 4; ++k) {
    Vector4L e = Vector4L::Zero();
    e(k) = 1.0L;
    const Quaternion<Real> x(e(0), e(1), e(2), e(3));
    const Quaternion<Real> y = p * x * q;
    m.col(k) = Vector4L(y.w(), y.x(), y.y(), y.z());
  }
  return m;
}

// --- point sets (registration) ------------------------------------------------------------------

/// n points uniform in a box of half-widths (1, 1, 1) · spread around `center`, rounded to T.
template <class T, class Rng>
Points<T> random_cloud(Rng& rng, Eigen::Index n, double spread = 1.0, Eigen::Vector3d center = Eigen::Vector3d::Zero()) {
  Points<T> p(3, n);
  for (Eigen::Index i = 0; i < n; ++i) p.col(i) = (center + random_vector<double>(rng, spread)).template cast<T>();
  return p;
}

/// n points in a random plane through the origin (exactly coplanar in long double, then rounded).
template <class T, class Rng>
Points<T> coplanar_cloud(Rng& rng, Eigen::Index n) {
  const Matrix3L R = to_rotation_matrix(random_unit_quaternion<Real>(rng));
  Points<T> p(3, n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vector3L x(static_cast<Real>(u(rng)), static_cast<Real>(u(rng)), 0.0L);
    p.col(i) = (R * x).template cast<T>();
  }
  return p;
}

/// target = s R(q) source + t, computed in long double and rounded to T.
template <class T>
Points<T> transform_exact(const Points<T>& src, const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& t, T s = T(1)) {
  const Matrix3L R = to_rotation_matrix(q.template cast<Real>().normalized());
  const Points<Real> out = (static_cast<Real>(s) * R * src.template cast<Real>()).colwise() + t.template cast<Real>();
  return out.template cast<T>();
}

/// Horn's N of the T-rounded points in long double: centroids and S = Σ w (a − ā)(b − b̄)ᵀ
/// (w: nullptr for all 1).
template <class T>
Matrix4L reference_horn_matrix(const Points<T>& a, const Points<T>& b, const T* w = nullptr) {
  const Points<Real> al = a.template cast<Real>(), bl = b.template cast<Real>();
  Real W = 0.0L;
  Vector3L ca = Vector3L::Zero(), cb = Vector3L::Zero();
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const Real wi = w ? static_cast<Real>(w[i]) : 1.0L;
    W += wi;
    ca += wi * al.col(i);
    cb += wi * bl.col(i);
  }
  ca /= W;
  cb /= W;
  Matrix3L S = Matrix3L::Zero();
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    S += (w ? static_cast<Real>(w[i]) : 1.0L) * (al.col(i) - ca) * (bl.col(i) - cb).transpose();
  return detail::horn_matrix(S);
}

/// The registration optimum on the T-rounded data, in long double.
template <class T>
Quaternion<Real> reference_rotation(const Points<T>& a, const Points<T>& b, const T* w = nullptr) {
  return eigen4_reference(reference_horn_matrix(a, b, w)).dominant_quaternion();
}

/// (λ₁ − λ₂)/‖N‖_F of Horn's N in long double.
template <class T>
Real reference_registration_gap(const Points<T>& a, const Points<T>& b) {
  return reference_relative_gap(reference_horn_matrix(a, b));
}

/// Eigen::umeyama(a, b, with_scaling) as a 4×4 homogeneous matrix (tests/support/eigen_reference.cpp).
template <class T>
Eigen::Matrix<T, 4, 4> umeyama_transform(const Points<T>& a, const Points<T>& b, bool with_scaling) {
  return eigen_umeyama(a, b, with_scaling);
}

// --- vector observations (Wahba) ----------------------------------------------------------------

/// n uniformly distributed unit directions, rounded to T.
template <class T, class Rng>
Points<T> random_directions(Rng& rng, Eigen::Index n) {
  Points<T> v(3, n);
  for (Eigen::Index i = 0; i < n; ++i) v.col(i) = random_unit_vector<T>(rng);
  return v;
}

/// body = R(q_nb)ᵀ reference, in long double, rounded to T.
template <class T>
Points<T> to_body(const Quaternion<T>& q_nb, const Points<T>& ref) {
  const Matrix3L R = to_rotation_matrix(q_nb.template cast<Real>().normalized());
  return (R.transpose() * ref.template cast<Real>()).template cast<T>();
}

/// Davenport's K of the T-rounded vectors in long double: B = Σ w b̂ r̂ᵀ (w: nullptr for all 1).
template <class T>
Matrix4L reference_davenport_matrix(const Points<T>& b, const Points<T>& r, const T* w = nullptr) {
  Matrix3L B = Matrix3L::Zero();
  for (Eigen::Index i = 0; i < b.cols(); ++i)
    B += (w ? static_cast<Real>(w[i]) : 1.0L) * b.col(i).template cast<Real>().normalized() *
         r.col(i).template cast<Real>().normalized().transpose();
  return detail::horn_matrix(B);
}

// --- quaternion sets (averaging) ------------------------------------------------------------------

/// Markley's M = Σ w q̂ q̂ᵀ of the T-rounded quaternions in long double.
template <class T>
Matrix4L reference_average_matrix(const std::vector<Quaternion<T>>& qs, const std::vector<T>& w) {
  Matrix4L M = Matrix4L::Zero();
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const Vector4L c = qs[i].coeffs().template cast<Real>().normalized();
    M += static_cast<Real>(w[i]) * c * c.transpose();
  }
  return M;
}

}  // namespace hamilton::test
