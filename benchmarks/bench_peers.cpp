// hamilton-bench: custom-main
// hamilton beside Eigen's Geometry module and GLM, operation by operation, float and double,
// in the same binary on the same runtime-random inputs.
//
// Each cell is measured in two modes:
//   throughput  out[i] = op(in[i]) over 1024-entry input tables (independent iterations: the
//               compiler may overlap or vectorise them across elements);
//   latency     a dependent chain, each result feeding the next operation (q = q * d[i],
//               v = rotate(q[i], v), a = slerp(a, b[i], t[i]), the attitude update q ← f(q, ω[i]));
//               conversions whose output cannot feed their input take the next input plus
//               0 · (a component of the previous result that the next output depends on): one
//               multiply and one add more on every contender's chain.
// The contenders of a cell are run interleaved, in a rotating order, once per repetition;
// the ratio is hamilton / best peer *within the repetition* (paired), and the table prints its
// median and interquartile range over the repetitions beside each contender's median ns/op.
//
// Peers: Eigen's idioms (q1 * q2, q * v, toRotationMatrix, Quaternion(R), Quaternion(AngleAxis),
// AngleAxis(q), slerp, coeffs blend + normalized, normalized, inverse, conjugate) and GLM's
// (glm::quat = float, glm::dquat = double, constructed w, x, y, z; q * v, mat3_cast, quat_cast,
// angleAxis, angle·axis, slerp, normalize(mix), normalize, inverse, conjugate). The attitude
// update is AttitudeLoop::update_rate / integrate_exponential / integrate_first_order against
// (q * Quaternion(AngleAxis(n, φ/n))).normalized() and normalize(q * angleAxis(n, φ/n)), φ = ω dt.
//
// Run: bench_peers [--quick] [--reps N] [--passes N] [--filter SUBSTRING]
//   --quick: 15 repetitions of short passes (a CI smoke test, a few seconds).
// Built only when GLM is found (find_package(glm) or glm/glm.hpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "hamilton/interop.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/quaternion_loop.hpp"
#include "hamilton/rotation.hpp"

namespace {

using hamilton::Quaternion;
constexpr std::size_t kN = 1024;  // entries per input table (fits L1 for every table in use)

// Compiler barriers: the result is "used" and memory may have changed, so nothing is hoisted
// out of the timed passes and no pass is skipped. A chain's value is copied out (not its
// address taken: an address-taken local lives in memory, which would put a store and a reload
// on every contender's critical path, unlike the register-resident value of user code).
alignas(64) unsigned char g_sink[128];
template <class V>
inline void escape(const V& v) {
  static_assert(sizeof(V) <= sizeof(g_sink), "sink too small");
  std::memcpy(g_sink, &v, sizeof(V));
  asm volatile("" : : "r"(g_sink) : "memory");
}
template <class T>
inline void escape(std::vector<T>& v) {
  asm volatile("" : : "r"(v.data()) : "memory");
}

// ------------------------------------------------------------------------------------------
// Inputs: one set of random values, copied into each library's types.
template <class T>
using EQuat = Eigen::Quaternion<T>;
template <class T>
using EVec = Eigen::Matrix<T, 3, 1>;
template <class T>
using EMat = Eigen::Matrix<T, 3, 3>;
template <class T>
using GQuat = glm::qua<T, glm::defaultp>;
template <class T>
using GVec = glm::vec<3, T, glm::defaultp>;
template <class T>
using GMat = glm::mat<3, 3, T, glm::defaultp>;

template <class T>
GQuat<T> to_glm(const Quaternion<T>& q) {
  return GQuat<T>(q.w(), q.x(), q.y(), q.z());  // GLM 0.9.9: qua(w, x, y, z)
}
template <class T>
GVec<T> to_glm(const EVec<T>& v) {
  return GVec<T>(v.x(), v.y(), v.z());
}
template <class T>
GMat<T> to_glm(const EMat<T>& m) {
  GMat<T> g;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) g[c][r] = m(r, c);  // GLM is column-major: g[column][row]
  return g;
}

