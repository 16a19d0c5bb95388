"""The third held-back set (cases/heldout3) with its gold replies passes 100 %, and is independent.

``cases/heldout3`` was written before any tuning on it and must never be tuned on (see its
README). These tests only check that the set is consistent: its gold replies pass, stronger or
milder readings of up/down cases still pass, scope cases reject the global change, trivial
interpreters score low, and no utterance is shared with the other sets (compared programmatically,
normalised; nothing is printed but the shared count).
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
from bridge_hri.interpret.llm import parse_for
from bridge_hri.modification import Modification, Parsed, parse_reply

CASES = Path(__file__).resolve().parents[1] / "cases"
SET = CASES / "heldout3"


def _cases(split: str = "heldout3") -> list[Case]:
    return load_cases(sorted((CASES / split).glob("*.yaml")))


def _norm(text: str) -> str:
    return " ".join(text.lower().strip(" .!?,").split())


def test_gold_replies_pass_every_case() -> None:
    cases = _cases()
    assert len(cases) >= 110
    report = run_cases(cases, FakeInterpreter.from_file(SET / "gold.yaml"))
    failures = [r.line() for r in report.results if not r.passed]
    assert not failures, "\n".join(failures)


def test_gold_map_has_exactly_the_set_utterances() -> None:
    gold = FakeInterpreter.from_file(SET / "gold.yaml").replies
    utterances = [c.utterance for c in _cases()]
    assert len(utterances) == len(set(utterances))
    assert set(gold) == set(utterances)


def test_gold_replies_are_strict_wire_format() -> None:
    """Every gold reply is what a model should write: the strict parser accepts it."""
    gold = FakeInterpreter.from_file(SET / "gold.yaml").replies
    for case in _cases():
        parse_for(gold[case.utterance], case.context(), strict=True)


def test_covers_every_category_outcome_and_object_scenes() -> None:
    cases = _cases()
    cats = Counter(c.category for c in cases)
    for cat in ("vel", "frc", "pos", "stage", "multi", "hist", "asr", "stop", "clar", "ign",
                "imp", "obj"):
        assert cats[cat] >= 4, cat
    assert cats["obj"] >= 35
    assert set(Counter(c.expect.outcome for c in cases)) == {
        "change", "clarify", "ignore", "no_change", "stop"}
    own = [c for c in cases if c.trajectory_ref.startswith("scenes/")]
    assert own and all(c.category == "obj" for c in own)


@pytest.mark.parametrize("other", ["dev", "dev2", "heldout", "heldout2"])
def test_shares_no_utterance_with_other_sets(other: str) -> None:
    mine = {_norm(c.utterance) for c in _cases()}
    n_shared = len(mine & {_norm(c.utterance) for c in _cases(other)})
    assert n_shared == 0, f"{n_shared} utterance(s) shared with cases/{other}"


def test_object_and_assistive_counts() -> None:
    cases = _cases()
    body = [c for c in cases if c.category != "obj"]
    assert len(body) >= 75
    assert sum(c.expect.outcome == "stop" for c in cases) >= 8


def _gold_cases() -> list[tuple[Case, Parsed]]:
    fake = FakeInterpreter.from_file(SET / "gold.yaml")
    out = []
    for case in _cases():
        sc = case.scene
        out.append((case, parse_reply(fake.replies.get(case.utterance, ""),
                                      landmarks=sc.landmarks, n_waypoints=len(sc.trajectory))))
    return out


def test_stronger_or_milder_readings_still_pass() -> None:
    """Any sensible strength passes an up/down case: the gold change x1.58 or x0.5 (in log)."""
    bad = []
    for case, parsed in _gold_cases():
        e = case.expect
        qs = [q for q in (e.velocity, e.force) if q is not None]
        if e.outcome != "change" or any(q.factor.label not in ("up", "down") for q in qs):
            continue
        for p in (1.58, 0.5):
            res = check(case, Reply(parsed.modification.power(p), "Okay."))
            if not res.passed:
                bad.append(f"{case.id} (power {p}): {res.reason}")
    assert not bad, "\n".join(bad)


def test_cases_tell_scopes_apart() -> None:
    """Where a case names waypoints that must stay unchanged, the global change fails it."""
    for case, _ in _gold_cases():
        e = case.expect
        for name in ("velocity", "force"):
            q = getattr(e, name)
            if q is None or q.unchanged is None:
                continue
            k = 0.5 if q.factor.hi <= 1.0 else 2.0
            mod = Modification(velocity=k) if name == "velocity" else Modification(force=k)
            assert not check(case, Reply(mod, "Okay.")).passed, case.id


def test_trivial_interpreters_score_low() -> None:
    """Always ignoring, always asking or always stopping passes few cases."""
    cases = _cases()
    for mod, sentence in ((Modification(), ""), (Modification(clarification=True), "What?"),
                          (Modification(stop=True), "Stopping.")):
        passed = sum(check(c, Reply(mod, sentence)).passed for c in cases)
        assert passed / len(cases) < 0.2
