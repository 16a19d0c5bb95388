"""The core verbs through the real entry point: scenarios, show, apply, bench."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bridge_hri.cli.main import main
from bridge_hri.files import load_scene


def test_scenarios_lists_the_builtins(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["scenarios"]) == 0
    out = capsys.readouterr().out
    for name in ("bathing", "scratching", "feeding", "table-wiping"):
        assert name in out


def test_show_prints_table_and_sketch(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["show", "bathing"]) == 0
    out = capsys.readouterr().out
    assert "19 waypoints" in out and "nearest landmark: left wrist" in out
    assert "waypoint 19:" in out


def test_apply_writes_the_edited_trajectory(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    mod = tmp_path / "mod.yaml"
    mod.write_text("```yaml\nglobal:\n    force: 1/2.0\n```\nI'm being gentler.\n")
    out = tmp_path / "out.yaml"
    assert main(["apply", "bathing", "--modification", str(mod), "--output", str(out)]) == 0
    before, after = load_scene("bathing"), load_scene(out)
    np.testing.assert_allclose(after.trajectory.f, before.trajectory.f / 2, atol=1e-6)
    assert "wrote" in capsys.readouterr().out


def test_apply_json_output_with_paper_params(tmp_path: Path) -> None:
    mod = tmp_path / "mod.yaml"
    mod.write_text("left elbow:\n    attract: 2.0\n")
    out = tmp_path / "out.json"
    assert main(["apply", "scratching", "-m", str(mod), "--params", "paper", "-o", str(out)]) == 0
    data = json.loads(out.read_text())
    assert len(data["waypoints"]) == 14


@pytest.mark.parametrize(
    ("mod_text", "match"),
    [("left knee:\n    force: 2.0\n", "not a landmark"),
     ("global:\n    velocity: -1\n", "> 0"),
     (None, "cannot read")],
)
def test_apply_bad_input_is_one_line_and_writes_nothing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], mod_text: str | None,
        match: str) -> None:
    mod = tmp_path / "mod.yaml"
    if mod_text is not None:
        mod.write_text(mod_text)
    out = tmp_path / "out.yaml"
    assert main(["apply", "bathing", "-m", str(mod), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert match in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not out.exists()
    assert list(tmp_path.iterdir()) == ([mod] if mod_text is not None else [])


def test_show_bad_file_names_the_waypoint(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("waypoints:\n  - {x: [0, 0, 0], v: 0.1}\n  - {x: [0, 0], v: 0.1}\n")
    assert main(["show", str(bad)]) == 2
    assert "waypoint 2, field 'x'" in capsys.readouterr().err


def test_bench_core_prints_one_json_object(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "--only", "core", "--quick", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data["apply_ms"]) == {"20", "1000", "100000"}
    assert all(v > 0 for v in data["apply_ms"].values())
