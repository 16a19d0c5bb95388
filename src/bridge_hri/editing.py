"""The paper's editing equations (section 3.2), with the safety caps enforced here.

For waypoint i at old position x_i, one modification gives (all factors from the *old* trajectory,
since the paper applies scopes concurrently):

* speed/force factor  = g * prod_j [1 + (k_j - 1) exp(-|p_j - x|^2 / 2 sigma^2)] * w_i
  (g global, k_j per landmark, w_i per waypoint);
* attraction, k_j > 1: U_j = (k_j / 2) k_p |p_j - x|^2, so -grad U_j = k_j k_p (p_j - x), weighted
  by w_j = 1/|p_j - x| normalised over the attractors:
  Delta_att = sum_j (w_j / sum w) k_j k_p (p_j - x);
* repulsion, k_j < 1, within rho_0: U_j = eta/(2 k_j) (1/rho - 1/rho_0)^2, so
  -grad U_j = (eta / k_j) (1/rho - 1/rho_0) (x - p_j) / rho^3;
* Delta = Delta_att + sum(-grad U_rep) + shift, taken once (not iterated), and scaled down to
  d_max along its own direction when longer.

Caps: each multiplier in [k_min, k_max]; v <= v_max; f <= f_max; |Delta| <= d_max.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np

from bridge_hri.errors import ModificationError
from bridge_hri.landmarks import DEFAULT_PROXIMITY, Frame, Landmarks
from bridge_hri.modification import Modification, to_wire
from bridge_hri.trajectory import FloatArray, Trajectory


@dataclass(frozen=True)
class EditParams:
    """Gains and caps of the editor."""

    sigma: float = 0.07  # Gaussian spread of landmark v/f changes [m]
    k_p: float = 0.01  # attractive gain: a waypoint moves k * k_p of its distance per edit
    eta: float = 0.5  # repulsive gain [m^3 per unit k]
    rho_0: float = 0.1  # repulsion's limit distance [m]
    k_min: float = 1.0 / 3.0  # smallest multiplier one modification may carry
    k_max: float = 3.0  # largest multiplier one modification may carry
    v_max: float = 0.1  # speed cap [m/s] (the paper's)
    f_max: float = 15.0  # force cap [N]
    d_max: float = 0.05  # largest displacement of one waypoint per edit [m]
    proximity: float = DEFAULT_PROXIMITY  # nearest-landmark threshold for labels [m]

    def __post_init__(self) -> None:
        for name in ("sigma", "k_p", "eta", "rho_0", "k_min", "k_max", "v_max", "f_max", "d_max",
                     "proximity"):
            val = getattr(self, name)
            if not np.isfinite(val) or val <= 0:
                raise ValueError(f"EditParams.{name} must be a finite number > 0, got {val}")
        if not self.k_min <= 1.0 <= self.k_max:
            raise ValueError("EditParams needs k_min <= 1 <= k_max")


PAPER = EditParams()
"""Exactly the paper's gains: sigma 0.07 m, k_p 0.01, eta 0.5, rho_0 0.1 m."""

DEFAULT = replace(PAPER, k_p=0.15, eta=1e-4, rho_0=0.2)
"""The project's preset. The paper's k_p = 0.01 moves a waypoint only k * 1% of its distance to the
landmark (a default "closer", k = 2, moves a waypoint 25 cm away by 5 mm), below what a person feels
through a tool. k_p = 0.15 moves it 30% of the way (7.5 cm from 25 cm, capped at d_max = 5 cm).
The paper's eta = 0.5 pushes every waypoint inside rho_0 by metres, so its repulsion is always the
d_max cap; eta = 1e-4 with rho_0 = 0.2 m grades it: with k = 1/2, 1.5 cm at 15 cm, 5 cm (the cap)
inside 12 cm, nothing beyond 20 cm."""

PRESETS = {"paper": PAPER, "default": DEFAULT}


class Edit(NamedTuple):
    """An edit's result and what the caps did to it."""

    trajectory: Trajectory
    displacement: FloatArray  # (n, 3) applied position change [m]
    capped: frozenset[str]  # which caps bound: "multiplier", "v_max", "f_max", "d_max"


def preset(name: str) -> EditParams:
    try:
        return PRESETS[name]
    except KeyError:
        raise ModificationError(f"unknown params preset '{name}'; valid: {', '.join(PRESETS)}"
                                ) from None


def scale_factors(
    x: FloatArray, landmarks: Landmarks, mod: Modification, params: EditParams, quantity: str
) -> FloatArray:
    """(n,) multiplier on ``quantity`` ("velocity" or "force") at each waypoint."""
    n = x.shape[0]
    factor = np.full(n, float(getattr(mod, quantity)))
    for name, change in mod.landmarks.items():
        k = float(getattr(change, quantity))
        if k == 1.0:
            continue
        diff = x - _landmark(landmarks, name)
        d2 = np.einsum("ij,ij->i", diff, diff)
        factor *= 1.0 + (k - 1.0) * np.exp(-d2 / (2.0 * params.sigma**2))
    for i, wchange in mod.waypoints.items():
        if not 1 <= i <= n:
            raise ModificationError(f"no such waypoint; valid: 1 to {n}", key=f"waypoint {i}")
        factor[i - 1] *= float(getattr(wchange, quantity))
    return factor


