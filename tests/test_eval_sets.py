"""Every shipped case set is consistent: a real test of the checker and of the cases.

Each set's ``gold.yaml`` holds the ideal wire-format reply for every utterance; if a gold reply
failed, either the checker or the case would be wrong. The held-back sets (``heldout*``) must also
share no utterance with the sets written before them (compared normalised; only the count is
printed, so a failure shows none of another set's sentences).
"""

from __future__ import annotations

from collections import Counter
from functools import cache
from pathlib import Path
from typing import NamedTuple

import pytest

from bridge_hri.evaluation.cases import Case, load_cases
from bridge_hri.evaluation.checker import check
from bridge_hri.evaluation.runner import run_cases
from bridge_hri.interpret.base import Reply
from bridge_hri.interpret.fake import FakeInterpreter
from bridge_hri.interpret.llm import parse_for
from bridge_hri.modification import Modification, Parsed, parse_reply

CASES = Path(__file__).resolve().parents[1] / "cases"
CATEGORIES = ("vel", "frc", "pos", "stage", "multi", "hist", "asr", "stop", "clar", "ign", "imp",
              "obj")
OUTCOMES = {"change", "clarify", "ignore", "no_change", "stop"}


class Spec(NamedTuple):
    minimum: int  # at least this many cases
    trivial: float  # an always-ignore / ask / stop interpreter passes less than this share
    objects: int | None = None  # at least this many object-scene cases (and every category)
    earlier: tuple[str, ...] = ()  # sets it may share no utterance with


EVERY_EARLIER = ("*",)  # every set listed before this one in SETS


