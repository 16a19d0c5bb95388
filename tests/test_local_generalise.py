"""Phenomena the local interpreter handles in general (not tied to one case sentence).

Each group holds several phrasings of one phenomenon; the expectation is on the modification's
structure: which quantity moves which way, and where (global, a landmark, stage waypoints).
"""

from __future__ import annotations

import pytest

from bridge_hri.interpret.base import Reply
from bridge_hri.interpret.local.normalize import normalize, phonetic
from bridge_hri.interpret.stop import is_explicit_stop
from test_local_helpers import ask

RIGHT = "cases/scenes/bathing-right.yaml"
KITCHEN = "cases/scenes/kitchen-counter.yaml"
FASTER = ("Faster.", "global:\n    velocity: 2.0\nI'll go faster.")
HARDER = ("Press harder.", "global:\n    force: 2.0\nI'll press harder.")
WRIST_SLOWER = ("Slower near my wrist.", "left wrist:\n    velocity: 1/2.0\nI'll slow down.")


def _dir(k: float) -> str:
    return "up" if k > 1.0 else "down" if k < 1.0 else "same"


def effects(r: Reply) -> dict[str, str]:
    """{"velocity": "up", "left elbow.force": "down", "wp.velocity": "1,2", ...}."""
    m = r.modification
    out: dict[str, str] = {}
    if m.stop:
        out["stop"] = "yes"
    if m.clarification:
        out["clarify"] = "yes"
    for q in ("velocity", "force"):
        if getattr(m, q) != 1.0:
            out[q] = _dir(getattr(m, q))
        ids = [i for i, w in m.waypoints.items() if getattr(w, q) != 1.0]
        if ids:
            out[f"wp.{q}"] = ",".join(map(str, ids))
            out[f"wp.{q}.dir"] = _dir(getattr(m.waypoints[ids[0]], q))
    for n, c in m.landmarks.items():
        for q in ("velocity", "force", "attract"):
            if getattr(c, q) != 1.0:
                out[f"{n}.{q}"] = _dir(getattr(c, q))
    for axis, d in m.shift.items():
        if d:
            out[f"shift.{axis}"] = "up" if d > 0 else "down"
    return out


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    # a place said first covers every change after it
    ("bathing", "Near my elbow go slower and press more gently.",
     {"left elbow.velocity": "down", "left elbow.force": "down"}),
    ("bathing", "Around my wrist, faster and a bit firmer.",
     {"left wrist.velocity": "up", "left wrist.force": "up"}),
    (RIGHT, "At my elbow, slower and with less pressure.",
     {"right elbow.velocity": "down", "right elbow.force": "down"}),
    ("feeding", "Press harder in the bowl and go faster there.",
     {"bowl.force": "up", "bowl.velocity": "up"}),
    (KITCHEN, "Near the fruit bowl, lighter and slower.",
     {"fruit bowl.force": "down", "fruit bowl.velocity": "down"}),
    # a place said after the first change does not carry over
    ("bathing", "Slower near my wrist and harder.", {"left wrist.velocity": "down", "force": "up"}),
    ("bathing", "Less pressure near my wrist, more near my elbow.",
     {"left wrist.force": "down", "left elbow.force": "up"}),
])
def test_changes_share_a_place(scene: str, utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask(scene, utterance)) == expected


