"""Trajectory files (FORMATS.md section 1), landmarks, anatomy, sketch and built-in scenarios."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from bridge_hri.errors import TrajectoryError
from bridge_hri.files import load_scene, save_scene, scenario_names
from bridge_hri.landmarks import Landmarks, part_of, split_side
from bridge_hri.sketch import sketch

FORMATS_EXAMPLE = """
name: bathing
description: Wipe the left forearm
frame:
  up: [0, 0, 1]
  left: [0, -1, 0]
landmarks:
  left wrist: [0.46, -0.30, 0.76]
  left elbow: [0.70, -0.28, 0.78]
waypoints:
  - {t: 0.0,   x: [0.30, -0.30, 0.95], v: 0.04, f: 0.0}
  - {t: 3.717, x: [0.44, -0.30, 0.90], v: 0.04, f: 0.0}
  - {t: 6.512, x: [0.46, -0.30, 0.79], v: 0.04, f: 3.0}
"""

APPENDIX_BATHING = (["none", "none"] + ["left wrist", "left elbow", "none", "none"] * 4)[:18]
APPENDIX_BATHING += ["none"]


def write(tmp_path: Path, text: str, name: str = "t.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_formats_example_loads(tmp_path: Path) -> None:
    scene = load_scene(write(tmp_path, FORMATS_EXAMPLE))
    assert scene.name == "bathing" and len(scene.trajectory) == 3
    np.testing.assert_allclose(scene.frame.vector("right"), [0, 1, 0])
    np.testing.assert_allclose(scene.frame.vector("down"), [0, 0, -1])
    assert scene.frame.vector("forward") is None


def test_times_derived_when_absent(tmp_path: Path) -> None:
    doc = yaml.safe_load(FORMATS_EXAMPLE)
    for w in doc["waypoints"]:
        del w["t"]
    scene = load_scene(write(tmp_path, yaml.safe_dump(doc)))
    d = np.linalg.norm(np.array([0.44, -0.30, 0.90]) - np.array([0.30, -0.30, 0.95]))
    assert scene.trajectory.t[1] == pytest.approx(d / 0.04)


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda d: d["waypoints"][1].update(v=-1), "waypoint 2, field 'v'"),
        (lambda d: d["waypoints"][2].update(x=[1, 2]), "waypoint 3, field 'x'"),
        (lambda d: d["waypoints"][0].update(speed=1), "waypoint 1, field 'speed': unknown field"),
        (lambda d: d["waypoints"][1].pop("x"), "waypoint 2, field 'x': is required"),
        (lambda d: d["waypoints"][1].update(t=9.0), "waypoint 3, field 't': time goes backwards"),
        (lambda d: d["waypoints"][2].pop("t"), "waypoint 3, field 't'"),
        (lambda d: d["frame"].update(sideways=[1, 0, 0]), "field 'frame.sideways'"),
        (lambda d: d["frame"].update(up=[0, 0, 0]), "field 'frame.up'"),
        (lambda d: d.update(waypoints=[]), "field 'waypoints'"),
        (lambda d: d["landmarks"].update(knee="here"), "field 'landmarks.knee'"),
        (lambda d: d["waypoints"][0].update(f=float("nan")), "waypoint 1, field 'f'"),
    ],
)
def test_malformed_files_name_file_field_and_waypoint(tmp_path: Path, edit, match: str) -> None:
    doc = yaml.safe_load(FORMATS_EXAMPLE)
    edit(doc)
    path = write(tmp_path, yaml.safe_dump(doc))
    with pytest.raises(TrajectoryError, match=match) as info:
        load_scene(path)
    assert str(path) in str(info.value)


def test_bad_yaml_and_missing_file(tmp_path: Path) -> None:
    with pytest.raises(TrajectoryError, match="line"):
        load_scene(write(tmp_path, "waypoints: [\n  {x: [1, 2, 3]"))
    with pytest.raises(TrajectoryError, match="not a built-in scenario"):
        load_scene(tmp_path / "nope.yaml")


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_save_load_round_trip(tmp_path: Path, suffix: str) -> None:
    scene = load_scene(write(tmp_path, FORMATS_EXAMPLE))
    out = tmp_path / f"out{suffix}"
    save_scene(scene, out)
    if suffix == ".json":
        json.loads(out.read_text())
    again = load_scene(out)
    assert again.trajectory.allclose(scene.trajectory, atol=1e-6)
    assert again.landmarks.names == scene.landmarks.names
    assert again.frame == scene.frame


def test_builtin_scenarios() -> None:
    assert set(scenario_names()) >= {"bathing", "scratching", "feeding", "table-wiping"}
    for name in scenario_names():
        scene = load_scene(name)
        assert (scene.trajectory.f > 0).any(), name
        assert scene.trajectory.v.max() <= 0.1
    bath = load_scene("bathing")
    assert [lab or "none" for lab in bath.labels()] == APPENDIX_BATHING
    assert "scratching" in load_scene("scratching").name


def test_bathing_sketch_is_the_appendix_text() -> None:
    bath = load_scene("bathing")
    text = sketch(bath.trajectory, bath.landmarks)
    lines = text.splitlines()
    assert lines[0] == "waypoint 1:" and lines[1] == "    nearest landmark: none"
    assert lines[4] == "waypoint 3:" and lines[5] == "    nearest landmark: left wrist"
    assert len(lines) == 38


def test_nearest_respects_threshold() -> None:
    lms = Landmarks(("cup",), np.zeros((1, 3)))
    assert lms.nearest(np.array([[0.05, 0, 0], [0.2, 0, 0]])) == ["cup", None]
    assert lms.nearest(np.array([[0.2, 0, 0]]), threshold=0.3) == ["cup"]


def test_anatomy_groups_sides_and_chains() -> None:
    bath = load_scene("bathing")
    lms = bath.landmarks
    side = lms.visited_side(bath.labels())
    assert side == "left"
    assert lms.resolve("wrist", side) == ["left wrist"]
    assert lms.resolve("arm", side) == ["left wrist", "left elbow", "left shoulder"]
    assert lms.resolve("forearm", side) == ["left wrist", "left elbow"]
    assert lms.resolve("right elbow", side) == ["right elbow"]
    assert lms.resolve("face") == ["mouth"]
    assert lms.step("left wrist", +1) == "left elbow"
    assert lms.step("left elbow", +1) == "left shoulder"
    assert lms.step("left elbow", -1) == "left wrist"
    assert lms.step("left wrist", -1) is None
    assert lms.find("LEFT  Wrist") == "left wrist"


def test_a_part_word_finds_a_compound_landmark_on_that_part() -> None:
    names = ("left shoulder blade", "right shoulder blade", "nape of neck", "inner wrist",
             "hand cream", "table leg")
    lms = Landmarks(names, np.arange(18, dtype=float).reshape(6, 3))
    assert part_of("back of the neck") == "neck" and part_of("inner wrist") == "wrist"
    assert part_of("shoulder blade") == "shoulder"
    assert part_of("hand cream") == "hand cream" and part_of("table leg") == "table leg"
    assert lms.resolve("neck") == ["nape of neck"]
    assert lms.resolve("shoulder", "right") == ["right shoulder blade"]
    assert lms.resolve("wrist", "left") == ["inner wrist"]  # (an unsided name serves either side)
    assert lms.resolve("leg") == []  # "table leg" is an object, not a body part
    assert split_side("inside of the right elbow") == ("right", "inside of the elbow")
    assert split_side("turn left sign") == (None, "turn left sign")  # no "of": not a side
    sided = Landmarks(("ball of the left foot", "ball of the right foot", "right fingertips"),
                      np.zeros((3, 3)))
    assert sided.resolve("foot", "left") == ["ball of the left foot"]
    assert sided.resolve("fingers", "right") == ["right fingertips"]
