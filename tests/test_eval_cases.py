"""Case files: a file that cannot be read is an error naming the file and the line."""

from __future__ import annotations

from pathlib import Path

import pytest

from bridge_hri.errors import CaseFileError
from bridge_hri.evaluation.cases import load_case_file, load_cases

GOOD = """\
cases:
  - id: ok-one
    trajectory: bathing
    utterance: "Softer on my elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
"""


def write(tmp_path: Path, text: str, name: str = "cases.yaml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def error(path: Path) -> CaseFileError:
    with pytest.raises(CaseFileError) as info:
        load_cases([path])
    return info.value


def test_good_file_loads(tmp_path: Path) -> None:
    (case,) = load_case_file(write(tmp_path, GOOD))
    assert case.id == "ok-one" and case.category == "ok" and case.line == 2
    assert case.expect.force is not None and case.expect.force.at.landmark == "left elbow"
    assert case.expect.describe() == "change: force down at waypoints near left elbow"


@pytest.mark.parametrize(("bad", "line", "words"), [
    # a bad factor is reported on its own line (7), in the second case
    (GOOD + '  - id: two\n    trajectory: bathing\n    utterance: "x"\n    expect:\n'
     "      outcome: change\n      velocity:\n        at: all\n        factor: sideways\n",
     15, "factor is up, down"),
    (GOOD.replace("outcome: change", "outcome: maybe"), 6, "outcome"),
    (GOOD.replace("    utterance:", "    utterence:"), 4, "unknown field"),
    (GOOD.replace("near: left elbow", "near: left knee"), 7, "not a landmark of bathing"),
    (GOOD.replace("{near: left wrist}", "[3, 40]"), 7, "no waypoint 40"),
    (GOOD.replace("trajectory: bathing", "trajectory: nowhere.yaml"), 3, "trajectory"),
    (GOOD.replace("      force:", "      position: {at: all, direction: left}\n      force:"),
     7, "direction 'left' is not in bathing's frame"),
    (GOOD.replace("outcome: change", "outcome: stop"), 7, "go only with outcome: change"),
    (GOOD + GOOD.split("\n", 1)[1], 8, "duplicate case id 'ok-one'"),
    ("cases:\n  - id: x\n    trajectory: [unclosed\n", 4, "not valid YAML"),
    ("waypoints: []\n", 1, "'cases' list"),
])
def test_errors_name_file_and_line(tmp_path: Path, bad: str, line: int, words: str) -> None:
    path = write(tmp_path, bad)
    err = error(path)
    assert err.source == str(path)
    assert err.line == line, str(err)
    assert words in str(err) and str(err).startswith(f"{path}:{line}:")


def test_history_reply_errors_point_at_the_reply(tmp_path: Path) -> None:
    text = GOOD.replace('    utterance: "Softer', '    history:\n      - utterance: "x"\n'
                        '        reply: "left knee:\\n    force: 2.0\\nOk."\n'
                        '    utterance: "Softer')
    err = error(write(tmp_path, text))
    assert err.line == 6 and "history 1" in str(err) and "left knee" in str(err)


def test_missing_file(tmp_path: Path) -> None:
    err = error(tmp_path / "absent.yaml")
    assert "cannot read" in str(err) and err.source.endswith("absent.yaml")


def test_ids_may_repeat_across_files_and_reply_maps_skipped(tmp_path: Path) -> None:
    a = write(tmp_path, GOOD, "a.yaml")
    gold = write(tmp_path, '"Softer on my elbow.": "left elbow:\\n    force: 1/2.0\\nOk."\n',
                 "gold.yaml")
    skipped: list[Path] = []
    assert [c.id for c in load_cases([a, gold], on_skip=skipped.append)] == ["ok-one"]
    assert skipped == [gold]
    b = write(tmp_path, GOOD, "b.yaml")
    both = load_cases([a, b])
    assert [c.id for c in both] == ["ok-one", "ok-one"]
    assert [Path(c.source).name for c in both] == ["a.yaml", "b.yaml"]


def test_relative_trajectory_path(tmp_path: Path) -> None:
    scene_dir = tmp_path / "scenes"
    scene_dir.mkdir()
    (scene_dir / "tiny.yaml").write_text(
        "landmarks: {cup: [0.5, 0, 0]}\nframe: {up: [0, 0, 1], left: [0, 1, 0]}\n"
        "waypoints:\n  - {x: [0.45, 0, 0], v: 0.05, f: 1}\n  - {x: [0.6, 0, 0], v: 0.05, f: 1}\n")
    sub = tmp_path / "set"
    sub.mkdir()
    text = ('cases:\n  - id: obj-left\n    trajectory: ../scenes/tiny.yaml\n'
            '    utterance: "Left."\n    expect: {outcome: change, position: {at: all, '
            'direction: left}}\n')
    (case,) = load_case_file(write(sub, text))
    assert case.scene.landmarks.names == ("cup",)


FORMATS_EXAMPLE = """\
cases:
  - id: feed-faster-after-history
    trajectory: feeding.yaml          # path relative to this file, or a built-in scenario name
    history:                          # optional, oldest first; applied before the utterance
      - utterance: "Go faster."
        reply: "global:\\n  velocity: 2.0\\nI'm going twice as fast."   # the robot's full reply in the
                                      # paper's wire format: YAML block (fenced or not), then the sentence
    utterance: "A bit more."
    expect:
      outcome: change                 # change | clarify | ignore | no_change | stop
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: bath-gentle-elbow
    trajectory: bathing.yaml
    utterance: "Softer on my elbow."
    expect:
      outcome: change
      force: {at: {near: left elbow}, factor: down, unchanged: {near: left wrist}}
  - id: scratch-toward-elbow
    trajectory: scratching.yaml
    utterance: "Higher up my arm, please."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
"""  # noqa: E501 - verbatim from FORMATS.md


def test_the_formats_md_example_runs_as_written(tmp_path: Path) -> None:
    from bridge_hri.evaluation.checker import check
    from bridge_hri.interpret.base import Reply
    from bridge_hri.modification import parse_reply

    cases = load_case_file(write(tmp_path, FORMATS_EXAMPLE))
    assert [c.scene.name for c in cases] == ["feeding", "bathing", "scratching"]
    assert cases[0].history[0].reply.modification.velocity == 2.0
    replies = ["global:\n    velocity: 1.5\nA bit faster again.",
               "left elbow:\n    force: 1/2.0\nSofter on your elbow.",
               "left elbow:\n    attract: 2.0\nMoving up your arm."]
    for case, raw in zip(cases, replies):
        p = parse_reply(raw, landmarks=case.scene.landmarks)
        assert check(case, Reply(p.modification, p.sentence, raw)).passed, case.id
