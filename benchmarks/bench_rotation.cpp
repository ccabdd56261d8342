// hamilton-bench: custom-main
// Rotations (rotation.hpp) beside the Eigen code a user would otherwise write, same inputs,
// same binary: one vector, 10⁴ points, matrix both ways, axis–angle both ways, nearest
// rotation of a drifted matrix, two vectors, angular distance; float and double.
// Names are "<operation>/<scalar>/hamilton|eigen"; the ratio table at the end pairs them.
// The "points_break_even/*" family (hamilton only) compares, for small N, rotate() per point,
// the matrix path (R once, R p per point) and rotate_points_into, which switches between them;
// it is what rotation.hpp's comment on the break-even refers to.
//
// Run: bench_rotation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "bench_support.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/rotation.hpp"

namespace {

using hamilton::Quaternion;
using hamilton::bench::kInputs;
template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

template <class T>
std::vector<Eigen::Quaternion<T>> eigen_copies(const std::vector<Quaternion<T>>& qs) {
  std::vector<Eigen::Quaternion<T>> out;
  out.reserve(qs.size());
  for (const auto& q : qs) out.push_back(hamilton::to_eigen(q));
  return out;
}

template <class T>
std::vector<Mat3<T>> rotation_matrices() {
  std::vector<Mat3<T>> out;
  for (const auto& q : hamilton::bench::random_unit_quaternions<T>()) out.push_back(hamilton::to_rotation_matrix(q));
  return out;
}

/// Rotation matrices with a random drift of 1e-4 (float: 1e-3) per entry, for the nearest-rotation benchmark.
template <class T>
std::vector<Mat3<T>> drifted_matrices() {
  std::mt19937_64 rng(hamilton::bench::kSeed + 7);
  const double scale = sizeof(T) == sizeof(float) ? 1e-3 : 1e-4;
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Mat3<T>> out = rotation_matrices<T>();
  for (auto& m : out)
    for (int i = 0; i < 9; ++i) m(i) += static_cast<T>(u(rng));
  return out;
}

template <class T>
std::vector<T> random_angles() {
  std::mt19937_64 rng(hamilton::bench::kSeed + 3);
  std::uniform_real_distribution<double> u(-3.14159, 3.14159);
  std::vector<T> out(kInputs);
  for (auto& a : out) a = static_cast<T>(u(rng));
  return out;
}

template <class T>
std::vector<Vec3<T>> random_unit_vectors() {
  std::vector<Vec3<T>> out = hamilton::bench::random_vectors<T>();
  for (auto& v : out) v.normalize();
  return out;
}

// --- rotate one vector ---------------------------------------------------------------------

template <class T>
void rotate_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const auto vs = hamilton::bench::random_vectors<T>();
  hamilton::bench::cycle_inputs<Vec3<T>>(state,
                                         [&](std::size_t at) -> Vec3<T> { return hamilton::rotate(qs[at], vs[at]); });
}
template <class T>
void rotate_eigen(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  const auto vs = hamilton::bench::random_vectors<T>();
  hamilton::bench::cycle_inputs<Vec3<T>>(state, [&](std::size_t at) -> Vec3<T> { return qs[at] * vs[at]; });
}
// hamilton's rotate against what many users write instead: build the matrix, multiply.
template <class T>
void rotate_eigen_matrix(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  const auto vs = hamilton::bench::random_vectors<T>();
  hamilton::bench::cycle_inputs<Vec3<T>>(state,
                                         [&](std::size_t at) -> Vec3<T> { return qs[at].toRotationMatrix() * vs[at]; });
}

template <class T>
void rotate_inverse_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const auto vs = hamilton::bench::random_vectors<T>();
  hamilton::bench::cycle_inputs<Vec3<T>>(
      state, [&](std::size_t at) -> Vec3<T> { return hamilton::rotate_inverse(qs[at], vs[at]); });
}
template <class T>
void rotate_inverse_eigen(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  const auto vs = hamilton::bench::random_vectors<T>();
  hamilton::bench::cycle_inputs<Vec3<T>>(state, [&](std::size_t at) -> Vec3<T> { return qs[at].conjugate() * vs[at]; });
}

