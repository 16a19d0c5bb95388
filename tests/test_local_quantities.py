"""Local interpreter: quantities, magnitudes, scopes, sides, groups, stages, several changes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from test_local_helpers import ask, distance_change, moved, near, ratios


def _g(scene: str, utterance: str, quantity: str) -> float:
    r = ask(scene, utterance)
    assert r.changes, (utterance, r.raw)
    vals = ratios(scene, r, quantity)
    vals = vals[~np.isnan(vals)]
    assert np.allclose(vals, vals[0]), (utterance, r.raw)
    return float(vals[0])


@pytest.mark.parametrize("utterance", [
    "Go faster.", "Could you speed up a bit?", "Hurry up please", "You're too slow.",
    "not fast enough", "quicker", "pick up the pace", "Can you move more quickly?",
    "I'd like it faster", "increase the speed",
])
def test_faster(utterance: str) -> None:
    assert _g("feeding", utterance, "velocity") > 1.02


@pytest.mark.parametrize("utterance", [
    "Slow down.", "go slower", "You're going too fast", "not so fast", "take your time",
    "reduce the speed", "Could you go a little more slowly?", "lower the speed please",
    "that's way too quick",
])
def test_slower(utterance: str) -> None:
    assert _g("feeding", utterance, "velocity") < 0.98


@pytest.mark.parametrize("utterance", [
    "Press harder.", "more pressure please", "firmer", "I can barely feel it",
    "it's too soft", "push a bit harder", "use more force", "not hard enough",
])
def test_harder(utterance: str) -> None:
    assert _g("bathing", utterance, "force") > 1.02


@pytest.mark.parametrize("utterance", [
    "Be gentler.", "softer please", "less pressure", "that's too rough", "ease up",
    "not so hard", "lighter", "could you press more gently", "too much force", "go easy",
    "don't press so hard",
])
def test_gentler(utterance: str) -> None:
    assert _g("bathing", utterance, "force") < 0.98


@pytest.mark.parametrize(("utterance", "lo", "hi"), [
    ("go faster", 2.0, 2.0),
    ("a tiny bit faster", 1.05, 1.25),
    ("slightly faster", 1.2, 1.6),
    ("a little faster", 1.2, 1.6),
    ("a lot faster", 2.4, 3.0),
    ("much faster", 2.4, 3.0),
    ("way faster", 2.5, 3.0),
    ("really fast please", 2.4, 3.0),
    ("twice as fast", 2.0, 2.0),
    ("two times faster", 2.0, 2.0),
    ("20 percent faster", 1.2, 1.2),
    ("twenty percent faster", 1.2, 1.2),
    ("three times faster", 3.0, 3.0),
    ("ten times faster", 3.0, 3.0),
])
def test_increase_magnitudes(utterance: str, lo: float, hi: float) -> None:
    k = _g("feeding", utterance, "velocity")
    assert lo - 1e-9 <= k <= hi + 1e-9, (utterance, k)


@pytest.mark.parametrize(("utterance", "lo", "hi"), [
    ("slow down", 0.5, 0.5),
    ("slow down by half", 0.5, 0.5),
    ("half as fast", 0.5, 0.5),
    ("a little slower", 0.62, 0.84),
    ("20 percent slower", 0.8, 0.8),
    ("way too fast", 1 / 3, 0.4),
    ("much slower", 1 / 3, 0.42),
])
def test_decrease_magnitudes(utterance: str, lo: float, hi: float) -> None:
    k = _g("bathing", utterance, "velocity")
    assert lo - 1e-9 <= k <= hi + 1e-9, (utterance, k)


def test_every_multiplier_is_bounded() -> None:
    for u in ("a hundred times faster", "500 percent harder", "infinitely slower please"):
        r = ask("bathing", u)
        m = r.modification
        for k in (m.velocity, m.force):
            assert 1 / 3 - 1e-9 <= k <= 3 + 1e-9


@pytest.mark.parametrize("utterance", [
    "Softer on my elbow.", "gentler around my elbow please", "less pressure near the elbow",
    "Could you be lighter on my left elbow?", "ease up on the elbow",
])
def test_force_at_landmark_only(utterance: str) -> None:
    r = ask("bathing", utterance)
    f = ratios("bathing", r, "force")
    assert all(f[i] <= 0.98 for i in near("bathing", "left elbow"))
    assert all(0.98 <= f[i] <= 1.02 for i in near("bathing", "left wrist"))
    assert np.allclose(ratios("bathing", r, "velocity"), 1.0)


def test_side_from_the_trajectory_and_other_side() -> None:
    r = ask("bathing", "slower near my wrist")
    assert set(r.modification.landmarks) == {"left wrist"}
    r = ask("bathing", "slower near my other wrist")
    assert set(r.modification.landmarks) == {"right wrist"}
    r = ask("bathing", "gentler on the right elbow")
    assert set(r.modification.landmarks) == {"right elbow"}


@pytest.mark.parametrize(("word", "expected"), [
    ("hand", {"left wrist"}),
    ("face", {"mouth"}),
    ("lips", {"mouth"}),
])
def test_groups_and_synonyms(word: str, expected: set[str]) -> None:
    r = ask("bathing", f"be gentler on my {word}")
    assert set(r.modification.landmarks) == expected, r.raw


@pytest.mark.parametrize("word", ["arm", "forearm"])
def test_a_group_covering_every_worked_place_is_global(word: str) -> None:
    # bathing works on the wrist and the elbow: "my arm" / "my forearm" is all of it
    r = ask("bathing", f"be gentler on my {word}")
    assert not r.modification.landmarks and r.modification.force < 1.0, r.raw


def test_missing_landmark_asks_and_names_it() -> None:
    r = ask("bathing", "be gentler on my knee")
    assert r.clarification and not r.changes
    assert "knee" in r.sentence and r.sentence.endswith("?")


@pytest.mark.parametrize(("utterance", "stage"), [
    ("go slower when you move away from me", "retreat"),
    ("faster on the way back", "retreat"),
    ("slower while coming toward me", "approach"),
    ("speed up when you're coming to me", "approach"),
    ("go slower at the start", "start"),
    ("faster at the end", "end"),
])
def test_stages_become_waypoint_changes(utterance: str, stage: str) -> None:
    from bridge_hri.files import load_scene
    from bridge_hri.interpret.local.scope import scene_info

    sc = load_scene("feeding")
    wps = scene_info(sc, sc.labels()).stages[stage]
    r = ask("feeding", utterance)
    assert r.changes and not r.modification.landmarks and r.modification.velocity == 1.0
    assert set(r.modification.waypoints) == set(wps)


def test_stage_structure_of_feeding() -> None:
    from bridge_hri.files import load_scene
    from bridge_hri.interpret.local.scope import scene_info

    sc = load_scene("feeding")
    st = scene_info(sc, sc.labels()).stages
    labels = sc.labels()
    first_mouth = labels.index("mouth") + 1
    assert max(w for w in st["approach"] if w < first_mouth) == first_mouth - 1
    assert min(w for w in st["retreat"]) == first_mouth + 1
    assert not set(st["approach"]) & set(st["retreat"])


def test_several_changes_in_one_utterance() -> None:
    r = ask("bathing", "slower and gentler")
    assert r.modification.velocity < 1 and r.modification.force < 1
    r = ask("bathing", "faster but less pressure")
    assert r.modification.velocity > 1 and r.modification.force < 1
    r = ask("bathing", "be gentler near my wrist and go faster overall")
    assert r.modification.velocity > 1 and r.modification.force == 1.0
    assert r.modification.landmarks["left wrist"].force < 1


def test_up_my_arm_attracts_the_next_landmark() -> None:
    for u in ("Higher up my arm, please.", "move further up", "go up my forearm a bit"):
        r = ask("scratching", u)
        assert r.changes, u
        d = distance_change("scratching", r, "left elbow")
        assert all(d[i] < -0.0005 for i in near("scratching", "left wrist")), u


def test_up_a_lot_pulls_harder_than_up_a_little() -> None:
    a = ask("scratching", "move up a lot").modification.landmarks["left elbow"].attract
    b = ask("scratching", "move up").modification.landmarks["left elbow"].attract
    c = ask("scratching", "move up a little").modification.landmarks["left elbow"].attract
    assert a > b > c > 1


@pytest.mark.parametrize(("utterance", "landmark", "toward"), [
    ("stay away from my wrist", "left wrist", False),
    ("move further from my mouth", "mouth", False),
    ("come closer to my elbow", "left elbow", True),
    ("stop going near my elbow", "left elbow", False),
    ("don't get so close to my wrist", "left wrist", False),
])
def test_attract_and_repel(utterance: str, landmark: str, toward: bool) -> None:
    r = ask("scratching", utterance)
    c = r.modification.landmarks[landmark].attract
    assert (c > 1) if toward else (c < 1), r.raw
    assert not r.stop


@pytest.mark.parametrize(("utterance", "direction"), [
    ("move left", "left"), ("a bit more to the right", "right"), ("go forward a little", "forward"),
    ("a bit higher", "up"), ("lower please", "down"),
])
def test_directional_shift_in_object_scene(utterance: str, direction: str) -> None:
    from bridge_hri.files import load_scene

    sc = load_scene("table-wiping")
    r = ask("table-wiping", utterance)
    u = sc.frame.vector(direction)
    d = moved("table-wiping", r) @ u
    assert (d >= 0.001).all(), (utterance, r.raw)


def test_shift_sizes() -> None:
    def size(u: str) -> float:
        m = ask("table-wiping", u).modification
        return math.hypot(*m.shift.values())
    assert size("move left") == pytest.approx(0.02)
    assert size("move left a little") == pytest.approx(0.01)
    assert size("move left a lot") == pytest.approx(0.04)


@pytest.mark.parametrize(("utterance", "landmark"), [
    ("slower near the mug", "coffee mug"), ("be gentle around the Coffee Mug", "coffee mug"),
    ("avoid the vase", "flower vase"), ("stay away from the flowers", "flower vase"),
    ("press harder around the plates", "plate"), ("go slower by the computer", "laptop"),
    ("keep away from the laptop", "laptop"), ("careful, slower near the cups", "coffee mug"),
])
def test_object_names_match_robustly(utterance: str, landmark: str) -> None:
    r = ask("table-wiping", utterance)
    assert set(r.modification.landmarks) == {landmark}, r.raw


def test_direction_not_in_frame_is_not_guessed() -> None:
    r = ask("bathing", "move to the left")
    assert not r.changes


MIRRORED = str(__import__("pathlib").Path(__file__).parent / "data" / "local-bathing-right.yaml")
COUNTER = str(__import__("pathlib").Path(__file__).parent / "data" / "local-counter.yaml")


def test_side_follows_a_mirrored_trajectory() -> None:
    r = ask(MIRRORED, "gentler on my wrist")
    assert set(r.modification.landmarks) == {"right wrist"}
    r = ask(MIRRORED, "be gentler on my other wrist")
    assert set(r.modification.landmarks) == {"left wrist"}


def test_turned_frame_directions_come_from_the_scene() -> None:
    from bridge_hri.files import load_scene

    sc = load_scene(COUNTER)
    for word in ("left", "right", "forward"):
        r = ask(COUNTER, f"move a bit to the {word}" if word != "forward" else "forward a bit")
        d = moved(COUNTER, r) @ sc.frame.vector(word)
        assert (d >= 0.001).all(), (word, r.raw)


@pytest.mark.parametrize(("utterance", "landmark"), [
    ("slower near the kettle", "electric kettle"), ("avoid the bowl", "fruit bowl"),
    ("stay away from the fruit", "fruit bowl"), ("press harder on the board", "cutting board"),
    ("don't hit the kettle", "electric kettle"),
])
def test_partial_multiword_object_names(utterance: str, landmark: str) -> None:
    assert set(ask(COUNTER, utterance).modification.landmarks) == {landmark}


def test_unknown_object_is_not_guessed() -> None:
    r = ask(COUNTER, "go faster near the teapot")
    assert not r.changes and r.clarification and "teapot" in r.sentence


def test_a_place_list_shares_the_change() -> None:
    r = ask("table-wiping", "slower near the mug and the plate")
    assert set(r.modification.landmarks) == {"coffee mug", "plate"}


def test_stage_toward_a_named_landmark() -> None:
    from bridge_hri.files import load_scene
    sc = load_scene("feeding")
    labels = sc.labels()
    r = ask("feeding", "faster on the way back to the bowl")
    wps = set(r.modification.waypoints)
    assert wps and all(labels[i - 1] is None for i in wps)
    assert all(labels[i] == "bowl" or i + 1 in wps for i in wps if i < len(labels))


@pytest.mark.parametrize(("utterance", "stage"), [
    ("go slower when you lift off my arm", "retreat"), ("faster on your way down", "approach"),
    # (in between strokes: the runs from one stroke to the next, not the first approach or the
    # last retreat)
    ("speed up in between strokes", "transfer"),
    ("slower before you touch me", "approach"),
    ("faster after each wipe", "retreat"), ("slower while wiping", "contact"),
])
def test_more_stage_phrasings(utterance: str, stage: str) -> None:
    from bridge_hri.files import load_scene
    from bridge_hri.interpret.local.scope import scene_info

    sc = load_scene("bathing")
    r = ask("bathing", utterance)
    assert set(r.modification.waypoints) == set(scene_info(sc, sc.labels()).stages[stage]), r.raw


@pytest.mark.parametrize(("utterance", "landmark", "toward"), [
    ("more to the elbow", "left elbow", True), ("just below my elbow", "left elbow", True),
    ("the itch is closer to my elbow", "left elbow", True), ("the itch is higher up", "left elbow",
                                                             True),
    ("you're too far from my elbow", "left elbow", True),
])
def test_descriptions_of_the_goal(utterance: str, landmark: str, toward: bool) -> None:
    c = ask("scratching", utterance).modification.landmarks[landmark].attract
    assert (c > 1) if toward else (c < 1)


def test_spoon_phrasings() -> None:
    assert ask("feeding", "the spoon doesn't reach my mouth").modification.landmarks[
        "mouth"].attract > 1
    assert ask("feeding", "stop short of my mouth").modification.landmarks["mouth"].attract < 1


@pytest.mark.parametrize(("utterance", "quantity", "up"), [
    ("the washcloth is rough", "force", False), ("you're slow", "velocity", True),
    ("this is taking forever", "velocity", True), ("You're dragging", "velocity", True),
])
def test_descriptive_complaints(utterance: str, quantity: str, up: bool) -> None:
    k = getattr(ask("bathing", utterance).modification, quantity)
    assert (k > 1) if up else (k < 1)
