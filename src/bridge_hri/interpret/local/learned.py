"""A small learned second opinion for the rule parser: what kind of change was asked for.

The rules read scope, amounts, history and stages well; what they miss in new phrasings is mostly
the *frame*: which quantities change and which way ("I'm getting a bit battered here" is less
force; "you're awful slow" is more speed), and whether an utterance with no rule cue is a request,
a vague complaint (ask) or small talk (ignore). This module learns that frame from the tuning case
sets (``cases/``), never from a set still held back, with two linear models over sparse features:

- the outcome: change, clarify, ignore, no_change or stop (softmax);
- given a change, each effect: ``vel_up``, ``vel_down``, ``for_up``, ``for_down``,
  ``pos_toward``, ``pos_away``, ``pos_dir`` (independent sigmoids).

Features are the words and word pairs of the repaired utterance with every landmark mention
replaced by ``lm`` (so "my wrist" and "the toaster" read alike), the same with words replaced by
their classes (``data/word_clusters.txt``: groups of words of like meaning, from a sentence
encoder, so a word no tuning case used still says something), plus what the rules saw (intents,
a reference to the last change, a question pending). The weights ship as ``data/frame.npz``; the
training sets and a digest of their files are recorded in it so a stale model is caught by a test.
Scoring an utterance is a few dozen dictionary lookups and one small sum: tens of microseconds.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from bridge_hri.interpret.local.cues import find_stage, has_cue
from bridge_hri.interpret.local.intent import Intent, Parse
from bridge_hri.interpret.local.lexicon import BODY_WORDS
from bridge_hri.interpret.local.magnitude import grade
from bridge_hri.interpret.local.patterns import MOTION_SUBJECTS
from bridge_hri.interpret.local.scope import SceneInfo
from bridge_hri.modification import Modification

OUTCOMES = ("change", "clarify", "ignore", "no_change", "stop")
EFFECTS = ("vel_up", "vel_down", "for_up", "for_down", "pos_toward", "pos_away", "pos_dir")
MODEL_PATH = Path(__file__).parent / "data" / "frame.npz"
CLUSTERS_PATH = Path(__file__).parent / "data" / "word_clusters.txt"

_WORD = re.compile(r"[a-z']+|\d+")
FloatArray = NDArray[np.float64]


@lru_cache(maxsize=1)
def word_classes() -> dict[str, tuple[str, str]]:
    """Each common word's coarse and fine class (``tools/make_word_clusters.py``)."""
    out: dict[str, tuple[str, str]] = {}
    if CLUSTERS_PATH.is_file():
        for line in CLUSTERS_PATH.read_text(encoding="utf-8").splitlines():
            if line and not line.startswith("#"):
                w, a, b = line.split()
                out[w] = (f"c1:{a}", f"c2:{b}")
    return out


def features(text: str, p: Parse, *, pending: bool, prior: bool) -> list[str]:
    """The sparse features of one repaired utterance and what the rules read in it."""
    t = f" {text} "
    for w in sorted(set(p.mentioned), key=len, reverse=True):
        if w:
            t = re.sub(rf"\b{re.escape(w)}\b", " lm ", t)
    toks = _WORD.findall(t)
    seq = ["<s>", *toks, "</s>"]
    out = set(toks)
    # each word's classes, and each pair also with one word by its fine class: what was learned
    # of "bruised" and "sore" carries to "battered", a word no tuning case used
    classes = word_classes()
    for w in toks:
        if (c := classes.get(w)) is not None:
            out.update(c)
    for a, b in itertools.pairwise(seq):
        out.add(f"{a}_{b}")
        if (cb := classes.get(b)) is not None:
            out.add(f"{a}_{cb[1]}")
        if (ca := classes.get(a)) is not None:
            out.add(f"{ca[1]}_{b}")
    flags = {"#pending": pending, "#prior": prior, "#unclear": p.unclear,
             "#missing": bool(p.missing), "#int": bool(p.intents), "#cue": has_cue(text)}
    out.update(k for k, on in flags.items() if on)
    out.update(f"#r:{label(it)}" for it in p.intents)  # what the rules read: the model learns
    # where they are wrong ("no faster please" holds a cue and no request)
    if p.reference:
        out.add(f"#ref_{p.reference}")
    if pending:  # an answer to a question reads differently ("the speed")
        out.update(f"p:{w}" for w in toks)
    return sorted(out)


