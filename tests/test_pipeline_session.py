"""The dialogue session: accumulation, undo, the clarification loop, the strategies, the log."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bridge_hri.dialogue.log import SessionLog, read_log
from bridge_hri.dialogue.session import NOTHING_TO_UNDO, UNDONE, Session
from bridge_hri.errors import ConfigError
from bridge_hri.interpret.base import DIDNT_CATCH, Context, Reply
from bridge_hri.interpret.fake import FakeInterpreter
from bridge_hri.interpret.llm import LLMInterpreter
from bridge_hri.llm.fake import ScriptedLLM
from bridge_hri.scene import Scene

REPLIES = {
    "Go slower.": "global:\n    velocity: 1/2.0\nI'm slowing down by half.",
    "Even slower.": "global:\n    velocity: 1/1.5\nA little slower still.",
    "Harder.": "global:\n    force: 2.0\nI'm pressing twice as hard.",
    "Closer to my wrist.": "left wrist:\n    attract: 2.0\nComing closer to your wrist.",
    "This doesn't feel right.":
        "global:\n    clarification: true\nWhat would you like me to change?",
    "It's too rough.": "global:\n    force: 1/2.0\nI'm pressing more gently.",
    "Move forward.": "global:\n    shift:\n        forward: 0.02\nMoving forward.",
}


def fake() -> FakeInterpreter:
    return FakeInterpreter(REPLIES, name="fake:test")


def test_edits_accumulate_and_versions_count(line_scene: Scene) -> None:
    s = Session(line_scene, fake())
    v0 = line_scene.trajectory.v
    t1 = s.handle("Go slower.")
    t2 = s.handle("Even slower.")
    assert t1.changed and t2.changed and (t1.version, t2.version) == (1, 2)
    np.testing.assert_allclose(s.trajectory.v, v0 / 2 / 1.5)
    assert t2.before is t1.after and s.trajectory is t2.after
    assert s.scene.landmarks is line_scene.landmarks
    assert t1.spoken == "I'm slowing down by half."
    assert {"parse", "edit", "total"} <= set(t1.timings) and t1.latency_s >= 0


def test_undo_restores_the_exact_previous_trajectory(line_scene: Scene) -> None:
    s = Session(line_scene, fake())
    s.handle("Go slower.")
    mid = s.trajectory
    s.handle("Closer to my wrist.")
    u = s.undo()
    assert u.changed and u.spoken == UNDONE and s.trajectory is mid
    s.undo()
    assert s.trajectory is line_scene.trajectory
    assert s.undo().spoken == NOTHING_TO_UNDO and s.version == 4
    assert [t.utterance for t in s.history][-3:] == ["/undo", "/undo", "/undo"]


def test_undo_forgets_the_exchange_the_interpreter_sees(line_scene: Scene) -> None:
    s = Session(line_scene, fake())
    s.handle("Go slower.")
    s.handle("Harder.")
    s.undo()
    assert [e.utterance for e in s.context().history] == ["Go slower."]


def test_clarification_loop(line_scene: Scene) -> None:
    q = "What would you like me to change at your wrist?"
    llm = ScriptedLLM([
        f"global:\n    clarification: true\n{q}",
        "global:\n    clarification: true\nHow should it feel instead?",
        "left wrist:\n    force: 1/2.0\nI'm pressing more gently on your wrist.",
    ])
    s = Session(line_scene, LLMInterpreter(llm))
    t1 = s.handle("My wrist feels weird.")
    assert not t1.changed and t1.spoken == q and s.pending_question == q
    t2 = s.handle("It's just not right.")
    assert "You asked" in llm.requests[1].prompt and q in llm.requests[1].prompt
    assert s.pending_question == "How should it feel instead?" and not t2.changed
    t3 = s.handle("Softer, please.")
    assert "How should it feel instead?" in llm.requests[2].prompt
    assert t3.changed and s.pending_question is None
    np.testing.assert_allclose(s.trajectory.f[0], line_scene.trajectory.f[0] * 0.5)


def test_didnt_catch_does_not_open_a_clarification(line_scene: Scene) -> None:
    s = Session(line_scene, LLMInterpreter(ScriptedLLM(["nonsense: [", "x: [", "y: ["])))
    t = s.handle("Blargh.")
    assert t.spoken == DIDNT_CATCH and s.pending_question is None


def test_editor_error_gives_didnt_catch_and_no_change(line_scene: Scene) -> None:
    class Raw:  # an interpreter that skips the scene checks
        name = "raw"

        def interpret(self, utterance: str, context: Context) -> Reply:
            from bridge_hri.modification import Modification

            return Reply(Modification(shift={"forward": 0.02}), "Moving forward.")

    s = Session(line_scene, Raw())
    t = s.handle("Move forward.")
    assert not t.changed and t.spoken == DIDNT_CATCH
    assert t.reply.error is not None and t.reply.error.startswith("editor:")


def test_interpreter_crash_is_a_safe_reply(line_scene: Scene) -> None:
    class Broken:
        name = "broken"

        def interpret(self, utterance: str, context: Context) -> Reply:
            raise RuntimeError("boom")

    t = Session(line_scene, Broken()).handle("Faster.")
    assert t.spoken == DIDNT_CATCH and "boom" in (t.reply.error or "")


def test_stop_under_every_strategy_without_the_interpreter(line_scene: Scene) -> None:
    for strategy in ("bidirectional", "unidirectional", "baseline"):
        llm = ScriptedLLM()
        t = Session(line_scene, LLMInterpreter(llm), strategy=strategy).handle("Stop!")
        assert t.stop and not t.changed and llm.requests == []
        assert bool(t.spoken) == (strategy == "bidirectional")


def test_unidirectional_edits_silently_and_resumes_on_unclear(line_scene: Scene) -> None:
    s = Session(line_scene, fake(), strategy="unidirectional")
    t1 = s.handle("Go slower.")
    assert t1.changed and t1.spoken == ""
    t2 = s.handle("This doesn't feel right.")
    assert not t2.changed and t2.spoken == "" and s.pending_question is None
    t3 = s.handle("Harder.")  # read as a fresh utterance, not an answer
    assert t3.changed


def test_baseline_never_edits_and_stays_silent(line_scene: Scene) -> None:
    s = Session(line_scene, fake(), strategy="baseline")
    for text in ("Go slower.", "This doesn't feel right.", "Harder.", "Closer to my wrist."):
        t = s.handle(text)
        assert not t.changed and t.spoken == "" and t.after is line_scene.trajectory
    assert s.version == 0 and s.pending_question is None
    assert s.history[0].reply.modification.velocity == 0.5  # the reading is still logged


def test_unknown_strategy(line_scene: Scene) -> None:
    with pytest.raises(ConfigError, match="bidirectional"):
        Session(line_scene, fake(), strategy="chatty")


def test_log_records_every_event_and_replays(line_scene: Scene, tmp_path: Path) -> None:
    path = tmp_path / "logs" / "s.jsonl"
    with Session(line_scene, fake(), log=SessionLog(path)) as s:
        s.handle("Go slower.")
        assert len(read_log(path)) == 2  # flushed per event, before the session ends
        s.handle("This doesn't feel right.")
        s.handle("It's too rough.")
        s.undo()
        s.handle("hello there")
    events = read_log(path)
    assert [e["kind"] for e in events] == ["session", "turn", "turn", "turn", "undo", "turn"]
    assert [e["seq"] for e in events] == list(range(6))
    first = events[1]
    assert first["utterance"] == "Go slower."
    assert first["raw"] == REPLIES["Go slower."]
    assert first["reply"] == "global:\n    velocity: 1/2.0\nI'm slowing down by half."
    assert first["version"] == 1 and first["strategy"] == "bidirectional"
    assert {"parse", "edit", "total"} <= set(first["timings"])
    assert events[2]["clarification"] is True
    assert events[3]["answered_question"] == "What would you like me to change?"
    assert events[0]["landmarks"] == ["left wrist", "left elbow"]
    assert events[5]["changed"] is False and events[5]["reply"] == ""


def test_read_log_skips_a_torn_last_line(tmp_path: Path) -> None:
    path = tmp_path / "s.jsonl"
    path.write_text('{"seq": 0, "kind": "turn"}\n{"seq": 1, "ki')
    assert read_log(path) == [{"seq": 0, "kind": "turn"}]
    path.write_text('{"seq": 0, "ki\n{"seq": 1, "kind": "turn"}\n')
    with pytest.raises(ConfigError, match=":1:"):
        read_log(path)


def test_replay_from_the_log_ends_on_the_same_trajectory(line_scene: Scene,
                                                         tmp_path: Path) -> None:
    from bridge_hri.dialogue.session import replay

    path = tmp_path / "s.jsonl"
    with Session(line_scene, fake(), log=SessionLog(path)) as s:
        for text in ("Go slower.", "Stop!", "Closer to my wrist.", "Harder.", "hello",
                     "This doesn't feel right.", "It's too rough."):
            s.handle(text)
        s.undo()
        s.handle("Stop.")
    again = replay(read_log(path), line_scene)
    assert again.trajectory.allclose(s.trajectory, atol=1e-9)
    assert again.version == s.version
    assert [t.utterance for t in again.history] == [t.utterance for t in s.history]


def test_a_spoken_reciprocal_undo_restores_the_exact_trajectory(line_scene: Scene) -> None:
    """The paper's "undo that" is the reciprocal multiplier; for a landmark's Gaussian factor
    (and an attraction) that only approximately reverts, so the session restores the stack."""
    replies = {
        "Harder at my wrist.": "left wrist:\n    force: 2.0\n    attract: 2.0\nPressing harder.",
        "Undo that.": "left wrist:\n    force: 1/2.0\n    attract: 1/2.0\nUndoing that.",
        "Softer at my wrist.": "left wrist:\n    force: 1/2.0\nSofter.",
    }
    s = Session(line_scene, FakeInterpreter(replies, name="fake:undo"))
    s.handle("Harder at my wrist.")
    turn = s.handle("Undo that.")
    assert turn.changed and s.trajectory is line_scene.trajectory and not s.can_undo
    # a reciprocal of something other than the last change is applied as an edit
    s.handle("Harder at my wrist.")
    s.handle("Softer at my wrist.")
    assert s.can_undo and s.trajectory is not line_scene.trajectory
