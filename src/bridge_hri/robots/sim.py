"""A kinematic simulator: tracks position setpoints under a speed limit and models contact force.

No dynamics beyond a first-order tracking lag: each time the robot is read or commanded, the tool
moves from where it was toward the last setpoint as x += (target - x) (1 - exp(-elapsed / tau)),
and never by more than ``v_max * elapsed`` (elapsed on the injected clock, so a fake clock gives a
deterministic robot). A setpoint moving at speed v is followed at speed v, ``v * tau`` behind.

Contact is modelled from the scene's body landmarks: the body is a set of capsules along each
anatomical chain (wrist - elbow - shoulder, ...) plus a sphere at every landmark, and when the
tool is within ``contact_distance`` of that body the measured force is the commanded force
target (else 0). That is the force a force-controlled tool on the skin would report.
"""

from __future__ import annotations

import itertools
import math
import threading
import time
from collections.abc import Callable

import numpy as np

from bridge_hri.landmarks import CHAINS, SIDES, Landmarks
from bridge_hri.robots.base import RobotBase, RobotState, Setpoint
from bridge_hri.trajectory import FloatArray

CONTACT_DISTANCE = 0.05  # [m] limb radius (~4 cm) plus tolerance: closer than this is on the skin
V_MAX = 0.1  # [m/s] the paper's end-effector speed cap
TRACK_TAU = 0.03  # [s] position-tracking time constant (a ~5 Hz position loop)


def body_segments(landmarks: Landmarks) -> list[tuple[FloatArray, FloatArray]]:
    """Capsule axes (a, b) between consecutive landmarks of each chain and side that exist."""
    segs: list[tuple[FloatArray, FloatArray]] = []
    for chain in CHAINS:
        for side in (*SIDES, None):
            pts = []
            for part in chain:
                name = part if side is None else f"{side} {part}"
                if landmarks.find(name) is not None:
                    pts.append(landmarks.position(name))
            segs.extend(itertools.pairwise(pts))
    return segs


def distance_to_body(x: FloatArray, landmarks: Landmarks,
                     segments: list[tuple[FloatArray, FloatArray]] | None = None) -> float:
    """Distance [m] from ``x`` to the nearest landmark or limb axis (inf with no landmarks)."""
    x = np.asarray(x, dtype=np.float64)
    best = float(np.min(landmarks.distances(x))) if len(landmarks) else float("inf")
    for a, b in body_segments(landmarks) if segments is None else segments:
        u = b - a
        uu = float(u @ u)
        s = 0.0 if uu == 0 else min(max(float((x - a) @ u) / uu, 0.0), 1.0)
        best = min(best, float(np.linalg.norm(x - (a + s * u))))
    return best


class SimRobot(RobotBase):
    """The default backend: a point tool that follows setpoints at up to ``v_max``."""

    name = "sim"

    def __init__(
        self,
        *,
        home: FloatArray | None = None,  # (3,) starting tool position [m]; origin when None
        landmarks: Landmarks | None = None,  # body landmarks for the contact model
        v_max: float = V_MAX,  # speed limit [m/s]
        contact_distance: float = CONTACT_DISTANCE,  # [m] see module docstring
        tau: float = TRACK_TAU,  # [s] tracking time constant
        clock: Callable[[], float] = time.perf_counter,  # [s]
    ) -> None:
        if not (np.isfinite(v_max) and v_max > 0):
            raise ValueError(f"v_max must be > 0, got {v_max}")
        self._home = np.zeros(3) if home is None else np.array(home, dtype=np.float64).reshape(3)
        self.landmarks = landmarks or Landmarks.empty()
        self.v_max = float(v_max)
        self.contact_distance = float(contact_distance)
        self.tau = float(tau)
        self._clock = clock
        self._segments = body_segments(self.landmarks)
        self._lock = threading.Lock()
        self._x = self._home.copy()
        self._vel = np.zeros(3)
        self._target: Setpoint | None = None
        self._t: float | None = None
        self._stopped = False
        self.commands = 0  # how many setpoints were received

    def connect(self) -> None:
        with self._lock:
            self._t = self._clock()
        super().connect()

    def close(self) -> None:
        self.stop()
        super().close()

    def _advance(self, now: float) -> None:
        """Move toward the target over [self._t, now] at up to v_max (lock held)."""
        dt = 0.0 if self._t is None else max(now - self._t, 0.0)
        self._t = now
        if self._target is None or self._stopped or dt <= 0:
            if dt > 0 or self._stopped:
                self._vel = np.zeros(3)
            return
        delta = self._target.x - self._x
        dist = float(np.linalg.norm(delta))
        step = min(dist * (1.0 - math.exp(-dt / self.tau)) if self.tau > 0 else dist,
                   self.v_max * dt)
        move = delta * (step / dist) if dist > 0 else np.zeros(3)
        self._x = self._x + move
        self._vel = move / dt

    def contact(self, x: FloatArray | None = None) -> bool:
        """True when the tool (or ``x``) is on the body's surface."""
        p = self._x if x is None else np.asarray(x, dtype=np.float64)
        return distance_to_body(p, self.landmarks, self._segments) <= self.contact_distance

    def state(self) -> RobotState:
        self._require_connected()
        with self._lock:
            now = self._clock()
            self._advance(now)
            on = self.contact()
            f = self._target.f if (self._target is not None and on and not self._stopped) else 0.0
            return RobotState(self._x.copy(), self._vel.copy(), f, now, self._stopped)

    def command(self, setpoint: Setpoint) -> None:
        self._require_connected()
        with self._lock:
            self._advance(self._clock())
            self._target = setpoint
            self._stopped = False
            self.commands += 1

    def stop(self) -> None:
        with self._lock:
            if self._t is not None:
                self._advance(self._clock())
            self._stopped = True
            self._target = None
            self._vel = np.zeros(3)
