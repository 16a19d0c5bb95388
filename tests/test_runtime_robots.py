"""Robot backends: the simulator's tracking, speed limit and contact force; the fake's record."""

from __future__ import annotations

import numpy as np
import pytest

from bridge_hri.errors import BackendError, ConfigError
from bridge_hri.files import load_scene
from bridge_hri.robots import make_robot
from bridge_hri.robots.base import Robot, RobotState, Setpoint
from bridge_hri.robots.fake import FakeRobot
from bridge_hri.robots.sim import SimRobot, distance_to_body
from bridge_hri.runtime.clock import FakeClock


def sim(home: list[float] | None = None) -> tuple[FakeClock, SimRobot]:
    scene = load_scene("scratching")
    clock = FakeClock()
    bot = SimRobot(home=np.array(home if home is not None else scene.trajectory.x[0]),
                   landmarks=scene.landmarks, clock=clock.now)
    bot.connect()
    return clock, bot


def test_backends_satisfy_the_protocol() -> None:
    assert isinstance(SimRobot(), Robot)
    assert isinstance(FakeRobot(), Robot)


def test_factory_names() -> None:
    assert isinstance(make_robot(), SimRobot)
    assert isinstance(make_robot("fake"), FakeRobot)
    with pytest.raises(ConfigError, match="available: sim, fake"):
        make_robot("hal9000")
    with pytest.raises(ConfigError, match="not available yet"):
        make_robot("stretch")


def test_commands_need_a_connection() -> None:
    with pytest.raises(BackendError, match="connect"):
        SimRobot().command(Setpoint(np.zeros(3)))
    with SimRobot() as bot:
        bot.command(Setpoint(np.zeros(3)))


def test_setpoint_validation() -> None:
    with pytest.raises(ValueError):
        Setpoint(np.array([0.0, 0.0]))
    with pytest.raises(ValueError):
        Setpoint(np.zeros(3), v=-1.0)
    with pytest.raises(ValueError):
        Setpoint(np.array([0.0, np.nan, 0.0]))


def test_speed_limit_on_a_far_target() -> None:
    clock, bot = sim([0.0, 0.0, 1.0])
    bot.command(Setpoint(np.array([1.0, 0.0, 1.0])))
    for _ in range(50):
        clock.advance(0.02)
        s = bot.state()
        assert s.speed <= bot.v_max + 1e-12
    assert s.x[0] == pytest.approx(0.1, abs=1e-9)  # 1 s at v_max


def test_follows_a_moving_setpoint_at_its_speed() -> None:
    clock, bot = sim([0.0, 0.0, 1.0])
    v = 0.03
    for k in range(1, 200):
        clock.advance(0.02)
        bot.command(Setpoint(np.array([v * 0.02 * k, 0.0, 1.0]), v=v))
    clock.advance(0.02)
    s = bot.state()
    assert s.speed == pytest.approx(v, rel=0.05)
    assert abs(s.x[0] - v * 0.02 * 199) < 0.003  # a few mm behind


def test_contact_force_on_the_forearm_only() -> None:
    scene = load_scene("scratching")
    on_arm = scene.trajectory.x[3]  # scratching stroke just above the left forearm
    above = scene.trajectory.x[0]  # approach, 25 cm away
    assert distance_to_body(on_arm, scene.landmarks) < 0.05 < distance_to_body(above,
                                                                               scene.landmarks)
    clock, bot = sim(list(on_arm))
    bot.command(Setpoint(on_arm, v=0.0, f=2.0))
    clock.advance(0.02)
    assert bot.state().force == pytest.approx(2.0)
    clock, bot = sim(list(above))
    bot.command(Setpoint(above, v=0.0, f=2.0))
    clock.advance(0.02)
    assert bot.state().force == 0.0


def test_stop_halts_until_the_next_command() -> None:
    clock, bot = sim([0.0, 0.0, 1.0])
    bot.command(Setpoint(np.array([1.0, 0.0, 1.0])))
    clock.advance(0.2)
    x = bot.state().x
    bot.stop()
    clock.advance(1.0)
    s = bot.state()
    assert s.stopped and s.speed == 0.0 and s.force == 0.0
    assert np.allclose(s.x, x)
    bot.stop()  # twice is fine
    bot.command(Setpoint(np.array([1.0, 0.0, 1.0])))
    clock.advance(0.1)
    assert not bot.state().stopped and bot.state().x[0] > x[0]


def test_fake_records_everything() -> None:
    clock = FakeClock()
    bot = FakeRobot(clock=clock.now)
    with bot:
        bot.command(Setpoint(np.array([0.1, 0.0, 0.0]), v=0.05, f=1.0))
        clock.advance(1.0)
        bot.command(Setpoint(np.array([0.2, 0.0, 0.0]), v=0.05, f=1.0))
        bot.stop()
        s = bot.state()
    assert [c.kind for c in bot.calls] == ["connect", "command", "command", "stop", "close"]
    assert np.allclose(bot.commands[1].x, [0.2, 0.0, 0.0])
    assert bot.stops == [1.0]
    assert isinstance(s, RobotState) and s.stopped and np.allclose(s.x, [0.2, 0.0, 0.0])
