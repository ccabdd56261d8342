// Rotation matrices both ways (lecture 2.7.4 "Quaternion to Rot() Matrix", "Rot() Matrix to
// Quaternion"), the nearest rotation of a drifted matrix and the checked conversion, against
// Eigen (toRotationMatrix, the Quaternion(Matrix3) constructor, JacobiSVD) and long double.
//
// Error budget (u = ε/2): an input quaternion is a long-double unit quaternion rounded to T, so
// | |q|² − 1 | ≤ ε. to_rotation_matrix evaluates I + |q|²(U − I) (U the rotation of q/|q|, whose
// entries differ from I's by ≤ 2): ≤ 2ε per entry from the norm, ≤ 2ε from its own rounding
// (two rounded products, one or two sums). from_rotation_matrix: the chosen component
// sqrt(1 + d)/2 with d a sum of three entries (≤ 3ε error in 4q_i², divided by 8q_i ≥ 4: ≤ 1ε,
// plus ½ε for the sqrt); the others (r_ab ± r_ba)/(4 q_i): ≤ 2ε each.

// This file checks the documented results for non-unit and zero quaternions (to_rotation_matrix
// of zero is the identity), which the debug-mode unit check (detail/unit_check.hpp) would stop.
#define HAMILTON_NO_UNIT_CHECK
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "eigen_reference.hpp"

#include "rotation_test_names.hpp"

