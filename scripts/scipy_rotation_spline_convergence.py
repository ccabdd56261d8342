#!/usr/bin/python3
"""How far SciPy's RotationSpline stops from its own converged solution (docs/trajectories.md).

    /usr/bin/python3 scripts/scipy_rotation_spline_convergence.py
50 random sets of 8 keys (spacing 0.2-2 s, steps up to 2.5 rad): spline(t, 1) with SciPy's
defaults (TOL = 1e-9, MAX_ITER = 10) against TOL = 1e-15, MAX_ITER = 400, at 200 times.
"""
import numpy as np
from scipy.spatial.transform import Rotation, RotationSpline
rng = np.random.RandomState(5)
worst = []
for c in range(50):
    n = 8
    times = np.cumsum(np.concatenate([[0.0], rng.uniform(0.2, 2.0, n - 1)]))
    axes = rng.normal(size=(n, 3)); axes /= np.linalg.norm(axes, axis=1)[:, None]
    steps = axes * rng.uniform(0, 2.5, n)[:, None]
    r = Rotation.identity(); q = []
    for s in steps:
        q.append(r.as_quat()); r = r * Rotation.from_rotvec(s)
    rots = Rotation.from_quat(np.array(q))
    ts = np.linspace(times[0], times[-1], 200)
    RotationSpline.TOL, RotationSpline.MAX_ITER = 1e-9, 10
    a = RotationSpline(times, rots)(ts, 1)
    RotationSpline.TOL, RotationSpline.MAX_ITER = 1e-15, 400
    b = RotationSpline(times, rots)(ts, 1)
    worst.append(np.abs(a - b).max() / np.abs(b).max())
print("SciPy defaults vs converged, steps up to 2.5 rad, 50 sets of 8 keys: median %.2e, max %.2e (relative to max |w|)" % (np.median(worst), np.max(worst)))
