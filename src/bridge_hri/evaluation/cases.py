"""Interpretation case files (FORMATS.md section 2): loading, validation, history replay.

A case is one utterance against a trajectory with the *effect* a correct interpretation must
have. Files are validated with pydantic; every error is a :class:`CaseFileError` that names the
file and the line (taken from the YAML node marks). Loading also replays each case's history
(parse each past reply, apply it with :data:`bridge_hri.editing.DEFAULT`), so a case holds the
scene the utterance is heard in and the :class:`Context` an interpreter gets.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from bridge_hri.editing import DEFAULT, EditParams, edit
from bridge_hri.errors import BridgeError, CaseFileError
from bridge_hri.files import load_scene, scenario_names
from bridge_hri.interpret.base import Context, Exchange, Reply
from bridge_hri.modification import parse_reply
from bridge_hri.scene import Scene

Outcome = Literal["change", "clarify", "ignore", "no_change", "stop"]
OUTCOMES: tuple[str, ...] = ("change", "clarify", "ignore", "no_change", "stop")
UP, DOWN = 1.02, 0.98  # ratio bounds of "up" / "down"; [DOWN, UP] is "unchanged"
NEAR = 0.10  # [m] the {near: L} selector's distance (FORMATS.md)


# ---------------------------------------------------------------------------------------------
# typed cases
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Selector:
    """Which waypoints an effect is about: all, numbers (from 1), near a landmark, the K closest."""

    kind: Literal["all", "list", "near", "closest"]
    waypoints: tuple[int, ...] = ()  # for "list", numbered from 1
    landmark: str = ""  # for "near" / "closest" (the scene's spelling)
    count: int = 0  # for "closest"

    def indices(self, scene: Scene) -> list[int]:
        """0-based indices of the selected waypoints of ``scene.trajectory``."""
        n = len(scene.trajectory)
        if self.kind == "all":
            return list(range(n))
        if self.kind == "list":
            return [i - 1 for i in self.waypoints]
        if self.kind == "near":
            labels = scene.landmarks.nearest(scene.trajectory.x, NEAR)
            return [i for i, lab in enumerate(labels) if lab == self.landmark]
        d = np.linalg.norm(scene.trajectory.x - scene.landmarks.position(self.landmark), axis=1)
        return sorted(int(i) for i in np.argsort(d, kind="stable")[: self.count])

    def describe(self) -> str:
        if self.kind == "all":
            return "all waypoints"
        if self.kind == "list":
            return "waypoints " + ", ".join(map(str, self.waypoints))
        if self.kind == "near":
            return f"waypoints near {self.landmark}"
        return f"the {self.count} waypoints closest to {self.landmark}"


@dataclass(frozen=True)
class Factor:
    """Accepted range of a new/old ratio (inclusive); ``label`` is how the case wrote it."""

    lo: float
    hi: float
    label: str

    def holds(self, ratio: float) -> bool:
        return self.lo - 1e-9 <= ratio <= self.hi + 1e-9


@dataclass(frozen=True)
class QuantityEffect:
    """A velocity or force effect: the ratio at ``at`` fits ``factor``; ``unchanged`` stays put."""

    at: Selector
    factor: Factor
    unchanged: Selector | None = None


@dataclass(frozen=True)
class PositionEffect:
    """Waypoints at ``at`` move toward / away from a landmark, or along a frame direction."""

    at: Selector
    toward: str | None = None
    away_from: str | None = None
    direction: str | None = None

    def describe(self) -> str:
        if self.toward:
            return f"toward {self.toward}"
        if self.away_from:
            return f"away from {self.away_from}"
        return f"direction {self.direction}"


@dataclass(frozen=True)
class Expectation:
    outcome: Outcome
    velocity: QuantityEffect | None = None
    force: QuantityEffect | None = None
    position: PositionEffect | None = None

    def describe(self) -> str:
        """A short human summary, e.g. "change: velocity down at all waypoints"."""
        if self.outcome != "change":
            return self.outcome
        parts = []
        for name in ("velocity", "force"):
            q: QuantityEffect | None = getattr(self, name)
            if q is not None:
                parts.append(f"{name} {q.factor.label} at {q.at.describe()}")
        if self.position is not None:
            parts.append(f"position {self.position.describe()} at {self.position.at.describe()}")
        return "change: " + "; ".join(parts)


@dataclass(frozen=True)
class Case:
    """One loaded case: the scene after its history, and the context an interpreter sees."""

    id: str
    utterance: str
    expect: Expectation
    scene: Scene  # the trajectory *after* the history was applied
    history: tuple[Exchange, ...] = ()
    pending_question: str | None = None  # the last history reply's question, if it asked one
    trajectory_ref: str = ""  # as written in the file
    source: str = ""  # the case file
    line: int = 0  # the line the case starts on

    @property
    def category(self) -> str:
        """The id's prefix before the first "-" ("vel", "obj", ...)."""
        return self.id.split("-", 1)[0]

    def context(self, params: EditParams = DEFAULT) -> Context:
        return Context(self.scene, self.history, self.pending_question, params)


