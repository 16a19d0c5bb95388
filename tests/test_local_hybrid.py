"""HybridInterpreter routing: stop first, confident local at once, LLM otherwise with fallback."""

from __future__ import annotations

import threading

import pytest

from bridge_hri.errors import ConfigError
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context, Reply
from bridge_hri.interpret.hybrid import HybridInterpreter
from bridge_hri.interpret.local import LocalInterpreter
from bridge_hri.modification import Modification, parse_reply


class ScriptedLLM:
    """A fake LLM interpreter: fixed raw replies; can block, raise or return an error reply."""

    def __init__(self, raw: str = "global:\n  force: 1/2.0\nI'll be gentler.", *,
                 mode: str = "ok") -> None:
        self.name = "scripted"
        self.raw = raw
        self.mode = mode
        self.calls: list[str] = []
        self.release = threading.Event()

    def interpret(self, utterance: str, context: Context) -> Reply:
        self.calls.append(utterance)
        if self.mode == "block":
            self.release.wait(5.0)
        if self.mode == "raise":
            raise RuntimeError("server down")
        if self.mode == "error":
            return Reply.didnt_catch(error="invalid YAML twice", source=self.name)
        mod, sentence = parse_reply(self.raw)
        return Reply(mod, sentence, self.raw, 0.9, {"llm": 0.5}, self.name)


@pytest.fixture
def ctx() -> Context:
    return Context(load_scene("bathing"))


def test_stop_never_waits(ctx: Context) -> None:
    llm = ScriptedLLM(mode="block")
    h = HybridInterpreter(LocalInterpreter(), llm, timeout_s=5.0)
    r = h.interpret("Stop!", ctx)
    assert r.stop and llm.calls == []
    h.close()


def test_confident_local_is_used_without_the_llm(ctx: Context) -> None:
    llm = ScriptedLLM()
    h = HybridInterpreter(LocalInterpreter(), llm)
    r = h.interpret("go faster", ctx)
    assert r.modification.velocity == 2.0 and llm.calls == []
    assert r.source == "hybrid:scripted:local" and h.name == "hybrid:scripted"


def test_unsure_local_goes_to_the_llm(ctx: Context) -> None:
    llm = ScriptedLLM()
    h = HybridInterpreter(LocalInterpreter(), llm)
    r = h.interpret("this doesn't feel good", ctx)
    assert llm.calls == ["this doesn't feel good"]
    assert r.modification.force == 0.5 and r.source.endswith(":llm")
    assert "local" in r.timings and "llm_wait" in r.timings
    h.close()


@pytest.mark.parametrize("mode", ["raise", "error"])
def test_llm_failure_falls_back_to_local(ctx: Context, mode: str) -> None:
    h = HybridInterpreter(LocalInterpreter(), ScriptedLLM(mode=mode))
    r = h.interpret("this doesn't feel good", ctx)
    assert r.clarification and r.sentence.endswith("?")
    assert r.source.endswith("local-fallback") and r.error
    h.close()


def test_llm_timeout_falls_back_to_local(ctx: Context) -> None:
    llm = ScriptedLLM(mode="block")
    h = HybridInterpreter(LocalInterpreter(), llm, timeout_s=0.05)
    r = h.interpret("this doesn't feel good", ctx)
    llm.release.set()
    assert r.clarification and "timed out" in (r.error or "")
    assert not r.changes
    h.close()


def test_threshold_routes_everything_to_the_llm(ctx: Context) -> None:
    llm = ScriptedLLM("global:\n  velocity: 3.0\nMuch faster.")
    h = HybridInterpreter(LocalInterpreter(), llm, threshold=1.0)
    r = h.interpret("go faster", ctx)
    assert r.modification == Modification(velocity=3.0)
    h.close()


def test_bad_settings() -> None:
    with pytest.raises(ConfigError):
        HybridInterpreter(LocalInterpreter(), ScriptedLLM(), threshold=2.0)
    with pytest.raises(ConfigError):
        HybridInterpreter(LocalInterpreter(), ScriptedLLM(), timeout_s=0)


def test_connect_and_close_reach_the_llm() -> None:
    class Connecting(ScriptedLLM):
        def __init__(self) -> None:
            super().__init__()
            self.events: list[str] = []

        def connect(self) -> None:
            self.events.append("connect")

        def close(self) -> None:
            self.events.append("close")

    llm = Connecting()
    h = HybridInterpreter(LocalInterpreter(), llm)
    h.connect()
    h.close()
    assert llm.events == ["connect", "close"]


def test_factory_builds_local_and_hybrid(tmp_path: object) -> None:
    factory = pytest.importorskip("bridge_hri.interpret.factory",
                                  reason="the interpreter factory (issue 3) is absent")
    assert isinstance(factory.make_interpreter("local"), LocalInterpreter)
    import pathlib
    replies = pathlib.Path(str(tmp_path)) / "r.yaml"
    replies.write_text("{}\n", encoding="utf-8")
    h = factory.make_interpreter(f"hybrid:fake:{replies}")
    assert isinstance(h, HybridInterpreter) and h.name == f"hybrid:fake:{replies}"
