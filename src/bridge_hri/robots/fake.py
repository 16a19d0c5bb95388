"""A recording fake robot: every command and stop is kept, so tests assert what was sent.

It "is" wherever it was last commanded (perfect tracking), reports the commanded force as measured,
and records each call with the injected clock's time.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from bridge_hri.robots.base import RobotBase, RobotState, Setpoint
from bridge_hri.trajectory import FloatArray


class Call(NamedTuple):
    """One recorded call: ``kind`` is "connect", "command", "stop" or "close"."""

    kind: str
    time: float  # the clock's time at the call [s]
    setpoint: Setpoint | None = None


class FakeRobot(RobotBase):
    """Perfect tracking, full record. ``on_stop`` runs inside stop() (benchmarks timestamp it)."""

    name = "fake"

    def __init__(self, *, home: FloatArray | None = None,
                 clock: Callable[[], float] = time.perf_counter,
                 on_stop: Callable[[], None] | None = None) -> None:
        self._x = np.zeros(3) if home is None else np.array(home, dtype=np.float64).reshape(3)
        self._clock = clock
        self._on_stop = on_stop
        self._lock = threading.Lock()
        self._last: Setpoint | None = None
        self._vel = np.zeros(3)
        self._last_t: float | None = None
        self._stopped = False
        self.calls: list[Call] = []

    @property
    def commands(self) -> list[Setpoint]:
        """Every setpoint received, in order."""
        with self._lock:
            return [c.setpoint for c in self.calls if c.setpoint is not None]

    @property
    def stops(self) -> list[float]:
        """The time of every stop() call."""
        with self._lock:
            return [c.time for c in self.calls if c.kind == "stop"]

    def connect(self) -> None:
        with self._lock:
            self.calls.append(Call("connect", self._clock()))
        super().connect()

    def close(self) -> None:
        with self._lock:
            self.calls.append(Call("close", self._clock()))
        super().close()

    def state(self) -> RobotState:
        with self._lock:
            f = 0.0 if self._last is None or self._stopped else self._last.f
            return RobotState(self._x.copy(), self._vel.copy(), f, self._clock(), self._stopped)

    def command(self, setpoint: Setpoint) -> None:
        self._require_connected()
        with self._lock:
            now = self._clock()
            if self._last_t is not None and now > self._last_t:
                self._vel = (setpoint.x - self._x) / (now - self._last_t)
            self._x = np.array(setpoint.x)
            self._last_t = now
            self._last = setpoint
            self._stopped = False
            self.calls.append(Call("command", now, setpoint))

    def stop(self) -> None:
        if self._on_stop is not None:
            self._on_stop()
        with self._lock:
            self._stopped = True
            self._vel = np.zeros(3)
            self.calls.append(Call("stop", self._clock()))
