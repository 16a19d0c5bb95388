"""Waypoint trajectories: arrays of time, position, speed and force, with timing and sampling.

A trajectory is the paper's tau = {(t_i, x_i, v_i, f_i)}: straight Cartesian segments between
waypoints, speed and force linear in *time* along each segment (paper, section 3.1.1). Everything
here is pure numpy on frozen values; files are read in :mod:`bridge_hri.scene`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from bridge_hri.errors import TrajectoryError

FloatArray = NDArray[np.float64]


class Sample(NamedTuple):
    """The planned state at one instant."""

    x: FloatArray  # (3,) position [m]
    v: float  # speed [m/s]
    f: float  # desired contact force [N]
    segment: int  # index i of the segment [i, i+1] (0-based); n-1 past the end
    progress: float  # fraction of the task's duration in [0, 1]


def segment_durations(x: FloatArray, v: FloatArray) -> FloatArray:
    """Duration [s] of each segment, dt = 2 d / (v_i + v_{i+1}), since v is linear in time.

    A segment whose two speeds are both 0 gets NaN: its duration cannot be derived.
    """
    step = np.diff(x, axis=0)
    d = np.sqrt(np.einsum("ij,ij->i", step, step))
    vs = v[:-1] + v[1:]
    with np.errstate(divide="ignore", invalid="ignore"):
        dt = np.where(vs > 0, 2.0 * d / np.where(vs > 0, vs, 1.0), np.nan)
    return np.asarray(dt, dtype=np.float64)


def _frozen(a: FloatArray) -> FloatArray:
    a = np.array(a, dtype=np.float64, copy=True)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Trajectory:
    """An end-effector trajectory of n >= 1 waypoints.

    ``provenance`` names the edits that produced this trajectory from the planned one, oldest first,
    for undo and logs. Arrays are read-only copies.
    """

    t: FloatArray  # (n,) time [s], non-decreasing, t[0] >= 0
    x: FloatArray  # (n, 3) position [m]
    v: FloatArray  # (n,) speed magnitude [m/s], >= 0
    f: FloatArray  # (n,) desired force magnitude [N], >= 0
    provenance: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        t, x, v, f = (_frozen(a) for a in (self.t, self.x, self.v, self.f))
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "x", x)
        object.__setattr__(self, "v", v)
        object.__setattr__(self, "f", f)
        n = t.shape[0] if t.ndim == 1 else -1
        if n < 1:
            raise TrajectoryError("a trajectory needs at least one waypoint", field="waypoints")
        if x.shape != (n, 3):
            raise TrajectoryError(f"positions must have shape ({n}, 3), got {x.shape}", field="x")
        for name, a in (("v", v), ("f", f)):
            if a.shape != (n,):
                raise TrajectoryError(f"must have shape ({n},), got {a.shape}", field=name)
        for name, a in (("t", t), ("x", x), ("v", v), ("f", f)):
            bad = ~np.isfinite(a) if a.ndim == 1 else ~np.isfinite(a).all(axis=1)
            if bad.any():
                i = int(np.argmax(bad))
                raise TrajectoryError("must be a finite number", field=name, waypoint=i + 1)
        for name, a in (("v", v), ("f", f), ("t", t)):
            if (a < 0).any():
                i = int(np.argmax(a < 0))
                raise TrajectoryError(f"must be >= 0, got {a[i]}", field=name, waypoint=i + 1)
        back = np.diff(t) < 0
        if back.any():
            i = int(np.argmax(back)) + 1
            raise TrajectoryError(
                f"time goes backwards ({t[i - 1]} then {t[i]})", field="t", waypoint=i + 1
            )

    # construction ---------------------------------------------------------------------------
    @classmethod
    def from_arrays(
        cls,
        x: FloatArray,
        v: FloatArray,
        f: FloatArray,
        t: FloatArray | None = None,
        provenance: tuple[str, ...] = (),
    ) -> Trajectory:
        """Build a trajectory, deriving ``t`` from positions and speeds when it is not given."""
        x = np.asarray(x, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        if t is None:
            dt = segment_durations(x, v) if len(x) > 1 else np.zeros(0)
            if np.isnan(dt).any():
                i = int(np.argmax(np.isnan(dt)))
                raise TrajectoryError(
                    "cannot derive t: this segment's two speeds are both 0; give t explicitly",
                    field="t",
                    waypoint=i + 2,
                )
            t = np.concatenate([[0.0], np.cumsum(dt)])
        f = np.asarray(f, dtype=np.float64)
        return cls(np.asarray(t, dtype=np.float64), x, v, f, provenance)

    # basic facts ----------------------------------------------------------------------------
    def __len__(self) -> int:
        return int(self.t.shape[0])

    @property
    def duration(self) -> float:
        """Time from the first to the last waypoint [s]."""
        return float(self.t[-1] - self.t[0])

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Trajectory):
            return NotImplemented
        return all(
            np.array_equal(a, b)
            for a, b in zip((self.t, self.x, self.v, self.f), (other.t, other.x, other.v, other.f))
        )

    def allclose(self, other: Trajectory, atol: float = 1e-9) -> bool:
        """True when every array matches ``other`` within ``atol``."""
        return len(self) == len(other) and all(
            np.allclose(a, b, rtol=0.0, atol=atol)
            for a, b in zip((self.t, self.x, self.v, self.f), (other.t, other.x, other.v, other.f))
        )

    def replace(
        self,
        *,
        x: FloatArray | None = None,
        v: FloatArray | None = None,
        f: FloatArray | None = None,
        note: str | None = None,
    ) -> Trajectory:
        """A new trajectory with some arrays swapped, retimed where x or v changed.

        Only segments with an endpoint whose x or v changed get the new duration
        2 d / (v_i + v_{i+1}); the others, and segments whose two speeds are 0, keep theirs.
        """
        nx = self.x if x is None else np.asarray(x, dtype=np.float64)
        nv = self.v if v is None else np.asarray(v, dtype=np.float64)
        nf = self.f if f is None else np.asarray(f, dtype=np.float64)
        t = retime(self.t, self.x, self.v, nx, nv)
        prov = self.provenance if note is None else (*self.provenance, note)
        return Trajectory(t, nx, nv, nf, prov)

    # sampling -------------------------------------------------------------------------------
    def sample(self, time: float) -> Sample:
        """The planned state at ``time`` [s], clamped to the trajectory's span.

        Speed and force are linear in time on a segment; the distance covered is the integral
        of the speed, so the position fraction along the segment is
        (v_i s + (v_{i+1} - v_i) s^2 / 2) / ((v_i + v_{i+1}) / 2) for s the time fraction.
        """
        n = len(self)
        t0, t1 = float(self.t[0]), float(self.t[-1])
        tc = min(max(time, t0), t1)
        progress = 1.0 if t1 <= t0 else (tc - t0) / (t1 - t0)
        if n == 1 or tc >= t1:
            return Sample(self.x[-1].copy(), float(self.v[-1]), float(self.f[-1]), n - 1, progress)
        i = int(np.searchsorted(self.t, tc, side="right")) - 1
        i = min(max(i, 0), n - 2)
        dt = float(self.t[i + 1] - self.t[i])
        s = 0.0 if dt <= 0 else (tc - float(self.t[i])) / dt
        vi, vj = float(self.v[i]), float(self.v[i + 1])
        mean = 0.5 * (vi + vj)
        frac = s if mean <= 0 else (vi * s + 0.5 * (vj - vi) * s * s) / mean
        x = self.x[i] + frac * (self.x[i + 1] - self.x[i])
        f = float(self.f[i] + s * (self.f[i + 1] - self.f[i]))
        return Sample(x, vi + s * (vj - vi), f, i, progress)


def retime(
    t: FloatArray, x_old: FloatArray, v_old: FloatArray, x_new: FloatArray, v_new: FloatArray
) -> FloatArray:
    """New waypoint times after an edit: changed segments get dt = 2 d / (v_i + v_{i+1}).

    A segment is changed when either endpoint's position or speed changed. A changed segment whose
    two new speeds are 0 keeps its old duration. Vectorised: O(n).
    """
    n = t.shape[0]
    if n < 2:
        return np.array(t, dtype=np.float64)
    moved = np.any(x_new != x_old, axis=1) | (v_new != v_old)
    seg_changed = moved[:-1] | moved[1:]
    old_dt = np.diff(t)
    if not seg_changed.any():
        return np.array(t, dtype=np.float64)
    new_dt = segment_durations(x_new, v_new)
    dt = np.where(seg_changed & ~np.isnan(new_dt), new_dt, old_dt)
    return np.concatenate([[float(t[0])], float(t[0]) + np.cumsum(dt)])
