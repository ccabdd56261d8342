#!/usr/bin/python3
"""SciPy's RotationSpline.__call__ per sample, for docs/performance.md beside bench_trajectory.

    /usr/bin/python3 scripts/bench_scipy_rotation_spline.py
16 keys with unequal spacing (0.2-2 s) and steps up to 1.5 rad, as bench_trajectory (not the same
random numbers), 1024 random times; per sample: one call per time (scalar t), and one call for
all 1024 times (vectorised), each for order 0 (Rotation), 1 (rate) and 2 (acceleration).
Best of 5 timeit repeats.
"""
import timeit

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline

rng = np.random.default_rng(20261213)
times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.2, 2.0, 15))])
steps = rng.uniform(-0.85, 0.85, size=(16, 3))
r = Rotation.identity()
quats = []
for s in steps:
    quats.append(r.as_quat())
    r = r * Rotation.from_rotvec(s)
spline = RotationSpline(times, Rotation.from_quat(np.array(quats)))
samples = rng.uniform(times[0], times[-1], 1024)
print("SciPy %s, NumPy %s" % (scipy.__version__, np.__version__))
build = min(timeit.repeat(lambda: RotationSpline(times, Rotation.from_quat(np.array(quats))), number=20, repeat=5)) / 20
print("build 16 keys: %.1f us" % (build * 1e6))
for order in (0, 1, 2):
    scalar = min(timeit.repeat(lambda: [spline(t, order) for t in samples[:256]], number=1, repeat=5)) / 256
    vector = min(timeit.repeat(lambda: spline(samples, order), number=10, repeat=5)) / (10 * len(samples))
    print("order %d: scalar call %.0f ns per sample, vectorised (1024 times per call) %.0f ns per sample" %
          (order, scalar * 1e9, vector * 1e9))
