#pragma once
// Random rigid transforms for the rigid-transform, SE(3) and dual-quaternion tests, and their
// long-double references and error measures: a uniform rotation
// (rounded from long double) with a translation uniform in [−scale, scale]³, and the number of
// random cases of those suites (fewer for long double, whose arithmetic is slower).

#include <algorithm>
#include <cstdio>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/rigid_transform.hpp"
#include "test_support.hpp"

namespace hamilton::test {

/// Random cases of a rigid-transform property test: 20000, or 5000 for long double.
template <class T>
int transform_cases() {
  return std::is_same_v<T, long double> ? 5000 : 20000;
}

/// A rigid transform with a uniformly random rotation and a translation in [−scale, scale]³.
template <class T, class Rng>
RigidTransform<T> random_transform(Rng& rng, double scale = 10.0) {
  return RigidTransform<T>(random_unit_quaternion<T>(rng), random_vector<T>(rng, scale));
}

using LongDouble = long double;
using Matrix4L = Eigen::Matrix<long double, 4, 4>;

/// [R(q) t; 0 1] in long double by the entries of to_rotation_matrix (I + 2w[r]× + 2[r]×²), written
/// out here rather than called: a float chain's norm drift (|q|² − 1 ≈ 6e-6 after 100 products)
/// is fine in float but would trip the library's debug unit check for long double, and it must
/// show up in the error, not be normalised away.
template <class T>
Matrix4L to_h_real(const RigidTransform<T>& X) {
  const LongDouble w = static_cast<LongDouble>(X.rotation().w()), x = static_cast<LongDouble>(X.rotation().x());
  const LongDouble y = static_cast<LongDouble>(X.rotation().y()), z = static_cast<LongDouble>(X.rotation().z());
  Matrix4L h = Matrix4L::Identity();
  h(0, 0) = 1 - 2 * (y * y + z * z);
  h(0, 1) = 2 * (x * y - w * z);
  h(0, 2) = 2 * (x * z + w * y);
  h(1, 0) = 2 * (x * y + w * z);
  h(1, 1) = 1 - 2 * (x * x + z * z);
  h(1, 2) = 2 * (y * z - w * x);
  h(2, 0) = 2 * (x * z - w * y);
  h(2, 1) = 2 * (y * z + w * x);
  h(2, 2) = 1 - 2 * (x * x + y * y);
  h.topRightCorner<3, 1>() = X.translation().template cast<LongDouble>();
  return h;
}

/// max |R − R_ref| over the 3×3 block, in ε of T.
template <class T>
LongDouble rotation_error(const Matrix4L& h, const Matrix4L& ref) {
  return (h.template topLeftCorner<3, 3>() - ref.template topLeftCorner<3, 3>()).cwiseAbs().maxCoeff() /
         static_cast<LongDouble>(test::eps<T>());
}
/// |t − t_ref| / scale, in ε of T.
template <class T>
LongDouble translation_error(const Matrix4L& h, const Matrix4L& ref, LongDouble scale) {
  return (h.template topRightCorner<3, 1>() - ref.template topRightCorner<3, 1>()).norm() /
         std::max(scale, LongDouble(1)) / static_cast<LongDouble>(test::eps<T>());
}

template <class T>
void print_max(const char* what, LongDouble value) {
  std::printf("[ max err ] %s %s: %.3Lg eps\n", what, test::scalar_name<T>(), value);
}

}  // namespace hamilton::test
