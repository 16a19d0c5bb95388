"""``make_robot(name)``: backend name -> connected-later robot; heavy SDKs import lazily."""

from __future__ import annotations

from typing import Any

from bridge_hri.errors import ConfigError
from bridge_hri.robots.base import Robot

AVAILABLE = ("sim", "fake", "mujoco", "ros2")
PLANNED = ("stretch",)  # named in DESIGN.md; not built yet


def robot_names() -> list[str]:
    return list(AVAILABLE)


def make_robot(name: str = "sim", **opts: Any) -> Robot:
    """A robot backend by name; ``opts`` go to its constructor (home, landmarks, clock)."""
    key = name.strip().lower()
    if key == "sim":
        from bridge_hri.robots.sim import SimRobot

        return SimRobot(**opts)
    if key == "fake":
        from bridge_hri.robots.fake import FakeRobot

        opts.pop("landmarks", None)
        return FakeRobot(**opts)
    if key == "mujoco":
        import importlib.util

        from bridge_hri.errors import BackendError

        missing = [pkg for mod, pkg in (("mujoco", "mujoco"),
                                        ("stretch_urdf", "hello-robot-stretch-urdf"))
                   if importlib.util.find_spec(mod) is None]
        if missing:
            raise BackendError(f"robot 'mujoco' needs {' and '.join(missing)}: "
                               "pip install 'bridge-hri[sim]'")
        from bridge_hri.robots.mujoco_stretch import MujocoStretch

        return MujocoStretch(**opts)
    if key == "ros2":
        import importlib.util

        from bridge_hri.errors import BackendError

        if importlib.util.find_spec("rclpy") is None:
            raise BackendError("robot 'ros2' needs rclpy: pip install 'bridge-hri[ros]'")
        from bridge_hri.robots.ros2 import Ros2Robot

        return Ros2Robot(**opts)
    if key in PLANNED:
        raise ConfigError(f"robot '{name}' is not available yet; available: {', '.join(AVAILABLE)}"
                          f" (planned: {', '.join(PLANNED)})")
    raise ConfigError(f"unknown robot '{name}'; available: {', '.join(AVAILABLE)}"
                      f" (planned: {', '.join(PLANNED)})")
