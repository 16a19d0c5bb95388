"""The drivers behind ``bridge demo`` and ``bridge run``.

:func:`build_rig` wires a scene to a robot, an executor, a dialogue session with its log and an
optional speaker. :func:`run_script` says scripted lines at chosen task progress;
:func:`run_source` takes utterances from a producer thread (stdin, speech-to-text) as they come.
:func:`finish` writes the log's closing event and the Figure-6 plot.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bridge_hri.errors import BackendError
from bridge_hri.interpret.base import Interpreter
from bridge_hri.plotting import Marker, PlotResult, plot_progress
from bridge_hri.robots import make_robot
from bridge_hri.robots.base import Robot
from bridge_hri.runtime.clock import Clock, PacedClock
from bridge_hri.runtime.console import Console
from bridge_hri.runtime.executor import Executor
from bridge_hri.runtime.live import LiveLoop, LiveTurn
from bridge_hri.runtime.script import Goal, Line, goal_for
from bridge_hri.scene import Scene

POLL_S = 0.005  # [real s] how often the driver checks progress and input
QUIT_WORDS = ("quit", "exit", "/quit")


@dataclass
class Rig:
    """Everything one run needs, built by :func:`build_rig`."""

    scene: Scene
    clock: Clock
    robot: Robot
    executor: Executor
    session: Any  # bridge_hri.dialogue.session.Session
    log: Any  # bridge_hri.dialogue.log.SessionLog | None
    loop: LiveLoop
    console: Console
    speaker: Any = None  # bridge_hri.speech.speaker.Speaker | None
    goal: Goal | None = None
    markers: list[Marker] = field(default_factory=list)


def build_rig(scene: Scene, interpreter: Interpreter, *, robot: str = "sim",
              strategy: str = "bidirectional", time_scale: float = 1.0,
              log_path: Path | None = None, console: Console | None = None,
              speaker: Any = None, rate_hz: float = 50.0,
              clock: Clock | None = None) -> Rig:
    """Build (not start) a run: the robot is connected by :func:`start`."""
    from bridge_hri.dialogue.log import SessionLog
    from bridge_hri.dialogue.session import Session

    clk = clock or PacedClock(time_scale)
    bot = make_robot(robot, home=scene.trajectory.x[0], landmarks=scene.landmarks, clock=clk.now)
    log = None
    if log_path is not None:
        log_path.unlink(missing_ok=True)
        log = SessionLog(log_path)
    session = Session(scene, interpreter, strategy=strategy, log=log)
    ex = Executor(bot, scene.trajectory, rate_hz=rate_hz, clock=clk)
    goal = goal_for(scene.name, scene.landmarks)
    con = console or Console(goal=goal)
    con.goal = goal
    rig = Rig(scene, clk, bot, ex, session, log, LiveLoop(session, ex, speaker=speaker, log=log,
              wait_rest=True), con, speaker, goal)
    rig.loop.on_turn = lambda t: _on_turn(rig, t)
    return rig


def _on_turn(rig: Rig, turn: LiveTurn) -> None:
    rig.markers.append(Marker(turn.time, turn.utterance))
    rig.console.turn(turn)


def _drain(rig: Rig) -> None:
    """Log the executor's events (from the driver's thread: the log is not thread-safe)."""
    while True:
        try:
            ev = rig.executor.events.get_nowait()
        except queue.Empty:
            return
        if rig.log is not None:
            rig.log.event("runtime.executor", event=ev.kind, clock_s=round(ev.time, 4),
                          progress=round(ev.progress, 4), version=ev.version, detail=ev.detail)


DRIVER_WAIT_S = 5.0  # [s] how long a networked robot (ros2) may take to show its driver


def start(rig: Rig) -> None:
    rig.robot.connect()
    # A networked robot drops setpoints sent before its driver is discovered, and reports its
    # home pose until the first real one arrives: wait for both before moving.
    wait = getattr(rig.robot, "wait_for_driver", None)
    if callable(wait) and not wait(DRIVER_WAIT_S, pose=True):
        rig.robot.close()
        raise BackendError(f"robot '{getattr(rig.robot, 'name', '?')}': no arm driver answered "
                           f"within {DRIVER_WAIT_S:.0f} s (is it running, on this ROS domain?)")
    rig.executor.start()
    rig.executor.spawn()
    if rig.log is not None:
        rig.log.event("runtime.start", robot=getattr(rig.robot, "name", "?"),
                      rate_hz=rig.executor.rate_hz, time_scale=rig.clock.scale,
                      duration_s=rig.scene.trajectory.duration)


def _wait(rig: Rig, until: Callable[[], bool]) -> None:
    while not until():
        rig.console.progress(rig.executor)
        _drain(rig)
        time.sleep(POLL_S)


def _reached(ex: Executor, at: float) -> Callable[[], bool]:
    return lambda: ex.done or ex.progress >= at


def run_script(rig: Rig, lines: Sequence[Line]) -> None:
    """Say each line when the task reaches its progress; then wait for the end of the motion."""
    ex = rig.executor
    for ln in lines:
        _wait(rig, _reached(ex, ln.at))
        if ex.done:
            break
        rig.loop.say(ln.text)
    _wait(rig, lambda: ex.done)


class Reader:
    """A daemon thread putting each non-empty line of ``lines`` on ``out``, then None at the end.

    An exception from the source (a microphone unplugged, a speech engine failing) ends the
    input like end of file and is kept in :attr:`error` for the driver to report.
    """

    def __init__(self, lines: Iterable[str], out: queue.Queue[str | None]) -> None:
        self.error: Exception | None = None
        self._lines = lines
        self._out = out
        self.thread = threading.Thread(target=self._work, name="bridge-input", daemon=True)
        self.thread.start()

    def _work(self) -> None:
        try:
            for raw in self._lines:
                text = raw.strip()
                if text:
                    self._out.put(text)
        except Exception as e:
            self.error = e
        finally:
            self._out.put(None)


def reader(lines: Iterable[str], out: queue.Queue[str | None]) -> Reader:
    """Start a :class:`Reader` of ``lines`` into ``out``."""
    return Reader(lines, out)


def run_source(rig: Rig, inbox: queue.Queue[str | None], *, until_done: bool,
               at_end: str = "stop", source: Reader | None = None) -> str:
    """Handle utterances from ``inbox`` as they arrive, until it ends (None), "quit", or (with
    ``until_done``) the motion ends. ``at_end``: "stop" the robot or let it "finish". Returns why
    it ended: "input", "quit", "done", or "error" (``source`` failed; the robot is stopped)."""
    ex = rig.executor
    told_done = False
    while True:
        try:
            text = inbox.get(timeout=POLL_S)
        except queue.Empty:
            rig.console.progress(ex)
            _drain(rig)
            if ex.done:
                if until_done:
                    return "done"
                if not told_done:
                    told_done = True
                    rig.console.line(f"(motion {ex.phase.value} at {ex.progress * 100:.0f}%; "
                                     "type /start to run the current trajectory again, "
                                     "quit to end)")
            continue
        if text is None and source is not None and source.error is not None:
            ex.stop(f"input failed: {source.error}")
            return "error"
        if text is None or text.lower() in QUIT_WORDS:
            why = "input" if text is None else "quit"
            if at_end == "finish" and text is None:
                _wait(rig, lambda: ex.done)
            elif not ex.done:
                ex.stop(f"end of {why}")
            return why
        if text == "/start":
            ex.start(rig.session.trajectory)
            ex.spawn()
            told_done = False
            continue
        if text == "/undo":
            turn = rig.session.undo()
            if turn.changed:
                ex.replace(turn.after, note="undo")
            rig.console.line(f"       robot: {turn.spoken or '(undone)'}")
            continue
        rig.loop.say(text)


@dataclass(frozen=True)
class Summary:
    """What a run did, for the closing lines and the log's last event."""

    phase: str
    progress: float
    turns: int
    version: int
    ticks: int
    closest_to_goal_m: float | None
    jitter_ms_p99: float | None
    plot: PlotResult | None