def displacement(
    x: FloatArray, landmarks: Landmarks, mod: Modification, params: EditParams,
    frame: Frame | None = None,
) -> FloatArray:
    """(n, 3) one-step displacement [m] from the potential fields and the shift, before d_max."""
    delta = np.zeros_like(x)
    att = [(n, c.attract) for n, c in mod.landmarks.items() if c.attract > 1.0]
    rep = [(n, c.attract) for n, c in mod.landmarks.items() if c.attract < 1.0]
    if att:
        num = np.zeros_like(x)
        wsum = np.zeros(x.shape[0])
        at_goal = np.zeros(x.shape[0], dtype=bool)
        for name, k in att:
            diff = _landmark(landmarks, name) - x  # (n, 3)
            dist = _norms(diff)
            at_goal |= dist < 1e-12
            w = 1.0 / np.maximum(dist, 1e-12)
            num += w[:, None] * (k * params.k_p) * diff
            wsum += w
        # A waypoint sitting on an attractor is already where it is pulled: it stays.
        delta += np.where(at_goal[:, None], 0.0, num / wsum[:, None])
    for name, k in rep:
        away = x - _landmark(landmarks, name)
        rho = _norms(away)
        inside = (rho <= params.rho_0) & (rho > 1e-12)
        safe = np.where(inside, rho, 1.0)
        mag = (params.eta / k) * (1.0 / safe - 1.0 / params.rho_0) / safe**3
        delta += np.where(inside[:, None], mag[:, None] * away, 0.0)
    if mod.shift:
        frame = frame or Frame.default()
        for axis, metres in mod.shift.items():
            if metres == 0.0:
                continue
            u = frame.vector(axis)
            if u is None:
                valid = ", ".join(frame.names()) or "(none)"
                raise ModificationError(
                    f"direction '{axis}' is not defined by this trajectory's frame; valid: {valid}",
                    key="global.shift")
            delta += metres * u
    return delta


def edit(
    trajectory: Trajectory,
    landmarks: Landmarks,
    modification: Modification,
    params: EditParams = DEFAULT,
    *,
    frame: Frame | None = None,
) -> Edit:
    """Apply ``modification`` to ``trajectory``, enforcing every cap, and say which caps bound."""
    capped: set[str] = set()
    mod = modification.clamped(params.k_min, params.k_max)
    if mod != modification.clamped(0.0, np.inf):
        capped.add("multiplier")
    x = trajectory.x
    fv = scale_factors(x, landmarks, mod, params, "velocity")
    ff = scale_factors(x, landmarks, mod, params, "force")
    v = trajectory.v * fv
    f = trajectory.f * ff
    if (v > params.v_max).any() and (v > trajectory.v).any():
        capped.add("v_max")
    if (f > params.f_max).any() and (f > trajectory.f).any():
        capped.add("f_max")
    v = np.minimum(v, params.v_max)
    f = np.minimum(f, params.f_max)
    delta = displacement(x, landmarks, mod, params, frame)
    norm = _norms(delta)
    over = norm > params.d_max
    if over.any():
        capped.add("d_max")
        delta = delta * np.where(over, params.d_max / np.where(over, norm, 1.0), 1.0)[:, None]
    if not (np.isfinite(v).all() and np.isfinite(f).all() and np.isfinite(delta).all()):
        raise ModificationError("the edit produced a non-finite value; nothing was changed")
    new = trajectory.replace(x=x + delta, v=v, f=f, note=_note(modification))
    return Edit(new, delta, frozenset(capped))


def apply(
    trajectory: Trajectory,
    landmarks: Landmarks,
    modification: Modification,
    params: EditParams = DEFAULT,
    *,
    frame: Frame | None = None,
) -> Trajectory:
    """The edited trajectory (see :func:`edit`)."""
    return edit(trajectory, landmarks, modification, params, frame=frame).trajectory


def _norms(v: FloatArray) -> FloatArray:
    """Row lengths of an (n, 3) array (einsum: a few times faster than linalg.norm here)."""
    out: FloatArray = np.sqrt(np.einsum("ij,ij->i", v, v))
    return out


def _landmark(landmarks: Landmarks, name: str) -> FloatArray:
    try:
        return landmarks.position(name)
    except KeyError:
        valid = ", ".join(landmarks.names) or "(none)"
        raise ModificationError(f"not a landmark of this trajectory; valid: {valid}",
                                key=name) from None


def _note(mod: Modification) -> str:
    return " ".join(to_wire(mod.without_flags()).split()) or "(no change)"