namespace hamilton {
namespace {

template <class T>
class RotationMatrix : public test::RotationSetsFixture<T> {};
TYPED_TEST_SUITE(RotationMatrix, test::ScalarTypes, test::ScalarNames);

/// |p − canonical(q)|, but up to sign when canonical(q).w is within `resolution` of 0: there the
/// sign is decided by rounding (the tie rule is discontinuous at w = 0, and an input with
/// |w| below the matrix's rounding has lost its w altogether), so both signs are correct.
template <class T>
Real canonical_diff(const Quaternion<T>& p, const Quaternion<T>& q, T resolution) {
  const Quaternion<T> c = canonical(q);
  return std::abs(c.w()) > resolution ? static_cast<Real>(test::max_abs_diff(p, c)) : test::sign_free_diff(p, c);
}

template <class T>
Real max_abs(const M3<T>& a, const M3R& b) {
  return (a.template cast<Real>() - b).cwiseAbs().maxCoeff();
}

/// The nearest rotation to A in the Frobenius norm by SVD in long double: U diag(1, 1, det UVᵀ) Vᵀ.
template <class T>
M3R svd_nearest_rotation(const M3<T>& a) {
  return test::eigen_svd_nearest_rotation(a.template cast<Real>());
}

// --- quaternion → matrix -----------------------------------------------------------------------

TYPED_TEST(RotationMatrix, ToRotationMatrixMatchesEigenAndReference) {
  using T = TypeParam;
  MaxError<T> eig(std::string("to_rotation_matrix vs Eigen toRotationMatrix, ") + test::scalar_name<T>());
  MaxError<T> ref(std::string("to_rotation_matrix vs long double R(q/|q|), ") + test::scalar_name<T>());
  MaxError<T> orth(std::string("max |R^T R - I| of to_rotation_matrix, ") + test::scalar_name<T>());
  MaxError<T> det(std::string("|det R - 1| of to_rotation_matrix, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const M3<T> r = to_rotation_matrix(q);
      // Eigen's entries, same products in the same order: bitwise equal up to FMA contraction.
      const Real ee = max_abs(r, to_eigen(q).toRotationMatrix().template cast<Real>());
      eig.add(ee);
      ASSERT_LE(ee, tol<T>(2)) << q;
      // 2ε from the norm of the rounded input, 2ε rounding (file comment); + the long-double
      // reference's own ≤ 3ε (homogeneous form over |q|²) for T = long double.
      const Real er = max_abs(r, test::reference_matrix(q));
      ref.add(er);
      ASSERT_LE(er, tol<T>(4) + test::reference_slack<T>(3)) << q;
      // RᵀR − I = (s⁴ − s²)(2I − U − Uᵀ) (s² = |q|², entries of 2I − U − Uᵀ ≤ 4): ≤ 4ε, plus the
      // entries' 2ε rounding entering RᵀR twice through three products each (|r| ≤ 1): ≤ 4 + 6 ε.
      const M3R rr = r.template cast<Real>();
      const Real eo = (rr.transpose() * rr - M3R::Identity()).cwiseAbs().maxCoeff();
      orth.add(eo);
      ASSERT_LE(eo, tol<T>(10) + test::reference_slack<T>(3)) << q;  // + RᵀR's rounding in long double
      // det R − 1 = 3-term sums of the same errors: within the orthonormality bound.
      const Real ed = std::abs(rr.determinant() - 1);
      det.add(ed);
      ASSERT_LE(ed, tol<T>(10) + test::reference_slack<T>(3)) << q;
    }
  }
}

TYPED_TEST(RotationMatrix, ToRotationMatrixOfSpecialQuaternions) {
  using T = TypeParam;
  EXPECT_EQ(to_rotation_matrix(Quaternion<T>()), M3<T>::Identity());
  EXPECT_EQ(to_rotation_matrix(-Quaternion<T>()), M3<T>::Identity());
  EXPECT_EQ(to_rotation_matrix(Quaternion<T>::zero()), M3<T>::Identity());  // documented: I + 0(U − I)
  M3<T> half_x;
  half_x << T(1), T(0), T(0), T(0), T(-1), T(0), T(0), T(0), T(-1);
  EXPECT_EQ(to_rotation_matrix(Quaternion<T>::i()), half_x);  // i: the half turn about x
  // Non-unit q = s·u gives I + s²(R(u) − I), not a rotation (documented).
  const Quaternion<T> u = Quaternion<T>(T(1), T(2), T(3), T(4)).normalized();
  const M3<T> expected = M3<T>::Identity() + T(4) * (to_rotation_matrix(u) - M3<T>::Identity());
  EXPECT_LE((to_rotation_matrix(u * T(2)) - expected).cwiseAbs().maxCoeff(),
            tol<T>(24));  // 4× the 4ε + 2ε of each side
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(to_rotation_matrix(Quaternion<T>(nan, T(0), T(0), T(0))).array().isNaN().any());
  EXPECT_TRUE(to_rotation_matrix(Quaternion<T>(T(1), nan, T(0), T(0))).array().isNaN().any());
}

// --- matrix → quaternion ---------------------------------------------------------------------

TYPED_TEST(RotationMatrix, FromRotationMatrixMatchesEigenAndReference) {
  using T = TypeParam;
  MaxError<T> eig(std::string("from_rotation_matrix vs Eigen Quaternion(R), up to sign, ") + test::scalar_name<T>());
  MaxError<T> ref(std::string("from_rotation_matrix vs long double Eigen Quaternion(R), ") + test::scalar_name<T>());
  MaxError<T> unit(std::string("| |from_rotation_matrix(R)| - 1 |, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const M3<T> r = to_rotation_matrix(q);
      const Quaternion<T> h = from_rotation_matrix(r);
      // Eigen uses the trace while it is positive (w > ½), we switch to the largest of the four
      // diagonal relations: both ≤ 3ε from the exact value (file comment), so ≤ 6ε apart.
      const Real ee = test::sign_free_diff(h, from_eigen(Eigen::Quaternion<T>(r)));
      eig.add(ee);
      ASSERT_LE(ee, tol<T>(6)) << q;
      // Against Eigen's algorithm in long double on the same matrix: ≤ 3ε (+ its ≤ 3ε for long double).
      const Quaternion<Real> lr = from_eigen(Eigen::Quaternion<Real>(r.template cast<Real>()));
      const Real er = test::sign_free_diff(h, lr);
      ref.add(er);
      ASSERT_LE(er, tol<T>(3) + test::reference_slack<T>(3)) << q;
      // |q'|: R's entries are within 4ε of a rotation, moving 4q_i² by ≤ 12ε: | |q'|² − 1 | ≤ 3ε,
      // plus the 3ε rounding: | |q'| − 1 | ≤ 5ε.
      const Real eu = std::abs(h.template cast<Real>().norm() - 1);
      unit.add(eu);
      ASSERT_LE(eu, tol<T>(5)) << q;
    }
  }
}

TYPED_TEST(RotationMatrix, RoundTripQuaternionMatrixQuaternion) {
  using T = TypeParam;
  MaxError<T> err(std::string("from_rotation_matrix(to_rotation_matrix(q)) vs canonical(q), ") +
                  test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> back = from_rotation_matrix(to_rotation_matrix(q));
      // R is within 4ε of R(q/|q|) per entry; Shepperd's step turns an entry error e into ≤ e/2
      // in the largest component and ≤ e in the others (÷ 4q_i ≥ 2, sums of two entries), plus
      // its 3ε rounding; q itself is ½ε from q/|q|: ≤ 4ε + 3ε + ½ε.
      const Real e = canonical_diff(back, q, tol<T>(8));
      err.add(e);
      ASSERT_LE(e, tol<T>(8)) << q << " -> " << back;
    }
  }
}

TYPED_TEST(RotationMatrix, CanonicalSignOnOutput) {
  using T = TypeParam;
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> h = from_rotation_matrix(to_rotation_matrix(q));
      ASSERT_EQ(h, canonical(h)) << q;
      ASSERT_GE(h.w(), T(0)) << q;
    }
  }
  // Exact half turns: R is exactly symmetric (w = 0 removes the antisymmetric part), so the
  // recovered w is exactly 0 and the tie rule decides the sign.
  for (const auto& q : this->sets().half_turn) {
    const Quaternion<T> h = from_rotation_matrix(to_rotation_matrix(q));
    ASSERT_EQ(h.w(), T(0)) << q;
    const T first = h.x() != T(0) ? h.x() : (h.y() != T(0) ? h.y() : h.z());
    ASSERT_GT(first, T(0)) << q;
  }
}

