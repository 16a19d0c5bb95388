"""Regenerate the built-in scenarios in src/bridge_hri/scenarios/ (run once; the YAML is committed).

Coordinates are the robot's base frame in metres: x forward from the robot, y to its left, z up.
The person sits facing the robot with the left forearm resting on an armrest.
"""

from __future__ import annotations

from pathlib import Path

import yaml

OUT = Path(__file__).resolve().parents[1] / "src" / "bridge_hri" / "scenarios"

BODY = {
    "left wrist": [0.46, -0.30, 0.76],
    "right wrist": [0.46, 0.12, 0.76],
    "left elbow": [0.70, -0.28, 0.78],
    "right elbow": [0.70, 0.10, 0.78],
    "left shoulder": [0.86, -0.24, 1.06],
    "right shoulder": [0.86, 0.06, 1.06],
    "mouth": [0.80, -0.09, 1.25],
}
HOME = [0.30, -0.30, 0.95]


def wp(x: list[float], v: float, f: float = 0.0) -> dict[str, object]:
    return {"x": [round(c, 4) for c in x], "v": v, "f": f}


def bathing() -> dict[str, object]:
    """Wipe the left forearm wrist -> elbow four times: the paper's 19-waypoint bathing sketch."""
    above_wrist, wrist = [0.46, -0.30, 0.93], [0.46, -0.30, 0.79]
    elbow, above_elbow = [0.70, -0.28, 0.81], [0.70, -0.28, 0.95]
    w = [wp(HOME, 0.04), wp(above_wrist, 0.04)]
    for k in range(4):
        w += [wp(wrist, 0.03, 3.0), wp(elbow, 0.03, 3.0), wp(above_elbow, 0.04)]
        if k < 3:
            w.append(wp(above_wrist, 0.04))
    w += [wp([0.50, -0.30, 1.02], 0.04), wp(HOME, 0.04)]
    return {"name": "bathing",
            "description": "Wipe the left forearm from wrist to elbow, four times.",
            "landmarks": BODY, "waypoints": w}


def scratching() -> dict[str, object]:
    """Scratch back and forth near the left wrist; the study's goal was the upper forearm."""
    w = [wp(HOME, 0.04), wp([0.48, -0.30, 0.92], 0.04)]
    for _ in range(5):
        w += [wp([0.44, -0.30, 0.79], 0.03, 2.0), wp([0.52, -0.298, 0.79], 0.03, 2.0)]
    w += [wp([0.48, -0.30, 0.93], 0.04), wp(HOME, 0.04)]
    return {"name": "scratching",
            "description": "Scratch back and forth near the left wrist (goal: the upper forearm).",
            "landmarks": BODY, "waypoints": w}


def feeding() -> dict[str, object]:
    """Scoop from the bowl and bring the spoon to the mouth three times, slowly."""
    lms = {**BODY, "bowl": [0.42, 0.02, 0.74]}
    above_bowl, in_bowl = [0.42, 0.02, 0.90], [0.42, 0.02, 0.76]
    scoop = [0.45, 0.02, 0.77]
    toward, at_mouth = [0.60, -0.08, 1.18], [0.73, -0.09, 1.24]
    w = [wp([0.30, 0.02, 0.95], 0.02)]
    for _ in range(3):
        w += [wp(above_bowl, 0.02), wp(in_bowl, 0.015, 1.0), wp(scoop, 0.015, 1.0),
              wp(above_bowl, 0.02), wp(toward, 0.02), wp(at_mouth, 0.01, 0.5),
              wp(toward, 0.02)]
    w.append(wp([0.30, 0.02, 0.95], 0.02))
    return {"name": "feeding",
            "description": "Feed from the bowl to the mouth three times, slowly.",
            "landmarks": lms, "waypoints": w}


def table_wiping() -> dict[str, object]:
    """Wipe a table in three rows between objects: a scene whose landmarks are not body parts."""
    lms = {"coffee mug": [0.55, 0.16, 0.76], "plate": [0.62, -0.14, 0.73],
           "laptop": [0.80, 0.02, 0.74], "flower vase": [0.76, 0.30, 0.80]}
    z = 0.72
    w = [wp([0.30, 0.0, 0.95], 0.05), wp([0.50, 0.26, 0.82], 0.05)]
    rows = [0.50, 0.62, 0.74]
    ys = [0.26, 0.16, 0.06, -0.04, -0.14, -0.24]
    for r, xr in enumerate(rows):
        for y in ys if r % 2 == 0 else ys[::-1]:
            w.append(wp([xr, y, z], 0.05, 5.0))
    w += [wp([0.74, -0.24, 0.85], 0.05), wp([0.30, 0.0, 0.95], 0.05)]
    return {"name": "table-wiping",
            "description": "Wipe the table in three rows around a mug, a plate and a laptop.",
            "frame": {"up": [0, 0, 1], "left": [0, 1, 0], "forward": [1, 0, 0]},
            "landmarks": lms, "waypoints": w}


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for make in (bathing, scratching, feeding, table_wiping):
        doc = make()
        (OUT / f"{doc['name']}.yaml").write_text(
            yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100))


if __name__ == "__main__":
    main()
