"""What the local parser reads out of an utterance: intents, and the parse that holds them."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from bridge_hri.interpret.local import lexicon as lx


@dataclass(frozen=True)
class Intent:
    """One change the person asked for."""

    quantity: str  # "velocity" | "force" | "position"
    sign: int  # +1: more / faster / attract / up; -1: less / slower / repel / down
    k: float  # magnitude as an increase, in [1, 3]
    graded: bool = False  # the magnitude came from a word or number
    where: str = "global"  # "global" | "landmark" | "stage"
    names: tuple[str, ...] = ()  # scope landmarks, or attract/repel targets for position
    stage: str | None = None
    waypoints: tuple[int, ...] = ()
    mode: str = ""  # position: "attract" | "step" | "shift"
    direction: str | None = None  # shift direction (frame name)
    explicit_global: bool = False
    implicit: bool = False  # the target was not named ("closer", "away from it")
    ambiguous: bool = False  # "take it easier": force unless the utterance talks about speed
    distance: float | None = None  # a directional move's length when said ("3 cm") [m]


@dataclass
class Parse:
    """Everything the parser read in one utterance."""

    intents: list[Intent] = field(default_factory=list)
    reference: str | None = None  # "undo" | "partial_undo" | "other_way" | "more" | "less"
    alt_reference: str | None = None  # an undo phrase seen next to a cue ("go back a little")
    ref_k: float = lx.DEFAULT_K
    ref_graded: bool = False
    mentioned: list[str] = field(default_factory=list)  # words for landmarks mentioned
    mentioned_names: list[str] = field(default_factory=list)  # resolved landmark names
    missing: list[str] = field(default_factory=list)  # body/object words not in the scene
    unclear: bool = False
    ack: bool = False
    stop_here: bool = False
    blocked: list[str] = field(default_factory=list)  # requests we cannot carry out here
    evidence: int = 0  # words explained by the parse (for confidence)
    extend_stage: str | None = None  # "and on the way back too": the stage to repeat it at


@dataclass
class Mention:
    start: int
    end: int
    names: tuple[str, ...]
    word: str


def free(span: tuple[int, int], used: list[tuple[int, int]]) -> bool:
    a, b = span
    return all(b <= x or a >= y for x, y in used)


def merge(intents: list[Intent]) -> list[Intent]:
    """Drop exact repeats ("slow down, slower"): one intent per quantity and scope."""
    out: list[Intent] = []
    keys: set[tuple[object, ...]] = set()
    def _key(it: Intent) -> tuple[object, ...]:
        if it.quantity == "position" and it.mode in ("attract", "step"):
            # "higher, toward the elbow": one move toward the elbow, said twice
            return (it.quantity, it.names, it.sign)
        return (it.quantity, it.where, it.names, it.waypoints, it.mode, it.direction)

    for it in intents:
        key = _key(it)
        if key in keys:
            if it.graded:  # "slower, much slower": the graded repeat says how much (and "it's
                # super slow, speed it up a little": the request after the complaint)
                out = [it if _key(o) == key and (o.sign == it.sign or not o.graded) else o
                       for o in out]
            continue
        keys.add(key)
        out.append(it)
    return out


def log_power(k: float) -> float:
    """How many "default changes" a multiplier is: log(k) / log(2)."""
    return math.log(k) / math.log(lx.DEFAULT_K)
