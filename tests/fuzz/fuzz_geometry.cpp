// Fuzz target: attitude_from_vectors.hpp, averaging.hpp, registration.hpp, sampling.hpp (attitude
// from observed directions, rotation averages, point-set registration, rotation sets).
#include <random>
#include <vector>

#include "fuzz_support.hpp"
#include "hamilton/attitude_from_vectors.hpp"
#include "hamilton/averaging.hpp"
#include "hamilton/registration.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/sampling.hpp"

namespace hf = hamilton::fuzz;
using hamilton::Quaternion;

namespace {

template <class T>
using Points = Eigen::Matrix<T, 3, Eigen::Dynamic>;

template <class T>
void check_geometry(hf::Bytes& b, hf::Mode m) {
  using V = Eigen::Matrix<T, 3, 1>;
  const bool is_f = sizeof(T) == 4;
  const Quaternion<T> q = hf::unit_quaternion<T>(b);  // the true rotation
  const hf::M3 rl = hf::ref_matrix(hf::ld(q) / hf::ld(q).norm());
  const int n = 2 + b.u8() % 5;
  Points<T> body(3, n), ref(3, n), src(3, n), dst(3, n);
  const V t = hf::vec3<T>(b, hf::Mode::valid);
  bool all_finite = true, any_zero = false;
  for (int i = 0; i < n; ++i) {
    const V v = hf::vec3<T>(b, m);
    body.col(i) = v;
    all_finite = all_finite && v.allFinite();
    // Exact-in-long-double images, rounded once: noise-free observations of q.
    ref.col(i) = (rl * hf::ld(v)).template cast<T>();
    src.col(i) = v;
    dst.col(i) = (rl * hf::ld(v) + hf::ld(t)).template cast<T>();
  }
  if (m != hf::Mode::valid && (b.u8() & 1u)) ref.col(n - 1) = hf::vec3<T>(b, m);  // arbitrary reference
  const bool ref_finite = ref.allFinite();
  // Documented: only an exactly zero observation or reference is rejected (any other finite
  // length is normalised after a power-of-two rescaling); a subnormal v can round to a zero image.
  for (int i = 0; i < n; ++i) {
    any_zero = any_zero || (body.col(i).array() == T(0)).all() || (ref.col(i).array() == T(0)).all();
  }

  // Wahba / q-method.
  const hamilton::AttitudeEstimate<T> est = hamilton::attitude_from_vectors(body, ref);
  if (!all_finite || !ref_finite) {
    HAMILTON_FUZZ_CHECK(est.status == hamilton::AttitudeStatus::non_finite && hf::all_nan(est.q_nb),
                        "attitude_from_vectors", "NaN/Inf -> non_finite, q_nb NaN", "status %d", int(est.status));
  } else if (est.status == hamilton::AttitudeStatus::ok || est.status == hamilton::AttitudeStatus::parallel_vectors) {
    HAMILTON_FUZZ_CHECK(!any_zero && hf::unit_error_eps(est.q_nb) <= 8 && est.q_nb.w() >= T(0),
                        "attitude_from_vectors", "unit q_nb, w >= 0 (zero vectors rejected)",
                        "status %d, | |q| - 1 | %Lg eps, w %a, zero vector %d", int(est.status),
                        hf::unit_error_eps(est.q_nb), double(est.q_nb.w()), int(any_zero));
  } else {
    HAMILTON_FUZZ_CHECK(hf::all_nan(est.q_nb), "attitude_from_vectors", "failure status: q_nb NaN", "status %d",
                        int(est.status));
  }
  if (any_zero && all_finite && ref_finite) {
    HAMILTON_FUZZ_CHECK(est.status == hamilton::AttitudeStatus::zero_vector, "attitude_from_vectors",
                        "exactly zero observation -> zero_vector", "status %d", int(est.status));
  }
  // Noise-free: q_nb = ±q where the problem is well determined. The eigenvector's error is
  // ~ε/gap: 32ε / relative_gap (the observations' own rounding is ~ε).
  if (m == hf::Mode::valid && est.ok()) {
    const hf::LD e = hf::quat_error_eps(est.q_nb, hf::ld(q)) * std::min<hf::LD>(1, hf::LD(est.relative_gap));
    hf::record(is_f ? "attitude_from_vectors x gap float" : "attitude_from_vectors x gap double", e);
    HAMILTON_FUZZ_CHECK(e <= 32, "attitude_from_vectors", "noise-free: +-q within 32 eps / relative_gap",
                        "%Lg eps x gap (gap %a, n %d)", e, double(est.relative_gap), n);
  }
  // TRIAD on the first two pairs: unit, canonical when ok; exact rotation of the first pair.
  {
    const hamilton::AttitudeEstimate<T> tr = hamilton::triad(V(body.col(0)), V(body.col(1)), V(ref.col(0)), V(ref.col(1)));
    if (tr.ok()) {
      HAMILTON_FUZZ_CHECK(hf::unit_error_eps(tr.q_nb) <= 8 && tr.q_nb.w() >= T(0), "triad", "unit, w >= 0",
                          "| |q| - 1 | %Lg eps", hf::unit_error_eps(tr.q_nb));
    } else {
      HAMILTON_FUZZ_CHECK(hf::all_nan(tr.q_nb) || tr.status == hamilton::AttitudeStatus::parallel_vectors, "triad",
                          "failure: q_nb NaN", "status %d", int(tr.status));
    }
  }

  // Averaging: n rotations near q (random signs), any failure reported with a NaN mean.
  {
    std::vector<Quaternion<T>> qs;
    for (int i = 0; i < n; ++i) {
      Quaternion<T> qi = m == hf::Mode::valid ? q : hf::quaternion<T>(b, m);
      if (b.u8() & 1u) qi = Quaternion<T>(-qi.w(), -qi.x(), -qi.y(), -qi.z());
      qs.push_back(qi);
    }
    const hamilton::QuaternionAverage<T> avg = hamilton::checked_average(qs);
    bool fin = true, zero = false;
    for (const auto& x : qs) {
      fin = fin && hf::finite(x);
      const T n2 = x.squared_norm();
      zero = zero || !(std::isfinite(n2) && n2 >= std::numeric_limits<T>::min());
    }
    if (!fin) {
      HAMILTON_FUZZ_CHECK(avg.status == hamilton::AverageStatus::non_finite && hf::all_nan(avg.mean), "checked_average",
                          "NaN/Inf -> non_finite, mean NaN", "status %d", int(avg.status));
    } else if (zero) {
      HAMILTON_FUZZ_CHECK(avg.status == hamilton::AverageStatus::zero_quaternion && hf::all_nan(avg.mean),
                          "checked_average", "zero / over-underflowing norm -> zero_quaternion, mean NaN", "status %d",
                          int(avg.status));
    } else if (avg.ok()) {
      HAMILTON_FUZZ_CHECK(hf::unit_error_eps(avg.mean) <= 8 && hf::is_canonical(avg.mean), "checked_average",
                          "unit mean, canonical sign", "| |q| - 1 | %Lg eps", hf::unit_error_eps(avg.mean));
    }
    if (m == hf::Mode::valid) {
      // n copies of ±q average to ±q (sign-invariant), a few ε.
      const hf::LD e = hf::quat_error_eps(avg.mean, hf::ld(q));
      hf::record(is_f ? "checked_average of +-q float" : "checked_average of +-q double", e);
      HAMILTON_FUZZ_CHECK(avg.ok() && e <= 16, "checked_average", "copies of +-q: +-q within 16 eps", "status %d, %Lg eps",
                          int(avg.status), e);
    }
  }

  // Registration: p_t = R p_s + t, noise-free. n < 3: too_few_points.
  {
    const hamilton::Registration<T> reg = hamilton::register_points(src, dst);
    if (!src.allFinite() || !dst.allFinite()) {
      HAMILTON_FUZZ_CHECK(reg.status == hamilton::RegistrationStatus::non_finite || n < 3, "register_points",
                          "NaN/Inf -> non_finite", "status %d", int(reg.status));
    }
    if (n < 3) {
      HAMILTON_FUZZ_CHECK(reg.status == hamilton::RegistrationStatus::too_few_points || reg.status == hamilton::RegistrationStatus::non_finite,
                          "register_points", "fewer than 3 points -> too_few_points", "status %d for %d points",
                          int(reg.status), n);
    }
    if (reg.ok() || reg.status == hamilton::RegistrationStatus::collinear_points) {
      HAMILTON_FUZZ_CHECK(hf::unit_error_eps(reg.rotation) <= 8 && reg.rotation.w() >= T(0) && reg.scale == T(1),
                          "register_points", "unit rotation, w >= 0, scale exactly 1", "status %d, | |q| - 1 | %Lg eps",
                          int(reg.status), hf::unit_error_eps(reg.rotation));
    } else if (reg.status != hamilton::RegistrationStatus::coincident_points) {
      HAMILTON_FUZZ_CHECK(hf::all_nan(reg.rotation), "register_points", "failure: fields NaN", "status %d",
                          int(reg.status));
    }
    if (m == hf::Mode::valid && reg.ok()) {
      const hf::LD e = hf::quat_error_eps(reg.rotation, hf::ld(q)) * std::min<hf::LD>(1, hf::LD(reg.relative_gap));
      hf::record(is_f ? "register_points x gap float" : "register_points x gap double", e);
      // Centroid subtraction costs relative accuracy when |t| ≫ spread: scale by (|t| + spread)/spread.
      hf::LD spread = 0;
      const hf::V3 c = src.template cast<hf::LD>().rowwise().mean();
      for (int i = 0; i < n; ++i) spread = std::max(spread, (hf::ld(src.col(i)) - c).norm());
      const hf::LD cond = (hf::ld(t).norm() + hf::LD(src.cwiseAbs().maxCoeff()) + spread) / spread;
      HAMILTON_FUZZ_CHECK(e <= 64 * cond, "register_points", "noise-free: +-q within 64 eps cond / relative_gap",
                          "%Lg eps x gap, cond %Lg", e, cond);
    }
  }

  // Sampling: every set member unit and canonical; bad indices all-NaN.
  {
    const std::uint64_t count = 1 + (b.u64() >> (b.u8() % 64));
    const std::uint64_t i = b.u64() % (count + 2);
    const Quaternion<T> sf = hamilton::super_fibonacci<T>(i, count);
    if (i < count && count <= hamilton::kSuperFibonacciMaxCount) {
      HAMILTON_FUZZ_CHECK(hf::unit_error_eps(sf) <= 8 && sf.w() >= T(0), "super_fibonacci(i, n)", "unit, w >= 0",
                          "i %llu n %llu: | |q| - 1 | %Lg eps, w %a", (unsigned long long)i, (unsigned long long)count,
                          hf::unit_error_eps(sf), double(sf.w()));
    } else {
      HAMILTON_FUZZ_CHECK(hf::all_nan(sf), "super_fibonacci(i, n)", "i >= n or n > 2^62: all-NaN", "i %llu n %llu",
                          (unsigned long long)i, (unsigned long long)count);
    }
    const int level = int(b.u8() % 24) - 2;
    const std::uint64_t hi = b.u64() >> (b.u8() % 64);
    const Quaternion<T> hg = hamilton::hopf_grid<T>(level, hi);
    const bool in_range = level >= 0 && level <= hamilton::kHopfGridMaxLevel && hi < hamilton::hopf_grid_size(level);
    if (in_range) {
      HAMILTON_FUZZ_CHECK(hf::unit_error_eps(hg) <= 8 && hg.w() >= T(0), "hopf_grid(level, i)", "unit, w >= 0",
                          "level %d i %llu", level, (unsigned long long)hi);
    } else {
      HAMILTON_FUZZ_CHECK(hf::all_nan(hg), "hopf_grid(level, i)", "out of range: all-NaN", "level %d i %llu", level,
                          (unsigned long long)hi);
    }
    std::mt19937_64 g(b.u64());
    const Quaternion<T> u = hamilton::uniform_random_rotation<T>(g);
    HAMILTON_FUZZ_CHECK(hf::unit_error_eps(u) <= 8 && u.w() >= T(0), "uniform_random_rotation", "unit, w >= 0",
                        "| |q| - 1 | %Lg eps", hf::unit_error_eps(u));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hf::run(data, size, [](hf::Bytes& b, hf::Mode m, auto tag) { check_geometry<decltype(tag)>(b, m); });
}
