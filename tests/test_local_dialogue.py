"""Local interpreter: history (more / less / undo / other way), answers, ASR repair, stop,
clarify vs ignore, confidence."""

from __future__ import annotations

import pytest

from bridge_hri.interpret.local.normalize import normalize, phonetic
from bridge_hri.interpret.stop import is_explicit_stop
from test_local_helpers import ask

FASTER = ("Go faster.", "global:\n  velocity: 2.0\nI'm going twice as fast.")
GENTLER_WRIST = ("Gentler on my wrist.", "left wrist:\n  force: 1/2.0\nI'll be gentler there.")
AWAY_MOUTH = ("Go further from my mouth.", "mouth:\n  attract: 1/2.0\nI'll keep away.")
SLOWER_BACK = ("Slower on the way back.",
               "waypoint 8:\n  velocity: 1/2.0\nwaypoint 9:\n  velocity: 1/2.0\nOkay.")


@pytest.mark.parametrize("utterance", ["A bit more.", "a little more please", "slightly more"])
def test_a_bit_more_is_a_smaller_repeat(utterance: str) -> None:
    r = ask("feeding", utterance, (FASTER,))
    assert 1.05 <= r.modification.velocity <= 1.8, r.raw


@pytest.mark.parametrize("utterance", ["More.", "keep going", "even more", "again", "more of that"])
def test_more_repeats_the_last_change(utterance: str) -> None:
    r = ask("feeding", utterance, (FASTER,))
    assert r.modification.velocity == pytest.approx(2.0), r.raw


def test_more_keeps_the_scope() -> None:
    r = ask("bathing", "more", (GENTLER_WRIST,))
    assert set(r.modification.landmarks) == {"left wrist"}
    assert r.modification.landmarks["left wrist"].force < 1 and r.modification.force == 1


def test_less_after_a_decrease_continues_it() -> None:
    r = ask("bathing", "Less.", (GENTLER_WRIST,))
    assert r.modification.landmarks["left wrist"].force < 1


def test_less_after_an_increase_steps_back() -> None:
    r = ask("feeding", "a bit less", (FASTER,))
    assert 0.6 < r.modification.velocity < 1.0


def test_even_slower_keeps_the_stage() -> None:
    r = ask("feeding", "even slower", (SLOWER_BACK,))
    assert set(r.modification.waypoints) == {8, 9} and r.modification.velocity == 1.0


@pytest.mark.parametrize("utterance", ["Undo that.", "forget what I just said", "never mind",
                                       "cancel that", "put it back the way it was",
                                       "scratch that"])
def test_undo_inverts(utterance: str) -> None:
    r = ask("feeding", utterance, (AWAY_MOUTH,))
    assert r.modification.landmarks["mouth"].attract == pytest.approx(2.0), r.raw
    assert "mouth" in r.sentence


def test_other_way_and_partial_undo() -> None:
    r = ask("feeding", "No, the other way.", (FASTER,))
    assert r.modification.velocity < 1
    r = ask("feeding", "that's too much", (FASTER,))
    assert 0.5 < r.modification.velocity < 1
    r = ask("feeding", "go back a little", (FASTER,))
    assert 0.5 < r.modification.velocity < 1


def test_reference_without_history_asks() -> None:
    for u in ("more", "undo that", "a bit less"):
        r = ask("bathing", u)
        assert r.clarification and not r.changes


def test_undo_reaches_past_a_question() -> None:
    q = ("This is weird.", "global:\n  clarification: true\nWhat would you like me to change?")
    r = ask("feeding", "undo", (FASTER, q))
    assert r.modification.velocity == pytest.approx(0.5)


def test_answer_read_in_the_question_context() -> None:
    q = ("My elbow feels strange.",
         "global:\n  clarification: true\nWhat would you like me to change about your elbow?")
    r = ask("bathing", "Be gentler.", (q,), pending=q[1].split("\n")[-1])
    assert set(r.modification.landmarks) == {"left elbow"}
    assert r.modification.landmarks["left elbow"].force < 1


def test_answer_with_only_a_place_combines_with_the_request() -> None:
    q = ("Go slower.", "global:\n  clarification: true\nWhere should I go slower?")
    r = ask("bathing", "Near my wrist.", (q,), pending="Where should I go slower?")
    assert set(r.modification.landmarks) == {"left wrist"}


def test_yes_to_a_specific_question() -> None:
    q = ("Hmm.", "global:\n  clarification: true\nWould you like me to slow down?")
    r = ask("feeding", "yes please", (q,), pending="Would you like me to slow down?")
    assert r.modification.velocity < 1


@pytest.mark.parametrize(("heard", "meant"), [
    ("go fast or", "faster"), ("be more jen tell", "gentle"), ("near my risk", "wrist"),
    ("slow her please", "slower"), ("the el bow", "elbow"), ("softer on my fore arm", "forearm"),
    ("less pleasure", "pressure"), ("harder on the soldier", "shoulder"),
])
def test_asr_repair(heard: str, meant: str) -> None:
    assert meant in normalize(heard).text.split()


def test_clean_text_is_not_repaired() -> None:
    for u in ("go a little faster please", "be gentler near my wrist", "I'm happy today",
              "stay away from my elbow", "what a lovely day"):
        assert normalize(u).repairs == ()


def test_phonetic_key() -> None:
    assert phonetic("gentle") == phonetic("jentell")
    assert phonetic("wrist") == phonetic("rest")
    assert phonetic("faster") != phonetic("master")


@pytest.mark.parametrize(("scene", "utterance", "quantity"), [
    ("feeding", "go fast or", "velocity"), ("bathing", "be more jen tell", "force"),
    ("bathing", "press harder near my risk", "force"), ("bathing", "slow her", "velocity"),
])
def test_damaged_utterances_still_change(scene: str, utterance: str, quantity: str) -> None:
    r = ask(scene, utterance)
    assert r.changes and quantity in r.modification.quantities()
    assert r.confidence < ask(scene, "go faster").confidence


