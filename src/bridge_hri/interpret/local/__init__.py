"""The local interpreter: offline, millisecond interpretation that knows when it is unsure.

Modules, in pipeline order: ``normalize`` (clean-up and speech repair) -> ``parser`` (clauses into
intents; it uses ``mentions`` for where, ``cues`` for which way, ``magnitude`` for how much, and
the data of ``lexicon`` / ``patterns``; ``intent`` holds what it reads) -> ``learned`` (the frame
model's second opinion on which quantities change, which way, and ask-or-ignore) -> ``history``
(more / undo / the other way) -> ``interpreter`` (the modification, the sentence of ``sentences``,
the confidence). ``scope`` computes per-scene facts once per trajectory.
"""

from bridge_hri.interpret.local.interpreter import LocalInterpreter

__all__ = ["LocalInterpreter"]