def finish(rig: Rig, out_dir: Path | None, title: str = "") -> Summary:
    """End the loop thread, close the robot, write the plot and the closing log event."""
    ex = rig.executor
    ex.shutdown()
    rig.console.done()
    if rig.speaker is not None:
        rig.speaker.close()
    rig.robot.close()
    _drain(rig)
    ticks = list(ex.trace or ())
    closest = None
    if rig.goal is not None and ticks:
        xs = np.array([t.measured_x for t in ticks])
        closest = float(np.min(np.linalg.norm(xs - rig.goal.x, axis=1)))
    jit = ex.jitter()
    jitter = float(np.percentile(jit, 99)) * 1000 if jit.size else None
    plot = None
    if out_dir is not None:
        from bridge_hri.files import save_scene

        save_scene(rig.session.scene, out_dir / "final.yaml")  # the trajectory as edited
        plot = plot_progress(ticks, out_dir / "progress.png", markers=rig.markers, goal=rig.goal,
                             landmarks=rig.scene.landmarks, title=title)
    s = Summary(ex.phase.value, ex.progress, len(rig.loop.turns), int(rig.session.version),
                len(ticks), closest, jitter, plot)
    if rig.log is not None:
        rig.log.event("runtime.end", phase=s.phase, progress=round(s.progress, 4), turns=s.turns,
                      version=s.version, ticks=s.ticks, closest_to_goal_m=s.closest_to_goal_m,
                      jitter_ms_p99_real=s.jitter_ms_p99,
                      plot=str(plot.png or plot.csv) if plot else None)
        rig.log.close()
    return s
