"""What ``bridge demo`` and ``bridge run`` print: the dialogue with stage latencies, and a live
progress line (rewritten with \\r on a terminal, a plain line every 10% otherwise)."""

from __future__ import annotations

import sys
import time
from typing import TextIO

import numpy as np

from bridge_hri.runtime.executor import Executor
from bridge_hri.runtime.live import LiveTurn
from bridge_hri.runtime.script import Goal

STAGE_NAMES = {"stop": "stop", "pause": "pause", "session": "session", "splice": "splice"}


def ms(seconds: float) -> str:
    v = seconds * 1000.0
    return f"{v:.2f} ms" if v < 10 else f"{v:.0f} ms"


def stage_line(turn: LiveTurn) -> str:
    """'stop 0.01 ms | session 0.9 ms (interpret 0.4 ms, edit 0.3 ms) | total 1.0 ms'."""
    inner = [f"{k.split('.', 1)[1]} {ms(v)}" for k, v in turn.stages.items()
             if k.startswith("session.") and k != "session.total"]
    parts = []
    for key in ("stop", "pause", "session", "splice"):
        if key in turn.stages:
            text = f"{STAGE_NAMES[key]} {ms(turn.stages[key])}"
            if key == "session" and inner:
                text += f" ({', '.join(inner)})"
            parts.append(text)
    label = "to robot.stop()" if turn.stop else "to new motion" if turn.changed else "to resume"
    return " | ".join([*parts, f"{label} {ms(turn.total_s)}"])


class Console:
    """Prints the dialogue and the progress line to ``stream``."""

    def __init__(self, stream: TextIO | None = None, *, tty: bool | None = None,
                 goal: Goal | None = None, min_interval_s: float = 0.1) -> None:
        self.stream = stream or sys.stdout
        isatty = getattr(self.stream, "isatty", None)
        self.tty = bool(isatty()) if tty is None and isatty is not None else bool(tty)
        self.goal = goal
        self.min_interval_s = min_interval_s
        self._last_print = 0.0
        self._last_decile = -1
        self._dirty = False

    def _clear(self) -> None:
        if self.tty and self._dirty:
            self.stream.write("\r\033[K")
            self._dirty = False

    def line(self, text: str) -> None:
        self._clear()
        self.stream.write(text + "\n")
        self.stream.flush()

    def status(self, ex: Executor) -> str:
        ticks = ex.trace
        last = ticks[-1] if ticks else None
        parts = [f"[{ex.progress * 100:3.0f}%] {ex.phase.value:8s}"]
        if last is not None:
            parts.append(f"v {last.measured_speed:.3f} m/s")
            parts.append(f"f {last.measured_force:4.1f} N")
            if self.goal is not None:
                d = float(np.linalg.norm(last.measured_x - self.goal.x))
                parts.append(f"to {self.goal.name} {d * 100:4.1f} cm")
        return "  ".join(parts)

    def progress(self, ex: Executor, *, force: bool = False) -> None:
        """Show the progress line (rate-limited on a TTY; every 10% otherwise)."""
        now = time.monotonic()
        if self.tty:
            if not force and now - self._last_print < self.min_interval_s:
                return
            self._last_print = now
            self.stream.write("\r\033[K" + self.status(ex))
            self.stream.flush()
            self._dirty = True
            return
        decile = int(ex.progress * 10)
        if force or decile > self._last_decile:
            self._last_decile = max(decile, self._last_decile)
            self.line(self.status(ex))

    def turn(self, turn: LiveTurn) -> None:
        self.line(f"[{turn.progress * 100:3.0f}%] you:   {turn.utterance}")
        said = turn.spoken or ("(stops)" if turn.stop else "(silent)")
        self.line(f"       robot: {said}")
        self.line(f"              {stage_line(turn)}")

    def done(self) -> None:
        self._clear()
        self.stream.flush()