// --- rotate many points -------------------------------------------------------------------

constexpr Eigen::Index kManyPoints = 10000;

template <class T>
Eigen::Matrix<T, 3, Eigen::Dynamic> random_points(Eigen::Index n) {
  std::mt19937_64 rng(hamilton::bench::kSeed + 5);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  Eigen::Matrix<T, 3, Eigen::Dynamic> p(3, n);
  for (Eigen::Index i = 0; i < p.size(); ++i) p(i) = static_cast<T>(u(rng));
  return p;
}

// Time per call (all points); items/s counts points.
template <class T>
void points_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const auto p = random_points<T>(kManyPoints);
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, kManyPoints);
  hamilton::bench::cycle_inputs_into(state, out, [&](std::size_t at) { hamilton::rotate_points_into(qs[at], p, out); });
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kManyPoints);
}
template <class T>
void points_eigen(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  const auto p = random_points<T>(kManyPoints);
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, kManyPoints);
  hamilton::bench::cycle_inputs_into(state, out,
                                     [&](std::size_t at) { out.noalias() = qs[at].toRotationMatrix() * p; });
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kManyPoints);
}

// Break-even of the matrix path, for small N: rotate() per point, the matrix path written out
// (R once, then R p per point), and rotate_points_into, which picks between the two (N < 3:
// per point).
template <class T>
void break_even_rotate_loop(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const Eigen::Index n = state.range(0);
  const auto p = random_points<T>(n);
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, n);
  hamilton::bench::cycle_inputs_into(state, out, [&](std::size_t at) {
    const Quaternion<T>& q = qs[at];
    for (Eigen::Index k = 0; k < n; ++k) out.col(k) = hamilton::rotate(q, p.col(k));
  });
}
template <class T>
void break_even_matrix_path(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const Eigen::Index n = state.range(0);
  const auto p = random_points<T>(n);
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, n);
  hamilton::bench::cycle_inputs_into(state, out, [&](std::size_t at) {
    const Mat3<T> r = hamilton::to_rotation_matrix(qs[at]);
    for (Eigen::Index k = 0; k < n; ++k) out.col(k).noalias() = r * p.col(k);
  });
}
template <class T>
void break_even_rotate_points(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  const Eigen::Index n = state.range(0);
  const auto p = random_points<T>(n);
  Eigen::Matrix<T, 3, Eigen::Dynamic> out(3, n);
  hamilton::bench::cycle_inputs_into(state, out, [&](std::size_t at) { hamilton::rotate_points_into(qs[at], p, out); });
}

// --- matrices -------------------------------------------------------------------------------

template <class T>
void to_matrix_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  hamilton::bench::cycle_inputs<Mat3<T>>(
      state, [&](std::size_t at) -> Mat3<T> { return hamilton::to_rotation_matrix(qs[at]); });
}
template <class T>
void to_matrix_eigen(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  hamilton::bench::cycle_inputs<Mat3<T>>(state, [&](std::size_t at) -> Mat3<T> { return qs[at].toRotationMatrix(); });
}

template <class T>
void from_matrix_hamilton(benchmark::State& state) {
  const auto ms = rotation_matrices<T>();
  hamilton::bench::cycle_inputs<Quaternion<T>>(
      state, [&](std::size_t at) -> Quaternion<T> { return hamilton::from_rotation_matrix(ms[at]); });
}
template <class T>
void from_matrix_eigen(benchmark::State& state) {
  const auto ms = rotation_matrices<T>();
  hamilton::bench::cycle_inputs<Eigen::Quaternion<T>>(
      state, [&](std::size_t at) -> Eigen::Quaternion<T> { return Eigen::Quaternion<T>(ms[at]); });
}

