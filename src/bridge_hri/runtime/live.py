"""The live loop: an utterance arrives while the robot moves; stop at once, else pause, interpret,
splice, resume, and speak the answer without holding up the motion.

This is the paper's protocol (section 4.1: on a complete utterance the robot paused, queried the
model, updated its trajectory and restarted along the new one) with one change: an explicit stop
is recognised by :func:`~bridge_hri.interpret.stop.is_explicit_stop` *before* anything else runs,
and ``robot.stop()`` is called before the session (and any model) even sees the text.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

from bridge_hri.interpret.stop import is_explicit_stop
from bridge_hri.runtime.executor import Executor, Phase
from bridge_hri.trajectory import Trajectory


class TurnLike(Protocol):
    """What the loop reads of a dialogue turn (:class:`bridge_hri.dialogue.session.Turn`)."""

    spoken: str
    after: Trajectory
    version: int
    changed: bool
    stop: bool
    latency_s: float
    timings: Mapping[str, float]


class SessionLike(Protocol):
    """What the loop needs of :class:`bridge_hri.dialogue.session.Session`."""

    def handle(self, text: str) -> Any: ...


class SpeakerLike(Protocol):
    """:class:`bridge_hri.speech.speaker.Speaker`: queues a sentence and returns at once."""

    def say(self, text: str, *, interrupt: bool = False) -> Any: ...


@dataclass(frozen=True)
class LiveTurn:
    """One utterance as the runtime saw it; times are real seconds (perf_counter)."""

    utterance: str
    spoken: str  # the robot's sentence ("" when silent)
    progress: float  # task progress when the utterance arrived, in [0, 1]
    time: float  # executor clock time when it arrived [s]
    stop: bool
    changed: bool
    clarification: bool
    version: int  # the session's trajectory version after the turn
    stages: dict[str, float] = field(default_factory=dict)  # stage -> seconds
    total_s: float = 0.0  # text in -> robot acting on the outcome [s]


def _clarification(turn: Any) -> bool:
    reply = getattr(turn, "reply", None)
    return bool(getattr(reply, "clarification", False))


class LiveLoop:
    """Feeds utterances to a session while an executor moves the robot."""

    def __init__(
        self,
        session: SessionLike,
        executor: Executor,
        *,
        speaker: SpeakerLike | None = None,
        log: Any = None,  # a SessionLog (or anything with .event(kind, **fields)); None: no events
        hold_s: float = 0.0,  # [clock s] minimum time at rest before resuming (0: resume at once)
        wait_rest: bool = False,  # wait until the pause has come to rest before resuming
        on_turn: Callable[[LiveTurn], None] | None = None,
        timer: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.session = session
        self.executor = executor
        self.speaker = speaker
        self.log = log
        self.hold_s = hold_s
        self.wait_rest = wait_rest
        self.on_turn = on_turn
        self.timer = timer
        self.turns: list[LiveTurn] = []

    def _event(self, kind: str, **fields: Any) -> None:
        if self.log is not None:
            self.log.event(kind, **fields)

    def say(self, text: str) -> LiveTurn:
        """Handle one utterance (from the caller's thread) and return what happened."""
        t0 = self.timer()
        ex = self.executor
        progress, at = ex.progress, ex.clock.now()
        stages: dict[str, float] = {}
        if is_explicit_stop(text):
            ex.stop(f"heard {text!r}")
            stages["stop"] = self.timer() - t0
            self._event("runtime.stop", utterance=text, latency_s=stages["stop"],
                        progress=progress, fast_path=True)
            turn = self.session.handle(text)  # logs the stop turn; the robot is already still
            stages["session"] = self.timer() - t0 - stages["stop"]
            live = self._finish(text, turn, progress, at, stages, stages["stop"], stop=True)
            return live
        ex.pause()
        t1 = self.timer()
        stages["pause"] = t1 - t0
        turn = self.session.handle(text)
        t2 = self.timer()
        stages["session"] = t2 - t1
        for k, v in dict(getattr(turn, "timings", {}) or {}).items():
            stages[f"session.{k}"] = float(v)
        if turn.stop:
            ex.stop(f"interpreted {text!r} as stop")
            stages["stop"] = self.timer() - t2
            return self._finish(text, turn, progress, at, stages, self.timer() - t0, stop=True)
        if turn.changed:
            ex.replace(turn.after, note=f"v{turn.version}")
        t3 = self.timer()
        stages["splice"] = t3 - t2
        total = t3 - t0
        self._hold()
        ex.resume()
        self._event("runtime.turn", utterance=text, progress=progress, changed=bool(turn.changed),
                    version=int(turn.version), total_s=total)
        return self._finish(text, turn, progress, at, stages, total, stop=False)

    def _hold(self) -> None:
        """Stay at rest as configured (in executor clock time), polling cheaply."""
        ex = self.executor
        if not (self.wait_rest or self.hold_s > 0):
            return
        start = ex.clock.now()
        limit = start + max(self.hold_s, ex.ramp_s * 2 + 0.1)
        while ex.clock.now() < limit and not ex.done:
            rested = not self.wait_rest or ex.phase is Phase.PAUSED
            if rested and ex.clock.now() - start >= self.hold_s:
                return
            time.sleep(0.001)

    def _finish(self, text: str, turn: Any, progress: float, at: float,
                stages: dict[str, float], total: float, *, stop: bool) -> LiveTurn:
        spoken = str(getattr(turn, "spoken", "") or "")
        live = LiveTurn(text, spoken, progress, at, stop, bool(getattr(turn, "changed", False)),
                        _clarification(turn), int(getattr(turn, "version", 0)), stages, total)
        if spoken and self.speaker is not None:
            self.speaker.say(spoken, interrupt=stop)  # "Stopping" drops sentences still queued
        self.turns.append(live)
        if self.on_turn is not None:
            self.on_turn(live)
        return live
