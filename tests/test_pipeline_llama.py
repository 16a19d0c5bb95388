"""The embedded llama.cpp client.

Its prefix-state cache and request flow are tested against a stub ``llama_cpp`` module (what the
client asks of llama.cpp is recorded); the real library and a real GGUF model are exercised only
when present (``BRIDGE_GGUF`` names the model for the live test).
"""

from __future__ import annotations

import os
import sys
import types
from pathlib import Path
from typing import Any, ClassVar

import pytest

from bridge_hri.errors import BackendError, ConfigError
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import Context
from bridge_hri.interpret.llm import LLMInterpreter
from bridge_hri.interpret.prompt import SYSTEM_PROMPT
from bridge_hri.llm.base import ChatMessage
from bridge_hri.llm.grammar import wire_grammar
from bridge_hri.llm.llama_client import LlamaClient, state_key


class StubLlama:
    instances: ClassVar[list[StubLlama]] = []
    reply = "```yaml\nglobal:\n    velocity: 1/2.0\n```\nI'm slowing down by half."

    def __init__(self, **kwargs: Any) -> None:
        self.kwargs = kwargs
        self.metadata: dict[str, str] = {}
        self.calls: list[tuple[str, Any]] = []
        StubLlama.instances.append(self)

    def tokenize(self, data: bytes, add_bos: bool = True, special: bool = False) -> list[int]:
        return list(range(len(data.split())))

    def reset(self) -> None:
        self.calls.append(("reset", None))

    def eval(self, tokens: list[int]) -> None:
        self.calls.append(("eval", len(tokens)))

    def save_state(self) -> dict[str, Any]:
        self.calls.append(("save_state", None))
        return {"kv": b"state-bytes", "n_tokens": 42}

    def load_state(self, state: dict[str, Any]) -> None:
        if state.get("kv") != b"state-bytes":
            raise ValueError("foreign state")
        self.calls.append(("load_state", state["n_tokens"]))

    def create_completion(self, prompt: str, **kwargs: Any) -> dict[str, Any]:
        self.calls.append(("create_completion", {"prompt": prompt, **kwargs}))
        return {"choices": [{"text": self.reply}],
                "usage": {"prompt_tokens": 10, "completion_tokens": 5}}


@pytest.fixture
def stub_llama(monkeypatch: pytest.MonkeyPatch) -> type[StubLlama]:
    mod = types.ModuleType("llama_cpp")
    mod.Llama = StubLlama  # type: ignore[attr-defined]

    class LlamaGrammar:
        @classmethod
        def from_string(cls, text: str, verbose: bool = True) -> tuple[str, str]:
            return ("grammar", text)

    mod.LlamaGrammar = LlamaGrammar  # type: ignore[attr-defined]
    grammar_mod = types.ModuleType("llama_cpp.llama_grammar")
    grammar_mod.LlamaGrammar = LlamaGrammar  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "llama_cpp", mod)
    monkeypatch.setitem(sys.modules, "llama_cpp.llama_grammar", grammar_mod)
    StubLlama.instances = []
    return StubLlama


@pytest.fixture
def gguf(tmp_path: Path) -> Path:
    p = tmp_path / "tiny.gguf"
    p.write_bytes(b"GGUF not really")
    return p


def kinds(llm: StubLlama) -> list[str]:
    return [c[0] for c in llm.calls]


def test_prefix_state_is_saved_then_loaded_after_a_restart(
        stub_llama: type[StubLlama], gguf: Path, tmp_path: Path) -> None:
    state_dir = tmp_path / "state"
    first = LlamaClient(gguf, state_dir=state_dir)
    assert first.warm(SYSTEM_PROMPT) == "computed"
    assert kinds(stub_llama.instances[0]) == ["reset", "eval", "save_state"]
    assert len(list(state_dir.glob("*.state"))) == 1
    assert first.warm(SYSTEM_PROMPT) == "cached"
    first.close()

    again = LlamaClient(gguf, state_dir=state_dir)  # a restart: a fresh process, same files
    assert again.warm(SYSTEM_PROMPT) == "loaded"
    assert kinds(stub_llama.instances[1]) == ["load_state"]  # no prefill
    assert again.warm(SYSTEM_PROMPT + " changed") == "computed"  # another prefix, another key


