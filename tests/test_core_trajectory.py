from __future__ import annotations

import numpy as np
import pytest

from bridge_hri.errors import TrajectoryError
from bridge_hri.trajectory import Trajectory, retime, segment_durations


def test_times_derived_from_distance_and_mean_speed() -> None:
    x = np.array([[0, 0, 0], [0.1, 0, 0], [0.1, 0.2, 0]], dtype=float)
    tr = Trajectory.from_arrays(x, np.array([0.02, 0.06, 0.04]), np.zeros(3))
    # dt = 2 d / (v_i + v_{i+1}): 2*0.1/0.08 = 2.5 s, 2*0.2/0.1 = 4 s
    np.testing.assert_allclose(tr.t, [0.0, 2.5, 6.5])


def test_sampling_is_linear_in_time_for_speed_and_force() -> None:
    x = np.array([[0, 0, 0], [0.1, 0, 0]], dtype=float)
    tr = Trajectory.from_arrays(x, np.array([0.02, 0.06]), np.array([0.0, 4.0]))
    s = tr.sample(1.25)  # half of 2.5 s
    assert s.v == pytest.approx(0.04)
    assert s.f == pytest.approx(2.0)
    # distance covered = integral of v: 1.25*0.02 + 0.5*(0.04/2.5)*1.25^2 = 0.0375 m
    assert s.x[0] == pytest.approx(0.0375)
    assert s.progress == pytest.approx(0.5)
    assert tr.sample(99).x[0] == pytest.approx(0.1)
    assert tr.sample(-1).x[0] == pytest.approx(0.0)


def test_retime_only_touches_changed_segments() -> None:
    x = np.array([[0.1 * i, 0, 0] for i in range(4)], dtype=float)
    v = np.full(4, 0.05)
    tr = Trajectory.from_arrays(x, v, np.zeros(4))
    v2 = v.copy()
    v2[3] = 0.15
    t = retime(tr.t, tr.x, tr.v, tr.x, v2)
    np.testing.assert_allclose(np.diff(t), [2.0, 2.0, 2 * 0.1 / 0.2])


def test_segment_with_two_zero_speeds_keeps_its_duration() -> None:
    x = np.array([[0, 0, 0], [0, 0, 0], [0.1, 0, 0]], dtype=float)
    tr = Trajectory(np.array([0.0, 3.0, 5.0]), x, np.array([0.0, 0.0, 0.1]), np.zeros(3))
    new = tr.replace(v=np.array([0.0, 0.0, 0.2]))
    assert new.t[1] - new.t[0] == pytest.approx(3.0)
    assert new.t[2] - new.t[1] == pytest.approx(2 * 0.1 / 0.2)


def test_cannot_derive_time_for_two_zero_speeds() -> None:
    x = np.array([[0, 0, 0], [0.1, 0, 0]], dtype=float)
    with pytest.raises(TrajectoryError, match="waypoint 2"):
        Trajectory.from_arrays(x, np.zeros(2), np.zeros(2))


@pytest.mark.parametrize(
    ("field", "kwargs"),
    [("v", {"v": np.array([0.1, -0.1])}), ("f", {"f": np.array([np.nan, 0.0])}),
     ("t", {"t": np.array([1.0, 0.5])})],
)
def test_invalid_arrays_name_field_and_waypoint(field: str, kwargs: dict[str, object]) -> None:
    base: dict[str, object] = {"t": np.array([0.0, 1.0]), "x": np.zeros((2, 3)),
                               "v": np.array([0.1, 0.1]), "f": np.zeros(2)}
    base.update(kwargs)
    with pytest.raises(TrajectoryError, match=f"field '{field}'"):
        Trajectory(**base)  # type: ignore[arg-type]


def test_arrays_are_read_only() -> None:
    tr = Trajectory.from_arrays(np.zeros((1, 3)), np.zeros(1), np.zeros(1))
    with pytest.raises(ValueError):
        tr.v[0] = 1.0


def test_segment_durations_nan_when_both_speeds_zero() -> None:
    dt = segment_durations(np.array([[0, 0, 0], [1, 0, 0.0]]), np.zeros(2))
    assert np.isnan(dt[0])
