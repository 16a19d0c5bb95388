"""An interpreter that looks replies up in a file: {exact utterance: raw wire-format reply}.

It exercises everything downstream of a model (the parser, the session, the editor) without one,
and replays gold replies in evaluations. An utterance not in the file gets an empty reply (the
robot ignores it). Replies go through the same parser and scene checks as a real model's.
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping
from pathlib import Path

import yaml

from bridge_hri.errors import ConfigError, ModificationError
from bridge_hri.interpret.base import Context, Reply
from bridge_hri.interpret.llm import parse_for
from bridge_hri.modification import Modification


class FakeInterpreter:
    """Replies from a mapping of exact utterance text to the raw reply."""

    def __init__(self, replies: Mapping[str, str], *, name: str = "fake") -> None:
        bad = [k for k, v in replies.items() if not isinstance(k, str) or not isinstance(v, str)]
        if bad:
            raise ConfigError(f"{name}: every key and value must be text; bad entry: {bad[0]!r}")
        self.replies = dict(replies)
        self.name = name

    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> FakeInterpreter:
        """Read the YAML mapping; the interpreter is named ``fake:PATH``."""
        p = Path(path)
        try:
            text = p.read_text(encoding="utf-8")
        except OSError as e:
            raise ConfigError(f"fake:{p}: cannot read: {e.strerror}") from None
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            line = f" (line {mark.line + 1})" if mark is not None else ""
            raise ConfigError(f"fake:{p}: not valid YAML{line}") from None
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError(f"fake:{p}: must be a mapping of utterance -> raw reply")
        return cls({str(k): "" if v is None else str(v) for k, v in data.items()},
                   name=f"fake:{p}")

    def interpret(self, utterance: str, context: Context) -> Reply:
        t0 = time.perf_counter()
        raw = self.replies.get(utterance)
        if raw is None:
            raw = self.replies.get(utterance.strip(), "")
        try:
            parsed = parse_for(raw, context, strict=False)
        except ModificationError as e:
            return Reply.didnt_catch(raw=raw, error=str(e), source=self.name,
                                     timings={"parse": time.perf_counter() - t0})
        mod: Modification = parsed.modification
        return Reply(mod, parsed.sentence, raw, 1.0, {"parse": time.perf_counter() - t0},
                     self.name)
