"""The typed change to a trajectory, and the paper's YAML wire format for it.

A :class:`Modification` holds multipliers at three scopes (paper, section 3.2): global, per
landmark (with ``attract``) and per waypoint (numbered from 1), the stop and clarification flags,
and, beyond the paper, a global directional ``shift`` in metres along the trajectory's frame.

Wire format (appendix prompt), fenced in a ```yaml block or bare, then one sentence::

    global:
        velocity: 1/2.0
        shift:
            left: 0.03      # metres along the frame's "left"
    left wrist:
        force: 2.0
    waypoint 3:
        velocity: 1.5
    I'm slowing down by half.

Values below 1 are written as fractions with numerator 1 ("1/2.0"). An empty output means no change.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any, NamedTuple

import yaml

from bridge_hri.errors import ModificationError
from bridge_hri.landmarks import OPPOSITE, Landmarks

GLOBAL_FIELDS = ("clarification", "force", "stop", "velocity", "shift")
LANDMARK_FIELDS = ("attract", "force", "velocity")
WAYPOINT_FIELDS = ("force", "velocity")
# Canonical axis name for each direction and the sign that maps onto it.
_AXIS = {"up": ("up", 1.0), "down": ("up", -1.0), "left": ("left", 1.0),
         "right": ("left", -1.0), "forward": ("forward", 1.0), "back": ("forward", -1.0)}
_WAYPOINT_KEY = re.compile(r"^waypoint\s+(\S+)$", re.IGNORECASE)


@dataclass(frozen=True)
class LandmarkChange:
    """Multipliers around one landmark: Gaussian-decayed v/f, and attract (>1) / repel (<1)."""

    velocity: float = 1.0
    force: float = 1.0
    attract: float = 1.0


@dataclass(frozen=True)
class WaypointChange:
    """Multipliers applied uniformly to one waypoint's v and f."""

    velocity: float = 1.0
    force: float = 1.0


@dataclass(frozen=True)
class Modification:
    """One utterance's change (or an accumulation of several)."""

    velocity: float = 1.0  # global speed multiplier
    force: float = 1.0  # global force multiplier
    stop: bool = False  # the user explicitly asked to stop
    clarification: bool = False  # the robot must ask a follow-up question
    shift: Mapping[str, float] = field(default_factory=dict)  # axis (up/left/forward) -> signed [m]
    landmarks: Mapping[str, LandmarkChange] = field(default_factory=dict)
    waypoints: Mapping[int, WaypointChange] = field(default_factory=dict)  # numbered from 1

    # queries --------------------------------------------------------------------------------
    def is_identity(self) -> bool:
        """True when applying this changes nothing (flags aside)."""
        return (
            self.velocity == 1.0
            and self.force == 1.0
            and all(d == 0.0 for d in self.shift.values())
            and all(c == LandmarkChange() for c in self.landmarks.values())
            and all(c == WaypointChange() for c in self.waypoints.values())
        )

    def multipliers(self, quantity: str) -> list[float]:
        """Every multiplier on ``quantity`` ("velocity" or "force"): global, per landmark, per
        waypoint; "attract": per landmark."""
        if quantity == "attract":
            return [c.attract for c in self.landmarks.values()]
        return [getattr(self, quantity), *(getattr(c, quantity) for c in self.landmarks.values()),
                *(getattr(w, quantity) for w in self.waypoints.values())]

    def quantities(self) -> set[str]:
        """Which of "velocity", "force", "position" this changes."""
        q = {name for name in ("velocity", "force")
             if any(k != 1.0 for k in self.multipliers(name))}
        if any(k != 1.0 for k in self.multipliers("attract")) or any(
            d != 0.0 for d in self.shift.values()
        ):
            q.add("position")
        return q

    # algebra --------------------------------------------------------------------------------
    def then(self, other: Modification) -> Modification:
        """This change followed by ``other``: multipliers multiply, shifts add.

        Flags are per utterance, so the result carries ``other``'s.
        """
        return _combine(self, other, lambda a, b: a * b, lambda a, b: a + b, other)

    def inverse(self) -> Modification:
        """The undo: reciprocal multipliers, opposite shifts, no flags."""
        return self.power(-1.0)

    def power(self, p: float) -> Modification:
        """Every multiplier raised to ``p`` and every shift scaled by ``p`` (flags cleared).

        ``power(0.5)`` is "half as much again", ``power(-1)`` the inverse.
        """
        return Modification(
            velocity=self.velocity**p,
            force=self.force**p,
            shift={k: d * p for k, d in self.shift.items()},
            landmarks={n: LandmarkChange(c.velocity**p, c.force**p, c.attract**p)
                       for n, c in self.landmarks.items()},
            waypoints={i: WaypointChange(c.velocity**p, c.force**p)
                       for i, c in self.waypoints.items()},
        )

    def clamped(self, lo: float, hi: float) -> Modification:
        """Every multiplier clamped to [lo, hi]."""
        def c(k: float) -> float:
            return min(max(k, lo), hi)
        return replace(
            self,
            velocity=c(self.velocity),
            force=c(self.force),
            landmarks={n: LandmarkChange(c(v.velocity), c(v.force), c(v.attract))
                       for n, v in self.landmarks.items()},
            waypoints={i: WaypointChange(c(v.velocity), c(v.force))
                       for i, v in self.waypoints.items()},
        )

    def without_flags(self) -> Modification:
        return replace(self, stop=False, clarification=False)