// The Eigen a user would write for a drifted matrix: SVD, U Vᵀ (det fixed), then the quaternion.
template <class T>
void nearest_hamilton(benchmark::State& state) {
  const auto ms = drifted_matrices<T>();
  hamilton::bench::cycle_inputs<Quaternion<T>>(
      state, [&](std::size_t at) -> Quaternion<T> { return hamilton::nearest_rotation_quaternion(ms[at]); });
}
template <class T>
void nearest_eigen(benchmark::State& state) {
  const auto ms = drifted_matrices<T>();
  hamilton::bench::cycle_inputs<Eigen::Quaternion<T>>(state, [&](std::size_t at) -> Eigen::Quaternion<T> {
    const Eigen::JacobiSVD<Mat3<T>> svd(ms[at], Eigen::ComputeFullU | Eigen::ComputeFullV);
    Mat3<T> d = Mat3<T>::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < T(0) ? T(-1) : T(1);
    return Eigen::Quaternion<T>(Mat3<T>(svd.matrixU() * d * svd.matrixV().transpose()));
  });
}

// --- axis–angle -----------------------------------------------------------------------------

template <class T>
void from_axis_angle_hamilton(benchmark::State& state) {
  const auto axes = random_unit_vectors<T>();
  const auto angles = random_angles<T>();
  hamilton::bench::cycle_inputs<Quaternion<T>>(
      state, [&](std::size_t at) -> Quaternion<T> { return hamilton::from_axis_angle(axes[at], angles[at]); });
}
template <class T>
void from_axis_angle_eigen(benchmark::State& state) {
  const auto axes = random_unit_vectors<T>();
  const auto angles = random_angles<T>();
  hamilton::bench::cycle_inputs<Eigen::Quaternion<T>>(state, [&](std::size_t at) -> Eigen::Quaternion<T> {
    return Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angles[at], axes[at]));
  });
}

template <class T>
void to_axis_angle_hamilton(benchmark::State& state) {
  const auto qs = hamilton::bench::random_unit_quaternions<T>();
  hamilton::bench::cycle_inputs<hamilton::AxisAngle<T>>(
      state, [&](std::size_t at) -> hamilton::AxisAngle<T> { return hamilton::to_axis_angle(qs[at]); });
}
template <class T>
void to_axis_angle_eigen(benchmark::State& state) {
  const auto qs = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  hamilton::bench::cycle_inputs<Eigen::AngleAxis<T>>(
      state, [&](std::size_t at) -> Eigen::AngleAxis<T> { return Eigen::AngleAxis<T>(qs[at]); });
}

// --- two vectors, distance ------------------------------------------------------------------

template <class T>
void two_vectors_hamilton(benchmark::State& state) {
  const auto a = hamilton::bench::random_vectors<T>(1.0, hamilton::bench::kSeed + 11);
  const auto b = hamilton::bench::random_vectors<T>(1.0, hamilton::bench::kSeed + 12);
  hamilton::bench::cycle_inputs<Quaternion<T>>(
      state, [&](std::size_t at) -> Quaternion<T> { return hamilton::from_two_vectors(a[at], b[at]); });
}
template <class T>
void two_vectors_eigen(benchmark::State& state) {
  const auto a = hamilton::bench::random_vectors<T>(1.0, hamilton::bench::kSeed + 11);
  const auto b = hamilton::bench::random_vectors<T>(1.0, hamilton::bench::kSeed + 12);
  hamilton::bench::cycle_inputs<Eigen::Quaternion<T>>(state, [&](std::size_t at) -> Eigen::Quaternion<T> {
    return Eigen::Quaternion<T>::FromTwoVectors(a[at], b[at]);
  });
}

