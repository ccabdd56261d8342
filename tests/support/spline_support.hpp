#pragma once
// Keyframe sets for the attitude-trajectory tests (test_rotation_spline*.cpp, test_squad.cpp):
// random key times with unequal spacing and random keys a bounded rotation apart, built in
// long double and rounded to T, with random signs (q and −q both appear).

#include <cstddef>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "hamilton/exponential.hpp"
#include "hamilton/quaternion.hpp"
#include "test_support.hpp"

namespace hamilton::test {

template <class T>
struct Keyframes {
  std::vector<T> times;
  std::vector<Quaternion<T>> keys;
};

/// n keys: times with steps uniform in [dt_min, dt_max] from t0, keys each a rotation of angle
/// uniform in [0, max_step] (rad) about a random axis after the previous one (built in long
/// double), each then given a random sign.
template <class T, class Rng>
Keyframes<T> random_keyframes(Rng& rng, std::size_t n, double max_step, double dt_min = 0.2, double dt_max = 2.0,
                              double t0 = 0.0) {
  std::uniform_real_distribution<double> dt(dt_min, dt_max), angle(0.0, max_step);
  std::bernoulli_distribution flip(0.5);
  Keyframes<T> k;
  Quaternion<long double> q = random_unit_quaternion<long double>(rng);
  double t = t0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const Eigen::Matrix<long double, 3, 1> axis = random_unit_vector<long double>(rng);
      q = (q * from_rotation_vector(Eigen::Matrix<long double, 3, 1>(axis * static_cast<long double>(angle(rng)))))
              .normalized();
      t += dt(rng);
    }
    k.times.push_back(static_cast<T>(t));
    const Quaternion<T> qt = q.template cast<T>();
    k.keys.push_back(flip(rng) ? -qt : qt);
  }
  return k;
}

}  // namespace hamilton::test
