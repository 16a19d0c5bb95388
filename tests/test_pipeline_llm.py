"""The LLM interpreter with a scripted model: parsing, bounded re-asks, safe fallbacks, stop."""

from __future__ import annotations

from pathlib import Path

import pytest

from bridge_hri.dialogue.log import SessionLog, read_log
from bridge_hri.dialogue.session import Session
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import DIDNT_CATCH, Context, Interpreter
from bridge_hri.interpret.llm import RAW_SEPARATOR, LLMInterpreter
from bridge_hri.llm.base import LLMServerError, LLMTimeout
from bridge_hri.llm.fake import ScriptedLLM
from bridge_hri.scene import Scene

GOOD = "```yaml\nleft wrist:\n    force: 1/2.0\n```\nI'm pressing more gently on your wrist."


def test_valid_reply(line_scene: Scene) -> None:
    llm = ScriptedLLM([GOOD])
    interp = LLMInterpreter(llm)
    reply = interp.interpret("Softer on my wrist.", Context(line_scene))
    assert isinstance(interp, Interpreter)
    assert reply.changes and reply.confidence == 1.0 and reply.error is None
    assert reply.modification.landmarks["left wrist"].force == pytest.approx(0.5)
    assert reply.sentence == "I'm pressing more gently on your wrist." and reply.raw == GOOD
    assert set(reply.timings) == {"llm", "parse"}
    assert len(llm.requests) == 1 and llm.requests[0].grammar is None


def test_prose_around_the_yaml_is_tolerated(line_scene: Scene) -> None:
    raw = ("Sure! Here is the change:\n```yaml\nglobal:\n    velocity: 2.0\n```\n"
           "I'm going twice as fast.")
    reply = LLMInterpreter(ScriptedLLM([raw])).interpret("Faster.", Context(line_scene))
    assert reply.modification.velocity == 2.0 and reply.sentence == "I'm going twice as fast."


@pytest.mark.parametrize("bad, why", [
    ("global:\n  velocity: [2.0\nFaster.", "not valid YAML"),
    ("left knee:\n    force: 2.0\nHarder on your knee.", "not a landmark"),
    ("waypoint 9:\n    force: 2.0\nHarder.", "no such waypoint"),
    ("global:\n    shift:\n        forward: 0.02\nMoving forward.", "not defined for this scene"),
    ("global:\n    speed: 2.0\nFaster.", "unknown field"),
    ("global:\n    clarification: true\n", "needs a question"),
    ("I'm slowing down.", "a sentence without a YAML change"),
])
def test_invalid_reply_is_reasked_with_the_error(line_scene: Scene, bad: str, why: str) -> None:
    llm = ScriptedLLM([bad, GOOD])
    reply = LLMInterpreter(llm).interpret("Softer on my wrist.", Context(line_scene))
    assert reply.changes and reply.error is None
    assert len(llm.requests) == 2
    second = llm.requests[1].messages
    assert second[-2].role == "assistant" and second[-2].content == bad
    assert why in second[-1].content


def test_gives_up_after_two_reasks(line_scene: Scene) -> None:
    bad = "left knee:\n    force: 2.0\n"
    llm = ScriptedLLM([bad, bad, bad, GOOD])
    reply = LLMInterpreter(llm).interpret("Harder on my knee.", Context(line_scene))
    assert len(llm.requests) == 3  # the first try and two re-asks
    assert reply.clarification and not reply.changes and reply.sentence == DIDNT_CATCH
    assert reply.confidence == 0.0 and reply.error is not None and "3 attempts" in reply.error
    assert reply.raw.count(RAW_SEPARATOR) == 2


@pytest.mark.parametrize("exc", [LLMTimeout("no answer within 1 s"),
                                 LLMServerError("HTTP 500", status=500)])
def test_backend_errors_give_the_safe_reply(line_scene: Scene, exc: Exception) -> None:
    reply = LLMInterpreter(ScriptedLLM([exc])).interpret("Faster.", Context(line_scene))
    assert reply.sentence == DIDNT_CATCH and not reply.changes
    assert reply.error == str(exc) and reply.confidence == 0.0


def test_explicit_stop_never_calls_the_model(line_scene: Scene) -> None:
    llm = ScriptedLLM([GOOD])
    reply = LLMInterpreter(llm).interpret("Stop!", Context(line_scene))
    assert reply.stop and llm.requests == []
    # "stop here" is positional: it goes to the model
    LLMInterpreter(llm).interpret("Stop here.", Context(line_scene))
    assert len(llm.requests) == 1


def test_empty_output_means_ignore(line_scene: Scene) -> None:
    reply = LLMInterpreter(ScriptedLLM([""])).interpret("I'm happy today.", Context(line_scene))
    assert not reply.changes and not reply.clarification and reply.sentence == ""
    assert reply.error is None and reply.confidence == 1.0


def test_pending_question_uses_the_second_stage_prompt(line_scene: Scene) -> None:
    llm = ScriptedLLM([GOOD])
    ctx = Context(line_scene, pending_question="What should I change at your wrist?")
    LLMInterpreter(llm).interpret("Gentler.", ctx)
    prompt_text = llm.requests[0].prompt
    assert "You asked" in prompt_text and "What should I change at your wrist?" in prompt_text
    assert "Irrelevant utterances" not in prompt_text  # not the long first-stage prompt


def test_grammar_is_sent_when_asked(line_scene: Scene) -> None:
    llm = ScriptedLLM([GOOD])
    LLMInterpreter(llm, grammar=True).interpret("Softer.", Context(line_scene))
    g = llm.requests[0].grammar
    assert g is not None and '"left wrist"' in g and '"5"' in g and '"6"' not in g


@pytest.mark.parametrize("bad", [
    "global:\n  velocity: [2.0\nFaster.",  # malformed YAML
    "Of course, I'd be glad to help!",  # prose, no YAML
    "mouth:\n    attract: 2.0\nCloser to your mouth.",  # landmark not in the trajectory
])
def test_failures_end_in_a_safe_reply_and_a_log_entry(line_scene: Scene, tmp_path: Path,
                                                      bad: str) -> None:
    log = tmp_path / "s.jsonl"
    with Session(line_scene, LLMInterpreter(ScriptedLLM([bad] * 3)),
                 log=SessionLog(log)) as session:
        turn = session.handle("Something.")
    assert turn.spoken == DIDNT_CATCH and not turn.changed and turn.reply.error
    entry = read_log(log)[-1]
    assert entry["kind"] == "turn" and entry["utterance"] == "Something."
    assert entry["changed"] is False and bad.split("\n")[0] in entry["raw"]


def test_works_on_a_builtin_scene_with_frame() -> None:
    scene = load_scene("table-wiping")
    raw = "```yaml\nglobal:\n    shift:\n        left: 0.02\n```\nMoving a little to the left."
    reply = LLMInterpreter(ScriptedLLM([raw])).interpret("More to the left.", Context(scene))
    assert reply.modification.shift == {"left": pytest.approx(0.02)}
