"""The shipped case sets with their gold replies pass 100 %: a real test of the checker and cases.

Each set's ``gold.yaml`` holds the ideal wire-format reply for every utterance. If a gold reply
failed, either the checker or the case would be wrong.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from bridge_hri.evaluation.cases import load_cases
from bridge_hri.evaluation.runner import run_cases
from bridge_hri.interpret.fake import FakeInterpreter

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
