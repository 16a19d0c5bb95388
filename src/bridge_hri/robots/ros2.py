"""A ROS 2 robot backend: setpoints out, the arm's measured pose and wrench in, through rclpy.

The bridge publishes what the executor commands and an arm driver (the other side, any language)
turns it into motion. Topic contract, relative to ``namespace`` (all names configurable):

==========================  ============================  ====================================
topic                       type                          meaning
==========================  ============================  ====================================
``bridge/setpoint``   out   geometry_msgs/PoseStamped     tool position to track now [m]:
                                                          ``pose.position``; orientation is
                                                          identity and not a command (keep the
                                                          tool's own); ``header.frame_id`` =
                                                          ``frame_id`` (default "base_link"),
                                                          ``header.stamp`` = the node's clock
``bridge/speed``      out   std_msgs/Float64              planned tool speed there [m/s], >= 0
``bridge/force_target`` out std_msgs/Float64              contact force to apply [N], >= 0
``bridge/stop``       out   std_msgs/Bool                 True: halt at once and ignore
                                                          setpoints until False. False is sent
                                                          on connect() and release()
``bridge/ee_pose``    in    geometry_msgs/PoseStamped     measured tool position [m], same frame
``bridge/ee_wrench``  in    geometry_msgs/WrenchStamped   measured wrench; the contact force
                                                          is the norm of ``wrench.force`` [N]
==========================  ============================  ====================================

Per command() the speed and force targets go out first, then the setpoint; DDS keeps order within a
topic but not across topics, so a driver should use the latest value of each. Outgoing topics are
reliable, keep-last 10 (they match reliable and best-effort subscribers); ``bridge/stop`` is
reliable and transient-local, depth 1, so a driver that joins late still reads the latest stop
state (subscribe reliable + transient-local; with depth 1 a stop released within milliseconds can
be seen only as its release, depth 10 sees every change). The two incoming topics are subscribed
best-effort (sensor-data QoS), which matches either kind of publisher. A driver should also hold
position when setpoints stop arriving (a watchdog of a few control periods): close() publishes stop
True and waits briefly for it to be acknowledged, but a killed process sends nothing.

Stop latches here too: stop() publishes True at once from the calling thread (no lock waited on
first), and from then on command() publishes nothing (each dropped setpoint is counted in
``dropped``) until connect() or release(). A command already in flight on another thread is
followed by a second stop True, the pattern :meth:`bridge_hri.runtime.executor.Executor.stop` uses.
Executor.start() does not call release(): after a stop, call it before starting again.

After connect(), :meth:`Ros2Robot.wait_for_driver` blocks until a driver subscribes to the
setpoints (and, with ``pose=True``, its first pose has arrived): setpoints sent before discovery
reach nobody.

state(): the latest received pose, the velocity as a finite difference of the last two poses
(their header stamps when both are set and increasing, else their arrival times), and the latest
wrench's force norm (0 until one arrives). Until a first pose arrives it reports the last
commanded position (``home`` before any command; the origin without one) with zero velocity, so
the executor starts where it was asked to. ``time`` is the injected clock when the pose arrived
(when state() was called while none has). ``received`` says whether a pose has come in.

Each Ros2Robot owns its own rclpy ``Context`` (several coexist in one process, and the user's
global ``rclpy.init`` is untouched), initialised with ``args=[]`` (the process's command line is
not read), ``domain_id`` (None: ROS_DOMAIN_ID, else 0) and no signal handlers; its node spins on a
``SingleThreadedExecutor`` in a daemon thread. The backend sets no environment variables. Set
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` in the environment (before connect) to keep discovery
on this machine, as the tests do; rcl reads it, and ROS_LOG_DIR, at init.

Installing: ``pip install 'bridge-hri[ros]'`` (the ros-kilted-* wheels from PyPI: rclpy, std-msgs,
geometry-msgs, rmw-fastrtps-cpp). Those wheels need no sourced ROS setup, but their shared
libraries are found through ``LD_LIBRARY_PATH``, which only works if set before the process
starts: the ``ros-wheels-bootstrapper`` wheel installs a ``.pth`` file that, at every Python
start-up, sets it and re-executes the interpreter once (guarded by
``_ROS_WHEELS_BOOTSTRAP_COMPLETE``). Then ``import rclpy`` works as usual. Where that step is
skipped (``python -S``, an embedded interpreter, a child process started with the guard variable
but a scrubbed ``LD_LIBRARY_PATH``), connect() raises BackendError saying so.
"""