@pytest.mark.parametrize(("utterance", "stage"), [
    ("Go slower on the way to me.", "approach"),
    ("While you're coming toward me, go slower.", "approach"),
    ("Slower as you approach.", "approach"),
    ("When you start, go slower.", "start"),
    ("Right at the start, slower please.", "start"),
    ("Slower when leaving.", "retreat"),
    ("When you're done, move away slower.", "retreat"),
    ("Go slower once you've finished.", "retreat"),
    ("At the end, when you leave, slow down.", "retreat"),
    ("On the way out, slow down.", "retreat"),
])
def test_stage_phrases(utterance: str, stage: str) -> None:
    got = effects(ask("bathing", utterance))
    first = {"approach": "1", "start": "1", "retreat": None}[stage]
    assert set(got) == {"wp.velocity", "wp.velocity.dir"} and got["wp.velocity.dir"] == "down"
    ids = [int(i) for i in got["wp.velocity"].split(",")]
    assert not set(ids) & {3, 4, 7, 8, 11, 12, 15, 16}  # contact waypoints untouched
    if first is not None:
        assert ids[0] == 1
    else:
        assert 19 in ids


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    ("feeding", "When you take the spoon away from my mouth, go faster.", "8,9,15,16,22,23"),
    ("feeding", "Go faster after I take a bite.", "8,9,15,16,22,23"),
    ("feeding", "When you lift the spoon out of the bowl, go faster.", "5,6,12,13,19,20"),
    ("table-wiping", "Approach the table faster.", "1,2"),
    (KITCHEN, "Take the approach faster.", "1,2"),
])
def test_carrying_and_approach_stages(scene: str, utterance: str, expected: str) -> None:
    assert effects(ask(scene, utterance)).get("wp.velocity") == expected


def test_arrival_is_the_landmark_not_the_way_there() -> None:
    for u in ("Slow down when you get to my mouth.", "Go slow once you reach my mouth."):
        assert effects(ask("feeding", u)) == {"mouth.velocity": "down"}


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Don't go so fast.", {"velocity": "down"}),
    ("Not so hard, please.", {"force": "down"}),
    ("There's no need to press that hard.", {"force": "down"}),
    ("You don't have to rush.", {"velocity": "down"}),
    ("Don't go that slow.", {"velocity": "up"}),
    ("Too slow.", {"velocity": "up"}),
    ("You're being too rough with me.", {"force": "down"}),
    ("That's too gentle.", {"force": "up"}),
    ("I can barely feel it.", {"force": "up"}),
    ("I can hardly feel the washcloth on my skin.", {"force": "up"}),
    ("I think it would be nicer if you were gentler.", {"force": "down"}),
    ("It would be great if you moved more slowly.", {"velocity": "down"}),
])
def test_negations_complaints_and_wishes(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Take it a bit easier on the pace.", {"velocity": "down"}),
    ("Take it easier, you're going too fast.", {"velocity": "down"}),
    ("Take it easier with the pressure.", {"force": "down"}),
    ("Take it easier.", {"force": "down"}),
])
def test_take_it_easier_follows_what_is_talked_about(utterance: str,
                                                      expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "lo", "hi"), [
    ("Ease up on the pressure a little.", 0.6, 0.95),
    ("Ease up just a little.", 0.6, 0.95),
    ("Slow a bit.", 0.6, 0.95),
    ("Go faster, but only a bit.", 1.05, 1.6),
    ("So much slower.", 0.33, 0.6),
    ("Press lighter by a third.", 0.6, 0.8),
    ("Thirty percent faster, please.", 1.25, 1.35),
])
def test_graded_words_anywhere(utterance: str, lo: float, hi: float) -> None:
    m = ask("bathing", utterance).modification
    k = m.velocity if m.velocity != 1.0 else m.force
    assert lo <= k <= hi


@pytest.mark.parametrize(("history", "utterance", "quantity", "lo", "hi"), [
    (HARDER, "Reduce it slightly.", "force", 0.6, 0.95),
    (FASTER, "Reduce that a little.", "velocity", 0.6, 0.95),
    (FASTER, "Back to the old speed, please.", "velocity", 0.45, 0.55),
    (FASTER, "I preferred the old speed.", "velocity", 0.45, 0.55),
    (FASTER, "Hmm no, that's worse.", "velocity", 0.45, 0.55),
    (FASTER, "Somewhere in between.", "velocity", 0.55, 0.95),
    (FASTER, "Tone it down a bit.", "velocity", 0.6, 0.95),
    (FASTER, "No, the other direction.", "velocity", 0.25, 0.6),
])
def test_history_phrasings(history: tuple[str, str], utterance: str, quantity: str, lo: float,
                           hi: float) -> None:
    m = ask("bathing", utterance, (history,)).modification
    assert not m.landmarks and not m.shift
    assert lo <= getattr(m, quantity) <= hi


