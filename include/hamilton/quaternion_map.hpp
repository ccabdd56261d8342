#pragma once
// A zero-copy quaternion view over caller memory: four scalars in w x y z order, e.g. the
// attitude inside an EKF state vector or a Ceres parameter block. It has the whole algebra of
// Quaternion<T> (both derive from QuaternionBase) and writes through to the caller's storage.
//
//   Eigen::Matrix<double, 10, 1> x;             // [p(3), q_nb(4, w x y z), v(3)]
//   hamilton::QuaternionMap<double> q_nb(x.data() + 3);
//   q_nb = q_nb * dq;                           // updates x in place
//   hamilton::QuaternionMap<const double> q_ro(x.data() + 3);   // read-only view
//
// Copying a QuaternionMap copies the view (both refer to the same memory); assigning to one
// copies coefficients into its memory, like Eigen::Map. No alignment is required.

#include <type_traits>

#include "hamilton/quaternion.hpp"

namespace hamilton {

/// View of four scalars w x y z at `data`. T may be const for a read-only view.
/// The caller keeps the memory alive for the lifetime of the view.
template <class T>
class QuaternionMap : public QuaternionBase<QuaternionMap<T>> {
 public:
  using Scalar = std::remove_const_t<T>;

  constexpr explicit QuaternionMap(T* data) noexcept : data_(data) {}
  /// A read-only view of a writable one.
  template <class U, class = std::enable_if_t<std::is_const_v<T> && std::is_same_v<const U, T>>>
  constexpr QuaternionMap(const QuaternionMap<U>& other) noexcept  // NOLINT(google-explicit-constructor)
      : data_(other.data()) {}

  constexpr QuaternionMap(const QuaternionMap&) noexcept = default;

  /// Writes the coefficients of q into the viewed memory.
  constexpr QuaternionMap& operator=(const QuaternionMap& q) noexcept { return assign(q); }
  template <class Other>
  constexpr QuaternionMap& operator=(const QuaternionBase<Other>& q) noexcept {
    return assign(q);
  }

  constexpr T* data() const noexcept { return data_; }

 private:
  template <class Other>
  constexpr QuaternionMap& assign(const QuaternionBase<Other>& q) noexcept {
    static_assert(!std::is_const_v<T>, "hamilton: cannot assign through a QuaternionMap<const T>");
    static_assert(std::is_same_v<Scalar, typename Other::Scalar>, "hamilton: mixed scalar types; use cast<T>()");
    // Read all four before writing: q may alias this view.
    const Scalar w = q.w(), x = q.x(), y = q.y(), z = q.z();
    data_[0] = w;
    data_[1] = x;
    data_[2] = y;
    data_[3] = z;
    return *this;
  }

  T* data_;
};

}  // namespace hamilton
