"""Local interpreter: the sentence (never technical, varied, verbosity) and the wire format."""

from __future__ import annotations

import re

import pytest

from bridge_hri.errors import ConfigError
from bridge_hri.interpret.base import Context, Interpreter
from bridge_hri.interpret.local import LocalInterpreter
from bridge_hri.modification import parse_reply
from test_local_helpers import ask

CHANGES = [
    "go faster", "a little slower", "be gentler near my wrist", "way too rough",
    "slower when you move away from me", "higher up my arm", "stay away from my elbow",
    "slower and gentler", "20 percent faster", "press harder on my forearm", "much softer",
]
TECHNICAL = re.compile(r"\d|velocity|multiplier|waypoint|attract|global|landmark|factor|force:|"
                       r"yaml|newton|m/s")


@pytest.mark.parametrize("utterance", CHANGES)
def test_assurance_is_one_plain_sentence(utterance: str) -> None:
    r = ask("bathing", utterance)
    assert r.changes
    s = r.sentence
    assert s and s[0].isupper() and s.endswith(".") and s.count(".") == 1
    assert not TECHNICAL.search(s.lower()), s
    assert len(s.split()) <= 16


def test_sentences_vary_but_are_deterministic() -> None:
    a = {ask("feeding", u).sentence for u in ("go faster", "faster please", "Go faster!",
                                              "could you go faster", "faster")}
    assert len(a) >= 2
    assert ask("feeding", "go faster").sentence == ask("feeding", "go faster").sentence


def test_sentence_mentions_the_place() -> None:
    assert "wrist" in ask("bathing", "gentler near my wrist").sentence
    assert "mug" in ask("table-wiping", "slower near the mug").sentence
    assert "back" in ask("feeding", "slower on the way back").sentence


def test_raw_is_the_wire_format_of_the_reply() -> None:
    for u in [*CHANGES, "hmm", "stop", "I'm happy"]:
        r = ask("bathing", u)
        parsed = parse_reply(r.raw)
        assert parsed.modification == r.modification, u
        assert parsed.sentence == r.sentence


def test_verbosity() -> None:
    short = LocalInterpreter(verbosity="short")
    silent = LocalInterpreter(verbosity="silent")
    full = ask("bathing", "be gentler near my wrist").sentence
    s = ask("bathing", "be gentler near my wrist", interp=short).sentence
    assert 0 < len(s.split()) < len(full.split())
    assert ask("bathing", "be gentler near my wrist", interp=silent).sentence == ""
    q = ask("bathing", "this doesn't feel good", interp=silent)
    assert q.clarification and q.sentence.endswith("?")
    with pytest.raises(ConfigError):
        LocalInterpreter(verbosity="loud")


def test_protocol() -> None:
    interp = LocalInterpreter()
    assert isinstance(interp, Interpreter) and interp.name == "local"
    from bridge_hri.files import load_scene
    r = interp.interpret("faster", Context(load_scene("bathing")))
    assert r.source == "local" and set(r.timings) == {"local"}
