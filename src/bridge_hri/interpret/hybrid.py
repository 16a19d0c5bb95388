"""``hybrid:<llm>``: answer at once when the local parse is sure, ask the LLM otherwise.

Order per utterance: explicit stop (regex, microseconds, never waits); the local interpreter
(about a millisecond); when its confidence is below ``threshold``, the LLM interpreter, run in a
worker thread with a ``timeout_s`` deadline. If the LLM fails, times out or returns an error reply,
the local parse is used, so the person always gets an answer within ``timeout_s``.
"""

from __future__ import annotations

import concurrent.futures as cf
import time
from dataclasses import replace

from bridge_hri.errors import ConfigError
from bridge_hri.interpret.base import Context, Interpreter, Reply
from bridge_hri.interpret.stop import is_explicit_stop
from bridge_hri.modification import Modification, to_wire

DEFAULT_THRESHOLD = 0.8  # local confidence at or above which the LLM is not asked
DEFAULT_TIMEOUT_S = 4.0  # [s] longest wait for the LLM before the local parse is used


class HybridInterpreter:
    """Local first, LLM when the local interpreter is unsure."""

    def __init__(self, local: Interpreter, llm: Interpreter, *,
                 threshold: float = DEFAULT_THRESHOLD,
                 timeout_s: float = DEFAULT_TIMEOUT_S) -> None:
        if not 0.0 <= threshold <= 1.0:
            raise ConfigError(f"threshold must be in [0, 1], got {threshold}")
        if not timeout_s > 0:
            raise ConfigError(f"timeout_s must be > 0, got {timeout_s}")
        self.local = local
        self.llm = llm
        self.threshold = threshold
        self.timeout_s = timeout_s
        self.name = f"hybrid:{llm.name}"
        self._pool: cf.ThreadPoolExecutor | None = None

    def _executor(self) -> cf.ThreadPoolExecutor:
        if self._pool is None:
            self._pool = cf.ThreadPoolExecutor(max_workers=2, thread_name_prefix="hybrid-llm")
        return self._pool

    def connect(self) -> None:
        """Connect the LLM interpreter (where it has a connection to open)."""
        connect = getattr(self.llm, "connect", None)
        if callable(connect):
            connect()

    def close(self) -> None:
        """Close the LLM and release the worker thread (a late call finishes on its own)."""
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
        close = getattr(self.llm, "close", None)
        if callable(close):
            close()

    def interpret(self, utterance: str, context: Context) -> Reply:
        t0 = time.perf_counter()
        if is_explicit_stop(utterance):
            mod = Modification(stop=True)
            sentence = "Stopping now."
            return Reply(mod, sentence, to_wire(mod, sentence), 1.0,
                         {"stop": time.perf_counter() - t0}, f"{self.name}:stop")
        local = self.local.interpret(utterance, context)
        if local.stop or local.confidence >= self.threshold:
            return replace(local, source=f"{self.name}:local")
        t1 = time.perf_counter()
        future = self._executor().submit(self.llm.interpret, utterance, context)
        try:
            reply = future.result(timeout=self.timeout_s)
        except cf.TimeoutError:
            future.cancel()
            return self._fallback(local, t1, f"LLM timed out after {self.timeout_s:g} s")
        except Exception as e:  # a failing backend must not take the dialogue down
            return self._fallback(local, t1, f"LLM failed: {e!r}")
        if reply.error is not None:
            return self._fallback(local, t1, f"LLM error: {reply.error}")
        timings = {**local.timings, **reply.timings, "llm_wait": time.perf_counter() - t1}
        return replace(reply, timings=timings, source=f"{self.name}:llm")

    def _fallback(self, local: Reply, t1: float, why: str) -> Reply:
        timings = {**local.timings, "llm_wait": time.perf_counter() - t1}
        return replace(local, timings=timings, source=f"{self.name}:local-fallback", error=why)
