"""The effect checker (``../shared/FORMATS.md`` section 2): does a reply do what the case expects?

The reply's modification is applied to the case's trajectory (after its history) with the
project's default editor settings, and the *effect* is compared, so any representation with the
right effect passes (a landmark change or the equivalent waypoint changes, "arm" as wrist +
elbow, ...). Ratios are new/old per waypoint, skipping waypoints whose old value is 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bridge_hri.editing import DEFAULT, EditParams, edit
from bridge_hri.errors import ModificationError
from bridge_hri.evaluation.cases import DOWN, UP, Case, PositionEffect, QuantityEffect
from bridge_hri.interpret.base import Reply
from bridge_hri.trajectory import FloatArray, Trajectory

MOVE_TOL = 0.0005  # [m] a waypoint that moves more than this has changed position
MIN_APPROACH = 0.0005  # [m] toward / away_from must change the distance by min(1 %, this)
MIN_SHIFT = 0.001  # [m] a directional effect needs this much displacement along the direction
QUANTITIES = ("velocity", "force", "position")


@dataclass(frozen=True)
class Observation:
    """What a reply did: its flags and, per quantity, whether the trajectory changed."""

    stop: bool
    clarification: bool
    question: bool  # the sentence ends with "?"
    changed: frozenset[str]  # subset of QUANTITIES
    old: Trajectory
    new: Trajectory | None  # None when the modification could not be applied
    error: str | None = None  # why it could not be applied

    def describe(self) -> str:
        """e.g. "stop", "clarify", "ignore", "change: force", "clarify (and changes velocity)"."""
        if self.error is not None:
            return f"invalid ({self.error})"
        moved = ", ".join(q for q in QUANTITIES if q in self.changed)
        if self.stop:
            return "stop" + (f" (and changes {moved})" if moved else "")
        if self.clarification:
            return "clarify" + (f" (and changes {moved})" if moved else "") + (
                "" if self.question else " (not a question)")
        return f"change: {moved}" if moved else "ignore"


@dataclass(frozen=True)
class CheckResult:
    """Whether a case passed, why not, and what the reply did."""

    passed: bool
    reason: str  # "" when passed
    got: str  # Observation.describe()


def _ratio(new: FloatArray, old: FloatArray) -> FloatArray:
    """new/old per waypoint, NaN where old is 0 (those are skipped)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(old > 0, new / np.where(old > 0, old, 1.0), np.nan)


def _unchanged_ratio(r: FloatArray) -> bool:
    ok = r[~np.isnan(r)]
    return bool(((ok >= DOWN - 1e-9) & (ok <= UP + 1e-9)).all())


def observe(case: Case, reply: Reply, params: EditParams = DEFAULT) -> Observation:
    """Apply the reply's modification (flags cleared) to the case's trajectory and look."""
    mod = reply.modification
    old = case.scene.trajectory
    question = reply.sentence.strip().endswith("?")
    try:
        new = edit(old, case.scene.landmarks, mod.without_flags(), params,
                   frame=case.scene.frame).trajectory
    except ModificationError as e:
        return Observation(mod.stop, mod.clarification, question, frozenset(), old, None, str(e))
    changed = set()
    if not _unchanged_ratio(_ratio(new.v, old.v)):
        changed.add("velocity")
    if not _unchanged_ratio(_ratio(new.f, old.f)):
        changed.add("force")
    if (np.linalg.norm(new.x - old.x, axis=1) > MOVE_TOL).any():
        changed.add("position")
    return Observation(mod.stop, mod.clarification, question, frozenset(changed), old, new)


