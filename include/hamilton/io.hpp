#pragma once
// Stream output, w x y z with the scalar part first: "(w, x, y, z)".

#include <ostream>

#include "hamilton/quaternion.hpp"

namespace hamilton {

template <class A>
std::ostream& operator<<(std::ostream& os, const QuaternionBase<A>& q) {
  return os << '(' << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << ')';
}

}  // namespace hamilton
