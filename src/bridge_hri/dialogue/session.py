"""The dialogue manager: one :class:`Session` per person and trajectory.

It turns each utterance into a :class:`Turn`: it asks the interpreter (with the history and any
pending clarifying question), applies the reply with the editor according to the study strategy
(paper, section 4.3), keeps an undo stack of exact previous trajectories, and logs every event.

Strategies:

* ``bidirectional`` (BRIDGE): edits, and the robot says the reply's sentence (an assurance or a
  clarifying question; the answer to a question is read with the second-stage prompt).
* ``unidirectional`` (ablation): edits, silent; an unclear utterance resumes unchanged.
* ``baseline``: no edits, silent; the robot only pauses and resumes its original path.

An explicit stop stops under every strategy, before any interpreter runs (safety is not a
strategy choice); it is silent outside ``bidirectional``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, get_args

from bridge_hri.dialogue.log import SessionLog
from bridge_hri.editing import DEFAULT, EditParams, edit
from bridge_hri.errors import ConfigError, ModificationError
from bridge_hri.interpret.base import DIDNT_CATCH, Context, Exchange, Interpreter, Reply
from bridge_hri.interpret.llm import stop_reply
from bridge_hri.interpret.stop import is_explicit_stop
from bridge_hri.modification import Modification, to_wire
from bridge_hri.scene import Scene
from bridge_hri.trajectory import Trajectory

Strategy = Literal["bidirectional", "unidirectional", "baseline"]
STRATEGIES: tuple[str, ...] = get_args(Strategy)
UNDONE = "I've undone the last change."
NOTHING_TO_UNDO = "There is nothing to undo."


@dataclass(frozen=True)
class Turn:
    """The outcome of one utterance (or of an undo)."""

    utterance: str  # what the person said ("/undo" for an undo command)
    reply: Reply  # the interpreter's reply (after editor checks)
    spoken: str  # what the robot says; "" when silent
    before: Trajectory  # the trajectory the utterance was made on
    after: Trajectory  # the trajectory to execute now (``before`` when nothing changed)
    version: int  # trajectory version after this turn (0 = the planned trajectory)
    changed: bool  # True when ``after`` differs from ``before``
    stop: bool  # the robot must stop now
    latency_s: float  # utterance in -> trajectory and sentence out [s]
    timings: dict[str, float]  # per-stage seconds: the interpreter's, plus "edit" and "total"
    capped: frozenset[str] = frozenset()  # editor caps that bound ("v_max", "d_max", ...)


@dataclass(frozen=True)
class _Undo:
    trajectory: Trajectory  # exactly what to restore
    n_exchanges: int  # the interpreter's history length before the change
    modification: Modification  # the change that was applied


def _undoes(mod: Modification, last: Modification, tol: float = 1e-9) -> bool:
    """True when ``mod`` is the reciprocal of ``last``: the paper's spoken "undo that".

    The reciprocal only approximately reverts a landmark change (the Gaussian factor
    1 + (k - 1) g is not inverted by 1/k) or an attraction, so the session restores the exact
    previous trajectory instead of applying it.
    """
    if last.is_identity():
        return False
    both = last.then(mod)
    factors = [both.velocity, both.force,
               *(k for c in both.landmarks.values() for k in (c.velocity, c.force, c.attract)),
               *(k for c in both.waypoints.values() for k in (c.velocity, c.force))]
    return (all(abs(k - 1.0) <= tol for k in factors)
            and all(abs(d) <= tol for d in both.shift.values()))


class Session:
    """History, clarification loop, strategy, undo and log for one interaction."""

    def __init__(
        self,
        scene: Scene,
        interpreter: Interpreter,
        *,
        strategy: str = "bidirectional",
        params: EditParams = DEFAULT,
        log: SessionLog | None = None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        if strategy not in STRATEGIES:
            raise ConfigError(f"unknown strategy '{strategy}'; valid: {', '.join(STRATEGIES)}")
        self.planned = scene
        self._scene = scene
        self.interpreter = interpreter
        self.strategy = strategy
        self.params = params
        self.log = log
        self.clock = clock
        self.version = 0
        self.pending_question: str | None = None
        self._turns: list[Turn] = []
        self._exchanges: list[Exchange] = []  # what the interpreter sees as history
        self._undo: list[_Undo] = []
        if log is not None:
            log.event("session", scene=scene.name, strategy=strategy,
                      interpreter=getattr(interpreter, "name", type(interpreter).__name__),
                      n_waypoints=len(scene.trajectory),
                      landmarks=list(scene.landmarks.names), params=vars(params))

    def close(self) -> None:
        """Close the log (the interpreter belongs to the caller)."""
        if self.log is not None:
            self.log.close()

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # state ----------------------------------------------------------------------------------
    @property
    def scene(self) -> Scene:
        """The current scene: the planned one with every accepted edit applied."""
        return self._scene

    @property
    def trajectory(self) -> Trajectory:
        return self._scene.trajectory

    @property
    def history(self) -> tuple[Turn, ...]:
        """Every turn so far, undo commands included, oldest first."""
        return tuple(self._turns)

    @property
    def can_undo(self) -> bool:
        return bool(self._undo)

    def context(self) -> Context:
        """What the interpreter sees for the next utterance."""
        return Context(self._scene, tuple(self._exchanges), self.pending_question, self.params)

    # turns ----------------------------------------------------------------------------------
    def handle(self, text: str) -> Turn:
        """Interpret ``text``, apply it under the strategy, log it, and say what to do."""
        t0 = self.clock()
        before = self._scene.trajectory
        question = self.pending_question
        if is_explicit_stop(text):
            reply = stop_reply(text, source="session", seconds=self.clock() - t0)
        else:
            reply = self._interpret(text)
        self.pending_question = None
        after, capped, t_edit, undone = before, frozenset[str](), 0.0, False
        if reply.stop:
            pass
        elif (reply.changes and self.strategy != "baseline" and self._undo
              and _undoes(reply.modification, self._undo[-1].modification)):
            after, undone = self._undo.pop().trajectory, True
        elif reply.changes and self.strategy != "baseline":
            t1 = self.clock()
            try:
                result = edit(before, self._scene.landmarks, reply.modification, self.params,
                              frame=self._scene.frame)
                after, capped = result.trajectory, result.capped
            except ModificationError as e:
                reply = Reply.didnt_catch(raw=reply.raw, error=f"editor: {e}",
                                          source=reply.source, timings=reply.timings)
            t_edit = self.clock() - t1
        elif (reply.clarification and self.strategy == "bidirectional"
              and reply.sentence and reply.sentence != DIDNT_CATCH and reply.error is None):
            self.pending_question = reply.sentence
        changed = after != before
        if changed:
            if not undone:
                self._undo.append(_Undo(before, len(self._exchanges), reply.modification))
            self._scene = self._scene.with_trajectory(after)
            self.version += 1
        if self.strategy != "baseline":
            self._exchanges.append(Exchange(text, reply))
        spoken = reply.sentence if self.strategy == "bidirectional" else ""
        total = self.clock() - t0
        timings = {**reply.timings, "edit": t_edit, "total": total}
        turn = Turn(text, reply, spoken, before, after, self.version, changed, reply.stop, total,
                    timings, capped)
        self._turns.append(turn)
        self._log_turn("turn", turn, answered=question)
        return turn

    def _interpret(self, text: str) -> Reply:
        name = getattr(self.interpreter, "name", type(self.interpreter).__name__)
        t0 = self.clock()
        try:
            return self.interpreter.interpret(text, self.context())
        except Exception as e:  # an interpreter bug must not end the dialogue: log and ask again
            return Reply.didnt_catch(error=f"{type(e).__name__}: {e}", source=name,
                                     timings={"interpret": self.clock() - t0})

    def undo(self) -> Turn:
        """Restore the exact trajectory before the last change (and forget that exchange)."""
        t0 = self.clock()
        before = self._scene.trajectory
        self.pending_question = None
        if not self._undo:
            reply = Reply(Modification(), NOTHING_TO_UNDO, "", 1.0, {}, "session")
            after = before
        else:
            step = self._undo.pop()
            del self._exchanges[step.n_exchanges:]
            after = step.trajectory
            self._scene = self._scene.with_trajectory(after)
            self.version += 1
            reply = Reply(Modification(), UNDONE, "", 1.0, {}, "session")
        changed = after != before
        spoken = reply.sentence if self.strategy == "bidirectional" else ""
        total = self.clock() - t0
        turn = Turn("/undo", reply, spoken, before, after, self.version, changed, False, total,
                    {"total": total})
        self._turns.append(turn)
        self._log_turn("undo", turn)
        return turn

    def _log_turn(self, kind: str, turn: Turn, answered: str | None = None) -> None:
        if self.log is None:
            return
        r = turn.reply
        self.log.event(
            kind,
            utterance=turn.utterance,
            raw=r.raw,
            reply=to_wire(r.modification, r.sentence),
            sentence=r.sentence,
            spoken=turn.spoken,
            source=r.source,
            confidence=r.confidence,
            error=r.error,
            stop=turn.stop,
            clarification=r.clarification,
            answered_question=answered,
            changed=turn.changed,
            capped=sorted(turn.capped),
            timings=turn.timings,
            latency_s=turn.latency_s,
            version=turn.version,
            strategy=self.strategy,
        )


class _Replayer:
    """Answers with the replies a log recorded, in order (the model is not needed to replay)."""

    name = "replay"

    def __init__(self, replies: list[str]) -> None:
        self._replies = list(replies)

    def interpret(self, utterance: str, context: Context) -> Reply:
        from bridge_hri.modification import parse_reply

        raw = self._replies.pop(0) if self._replies else ""
        parsed = parse_reply(raw, landmarks=context.scene.landmarks,
                             n_waypoints=len(context.scene.trajectory))
        return Reply(parsed.modification, parsed.sentence, raw, 1.0, {}, self.name)


def replay(events: list[dict[str, object]], scene: Scene, *,
           params: EditParams = DEFAULT) -> Session:
    """Re-run a logged session on ``scene`` from its events (see :func:`~.log.read_log`).

    Each logged reply (wire format) is applied again in order and undos are redone, so the
    returned session ends on the trajectory the logged one ended on.
    """
    strategy = next((str(e.get("strategy")) for e in events if e.get("kind") == "session"),
                    "bidirectional")
    turns = [e for e in events if e.get("kind") in ("turn", "undo")]
    replayer = _Replayer([str(e.get("reply") or "") for e in turns if e["kind"] == "turn"
                          and not is_explicit_stop(str(e.get("utterance") or ""))])
    session = Session(scene, replayer, strategy=strategy, params=params)
    for e in turns:
        if e["kind"] == "undo":
            session.undo()
        else:
            session.handle(str(e.get("utterance") or ""))
    return session
