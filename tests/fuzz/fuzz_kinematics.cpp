// Fuzz target: kinematics.hpp, coning.hpp, quaternion_loop.hpp, attitude_batch.hpp,
// attitude_filter.hpp (rates and derivatives, coning corrections, the attitude loop, the batch of
// loops, the error-state filter).
#include <vector>

#include "fuzz_support.hpp"
#include "hamilton/attitude_batch.hpp"
#include "hamilton/attitude_filter.hpp"
#include "hamilton/coning.hpp"
#include "hamilton/kinematics.hpp"
#include "hamilton/quaternion_loop.hpp"

namespace hf = hamilton::fuzz;
using hamilton::Quaternion;

namespace {

template <class T>
void check_kinematics(hf::Bytes& b, hf::Mode m) {
  using V = Eigen::Matrix<T, 3, 1>;
  const bool is_f = sizeof(T) == 4;
  const Quaternion<T> q = hf::quaternion<T>(b, m);
  const V w = hf::vec3<T>(b, m);
  const T dt = m == hf::Mode::valid ? std::ldexp(T(1) + hf::unit_interval<T>(b), -int(b.u8() % 12)) : hf::scalar<T>(b, m);
  const std::uint8_t sel = b.u8();

  // q̇ = ½ q ⊗ (0, ω_b) and ½ (0, ω_n) ⊗ q, against the long-double product: 4ε |q||ω|.
  const Quaternion<T> qd = hamilton::derivative_from_body_rate(q, w);
  const Quaternion<T> qn = hamilton::derivative_from_nav_rate(q, w);
  if (hf::finite(q) && w.allFinite() && hf::finite(qd) && hf::finite(qn)) {
    const hf::LD sc = hf::ld(q).norm() * hf::ld(w).norm();
    // Away from T's underflow (products below min/ε lose relative accuracy) and overflow.
    if (sc > hf::LD(std::numeric_limits<T>::min()) / hf::eps<T>() && sc < hf::LD(std::numeric_limits<T>::max()) / 16) {
      const hf::Q4 wq(0, hf::LD(w.x()), hf::LD(w.y()), hf::LD(w.z()));
      const hf::LD e1 = (hf::ld(qd) - hf::ref_mul(hf::ld(q), wq) / 2).cwiseAbs().maxCoeff() / (sc * hf::eps<T>());
      const hf::LD e2 = (hf::ld(qn) - hf::ref_mul(wq, hf::ld(q)) / 2).cwiseAbs().maxCoeff() / (sc * hf::eps<T>());
      HAMILTON_FUZZ_CHECK(e1 <= 4 && e2 <= 4, "derivative_from_body_rate / _nav_rate", "1/2 q (x) w within 4 eps |q||w|",
                          "%Lg / %Lg eps", e1, e2);
      // L(q) p = q ⊗ p, R(q) p = p ⊗ q (w x y z order), exactly the same sums up to order: 4ε.
      const hf::Q4 pl = hf::ld(qd);
      const hf::LD e3 = ((hamilton::left_product_matrix(q).template cast<hf::LD>() * pl) - hf::ref_mul(hf::ld(q), pl)).cwiseAbs().maxCoeff();
      const hf::LD e4 = ((hamilton::right_product_matrix(q).template cast<hf::LD>() * pl) - hf::ref_mul(pl, hf::ld(q))).cwiseAbs().maxCoeff();
      HAMILTON_FUZZ_CHECK(e3 <= 4 * hf::eps<hf::LD>() * hf::ld(q).norm() * pl.norm() * 4 &&
                              e4 <= 4 * hf::eps<hf::LD>() * hf::ld(q).norm() * pl.norm() * 4,
                          "left_product_matrix / right_product_matrix", "L(q)p = q p, R(q)p = p q exactly (entries are +-q)",
                          "%Lg / %Lg", e3, e4);
    }
  }
  if (hf::any_nan(q) || (std::isnan(w.x()) || std::isnan(w.y()) || std::isnan(w.z()))) {
    HAMILTON_FUZZ_CHECK(hf::any_nan(qd) && hf::any_nan(qn), "derivative_from_body_rate / _nav_rate", "NaN propagates",
                        "finite derivative from NaN input");
  }
  // Coning corrections: the documented formulas, component for component (8ε of the largest term).
  const V a = hf::vec3<T>(b, m), c = hf::vec3<T>(b, m);
  if (a.allFinite() && c.allFinite() && w.allFinite()) {
    const hf::V3 al = hf::ld(a), cl = hf::ld(c), wl = hf::ld(w);
    const hf::V3 r1 = cl + al.cross(cl) / 12;
    const hf::V3 r2 = al + cl + al.cross(cl) * 2 / 3;
    const hf::V3 r3 = al + cl + wl + (al * 9 / 20 + cl * 27 / 20).cross(wl);
    const V g1 = hamilton::coning_one_plus_previous(a, c), g2 = hamilton::coning_two_sample(a, c),
            g3 = hamilton::coning_three_sample(a, c, w);
    const hf::LD big = std::max<hf::LD>({al.norm(), cl.norm(), wl.norm()});
    const hf::LD sc = std::max<hf::LD>(big, big * big);
    if (sc > hf::LD(std::numeric_limits<T>::min()) / hf::eps<T>() && sc < hf::LD(std::numeric_limits<T>::max()) / 16 && g1.allFinite() && g2.allFinite() && g3.allFinite()) {
      const hf::LD e1 = (hf::ld(g1) - r1).cwiseAbs().maxCoeff() / (sc * hf::eps<T>());
      const hf::LD e2 = (hf::ld(g2) - r2).cwiseAbs().maxCoeff() / (sc * hf::eps<T>());
      const hf::LD e3 = (hf::ld(g3) - r3).cwiseAbs().maxCoeff() / (sc * hf::eps<T>());
      HAMILTON_FUZZ_CHECK(e1 <= 8 && e2 <= 8 && e3 <= 8, "coning_one_plus_previous / two_sample / three_sample",
                          "the documented formulas within 8 eps max(|x|, |x|^2)", "%Lg / %Lg / %Lg eps", e1, e2, e3);
    }
  }

  // AttitudeLoop: every update; exact renormalisation every step here, so | |q| − 1 | stays at
  // rounding (4ε); update_rate = q ⊗ Exp(ω dt) against the long-double formula (16ε: the step's
  // few ε plus the renormalisation).
  const Quaternion<T> q0 = hf::unit_quaternion<T>(b);
  hamilton::AttitudeLoop<T> loop(q0, hamilton::RenormalizationPolicy{hamilton::Renormalization::exact, 1});
  const V phi = w * dt;
  switch (sel % 7) {
    case 0: loop.update_rate(w, dt); break;
    case 1: loop.update_nav_rate(w, dt); break;
    case 2: loop.update_rate_first_order(w, dt); break;
    case 3: loop.update_increment(phi); break;
    case 4: loop.update_increments(phi, a); break;
    case 5: loop.update_increments(phi, a, c); break;
    default: loop.update_rotation_vector(phi); break;
  }
  const bool inputs_finite = w.allFinite() && std::isfinite(dt) && a.allFinite() && c.allFinite() && phi.allFinite();
  if (!inputs_finite && (sel % 7 == 0 || sel % 7 == 3 || sel % 7 == 6)) {
    // a NaN/Inf rate or increment makes the attitude NaN from then on (README Bad input)
    if (!phi.allFinite()) {
      HAMILTON_FUZZ_CHECK(!loop.healthy(), "AttitudeLoop::update_*", "NaN/Inf input: healthy() false", "still healthy");
      loop.update_rate(V::Zero().eval(), T(1));
      HAMILTON_FUZZ_CHECK(!loop.healthy(), "AttitudeLoop", "NaN from then on", "recovered without reset");
      loop.reset();
      HAMILTON_FUZZ_CHECK(loop.healthy() && loop.attitude().w() == T(1) && loop.attitude().x() == T(0),
                          "AttitudeLoop::reset()", "healthy identity", "not");
    }
  }
  if (m == hf::Mode::valid) {
    const hf::LD ue = hf::unit_error_eps(loop.attitude());
    hf::record(is_f ? "AttitudeLoop | |q| - 1 | float" : "AttitudeLoop | |q| - 1 | double", ue);
    HAMILTON_FUZZ_CHECK(loop.healthy() && ue <= 4, "AttitudeLoop::update_* (exact policy)", "unit within 4 eps",
                        "update %d: %Lg eps", int(sel % 7), ue);
    if (sel % 7 == 0 || sel % 7 == 6) {
      const hf::Q4 ref = hf::ref_mul(hf::ld(q0), hf::ref_exp_half(hf::ld(phi)));
      // Per unit of max(1, θ): sin/cos of θ/2 inherit θ's relative rounding as an absolute ε·θ/2.
      const hf::LD e = hf::quat_error_eps(loop.attitude(), ref / ref.norm()) / std::max<hf::LD>(1, hf::ld(phi).norm());
      hf::record(is_f ? "AttitudeLoop::update_rate float" : "AttitudeLoop::update_rate double", e);
      HAMILTON_FUZZ_CHECK(e <= 16, "AttitudeLoop::update_rate / update_rotation_vector",
                          "q (x) Exp(w dt) within 16 eps max(1, theta)", "%Lg eps", e);
    }
  }

  // AttitudeBatch: each lane takes AttitudeLoop's step (default policy), "to a few ε"; a NaN lane
  // stays NaN and leaves the others alone.
  {
    constexpr std::size_t n = 5;
    hamilton::AttitudeBatch<T> batch(n, q0);
    hamilton::AttitudeLoop<T> ref[n] = {hamilton::AttitudeLoop<T>(q0), hamilton::AttitudeLoop<T>(q0),
                                        hamilton::AttitudeLoop<T>(q0), hamilton::AttitudeLoop<T>(q0),
                                        hamilton::AttitudeLoop<T>(q0)};
    T wx[n], wy[n], wz[n];
    const bool increments = (sel & 0x80u) != 0;
    const int steps = 1 + (sel >> 3) % 10;  // crosses the every-8 renormalisation
    const std::size_t bad = (sel >> 4) % n;
    for (int s = 0; s < steps; ++s) {
      for (std::size_t i = 0; i < n; ++i) {
        const V wi = i == bad ? w : V(w * T(int(i) + 1) / T(n));
        wx[i] = wi.x(), wy[i] = wi.y(), wz[i] = wi.z();
        if (increments) {
          ref[i].update_increment(V(wi * dt));
        } else {
          ref[i].update_rate(wi, dt);
        }
      }
      if (increments) {
        T dx[n], dy[n], dz[n];
        for (std::size_t i = 0; i < n; ++i) dx[i] = wx[i] * dt, dy[i] = wy[i] * dt, dz[i] = wz[i] * dt;
        batch.update_increments(dx, dy, dz);
      } else {
        batch.update_rates(wx, wy, wz, dt);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Quaternion<T> bq = batch.attitude(i), lq = ref[i].attitude();
      if (!hf::finite(lq)) {
        HAMILTON_FUZZ_CHECK(!hf::finite(bq), "AttitudeBatch::update_*", "NaN/Inf input: that attitude NaN (as AttitudeLoop)",
                            "lane %zu finite", i);
        continue;
      }
      HAMILTON_FUZZ_CHECK(hf::finite(bq), "AttitudeBatch::update_*", "finite where AttitudeLoop is finite",
                          "lane %zu (bad lane %zu) is not finite", i, bad);
      if (m == hf::Mode::valid) {
        const hf::LD e = (hf::ld(bq) - hf::ld(lq)).cwiseAbs().maxCoeff() / hf::eps<T>();
        hf::record(is_f ? "AttitudeBatch vs AttitudeLoop float" : "AttitudeBatch vs AttitudeLoop double", e);
        HAMILTON_FUZZ_CHECK(e <= 4 * steps, "AttitudeBatch::update_*", "AttitudeLoop's result to a few eps per step",
                            "lane %zu: %Lg eps after %d steps", i, e, steps);
      }
    }
  }

  // AttitudeFilter: propagate, then a direction update; bad measurements are rejected with the
  // documented status and leave the state bit for bit unchanged.
  {
    using F = hamilton::AttitudeFilter<T>;
    hamilton::GyroNoise<T> noise;
    noise.angle_random_walk = T(1e-3);
    noise.bias_random_walk = T(1e-5);
    F f(q0, F::diagonal_covariance(T(0.1), T(0.01)), noise);
    if (m == hf::Mode::valid) f.propagate(w, dt);
    const V meas = hf::vec3<T>(b, m), refn = hf::vec3<T>(b, m);
    const T sigma = m == hf::Mode::valid ? T(0.05) : hf::scalar<T>(b, m);
    const Quaternion<T> before_q = f.attitude();
    const typename F::StateMatrix before_p = f.covariance();
    const V before_b = f.bias();
    const hamilton::UpdateResult<T> r = f.update_direction(meas, refn, sigma);
    // Documented precedence: non_finite (NaN/Inf in a vector or in σ itself), zero_vector (exactly
    // zero), then not_positive_definite (σ <= 0, or σ² not a positive normal number).
    const bool nonfinite = !meas.allFinite() || !refn.allFinite() || !std::isfinite(sigma);
    const bool zero = (meas.array() == T(0)).all() || (refn.array() == T(0)).all();
    const T s2 = sigma * sigma;
    const bool sigma_valid = sigma > T(0) && s2 >= std::numeric_limits<T>::min() && s2 <= std::numeric_limits<T>::max();
    if (nonfinite) {
      HAMILTON_FUZZ_CHECK(r.status == hamilton::UpdateStatus::non_finite, "AttitudeFilter::update_direction",
                          "NaN/Inf argument -> non_finite", "status %d", int(r.status));
    } else if (zero) {
      HAMILTON_FUZZ_CHECK(r.status == hamilton::UpdateStatus::zero_vector, "AttitudeFilter::update_direction",
                          "exactly zero vector -> zero_vector", "status %d", int(r.status));
    } else if (!sigma_valid) {
      HAMILTON_FUZZ_CHECK(r.status == hamilton::UpdateStatus::not_positive_definite, "AttitudeFilter::update_direction",
                          "sigma <= 0 or sigma^2 not normal -> not_positive_definite", "status %d", int(r.status));
    }
    if (r.status != hamilton::UpdateStatus::ok) {
      const Quaternion<T> aq = f.attitude();
      const typename F::StateMatrix ap = f.covariance();
      const V ab = f.bias();
      HAMILTON_FUZZ_CHECK(std::memcmp(&aq, &before_q, sizeof aq) == 0 && std::memcmp(ap.data(), before_p.data(), sizeof(T) * 36) == 0 &&
                              std::memcmp(ab.data(), before_b.data(), sizeof(T) * 3) == 0,
                          "AttitudeFilter::update_direction", "rejected update: state unchanged", "status %d changed the state",
                          int(r.status));
    } else if (m == hf::Mode::valid) {
      const typename F::StateMatrix p = f.covariance();
      const hf::LD ue = hf::unit_error_eps(f.attitude());
      HAMILTON_FUZZ_CHECK(ue <= 4 && p == p.transpose() && (p.diagonal().array() > T(0)).all() && r.nis >= T(0),
                          "AttitudeFilter::update_direction", "unit attitude, symmetric P with positive diagonal, NIS >= 0",
                          "| |q| - 1 | %Lg eps, nis %a", ue, double(r.nis));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hf::run(data, size, [](hf::Bytes& b, hf::Mode m, auto tag) { check_kinematics<decltype(tag)>(b, m); });
}
