"""The paper's YAML wire format: parse, validate, write, round-trip; and modification algebra."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bridge_hri.errors import ModificationError
from bridge_hri.files import load_scene
from bridge_hri.landmarks import Landmarks
from bridge_hri.modification import (
    LandmarkChange,
    Modification,
    WaypointChange,
    parse_reply,
    split_reply,
    to_wire,
)

BATH = load_scene("bathing")
LMS = BATH.landmarks
N = len(BATH.trajectory)


def parse(raw: str) -> tuple[Modification, str]:
    p = parse_reply(raw, landmarks=LMS, n_waypoints=N)
    return p.modification, p.sentence


def test_fenced_block_with_fraction_and_sentence() -> None:
    mod, sentence = parse("```yaml\nglobal:\n    velocity: 1/2.0\n```\nI'm slowing down by half.")
    assert mod.velocity == 0.5
    assert sentence == "I'm slowing down by half."


def test_bare_block_then_sentence() -> None:
    raw = "left wrist:\n    force: 2.0\n    attract: 1/3.0\nI'm pressing harder on your wrist."
    mod, sentence = parse(raw)
    assert mod.landmarks["left wrist"] == LandmarkChange(force=2.0, attract=1 / 3.0)
    assert sentence == "I'm pressing harder on your wrist."


def test_paper_yaml_prefix_line_and_all_scopes() -> None:
    raw = ("yaml\nwaypoint 3:\n    velocity: 1.5\nglobal:\n    clarification: false\n"
           "    stop: false\n    force: 1/2.0\nLeft Elbow:\n    velocity: 2.0\nOkay.")
    mod, sentence = parse(raw)
    assert mod.waypoints == {3: WaypointChange(velocity=1.5)}
    assert mod.force == 0.5 and not mod.stop and not mod.clarification
    assert mod.landmarks == {"left elbow": LandmarkChange(velocity=2.0)}
    assert sentence == "Okay."


def test_empty_output_means_no_change() -> None:
    for raw in ("", "   \n", "```yaml\n```"):
        mod, sentence = parse(raw)
        assert mod.is_identity() and not mod.stop and sentence == ""


def test_clarification_question_only_flag() -> None:
    mod, sentence = parse("global:\n    clarification: true\nWhat would you like me to change?")
    assert mod.clarification and mod.is_identity()
    assert sentence.endswith("?")


def test_shift_extension() -> None:
    scene = load_scene("table-wiping")
    p = parse_reply("global:\n    shift:\n        right: 0.03\nMoving to your right.",
                    landmarks=scene.landmarks)
    assert p.modification.shift == {"left": -0.03}
    assert "right: 0.03" in to_wire(p.modification)


@pytest.mark.parametrize(
    ("raw", "match"),
    [
        ("global:\n    speed: 2.0", "unknown field 'speed'"),
        ("left knee:\n    force: 2.0", "not a landmark of this trajectory"),
        ("[left/right] knee:\n    force: 2.0", "not"),
        ("waypoint 20:\n    force: 2.0", "valid: 1 to 19"),
        ("waypoint 0:\n    force: 2.0", "no such waypoint"),
        ("global:\n    velocity: 0", "> 0"),
        ("global:\n    velocity: -2", "> 0"),
        ("global:\n    velocity: .nan", "> 0"),
        ("global:\n    velocity: .inf", "> 0"),
        ("global:\n    velocity: fast", "number"),
        ("global:\n    velocity: true", "number"),
        ("global:\n    stop: 1", "true or false"),
        ("global:\n    velocity: [2.0]", "number"),
        ("global:\n  velocity: 2.0\n   force: 1", "YAML"),
        ("- velocity: 2.0", "mapping"),
        ("global:\n    shift:\n        sideways: 0.02", "unknown direction"),
        ("global: 2.0", "mapping"),
    ],
)
def test_invalid_replies_raise_with_the_raw_text(raw: str, match: str) -> None:
    with pytest.raises(ModificationError, match=match) as info:
        parse(raw)
    assert info.value.raw == raw


def test_prose_after_a_fence_is_the_sentence_and_before_it_is_ignored() -> None:
    block, sentence = split_reply("Sure! Here you go:\n```yaml\nglobal:\n  force: 2.0\n```\nDone.")
    assert "force: 2.0" in block and sentence == "Done."


def test_writer_uses_unit_fractions_and_only_changed_fields() -> None:
    mod = Modification(velocity=0.5, landmarks={"left wrist": LandmarkChange(force=3.0)},
                       waypoints={2: WaypointChange(force=0.25)})
    text = to_wire(mod, "I'm slowing down.")
    assert "velocity: 1/2.0" in text and "force: 1/4.0" in text and "attract" not in text
    assert text.endswith("I'm slowing down.")


k = st.floats(min_value=1e-3, max_value=1e3, allow_nan=False)


@st.composite
def mods(draw: st.DrawFn) -> Modification:
    names = draw(st.lists(st.sampled_from(LMS.names), max_size=3, unique=True))
    wps = draw(st.lists(st.integers(1, N), max_size=3, unique=True))
    return Modification(
        velocity=draw(k), force=draw(k), stop=draw(st.booleans()),
        clarification=draw(st.booleans()),
        shift={a: draw(st.floats(0.001, 0.1)) * draw(st.sampled_from([-1, 1]))
               for a in draw(st.lists(st.sampled_from(["up"]), max_size=1))},
        landmarks={n: LandmarkChange(draw(k), draw(k), draw(k)) for n in names},
        waypoints={i: WaypointChange(draw(k), draw(k)) for i in sorted(wps)},
    )


def _close(a: Modification, b: Modification) -> bool:
    def vals(m: Modification) -> list[float]:
        out = [m.velocity, m.force, float(m.stop), float(m.clarification)]
        out += [m.shift.get("up", 0.0)]
        for n in LMS.names:
            c = m.landmarks.get(n, LandmarkChange())
            out += [c.velocity, c.force, c.attract]
        for i in range(1, N + 1):
            w = m.waypoints.get(i, WaypointChange())
            out += [w.velocity, w.force]
        return out
    return bool(np.allclose(vals(a), vals(b), rtol=1e-12, atol=1e-12))


@settings(max_examples=200, deadline=None)
@given(mod=mods(), sentence=st.sampled_from(["", "I'm going a bit slower.", "Is that better?"]))
def test_wire_round_trip(mod: Modification, sentence: str) -> None:
    got, said = parse(to_wire(mod, sentence))
    assert _close(got, mod)
    assert said == sentence


@settings(max_examples=100, deadline=None)
@given(a=mods(), b=mods())
def test_composition_and_inverse(a: Modification, b: Modification) -> None:
    both = a.then(b)
    assert both.velocity == pytest.approx(a.velocity * b.velocity)
    assert _close(a.then(a.inverse()).without_flags(), Modification())
    assert not a.inverse().stop


def test_a_landmark_name_of_many_words_is_yaml_not_prose() -> None:
    lm = Landmarks.from_mapping({"back of the neck": [0, 0, 1], "left wrist": [0, 0, 0]})
    p = parse_reply("back of the neck:\n    force: 1/2.0\nI'll be gentler there.", landmarks=lm,
                    n_waypoints=5)
    assert p.modification.landmarks["back of the neck"].force == 0.5
    assert p.sentence == "I'll be gentler there."
    # a sentence that merely ends with a colon, with nothing indented after it, stays prose
    q = parse_reply("global:\n    velocity: 2.0\nI will go faster now, like this:", landmarks=lm,
                    n_waypoints=5)
    assert q.modification.velocity == 2.0 and q.sentence.endswith("like this:")
