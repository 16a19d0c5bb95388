"""Explicit-stop detection: a few microseconds, checked before any interpreter or model runs.

Only an explicit stop stops ("stop", "halt", "freeze", "stop now"). "Stop here" is positional and
"stop going near my wrist" is a change, so neither is a stop (appendix prompt rule).
"""

from __future__ import annotations

import re

_STOP_WORDS = r"(?:stop|halt|freeze|stopp?ed|stops|quit it|enough)"
_EXPLICIT = re.compile(
    rf"^(?:(?:please|robot|hey|ok|okay|no|oh|wait|ow|ouch|ah|just)[\s,!.]*)*"
    rf"(?:{_STOP_WORDS}|stop (?:it|that|now|moving|the robot|everything|right now|immediately)"
    rf"|(?:please )?(?:stop|halt)(?: please)?|emergency stop|e-?stop)"
    rf"[\s,!.]*(?:please|now|right now|immediately|stop|it)?[\s,!.]*$",
    re.IGNORECASE,
)


def is_explicit_stop(text: str) -> bool:
    """True for an utterance that explicitly asks the robot to stop moving."""
    t = " ".join(text.strip().split())
    return bool(_EXPLICIT.match(t))
