#pragma once
// Errors measured in long double, in units of the tested type's ε (the "[ max err ]" lines of
// the accuracy tests): ε of T as a long double, max |p − q| of quaternions in long double, and
// the running maximum printed at the end of a test (a NaN error sticks, so it fails the bound).

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "hamilton/quaternion.hpp"
#include "test_support.hpp"

namespace hamilton::test {

/// ε of T as a long double: errors are measured in long double, in units of the tested type's ε.
template <class T>
constexpr long double ld_eps() {
  return static_cast<long double>(std::numeric_limits<T>::epsilon());
}

/// test::max_abs_diff as a long double (errors are computed in long double).
template <class A, class B>
long double max_diff_ld(const QuaternionBase<A>& p, const QuaternionBase<B>& q) {
  return static_cast<long double>(max_abs_diff(p, q));
}

/// π to long double precision.
inline constexpr long double kPiLD = 3.141592653589793238462643383279502884L;

/// Running maximum of an error in units of ε (rotation_support.hpp's MaxError<T> is the Real-valued
/// one of the rotation tests), printed as "[ max err ] <what> <value> eps".
/// A NaN error is kept (and then fails every EXPECT_LE on value).
struct MaxErrorInEps {
  std::string what;
  long double value = 0;
  void add(long double e) {
    if (e > value || std::isnan(e)) value = e;
  }
  void print() const { std::printf("[ max err ] %-62s %8.3f eps\n", what.c_str(), static_cast<double>(value)); }
};

}  // namespace hamilton::test
