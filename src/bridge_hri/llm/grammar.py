"""GBNF grammars (llama.cpp's grammar format) that admit only the wire format for one trajectory.

With the grammar, a model can only write landmark names of this scene, waypoint numbers 1..n,
the frame's shift directions, valid multipliers ("2.0", "1/2.0") and flags, so every reply parses.
Pure string building: no llama.cpp needed. The accepted text is::

    ```yaml
    waypoint 3:
        velocity: 1/2.0
    global:
        shift:
            left: 0.02
    left wrist:
        force: 2.0
    ```
    I'm slowing down by half.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence

# The sentence: printable ASCII without backticks, at most ~240 characters.
# Multipliers: only changed values (the prompt: "nothing with a value of 1.0"), so never 1, 1.0
# or 1/1.0; increases up to 3.x, decreases as the unit fraction 1/x (the prompt's form).
_COMMON = r'''
mult ::= "1/" num | num
num ::= "1." nonzero | [2-3] ("." [0-9] [0-9]?)?
nonzero ::= [1-9] [0-9]? | "0" [1-9]
dist ::= "0." [0-9] [0-9]? [0-9]?
flag ::= "true" | "false"
sentence ::= [!-_a-~] [ -_a-~]{0,240}
'''


MAX_ENTRIES = 8  # scope entries one reply may hold (a stage change names a few waypoints)


def literal(text: str) -> str:
    """A GBNF string literal for ``text`` (quotes, backslashes and control characters escaped)."""
    return json.dumps(text, ensure_ascii=False)


def _alternatives(items: Iterable[str]) -> str:
    return " | ".join(literal(s) for s in items)


def wire_grammar(landmarks: Sequence[str], n_waypoints: int,
                 directions: Sequence[str] = ()) -> str:
    """The GBNF grammar for replies about a trajectory of ``n_waypoints`` with these landmarks.

    ``directions`` are the shift directions the scene's frame defines; without any, no shift can
    be written. The reply is a fenced block of zero or more scope entries, then an optional
    sentence.
    """
    if n_waypoints < 1:
        raise ValueError(f"a trajectory has at least one waypoint, got {n_waypoints}")
    entries = ["wp-entry", "global-entry"]
    # Nested optionals bound the number of entries, so a model that starts listing every
    # waypoint must close the block instead of running to max_tokens.
    depth = min(n_waypoints + len(landmarks) + 1, MAX_ENTRIES)
    rules = [
        'root ::= "```yaml\\n" ' + "(entry " * depth + ")?" * depth
        + ' "```" ("\\n" sentence)?',
        "",
        'wp-entry ::= "waypoint " wp-num ":\\n" wp-field wp-field?',
        "wp-num ::= " + _alternatives(str(i) for i in range(n_waypoints, 0, -1)),
        'wp-field ::= "    " ("force" | "velocity") ": " mult "\\n"',
        'global-entry ::= "global:\\n" global-field global-field? global-field? global-field? '
        'global-field?',
    ]
    gfields = ['("force" | "velocity") ": " mult "\\n"',
               '("clarification" | "stop") ": " flag "\\n"']
    if directions:
        gfields.append('"shift:\\n" shift-line shift-line? shift-line?')
        rules.append("global-field ::= \"    \" (" + " | ".join(gfields) + ")")
        rules.append('shift-line ::= "        " direction ": " dist "\\n"')
        rules.append("direction ::= " + _alternatives(directions))
    else:
        rules.append("global-field ::= \"    \" (" + " | ".join(gfields) + ")")
    if landmarks:
        entries.append("lm-entry")
        rules.append('lm-entry ::= lm-name ":\\n" lm-field lm-field? lm-field?')
        rules.append("lm-name ::= " + _alternatives(landmarks))
        rules.append('lm-field ::= "    " ("attract" | "force" | "velocity") ": " mult "\\n"')
    rules[1] = "entry ::= " + " | ".join(entries)
    return "\n".join(rules) + "\n" + _COMMON.strip() + "\n"


def rule_names(grammar: str) -> tuple[set[str], set[str]]:
    """(defined, referenced) rule names of a GBNF text: a cheap well-formedness check."""
    defined: set[str] = set()
    referenced: set[str] = set()
    for line in grammar.splitlines():
        if "::=" not in line:
            continue
        name, body = line.split("::=", 1)
        defined.add(name.strip())
        referenced.update(_references(body))
    return defined, referenced


def _references(body: str) -> set[str]:
    """Bare identifiers in a rule body, skipping string literals and character classes."""
    out: set[str] = set()
    i, n = 0, len(body)
    while i < n:
        c = body[i]
        if c == '"':
            i += 1
            while i < n and body[i] != '"':
                i += 2 if body[i] == "\\" else 1
            i += 1
        elif c == "[":
            i += 1
            while i < n and body[i] != "]":
                i += 2 if body[i] == "\\" else 1
            i += 1
        elif c.isalpha():
            j = i
            while j < n and (body[j].isalnum() or body[j] == "-"):
                j += 1
            out.add(body[i:j])
            i = j
        else:
            i += 1
    return out
