"""The live loop: stop before any model, pause-interpret-splice-resume, speaking off the loop."""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from bridge_hri.files import load_scene
from bridge_hri.robots.fake import FakeRobot
from bridge_hri.runtime.clock import FakeClock
from bridge_hri.runtime.executor import Executor, Phase
from bridge_hri.runtime.live import LiveLoop
from bridge_hri.runtime.script import goal_for, read_script, script_for
from bridge_hri.scene import Scene
from bridge_hri.trajectory import Trajectory


@dataclass
class StandInTurn:
    spoken: str
    after: Trajectory
    version: int
    changed: bool
    stop: bool
    latency_s: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)


class StandInSession:
    """Records what the robot had been told when each utterance reached the session."""

    def __init__(self, scene: Scene, robot: FakeRobot, edit: Trajectory | None = None) -> None:
        self.trajectory = scene.trajectory
        self.robot = robot
        self.edit = edit
        self.seen: list[tuple[str, int]] = []  # (text, robot stops so far)
        self.version = 0

    def handle(self, text: str) -> Any:
        self.seen.append((text, len(self.robot.stops)))
        if "stop" in text.lower():
            return StandInTurn("Stopping.", self.trajectory, self.version, False, True)
        if self.edit is not None:
            self.version += 1
            self.trajectory = self.edit
            return StandInTurn("Okay.", self.edit, self.version, True, False, 0.001,
                               {"local": 0.0005})
        return StandInTurn("", self.trajectory, self.version, False, False)


class Recorder:
    def __init__(self) -> None:
        self.said: list[str] = []

    def say(self, text: str, *, interrupt: bool = False) -> None:
        if interrupt:
            self.said.clear()
        self.said.append(text)


def setup(edit: bool = False) -> tuple[FakeClock, FakeRobot, Executor, StandInSession]:
    scene = load_scene("scratching")
    clock = FakeClock()
    bot = FakeRobot(home=scene.trajectory.x[0], clock=clock.now)
    bot.connect()
    ex = Executor(bot, scene.trajectory, clock=clock)
    new = scene.trajectory.replace(x=scene.trajectory.x + np.array([0.02, 0.0, 0.0]))
    session = StandInSession(scene, bot, new if edit else None)
    ex.start()
    for _ in range(100):
        clock.advance(0.02)
        ex.tick()
    return clock, bot, ex, session


def test_explicit_stop_reaches_the_robot_before_the_session() -> None:
    _, _bot, ex, session = setup()
    speaker = Recorder()
    speaker.said.append("a sentence still queued")
    loop = LiveLoop(session, ex, speaker=speaker)
    turn = loop.say("Stop!")
    assert session.seen == [("Stop!", 1)]  # robot.stop() had already been called
    assert turn.stop and ex.stopped
    assert turn.total_s == turn.stages["stop"]
    assert speaker.said == ["Stopping."]  # the stop interrupts older sentences


def test_a_stop_found_by_the_interpreter_also_stops() -> None:
    _, bot, ex, session = setup()
    loop = LiveLoop(session, ex)
    turn = loop.say("please don't stop it's fine stop")  # not an explicit stop; session says stop
    assert session.seen[0][1] == 0
    assert turn.stop and ex.stopped and len(bot.stops) == 1


def test_an_edit_is_spliced_and_motion_resumes() -> None:
    clock, _bot, ex, session = setup(edit=True)
    speaker = Recorder()
    loop = LiveLoop(session, ex, speaker=speaker)
    turn = loop.say("Move up a bit.")
    assert turn.changed and ex.version == 2
    assert ex.trajectory is session.edit
    assert ex.phase is Phase.RUNNING
    assert speaker.said == ["Okay."]
    assert {"pause", "session", "splice"} <= set(turn.stages)
    assert turn.stages["session.local"] == 0.0005
    clock.advance(0.02)
    tick = ex.tick()
    assert tick is not None and tick.version == 2


def test_nothing_to_change_resumes_unchanged() -> None:
    _, _, ex, session = setup()
    loop = LiveLoop(session, ex)
    turn = loop.say("Nice weather.")
    assert not turn.changed and ex.version == 1 and ex.phase is Phase.RUNNING


def test_real_session_logs_the_fast_stop(tmp_path: Path) -> None:
    pytest.importorskip("bridge_hri.dialogue.session", reason="dialogue session not installed")
    from bridge_hri.dialogue.log import SessionLog, read_log
    from bridge_hri.dialogue.session import Session
    from bridge_hri.interpret.fake import FakeInterpreter

    scene = load_scene("scratching")
    clock = FakeClock()
    bot = FakeRobot(home=scene.trajectory.x[0], clock=clock.now)
    bot.connect()
    ex = Executor(bot, scene.trajectory, clock=clock)
    log = SessionLog(tmp_path / "s.jsonl")
    session = Session(scene, FakeInterpreter({"Go faster.": "global:\n    velocity: 1.5\nFaster."}),
                      log=log)
    ex.start()
    loop = LiveLoop(session, ex, log=log)
    t1 = loop.say("Go faster.")
    assert t1.changed and ex.version == 2 and t1.spoken == "Faster."
    t2 = loop.say("Stop.")
    assert t2.stop and bot.stops
    log.close()
    kinds = [e["kind"] for e in read_log(tmp_path / "s.jsonl")]
    assert kinds.count("turn") == 2 and "runtime.stop" in kinds


