"""The ROS 2 backend against an in-process arm driver: what went out, what state() reads back.

The "arm" is a second rclpy node in its own Context, on a domain derived from the pid, with
discovery kept on localhost (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, set for this module). It
records every setpoint, speed, force and stop message and echoes each setpoint back as the
measured pose and each force target as a measured wrench of that norm.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest

# ImportError too: installed wheels whose libraries are not on LD_LIBRARY_PATH (see ros2.py)
WHY = "ROS 2 backend: pip install 'bridge-hri[ros]' (in a fresh python, for its LD_LIBRARY_PATH)"
rclpy = pytest.importorskip("rclpy", reason=WHY, exc_type=ImportError)
pytest.importorskip("std_msgs.msg", reason=WHY, exc_type=ImportError)
pytest.importorskip("geometry_msgs.msg", reason=WHY, exc_type=ImportError)
try:
    from rclpy.impl.implementation_singleton import rclpy_implementation  # noqa: F401
except ImportError as e:  # the wheels' libraries are not on LD_LIBRARY_PATH
    pytest.skip(f"rclpy is installed but cannot load: {e}", allow_module_level=True)

from geometry_msgs.msg import PoseStamped, WrenchStamped  # noqa: E402
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402
from std_msgs.msg import Bool, Float64  # noqa: E402

from bridge_hri.errors import BackendError  # noqa: E402
from bridge_hri.robots import make_robot  # noqa: E402
from bridge_hri.robots.base import Robot, Setpoint  # noqa: E402
from bridge_hri.robots.ros2 import Ros2Robot  # noqa: E402
from bridge_hri.runtime.clock import RealClock  # noqa: E402
from bridge_hri.runtime.executor import Executor, Phase  # noqa: E402
from bridge_hri.trajectory import Trajectory  # noqa: E402

# the arm's node imports rosidl_generator_py, whose old lark-parser imports sre_parse
pytestmark = pytest.mark.filterwarnings("ignore:module 'sre_:DeprecationWarning")

DOMAIN = 1 + os.getpid() % 100  # 1..100: inside the safe 0-101 range, away from the default 0
WAIT_S = 5.0  # [s] longest wait for anything to arrive


def p(*v: float) -> np.ndarray:
    return np.array(v, dtype=np.float64)


def eventually(pred: Callable[[], bool], timeout: float = WAIT_S) -> bool:
    deadline = time.monotonic() + timeout
    while not pred():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.005)
    return True


class Arm:
    """A minimal arm driver: records what the bridge sends and echoes setpoints as the pose."""

    def __init__(self, domain_id: int, offset: float = 0.0) -> None:
        self.offset = offset  # [m] added to x of the echoed pose (tells echo from command)
        self.lock = threading.Lock()
        self.setpoints: list[np.ndarray] = []
        self.frames: list[str] = []
        self.speeds: list[float] = []
        self.forces: list[float] = []
        self.stops: list[bool] = []
        self.ctx = Context()
        rclpy.init(args=[], context=self.ctx, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = Node("arm", context=self.ctx, use_global_arguments=False,
                         start_parameter_services=False)
        latched = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,  # every change
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.pose_pub = self.node.create_publisher(PoseStamped, "bridge/ee_pose", 10)
        self.wrench_pub = self.node.create_publisher(WrenchStamped, "bridge/ee_wrench", 10)
        self.subs = [
            self.node.create_subscription(PoseStamped, "bridge/setpoint", self._on_setpoint, 10),
            self.node.create_subscription(Float64, "bridge/speed", self._on_speed, 10),
            self.node.create_subscription(Float64, "bridge/force_target", self._on_force, 10),
            self.node.create_subscription(Bool, "bridge/stop", self._on_stop, latched),
        ]
        self.executor = SingleThreadedExecutor(context=self.ctx)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def _on_setpoint(self, msg: Any) -> None:
        p = msg.pose.position
        with self.lock:
            self.setpoints.append(np.array([p.x, p.y, p.z]))
            self.frames.append(msg.header.frame_id)
        echo = PoseStamped()
        echo.header = msg.header
        echo.pose = msg.pose
        echo.pose.position.x = p.x + self.offset
        self.pose_pub.publish(echo)

    def _on_speed(self, msg: Any) -> None:
        with self.lock:
            self.speeds.append(msg.data)

    def _on_force(self, msg: Any) -> None:
        with self.lock:
            self.forces.append(msg.data)
        w = WrenchStamped()
        w.wrench.force.x, w.wrench.force.z = 0.6 * msg.data, -0.8 * msg.data  # norm = target
        self.wrench_pub.publish(w)

    def _on_stop(self, msg: Any) -> None:
        with self.lock:
            self.stops.append(bool(msg.data))

    def connected_to(self, robot: Ros2Robot) -> bool:
        """Both directions discovered: the bridge's publishers and our pose publisher."""
        return (robot.wait_for_driver(WAIT_S) and eventually(
            lambda: robot.sources > 0
            and all(s.get_publisher_count() > 0 for s in self.subs)
            and self.pose_pub.get_subscription_count() > 0
            and self.wrench_pub.get_subscription_count() > 0))

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.thread.join(2.0)
        self.node.destroy_node()
        self.ctx.try_shutdown()


