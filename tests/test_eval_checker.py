"""The effect checker, outcome by outcome, effect by effect, selector by selector (FORMATS.md 2).

The scene is the shared ``line_scene``: five waypoints 0.1 m apart along x, a wrist at the first
and an elbow at the last (0.4 m apart, so a change at one leaves the other within 2 %).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from bridge_hri.evaluation.cases import Case, Selector, load_case_file
from bridge_hri.evaluation.checker import check, observe
from bridge_hri.files import save_scene
from bridge_hri.interpret.base import Reply
from bridge_hri.modification import parse_reply
from bridge_hri.scene import Scene

Make = Callable[..., Case]


@pytest.fixture
def make(tmp_path: Path, line_scene: Scene) -> Make:
    """make(expect, history="") -> the loaded Case over line_scene."""
    save_scene(line_scene, tmp_path / "line.yaml")

    def _make(expect: str, history: str = "") -> Case:
        text = ("cases:\n  - id: t\n    trajectory: line.yaml\n" + history
                + '    utterance: "u"\n    expect: ' + expect + "\n")
        (tmp_path / "c.yaml").write_text(text)
        return load_case_file(tmp_path / "c.yaml")[0]

    return _make


def reply(raw: str, case: Case) -> Reply:
    p = parse_reply(raw, landmarks=case.scene.landmarks, n_waypoints=len(case.scene.trajectory))
    return Reply(p.modification, p.sentence, raw)


def verdict(case: Case, raw: str) -> tuple[bool, str]:
    r = check(case, reply(raw, case))
    return r.passed, r.reason


# outcomes --------------------------------------------------------------------------------------
def test_stop(make: Make) -> None:
    case = make("{outcome: stop}")
    assert verdict(case, "global:\n    stop: true\nStopping.") == (True, "")
    ok, why = verdict(case, "global:\n    velocity: 1/2.0\nSlowing down.")
    assert not ok and "stop flag is not set" in why


def test_stop_flag_fails_every_other_outcome(make: Make) -> None:
    for expect in ("{outcome: ignore}", "{outcome: change, velocity: {at: all, factor: down}}"):
        ok, why = verdict(make(expect), "global:\n    stop: true\nStopping.")
        assert not ok and "not a stop" in why


def test_clarify_needs_flag_question_and_no_change(make: Make) -> None:
    case = make("{outcome: clarify}")
    assert verdict(case, "global:\n    clarification: true\nWhat should I change?")[0]
    assert "not a question" in verdict(case, "global:\n    clarification: true\nTell me.")[1]
    assert "flag is not set" in verdict(case, "What should I change?")[1]
    ok, why = verdict(case, "global:\n    clarification: true\n    velocity: 2.0\nFaster?")
    assert not ok and "changes (velocity)" in why


def test_ignore(make: Make) -> None:
    case = make("{outcome: ignore}")
    assert verdict(case, "") == (True, "")
    assert not verdict(case, "global:\n    clarification: true\nWhat do you mean?")[0]
    ok, why = verdict(case, "global:\n    force: 2.0\nHarder.")
    assert not ok and "force" in why


def test_no_change_is_clarify_or_ignore(make: Make) -> None:
    case = make("{outcome: no_change}")
    assert verdict(case, "")[0]
    assert verdict(case, "global:\n    clarification: true\nWhat would you like?")[0]
    assert not verdict(case, "global:\n    velocity: 1/2.0\nSlower.")[0]


def test_change_rejects_clarification(make: Make) -> None:
    case = make("{outcome: change, velocity: {at: all, factor: up}}")
    ok, why = verdict(case, "global:\n    clarification: true\n    velocity: 2.0\nFaster?")
    assert not ok and "clarification" in why


# velocity / force ------------------------------------------------------------------------------
def test_factor_up_down_and_range(make: Make) -> None:
    up = make("{outcome: change, velocity: {at: all, factor: up}}")
    assert verdict(up, "global:\n    velocity: 1.5\nFaster.")[0]
    ok, why = verdict(up, "global:\n    velocity: 1/2.0\nSlower.")
    assert not ok and "ratio 0.500, expected up" in why
    assert not verdict(up, "global:\n    velocity: 1.01\nA hair faster.")[0]  # below 1.02
    rng = make("{outcome: change, force: {at: all, factor: [1.05, 1.6]}}")
    assert verdict(rng, "global:\n    force: 1.5\nA bit harder.")[0]
    assert "expected in [1.05, 1.6]" in verdict(rng, "global:\n    force: 2.0\nHarder.")[1]
    down = make("{outcome: change, force: {at: all, factor: down}}")
    assert verdict(down, "global:\n    force: 1/2.0\nGentler.")[0]


def test_zero_old_values_are_skipped(make: Make) -> None:
    # waypoints 1 and 5 have f = 0: the ratio there is undefined, not a failure
    case = make("{outcome: change, force: {at: [1, 2, 5], factor: [1.9, 2.1]}}")
    assert verdict(case, "global:\n    force: 2.0\nHarder.")[0]


def test_unlisted_quantities_must_not_change(make: Make) -> None:
    case = make("{outcome: change, velocity: {at: all, factor: up}}")
    ok, why = verdict(case, "global:\n    velocity: 2.0\n    force: 2.0\nFaster and harder.")
    assert not ok and "force changes but was not asked for" in why
    ok, why = verdict(case, "global:\n    velocity: 2.0\nleft elbow:\n    attract: 2.0\nOk.")
    assert not ok and "position changes" in why
    ok, why = verdict(case, "global:\n    velocity: 2.0\n    force: 1.015\nOk.")
    assert ok, why  # within [0.98, 1.02] counts as unchanged


def test_landmark_scope_and_unchanged(make: Make) -> None:
    case = make("{outcome: change, velocity: {at: {near: left wrist}, factor: down, "
                "unchanged: {near: left elbow}}}")
    assert verdict(case, "left wrist:\n    velocity: 1/2.0\nSlower at your wrist.")[0]
    # the same change as waypoint changes has the same effect, so it passes too
    assert verdict(case, "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\n"
                         "Slower at your wrist.")[0]
    ok, why = verdict(case, "global:\n    velocity: 1/2.0\nSlower.")
    assert not ok and "should stay unchanged" in why and "waypoint 5" in why


def test_group_as_landmarks_equals_global_effect(make: Make) -> None:
    case = make("{outcome: change, force: {at: [2, 4], factor: down}}")
    assert verdict(case, "left wrist:\n    force: 1/2.0\nleft elbow:\n    force: 1/2.0\nSofter.")[0]
    assert verdict(case, "global:\n    force: 1/2.0\nSofter.")[0]


# position ----------------------------------------------------------------------------------------
def test_toward_and_away_from(make: Make) -> None:
    toward = make("{outcome: change, position: {at: [1, 2, 3], toward: left elbow}}")
    assert verdict(toward, "left elbow:\n    attract: 2.0\nCloser to your elbow.")[0]
    ok, why = verdict(toward, "left wrist:\n    attract: 2.0\nCloser to your wrist.")
    assert not ok and "distance to left elbow" in why
    away = make("{outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}")
    assert verdict(away, "left wrist:\n    attract: 1/2.0\nAway from your wrist.")[0]
    assert not verdict(away, "left wrist:\n    attract: 2.0\nCloser.")[0]


def test_direction_in_frame(make: Make) -> None:
    left = make("{outcome: change, position: {at: all, direction: left}}")
    assert verdict(left, "global:\n    shift:\n        left: 0.02\nTo the left.")[0]
    ok, why = verdict(left, "global:\n    shift:\n        right: 0.02\nTo the right.")
    assert not ok and "mm left" in why
    assert not verdict(left, "global:\n    shift:\n        left: 0.0005\nA hair left.")[0]
    # line_scene's frame has no "forward": such a reply cannot be applied, so it fails
    ok, why = verdict(left, "global:\n    shift:\n        forward: 0.02\nForward.")
    assert not ok and "cannot be applied" in why


def test_observation_describes_what_happened(make: Make) -> None:
    case = make("{outcome: ignore}")
    obs = observe(case, reply("global:\n    force: 2.0\n    velocity: 2.0\nOk.", case))
    assert obs.changed == {"velocity", "force"} and obs.describe() == "change: velocity, force"
    assert observe(case, reply("", case)).describe() == "ignore"


# selectors ---------------------------------------------------------------------------------------
def test_selectors(line_scene: Scene) -> None:
    assert Selector("all").indices(line_scene) == [0, 1, 2, 3, 4]
    assert Selector("list", (2, 5)).indices(line_scene) == [1, 4]
    # nearest landmark within 0.10 m: waypoints at x = 0, 0.1 are the wrist's; 0.3, 0.4 the elbow's
    assert Selector("near", landmark="left wrist").indices(line_scene) == [0, 1]
    assert Selector("near", landmark="left elbow").indices(line_scene) == [3, 4]
    assert Selector("closest", landmark="left elbow", count=3).indices(line_scene) == [2, 3, 4]


# history -----------------------------------------------------------------------------------------
def test_history_is_replayed_before_checking(make: Make, line_scene: Scene) -> None:
    hist = ('    history:\n      - utterance: "Faster."\n'
            '        reply: "```yaml\\nglobal:\\n    velocity: 1.5\\n```\\nFaster."\n'
            '      - utterance: "Hm, my wrist."\n'
            '        reply: "global:\\n    clarification: true\\nWhat should I change?"\n')
    case = make("{outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}", hist)
    assert np.allclose(case.scene.trajectory.v, line_scene.trajectory.v * 1.5)
    ctx = case.context()
    assert [e.utterance for e in ctx.history] == ["Faster.", "Hm, my wrist."]
    assert ctx.history[0].reply.modification.velocity == 1.5
    assert ctx.pending_question == "What should I change?"
    # the ratio is against the trajectory after the history: 0.5 of 1.5x, not of the original
    assert verdict(case, "global:\n    velocity: 1/2.0\nSlower.")[0]
