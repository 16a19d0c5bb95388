"""The GBNF grammar: well-formed, lists this trajectory's names, and admits the wire format only.

The grammar is checked without llama.cpp: it has no recursion, so it translates to a Python regex.
"""

from __future__ import annotations

import re

import pytest

from bridge_hri.llm.grammar import literal, rule_names, wire_grammar
from bridge_hri.modification import LandmarkChange, Modification, WaypointChange, to_wire

NAMES = ("left wrist", "left elbow", "mouth")


def to_regex(gbnf: str) -> re.Pattern[str]:
    """A regex equal to a non-recursive GBNF grammar (literals, classes, groups, ?, *, +, |)."""
    rules: dict[str, str] = {}
    for line in gbnf.splitlines():
        if "::=" in line:
            name, body = line.split("::=", 1)
            rules[name.strip()] = body.strip()

    def expand(name: str, depth: int = 0) -> str:
        assert depth < 20, "recursive grammar"
        body, out, i = rules[name], [], 0
        while i < len(body):
            c = body[i]
            if c == '"':
                j = i + 1
                while body[j] != '"':
                    j += 2 if body[j] == "\\" else 1
                import json

                out.append(re.escape(json.loads(body[i:j + 1])))
                i = j + 1
            elif c == "[":
                j = body.index("]", i + 1)
                out.append(body[i:j + 1].replace("\\n", "\n"))
                i = j + 1
            elif c.isalpha():
                j = i
                while j < len(body) and (body[j].isalnum() or body[j] == "-"):
                    j += 1
                out.append("(?:" + expand(body[i:j], depth + 1) + ")")
                i = j
            elif c == "(":
                out.append("(?:")
                i += 1
            elif c in ")|?*+":
                out.append(c)
                i += 1
            elif c == "{":  # bounded repetition {m,n}: the same in both syntaxes
                j = body.index("}", i)
                out.append(body[i:j + 1])
                i = j + 1
            else:
                i += 1
        return "".join(out)

    return re.compile(expand("root"), re.DOTALL)


def test_well_formed_every_rule_defined_and_used() -> None:
    g = wire_grammar(NAMES, 19, ["up", "down", "left"])
    defined, referenced = rule_names(g)
    assert "root" in defined
    assert referenced <= defined, referenced - defined
    assert defined - {"root"} <= referenced, (defined - {"root"}) - referenced
    assert g.count('"') % 2 == 0


def test_lists_this_trajectorys_names_and_numbers() -> None:
    g = wire_grammar(NAMES, 12, ["up", "down"])
    for name in NAMES:
        assert literal(name) in g
    assert '"12"' in g and '"13"' not in g
    assert '"left"' not in g  # the frame defines only up/down


def test_admits_the_wire_format() -> None:
    rx = to_regex(wire_grammar(NAMES, 19, ["up", "down", "left", "right"]))
    mods = [
        Modification(velocity=0.5),
        Modification(force=2.0, velocity=1.5),
        Modification(clarification=True),
        Modification(stop=True),
        Modification(shift={"left": -0.02}),
        Modification(landmarks={"left elbow": LandmarkChange(force=0.5, attract=3.0)}),
        Modification(waypoints={3: WaypointChange(velocity=1 / 1.5), 19: WaypointChange(2.0)}),
    ]
    for mod in mods:
        text = f"```yaml\n{to_wire(mod)}\n```\nI'm changing it."
        assert rx.fullmatch(text), text
    assert rx.fullmatch("```yaml\n```")  # "output nothing"
    assert not rx.fullmatch("```yaml\n```\n" + "x" * 300)  # a bounded sentence


@pytest.mark.parametrize("bad", [
    "```yaml\nleft knee:\n    force: 2.0\n```",  # not a landmark here
    "```yaml\nwaypoint 20:\n    force: 2.0\n```",  # no such waypoint
    "```yaml\nglobal:\n    shift:\n        forward: 0.02\n```",  # not in the frame
    "```yaml\nglobal:\n    speed: 2.0\n```",  # not a field
    "```yaml\nglobal:\n    velocity: -1\n```",  # not a multiplier
    "Sure! ```yaml\nglobal:\n    velocity: 2.0\n```",  # prose before the block
])
def test_rejects_everything_else(bad: str) -> None:
    rx = to_regex(wire_grammar(NAMES, 19, ["up", "down", "left", "right"]))
    assert not rx.fullmatch(bad)


def test_names_with_quotes_are_escaped() -> None:
    g = wire_grammar(['Bob\'s "lucky" mug'], 2)
    assert '"Bob\'s \\"lucky\\" mug"' in g
    rx = to_regex(g)
    assert rx.fullmatch('```yaml\nBob\'s "lucky" mug:\n    attract: 2.0\n```')


def test_no_landmarks_no_directions() -> None:
    g = wire_grammar([], 3, [])
    defined, referenced = rule_names(g)
    assert referenced <= defined and "lm-entry" not in defined and "shift-line" not in defined
    with pytest.raises(ValueError):
        wire_grammar([], 0)