def test_put_the_quantity_back_how_it_was() -> None:
    m = ask("scratching", "Put the speed back how it was.", (FASTER,)).modification
    assert m.velocity == pytest.approx(0.5)


def test_the_last_change_at_another_place() -> None:
    for u in ("And at the elbow too.", "Same for the elbow."):
        assert effects(ask("bathing", u, (WRIST_SLOWER,))) == {"left elbow.velocity": "down"}


def test_more_of_some_thing_is_not_a_reference() -> None:
    for u in ("I need to buy more bananas.", "The nurse said I should drink more water."):
        assert effects(ask("bathing", u, (FASTER,))) == {}


@pytest.mark.parametrize(("scene", "heard", "expected"), [
    ("bathing", "less presher", {"force": "down"}),
    ("bathing", "slower near my rest", {"left wrist.velocity": "down"}),
    ("bathing", "softer on my el bow", {"left elbow.force": "down"}),
    ("bathing", "go fast her", {"velocity": "up"}),
    ("feeding", "slow down near my mouf", {"mouth.velocity": "down"}),
    ("feeding", "slow down near my mout", {"mouth.velocity": "down"}),
    (KITCHEN, "stay away from the stow", {"stove.attract": "down"}),
    (KITCHEN, "slow down by the cutting bored", {"cutting board.velocity": "down"}),
    (KITCHEN, "keep away from the kettel", {"kettle.attract": "down"}),
    ("table-wiping", "gentler near the lap top", {"laptop.force": "down"}),
    (RIGHT, "slower by my risk", {"right wrist.velocity": "down"}),
])
def test_speech_repair(scene: str, heard: str, expected: dict[str, str]) -> None:
    assert effects(ask(scene, heard)) == expected


def test_rest_is_a_wrist_only_after_my() -> None:
    assert effects(ask("bathing", "Slower for the rest.")) == {"velocity": "down"}
    assert normalize("the rest of it").text == "the rest of it"


@pytest.mark.parametrize("text", ["see you later", "nice and shiny", "can you make the soup hotter",
                                  "a letter came for me", "fasten the belt"])
def test_frequent_words_are_what_was_said(text: str) -> None:
    # a frequent English word is not damage: "later" is not "lighter", "soup hotter" not "softer"
    assert normalize(text).text == text


def test_a_frequent_word_may_still_be_a_scene_name_where_a_name_goes() -> None:
    assert effects(ask("table-wiping", "Avoid the vast.")) == {"flower vase.attract": "down"}


def test_a_bid_is_a_bit() -> None:
    m = ask("scratching", "slow down a bid").modification
    assert 0.6 <= m.velocity <= 0.95


def test_phonetic_key_hears_sh_in_pressure() -> None:
    assert phonetic("presher") == phonetic("pressure")


def test_surface_is_not_a_landmark() -> None:
    r = ask("table-wiping", "Press harder on the table.")
    assert effects(r) == {"force": "up"}


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    (KITCHEN, "Press down firmly.", {"force": "up"}),
    (KITCHEN, "Shift it back a little.", {"shift.forward": "down"}),
    (KITCHEN, "Move it back a bit.", {"shift.forward": "down"}),
    ("bathing", "Give my elbow a bit more room.", {"left elbow.attract": "down"}),
    (RIGHT, "Give my wrist some space.", {"right wrist.attract": "down"}),
    ("feeding", "Don't push the spoon so far into my mouth.", {"mouth.attract": "down"}),
])
def test_positions(scene: str, utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask(scene, utterance)) == expected