template <class T>
struct Data {
  std::vector<Quaternion<T>> a, b, raw;  // unit, unit, general (N(0,1) components)
  std::vector<EVec<T>> v, phi, omega;    // |v_i| ≤ √3; rotation vectors |φ| ≤ π; rates N(0,1) rad/s
  std::vector<EMat<T>> R;                // rotation matrices of a
  std::vector<T> t;                      // interpolation parameters in [0, 1]
  std::vector<EQuat<T>> ea, eb, eraw;
  std::vector<GQuat<T>> ga, gb, graw;
  std::vector<GVec<T>> gv, gphi, gomega;
  std::vector<GMat<T>> gR;
  T dt = T(1e-4);  // 10 kHz
  // outputs (throughput mode)
  std::vector<Quaternion<T>> out_q;
  std::vector<EQuat<T>> out_eq;
  std::vector<GQuat<T>> out_gq;
  std::vector<EVec<T>> out_v;
  std::vector<GVec<T>> out_gv;
  std::vector<EMat<T>> out_R;
  std::vector<GMat<T>> out_gR;
  std::vector<hamilton::AttitudeLoop<T>> loops;

  explicit Data(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    auto unit = [&] {
      for (;;) {
        const Quaternion<double> q(n(rng), n(rng), n(rng), n(rng));
        if (q.squared_norm() > 1e-6) return q.normalized().cast<T>();
      }
    };
    for (std::size_t i = 0; i < kN; ++i) {
      a.push_back(unit());
      b.push_back(unit());
      raw.push_back(Quaternion<double>(n(rng), n(rng), n(rng), n(rng)).cast<T>());
      v.push_back(Eigen::Vector3d(u(rng), u(rng), u(rng)).cast<T>());
      Eigen::Vector3d axis(n(rng), n(rng), n(rng));
      axis.normalize();
      phi.push_back((axis * (3.14159 * u01(rng))).cast<T>());
      omega.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)).cast<T>());
      R.push_back(hamilton::to_rotation_matrix(a.back()));
      t.push_back(static_cast<T>(u01(rng)));
    }
    for (std::size_t i = 0; i < kN; ++i) {
      ea.push_back(hamilton::to_eigen(a[i]));
      eb.push_back(hamilton::to_eigen(b[i]));
      eraw.push_back(hamilton::to_eigen(raw[i]));
      ga.push_back(to_glm(a[i]));
      gb.push_back(to_glm(b[i]));
      graw.push_back(to_glm(raw[i]));
      gv.push_back(to_glm(v[i]));
      gphi.push_back(to_glm(phi[i]));
      gomega.push_back(to_glm(omega[i]));
      gR.push_back(to_glm(R[i]));
    }
    out_q.resize(kN);
    out_eq.resize(kN);
    out_gq.resize(kN);
    out_v.resize(kN);
    out_gv.resize(kN);
    out_R.resize(kN);
    out_gR.resize(kN);
    loops.resize(kN);
  }
};

// ------------------------------------------------------------------------------------------
// Harness

using Kernel = std::function<void(int passes)>;  // one call = `passes` passes over kN inputs

// One call of a kernel = `passes` passes over the kN inputs. Throughput: body(i) writes out[i]
// for every input, then out escapes. Latency: step(x, i) updates x from the previous x and
// input i (a dependency chain started at `start` on every call), and x escapes after each pass.
template <class Out, class Body>
Kernel throughput(std::vector<Out>& out, Body body) {
  return [&out, body](int p) {
    for (; p > 0; --p) {
      for (std::size_t i = 0; i < kN; ++i) body(i);
      escape(out);
    }
  };
}
template <class X, class Step>
Kernel latency(X start, Step step) {
  return [start, step](int p) {
    X x = start;
    for (; p > 0; --p) {
      for (std::size_t i = 0; i < kN; ++i) step(x, i);
      escape(x);
    }
  };
}

struct Case {
  std::string op, type, mode;
  Kernel hamilton, eigen, glm;
};

