"""Phenomena found by reading the (demoted) heldout2 failures, each with phrasings of our own.

Stage phrases said as gerunds or with "first" / "your way", hedged fractions, reason clauses,
moves said as "too far" / "stop going so far", things said to someone else, "wipe over X",
and recognition damage to scene words. Expectations are on the modification's structure.
"""

from __future__ import annotations

import pytest

from test_local_generalise import effects
from test_local_helpers import ask

WHITEBOARD = "cases/heldout2/scenes/whiteboard.yaml"
SLOWER = ("Slower.", "global:\n    velocity: 1/2.0\nI'll go slower.")


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    # the approach, said as a gerund or "on your way to"
    ("scratching", "On your way to my arm, go slower", {"wp.velocity": "1,2"}),
    ("scratching", "Coming in toward me, slow down", {"wp.velocity": "1,2"}),
    ("table-wiping", "On your way to the table, slow down", {"wp.velocity": "1,2"}),
    # force said of the approach (in the air) is where it lands: the first contact waypoint
    ("scratching", "Moving toward my wrist, go gentler", {"wp.force": "3"}),
    # the retreat: "heading back", "after the <task>", "done and coming back"
    ("scratching", "Heading back, speed up", {"wp.velocity": "13,14"}),
    ("table-wiping", "when you're finished and coming back, faster please",
     {"wp.velocity": "21,22"}),
    ("scratching", "When you pull away after scratching, go slower.", {"wp.velocity": "13,14"}),
    # carrying the food to the person is the approach to the mouth
    ("feeding", "Go faster bringing the spoon to my mouth", {"wp.velocity": "5,6,12,13,19,20"}),
    ("feeding", "Be slower carrying it to me", {"wp.velocity": "5,6,12,13,19,20"}),
])
def test_stage_phrases(scene: str, utterance: str, expected: dict[str, str]) -> None:
    got = effects(ask(scene, utterance))
    assert {k: v for k, v in got.items() if not k.endswith(".dir")} == expected


def test_first_time_is_the_first_run_of_a_repeated_stage() -> None:
    got = effects(ask("feeding", "At the start, when you first go to the bowl, speed up"))
    assert got == {"wp.velocity": "1,2", "wp.velocity.dir": "up"}


@pytest.mark.parametrize("utterance", [
    "Coming over to my arm is too slow, speed that bit up",
    "On the way to me it's a bit fast, slow that part down",
])
def test_that_part_points_back_to_the_stage(utterance: str) -> None:
    got = effects(ask("scratching", utterance))
    assert set(got) == {"wp.velocity", "wp.velocity.dir"} and got["wp.velocity"] == "1,2"


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    ("feeding", "Slow down once you get near my mouth", {"mouth.velocity": "down"}),
    ("feeding", "Speed up when you're close to my mouth", {"mouth.velocity": "up"}),
    ("bathing", "when you're over by my elbow, press harder", {"left elbow.force": "up"}),
    ("bathing", "once you're up at my elbow, go faster", {"left elbow.velocity": "up"}),
])
def test_arriving_at_a_place_is_that_place(scene: str, utterance: str,
                                           expected: dict[str, str]) -> None:
    assert effects(ask(scene, utterance)) == expected


