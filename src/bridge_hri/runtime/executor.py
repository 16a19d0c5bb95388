"""Run a trajectory on a robot at a fixed control rate, and change it while it runs.

Motion is time scaling: the executor walks the trajectory's own time ``tau`` forward at ``s``
seconds per second, with ``s`` in [0, 1]. ``pause()`` ramps ``s`` down to 0 over ``ramp_s`` (the
tool decelerates along its path to rest, no jump), ``resume()`` ramps it back up. ``replace()``
splices an edited trajectory in at the same place (:mod:`bridge_hri.runtime.splice`) and blends
from the commanded pose into it. Every commanded step is limited to ``v_max * dt``, so whatever
happens the commanded speed never exceeds the cap. ``stop()`` calls ``robot.stop()`` in the
caller's thread at once and latches: nothing moves again until ``start()``.

Everything reads time through an injected :class:`~bridge_hri.runtime.clock.Clock`; tests drive
``tick()`` by hand on a :class:`~bridge_hri.runtime.clock.FakeClock`.
"""

from __future__ import annotations

import enum
import queue
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from bridge_hri.robots.base import Robot, Setpoint
from bridge_hri.runtime.clock import Clock, RealClock
from bridge_hri.runtime.splice import Blend, corresponding_time
from bridge_hri.trajectory import FloatArray, Trajectory

RAMP_S = 0.3  # [s] time to decelerate to rest on pause (and to speed up on resume)
DONE_TOL = 1e-6  # [m] the commanded pose counts as at the end when this close
TRACE_MAX = 500_000  # ticks kept in the trace (about 2.8 h at 50 Hz)


class Phase(enum.Enum):
    IDLE = "idle"  # built, not started
    RUNNING = "running"
    PAUSING = "pausing"  # decelerating toward rest
    PAUSED = "paused"  # at rest, holding the pose and force
    FINISHED = "finished"  # reached the end of the trajectory
    STOPPED = "stopped"  # stop() latched; only start() moves again


@dataclass(frozen=True)
class ExecutorEvent:
    """What the executor did: started, paused, resting, resumed, replaced, stopped, finished."""

    kind: str
    time: float  # clock time [s]
    progress: float  # fraction of the current trajectory's duration in [0, 1]
    version: int  # how many trajectories have been installed (start counts as 1)
    detail: str = ""


@dataclass(frozen=True, eq=False)
class Tick:
    """One control step as commanded and as measured."""

    time: float  # clock time [s]
    progress: float  # fraction of the current trajectory in [0, 1]
    version: int
    phase: Phase
    x: FloatArray  # (3,) commanded position [m]
    speed: float  # commanded speed (step length / dt) [m/s]
    force: float  # commanded force [N]
    measured_x: FloatArray  # (3,) robot-reported position [m]
    measured_speed: float  # [m/s]
    measured_force: float  # [N]
    limited: bool  # the v_max step limit bound this tick


Listener = Callable[[ExecutorEvent], None]


