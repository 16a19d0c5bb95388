"""Clocks the executor runs on: real time, scaled (faster-than-real-time demos) and fake (tests).

A clock gives ``now()`` in seconds of *simulated* time and sleeps until a simulated deadline.
Everything in the runtime reads time only through a clock, so a test that steps a
:class:`FakeClock` sees exactly the same motion every run.
"""

from __future__ import annotations

import threading
import time
from typing import Protocol, runtime_checkable

SPIN_S = 0.002  # [s] real time before a deadline spent polling instead of sleeping


def sleep_until_wall(deadline: float, spin_s: float) -> None:
    """Sleep until ``perf_counter()`` reaches ``deadline`` [s]: sleep to ``spin_s`` before it,
    then yield in a loop, for sub-millisecond wakeups."""
    while True:
        left = deadline - time.perf_counter()
        if left <= 0:
            return
        if left > spin_s:
            time.sleep(left - spin_s)
        else:
            time.sleep(0)


@runtime_checkable
class Clock(Protocol):
    """Time source and sleeper. ``scale`` is simulated seconds per real second."""

    scale: float

    def now(self) -> float: ...

    def sleep_until(self, deadline: float) -> None: ...


class RealClock:
    """Wall time (perf_counter). Sleeps to just before the deadline, then spins: sub-ms wakeups."""

    scale = 1.0

    def __init__(self, spin_s: float = SPIN_S) -> None:
        self.spin_s = spin_s

    def now(self) -> float:
        return time.perf_counter()

    def sleep_until(self, deadline: float) -> None:
        sleep_until_wall(deadline, self.spin_s)


class ScaledClock:
    """Simulated time running ``scale`` times faster than the wall clock (1 = real time)."""

    def __init__(self, scale: float = 1.0, spin_s: float = SPIN_S) -> None:
        if not scale > 0:
            raise ValueError(f"time scale must be > 0, got {scale}")
        self.scale = float(scale)
        self.spin_s = spin_s
        self._t0 = time.perf_counter()

    def now(self) -> float:
        return (time.perf_counter() - self._t0) * self.scale

    def to_real(self, sim_s: float) -> float:
        """Wall seconds that ``sim_s`` simulated seconds take."""
        return sim_s / self.scale

    def sleep_until(self, deadline: float) -> None:
        sleep_until_wall(self._t0 + deadline / self.scale, self.spin_s)


class PacedClock(ScaledClock):
    """Simulated time that advances in exact control steps, paced ``scale`` times faster than the
    wall clock.

    Only the control loop calls :meth:`sleep_until`: it waits for the wall-clock moment of the
    deadline and then sets the simulated time to exactly the deadline. So every control period is
    exactly 1/rate in simulated time, whatever the host's scheduling (a late wakeup delays the
    simulation, it does not distort it), while other threads read ``now()`` as the last tick's
    time. Used by ``bridge demo``; the host's real jitter is still measured by the executor.
    """

    def __init__(self, scale: float = 1.0, spin_s: float = SPIN_S) -> None:
        super().__init__(scale, spin_s)
        self._t = 0.0
        self._lock = threading.Lock()

    def now(self) -> float:
        with self._lock:
            return self._t

    def sleep_until(self, deadline: float) -> None:
        sleep_until_wall(self._t0 + deadline / self.scale, self.spin_s)
        with self._lock:
            self._t = max(self._t, deadline)


class FakeClock:
    """Time that moves only when told: ``advance(dt)``, or ``sleep_until`` jumps to the deadline.

    Thread-safe; ``sleep_until`` from a background thread just sets the time, so a threaded
    executor on a fake clock runs as fast as the CPU allows, deterministically in simulated time.
    """

    scale = 1.0

    def __init__(self, start: float = 0.0) -> None:
        self._t = float(start)
        self._lock = threading.Lock()

    def now(self) -> float:
        with self._lock:
            return self._t

    def advance(self, dt: float) -> float:
        if dt < 0:
            raise ValueError(f"cannot go back in time ({dt})")
        with self._lock:
            self._t += dt
            return self._t

    def sleep_until(self, deadline: float) -> None:
        with self._lock:
            self._t = max(self._t, deadline)