@pytest.mark.parametrize(("utterance", "quantity", "ratio"), [
    ("Cut the speed by about a third", "velocity", 1 / 1.5),
    ("Make it roughly a third faster", "velocity", 4 / 3),
    ("Ease off the pressure by around a half", "force", 0.5),
    ("slower by roughly half", "velocity", 0.5),
])
def test_hedged_fractions(utterance: str, quantity: str, ratio: float) -> None:
    m = ask("bathing", utterance).modification
    assert getattr(m, quantity) == pytest.approx(ratio, rel=0.02)
    other = "force" if quantity == "velocity" else "velocity"
    assert getattr(m, other) == 1.0


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Gentler near my elbow, it's a bit sore", {"left elbow.force": "down"}),
    ("Slow down around my wrist because it's sensitive", {"left wrist.velocity": "down"}),
    ("Less force at my wrist, it hurts", {"left wrist.force": "down"}),
])
def test_a_reason_clause_adds_no_change(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("You're going way too far up", {"left wrist.attract": "up"}),
    ("Stop moving so far toward my shoulder", {"left shoulder.attract": "down"}),
    ("Don't go up so far toward my elbow", {"left elbow.attract": "down"}),
    ("you keep going too far toward my shoulder", {"left shoulder.attract": "down"}),
])
def test_too_far_a_move_is_less_of_it(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize("utterance", [
    "Jenny, could you open the window?",
    "Mark, can you go slower?",
    "Sarah, turn the radio down please",
    "turn the lights down",
])
def test_said_to_someone_else_changes_nothing(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert r.modification.is_identity() and not r.clarification


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Ouch, that's too hard", {"force": "down"}),
    ("Ow, slower", {"velocity": "down"}),
    ("Fasta, please", {"velocity": "up"}),
    ("Elbow, gentler please", {"left elbow.force": "down"}),
])
def test_an_interjection_or_place_first_is_not_a_name(utterance: str,
                                                     expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize("utterance", ["Ditch that please", "Actually, scrap it.",
                                       "cancel what i just said"])
def test_scrap_that_undoes(utterance: str) -> None:
    r = ask("feeding", utterance, (SLOWER,))
    assert r.modification.velocity == pytest.approx(2.0)


@pytest.mark.parametrize(("scene", "utterance", "name"), [
    (WHITEBOARD, "Don't wipe across the photo", "photo"),
    (WHITEBOARD, "Avoid wiping over the calendar", "calendar"),
    ("table-wiping", "Don't wipe over the laptop", "laptop"),
    ("table-wiping", "don't go over the plate", "plate"),
])
def test_not_over_an_object_repels(scene: str, utterance: str, name: str) -> None:
    assert effects(ask(scene, utterance)) == {f"{name}.attract": "down"}


def test_wipe_over_an_object_attracts() -> None:
    assert effects(ask(WHITEBOARD, "wipe over the calendar")) == {"calendar.attract": "up"}


@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    (WHITEBOARD, "press harder on the bored", {"force": "up"}),
    (WHITEBOARD, "wipe the board more gently", {"force": "down"}),
    ("bathing", "too much precious on my wrist", {"left wrist.force": "down"}),
])
def test_recognition_damage_to_scene_and_quantity_words(scene: str, utterance: str,
                                                        expected: dict[str, str]) -> None:
    assert effects(ask(scene, utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("you're handling me roughly", {"force": "down"}),
    ("you are scrubbing me hard", {"force": "down"}),
    ("you are going slowly", {"velocity": "up"}),
])
def test_a_description_of_what_you_are_doing_is_a_complaint(utterance: str,
                                                            expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("You went too far down, go back up toward my elbow a bit", {"left elbow.attract": "up"}),
    ("go down a bit, closer to my wrist", {"left wrist.attract": "up"}),
    ("Could you maybe not go up as far", {"left wrist.attract": "up"}),
    ("don't go up toward my elbow", {"left elbow.attract": "down"}),
])
def test_a_named_target_says_where_a_move_goes(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


def test_a_grade_on_the_move_carries_to_its_target() -> None:
    m = ask("bathing", "go down a bit, closer to my wrist").modification
    assert 1.0 < m.landmarks["left wrist"].attract < 2.0


@pytest.mark.parametrize("utterance", [
    "On the way home, go slower",
    "When you're done wiping, go back faster",
    "when you're heading back to the start, speed up",
    "Going back home, slow down",
])
def test_going_home_is_the_retreat_and_back_is_not_a_shift(utterance: str) -> None:
    got = effects(ask("table-wiping", utterance))
    assert set(got) == {"wp.velocity", "wp.velocity.dir"} and got["wp.velocity"] == "21,22"


def test_go_back_alone_is_still_a_shift() -> None:
    assert effects(ask("table-wiping", "move back")) == {"shift.forward": "down"}


@pytest.mark.parametrize("utterance", ["Tell my daughter to slow down",
                                       "ask the nurse to be gentler",
                                       "Could you remind him to press harder"])
def test_a_request_passed_on_to_someone_else_changes_nothing(utterance: str) -> None:
    r = ask("feeding", utterance)
    assert r.modification.is_identity() and not r.clarification


@pytest.mark.parametrize(("utterance", "expected"), [
    ("tell the robot to slow down", {"velocity": "down"}),
    ("get closer to the bowl", {"bowl.attract": "up"}),
    ("Slow as you get near my face", {"mouth.velocity": "down"}),
])
def test_requests_to_the_robot_still_count(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("feeding", utterance)) == expected


def test_just_before_arriving_is_the_approach() -> None:
    got = effects(ask("feeding", "Just before you get to my mouth, go slower"))
    assert got == {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}


@pytest.mark.parametrize(("utterance", "quantity", "ratio"), [
    ("slow it down by two thirds", "velocity", 1 / 3),
    ("go a third as fast", "velocity", 1 / 3),
    ("press two thirds as hard", "force", 2 / 3),
    ("faster by two thirds", "velocity", 5 / 3),
])
def test_fractions_of_the_current_value(utterance: str, quantity: str, ratio: float) -> None:
    m = ask("bathing", utterance).modification
    assert getattr(m, quantity) == pytest.approx(ratio, rel=0.02)


@pytest.mark.parametrize("utterance", ["Oh wait, I didn't mean that", "that's not what I meant"])
def test_disowning_the_last_change_undoes_it(utterance: str) -> None:
    assert ask("feeding", utterance, (SLOWER,)).modification.velocity == pytest.approx(2.0)


@pytest.mark.parametrize("utterance", [
    "My grandson is coming over to visit",
    "I went up to London last week",
    "I feel a bit down today",
    "The nurse was rough with me yesterday",
    "Years ago my brother went too fast on his bike",
])
def test_stories_about_others_or_other_times_change_nothing(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert r.modification.is_identity() and not r.clarification


@pytest.mark.parametrize(("utterance", "expected"), [
    ("I want you lower", {"left wrist.attract": "up"}),
    ("I'd like it closer to my wrist", {"left wrist.attract": "up"}),
    ("You were too rough yesterday", {"force": "down"}),
    ("we should go up a bit", {"left shoulder.attract": "up"}),
])
def test_requests_said_with_i_or_we_still_count(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("While you're wiping, press harder", "up"),
    ("as you are scrubbing, go gentler", "down"),
])
def test_a_when_clause_is_not_a_complaint(utterance: str, expected: str) -> None:
    assert effects(ask("table-wiping", utterance))["wp.force.dir"] == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("As you finish up, slow down", {"wp.velocity": "21,22", "wp.velocity.dir": "down"}),
    ("Right at the beginning, go faster", {"wp.velocity": "1,2", "wp.velocity.dir": "up"}),
    ("Right, slower", {"velocity": "down"}),
    ("right a bit", {"shift.left": "down"}),
])
def test_finish_up_and_right_at_are_not_moves(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("table-wiping", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Pulling away from my mouth, slower please", "8,9,15,16,22,23"),
    ("Taking the spoon away from my mouth, be slower", "8,9,15,16,22,23"),
    ("Leaving my mouth, go slower", "8,9,15,16,22,23"),
    ("leaving the bowl, faster", "5,6,12,13,19,20"),
])
def test_a_gerund_retreat_leads_the_change(utterance: str, expected: str) -> None:
    got = effects(ask("feeding", utterance))
    assert set(got) == {"wp.velocity", "wp.velocity.dir"} and got["wp.velocity"] == expected


