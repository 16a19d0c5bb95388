"""Splicing an edited trajectory into the motion: where to re-enter it and how to blend in.

An edit keeps the waypoint count and numbering, so the executor's place on the old trajectory
(segment i, a fraction of the way along it) names the same place on the new one: segment i at the
same *path* fraction. A velocity-only edit therefore re-enters at exactly the current position. A
position edit leaves an offset between where the tool is and where the new trajectory is at that
place; :class:`Blend` fades that offset out with a smoothstep, slowly enough that the commanded
speed stays under the cap (the executor also limits every step, as a guarantee).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bridge_hri.trajectory import FloatArray, Trajectory

MIN_BLEND_S = 0.5  # [s] shortest blend: a splice never snaps, even for a tiny offset
SMOOTHSTEP_PEAK = 1.5  # max of d/du (3u^2 - 2u^3) on [0, 1]


def place(traj: Trajectory, time: float) -> tuple[int, float]:
    """(segment i, path fraction along it in [0, 1]) at ``time`` [s]; (n-1, 0) past the end."""
    n = len(traj)
    if n == 1 or time >= float(traj.t[-1]):
        return n - 1, 0.0
    tc = max(time, float(traj.t[0]))
    i = min(max(int(np.searchsorted(traj.t, tc, side="right")) - 1, 0), n - 2)
    dt = float(traj.t[i + 1] - traj.t[i])
    s = 0.0 if dt <= 0 else (tc - float(traj.t[i])) / dt
    vi, vj = float(traj.v[i]), float(traj.v[i + 1])
    mean = 0.5 * (vi + vj)
    frac = s if mean <= 0 else (vi * s + 0.5 * (vj - vi) * s * s) / mean
    return i, min(max(frac, 0.0), 1.0)


def time_at(traj: Trajectory, segment: int, frac: float) -> float:
    """The time [s] when ``traj`` is ``frac`` of the way along ``segment`` (inverse of place)."""
    n = len(traj)
    if segment >= n - 1:
        return float(traj.t[-1])
    i = max(segment, 0)
    dt = float(traj.t[i + 1] - traj.t[i])
    vi, vj = float(traj.v[i]), float(traj.v[i + 1])
    mean = 0.5 * (vi + vj)
    frac = min(max(frac, 0.0), 1.0)
    if mean <= 0 or abs(vj - vi) < 1e-12:
        s = frac
    else:  # solve vi s + (vj - vi) s^2 / 2 = frac * mean for s in [0, 1]
        a = 0.5 * (vj - vi)
        disc = max(vi * vi + 4.0 * a * frac * mean, 0.0)
        s = (-vi + math.sqrt(disc)) / (2.0 * a)
    return float(traj.t[i]) + min(max(s, 0.0), 1.0) * dt


def corresponding_time(old: Trajectory, new: Trajectory, time: float) -> float:
    """The time on ``new`` at the place ``old`` is at ``time``.

    Same waypoint count: same segment, same path fraction. Otherwise (a different trajectory, not
    an edit) the same fraction of the duration.
    """
    if len(old) == len(new):
        i, frac = place(old, time)
        return time_at(new, i, frac)
    p = 0.0 if old.duration <= 0 else (time - float(old.t[0])) / old.duration
    return float(new.t[0]) + min(max(p, 0.0), 1.0) * new.duration


@dataclass(frozen=True, eq=False)
class Blend:
    """An offset faded out over ``duration`` seconds of motion: offset * (1 - smoothstep(u))."""

    offset: FloatArray  # (3,) commanded position minus the trajectory's position at the splice [m]
    duration: float  # [s] of task time (paused time does not count)

    @classmethod
    def none(cls) -> Blend:
        return cls(np.zeros(3), 0.0)

    @classmethod
    def between(cls, offset: FloatArray, path_speed: float, v_max: float,
                min_s: float = MIN_BLEND_S) -> Blend:
        """A blend whose fading speed plus ``path_speed`` [m/s] stays under ``v_max`` [m/s]."""
        off = np.asarray(offset, dtype=np.float64).reshape(3)
        d = float(np.linalg.norm(off))
        if d < 1e-9:
            return cls.none()
        margin = max(v_max - path_speed, 0.25 * v_max)
        return cls(off, max(min_s, SMOOTHSTEP_PEAK * d / margin))

    def at(self, u: float) -> FloatArray:
        """The remaining offset [m] after ``u`` seconds of motion."""
        if self.duration <= 0 or u >= self.duration:
            return np.zeros(3)
        r = max(u, 0.0) / self.duration
        return np.asarray(self.offset * (1.0 - (3.0 * r * r - 2.0 * r ** 3)))

    def done(self, u: float) -> bool:
        return self.duration <= 0 or u >= self.duration
