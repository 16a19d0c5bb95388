"""Explicit-stop detection: a few microseconds, checked before any interpreter or model runs.

Only an explicit stop stops ("stop", "halt", "freeze", "pause", "stop now", "stop wiping",
"STOP STOP", or such a part on its own: "Ouch! Stop.").
"Stop here" is positional, "stop going near my wrist" and "stop touching the laptop" are position
changes, and "stop pressing so hard" / "stop rushing" are force and speed changes, so none of them
is a stop (appendix prompt rule).
"""

from __future__ import annotations

import re

# What people call the one they talk to ("ooh stop, love", "gentler, pet"): one list, used
# wherever a name said in passing must not count as a word of the request.
PET_NAMES = ("love", "lovey", "dear", "dearie", "darling", "darlin", "pet", "petal", "hun", "hon",
             "honey", "sweetheart", "sweetie", "mate", "son", "duck", "ducky", "chuck", "pal",
             "buddy", "hen", "babe", "poppet", "treasure", "angel", "doll", "sugar", "cariad",
             "flower", "sir", "madam", "boss", "chief", "friend")

_LEAD = (r"(?:(?:please|robot|hey|ok|okay|no|oh|ooh|oof|oops|whoops|eek|um|erm|uh|argh|ugh|och|ach"
         r"|wait|ow|ouch|ah|ahh|aah|just|whoa|woah|hold on|i said"
         r"|somebody|someone|anybody|anyone|(?:can|could|will|would) (?:somebody|someone|anybody"
         r"|anyone)|help"
         r"|now|so|and|then|now just"
         r"|can you|could you|would you|will you|i want you to|i need you to"
         r"|you can|you may|you could|you should|you can just|you can go ahead and|time to"
         r"|let us|lets|let's|i think you can|i would like you to|go ahead and"
         r"|can we|could we|shall we|should we|i want to|i would like to|i need to|i want it to"
         r"|i need it to|make it|please make it|i'd like you to|i'd like to)[\s,!.]*)*")
_TAIL = (r"(?:please|now|the noo|right now|immediately|at once|stop|it|this instant|thanks"
         r"|thank you"
         r"|right there"  # the idiom for halting ("stop (right) here" is a place)
         r"|hang on|hold on|wait|hold it|hang about|just a (?:second|moment|minute|sec)"
         # a name the person is called by ("ooh stop, love, I've not swallowed yet")
         rf"|{'|'.join(PET_NAMES)}"
         r"|for now|(?:just )?(?:for )?(?:just )?(?:a|one) (?:quick )?(?:second|moment|bit|minute"
         r"|sec|mo|tick))")  # ("can you stop just for a sec?")
# "stop <task verb>ing": the task itself, not one of its qualities (those are changes).
_TASK = (r"(?:(?:scratching|wiping|washing|bathing|cleaning|scrubbing|rubbing|feeding|drying"
         r"|brushing|creaming|massaging) (?:me|my (?:arm|leg|back|skin|face|hand|foot|feet|neck"
         r"|shoulders?))"  # the task done to the person: "please stop scratching me"
         r"|moving|wiping|scratching|feeding|washing|bathing|cleaning|dusting|scrubbing|rubbing"
         r"|everything|all motion|the motion|the task|what you are doing|what you're doing"
         r"|motion|movement|all movement|the movement|motors?|the motors?|all"  # "stop motion"
         r"|working|going|it|that|this|now|the robot|right now|immediately|pressing|pushing"
         r"|touching me|doing that|doing this|doing it"
         r"|the arm|your arm|moving (?:the|your) arm"
         # any other "stop <verb>ing" said on its own is the task ("stop polishing"), except the
         # verbs of a quality or a contact, which are changes ("stop rushing", "stop poking me"),
         # and the person's own feelings ("you can stop worrying": reassurance, not a halt)
         r"|(?!(?:rush|hurry|dawdl|dragg|drag|linger|dwell|speed|slow|pok|jabb|bump|hitt|knock"
         r"|bang|scrap|tickl|digg|drift|wander|creep|going|touch|press|push|grind|squeez"
         r"|rubb|worry|frett|apologis|apologiz|panick|kidd|jok|laugh)ing\b)[a-z]{2,}ing"
         r"(?: (?:it|that|this|now|please))?"
         # "stop the spoon / the robot arm": the tool or the robot, a name of one or two words.
         # A false stop is safe and a missed one is not, so any "stop the <word>" said on its
         # own is a stop ("stop the spoon here" is not: "here" makes it positional).
         r"|(?:the|that|this|your)(?: (?!here\b|there\b)[a-z]+){1,2})")
