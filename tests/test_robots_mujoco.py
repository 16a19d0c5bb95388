"""The MuJoCo Stretch 3 backend: the model loads, IK tracks the scratching path under the speed
cap, stop holds, joint limits hold, the factory builds it and the executor drives it."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

pytest.importorskip("mujoco", reason="the mujoco robot needs mujoco: pip install 'bridge-hri[sim]'")
pytest.importorskip("stretch_urdf",
                    reason="the mujoco robot needs hello-robot-stretch-urdf: "
                           "pip install 'bridge-hri[sim]'")

from bridge_hri.errors import BackendError
from bridge_hri.files import load_scene
from bridge_hri.robots import make_robot
from bridge_hri.robots.base import Robot, Setpoint
from bridge_hri.robots.mujoco_stretch import MujocoStretch
from bridge_hri.robots.stretch_model import ARM_JOINTS, BasePose
from bridge_hri.runtime.clock import FakeClock
from bridge_hri.runtime.executor import Executor, Phase
from bridge_hri.scene import Scene

DT = 0.02  # [s] the executor's 50 Hz control period
V_MAX = 0.1  # [m/s] the paper's cap
TRACK_TOL = 0.005  # [m] tool to last setpoint while the path moves at <= 0.04 m/s
SETTLED_TOL = 0.001  # [m] tool to the final setpoint after 1 s at rest


@pytest.fixture(scope="module")
def scratching() -> Scene:
    return load_scene("scratching")


def robot(scene: Scene | None = None, home: object = None) -> tuple[FakeClock, MujocoStretch]:
    clock = FakeClock()
    start = scene.trajectory.x[0] if scene is not None and home is None else home
    bot = MujocoStretch(home=None if start is None else np.asarray(start),
                        landmarks=None if scene is None else scene.landmarks, clock=clock.now)
    bot.connect()
    return clock, bot


def test_model_loads_at_home(scratching: Scene) -> None:
    bot = MujocoStretch(home=scratching.trajectory.x[0])
    assert bot.model is None  # the constructor does no I/O
    assert isinstance(bot, Robot)
    clock = FakeClock()
    bot = MujocoStretch(home=scratching.trajectory.x[0], clock=clock.now)
    with bot:
        assert bot.model.nu == 9 and bot.model.njnt == 9
        s = bot.state()
        assert np.allclose(s.x, scratching.trajectory.x[0], atol=1e-4)
        assert s.speed == 0.0 and not s.stopped
        q = bot.joint_positions()
        assert set(q) >= {"base_translation", "joint_lift", "arm", "joint_wrist_yaw"}
        assert 0.0 <= q["arm"] <= 0.52 and 0.0 <= q["joint_lift"] <= 1.1
    with MujocoStretch(clock=clock.now) as rest:  # no home: the REST posture, arm along +x
        q = rest.joint_positions()
        assert q["joint_lift"] == pytest.approx(0.8) and q["arm"] == pytest.approx(0.2)
        x = rest.state().x
        assert x[0] == pytest.approx(0.285 + 0.2, abs=0.002) and 0.85 < x[2] < 0.95


def test_tracks_the_scratching_path_under_the_cap(scratching: Scene) -> None:
    """Setpoints at the trajectory's own timing, 50 Hz: the tool stays within TRACK_TOL of the
    previous setpoint all the way and is never faster than V_MAX."""
    traj = scratching.trajectory
    clock, bot = robot(scratching)
    errors, speeds = [], []
    last = traj.x[0]
    t = float(traj.t[0])
    while t < float(traj.t[-1]):
        t += DT
        clock.advance(DT)
        s = bot.state()
        errors.append(float(np.linalg.norm(s.x - last)))
        speeds.append(s.speed)
        sample = traj.sample(t)
        bot.command(Setpoint(sample.x, sample.v, sample.f))
        last = sample.x
    for _ in range(50):
        clock.advance(DT)
        bot.state()
    assert max(errors) <= TRACK_TOL
    assert max(speeds) <= V_MAX
    assert np.linalg.norm(bot.state().x - traj.x[-1]) <= SETTLED_TOL


def test_a_far_setpoint_is_approached_at_v_max_at_most() -> None:
    home = np.array([0.40, -0.10, 0.90])
    clock, bot = robot(home=home)
    goal = home + np.array([0.25, 0.15, -0.10])  # 0.31 m away
    bot.command(Setpoint(goal))
    path = []
    for _ in range(200):  # 4 s
        clock.advance(DT)
        path.append(bot.state())
    speeds = [s.speed for s in path]
    assert max(speeds) <= V_MAX
    assert max(speeds) >= 0.9 * V_MAX
    dist = float(np.linalg.norm(goal - home))
    arrive = next(i for i, s in enumerate(path) if np.linalg.norm(s.x - goal) < 0.002)
    assert (arrive + 1) * DT >= dist / V_MAX
    assert np.linalg.norm(path[-1].x - goal) <= SETTLED_TOL


def test_stop_holds_the_joints() -> None:
    home = np.array([0.40, -0.10, 0.90])
    clock, bot = robot(home=home)
    bot.command(Setpoint(home + np.array([0.3, 0.0, 0.0])))
    for _ in range(50):
        clock.advance(DT)
        bot.state()
    bot.stop()
    bot.stop()  # idempotent
    held = bot.state()
    assert held.stopped
    for _ in range(50):
        clock.advance(DT)
        bot.state()
    s = bot.state()
    assert np.linalg.norm(s.x - held.x) <= 0.002  # braking from 0.1 m/s, then held
    assert s.speed < 1e-3 and s.force == 0.0
    before = bot.joint_positions()
    clock.advance(1.0)
    assert bot.joint_positions() == pytest.approx(before, abs=1e-6)
    bot.command(Setpoint(home))  # moving again after a stop, from where it is held
    assert not bot.state().stopped


def test_out_of_reach_keeps_the_joints_in_their_limits() -> None:
    clock, bot = robot(home=np.array([0.5, 0.0, 0.9]))
    bot.command(Setpoint([2.0, 1.5, 2.0]))
    for _ in range(250):
        clock.advance(DT)
        bot.state()
    m, q = bot.model, bot.data.qpos
    assert np.all(q >= m.jnt_range[:, 0] - 1e-3) and np.all(q <= m.jnt_range[:, 1] + 1e-3)
    assert bot.joint_positions()["arm"] == pytest.approx(0.13 * len(ARM_JOINTS), abs=2e-3)
    assert np.isfinite(bot.state().x).all()


def test_home_out_of_reach_fails_on_connect() -> None:
    with pytest.raises(BackendError, match="out of the Stretch's reach"):
        MujocoStretch(home=np.array([3.0, 0.0, 0.9])).connect()


def test_force_is_the_target_on_the_skin_only(scratching: Scene) -> None:
    wrist = scratching.landmarks.position("left wrist")
    clock, bot = robot(scratching, home=wrist + np.array([0.0, 0.0, 0.03]))
    bot.command(Setpoint(wrist + np.array([0.0, 0.0, 0.03]), 0.0, 4.0))
    clock.advance(DT)
    assert bot.state().force == 4.0
    bot.command(Setpoint(wrist + np.array([0.0, 0.0, 0.25]), 0.0, 4.0))
    for _ in range(200):
        clock.advance(DT)
        bot.state()
    assert bot.state().force == 0.0


def test_base_pose_moves_the_robot() -> None:
    home = np.array([0.45, -0.10, 0.90])
    clock, bot = robot(home=home)
    q0 = bot.joint_positions()
    moved = MujocoStretch(home=home, base=BasePose(x=-0.18), clock=clock.now)
    moved.connect()
    assert np.allclose(moved.state().x, home, atol=1e-4)
    assert moved.joint_positions()["arm"] == pytest.approx(q0["arm"] + 0.05, abs=1e-4)


def test_factory_builds_it_by_name(scratching: Scene, monkeypatch: pytest.MonkeyPatch) -> None:
    bot = make_robot("mujoco", home=scratching.trajectory.x[0], landmarks=scratching.landmarks)
    assert isinstance(bot, MujocoStretch) and bot.model is None
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "stretch_urdf" else real(name, *a))
    with pytest.raises(BackendError, match=r"hello-robot-stretch-urdf.*bridge-hri\[sim\]"):
        make_robot("mujoco")


def test_the_executor_drives_it(scratching: Scene) -> None:
    clock, bot = robot(scratching)
    ex = Executor(bot, scratching.trajectory, clock=clock, v_max=V_MAX)
    ex.start()
    for _ in range(150):  # 3 s
        clock.advance(DT)
        ex.tick()
    ex.pause()
    for _ in range(50):  # 1 s: decelerate, rest
        clock.advance(DT)
        ex.tick()
    assert ex.phase is Phase.PAUSED
    ex.resume()
    for _ in range(50):
        clock.advance(DT)
        ex.tick()
    ticks = list(ex.trace or ())
    assert ex.progress > 0.05
    cmd = np.array([t.x for t in ticks])
    measured = np.array([t.measured_x for t in ticks])
    assert np.max(np.linalg.norm(measured[1:] - cmd[:-1], axis=1)) <= TRACK_TOL
    assert max(t.measured_speed for t in ticks) <= V_MAX
    assert all(t.measured_force in (0.0, t.force) for t in ticks[1:])
    ex.stop("test")
    assert bot.state().stopped and ex.tick() is None


def test_force_from_contacts_when_the_body_is_in_the_world(scratching: Scene) -> None:
    """With body geoms the force is MuJoCo's contact force on the gripper, not the target."""
    wrist = scratching.landmarks.position("left wrist")
    clock = FakeClock()
    bot = MujocoStretch(home=wrist + np.array([0.0, 0.0, 0.12]), landmarks=scratching.landmarks,
                        clock=clock.now, body_radius=0.02)
    bot.connect()
    n_world = int(np.sum(bot.model.geom_bodyid == 0))
    assert n_world == len(scratching.landmarks) + 4  # spheres + both arms' two segments
    forces = []
    for dz in (0.10, 0.03, 0.02):
        bot.command(Setpoint(wrist + np.array([0.0, 0.0, dz]), 0.0, 3.0))
        for _ in range(100):
            clock.advance(DT)
            bot.state()
        forces.append(bot.state().force)
    assert forces[0] == 0.0
    assert 3.0 != forces[1] > 0.0
    assert forces[2] > forces[1]  # a position servo pushed deeper presses harder
    assert bot.state().x[2] > wrist[2] + 0.02  # the gripper rests on the limb, not inside it