def test_a_corrupt_state_file_is_recomputed(stub_llama: type[StubLlama], gguf: Path,
                                            tmp_path: Path) -> None:
    client = LlamaClient(gguf, state_dir=tmp_path)
    path = client.state_path(client.prefix_text("sys"))
    assert path is not None
    path.write_bytes(b"garbage")
    assert client.warm("sys") == "computed"


def test_state_key_depends_on_model_prefix_and_context(gguf: Path, tmp_path: Path) -> None:
    other = tmp_path / "other.gguf"
    other.write_bytes(b"x")
    k = state_key(gguf, "p", 4096)
    assert k == state_key(gguf, "p", 4096)
    assert len({k, state_key(other, "p", 4096), state_key(gguf, "q", 4096),
                state_key(gguf, "p", 2048)}) == 4


def test_interpreter_over_llama_sends_grammar_and_greedy(stub_llama: type[StubLlama],
                                                         gguf: Path, tmp_path: Path) -> None:
    interp = LLMInterpreter(LlamaClient(gguf, state_dir=tmp_path), grammar=True)
    reply = interp.interpret("Slower.", Context(load_scene("bathing")))
    assert reply.modification.velocity == 0.5 and reply.error is None
    llm = stub_llama.instances[0]
    assert kinds(llm) == ["reset", "eval", "save_state", "create_completion"]
    req = llm.calls[-1][1]
    assert req["temperature"] == 0.0
    assert req["grammar"][0] == "grammar" and '"left wrist"' in req["grammar"][1]
    prefix = LlamaClient(gguf).prefix_text(SYSTEM_PROMPT)
    assert req["prompt"].startswith(prefix)  # the saved prefix is the prompt's prefix
    assert req["prompt"].endswith("<|im_start|>assistant\n")
    interp.close()


def test_a_prompt_too_long_for_the_context_is_a_server_error(tiny_gguf: Path) -> None:
    from bridge_hri.llm.base import LLMServerError

    with LlamaClient(tiny_gguf, n_ctx=512) as client, pytest.raises(LLMServerError,
                                                                    match="do not fit"):
        client.complete([ChatMessage("user", "x " * 2000)])  # type: ignore[attr-defined]


def test_without_state_dir_nothing_is_written(stub_llama: type[StubLlama], gguf: Path) -> None:
    client = LlamaClient(gguf, state_dir=None)
    assert client.warm("sys") == "computed"
    assert "save_state" not in kinds(stub_llama.instances[0])


def test_missing_model_and_bad_options(stub_llama: type[StubLlama], tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="no such GGUF"):
        LlamaClient(tmp_path / "absent.gguf").connect()
    with pytest.raises(ConfigError):
        LlamaClient(tmp_path / "m.gguf", n_ctx=16)


def test_missing_library_is_a_backend_error(monkeypatch: pytest.MonkeyPatch, gguf: Path) -> None:
    monkeypatch.setitem(sys.modules, "llama_cpp", None)
    with pytest.raises(BackendError, match="llm-local"):
        LlamaClient(gguf).connect()