from __future__ import annotations

import math
import re
import threading
import time
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np

from bridge_hri.errors import BackendError
from bridge_hri.robots.base import RobotBase, RobotState, Setpoint
from bridge_hri.trajectory import FloatArray

QUEUE_DEPTH = 10  # keep-last depth of the outgoing command topics
STOP_ACK_S = 0.5  # [s] close() waits at most this long for the final stop to be acknowledged
SPIN_JOIN_S = 2.0  # [s] close() waits at most this long for the spin thread
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")  # a ROS node name
_TOPIC = re.compile(r"^~?/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$")  # a topic name


def _import_ros() -> dict[str, Any]:
    """rclpy and the message classes, or BackendError explaining how to get them."""
    try:
        import rclpy
        from geometry_msgs.msg import PoseStamped, WrenchStamped
        from rclpy.context import Context
        from rclpy.duration import Duration
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.node import Node
        from rclpy.qos import (
            DurabilityPolicy,
            QoSProfile,
            ReliabilityPolicy,
            qos_profile_sensor_data,
        )
        from rclpy.signals import SignalHandlerOptions
        from std_msgs.msg import Bool, Float64

        with warnings.catch_warnings():  # its old lark-parser imports the deprecated sre_parse
            warnings.filterwarnings("ignore", r"module 'sre_\w+' is deprecated",
                                    DeprecationWarning)
            import rosidl_generator_py  # noqa: F401  (node creation would import it later)
    except ImportError as e:
        hint = ("pip install 'bridge-hri[ros]'" if getattr(e, "name", None) in
                ("rclpy", "std_msgs", "geometry_msgs") else
                "rclpy's shared libraries are not on LD_LIBRARY_PATH: the ros-wheels-bootstrapper "
                ".pth sets it at interpreter start-up, so start a fresh python (not -S) or "
                "reinstall 'bridge-hri[ros]'")
        raise BackendError(f"robot 'ros2' cannot load ROS 2 ({e}); {hint}") from e
    return {"rclpy": rclpy, "Context": Context, "Node": Node, "Duration": Duration,
            "Executor": SingleThreadedExecutor, "QoSProfile": QoSProfile,
            "Reliability": ReliabilityPolicy, "Durability": DurabilityPolicy,
            "sensor_qos": qos_profile_sensor_data, "NoSignals": SignalHandlerOptions.NO,
            "PoseStamped": PoseStamped, "WrenchStamped": WrenchStamped, "Bool": Bool,
            "Float64": Float64}


def _stamp_s(header: Any) -> float:
    """A header stamp in seconds (0 when unset)."""
    return float(header.stamp.sec) + 1e-9 * float(header.stamp.nanosec)


