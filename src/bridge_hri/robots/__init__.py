"""Robot backends behind :class:`bridge_hri.robots.base.Robot`; build one with ``make_robot``."""

from bridge_hri.robots.factory import make_robot, robot_names

__all__ = ["make_robot", "robot_names"]
