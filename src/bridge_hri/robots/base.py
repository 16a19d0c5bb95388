"""The seam every robot backend sits behind: read the state, command a setpoint, stop.

A backend is driven by :class:`bridge_hri.runtime.executor.Executor` at a fixed control rate with
one :class:`Setpoint` per tick: where the tool should be now, the planned speed there, and the
contact force to apply. Constructors do no I/O; :meth:`Robot.connect` and :meth:`Robot.close` do
(real arms open a connection there), and every backend is a context manager.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import TracebackType
from typing import Protocol, runtime_checkable

import numpy as np

from bridge_hri.errors import BackendError
from bridge_hri.trajectory import FloatArray


def _vec3(a: object, name: str) -> FloatArray:
    v = np.array(a, dtype=np.float64, copy=True).reshape(-1)
    if v.shape != (3,) or not np.isfinite(v).all():
        raise ValueError(f"{name} must be 3 finite numbers, got {a!r}")
    v.setflags(write=False)
    return v


@dataclass(frozen=True, eq=False)
class Setpoint:
    """One control command: track ``x``; ``v`` is the planned speed there, ``f`` the force."""

    x: FloatArray  # (3,) tool position [m]
    v: float = 0.0  # planned speed magnitude [m/s], >= 0 (informational for position control)
    f: float = 0.0  # desired contact force magnitude [N], >= 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "x", _vec3(self.x, "Setpoint.x"))
        for name in ("v", "f"):
            val = float(getattr(self, name))
            if not np.isfinite(val) or val < 0:
                raise ValueError(f"Setpoint.{name} must be a finite number >= 0, got {val}")
            object.__setattr__(self, name, val)


@dataclass(frozen=True, eq=False)
class RobotState:
    """What the robot reports: tool pose, its velocity and the measured contact force."""

    x: FloatArray  # (3,) tool position [m]
    velocity: FloatArray = field(default_factory=lambda: np.zeros(3))  # (3,) [m/s]
    force: float = 0.0  # measured contact force magnitude [N]
    time: float = 0.0  # the robot's clock when measured [s]
    stopped: bool = False  # True after stop() until the next command

    def __post_init__(self) -> None:
        object.__setattr__(self, "x", _vec3(self.x, "RobotState.x"))
        object.__setattr__(self, "velocity", _vec3(self.velocity, "RobotState.velocity"))

    @property
    def speed(self) -> float:
        """Magnitude of the tool velocity [m/s]."""
        return float(np.linalg.norm(self.velocity))


@runtime_checkable
class Robot(Protocol):
    """A robot arm under position control with a force target."""

    name: str

    def connect(self) -> None: ...

    def close(self) -> None: ...

    def state(self) -> RobotState: ...

    def command(self, setpoint: Setpoint) -> None: ...

    def stop(self) -> None:
        """Halt at once. Must be safe to call from any thread and at any time, twice included."""
        ...


class RobotBase:
    """Shared plumbing: the context manager and the connected check."""

    name = "robot"
    _connected = False

    def connect(self) -> None:
        self._connected = True

    def close(self) -> None:
        self._connected = False

    @property
    def connected(self) -> bool:
        return self._connected

    def _require_connected(self) -> None:
        if not self._connected:
            raise BackendError(f"robot '{self.name}' is not connected; call connect() first")

    def __enter__(self) -> RobotBase:
        self.connect()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