def test_a_retreat_from_a_place_without_one_is_the_tasks_retreat() -> None:
    got = effects(ask("bathing", "moving away from my wrist, go slower"))
    assert got == {"wp.velocity": "5,9,13,17,18,19", "wp.velocity.dir": "down"}


@pytest.mark.parametrize("utterance", ["move away from my mouth", "moving away from my mouth"])
def test_moving_away_alone_is_still_a_repel(utterance: str) -> None:
    assert effects(ask("feeding", utterance)) == {"mouth.attract": "down"}


@pytest.mark.parametrize(("utterance", "name"), [
    ("Leave the photo alone", "photo"),
    ("Go round the photo", "photo"),
    ("Skip the sticky note", "sticky note"),
    ("Miss out the calendar", "calendar"),
    ("Don't rub out my sticky note", "sticky note"),
    ("Don't smudge the calendar", "calendar"),
    ("don't erase the sticky note", "sticky note"),
])
def test_ways_of_saying_keep_off_an_object(utterance: str, name: str) -> None:
    assert effects(ask(WHITEBOARD, utterance)) == {f"{name}.attract": "down"}


def test_skip_a_body_part_and_missing_someone() -> None:
    assert effects(ask("bathing", "skip my elbow")) == {"left elbow.attract": "down"}
    assert ask("bathing", "I miss my wife").modification.is_identity()


@pytest.mark.parametrize(("utterance", "expected"), [
    ("too much precious near the vase", {"flower vase.force": "down"}),
    ("less precious please", {"force": "down"}),
])
def test_precious_is_pressure_where_a_quantity_goes(utterance: str,
                                                    expected: dict[str, str]) -> None:
    assert effects(ask("table-wiping", utterance)) == expected