double now_ns() {
  return static_cast<double>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

double time_per_op(const Kernel& k, int passes) {
  const double t0 = now_ns();
  k(passes);
  const double t1 = now_ns();
  return (t1 - t0) / (static_cast<double>(passes) * static_cast<double>(kN));
}

double quantile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  const double pos = p * static_cast<double>(x.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return x[lo] * (1.0 - f) + x[hi] * f;
}

struct Result {
  double h, e, g;            // median ns/op
  double r_med, r_q1, r_q3;  // paired ratio hamilton / best peer
  const char* best;
};

Result measure(const Case& c, int reps, int passes) {
  const Kernel* ks[3] = {&c.hamilton, &c.eigen, &c.glm};
  for (const Kernel* k : ks) (*k)(1);  // warm-up (caches, branch predictors, page faults)
  std::vector<double> t[3], ratio;
  int e_best = 0, g_best = 0;
  for (int r = 0; r < reps; ++r) {
    double x[3];
    for (int j = 0; j < 3; ++j) {
      const int k = (j + r) % 3;  // rotating order
      x[k] = time_per_op(*ks[k], passes);
    }
    for (int k = 0; k < 3; ++k) t[k].push_back(x[k]);
    const double best = std::min(x[1], x[2]);
    (x[1] <= x[2] ? e_best : g_best) += 1;
    ratio.push_back(x[0] / best);
  }
  return {quantile(t[0], 0.5),
          quantile(t[1], 0.5),
          quantile(t[2], 0.5),
          quantile(ratio, 0.5),
          quantile(ratio, 0.25),
          quantile(ratio, 0.75),
          e_best >= g_best ? "eigen" : "glm"};
}

// ------------------------------------------------------------------------------------------
// The cases

template <class T>
void add_cases(std::vector<Case>& cases, Data<T>& d, const char* type) {
  using std::sqrt;
  const T zero(0);
  auto add = [&](const char* op, const char* mode, Kernel h, Kernel e, Kernel g) {
    cases.push_back({op, type, mode, std::move(h), std::move(e), std::move(g)});
  };
  const auto TP = "throughput";
  const auto LAT = "latency";

  // --- product ---
  add("product", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = d.a[i] * d.b[i]; }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = d.ea[i] * d.eb[i]; }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = d.ga[i] * d.gb[i]; }));
  add("product", LAT, latency<Quaternion<T>>(d.a[0], [&d](Quaternion<T>& q, std::size_t i) { q = q * d.b[i]; }),
      latency<EQuat<T>>(d.ea[0], [&d](EQuat<T>& q, std::size_t i) { q = q * d.eb[i]; }),
      latency<GQuat<T>>(d.ga[0], [&d](GQuat<T>& q, std::size_t i) { q = q * d.gb[i]; }));

  // --- rotate ---
  add("rotate", TP, throughput(d.out_v, [&d](std::size_t i) { d.out_v[i] = hamilton::rotate(d.a[i], d.v[i]); }),
      throughput(d.out_v, [&d](std::size_t i) { d.out_v[i] = d.ea[i] * d.v[i]; }),
      throughput(d.out_gv, [&d](std::size_t i) { d.out_gv[i] = d.ga[i] * d.gv[i]; }));
  add("rotate", LAT, latency<EVec<T>>(d.v[0], [&d](EVec<T>& v, std::size_t i) { v = hamilton::rotate(d.a[i], v); }),
      latency<EVec<T>>(d.v[0], [&d](EVec<T>& v, std::size_t i) { v = d.ea[i] * v; }),
      latency<GVec<T>>(d.gv[0], [&d](GVec<T>& v, std::size_t i) { v = d.ga[i] * v; }));

  // --- to_rotation_matrix ---
  add("to_rotation_matrix", TP,
      throughput(d.out_R, [&d](std::size_t i) { d.out_R[i] = hamilton::to_rotation_matrix(d.a[i]); }),
      throughput(d.out_R, [&d](std::size_t i) { d.out_R[i] = d.ea[i].toRotationMatrix(); }),
      throughput(d.out_gR, [&d](std::size_t i) { d.out_gR[i] = glm::mat3_cast(d.ga[i]); }));
  add("to_rotation_matrix", LAT,
      latency<EMat<T>>(d.R[0],
                       [&d, zero](EMat<T>& R, std::size_t i) {
                         Quaternion<T> q = d.a[i];
                         q.w() += R(2, 1) * zero;
                         R = hamilton::to_rotation_matrix(q);
                       }),
      latency<EMat<T>>(d.R[0],
                       [&d, zero](EMat<T>& R, std::size_t i) {
                         EQuat<T> q = d.ea[i];
                         q.w() += R(2, 1) * zero;
                         R = q.toRotationMatrix();
                       }),
      latency<GMat<T>>(d.gR[0], [&d, zero](GMat<T>& R, std::size_t i) {
        GQuat<T> q = d.ga[i];
        q.w += R[1][2] * zero;
        R = glm::mat3_cast(q);
      }));

  // --- from_rotation_matrix ---
  add("from_rotation_matrix", TP,
      throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = hamilton::from_rotation_matrix(d.R[i]); }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = EQuat<T>(d.R[i]); }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = glm::quat_cast(d.gR[i]); }));
  add("from_rotation_matrix", LAT,
      latency<Quaternion<T>>(Quaternion<T>(),
                             [&d, zero](Quaternion<T>& q, std::size_t i) {
                               EMat<T> R = d.R[i];
                               R(0, 0) += q.x() * zero;
                               q = hamilton::from_rotation_matrix(R);
                             }),
      latency<EQuat<T>>(EQuat<T>::Identity(),
                        [&d, zero](EQuat<T>& q, std::size_t i) {
                          EMat<T> R = d.R[i];
                          R(0, 0) += q.x() * zero;
                          q = EQuat<T>(R);
                        }),
      latency<GQuat<T>>(GQuat<T>(T(1), T(0), T(0), T(0)), [&d, zero](GQuat<T>& q, std::size_t i) {
        GMat<T> R = d.gR[i];
        R[0][0] += q.x * zero;
        q = glm::quat_cast(R);
      }));

  // --- exp: rotation vector → quaternion (|φ| uniform in [0, π)) ---
  add("from_rotation_vector", TP,
      throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = hamilton::from_rotation_vector(d.phi[i]); }),
      throughput(d.out_eq,
                 [&d](std::size_t i) {
                   const T n = d.phi[i].norm();
                   d.out_eq[i] = EQuat<T>(Eigen::AngleAxis<T>(n, d.phi[i] / n));
                 }),
      throughput(d.out_gq, [&d](std::size_t i) {
        const T n = glm::length(d.gphi[i]);
        d.out_gq[i] = glm::angleAxis(n, d.gphi[i] / n);
      }));
  add("from_rotation_vector", LAT,
      latency<Quaternion<T>>(Quaternion<T>(),
                             [&d, zero](Quaternion<T>& q, std::size_t i) {
                               EVec<T> phi = d.phi[i];
                               phi.x() += q.x() * zero;
                               q = hamilton::from_rotation_vector(phi);
                             }),
      latency<EQuat<T>>(EQuat<T>::Identity(),
                        [&d, zero](EQuat<T>& q, std::size_t i) {
                          EVec<T> phi = d.phi[i];
                          phi.x() += q.x() * zero;
                          const T n = phi.norm();
                          q = EQuat<T>(Eigen::AngleAxis<T>(n, phi / n));
                        }),
      latency<GQuat<T>>(GQuat<T>(T(1), T(0), T(0), T(0)), [&d, zero](GQuat<T>& q, std::size_t i) {
        GVec<T> phi = d.gphi[i];
        phi.x += q.x * zero;
        const T n = glm::length(phi);
        q = glm::angleAxis(n, phi / n);
      }));

  // --- log: quaternion → rotation vector ---
  add("to_rotation_vector", TP,
      throughput(d.out_v, [&d](std::size_t i) { d.out_v[i] = hamilton::to_rotation_vector(d.a[i]); }),
      throughput(d.out_v,
                 [&d](std::size_t i) {
                   const Eigen::AngleAxis<T> aa(d.ea[i]);
                   d.out_v[i] = aa.angle() * aa.axis();
                 }),
      throughput(d.out_gv, [&d](std::size_t i) { d.out_gv[i] = glm::angle(d.ga[i]) * glm::axis(d.ga[i]); }));
  add("to_rotation_vector", LAT,
      latency<EVec<T>>(EVec<T>::Zero(),
                       [&d, zero](EVec<T>& v, std::size_t i) {
                         Quaternion<T> q = d.a[i];
                         q.w() += v.x() * zero;
                         v = hamilton::to_rotation_vector(q);
                       }),
      latency<EVec<T>>(EVec<T>::Zero(),
                       [&d, zero](EVec<T>& v, std::size_t i) {
                         EQuat<T> q = d.ea[i];
                         q.w() += v.x() * zero;
                         const Eigen::AngleAxis<T> aa(q);
                         v = aa.angle() * aa.axis();
                       }),
      latency<GVec<T>>(GVec<T>(T(0)), [&d, zero](GVec<T>& v, std::size_t i) {
        GQuat<T> q = d.ga[i];
        q.w += v.x * zero;
        v = glm::angle(q) * glm::axis(q);
      }));

  // --- slerp ---
  add("slerp", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = hamilton::slerp(d.a[i], d.b[i], d.t[i]); }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = d.ea[i].slerp(d.t[i], d.eb[i]); }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = glm::slerp(d.ga[i], d.gb[i], d.t[i]); }));
  add("slerp", LAT,
      latency<Quaternion<T>>(d.a[0], [&d](Quaternion<T>& q, std::size_t i) { q = hamilton::slerp(q, d.b[i], d.t[i]); }),
      latency<EQuat<T>>(d.ea[0], [&d](EQuat<T>& q, std::size_t i) { q = q.slerp(d.t[i], d.eb[i]); }),
      latency<GQuat<T>>(d.ga[0], [&d](GQuat<T>& q, std::size_t i) { q = glm::slerp(q, d.gb[i], d.t[i]); }));

  // --- nlerp (Eigen and GLM have none for quaternions: the blend + normalisation idiom) ---
  add("nlerp", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = hamilton::nlerp(d.a[i], d.b[i], d.t[i]); }),
      throughput(d.out_eq,
                 [&d](std::size_t i) {
                   const T t = d.t[i];
                   const T tb = d.ea[i].dot(d.eb[i]) < T(0) ? -t : t;
                   d.out_eq[i] = EQuat<T>(d.ea[i].coeffs() * (T(1) - t) + d.eb[i].coeffs() * tb).normalized();
                 }),
      throughput(d.out_gq, [&d](std::size_t i) {
        const T t = d.t[i];
        const T tb = glm::dot(d.ga[i], d.gb[i]) < T(0) ? -t : t;
        d.out_gq[i] = glm::normalize(d.ga[i] * (T(1) - t) + d.gb[i] * tb);
      }));
  add("nlerp", LAT,
      latency<Quaternion<T>>(d.a[0], [&d](Quaternion<T>& q, std::size_t i) { q = hamilton::nlerp(q, d.b[i], d.t[i]); }),
      latency<EQuat<T>>(d.ea[0],
                        [&d](EQuat<T>& q, std::size_t i) {
                          const T t = d.t[i];
                          const T tb = q.dot(d.eb[i]) < T(0) ? -t : t;
                          q = EQuat<T>(q.coeffs() * (T(1) - t) + d.eb[i].coeffs() * tb).normalized();
                        }),
      latency<GQuat<T>>(d.ga[0], [&d](GQuat<T>& q, std::size_t i) {
        const T t = d.t[i];
        const T tb = glm::dot(q, d.gb[i]) < T(0) ? -t : t;
        q = glm::normalize(q * (T(1) - t) + d.gb[i] * tb);
      }));

  // --- normalized, inverse, conjugate (general, non-unit inputs) ---
  add("normalized", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = d.raw[i].normalized(); }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = d.eraw[i].normalized(); }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = glm::normalize(d.graw[i]); }));
  add("normalized", LAT,
      latency<Quaternion<T>>(Quaternion<T>(),
                             [&d, zero](Quaternion<T>& q, std::size_t i) {
                               Quaternion<T> x = d.raw[i];
                               x.w() += q.x() * zero;
                               q = x.normalized();
                             }),
      latency<EQuat<T>>(EQuat<T>::Identity(),
                        [&d, zero](EQuat<T>& q, std::size_t i) {
                          EQuat<T> x = d.eraw[i];
                          x.w() += q.x() * zero;
                          q = x.normalized();
                        }),
      latency<GQuat<T>>(GQuat<T>(T(1), T(0), T(0), T(0)), [&d, zero](GQuat<T>& q, std::size_t i) {
        GQuat<T> x = d.graw[i];
        x.w += q.x * zero;
        q = glm::normalize(x);
      }));
  add("inverse", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = d.raw[i].inverse(); }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = d.eraw[i].inverse(); }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = glm::inverse(d.graw[i]); }));
  add("inverse", LAT,
      latency<Quaternion<T>>(Quaternion<T>(),
                             [&d, zero](Quaternion<T>& q, std::size_t i) {
                               Quaternion<T> x = d.raw[i];
                               x.w() += q.x() * zero;
                               q = x.inverse();
                             }),
      latency<EQuat<T>>(EQuat<T>::Identity(),
                        [&d, zero](EQuat<T>& q, std::size_t i) {
                          EQuat<T> x = d.eraw[i];
                          x.w() += q.x() * zero;
                          q = x.inverse();
                        }),
      latency<GQuat<T>>(GQuat<T>(T(1), T(0), T(0), T(0)), [&d, zero](GQuat<T>& q, std::size_t i) {
        GQuat<T> x = d.graw[i];
        x.w += q.x * zero;
        q = glm::inverse(x);
      }));
  add("conjugate", TP, throughput(d.out_q, [&d](std::size_t i) { d.out_q[i] = d.raw[i].conjugate(); }),
      throughput(d.out_eq, [&d](std::size_t i) { d.out_eq[i] = d.eraw[i].conjugate(); }),
      throughput(d.out_gq, [&d](std::size_t i) { d.out_gq[i] = glm::conjugate(d.graw[i]); }));
  add("conjugate", LAT,
      latency<Quaternion<T>>(Quaternion<T>(),
                             [&d, zero](Quaternion<T>& q, std::size_t i) {
                               Quaternion<T> x = d.raw[i];
                               x.x() += q.x() * zero;
                               q = x.conjugate();
                             }),
      latency<EQuat<T>>(EQuat<T>::Identity(),
                        [&d, zero](EQuat<T>& q, std::size_t i) {
                          EQuat<T> x = d.eraw[i];
                          x.x() += q.x() * zero;
                          q = x.conjugate();
                        }),
      latency<GQuat<T>>(GQuat<T>(T(1), T(0), T(0), T(0)), [&d, zero](GQuat<T>& q, std::size_t i) {
        GQuat<T> x = d.graw[i];
        x.x += q.x * zero;
        q = glm::conjugate(x);
      }));

  // --- the attitude update, φ = ω dt (gyro steps, |φ| ≈ 1.6e-4 rad) ---
  const Kernel eigen_tp = throughput(d.out_eq, [&d](std::size_t i) {
    const EVec<T> phi = d.omega[i] * d.dt;
    const T n = phi.norm();
    d.out_eq[i] = (d.ea[i] * EQuat<T>(Eigen::AngleAxis<T>(n, phi / n))).normalized();
  });
  const Kernel glm_tp = throughput(d.out_gq, [&d](std::size_t i) {
    const GVec<T> phi = d.gomega[i] * d.dt;
    const T n = glm::length(phi);
    d.out_gq[i] = glm::normalize(d.ga[i] * glm::angleAxis(n, phi / n));
  });
  const Kernel eigen_lat = latency<EQuat<T>>(d.ea[0], [&d](EQuat<T>& q, std::size_t i) {
    const EVec<T> phi = d.omega[i] * d.dt;
    const T n = phi.norm();
    q = (q * EQuat<T>(Eigen::AngleAxis<T>(n, phi / n))).normalized();
  });
  const Kernel glm_lat = latency<GQuat<T>>(d.ga[0], [&d](GQuat<T>& q, std::size_t i) {
    const GVec<T> phi = d.gomega[i] * d.dt;
    const T n = glm::length(phi);
    q = glm::normalize(q * glm::angleAxis(n, phi / n));
  });
  add("attitude update_rate", TP,
      throughput(d.loops, [&d](std::size_t i) { d.loops[i].update_rate(d.omega[i], d.dt); }), eigen_tp, glm_tp);
  add("attitude update_rate", LAT,
      latency<hamilton::AttitudeLoop<T>>(
          hamilton::AttitudeLoop<T>(d.a[0]),
          [&d](hamilton::AttitudeLoop<T>& loop, std::size_t i) { loop.update_rate(d.omega[i], d.dt); }),
      eigen_lat, glm_lat);
  add("attitude integrate_exponential", TP,
      throughput(d.out_q,
                 [&d](std::size_t i) { d.out_q[i] = hamilton::integrate_exponential(d.a[i], d.omega[i], d.dt); }),
      eigen_tp, glm_tp);
  add("attitude integrate_exponential", LAT,
      latency<Quaternion<T>>(
          d.a[0], [&d](Quaternion<T>& q, std::size_t i) { q = hamilton::integrate_exponential(q, d.omega[i], d.dt); }),
      eigen_lat, glm_lat);
  add("attitude integrate_first_order", TP,
      throughput(d.out_q,
                 [&d](std::size_t i) { d.out_q[i] = hamilton::integrate_first_order(d.a[i], d.omega[i], d.dt); }),
      eigen_tp, glm_tp);
  add("attitude integrate_first_order", LAT,
      latency<Quaternion<T>>(
          d.a[0], [&d](Quaternion<T>& q, std::size_t i) { q = hamilton::integrate_first_order(q, d.omega[i], d.dt); }),
      eigen_lat, glm_lat);
}

