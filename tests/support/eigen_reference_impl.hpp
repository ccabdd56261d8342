#pragma once
// The definitions behind eigen_reference.hpp, included only by eigen_reference_<scalar>.cpp, each
// of which instantiates them for one scalar type (so that the costly instantiations are spread
// over units that build in parallel).

// g++ 12 reports a false -Warray-bounds inside Umeyama.h for fixed 3-row inputs (a fixed 3-vector
// assigned into a dynamic block takes a guarded 4-wide load). These units have no precompiled
// header, so the pragma reaches Eigen's code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include "eigen_reference.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>  // FromTwoVectors solves the nearly antiparallel case with a JacobiSVD

namespace hamilton::test {

template <class T>
Eigen::Quaternion<T> eigen_from_two_vectors(const Eigen::Matrix<T, 3, 1>& a, const Eigen::Matrix<T, 3, 1>& b) {
  return Eigen::Quaternion<T>::FromTwoVectors(a, b);
}

template <class T>
Eigen::Matrix<T, 4, 4> eigen_umeyama(const Eigen::Matrix<T, 3, Eigen::Dynamic>& a, const Eigen::Matrix<T, 3, Eigen::Dynamic>& b,
                                     bool with_scaling) {
  return Eigen::umeyama(a, b, with_scaling);
}

}  // namespace hamilton::test
