#pragma once
// Eigen's own answers for the cross-checks, compiled once (tests/support/eigen_reference_<scalar>.cpp,
// the static library hamilton_test_references). Eigen's decompositions and matrix functions cost
// seconds of template instantiation per scalar type; declared here and instantiated there, they
// are paid once per build instead of in every test that compares against them.
// Each function is instantiated for float, double and long double unless its comment says otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton::test {

/// Eigen::Quaternion<T>::FromTwoVectors(a, b): w = s/2, q⃗ = (â × b̂)/s, s = √(2(1 + â·b̂)), with
/// a JacobiSVD for the nearly antiparallel case (Eigen's storage; compare with from_eigen()).
template <class T>
Eigen::Quaternion<T> eigen_from_two_vectors(const Eigen::Matrix<T, 3, 1>& a, const Eigen::Matrix<T, 3, 1>& b);

/// Eigen::umeyama(a, b, with_scaling) of 3×N point sets as a 4×4 homogeneous matrix.
template <class T>
Eigen::Matrix<T, 4, 4> eigen_umeyama(const Eigen::Matrix<T, 3, Eigen::Dynamic>& a, const Eigen::Matrix<T, 3, Eigen::Dynamic>& b,
                                     bool with_scaling);

/// The nearest rotation to A in the Frobenius norm, by Eigen's JacobiSVD in long double:
/// U diag(1, 1, det UVᵀ) Vᵀ. Long double only.
Eigen::Matrix<long double, 3, 3> eigen_svd_nearest_rotation(const Eigen::Matrix<long double, 3, 3>& a);

/// exp(A) of a 4×4 matrix by Eigen's unsupported MatrixFunctions (scaling and squaring with a
/// Padé approximant) in long double. Long double only.
Eigen::Matrix<long double, 4, 4> eigen_matrix_exp(const Eigen::Matrix<long double, 4, 4>& a);

}  // namespace hamilton::test