template <class T>
void distance_hamilton(benchmark::State& state) {
  const auto p = hamilton::bench::random_unit_quaternions<T>();
  const auto q = hamilton::bench::random_unit_quaternions<T>(hamilton::bench::kSeed + 9);
  hamilton::bench::cycle_inputs<T>(state,
                                   [&](std::size_t at) -> T { return hamilton::angular_distance(p[at], q[at]); });
}
template <class T>
void distance_eigen(benchmark::State& state) {
  const auto p = eigen_copies(hamilton::bench::random_unit_quaternions<T>());
  const auto q = eigen_copies(hamilton::bench::random_unit_quaternions<T>(hamilton::bench::kSeed + 9));
  hamilton::bench::cycle_inputs<T>(state, [&](std::size_t at) -> T { return p[at].angularDistance(q[at]); });
}

template <class T>
void register_all(const std::string& s) {
  using benchmark::RegisterBenchmark;
  RegisterBenchmark(("rotate/" + s + "/hamilton").c_str(), rotate_hamilton<T>);
  RegisterBenchmark(("rotate/" + s + "/eigen").c_str(), rotate_eigen<T>);
  RegisterBenchmark(("rotate_vs_eigen_matrix/" + s + "/hamilton").c_str(), rotate_hamilton<T>);
  RegisterBenchmark(("rotate_vs_eigen_matrix/" + s + "/eigen").c_str(), rotate_eigen_matrix<T>);
  RegisterBenchmark(("rotate_inverse/" + s + "/hamilton").c_str(), rotate_inverse_hamilton<T>);
  RegisterBenchmark(("rotate_inverse/" + s + "/eigen").c_str(), rotate_inverse_eigen<T>);
  RegisterBenchmark(("rotate_points_1e4/" + s + "/hamilton").c_str(), points_hamilton<T>);
  RegisterBenchmark(("rotate_points_1e4/" + s + "/eigen").c_str(), points_eigen<T>);
  RegisterBenchmark(("to_rotation_matrix/" + s + "/hamilton").c_str(), to_matrix_hamilton<T>);
  RegisterBenchmark(("to_rotation_matrix/" + s + "/eigen").c_str(), to_matrix_eigen<T>);
  RegisterBenchmark(("from_rotation_matrix/" + s + "/hamilton").c_str(), from_matrix_hamilton<T>);
  RegisterBenchmark(("from_rotation_matrix/" + s + "/eigen").c_str(), from_matrix_eigen<T>);
  RegisterBenchmark(("nearest_rotation_svd/" + s + "/hamilton").c_str(), nearest_hamilton<T>);
  RegisterBenchmark(("nearest_rotation_svd/" + s + "/eigen").c_str(), nearest_eigen<T>);
  RegisterBenchmark(("from_axis_angle/" + s + "/hamilton").c_str(), from_axis_angle_hamilton<T>);
  RegisterBenchmark(("from_axis_angle/" + s + "/eigen").c_str(), from_axis_angle_eigen<T>);
  RegisterBenchmark(("to_axis_angle/" + s + "/hamilton").c_str(), to_axis_angle_hamilton<T>);
  RegisterBenchmark(("to_axis_angle/" + s + "/eigen").c_str(), to_axis_angle_eigen<T>);
  RegisterBenchmark(("from_two_vectors/" + s + "/hamilton").c_str(), two_vectors_hamilton<T>);
  RegisterBenchmark(("from_two_vectors/" + s + "/eigen").c_str(), two_vectors_eigen<T>);
  RegisterBenchmark(("angular_distance/" + s + "/hamilton").c_str(), distance_hamilton<T>);
  RegisterBenchmark(("angular_distance/" + s + "/eigen").c_str(), distance_eigen<T>);
  for (const int n : {1, 2, 3, 4, 8, 16, 64}) {
    RegisterBenchmark(("points_break_even/" + s + "/rotate_loop").c_str(), break_even_rotate_loop<T>)->Arg(n);
    RegisterBenchmark(("points_break_even/" + s + "/matrix_path").c_str(), break_even_matrix_path<T>)->Arg(n);
    RegisterBenchmark(("points_break_even/" + s + "/rotate_points").c_str(), break_even_rotate_points<T>)->Arg(n);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all<float>("float");
  register_all<double>("double");
  return hamilton::bench::run_with_ratio_table(argc, argv);
}