@dataclass(frozen=True)
class Frame:
    """The model's reading: outcome and effect probabilities."""

    outcome: dict[str, float]
    effects: dict[str, float]

    def change_effects(self, threshold: float = 0.5) -> frozenset[str]:
        return frozenset(e for e, p in self.effects.items() if p > threshold)

    def sure_change(self, level: float) -> frozenset[str] | None:
        """The effects when the model is at least ``level`` sure of a change and of each effect."""
        if self.outcome["change"] < level:
            return None
        if any(1.0 - level < p < level for p in self.effects.values()):
            return None
        chosen = self.change_effects()
        return chosen or None


class FrameModel:
    """The two linear models over one shared vocabulary."""

    def __init__(self, vocab: Sequence[str], w_out: FloatArray, w_eff: FloatArray,
                 meta: dict[str, object] | None = None) -> None:
        self.index = {f: i for i, f in enumerate(vocab)}
        self.vocab = tuple(vocab)
        self.w_out = w_out  # (len(vocab) + 1, len(OUTCOMES)); the last row is the bias
        self.w_eff = w_eff  # (len(vocab) + 1, len(EFFECTS))
        self.meta = meta or {}

    def read(self, feats: Iterable[str]) -> Frame:
        rows = [i for f in feats if (i := self.index.get(f)) is not None]
        rows.append(len(self.vocab))
        z = self.w_out[rows].sum(0)
        z = np.exp(z - z.max())
        po = z / z.sum()
        pe = 1.0 / (1.0 + np.exp(-self.w_eff[rows].sum(0)))
        return Frame(dict(zip(OUTCOMES, map(float, po), strict=True)),
                     dict(zip(EFFECTS, map(float, pe), strict=True)))

    # files -------------------------------------------------------------------------------------
    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, vocab=np.array("\n".join(self.vocab)),
                            w_out=self.w_out.astype(np.float32),
                            w_eff=self.w_eff.astype(np.float32),
                            meta=np.array(json.dumps(self.meta, sort_keys=True)))
        tmp.replace(path)  # never a half-written model

    @classmethod
    def load(cls, path: Path) -> FrameModel:
        with np.load(path, allow_pickle=False) as z:
            vocab = str(z["vocab"]).split("\n") if str(z["vocab"]) else []
            return cls(vocab, z["w_out"].astype(np.float64), z["w_eff"].astype(np.float64),
                       json.loads(str(z["meta"])))


@lru_cache(maxsize=4)
def load_model(path: Path = MODEL_PATH) -> FrameModel | None:
    """The shipped model, or None when there is none (the rules then work alone)."""
    return FrameModel.load(path) if path.is_file() else None


# using a reading -------------------------------------------------------------------------------
# (chosen by six-fold cross-validation over whole tuning sets, `bridge train-frame --cv 6`: from
# 0.7 to 0.9 the figures moved by under 0.2 points; no setting made an unclear case change)
RESCUE_LEVEL = 0.7  # how sure the model must be to act where the rules found no request
OVERRULE_LEVEL = 0.9  # ... to change which quantities the rules' reading changes, or which way
SWITCH_LEVEL = 0.7  # ... to ignore what the rules would ask about, or ask what they would ignore

_QUANTITY = {"vel": "velocity", "for": "force", "pos": "position"}


def reply_effects(mod: Modification) -> frozenset[str]:
    """The effect labels of a modification, read off its multipliers and moves."""
    out: set[str] = set()
    for q, up, down in (("velocity", "vel_up", "vel_down"), ("force", "for_up", "for_down"),
                        ("attract", "pos_toward", "pos_away")):
        ks = mod.multipliers(q)
        out.update(up for k in ks if k > 1.0)
        out.update(down for k in ks if k < 1.0)
    if any(v != 0.0 for v in mod.shift.values()):
        out.add("pos_dir")
    return frozenset(out)


