#pragma once
// The names the rotation tests (test_rotation*.cpp) share, in hamilton's unnamed namespace:
// test::eps, tol, Real (the long-double reference type), MaxError<T>, and V3/M3 of T and of Real.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/interop.hpp"
#include "hamilton/rotation.hpp"
#include "rotation_support.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

using test::eps;
using test::MaxError;
using test::Real;
using test::tol;

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
using V3R = Eigen::Matrix<Real, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;
using M3R = Eigen::Matrix<Real, 3, 3>;

}  // namespace
}  // namespace hamilton