TYPED_TEST(RotationMatrix, WithinOneNanoradianOfAHalfTurn) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  MaxError<T> err(std::string("from_rotation_matrix within 1e-9 of pi vs canonical(q), ") + test::scalar_name<T>());
  const Real pi = std::acos(-1.0L);
  for (int i = 0; i < 10000; ++i) {
    const auto n = test::random_unit_vector<Real>(rng);
    const Real delta = 1e-9L * static_cast<Real>(i) / 10000;
    const Quaternion<T> q = test::axis_angle_quaternion<T>(n, pi - delta);
    const Quaternion<T> h = from_rotation_matrix(to_rotation_matrix(q));
    const Real e = canonical_diff(h, q, tol<T>(8));
    err.add(e);
    ASSERT_LE(e, tol<T>(8)) << q;  // the round-trip bound: nothing degrades near π
    ASSERT_GE(h.w(), T(0));
  }
}

TYPED_TEST(RotationMatrix, AcceptsExpressionsAndTransposeIsTheInverse) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  for (int i = 0; i < 1000; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const M3<T> r = to_rotation_matrix(q);
    // Rᵀ = R(q*): a transpose expression goes in directly.
    EXPECT_LE(canonical_diff(from_rotation_matrix(r.transpose()), q.conjugate(), tol<T>(8)), tol<T>(8));
    Eigen::Matrix<T, 4, 4> homogeneous = Eigen::Matrix<T, 4, 4>::Identity();
    homogeneous.template topLeftCorner<3, 3>() = r;
    EXPECT_EQ(from_rotation_matrix(homogeneous.template topLeftCorner<3, 3>()), from_rotation_matrix(r));
  }
}

TYPED_TEST(RotationMatrix, FromRotationMatrixBadInputIsVisible) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (int k = 0; k < 9; ++k) {
    M3<T> r = M3<T>::Identity();
    r(k) = nan;
    EXPECT_FALSE(is_finite(from_rotation_matrix(r))) << k;
    r(k) = inf;
    EXPECT_FALSE(is_finite(from_rotation_matrix(r))) << k;
  }
  // A NaN on the diagonal makes every comparison false: all four components NaN.
  M3<T> r = M3<T>::Identity();
  r(0, 0) = nan;
  const Quaternion<T> h = from_rotation_matrix(r);
  EXPECT_TRUE(std::isnan(h.w()) && std::isnan(h.x()) && std::isnan(h.y()) && std::isnan(h.z()));
}

