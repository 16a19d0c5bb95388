"""Interpreter names, the fake interpreter's file, and the shared CLI flags."""

from __future__ import annotations

import argparse
import sys
import types
from pathlib import Path
from typing import Any

import pytest

from bridge_hri.errors import ConfigError
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context, Interpreter
from bridge_hri.interpret.factory import (
    VALID,
    add_interpreter_args,
    interpreter_from_args,
    make_interpreter,
)
from bridge_hri.interpret.fake import FakeInterpreter
from bridge_hri.interpret.llm import LLMInterpreter


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "replies.yaml"
    p.write_text(text)
    return p


def test_fake_from_file(tmp_path: Path) -> None:
    p = write(tmp_path, '"Go slower.": "global:\\n    velocity: 1/2.0\\nSlowing down."\n'
                        '"Hm.": ""\n')
    interp = make_interpreter(f"fake:{p}")
    assert isinstance(interp, FakeInterpreter) and interp.name == f"fake:{p}"
    ctx = Context(load_scene("feeding"))
    reply = interp.interpret("Go slower.", ctx)
    assert reply.modification.velocity == 0.5 and reply.sentence == "Slowing down."
    for text in ("Hm.", "Never heard of this."):  # empty / missing -> ignored
        r = interp.interpret(text, ctx)
        assert not r.changes and not r.clarification and r.sentence == "" and r.error is None


def test_fake_bad_reply_is_a_safe_reply(tmp_path: Path) -> None:
    p = write(tmp_path, '"Hi.": "left knee:\\n    force: 2.0\\n"\n')
    reply = make_interpreter(f"fake:{p}").interpret("Hi.", Context(load_scene("feeding")))
    assert reply.error is not None and "not a landmark" in reply.error and not reply.changes


@pytest.mark.parametrize("text, match", [
    ("a: [1\n", "not valid YAML"),
    ("- just\n- a list\n", "must be a mapping"),
])
def test_fake_bad_files(tmp_path: Path, text: str, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        make_interpreter(f"fake:{write(tmp_path, text)}")


def test_fake_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        make_interpreter(f"fake:{tmp_path / 'nope.yaml'}")


@pytest.mark.parametrize("name", ["gpt-4.1", "openai", "openai:", "llama:", "fake:", "hybrid:",
                                  "mystery:thing"])
def test_bad_names_list_the_valid_forms(name: str) -> None:
    with pytest.raises(ConfigError) as e:
        make_interpreter(name)
    msg = str(e.value)
    assert "valid" in msg or ":" in msg


def test_unknown_name_message_lists_every_form() -> None:
    with pytest.raises(ConfigError) as e:
        make_interpreter("gpt-4.1")
    for form in VALID:
        assert form in str(e.value)


def test_llama_name_builds_without_loading(tmp_path: Path) -> None:
    interp = make_interpreter(f"llama:{tmp_path / 'm.gguf'}", state_dir=str(tmp_path))
    assert isinstance(interp, LLMInterpreter) and interp.grammar
    assert interp.name == f"llama:{tmp_path / 'm.gguf'}"


def test_local_missing_is_a_config_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "bridge_hri.interpret.local", None)
    with pytest.raises(ConfigError, match="not available"):
        make_interpreter("local")


def _stub_modules(monkeypatch: pytest.MonkeyPatch) -> dict[str, Any]:
    made: dict[str, Any] = {}

    class LocalInterpreter:
        name = "local"

        def __init__(self) -> None:
            made["local"] = self

    class HybridInterpreter:
        name = "hybrid"

        def __init__(self, *, local: Any, llm: Any) -> None:
            made["hybrid"] = (local, llm)

    local_mod = types.ModuleType("bridge_hri.interpret.local")
    local_mod.LocalInterpreter = LocalInterpreter  # type: ignore[attr-defined]
    hybrid_mod = types.ModuleType("bridge_hri.interpret.hybrid")
    hybrid_mod.HybridInterpreter = HybridInterpreter  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "bridge_hri.interpret.local", local_mod)
    monkeypatch.setitem(sys.modules, "bridge_hri.interpret.hybrid", hybrid_mod)
    return made


def test_local_and_hybrid_dispatch(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    made = _stub_modules(monkeypatch)
    assert make_interpreter("local") is made["local"]
    p = write(tmp_path, "{}\n")
    make_interpreter(f"hybrid:fake:{p}")
    local, llm = made["hybrid"]
    assert local is made["local"] and isinstance(llm, FakeInterpreter)
    make_interpreter("hybrid:openai:gpt-4.1", api_key="sk-x", timeout=3, retries=1)
    llm = made["hybrid"][1]
    assert isinstance(llm, LLMInterpreter) and llm.client.timeout == 3  # type: ignore[attr-defined]


def parse(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    add_interpreter_args(p)
    return p.parse_args(argv)


def test_cli_flags_and_env_at_the_edge(monkeypatch: pytest.MonkeyPatch) -> None:
    assert parse([]).interpreter == "local"
    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:11434/v1")
    monkeypatch.setenv("MY_KEY", "sk-mine")
    args = parse(["--interpreter", "openai:qwen2.5:1.5b", "--api-key-env", "MY_KEY",
                  "--timeout", "7", "--retries", "0"])
    interp = interpreter_from_args(args)
    assert isinstance(interp, Interpreter) and isinstance(interp, LLMInterpreter)
    client: Any = interp.client
    assert client.base_url == "http://127.0.0.1:11434/v1" and client.api_key == "sk-mine"
    assert client.timeout == 7 and client.max_retries == 0 and client.model == "qwen2.5:1.5b"
    args = parse(["-i", "openai:m", "--base-url", "http://h:1/v1", "--grammar-field", "grammar"])
    built: Any = interpreter_from_args(args)
    assert built.client.base_url == "http://h:1/v1" and built.client.grammar_param == "grammar"
    assert built.grammar  # the interpreter then builds a grammar per trajectory


def test_azure_classic_options_pass_through() -> None:
    interp: Any = make_interpreter("openai:my-deployment", api_key="k",
                                   azure_endpoint="https://res.openai.azure.com",
                                   api_version="2024-10-21")
    assert interp.client.azure_endpoint == "https://res.openai.azure.com"
    with pytest.raises(ConfigError, match="api_version"):
        make_interpreter("openai:d", azure_endpoint="https://res.openai.azure.com")
