"""What the robot says: a short assurance of the most significant change, or an open question.

Assurances never name parameters technically (no numbers, "velocity", "multiplier", "waypoint");
questions never suggest a parameter (appendix prompt) and name the landmark when one was
mentioned. Wording varies deterministically with the utterance (a CRC of its text), so the same
utterance always gets the same sentence and a conversation does not sound canned.

Verbosity: ``full`` (a sentence), ``short`` (a few words), ``silent`` (no assurance; a question is
still asked, since a clarification without a question cannot be answered).
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence
from dataclasses import dataclass, replace

VERBOSITIES = ("full", "short", "silent")

STAGE_PHRASES = {
    "approach": "on the way to you", "retreat": "on the way back", "contact": "while I'm working",
    "start": "at the start", "end": "toward the end", "between": "in between",
    "transfer": "going from one spot to the next",
}


@dataclass(frozen=True)
class Said:
    """One change to put into words."""

    quantity: str  # velocity | force | attract | repel | up | down | shift
    k: float  # magnitude as an increase (>= 1)
    where: str = ""  # "" (everywhere), "around your wrist", "on the way back"
    target: str = ""  # for position: "your elbow", "the coffee mug"
    direction: str = ""  # for shift: left/right/forward/back/up/down
    weight: float = 0.0  # significance (|log k|), the largest is said first
    exact: bool = False  # the person named the amount ("half the speed"): say it back


def pick(options: Sequence[str], seed: str) -> str:
    return options[zlib.crc32(seed.encode("utf-8")) % len(options)]


def _amount(k: float, even: bool) -> str:
    if even:
        return "even "
    if k <= 1.25:
        return "just a touch "
    if k <= 1.6:
        return "a little "
    if k >= 2.4:
        return "much "
    return ""


_EXACT = {"velocity+": "go twice as fast", "velocity-": "go half as fast",
          "force+": "press twice as hard", "force-": "use half the pressure"}


def _phrase(s: Said, even: bool, seed: str) -> str:
    if s.exact and abs(s.k - 2.0) < 1e-9 and s.quantity in _EXACT and not even:
        return _EXACT[s.quantity] + (f" {s.where}" if s.where else "")
    m = _amount(s.k, even)
    lot = "a lot " if m == "much " else m
    where = f" {s.where}" if s.where else ""
    q = s.quantity
    if q == "velocity+":
        return pick((f"go {m}faster{where}", f"move {m}more quickly{where}",
                     f"pick up the pace{where}" if not m else f"go {m}faster{where}"), seed)
    if q == "velocity-":
        return pick((f"go {m}slower{where}", f"slow down{where}" if not m else
                     f"go {m}slower{where}", f"take it {m}more slowly{where}"), seed)
    if q == "force+":
        return pick((f"press {m}harder{where}", f"press {m}more firmly{where}",
                     f"use {lot}more pressure{where}"), seed)
    if q == "force-":
        return pick((f"be {m}gentler{where}", f"press {m}more lightly{where}",
                     f"use {lot}less pressure{where}"), seed)
    if q == "attract":
        return pick((f"stay {m}closer to {s.target}", f"move {m}closer to {s.target}"), seed)
    if q == "repel":
        return pick((f"keep {m}further away from {s.target}",
                     f"give {s.target} {lot}more room"), seed)
    if q in ("up", "down"):
        toward = f" toward {s.target}" if s.target else ""
        return f"move {m}further {q}{toward}"
    d = {"left": "to the left", "right": "to the right", "forward": "forward", "back": "back",
         "up": "up", "down": "down"}.get(s.direction, s.direction)
    amount = {"a lot ": " a lot", "a little ": " a little", "just a touch ": " a touch",
              "even ": " even more"}.get(lot, "")
    return f"move {d}{amount}"


_SHORT = {"velocity+": "Faster", "velocity-": "Slower", "force+": "Firmer", "force-": "Gentler",
          "attract": "Closer", "repel": "Further away", "up": "Further up", "down": "Further down"}


def assurance(said: Sequence[Said], seed: str, verbosity: str = "full", *, even: bool = False,
              undo: bool = False) -> str:
    """The sentence confirming ``said`` (most significant first)."""
    if verbosity == "silent" or not said:
        return ""
    items = sorted(said, key=lambda s: -s.weight)
    if verbosity == "short":
        s = items[0]
        if s.quantity == "shift":
            word = {"left": "Left", "right": "Right", "forward": "Forward", "back": "Back",
                    "up": "Up", "down": "Down"}.get(s.direction, s.direction.title())
        else:
            word = _SHORT[s.quantity]
        tail = f" {s.where}" if s.where else (f" to {s.target}" if s.quantity == "attract"
                                              and s.target else "")
        if undo:
            return "Undone."
        return f"{'Even ' + word.lower() if even else word}{tail}."
    main = _phrase(items[0], even, seed)
    if len(items) > 1 and items[1].quantity != items[0].quantity:
        first, second = items[0], items[1]
        if first.where and first.where == second.where and first.quantity[:-1] in (
                "velocity", "force") and second.quantity[:-1] in ("velocity", "force"):
            # one place for both: "go slower and be gentler around your elbow"
            main = (f"{_phrase(replace(first, where=''), even, seed)} and "
                    f"{_phrase(replace(second, where=''), even, seed + '+')} {first.where}")
        else:
            if first.target and second.where == f"around {first.target}":
                second = replace(second, where="there")  # "closer to the mug and slower there"
            main += " and " + _phrase(second, even, seed + "+")
    if undo:
        return pick((f"Okay, undoing that: I'll {main}.", f"Sure, I'll {main} to undo that.",
                     f"Undoing that, I'll {main}."), seed)
    return pick((f"I'll {main}.", f"Okay, I'll {main}.", f"Sure, I'll {main}.",
                 f"Got it, I'll {main}."), seed)


def question(seed: str, verbosity: str = "full", landmark: str | None = None,
             kind: str = "unclear") -> str:
    """An open clarifying question that suggests no parameter; names ``landmark`` if given."""
    if kind == "didnt_catch":
        return "Sorry, I didn't catch that. Could you say it again?"
    if verbosity == "short":
        return f"What should I change about {landmark}?" if landmark else "What should I change?"
    if kind == "here":
        return "What would you like me to do here?"
    if kind == "cannot":
        if landmark:
            return pick((f"I can't find {landmark} on this path. What would you like me to do?",
                         f"I'm not working near {landmark}. What would you like me to change?"),
                        seed)
        return "I can't do that on this path. What would you like me to change?"
    if landmark:
        return pick((f"What would you like me to change about {landmark}?",
                     f"What should I do differently with {landmark}?",
                     f"How can I make this better for {landmark}?",
                     f"Could you tell me more about {landmark}?"), seed)
    return pick(("What would you like me to change?", "What should I do differently?",
                 "Could you tell me more about what you'd like?",
                 "How can I make this better for you?"), seed)
