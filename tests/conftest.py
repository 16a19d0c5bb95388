"""Shared fixtures: small hand-built scenes whose numbers tests can check by hand."""

from __future__ import annotations

import numpy as np
import pytest

from bridge_hri.landmarks import Frame, Landmarks
from bridge_hri.scene import Scene
from bridge_hri.trajectory import Trajectory


@pytest.fixture
def line_scene() -> Scene:
    """Five waypoints 0.1 m apart along x at z = 0; a wrist at the origin, an elbow at x = 0.4."""
    x = np.array([[0.1 * i, 0.0, 0.0] for i in range(5)])
    traj = Trajectory.from_arrays(x, np.full(5, 0.05), np.array([0.0, 2.0, 2.0, 2.0, 0.0]))
    lms = Landmarks(("left wrist", "left elbow"), np.array([[0.0, 0.0, 0.0], [0.4, 0.0, 0.0]]))
    frame = Frame.from_mapping({"up": [0, 0, 1], "left": [0, 1, 0]})
    return Scene(traj, lms, frame, "line")


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """llama-cpp-python opens two /dev/null files when imported and never closes them, which
    printed "ResourceWarning: unclosed file" after every run that loaded it; close them."""
    import sys

    utils = sys.modules.get("llama_cpp._utils")
    for name in ("outnull_file", "errnull_file"):
        f = getattr(utils, name, None)
        if f is not None and not f.closed:
            f.close()
