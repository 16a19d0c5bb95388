"""One error hierarchy for the whole package; each subclass carries its context as attributes."""

from __future__ import annotations


class BridgeError(Exception):
    """Base of every error bridge-hri raises on purpose."""


class TrajectoryError(BridgeError):
    """A trajectory file or array is malformed.

    ``source`` is the file (or "<data>"), ``field`` the offending key, ``waypoint`` its number
    from 1.
    """

    def __init__(
        self,
        message: str,
        *,
        source: str = "<data>",
        field: str | None = None,
        waypoint: int | None = None,
    ) -> None:
        self.source = source
        self.field = field
        self.waypoint = waypoint
        where = source
        if waypoint is not None:
            where += f", waypoint {waypoint}"
        if field is not None:
            where += f", field '{field}'"
        super().__init__(f"{where}: {message}")
        self.message = message


class ModificationError(BridgeError):
    """A modification (usually an LLM's reply) does not fit the wire format or the trajectory.

    ``raw`` is the full text that was parsed, ``key`` the offending entry when known.
    """

    def __init__(self, message: str, *, raw: str = "", key: str | None = None) -> None:
        self.raw = raw
        self.key = key
        self.message = message
        super().__init__(message if key is None else f"'{key}': {message}")


class ConfigError(BridgeError):
    """A name or option given by the user is not one of the valid choices."""


class CaseFileError(BridgeError):
    """An evaluation case file cannot be read; ``source`` and ``line`` say where."""

    def __init__(self, message: str, *, source: str, line: int | None = None) -> None:
        self.source = source
        self.line = line
        where = source if line is None else f"{source}:{line}"
        super().__init__(f"{where}: {message}")


class BackendError(BridgeError):
    """A backend (LLM server, speech engine, robot) failed or is not installed."""
