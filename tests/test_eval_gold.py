"""The shipped case sets with their gold replies pass 100 %: a real test of the checker and cases.

Each set's ``gold.yaml`` holds the ideal wire-format reply for every utterance. If a gold reply
failed, either the checker or the case would be wrong.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from bridge_hri.evaluation.cases import Case, load_cases
from bridge_hri.evaluation.checker import check
from bridge_hri.evaluation.runner import run_cases
from bridge_hri.interpret.base import Reply
from bridge_hri.interpret.fake import FakeInterpreter
from bridge_hri.modification import Modification, Parsed, parse_reply

CASES = Path(__file__).resolve().parents[1] / "cases"


@pytest.mark.parametrize(("split", "minimum"), [("dev", 120), ("heldout", 120)])
def test_gold_replies_pass_every_case(split: str, minimum: int) -> None:
    files = sorted((CASES / split).glob("*.yaml"))
    cases = load_cases(files)
    assert len(cases) >= minimum
    report = run_cases(cases, FakeInterpreter.from_file(CASES / split / "gold.yaml"))
    failures = [r.line() for r in report.results if not r.passed]
    assert not failures, "\n".join(failures)


def test_sets_cover_every_category_and_object_scenes() -> None:
    for split in ("dev", "heldout"):
        cases = load_cases(sorted((CASES / split).glob("*.yaml")))
        cats = Counter(c.category for c in cases)
        for cat in ("vel", "frc", "pos", "stage", "multi", "hist", "asr", "stop", "clar", "ign",
                    "imp", "obj"):
            assert cats[cat] >= 4, (split, cat)
        assert cats["obj"] >= 30
        outcomes = Counter(c.expect.outcome for c in cases)
        assert set(outcomes) == {"change", "clarify", "ignore", "no_change", "stop"}


def test_heldout_shares_no_utterance_with_dev() -> None:
    def utterances(split: str) -> set[str]:
        return {" ".join(c.utterance.lower().strip(" .!?").split())
                for c in load_cases(sorted((CASES / split).glob("*.yaml")))}

    # the bare command "stop" is the one utterance both sets must have
    assert utterances("dev") & utterances("heldout") == {"stop"}


def _gold_cases(split: str) -> list[tuple[Case, Parsed]]:
    fake = FakeInterpreter.from_file(CASES / split / "gold.yaml")
    out = []
    for case in load_cases(sorted((CASES / split).glob("*.yaml"))):
        raw = fake.replies.get(case.utterance, "")
        sc = case.scene
        out.append((case, parse_reply(raw, landmarks=sc.landmarks,
                                      n_waypoints=len(sc.trajectory))))
    return out


@pytest.mark.parametrize("split", ["dev", "heldout"])
def test_stronger_or_milder_readings_still_pass(split: str) -> None:
    """Any sensible strength passes an up/down case: the gold change x1.6 or x0.5 (in log)."""
    bad = []
    for case, parsed in _gold_cases(split):
        e = case.expect
        qs = [q for q in (e.velocity, e.force) if q is not None]
        if e.outcome != "change" or any(q.factor.label not in ("up", "down") for q in qs):
            continue
        for p in (1.58, 0.5):
            mod = parsed.modification.power(p)
            res = check(case, Reply(mod, "Okay."))
            if not res.passed:
                bad.append(f"{case.id} (power {p}): {res.reason}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("split", ["dev", "heldout"])
def test_cases_tell_scopes_apart(split: str) -> None:
    """Where a case names waypoints that must stay unchanged, the global change fails it."""
    for case, _ in _gold_cases(split):
        e = case.expect
        for name in ("velocity", "force"):
            q = getattr(e, name)
            if q is None or q.unchanged is None:
                continue
            k = 0.5 if q.factor.hi <= 1.0 else 2.0
            res = check(case, Reply(Modification(**{name: k}), "Okay."))
            assert not res.passed, case.id


@pytest.mark.parametrize("split", ["dev", "heldout"])
def test_trivial_interpreters_score_low(split: str) -> None:
    """Always ignoring, always asking or always stopping passes only the cases of that outcome."""
    cases = [c for c, _ in _gold_cases(split)]
    for mod, sentence in ((Modification(), ""), (Modification(clarification=True), "What?"),
                          (Modification(stop=True), "Stopping.")):
        passed = sum(check(c, Reply(mod, sentence)).passed for c in cases)
        assert passed / len(cases) < 0.15
