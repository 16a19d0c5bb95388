"""The executor on a fake clock: progress, pause/resume, splicing, the latched stop, the caps."""

from __future__ import annotations

import itertools
import threading

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bridge_hri.editing import apply
from bridge_hri.files import load_scene
from bridge_hri.modification import LandmarkChange, Modification
from bridge_hri.robots.base import Setpoint
from bridge_hri.robots.fake import FakeRobot
from bridge_hri.robots.sim import SimRobot
from bridge_hri.runtime.clock import FakeClock
from bridge_hri.runtime.executor import Executor, Phase
from bridge_hri.runtime.splice import Blend, corresponding_time, place, time_at
from bridge_hri.scene import Scene
from bridge_hri.trajectory import Trajectory

DT = 0.02
V_MAX = 0.1


def rig(scene: Scene, robot: str = "fake") -> tuple[FakeClock, FakeRobot | SimRobot, Executor]:
    clock = FakeClock()
    bot: FakeRobot | SimRobot
    if robot == "fake":
        bot = FakeRobot(home=scene.trajectory.x[0], clock=clock.now)
    else:
        bot = SimRobot(home=scene.trajectory.x[0], landmarks=scene.landmarks, clock=clock.now)
    bot.connect()
    ex = Executor(bot, scene.trajectory, clock=clock, v_max=V_MAX)
    return clock, bot, ex


def step(clock: FakeClock, ex: Executor, n: int = 1) -> None:
    for _ in range(n):
        clock.advance(DT)
        ex.tick()


def run_to(clock: FakeClock, ex: Executor, progress: float, limit: int = 100_000) -> None:
    for _ in range(limit):
        if ex.progress >= progress or ex.done:
            return
        step(clock, ex)
    raise AssertionError("never got there")


def commanded(ex: Executor) -> np.ndarray:
    return np.array([t.x for t in ex.trace or ()])


def max_step(ex: Executor) -> float:
    x = commanded(ex)
    return float(np.max(np.linalg.norm(np.diff(x, axis=0), axis=1))) if len(x) > 1 else 0.0


@pytest.fixture
def scratching() -> Scene:
    return load_scene("scratching")


def test_runs_to_the_end_with_monotone_progress(line_scene: Scene) -> None:
    clock, _bot, ex = rig(line_scene)
    ex.start()
    run_to(clock, ex, 1.0)
    step(clock, ex, 5)
    assert ex.phase is Phase.FINISHED
    prog = [t.progress for t in ex.trace or ()]
    assert prog[0] >= 0 and prog[-1] == pytest.approx(1.0)
    assert all(b >= a for a, b in itertools.pairwise(prog))
    assert np.allclose(ex.commanded, line_scene.trajectory.x[-1], atol=1e-6)
    assert ex.tick() is None  # nothing more to command
    kinds = []
    while not ex.events.empty():
        kinds.append(ex.events.get_nowait().kind)
    assert kinds == ["started", "finished"]


def test_events_in_order(line_scene: Scene) -> None:
    clock, _, ex = rig(line_scene)
    seen: list[str] = []
    ex.add_listener(lambda ev: seen.append(ev.kind))
    ex.start()
    run_to(clock, ex, 0.3)
    ex.pause()
    step(clock, ex, 30)
    ex.resume()
    run_to(clock, ex, 1.0)
    step(clock, ex, 3)
    assert seen == ["started", "paused", "resting", "resumed", "finished"]


def test_pause_comes_to_rest_within_the_ramp_and_holds(line_scene: Scene) -> None:
    clock, _, ex = rig(line_scene)
    ex.start()
    run_to(clock, ex, 0.4)
    ex.pause()
    n_ramp = int(np.ceil(ex.ramp_s / DT)) + 1
    step(clock, ex, n_ramp)
    assert ex.phase is Phase.PAUSED
    held = ex.commanded
    p = ex.progress
    step(clock, ex, 50)
    assert np.array_equal(ex.commanded, held)
    assert ex.progress == p
    speeds = [t.speed for t in list(ex.trace or ())[-50:]]
    assert max(speeds) == 0.0
    ex.resume()
    step(clock, ex, 30)
    assert ex.progress > p
    assert ex.phase is Phase.RUNNING


def test_pause_decelerates_gradually(line_scene: Scene) -> None:
    clock, _, ex = rig(line_scene)
    ex.start()
    run_to(clock, ex, 0.4)
    before = len(ex.trace or ())
    ex.pause()
    step(clock, ex, 20)
    speeds = [t.speed for t in list(ex.trace or ())[before - 1:]]
    assert all(b <= a + 1e-12 for a, b in itertools.pairwise(speeds))
    assert speeds[-1] == 0.0


