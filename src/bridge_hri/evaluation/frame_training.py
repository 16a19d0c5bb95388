"""Train the local interpreter's frame model on case sets, and cross-validate it by set.

The model (``interpret/local/learned.py``) learns from the *expectations* of cases, so any set in
the FORMATS.md case format is training data. Only sets that have been measured (or were written for
tuning) may be used: a set still held back must stay out, or its figure means nothing. The sets
are named explicitly (``cases/training-sets.txt``), and the model records them with a digest.

Cross-validation holds out whole sets, never single cases: cases of one set share scenes and
writers, so a case-level split would flatter the model.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from bridge_hri.errors import CaseFileError
from bridge_hri.evaluation.cases import Case, Expectation, load_cases
from bridge_hri.evaluation.checker import check
from bridge_hri.interpret.local import learned as ml
from bridge_hri.interpret.local.interpreter import LocalInterpreter, frame_features

Progress = Callable[[str], None]


def effects(expect: Expectation) -> tuple[str, ...]:
    """The model's effect labels for a case's expectation (empty unless a change)."""
    if expect.outcome != "change":
        return ()
    out: list[str] = []
    for name, short in (("velocity", "vel"), ("force", "for")):
        q = getattr(expect, name)
        if q is None:
            continue
        if q.factor.lo > 1.0:
            out.append(f"{short}_up")
        elif q.factor.hi < 1.0:
            out.append(f"{short}_down")
        else:
            return ()  # a range across 1 ("about the same") teaches no direction
    pos = expect.position
    if pos is not None:
        out.append("pos_toward" if pos.toward else "pos_away" if pos.away_from else "pos_dir")
    return tuple(out)


def examples(cases: Sequence[Case]) -> list[ml.Example]:
    return [ml.Example(tuple(frame_features(c.utterance, c.context())), c.expect.outcome,
                       effects(c.expect)) for c in cases]


def set_files(set_dir: Path) -> list[Path]:
    """A set's case files (reply maps such as gold.yaml are skipped by the loader)."""
    files = sorted([*set_dir.glob("*.yaml"), *set_dir.glob("*.yml")])
    if not files:
        raise CaseFileError("no case files in this training set", source=str(set_dir))
    return files


def read_sets_file(path: Path) -> list[Path]:
    """Set directories listed one per line (``#`` comments), relative to the file."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise CaseFileError(f"cannot read the training-set list: {e.strerror}",
                            source=str(path)) from e
    out = []
    for n, line in enumerate(lines, 1):
        name = line.split("#", 1)[0].strip()
        if not name:
            continue
        d = path.parent / name
        if not d.is_dir():
            raise CaseFileError(f"'{name}' is not a directory", source=str(path), line=n)
        out.append(d)
    if not out:
        raise CaseFileError("no training sets listed", source=str(path))
    return out


def load_sets(dirs: Sequence[Path], progress: Progress | None = None
              ) -> dict[str, list[Case]]:
    out: dict[str, list[Case]] = {}
    for d in dirs:
        out[d.name] = load_cases(set_files(d))
        if progress:
            progress(f"read {d.name}: {len(out[d.name])} cases")
    return out


def train_sets(sets: dict[str, list[Case]], dirs: Sequence[Path],
               progress: Progress | None = None) -> ml.FrameModel:
    cases = [c for cs in sets.values() for c in cs]
    if progress:
        progress(f"features for {len(cases)} cases")
    exs = examples(cases)
    if progress:
        progress("fitting")
    files = [f for d in dirs for f in set_files(d)]
    meta: dict[str, object] = {"sets": sorted(sets), "cases": len(cases),
                               "digest": ml.digest(files)}
    return ml.train(exs, meta=meta)


@dataclass
class Tally:
    passed: int = 0
    total: int = 0
    body: list[int] = field(default_factory=lambda: [0, 0])
    objects: list[int] = field(default_factory=lambda: [0, 0])
    unclear_changed: int = 0

    def add(self, case: Case, ok: bool, changed: bool) -> None:
        self.passed += ok
        self.total += 1
        part = self.objects if case.category == "obj" else self.body
        part[0] += ok
        part[1] += 1
        self.unclear_changed += case.expect.outcome == "clarify" and changed

    def line(self) -> str:
        def pct(a: int, b: int) -> str:
            return f"{a}/{b} = {100 * a / b:.1f} %" if b else "-"
        return (f"{pct(self.passed, self.total)}; body {pct(*self.body)}; "
                f"objects {pct(*self.objects)}; unclear that changed {self.unclear_changed}")


def cross_validate(sets: dict[str, list[Case]], folds: int,
                   progress: Progress | None = None) -> tuple[Tally, Tally, list[str]]:
    """Rules alone vs rules with a model trained on the other folds' sets, per held-out fold."""
    names = sorted(sets)
    rules, both = Tally(), Tally()
    changed_cases: list[str] = []
    plain = LocalInterpreter(learned=False)
    feats = {n: examples(sets[n]) for n in names}
    for k in range(folds):
        held = [n for i, n in enumerate(names) if i % folds == k]
        train = [ex for n in names if n not in held for ex in feats[n]]
        model = ml.train(train)
        helped = LocalInterpreter(model=model)
        for n in held:
            for c in sets[n]:
                a = check(c, ra := plain.interpret(c.utterance, c.context()))
                b = check(c, rb := helped.interpret(c.utterance, c.context()))
                rules.add(c, a.passed, ra.changes)
                both.add(c, b.passed, rb.changes)
                if a.passed != b.passed:
                    changed_cases.append(f"{'fixed' if b.passed else 'broke'} {n} {c.id}")
        if progress:
            progress(f"fold {k + 1}/{folds}: held out {', '.join(held)}")
    return rules, both, changed_cases


def say(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)
