// Uses hamilton through its umbrella header; exits non-zero on a wrong result.
#include <cstdio>

#include <hamilton/hamilton.hpp>

int main() {
  using Q = hamilton::Quaternion<double>;
  // The lecture's principal imaginaries: i² = j² = k² = ijk = −1 and ij = k (exact).
  const Q minus_one(-1.0, 0.0, 0.0, 0.0);
  const bool units = Q::i() * Q::i() == minus_one && Q::j() * Q::j() == minus_one && Q::k() * Q::k() == minus_one &&
                     Q::i() * Q::j() * Q::k() == minus_one && Q::i() * Q::j() == Q::k();
  // Right division undoes the product: (p / q) q = p, to rounding.
  const Q p(1.0, 2.0, 3.0, 4.0), q(-2.0, 0.5, 4.0, -1.0);
  const bool division = ((p / q) * q).is_approx(p, 1e-14);
  // ROS order round trip.
  const bool xyzw = hamilton::from_xyzw(hamilton::to_xyzw(p)) == p;
  std::printf("hamilton consumer: units %s, division %s, xyzw %s\n", units ? "ok" : "WRONG", division ? "ok" : "WRONG",
              xyzw ? "ok" : "WRONG");
  return units && division && xyzw ? 0 : 1;
}