class Ros2Robot(RobotBase):
    """The Robot protocol over ROS 2 topics; see the module docstring for the contract."""

    name = "ros2"

    def __init__(
        self,
        *,
        node_name: str = "bridge_hri",  # ROS node name
        namespace: str = "",  # ROS namespace of the node (and so of relative topics)
        domain_id: int | None = None,  # ROS domain; None: ROS_DOMAIN_ID, else 0
        frame_id: str = "base_link",  # header.frame_id of published setpoints
        setpoint_topic: str = "bridge/setpoint",  # out, geometry_msgs/PoseStamped [m]
        speed_topic: str = "bridge/speed",  # out, std_msgs/Float64 [m/s]
        force_topic: str = "bridge/force_target",  # out, std_msgs/Float64 [N]
        stop_topic: str = "bridge/stop",  # out, std_msgs/Bool, transient-local
        state_topic: str = "bridge/ee_pose",  # in, geometry_msgs/PoseStamped [m]
        wrench_topic: str = "bridge/ee_wrench",  # in, geometry_msgs/WrenchStamped [N]
        home: FloatArray | None = None,  # (3,) reported position before any pose or command
        landmarks: object = None,  # accepted for make_robot(); the arm measures force itself
        clock: Callable[[], float] = time.perf_counter,  # [s] for RobotState.time
    ) -> None:
        del landmarks
        if not _NAME.match(node_name):
            raise ValueError(f"node_name must be letters, digits and _, got {node_name!r}")
        if namespace and not _TOPIC.match(namespace.lstrip("/")):
            raise ValueError(f"namespace must be a ROS name like '/arm', got {namespace!r}")
        if domain_id is not None and not (isinstance(domain_id, int) and 0 <= domain_id <= 232):
            raise ValueError(f"domain_id must be an int in 0..232 (0-101 and 215-232 are safe "
                             f"on Linux), got {domain_id!r}")
        self.topics = {"setpoint": setpoint_topic, "speed": speed_topic, "force": force_topic,
                       "stop": stop_topic, "state": state_topic, "wrench": wrench_topic}
        for role, topic in self.topics.items():
            if not _TOPIC.match(topic):
                raise ValueError(f"{role} topic must be a ROS topic name, got {topic!r}")
        self.node_name = node_name
        self.namespace = namespace
        self.domain_id = domain_id
        self.frame_id = frame_id
        self._home = np.zeros(3) if home is None else np.array(home, dtype=np.float64).reshape(3)
        if not np.isfinite(self._home).all():
            raise ValueError(f"home must be 3 finite numbers, got {home!r}")
        self._clock = clock
        self._lock = threading.Lock()  # guards the measured state below
        self._send = threading.Lock()  # held while a command is checked and published
        self._halt = threading.Event()  # the stop latch
        self._ros: dict[str, Any] = {}
        self._ctx: Any = None
        self._node: Any = None
        self._exec: Any = None
        self._thread: threading.Thread | None = None
        self._pub: dict[str, Any] = {}
        self._state_sub: Any = None
        self._reset_state()
        self.sent = 0  # setpoints published
        self.dropped = 0  # setpoints not published because stop had latched

    def _reset_state(self) -> None:
        self._x = self._home.copy()
        self._vel = np.zeros(3)
        self._force = 0.0
        self._t_pose: tuple[float, float] | None = None  # latest pose's (stamp, arrival) [s]
        self._t_clock: float | None = None  # injected clock at its arrival [s]
        self.received = False  # a pose has come in since connect()

    # lifecycle ----------------------------------------------------------------------------------
    def connect(self) -> None:
        if self.connected:
            self.release()
            return
        ros = self._ros = _import_ros()
        ctx = ros["Context"]()
        ros["rclpy"].init(args=[], context=ctx, domain_id=self.domain_id,
                          signal_handler_options=ros["NoSignals"])
        try:
            node = ros["Node"](self.node_name, namespace=self.namespace or None, context=ctx,
                               use_global_arguments=False, start_parameter_services=False)
            cmd_qos = ros["QoSProfile"](depth=QUEUE_DEPTH,
                                        reliability=ros["Reliability"].RELIABLE)
            stop_qos = ros["QoSProfile"](depth=1, reliability=ros["Reliability"].RELIABLE,
                                         durability=ros["Durability"].TRANSIENT_LOCAL)
            t = self.topics
            self._pub = {
                "setpoint": node.create_publisher(ros["PoseStamped"], t["setpoint"], cmd_qos),
                "speed": node.create_publisher(ros["Float64"], t["speed"], cmd_qos),
                "force": node.create_publisher(ros["Float64"], t["force"], cmd_qos),
                "stop": node.create_publisher(ros["Bool"], t["stop"], stop_qos),
            }
            self._state_sub = node.create_subscription(ros["PoseStamped"], t["state"],
                                                       self._on_pose, ros["sensor_qos"])
            node.create_subscription(ros["WrenchStamped"], t["wrench"], self._on_wrench,
                                     ros["sensor_qos"])
            executor = ros["Executor"](context=ctx)
            executor.add_node(node)
        except Exception:
            ctx.try_shutdown()
            raise
        self._ctx, self._node, self._exec = ctx, node, executor
        with self._lock:
            self._reset_state()
        self._thread = threading.Thread(target=executor.spin, name=f"ros2-{self.node_name}",
                                        daemon=True)
        self._thread.start()
        super().connect()
        self.release()

    def close(self) -> None:
        """Publish stop True, wait briefly for its acknowledgement, shut the node down."""
        if not self.connected:
            return
        self.stop()
        stop_pub = self._pub["stop"]
        if stop_pub.get_subscription_count() > 0:
            stop_pub.wait_for_all_acked(self._ros["Duration"](seconds=STOP_ACK_S))
        super().close()
        self._exec.shutdown(timeout_sec=SPIN_JOIN_S)
        if self._thread is not None:
            self._thread.join(SPIN_JOIN_S)
        self._node.destroy_node()
        self._ctx.try_shutdown()
        self._ctx = self._node = self._exec = self._thread = self._state_sub = None
        self._pub = {}

    @property
    def listeners(self) -> int:
        """How many subscribers the setpoint topic has (0 when not connected)."""
        pub = self._pub.get("setpoint")
        return 0 if pub is None else int(pub.get_subscription_count())

    @property
    def sources(self) -> int:
        """How many publishers of the measured pose have been discovered (0 when not connected)."""
        return 0 if self._node is None else int(
            self._node.count_publishers(self._state_sub.topic_name))

    def wait_for_driver(self, timeout_s: float = 5.0, *, pose: bool = False) -> bool:
        """Block until an arm driver subscribes to the setpoints and, with ``pose``, its first
        pose has come in (``timeout_s`` real seconds at most); True if so.

        Setpoints published before discovery completes reach nobody, and until a pose arrives
        state() reports ``home``, so call this after connect() and before the executor starts.
        """
        self._require_connected()
        deadline = time.monotonic() + timeout_s
        while self.listeners == 0 or (pose and not self.received):
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return True

    # the protocol -------------------------------------------------------------------------------
    def state(self) -> RobotState:
        self._require_connected()
        with self._lock:
            t = self._t_clock if self._t_clock is not None else self._clock()
            return RobotState(self._x.copy(), self._vel.copy(), self._force, t,
                              self._halt.is_set())

    def command(self, setpoint: Setpoint) -> None:
        self._require_connected()
        with self._send:
            if self._halt.is_set():
                self.dropped += 1
                return
            ros = self._ros
            self._pub["speed"].publish(ros["Float64"](data=setpoint.v))
            self._pub["force"].publish(ros["Float64"](data=setpoint.f))
            msg = ros["PoseStamped"]()
            msg.header.stamp = self._node.get_clock().now().to_msg()
            msg.header.frame_id = self.frame_id
            msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (
                float(v) for v in setpoint.x)
            msg.pose.orientation.w = 1.0
            self._pub["setpoint"].publish(msg)
            self.sent += 1
            if not self.received:
                with self._lock:
                    self._x = np.array(setpoint.x)

    def stop(self) -> None:
        """Publish stop True now and latch (no setpoints until connect() or release())."""
        self._halt.set()
        pub = self._pub.get("stop")
        if pub is None:  # not connected: nothing is moving on our account
            return
        sent = self.sent
        try:
            pub.publish(self._ros["Bool"](data=True))
            with self._send:  # a command that slipped out meanwhile gets a stop after it
                if self.sent != sent:
                    pub.publish(self._ros["Bool"](data=True))
        except Exception:
            if self.connected:
                raise  # else close() destroyed the publisher meanwhile, after its own stop

    def release(self) -> None:
        """Undo the stop latch: publish stop False and accept setpoints again."""
        self._require_connected()
        with self._send:
            self._halt.clear()
            self._pub["stop"].publish(self._ros["Bool"](data=False))

    # subscriptions (on the spin thread) ---------------------------------------------------------
    def _on_pose(self, msg: Any) -> None:
        p = msg.pose.position
        x = np.array([p.x, p.y, p.z], dtype=np.float64)
        if not np.isfinite(x).all():
            return
        stamp, arrived = _stamp_s(msg.header), time.perf_counter()
        with self._lock:
            if self.received and self._t_pose is not None:
                prev_stamp, prev_arrived = self._t_pose
                dt = (stamp - prev_stamp if stamp > 0 and prev_stamp > 0 and stamp > prev_stamp
                      else arrived - prev_arrived)
                if dt > 0:
                    self._vel = (x - self._x) / dt
            self._x, self._t_pose, self._t_clock = x, (stamp, arrived), self._clock()
            self.received = True

    def _on_wrench(self, msg: Any) -> None:
        f = msg.wrench.force
        force = math.sqrt(f.x * f.x + f.y * f.y + f.z * f.z)
        if math.isfinite(force):
            with self._lock:
                self._force = force