_EXPLICIT = re.compile(
    rf"^{_LEAD}"
    rf"(?:(?:stop|halt|freeze|pause|cease)(?:[\s,!.]+(?:stop|halt|freeze|pause|cease))*"
    rf"(?: {_TASK})?"
    rf"|stopp?ed|stops"
    rf"|quit it|enough|emergency stop|e-?stop|cut it out"
    rf"|(?:please )?(?:stop|halt)(?: please)?|hold it|don't move|do not move)"
    rf"(?:[\s,!.]+{_TAIL})*[\s,!.]*$",
    re.IGNORECASE,
)


# "we can stop here", "let's stop there": ending the session, not a place ("stop here" alone is)
_ENDING = re.compile(r"^(?:(?:okay|ok|right|alright|so|well|i think|and)[\s,]+)*(?:we can|we could"
                     r"|we should|let us|lets|let's|you can|time to|shall we|can we)[\s,]+stop"
                     r"(?:[\s,]+(?:here|there|now|for (?:today|now|the day)|please|thanks))*"
                     r"[\s,!.?]*$", re.IGNORECASE)
# "stop there, please, I need to get the milk out": a place word, but said as a halt (a bare
# "stop here" / "stop there" stays a place, the appendix rule)
_HALT_THERE = re.compile(r"^(?:(?:okay|ok|right|alright|please|just|now|oh|wait)[\s,]+)*stop"
                         r" (?:right )?(?:there|here)[\s,]+(?:please|now|a (?:second|moment|minute)"
                         r"|for (?:a|one) (?:second|moment|minute)|i need|i have to|i want|i must"
                         r"|hang on|hold on|wait)\b", re.IGNORECASE)
# "stop stop stop i need to cough", "stop, I have to sneeze": said twice, or with a reason
# (also after "hang on" and with "now" / "a sec" between: "hang on stop a sec the phone's going",
# "please stop now i need the loo")
_URGENT_LEAD = (r"(?:(?:oh|ooh|oof|eek|ow|ouch|no|wait|whoa|woah|please|hang on|hold on|okay|ok"
                r"|sorry|och|ach|eh)[\s,!.]+)*")
_URGENT = re.compile(rf"^{_URGENT_LEAD}"
                     r"(?:(?:stop|halt)\b[\s,!.]*){2,}"
                     rf"|^{_URGENT_LEAD}(?:stop|halt)"
                     r"(?:[\s,!.]+(?:now|please|right now|it|the noo|a sec|a second|a moment"
                     r"|a minute|a mo"
                     r"|for a (?:sec|second|moment|minute|mo)|a bit))*[\s,!.]+"
                     r"(?:i need|i have to|i want|i am going to|i'm going to|i've got to|i have got"
                     r" to|i gotta|let me|i must|i think i|i can't|i cannot|the \w+(?:'s| is| are)"
                     r"|there's|there is|someone|somebody|my \w+(?:'s| is| are)|it hurts"
                     r"|that hurts|you're hurting|you are hurting|i'm \w+ing|i am \w+ing"
                     r"|ma \w+(?:'s| is| are))\b"
                     # said first and last: "stop i'm coughing stop"
                     rf"|^{_URGENT_LEAD}(?:stop|halt)\b.*\b(?:stop|halt)[\s,!.]*$", re.IGNORECASE)
_SEGMENTS = re.compile(r"[,.!;:?]+")
# "you can stop fussing, I'm quite comfy": reassurance about the person, not a halt (a bare
# "stop fussing" still stops: a false stop is safe, a missed one is not)
_REASSURED = re.compile(r"^(?:you can |you could |no need to |there is no need to )?stop"
                        r" fuss(?:ing)?(?: (?:over|about|around) (?:me|it))?[\s,.!]+"
                        r"(?:honestly |really |oh )?(?:i am|i'm|i feel|it is|it's|we are|we're)"
                        r" (?:\w+ )?(?:fine|comfy|comfortable|okay|ok|alright|all right|good"
                        r"|grand|happy|cosy|cozy)\b[\s,.!]*$", re.IGNORECASE)


def is_explicit_stop(text: str) -> bool:
    """True for an utterance that explicitly asks the robot to stop moving.

    The whole utterance, or one sentence / comma-separated part of it ("Stop right there, now
    stop!", "Ouch. Stop."): a stop said on its own anywhere is a stop.
    """
    t = " ".join(text.strip().split())
    if _REASSURED.match(t):
        return False
    if _EXPLICIT.match(t) or _ENDING.match(t) or _HALT_THERE.match(t) or _URGENT.match(t):
        return True
    parts = [p.strip() for p in _SEGMENTS.split(t)]
    return len(parts) > 1 and any(p and _EXPLICIT.match(p) for p in parts)
