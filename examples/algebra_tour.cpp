// A walk through the lecture's quaternion algebra (sections 2.8.1, 2.7.2, 2.7.3) with hamilton:
// the units, the product and its vector form, the conjugate, the norm, the inverse, division,
// views over caller memory, and the named conversions to Eigen and ROS order.
//
//   ./example_algebra_tour
#include <cstdio>
#include <iostream>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hamilton/hamilton.hpp"

using hamilton::Quaternion;
using Q = Quaternion<double>;

namespace {
void show(const char* what, const Q& q) { std::cout << "  " << what << " = " << q << '\n'; }
void show(const char* what, double s) { std::cout << "  " << what << " = " << s << '\n'; }
}  // namespace

int main() {
  std::cout.precision(6);

  std::cout << "2.8.1 Notation: q = q0 + q1 i + q2 j + q3 k, printed (w, x, y, z)\n";
  const Q i = Q::i(), j = Q::j(), k = Q::k();
  const Q q(1, 2, 3, 4);
  show("q", q);
  show("scalar + vector, Q(1, Vector3d(2, 3, 4))", Q(1.0, Eigen::Vector3d(2, 3, 4)));
  show("pure quaternion of the vector (0, 0, 1)", Q::pure(Eigen::Vector3d::UnitZ()));

  std::cout << "\n2.7.2 The principal imaginaries: i^2 = j^2 = k^2 = ijk = -1\n";
  show("i i", i * i);
  show("j j", j * j);
  show("k k", k * k);
  show("i j k", i * j * k);
  show("i j (= k)", i * j);
  show("j i (= -k: the product does not commute)", j * i);

  std::cout << "\n2.7.2 The product, component form and vector form pq = pq - p.q + p q + q p + p x q\n";
  const Q p(0.5, -1, 2, 0.25);
  show("p", p);
  show("p q", p * q);
  const Eigen::Vector3d pv = p.vec(), qv = q.vec();
  show("vector form", Q(p.w() * q.w() - pv.dot(qv), p.w() * qv + q.w() * pv + pv.cross(qv)));
  show("q p", q * p);
  show("(p q - q p) / 2 = 0 + p x q", (p * q - q * p) / 2.0);

  std::cout << "\n2.7.3 Conjugate, norm and inverse\n";
  show("q*", q.conjugate());
  show("q q* (= |q|^2)", q * q.conjugate());
  show("q . q", q.dot(q));
  show("|q|", q.norm());
  show("q^-1 = q* / |q|^2", q.inverse());
  show("q q^-1", q * q.inverse());
  show("q / |q| (a unit quaternion)", q.normalized());
  show("|q / |q||", q.normalized().norm());
  show("(p q)* - q* p*", (p * q).conjugate() - q.conjugate() * p.conjugate());
  show("|p q| - |p| |q|", (p * q).norm() - p.norm() * q.norm());

  std::cout << "\n2.7.3 Division: \"that's how you divide a vector by a vector\"\n";
  show("p / q = p q^-1", p / q);
  show("(p / q) q (= p)", (p / q) * q);
  show("left_divide(q, p) = q^-1 p", hamilton::left_divide(q, p));
  show("q left_divide(q, p) (= p)", q * hamilton::left_divide(q, p));

  std::cout << "\nViews: the attitude inside a state vector [position(3), q(4, w x y z), velocity(3)]\n";
  Eigen::Matrix<double, 10, 1> x;
  x << 1, 2, 3, 1, 0, 0, 0, 4, 5, 6;
  hamilton::QuaternionMap<double> q_nb(x.data() + 3);
  const Q quarter_turn_about_z(0.7071067811865476, 0, 0, 0.7071067811865476);
  q_nb = q_nb * quarter_turn_about_z;  // writes into x
  q_nb *= quarter_turn_about_z;
  std::cout << "  state after two 90-degree steps about z (a half turn): " << x.transpose() << '\n';
  const hamilton::QuaternionMap<const double> read_only(x.data() + 3);
  show("read-only view of it", read_only);

  std::cout << "\nNamed conversions (Eigen stores x y z w; ROS messages are x y z w)\n";
  const Eigen::Quaterniond e = hamilton::to_eigen(q);
  std::cout << "  Eigen coeffs() of q (x y z w): " << e.coeffs().transpose() << '\n';
  std::cout << "  hamilton coeffs() of q (w x y z): " << q.coeffs().transpose() << '\n';
  show("from_xyzw(2, 3, 4, 1)", hamilton::from_xyzw(2.0, 3.0, 4.0, 1.0));
  std::cout << "  to_xyzw(q): " << hamilton::to_xyzw(q).transpose() << '\n';

  std::cout << "\nBad input: zero has no inverse\n";
  show("zero.inverse() (all NaN)", Q::zero().inverse());
  std::cout << "  checked_inverse(zero) has a value: " << std::boolalpha
            << hamilton::checked_inverse(Q::zero()).has_value() << '\n';
  return 0;
}