def check(case: Case, reply: Reply, params: EditParams = DEFAULT) -> CheckResult:
    """Check ``reply`` against ``case.expect``."""
    obs = observe(case, reply, params)
    got = obs.describe()
    outcome = case.expect.outcome
    if outcome == "stop":
        return CheckResult(obs.stop, "" if obs.stop else "the stop flag is not set", got)
    if obs.stop:
        return CheckResult(False, "the stop flag is set, but this is not a stop", got)
    if obs.error is not None:
        return CheckResult(False, f"the modification cannot be applied: {obs.error}", got)
    if outcome in ("clarify", "ignore", "no_change"):
        return CheckResult(*_check_no_change(outcome, obs), got)
    if obs.clarification:
        return CheckResult(False, "asks for clarification instead of changing", got)
    assert obs.new is not None
    for name in ("velocity", "force"):
        effect: QuantityEffect | None = getattr(case.expect, name)
        problem = (_check_quantity(case, name, effect, obs.old, obs.new) if effect is not None
                   else _must_not_change(name, obs))
        if problem:
            return CheckResult(False, problem, got)
    pos = case.expect.position
    problem = (_check_position(case, pos, obs.old, obs.new) if pos is not None
               else _must_not_change("position", obs))
    if problem:
        return CheckResult(False, problem, got)
    return CheckResult(True, "", got)


def _check_no_change(outcome: str, obs: Observation) -> tuple[bool, str]:
    if obs.changed:
        return False, f"the trajectory changes ({', '.join(sorted(obs.changed))})"
    if outcome == "clarify" or (outcome == "no_change" and obs.clarification):
        if not obs.clarification:
            return False, "the clarification flag is not set"
        if not obs.question:
            return False, "the clarification is not a question (no '?')"
        return True, ""
    if obs.clarification:
        return False, "asks for clarification, but the utterance should be ignored"
    return True, ""


def _must_not_change(name: str, obs: Observation) -> str:
    if name not in obs.changed:
        return ""
    assert obs.new is not None
    if name == "position":
        d = np.linalg.norm(obs.new.x - obs.old.x, axis=1)
        i = int(np.argmax(d))
        return (f"position changes but was not asked for "
                f"(waypoint {i + 1} moves {d[i] * 1000:.1f} mm)")
    attr = name[0]
    r = _ratio(getattr(obs.new, attr), getattr(obs.old, attr))
    dev = np.where(np.isnan(r), 0.0, np.abs(r - 1.0))
    i = int(np.argmax(dev))
    return f"{name} changes but was not asked for (waypoint {i + 1} ratio {r[i]:.3f})"


def _check_quantity(case: Case, name: str, effect: QuantityEffect, old: Trajectory,
                    new: Trajectory) -> str:
    attr = name[0]
    r = _ratio(getattr(new, attr), getattr(old, attr))
    for i in effect.at.indices(case.scene):
        if np.isnan(r[i]):
            continue
        if not effect.factor.holds(float(r[i])):
            return (f"{name} at waypoint {i + 1}: ratio {r[i]:.3f}, expected {effect.factor.label}")
    if effect.unchanged is not None:
        for i in effect.unchanged.indices(case.scene):
            if not np.isnan(r[i]) and not DOWN - 1e-9 <= r[i] <= UP + 1e-9:
                return (f"{name} at waypoint {i + 1} should stay unchanged "
                        f"({effect.unchanged.describe()}), ratio {r[i]:.3f}")
    return ""


def _check_position(case: Case, effect: PositionEffect, old: Trajectory, new: Trajectory) -> str:
    idx = effect.at.indices(case.scene)
    if effect.direction is not None:
        u = case.scene.frame.vector(effect.direction)
        assert u is not None
        proj = (new.x - old.x) @ u
        for i in idx:
            if proj[i] < MIN_SHIFT - 1e-12:
                return (f"position at waypoint {i + 1}: moves {proj[i] * 1000:.1f} mm "
                        f"{effect.direction}, expected >= {MIN_SHIFT * 1000:.0f} mm")
        return ""
    name = effect.toward or effect.away_from
    assert name is not None
    p = case.scene.landmarks.position(name)
    d_old = np.linalg.norm(old.x - p, axis=1)
    d_new = np.linalg.norm(new.x - p, axis=1)
    sign = 1.0 if effect.toward else -1.0
    for i in idx:
        need = min(0.01 * d_old[i], MIN_APPROACH)
        gain = sign * (d_old[i] - d_new[i])
        if gain < need - 1e-12:
            return (f"position at waypoint {i + 1}: distance to {name} goes "
                    f"{d_old[i] * 1000:.1f} -> {d_new[i] * 1000:.1f} mm, expected "
                    f"{effect.describe()} by >= {need * 1000:.2f} mm")
    return ""