@pytest.mark.parametrize("utterance", [
    "Something's off near the plate.", "That's not how I wanted it.",
    "That isn't quite what I wanted.", "I'm not happy with how you do the mug.",
    "My wrist is a bit sore.",
])
def test_unclear_asks_and_changes_nothing(utterance: str) -> None:
    scene = "bathing" if "wrist" in utterance else "table-wiping"
    r = ask(scene, utterance)
    assert r.modification.clarification and r.sentence.endswith("?")
    assert effects(r) == {"clarify": "yes"}


@pytest.mark.parametrize(("text", "stop"), [
    ("Stop right there, now stop!", True), ("Ouch! Stop!", True), ("Wait, stop.", True),
    ("Stop, that hurts!", True), ("Stop here.", False), ("Stop going near my wrist.", False),
    ("Don't stop.", False), ("Keep going, don't stop.", False),
    ("Please stop going so fast.", False),
])
def test_a_stop_said_on_its_own_anywhere(text: str, stop: bool) -> None:
    assert is_explicit_stop(text) is stop


@pytest.mark.parametrize(("heard", "expected"), [
    ("your pressing to hard", {"force": "down"}),
    ("the speed is two fast", {"velocity": "down"}),
    ("to much pressure", {"force": "down"}),
    ("lite pressure please", {"force": "down"}),
])
def test_homophones_of_too_and_you_are(heard: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", heard)) == expected


def test_to_before_a_verb_stays_to() -> None:
    assert normalize("me to slow down").text == "me to slow down"


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Not much slower, just a little.", {"velocity": "down"}),
    ("Pressure's too low.", {"force": "up"}),
    ("Speed's a bit high.", {"velocity": "down"}),
    ("Spend more time near my wrist.", {"left wrist.velocity": "down"}),
    ("Take it easy on my elbow.", {"left elbow.force": "down"}),
])
def test_more_phrasings(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Careful, you'll hit the flowers.", {"flower vase.attract": "down"}),
    ("Don't touch the mug.", {"coffee mug.attract": "down"}),
    ("Move a little toward me.", {"shift.forward": "down"}),
    ("Go further away from me.", {"shift.forward": "up"}),
    ("Go back and forth faster.", {"velocity": "up"}),
])
def test_object_scene_phrasings(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("table-wiping", utterance)) == expected


def test_unnamed_distance_answers_the_question_or_asks() -> None:
    q = ("Something's wrong near the stove.",
         "global:\n    clarification: true\nWhat would you like me to change near the stove?")
    r = ask(KITCHEN, "It's too hot, keep your distance.", (q,), pending=q[1].split("\n")[-1])
    assert effects(r) == {"stove.attract": "down"}
    assert effects(ask(KITCHEN, "Keep your distance.")) == {"clarify": "yes"}
    r = ask(KITCHEN, "Nothing, never mind.", (q,), pending=q[1].split("\n")[-1])
    assert effects(r) == {} and not r.sentence


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Everything faster except near my wrist.", {"velocity": "up", "left wrist.velocity": "down"}),
    ("Faster, but not near my wrist.", {"velocity": "up", "left wrist.velocity": "down"}),
    ("Slower, except at the elbow.", {"velocity": "down", "left elbow.velocity": "up"}),
    ("Faster everywhere but my wrist.", {"velocity": "up", "left wrist.velocity": "down"}),
    ("Don't go near my wrist.", {"left wrist.attract": "down"}),
    ("Slower on my wrist and elbow.",
     {"left wrist.velocity": "down", "left elbow.velocity": "down"}),
    ("When you're at my wrist, slow down and ease up.",
     {"left wrist.velocity": "down", "left wrist.force": "down"}),
])
def test_exceptions_and_lists_of_places(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    ("scratching", "Better, but still a bit slow.", {"velocity": "up"}),
    ("bathing", "A bit rough.", {"force": "down"}),
    ("bathing", "Kind of fast.", {"velocity": "down"}),
    ("bathing", "Go a bit slow.", {"velocity": "down"}),
    ("scratching", "That feels better.", {}),
    ("bathing", "When you come in go slower and softer.",
     {"wp.velocity": "1,2,6,10,14", "wp.velocity.dir": "down", "wp.force": "1,2,6,10,14",
      "wp.force.dir": "down"}),
    ("feeding", "You move too quickly toward my face.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),
    ("feeding", "Give me more time at my mouth.", {"mouth.velocity": "down"}),
    ("feeding", "Too close to my nose.", {"mouth.attract": "down"}),
    ("bathing", "Move toward my elbow.", {"left elbow.attract": "up"}),
    ("bathing", "I said slower", {"velocity": "down"}),
    ("bathing", "Pause.", {"stop": "yes"}),
])
def test_descriptions_stages_and_more(scene: str, utterance: str,
                                      expected: dict[str, str]) -> None:
    assert effects(ask(scene, utterance)) == expected


