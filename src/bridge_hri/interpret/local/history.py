"""References to earlier turns: "more", "less", "undo", "no, the other way", and answers.

The appendix prompt: an utterance without a target that refers to the last change amplifies or
de-amplifies it; an undo applies the reciprocal multipliers. Here these are powers of the last
change (:meth:`Modification.power`), so scope and quantity carry over exactly.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

from bridge_hri.interpret.base import Context, Exchange
from bridge_hri.interpret.local.lexicon import DEFAULT_K
from bridge_hri.modification import LandmarkChange, Modification, WaypointChange

LOOKBACK = 4  # how many turns back "more" / "undo" may reach past questions and small talk


def _changes(exchanges: Iterable[Exchange]) -> Iterator[Modification]:
    """The changes the robot made in ``exchanges`` (not questions, stops or ignored turns)."""
    for ex in exchanges:
        mod = ex.reply.modification
        if not mod.is_identity() and not mod.stop and not mod.clarification:
            yield mod.without_flags()


def last_change(context: Context) -> Modification | None:
    """The most recent change the robot made (skipping questions, stops and ignored turns)."""
    return next(_changes(reversed(context.history[-LOOKBACK:])), None)


def all_changes(context: Context) -> Modification | None:
    """Every change the robot made in the session, composed (None when it made none)."""
    total: Modification | None = None
    for mod in _changes(context.history):
        total = mod if total is None else total.then(mod)
    return total


def trend(mod: Modification) -> float:
    """Sum of log multipliers (and signed shift steps): < 0 means the change reduced things."""
    s = math.log(mod.velocity) + math.log(mod.force)
    for c in mod.landmarks.values():
        s += math.log(c.velocity) + math.log(c.force) + math.log(c.attract)
    for w in mod.waypoints.values():
        s += math.log(w.velocity) + math.log(w.force)
    return s


def reference_change(kind: str, k: float, graded: bool, last: Modification) -> Modification:
    """The change an utterance referring to ``last`` asks for.

    ``k`` is the graded magnitude of the reference ("a bit more": 1.4); ungraded means "as much
    again" for more/less, and a full undo.
    """
    p = math.log(k) / math.log(DEFAULT_K) if graded else 1.0
    if kind in ("undo", "reset"):  # (for a reset, ``last`` is every change composed)
        return last.inverse()
    if kind == "other_way":
        return last.power(-2.0)
    if kind == "partial_undo":
        return last.power(-0.5 * p)
    if kind == "more":
        return last.power(p)
    if kind == "less":
        # "less" after "less pressure" is more of the same (appendix example 2); after "faster"
        # it is a partial step back.
        return last.power(p) if trend(last) < 0 else last.power(-0.5 * p)
    raise ValueError(kind)


def rescope(quantity: str, factor: float, last: Modification) -> Modification | None:
    """"Even slower" after "slower near my wrist": the new factor at the last change's scope."""
    lms = {n: c for n, c in last.landmarks.items() if getattr(c, quantity) != 1.0}
    wps = {i: w for i, w in last.waypoints.items() if getattr(w, quantity) != 1.0}
    if getattr(last, quantity) != 1.0 or not (lms or wps):
        return None
    if quantity == "velocity":
        return Modification(landmarks={n: LandmarkChange(velocity=factor) for n in lms},
                            waypoints={i: WaypointChange(velocity=factor) for i in wps})
    return Modification(landmarks={n: LandmarkChange(force=factor) for n in lms},
                        waypoints={i: WaypointChange(force=factor) for i in wps})


def extend(last: Modification, names: tuple[str, ...], waypoints: tuple[int, ...] = ()
           ) -> Modification | None:
    """"And at my elbow too": the last change's multipliers, at the landmarks ``names`` (or
    the stage ``waypoints``: "and on the way back too")."""
    factors: dict[str, float] = {}
    for q in ("velocity", "force", "attract"):
        vals = [getattr(last, q)] if q != "attract" and getattr(last, q) != 1.0 else []
        vals += [getattr(c, q) for c in last.landmarks.values() if getattr(c, q) != 1.0]
        if q != "attract":
            vals += [getattr(w, q) for w in last.waypoints.values() if getattr(w, q) != 1.0]
        if vals:
            factors[q] = vals[0]
    if waypoints and factors:
        vf = {q: k for q, k in factors.items() if q != "attract"}
        return Modification(waypoints={i: WaypointChange(**vf) for i in waypoints}) if vf else None
    if not factors or not names:
        return None
    return Modification(landmarks={n: LandmarkChange(**factors) for n in names})


def direction(mod: Modification, quantity: str) -> int:
    """+1 / -1 / 0: which way ``mod`` changes ``quantity`` ("attract" for position)."""
    total = sum(math.log(k) for k in mod.multipliers(quantity))
    return 0 if abs(total) < 1e-9 else (1 if total > 0 else -1)


def correct(last: Modification, new: Modification) -> Modification | None:
    """"No, I meant slower" after "faster": take the last change back, then make the new one.

    Only when ``new`` changes a quantity the last change moved the other way; otherwise the
    new change simply adds to it (None).
    """
    for q in ("velocity", "force", "attract"):
        a, b = direction(last, q), direction(new, q)
        if a and b and a != b:
            return last.inverse().then(new)
    return None


def move_to(last: Modification, names: tuple[str, ...]) -> Modification | None:
    """"No, my elbow" after "faster at my wrist": the last change taken back and made at
    ``names`` instead."""
    at = extend(last, names)
    if at is None:
        return None
    return last.inverse().then(at)
