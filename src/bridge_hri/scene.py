"""A scene: the trajectory with its landmarks and frame, and the trajectory-file schema.

The schema (``../shared/FORMATS.md`` section 1) is validated with pydantic; every error names
the source, the field and the waypoint (from 1). Files are read and written in
:mod:`bridge_hri.files`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Annotated, Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from bridge_hri.errors import TrajectoryError
from bridge_hri.landmarks import DEFAULT_PROXIMITY, Frame, Landmarks
from bridge_hri.trajectory import Trajectory

Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]


class _Waypoint(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=False)
    t: float | None = None
    x: Vec3
    v: float = Field(ge=0)
    f: float = Field(default=0.0, ge=0)

    @field_validator("t", "v", "f", mode="after")
    @classmethod
    def _finite(cls, value: float | None) -> float | None:
        if value is not None and not math.isfinite(value):
            raise ValueError("must be a finite number")
        return value

    @field_validator("x", mode="after")
    @classmethod
    def _finite_vec(cls, value: list[float]) -> list[float]:
        if not all(math.isfinite(c) for c in value):
            raise ValueError("must be 3 finite numbers [m]")
        return value


class _TrajectoryFile(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str | None = None
    description: str | None = None
    frame: dict[str, Vec3] | None = None
    landmarks: dict[str, Vec3] = Field(default_factory=dict)
    waypoints: list[_Waypoint] = Field(min_length=1)


@dataclass(frozen=True)
class Scene:
    """Everything an interpreter and the editor need besides the utterance."""

    trajectory: Trajectory
    landmarks: Landmarks
    frame: Frame = field(default_factory=Frame.default)
    name: str = ""
    description: str = ""

    def labels(self, threshold: float = DEFAULT_PROXIMITY,
               trajectory: Trajectory | None = None) -> list[str | None]:
        """The nearest landmark of each waypoint (None beyond ``threshold`` [m])."""
        traj = trajectory or self.trajectory
        return self.landmarks.nearest(traj.x, threshold)

    def with_trajectory(self, trajectory: Trajectory) -> Scene:
        return Scene(trajectory, self.landmarks, self.frame, self.name, self.description)

    def to_dict(self) -> dict[str, Any]:
        """The trajectory-file mapping (times always written)."""
        tr = self.trajectory
        out: dict[str, Any] = {}
        if self.name:
            out["name"] = self.name
        if self.description:
            out["description"] = self.description
        if set(self.frame.directions) != {"up"} or self.frame.directions["up"] != (0.0, 0.0, 1.0):
            out["frame"] = {k: list(v) for k, v in self.frame.directions.items()}
        out["landmarks"] = self.landmarks.as_dict()
        out["waypoints"] = [
            {"t": round(float(tr.t[i]), 6), "x": [round(float(c), 6) for c in tr.x[i]],
             "v": round(float(tr.v[i]), 6), "f": round(float(tr.f[i]), 6)}
            for i in range(len(tr))
        ]
        return out


def _loc_to_error(err: ValidationError, source: str) -> TrajectoryError:
    first = err.errors()[0]
    loc = list(first["loc"])
    msg = first["msg"]
    if first["type"] == "extra_forbidden":
        msg = "unknown field"
    elif first["type"] == "missing":
        msg = "is required"
    waypoint = None
    fld: list[str] = []
    i = 0
    while i < len(loc):
        part = loc[i]
        if part == "waypoints" and i + 1 < len(loc) and isinstance(loc[i + 1], int):
            waypoint = int(loc[i + 1]) + 1
            i += 2
            continue
        if isinstance(part, int):
            fld.append(f"[{part}]")
        else:
            fld.append(("." if fld else "") + str(part))
        i += 1
    field_name = "".join(fld) or None
    if first["type"] in ("too_short", "too_long") and field_name and field_name.endswith("x"):
        msg = "must be a list of 3 numbers [x, y, z] in metres"
    return TrajectoryError(msg, source=source, field=field_name, waypoint=waypoint)


def scene_from_dict(data: Any, source: str = "<data>") -> Scene:
    """Validate a trajectory-file mapping and build the scene; errors name field and waypoint."""
    if not isinstance(data, dict):
        raise TrajectoryError("the file must hold a mapping with a 'waypoints' list",
                              source=source)
    try:
        doc = _TrajectoryFile.model_validate(data)
    except ValidationError as e:
        raise _loc_to_error(e, source) from None
    wps = doc.waypoints
    have_t = [w.t is not None for w in wps]
    if any(have_t) and not all(have_t):
        i = have_t.index(False) if have_t[0] else have_t.index(True)
        raise TrajectoryError("give t on every waypoint or on none", source=source, field="t",
                              waypoint=i + 1)
    x = np.array([w.x for w in wps], dtype=np.float64)
    v = np.array([w.v for w in wps], dtype=np.float64)
    f = np.array([w.f for w in wps], dtype=np.float64)
    t = np.array([w.t for w in wps], dtype=np.float64) if all(have_t) else None
    try:
        traj = Trajectory.from_arrays(x, v, f, t)
        lms = Landmarks.from_mapping(doc.landmarks)
        frame = Frame.from_mapping(doc.frame, source) if doc.frame else Frame.default()
    except TrajectoryError as e:
        raise TrajectoryError(e.message, source=source, field=e.field, waypoint=e.waypoint
                              ) from None
    return Scene(traj, lms, frame, doc.name or "", doc.description or "")
