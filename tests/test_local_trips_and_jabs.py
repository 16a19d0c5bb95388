"""Phenomena of the demoted heldout3-heldout10 failures, each with phrasings of our own.

The trip back to the bowl, the lead-in, "the very start", jabbing a tool into a place, "ever so",
"-ly" complaints, "too much" after a change, corrections that keep the last place, and compound
body landmark names. Expectations are on the modification's structure.
"""

from __future__ import annotations

import pytest

from bridge_hri.editing import edit
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context, Exchange
from bridge_hri.interpret.local import LocalInterpreter
from bridge_hri.landmarks import OPPOSITE
from test_local_generalise import effects
from test_local_helpers import ask

UPPER_BACK = "cases/dev3/scenes/upper-back.yaml"


def check_effects(scene: str, utterance: str, expected: dict[str, str]) -> None:
    """``effects`` equal ``expected``; {"shift": d} checks a shift that way (it may be stored as
    its opposite, negative); {"clarify": "yes"} checks that the reply asks."""
    if "clarify" in expected:
        assert ask(scene, utterance).modification.clarification
        return
    if "shift" in expected:
        shift = ask(scene, utterance).modification.shift
        d = expected["shift"]
        assert shift.get(d, 0.0) > 0 or shift.get(OPPOSITE[d], 0.0) < 0, shift
        return
    assert effects(ask(scene, utterance)) == expected


BACK_TRIP = "8,9,15,16,22,23"  # feeding: every trip back from the mouth, the last one included


@pytest.mark.parametrize("utterance", [
    "Speed up going back to the bowl.",
    "Faster when you head back to the bowl.",
    "Whisk the spoon back to the bowl quicker.",
    "On the trip back to the bowl you can go faster.",
])
def test_back_to_the_bowl_is_the_trip_back_from_the_mouth(utterance: str) -> None:
    assert effects(ask("feeding", utterance)) == {"wp.velocity": BACK_TRIP,
                                                  "wp.velocity.dir": "up"}


@pytest.mark.parametrize("utterance", ["Slower at the start.", "Slower at the very start.",
                                       "The first time you come in, go slower."])
def test_the_start_is_the_lead_in_before_the_bowl(utterance: str) -> None:
    reply = ask("feeding", utterance)
    assert effects(reply) == {"wp.velocity": "1,2", "wp.velocity.dir": "down"}
    assert reply.modification.waypoints[1].velocity == pytest.approx(0.5)  # "very" is no grade


PUSHING_A_TOOL_INTO_A_PLACE_IS_FORCE_THERE = [
    ("feeding", "Stop jabbing the spoon into my mouth.", {"mouth.force": "down"}),
    ("feeding", "You keep prodding the spoon against my lip, gentler.", {"mouth.force": "down"}),
    ("feeding", "Press the spoon against my lips a little less.", {"mouth.force": "down"}),
    ("bathing", "Quit scrubbing away so hard at my wrist.", {"left wrist.force": "down"}),
    # hitting or bumping is still being too close
    ("feeding", "You keep bumping my lip.", {"mouth.attract": "down"}),
]


def test_the_other_change_keeps_its_own_place() -> None:
    got = effects(ask("feeding", "Slow down and stop jabbing the spoon into my lips."))
    assert got == {"velocity": "down", "mouth.force": "down"}


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Be ever so light on my wrist.", {"left wrist.force": "down"}),
    ("This is painfully slow.", {"velocity": "up"}),
    ("Gentler on my wrist, it's tender since the operation.", {"left wrist.force": "down"}),
])
def test_ever_so_and_ly_adverbs(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask("bathing", utterance)) == expected


HARDER = ("Press harder.", "global:\n    force: 2.0\nI'll press harder.")
LIGHTER = ("Lighter.", "global:\n    force: 1/2.0\nI'll be gentler.")
FASTER = ("Faster.", "global:\n    velocity: 2.0\nI'll go faster.")
WRIST_HARDER = ("Harder on my wrist.", "left wrist:\n    force: 2.0\nI'll press harder there.")


@pytest.mark.parametrize(("utterance", "before", "quantity", "low", "high"), [
    ("Too much, bring it down a touch.", HARDER, "force", 0.6, 0.99),
    ("Ooh, too much, back off a little.", HARDER, "force", 0.6, 0.99),
    ("That's a bit much, ease off slightly.", FASTER, "velocity", 0.6, 0.99),
    ("Still too much, drop it again.", LIGHTER, "force", 0.2, 0.55),
])
def test_too_much_after_a_change_takes_it_back(utterance: str, before: tuple[str, str],
                                               quantity: str, low: float, high: float) -> None:
    mod = ask("bathing", utterance, (before,)).modification
    assert low <= getattr(mod, quantity) <= high
    assert not mod.landmarks


def test_a_correction_without_a_place_keeps_the_last_place() -> None:
    got = effects(ask("bathing", "The other way, softer.", (WRIST_HARDER,)))
    assert got == {"left wrist.force": "down"}


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Lighter on my neck.", {"nape of neck.force": "down"}),
    ("Slower over my shoulder blade.", {"left shoulder blade.velocity": "down"}),
    ("Firmer on the left shoulder blade, softer on the right one.",
     {"left shoulder blade.force": "up", "right shoulder blade.force": "down"}),
])
def test_compound_body_landmark_names(utterance: str, expected: dict[str, str]) -> None:
    assert effects(ask(UPPER_BACK, utterance)) == expected


@pytest.mark.parametrize(("utterance", "expected"), [
    ("Softer on the back of my neck.", {"nape of neck.force": "down"}),
    ("gentler on the back of my neg", {"nape of neck.force": "down"}),  # heard for "neck"
    ("Faster at the bottom of my back.", {"small of back.velocity": "up"}),
])
def test_the_back_of_the_neck_and_the_bottom_of_the_back(utterance: str,
                                                          expected: dict[str, str]) -> None:
    assert effects(ask(UPPER_BACK, utterance)) == expected


STROKES_SPLIT_WORDS_AND_CAREFUL_STAGES = [
    ("bathing", "A little slower down my arm.", {"velocity": "down"}),  # the stroke, no move
    ("bathing", "Move down my arm a bit.", {"left wrist.attract": "up"}),  # a move
    ("bathing", "jen taller on my elbow", {"left elbow.force": "down"}),  # a split word
    ("table-wiping", "keep a way from the laptop", {"laptop.attract": "down"}),
    ("bathing", "Careful when you come away, there's no hurry.",
     {"wp.velocity": "5,9,13,17,18,19", "wp.velocity.dir": "down"}),
]


@pytest.mark.parametrize("utterance", ["It doesn't sit right with me.",
                                       "Hmm, that does not sit well."])
def test_not_sitting_right_is_asked_about(utterance: str) -> None:
    assert ask("bathing", utterance).modification.clarification


def test_a_described_manner_is_a_reason_not_a_change() -> None:
    got = effects(ask("bathing", "Lighter at my elbow, it marks easily."))
    assert got == {"left elbow.force": "down"}


REASONS_THERE_TASKS_ARRIVALS_AND_THE_WORK_ITSELF = [
    # what some other thing does is a reason, not a stage ("isn't coming up")
    ("bathing", "Press harder, the soap isn't coming off.", {"force": "up"}),
    # "... and slower there": there is the place the move went to
    ("table-wiping", "Move nearer the plate and be gentler there.",
     {"plate.attract": "up", "plate.force": "down"}),
    # a task that is not the motion changes nothing
    ("feeding", "Put some more gravy on the spoon.", {}),
    # "when you get over to my elbow" says where, not a move toward it
    ("bathing", "Go gentler when you get over to my elbow.", {"left elbow.force": "down"}),
    ("scratching", "Just the scratching part a bit slower.",
     {"wp.velocity": "3,4,5,6,7,8,9,10,11,12", "wp.velocity.dir": "down"}),
]


def test_a_height_with_a_distance_is_the_frames_up() -> None:
    mod = ask("bathing", "About 2 cm higher, please.").modification
    assert mod.shift and mod.shift.get("up") == pytest.approx(0.02)


def test_mostly_somewhere_adds_the_last_change_there() -> None:
    before = ("It's too hard.", "global:\n    force: 1/2.0\nI'll use less pressure.")
    got = effects(ask("table-wiping", "Mostly near the laptop.", (before,)))
    assert got == {"laptop.force": "down"}


HAND = "cases/dev4/scenes/hand-massage.yaml"
SOCK = "cases/dev4/scenes/sock-on.yaml"
SINK = "cases/dev4/scenes/sink-surround.yaml"
TV = "cases/dev4/scenes/tv-unit-dusting.yaml"


ROUND_NINE_DEV4_PHENOMENA = [
    # said and corrected in one breath: the correction wins
    ("bathing", "Slower, no, sorry, I mean faster.", {"velocity": "up"}),
    (SINK, "Slower by the mixer tap, no, sorry, the nail brush.", {"nail brush.velocity": "down"}),
    (HAND, "A bit to my right, no, my left.", {"shift": "left"}),
    # a landmark's own word before its group; sides said inside a name
    (HAND, "Gentler on my thumb.", {"right thumb.force": "down"}),
    (HAND, "Slower round my fingers.", {"right fingertips.velocity": "down"}),
    (HAND, "Softer near my elbow.", {"inside of the right elbow.force": "down"}),
    (SOCK, "Lighter on the top of my foot.", {"top of the left foot.force": "down"}),
    # object names: a word of the name's synonyms, the head of a two-word name
    (TV, "Keep away from the speaker bar.", {"sound bar.attract": "down"}),
    (TV, "Closer to the clicker.", {"remote control.attract": "up"}),
    # "towards the wall" on a worktop is the frame's forward; drifting off one way is a complaint
    (SINK, "Go a little further towards the wall.", {"shift": "forward"}),
    (HAND, "You keep drifting to the left.", {"shift": "right"}),
    # "so" before a verb or a comparative is "therefore"; "lean on it" presses
    (TV, "The photo frame is dusty, so lean on it a bit more there.",
     {"photo frame.force": "up"}),
]


@pytest.mark.parametrize("utterance", ["stop stop hang on", "Stop, wait a second."])
def test_a_stop_followed_by_hang_on_stops(utterance: str) -> None:
    assert ask("bathing", utterance).modification.stop


def test_too_slow_now_somewhere_in_between_takes_the_last_change_partly_back() -> None:
    slower = ("Slow down.", "global:\n    velocity: 1/2.0\nI'll slow down.")
    v = ask("bathing", "That's too slow now, somewhere in between.", (slower,)).modification
    assert 1.1 < v.velocity < 1.8


def test_i_meant_the_other_side_moves_the_last_change() -> None:
    left = ("Gentler on my left wrist.", "left wrist:\n    force: 1/2.0\nI'll be gentler there.")
    mod = ask("feeding", "Sorry, I meant my right one.", (left,)).modification
    assert mod.landmarks["right wrist"].force == pytest.approx(0.5)
    assert mod.landmarks["left wrist"].force == pytest.approx(2.0)  # the left taken back


HAIR = "cases/dev5/scenes/brushing-long-hair.yaml"
TOWEL = "cases/dev5/scenes/towel-drying-right-arm.yaml"
TRAY = "cases/dev5/scenes/wheelchair-lap-tray.yaml"


ROUND_NINE_DEV5_PHENOMENA = [
    # a bare "up" / "down" that belongs to another verb moves nothing
    ("feeding", "Could you chop the meat up smaller?", {}),
    ("feeding", "Some gravy has run down my chin.", {}),
    ("bathing", "Move it up a bit.", {"left shoulder.attract": "up"}),
    # more time at a place is slower there ("stop at" is no negation)
    ("feeding", "Stay at the bowl a little longer.", {"bowl.velocity": "down"}),
    # a correction of the quantity itself
    ("bathing", "Quicker, actually no, forget the speed, just softer.", {"force": "down"}),
    ("bathing", "Go easy, slower I mean.", {"velocity": "down"}),
    ("bathing", "Faster, but don't press any harder than you are.", {"velocity": "up"}),
    # "under my arm" is the armpit; "keep out of" repels
    (TOWEL, "Keep out of my armpit.", {"right armpit.attract": "down"}),
    (TOWEL, "Gentler under my arm.", {"right armpit.force": "down"}),
    # idioms for too slow; a timid scratch
    (HAIR, "This is like watching paint dry.", {"velocity": "up"}),
    ("scratching", "Don't be so timid, give it a proper scratch.", {"force": "up"}),
    # a synonym of one word of the name
    (TRAY, "Stay clear of the controller.", {"joystick.attract": "down"}),
]