def test_stop_is_immediate_and_latched(line_scene: Scene) -> None:
    clock, bot, ex = rig(line_scene)
    assert isinstance(bot, FakeRobot)
    ex.start()
    run_to(clock, ex, 0.3)
    n_cmd = len(bot.commands)
    ex.stop("test")
    assert len(bot.stops) == 1  # called in the caller's thread, before any further tick
    assert ex.stopped and ex.done
    step(clock, ex, 20)
    ex.resume()
    ex.pause()
    step(clock, ex, 20)
    ex.replace(line_scene.trajectory)
    step(clock, ex, 20)
    assert len(bot.commands) == n_cmd  # nothing moved after the stop
    assert ex.stopped
    ex.start()  # only a new start moves again, blending in from where the robot is
    step(clock, ex, 1)
    assert len(bot.commands) == n_cmd + 1
    assert ex.phase is Phase.RUNNING
    assert np.linalg.norm(bot.commands[-1].x - bot.commands[n_cmd - 1].x) <= V_MAX * DT + 1e-9


def splice_mod() -> Modification:
    return Modification(landmarks={"left elbow": LandmarkChange(attract=2.0)})


@pytest.mark.parametrize("robot", ["fake", "sim"])
def test_splice_has_no_jump_and_respects_the_cap(scratching: Scene, robot: str) -> None:
    clock, _, ex = rig(scratching, robot)
    ex.start()
    run_to(clock, ex, 0.3)
    new = apply(ex.trajectory, scratching.landmarks, splice_mod())
    assert float(np.max(np.linalg.norm(new.x - ex.trajectory.x, axis=1))) > 0.03  # a real move
    here = ex.commanded
    ex.replace(new)
    assert np.array_equal(ex.commanded, here)  # replace itself never moves the tool
    assert ex.version == 2
    run_to(clock, ex, 1.0)
    step(clock, ex, 10)
    assert max_step(ex) <= V_MAX * DT + 1e-9
    assert max(t.speed for t in ex.trace or ()) <= V_MAX + 1e-9
    assert ex.phase is Phase.FINISHED
    assert np.allclose(ex.commanded, new.x[-1], atol=1e-6)


def test_after_the_blend_the_tool_is_on_the_new_trajectory(scratching: Scene) -> None:
    clock, _, ex = rig(scratching)
    ex.start()
    run_to(clock, ex, 0.3)
    new = apply(ex.trajectory, scratching.landmarks, splice_mod())
    ex.replace(new)
    blend = ex.blend.duration
    assert blend > 0
    step(clock, ex, int(blend / DT) + 5)
    tau = float(new.t[0]) + ex.progress * new.duration
    assert np.linalg.norm(ex.commanded - new.sample(tau).x) < 1e-6


def test_velocity_only_edit_reenters_at_the_same_place(scratching: Scene) -> None:
    clock, _, ex = rig(scratching)
    ex.start()
    run_to(clock, ex, 0.45)
    step(clock, ex, 1)
    old = ex.trajectory
    faster = old.replace(v=np.minimum(old.v * 2.0, V_MAX), note="faster")
    ex.replace(faster)
    assert np.allclose(ex.blend.offset, 0.0)
    i_old = place(old, float(old.t[0]) + 0.45 * old.duration)[0]
    step(clock, ex, 1)
    assert ex.trace is not None and ex.trace[-1].version == 2
    assert place(faster, float(faster.t[0]) + ex.progress * faster.duration)[0] >= i_old


def test_replace_while_paused_waits_for_resume(scratching: Scene) -> None:
    clock, _, ex = rig(scratching)
    ex.start()
    run_to(clock, ex, 0.3)
    ex.pause()
    step(clock, ex, 20)
    held = ex.commanded
    ex.replace(apply(ex.trajectory, scratching.landmarks, splice_mod()))
    step(clock, ex, 20)
    assert np.array_equal(ex.commanded, held)  # still at rest: the blend waits for motion
    ex.resume()
    run_to(clock, ex, 1.0)
    assert max_step(ex) <= V_MAX * DT + 1e-9


@settings(max_examples=25, deadline=None)
@given(at=st.floats(0.05, 0.9), dx=st.floats(-0.05, 0.05), dz=st.floats(-0.05, 0.05),
       gain=st.floats(0.5, 2.5))
def test_any_splice_keeps_the_cap(at: float, dx: float, dz: float, gain: float) -> None:
    scene = load_scene("scratching")
    clock, _, ex = rig(scene)
    ex.start()
    run_to(clock, ex, at)
    old = ex.trajectory
    new = old.replace(x=old.x + np.array([dx, 0.0, dz]), v=np.minimum(old.v * gain, V_MAX))
    ex.replace(new)
    run_to(clock, ex, 1.0)
    step(clock, ex, 3)
    assert max_step(ex) <= V_MAX * DT + 1e-9


