"""The seam every interpreter sits behind: ``interpret(utterance, context) -> Reply``."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

from bridge_hri.editing import DEFAULT, EditParams
from bridge_hri.modification import Modification
from bridge_hri.scene import Scene
from bridge_hri.sketch import sketch

DIDNT_CATCH = "Sorry, I didn't catch that. Could you say it again?"


@dataclass(frozen=True)
class Reply:
    """An interpreter's answer to one utterance."""

    modification: Modification  # the change (flags included); identity when nothing changes
    sentence: str = ""  # what the robot says: an assurance, a question, or "" (ignored)
    raw: str = ""  # the model's raw text (or the local interpreter's wire-format rendering)
    confidence: float = 1.0  # in [0, 1]: how sure the interpreter is of this reading
    timings: Mapping[str, float] = field(default_factory=dict)  # stage name -> seconds
    source: str = ""  # which interpreter produced it ("local", "openai:gpt-4.1", ...)
    error: str | None = None  # why a safe fallback was given, when it was

    @property
    def stop(self) -> bool:
        return self.modification.stop

    @property
    def clarification(self) -> bool:
        return self.modification.clarification

    @property
    def changes(self) -> bool:
        """True when this reply edits the trajectory."""
        return not self.modification.is_identity() and not self.stop and not self.clarification

    @classmethod
    def didnt_catch(cls, *, raw: str = "", error: str | None = None, source: str = "",
                    timings: Mapping[str, float] | None = None) -> Reply:
        """The safe fallback: no change, ask the person to repeat."""
        return cls(Modification(clarification=True), DIDNT_CATCH, raw, 0.0, dict(timings or {}),
                   source, error)


@dataclass(frozen=True)
class Exchange:
    """One past turn: what the person said and how the robot answered."""

    utterance: str
    reply: Reply


@dataclass(frozen=True)
class Context:
    """What an interpreter may look at besides the utterance.

    ``scene.trajectory`` is the *current* (already edited) trajectory. ``pending_question`` is the
    clarifying question the robot last asked and is waiting on an answer to, if any.
    """

    scene: Scene
    history: tuple[Exchange, ...] = ()
    pending_question: str | None = None
    params: EditParams = DEFAULT

    @property
    def sketch(self) -> str:
        return sketch(self.scene.trajectory, self.scene.landmarks, self.params.proximity)

    @property
    def labels(self) -> list[str | None]:
        return self.scene.labels(self.params.proximity)

    @property
    def last(self) -> Exchange | None:
        return self.history[-1] if self.history else None


@runtime_checkable
class Interpreter(Protocol):
    """Maps an utterance in context to a :class:`Reply`. Must never raise for bad model output."""

    name: str

    def interpret(self, utterance: str, context: Context) -> Reply: ...
