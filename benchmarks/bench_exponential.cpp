// hamilton-bench: custom-main
//
// Rotation vectors, slerp/nlerp, exp/log/pow beside the Eigen code a user would otherwise write,
// in one binary on the same pre-generated inputs (1024 entries, cycled by a mask).
//   from_rotation_vector       vs Eigen::Quaterniond(AngleAxisd(|φ|, φ/|φ|)), |φ| up to π
//   from_rotation_vector_small the same at |φ| ≈ 1e-3 rad (a 1 kHz gyro step: the polynomial path)
//   to_rotation_vector         vs AngleAxisd(q), angle() * axis()
//   slerp                      vs Eigen::Quaternion::slerp, uniform pairs
//   slerp_near                 the same for pairs about 1e-3 rad apart (our series branch)
//   nlerp                      vs the normalised blend written with Eigen (sign flip, normalize)
// Without an Eigen equivalent (reported in ns, no pair): exp, log, pow (general quaternions) and
// slerp_pow, the constant-speed form a ⊗ pow(a* ⊗ c, t) that slerp's direct form replaces.
// Run: bench_exponential --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bench_support.hpp"
#include "hamilton/exponential.hpp"
#include "hamilton/interop.hpp"
#include "hamilton/interpolation.hpp"

namespace hamilton::bench {
namespace {

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

template <class T>
std::vector<Eigen::Quaternion<T>> as_eigen(const std::vector<Quaternion<T>>& qs) {
  std::vector<Eigen::Quaternion<T>> out;
  out.reserve(qs.size());
  for (const auto& q : qs) out.push_back(to_eigen(q));
  return out;
}

/// Interpolation parameters uniform in [0, 1].
template <class T>
std::vector<T> random_parameters() {
  std::mt19937_64 rng(kSeed + 2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<T> out(kInputs);
  for (auto& t : out) t = static_cast<T>(u(rng));
  return out;
}

/// Second ends about 1e-3 rad (rotation angle) from the first ones.
template <class T>
std::vector<Quaternion<T>> nearby(const std::vector<Quaternion<T>>& qs) {
  const auto steps = random_vectors<T>(1e-3 / 1.7, kSeed + 3);
  std::vector<Quaternion<T>> out;
  out.reserve(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) out.push_back((qs[i] * from_rotation_vector(steps[i])).normalized());
  return out;
}

// --- rotation vectors ------------------------------------------------------------------------

template <class T>
void from_rotation_vector_hamilton(benchmark::State& state, double scale) {
  const auto phis = random_vectors<T>(scale);
  cycle_inputs<const Quaternion<T>>(state,
                                    [&](std::size_t k) -> Quaternion<T> { return from_rotation_vector(phis[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void from_rotation_vector_eigen(benchmark::State& state, double scale) {
  const auto phis = random_vectors<T>(scale);
  cycle_inputs<const Eigen::Quaternion<T>>(state, [&](std::size_t k) -> Eigen::Quaternion<T> {
    const V3<T>& phi = phis[k];
    const T angle = phi.norm();
    return Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angle, phi / angle));
  });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void to_rotation_vector_hamilton(benchmark::State& state) {
  const auto qs = random_unit_quaternions<T>();
  cycle_inputs<const V3<T>>(state, [&](std::size_t k) -> V3<T> { return to_rotation_vector(qs[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void to_rotation_vector_eigen(benchmark::State& state) {
  const auto qs = as_eigen(random_unit_quaternions<T>());
  cycle_inputs<const V3<T>>(state, [&](std::size_t k) -> V3<T> {
    const Eigen::AngleAxis<T> aa(qs[k]);
    return aa.angle() * aa.axis();
  });
  state.SetItemsProcessed(state.iterations());
}

// --- interpolation -----------------------------------------------------------------------------

template <class T>
void slerp_hamilton(benchmark::State& state, bool near) {
  const auto as = random_unit_quaternions<T>();
  const auto bs = near ? nearby(as) : random_unit_quaternions<T>(kSeed + 7);
  const auto ts = random_parameters<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> { return slerp(as[k], bs[k], ts[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void slerp_eigen(benchmark::State& state, bool near) {
  const auto as = random_unit_quaternions<T>();
  const auto ae = as_eigen(as);
  const auto be = as_eigen(near ? nearby(as) : random_unit_quaternions<T>(kSeed + 7));
  const auto ts = random_parameters<T>();
  cycle_inputs<const Eigen::Quaternion<T>>(
      state, [&](std::size_t k) -> Eigen::Quaternion<T> { return ae[k].slerp(ts[k], be[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void slerp_pow_hamilton(benchmark::State& state) {
  const auto as = random_unit_quaternions<T>();
  const auto bs = random_unit_quaternions<T>(kSeed + 7);
  const auto ts = random_parameters<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> {
    const Quaternion<T>& a = as[k];
    const Quaternion<T> c = a.dot(bs[k]) < T(0) ? Quaternion<T>(-bs[k]) : bs[k];
    return a * pow(a.conjugate() * c, ts[k]);
  });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void nlerp_hamilton(benchmark::State& state) {
  const auto as = random_unit_quaternions<T>();
  const auto bs = random_unit_quaternions<T>(kSeed + 7);
  const auto ts = random_parameters<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> { return nlerp(as[k], bs[k], ts[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void nlerp_eigen(benchmark::State& state) {
  const auto ae = as_eigen(random_unit_quaternions<T>());
  const auto be = as_eigen(random_unit_quaternions<T>(kSeed + 7));
  const auto ts = random_parameters<T>();
  cycle_inputs<Eigen::Quaternion<T>>(state, [&](std::size_t k) -> Eigen::Quaternion<T> {
    const T t = ts[k];
    const T tb = ae[k].dot(be[k]) < T(0) ? T(-t) : t;
    Eigen::Quaternion<T> q(ae[k].coeffs() * (T(1) - t) + be[k].coeffs() * tb);
    q.normalize();
    return q;
  });
  state.SetItemsProcessed(state.iterations());
}

// --- exp, log, pow (no Eigen equivalent) ---------------------------------------------------------

template <class T>
void exp_hamilton(benchmark::State& state) {
  const auto qs = random_quaternions<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> { return exp(qs[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void log_hamilton(benchmark::State& state) {
  const auto qs = random_quaternions<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> { return log(qs[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void pow_hamilton(benchmark::State& state) {
  const auto qs = random_unit_quaternions<T>();
  const auto ts = random_parameters<T>();
  cycle_inputs<const Quaternion<T>>(state, [&](std::size_t k) -> Quaternion<T> { return pow(qs[k], ts[k]); });
  state.SetItemsProcessed(state.iterations());
}

template <class T>
void register_all(const std::string& scalar) {
  auto name = [&](const char* op, const char* impl) { return std::string(op) + "/" + scalar + "/" + impl; };
  benchmark::RegisterBenchmark(name("from_rotation_vector", "hamilton").c_str(), from_rotation_vector_hamilton<T>, 1.8);
  benchmark::RegisterBenchmark(name("from_rotation_vector", "eigen").c_str(), from_rotation_vector_eigen<T>, 1.8);
  benchmark::RegisterBenchmark(name("from_rotation_vector_small", "hamilton").c_str(), from_rotation_vector_hamilton<T>,
                               1e-3);
  benchmark::RegisterBenchmark(name("from_rotation_vector_small", "eigen").c_str(), from_rotation_vector_eigen<T>,
                               1e-3);
  benchmark::RegisterBenchmark(name("to_rotation_vector", "hamilton").c_str(), to_rotation_vector_hamilton<T>);
  benchmark::RegisterBenchmark(name("to_rotation_vector", "eigen").c_str(), to_rotation_vector_eigen<T>);
  benchmark::RegisterBenchmark(name("slerp", "hamilton").c_str(), slerp_hamilton<T>, false);
  benchmark::RegisterBenchmark(name("slerp", "eigen").c_str(), slerp_eigen<T>, false);
  benchmark::RegisterBenchmark(name("slerp_near", "hamilton").c_str(), slerp_hamilton<T>, true);
  benchmark::RegisterBenchmark(name("slerp_near", "eigen").c_str(), slerp_eigen<T>, true);
  benchmark::RegisterBenchmark(name("nlerp", "hamilton").c_str(), nlerp_hamilton<T>);
  benchmark::RegisterBenchmark(name("nlerp", "eigen").c_str(), nlerp_eigen<T>);
  benchmark::RegisterBenchmark(name("slerp_pow", "hamilton").c_str(), slerp_pow_hamilton<T>);
  benchmark::RegisterBenchmark(name("exp", "hamilton").c_str(), exp_hamilton<T>);
  benchmark::RegisterBenchmark(name("log", "hamilton").c_str(), log_hamilton<T>);
  benchmark::RegisterBenchmark(name("pow", "hamilton").c_str(), pow_hamilton<T>);
}

}  // namespace
}  // namespace hamilton::bench

int main(int argc, char** argv) {
  hamilton::bench::register_all<float>("float");
  hamilton::bench::register_all<double>("double");
  return hamilton::bench::run_with_ratio_table(argc, argv);
}
