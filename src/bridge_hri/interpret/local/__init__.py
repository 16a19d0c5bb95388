"""The local interpreter: offline, millisecond interpretation that knows when it is unsure."""

from bridge_hri.interpret.local.interpreter import LocalInterpreter

__all__ = ["LocalInterpreter"]
