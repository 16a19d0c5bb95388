"""Named points (body landmarks or scene objects), nearest-landmark labels, anatomy and frames.

Landmark names are free text ("left wrist", "blue cup"). Body names get anatomical meaning:
chains ordered distal to proximal (for "up" / "down"), groups ("arm" = wrist + elbow + ...), and a
side ("left" / "right") resolved from the side the trajectory visits.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from bridge_hri.errors import TrajectoryError
from bridge_hri.trajectory import FloatArray

DEFAULT_PROXIMITY = 0.10  # [m] a waypoint farther than this from every landmark is "none"

SIDES = ("left", "right")

# Distal -> proximal ("up" walks right); torso/head lower -> upper.
CHAINS: tuple[tuple[str, ...], ...] = (
    ("fingers", "hand", "wrist", "forearm", "elbow", "upper arm", "shoulder"),
    ("toes", "foot", "ankle", "shin", "calf", "knee", "thigh", "hip"),  # shin, calf: one level
    ("hip", "waist", "stomach", "chest", "neck", "chin", "mouth", "nose", "eye", "forehead",
     "head"),
    ("hip", "lower back", "back", "upper back", "shoulder blade", "neck"),  # the back, upward
)

_CHAIN_BASES = frozenset(b for chain in CHAINS for b in chain)

# Group word -> body parts it covers (unsided base names).
GROUPS: Mapping[str, tuple[str, ...]] = {
    "arm": ("hand", "wrist", "forearm", "elbow", "upper arm", "shoulder"),
    "forearm": ("wrist", "forearm", "elbow"),
    "lower arm": ("wrist", "forearm", "elbow"),
    "upper arm": ("elbow", "upper arm", "shoulder"),
    "hand": ("hand", "fingers", "wrist"),
    "leg": ("foot", "ankle", "shin", "calf", "knee", "thigh", "hip"),
    "lower leg": ("ankle", "shin", "calf", "knee"),
    "shin": ("ankle", "shin", "knee"),
    "thigh": ("knee", "thigh", "hip"),
    "foot": ("toes", "foot", "ankle"),
    "face": ("mouth", "nose", "chin", "cheek", "eye", "eyebrow", "forehead", "lips"),
    "head": ("head", "forehead", "eye", "eyebrow", "nose", "mouth", "chin", "cheek", "lips",
             "ear"),
    "torso": ("chest", "stomach", "waist", "back", "lower back", "upper back"),
    "back": ("lower back", "back", "upper back", "shoulder blade"),
    "upper back": ("upper back", "shoulder blade"),
}

# Frame direction -> its opposite.
OPPOSITE: Mapping[str, str] = {
    "up": "down", "down": "up", "left": "right", "right": "left", "forward": "back",
    "back": "forward",
}


_PART_MODIFIERS = ("inner", "outer", "upper", "lower", "top", "bottom", "front", "back", "middle",
                   "bony", "soft", "under", "inside", "outside")


_PART_NOUNS = ("crease", "bone", "blade", "joint", "pit", "tip", "area", "region", "fold", "pad",
               "bump", "side", "top", "bit", "nape", "button")


# everyday names of a part on a chain ("belly button" sits on the stomach, "ribs" on the chest)
_PART_ALIASES: Mapping[str, str] = {"belly": "stomach", "tummy": "stomach", "navel": "stomach",
                                    "abdomen": "stomach", "ribs": "chest", "rib": "chest",
                                    "ribcage": "chest", "breastbone": "chest",
                                    "knuckles": "hand", "knuckle": "hand", "palm": "hand",
                                    "fingertips": "fingers", "fingertip": "fingers",
                                    "fingernails": "fingers", "toenails": "toes",
                                    "heel": "foot", "sole": "foot", "instep": "foot",
                                    "toe": "toes", "big toe": "toes", "little toe": "toes"}


def part_of(base: str) -> str:
    """The part a compound landmark name sits on: "back of neck" -> "neck", "inner wrist" ->
    "wrist", "shoulder blade" -> "shoulder", "belly button" -> "stomach"; any other name is
    itself ("table leg" is not a leg, "hand cream" is not a hand)."""
    m = re.search(r"\bof (?:the |my |your )?([a-z]+)$", base)
    if m:
        return _PART_ALIASES.get(m.group(1), m.group(1))
    words = base.split()
    if len(words) == 2 and words[0] in _PART_MODIFIERS:
        return _PART_ALIASES.get(words[1], words[1])
    if len(words) == 2 and words[1] in _PART_NOUNS:  # "elbow crease", "shoulder blade"
        return _PART_ALIASES.get(words[0], words[0])
    return _PART_ALIASES.get(base, base)


def split_side(name: str) -> tuple[str | None, str]:
    """("left", "wrist") for "left wrist"; (None, "mouth") for "mouth"; ("right", "inside of the
    elbow") for "inside of the right elbow"."""
    words = name.strip().lower().split()
    if len(words) > 1 and words[0] in SIDES:
        return words[0], " ".join(words[1:])
    inner = [i for i, w in enumerate(words) if w in SIDES and 0 < i < len(words) - 1]
    if len(inner) == 1 and "of" in words[:inner[0]]:
        return words[inner[0]], " ".join(w for i, w in enumerate(words) if i != inner[0])
    return None, " ".join(words)


@dataclass(frozen=True, eq=False)
class Landmarks:
    """An ordered set of named points."""

    names: tuple[str, ...]
    positions: FloatArray  # (m, 3) [m]

    def __post_init__(self) -> None:
        p = np.array(self.positions, dtype=np.float64, copy=True).reshape(-1, 3)
        p.setflags(write=False)
        object.__setattr__(self, "positions", p)
        names = tuple(self.names)
        object.__setattr__(self, "names", names)
        if len(names) != p.shape[0]:
            raise TrajectoryError(f"{len(names)} landmark names for {p.shape[0]} positions",
                                  field="landmarks")
        seen: set[str] = set()
        for nm in names:
            key = nm.lower()
            if not nm.strip():
                raise TrajectoryError("a landmark name is empty", field="landmarks")
            if key in seen:
                raise TrajectoryError(f"landmark '{nm}' appears twice", field="landmarks")
            seen.add(key)
        if not np.isfinite(p).all():
            i = int(np.argmax(~np.isfinite(p).all(axis=1)))
            raise TrajectoryError("position must be finite", field=f"landmarks.{names[i]}")

    @classmethod
    def from_mapping(cls, items: Mapping[str, Iterable[float]]) -> Landmarks:
        names = tuple(items)
        pos = np.array([list(items[n]) for n in names], dtype=np.float64).reshape(-1, 3)
        return cls(names, pos)

    @classmethod
    def empty(cls) -> Landmarks:
        return cls((), np.zeros((0, 3)))

    def __len__(self) -> int:
        return len(self.names)

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and self.find(name) is not None

    def find(self, name: str) -> str | None:
        """The stored spelling of ``name`` (case-insensitive, spaces collapsed), else None."""
        key = " ".join(name.lower().split())
        for nm in self.names:
            if " ".join(nm.lower().split()) == key:
                return nm
        return None

    def position(self, name: str) -> FloatArray:
        found = self.find(name)
        if found is None:
            raise KeyError(name)
        p: FloatArray = self.positions[self.names.index(found)]
        return p

    def as_dict(self) -> dict[str, list[float]]:
        return {n: [float(c) for c in p] for n, p in zip(self.names, self.positions)}

    # geometry ---------------------------------------------------------------------------------
    def distances(self, x: FloatArray) -> FloatArray:
        """(n, m) distances [m] from each of n points to each landmark."""
        x = np.asarray(x, dtype=np.float64).reshape(-1, 3)
        if len(self) == 0:
            return np.zeros((x.shape[0], 0))
        d: FloatArray = np.linalg.norm(x[:, None, :] - self.positions[None, :, :], axis=2)
        return d

    def nearest(self, x: FloatArray, threshold: float = DEFAULT_PROXIMITY) -> list[str | None]:
        """Per point, the nearest landmark's name if within ``threshold`` [m], else None."""
        d = self.distances(x)
        if d.shape[1] == 0:
            return [None] * d.shape[0]
        j = np.argmin(d, axis=1)
        dmin = d[np.arange(d.shape[0]), j]
        return [self.names[int(k)] if dm <= threshold else None for k, dm in zip(j, dmin)]

    # anatomy ----------------------------------------------------------------------------------
    def visited_side(self, labels: Iterable[str | None]) -> str | None:
        """The side ("left"/"right") the trajectory works on most, from its nearest labels."""
        counts = {s: 0 for s in SIDES}
        for lab in labels:
            if lab is not None:
                side, _ = split_side(lab)
                if side:
                    counts[side] += 1
        if counts["left"] == counts["right"]:
            return None
        return "left" if counts["left"] > counts["right"] else "right"

    def resolve(self, part: str, side: str | None = None) -> list[str]:
        """Landmark names for a body part or group word, on ``side`` when the part is sided.

        "wrist" -> ["left wrist"] when side is "left"; "arm" -> the arm landmarks that exist;
        an exact landmark name resolves to itself. Unknown parts give [].
        """
        exact = self.find(part)
        if exact is not None:
            return [exact]
        p_side, base = split_side(part)
        side = p_side or side
        bases = GROUPS.get(base, (base,))
        if base in GROUPS and any(split_side(n)[1] == base for n in self.names):
            bases = (base,)  # "thigh" where a thigh landmark exists: that one, not its group
        out: list[str] = []
        for b in bases:
            hits = [n for n in self.names if split_side(n)[1] == b]
            sided = [n for n in hits if split_side(n)[0] == side] if side else []
            unsided = [n for n in hits if split_side(n)[0] is None]
            chosen = sided or unsided or (hits if side is None else [])
            out.extend(h for h in chosen if h not in out)
        if base in GROUPS and out:  # a group holds the compound places on it ("top of the head")
            # (not a place of its own chain: the shoulder blade is on the back, not the arm)
            on = [n for n in self.names if n not in out and split_side(n)[1] not in bases
                  and part_of(split_side(n)[1]) in bases and split_side(n)[0] in (None, side)
                  and split_side(n)[1] not in _CHAIN_BASES]
            out.extend(on)
        if not out:  # "neck" for "back of neck", "wrist" for "inner wrist": the part it is on
            hits = [n for n in self.names if part_of(split_side(n)[1]) in bases] or [
                n for n in self.names if len(base) >= 5 and " " not in split_side(n)[1]
                and split_side(n)[1].startswith(base.rstrip("s"))]  # "fingers": "fingertips"
            sided = [n for n in hits if split_side(n)[0] == side] if side else []
            out = sided or [n for n in hits if split_side(n)[0] is None] or (
                hits if side is None else [])
        return out

    def step(self, anchor: str, direction: int) -> str | None:
        """The landmark one step up (+1) or down (-1) the anatomical chain from ``anchor``.

        Skips chain entries that are not landmarks and keeps the anchor's side; None at the end.
        """
        side, base = split_side(anchor)
        for chain in CHAINS:
            if base not in chain:
                continue
            i = chain.index(base) + direction
            while 0 <= i < len(chain):
                cands = self.resolve(chain[i], side)
                cands = [c for c in cands if split_side(c)[1] == chain[i]]
                if cands:
                    return cands[0]
                i += direction
        return None


@dataclass(frozen=True)
class Frame:
    """Named directions in the speaker's frame, as unit vectors in trajectory coordinates."""

    directions: Mapping[str, tuple[float, float, float]]

    @classmethod
    def default(cls) -> Frame:
        return cls({"up": (0.0, 0.0, 1.0)})

    @classmethod
    def from_mapping(cls, items: Mapping[str, Iterable[float]], source: str = "<data>") -> Frame:
        dirs: dict[str, tuple[float, float, float]] = {}
        for key, vec in items.items():
            name = str(key).lower()
            if name not in OPPOSITE:
                raise TrajectoryError(
                    f"unknown direction '{key}'; valid: {', '.join(OPPOSITE)}",
                    source=source, field=f"frame.{key}")
            try:
                a = np.array(list(vec), dtype=np.float64)
            except (TypeError, ValueError):
                raise TrajectoryError("must be a list of 3 numbers", source=source,
                                      field=f"frame.{key}") from None
            norm = float(np.linalg.norm(a)) if a.shape == (3,) else 0.0
            if a.shape != (3,) or not np.isfinite(a).all() or norm == 0:
                raise TrajectoryError("must be a non-zero list of 3 finite numbers",
                                      source=source, field=f"frame.{key}")
            u = a / norm
            dirs[name] = (float(u[0]), float(u[1]), float(u[2]))
        return cls(dirs)

    def vector(self, name: str) -> FloatArray | None:
        """The unit vector for ``name``, from its opposite when only that is given; else None."""
        name = name.lower()
        if name in self.directions:
            return np.array(self.directions[name])
        opp = OPPOSITE.get(name)
        if opp is not None and opp in self.directions:
            return -np.array(self.directions[opp])
        return None

    def names(self) -> list[str]:
        """Every direction this frame defines, opposites included."""
        return [d for d in OPPOSITE if self.vector(d) is not None]
