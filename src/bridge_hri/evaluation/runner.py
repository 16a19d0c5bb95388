"""Running cases through an interpreter, and the report (``../shared/FORMATS.md`` section 2).

The report's ``summary`` holds passed, failed, accuracy, latency_p50_s, latency_p95_s and
interpreter; ``cases`` holds id, passed, reason, reply and latency_s for each case (plus expected
and got, to read failures without the case file). ``by_category`` (the id's prefix) and
``by_scene`` break the accuracy down.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from bridge_hri.editing import DEFAULT, EditParams
from bridge_hri.evaluation.cases import Case
from bridge_hri.evaluation.checker import check
from bridge_hri.interpret.base import Interpreter, Reply
from bridge_hri.modification import to_wire


@dataclass(frozen=True)
class CaseResult:
    """One case's result."""

    case: Case
    passed: bool
    reason: str  # "" when passed
    expected: str
    got: str
    reply: str  # the raw reply (the wire format)
    latency_s: float  # interpret() wall time [s]

    def line(self) -> str:
        """The one-line failure report: id, expected, got, reply."""
        reply = " ".join(self.reply.split()) or "(empty)"
        return (f"FAIL {self.case.id}: expected {self.expected}; got {self.got}: {self.reason}; "
                f"reply: {reply}")

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.case.id, "passed": self.passed, "reason": self.reason,
                "reply": self.reply, "latency_s": round(self.latency_s, 6),
                "expected": self.expected, "got": self.got,
                "trajectory": self.case.trajectory_ref, "source": self.case.source}


@dataclass(frozen=True)
class EvalReport:
    """All results of one run."""

    results: tuple[CaseResult, ...]
    interpreter: str

    @property
    def passed(self) -> int:
        return sum(r.passed for r in self.results)

    @property
    def failed(self) -> int:
        return len(self.results) - self.passed

    @property
    def accuracy(self) -> float:
        return self.passed / len(self.results) if self.results else 0.0

    def latency(self, q: float) -> float | None:
        """The q-th percentile of interpret() latency [s], None without cases."""
        if not self.results:
            return None
        return float(np.percentile([r.latency_s for r in self.results], q))

    def summary_line(self) -> str:
        return f"{self.passed} passed, {self.failed} failed"

    def _groups(self, key: Callable[[CaseResult], str]) -> dict[str, dict[str, Any]]:
        out: dict[str, dict[str, Any]] = {}
        for r in self.results:
            g = out.setdefault(key(r), {"passed": 0, "failed": 0})
            g["passed" if r.passed else "failed"] += 1
        for g in out.values():
            g["accuracy"] = round(g["passed"] / (g["passed"] + g["failed"]), 4)
        return dict(sorted(out.items()))

    def to_dict(self) -> dict[str, Any]:
        def rnd(x: float | None) -> float | None:
            return None if x is None else round(x, 6)

        return {
            "summary": {"passed": self.passed, "failed": self.failed,
                        "accuracy": round(self.accuracy, 4),
                        "latency_p50_s": rnd(self.latency(50)),
                        "latency_p95_s": rnd(self.latency(95)),
                        "interpreter": self.interpreter},
            "by_category": self._groups(lambda r: r.case.category),
            "by_scene": self._groups(lambda r: r.case.scene.name or r.case.trajectory_ref),
            "cases": [r.to_dict() for r in self.results],
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2) + "\n"


def raw_reply(reply: Reply) -> str:
    """The reply as wire-format text: the raw model text, else a rendering of the modification."""
    return reply.raw or to_wire(reply.modification, reply.sentence)


def run_case(case: Case, interpreter: Interpreter, params: EditParams = DEFAULT,
             clock: Callable[[], float] = time.perf_counter) -> CaseResult:
    """Interpret the case's utterance in its context and check the effect.

    An interpreter that raises (the protocol says it must not) fails the case; it does not
    stop the run.
    """
    expected = case.expect.describe()
    t0 = clock()
    try:
        reply = interpreter.interpret(case.utterance, case.context(params))
    except Exception as e:
        return CaseResult(case, False, f"the interpreter raised {type(e).__name__}: {e}",
                          expected, "error", "", clock() - t0)
    latency = clock() - t0
    res = check(case, reply, params)
    return CaseResult(case, res.passed, res.reason, expected, res.got, raw_reply(reply), latency)


def run_cases(cases: Sequence[Case], interpreter: Interpreter, *, params: EditParams = DEFAULT,
              progress: Callable[[int, int], None] | None = None) -> EvalReport:
    """Run every case in order; ``progress(done, total)`` is called after each."""
    results: list[CaseResult] = []
    for i, case in enumerate(cases, start=1):
        results.append(run_case(case, interpreter, params))
        if progress is not None:
            progress(i, len(cases))
    return EvalReport(tuple(results), getattr(interpreter, "name", type(interpreter).__name__))


def select(cases: Iterable[Case], tags: Sequence[str] = ()) -> list[Case]:
    """Cases whose id starts with one of ``tags`` + "-" (every case when no tags)."""
    cases = list(cases)
    if not tags:
        return cases
    want = [t.rstrip("-").lower() for t in tags]
    return [c for c in cases
            if any(c.category.lower() == t or c.id.lower().startswith(t + "-") for t in want)]
