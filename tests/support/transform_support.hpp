#pragma once
// Random rigid transforms for the rigid-transform and dual-quaternion tests: a uniform rotation
// (rounded from long double) with a translation uniform in [−scale, scale]³, and the number of
// random cases of those suites (fewer for long double, whose arithmetic is slower).

#include <type_traits>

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

}  // namespace hamilton::test