void print_flags() {
  std::printf("compiler: %s", __VERSION__);
#if defined(__clang__)
  std::printf(" (clang)");
#endif
#if defined(__AVX512F__)
  std::printf(" AVX-512F");
#endif
#if defined(__AVX2__)
  std::printf(" AVX2");
#endif
#if defined(__FMA__)
  std::printf(" FMA");
#endif
#if defined(__SSE2__)
  std::printf(" SSE2");
#endif
#if defined(HAMILTON_SIMD_FLOAT)
  std::printf("; HAMILTON_SIMD_FLOAT");
#endif
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 31, passes = 16;
  std::string filter;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      reps = 15;
      passes = 2;
    } else if (a == "--reps" && i + 1 < argc) {
      reps = std::max(3, std::atoi(argv[++i]));
    } else if (a == "--passes" && i + 1 < argc) {
      passes = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--filter" && i + 1 < argc) {
      filter = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--reps N] [--passes N] [--filter SUBSTRING]\n", argv[0]);
      return a == "--help" ? 0 : 2;
    }
  }
  Data<float> df(20261215u);
  Data<double> dd(20261215u);
  std::vector<Case> cases;
  add_cases(cases, df, "float");
  add_cases(cases, dd, "double");

  print_flags();
  std::printf(
      "%d repetitions x %d passes x %zu inputs; ns/op are medians; ratio = hamilton / best peer, paired per "
      "repetition: median [q1, q3]\n\n",
      reps, passes, kN);
  std::printf("%-32s %-6s %-10s %10s %10s %10s %8s %17s %5s\n", "operation", "type", "mode", "hamilton", "eigen", "glm",
              "ratio", "IQR", "best");
  double product_latency[2] = {0, 0}, update_latency[2] = {0, 0};
  int worst_count = 0;
  for (const Case& c : cases) {
    const std::string label = c.op + " " + c.type + " " + c.mode;
    if (!filter.empty() && label.find(filter) == std::string::npos) continue;
    const Result r = measure(c, reps, passes);
    const bool over = r.r_q1 > 1.0;  // slower than the best peer beyond the spread
    worst_count += over ? 1 : 0;
    std::printf("%-32s %-6s %-10s %10.2f %10.2f %10.2f %8.2f   [%5.2f, %5.2f] %5s%s\n", c.op.c_str(), c.type.c_str(),
                c.mode.c_str(), r.h, r.e, r.g, r.r_med, r.r_q1, r.r_q3, r.best, over ? "  >1" : "");
    const int k = c.type == "float" ? 0 : 1;
    if (c.mode == "latency" && c.op == "product") product_latency[k] = r.h;
    if (c.mode == "latency" && c.op == "attitude update_rate") update_latency[k] = r.h;
  }
  std::printf("\ncells slower than the best peer beyond the IQR (q1 > 1): %d\n", worst_count);
  for (int k = 0; k < 2; ++k) {
    if (product_latency[k] > 0 && update_latency[k] > 0)
      std::printf("AttitudeLoop::update_rate latency / hamilton product latency (%s): %.2f\n",
                  k == 0 ? "float" : "double", update_latency[k] / product_latency[k]);
  }
  return 0;
}