// --- nearest rotation -----------------------------------------------------------------------

TYPED_TEST(RotationMatrix, NearestRotationOfExactRotations) {
  using T = TypeParam;
  MaxError<T> err(std::string("nearest_rotation_quaternion(R(q)) vs canonical(q), ") + test::scalar_name<T>());
  MaxError<T> unit(std::string("| |nearest_rotation_quaternion| - 1 |, ") + test::scalar_name<T>());
  for (const auto& [name, set] : this->sets().all()) {
    SCOPED_TRACE(name);
    for (const auto& q : *set) {
      const Quaternion<T> h = nearest_rotation_quaternion(to_rotation_matrix(q));
      // R(q) is within 4ε per entry of R(q/|q|); the nearest rotation to it is within that of
      // q/|q| (the eigenvector moves by ‖ΔK‖/gap, ΔK ≤ 3·4ε, gap 4), and the iteration adds
      // ≤ 2ε rounding and ≤ 2ε stopping error; q is ½ε from q/|q|.
      const Real e = canonical_diff(h, q, tol<T>(8));
      err.add(e);
      ASSERT_LE(e, tol<T>(8)) << q;
      const Real eu = std::abs(h.template cast<Real>().norm() - 1);
      unit.add(eu);
      ASSERT_LE(eu, tol<T>(2)) << q;  // normalised in the last step: sqrt and division, ≤ 1.5ε
      ASSERT_GE(h.w(), T(0));
    }
  }
}

TYPED_TEST(RotationMatrix, NearestRotationOfDriftedMatricesMatchesSvd) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  // Drift per entry from 1e-10 to 0.1: a filter's DCM after many steps, a float-rounded matrix,
  // a rough calibration.
  for (const double drift : {1e-10, 1e-6, 1e-3, 1e-2, 0.1}) {
    if (drift < 100 * static_cast<double>(eps<T>())) continue;  // below rounding: the exact-rotation test
    char label[32];
    std::snprintf(label, sizeof label, "%g", drift);
    MaxError<T> err(std::string("nearest_rotation_quaternion vs long double SVD, drift ") + label + ", " +
                    test::scalar_name<T>());
    MaxError<T> gain(std::string("nearest_rotation_quaternion Frobenius distance - SVD's, drift ") + label + ", " +
                     test::scalar_name<T>());
    std::uniform_real_distribution<double> u(-drift, drift);
    for (int i = 0; i < 20000; ++i) {
      const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
      M3<T> a = to_rotation_matrix(q);
      for (int k = 0; k < 9; ++k) a(k) += static_cast<T>(u(rng));
      const Quaternion<T> h = nearest_rotation_quaternion(a);
      const M3R best = svd_nearest_rotation(a);
      const Quaternion<Real> best_q = from_eigen(Eigen::Quaternion<Real>(best));
      // The nearest rotation is well conditioned in A (singular values near 1, gap ≈ 2): input
      // rounding and K's formation (sums of three entries of size ≤ 1 + drift) move it ≤ 4ε;
      // the iteration adds ≤ 2ε rounding and ≤ 2ε of stopping error.
      const Real e = test::sign_free_diff(h, best_q);
      err.add(e);
      ASSERT_LE(e, tol<T>(8) + test::reference_slack<T>(4)) << q << " drift " << drift;
      // Frobenius optimality, directly: no worse than SVD's answer beyond rounding.
      const M3R ah = to_rotation_matrix(h.template cast<Real>().normalized());
      const Real dh = (ah - a.template cast<Real>()).norm();
      const Real ds = (best - a.template cast<Real>()).norm();
      gain.add(std::max<Real>(dh - ds, 0));
      ASSERT_LE(dh - ds, tol<T>(16)) << q;
    }
  }
}

