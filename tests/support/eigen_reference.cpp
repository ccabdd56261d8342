// Eigen's own answers for the cross-checks, instantiated once (see eigen_reference.hpp).
#include "eigen_reference.hpp"

#include <Eigen/SVD>
#include <unsupported/Eigen/MatrixFunctions>

namespace hamilton::test {

template <class T>
Eigen::Quaternion<T> eigen_from_two_vectors(const Eigen::Matrix<T, 3, 1>& a, const Eigen::Matrix<T, 3, 1>& b) {
  return Eigen::Quaternion<T>::FromTwoVectors(a, b);
}
template Eigen::Quaternion<float> eigen_from_two_vectors(const Eigen::Vector3f&, const Eigen::Vector3f&);
template Eigen::Quaternion<double> eigen_from_two_vectors(const Eigen::Vector3d&, const Eigen::Vector3d&);
template Eigen::Quaternion<long double> eigen_from_two_vectors(const Eigen::Matrix<long double, 3, 1>&,
                                                               const Eigen::Matrix<long double, 3, 1>&);

// The points go in as dynamic-size matrices: with a fixed 3-row input g++ 12 reports a false
// -Warray-bounds inside Umeyama.h (a fixed 3-vector assigned into a dynamic block takes a
// guarded 4-wide load). Same algorithm, same rounding.
template <class T>
Eigen::Matrix<T, 4, 4> eigen_umeyama(const Eigen::Matrix<T, 3, Eigen::Dynamic>& a, const Eigen::Matrix<T, 3, Eigen::Dynamic>& b,
                                     bool with_scaling) {
  using Dyn = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  const Dyn ad = a, bd = b;
  const Dyn m = Eigen::umeyama(ad, bd, with_scaling);
  return m;
}
template Eigen::Matrix<float, 4, 4> eigen_umeyama(const Eigen::Matrix3Xf&, const Eigen::Matrix3Xf&, bool);
template Eigen::Matrix<double, 4, 4> eigen_umeyama(const Eigen::Matrix3Xd&, const Eigen::Matrix3Xd&, bool);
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