@pytest.mark.parametrize("utterance", ["Stop!", "stop", "Stop now please", "halt", "freeze",
                                       "please stop", "stop it", "Stop moving"])
def test_explicit_stop(utterance: str) -> None:
    assert is_explicit_stop(utterance)
    r = ask("bathing", utterance)
    assert r.stop and r.confidence == 1.0


@pytest.mark.parametrize("utterance", ["stop here", "stop going near my elbow",
                                       "stop pressing so hard", "don't stop", "stop rushing"])
def test_not_a_stop(utterance: str) -> None:
    assert not ask("bathing", utterance).stop


@pytest.mark.parametrize("utterance", [
    "This doesn't feel good.", "Hmm, that's weird.", "I don't like that.",
    "Can you change something?", "Something is off.", "It feels strange.",
    "My wrist feels strange.", "What about my elbow?", "the pressure",
])
def test_unclear_asks_an_open_question(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert r.clarification and not r.changes, r.raw
    assert r.sentence.endswith("?")
    for word in ("speed", "fast", "slow", "force", "pressure", "press", "position", "closer",
                 "stop", "gentl", "hard", "soft", "velocity"):
        assert word not in r.sentence.lower(), (utterance, r.sentence)
    assert r.confidence < 0.8


def test_question_names_the_landmark() -> None:
    r = ask("bathing", "My wrist feels strange.")
    assert "wrist" in r.sentence
    r = ask("table-wiping", "hmm, the mug")
    assert r.clarification and "mug" in r.sentence


@pytest.mark.parametrize("utterance", [
    "I'm happy today.", "I'm sore.", "I feel fast right now.", "Thank you.", "Hello there",
    "What a lovely day", "Honey, can you pass me the remote?", "That's perfect.",
    "I had eggs for breakfast",
])
def test_small_talk_is_ignored(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert not r.changes and not r.clarification and not r.stop, r.raw
    assert r.sentence == ""


def test_every_reply_has_confidence_and_timing() -> None:
    for u in ("go faster", "hmm", "I'm happy", "stop", "more"):
        r = ask("bathing", u)
        assert 0.0 <= r.confidence <= 1.0
        assert r.timings["local"] >= 0 and r.source == "local"


def test_odd_input_never_raises() -> None:
    for u in ("", "   ", "!!!", "a" * 2000, "faster " * 200, "1/0", "ünïcödé wörds"):
        r = ask("bathing", u)
        assert not r.changes or r.confidence > 0


def test_answers_refer_to_the_asked_about_place() -> None:
    q = ("My elbow feels strange.",
         "global:\n  clarification: true\nWhat would you like me to change about your elbow?")
    r = ask("bathing", "move away from it", (q,), pending=q[1].split("\n")[-1])
    assert set(r.modification.landmarks) == {"left elbow"}
    r = ask("bathing", "nothing", (q,), pending=q[1].split("\n")[-1])
    assert not r.changes and not r.clarification


def test_graded_answer_to_a_specific_question() -> None:
    q = ("Hmm.", "global:\n  clarification: true\nWould you like me to slow down?")
    r = ask("feeding", "a little", (q,), pending="Would you like me to slow down?")
    assert 0.6 < r.modification.velocity < 0.9


def test_comma_keeps_changes_apart() -> None:
    r = ask("bathing", "a bit faster, and gentler on my wrist")
    assert r.modification.velocity > 1 and "left wrist" in r.modification.landmarks
    r = ask("feeding", "slower and gentler near my mouth")
    assert r.modification.velocity == 1.0 and r.modification.landmarks["mouth"].velocity < 1


@pytest.mark.parametrize("utterance", ["and a bit faster", "one and a half times faster",
                                       "Can you sing a song?", "press your hand here",
                                       "so after that go on"])
def test_repair_does_not_invent_words(utterance: str) -> None:
    from bridge_hri.interpret.local.interpreter import _KNOWN, _KNOWN_RX

    n = normalize(utterance, _KNOWN, ("sink", "laptop"), _KNOWN_RX)
    assert "undo" not in n.text and "sink" not in n.text and "pressure" not in n.text


def test_object_names_are_repaired_where_a_name_is_expected() -> None:
    assert "mug" in normalize("slower near the mog", extra=("coffee", "mug")).text.split()
    assert "laptop" in normalize("avoid the lab top", extra=("laptop",)).text.split()


@pytest.mark.parametrize("utterance", ["my son drives too fast", "I used to run fast",
                                       "The speed is fine", "the pressure is perfect",
                                       "I like the speed", "Thanks so much"])
def test_remarks_that_are_not_requests_change_nothing(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert not r.changes


def test_keep_going_after_a_stop_resumes_without_a_change() -> None:
    stop = ("Stop!", "global:\n  stop: true\nStopping now.")
    r = ask("feeding", "keep going", (FASTER, stop))
    assert not r.changes and not r.stop and not r.clarification
    assert ask("feeding", "keep going", (FASTER,)).modification.velocity > 1


def test_repair_without_rapidfuzz_gives_the_same_text(monkeypatch: pytest.MonkeyPatch) -> None:
    import bridge_hri.interpret.local.normalize as nz

    damaged = ["go fast or", "be more jen tell", "near my risk", "slower near the mog",
               "less presser", "softer on the fore arm", "I watched a movie last night"]
    with_rf = [nz.normalize(u, extra=("coffee", "mug")).text for u in damaged]
    monkeypatch.setattr(nz, "_Lev", None)
    assert [nz.normalize(u, extra=("coffee", "mug")).text for u in damaged] == with_rf
