"""The session log: append-only JSON lines, one event per line, flushed as it is written.

Every line is an object with ``seq`` (0, 1, ... within the file's session), ``time`` (Unix
seconds), ``kind`` ("session", "turn", "undo", ...) and the event's fields. A crash loses at most
the event being written; :func:`read_log` reads a log back for replay or analysis.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from pathlib import Path
from types import TracebackType
from typing import IO, Any

from bridge_hri.errors import ConfigError


class SessionLog:
    """Appends events to ``path`` (created with its folder on the first event)."""

    def __init__(self, path: str | os.PathLike[str], *,
                 wall_clock: Callable[[], float] = time.time) -> None:
        self.path = Path(path)
        self.wall_clock = wall_clock
        self._fh: IO[str] | None = None
        self._seq = 0

    def event(self, kind: str, **fields: Any) -> dict[str, Any]:
        """Write one event and flush it; returns the record written."""
        record: dict[str, Any] = {"seq": self._seq, "time": round(self.wall_clock(), 6),
                                  "kind": kind, **fields}
        line = json.dumps(record, ensure_ascii=False, default=_jsonable)
        if self._fh is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fh = self.path.open("a", encoding="utf-8")
        self._fh.write(line + "\n")
        self._fh.flush()
        self._seq += 1
        return record

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self) -> SessionLog:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


def _jsonable(value: Any) -> Any:
    tolist = getattr(value, "tolist", None)
    if callable(tolist):
        return tolist()
    if isinstance(value, (set, frozenset, tuple)):
        return list(value)
    return str(value)


def read_log(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Every event of a log, in order. A torn last line (a crash mid-write) is skipped."""
    p = Path(path)
    try:
        lines = p.read_text(encoding="utf-8").splitlines()
    except OSError as e:
        raise ConfigError(f"{p}: cannot read the log: {e.strerror}") from None
    out: list[dict[str, Any]] = []
    for i, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            if i == len(lines):
                break
            raise ConfigError(f"{p}:{i}: not a JSON object") from None
        if not isinstance(rec, dict) or "kind" not in rec:
            raise ConfigError(f"{p}:{i}: not a log event (no 'kind')")
        out.append(rec)
    return out
