// Eigen's own answers in float, instantiated once (see eigen_reference.hpp).
#include "eigen_reference_impl.hpp"

namespace hamilton::test {

template Eigen::Quaternion<float> eigen_from_two_vectors(const Eigen::Matrix<float, 3, 1>&, const Eigen::Matrix<float, 3, 1>&);
template Eigen::Matrix<float, 4, 4> eigen_umeyama(const Eigen::Matrix<float, 3, Eigen::Dynamic>&,
                                                const Eigen::Matrix<float, 3, Eigen::Dynamic>&, bool);

}  // namespace hamilton::test