def agreement(frame: Frame, mod: Modification) -> float:
    """How likely the model finds the reply the interpreter gave: its outcome, and for a change
    each effect present or absent as in the reply.

    The rules' own confidence hardly tells their right readings from their wrong ones (on fresh
    sets, heldout61 to 66, the wrong ones mostly came at 0.93); this does far better (see the
    README), so the reply's confidence is scaled by it and the hybrid router asks the LLM where
    the two disagree.
    """
    if mod.clarification:
        return frame.outcome["clarify"]
    if mod.is_identity():
        return frame.outcome["ignore"] + frame.outcome["no_change"]
    have = reply_effects(mod)
    p = frame.outcome["change"]
    for e, pe in frame.effects.items():
        p *= pe if e in have else 1.0 - pe
    return p


def label(it: Intent) -> str:
    """The effect an intent has, in the model's labels."""
    if it.quantity == "position":
        if it.mode == "shift":
            return "pos_dir"
        return "pos_toward" if it.mode == "step" or it.sign > 0 else "pos_away"
    return f"{it.quantity[:3]}_{'up' if it.sign > 0 else 'down'}"


def _parts(effect: str) -> tuple[str, int]:
    q, way = effect.split("_")
    return _QUANTITY[q], 1 if way in ("up", "toward") else -1


def _fresh(effect: str, text: str, p: Parse, info: SceneInfo) -> Intent | None:
    """A new intent for ``effect``, scoped by what the utterance names (None: can't say where)."""
    quantity, sign = _parts(effect)
    k, graded = grade(text)
    names = tuple(dict.fromkeys(p.mentioned_names))
    if quantity == "position":
        if effect == "pos_dir" or not names:
            return None  # no direction, or nothing to move toward or away from
        return Intent("position", sign, k, graded, "landmark", names, mode="attract")
    if names:
        return Intent(quantity, sign, k, graded, "landmark", names)
    stage, _ = find_stage(text, [])
    wps = info.stages_for(stage) if stage else ()
    if wps:
        return Intent(quantity, sign, k, graded, "stage", stage=stage, waypoints=wps)
    return Intent(quantity, sign, k, graded)


# "some gravy has run down my chin": news of another thing, never a request to rescue
_OTHER_THING = re.compile(r"^(?:some|the|a|my|this|that|our|his|her) (?:\w+ )?(\w+)"
                          r" (?:has|have|had|is|are|was|were|keeps|got|gone|went|ran|run)\b")


def rescue(frame: Frame, text: str, p: Parse, info: SceneInfo) -> list[Intent] | None:
    """Intents for an utterance the rules found no request in, when the model is sure of one."""
    want = frame.sure_change(RESCUE_LEVEL)
    if not want or p.missing or p.blocked or has_cue(text):
        return None  # (a speed or force word the rules read and made nothing of was negated or
        # reported: "no faster than this", "she said I walk too fast")
    other = _OTHER_THING.match(text)
    if other and other.group(1) not in MOTION_SUBJECTS and other.group(1) not in BODY_WORDS:
        return None
    out = [_fresh(e, text, p, info) for e in sorted(want)]
    return [it for it in out if it is not None] if all(out) else None


def overrule(intents: list[Intent], frame: Frame, text: str, p: Parse, info: SceneInfo
             ) -> list[Intent]:
    """The rules' intents, made to change what the model is sure was asked (scopes kept)."""
    want = frame.sure_change(OVERRULE_LEVEL)
    have = {label(it) for it in intents}
    if not want or (want <= have and {e[:3] for e in want} == {e[:3] for e in have}):
        return intents  # (the labels can't say "slower, except at my elbow": the rules can)
    kept = [it for it in intents if label(it) in want]
    spare = [it for it in intents if label(it) not in want]
    for effect in sorted(want - {label(it) for it in kept}):
        quantity, sign = _parts(effect)
        src = next((it for it in spare if it.quantity == quantity), None) or next(
            (it for it in spare if {it.quantity, quantity} <= {"velocity", "force"}), None)
        if src is not None and quantity == "position" and (
                effect == "pos_dir" or src.mode != "attract" or not src.names):
            src = None  # only a pull or a push turns round; a shift has no "other way" to read
        if src is not None:
            spare.remove(src)
            kept.append(Intent(quantity, sign, src.k, src.graded, src.where, src.names,
                               src.stage, src.waypoints, src.mode if quantity == "position"
                               else "", explicit_global=src.explicit_global))
            continue
        new = _fresh(effect, text, p, info)
        if new is None:
            return intents  # the model's reading can't be carried out: keep the rules'
        kept.append(new)
    return kept or intents


