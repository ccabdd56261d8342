#pragma once
// A Ceres Solver manifold for hamilton quaternions: a 4-parameter block in hamilton's w x y z
// order with a 3-dimensional tangent space, Plus = ⊕ and Minus = ⊖ of perturbation.hpp and
// their Jacobians in closed form (jacobians.hpp). Needs Ceres ≥ 2.1 (ceres::Manifold) and is
// not included by hamilton/hamilton.hpp: include it, and link Ceres::ceres, only where you use it.
//
//   CeresQuaternionManifold       Plus(x, δ) = x ⊗ exp(δ/2)   right (body-frame) δ, the default
//   CeresQuaternionManifoldLeft   Plus(x, δ) = exp(δ/2) ⊗ x   left (navigation-frame) δ
//   Minus(y, x) = the δ with Plus(x, δ) = y on the shortest path, |δ| ≤ π.
// δ is a rotation vector in radians: a step δ rotates by |δ|.
//
// Differences to Ceres' own quaternion manifolds (ceres/manifold.h, Ceres 2.1):
//   * ceres::QuaternionManifold is also w x y z, but left-multiplied and half-angle:
//     Plus(x, δ) = [cos|δ|, sin|δ| δ/|δ|] ⊗ x, i.e. left_plus(x, 2δ); its Minus is half of
//     left_minus. The optimum is the same; the tangent coordinates (and so covariances, priors
//     and trust-region radii expressed in them) differ by the frame and by a factor 2.
//   * ceres::EigenQuaternionManifold is the same left, half-angle map on x y z w storage
//     (Eigen::Quaternion's memory order): never pass hamilton's w x y z coefficients to it.
// tests/test_ceres_manifold.cpp pins both relations.

#include <ceres/manifold.h>

#include <Eigen/Core>

#include "hamilton/jacobians.hpp"
#include "hamilton/perturbation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_map.hpp"

namespace hamilton {

// PerturbationSide (right or left) is declared in perturbation.hpp.

/// A ceres::Manifold for a unit quaternion stored as four doubles in hamilton's w x y z order
/// (a Quaternion<double>'s data() or a QuaternionMap's memory), with the tangent space of
/// rotation vectors:
///   Plus(x, δ) = right_plus(x, δ) or left_plus(x, δ),   Minus(y, x) = right_minus(y, x) or
///   left_minus(y, x),
/// PlusJacobian = right_plus_coeffs_jacobian(x) (½ x ⊗ [0; I], 4×3) and MinusJacobian =
/// right_minus_coeffs_jacobian(x) (its pseudo-inverse, 3×4), or the left ones.
/// The block is not renormalised: Plus keeps |x| to rounding (a unit quaternion stays unit to a
/// few ε per step); Minus and the Jacobians are exact for any non-zero scale.
/// Bad input: a zero x gives zero from Plus and NaN from Minus; NaN/Inf propagate, and Plus
/// then returns false so that Ceres rejects the step.
/// @tparam Side the side of the perturbation (right by default through CeresQuaternionManifold).
template <PerturbationSide Side>
class BasicCeresQuaternionManifold final : public ceres::Manifold {
 public:
  /// The ambient size: four coefficients, w x y z.
  /// @return 4.
  [[nodiscard]] int AmbientSize() const override { return 4; }

  /// The tangent size: a rotation vector.
  /// @return 3.
  [[nodiscard]] int TangentSize() const override { return 3; }

  /// x ⊕ δ: x ⊗ exp(δ/2) (right) or exp(δ/2) ⊗ x (left).
  /// @param x four doubles, w x y z (a unit quaternion).
  /// @param delta three doubles, the rotation vector (rad).
  /// @param x_plus_delta four doubles, w x y z (may be the same memory as x).
  /// @return true, or false when the result is not finite (NaN/Inf input).
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const QuaternionMap<const double> q(x);
    const Eigen::Map<const Eigen::Vector3d> d(delta);
    const Quaternion<double> r = Side == PerturbationSide::right ? right_plus(q, d) : left_plus(q, d);
    QuaternionMap<double> out(x_plus_delta);
    out = r;
    return is_finite(r);
  }

  /// ∂ Plus(x, δ) / ∂δ at δ = 0, row-major 4×3: ½ L(x) [0; I] (right) or ½ R(x) [0; I] (left),
  /// see right_plus_coeffs_jacobian / left_plus_coeffs_jacobian.
  /// @param x four doubles, w x y z.
  /// @param jacobian twelve doubles, row-major.
  /// @return true.
  bool PlusJacobian(const double* x, double* jacobian) const override {
    const QuaternionMap<const double> q(x);
    Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> j(jacobian);
    if constexpr (Side == PerturbationSide::right) {
      j = right_plus_coeffs_jacobian(q);
    } else {
      j = left_plus_coeffs_jacobian(q);
    }
    return true;
  }

  /// y ⊖ x: right_minus(y, x) = to_rotation_vector(x* ⊗ y) or left_minus(y, x) =
  /// to_rotation_vector(y ⊗ x*), on the shortest path (|·| ≤ π), so that Plus(x, Minus(y, x)) is
  /// y's rotation (y or −y).
  /// @param y four doubles, w x y z.
  /// @param x four doubles, w x y z.
  /// @param y_minus_x three doubles, the rotation vector (rad).
  /// @return true, or false when the result is not finite (zero or NaN/Inf input).
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const QuaternionMap<const double> qy(y), qx(x);
    const Eigen::Vector3d d = Side == PerturbationSide::right ? right_minus(qy, qx) : left_minus(qy, qx);
    Eigen::Map<Eigen::Vector3d> out(y_minus_x);
    out = d;
    return d.allFinite();
  }

  /// ∂ Minus(y, x) / ∂y at y = x, row-major 3×4: the pseudo-inverse of PlusJacobian
  /// ((2/|x|²) [−x⃗, wI ∓ [x⃗]×]), so MinusJacobian · PlusJacobian = I.
  /// @param x four doubles, w x y z (non-zero).
  /// @param jacobian twelve doubles, row-major.
  /// @return true, or false when x is zero or not finite.
  bool MinusJacobian(const double* x, double* jacobian) const override {
    const QuaternionMap<const double> q(x);
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> j(jacobian);
    if constexpr (Side == PerturbationSide::right) {
      j = right_minus_coeffs_jacobian(q);
    } else {
      j = left_minus_coeffs_jacobian(q);
    }
    return j.allFinite();
  }
};

/// The Ceres manifold with right (body-frame) perturbation, Plus(x, δ) = x ⊗ exp(δ/2): the
/// library's default. Use with problem.SetManifold(q.data(), new CeresQuaternionManifold).
using CeresQuaternionManifold = BasicCeresQuaternionManifold<PerturbationSide::right>;

/// The Ceres manifold with left (navigation-frame) perturbation, Plus(x, δ) = exp(δ/2) ⊗ x:
/// geometrically ceres::QuaternionManifold with a rotation-vector (not half-angle) tangent.
using CeresQuaternionManifoldLeft = BasicCeresQuaternionManifold<PerturbationSide::left>;

}  // namespace hamilton
