// RotationSpline against SciPy's RotationSpline (scipy.spatial.transform, 1.10.1) on the same
// keyframes. The numbers are in tests/data/scipy_rotation_spline_reference.inc, made once by
// scripts/scipy_rotation_spline_reference.py (no Python at test time; the script says how to
// regenerate). SciPy's quaternions are x y z w; the script stores them w x y z. SciPy's
// spline(t, 1) is the body-frame rate ω_b (the script checks it against differences of the
// attitudes: 1e-10 body, 0.07–0.3 rad/s nav) and spline(t, 2) its derivative ω̇_b.
// SciPy's end conditions are ω_b(t₀) = φ₀/Δ₀ and ω_b(tₙ₋₁) = φₙ₋₂/Δₙ₋₂: given_rates with those.
//
// Tolerances, in ε·S (S = max |ωᵢ|, |φᵢ|/Δᵢ) and ε·A (A = S/Δ_min + S²) as in
// test_rotation_spline.cpp: against SciPy run to convergence both sides are double
// implementations of the same equations, each within ≈ 8 ε of exact (the long-double checks
// there), SciPy's solve going through a banded LU with pivoting instead of block Thomas.
// Against SciPy's defaults (stop at 1e-9 relative or 10 iterations) the difference is SciPy's
// unfinished iteration, printed, not bounded by ε.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "error_in_eps.hpp"
#include "hamilton/hamilton.hpp"
#include "rotation_support.hpp"
#include "test_support.hpp"

namespace hamilton {
namespace {

/// The largest |component| of a vector (or vector expression), as a long double.
template <class V>
long double max_abs(const V& v) {
  return static_cast<long double>(v.cwiseAbs().maxCoeff());
}

#include "data/scipy_rotation_spline_reference.inc"

using LD = long double;
constexpr LD kEps = static_cast<LD>(std::numeric_limits<double>::epsilon());

struct Compared {
  LD attitude = 0, rate = 0, acceleration = 0;  // max over the evaluation times, in ε, ε·S, ε·A
};

Compared compare(const ScipyCase& c, const double (*ref)[10], RotationSplineEnds ends) {
  const std::size_t n = static_cast<std::size_t>(c.n_keys);
  std::vector<double> times(c.times, c.times + n);
  std::vector<Quaternion<double>> keys;
  for (std::size_t i = 0; i < n; ++i) keys.emplace_back(c.keys[i][0], c.keys[i][1], c.keys[i][2], c.keys[i][3]);
  // SciPy's end rates: the mean rates of the end segments.
  const Vector3<double> w0 = to_rotation_vector(keys[0].conjugate() * keys[1]) / (times[1] - times[0]);
  const Vector3<double> w1 = to_rotation_vector(keys[n - 2].conjugate() * keys[n - 1]) / (times[n - 1] - times[n - 2]);
  std::vector<RotationSplineKnot<double>> knots(n);
  const RotationSplineFit<double> fit = make_rotation_spline(times, keys, knots, ends, w0, w1);
  EXPECT_EQ(fit.status, RotationSplineStatus::ok) << c.name;
  LD S = 0, dt_min = 1e300L;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const LD dt = static_cast<LD>(times[i + 1] - times[i]);
    S = std::max({S, static_cast<LD>(knots[i].omega_b.norm()), static_cast<LD>(knots[i].phi.norm()) / dt});
    dt_min = std::min(dt_min, dt);
  }
  const LD A = S / dt_min + S * S;
  Compared r;
  for (int j = 0; j < c.n_eval; ++j) {
    const double t = c.eval[j];
    const Quaternion<double> q_ref(ref[j][0], ref[j][1], ref[j][2], ref[j][3]);
    const Vector3<double> w_ref(ref[j][4], ref[j][5], ref[j][6]), a_ref(ref[j][7], ref[j][8], ref[j][9]);
    const RotationSplineState<double> s = fit.spline.evaluate(t);
    r.attitude = std::max(r.attitude, test::sign_free_diff(s.attitude, q_ref) / kEps);
    r.rate = std::max(r.rate, static_cast<LD>(max_abs((s.omega_b - w_ref))) / (S * kEps));
    r.acceleration = std::max(r.acceleration, static_cast<LD>(max_abs((s.alpha_b - a_ref))) / (A * kEps));
  }
  return r;
}

TEST(RotationSplineScipy, MatchesConvergedScipy) {
  for (const ScipyCase& c : kScipyCases) {
    const Compared r = compare(c, c.converged, RotationSplineEnds::given_rates);
    std::printf("[ max err ] scipy %-10s (converged): attitude %7.2Lf eps, ω_b %7.2Lf eps·S, ω̇_b %7.2Lf eps·A\n", c.name,
                r.attitude, r.rate, r.acceleration);
    EXPECT_LE(r.attitude, 16.0L) << c.name;  // two evaluations of q_i ⊗ Exp(θ), each a few ε
    EXPECT_LE(r.rate, 24.0L) << c.name;      // two solves and evaluations, each ≤ 8–13 ε·S (test_rotation_spline)
    EXPECT_LE(r.acceleration, 24.0L) << c.name;
  }
}

TEST(RotationSplineScipy, ScipyDefaultsStopEarly) {
  for (const ScipyCase& c : kScipyCases) {
    const Compared conv = compare(c, c.converged, RotationSplineEnds::given_rates);
    const Compared dflt = compare(c, c.defaults, RotationSplineEnds::given_rates);
    std::printf("[ scipy     ] %-10s SciPy defaults vs hamilton: attitude %.3Le, ω_b %.3Le (rel. S), ω̇_b %.3Le (rel. A)\n",
                c.name, dflt.attitude * kEps, dflt.rate * kEps, dflt.acceleration * kEps);
    // The converged reference is at least as close as SciPy's default one (equal where its
    // default iteration already met 1e-9 relative early enough to reach ε).
    EXPECT_LE(conv.rate, dflt.rate + 1.0L) << c.name;
  }
}

TEST(RotationSplineScipy, NaturalEndsAreNotScipysEndConditions) {
  for (const ScipyCase& c : kScipyCases) {
    const Compared r = compare(c, c.converged, RotationSplineEnds::natural);
    std::printf("[ scipy     ] %-10s natural ends vs SciPy's end rates: ω_b differs by %.3Le (rel. S)\n", c.name,
                r.rate * kEps);
    EXPECT_GT(r.rate * kEps, 1e-6L) << c.name;  // a different spline: not SciPy's end conditions
  }
}

}  // namespace
}  // namespace hamilton
