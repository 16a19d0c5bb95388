"""What the scene offers to talk about: landmark words, sides, the anchor, and the stages.

Computed once per (trajectory, landmarks) pair and cached, so an utterance costs a few dict
look-ups. Stages follow the appendix prompt: waypoints that are not near a landmark but come
before ones that are approach the person; those after move away (retreat); the rest are contact.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from bridge_hri.interpret.local.lexicon import BODY_WORDS, LIMB_BASES, OBJECT_SYNONYMS
from bridge_hri.interpret.local.normalize import COMMON_ENGLISH
from bridge_hri.landmarks import CHAINS, GROUPS, Landmarks, part_of, split_side
from bridge_hri.scene import Scene

_BODY_BASES = frozenset({b for chain in CHAINS for b in chain} | set(GROUPS) | {"lips", "cheek"})
_FACE_PARTS = frozenset({"nose", "chin", "cheek", "lips", "jaw", "teeth", "face"})
_STOP = frozenset({"the", "a", "an", "of", "my", "your", "and", "on", "in", "with", "to"})


def is_body(name: str) -> bool:
    """True for a body landmark ("left wrist", "mouth"), False for an object ("coffee mug")."""
    base = split_side(name)[1]
    part = part_of(base)
    return base in _BODY_BASES or part in _BODY_BASES or part in BODY_WORDS


def _plurals(word: str) -> set[str]:
    out = {word}
    if word.endswith("s") and len(word) > 3:
        out.add(word[:-1])
    else:
        out.add(word + "s")
        out.add(word + "es")
    return out


@dataclass(frozen=True, eq=False)
class SceneInfo:
    """Per-scene facts the parser needs."""

    landmarks: Landmarks
    labels: tuple[str | None, ...]
    side: str | None  # side the trajectory works on
    visited: tuple[str, ...]  # landmarks in the labels, most visited first
    person: tuple[str, ...]  # body landmarks the trajectory works at (empty in object scenes)
    stages: dict[str, tuple[int, ...]]  # approach/retreat/contact/start/end -> waypoints (from 1)
    objects: dict[str, tuple[str, ...]]  # word -> object landmark names it may mean
    object_words: tuple[str, ...]  # every word of object names (for repair and parsing)
    frame_dirs: frozenset[str]
    n: int
    x: np.ndarray  # (n, 3) waypoint positions [m]
    f: np.ndarray  # (n,) forces [N]
    surface: frozenset[str] = frozenset()  # words for the worked surface ("desk", "counter")
    task: frozenset[str] = frozenset()  # words of the scene's name ("back-washing": the back)
    place_words: tuple[str, ...] = ()  # words of the body landmarks' names, sides left out
    object_names: tuple[str, ...] = ()  # the things' landmark names, lower case, sorted

    def stages_for(self, stage: str, target: tuple[str, ...] = (), toward: bool = False
                   ) -> tuple[int, ...]:
        """Waypoints of ``stage``; relative to ``target`` landmarks when the person named one.

        "on the way to my mouth" / "on the way back to the bowl" (``toward``) is the approach to
        the target; "when you leave my mouth" the retreat from it.
        """
        if not target:
            return self.stages.get(stage, ())
        if toward:
            stage = "approach"
        st = _stages(self.labels, self.x, self.f, tuple(target), self.landmarks)
        return st.get(stage, ())

    def anchor(self, direction: int) -> str | None:
        """The landmark "up"/"down" starts from: the visited body landmark furthest that way."""
        body = [n for n in self.visited if is_body(n)]
        if not body:
            return None
        # ranks along the chain that holds most of the places worked on (the hips of a low-back
        # rub are the bottom of the back, not the top of the leg)
        chain = max(CHAINS, key=lambda c: sum(split_side(n)[1] in c for n in body))
        on_chain = [n for n in body if split_side(n)[1] in chain]
        if on_chain:
            body = on_chain

        def rank(name: str) -> int:
            base = split_side(name)[1]
            for c in (chain, *CHAINS):
                if base in c:
                    return c.index(base)
            return 0
        return max(body, key=rank) if direction > 0 else min(body, key=rank)

    def wall_is_forward(self) -> bool:
        """True when "towards the wall" means the far side of the surface worked on (a worktop
        against a wall, with a frame that has forward), not a wall in the scene."""
        return "forward" in self.frame_dirs and "wall" not in self.objects \
            and "wall" not in self.surface and not self.person  # (on a person: their back)

    def anchor_is_limb(self) -> bool:
        """True when up / down run along a limb (most of the places worked on are on one)."""
        a = self.anchor(+1)
        limbs = [n for n in self.person if part_of(split_side(n)[1]) in LIMB_BASES - {"shoulder"}]
        return a is not None and split_side(a)[1] in LIMB_BASES \
            and 2 * len(limbs) > len(self.person)

    def body_part(self, base: str, side: str | None) -> list[str]:
        """Landmarks for a body word: sided from the utterance, else the visited side."""
        if side == "other" and self.side is not None:
            side = "right" if self.side == "left" else "left"
        elif side == "other":
            side = None
        names = self.landmarks.resolve(base, side or self.side)
        if not names and side is None:
            names = self.landmarks.resolve(base, None)
        if not names and base in _FACE_PARTS:  # "too close to my nose": the face is the mouth
            names = self.landmarks.resolve("face", None)
        if not names and base in ("fingers", "toes"):  # "my fingers" washing the hands
            names = self.body_part("hand" if base == "fingers" else "foot", side)
        return names

    def find_objects(self, words: Sequence[str]) -> tuple[list[str], str | None]:
        """Object landmarks named by ``words`` (best-scoring name), and the word that named it."""
        scores: dict[str, int] = {}
        first: str | None = None
        for w in words:
            for name in self.objects.get(w, ()):
                scores[name] = scores.get(name, 0) + 1
                first = first or w
        if not scores:
            return [], None
        top = max(scores.values())
        return [n for n, s in scores.items() if s == top], first


def _stages(labels: Sequence[str | None], x: np.ndarray, f: np.ndarray,
            person: Sequence[str], landmarks: Landmarks) -> dict[str, tuple[int, ...]]:
    """approach / retreat / contact / between / transfer / start / end waypoints (from 1) around
    ``person``."""
    n = len(labels)
    # touching: at a body landmark, or pressing far from every landmark (mid-way along a long
    # stroke); pressing at an object (the bowl) is not touching the person
    contact = [lab in person or (lab is None and bool(fi > 0))
               for lab, fi in zip(labels, f, strict=True)] if person else [bool(fi > 0) for fi in f]
    if not any(contact):
        contact = [lab is not None for lab in labels]
    pts = np.array([landmarks.position(p) for p in person]) if person else None
    if pts is not None and len(pts):
        dist = np.min(np.linalg.norm(x[:, None, :] - pts[None, :, :], axis=2), axis=1)
    else:
        dist = np.zeros(n)
    free = [not c and (labels[i] is None or not person) for i, c in enumerate(contact)]
    approach: set[int] = set()
    retreat: set[int] = set()
    idx = [i for i, c in enumerate(contact) if c]
    runs: list[tuple[int, int]] = []  # [a, b) of non-contact waypoints
    i = 0
    while i < n:
        if contact[i]:
            i += 1
            continue
        j = i
        while j < n and not contact[j]:
            j += 1
        runs.append((i, j))
        i = j
    for a, b in runs:
        lead, trail = a == 0, b == n
        if lead and not idx:
            continue
        if not lead:  # retreat prefix: moving away from the last contact
            k = a
            while k < b and free[k] and (trail or k == a or dist[k] > dist[k - 1] + 1e-6):
                retreat.add(k)
                k += 1
        if not trail:  # approach suffix: closing in on the next contact
            k = b - 1
            while k >= a and free[k] and (lead or k == b - 1 or dist[k] > dist[k + 1] + 1e-6):
                approach.add(k)
                k -= 1
    cont = tuple(i + 1 for i in idx)
    # the moves from one place worked on to the next: every run between two contacts
    transfer = tuple(i + 1 for a, b in runs if a > 0 and b < n and idx for i in range(a, b))
    # the start is the lead-in before anything is touched or reached (the bowl, in feeding)
    first = min([i for i in range(n) if labels[i] is not None or f[i] > 0] + idx[:1], default=0)
    start = tuple(range(1, first + 1)) if first > 0 else tuple(range(1, min(n, 3) + 1))
    end = tuple(range(idx[-1] + 2, n + 1)) if idx and idx[-1] < n - 1 else \
        tuple(range(max(1, n - 2), n + 1))
    between = tuple(sorted(i + 1 for i in approach | retreat))
    return {"approach": tuple(sorted(i + 1 for i in approach)),
            "retreat": tuple(sorted(i + 1 for i in retreat)), "contact": cont,
            "between": between, "transfer": transfer or between, "start": start, "end": end}


_TASK_OBJECT = re.compile(r"^(?:wipe|clean|dust|scrub|polish|wash|sweep|erase|mop|wipe down"
                          r"|clean off|write on|draw on)\s+(?:the |a |an |two |three |four |your )?"
                          r"([a-z]+(?: [a-z]+)?)")


_SURFACE_HEADS = ("board", "table", "top", "desk", "shelf", "counter", "screen", "window",
                  "wall", "floor", "door", "mirror", "glass", "rail", "sill", "ledge")


# words of a scene description that name nothing one could work at
_DESCRIPTION_STOP = frozenset("""
the a an of and or but with without on in at to from into onto over under past by for around
near between along across through up down off out away back then twice three four two five six
times rows row passes pass strokes stroke lengthwise crosswise side sides top bottom left right
front first last each every its their his her my your our this that these those is are be while
when after before clamped placed standing sitting lying held using start end middle one
""".split())  # noqa: SIM905


# what a worked surface is made of ("harder on the wood"): the surface, not a missing object
MATERIALS = frozenset("""
wood wooden glass marble granite metal steel plastic paintwork varnish tiles tile laminate
enamel chrome leather fabric
""".split())  # noqa: SIM905


def surface_words(scene: Scene) -> frozenset[str]:
    """Words for what the task works on and with, that are not landmarks.

    The scene's name, the description's object ("wipe the table"), and every other content word
    of the description ("sand a shelf board clamped on a workbench"): the person may talk about
    them ("slower on the board"), and they are not objects missing from the scene.
    """
    out = set(re.findall(r"[a-z]+", (scene.name or "").lower()))
    desc = (scene.description or "").lower()
    m = _TASK_OBJECT.match(desc)
    if m:
        out.update(m.group(1).split())
    named = {t for n in scene.landmarks.names for t in re.findall(r"[a-z0-9]+", n.lower())}
    named |= {f for t in list(named) for f in _plurals(t)}
    out.update(w for w in re.findall(r"[a-z]+", desc)[1:]
               if w not in _DESCRIPTION_STOP and w not in named and w not in BODY_WORDS)
    for w in list(out):  # "whiteboard" is also "the board", "tabletop" "the table"
        for head in _SURFACE_HEADS:
            if w.endswith(head) and len(w) > len(head) + 2:
                out.add(head)
    return frozenset(w for w in out if len(w) > 2) - {"the", "and", "wiping", "cleaning"}


def scene_info(scene: Scene, labels: Sequence[str | None]) -> SceneInfo:
    """Compute the facts (uncached); use :func:`cached_info` in the hot path."""
    lms = scene.landmarks
    counts: dict[str, int] = {}
    for lab in labels:
        if lab is not None:
            counts[lab] = counts.get(lab, 0) + 1
    visited = tuple(sorted(counts, key=lambda k: -counts[k]))
    person = tuple(v for v in visited if is_body(v))
    objects: dict[str, list[str]] = {}
    words: list[str] = []
    surface = surface_words(scene)
    heads = {re.findall(r"[a-z0-9]+", n.lower())[-1] for n in lms.names
             if re.search(r"[a-z0-9]", n)}
    for name in lms.names:
        if is_body(name):
            continue
        toks = [t for t in re.findall(r"[a-z0-9]+", name.lower()) if t not in _STOP]
        head = toks[-1] if toks else name.lower()
        for t in toks:
            words.append(t)
            if t in surface and t not in heads:
                continue  # "press harder on the desk" is the surface, not the "desk lamp"
            for form in _plurals(t):
                objects.setdefault(form, []).append(name)
        if len(toks) == 2:  # "the pillbox" for the "pill box"
            for form in _plurals(toks[0] + toks[1]):
                if name not in objects.setdefault(form, []):
                    objects[form].append(name)
        for syn in (*OBJECT_SYNONYMS.get(head, ()), *(s for t in toks if t != head
                                                    for s in OBJECT_SYNONYMS.get(t, ()))):
            if syn in surface:
                continue  # wiping a bed's rail, "the rail" is the rail, not the IV pole
            for form in _plurals(syn):  # ("remote control": the remote's "clicker" too)
                if name not in objects.setdefault(form, []):
                    objects[form].append(name)
    _add_compound_heads(objects, lms.names, surface)
    traj = scene.trajectory
    stages = _stages(labels, traj.x, traj.f, person, lms)
    return SceneInfo(lms, tuple(labels), lms.visited_side(labels), visited, person, stages,
                     {k: tuple(v) for k, v in objects.items()}, tuple(dict.fromkeys(words)),
                     frozenset(scene.frame.names()), len(traj), traj.x, traj.f, surface,
                     frozenset(re.findall(r"[a-z]+", (scene.name or "").lower())),
                     tuple(dict.fromkeys(w for n in lms.names if is_body(n)
                                         for w in re.findall(r"[a-z]+", n.lower())
                                         if w not in ("left", "right") and len(w) >= 3)),
                     tuple(sorted({n.lower() for n in lms.names if not is_body(n)})))


_INFLECTED = re.compile(r"(?:ing|ings|less|let|lets|ness|ment|ments|ship|day|days)$")
_SUFFIXES = frozenset((  # second halves that only inflect ("counting")
    "ing", "ings", "less", "let", "lets", "day", "days", "ness", "ment", "ments", "able", "ful",
    "ship", "ion", "ions", "ling", "ward", "wards", "ish", "ism", "ist", "ity", "age", "ery",
    "est", "ers", "ies", "per", "pers",
))
# first halves that are words of the request itself ("turn it down" is not the turntable)
_NOT_HEADS = frozenset((
    "turn", "talk", "play", "work", "stand", "take", "make", "back", "push", "pull", "lift",
    "press", "wipe", "wash", "rest", "over", "under", "down", "with", "side", "hold", "keep",
    "move", "slow", "fast", "hard", "soft", "light", "high", "wind",
))


def _add_compound_heads(objects: dict[str, list[str]], names: Sequence[str],
                        surface: frozenset[str]) -> None:
    """"the handle" for the "handlebar", "the letter" for the "letterbox": a name's word made of
    two common words goes by its first too, where nothing else in the scene does (and that first
    half is no body word, surface or word of a request)."""
    found: dict[str, list[str]] = {}
    for name in names:
        if is_body(name):
            continue
        for t in re.findall(r"[a-z]+", name.lower()):
            if _INFLECTED.search(t):
                continue  # "reading glasses", "cordless drill": no compound there
            for i in range(4, len(t) - 2):
                a, b = t[:i], t[i:]
                if a in COMMON_ENGLISH and b in COMMON_ENGLISH and not a.endswith("s") \
                        and b not in _SUFFIXES and a not in _NOT_HEADS and a not in surface \
                        and a not in BODY_WORDS:
                    for form in _plurals(a):
                        if name not in found.setdefault(form, []):
                            found[form].append(name)
    for form, owners in found.items():
        if form not in objects:
            objects[form] = owners


_CACHE: dict[tuple[int, int], tuple[Scene, tuple[str | None, ...], SceneInfo]] = {}


def cached_info(scene: Scene, labels: Sequence[str | None]) -> SceneInfo:
    """:func:`scene_info`, memoised on the scene's trajectory and landmarks objects."""
    key = (id(scene.trajectory), id(scene.landmarks))
    hit = _CACHE.get(key)
    lab = tuple(labels)
    if hit is not None and hit[0].trajectory is scene.trajectory \
            and hit[0].landmarks is scene.landmarks and hit[1] == lab:
        return hit[2]
    info = scene_info(scene, lab)
    if len(_CACHE) > 32:
        _CACHE.clear()
    _CACHE[key] = (scene, lab, info)
    return info
