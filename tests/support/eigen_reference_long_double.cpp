// Eigen's own answers in long double, instantiated once (see eigen_reference.hpp): FromTwoVectors,
// umeyama, the SVD's nearest rotation and the matrix exponential.
#include "eigen_reference_impl.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace hamilton::test {

template Eigen::Quaternion<long double> eigen_from_two_vectors(const Eigen::Matrix<long double, 3, 1>&,
                                                               const Eigen::Matrix<long double, 3, 1>&);
template Eigen::Matrix<long double, 4, 4> eigen_umeyama(const Eigen::Matrix<long double, 3, Eigen::Dynamic>&,
                                                        const Eigen::Matrix<long double, 3, Eigen::Dynamic>&, bool);

Eigen::Matrix<long double, 3, 3> eigen_svd_nearest_rotation(const Eigen::Matrix<long double, 3, 3>& a) {
  using M3R = Eigen::Matrix<long double, 3, 3>;
  const Eigen::JacobiSVD<M3R> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  M3R d = M3R::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

Eigen::Matrix<long double, 4, 4> eigen_matrix_exp(const Eigen::Matrix<long double, 4, 4>& a) { return a.exp(); }

}  // namespace hamilton::test