@settings(max_examples=50, deadline=None)
@given(time=st.floats(0.0, 60.0))
def test_place_and_time_at_are_inverse(time: float) -> None:
    traj = load_scene("scratching").trajectory
    i, frac = place(traj, time)
    back = time_at(traj, i, frac)
    assert back == pytest.approx(min(time, float(traj.t[-1])), abs=1e-9)
    assert np.allclose(traj.sample(back).x, traj.sample(time).x, atol=1e-9)


def test_corresponding_time_same_place_on_a_retimed_trajectory() -> None:
    traj = load_scene("scratching").trajectory
    slower = traj.replace(v=traj.v * 0.5)
    t = 0.37 * traj.duration
    t2 = corresponding_time(traj, slower, t)
    assert np.allclose(slower.sample(t2).x, traj.sample(t).x, atol=1e-9)
    other = Trajectory.from_arrays(traj.x[:3], traj.v[:3], traj.f[:3])
    assert corresponding_time(traj, other, t) == pytest.approx(0.37 * other.duration)


def test_blend_fades_out_smoothly() -> None:
    b = Blend.between(np.array([0.05, 0.0, 0.0]), path_speed=0.04, v_max=V_MAX)
    assert b.duration >= 1.5 * 0.05 / (V_MAX - 0.04) - 1e-12
    u = np.linspace(0, b.duration, 200)
    off = np.array([b.at(x)[0] for x in u])
    assert off[0] == pytest.approx(0.05) and off[-1] == pytest.approx(0.0, abs=1e-12)
    assert np.max(np.abs(np.diff(off)) / np.diff(u)) <= V_MAX - 0.04 + 1e-9
    assert Blend.between(np.zeros(3), 0.04, V_MAX).done(0.0)


def test_threaded_loop_on_a_fake_clock_finishes(line_scene: Scene) -> None:
    _clock, _bot, ex = rig(line_scene)
    ex.start()
    th = ex.spawn()
    assert ex.wait(timeout=30)
    th.join(5)
    assert ex.phase is Phase.FINISHED
    assert ex.periods().size > 10  # jitter is measurable (wall clock)
    assert ex.jitter().shape == ex.periods().shape


def test_bad_arguments(line_scene: Scene) -> None:
    bot = FakeRobot()
    with pytest.raises(ValueError, match="rate_hz"):
        Executor(bot, line_scene.trajectory, rate_hz=0)


class SlowRobot(FakeRobot):
    """A command that blocks until released: a slow arm driver mid-call."""

    def __init__(self, **kw: object) -> None:
        super().__init__(**kw)  # type: ignore[arg-type]
        self.entered = threading.Event()
        self.release = threading.Event()

    def command(self, setpoint: Setpoint) -> None:
        self.entered.set()
        assert self.release.wait(10)
        super().command(setpoint)


def test_stop_does_not_wait_for_a_command_in_flight(line_scene: Scene) -> None:
    clock = FakeClock()
    bot = SlowRobot(home=line_scene.trajectory.x[0], clock=clock.now)
    bot.connect()
    ex = Executor(bot, line_scene.trajectory, clock=clock)
    ex.start()
    clock.advance(DT)
    ticker = threading.Thread(target=ex.tick)
    ticker.start()
    assert bot.entered.wait(10)
    stopper = threading.Thread(target=ex.stop)
    stopper.start()
    for _ in range(10_000):
        if bot.stops:
            break
        threading.Event().wait(0.001)
    assert len(bot.stops) == 1  # robot.stop() ran while the command was still blocked
    bot.release.set()
    ticker.join(10)
    stopper.join(10)
    assert [c.kind for c in bot.calls][-3:] == ["stop", "command", "stop"]  # ends stopped
    assert ex.stopped


class BrokenRobot(FakeRobot):
    def command(self, setpoint: Setpoint) -> None:
        if len(self.commands) >= 3:
            raise RuntimeError("arm driver lost")
        super().command(setpoint)


def test_a_failing_robot_is_stopped_and_the_error_kept(line_scene: Scene) -> None:
    clock = FakeClock()
    bot = BrokenRobot(home=line_scene.trajectory.x[0], clock=clock.now)
    bot.connect()
    ex = Executor(bot, line_scene.trajectory, clock=clock)
    ex.start()
    ex.spawn().join(10)
    assert ex.stopped and bot.stops
    assert isinstance(ex.error, RuntimeError)


def test_realtime_priority_is_best_effort(line_scene: Scene) -> None:
    from bridge_hri.runtime.clock import RealClock

    bot = FakeRobot(home=line_scene.trajectory.x[0])
    bot.connect()
    ex = Executor(bot, line_scene.trajectory, clock=RealClock(), realtime_priority=True)
    ex.start()
    ex.spawn()
    threading.Event().wait(0.1)
    ex.stop()
    ex.shutdown()
    assert isinstance(ex.realtime, bool)  # True where SCHED_FIFO is allowed, else plain threads
    assert bot.commands
