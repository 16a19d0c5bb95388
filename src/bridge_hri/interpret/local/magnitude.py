"""How much: numbers ("by half", "20 percent", "a third") and graded words near a cue."""

from __future__ import annotations

import re

from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt


def grade(text: str, at: int | None = None, cue_len: int = 0) -> tuple[float, bool]:
    """The graded word nearest to position ``at`` (the cue), else the first listed; default 2."""
    best: tuple[int, float] | None = None
    for rx, k in pt.GRADES:
        for m in rx.finditer(text):
            if at is None:
                return k, True
            if text[m.end():].startswith((" feel", " touch", " reach")):
                continue  # "I can barely feel it" asks for more, not for a little more
            d = min(abs(m.end() - at), abs(m.start() - at))
            if best is None or d < best[0]:
                best = (d, k)
    if best is not None:
        return best[1], True
    return lx.DEFAULT_K, False


_UNITS = {"mm": 0.001, "millimetre": 0.001, "millimeter": 0.001, "cm": 0.01, "centimetre": 0.01,
          "centimeter": 0.01, "inch": 0.0254, "inches": 0.0254}
_AMOUNT = {"a": 1.0, "an": 1.0, "one": 1.0, "two": 2.0, "three": 3.0, "four": 4.0, "five": 5.0,
           "half a": 0.5, "half an": 0.5, "a couple of": 2.0, "a few": 3.0}
DISTANCE = re.compile(r"\b(\d+(?:\.\d+)?|half an?|a couple of|a few|an?|one|two|three|four|five)"
                       r"\s*(mm|millimet(?:re|er)s?|cm|centimet(?:re|er)s?|inch(?:es)?)\b")


def distance(clause: str) -> float | None:
    """Metres named in ``clause`` ("3 cm", "an inch", "half a centimetre"), or None."""
    m = DISTANCE.search(clause)
    if m is None:
        return None
    amount = _AMOUNT.get(m.group(1)) or float(m.group(1))
    unit = m.group(2)
    per = _UNITS.get(unit) or _UNITS.get(unit.rstrip("s")) or _UNITS["cm"]
    return amount * per


def magnitude(clause: str, prefix: str, suffix: str, sign: int, cue: str = "|"
               ) -> tuple[int, float, bool]:
    """(sign, k, graded) from numbers, then graded words near the cue."""
    if "the very " in clause:  # "at the very start": which part, not how much
        clause, prefix, suffix = (re.sub(r"\bthe very ", "the ", t)
                                  for t in (clause, prefix, suffix))
    if re.search(r"\bhalve\b", clause):
        return -1, 2.0, True  # "could you halve how hard you're pressing"
    if re.search(r"\bhalf (?:as|the|of the|speed|pace|pressure|force)\b(?! time)", clause):
        return -1, 2.0, True
    if re.search(r"\b(?:barely|hardly|almost|scarcely) (?:any|no)\b", clause):
        return -1, lx.K_MAX, True  # "barely any pressure there": as little as one change may
    m = re.search(r"\b(third|quarter)(?: of the| the)? (?:speed|pace|pressure|force)\b", clause)
    if m:  # "quarter speed": a quarter of it (within the bound of one change)
        return -1, min(3.0 if m.group(1) == "third" else 4.0, lx.K_MAX), True
    m = re.search(r"(\d+(?:\.\d+)?)\s*percent", clause)
    if m:
        p = float(m.group(1)) / 100.0
        if p <= 0:
            return sign, 1.0, True
        if sign > 0:
            return sign, min(1.0 + p, lx.K_MAX), True
        return sign, lx.K_MAX if p >= 1 - lx.K_MIN else 1.0 / (1.0 - p), True
    m = re.search(r"\b(?:down |back )?to (?:about |around |roughly |just )?(?:a|one)"
                  r" (third|quarter)"
                  r"\b(?! (?:of|as) (?:the )?(?:way|distance)\b)", clause)
    if m:  # "cut the speed to a third": x 1/3
        return -1, min(3.0 if m.group(1) == "third" else 4.0, lx.K_MAX), True
    m = re.search(r"\b(?:down |back )?to (?:about |around |roughly )?(two|three) (thirds|quarters)"
                  r"\b(?! (?:of|as) (?:the )?(?:way|distance)\b)", clause)
    if m:  # "reduce velocity to two thirds": x 2/3
        frac = {"two": 2, "three": 3}[m.group(1)] / (3.0 if m.group(2) == "thirds" else 4.0)
        return -1, min(1.0 / frac, lx.K_MAX), True
    m = re.search(r"\b(a|one|two|three) (third|quarter)s?(?: of)? (?:as|the)\b", clause)
    if m:  # "a third as fast": a factor below one
        frac = {"a": 1, "one": 1, "two": 2, "three": 3}[m.group(1)] / (
            3.0 if m.group(2) == "third" else 4.0)
        return -1, min(1.0 / frac, lx.K_MAX), True
    m = re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                  r"(two|three) (thirds|quarters)\b", clause)
    if m:  # "slow it down by two thirds": x (1 - 2/3)
        frac = {"two": 2, "three": 3}[m.group(1)] / (3.0 if m.group(2) == "thirds" else 4.0)
        return sign, (min(round(1.0 / (1.0 - frac), 6), lx.K_MAX) if sign < 0
                      else 1.0 + frac), True
    m = re.search(r"\b(?:a|one) (third|quarter)\b(?! (?:as|of|the|time|go|try)\b)", clause)
    if m:  # "slow down a third", "by one third": x (1 - 1/3) or x (1 + 1/3)
        d = 3.0 if m.group(1) == "third" else 4.0
        return sign, (d / (d - 1.0) if sign < 0 else (d + 1.0) / d), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                 r"(?:a )?half\b", clause):
        return sign, (2.0 if sign < 0 else 1.5), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately "
                 r"|something like |say )?a third\b"
                 r"|\ba third (?:slower|less|faster|more|lower|higher|harder"
                 r"|softer|gentler|lighter|quicker|firmer)", clause):
        return sign, (1.5 if sign < 0 else 4.0 / 3.0), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                 r"a quarter\b|\ba quarter (?:slower|less|faster|more|harder|softer"
                 r"|gentler|lighter|quicker|firmer)", clause):
        return sign, (4.0 / 3.0 if sign < 0 else 1.25), True
    if re.search(r"\bhalf again\b", clause):
        return sign, 1.5, True
    num = lx.number_factor(clause)
    if num is not None:
        return sign, min(max(num, 1.0), lx.K_MAX), True
    head = " ".join(prefix.split()[-5:])
    near = head + f" {cue} " + " ".join(suffix.split()[:4])
    k, graded = grade(near, len(head) + 1, len(cue))
    if not graded:  # "ease up on the pressure a little": the grade may sit anywhere
        k, graded = grade(clause, len(prefix), len(cue))
    return sign, k, graded


GRADE_ONLY = re.compile(r"^(?:yes |yeah |okay |just |maybe |only |please |(?:both|each"
                        r"|the two of them|both of them|the pair of them|all of it)(?: of them)?"
                        r" )*(?:" + "|".join(p for p, _ in lx.GRADES)
                        + r")(?: please| more| less| each| of each| for both| on both| apiece"
                        r"| the both of them| for each)?$")
# ("faster and firmer, both just a little": the grade is for every change of the clause before)
GRADE_ALL = re.compile(r"^(?:both|each|the two of them|both of them|the pair of them)\b"
                       r"|\b(?:each|of each|for both|on both|apiece|the both of them|for each)$")
