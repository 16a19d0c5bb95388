"""A scripted chat model: answers from a queue or a callable and records every request it got.

Tests and demos use it in place of a server; ``requests`` shows exactly what would have been sent.
Queue entries may be exceptions (raised when reached) to inject timeouts or server errors.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from bridge_hri.llm.base import ChatMessage, ClientContext, Completion

Script = Callable[[list[ChatMessage]], "str | BaseException"]


@dataclass(frozen=True)
class Request:
    """One recorded call of :meth:`ScriptedLLM.complete`."""

    messages: tuple[ChatMessage, ...]
    grammar: str | None
    max_tokens: int

    @property
    def prompt(self) -> str:
        """All message contents joined: what assertions about prompt content look at."""
        return "\n".join(m.content for m in self.messages)


class ScriptedLLM(ClientContext):
    """Replies with the next scripted text (or what ``script(messages)`` returns).

    An exhausted queue answers "" (the model said nothing). ``latency_s`` is reported as the
    completion's latency, so tests stay deterministic.
    """

    def __init__(self, replies: Iterable[str | BaseException] | Script = (), *,
                 model: str = "scripted", latency_s: float = 0.0) -> None:
        self.model = model
        self.latency_s = latency_s
        self._script: Script | None = replies if callable(replies) else None
        self._queue: deque[str | BaseException] = deque(
            () if callable(replies) else replies)
        self.requests: list[Request] = []
        self.connected = False

    def connect(self) -> None:
        self.connected = True

    def close(self) -> None:
        self.connected = False

    def push(self, *replies: str | BaseException) -> None:
        self._queue.extend(replies)

    def complete(self, messages: list[ChatMessage], *, grammar: str | None = None,
                 max_tokens: int = 256) -> Completion:
        self.requests.append(Request(tuple(messages), grammar, max_tokens))
        if self._script is not None:
            out = self._script(list(messages))
        else:
            out = self._queue.popleft() if self._queue else ""
        if isinstance(out, BaseException):
            raise out
        return Completion(out, self.latency_s, self.model)