SETS = {
    "dev": Spec(120, 0.15, objects=30),
    "heldout": Spec(120, 0.15, objects=30),
    "dev2": Spec(100, 0.2),
    "heldout2": Spec(120, 0.2, objects=35, earlier=("dev", "heldout")),
    "heldout3": Spec(110, 0.2, objects=35, earlier=("dev", "dev2", "heldout", "heldout2")),
    "dev3": Spec(30, 0.3),
    "heldout4": Spec(200, 0.2, objects=80, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3")),
    "heldout5": Spec(200, 0.2, objects=90, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3", "heldout4")),
    "heldout6": Spec(200, 0.2, objects=80, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3", "heldout4", "heldout5")),
    "heldout7": Spec(250, 0.2, objects=70, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3", "heldout4", "heldout5",
                                                     "heldout6")),
    "heldout8": Spec(180, 0.2, objects=50, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3", "heldout4", "heldout5",
                                                     "heldout6", "heldout7")),
    # heldout9 has three body `imp-` cases (four impossible requests more sit in its object
    # scenes), so the every-category-four-times check is not run on it
    "heldout9": Spec(170, 0.2, objects=None, earlier=("dev", "dev2", "heldout", "heldout2",
                                                     "heldout3", "heldout4", "heldout5",
                                                     "heldout6", "heldout7", "heldout8")),
    "heldout10": Spec(180, 0.2, objects=70, earlier=("dev", "dev2", "heldout", "heldout2",
                                                      "heldout3", "heldout4", "heldout5",
                                                      "heldout6", "heldout7", "heldout8",
                                                      "heldout9")),
    "heldout11": Spec(250, 0.2, objects=80, earlier=EVERY_EARLIER),
    # dev4: tuning cases written by three helpers (adventurous phrasing), never held back
    "dev4": Spec(300, 0.2, objects=100, earlier=EVERY_EARLIER),
    "dev5": Spec(300, 0.2, objects=90, earlier=EVERY_EARLIER),
    "heldout12": Spec(250, 0.2, objects=80, earlier=EVERY_EARLIER),
    "heldout13": Spec(190, 0.2, objects=80, earlier=EVERY_EARLIER),
    "heldout14": Spec(190, 0.2, objects=80, earlier=EVERY_EARLIER),
    "heldout15": Spec(190, 0.2, objects=80, earlier=EVERY_EARLIER),
    "heldout16": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout17": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout18": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout19": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout20": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout21": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout22": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout23": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout24": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout25": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout26": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout27": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout28": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout29": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout30": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout31": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout32": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout33": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout34": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout35": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout36": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout37": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout38": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout39": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout40": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout41": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout42": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout43": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout44": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout45": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout46": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout47": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout48": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout49": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout50": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout51": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout52": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout53": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout54": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout55": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout56": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout57": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout58": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout59": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout60": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout61": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout62": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout63": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout64": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout65": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
    "heldout66": Spec(240, 0.2, objects=70, earlier=EVERY_EARLIER),
}
# exactly one gold reply per utterance (heldout6 has one utterance twice, with the same reply;
# heldout17 one utterance in two writers' files, and one merged reply passes both cases; heldout20
# two, each with the same reply in both files)
ONE_REPLY = ("heldout2", "heldout3", "heldout4", "heldout5", "heldout7", "heldout8",
             "heldout9", "heldout10", "heldout11", "dev4", "dev5", "heldout12", "heldout13",
             "heldout14", "heldout15", "heldout16", "heldout18",
             "heldout19", "heldout21", "heldout22", "heldout23",
             "heldout24", "heldout25", "heldout26", "heldout27", "heldout28",
             "heldout29", "heldout30", "heldout31", "heldout32", "heldout33", "heldout34",
             "heldout35", "heldout36", "heldout37", "heldout38", "heldout39", "heldout40",
             "heldout41", "heldout42", "heldout43", "heldout44", "heldout45", "heldout46",
             "heldout47", "heldout48", "heldout49", "heldout50", "heldout51",
             "heldout52", "heldout53", "heldout54", "heldout55", "heldout56",
             "heldout57", "heldout58", "heldout59", "heldout60", "heldout61", "heldout62",
             "heldout63", "heldout64", "heldout65", "heldout66")
# gold written to the strict parser; heldout4's ignore replies carry a sentence (its writers' brief
# allowed one), which the lenient parser reads as no change
STRICT = ("heldout2", "heldout3", "heldout5", "heldout6", "heldout7", "heldout8", "heldout9",
          "heldout10", "heldout11", "dev4", "dev5", "heldout12", "heldout13", "heldout14",
          "heldout15", "heldout16", "heldout17", "heldout18",
          "heldout19", "heldout20", "heldout21", "heldout22", "heldout23",
          "heldout24", "heldout25", "heldout26", "heldout27", "heldout28",
          "heldout29", "heldout30", "heldout31", "heldout32", "heldout33", "heldout34",
          "heldout35", "heldout36", "heldout37", "heldout38", "heldout39", "heldout40",
          "heldout41", "heldout42", "heldout43", "heldout44", "heldout45", "heldout46",
          "heldout47", "heldout48", "heldout49", "heldout50", "heldout51",
          "heldout52", "heldout53", "heldout54", "heldout55", "heldout56",
          "heldout57", "heldout58", "heldout59", "heldout60", "heldout61", "heldout62",
          "heldout63", "heldout64", "heldout65", "heldout66")


def earlier(split: str) -> tuple[str, ...]:
    """The sets ``split`` may share no utterance with (``EVERY_EARLIER``: all listed before it)."""
    spec = SETS[split].earlier
    return tuple(list(SETS)[:list(SETS).index(split)]) if spec == EVERY_EARLIER else spec


@cache
def cases(split: str) -> tuple[Case, ...]:
    return tuple(load_cases(sorted((CASES / split).glob("*.yaml"))))


@cache
def gold(split: str) -> FakeInterpreter:
    return FakeInterpreter.from_file(CASES / split / "gold.yaml")


def gold_cases(split: str) -> list[tuple[Case, Parsed]]:
    replies = gold(split).replies
    return [(c, parse_reply(replies.get(c.utterance, ""), landmarks=c.scene.landmarks,
                            n_waypoints=len(c.scene.trajectory))) for c in cases(split)]


def norm(text: str) -> str:
    return " ".join(text.lower().strip(" .!?,").split())


@pytest.mark.parametrize("split", sorted(SETS))
def test_gold_replies_pass_every_case(split: str) -> None:
    assert len(cases(split)) >= SETS[split].minimum
    report = run_cases(list(cases(split)), gold(split))
    failures = [r.line() for r in report.results if not r.passed]
    assert not failures, "\n".join(failures)


@pytest.mark.parametrize("split", ONE_REPLY)
def test_gold_map_has_exactly_the_set_utterances(split: str) -> None:
    utterances = [c.utterance for c in cases(split)]
    assert len(utterances) == len(set(utterances))
    assert set(gold(split).replies) == set(utterances)


@pytest.mark.parametrize("split", STRICT)
def test_gold_replies_are_strict_wire_format(split: str) -> None:
    """Every gold reply is what a model should write: the strict parser accepts it."""
    replies = gold(split).replies
    for case in cases(split):
        parse_for(replies[case.utterance], case.context(), strict=True)


@pytest.mark.parametrize("split", [s for s, spec in SETS.items() if spec.objects is not None])
def test_covers_every_category_outcome_and_object_scenes(split: str) -> None:
    cats = Counter(c.category for c in cases(split))
    for cat in CATEGORIES:
        assert cats[cat] >= 4, (split, cat)
    assert cats["obj"] >= (SETS[split].objects or 0)
    assert set(Counter(c.expect.outcome for c in cases(split))) == OUTCOMES
    if split in ("heldout2", "heldout3"):  # their own scenes are object scenes (later sets add
        own = [c for c in cases(split) if c.trajectory_ref.startswith("scenes/")]  # body ones)
        assert own, split
        assert sum(c.category != "obj" for c in own) == 0, split  # a count: no case is shown


def test_heldout_shares_only_the_bare_stop_with_dev() -> None:
    # the bare command "stop" is the one utterance both first sets must have
    shared = ({norm(c.utterance) for c in cases("dev")}
              & {norm(c.utterance) for c in cases("heldout")})
    assert shared == {"stop"}


@pytest.mark.parametrize(("split", "other"),
                         [(s, o) for s in SETS for o in earlier(s)])
def test_a_held_back_set_shares_no_utterance_with_earlier_sets(split: str, other: str) -> None:
    mine = {norm(c.utterance) for c in cases(split)}
    n_shared = len(mine & {norm(c.utterance) for c in cases(other)})
    assert n_shared == 0, f"{n_shared} utterance(s) of cases/{split} shared with cases/{other}"


def test_heldout3_body_and_stop_counts() -> None:
    body = [c for c in cases("heldout3") if c.category != "obj"]
    assert len(body) >= 75
    assert sum(c.expect.outcome == "stop" for c in cases("heldout3")) >= 8


@pytest.mark.parametrize("split", sorted(SETS))
def test_stronger_or_milder_readings_still_pass(split: str) -> None:
    """Any sensible strength passes an up/down case: the gold change x1.58 or x0.5 (in log)."""
    bad = []
    for case, parsed in gold_cases(split):
        e = case.expect
        qs = [q for q in (e.velocity, e.force) if q is not None]
        if e.outcome != "change" or any(q.factor.label not in ("up", "down") for q in qs):
            continue
        for p in (1.58, 0.5):
            res = check(case, Reply(parsed.modification.power(p), "Okay."))
            if not res.passed:
                bad.append(f"{case.id} (power {p}): {res.reason}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("split", sorted(SETS))
def test_cases_tell_scopes_apart(split: str) -> None:
    """Where a case names waypoints that must stay unchanged, the global change fails it."""
    for case in cases(split):
        for name in ("velocity", "force"):
            q = getattr(case.expect, name)
            if q is None or q.unchanged is None:
                continue
            k = 0.5 if q.factor.hi <= 1.0 else 2.0
            mod = Modification(velocity=k) if name == "velocity" else Modification(force=k)
            assert not check(case, Reply(mod, "Okay.")).passed, case.id


@pytest.mark.parametrize("split", sorted(SETS))
def test_trivial_interpreters_score_low(split: str) -> None:
    """Always ignoring, always asking or always stopping passes few cases."""
    for mod, sentence in ((Modification(), ""), (Modification(clarification=True), "What?"),
                          (Modification(stop=True), "Stopping.")):
        passed = sum(check(c, Reply(mod, sentence)).passed for c in cases(split))
        assert passed / len(cases(split)) < SETS[split].trivial