# ---------------------------------------------------------------------------------------------
# the file schema (pydantic)
# ---------------------------------------------------------------------------------------------
def _selector(value: Any) -> Any:
    if value == "all":
        return value
    if isinstance(value, list):
        if not value or not all(isinstance(i, int) and not isinstance(i, bool) and i >= 1
                                for i in value):
            raise ValueError("a waypoint list holds whole numbers from 1")
        return value
    if isinstance(value, dict):
        keys = set(value)
        if keys == {"near"} and isinstance(value["near"], str):
            return value
        if (keys == {"closest", "count"} and isinstance(value["closest"], str)
                and isinstance(value["count"], int) and value["count"] >= 1):
            return value
    raise ValueError("a selector is all, a list of waypoint numbers, {near: LANDMARK} or "
                     "{closest: LANDMARK, count: K}")


class _QuantityModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    at: Any
    factor: Any
    unchanged: Any = None

    @field_validator("at", "unchanged")
    @classmethod
    def _sel(cls, v: Any) -> Any:
        return v if v is None else _selector(v)

    @field_validator("factor")
    @classmethod
    def _factor(cls, v: Any) -> Any:
        if v in ("up", "down"):
            return v
        if (isinstance(v, list) and len(v) == 2
                and all(isinstance(k, (int, float)) and not isinstance(k, bool) for k in v)
                and all(math.isfinite(k) and k > 0 for k in v) and v[0] <= v[1]):
            return v
        raise ValueError("factor is up, down or [lo, hi] with 0 < lo <= hi")


class _PositionModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    at: Any
    toward: str | None = None
    away_from: str | None = None
    direction: str | None = None

    @field_validator("at")
    @classmethod
    def _sel(cls, v: Any) -> Any:
        return _selector(v)


class _ExpectModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    outcome: Outcome
    velocity: _QuantityModel | None = None
    force: _QuantityModel | None = None
    position: _PositionModel | None = None


class _HistoryModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    utterance: str
    reply: str


class _CaseModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    id: str = Field(min_length=1)
    trajectory: str = Field(min_length=1)
    history: list[_HistoryModel] = Field(default_factory=list)
    utterance: str
    expect: _ExpectModel
    note: str | None = None  # free text for the case's author; ignored


# ---------------------------------------------------------------------------------------------
# loading
# ---------------------------------------------------------------------------------------------
def _node_at(node: yaml.Node, loc: Sequence[Any]) -> yaml.Node:
    """The deepest node along ``loc`` (mapping keys / sequence indices) that exists."""
    for part in loc:
        if isinstance(node, yaml.MappingNode):
            nxt = next((v for k, v in node.value if getattr(k, "value", None) == part), None)
            if nxt is None:
                key = next((k for k, _ in node.value if getattr(k, "value", None) == part), None)
                return key or node
            node = nxt
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int):
            if not 0 <= part < len(node.value):
                return node
            node = node.value[part]
        else:
            return node
    return node


def _line(node: yaml.Node) -> int:
    return int(node.start_mark.line) + 1


def is_reply_map(data: Any) -> bool:
    """True for a ``fake:FILE`` reply map (utterance -> reply) rather than a case file."""
    return isinstance(data, dict) and "cases" not in data and all(
        isinstance(k, str) and isinstance(v, str) for k, v in data.items())


def read_case_file(path: Path) -> tuple[Any, yaml.Node | None]:
    """The file's data and its YAML node tree; unreadable or invalid YAML is a CaseFileError."""
    src = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise CaseFileError(f"cannot read: {e.strerror}", source=src) from None
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise CaseFileError(f"not valid YAML: {getattr(e, 'problem', e)}", source=src,
                            line=None if mark is None else mark.line + 1) from None
    return data, node


