"""Shared helpers for the local-interpreter tests (effects, as FORMATS.md section 2 checks them)."""

from __future__ import annotations

import numpy as np

from bridge_hri.editing import apply
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context, Exchange, Reply
from bridge_hri.interpret.local import LocalInterpreter
from bridge_hri.modification import parse_reply

LOCAL = LocalInterpreter()


def ask(scene: str, utterance: str, history: tuple[tuple[str, str], ...] = (),
        pending: str | None = None, interp: LocalInterpreter = LOCAL) -> Reply:
    """Interpret ``utterance`` after ``history`` (utterance, raw reply) pairs, applied in order."""
    sc = load_scene(scene)
    exchanges: list[Exchange] = []
    for u, raw in history:
        mod, sentence = parse_reply(raw, landmarks=sc.landmarks, n_waypoints=len(sc.trajectory))
        sc = sc.with_trajectory(apply(sc.trajectory, sc.landmarks, mod, frame=sc.frame))
        exchanges.append(Exchange(u, Reply(mod, sentence, raw)))
    return interp.interpret(utterance, Context(sc, tuple(exchanges), pending))


def ratios(scene: str, reply: Reply, quantity: str) -> np.ndarray:
    """new/old per waypoint for "velocity" or "force" (nan where the old value is 0)."""
    sc = load_scene(scene)
    new = apply(sc.trajectory, sc.landmarks, reply.modification, frame=sc.frame)
    old_v = sc.trajectory.v if quantity == "velocity" else sc.trajectory.f
    new_v = new.v if quantity == "velocity" else new.f
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(old_v > 0, new_v / np.where(old_v > 0, old_v, 1.0), np.nan)


def moved(scene: str, reply: Reply) -> np.ndarray:
    """(n, 3) displacement [m] of each waypoint."""
    sc = load_scene(scene)
    new = apply(sc.trajectory, sc.landmarks, reply.modification, frame=sc.frame)
    return np.asarray(new.x - sc.trajectory.x)


def distance_change(scene: str, reply: Reply, landmark: str) -> np.ndarray:
    sc = load_scene(scene)
    new = apply(sc.trajectory, sc.landmarks, reply.modification, frame=sc.frame)
    p = sc.landmarks.position(landmark)
    return np.asarray(np.linalg.norm(new.x - p, axis=1) - np.linalg.norm(sc.trajectory.x - p,
                                                                          axis=1))


def near(scene: str, landmark: str) -> list[int]:
    """0-based indices of waypoints whose nearest landmark is ``landmark``."""
    sc = load_scene(scene)
    return [i for i, lab in enumerate(sc.labels()) if lab == landmark]