class Executor:
    """Drives ``robot`` along ``trajectory``; thread-safe; see the module docstring."""

    def __init__(
        self,
        robot: Robot,
        trajectory: Trajectory,
        *,
        rate_hz: float = 50.0,  # control rate [Hz] in clock time
        clock: Clock | None = None,
        v_max: float = 0.1,  # commanded speed cap [m/s] (the paper's)
        ramp_s: float = RAMP_S,  # [s] deceleration / acceleration time
        trace: bool = True,  # keep a Tick per control step (plots, tests)
        realtime_priority: bool = False,  # try SCHED_FIFO for the control thread (Linux)
    ) -> None:
        if not rate_hz > 0:
            raise ValueError(f"rate_hz must be > 0, got {rate_hz}")
        if not v_max > 0 or not ramp_s > 0:
            raise ValueError("v_max and ramp_s must be > 0")
        self.robot = robot
        self.rate_hz = float(rate_hz)
        self.period = 1.0 / self.rate_hz
        self.clock: Clock = clock or RealClock()
        self.v_max = float(v_max)
        self.ramp_s = float(ramp_s)
        self.events: queue.Queue[ExecutorEvent] = queue.Queue()
        self.trace: deque[Tick] | None = deque(maxlen=TRACE_MAX) if trace else None
        self._listeners: list[Listener] = []
        self._tick_listeners: list[Callable[[Tick], None]] = []
        self._lock = threading.RLock()
        self._traj = trajectory
        self._version = 0
        self._phase = Phase.IDLE
        self._tau = float(trajectory.t[0])
        self._s = 0.0
        self._s_target = 0.0
        self._blend = Blend.none()
        self._u = 0.0
        self._cmd = np.array(trajectory.x[0], dtype=np.float64)
        self._last: float | None = None
        self._tick_times: deque[float] = deque(maxlen=100_000)  # wall clock (perf_counter) [s]
        self._thread: threading.Thread | None = None
        self._quit = threading.Event()
        self._done = threading.Event()
        self._halt = threading.Event()  # set by stop() before it takes the lock
        self._sent = 0  # commands sent to the robot
        self.error: Exception | None = None  # what ended the control loop, if it failed
        self.realtime_priority = realtime_priority
        self.realtime = False  # True once the control thread runs under SCHED_FIFO

    # observers ---------------------------------------------------------------------------------
    def add_listener(self, fn: Listener) -> None:
        """Call ``fn(event)`` for every event (from the thread that caused it; keep it short)."""
        self._listeners.append(fn)

    def add_tick_listener(self, fn: Callable[[Tick], None]) -> None:
        """Call ``fn(tick)`` after every control step, from the control thread (keep it short:
        it runs inside the control period)."""
        self._tick_listeners.append(fn)

    def _emit(self, pending: list[ExecutorEvent]) -> None:
        for ev in pending:
            self.events.put(ev)
            for fn in self._listeners:
                fn(ev)

    def _event(self, kind: str, detail: str = "") -> ExecutorEvent:
        return ExecutorEvent(kind, self.clock.now(), self._progress(), self._version, detail)

    # read-only state ----------------------------------------------------------------------------
    @property
    def trajectory(self) -> Trajectory:
        return self._traj

    @property
    def version(self) -> int:
        return self._version

    @property
    def phase(self) -> Phase:
        return self._phase

    @property
    def stopped(self) -> bool:
        return self._phase is Phase.STOPPED

    @property
    def done(self) -> bool:
        """Finished or stopped."""
        return self._phase in (Phase.FINISHED, Phase.STOPPED)

    def _progress(self) -> float:
        d = self._traj.duration
        return 1.0 if d <= 0 else min(max((self._tau - float(self._traj.t[0])) / d, 0.0), 1.0)

    @property
    def progress(self) -> float:
        """Fraction of the current trajectory's duration done, in [0, 1]."""
        with self._lock:
            return self._progress()

    @property
    def blend(self) -> Blend:
        """The splice blend in progress (``Blend.none()`` when there is none)."""
        return self._blend

    @property
    def last_tick_wall(self) -> float | None:
        """Wall-clock time (perf_counter) of the latest control tick [s]."""
        return self._tick_times[-1] if self._tick_times else None

    @property
    def commanded(self) -> FloatArray:
        with self._lock:
            return self._cmd.copy()

    # control ------------------------------------------------------------------------------------
    def start(self, trajectory: Trajectory | None = None) -> None:
        """Begin (or, after stop or finish, begin again) at the trajectory's start.

        The tool blends in from wherever the robot reports it is, so a restart never jumps. A
        robot that latches its own stop (``release()``, e.g. ros2) is released first.
        """
        release = getattr(self.robot, "release", None)
        if callable(release):
            release()
        here = np.array(self.robot.state().x, dtype=np.float64)
        with self._lock:
            if trajectory is not None:
                self._traj = trajectory
            self._version += 1
            self._tau = float(self._traj.t[0])
            self._cmd = here
            self._blend = Blend.between(here - self._traj.x[0], float(np.max(self._traj.v)),
                                        self.v_max)
            self._u = 0.0
            self._s = 0.0
            self._s_target = 1.0
            self._phase = Phase.RUNNING
            self._last = self.clock.now()
            self._done.clear()
            self._halt.clear()
            ev = self._event("started", f"{len(self._traj)} waypoints, {self._traj.duration:.1f} s")
        self._emit([ev])

    def pause(self) -> None:
        """Decelerate to rest within ``ramp_s`` (the tool holds its pose and force there)."""
        with self._lock:
            if self._phase not in (Phase.RUNNING, Phase.PAUSING):
                return
            self._s_target = 0.0
            self._phase = Phase.PAUSING
            ev = self._event("paused")
        self._emit([ev])

    def resume(self) -> None:
        """Speed back up to the trajectory's own timing within ``ramp_s``."""
        with self._lock:
            if self._phase not in (Phase.PAUSING, Phase.PAUSED):
                return
            self._s_target = 1.0
            self._phase = Phase.RUNNING
            ev = self._event("resumed")
        self._emit([ev])

    def replace(self, trajectory: Trajectory, note: str = "") -> None:
        """Splice ``trajectory`` in at the current place; blend from the commanded pose into it.

        While stopped or finished it is installed for the next start(); nothing moves.
        """
        with self._lock:
            old = self._traj
            if self._phase in (Phase.IDLE, Phase.STOPPED, Phase.FINISHED):
                self._traj = trajectory
                self._tau = float(trajectory.t[0]) if self._phase is Phase.IDLE else self._tau
                ev = self._event("replaced", note or "installed (not moving)")
            else:
                self._tau = corresponding_time(old, trajectory, self._tau)
                self._traj = trajectory
                self._version += 1
                self._rebase()
                d = float(np.linalg.norm(self._blend.offset))
                ev = self._event("replaced", note or f"offset {d * 1000:.1f} mm, "
                                 f"blend {self._blend.duration:.2f} s")
        self._emit([ev])

    def _rebase(self) -> None:
        """Blend from the commanded pose into the current trajectory from here (lock held)."""
        ref = self._traj.sample(self._tau)
        self._blend = Blend.between(self._cmd - ref.x, float(np.max(self._traj.v)), self.v_max)
        self._u = 0.0

    def stop(self, reason: str = "") -> None:
        """Halt now: robot.stop() in this thread, and latch until start().

        robot.stop() is called *before* waiting for the control lock, so a slow command in flight
        on the control thread never delays it; a command that slipped out in between is followed
        by a second robot.stop() once the lock is held (stop is idempotent on every backend).
        """
        self._halt.set()
        sent = self._sent
        self.robot.stop()
        with self._lock:
            self._phase = Phase.STOPPED
            self._s = self._s_target = 0.0
            if self._sent != sent:
                self.robot.stop()
            self._done.set()
            ev = self._event("stopped", reason)
        self._emit([ev])

    # the control step ---------------------------------------------------------------------------
    def tick(self) -> Tick | None:
        """One control step at the clock's current time; None when there is nothing to command."""
        pending: list[ExecutorEvent] = []
        with self._lock:
            if self._phase in (Phase.IDLE, Phase.STOPPED, Phase.FINISHED) or self._halt.is_set():
                return None
            self._tick_times.append(time.perf_counter())
            now = self.clock.now()
            dt = 0.0 if self._last is None else max(now - self._last, 0.0)
            self._last = now
            s0 = self._s
            step_s = dt / self.ramp_s
            if self._s < self._s_target:
                self._s = min(self._s + step_s, self._s_target)
            else:
                self._s = max(self._s - step_s, self._s_target)
            advance = 0.5 * (s0 + self._s) * dt
            end = float(self._traj.t[-1])
            self._tau = min(self._tau + advance, end)
            self._u += advance
            ref = self._traj.sample(self._tau)
            target = ref.x + self._blend.at(self._u)
            step = target - self._cmd
            dist = float(np.linalg.norm(step))
            cap = self.v_max * dt
            limited = dist > cap + 1e-12
            if limited:
                step = step * (cap / dist)
            self._cmd = self._cmd + step
            speed = 0.0 if dt <= 0 else float(np.linalg.norm(step)) / dt
            measured = self.robot.state()
            if self._halt.is_set():  # stop() is running in another thread: send nothing
                return None
            self.robot.command(Setpoint(self._cmd.copy(), min(ref.v * self._s, self.v_max), ref.f))
            self._sent += 1
            if self._phase is Phase.PAUSING and self._s <= 0.0:
                self._phase = Phase.PAUSED
                if limited:
                    self._rebase()
                pending.append(self._event("resting"))
            remaining = float(np.linalg.norm(target - self._cmd))
            if (self._tau >= end and self._blend.done(self._u) and remaining < DONE_TOL
                    and self._phase is Phase.RUNNING):
                self._phase = Phase.FINISHED
                self._done.set()
                pending.append(self._event("finished"))
            tick = Tick(now, self._progress(), self._version, self._phase, self._cmd.copy(), speed,
                        ref.f, measured.x, measured.speed, measured.force, limited)
            if self.trace is not None:
                self.trace.append(tick)
        self._emit(pending)
        for fn in self._tick_listeners:
            fn(tick)
        return tick

    # the loop -----------------------------------------------------------------------------------
    def run(self) -> None:
        """Tick at ``rate_hz`` until finished, stopped or shut down (blocking).

        An exception from the robot (or anywhere in a tick) stops the robot, is kept in
        :attr:`error` and ends the loop: a failing backend never leaves the arm moving.
        """
        if self.realtime_priority:
            self.realtime = _try_fifo()
        deadline = self.clock.now()
        while not self._quit.is_set():
            try:
                self.tick()
            except Exception as e:
                self.error = e
                try:
                    self.stop(f"control loop failed: {type(e).__name__}: {e}")
                except Exception:  # the robot cannot even stop: nothing more we can do here
                    self._phase = Phase.STOPPED
                    self._done.set()
                return
            if self.done:
                return
            deadline += self.period
            now = self.clock.now()
            if now > deadline + self.period:  # fell behind by more than a period: resync
                deadline = now
            self.clock.sleep_until(deadline)

    def spawn(self) -> threading.Thread:
        """Run the loop in a daemon thread (started if not already running)."""
        if self._thread is not None and self._thread.is_alive():
            return self._thread
        self._quit.clear()
        self._thread = threading.Thread(target=self.run, name="bridge-executor", daemon=True)
        self._thread.start()
        return self._thread

    def wait(self, timeout: float | None = None) -> bool:
        """Block until finished or stopped (real seconds); True if it happened."""
        return self._done.wait(timeout)

    def shutdown(self, timeout: float = 2.0) -> None:
        """End the loop thread (does not stop the robot: call stop() for that)."""
        self._quit.set()
        if self._thread is not None and self._thread is not threading.current_thread():
            self._thread.join(timeout)

    # measurement --------------------------------------------------------------------------------
    def periods(self) -> FloatArray:
        """Wall-clock time between consecutive control ticks [s]."""
        t = np.array(self._tick_times, dtype=np.float64)
        return np.diff(t) if t.size > 1 else np.zeros(0)

    def jitter(self) -> FloatArray:
        """|period - nominal| per tick in wall-clock seconds; nominal = 1 / (rate_hz * scale).

        Meaningful on real, scaled and paced clocks; on a fake clock it only measures the test.
        """
        return np.abs(self.periods() - self.period / self.clock.scale)


FIFO_PRIORITY = 10  # low among real-time priorities: above every normal process, below the kernel's


def _try_fifo() -> bool:
    """Put the calling thread under SCHED_FIFO; False where not allowed (no CAP_SYS_NICE, not
    Linux). The loop sleeps most of each period, and the kernel's real-time throttling still
    bounds it, so this cannot lock up the machine."""
    import os

    setter = getattr(os, "sched_setscheduler", None)
    if setter is None:
        return False
    try:
        setter(0, os.SCHED_FIFO, os.sched_param(FIFO_PRIORITY))
    except (OSError, AttributeError):
        return False
    return True
