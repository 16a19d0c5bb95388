"""The seam every language-model backend sits behind: ``complete(messages) -> Completion``.

Backends (OpenAI-compatible HTTP, embedded llama.cpp, the scripted fake) differ in transport only;
the interpreter builds the messages and parses the text. Constructors do no I/O: ``connect()``
opens sessions or loads weights, ``close()`` releases them, and clients work as context managers.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import TracebackType
from typing import Literal, Protocol, runtime_checkable

from bridge_hri.errors import BackendError

Role = Literal["system", "user", "assistant"]


@dataclass(frozen=True)
class ChatMessage:
    """One chat turn as the chat-completions protocol sees it."""

    role: Role  # "system" | "user" | "assistant"
    content: str  # the turn's text

    def as_dict(self) -> dict[str, str]:
        return {"role": self.role, "content": self.content}


@dataclass(frozen=True)
class Completion:
    """A model's answer to one request."""

    text: str  # the generated text (no prompt echo)
    latency_s: float  # wall time of the request, retries included [s]
    model: str  # the model that answered, as the backend names it
    prompt_tokens: int | None = None  # when the backend reports usage
    completion_tokens: int | None = None


class LLMError(BackendError):
    """A language-model request failed; ``model`` names the model that was asked."""

    def __init__(self, message: str, *, model: str = "") -> None:
        self.model = model
        self.message = message
        super().__init__(message)


class LLMTimeout(LLMError):
    """The model did not answer within the client's timeout (after its retries)."""


class LLMServerError(LLMError):
    """The server answered with an error (HTTP status >= 400, a broken body, a refused connection).

    ``status`` is the HTTP status when there was one.
    """

    def __init__(self, message: str, *, model: str = "", status: int | None = None) -> None:
        self.status = status
        super().__init__(message, model=model)


@runtime_checkable
class LLMClient(Protocol):
    """A chat model. ``grammar`` is a GBNF grammar; backends that cannot constrain ignore it."""

    model: str

    def connect(self) -> None: ...

    def close(self) -> None: ...

    def complete(
        self, messages: list[ChatMessage], *, grammar: str | None = None, max_tokens: int = 256
    ) -> Completion: ...


class ClientContext:
    """Mixin: ``with client: ...`` calls connect() and close()."""

    def connect(self) -> None:  # pragma: no cover - overridden
        pass

    def close(self) -> None:  # pragma: no cover - overridden
        pass

    def __enter__(self) -> ClientContext:
        self.connect()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