TYPED_TEST(RotationMatrix, NearestRotationBadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  M3<T> r = M3<T>::Identity();
  r(1, 2) = nan;
  EXPECT_FALSE(is_finite(nearest_rotation_quaternion(r)));
  EXPECT_FALSE(is_finite(nearest_rotation_quaternion(M3<T>::Zero())));  // documented: zero matrix → NaN
  // A reflection has no nearest rotation that is unique; the result is still a unit quaternion.
  const Quaternion<T> h = nearest_rotation_quaternion(M3<T>(-M3<T>::Identity()));
  EXPECT_TRUE(is_finite(h));
  EXPECT_LE(std::abs(h.norm() - T(1)), tol<T>(2));
  // A scaled rotation: the rotation itself (K scales, its eigenvectors do not).
  const Quaternion<T> q = Quaternion<T>(T(1), T(-2), T(3), T(0.5)).normalized();
  EXPECT_LE(canonical_diff(nearest_rotation_quaternion(T(3) * to_rotation_matrix(q)), q, tol<T>(8)), tol<T>(8));
}

// --- checked_from_rotation_matrix ------------------------------------------------------------

TYPED_TEST(RotationMatrix, CheckedFromRotationMatrix) {
  using T = TypeParam;
  SCOPED_TRACE(test::seed_trace());
  auto rng = test::make_rng();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  for (int i = 0; i < 10000; ++i) {
    const Quaternion<T> q = test::random_unit_quaternion<T>(rng);
    const M3<T> r = to_rotation_matrix(q);

    const auto ok = checked_from_rotation_matrix(r);
    ASSERT_TRUE(ok.ok()) << q;
    ASSERT_EQ(ok.status, RotationMatrixStatus::ok);
    ASSERT_EQ(ok.quaternion, from_rotation_matrix(r));
    ASSERT_LE(ok.orthonormality_error, tol<T>(12)) << q;  // the 10ε above, computed in T (+2ε)
    ASSERT_LE(std::abs(ok.determinant - T(1)), tol<T>(12)) << q;

    const auto refl = checked_from_rotation_matrix(M3<T>(-r));
    ASSERT_EQ(refl.status, RotationMatrixStatus::reflection);
    ASSERT_FALSE(refl.ok());
    ASSERT_FALSE(is_finite(refl.quaternion));
    ASSERT_LE(std::abs(refl.determinant + T(1)), tol<T>(12));

    M3<T> mirrored = r;
    mirrored.col(2) = -mirrored.col(2);  // one axis flipped: a left-handed frame
    ASSERT_EQ(checked_from_rotation_matrix(mirrored).status, RotationMatrixStatus::reflection);

    M3<T> stretched = r;
    stretched.col(0) *= T(1.01);
    const auto bad = checked_from_rotation_matrix(stretched);
    ASSERT_EQ(bad.status, RotationMatrixStatus::not_orthonormal);
    ASSERT_EQ(bad.quaternion, nearest_rotation_quaternion(stretched));  // the documented repair
    ASSERT_GT(bad.orthonormality_error, T(0.01));

    // The caller's tolerance decides: a drift of 1e-4 passes at 1e-3, fails at the default.
    M3<T> drifted = r;
    drifted(1, 2) += T(1e-4);
    ASSERT_EQ(checked_from_rotation_matrix(drifted).status, RotationMatrixStatus::not_orthonormal);
    ASSERT_TRUE(checked_from_rotation_matrix(drifted, T(1e-3)).ok());
  }
  for (int k = 0; k < 9; ++k) {
    M3<T> r = M3<T>::Identity();
    r(k) = k % 2 ? nan : inf;
    const auto c = checked_from_rotation_matrix(r);
    EXPECT_EQ(c.status, RotationMatrixStatus::non_finite) << k;
    EXPECT_FALSE(is_finite(c.quaternion));
    EXPECT_TRUE(std::isnan(c.orthonormality_error));
  }
  const auto zero = checked_from_rotation_matrix(M3<T>::Zero());
  EXPECT_EQ(zero.status, RotationMatrixStatus::not_orthonormal);  // det 0 is not a reflection
}

}  // namespace
}  // namespace hamilton
