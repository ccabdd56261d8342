// Uses hamilton through its umbrella header and checks the lecture's ij = k and a rotation at
// run time; exits non-zero on a wrong result.
#include <cstdio>

#include <hamilton/hamilton.hpp>

int main() {
  using Q = hamilton::Quaternion<double>;
  const Q ij = Q::i() * Q::j();
  if (!(ij == Q::k())) {
    std::printf("hamilton_consumer: i*j = (%g, %g, %g, %g), expected k\n", ij.w(), ij.x(), ij.y(), ij.z());
    return 1;
  }
  // A quarter turn about z (w = x = cos 45°) takes x to y: exact up to rounding.
  const double c = 0.70710678118654752440;
  const hamilton::Vector3<double> v = hamilton::rotate(Q(c, 0.0, 0.0, c), Eigen::Vector3d::UnitX());
  if ((v - Eigen::Vector3d::UnitY()).norm() > 1e-15) {
    std::printf("hamilton_consumer: rotate(q_z90, x) = (%g, %g, %g), expected y\n", v.x(), v.y(), v.z());
    return 1;
  }
  std::printf("hamilton_consumer: i*j == k, rotate(q_z90, x) == y\n");
  return 0;
}