def load_case_file(path: str | Path, *, params: EditParams = DEFAULT,
                   scenes: dict[str, Scene] | None = None) -> list[Case]:
    """Load and validate one case file; history is replayed with ``params``."""
    path = Path(path)
    src = str(path)
    data, root = read_case_file(path)
    if not isinstance(data, dict) or "cases" not in data or root is None:
        raise CaseFileError("a case file holds a mapping with a 'cases' list", source=src,
                            line=1 if root is None else _line(root))
    extra = [k for k in data if k != "cases"]
    if extra:
        raise CaseFileError(f"unknown top-level key '{extra[0]}'; valid: cases", source=src,
                            line=_line(_node_at(root, [extra[0]])))
    items = data["cases"]
    cases_node = _node_at(root, ["cases"])
    if not isinstance(items, list):
        raise CaseFileError("'cases' must be a list of cases", source=src, line=_line(cases_node))
    scenes = {} if scenes is None else scenes
    out: list[Case] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(items):
        node = _node_at(cases_node, [i])
        line = _line(node)
        try:
            model = _CaseModel.model_validate(item)
        except ValidationError as e:
            # an unknown field explains a "missing" one (a typo), so it is reported first
            errs = sorted(e.errors(), key=lambda x: x["type"] != "extra_forbidden")
            err = errs[0]
            loc = [p for p in err["loc"] if not (isinstance(p, str) and p.startswith("function"))]
            where = ".".join(str(p) for p in loc) or "case"
            msg = "unknown field" if err["type"] == "extra_forbidden" else (
                "is required" if err["type"] == "missing" else err["msg"])
            raise CaseFileError(f"case {i + 1}: '{where}' {msg}", source=src,
                                line=_line(_node_at(node, loc))) from None
        if model.id in seen:
            raise CaseFileError(f"duplicate case id '{model.id}' (first on line {seen[model.id]})",
                                source=src, line=line)
        seen[model.id] = line
        out.append(_build(model, node, path, scenes, params))
    return out


def _scene(ref: str, case_dir: Path, scenes: dict[str, Scene]) -> Scene:
    """The case's trajectory: a file relative to the case file, or a built-in scenario.

    "feeding.yaml" with no such file next to the cases means the built-in "feeding", as in the
    FORMATS.md example.
    """
    path = case_dir / ref
    if path.is_file():
        key = str(path.resolve())
    else:
        stem = Path(ref).stem
        bare = Path(ref).suffix in (".yaml", ".yml") and Path(ref).name == ref
        key = stem if bare and stem in scenario_names() else ref
    if key not in scenes:
        scenes[key] = load_scene(ref if path.is_file() else key, relative_to=case_dir)
    return scenes[key]


def _build(m: _CaseModel, node: yaml.Node, path: Path, scenes: dict[str, Scene],
           params: EditParams) -> Case:
    src = str(path)

    def fail(msg: str, loc: Sequence[Any] = ()) -> CaseFileError:
        return CaseFileError(f"case '{m.id}': {msg}", source=src, line=_line(_node_at(node, loc)))

    try:
        scene = _scene(m.trajectory, path.parent, scenes)
    except BridgeError as e:
        raise fail(f"trajectory: {e}", ["trajectory"]) from None
    history: list[Exchange] = []
    pending: str | None = None
    for j, h in enumerate(m.history):
        traj = scene.trajectory
        try:
            parsed = parse_reply(h.reply, landmarks=scene.landmarks, n_waypoints=len(traj))
            mod = parsed.modification
            if not (mod.stop or mod.clarification):
                traj = edit(traj, scene.landmarks, mod, params, frame=scene.frame).trajectory
        except BridgeError as e:
            raise fail(f"history {j + 1}: the reply cannot be applied: {e}",
                       ["history", j, "reply"]) from None
        scene = scene.with_trajectory(traj)
        reply = Reply(mod, parsed.sentence, h.reply, source="history")
        history.append(Exchange(h.utterance, reply))
        pending = parsed.sentence if mod.clarification else None
    expect = _expectation(m, scene, fail)
    return Case(m.id, m.utterance, expect, scene, tuple(history), pending, m.trajectory, src,
                _line(node))