def _combine(a: Modification, b: Modification, mul: Any, add: Any, flags: Modification
             ) -> Modification:
    lms: dict[str, LandmarkChange] = {}
    for n in {**a.landmarks, **b.landmarks}:
        x, y = a.landmarks.get(n, LandmarkChange()), b.landmarks.get(n, LandmarkChange())
        lms[n] = LandmarkChange(mul(x.velocity, y.velocity), mul(x.force, y.force),
                                mul(x.attract, y.attract))
    wps: dict[int, WaypointChange] = {}
    for i in sorted({*a.waypoints, *b.waypoints}):
        p, q = a.waypoints.get(i, WaypointChange()), b.waypoints.get(i, WaypointChange())
        wps[i] = WaypointChange(mul(p.velocity, q.velocity), mul(p.force, q.force))
    shift = {k: add(a.shift.get(k, 0.0), b.shift.get(k, 0.0)) for k in {*a.shift, *b.shift}}
    return Modification(mul(a.velocity, b.velocity), mul(a.force, b.force), flags.stop,
                        flags.clarification, shift, lms, wps)


def shift_from_direction(direction: str, distance: float) -> dict[str, float]:
    """{axis: signed distance} for a move of ``distance`` [m] toward ``direction``."""
    axis, sign = _AXIS[direction.lower()]
    return {axis: sign * distance}


# ---------------------------------------------------------------------------------------------
# wire format
# ---------------------------------------------------------------------------------------------
class Parsed(NamedTuple):
    """A parsed reply: the modification and the robot's sentence ("" when none)."""

    modification: Modification
    sentence: str


_FENCE = re.compile(r"```[ \t]*(?:yaml|yml)?[ \t]*\n(.*?)(?:```|\Z)", re.DOTALL | re.IGNORECASE)
_YAML_LINE = re.compile(r"^(\s+\S.*|[^\s:#][^:#]*:\s*(\S.*)?)$")


def split_reply(raw: str) -> tuple[str, str]:
    """Split a raw reply into (YAML block, sentence).

    Accepts a fenced ```yaml block (text before it is ignored, the sentence follows it), or a bare
    block, optionally after a line holding only "yaml", followed by the sentence.
    """
    text = raw.replace("\r\n", "\n").strip()
    m = _FENCE.search(text)
    if m:
        return m.group(1), _sentence(text[m.end():])
    lines = text.split("\n")
    if lines and lines[0].strip().lower() in ("yaml", "```yaml", "yaml:"):
        lines = lines[1:]
    block: list[str] = []
    i = 0
    while i < len(lines):
        ln = lines[i]
        if not ln.strip() or ln.lstrip().startswith("#"):
            block.append(ln)
            i += 1
            continue
        if _YAML_LINE.match(ln) and not _looks_like_prose(
                ln, lines[i + 1] if i + 1 < len(lines) else ""):
            block.append(ln)
            i += 1
            continue
        break
    return "\n".join(block), _sentence("\n".join(lines[i:]))


