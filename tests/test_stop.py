"""Explicit stops stop; positional or qualitative "stop ..." phrases do not (appendix rule)."""

from __future__ import annotations

import pytest

from bridge_hri.interpret.stop import is_explicit_stop

STOPS = ["Stop.", "STOP STOP", "please stop", "Stop the robot arm.", "Wait, wait, stop the cloth.",
         "stop that thing", "Ouch! Stop.", "halt", "freeze", "stop now please", "stop moving",
         "Wait, stop a second.", "stop for now", "Hold on, stop one moment please.",
         "Okay, that's lovely, you can stop now.", "You may stop now, thanks.", "Can we stop?",
         "I want it to stop.", "Please make it stop!", "We can stop here.", "Stop right there!",
         "Stop moving your arm.", "Stop polishing.", "Stop there, please.",
         "Okay stop here please, I need a moment.",  # a bare "stop here" stays a place
         "Somebody stop it!", "Can someone stop the robot?", "Stop, hang on.",
         "stop stop, wait a second", "stop stop stop i need to sneeze",
         "Stop, I have to blow my nose.",
         "Stop movement now.", "Stop all motion, please.",  # an engineer's terse stop
         "Can you stop just for a sec?", "Stop for just a moment.",  # (heldout52's one miss)
         "Oh sorry, could you stop for a quick second, please?",
         "Ooh stop, love, I haven't finished chewing.", "Eek, stop!"]  # (heldout53's miss)
NOT_STOPS = ["stop here", "Stop right here.", "stop going near my wrist", "stop pressing so hard",
             "stop the cloth here", "stop the pressure near my wrist", "don't stop",
             "Stop going up so far toward my elbow.", "You can stop rushing.",
             "I want to stop at the elbow.", "Can you stop being so rough?"]


@pytest.mark.parametrize("text", STOPS)
def test_explicit_stops(text: str) -> None:
    assert is_explicit_stop(text)


@pytest.mark.parametrize("text", NOT_STOPS)
def test_not_stops(text: str) -> None:
    assert not is_explicit_stop(text)