@pytest.mark.parametrize("utterance", ["Ooh, that's an odd feeling.",
                                       "It's just, I don't know, funny."])
def test_odd_feelings_are_asked_about(utterance: str) -> None:
    assert ask("bathing", utterance).modification.clarification


def test_three_quarters_of_the_speed() -> None:
    v = ask(TRAY, "About three quarters of the speed, please.").modification.velocity
    assert v == pytest.approx(0.75)


ROUND_NINE_DEV5_SECOND_BATCH = [
    # a discourse word before a comma is no name of someone else in the room
    ("bathing", "Honestly, too slow.", {"velocity": "up"}),
    ("bathing", "Oof, lighter on my wrist.", {"left wrist.force": "down"}),
    # "stop yanking", "tugging at": force, said as a complaint
    (HAIR, "Stop yanking my hair about.", {"force": "down"}),
    (HAIR, "It's tugging at the back of my head.", {"back of the head.force": "down"}),
    # where the places worked on are mostly not a limb, up and down are the frame's
    (HAIR, "A bit lower down, please.", {"shift": "down"}),
]


ELBOWS = "cases/heldout12/scenes/elbow-cream.yaml"


ROUND_NINE_HELDOUT11_12_PHENOMENA = [
    ("bathing", "Could you halve the pressure you're using?", {"force": "down"}),
    ("bathing", "You're going at a right old lick.", {"velocity": "down"}),
    ("bathing", "Stop scrubbing like you're scouring a pot.", {"force": "down"}),
    ("bathing", "That's rubbing a bit hard.", {"force": "down"}),
    ("bathing", "Can you do it in half the time?", {"velocity": "up"}),
    ("feeding", "Dig a bit deeper into the bowl.", {"bowl.attract": "up"}),
    ("feeding", "I think I'm coming down with a cold.", {}),
    ("bathing", "Owww, not so hard on my wrist.", {"left wrist.force": "down"}),
    # "while you're at it" is no "at it" that points back to a place
    ("bathing", "Move toward my elbow and go a little faster while you're at it.",
     {"left elbow.attract": "up", "velocity": "up"}),
]


def test_too_slow_now_after_a_change_at_a_place_stays_there() -> None:
    slower = ("Slower on my wrists.",
              "left wrist:\n    velocity: 1/2.0\nright wrist:\n    velocity: 1/2.0\n"
              "I'll slow down.")
    reply = ask(ELBOWS, "That's too slow now, a bit faster.", (slower,))
    assert effects(reply) == {"left wrist.velocity": "up", "right wrist.velocity": "up"}
    assert "wrists" in reply.sentence


CABINET = "cases/heldout13/scenes/bedside-cabinet.yaml"
BASIN = "cases/heldout13/scenes/foot-basin.yaml"


ROUND_NINE_HELDOUT13_PHENOMENA = [
    (CABINET, "Keep away from the pillbox.", {"pill box.attract": "down"}),  # a name run together
    (CABINET, "Gentler round my pills.", {"pill box.force": "down"}),  # a synonym of one word
    (BASIN, "Stay off the edge of the basin.", {"basin rim.attract": "down"}),
    ("feeding", "It feels awkward at my mouth.", {"clarify": "yes"}),
    ("bathing", "Did I lock the back door?", {}),
]


def test_going_back_to_how_fast_it_was_undoes() -> None:
    slower = ("Slow down a lot.", "global:\n    velocity: 1/3.0\nI'll go much slower.")
    v = ask("scratching", "Go back to how fast you were before.", (slower,)).modification.velocity
    assert v == pytest.approx(3.0)


def test_the_same_on_the_other_side() -> None:
    right = ("Press harder on my right foot.", "right foot:\n    force: 2.0\nI'll press harder.")
    got = effects(ask(BASIN, "Now do the same on the left.", (right,)))
    assert got == {"left foot.force": "up"}


CHEST = "cases/heldout14/scenes/chest-wipe.yaml"
DINING = "cases/heldout14/scenes/dining-table.yaml"


ROUND_NINE_HELDOUT14_PHENOMENA = [
    ("bathing", "Ooh, is that the milkman at the gate?", {}),  # a question about someone else
    (CHEST, "You're racing across my chest, slow down.", {"velocity": "down"}),  # the task itself
    (DINING, "Wipe a bit more to the lift.", {"shift": "left"}),  # heard for "left"
    (DINING, "Come more my way.", {"shift": "back"}),  # toward the speaker
    (DINING, "Could you stack the bowls into the dishwasher?", {}),  # a task, not the motion
    # a complaint, then a graded request: the request says how much
    ("bathing", "You're going really slowly, speed up just a little.", {"velocity": "up"}),
]


def test_the_later_graded_request_sets_the_amount() -> None:
    v = ask("bathing", "You're going super slow, speed it up a little.").modification.velocity
    assert 1.05 < v < 1.6


RUB = "cases/heldout15/scenes/neck-shoulder-rub.yaml"
COFFEE = "cases/heldout15/scenes/coffee-table.yaml"


ROUND_NINE_HELDOUT15_PHENOMENA = [
    (RUB, "Really work it into my right shoulder.", {"right shoulder.force": "up"}),
    (RUB, "Softer on the neck but keep the shoulders firm.", {"back of neck.force": "down"}),
    (RUB, "Slow down as you come at me.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    ("feeding", "Nip back to the bowl a bit quicker.", {"wp.velocity": BACK_TRIP,
                                                        "wp.velocity.dir": "up"}),
    (COFFEE, "Can you stop dragging your feet?", {"velocity": "up"}),
    (COFFEE, "Give the fruit bowl a wide berth.", {"fruit bowl.attract": "down"}),
    ("bathing", "Nah, that's not hitting the spot.", {"clarify": "yes"}),
]


def test_which_one_after_a_sore_place_is_gentler_there() -> None:
    sore = ("My shoulder's a bit tender.",
            "global:\n    clarification: true\n"
            "What would you like me to change about your shoulder?")
    got = effects(ask(RUB, "The left one.", (sore,),
                      pending="What would you like me to change about your shoulder?"))
    assert got == {"left shoulder.force": "down"}


SEWING = "cases/heldout17/scenes/sewing-table.yaml"
LOW_BACK = "cases/heldout17/scenes/lowback-rub.yaml"
THIGHS = "cases/heldout17/scenes/thigh-knead.yaml"
ROUND_TEN_HELDOUT17_PHENOMENA = [
    # "the back edge" of a worktop is its far side: forward, as "further forward" said first
    (SEWING, "Carry on further forward, over towards the back edge.", {"shift": "forward"}),
    # whizzing back out is the speed of the way out; "all finished" is that stage
    (SEWING, "When you're all finished, zip straight back out.",
     {"wp.velocity": "24,25", "wp.velocity.dir": "up"}),
    # a two-word name through its synonyms, kept clear of
    (SEWING, "Keep the cotton well clear.", {"thread spools.attract": "down"}),
    # a move, then how it touches as the reason: only the move
    (SEWING, "Drop down a touch, you're only just touching it.", {"shift": "down"}),
    # "mind X" before a change at X is where the change goes, not a second move
    (SEWING, "Watch the scissors, slower by the scissors.", {"fabric scissors.velocity": "down"}),
    ("bathing", "Mind my wrist, gentler there.", {"left wrist.force": "down"}),
    # a percentage taken off a quantity
    (LOW_BACK, "Shave ten percent off the speed.", {"velocity": "down"}),
    # up on a low-back rub with hips: up the back (the frame's up), not toward the hips
    (LOW_BACK, "Bit higher up, please.", {"shift": "up"}),
    # recogniser homophones: "rite hip", "a little like her"
    (LOW_BACK, "Quicker on the rite hip.", {"right hip.velocity": "up"}),
    ("bathing", "a little like her near the elbow", {"left elbow.force": "down"}),
    # an adjective before a body part is not a place of its own
    (THIGHS, "Softer on the poor knee.", {"right knee.force": "down"}),
    # "just below the knee" with a force word: where, not a move
    (THIGHS, "Firmer just below the knee, please.", {"right knee.force": "up"}),
    # "it's the X-ing I want slow" keeps the work as it is
    ("bathing", "Faster coming in, it's the washing I want slow.",
     {"wp.velocity": "1,2,6,10,14", "wp.velocity.dir": "up"}),
]


def test_stop_worrying_is_not_a_stop() -> None:
    assert effects(ask(LOW_BACK, "You can stop fretting, it's fine.")) == {}


CARDIGAN = "cases/heldout18/scenes/cardigan.yaml"
TUMMY = "cases/heldout18/scenes/tummy-massage.yaml"
ROUND_TWELVE_HELDOUT18_PHENOMENA = [
    # tugging or dragging at a place is force there, not speed
    (CARDIGAN, "Watch my wrist, stop tugging at it.", {"right wrist.force": "down"}),
    # "too far to my left" is a move the other way
    (CARDIGAN, "You've gone too far to my left, bit more to the right.", {"shift": "right"}),
    # "while you're really <doing it>" is the contact
    (CARDIGAN, "When you're really pulling it through, go slower.",
     {"wp.velocity": "3,4,5,6,7,8,9,10,11", "wp.velocity.dir": "down"}),
    # "higher off my shoulder" in a frame is the frame's up, not away from the shoulder
    (CARDIGAN, "Lift it a touch higher off my shoulder and push harder.",
     {"force": "up", "shift.up": "up"}),
    # doing something up is not a move; a name after "Right," is someone else
    (CARDIGAN, "Do your zip up later.", {}),
    (CARDIGAN, "Right, Pauline, the kettle's on.", {}),
    # "mind X" then a bare change: the change at X
    (TUMMY, "mind my belly button, a bit softer", {"belly button.force": "down"}),
    (TUMMY, "mind my belly button and go slower", {"belly button.velocity": "down"}),
    # belly button, navel and rib cage are body places; "lift hip" is heard for "left hip"
    (TUMMY, "gentler round the navel", {"belly button.force": "down"}),
    (TUMMY, "softer near the rib cage", {"ribs.force": "down"}),
    (TUMMY, "slower by my lift hip", {"left hip.velocity": "down"}),
    # how the person feels is not a speed; reassurance is not a stop
    (TUMMY, "I'm feeling rather sluggish today.", {}),
    (TUMMY, "You can stop fussing over me, I'm fine.", {}),
    # "sluggish" asks for more speed, even as a complaint
    ("scratching", "It's very sluggish.", {"velocity": "up"}),
    # "no need to ... quite so hard" is less
    ("scratching", "there's no need to dig in quite so hard", {"force": "down"}),
    ("scratching", "go on, a little sofa", {"force": "down"}),
    # racing off is the speed of the way out
    ("scratching", "Don't race off afterwards.", {"wp.velocity": "13,14",
                                                 "wp.velocity.dir": "down"}),
    # "the picture above the fireplace" says which thing, not a move
    ("table-wiping", "Give the picture above the radiator a wipe later.", {}),
]


def test_back_how_it_was_at_the_start_undoes_every_change() -> None:
    first = ("Go slower.", "global:\n    velocity: 1/2.0\nI'm slowing down.")
    second = ("Slower again.", "global:\n    velocity: 1/1.5\nEven slower.")
    reply = ask("bathing", "Put it all back the way it was to begin with.", (first, second))
    assert reply.modification.velocity == pytest.approx(3.0)