def _expectation(m: _CaseModel, scene: Scene,
                 fail: Callable[[str, Sequence[Any]], CaseFileError]) -> Expectation:
    e = m.expect
    effects = {"velocity": e.velocity, "force": e.force, "position": e.position}
    given = [k for k, v in effects.items() if v is not None]
    if e.outcome != "change" and given:
        raise fail(f"effects ({', '.join(given)}) go only with outcome: change",
                   ["expect", given[0]])
    if e.outcome == "change" and not given:
        raise fail("outcome: change needs at least one effect (velocity, force, position)",
                   ["expect"])

    def landmark(name: str, loc: list[Any]) -> str:
        found = scene.landmarks.find(name)
        if found is None:
            raise fail(f"'{name}' is not a landmark of {m.trajectory}; valid: "
                       f"{', '.join(scene.landmarks.names) or '(none)'}", loc)
        return found

    def selector(v: Any, loc: list[Any]) -> Selector:
        n = len(scene.trajectory)
        if v == "all":
            return Selector("all")
        if isinstance(v, list):
            bad = [i for i in v if i > n]
            if bad:
                raise fail(f"no waypoint {bad[0]}; {m.trajectory} has 1 to {n}", loc)
            return Selector("list", tuple(v))
        if "near" in v:
            sel = Selector("near", landmark=landmark(v["near"], loc))
        else:
            sel = Selector("closest", landmark=landmark(v["closest"], loc),
                           count=min(v["count"], n))
        if not sel.indices(scene):
            raise fail(f"no waypoint is within {NEAR} m of {sel.landmark}", loc)
        return sel

    def quantity(name: str) -> QuantityEffect | None:
        q: _QuantityModel | None = effects[name]  # type: ignore[assignment]
        if q is None:
            return None
        loc: list[Any] = ["expect", name]
        f = q.factor
        factor = (Factor(UP, math.inf, "up") if f == "up" else Factor(0.0, DOWN, "down")
                  if f == "down" else Factor(float(f[0]), float(f[1]), f"in [{f[0]}, {f[1]}]"))
        at = selector(q.at, [*loc, "at"])
        old = getattr(scene.trajectory, name[0])
        if not any(old[i] > 0 for i in at.indices(scene)):
            raise fail(f"every selected waypoint has {name} 0, so no ratio can be checked",
                       [*loc, "at"])
        unchanged = None if q.unchanged is None else selector(q.unchanged, [*loc, "unchanged"])
        return QuantityEffect(at, factor, unchanged)

    pos = None
    if e.position is not None:
        p = e.position
        loc = ["expect", "position"]
        chosen = [k for k in ("toward", "away_from", "direction") if getattr(p, k) is not None]
        if len(chosen) != 1:
            raise fail("position needs exactly one of toward, away_from, direction", loc)
        at = selector(p.at, [*loc, "at"])
        if p.direction is not None:
            if scene.frame.vector(p.direction) is None:
                raise fail(f"direction '{p.direction}' is not in {m.trajectory}'s frame; valid: "
                           f"{', '.join(scene.frame.names())}", [*loc, "direction"])
            pos = PositionEffect(at, direction=p.direction.lower())
        elif p.toward is not None:
            pos = PositionEffect(at, toward=landmark(p.toward, [*loc, "toward"]))
        else:
            assert p.away_from is not None
            pos = PositionEffect(at, away_from=landmark(p.away_from, [*loc, "away_from"]))
    return Expectation(e.outcome, quantity("velocity"), quantity("force"), pos)


def load_cases(paths: Iterable[str | Path], *, params: EditParams = DEFAULT,
               on_skip: Callable[[Path], None] | None = None) -> list[Case]:
    """Load several case files. Ids are unique within a file; two files (say, two people's
    sets) may reuse an id, and each result in the report names its file (``source``).

    A reply map (a ``fake:FILE`` such as ``gold.yaml`` lying next to the cases, so that
    ``cases/dev/*.yaml`` can be given) is skipped and reported through ``on_skip``.
    """
    scenes: dict[str, Scene] = {}
    out: list[Case] = []
    for p in paths:
        path = Path(p)
        if path.is_file() and path.suffix in (".yaml", ".yml"):
            data, _ = read_case_file(path)
            if is_reply_map(data):
                if on_skip is not None:
                    on_skip(path)
                continue
        out.extend(load_case_file(path, params=params, scenes=scenes))
    return out