@pytest.mark.parametrize("utterance", ["the vase is precious to me",
                                       "careful of the vase, it's precious"])
def test_precious_as_itself_changes_nothing(utterance: str) -> None:
    assert ask("table-wiping", utterance).modification.quantities() == set()


def test_opposite_changes_at_two_stages_stay_apart() -> None:
    got = effects(ask("table-wiping", "Quicker coming over and slower going back"))
    m = ask("table-wiping", "Quicker coming over and slower going back").modification
    assert got["wp.velocity"] == "1,2,21,22"
    assert m.waypoints[1].velocity > 1.0 > m.waypoints[21].velocity


def test_a_bare_change_does_not_take_a_later_place_for_the_same_quantity() -> None:
    m = ask("feeding", "Scoop slower and hurry up getting it to my mouth").modification
    # scooping happens at the bowl: slower there, faster on the way to the mouth
    assert m.landmarks["bowl"].velocity < 1.0 and all(w.velocity > 1.0
                                                      for w in m.waypoints.values())


@pytest.mark.parametrize("utterance", ["faster coming over", "Be quicker bringing it over"])
def test_coming_over_is_the_approach(utterance: str) -> None:
    got = effects(ask("table-wiping", utterance))
    assert got == {"wp.velocity": "1,2", "wp.velocity.dir": "up"}


def test_a_change_with_its_own_activity_keeps_it() -> None:
    got = effects(ask("feeding", "Be gentler scooping and faster bringing it over"))
    assert got["bowl.force"] == "down" and got["wp.velocity.dir"] == "up"


@pytest.mark.parametrize("utterance", ["No faster than this", "no faster please",
                                       "not any harder than now", "no more pressure",
                                       "no slower"])
def test_no_more_than_this_changes_nothing(utterance: str) -> None:
    assert ask("bathing", utterance).modification.quantities() == set()


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Neither faster nor slower, just lighter", {"force": "down"}),
    ("No, faster", {"velocity": "up"}),
    ("not so much pressure on my wrist", {"left wrist.force": "down"}),
    ("not as much force near my elbow", {"left elbow.force": "down"}),
])
def test_neither_nor_and_not_so_much(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Less time on my elbow", {"left elbow.velocity": "up"}),
    ("a bit less time at my wrist", {"left wrist.velocity": "up"}),
    ("don't stay so long on my elbow", {"left elbow.velocity": "up"}),
])
def test_less_time_at_a_place_is_faster_there(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "key", "wps", "direction"), [
    ("The part where you leave is too fast", "wp.velocity", "13,14", "down"),
    ("The way back is rushed", "wp.velocity", "13,14", "down"),
    ("the start is too slow", "wp.velocity", "1,2", "up"),
    ("The end part is too rough", "wp.force", "12", "down"),  # the end lifts off from 12
    ("The approach is too slow, go faster", "wp.velocity", "1,2", "up"),
    ("The bit where you come toward me is slow, speed it up", "wp.velocity", "1,2", "up"),
])
def test_a_stage_named_as_a_thing(utterance: str, key: str, wps: str, direction: str) -> None:
    got = effects(ask("scratching", utterance))
    assert got == {key: wps, f"{key}.dir": direction}


@pytest.mark.parametrize("utterance", ["Skip lunch today", "Are you coming over?",
                                       "Leaving so soon?", "The way back was lovely",
                                       "That part was nice"])
def test_new_stage_and_keep_off_words_alone_change_nothing(utterance: str) -> None:
    assert ask("feeding", utterance).modification.quantities() == set()


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Don't dust over the clock", {"clock.attract": "down"}),
    ("dust around the books", {"books.attract": "down"}),
    ("dust near the books", {"books.attract": "up"}),
])
def test_task_verbs_of_object_scenes(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("cases/scenes/bookshelf.yaml", utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Buddy, go slower", {"velocity": "down"}),
    ("Love, a bit gentler", {"force": "down"}),
])
def test_a_generic_term_of_address_is_not_someone_else(utterance: str,
                                                      expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


@pytest.mark.parametrize(("utterance", "ratio"), [
    ("slow down a third", 1 / 1.5),
    ("reduce the speed by one third", 1 / 1.5),
    ("speed up by about a quarter", 1.25),
])
def test_a_fraction_without_by_or_with_one(utterance: str, ratio: float) -> None:
    assert ask("bathing", utterance).modification.velocity == pytest.approx(ratio, rel=0.02)