SHAMPOO = "cases/heldout19/scenes/b-shampoo.yaml"
TROLLEY = "cases/heldout19/scenes/tea-trolley.yaml"
BOOKCASE = "cases/heldout19/scenes/bookcase-dusting.yaml"
TROUSERS = "cases/heldout19/scenes/b-trousers.yaml"
ROUND_THIRTEEN_HELDOUT19_PHENOMENA = [
    # "the top" and "the back" where the scene has the top and back of the head
    (SHAMPOO, "Be gentler along the top.", {"top of the head.force": "down"}),
    (SHAMPOO, "Firmer round the back, please.", {"back of the head.force": "up"}),
    # "year" heard for "ear"; the head is every place of a head wash
    (SHAMPOO, "Mind my right year.", {"right ear.attract": "down"}),
    (SHAMPOO, "You're rubbing too hard on my head.", {"force": "down"}),
    # carrying it in to someone, coming at a thing: the approach
    (SHAMPOO, "Carry it in to her more slowly.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    # "can" is a modal, not a tin; leaning on the thing worked on is force
    (TROLLEY, "Could you go three times quicker?", {"velocity": "up"}),
    (TROLLEY, "Ease off leaning on it, the castors squeak.", {"force": "down"}),
    # "a bit of a rush" is too fast
    (TROLLEY, "It's all a bit of a rush, this.", {"velocity": "down"}),
    # creeping about by a thing: too slow there
    (BOOKCASE, "Quit creeping about by the candlestick.", {"brass candlestick.velocity": "up"}),
    # a story about a thing in the scene asks nothing
    (BOOKCASE, "That candlestick was my mother's, you know.", {}),
    # "the back of the shelf" is its far side, forward
    (BOOKCASE, "Push on a bit more towards the back of the shelf.", {"shift": "forward"}),
    (BOOKCASE, "Nudge over to the write a little.", {"shift": "right"}),
    # nipping back to the start is the speed of the way back
    (BOOKCASE, "When you've finished the shelf, nip back to where you started.",
     {"wp.velocity": "17,18", "wp.velocity.dir": "up"}),
    # "when the spoon's nearly at my mouth" is where, and "is right at" is no satisfied remark
    ("feeding", "Slow right down when the spoon's nearly at my mouth.", {"mouth.velocity": "down"}),
    # pushing a tool in too far is too close, not too hard
    ("feeding", "Don't push the spoon in so far.", {"mouth.attract": "down"}),
    # scraping the material along a place so hard is force there
    (TROUSERS, "You're scraping the fabric along my shin ever so hard.",
     {"right ankle.force": "down", "right knee.force": "down"}),
    # "please" then a reason: the request stays global
    (TROUSERS, "a bit slower please my hip is stiff today", {"velocity": "down"}),
]


def test_the_same_on_the_other_side_after_a_move_away() -> None:
    first = ("Keep clear of my left ear.", "left ear:\n    attract: 1/2.0\nI'll keep clear.")
    got = effects(ask(SHAMPOO, "Same again on the other side.", (first,)))
    assert got == {"right ear.attract": "down"}


BENCH = "cases/heldout16/scenes/garden-bench.yaml"
LAB = "cases/heldout12/scenes/labbench.yaml"
PATIO = "cases/heldout12/scenes/patiotable.yaml"
TV_UNIT = "cases/dev4/scenes/tv-unit-dusting.yaml"
ROUND_FOURTEEN_OLDER_SETS_PHENOMENA = [
    # in an object scene a body word is the thing's part ("the arm of the bench", "the foot of
    # the microscope"), and the sentence names the thing
    (BENCH, "Stay closer to the arm of the bench.", {"armrest.attract": "up"}),
    (LAB, "Work in tighter round the foot of the microscope.", {"microscope.attract": "up"}),
    (BENCH, "Get a wriggle on, love.", {"velocity": "up"}),
    (LAB, "Press down firmly by the pipettes.", {"pipette rack.force": "up"}),
    # making some other thing stronger is not for the motion; a dislike in life is small talk
    (LAB, "Could you make the coffee a bit stronger?", {}),
    (LAB, "Gosh, I do miss the old lab.", {}),
    # a dislike of what the robot does is asked about
    ("bathing", "I can't stand it when you do that.", {"clarify": "yes"}),
    # easy in the air is slowly; "your spot" is the robot's, so the way back to it
    (PATIO, "On your way back to your spot, go easy.",
     {"wp.velocity": "23,24", "wp.velocity.dir": "down"}),
    # "ease off" after "going too fast" is the same slowing down
    ("bathing", "You're going at it like a bull in a china shop, ease off.", {"velocity": "down"}),
    # scraping a thing too hard is force there; the way back to the bowl is the trip back
    ("feeding", "You're scraping the bowl too hard.", {"bowl.force": "down"}),
    ("feeding", "Once I've swallowed, head back to the bowl quicker.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    # the coming and going is one stage, and "takes forever" is too slow
    (TV_UNIT, "All that coming and going takes forever.",
     {"wp.velocity": "1,2,17,18", "wp.velocity.dir": "up"}),
]


HANDS = "cases/heldout20/scenes/hand-washing.yaml"
SIDE = "cases/heldout20/scenes/side-drying.yaml"
TANK = "cases/heldout20/scenes/fish-tank-glass.yaml"
RADIATOR = "cases/heldout20/scenes/hall-radiator-shelf.yaml"
ROUND_FIFTEEN_HELDOUT20_PHENOMENA = [
    # rubbing a place raw is far too hard there (but "you'll rub it raw" is a reason)
    ("bathing", "You're rubbing my elbow raw.", {"left elbow.force": "down"}),
    # a question about some other thing is small talk; "feels ever so strange" is asked about
    ("bathing", "Is the dog still out in the garden?", {}),
    ("bathing", "My elbow feels ever so strange.", {"clarify": "yes"}),
    # "the right one" washing both hands; fingers are on the hand; a side said after a place
    (HANDS, "Slower on the right one.", {"right wrist.velocity": "down",
                                         "right hand.velocity": "down"}),
    (HANDS, "Closer to my fingers on the right, please.", {"right hand.attract": "up"}),
    # the front and the back of the person in a frame; "work round" towards a side is no detour
    (SIDE, "A bit more to the front of me.", {"shift": "forward"}),
    (SIDE, "Work round towards my back a little.", {"shift": "back"}),
    (SIDE, "When the cloth is actually on me, slow down.",
     {"wp.velocity": "3,4,5,8,9,10", "wp.velocity.dir": "down"}),
    (SIDE, "Harder on my hit bone.", {"right hip.force": "up"}),
    # the trip from the bowl is the way to the person; whisking the spoon away is the way back
    ("feeding", "The journey over from the bowl could be slower.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),
    ("feeding", "Once I've had a mouthful, whisk the spoon away faster.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    ("feeding", "you're pressing the spoon to hard on my lip", {"mouth.force": "down"}),
    ("feeding", "Quit hurrying me.", {"velocity": "down"}),
    # "phone" is the telephone's name, not a damaged "photo"
    (RADIATOR, "Slower round the phone.", {"telephone.velocity": "down"}),
    # idioms for too fast; sliding off a place is moving away from it
    ("scratching", "You're going like the wind, calm down.", {"velocity": "down"}),
    ("scratching", "You're right on the wrist bone, slide off it.", {"left wrist.attract": "down"}),
]


def test_oops_the_other_way_after_a_shift() -> None:
    first = ("Move left a bit.", "global:\n    shift:\n        left: 0.01\nMoving left.")
    assert effects(ask(TANK, "Oops, the other way from that.", (first,))) == {"shift.left": "down"}


def test_not_quite_that_fast_takes_the_last_change_partly_back() -> None:
    first = ("Quicker.", "global:\n    velocity: 2.0\nQuicker.")
    got = ask("scratching", "Mm, not quite that fast.", (first,)).modification.velocity
    assert 0.5 < got < 1.0


HIP_GEL = "cases/heldout21/scenes/hipgel.yaml"
LEG_SHAVE = "cases/heldout21/scenes/legshave.yaml"
HANDRAIL = "cases/heldout21/scenes/handrail.yaml"
ROLLATOR = "cases/heldout21/scenes/rollator.yaml"
ROUND_SIXTEEN_HELDOUT21_PHENOMENA = [
    # a stop with "now" or "a second" between it and its reason, after "hold on", stops
    ("bathing", "please stop now I need to sneeze", {"stop": "yes"}),
    ("bathing", "hold on, stop a second, the doorbell's going", {"stop": "yes"}),
    # "harder than I'd like" is too hard
    ("bathing", "You're pressing harder than I'd like.", {"force": "down"}),
    # sliding off a place is a complaint: back onto it
    (HIP_GEL, "You keep sliding off my hip, stay on it.", {"right hip.attract": "up"}),
    # what someone else said, a thing owned for years, a story from long ago: nothing to do
    (HIP_GEL, "My daughter says I should rest more.", {}),
    (ROLLATOR, "I've had this frame for years.", {}),
    (HANDRAIL, "We had this rail fitted back in the day.", {}),
    # a reason after "ever so"; back to your spot at the end is the last way back
    (LEG_SHAVE, "Keep clear of my kneecap, it's ever so sore.", {"right knee.attract": "down"}),
    (LEG_SHAVE, "Don't hang about going back to your spot at the end.",
     {"wp.velocity": "13,14,15", "wp.velocity.dir": "up"}),
    # drawing everything back a distance; a thing hugged tighter is closer, not harder
    (HANDRAIL, "Draw it all back a couple of centimetres.", {"shift": "back"}),
    (ROLLATOR, "Hug the right handle tighter.", {"right handle.attract": "up"}),
    # is it supposed to do that: asked about; "right we can ..." is no side
    (ROLLATOR, "Is it supposed to be going that fast near the basket?", {"clarify": "yes"}),
    (HANDRAIL, "right we can go quicker now", {"velocity": "up"}),
    # "not directly on" a place is a second change, not an exception to the first
    ("scratching", "Softer, and not directly on the wrist bone.",
     {"force": "down", "left wrist.attract": "down"}),
    # jabbing the spoon in is into the mouth
    ("feeding", "Stop jabbing the spoon in so hard.", {"mouth.force": "down"}),
]


def test_same_when_coming_in_extends_the_last_change_to_the_approach() -> None:
    first = ("Faster on the way back.", "waypoint 14:\n    velocity: 2.0\nFaster.")
    got = effects(ask(HIP_GEL, "Same when you're coming in, please.", (first,)))
    assert got == {"wp.velocity": "1,2,7,8", "wp.velocity.dir": "up"}


def test_i_said_harder_not_faster_takes_the_faster_back() -> None:
    first = ("Faster, please.", "global:\n    velocity: 2.0\nFaster.")
    m = ask("scratching", "No, no, I said harder, not faster.", (first,)).modification
    assert m.velocity == pytest.approx(0.5) and m.force > 1.0


TOILET_SHELF = "cases/heldout23/scenes/bathroom-toilet-shelf.yaml"
HEARTH = "cases/heldout22/scenes/fireside-hearth.yaml"
FEET = "cases/heldout23/scenes/b-foot-drying.yaml"
ROUND_SEVENTEEN_HELDOUT22_23_PHENOMENA = [
    # "don't stop" is carry on; "coming up nicely" is getting clean, no move
    ("feeding", "Don't you stop on my account, I'm only sneezing.", {}),
    (TOILET_SHELF, "Keep going, it's coming up nicely.", {}),
    # questions and guesses about other things, and stories told in passing, are small talk
    ("feeding", "Is that somebody at the window?", {}),
    (HEARTH, "That'll be the window cleaner.", {}),
    ("scratching", "My sister's moved to Spain, did I tell you?", {}),
    # lighting a candle is not lighter pressure
    (TOILET_SHELF, "Could you light the candle later?", {}),
    # the return leg is the way back, the trip up to his mouth the way there
    ("feeding", "Slow the return leg a touch.", {"wp.velocity": BACK_TRIP,
                                                 "wp.velocity.dir": "down"}),
    ("feeding", "Slower on the trip up to his mouth.", {"wp.velocity": "5,6,12,13,19,20",
                                                        "wp.velocity.dir": "down"}),
    ("feeding", "less press your near the bowl", {"bowl.force": "down"}),
    # "I don't want it down my chin" is a reason, not a move
    ("feeding", "Go steady when you bring it up, I don't want it down my chin.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),
    # the first move toward a place, too sudden: the approach, slower
    ("scratching", "The first move toward my arm is too sudden.",
     {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    # dislikes and "not that way" with nothing before are asked about
    ("scratching", "I don't care for that much.", {"clarify": "yes"}),
    ("scratching", "No, not that way.", {"clarify": "yes"}),
    (HEARTH, "Steady past the log basket.", {"log basket.velocity": "down"}),
    # "at this rate" is no place
    (FEET, "You'll rub my feet raw at this rate, ease off.", {"force": "down"}),
]


def test_the_speed_as_the_answer_to_what_is_too_much() -> None:
    said = ("It's all a bit much.", "global:\n    clarification: true\nWhat feels like too much?")
    asked = "What feels like too much?"
    got = effects(ask("feeding", "Just the pressure.", (said,), pending=asked))
    assert got == {"force": "down"}


BANDAGE = "cases/heldout25/scenes/forearm-bandage.yaml"
SCARF = "cases/heldout25/scenes/scarf-wrap.yaml"
ROUND_EIGHTEEN_HELDOUT24_26_PHENOMENA = [
    # a stop said first and last, or with what the person is doing, stops
    ("feeding", "stop, I'm choking, stop", {"stop": "yes"}),
    # looser and snugger are force (but "it's loose" describes a thing)
    (SCARF, "Could you have it a bit looser?", {"force": "down"}),
    (SCARF, "A touch snugger, please.", {"force": "up"}),
    (BANDAGE, "Looser, you're cutting off my circulation.", {"force": "down"}),
    (BANDAGE, "Stop squeezing my wrist so much.", {"right wrist.force": "down"}),
    # (once it is done, the leaving is the last one: round twenty-seven)
    (BANDAGE, "When you're done, move away sharpish.", {"wp.velocity": "12,13,14",
                                                        "wp.velocity.dir": "up"}),
    # carrying it up to me, reaching for my arm: the approach
    ("feeding", "Carry it up to me more slowly.", {"wp.velocity": "5,6,12,13,19,20",
                                                   "wp.velocity.dir": "down"}),
    ("scratching", "Slow down when you're reaching for my arm.",
     {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    # "that's not right on my elbow" is a complaint to ask about, not "not directly on it";
    # a feeling down my back says where the feeling is, not a move
    ("bathing", "It's not right on my wrist, love.", {"clarify": "yes"}),
    ("bathing", "That sends an odd tingle up my arm.", {"clarify": "yes"}),
]


HEEL = "cases/heldout26/scenes/heel-file.yaml"
KNEE_BRACE = "cases/heldout26/scenes/knee-brace.yaml"
CLIPPINGS = "cases/heldout27/scenes/haircut-clippings.yaml"
JUMPER = "cases/heldout27/scenes/jumper-over-head.yaml"
LEG_BANDAGE = "cases/heldout28/scenes/bandage.yaml"
STANDUP = "cases/heldout28/scenes/standup.yaml"


ROUND_NINETEEN_HELDOUT25_28_PHENOMENA = [
    # a word said like a place worked on, where a name goes, is that place
    (HEEL, "softer on the left heal please", {"left heel.force": "down"}),
    (HEEL, "go easy round the right big tow", {"right big toe.force": "down"}),
    (CLIPPINGS, "a bit slower round the left showed her", {"left shoulder.velocity": "down"}),
    ("scratching", "a bit less fours please", {"force": "down"}),
    # the head is one place of several on a jumper pulled over it, not the whole task
    (JUMPER, "Be gentler round my head.", {"head.force": "down"}),
    # tension is force; "a good bit tighter" is tighter (not "go" ... "tighter")
    (LEG_BANDAGE, "A little less tension, please.", {"force": "down"}),
    (LEG_BANDAGE, "Put more tension on it.", {"force": "up"}),
    (LEG_BANDAGE, "That wants to be a good bit tighter.", {"force": "up"}),
    # leaving, said after "you can" / "you're", is the way back
    (STANDUP, "When I'm steady you can back off a bit faster.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "up"}),
    ("scratching", "Once you're done you could zip away faster.",
     {"wp.velocity": "13,14", "wp.velocity.dir": "up"}),
    ("bathing", "You're heading back too slowly.",
     {"wp.velocity": "5,9,13,17,18,19", "wp.velocity.dir": "up"}),
    # gently, said of a move in the air, is slowly
    (KNEE_BRACE, "Come in gently at the start.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
]


def test_a_grade_for_both_changes_grades_both() -> None:
    m = ask("scratching", "Slower and lighter, a touch each.").modification
    assert 0.6 < m.velocity < 0.95 and 0.6 < m.force < 0.95
    m = ask("scratching", "Harder, quicker, both a lot.").modification
    assert m.velocity > 2.2 and m.force > 2.2


def test_knocking_some_off_lowers_what_was_changed_last() -> None:
    slower = ("Slow down a bit.", "global:\n    velocity: 1/1.4\nI'll go a little slower.")
    assert ask("scratching", "Knock a touch more off, please.", (slower,)).modification.velocity \
        < 0.95  # slower again, on top of the last change
    reply = ask("scratching", "Knock a bit off that.", (FASTER,))
    assert 1 / 1.5 < reply.modification.velocity < 1.0  # a step back from the faster
    assert "even" not in reply.sentence


def test_down_a_notch_is_less_not_lower() -> None:
    reply = ask("scratching", "Too fast now, take it down a notch.", (FASTER,))
    assert effects(reply) == {"velocity": "down"}


def test_the_other_way_after_a_change_at_a_place_stays_there() -> None:
    harder = ("Press harder in the bowl.", "bowl:\n    force: 2.0\nI'll press harder in the bowl.")
    assert effects(ask("feeding", "Not so hard now.", (harder,))) == {"bowl.force": "down"}


NAILS = "cases/heldout30/scenes/nail-filing.yaml"
COLLAR = "cases/heldout30/scenes/collarbone-cream.yaml"
PET_MAT = "cases/heldout30/scenes/pet-corner-mat.yaml"
TAPING = "cases/heldout29/scenes/shoulder-taping.yaml"
BAR = "cases/heldout29/scenes/pub-bar-top.yaml"
SALON = "cases/heldout29/scenes/salon-station.yaml"


ROUND_TWENTY_HELDOUT29_30_PHENOMENA = [
    # knuckles and fingertips are on the hand, so "my hand" filing nails is all of them
    (NAILS, "Faster on my left hand.", {"left wrist.velocity": "up", "left knuckles.velocity": "up",
                                        "left fingertips.velocity": "up"}),
    (NAILS, "Closer to the ends of my left fingers.", {"left fingertips.attract": "up"}),
    # a carer's "his wrist", "her elbow", and a dialect's "me elbow", are the person's
    ("bathing", "Be gentler on his wrist, he bruises.", {"left wrist.force": "down"}),
    ("bathing", "Keep a little further off her elbow.", {"left elbow.attract": "down"}),
    ("bathing", "Gentler on me elbow.", {"left elbow.force": "down"}),
    # "there" points past a reason to the place said before it
    ("bathing", "Mind my wrist, I bruise easily, softer there.", {"left wrist.force": "down"}),
    # a wait between bites is the whole round; an interjection is no name
    ("feeding", "I'm waiting forever between bites, speed it up.", {"velocity": "up"}),
    ("scratching", "Man, that's too slow.", {"velocity": "up"}),
    ("feeding", "He doesn't seem very happy with that.", {"clarify": "yes"}),
    ("scratching", "No, that's not it.", {"clarify": "yes"}),
    # an engineer's terse settings and stages
    ("scratching", "Pressure times two.", {"force": "up"}),
    ("scratching", "Retract slower.", {"wp.velocity": "13,14", "wp.velocity.dir": "down"}),
    ("scratching", "Before you start scratching, come in slower.",
     {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    (TAPING, "a bit further for ward please", {"shift": "forward"}),
    (TAPING, "Move towards the back a little.", {"shift": "back"}),  # on a person: their back
    (BAR, "Shift the whole thing left a bit.", {"shift": "left"}),
    # asides, stories, and a wipe asked for are no change of speed
    ("bathing", "Sorry, I was just talking to the nurse.", {}),
    ("bathing", "We used to go dancing every Friday.", {}),
    (SALON, "Give the kettle a quick wipe too.", {}),
    ("scratching", "It's crawling along.", {"velocity": "up"}),
    # force: heavy-handed, "I won't break" (why, when another change is said), bony bits
    ("bathing", "Bit heavy-handed today.", {"force": "down"}),
    ("scratching", "Dig in, I won't break.", {"force": "up"}),
    ("scratching", "Faster, I won't break.", {"velocity": "up"}),
    (COLLAR, "Gentler over the bony bits.", {"force": "down"}),
    (PET_MAT, "Ease up on the pressing a bit.", {"force": "down"}),
    # places: the throat is the neck, "my next" where a neck is a landmark; a reason why a move
    # is wanted is no move of its own
    (COLLAR, "Not so close to my throat.", {"neck.attract": "down"}),
    (COLLAR, "keep clear of my next", {"neck.attract": "down"}),
    (COLLAR, "Further toward my right shoulder, you're stopping short.",
     {"right shoulder.attract": "up"}),
    # stages: the way back up; the everywhere of a purpose is not the whole motion
    (PET_MAT, "On your way back up, slow down.",
     {"wp.velocity": "16,17", "wp.velocity.dir": "down"}),
    (PET_MAT, "Slower by the water bowl so you don't splash it everywhere.",
     {"water bowl.velocity": "down"}),
    ("feeding", "Whip back to the bowl quicker.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
]


def test_a_setting_in_percent_is_that_share() -> None:
    assert ask("scratching", "Speed to 60 percent.").modification.velocity == pytest.approx(0.6)


def test_even_closer_after_a_move_is_more_of_that_move() -> None:
    closer = ("Move closer to the treat tin.",
              "treat tin:\n    attract: 2.0\nI'll move closer to the treat tin.")
    assert effects(ask(PET_MAT, "Even closer than that.", (closer,))) == {"treat tin.attract": "up"}
    assert effects(ask(PET_MAT, "A bit further away.", (closer,))) == {"treat tin.attract": "down"}


def test_more_on_top_of_that_repeats_the_last_change() -> None:
    faster = ("Go a little faster.", "global:\n    velocity: 1.5\nI'll go a little faster.")
    assert effects(ask(COLLAR, "And a bit more on top of that.", (faster,))) == {"velocity": "up"}


def test_the_same_on_the_other_hand_moves_to_its_twin() -> None:
    left = ("Softer on my left hand.", "left fingertips:\n    force: 1/2.0\nI'll be gentler.")
    got = effects(ask(NAILS, "Now the same on the other hand.", (left,)))
    assert got == {"right fingertips.force": "down"}


def test_the_same_going_up_to_her_is_the_way_to_the_person() -> None:
    back = ("Faster going back to the bowl.",
            "waypoint 8:\n    velocity: 2.0\nwaypoint 9:\n    velocity: 2.0\nI'll go faster.")
    got = effects(ask("feeding", "The same going up to her.", (back,)))
    assert got == {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "up"}


def test_i_meant_slower_for_her_not_softer_takes_the_softer_back() -> None:
    softer = ("Softer.", "global:\n    force: 1/2.0\nI'll be gentler.")
    got = effects(ask("feeding", "No, I meant slower for her, not softer.", (softer,)))
    assert got == {"force": "up", "velocity": "down"}


BOARD = "cases/heldout31/scenes/transfer-board.yaml"
SPRAIN = "cases/heldout31/scenes/ankle-sprain-massage.yaml"


ROUND_TWENTY_ONE_HELDOUT31_32_PHENOMENA = [
    # a complaint hedged several times over is still a complaint
    ("feeding", "It's maybe a tiny bit quick for me.", {"velocity": "down"}),
    # an engineer's settings and stages
    ("scratching", "Force doubled, speed halved.", {"velocity": "down", "force": "up"}),
    ("scratching", "Speed times one point five.", {"velocity": "up"}),
    ("scratching", "Return leg slower.", {"wp.velocity": "13,14", "wp.velocity.dir": "down"}),
    ("scratching", "A bit nippier, please.", {"velocity": "up"}),
    ("scratching", "Would you mind slowing right down?", {"velocity": "down"}),
    # what is heard: "ruff", "a way from", "the weight back"
    ("bathing", "not so ruff on my risk", {"left wrist.force": "down"}),
    ("scratching", "can you keep a way from my elbow", {"left elbow.attract": "down"}),
    ("scratching", "speed up on the weight back",
     {"wp.velocity": "13,14", "wp.velocity.dir": "up"}),
    # asked about, told, said aside, and kept as it is
    ("feeding", "Eh, it's not really working for me.", {"clarify": "yes"}),
    ("bathing", "That's not how my husband used to do it.", {"clarify": "yes"}),
    (BOARD, "My son used to do this for me.", {}),
    ("bathing", "Sorry, that was just me talking to the nurse.", {}),
    ("feeding", "Faster on the way back, keep the mouth approach as is.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    (SPRAIN, "Quicker on the way over, it's the massage itself I want slow.",
     {"wp.velocity": "1,2,8,14", "wp.velocity.dir": "up"}),
    ("feeding", "You're getting kind of close to my mouth.", {"mouth.attract": "down"}),
    # a complaint about a place, with no move asked for, is asked about
    ("bathing", "Something's not quite right up near the elbow.", {"clarify": "yes"}),
    ("feeding", "He's not happy with how it's going at his mouth.", {"clarify": "yes"}),
]


ROUND_TWENTY_TWO_HELDOUT35_36_PHENOMENA = [
    ("bathing", "You're going at it a bit sharpish.", {"velocity": "down"}),
    ("scratching", "Scratch at double the rate.", {"velocity": "up"}),
    ("scratching", "Speed plus twenty percent.", {"velocity": "up"}),
    ("scratching", "Force times two on the contact.", {"force": "up"}),
    ("feeding", "Come on, shift yourself.", {"velocity": "up"}),
]

# round twenty-three (heldout37 to 40, demoted): phenomena in our own words
PRINT_ROOM = "cases/heldout40/scenes/print-room-worktop.yaml"  # a worktop, frame with forward
ROUND_TWENTY_THREE_HELDOUT37_40_PHENOMENA = [
    # a drawn-out cry opening the sentence is not someone's name
    ("scratching", "Aah, bit slower for me.", {"velocity": "down"}),
    # "to" heard for "too" after a place
    ("scratching", "your rubbing my elbow to hard", {"left elbow.force": "down"}),
    # what the robot is doing to me, told with a grade: a complaint
    ("bathing", "You're shoving this cloth into me really hard.", {"force": "down"}),
    # "don't squeeze it so much": less of it, not more
    ("bathing", "Don't pinch my wrist so much.", {"left wrist.force": "down"}),
    # a mishap told is news, not a request about the thing named in it
    ("bathing", "I knocked it on the door frame this morning, silly me.", {}),
    # "the sore patch": a place said by how it is, not a place missing from the scene
    ("scratching", "You're rubbing the sore patch too hard.", {"force": "down"}),
    # holding back from a place is keeping off it
    ("feeding", "Hold back a little from my mouth, please.", {"mouth.attract": "down"}),
    ("feeding", "You keep coming right up into my face.", {"mouth.attract": "down"}),
    # compared with something slow: a description, so the other way
    ("scratching", "You're slower than a snail on a cold day.", {"velocity": "up"}),
    # the "too" cue says which way when another cue disagrees
    ("scratching", "It's dragging along too quickly.", {"velocity": "down"}),
    # what the spoon does, described with a grade: a complaint
    ("feeding", "The spoon comes in rather fast.", {"velocity": "down"}),
    ("bathing", "It's scary how fast you move.", {"velocity": "down"}),
    # a dislike said round the houses: ask
    ("bathing", "I can't pretend I like that.", {"clarify": "yes"}),
    # small nudges in the frame; pulling back with nothing to take back is the frame's back
    (PRINT_ROOM, "Nudge it to the left slightly.", {"shift": "left"}),
    (PRINT_ROOM, "Draw it back a touch, you're overreaching.", {"shift": "back"}),
    # an aside after the named thing does not add things that share one of its words
    (PRINT_ROOM, "Closer to the stapler, the paper bits always pile up near it.",
     {"stapler.attract": "up"}),
]


def test_a_percent_setting_may_be_hedged() -> None:
    r = ask("scratching", "Could you drop the pace down to roughly sixty percent?")
    assert r.modification.velocity == pytest.approx(0.6)


def test_a_side_is_not_a_hand() -> None:
    from bridge_hri.interpret.local.normalize import normalize
    assert normalize("the right-hand side, then the left hand one").text \
        == "the right side, then the left one"


def test_the_tool_in_hand_is_not_misheard() -> None:
    r = ask("scratching", "Keep the scratcher away from my wrist.")
    assert r.modification.landmarks["left wrist"].attract < 1.0


def test_how_it_should_leave_is_not_a_move() -> None:
    m = ask("feeding", "Ease off slower at the end, don't snatch it away.").modification
    assert all(c.attract == 1.0 for c in m.landmarks.values())
    m = ask("scratching", "When you've finished, swing the arm away a bit faster.").modification
    assert not m.landmarks and m.waypoints  # the robot's arm, on its way out


def test_scrap_that_i_meant_moves_the_last_change() -> None:
    lighter = ("Lighter near my wrist.", "left wrist:\n    force: 1/2.0\nI'll be lighter there.")
    m = ask("scratching", "Scrap that, I meant my elbow.", (lighter,)).modification
    assert m.landmarks["left elbow"].force < 1.0 and m.landmarks["left wrist"].force > 1.0

# round twenty-four (heldout41 and 42, demoted): phenomena in our own words
AMBULANCE = "cases/heldout41/scenes/ambulance-side-bench.yaml"  # a long object name
ROUND_TWENTY_FOUR_HELDOUT41_42_PHENOMENA = [
    ("bathing", "It's all a bit quick, this.", {"velocity": "down"}),
    ("feeding", "She's finding it rather rough.", {"force": "down"}),
    ("bathing", "Poppet, a touch slower please.", {"velocity": "down"}),  # a pet name
    ("scratching", "Pressure: plus twenty percent.", {"force": "up"}),
    ("bathing", "your pressing weight to hard", {"force": "down"}),  # heard for "way too"
    ("bathing", "Less tugging, please.", {"force": "down"}),
    # a misgiving about the approach, or the way round a place: ask, move nothing
    ("feeding", "The approach looks a bit off to me.", {"clarify": "yes"}),
    ("scratching", "Something about how you go round my wrist worries me.", {"clarify": "yes"}),
    ("scratching", "Ooh yes, right on the spot, lovely.", {}),  # delight, not a move
    ("bathing", "Are you coming to the shops later, Margaret?", {}),  # said to someone else
    ("feeding", "She says the spoon is going too fast.", {"velocity": "down"}),  # relayed
    (AMBULANCE, "Slower near the defib please.", {"defibrillator.velocity": "down"}),
    ("scratching", "Slower on the retraction.",
     {"wp.velocity": "13,14", "wp.velocity.dir": "down"}),
    ("feeding", "On the return journey to the bowl, speed up.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    ("bathing", "Lighter on my elbow when you get to the top.", {"left elbow.force": "down"}),
    ("scratching", "Hurry up a bit, we've got visitors coming in.", {"velocity": "up"}),
    # "but" keeps the place to the change said after it
    ("bathing", "Faster a little but be gentler at my elbow.",
     {"velocity": "up", "left elbow.force": "down"}),
]


def test_split_the_difference_steps_partly_back() -> None:
    slower = ("Slow down.", "global:\n    velocity: 1/2.0\nSlowing down.")
    v = ask("scratching", "Too slow now, let's split the difference.", (slower,)).modification
    assert 1.05 < v.velocity < 1.9


def test_a_correction_may_say_so() -> None:
    slower = ("Slower at the wrist.", "left wrist:\n    velocity: 1/2.0\nSlower there.")
    m = ask("bathing", "Correction: my elbow.", (slower,)).modification
    assert m.landmarks["left elbow"].velocity < 1.0 and m.landmarks["left wrist"].velocity > 1.0


def test_how_it_should_leave_without_an_object() -> None:
    m = ask("feeding", "Don't whip away from my mouth like that, slower at the end.").modification
    assert all(c.attract == 1.0 for c in m.landmarks.values())


def test_pull_it_back_towards_you() -> None:
    shift = ask(PRINT_ROOM, "Pull it back towards you a touch.").modification.shift
    assert shift.get("back", 0.0) > 0 or shift.get("forward", 0.0) < 0

# round twenty-five (heldout43 and 44, demoted): phenomena in our own words
IT_BAND = "cases/heldout43/scenes/it-band-roll.yaml"  # a leg, with a frame
CANNULA = "cases/heldout44/scenes/cannula-balm.yaml"  # a face with a left and a right eye
ROUND_TWENTY_FIVE_HELDOUT43_44_PHENOMENA = [
    ("bathing", "You're rubbing him rather hard.", {"force": "down"}),  # what it does to him
    ("bathing", "You're knocking right on my wrist bone, keep off it.",
     {"left wrist.attract": "down"}),
    ("scratching", "go so lower for me", {"velocity": "down"}),  # heard for "slower"
    (IT_BAND, "Nudge everything back towards me slightly.", {"shift": "back"}),
    ("bathing", "That's the doorbell, never mind it.", {}),
    ("feeding", "Could you bring it up a bit higher? It's sort of under my chin.",
     {"shift": "up"}),
    ("feeding", "A little lower please, it keeps coming up at my nose.", {"shift": "down"}),
    ("scratching", "Cut the pace to three quarters.", {"velocity": "down"}),
    ("scratching", "Slower round my wrist, it bruises ever so easily.",
     {"left wrist.velocity": "down"}),
    ("bathing", "Only lightly touch my elbow, it's tender.", {"left elbow.force": "down"}),
    (CANNULA, "Stay well back from my eyes.", {"left eye.attract": "down",
                                                "right eye.attract": "down"}),
    (IT_BAND, "Ease up a little, you're zooming up and down my leg.", {"velocity": "down"}),
    # a grimace is a sign to ask about, and the face in it is no place
    ("scratching", "He's making a face, I don't think he's happy.", {"clarify": "yes"}),
    # (after heldout45 and 46 were measured) the place arrived at must be in the scene
    ("feeding", "Go gentler once you reach the teapot.", {"clarify": "yes"}),
    ("feeding", "Hmm, the mouth approach seems a bit odd.", {"clarify": "yes"}),
    ("bathing", "This is making me quite uneasy.", {"clarify": "yes"}),
]


LINER = "cases/heldout47/scenes/liner-donning.yaml"  # a residual limb: the stump is a body place
SHOULDER_GEL = "cases/heldout47/scenes/shoulder-gel.yaml"  # arm strokes, then the shoulder blade
ROWER = "cases/heldout47/scenes/gym-rowing-machine-wipe.yaml"  # a handlebar, footrests
CABIN_DESK = "cases/heldout47/scenes/ship-cabin-porthole-desk.yaml"
ANKLE_WRAP = "cases/heldout48/scenes/ankle-wrap.yaml"  # with a frame
STUDIO_DESK = "cases/heldout48/scenes/studio-desk-dusting.yaml"
EYELIDS = "cases/heldout45/scenes/eyelid-wipe.yaml"
TREADMILL = "cases/heldout33/scenes/treadmill-console.yaml"  # has "speed buttons"
ART_ROOM = "cases/heldout35/scenes/art-room-table.yaml"
TROLLEY = "cases/heldout37/scenes/dressing-trolley.yaml"
GARDEN_BOX = "cases/heldout38/scenes/garden-storage-box-lid.yaml"
SCALP = "cases/heldout38/scenes/scalp-massage.yaml"  # a crown of head, no top of head
BLUSHER = "cases/heldout42/scenes/blusher.yaml"  # with a frame
BOOTS = "cases/heldout42/scenes/boots-on.yaml"
BIKE_STAND = "cases/heldout49/scenes/bike-stand-frame.yaml"  # an object scene
FLORIST = "cases/heldout50/scenes/florist-counter.yaml"  # no price gun
HAND_SPLINT = "cases/heldout50/scenes/hand-splint.yaml"  # no ankle
CARPAL = "cases/heldout36/scenes/carpal-wrist-rub.yaml"  # with a frame
HAMSTRING = "cases/heldout34/scenes/hamstring-knead.yaml"
BACK_ZIP = "cases/heldout33/scenes/back-zip.yaml"  # with a frame
GALLEY = "cases/heldout46/scenes/aircraft-galley.yaml"
KNEE_SCAR = "cases/heldout46/scenes/knee-scar-massage.yaml"
ROUND_TWENTY_SIX_HELDOUT47_48_PHENOMENA = [
    # a place named by a body word the chains do not know is still on the person, so the trips
    # to it are stages
    (LINER, "Be gentler round the stump.", {"left stump.force": "down"}),
    (LINER, "Heading in towards me, a touch faster please.",
     {"wp.velocity": "1,2,6,7,11,12", "wp.velocity.dir": "up"}),
    ("bathing", "Slower on the final way back.", {"wp.velocity": "17,18,19",
                                                  "wp.velocity.dir": "down"}),
    ("bathing", "Slower on the first approach.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    # how to leave, said as the leaving, after when it is
    ("feeding", "Once I've taken a bite, come away slowly.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "down"}),
    # a relayed imperative
    ("scratching", "She says slow down.", {"velocity": "down"}),
    # easing after a speed change and "and" is a second change, of force
    (ANKLE_WRAP, "Slow down, and ease off over the ankle.",
     {"velocity": "down", "right ankle.force": "down"}),
    # tighter to a place is closer to it
    ("scratching", "Come in a little tighter to the wrist.", {"left wrist.attract": "up"}),
    ("bathing", "Keep tighter to her elbow.", {"left elbow.attract": "up"}),
    # "dust" as a noun is no detour
    (CABIN_DESK, "There's a film of dust round the binoculars, get in closer.",
     {"binoculars.attract": "up"}),
    (ANKLE_WRAP, "Shift it all forward a touch.", {"shift": "forward"}),
    (SHOULDER_GEL, "Move over to the right a little on my shoulder blade.", {"shift": "right"}),
    # the way the strokes go names the arm, which does not hold the shoulder blade
    (SHOULDER_GEL, "Your strokes up my arm are a bit quick.",
     {"right elbow.velocity": "down", "right upper arm.velocity": "down",
      "right shoulder.velocity": "down"}),
    # speech-recognition damage without punctuation
    ("feeding", "speed up a little its okay", {"velocity": "up"}),
    ("feeding", "could use low it down", {"velocity": "down"}),
    ("feeding", "Would it be okay if you went slower near my mouth?", {"mouth.velocity": "down"}),
    # a name's first half ("handle" for the handlebar); a thing in several words that is not here
    (ROWER, "Stay nearer the handle.", {"handlebar.attract": "up"}),
    (ROWER, "Go easy round the heart rate strap.", {"clarify": "yes"}),
    (STUDIO_DESK, "Be gentler with the guitar stand.", {"clarify": "yes"}),
    # (the remaining misses of heldout45 and 46) endings heard as words, and sworn intensifiers
    ("scratching", "bit softer are round the wrist", {"left wrist.force": "down"}),
    ("scratching", "let's pressure on the wrist", {"left wrist.force": "down"}),
    ("scratching", "press harbour please", {"force": "up"}),
    ("scratching", "you're going too bloody fast", {"velocity": "down"}),
    ("scratching", "can't you go a bit faster", {"velocity": "up"}),  # a request
    ("feeding", "Don't you stop on my account, I'm only clearing my throat.", {}),
    ("scratching", "Scoot away from my wrist a touch.", {"left wrist.attract": "down"}),
    (EYELIDS, "Lighter on my eyelids.", {"left eye.force": "down", "right eye.force": "down"}),
    ("feeding", "That's a lovely bit of custard right there.", {}),  # praise, not "stop there"
    (GALLEY, "Give the bread bin a good hard wipe too.", {"clarify": "yes"}),  # not here
    (KNEE_SCAR, "Going in you can speed up.", {"wp.velocity": "1,2,9,10,17,18",
                                              "wp.velocity.dir": "up"}),
    # (the remaining misses of heldout33 and 34) Scots forms and intensifiers
    ("bathing", "Och, that's awfully hard on ma wrist, ease up, would ye?",
     {"left wrist.force": "down"}),
    ("feeding", "Dinnae push the spoon sae hard intae ma mouth.", {"mouth.force": "down"}),
    ("bathing", "Och naw, that's no' right.", {"clarify": "yes"}),
    ("bathing", "Speed and force, both up a bit.", {"velocity": "up", "force": "up"}),
    ("bathing", "It's all a bit rushed and too rough.", {"velocity": "down", "force": "down"}),
    ("bathing", "I don't feel rushed.", {}),
    # "your speed" is the speed, not a landmark named after it; a thing said in two letters;
    # the person's own aches while a thing is wiped are no request
    (TREADMILL, "Can you halve your speed?", {"velocity": "down"}),
    (TREADMILL, "Go slower round the TV.", {"clarify": "yes"}),
    (TREADMILL, "My ankles have been sore all week.", {}),
    ("scratching", "The itch is really deep, you can press harder.", {"force": "up"}),
    ("scratching", "I'm in two minds about this.", {"clarify": "yes"}),
    (HAMSTRING, "Bring it in more slowly.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    ("feeding", "Quicker on the return legs to the bowl.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    (BACK_ZIP, "You're slightly off to the left, come right a bit.", {"shift": "right"}),
    # (the remaining misses of heldout35 and 36) the weather, the heating, old times
    ("bathing", "It's turned proper nippy out today.", {}),
    ("bathing", "Has the rain eased off yet?", {}),
    ("bathing", "Can you turn the heating up?", {}),
    ("bathing", "My knees have been aching all week.", {}),
    ("bathing", "My knee hurts.", {"clarify": "yes"}),
    ("scratching", "You're pressing about twice as hard as you need to.", {"force": "down"}),
    ("scratching", "Lean in a bit more.", {"force": "up"}),
    ("scratching", "That's not quite working.", {"clarify": "yes"}),
    (ART_ROOM, "Slower on the way back to your dock.",
     {"wp.velocity": "30,31,32", "wp.velocity.dir": "down"}),
    (CARPAL, "Hold it a touch higher.", {"shift": "up"}),
    # (the remaining misses of heldout37 and 38)
    ("bathing", "Och, that's no right at my wrist.", {"clarify": "yes"}),
    ("bathing", "That's not very comfy.", {"clarify": "yes"}),
    ("bathing", "I dunno about this.", {"clarify": "yes"}),
    ("bathing", "I must pick up some milk on the way home.", {}),  # an errand, said aloud
    ("bathing", "Right, I'm off to make a cup of tea.", {}),  # "right" as a discourse word
    ("scratching", "your pushing to heart", {"force": "down"}),  # heard for "too hard"
    ("scratching", "slower on my write please", {"left wrist.velocity": "down"}),
    ("scratching", "Scratch rate and force both down.", {"velocity": "down", "force": "down"}),
    ("feeding", "sew lower", {"velocity": "down"}),
    (TROLLEY, "Don't crowd the blood pressure cuff.", {"blood pressure cuff.attract": "down"}),
    (GARDEN_BOX, "Get right up against the watering can.", {"watering can.attract": "up"}),
    ("feeding", "The leaves are right up against the window.", {}),
    (SCALP, "Gentler on the top of my head.", {"crown of head.force": "down"}),  # the crown
    # (the remaining misses of heldout39 to 42) a body word then a small word is two words
    (BLUSHER, "Slower over my right cheek so I can see.", {"right cheek.velocity": "down"}),
    (BOOTS, "Slow down when you first bring the boot to my foot.",
     {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    ("feeding", "Slower on the leg from bowl to mouth.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),  # the trip to the mouth
    ("scratching", "That isn't really doing much for me.", {"clarify": "yes"}),
    ("scratching", "less for us on the wrist", {"left wrist.force": "down"}),
    # (after heldout49 to 52 were measured) safety first: a grimace on arrival is a question
    ("bathing", "He pulls a face whenever you get to his wrist.", {"clarify": "yes"}),
    ("bathing", "My back's been playing up ever since I moved the sofa.", {}),
    ("bathing", "Listen to that rain coming down.", {}),
    (BIKE_STAND, "Speed up a touch, but ease off on the pressure overall.",
     {"velocity": "up", "force": "down"}),
    ("scratching", "your to hard on the risk", {"left wrist.force": "down"}),
    ("scratching", "That's the slowest scratch in history.", {"velocity": "up"}),
    ("scratching", "Frequency down, pressure up.", {"velocity": "down", "force": "up"}),
    ("scratching", "That last stroke was a bit off.", {"clarify": "yes"}),
    ("scratching", "You're pressing about twice as hard as I'd like.", {"force": "down"}),
    ("bathing", "The retreat phase can be slower.", {"wp.velocity": "5,9,13,17,18,19",
                                                     "wp.velocity.dir": "down"}),
    ("bathing", "On the final retract, go slower.", {"wp.velocity": "17,18,19",
                                                     "wp.velocity.dir": "down"}),
    # a move said of a thing not in the scene is not done, and what else is said of it waits
    (FLORIST, "Go around the price gun more slowly.", {"clarify": "yes"}),
    (HAND_SPLINT, "Could you do up the strap on my ankle too?", {"clarify": "yes"}),
    ("feeding", "The return stroke to the bowl can be quicker.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
    ("scratching", "That's real hard.", {"force": "down"}),  # "real" for "really"
    # (after heldout53 and 54 were measured) the weather again, and "hear it" is two words
    ("feeding", "Is it meant to brighten up this afternoon?", {}),
    ("scratching", "I can hear it now.", {}),
]


HEEL_PADS = "cases/heldout51/scenes/heel-pad-dressing.yaml"  # right heel, then left: 7, 8 between
CAST = "cases/heldout51/scenes/cast-edge-care.yaml"  # hand, then elbow: 7, 8 between
ROUND_TWENTY_SEVEN_TRANSFER_PHENOMENA = [
    # the moves from one place worked on to the next are a stage of their own, and its places
    # are not where the change goes
    (HEEL_PADS, "Be quicker going from one foot to the other.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "up"}),
    (HEEL_PADS, "Don't dawdle when you switch over to the other foot.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "up"}),
    (HEEL_PADS, "Slow down moving across from the right heel to the left.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "down"}),
    (HEEL_PADS, "Going back and forth between my feet, go faster.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "up"}),
    (CAST, "Slower when you move from my thumb over to my elbow.",
     {"wp.velocity": "7,8", "wp.velocity.dir": "down"}),
    # ... but between two places on the person is a place, and so is a trip to the person
    (HEEL_PADS, "Gentler between my toes.", {"right toes.force": "down",
                                             "left toes.force": "down"}),
    ("feeding", "Slower going from the bowl to my mouth.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),
    ("feeding", "Faster heading from my mouth to the bowl.",
     {"wp.velocity": BACK_TRIP, "wp.velocity.dir": "up"}),
]


HEARING = "cases/heldout55/scenes/hearing-aids.yaml"  # one aid in each ear, the right first
TICKETS = "cases/heldout55/scenes/station-ticket-machine.yaml"  # a "touch screen"
BROWS = "cases/heldout56/scenes/brow-groom.yaml"
BED_RAIL = "cases/heldout56/scenes/hospital-bed-rail.yaml"  # wiping the rail; an IV pole
ROUND_TWENTY_SEVEN_HELDOUT55_56_PHENOMENA = [
    # overshooting toward a place is too close to it
    (BROWS, "You're wandering too far out toward my temple.", {"right temple.attract": "down"}),
    (BROWS, "Go less far towards my temple.", {"right temple.attract": "down"}),
    # a name said to the robot between a complaint and its fix does not part them
    ("feeding", "You're digging that spoon into me lips, pet. Softer.", {"mouth.force": "down"}),
    # "a touch" is an amount, even where a thing is called a touch screen
    (TICKETS, "Lighter, just a touch.", {"force": "down"}),
    (TICKETS, "Slow down by the touch screen.", {"touch screen.velocity": "down"}),
    # a plural place worked on each side is both sides; so is the head
    (HEARING, "Gentler in my ears, please.", {"right ear.force": "down",
                                              "left ear.force": "down"}),
    (HEARING, "Softer in my ear.", {"right ear.force": "down"}),
    # what it is doing, then how: a complaint
    ("scratching", "It's rubbing a little bit hard.", {"force": "down"}),
    ("bathing", "You're wiping a bit fast.", {"velocity": "down"}),
    # turning a quantity back is turning it down; pushing down more is more force
    ("bathing", "Could you wind the pace back a little?", {"velocity": "down"}),
    ("bathing", "Bring the pressure back up.", {"force": "up"}),
    ("bathing", "Press down slightly more.", {"force": "up"}),
    # a quick trip back to the start once the work is done is the last retreat, faster
    (TICKETS, "Zip back to the start once you're done.",
     {"wp.velocity": "24,25", "wp.velocity.dir": "up"}),
    # a place's own verb: leaving it, said with how fast, is the retreat from it
    (HEARING, "Come away from my ear more gently.", {"wp.velocity": "8,9,10,11,12",
                                                     "wp.velocity.dir": "down"}),
    (HEARING, "Come away from my ear a little.", {"right ear.attract": "down"}),
    # out from a place is away from it; skimming a place is too close to it
    (HEARING, "Stay further out from my cheek.", {"right cheek.attract": "down"}),
    (HEARING, "You're grazing my cheek.", {"right cheek.attract": "down"}),
    # "come in lower" is a way to go; "father back" was heard for further back
    (HEARING, "Come in a touch lower.", {"shift": "down"}),
    (HEARING, "tuck it father back please", {"shift": "back"}),
    # how close it is, said of how it feels, is no move
    (BROWS, "Slower, I don't like anything that close to my eyes.", {"velocity": "down"}),
    ("feeding", "You're getting awful close to my face, ease back.", {"mouth.attract": "down"}),
    ("feeding", "Bring it up to my gob.", {"mouth.attract": "up"}),
    # the rail being wiped is the surface, not the pole; a drip stand is the IV pole
    (BED_RAIL, "A bit lighter along the rail.", {"force": "down"}),
    (BED_RAIL, "Keep clear of the drip stand.", {"IV pole.attract": "down"}),
    # after a step up the arm, "above the elbow" says how far
    ("bathing", "Go further up my arm, above the elbow.", {"left shoulder.attract": "up"}),
    # stories and one's own doings are no requests; a multiple of the "seed" is of the speed
    ("scratching", "You know, we used to have a cat that scratched the sofa like this.", {}),
    ("scratching", "Sorry, I was just sneezing.", {}),
    ("bathing", "go at double the seed", {"velocity": "up"}),
    ("bathing", "That's not the thing I was after.", {"clarify": "yes"}),
]


SHAMPOO_ROOTS = "cases/heldout57/scenes/dry-shampoo.yaml"  # a crown, a hairline; leaves at 21, 22
KNEE_PHYSIO = "cases/heldout57/scenes/knee-physio.yaml"
CAST_WASH = "cases/heldout58/scenes/forearm-cast-wash.yaml"
PEW = "cases/heldout58/scenes/pew-book-ledge.yaml"  # no cross on it
LUMBAR = "cases/heldout58/scenes/seated-lumbar-stretch.yaml"
ROUND_TWENTY_SEVEN_HELDOUT57_58_PHENOMENA = [
    # how someone is, then what to do: the change, everywhere
    ("scratching", "She's got really delicate skin, so much gentler please.", {"force": "down"}),
    # "kinda" grades a complaint; "one more notch" repeats
    ("bathing", "It's still kinda slow.", {"velocity": "up"}),
    # both quantities of one verb
    ("bathing", "Lower the speed and the pressure.", {"velocity": "down", "force": "down"}),
    ("bathing", "Ease it off a touch.", {"force": "down"}),
    ("bathing", "Halve the wiping rate.", {"velocity": "down"}),
    ("bathing", "Get your skates on.", {"velocity": "up"}),
    # the crown is on the head, and "on top" is the crown where there is one
    (SHAMPOO_ROOTS, "A little slower on top.", {"crown.velocity": "down"}),
    (SHAMPOO_ROOTS, "Gentler on my crown.", {"crown.force": "down"}),
    # once it is done, the leaving is the last one
    (SHAMPOO_ROOTS, "Once you've finished, back away slower.",
     {"wp.velocity": "21,22", "wp.velocity.dir": "down"}),
    # the landing is the approach
    (KNEE_PHYSIO, "Take it slower lowering onto my knee.",
     {"wp.velocity": "1,2,6,7,11,12", "wp.velocity.dir": "down"}),
    (KNEE_PHYSIO, "You come in onto my leg a bit fast.",
     {"wp.velocity": "1,2,6,7,11,12", "wp.velocity.dir": "down"}),
    # said of what it does, with a grade: a complaint
    ("bathing", "You move a bit slow.", {"velocity": "up"}),
    ("bathing", "It wipes a little bit hard.", {"force": "down"}),
    # a place said with the change before it, and a reason after
    (KNEE_PHYSIO, "Press in a bit more on the thigh, it's all knotted.",
     {"right thigh.force": "up"}),
    # a cry before a complaint and its fix
    (CAST_WASH, "Ouch, my fingers are tender, softer there.", {"right fingers.force": "down"}),
    # heard badly: a side, the upper arm, a dropped h
    (LUMBAR, "gentler on the write hip", {"right hip.force": "down"}),
    (CAST_WASH, "slower on the up her arm", {"right upper arm.velocity": "down"}),
    (SHAMPOO_ROOTS, "gentler along the airline", {"hairline.force": "down"}),
    # nothing tender there is no reason to be gentle
    (SHAMPOO_ROOTS, "Quicker at the back of my head, nothing tender there.",
     {"back of the head.velocity": "up"}),
    # a thing not there, named with how it looks
    (PEW, "Go round the small wooden bell slowly.", {"clarify": "yes"}),
    # sharpish is quickly; no need to creep says the same again
    ("scratching", "Come in sharpish at the start, no need to creep up on me.",
     {"wp.velocity": "1,2", "wp.velocity.dir": "up"}),
    # news of the birds; "before it gets dark" is no approach
    ("feeding", "Oh look, the robins are back on the fence!", {}),
    ("bathing", "Hurry up a bit, I'd like to be done before it gets dark.", {"velocity": "up"}),
    # a place said alone, then what to do with it
    ("bathing", "Wrist pressure, halve it.", {"left wrist.force": "down"}),
]


SNACK_KIOSK = "cases/heldout60/scenes/cinema-snack-kiosk.yaml"  # popcorn and card machines
FERRY_TABLE = "cases/heldout59/scenes/ferry-cafe-table.yaml"
ROUND_TWENTY_SEVEN_HELDOUT59_60_PHENOMENA = [
    # a Scots stop said with "the noo", and Scots words for the rest
    ("scratching", "Och, stop it the noo.", {"stop": "yes"}),
    ("feeding", "Gang canny when ye're bringin' it ower tae me.",
     {"wp.velocity": "5,6,12,13,19,20", "wp.velocity.dir": "down"}),
    ("scratching", "Ye're on the bone, move aff it a wee bit.", {"left wrist.attract": "down"}),
    # terse numbers: a share of a quantity, a multiple of the current one
    ("bathing", "Speed: minus a quarter.", {"velocity": "down"}),
    ("bathing", "Pressure, two times current.", {"force": "up"}),
    ("feeding", "Initial approach: slower.", {"wp.velocity": "1,2", "wp.velocity.dir": "down"}),
    ("feeding", "Return-to-bowl trip: quicker.", {"wp.velocity": BACK_TRIP,
                                                   "wp.velocity.dir": "up"}),
    # clearance is distance; whizzing about is too fast; a look that was off asks
    ("bathing", "Increase the gap from my wrist.", {"left wrist.attract": "down"}),
    ("bathing", "It's zooming around all over the place.", {"velocity": "down"}),
    ("bathing", "That stroke looked a bit off.", {"clarify": "yes"}),
    # a server's "coming right up" is no way to go; the other left is the right
    (SNACK_KIOSK, "One hot dog, coming right up.", {}),
    # a thing of a kind the scene does not have, though it has others of that name (with one
    # thing of that name, "the daw handle" is more likely the door handle misheard)
    (SNACK_KIOSK, "Slower past the slush machine.", {"clarify": "yes"}),
    (SNACK_KIOSK, "Slower past the popcorn machine.", {"popcorn machine.velocity": "down"}),
    # "right there" after a change says where it goes; news of family is no request
    ("scratching", "Yes, that's it, press a touch harder right there on my wrist.",
     {"left wrist.force": "up"}),
    ("scratching", "Keep it right there.", {"clarify": "yes"}),
    ("scratching", "My nephew's a porter at the General, you know.", {}),
]

# Round 28, written from the phenomena left open in the last note (no new set seen yet)
ROUND_TWENTY_EIGHT_LEFT_OPEN_PHENOMENA = [
    # a topic said with "-wise" or "in terms of" names what "it" is
    ("bathing", "Knock it up by twenty percent, speed-wise.", {"velocity": "up"}),
    ("bathing", "Pressure-wise, knock it down a touch.", {"force": "down"}),
    ("bathing", "In terms of pressure, take it down a touch.", {"force": "down"}),
    # "crank it up" with nothing before it: up, but of what? ask
    ("bathing", "Crank it up a bit.", {"clarify": "yes"}),
    ("bathing", "Bump it up by twenty percent.", {"clarify": "yes"}),
    # deeper into a muscle is harder, deeper into a place is further in
    ("bathing", "Can you go a bit deeper into the muscle?", {"force": "up"}),
    ("bathing", "Work deeper into the knots, please.", {"force": "up"}),
]

CALF_WRAP = "cases/heldout62/scenes/calf-wrap-off.yaml"
CALLUS = "cases/heldout61/scenes/callus-pumice.yaml"
BIKE_BENCH = "cases/heldout62/scenes/bicycle-workshop-bench.yaml"
# Round 28, after heldout61 and 62 were measured (in my own words, not theirs)
ROUND_TWENTY_EIGHT_HELDOUT61_62_PHENOMENA = [
    # a topic said first, an amount said after, a grade heard without its "a"
    ("bathing", "Pressure, double it.", {"force": "up"}),
    ("bathing", "Slower, by thirty percent.", {"velocity": "down"}),
    ("bathing", "go little slow or", {"velocity": "down"}),
    # easy round a place; crank it right up is no move up; a squeeze is pressure, or a verb
    ("bathing", "Easy around my elbow, it's tender.", {"left elbow.force": "down"}),
    ("bathing", "Way too slow, crank it right up.", {"velocity": "up"}),
    ("bathing", "Not so much squeeze, thanks.", {"force": "down"}),
    ("bathing", "Could you squeeze some more soap on first?", {}),
    # a "right" that opens talk; an errand for a person; a "please" between a change and its place
    ("bathing", "Right, what's for tea tonight?", {}),
    ("bathing", "Could somebody fetch me a towel?", {}),
    ("bathing", "Faster, please, but only at my wrist.", {"left wrist.velocity": "up"}),
    ("feeding", "Slow down right at my lips.", {"mouth.velocity": "down"}),
    # speech damage: a place said alike from another vowel, "to ruff", "press her"
    (CALF_WRAP, "Go slower round the uncle.", {"left ankle.velocity": "down"}),
    (CALF_WRAP, "to ruff round my knee", {"left knee.force": "down"}),
    (CALF_WRAP, "press her on the knee please", {"left knee.force": "up"}),
    # leaving said as carrying it away, or twice ("when you're finished, pull away")
    (CALF_WRAP, "Taking it away, go faster.", {"wp.velocity": "10,11", "wp.velocity.dir": "up"}),
    ("cases/heldout61/scenes/beard-trim.yaml", "When you're finished, pull away nice and slow.",
     {"wp.velocity": "10,11", "wp.velocity.dir": "down"}),
    # the tip of a place is that place; the whole foot is every place worked on
    (CALLUS, "Keep off the tip of my big toe.", {"left big toe.attract": "down"}),
    (CALLUS, "Much slower on my foot.", {"velocity": "down"}),
    # someone else's coming; higher on a place in a framed scene is the frame's up
    ("cases/heldout61/scenes/pottery-wheel-bench.yaml",
     "Hurry up please, I've got a student coming in soon.", {"velocity": "up"}),
    ("cases/heldout62/scenes/sling-strap.yaml", "Sit a little higher on my shoulder.",
     {"shift.up": "up"}),
    # the dirt is why; the stuff is not the thing named after it; tight against; crowd it
    (BIKE_BENCH, "Press firmer, the grease is really stuck on.", {"force": "up"}),
    (BIKE_BENCH, "You're spreading the oil around, scrub harder.", {"force": "up"}),
    (BIKE_BENCH, "Get in tight against the vice.", {"bench vice.attract": "up"}),
    (BIKE_BENCH, "Go slower by the degreaser and don't crowd it.",
     {"degreaser bottle.velocity": "down", "degreaser bottle.attract": "down"}),
]

# a thing's name the recogniser broke into other words; a place heard as another word after "my"
GARDEN_BOX = "cases/heldout38/scenes/garden-storage-box-lid.yaml"
READING_TABLE = "cases/heldout49/scenes/library-reading-table.yaml"
ROUND_TWENTY_EIGHT_BROKEN_NAMES = [
    (GARDEN_BOX, "go slower passed the what a ring can", {"watering can.velocity": "down"}),
    ("cases/heldout57/scenes/caravan-dinette-table.yaml",
     "be gentler round the sort and pepper pots", {"salt and pepper pots.force": "down"}),
    (READING_TABLE, "keep away from the read in lamp", {"reading lamp.attract": "down"}),
    (READING_TABLE, "slower near the keyboard", {"clarify": "yes"}),  # one word: another thing
    (CALLUS, "not so close to my toast", {"left big toe.attract": "down"}),
    (CALLUS, "I burnt my toast this morning.", {}),  # news, no request: the toast it is
    ("bathing", "Contact force, times two on the wipe.", {"force": "up"}),
    # the runs between passes, said as between the strokes or the start of the next one
    ("bathing", "Go quicker in between the strokes.",
     {"wp.velocity": "5,6,9,10,13,14", "wp.velocity.dir": "up"}),
    ("bathing", "Speed up when you lift off to start the next stroke.",
     {"wp.velocity": "5,6,9,10,13,14", "wp.velocity.dir": "up"}),
    # terse numbers: a share off a topic, half as fast again, "3x", "not quite so" is a little
    ("bathing", "Pressure: take twenty percent off.", {"force": "down"}),
    ("bathing", "Half as quick again, please.", {"velocity": "up"}),
    ("bathing", "Three-x pace, please.", {"velocity": "up"}),
    ("bathing", "It's a lot of force for my old skin.", {"force": "down"}),
    # leaving said as lifting away, or as done with a place
    ("bathing", "Slower as you lift away, please.",
     {"wp.velocity": "5,9,13,17,18,19", "wp.velocity.dir": "down"}),
    ("bathing", "Once you've done my elbow, whizz back out quicker.",
     {"wp.velocity": "17,18,19", "wp.velocity.dir": "up"}),
    # after heldout63 to 66: no need to race, hold your horses, a decimal in words, scale by,
    # a check asked of a person
    ("bathing", "Honestly, no need to race.", {"velocity": "down"}),
    ("bathing", "Hold your horses a bit.", {"velocity": "down"}),
    ("bathing", "Pressure times one point five.", {"force": "up"}),
    ("bathing", "Scale the speed by 2.", {"velocity": "up"}),
    ("bathing", "Could someone check the camera's on?", {}),
    ("bathing", "No need to hang about, go quicker on the way back.",
     {"wp.velocity": "5,9,13,17,18,19", "wp.velocity.dir": "up"}),
    # the frame model's own examples: "awful" says too, and being battered is too hard
    ("bathing", "You're awful slow.", {"velocity": "up"}),
    ("bathing", "I'm getting a bit battered here.", {"force": "down"}),
    ("bathing", "I'm being squashed near my elbow.", {"left elbow.force": "down"}),
    ("bathing", "I got battered at rugby years ago.", {}),
]


def test_not_quite_so_and_a_share_off_are_small_steps() -> None:
    li = LocalInterpreter()
    ctx = Context(load_scene("bathing"))
    assert li.interpret("Not quite so hard.", ctx).modification.force == pytest.approx(1 / 1.4)
    assert li.interpret("Pressure: take twenty percent off.", ctx).modification.force \
        == pytest.approx(0.8)
    assert li.interpret("Half as quick again, please.", ctx).modification.velocity \
        == pytest.approx(1.5)
    assert li.interpret("Speed times two point five.", ctx).modification.velocity \
        == pytest.approx(2.5)


def test_a_tiny_smidgen_more_and_a_word_of_praise_before_it() -> None:
    first = ask("bathing", "Press harder.")
    ctx = Context(load_scene("bathing"), (Exchange("Press harder.", first),))
    li = LocalInterpreter()
    assert li.interpret("Ooh, a tiny smidgen more than that.", ctx).modification.force \
        == pytest.approx(1.15)
    assert li.interpret("Grand, a touch more.", ctx).modification.force == pytest.approx(1.2)


def test_changes_at_places_close_together_add_up_to_no_more_than_asked() -> None:
    scene = load_scene(CALLUS)
    reply = LocalInterpreter().interpret("Go a lot slower around my ankle and heel.",
                                         Context(scene))
    assert set(reply.modification.landmarks) == {"left ankle", "left heel"}
    ratio = edit(scene.trajectory, scene.landmarks, reply.modification).trajectory.v \
        / scene.trajectory.v
    assert ratio.min() == pytest.approx(1 / 2.5, rel=0.03)  # the asked-for 2.5, not more


def test_an_answer_naming_a_quantity_eases_it_and_the_other_left_is_right() -> None:
    unsure = ("Hmm, I don't like that.", "global:\n    clarification: true\nWhat should I change?")
    r = ask("bathing", "The pushing, I think.", (unsure,), pending="What should I change?")
    assert effects(r) == {"force": "down"}
    r = ask("bathing", "Just the speed, it's too much.", (unsure,), pending="What should I change?")
    assert effects(r) == {"velocity": "down"}
    left = ("Shift over to the left a bit.", "global:\n    shift:\n        left: 0.01\nOkay.")
    shift = ask(FERRY_TABLE, "Sorry, the other left.", (left,)).modification.shift
    assert shift.get("right", 0.0) > 0 or shift.get("left", 0.0) < 0, shift


@pytest.mark.parametrize("utterance", ["It was her wrist he meant, not the elbow.",
                                       "It's my wrist, not the elbow."])
def test_it_is_this_place_not_that_one_moves_the_last_change(utterance: str) -> None:
    gentler = ("Be gentler on the elbow.", "left elbow:\n    force: 1/2.0\nGentler at your elbow.")
    assert effects(ask("bathing", utterance, (gentler,))) == {"left elbow.force": "up",
                                                             "left wrist.force": "down"}


def test_drop_the_speed_to_a_third_is_a_third_of_it() -> None:
    assert ask("scratching", "Drop the speed to a third.").modification.velocity == \
        pytest.approx(1 / 3)


def test_another_notch_and_put_it_back() -> None:
    faster = ("Faster.", "global:\n    velocity: 2.0\nFaster.")
    assert effects(ask("scratching", "Another notch up on that.", (faster,))) == {
        "velocity": "up"}
    away = ("Keep away from my wrist.", "left wrist:\n    attract: 1/2.0\nGiving it room.")
    assert effects(ask("scratching", "Put it back how it was.", (away,))) == {
        "left wrist.attract": "up"}


@pytest.mark.parametrize(("first", "raw"), [
    ("Slower coming in.", "waypoint 1:\n    velocity: 1/2.0\nwaypoint 2:\n    velocity: 1/2.0\n"
                          "Slower on the way in."),
    ("Slower near my wrist.", "left wrist:\n    velocity: 1/2.0\nSlower at your wrist."),
])
def test_no_i_meant_a_stage_moves_the_last_change_there(first: str, raw: str) -> None:
    m = ask("bathing", "No, sorry, I meant on the way back.", ((first, raw),)).modification
    back = {5, 9, 13, 17, 18, 19}  # bathing: each trip away from the arm
    assert {i for i, w in m.waypoints.items() if w.velocity == pytest.approx(0.5)} == back
    undone = [w.velocity for i, w in m.waypoints.items() if i not in back] + [
        c.velocity for c in m.landmarks.values()]
    assert undone and all(v == pytest.approx(2.0) for v in undone)


def test_i_meant_the_other_side_turns_the_last_move() -> None:
    right = ("Move a little to the right.", "global:\n    shift:\n        right: 0.01\nRight.")
    m = ask(BACK_ZIP, "No, sorry, I meant my left.", (right,)).modification
    assert m.shift["left"] == pytest.approx(0.02)  # the move back, and as far again the other way


def test_another_notch_down_and_an_actual_correction() -> None:
    slower = ("Go a bit slower.", "global:\n    velocity: 1/1.4\nSlower.")
    assert effects(ask("scratching", "Can you take it down another notch?", (slower,))) == {
        "velocity": "down"}
    gentler = ("Gentler on my wrist, please.", "left wrist:\n    force: 1/2.0\nGentler.")
    assert effects(ask("scratching", "Oh, sorry, no, I actually meant the elbow.", (gentler,))) \
        == {"left wrist.force": "up", "left elbow.force": "down"}


def test_back_to_how_it_was_before_undoes() -> None:
    harder = ("Press harder.", "global:\n    force: 2.0\nPressing harder.")
    m = ask("scratching", "Can we go back to how hard it was before?", (harder,)).modification
    assert m.force == pytest.approx(0.5)


def test_a_to_fraction_is_that_share() -> None:
    m = ask("scratching", "Bring the speed down to two thirds.").modification
    assert m.velocity == pytest.approx(2 / 3)


def test_roll_that_back_undoes_and_overshot_steps_back() -> None:
    harder = ("Double the force.", "global:\n    force: 2.0\nI'll press twice as hard.")
    assert ask("scratching", "Roll that one back.", (harder,)).modification.force \
        == pytest.approx(0.5)
    m = ask("scratching", "Overshot. Bring it down a bit.", (FASTER,)).modification
    assert 0.5 < m.velocity < 1.0 and not m.shift and not m.landmarks


def test_a_contact_force_in_newtons_is_the_factor_to_it() -> None:
    # scratching presses at 2 N: four newtons is twice that, one newton half
    assert ask("scratching", "Set the contact force to four newtons.").modification.force \
        == pytest.approx(2.0)
    assert ask("scratching", "Press with about 1 newton.").modification.force \
        == pytest.approx(0.5)


# every table above: (scene, utterance, the effects a correct reply has)
@pytest.mark.parametrize(("scene", "utterance", "expected"), [
    *PUSHING_A_TOOL_INTO_A_PLACE_IS_FORCE_THERE,
    *STROKES_SPLIT_WORDS_AND_CAREFUL_STAGES,
    *REASONS_THERE_TASKS_ARRIVALS_AND_THE_WORK_ITSELF,
    *ROUND_NINE_DEV4_PHENOMENA,
    *ROUND_NINE_DEV5_PHENOMENA,
    *ROUND_NINE_DEV5_SECOND_BATCH,
    *ROUND_NINE_HELDOUT11_12_PHENOMENA,
    *ROUND_NINE_HELDOUT13_PHENOMENA,
    *ROUND_NINE_HELDOUT14_PHENOMENA,
    *ROUND_NINE_HELDOUT15_PHENOMENA,
    *ROUND_TEN_HELDOUT17_PHENOMENA,
    *ROUND_TWELVE_HELDOUT18_PHENOMENA,
    *ROUND_THIRTEEN_HELDOUT19_PHENOMENA,
    *ROUND_FOURTEEN_OLDER_SETS_PHENOMENA,
    *ROUND_FIFTEEN_HELDOUT20_PHENOMENA,
    *ROUND_SIXTEEN_HELDOUT21_PHENOMENA,
    *ROUND_SEVENTEEN_HELDOUT22_23_PHENOMENA,
    *ROUND_EIGHTEEN_HELDOUT24_26_PHENOMENA,
    *ROUND_NINETEEN_HELDOUT25_28_PHENOMENA,
    *ROUND_TWENTY_HELDOUT29_30_PHENOMENA,
    *ROUND_TWENTY_ONE_HELDOUT31_32_PHENOMENA,
    *ROUND_TWENTY_TWO_HELDOUT35_36_PHENOMENA,
    *ROUND_TWENTY_THREE_HELDOUT37_40_PHENOMENA,
    *ROUND_TWENTY_FOUR_HELDOUT41_42_PHENOMENA,
    *ROUND_TWENTY_FIVE_HELDOUT43_44_PHENOMENA,
    *ROUND_TWENTY_SIX_HELDOUT47_48_PHENOMENA,
    *ROUND_TWENTY_SEVEN_TRANSFER_PHENOMENA,
    *ROUND_TWENTY_SEVEN_HELDOUT55_56_PHENOMENA,
    *ROUND_TWENTY_SEVEN_HELDOUT57_58_PHENOMENA,
    *ROUND_TWENTY_SEVEN_HELDOUT59_60_PHENOMENA,
    *ROUND_TWENTY_EIGHT_LEFT_OPEN_PHENOMENA,
    *ROUND_TWENTY_EIGHT_HELDOUT61_62_PHENOMENA,
    *ROUND_TWENTY_EIGHT_BROKEN_NAMES,
])
def test_phenomena(scene: str, utterance: str, expected: dict[str, str]) -> None:
    check_effects(scene, utterance, expected)


def test_negative_opens_a_correction_and_better_before_of_a_place_undoes() -> None:
    # "negative" is a radio operator's "no", not a name called out to someone else
    slower = ("Slower by the bowl.", "bowl:\n    velocity: 1/2.0\nOkay.")
    r = ask("feeding", "Negative, I meant by my mouth.", (slower,))
    assert effects(r) == {"bowl.velocity": "up", "mouth.velocity": "down"}
    # it was better there before: the change there, undone
    gentler = ("Softer in my right ear.", "right ear:\n    force: 1/2.0\nOkay.")
    assert effects(ask(HEARING, "No, it was better in that ear before.", (gentler,))) == {
        "right ear.force": "up"}
