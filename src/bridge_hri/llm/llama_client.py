"""An embedded llama.cpp model (``llama-cpp-python``, extra ``[llm-local]``) loading a GGUF file.

No server: the model runs in this process on the CPU (or GPU when llama.cpp was built for one).
Two things make it usable for a dialogue:

* **Grammar-constrained decoding.** The interpreter passes a GBNF grammar (see
  :mod:`bridge_hri.llm.grammar`) so the model can only write the wire format with this
  trajectory's names; replies always parse.
* **A saved prompt prefix.** The fixed system prompt is ~2,000 tokens; prefilling it costs tens of
  seconds on a laptop CPU (87 s measured for a 1.5B model on 2 cores). :meth:`LlamaClient.warm`
  evaluates the prefix once and saves llama.cpp's KV state to ``state_dir``, keyed by a hash of
  the model file and the prefix text; a restart loads it in well under a second, and llama.cpp's
  own prefix matching then only evaluates the dynamic part of each request.

``llama_cpp`` is imported in :meth:`connect`, never at module import.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import os
import pickle
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from bridge_hri.errors import BackendError, ConfigError
from bridge_hri.llm.base import ChatMessage, ClientContext, Completion, LLMServerError

STATE_VERSION = 1  # bump when the saved-state layout changes


def default_state_dir() -> Path:
    """Where prefix states go unless told otherwise (``~/.cache/bridge-hri/llama-state``)."""
    return Path.home() / ".cache" / "bridge-hri" / "llama-state"


def state_key(model_path: str | os.PathLike[str], prefix: str, n_ctx: int) -> str:
    """The cache key of a saved prefix: the model file (path, size, mtime), context size, prefix."""
    p = Path(model_path)
    try:
        st = p.stat()
        ident = f"{p.resolve()}|{st.st_size}|{int(st.st_mtime)}"
    except OSError:
        ident = str(p)
    h = hashlib.sha256()
    for part in (f"v{STATE_VERSION}", ident, str(n_ctx), prefix):
        h.update(part.encode("utf-8"))
        h.update(b"\0")
    return h.hexdigest()[:32]


class LlamaClient(ClientContext):
    """A GGUF model run by llama.cpp in-process; decoding is greedy (temperature 0).

    ``n_ctx`` context tokens; ``n_threads`` CPU threads (None = llama.cpp's choice); ``state_dir``
    where prefix states are saved (None disables saving); ``n_gpu_layers`` layers offloaded.

    ``extra_buffers`` lets llama.cpp put weights in its "extra" CPU buffer types (AMX tiles,
    repacked layouts). Off by default: on the virtualised Xeon this project is tested on
    (AMX_INT8 reported), a native build segfaults in ``llama_decode`` on any batch of more than
    one token with them on, and runs correctly with them off.
    """

    def __init__(
        self,
        model_path: str | os.PathLike[str],
        *,
        n_ctx: int = 4096,
        n_threads: int | None = None,
        n_gpu_layers: int = 0,
        state_dir: str | os.PathLike[str] | None = None,
        seed: int = 0,
        verbose: bool = False,
        extra_buffers: bool = False,
    ) -> None:
        if n_ctx < 256:
            raise ConfigError(f"llama: n_ctx must be >= 256 tokens, got {n_ctx}")
        self.model_path = Path(model_path)
        self.model = self.model_path.name
        self.n_ctx = n_ctx
        self.n_threads = n_threads
        self.n_gpu_layers = n_gpu_layers
        self.state_dir = Path(state_dir) if state_dir is not None else None
        self.seed = seed
        self.verbose = verbose
        self.extra_buffers = extra_buffers
        self._llm: Any = None
        self._warm_prefix: str | None = None
        self.last_warm: str = ""  # "loaded" | "computed" | "" : how the last warm() went

    def __repr__(self) -> str:
        return f"LlamaClient({str(self.model_path)!r}, n_ctx={self.n_ctx})"

    def connect(self) -> None:
        if self._llm is not None:
            return
        try:
            import llama_cpp
        except ImportError:
            raise BackendError("llama-cpp-python is not installed: "
                               "pip install 'bridge-hri[llm-local]'") from None
        if not self.model_path.is_file():
            raise ConfigError(f"llama: no such GGUF file: {self.model_path}")
        try:
            with _model_params(self.extra_buffers):
                self._llm = llama_cpp.Llama(
                    model_path=str(self.model_path), n_ctx=self.n_ctx, n_threads=self.n_threads,
                    n_gpu_layers=self.n_gpu_layers, seed=self.seed, verbose=self.verbose)
        except (ValueError, RuntimeError) as e:
            raise BackendError(f"llama: cannot load {self.model_path}: {e}") from None

    def close(self) -> None:
        if self._llm is not None:
            closer = getattr(self._llm, "close", None)
            if callable(closer):
                closer()
            self._llm = None
            self._warm_prefix = None

    # prefix state ---------------------------------------------------------------------------
    def prefix_text(self, system: str) -> str:
        """The chat-templated text of a conversation that holds only ``system``."""
        self.connect()
        return str(self._format([ChatMessage("system", system)], add_generation_prompt=False))

    def state_path(self, prefix: str) -> Path | None:
        if self.state_dir is None:
            return None
        return self.state_dir / f"{state_key(self.model_path, prefix, self.n_ctx)}.state"

    def warm(self, system: str) -> str:
        """Have the KV cache hold the templated ``system`` prefix: load it, or compute and save.

        Returns "loaded", "computed" or "cached" (already warm in this process).
        """
        self.connect()
        prefix = self.prefix_text(system)
        if self._warm_prefix == prefix:
            self.last_warm = "cached"
            return self.last_warm
        path = self.state_path(prefix)
        if path is not None and path.is_file():
            try:
                with path.open("rb") as fh:
                    state = pickle.load(fh)
                self._llm.load_state(state)
                self._warm_prefix = prefix
                self.last_warm = "loaded"
                return self.last_warm
            except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ValueError,
                    RuntimeError):
                path.unlink(missing_ok=True)  # stale or foreign: recompute below
        tokens = self._llm.tokenize(prefix.encode("utf-8"), add_bos=True, special=True)
        self._llm.reset()
        self._llm.eval(tokens)
        self._warm_prefix = prefix
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(".tmp")
            with tmp.open("wb") as fh:
                pickle.dump(_compact(self._llm.save_state()), fh)
            os.replace(tmp, path)
        self.last_warm = "computed"
        return self.last_warm

    # requests -------------------------------------------------------------------------------
    def _format(self, messages: list[ChatMessage], *, add_generation_prompt: bool) -> str:
        """Apply the model's own chat template (from the GGUF metadata)."""
        meta = getattr(self._llm, "metadata", {}) or {}
        template = meta.get("tokenizer.chat_template")
        if not template:
            # No template in the file: a plain ChatML layout (Qwen, many others).
            text = "".join(f"<|im_start|>{m.role}\n{m.content}<|im_end|>\n" for m in messages)
            return text + ("<|im_start|>assistant\n" if add_generation_prompt else "")
        from llama_cpp.llama_chat_format import Jinja2ChatFormatter

        fmt = Jinja2ChatFormatter(template=template, eos_token="", bos_token="",
                                  add_generation_prompt=add_generation_prompt)
        chat: Any = [m.as_dict() for m in messages]
        return str(fmt(messages=chat).prompt)

    def complete(self, messages: list[ChatMessage], *, grammar: str | None = None,
                 max_tokens: int = 256) -> Completion:
        self.connect()
        prompt = self._format(messages, add_generation_prompt=True)
        n_prompt = len(self._llm.tokenize(prompt.encode("utf-8"), add_bos=True, special=True))
        if n_prompt + max_tokens > self.n_ctx:
            raise LLMServerError(f"{self.model}: the prompt ({n_prompt} tokens) and reply "
                                 f"({max_tokens}) do not fit n_ctx={self.n_ctx}",
                                 model=self.model)
        if messages and messages[0].role == "system":
            try:
                self.warm(messages[0].content)
            except (ValueError, RuntimeError) as e:
                raise LLMServerError(f"{self.model}: prefill failed: {e}", model=self.model
                                     ) from None
        kwargs: dict[str, Any] = {}
        if grammar is not None:
            from llama_cpp.llama_grammar import LlamaGrammar

            kwargs["grammar"] = LlamaGrammar.from_string(grammar, verbose=self.verbose)
        t0 = time.perf_counter()
        try:
            out = self._llm.create_completion(prompt, max_tokens=max_tokens, temperature=0.0,
                                              top_k=1, **kwargs)
        except (ValueError, RuntimeError) as e:
            raise LLMServerError(f"{self.model}: {e}", model=self.model) from None
        latency = time.perf_counter() - t0
        choice = out["choices"][0]
        usage = out.get("usage") or {}
        return Completion(str(choice.get("text", "")), latency, self.model,
                          usage.get("prompt_tokens"), usage.get("completion_tokens"))


@contextlib.contextmanager
def _model_params(extra_buffers: bool) -> Iterator[None]:
    """Build the model with ``use_extra_bufts`` set: ``Llama()`` takes no argument for it.

    ``Llama.__init__`` reads ``llama_cpp.llama_cpp.llama_model_default_params()``; this wraps that
    function for the duration of the constructor only.
    """
    low: Any = None
    with contextlib.suppress(ImportError):  # a stand-in llama_cpp (tests) or no low-level API
        low = importlib.import_module("llama_cpp.llama_cpp")
    if low is None or extra_buffers or not any(f[0] == "use_extra_bufts"
                                for f in getattr(low.llama_model_params, "_fields_", ())):
        yield
        return
    original = low.llama_model_default_params

    def params() -> Any:
        p = original()
        p.use_extra_bufts = False
        return p

    low.llama_model_default_params = params
    try:
        yield
    finally:
        low.llama_model_default_params = original


def _compact(state: Any) -> Any:
    """Drop the saved logits of all but the last prefix token (hundreds of MB for a large vocab).

    A request always evaluates at least one token after the prefix, so the prefix's own logits
    are never read; ``load_state`` broadcasts the one kept row.
    """
    scores = getattr(state, "scores", None)
    shape: tuple[int, ...] = tuple(getattr(scores, "shape", ()))
    if scores is not None and len(shape) == 2 and shape[0] > 1:
        with contextlib.suppress(AttributeError):  # a read-only state: keep it whole
            state.scores = scores[-1:].copy()
    return state
