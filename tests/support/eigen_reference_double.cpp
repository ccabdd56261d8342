// Eigen's own answers in double, instantiated once (see eigen_reference.hpp).
#include "eigen_reference_impl.hpp"

namespace hamilton::test {

template Eigen::Quaternion<double> eigen_from_two_vectors(const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 3, 1>&);
template Eigen::Matrix<double, 4, 4> eigen_umeyama(const Eigen::Matrix<double, 3, Eigen::Dynamic>&,
                                                const Eigen::Matrix<double, 3, Eigen::Dynamic>&, bool);

}  // namespace hamilton::test