def test_still_too_far_is_more_and_a_stage_can_be_added() -> None:
    closer = ("Closer to my mouth.", "mouth:\n    attract: 2.0\nI'll come closer to your mouth.")
    assert effects(ask("feeding", "Still too far.", (closer,))) == {"mouth.attract": "up"}
    way = ("Slower on the way to my mouth.",
           "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\nI'll go slower.")
    got = effects(ask("feeding", "And on the way back too.", (way,)))
    assert got == {"wp.velocity": "8,9,15,16,22,23", "wp.velocity.dir": "down"}


def test_double_or_halve_the_last_change() -> None:
    assert ask("bathing", "Double it.", (FASTER,)).modification.velocity == pytest.approx(2.0)
    assert 0.6 < ask("bathing", "Halve it.", (FASTER,)).modification.velocity < 0.8


@pytest.mark.parametrize(("utterance", "expected"), [
    ("The spoon hits my teeth.", {"mouth.attract": "down"}),
    # jabbing or ramming the spoon into the mouth is too much force there (five independent case
    # writers read it so), while hitting the teeth is being too close
    ("Don't ram the spoon into my mouth.", {"mouth.force": "down"}),
    ("Careful near my mouth, go slowly.", {"mouth.velocity": "down"}),
])
def test_feeding_contact_complaints(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("feeding", utterance)) == expected


def test_one_move_said_twice_counts_once() -> None:
    m = ask("scratching", "Please scratch higher, toward the elbow.").modification
    assert m.landmarks["left elbow"].attract == pytest.approx(2.0)


@pytest.mark.parametrize(("utterance", "metres"), [
    ("Move 3 centimetres to the left.", 0.03), ("Move 2 mm left.", 0.002),
    ("An inch to the right.", 0.0254), ("Half a centimetre lower.", 0.005),
    ("Move 20 cm right.", 0.05),  # one utterance moves at most 5 cm (the editor's d_max)
])
def test_a_said_distance_is_the_shift(utterance: str, metres: float) -> None:
    shift = ask("table-wiping", utterance).modification.shift
    assert len(shift) == 1 and abs(abs(next(iter(shift.values()))) - metres) < 1e-9


def test_repair_does_not_depend_on_the_hash_seed() -> None:
    """A scene word that ties with another ("tiles and": "tiles" or "tiled") is chosen the same
    way in every process: string hashing, which differs per process, must not decide it."""
    import os
    import subprocess
    import sys

    code = ("from bridge_hri.interpret.local.normalize import normalize; "
            "print(normalize('harder on the tiles and away from the tap', (), "
            "('tiled', 'tiles', 'tap', 'mixer', 'soap', 'dish')).text)")
    outs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={**os.environ, "PYTHONHASHSEED": str(seed)}, check=True).stdout
            for seed in range(6)}
    assert outs == {"harder on the tiles and away from the tap\n"}
