"""``bridge chat`` through the real entry point, with stdin replaced by a script."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from bridge_hri.cli.main import main
from bridge_hri.dialogue.log import read_log

REPLIES = '''\
"Go slower.": "```yaml\\nglobal:\\n    velocity: 1/2.0\\n```\\nI'm slowing down by half."
"Softer on my elbow.": "left elbow:\\n    force: 1/2.0\\nI'm pressing more gently near your elbow."
"This doesn't feel good.": "global:\\n    clarification: true\\nWhat would you like me to change?"
"Closer to my wrist.": "left wrist:\\n    attract: 2.0\\nComing closer to your wrist."
"Bad.": "left knee:\\n    force: 2.0\\n"
'''


def chat(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path,
         lines: str, *extra: str) -> tuple[int, str]:
    replies = tmp_path / "replies.yaml"
    replies.write_text(REPLIES)
    monkeypatch.setattr("sys.stdin", io.StringIO(lines))
    rc = main(["chat", "bathing", "--interpreter", f"fake:{replies}", *extra])
    return rc, capsys.readouterr().out


def test_chat_session(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
                      tmp_path: Path) -> None:
    log = tmp_path / "chat.jsonl"
    rc, out = chat(monkeypatch, capsys, tmp_path,
                   "Go slower.\nSofter on my elbow.\n/undo\nThis doesn't feel good.\n"
                   "hello\nBad.\nstop\n/quit\nGo slower.\n", "--log", str(log))
    assert rc == 0
    assert "robot: I'm slowing down by half." in out
    assert "wp 1-19" in out and "v x0.50" in out  # the compact before/after table
    assert "wp 4, 8, 12, 16" in out and "f x0.54" in out
    assert "robot: I've undone the last change." in out
    assert "robot: What would you like me to change?" in out
    assert "Sorry, I didn't catch that." in out and "not a landmark" in out
    assert "STOP" in out and " ms" in out and "trajectory version" in out
    assert out.count("robot: I'm slowing down by half.") == 1  # nothing after /quit
    kinds = [e["kind"] for e in read_log(log)]
    assert kinds == ["session", "turn", "turn", "undo", "turn", "turn", "turn", "turn"]


def test_chat_strategies_and_params(monkeypatch: pytest.MonkeyPatch,
                                    capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    rc, out = chat(monkeypatch, capsys, tmp_path, "Go slower.\n",
                   "--strategy", "unidirectional", "--params", "paper")
    assert rc == 0 and "silent under this strategy" in out and "v x0.50" in out
    rc, out = chat(monkeypatch, capsys, tmp_path, "Closer to my wrist.\n", "--strategy",
                   "baseline")
    assert rc == 0 and "(no change)" in out


def test_chat_bad_interpreter_is_one_line_exit_2(monkeypatch: pytest.MonkeyPatch,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO(""))
    assert main(["chat", "bathing", "--interpreter", "nonsense"]) == 2
    err = capsys.readouterr().err
    assert "unknown interpreter" in err and len(err.strip().splitlines()) == 1


def test_chat_help_has_examples(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["chat", "--help"])
    out = capsys.readouterr().out
    assert "bridge chat bathing --interpreter openai:gpt-4.1" in out and "--base-url" in out


def test_chat_without_a_key_fails_at_start(monkeypatch: pytest.MonkeyPatch,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("openai", reason="the openai SDK (extra [llm]) is not installed")
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.setattr("sys.stdin", io.StringIO("Go slower.\n"))
    assert main(["chat", "bathing", "--interpreter", "openai:gpt-4.1"]) == 2
    assert "OPENAI_API_KEY" in capsys.readouterr().err
