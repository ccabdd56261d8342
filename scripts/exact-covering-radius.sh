#!/usr/bin/env bash
# Exact covering radii of hamilton's rotation sets, to check the figures of docs/sampling.md,
# and the error of the probe estimate covering_radius() against them.
#   bash scripts/exact-covering-radius.sh      (needs g++, Eigen and Debian's python3-scipy, python3-mpmath)
#
# Method: the Voronoi vertices of a point set on S³ are the spherical circumcentres of the facets
# of the convex hull of the set (with the antipodes ±qᵢ, since q and −q are one rotation). Each
# facet's outward unit normal n is equidistant from its four vertices, n·v = −d, and no point
# lies beyond the facet's plane, so those vertices are n's nearest members. The covering radius
# in rotation angle is then 2 arccos(min over facets of −d) (qhull, via scipy.spatial.ConvexHull).
# The same script checks super_fibonacci at huge n against 50-digit values (mpmath).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
if ! "$py" -c 'import scipy, mpmath' 2>/dev/null; then
  echo "exact-covering-radius: needs python3-scipy and python3-mpmath (apt-get install python3-scipy python3-mpmath)" >&2
  exit 2
fi

cat >"$work/dump.cpp" <<'CPP'
// Writes the sets (one quaternion w x y z per line, 17 digits) and the probe estimates.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <hamilton/sampling.hpp>

namespace {
void write(const std::string& path, const std::vector<hamilton::Quaternion<double>>& set) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  for (const auto& q : set) std::fprintf(f, "%.17g %.17g %.17g %.17g\n", q.w(), q.x(), q.y(), q.z());
  std::fclose(f);
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  for (std::size_t n : {100u, 1000u, 10000u}) write(dir + "/super_fibonacci_" + std::to_string(n), hamilton::super_fibonacci_set<double>(n));
  for (int level : {0, 1, 2}) write(dir + "/hopf_grid_" + std::to_string(level), hamilton::hopf_grid_set<double>(level));
  // The probe estimate (10⁵ probes) for the same sets, seed 1, and for the icosahedral group over 20 seeds.
  std::FILE* f = std::fopen((dir + "/estimates").c_str(), "w");
  for (std::size_t n : {100u, 1000u, 10000u}) {
    std::mt19937_64 g(1);
    std::fprintf(f, "super_fibonacci_%zu %.9g\n", n, hamilton::covering_radius(hamilton::super_fibonacci_set<double>(n), 100000, g));
  }
  for (int level : {0, 1, 2}) {
    std::mt19937_64 g(1);
    std::fprintf(f, "hopf_grid_%d %.9g\n", level, hamilton::covering_radius(hamilton::hopf_grid_set<double>(level), 100000, g));
  }
  const auto ico = hamilton::icosahedral_group<double>();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 g(seed);
    std::fprintf(f, "icosahedral_seed_%u %.9g\n", seed, hamilton::covering_radius(ico, 100000, g));
  }
  std::fprintf(f, "icosahedral_exact %.17g\n", hamilton::group_covering_radius<double>(hamilton::RotationGroup::icosahedral));
  std::fclose(f);
  // super_fibonacci at the end of huge sets, for the 50-digit check.
  f = std::fopen((dir + "/huge").c_str(), "w");
  for (unsigned long long n : {1000000000ull, 1ull << 62}) {
    std::vector<unsigned long long> indices = {0ull, n / 3, n - 1};
    std::mt19937_64 pick(7);
    for (int k = 0; k < 40; ++k) indices.push_back(pick() % n);
    for (unsigned long long i : indices) {
      const auto qd = hamilton::super_fibonacci<double>(i, n);
      const auto qf = hamilton::super_fibonacci<float>(i, n);
      std::fprintf(f, "%llu %llu %.17g %.17g %.17g %.17g %.9g %.9g %.9g %.9g\n", i, n, qd.w(), qd.x(), qd.y(), qd.z(),
                   double(qf.w()), double(qf.x()), double(qf.y()), double(qf.z()));
    }
  }
  std::fclose(f);
}
CPP
g++ -std=c++17 -O2 -I"$root/include" $(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3) "$work/dump.cpp" -o "$work/dump"
"$work/dump" "$work"

"$py" - "$work" <<'PY'
import math, sys
import numpy as np
from scipy.spatial import ConvexHull
import mpmath as mp

work = sys.argv[1]
est = dict(line.split() for line in open(f"{work}/estimates"))

def volume_bound(n):  # n (ρ − sin ρ) = π: n balls of radius ρ must cover SO(3)'s volume (Haar measure π²)
    lo, hi = 0.0, math.pi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if n * (mid - math.sin(mid)) < math.pi else (lo, mid)
    return 0.5 * (lo + hi)

print(f"{'set':22s} {'N':>6s} {'exact':>8s} {'estimate':>9s} {'estimate low by':>16s} {'exact / bound':>14s}")
for name in ["super_fibonacci_100", "super_fibonacci_1000", "super_fibonacci_10000", "hopf_grid_0", "hopf_grid_1", "hopf_grid_2"]:
    q = np.loadtxt(f"{work}/{name}")
    pts = np.vstack([q, -q])
    hull = ConvexHull(pts)
    eq = hull.equations  # rows (n, d): n·x + d ≤ 0 inside, |n| = 1
    assert np.all(eq[:, -1] < 0), "the origin must be inside the hull"
    cos_half = np.min(-eq[:, -1])  # the circumcentre's cosine to its nearest member, over all facets
    exact = 2.0 * math.acos(min(1.0, cos_half))
    e = float(est[name])
    print(f"{name:22s} {len(q):6d} {exact:8.4f} {e:9.4f} {100 * (exact - e) / exact:15.2f}% {exact / volume_bound(len(q)):14.3f}")

ico = [float(v) for k, v in est.items() if k.startswith("icosahedral_seed_")]
exact = float(est["icosahedral_exact"])
low = [100 * (exact - v) / exact for v in ico]
print(f"icosahedral group, 10^5 probes, {len(ico)} seeds: estimate low by {min(low):.2f} % to {max(low):.2f} % (median {sorted(low)[len(low) // 2]:.2f} %)")

mp.mp.dps = 50
phi = mp.sqrt(2)
psi = mp.findroot(lambda x: x**4 - x - 4, 1.5337511687552)
worst = {"double": 0.0, "float": 0.0}
for line in open(f"{work}/huge"):
    v = line.split()
    i, n = int(v[0]), int(v[1])
    s = mp.mpf(i) + mp.mpf(1) / 2
    r, big_r = mp.sqrt(s / n), mp.sqrt(1 - s / n)
    a, b = 2 * mp.pi * s / phi, 2 * mp.pi * s / psi
    ref = [r * mp.sin(a), r * mp.cos(a), big_r * mp.sin(b), big_r * mp.cos(b)]
    if ref[0] < 0: ref = [-c for c in ref]
    for label, coeffs, eps in (("double", v[2:6], 2.0**-52), ("float", v[6:10], 2.0**-23)):
        err = max(abs(mp.mpf(c) - rc) for c, rc in zip(coeffs, ref)) / eps
        worst[label] = max(worst[label], float(err))
print(f"super_fibonacci at n = 1e9 and 2^62 (i = 0, n/3, n - 1 and 40 random), max coefficient error vs 50 digits: "
      f"double {worst['double']:.2f} eps, float {worst['float']:.2f} eps")
PY