def write_tiny_gguf(path: Path, seed: int = 0) -> Path:
    """A random 1-layer llama-architecture model with a byte vocabulary (~100 kB).

    Its text is nonsense, but it runs through the real llama.cpp: grammar sampling, KV state
    save and load, prefix reuse.
    """
    gguf = pytest.importorskip("gguf", reason="the gguf package (to write a test model) absent")
    import numpy as np

    rng = np.random.default_rng(seed)
    e, heads, ff = 32, 2, 64
    tokens = ["<unk>", "<s>", "</s>"] + [f"<0x{b:02X}>" for b in range(256)]
    w = gguf.GGUFWriter(str(path), "llama")
    w.add_context_length(32768)  # a byte vocabulary makes the prompt ~10k tokens
    w.add_embedding_length(e)
    w.add_block_count(1)
    w.add_feed_forward_length(ff)
    w.add_head_count(heads)
    w.add_head_count_kv(heads)
    w.add_layer_norm_rms_eps(1e-5)
    w.add_rope_dimension_count(e // heads)
    w.add_tokenizer_model("llama")
    w.add_token_list(tokens)
    w.add_token_scores([0.0] * len(tokens))
    w.add_token_types([2, 3, 3] + [6] * 256)  # unknown, control x2, bytes
    w.add_bos_token_id(1)
    w.add_eos_token_id(2)
    w.add_unk_token_id(0)

    def rand(name: str, *shape: int) -> None:
        w.add_tensor(name, (rng.standard_normal(shape) * 0.02).astype(np.float32))

    def ones(name: str) -> None:
        w.add_tensor(name, np.ones(e, dtype=np.float32))

    rand("token_embd.weight", len(tokens), e)
    ones("output_norm.weight")
    rand("output.weight", len(tokens), e)
    ones("blk.0.attn_norm.weight")
    for t in ("q", "k", "v", "output"):
        rand(f"blk.0.attn_{t}.weight", e, e)
    ones("blk.0.ffn_norm.weight")
    rand("blk.0.ffn_gate.weight", ff, e)
    rand("blk.0.ffn_up.weight", ff, e)
    rand("blk.0.ffn_down.weight", e, ff)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_tensors_to_file()
    w.close()
    return path


@pytest.fixture
def tiny_gguf(tmp_path: Path) -> Path:
    pytest.importorskip("llama_cpp", reason="llama-cpp-python ([llm-local]) is not installed")
    return write_tiny_gguf(tmp_path / "tiny.gguf")


def test_real_llama_output_always_parses_under_the_grammar(tiny_gguf: Path) -> None:
    from bridge_hri.interpret.prompt import messages
    from bridge_hri.modification import parse_reply

    scene = load_scene("bathing")
    g = wire_grammar(scene.landmarks.names, len(scene.trajectory), scene.frame.names())
    with LlamaClient(tiny_gguf, n_ctx=16384, state_dir=None) as client:
        for utterance in ("Go slower.", "Softer on my elbow.", "I'm happy today."):
            msgs = messages(utterance, Context(scene))
            done = client.complete(msgs, grammar=g, max_tokens=160)  # type: ignore[attr-defined]
            parse_reply(done.text, landmarks=scene.landmarks, n_waypoints=len(scene.trajectory))
            assert done.text.startswith("```yaml\n")


def test_real_llama_state_restore_gives_the_same_reply(tiny_gguf: Path, tmp_path: Path) -> None:
    from bridge_hri.interpret.prompt import messages

    msgs = messages("Go slower.", Context(load_scene("feeding")))
    g = wire_grammar(["mouth"], 3, ["up", "down"])
    state_dir = tmp_path / "state"
    cold = LlamaClient(tiny_gguf, n_ctx=16384, state_dir=state_dir)
    a = cold.complete(msgs, grammar=g, max_tokens=48).text
    assert cold.last_warm == "computed" and len(list(state_dir.glob("*.state"))) == 1
    b = cold.complete(msgs, grammar=g, max_tokens=48).text  # in-process prefix reuse
    cold.close()
    restarted = LlamaClient(tiny_gguf, n_ctx=16384, state_dir=state_dir)
    c = restarted.complete(msgs, grammar=g, max_tokens=48).text
    assert restarted.last_warm == "loaded"
    restarted.close()
    fresh = LlamaClient(tiny_gguf, n_ctx=16384, state_dir=None)
    d = fresh.complete(msgs, grammar=g, max_tokens=48).text
    fresh.close()
    assert a == b == c == d


@pytest.mark.live
def test_live_gguf(tmp_path: Path) -> None:
    pytest.importorskip("llama_cpp", reason="llama-cpp-python ([llm-local]) is not installed")
    path = os.environ.get("BRIDGE_GGUF")
    if not path or not Path(path).is_file():
        pytest.skip("BRIDGE_GGUF does not point at a GGUF model")
    client = LlamaClient(path, state_dir=tmp_path)
    interp = LLMInterpreter(client, grammar=True)
    reply = interp.interpret("Go slower, please.", Context(load_scene("feeding")))
    done = client.complete([ChatMessage("system", SYSTEM_PROMPT), ChatMessage("user", "hi")],
                           grammar=None, max_tokens=8)
    interp.close()
    assert reply.error is None and reply.modification.velocity < 1.0
    assert isinstance(done.text, str)
