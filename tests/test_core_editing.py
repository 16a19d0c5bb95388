"""The paper's editing equations, checked against numbers computed by hand, and their properties."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bridge_hri.editing import DEFAULT, PAPER, EditParams, apply, edit
from bridge_hri.errors import ModificationError
from bridge_hri.files import load_scene
from bridge_hri.modification import LandmarkChange, Modification, WaypointChange
from bridge_hri.scene import Scene

SIGMA = 0.07


def test_global_velocity_is_multiplicative(line_scene: Scene) -> None:
    s = line_scene
    out = apply(s.trajectory, s.landmarks, Modification(velocity=1 / 2.0), PAPER)
    np.testing.assert_allclose(out.v, 0.025)
    np.testing.assert_allclose(out.f, s.trajectory.f)
    # half the speed, twice the time on every segment
    np.testing.assert_allclose(np.diff(out.t), 2 * np.diff(s.trajectory.t))


def test_landmark_force_decays_as_a_gaussian(line_scene: Scene) -> None:
    s = line_scene
    out = apply(s.trajectory, s.landmarks, Modification(landmarks={
        "left wrist": LandmarkChange(force=2.0)}), PAPER)
    for i, d in enumerate([0.0, 0.1, 0.2, 0.3, 0.4]):
        expected = 1 + (2 - 1) * math.exp(-d * d / (2 * SIGMA * SIGMA))
        assert out.f[i] == pytest.approx(s.trajectory.f[i] * expected)


def test_landmark_velocity_decrease_uses_the_same_decay(line_scene: Scene) -> None:
    s = line_scene
    out = apply(s.trajectory, s.landmarks, Modification(landmarks={
        "left elbow": LandmarkChange(velocity=1 / 3.0)}), PAPER)
    d = 0.1  # waypoint 4 is 0.1 m from the elbow
    assert out.v[3] == pytest.approx(0.05 * (1 + (1 / 3 - 1) * math.exp(-d * d / (2 * SIGMA**2))))
    assert out.v[4] == pytest.approx(0.05 / 3)


def test_attraction_is_one_gradient_step(line_scene: Scene) -> None:
    s = line_scene
    out = edit(s.trajectory, s.landmarks, Modification(landmarks={
        "left elbow": LandmarkChange(attract=2.0)}), PAPER)
    # -grad U = k k_p (p - x): waypoint 1 (x = 0) moves 2 * 0.01 * 0.4 = 8 mm toward the elbow
    assert out.displacement[0] == pytest.approx([0.008, 0.0, 0.0])
    assert out.displacement[4] == pytest.approx([0.0, 0.0, 0.0])


def test_several_attractors_are_weighted_by_inverse_distance() -> None:
    from bridge_hri.landmarks import Landmarks
    from bridge_hri.trajectory import Trajectory

    lms = Landmarks(("a", "b"), np.array([[0.1, 0, 0], [0, 0.3, 0]]))
    tr = Trajectory.from_arrays(np.zeros((2, 3)), np.full(2, 0.05),
                                np.zeros(2), t=np.array([0.0, 1.0]))
    out = edit(tr, lms, Modification(landmarks={"a": LandmarkChange(attract=2.0),
                                                "b": LandmarkChange(attract=3.0)}), PAPER)
    wa, wb = 1 / 0.1, 1 / 0.3
    expected = (wa * 2 * 0.01 * np.array([0.1, 0, 0]) + wb * 3 * 0.01 * np.array([0, 0.3, 0])
                ) / (wa + wb)
    np.testing.assert_allclose(out.displacement[0], expected)


def test_repulsion_inside_rho0_and_nothing_outside() -> None:
    from bridge_hri.landmarks import Landmarks
    from bridge_hri.trajectory import Trajectory

    lms = Landmarks(("knee",), np.zeros((1, 3)))
    x = np.array([[0.09, 0, 0], [0.2, 0, 0]])
    tr = Trajectory.from_arrays(x, np.full(2, 0.05), np.zeros(2))
    params = EditParams(d_max=1e6)  # paper gains, cap lifted to see the raw step
    out = edit(tr, lms, Modification(landmarks={"knee": LandmarkChange(attract=1 / 2.0)}), params)
    rho = 0.09
    mag = (0.5 / 0.5) * (1 / rho - 1 / 0.1) / rho**2
    assert out.displacement[0] == pytest.approx([mag, 0, 0])
    assert out.displacement[1] == pytest.approx([0, 0, 0])


def test_waypoint_changes_touch_only_the_named_waypoints(line_scene: Scene) -> None:
    s = line_scene
    out = apply(s.trajectory, s.landmarks, Modification(waypoints={
        2: WaypointChange(force=1.5), 5: WaypointChange(velocity=2.0)}), PAPER)
    np.testing.assert_allclose(out.f, [0.0, 3.0, 2.0, 2.0, 0.0])
    np.testing.assert_allclose(out.v, [0.05, 0.05, 0.05, 0.05, 0.1])


def test_scopes_apply_concurrently_from_the_old_trajectory(line_scene: Scene) -> None:
    s = line_scene
    mod = Modification(force=2.0, landmarks={"left elbow": LandmarkChange(force=1.5, attract=3.0)})
    out = apply(s.trajectory, s.landmarks, mod, PAPER)
    d = 0.3  # waypoint 2 at x = 0.1, measured before it is attracted
    assert out.f[1] == pytest.approx(2.0 * 2.0 * (1 + 0.5 * math.exp(-d * d / (2 * SIGMA**2))))


def test_shift_moves_along_the_frame_direction(line_scene: Scene) -> None:
    s = line_scene
    out = edit(s.trajectory, s.landmarks, Modification(shift={"left": -0.02}), DEFAULT,
               frame=s.frame)
    np.testing.assert_allclose(out.displacement, np.tile([0, -0.02, 0], (5, 1)))


def test_shift_in_an_undefined_direction_is_refused(line_scene: Scene) -> None:
    s = line_scene
    with pytest.raises(ModificationError, match="forward"):
        edit(s.trajectory, s.landmarks, Modification(shift={"forward": 0.02}), frame=s.frame)


def test_caps_bind_and_are_reported(line_scene: Scene) -> None:
    s = line_scene
    res = edit(s.trajectory, s.landmarks, Modification(velocity=10.0, force=50.0), DEFAULT)
    assert res.capped == {"multiplier", "v_max"}
    np.testing.assert_allclose(res.trajectory.v, 0.1)  # 0.05 * 3, capped at v_max 0.1
    np.testing.assert_allclose(res.trajectory.f, 3 * s.trajectory.f)


def test_long_displacement_is_scaled_to_d_max_along_its_direction() -> None:
    scene = load_scene("scratching")
    res = edit(scene.trajectory, scene.landmarks,
               Modification(landmarks={"left shoulder": LandmarkChange(attract=3.0)}), DEFAULT)
    norms = np.linalg.norm(res.displacement, axis=1)
    assert norms.max() == pytest.approx(DEFAULT.d_max)
    raw = (scene.landmarks.position("left shoulder") - scene.trajectory.x[0])
    np.testing.assert_allclose(res.displacement[0] / norms[0], raw / np.linalg.norm(raw))


def test_unknown_landmark_and_waypoint_are_refused(line_scene: Scene) -> None:
    s = line_scene
    with pytest.raises(ModificationError, match="valid: left wrist, left elbow"):
        apply(s.trajectory, s.landmarks, Modification(landmarks={"knee": LandmarkChange(2.0)}))
    with pytest.raises(ModificationError, match="1 to 5"):
        apply(s.trajectory, s.landmarks, Modification(waypoints={6: WaypointChange(2.0)}))


def test_provenance_records_each_edit(line_scene: Scene) -> None:
    s = line_scene
    a = apply(s.trajectory, s.landmarks, Modification(velocity=2.0))
    b = apply(a, s.landmarks, Modification(force=1 / 2.0))
    assert len(b.provenance) == 2
    assert "velocity: 2.0" in b.provenance[0] and "force: 1/2.0" in b.provenance[1]


def test_default_move_closer_is_feelable() -> None:
    """The report figure: a default "closer to my elbow" on the scratching task."""
    scene = load_scene("scratching")
    mod = Modification(landmarks={"left elbow": LandmarkChange(attract=2.0)})
    paper = np.linalg.norm(edit(scene.trajectory, scene.landmarks, mod, PAPER).displacement,
                           axis=1)
    ours = np.linalg.norm(edit(scene.trajectory, scene.landmarks, mod, DEFAULT).displacement,
                          axis=1)
    contact = scene.trajectory.f > 0
    assert paper[contact].max() < 0.006  # the paper's gain: about 5 mm
    assert ours[contact].min() > 0.04  # ours: 4-5 cm, which a person feels


# ---- properties ---------------------------------------------------------------------------
SCENES = {n: load_scene(n) for n in ("bathing", "scratching", "feeding", "table-wiping")}
multiplier = st.floats(min_value=1 / 3.0, max_value=3.0)
any_multiplier = st.floats(min_value=1e-6, max_value=1e6)


@st.composite
def modifications(draw: st.DrawFn, scene: Scene, k: st.SearchStrategy[float] = any_multiplier
                  ) -> Modification:
    names = draw(st.lists(st.sampled_from(scene.landmarks.names), max_size=3, unique=True))
    wps = draw(st.lists(st.integers(1, len(scene.trajectory)), max_size=3, unique=True))
    return Modification(
        velocity=draw(k), force=draw(k),
        landmarks={n: LandmarkChange(draw(k), draw(k), draw(k)) for n in names},
        waypoints={i: WaypointChange(draw(k), draw(k)) for i in wps},
        shift={"up": draw(st.floats(-1.0, 1.0))},
    )


@settings(max_examples=150, deadline=None)
@given(data=st.data(), name=st.sampled_from(sorted(SCENES)),
       params=st.sampled_from([DEFAULT, PAPER]))
def test_no_input_exceeds_a_cap_and_everything_is_finite(data: st.DataObject, name: str,
                                                         params: EditParams) -> None:
    scene = SCENES[name]
    mod = data.draw(modifications(scene))
    res = edit(scene.trajectory, scene.landmarks, mod, params, frame=scene.frame)
    tr = res.trajectory
    assert np.isfinite(tr.t).all() and np.isfinite(tr.x).all()
    assert np.isfinite(tr.v).all() and np.isfinite(tr.f).all()
    assert (tr.v <= params.v_max + 1e-12).all()
    assert (tr.f <= params.f_max + 1e-12).all()
    assert (np.linalg.norm(res.displacement, axis=1) <= params.d_max + 1e-12).all()
    # one modification scales each quantity by at most k_max per scope it names
    n_scopes = 1 + len(mod.landmarks) + 1
    old = scene.trajectory
    pos = old.v > 0
    assert (tr.v[pos] / old.v[pos] >= (1 / 3.0) ** n_scopes - 1e-9).all()
    assert (tr.v[pos] / old.v[pos] <= 3.0**n_scopes + 1e-9).all()
    assert (np.diff(tr.t) >= 0).all()


@settings(max_examples=100, deadline=None)
@given(data=st.data(), name=st.sampled_from(sorted(SCENES)))
def test_undoing_a_velocity_or_force_edit_restores_the_trajectory(data: st.DataObject,
                                                                  name: str) -> None:
    """Global and waypoint scopes invert exactly by reciprocal multipliers.

    A landmark's Gaussian factor 1 + (k - 1) g does not (1 + (1/k - 1) g is not its reciprocal),
    which is why an exact undo restores the previous trajectory from the session's stack.
    """
    scene = SCENES[name]
    # stay clear of the caps, where an edit is (by design) not invertible
    k = st.floats(min_value=0.5, max_value=1.2)
    wps = data.draw(st.lists(st.integers(1, len(scene.trajectory)), max_size=3, unique=True))
    mod = Modification(velocity=data.draw(k), force=data.draw(k),
                       waypoints={i: WaypointChange(velocity=data.draw(k), force=data.draw(k))
                                  for i in wps})
    tr = scene.trajectory
    there = apply(tr, scene.landmarks, mod)
    back = apply(there, scene.landmarks, mod.inverse())
    assert back.allclose(tr, atol=1e-9)


@settings(max_examples=100, deadline=None)
@given(k1=multiplier, k2=multiplier, name=st.sampled_from(sorted(SCENES)),
       quantity=st.sampled_from(["velocity", "force"]))
def test_effect_is_monotone_in_k(k1: float, k2: float, name: str, quantity: str) -> None:
    scene = SCENES[name]
    lo, hi = sorted((k1, k2))
    lm = scene.landmarks.names[0]
    for scope in ("global", "landmark"):
        def run(k: float, scope: str = scope) -> np.ndarray:
            if scope == "global":
                mod = Modification(**{quantity: k})
            else:
                mod = Modification(landmarks={lm: LandmarkChange(**{quantity: k})})
            return np.asarray(getattr(apply(scene.trajectory, scene.landmarks, mod, DEFAULT),
                                      "v" if quantity == "velocity" else "f"))
        assert (run(lo) <= run(hi) + 1e-12).all()


@settings(max_examples=60, deadline=None)
@given(k=st.floats(min_value=1.05, max_value=3.0), name=st.sampled_from(sorted(SCENES)))
def test_attraction_is_monotone_in_k(k: float, name: str) -> None:
    scene = SCENES[name]
    lm = scene.landmarks.names[-1]
    p = scene.landmarks.position(lm)
    big = EditParams(d_max=10.0)
    def dist(kk: float) -> np.ndarray:
        out = apply(scene.trajectory, scene.landmarks,
                    Modification(landmarks={lm: LandmarkChange(attract=kk)}), big)
        return np.asarray(np.linalg.norm(out.x - p, axis=1))
    assert (dist(k) <= dist(1.0) + 1e-12).all()
    assert (dist(min(3.0, k * 1.5)) <= dist(k) + 1e-12).all()


@settings(max_examples=60, deadline=None)
@given(k=st.floats(min_value=1.1, max_value=3.0),
       d=st.lists(st.floats(min_value=0.0, max_value=0.5), min_size=2, max_size=2, unique=True))
def test_landmark_effect_decays_with_distance(k: float, d: list[float]) -> None:
    from bridge_hri.landmarks import Landmarks
    from bridge_hri.trajectory import Trajectory

    near, far = sorted(d)
    x = np.array([[near, 0, 0], [far, 0, 0]])
    tr = Trajectory(np.array([0.0, 10.0]), x, np.full(2, 0.01), np.full(2, 1.0))
    lms = Landmarks(("wrist",), np.zeros((1, 3)))
    out = apply(tr, lms, Modification(landmarks={"wrist": LandmarkChange(force=k, velocity=k)}))
    assert out.f[0] >= out.f[1] - 1e-12 and out.v[0] >= out.v[1] - 1e-12