def test_scripts_and_goal(tmp_path: Path) -> None:
    lines = script_for("scratching")
    assert [ln.text for ln in lines][-1] == "Stop."
    assert all(a.at < b.at for a, b in itertools.pairwise(lines))
    goal = goal_for("scratching", load_scene("scratching").landmarks)
    assert goal is not None
    assert np.allclose(goal.x, [0.46 + 2 / 3 * 0.24, -0.3 + 2 / 3 * 0.02, 0.76 + 2 / 3 * 0.02])
    f = tmp_path / "s.txt"
    f.write_text("# mine\n50% Go slower.\n0.1 Press harder.\n", encoding="utf-8")
    got = read_script(f)
    assert [(ln.at, ln.text) for ln in got] == [(0.1, "Press harder."), (0.5, "Go slower.")]
    f.write_text("soon Go slower.\n", encoding="utf-8")
    from bridge_hri.errors import ConfigError

    with pytest.raises(ConfigError, match=":1:"):
        read_script(f)


def test_bench_functions_report_numbers() -> None:
    from bridge_hri.bench import runtime as bench

    scene = load_scene("scratching")
    stops = bench.stop_latency_ms(scene, 3)
    assert len(stops) == 3 and all(s >= 0 for s in stops)
    jitter = bench.control_jitter_ms(scene, 0.2)
    assert jitter and all(j >= 0 for j in jitter)
    motion = bench.utterance_to_motion_ms(scene, 2)
    if motion is not None:
        installed, first = motion
        assert len(installed) == len(first)


def test_console_progress_line_on_a_tty_and_plain_lines_otherwise() -> None:
    import io

    from bridge_hri.runtime.console import Console

    _, _, ex, _ = setup()
    tty = io.StringIO()
    con = Console(tty, tty=True, min_interval_s=0.0)
    con.progress(ex)
    con.line("you:   hello")
    assert tty.getvalue().startswith("\r\033[K[")
    assert "\r\033[Kyou:   hello\n" in tty.getvalue()
    plain = io.StringIO()
    con = Console(plain, tty=False)
    for _ in range(3):
        con.progress(ex)
    assert "\r" not in plain.getvalue() and plain.getvalue().count("\n") == 1


def test_tick_listeners_see_every_step() -> None:
    clock, _, ex, _ = setup()
    seen: list[float] = []
    ex.add_tick_listener(lambda t: seen.append(t.progress))
    for _ in range(5):
        clock.advance(0.02)
        ex.tick()
    assert len(seen) == 5 and seen == sorted(seen)


def test_a_failing_input_source_stops_the_robot(tmp_path: Path) -> None:
    import queue

    from bridge_hri.interpret.fake import FakeInterpreter
    from bridge_hri.runtime import driver

    def broken() -> Any:
        yield "Go slower."
        raise OSError("microphone unplugged")

    scene = load_scene("scratching")
    rig = driver.build_rig(scene, FakeInterpreter({}), robot="fake", clock=FakeClock(),
                         log_path=tmp_path / "s.jsonl")
    driver.start(rig)
    inbox: queue.Queue[str | None] = queue.Queue()
    source = driver.reader(broken(), inbox)
    assert driver.run_source(rig, inbox, until_done=False, source=source) == "error"
    assert rig.executor.stopped
    assert isinstance(source.error, OSError)
    summary = driver.finish(rig, tmp_path)
    assert summary.turns == 1 and (tmp_path / "progress.csv").is_file()


def test_speech_input_pauses_at_the_onset_and_resumes_on_nothing_heard() -> None:
    pytest.importorskip("bridge_hri.speech.endpoint", reason="speech package not installed")
    from bridge_hri.runtime.listen import SpeechInput
    from bridge_hri.speech.fake import ScriptedSTT

    rate = 16_000
    rng = np.random.default_rng(0)
    quiet = np.zeros(int(0.9 * rate), dtype=np.float32)
    loud = (0.3 * rng.standard_normal(int(0.6 * rate))).astype(np.float32)
    stream = np.concatenate([quiet, loud, quiet, loud, quiet])
    blocks = [stream[i:i + 480] for i in range(0, len(stream), 480)]
    calls: list[str] = []
    stt = ScriptedSTT(["Go slower.", ""])  # the second utterance is heard as nothing
    src = SpeechInput(stt, blocks, rate, on_start=lambda: calls.append("start"),
                      on_nothing=lambda: calls.append("nothing"))
    out = []
    for text in src.texts():
        calls.append(text)
        out.append(text)
    assert out == ["Go slower."]
    assert calls == ["start", "Go slower.", "start", "nothing"]
