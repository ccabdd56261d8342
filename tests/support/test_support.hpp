#pragma once
// Shared helpers for hamilton's tests: the scalar types under test, the seeded random inputs
// (replayable: the seed is printed in every failure through SCOPED_TRACE and can be set with
// the environment variable HAMILTON_TEST_SEED), and tolerances in units of epsilon.

#include <gtest/gtest.h>

#include "light_test_registration.hpp"  // TEST / TYPED_TEST with the registration compiled once

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "hamilton/io.hpp"
#include "hamilton/quaternion.hpp"

namespace hamilton::test {

using ScalarTypes = ::testing::Types<float, double, long double>;

/// Names for typed suites (Suite/float, Suite/double, Suite/long_double rather than /0 /1 /2):
/// TYPED_TEST_SUITE(Suite, test::ScalarTypes, test::ScalarNames). The third argument also keeps
/// clang's -Wpedantic quiet in C++17 (-Wgnu-zero-variadic-macro-arguments).
template <class T>
const char* scalar_name() {
  if (std::is_same_v<T, float>) return "float";
  if (std::is_same_v<T, double>) return "double";
  return "long double";
}

struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return std::is_same_v<T, long double> ? "long_double" : scalar_name<T>();
  }
};

/// Number of random cases in a property test: 10⁵, or HAMILTON_TEST_RANDOM_CASES when defined
/// (scripts/cross-aarch64.sh runs under an emulator, where long-double references are software
/// quad precision, with fewer).
#if defined(HAMILTON_TEST_RANDOM_CASES)
inline constexpr int kRandomCases = HAMILTON_TEST_RANDOM_CASES;
#else
inline constexpr int kRandomCases = 100000;
#endif

/// The fixed seed, overridable with HAMILTON_TEST_SEED to replay or explore.
inline std::uint64_t test_seed() {
  if (const char* s = std::getenv("HAMILTON_TEST_SEED")) return std::strtoull(s, nullptr, 0);
  return 20261213u;
}

/// A generator seeded with test_seed(); use with SCOPED_TRACE(seed_trace()) so failures print it.
inline std::mt19937_64 make_rng() { return std::mt19937_64(test_seed()); }
inline std::string seed_trace() { return "HAMILTON_TEST_SEED=" + std::to_string(test_seed()); }

template <class T>
constexpr T eps() {
  return std::numeric_limits<T>::epsilon();
}

/// k · ε of T: every tolerance in the tests is written this way, with k justified beside it.
template <class T>
constexpr T tol(double k) {
  return static_cast<T>(k) * eps<T>();
}

/// A quaternion with independent N(0, 1) components (a general, non-unit quaternion).
template <class T, class Rng>
Quaternion<T> random_quaternion(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quaternion<double>(n(rng), n(rng), n(rng), n(rng)).template cast<T>();
}

/// A unit quaternion uniformly distributed on S³ (hence a uniformly distributed rotation):
/// a normalised isotropic Gaussian 4-vector, normalised in long double before rounding to T.
template <class T, class Rng>
Quaternion<T> random_unit_quaternion(Rng& rng) {
  std::normal_distribution<long double> n(0.0L, 1.0L);
  Quaternion<long double> q;
  do {
    q = Quaternion<long double>(n(rng), n(rng), n(rng), n(rng));
  } while (q.squared_norm() < 1e-6L);
  return q.normalized().template cast<T>();
}

/// A vector with independent components uniform in [−scale, scale].
template <class T, class Rng>
Eigen::Matrix<T, 3, 1> random_vector(Rng& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng)).cast<T>();
}

/// A unit vector uniformly distributed on S², normalised in long double before rounding to T.
template <class T, class Rng>
Eigen::Matrix<T, 3, 1> random_unit_vector(Rng& rng) {
  std::normal_distribution<long double> n(0.0L, 1.0L);
  Eigen::Matrix<long double, 3, 1> v;
  do {
    v = Eigen::Matrix<long double, 3, 1>(n(rng), n(rng), n(rng));
  } while (v.squaredNorm() < 1e-6L);
  return v.normalized().cast<T>();
}

/// Largest coefficient-wise absolute difference.
template <class A, class B>
auto max_abs_diff(const QuaternionBase<A>& p, const QuaternionBase<B>& q) {
  return (p.coeffs() - q.coeffs()).cwiseAbs().maxCoeff();
}

}  // namespace hamilton::test
