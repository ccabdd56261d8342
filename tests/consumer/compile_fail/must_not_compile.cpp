// Code that must not compile, one case per HAMILTON_COMPILE_FAIL_CASE (see CMakeLists.txt here).
// Case 0 is the positive control: the valid counterpart of every case, which must compile, so a
// failing case fails for its own reason and not because of a typo or a missing include.
#include <hamilton/hamilton.hpp>

#ifndef HAMILTON_COMPILE_FAIL_CASE
#error "define HAMILTON_COMPILE_FAIL_CASE"
#endif

namespace {

double takes_quaternion(const hamilton::Quaternion<double>& q) { return q.w(); }

}  // namespace

int main() {
  double buffer[4] = {1.0, 0.0, 0.0, 0.0};
  const hamilton::Quaternion<double> qd(0.5, 0.5, 0.5, 0.5);
  const hamilton::Quaternion<float> qf(0.5F, 0.5F, 0.5F, 0.5F);
  hamilton::QuaternionMap<const double> read_only(buffer);
  hamilton::QuaternionMap<double> writable(buffer);
  double sink = read_only.w() + takes_quaternion(qd);  // every case uses every name: no unused-* warning

#if HAMILTON_COMPILE_FAIL_CASE == 0
  writable = qd;  // assigning through a mutable view
  writable.w() = 2.0;
  hamilton::Quaternion<float> pf = qf * qd.cast<float>();  // explicit cast to one scalar type
  sink += static_cast<double>(pf.w());
  const hamilton::Quaternion<double> scalar(2.0, 0.0, 0.0, 0.0);  // a real quaternion, spelled out
  sink += takes_quaternion(scalar);
#elif HAMILTON_COMPILE_FAIL_CASE == 1
  read_only = qd;  // assigning through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 2
  read_only.w() = 2.0;  // writing one coefficient through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 3
  read_only *= qd;  // in-place product through QuaternionMap<const double>
#elif HAMILTON_COMPILE_FAIL_CASE == 4
  const auto p = qf * qd;  // Quaternion<float> * Quaternion<double>
  sink += static_cast<double>(p.w());
#elif HAMILTON_COMPILE_FAIL_CASE == 5
  const hamilton::Quaternion<double> q = 2.0;  // implicit double -> Quaternion
  sink += q.w();
#elif HAMILTON_COMPILE_FAIL_CASE == 6
  sink += takes_quaternion(2.0);  // implicit double -> Quaternion in a call
#else
#error "unknown HAMILTON_COMPILE_FAIL_CASE"
#endif
  return sink > 0.0 ? 0 : 1;
}