@pytest.fixture(scope="module", autouse=True)
def localhost_only(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        mp.setenv("ROS_LOG_DIR", str(tmp_path_factory.mktemp("ros_log")))
        yield


@pytest.fixture
def arm() -> Iterator[Arm]:
    a = Arm(DOMAIN, offset=0.001)
    yield a
    a.close()


@pytest.fixture
def robot(arm: Arm) -> Iterator[Ros2Robot]:
    bot = Ros2Robot(domain_id=DOMAIN, home=p(0.1, 0.2, 0.3))
    bot.connect()
    assert arm.connected_to(bot)
    yield bot
    bot.close()


def test_constructor_does_no_io_and_checks_its_arguments() -> None:
    bot = Ros2Robot(domain_id=DOMAIN)
    assert not bot.connected and isinstance(bot, Robot)
    with pytest.raises(Exception, match="not connected"):
        bot.state()
    bot.stop()  # safe before connect
    bot.close()
    for bad in ({"node_name": "has space"}, {"domain_id": 300}, {"setpoint_topic": "a//b"},
                {"home": [0, 0, float("nan")]}):
        with pytest.raises(ValueError):
            Ros2Robot(**bad)


def test_state_is_home_then_the_last_command_until_a_pose_arrives() -> None:
    bot = Ros2Robot(domain_id=DOMAIN, home=p(0.1, 0.2, 0.3), state_topic="nobody/publishes")
    with bot:
        s = bot.state()
        assert np.allclose(s.x, [0.1, 0.2, 0.3]) and s.speed == 0 and not s.stopped
        bot.command(Setpoint(p(0.4, 0.5, 0.6), 0.05, 2.0))
        assert np.allclose(bot.state().x, [0.4, 0.5, 0.6]) and not bot.received
    assert not bot.connected


def test_sends_setpoints_speed_force_and_reads_the_echo(arm: Arm, robot: Ros2Robot) -> None:
    xs = [np.array([0.1 + 0.01 * i, 0.2, 0.3]) for i in range(5)]
    for i, x in enumerate(xs):
        robot.command(Setpoint(x, 0.01 * i, 1.0 + i))
    assert eventually(lambda: len(arm.setpoints) == 5 and len(arm.forces) == 5)
    with arm.lock:
        assert np.allclose(arm.setpoints, xs)
        assert arm.frames == ["base_link"] * 5
        assert arm.speeds == pytest.approx([0.01 * i for i in range(5)])
        assert arm.forces == pytest.approx([1.0 + i for i in range(5)])
    assert eventually(lambda: arm.stops == [False])  # connect() released the latch (late-joiner)
    echoed = xs[-1] + [0.001, 0, 0]
    assert eventually(lambda: bool(np.allclose(robot.state().x, echoed)))
    assert robot.received and robot.sent == 5
    assert eventually(lambda: robot.state().force == pytest.approx(5.0))


def test_stop_latches_until_release(arm: Arm, robot: Ros2Robot) -> None:
    robot.command(Setpoint(p(0.1, 0.2, 0.3)))
    stopper = threading.Thread(target=robot.stop)  # from another thread
    stopper.start()
    stopper.join(2.0)
    assert robot.state().stopped
    robot.command(Setpoint(p(0.5, 0.5, 0.5)))
    robot.stop()  # twice is fine
    assert eventually(lambda: arm.stops[-1:] == [True] and len(arm.setpoints) == 1)
    assert robot.dropped == 1 and robot.sent == 1
    robot.release()
    robot.command(Setpoint(p(0.2, 0.2, 0.2)))
    assert eventually(lambda: len(arm.setpoints) == 2)
    assert np.allclose(arm.setpoints[-1], [0.2, 0.2, 0.2]) and arm.stops[-1] is False


def test_a_late_driver_reads_the_latched_stop() -> None:
    bot = Ros2Robot(domain_id=DOMAIN, node_name="late_test")
    with bot:
        bot.stop()
        late = Arm(DOMAIN)
        try:
            assert eventually(lambda: late.stops[-1:] == [True])
        finally:
            late.close()


def test_close_publishes_a_final_stop(arm: Arm) -> None:
    bot = Ros2Robot(domain_id=DOMAIN)
    bot.connect()
    assert arm.connected_to(bot)
    bot.close()
    assert eventually(lambda: arm.stops[-1:] == [True])


def test_reconnects_after_close_and_waits_for_the_first_pose(arm: Arm) -> None:
    bot = Ros2Robot(domain_id=DOMAIN, home=p(0.1, 0.2, 0.3))
    for _ in range(2):
        bot.connect()
        assert arm.connected_to(bot) and not bot.received
        assert not bot.wait_for_driver(0.05, pose=True)  # the arm only echoes setpoints
        bot.command(Setpoint(p(0.3, 0.2, 0.1)))
        assert bot.wait_for_driver(WAIT_S, pose=True)
        assert eventually(lambda: bool(np.allclose(bot.state().x, [0.301, 0.2, 0.1])))
        bot.close()
        bot.stop()  # after close: a no-op
        assert eventually(lambda: arm.pose_pub.get_subscription_count() == 0)  # it has gone
    assert eventually(lambda: len(arm.setpoints) == 2 and arm.stops.count(True) == 2)


def test_two_robots_coexist_in_one_process(arm: Arm) -> None:
    a = Ros2Robot(domain_id=DOMAIN, node_name="bridge_a")
    b = Ros2Robot(domain_id=DOMAIN, node_name="bridge_b", namespace="/other")
    with a, b:
        assert a.wait_for_driver(WAIT_S)
        assert b.listeners == 0  # /other/bridge/setpoint has no arm
        a.command(Setpoint(p(1.0, 2.0, 3.0)))
        b.command(Setpoint(p(9.0, 9.0, 9.0)))
        assert eventually(lambda: len(arm.setpoints) >= 1)
        time.sleep(0.1)
        assert np.allclose(arm.setpoints, [[1.0, 2.0, 3.0]])


def test_factory_builds_it_by_name() -> None:
    bot = make_robot("ros2", home=p(0.0, 0.0, 0.1), landmarks=None, domain_id=DOMAIN)
    assert isinstance(bot, Ros2Robot) and bot.name == "ros2" and not bot.connected


def test_executor_drives_it_for_a_second_at_50_hz(arm: Arm, robot: Ros2Robot) -> None:
    x = np.array([[0.1, 0.2, 0.3], [0.15, 0.2, 0.3]])  # 5 cm at 5 cm/s: 1 s
    traj = Trajectory.from_arrays(x, np.full(2, 0.05), np.array([2.0, 2.0]))
    ex = Executor(robot, traj, rate_hz=50.0, clock=RealClock())
    ex.start()
    ex.spawn()
    try:
        assert ex.wait(5.0), "the executor did not finish within 5 s"
    finally:
        ex.stop("test over")
        ex.shutdown()
    assert ex.error is None
    ticks = list(ex.trace or ())
    assert ex.phase is Phase.STOPPED and len(ticks) >= 40
    assert eventually(lambda: len(arm.setpoints) == len(ticks))
    with arm.lock:
        assert np.allclose(arm.setpoints, [t.x for t in ticks])
        assert arm.forces == pytest.approx([2.0] * len(ticks))
    assert np.allclose(arm.setpoints[-1], x[-1], atol=1e-6)
    # the measured pose read by each tick is an echo of some earlier command
    # state() read each tick either an echo of an earlier command or, before the first echo came
    # in, the last command: echoes once they flow
    sent = np.array(arm.setpoints)
    echoes = sent + p(0.001, 0.0, 0.0)

    def among(m: np.ndarray, xs: np.ndarray) -> bool:
        return bool(np.min(np.linalg.norm(xs - m, axis=1)) < 1e-9)

    kinds = ["echo" if among(t.measured_x, echoes) else "command" if among(t.measured_x, sent)
             else "home" if np.allclose(t.measured_x, x[0]) else "?" for t in ticks]
    assert "?" not in kinds and kinds.count("echo") >= len(ticks) // 2
    first = kinds.index("echo")
    assert set(kinds[first:]) == {"echo"}
    assert eventually(lambda: arm.stops[-1:] == [True])


def test_factory_says_how_to_install_when_rclpy_is_missing(monkeypatch: pytest.MonkeyPatch) -> None:
    import importlib.util

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "rclpy" else real(name, *a))
    with pytest.raises(BackendError, match=r"pip install 'bridge-hri\[ros\]'"):
        make_robot("ros2")


def test_an_executor_restart_after_stop_releases_the_robot(arm: Arm, robot: Ros2Robot) -> None:
    x = np.array([[0.1, 0.2, 0.3], [0.11, 0.2, 0.3]])
    traj = Trajectory.from_arrays(x, np.full(2, 0.05), np.array([0.0, 0.0]))
    ex = Executor(robot, traj, rate_hz=50.0, clock=RealClock())
    ex.start()
    ex.tick()
    ex.stop("heard stop")
    ex.tick()  # stopped: nothing is sent
    assert robot.state().stopped and robot.sent == 1
    ex.start()  # a new start releases the robot's latch, then moves again
    ex.tick()
    assert eventually(lambda: len(arm.setpoints) == 2 and arm.stops[-2:] == [True, False])
    assert robot.sent == 2 and not robot.state().stopped
