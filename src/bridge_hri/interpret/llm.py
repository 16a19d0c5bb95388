"""The paper's interpreter: prompt a chat model, parse its wire-format reply, re-ask on errors.

Flow for one utterance: an explicit stop is answered at once, without the model; otherwise the
first-stage prompt (or, while a clarifying question is pending, the short second-stage prompt)
goes to the client; the reply is parsed with the core's parser and checked against the scene
(landmark names, waypoint numbers, frame directions). An invalid reply is sent back with the
error, at most ``max_reasks`` times, instructor-style; then the safe "didn't catch" reply.
Timeouts and server errors give the safe reply too, with ``Reply.error`` set. Never raises for
anything the model or the server does.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from bridge_hri.errors import BackendError, ModificationError
from bridge_hri.interpret import prompt
from bridge_hri.interpret.base import Context, Reply
from bridge_hri.interpret.stop import is_explicit_stop
from bridge_hri.llm.base import ChatMessage, LLMClient
from bridge_hri.llm.grammar import wire_grammar
from bridge_hri.modification import Modification, Parsed, parse_reply, to_wire

STOP_SENTENCE = "Stopping now."
RAW_SEPARATOR = "\n--- re-asked ---\n"  # joins every attempt's text in a fallback's ``raw``


def parse_for(raw: str, context: Context, *, strict: bool = True) -> Parsed:
    """Parse ``raw`` and check it against the scene; raises ModificationError.

    ``strict`` also rejects a sentence that comes with no change and no flag: a model that says
    "I'm slowing down." but forgot the YAML block must not be taken at its word.
    """
    scene = context.scene
    parsed = parse_reply(raw, landmarks=scene.landmarks, n_waypoints=len(scene.trajectory))
    for axis, dist in parsed.modification.shift.items():
        if dist != 0.0 and scene.frame.vector(axis) is None:
            valid = ", ".join(scene.frame.names()) or "(none)"
            raise ModificationError(f"direction '{axis}' is not defined for this scene; "
                                    f"valid: {valid}", raw=raw, key="global.shift")
    mod = parsed.modification
    if mod.clarification and not parsed.sentence:
        raise ModificationError("clarification: true needs a question after the YAML block",
                                raw=raw, key="global.clarification")
    if strict and parsed.sentence and mod.is_identity() and not (mod.stop or mod.clarification):
        raise ModificationError("a sentence without a YAML change; write the ```yaml block, or "
                                "output nothing at all when nothing changes", raw=raw)
    return parsed


def stop_reply(utterance: str, *, source: str, seconds: float) -> Reply:
    """The immediate reply to an explicit stop (no model involved)."""
    mod = Modification(stop=True)
    return Reply(mod, STOP_SENTENCE, to_wire(mod, STOP_SENTENCE), 1.0, {"stop": seconds},
                 source)


class LLMInterpreter:
    """An :class:`~bridge_hri.interpret.base.Interpreter` backed by an :class:`LLMClient`.

    ``grammar``: send a GBNF grammar of this trajectory's wire format with each request (the
    embedded llama.cpp client and servers with a grammar field use it). ``max_tokens`` bounds each
    reply. ``clock`` measures stage timings [s].
    """

    def __init__(self, client: LLMClient, *, max_reasks: int = 2, grammar: bool = False,
                 max_tokens: int = 256, name: str | None = None,
                 clock: Callable[[], float] = time.perf_counter) -> None:
        if max_reasks < 0:
            raise ValueError(f"max_reasks must be >= 0, got {max_reasks}")
        self.client = client
        self.max_reasks = max_reasks
        self.grammar = grammar
        self.max_tokens = max_tokens
        self.name = name or f"llm:{client.model}"
        self.clock = clock

    def connect(self) -> None:
        """Open the client, and load or compute the fixed prompt's state where it keeps one."""
        self.client.connect()
        warm = getattr(self.client, "warm", None)
        if callable(warm):
            warm(prompt.SYSTEM_PROMPT)

    def close(self) -> None:
        self.client.close()

    def messages_for(self, utterance: str, context: Context) -> list[ChatMessage]:
        """The prompt this interpreter sends for ``utterance`` (first or second stage)."""
        if context.pending_question:
            return prompt.clarification_messages(utterance, context)
        return prompt.messages(utterance, context)

    def interpret(self, utterance: str, context: Context) -> Reply:
        t0 = self.clock()
        if is_explicit_stop(utterance):
            return stop_reply(utterance, source=self.name, seconds=self.clock() - t0)
        msgs = self.messages_for(utterance, context)
        gbnf = None
        if self.grammar:
            scene = context.scene
            gbnf = wire_grammar(scene.landmarks.names, len(scene.trajectory),
                                scene.frame.names())
        t_llm = t_parse = 0.0
        raws: list[str] = []
        error = ""
        for _attempt in range(self.max_reasks + 1):
            t1 = self.clock()
            try:
                done = self.client.complete(msgs, grammar=gbnf, max_tokens=self.max_tokens)
            except BackendError as e:  # timeouts, server errors, a backend not installed
                t_llm += self.clock() - t1
                return Reply.didnt_catch(raw=RAW_SEPARATOR.join(raws), error=str(e),
                                         source=self.name,
                                         timings={"llm": t_llm, "parse": t_parse})
            t2 = self.clock()
            t_llm += t2 - t1
            raw = done.text
            raws.append(raw)
            try:
                parsed = parse_for(raw, context)
            except ModificationError as e:
                t_parse += self.clock() - t2
                error = str(e)
                msgs = prompt.reask_messages(msgs, raw, error)
                continue
            t_parse += self.clock() - t2
            return Reply(parsed.modification, parsed.sentence, raw, 1.0,
                         {"llm": t_llm, "parse": t_parse}, self.name)
        return Reply.didnt_catch(
            raw=RAW_SEPARATOR.join(raws),
            error=f"invalid reply after {len(raws)} attempts: {error}",
            source=self.name, timings={"llm": t_llm, "parse": t_parse})