# training ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Example:
    features: tuple[str, ...]
    outcome: str
    effects: tuple[str, ...]  # for a change; empty otherwise


def _design(feats: Sequence[Sequence[str]], index: dict[str, int]
            ) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    rows: list[int] = []
    cols: list[int] = []
    bias = len(index)
    for r, fs in enumerate(feats):
        for f in fs:
            j = index.get(f)
            if j is not None:
                rows.append(r)
                cols.append(j)
        rows.append(r)
        cols.append(bias)
    return np.array(rows, dtype=np.int64), np.array(cols, dtype=np.int64)


def _fit(rows: NDArray[np.int64], cols: NDArray[np.int64], y: FloatArray, n_feats: int, *,
         softmax: bool, l2: float, iters: int, step: float) -> FloatArray:
    """Full-batch Adam on the (L2-regularised) log loss; deterministic."""
    n, c = y.shape
    w = np.zeros((n_feats + 1, c))
    m = np.zeros_like(w)
    v = np.zeros_like(w)
    for t in range(1, iters + 1):
        z = np.stack([np.bincount(rows, weights=w[cols, k], minlength=n) for k in range(c)], 1)
        if softmax:
            z -= z.max(1, keepdims=True)
            p = np.exp(z)
            p /= p.sum(1, keepdims=True)
        else:
            p = 1.0 / (1.0 + np.exp(-z))
        g = (p - y) / n
        grad = np.stack([np.bincount(cols, weights=g[rows, k], minlength=n_feats + 1)
                         for k in range(c)], 1)
        grad[:-1] += l2 * w[:-1] / n
        m = 0.9 * m + 0.1 * grad
        v = 0.999 * v + 0.001 * grad**2
        w -= step * (m / (1 - 0.9**t)) / (np.sqrt(v / (1 - 0.999**t)) + 1e-8)
    return w


def train(examples: Sequence[Example], *, min_count: int = 2, l2: float = 1.0,
          iters: int = 300, step: float = 0.05, meta: dict[str, object] | None = None
          ) -> FrameModel:
    """Fit both models; features seen fewer than ``min_count`` times are left out."""
    if not examples:
        raise ValueError("no examples to train on")
    counts = Counter(f for ex in examples for f in ex.features)
    vocab = sorted(f for f, k in counts.items() if k >= min_count)
    index = {f: i for i, f in enumerate(vocab)}
    rows, cols = _design([ex.features for ex in examples], index)
    y = np.zeros((len(examples), len(OUTCOMES)))
    for r, ex in enumerate(examples):
        y[r, OUTCOMES.index(ex.outcome)] = 1.0
    w_out = _fit(rows, cols, y, len(vocab), softmax=True, l2=l2, iters=iters, step=step)
    changes = [ex for ex in examples if ex.outcome == "change" and ex.effects]
    w_eff = np.zeros((len(vocab) + 1, len(EFFECTS)))
    if changes:
        rows, cols = _design([ex.features for ex in changes], index)
        y = np.zeros((len(changes), len(EFFECTS)))
        for r, ex in enumerate(changes):
            for e in ex.effects:
                y[r, EFFECTS.index(e)] = 1.0
        w_eff = _fit(rows, cols, y, len(vocab), softmax=False, l2=l2, iters=iters, step=step)
    return FrameModel(vocab, w_out, w_eff, meta)


def digest(paths: Iterable[Path]) -> str:
    """A digest of the training files' bytes and names (``set/file``), to tell a stale model."""
    h = hashlib.sha256()
    for p in sorted(paths, key=lambda p: (p.parent.name, p.name)):
        h.update(f"{p.parent.name}/{p.name}".encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]