def _looks_like_prose(line: str, following: str = "") -> bool:
    """A top-level "key: value" line whose key has many words is a sentence, not YAML.

    A bare mapping header ("back of the neck:" with nothing after the colon, no sentence
    punctuation, and an indented line after it) is YAML however many words the name has.
    """
    if line[:1].isspace():
        return False
    key, _, rest = line.partition(":")
    if not rest.strip() and following[:1].isspace() and following.strip() \
            and len(key.split()) <= 8 and not re.search(r"[,.!?'\"]", key):
        return False
    return len(key.split()) > 3


def _sentence(text: str) -> str:
    return " ".join(text.replace("```", " ").split())


def _number(value: Any, where: str, raw: str) -> float:
    if isinstance(value, bool):
        raise ModificationError(f"must be a number, got {value!r}", raw=raw, key=where)
    if isinstance(value, (int, float)):
        k = float(value)
    elif isinstance(value, str):
        s = value.strip()
        m = re.fullmatch(r"([0-9.eE+-]+)\s*/\s*([0-9.eE+-]+)", s)
        try:
            k = float(m.group(1)) / float(m.group(2)) if m else float(s)
        except (ValueError, ZeroDivisionError):
            raise ModificationError(f"must be a number or a fraction like 1/2.0, got {value!r}",
                                    raw=raw, key=where) from None
    else:
        raise ModificationError(f"must be a number, got {value!r}", raw=raw, key=where)
    if not math.isfinite(k) or k <= 0:
        raise ModificationError(f"must be a finite number > 0, got {value!r}", raw=raw, key=where)
    return k


def _flag(value: Any, where: str, raw: str) -> bool:
    if isinstance(value, bool):
        return value
    raise ModificationError(f"must be true or false, got {value!r}", raw=raw, key=where)


def _fields(body: Any, allowed: tuple[str, ...], where: str, raw: str) -> dict[str, Any]:
    if body is None:
        return {}
    if not isinstance(body, dict):
        raise ModificationError(f"must be a mapping of {', '.join(allowed)}", raw=raw, key=where)
    out: dict[str, Any] = {}
    for k, v in body.items():
        name = str(k).strip().lower()
        if name not in allowed:
            raise ModificationError(
                f"unknown field '{k}'; valid: {', '.join(allowed)}", raw=raw, key=where)
        out[name] = v
    return out


