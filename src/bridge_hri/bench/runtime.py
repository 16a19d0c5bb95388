"""Runtime speed: stop latency, utterance-to-motion, control jitter at 50 Hz, speech-to-text RTF.

* ``stop_latency_ms_p50/p99``: utterance text in -> ``robot.stop()`` called, through the live
  loop's fast path, while the control loop ticks in its own thread (lock contention included).
* ``utterance_to_motion_ms_p50``: text in -> the edited trajectory installed in the running
  executor (pause, session with the local interpreter, edit, splice), the next control tick runs
  it; ``utterance_to_first_tick_ms_p50`` also waits for that tick (up to one 20 ms period). None
  when the local interpreter is not installed.
* ``control_period_jitter_ms_p99``: |period - 20 ms| at 50 Hz on the simulator, wall clock,
  normal scheduling; ``..._fifo``: the same with the control thread under SCHED_FIFO
  (``Executor(realtime_priority=True)``, as a real arm's driver would run), None where not allowed.
* ``stt_s_per_audio_s``: bridge_hri.speech.measure.measure_stt_rtf(), None without the extra.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from bridge_hri.files import load_scene
from bridge_hri.robots.fake import FakeRobot
from bridge_hri.robots.sim import SimRobot
from bridge_hri.runtime.clock import RealClock
from bridge_hri.runtime.executor import Executor
from bridge_hri.runtime.live import LiveLoop
from bridge_hri.scene import Scene

UTTERANCES = ("Move further up my arm.", "Go a bit slower.", "Press a bit harder.",
              "A bit faster please.")


class _NullSession:
    """Stands in for the session when only the stop path is timed (the robot is already still)."""

    def handle(self, text: str) -> Any:
        return None


def _pct(values: list[float], q: float) -> float | None:
    return round(float(np.percentile(values, q)), 4) if values else None


def stop_latency_ms(scene: Scene, trials: int) -> list[float]:
    """Per trial: text in -> robot.stop() entered [ms], with the control loop running."""
    stamp: list[float] = []
    bot = FakeRobot(home=scene.trajectory.x[0], on_stop=lambda: stamp.append(time.perf_counter()))
    bot.connect()
    ex = Executor(bot, scene.trajectory, clock=RealClock(), trace=False)
    loop = LiveLoop(_NullSession(), ex)
    rng = np.random.default_rng(0)
    out: list[float] = []
    for _ in range(trials):
        ex.start()
        ex.spawn()
        time.sleep(float(rng.uniform(0.005, 0.03)))  # land anywhere in the control period
        stamp.clear()
        t0 = time.perf_counter()
        loop.say("Stop.")
        out.append((stamp[0] - t0) * 1000.0)
        ex.shutdown()
    bot.close()
    return out


def utterance_to_motion_ms(scene: Scene, trials: int) -> tuple[list[float], list[float]] | None:
    """Per utterance: text in -> new trajectory installed, and -> first tick on it [ms]."""
    try:
        from bridge_hri.dialogue.session import Session
        from bridge_hri.interpret.factory import make_interpreter

        interpreter = make_interpreter("local")
    except Exception:  # the local interpreter or the session is not installed here
        return None
    installed: list[float] = []
    first_tick: list[float] = []
    rng = np.random.default_rng(1)
    bot = SimRobot(home=scene.trajectory.x[0], landmarks=scene.landmarks)
    bot.connect()
    for k in range(trials):
        if k % len(UTTERANCES) == 0:  # a fresh session now and then: edits stay moderate
            session = Session(scene, interpreter)
            ex = Executor(bot, scene.trajectory, clock=RealClock(), trace=False)
            loop = LiveLoop(session, ex)
            ex.start()
            ex.spawn()
            time.sleep(0.05)
        text = UTTERANCES[k % len(UTTERANCES)]
        time.sleep(float(rng.uniform(0.0, 0.02)))  # arrive anywhere in the control period
        before = ex.version
        t0 = time.perf_counter()
        turn = loop.say(text)
        if not turn.changed:
            continue
        installed.append(turn.total_s * 1000.0)
        while ex.version == before or not _ticked_since(ex, t0):
            time.sleep(0.0002)
        first_tick.append((_last_tick_wall(ex) - t0) * 1000.0)
        if (k + 1) % len(UTTERANCES) == 0:
            ex.stop("bench")
            ex.shutdown()
    ex.stop("bench")
    ex.shutdown()
    bot.close()
    return installed, first_tick


def _last_tick_wall(ex: Executor) -> float:
    return ex.last_tick_wall or 0.0


def _ticked_since(ex: Executor, t0: float) -> bool:
    return _last_tick_wall(ex) > t0


def control_jitter_ms(scene: Scene, seconds: float, realtime: bool = False) -> list[float]:
    """|period - 20 ms| [ms] for each tick of ``seconds`` at 50 Hz on the simulator; with
    ``realtime`` the control thread asks for SCHED_FIFO (empty list when it is not allowed)."""
    bot = SimRobot(home=scene.trajectory.x[0], landmarks=scene.landmarks)
    bot.connect()
    ex = Executor(bot, scene.trajectory, rate_hz=50.0, clock=RealClock(), trace=False,
                  realtime_priority=realtime)
    ex.start()
    ex.spawn()
    time.sleep(seconds)
    ex.stop("bench")
    ex.shutdown()
    bot.close()
    if realtime and not ex.realtime:
        return []
    return [float(j) * 1000.0 for j in ex.jitter()]


def stt_rtf(quick: bool) -> float | None:
    try:
        from bridge_hri.speech.measure import measure_stt_rtf
    except ImportError:
        return None
    try:
        value = measure_stt_rtf(quick=quick)
    except Exception:  # a broken optional extra must not sink the other figures
        return None
    return None if value is None else round(float(value), 4)


def run(quick: bool = False) -> dict[str, object]:
    scene = load_scene("scratching")
    stops = stop_latency_ms(scene, 40 if quick else 300)
    motion = utterance_to_motion_ms(scene, 16 if quick else 120)
    jitter = control_jitter_ms(scene, 3.0 if quick else 10.0)
    jitter_rt = control_jitter_ms(scene, 3.0 if quick else 10.0, realtime=True)
    return {
        "stop_latency_ms_p50": _pct(stops, 50),
        "stop_latency_ms_p99": _pct(stops, 99),
        "utterance_to_motion_ms_p50": None if motion is None else _pct(motion[0], 50),
        "utterance_to_first_tick_ms_p50": None if motion is None else _pct(motion[1], 50),
        "control_period_jitter_ms_p99": _pct(jitter, 99),
        "control_period_jitter_ms_p99_fifo": _pct(jitter_rt, 99),
        "stt_s_per_audio_s": stt_rtf(quick),
    }
