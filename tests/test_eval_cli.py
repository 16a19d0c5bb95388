"""``bridge eval`` through the real entry point: failure lines, summary line, JSON report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bridge_hri.cli.main import main

CASES = """\
cases:
  - id: vel-faster
    trajectory: scratching
    utterance: "Faster."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: stop-now
    trajectory: scratching
    utterance: "Stop now."
    expect: {outcome: stop}
  - id: clar-odd
    trajectory: scratching
    utterance: "That feels odd."
    expect: {outcome: clarify}
"""
REPLIES = """\
"Faster.": "global:\\n    velocity: 2.0\\nI'm going faster."
"Stop now.": "global:\\n    stop: true\\nStopping."
"That feels odd.": "global:\\n    velocity: 1/2.0\\nI'm slowing down."
"""


@pytest.fixture
def files(tmp_path: Path) -> tuple[Path, Path]:
    (tmp_path / "set").mkdir()
    cases = tmp_path / "set" / "cases.yaml"
    cases.write_text(CASES)
    gold = tmp_path / "set" / "gold.yaml"
    gold.write_text(REPLIES)
    return cases, gold


def test_prints_failures_and_summary_and_writes_report(
        files: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    cases, gold = files
    out = tmp_path / "out" / "report.json"
    rc = main(["eval", str(cases), str(gold), "--interpreter", f"fake:{gold}",
               "--report", str(out)])
    assert rc == 0
    captured = capsys.readouterr()
    lines = captured.out.strip().splitlines()
    assert lines[-1] == "2 passed, 1 failed"
    assert len(lines) == 2 and lines[0].startswith("FAIL clar-odd: expected clarify; got change")
    assert "velocity: 1/2.0" in lines[0]  # the reply
    assert "skipping" in captured.err and "gold.yaml" in captured.err
    report = json.loads(out.read_text())
    s = report["summary"]
    assert (s["passed"], s["failed"], s["accuracy"]) == (2, 1, round(2 / 3, 4))
    assert s["interpreter"] == f"fake:{gold}"
    assert s["latency_p50_s"] >= 0 and s["latency_p95_s"] >= s["latency_p50_s"]
    assert [c["id"] for c in report["cases"]] == ["vel-faster", "stop-now", "clar-odd"]
    assert {"id", "passed", "reason", "reply", "latency_s"} <= set(report["cases"][0])
    assert report["cases"][2]["passed"] is False and report["cases"][2]["reason"]
    assert report["by_category"]["clar"] == {"passed": 0, "failed": 1, "accuracy": 0.0}
    assert not list(out.parent.glob(".report.json.*"))  # atomic: no temporary left behind


def test_tag_filter_and_split(files: tuple[Path, Path], tmp_path: Path,
                              capsys: pytest.CaptureFixture[str]) -> None:
    _, gold = files
    assert main(["eval", "--split", "set", "--cases-dir", str(tmp_path), "--tag", "stop",
                 "--tag", "vel", "--interpreter", f"fake:{gold}", "-q"]) == 0
    assert capsys.readouterr().out.strip().splitlines()[-1] == "2 passed, 0 failed"


def test_unreadable_case_file_exits_2_naming_file_and_line(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(CASES.replace("factor: up", "factor: sideways"))
    assert main(["eval", str(bad), "--interpreter", "fake:/nonexistent"]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:5:" in err and "factor" in err
    assert main(["eval", str(tmp_path / "missing.yaml")]) == 2
    assert "missing.yaml" in capsys.readouterr().err


def test_help_has_examples(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["eval", "--help"])
    assert "bridge eval cases/dev/*.yaml --interpreter fake:cases/dev/gold.yaml" in \
        capsys.readouterr().out