def parse_block(
    block: str,
    *,
    raw: str | None = None,
    landmarks: Landmarks | None = None,
    n_waypoints: int | None = None,
) -> Modification:
    """Parse the YAML block of a reply, validating names against the trajectory when given."""
    raw = block if raw is None else raw
    if not block.strip():
        return Modification()
    try:
        data = yaml.safe_load(block)
    except yaml.YAMLError as e:
        raise ModificationError(f"not valid YAML: {e}".splitlines()[0], raw=raw) from None
    if data is None:
        return Modification()
    if not isinstance(data, dict):
        raise ModificationError("the YAML block must be a mapping of scopes", raw=raw)
    g: dict[str, Any] = {}
    lms: dict[str, LandmarkChange] = {}
    wps: dict[int, WaypointChange] = {}
    for key, body in data.items():
        skey = str(key).strip()
        if skey.lower() == "global":
            g = _fields(body, GLOBAL_FIELDS, "global", raw)
            continue
        m = _WAYPOINT_KEY.match(skey)
        if m:
            try:
                i = int(m.group(1))
            except ValueError:
                raise ModificationError("waypoint numbers are whole numbers from 1", raw=raw,
                                        key=skey) from None
            if i < 1 or (n_waypoints is not None and i > n_waypoints):
                top = "" if n_waypoints is None else f" to {n_waypoints}"
                raise ModificationError(f"no such waypoint; valid: 1{top}", raw=raw, key=skey)
            f = _fields(body, WAYPOINT_FIELDS, skey, raw)
            wps[i] = WaypointChange(*(_number(f.get(n, 1.0), f"{skey}.{n}", raw)
                                      for n in WAYPOINT_FIELDS[::-1]))
            continue
        name = skey
        if landmarks is not None:
            found = landmarks.find(skey)
            if found is None:
                valid = ", ".join(landmarks.names) or "(none)"
                raise ModificationError(f"not a landmark of this trajectory; valid: {valid}",
                                        raw=raw, key=skey)
            name = found
        f = _fields(body, LANDMARK_FIELDS, skey, raw)
        lms[name] = LandmarkChange(
            velocity=_number(f.get("velocity", 1.0), f"{skey}.velocity", raw),
            force=_number(f.get("force", 1.0), f"{skey}.force", raw),
            attract=_number(f.get("attract", 1.0), f"{skey}.attract", raw),
        )
    shift: dict[str, float] = {}
    sbody = g.get("shift")
    if sbody is not None:
        if not isinstance(sbody, dict):
            raise ModificationError("must map directions to distances in metres, e.g. {up: 0.02}",
                                    raw=raw, key="global.shift")
        for d, dist in sbody.items():
            dname = str(d).strip().lower()
            if dname not in _AXIS:
                raise ModificationError(f"unknown direction '{d}'; valid: {', '.join(OPPOSITE)}",
                                        raw=raw, key="global.shift")
            for axis, val in shift_from_direction(dname, _number(dist, f"global.shift.{d}",
                                                                 raw)).items():
                shift[axis] = shift.get(axis, 0.0) + val
    return Modification(
        velocity=_number(g.get("velocity", 1.0), "global.velocity", raw),
        force=_number(g.get("force", 1.0), "global.force", raw),
        stop=_flag(g.get("stop", False), "global.stop", raw),
        clarification=_flag(g.get("clarification", False), "global.clarification", raw),
        shift=shift,
        landmarks=lms,
        waypoints=dict(sorted(wps.items())),
    )


def parse_reply(
    raw: str, *, landmarks: Landmarks | None = None, n_waypoints: int | None = None
) -> Parsed:
    """Parse a full reply (YAML block and sentence) in the paper's wire format."""
    block, sentence = split_reply(raw)
    return Parsed(parse_block(block, raw=raw, landmarks=landmarks, n_waypoints=n_waypoints),
                  sentence)


def _num(k: float) -> str:
    """2.0 -> "2.0"; 0.5 -> "1/2.0": fractions with numerator 1 below one, as the prompt asks."""
    if k >= 1.0:
        return repr(float(k))
    return "1/" + repr(1.0 / float(k))


def to_wire(mod: Modification, sentence: str = "") -> str:
    """Write ``mod`` in the wire format (bare block, only changed fields), then ``sentence``."""
    lines: list[str] = []
    for i, w in mod.waypoints.items():
        body = [f"    {n}: {_num(getattr(w, n))}" for n in WAYPOINT_FIELDS if getattr(w, n) != 1.0]
        if body:
            lines += [f"waypoint {i}:", *body]
    g: list[str] = []
    if mod.clarification:
        g.append("    clarification: true")
    if mod.force != 1.0:
        g.append(f"    force: {_num(mod.force)}")
    if mod.stop:
        g.append("    stop: true")
    if mod.velocity != 1.0:
        g.append(f"    velocity: {_num(mod.velocity)}")
    sh = [(axis, d) for axis, d in sorted(mod.shift.items()) if d != 0.0]
    if sh:
        g.append("    shift:")
        for axis, d in sh:
            name = axis if d > 0 else OPPOSITE[axis]
            g.append(f"        {name}: {abs(d)!r}")
    if g:
        lines += ["global:", *g]
    for n, c in mod.landmarks.items():
        body = [f"    {k}: {_num(getattr(c, k))}" for k in LANDMARK_FIELDS if getattr(c, k) != 1.0]
        if body:
            lines += [f"{n}:", *body]
    text = "\n".join(lines)
    if sentence:
        text = f"{text}\n{sentence}" if text else sentence
    return text
