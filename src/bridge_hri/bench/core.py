"""Editing speed: one apply + retime at 20, 1 000 and 100 000 waypoints."""

from __future__ import annotations

import time

import numpy as np

from bridge_hri.editing import DEFAULT, edit
from bridge_hri.files import load_scene
from bridge_hri.modification import LandmarkChange, Modification, WaypointChange
from bridge_hri.trajectory import Trajectory


def _resampled(n: int) -> Trajectory:
    """The bathing path densified (or thinned) to ``n`` waypoints, linearly in arc position."""
    base = load_scene("bathing").trajectory
    s = np.linspace(0, len(base) - 1, n)
    i = np.minimum(s.astype(int), len(base) - 2)
    a = (s - i)[:, None]
    x = base.x[i] * (1 - a) + base.x[i + 1] * a
    v = base.v[i] * (1 - a[:, 0]) + base.v[i + 1] * a[:, 0]
    f = base.f[i] * (1 - a[:, 0]) + base.f[i + 1] * a[:, 0]
    return Trajectory.from_arrays(x, v, f)


# A heavy but typical edit: every scope at once.
MOD = Modification(
    velocity=1 / 2.0,
    force=1.5,
    landmarks={"left wrist": LandmarkChange(force=2.0, attract=2.0),
               "left elbow": LandmarkChange(velocity=1 / 2.0, attract=1 / 2.0)},
    waypoints={1: WaypointChange(velocity=2.0), 2: WaypointChange(force=1 / 2.0)},
)


def run(quick: bool = False) -> dict[str, object]:
    scene = load_scene("bathing")
    out: dict[str, float] = {}
    for n in (20, 1000, 100000):
        traj = _resampled(n)
        reps = 3 if n >= 100000 else (20 if quick else 200)
        edit(traj, scene.landmarks, MOD, DEFAULT)  # warm-up
        best = []
        for _ in range(reps):
            t0 = time.perf_counter()
            edit(traj, scene.landmarks, MOD, DEFAULT)
            best.append(time.perf_counter() - t0)
        out[str(n)] = round(float(np.median(best)) * 1000.0, 4)
    return {"apply_ms": out}
