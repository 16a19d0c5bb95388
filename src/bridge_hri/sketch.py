"""The LLM's view of a trajectory: each waypoint's nearest landmark, exactly as the appendix shows.

::

    waypoint 1:
        nearest landmark: none
    waypoint 2:
        nearest landmark: left wrist
"""

from __future__ import annotations

from collections.abc import Sequence

from bridge_hri.landmarks import DEFAULT_PROXIMITY, Landmarks
from bridge_hri.trajectory import Trajectory


def sketch_lines(labels: Sequence[str | None]) -> str:
    """The per-waypoint YAML for already computed labels (None prints as "none")."""
    return "\n".join(
        f"waypoint {i}:\n    nearest landmark: {lab if lab is not None else 'none'}"
        for i, lab in enumerate(labels, start=1)
    )


def sketch(trajectory: Trajectory, landmarks: Landmarks,
           threshold: float = DEFAULT_PROXIMITY) -> str:
    """The appendix's trajectory YAML: ``waypoint N:`` / ``nearest landmark: NAME|none``."""
    return sketch_lines(landmarks.nearest(trajectory.x, threshold))


def landmark_list(landmarks: Landmarks) -> str:
    """The appendix's landmark sentence body: "left wrist, right wrist, mouth"."""
    return ", ".join(landmarks.names)
