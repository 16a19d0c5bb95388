"""Scripted conversations for ``bridge demo``: what is said, at which task progress.

The default scripts follow the study (section 4): the person watches first, makes most changes
between 15% and 65% of the task (appendix B), and each task has its goal aspect: position for
scratching (the upper forearm), velocity for feeding, force for bathing.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bridge_hri.errors import ConfigError
from bridge_hri.landmarks import Landmarks
from bridge_hri.trajectory import FloatArray


@dataclass(frozen=True)
class Line:
    """One scripted utterance, said when the task reaches ``at`` (fraction in [0, 1])."""

    at: float
    text: str


SCRIPTS: dict[str, tuple[Line, ...]] = {
    "scratching": (
        Line(0.10, "Move further up my arm."),
        Line(0.22, "A bit more."),
        Line(0.34, "Press a bit harder."),
        Line(0.46, "Hmm, that doesn't feel right."),
        Line(0.54, "It's too rough."),
        Line(0.80, "Stop."),
    ),
    "feeding": (
        Line(0.08, "Can you go faster?"),
        Line(0.20, "A bit more."),
        Line(0.35, "Slow down a little when you get near my mouth."),
        Line(0.90, "Stop."),
    ),
    "bathing": (
        Line(0.10, "Press harder."),
        Line(0.22, "A bit more."),
        Line(0.38, "Softer on my elbow."),
        Line(0.85, "Stop."),
    ),
    "table-wiping": (
        Line(0.10, "Press harder."),
        Line(0.25, "Stay away from the laptop."),
        Line(0.85, "Stop."),
    ),
}
GENERIC = (Line(0.15, "Go a bit slower."), Line(0.40, "Press a bit harder."), Line(0.85, "Stop."))


def script_for(scenario: str) -> tuple[Line, ...]:
    """The built-in script of a scenario (a generic one for other trajectories)."""
    return SCRIPTS.get(scenario, GENERIC)


def read_script(path: str | os.PathLike[str]) -> tuple[Line, ...]:
    """Lines of ``PROGRESS TEXT`` (progress a fraction 0-1 or a percentage like 25%); # comments."""
    p = Path(path)
    try:
        raw = p.read_text(encoding="utf-8")
    except OSError as e:
        raise ConfigError(f"{p}: cannot read script: {e.strerror}") from None
    lines: list[Line] = []
    for no, text in enumerate(raw.splitlines(), 1):
        text = text.strip()
        if not text or text.startswith("#"):
            continue
        head, _, rest = text.partition(" ")
        try:
            at = float(head[:-1]) / 100 if head.endswith("%") else float(head)
        except ValueError:
            raise ConfigError(f"{p}:{no}: expected 'PROGRESS TEXT' (e.g. '0.25 Go slower.'), "
                              f"got {text!r}") from None
        if not 0.0 <= at <= 1.0 or not rest.strip():
            raise ConfigError(f"{p}:{no}: progress must be in [0, 1] and text must follow")
        lines.append(Line(at, rest.strip()))
    return tuple(sorted(lines, key=lambda ln: ln.at))


@dataclass(frozen=True, eq=False)
class Goal:
    """The task's goal area for the proximity plot."""

    name: str
    x: FloatArray  # (3,) centre [m]
    radius: float = 0.04  # [m] the tool is "in the goal area" this close to the centre


def goal_for(scenario: str, landmarks: Landmarks) -> Goal | None:
    """Scratching: the upper forearm, 2/3 of the way from the left wrist to the left elbow."""
    if scenario == "scratching":
        w, e = landmarks.find("left wrist"), landmarks.find("left elbow")
        if w is not None and e is not None:
            a, b = landmarks.position(w), landmarks.position(e)
            return Goal("upper forearm", np.asarray(a + (2.0 / 3.0) * (b - a)))
    return None
