"""LocalInterpreter: the appendix prompt's rules as code, in about a millisecond, offline.

Pipeline per utterance: explicit stop (before anything else) -> normalization and speech repair
-> clause parsing into intents -> the frame model's second opinion (``learned``: it changes a
reading only when it is sure) -> conversation references and clarification answers -> the
:class:`Modification`, one sentence, and a confidence (scaled by how likely the frame model finds
the reply). Unclear utterances never change anything.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Iterable
from dataclasses import replace
from functools import lru_cache

import numpy as np

from bridge_hri.editing import DEFAULT, EditParams, scale_factors
from bridge_hri.errors import ConfigError
from bridge_hri.interpret.base import Context, Reply
from bridge_hri.interpret.local import learned as ml
from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt
from bridge_hri.interpret.local.cues import find_stage, first_or_last, has_cue
from bridge_hri.interpret.local.history import (
    all_changes,
    correct,
    direction,
    extend,
    last_change,
    move_to,
    reference_change,
    rescope,
    trend,
)
from bridge_hri.interpret.local.normalize import (
    COMMON_WORDS,
    DOMAIN_WORDS,
    FUNCTION_WORDS,
    Normalized,
    heard_names,
    normalize,
    number_value,
)
from bridge_hri.interpret.local.parser import GRADE_ONLY, Intent, Parse, grade, parse
from bridge_hri.interpret.local.scope import SceneInfo, cached_info, is_body
from bridge_hri.interpret.local.sentences import (
    STAGE_PHRASES,
    VERBOSITIES,
    Said,
    assurance,
    question,
)
from bridge_hri.interpret.stop import PET_NAMES, is_explicit_stop
from bridge_hri.landmarks import split_side
from bridge_hri.modification import (
    LandmarkChange,
    Modification,
    WaypointChange,
    shift_from_direction,
    to_wire,
)
from bridge_hri.scene import Scene

SHIFT_STEP = 0.02  # [m] default directional move ("move left")
MAX_SHIFT = 0.05  # [m] the longest move one utterance asks for ("10 cm left" moves 5 cm)
_KNOWN = frozenset(
    w for pat in (*(p for p, _ in lx.VELOCITY_CUES), *(p for p, _ in lx.FORCE_CUES), lx.UNDO,
                  lx.OTHER_WAY, lx.PARTIAL_UNDO, lx.MORE, lx.LESS, lx.UNCLEAR, lx.NOUN_UP,
                  lx.NOUN_DOWN, lx.REPEL, lx.ATTRACT, lx.UP_WORDS, lx.DOWN_WORDS,
                  *(p for p, _ in lx.GRADES))
    for w in re.findall(r"[a-z]+", pat)
) | frozenset(lx.BODY_WORDS) | frozenset(lx.SHIFT_DIRS) | frozenset(lx.QUANTITY_NOUNS) \
    | pt.MOTION_SUBJECTS | frozenset(  # the tool in the robot's hand is never misheard speech
        ["scrubber", "applicator", "roller", "flannel", "loofah", "pad", "comb", "razor",
         "dabber", "puff", "mitt"])
_KNOWN_RX = re.compile("|".join(
    f"(?:{pat})" for pat in (*(p for p, _ in lx.VELOCITY_CUES), *(p for p, _ in lx.FORCE_CUES),
                             lx.UP_WORDS.replace("(?<=too )", "").replace("(?<=so )", ""),
                             lx.DOWN_WORDS.replace("(?<=too )", "").replace("(?<=so )", ""))))
_YES = re.compile(r"^(?:yes|yeah|yep|sure|please|okay|ok|correct|right|exactly|do that|"
                  r"yes please|please do|go ahead)(?: please| do that| that)*$")
_NO_WORD = (r"(?:no|nope|nah|no thanks|no thank you|not really|nothing|nothing really"
            r"|never ?mind|forget it|it is fine|it is okay|all good|leave it|that is fine"
            r"|it is all right|do not worry|thanks|thank you|okay|sorry)")
_NO = re.compile(rf"^{_NO_WORD}(?:,? {_NO_WORD})*$")
_RESUME = re.compile(r"^(?:okay |ok |alright |please |you can )*(?:keep going|continue|go on|"
                     r"carry on|resume|start again|go ahead|proceed|you can go)(?: now| please)*$")
_EVEN = re.compile(r"\b(?:even|still|again)\b")
# "the other side", "the other hand" (a sided part: the last change's places, other side)
# an answer that names what to change ("oh, the pressing, I guess, on my arm", "just the speed")
_ANSWER_NOUN = re.compile(r"^(?:(?:oh|well|um|er|hmm|just|it is|it was|i think|probably)[, ]+)*"
                          r"(?:the |your )?(speed|pace|pressure|force|pressing|pushing|moving"
                          r"|motion|movement)\b")
_THE_OTHER = re.compile(r"\bthe other (?:side|one|(hand|foot|arm|leg|wrist|elbow|knee|ankle"
                        r"|shoulder|hip|ear|eye|cheek|heel|thigh|calf|shin|collarbone))\b")
# "even closer (than that)", "a bit further away": a move said with no place
_BARE_NEARER = re.compile(r"^(?:and |but |no,? |yes,? |ooh,? |oh,? )*(?:(?:a bit|a little|a touch"
                          r"|much|even|slightly|way|a lot|still) )*(?:go |get |come |move )?"
                          r"(closer|nearer|in closer|further away|farther away|further off"
                          r"|further back|further|farther)(?: still| again| please| than that"
                          r"| than before| than this)*$")
_CARRY_ON = re.compile(r"\b(?:keep going|carry on|continue|go on|keep it up)\b")
# a statement of what is somewhere, with no request in it
_NEWS = re.compile(r"^(?:oh,? |look,? |hey,? )*(?:there is|there are|there was|there were|i see"
                   # "my granddaughter's a nurse at the Royal Free": news of family
                   r"|my (?:grand)?(?:daughter|son|child|children|kids|niece|nephew|sister"
                   r"|brother|wife|husband|mum|mother|dad|father) (?:is |was |works |lives )?"
                   r"(?:a|an|at|in|on|coming|visiting|getting)\b"
                   r"|the \w+ (?:is|are) back\b"  # "oh look, the cardinals are back at the feeder"
                   r"|is that (?:the|my|a|our|someone|somebody|anyone) ?\w*"
                   r"|(?:that|it) (?:will|must|might|would) be (?:the|my|our) \w+"
                   r"|i saw|i can see|someone is|somebody is|the \w+ is|my \w+ is|it is raining"
                   r"|that is (?:the|my|a|our|your) \w+ (?:at|on|in|by|outside)"
                   # a question about some other thing ("is the telly still on in the other room?")
                   r"|(?:is|are|was|were|has|have) (?:the|my|our|your) (?!(?:robot|arm|spoon|cloth"
                   r"|brush|sponge|towel|pressure|speed)\b)\w+ (?:still |already )?(?:on|off|ready"
                   r"|open|closed|here|there|back|working|done|running|coming|boiled|in|out"
                   r"|outside|asleep|awake|up|home|about|around)\b"
                   r"|" + pt.SAID_BY + r")\b")
_PAST = re.compile(r"\b(?:last (?:night|week|weekend|year|month)|yesterday|the other day|^i used to"
                   r"|years ago|on the (?:telly|tv|radio|news)"
                   # a mishap told ("I caught it on the car door getting out")
                   r"|^(?:oh,? |well,? |so,? )?i (?:caught|banged|bumped|knocked|scraped|grazed"
                   r"|burnt|burned|tripped|fell|twisted|sprained|broke|cut|trapped|stubbed|jammed)"
                   r" (?:it|myself|my \w+|over|on|down)"
                   r"|\bsilly me\b"
                   # a habit of long ago, or an ache of the week ("did the foxtrot every Saturday",
                   # "this itch has been driving me mad all week")
                   r"|\b(?:did|went|danced|played|used) .*\bevery (?:saturday|sunday|monday"
                   r"|tuesday|wednesday|thursday|friday|week|weekend|morning|night|summer|year)"
                   r"|\bbeen .*\b(?:all (?:week|day|month|morning|night)|for (?:days"
                   r"|weeks|ages|months)|since (?:last |the |i )?\w+))\b")
# a remark about things in general ("these hospital beds are so uncomfortable")
_GENERAL = re.compile(r"^(?:oh,? |honestly,? |well,? )?(?:these|those|all these|all those)"
                      r" (?:\w+ ){0,2}\w+s (?:are|were|always|never|get|make)\b")
# a correction of the last turn: "no, I meant slower", "no, my elbow", "not there, my elbow"
_CORRECTION = re.compile(r"^(?:(?:oh|um|er|ah|erm),? )*(?:(?:no|nope|nah|negative|wrong|oops|sorry"
                         r"|not that"
                         r"|not there|correction|scratch that|scrap that)\b"
                         r"|not (?:my|the|your) \w+(?: \w+)?,)"
                         r"|\bi (?:(?:actually|really|just|did|think i|think i actually) )?(?:meant"
                         r"|said|wanted|asked for|was talking about)\b"
                         r"|\b(?:wrong|other) (?:place|spot|one|side)\b"
                         # "it's her elbow she was on about, not the wrist"
                         r"|\b(?:she|he|they) (?:meant|means|was on about|was talking about)\b"
                         r"|\b(?:it is|it was) (?:my|the|her|his|their) (?:\w+ ){0,5}?\w+,? not"
                         r" (?:my|the|her|his|their|your) \w+")
# "I meant my right": a side or a way of the frame, said to correct a move
_SIDE_MEANT = re.compile(r"\b(?:meant|mean|said|wanted|other way,?|no,?|sorry,?)"
                         r" (?:my |your |the |to the |to my |more to the )?"
                         r"(left|right|forward|back|up|down)\b")
# "I said harder, not faster": the last change was the wrong one, this one instead
_INSTEAD = re.compile(r"\bi (?:said|meant|wanted|asked for) (?:\w+ )?\w+"
                      r"(?: (?:for|on|at|with|near) (?:her|him|them|me|my \w+|the \w+))?,? not\b"
                      r"|\bnot \w+(?: \w+)?,? i (?:said|meant|wanted|asked for)\b")
# "mostly round where the remote is" after a change: more of that change, there
_MOSTLY = re.compile(r"^(?:well,? |oh,? |yes,? |yeah,? |erm,? |um,? )*(?:mostly|mainly|especially"
                     r"|particularly|just|only)(?: just)? (?:round|around|at|near|by|on|over|where"
                     r"|the|my)\b")
# "Jenny, could you ...": a name said first, then a comma, speaks to someone else in the room
_VOCATIVE = re.compile(r"^\s*(?:(?i:hey|oh|um|er|so|and|okay|ok|right|well|now|alright)[,!.]? )?"
                       r"([A-Z][a-z]{2,})\s*,")
_SAYING = re.compile(r"^(?:(?:he|she|they) (?:is|are|keeps|keep) (?:saying|telling me)"
                     r"|(?:he|she) says|(?:he|she) said|they say)(?: that)?,? "
                     r"(?=(?:you|it|the \w+|this|that|go|be|slow|speed|press|push|ease|take|keep"
                     r"|not|no|less|more|softer|gentler|slower|faster|harder|firmer|lighter)\b)")
_VOCATIVE_END = re.compile(r",\s*([A-Z][a-z]{2,})\s*[?.!]*\s*$")
_NOT_NAMES = frozenset("""
hmm hmmm mm mmm ow oww ouch oops ooh oh ah ahh aah eek whoa woah hey um uh er erm yikes argh ugh
wow gosh jeez blimey crikey oi yo sorry excuse wait listen look well actually okay alright right
yes yeah yep no nope nah please now so then also and but robot hello hi thanks cheers careful
gosh goodness lord god heavens dear ooo aye ah ha whoops whoopsie oopsie golly crumbs bother drat
blast cor lordy jeepers machine
honestly seriously frankly really truly basically personally obviously clearly anyway oof ugh meh
bless cripes golly goodness gracious heck drat
negative affirmative roger copy correct incorrect wrong negatory
man dude lad lass nay naw ta righto
och ach eh ay ey aw gah bah pah tsk pfft phew whew sheesh yeesh hmph
mo bab
grand lovely brilliant perfect great good nice super smashing champion excellent fab fantastic
marvellous wonderful splendid cracking magic ace sound sweet cool fine
""".split()) | frozenset(PET_NAMES)  # noqa: SIM905


_NEVER_MIND = re.compile(r"\bnever mind\b|\bignore (?:it|that|me)\b|\bforget (?:i said|it)\b")
_AS_BEFORE = re.compile(r"\bback to (?:how|the way|what) (?:\w+ ){0,4}(?:before|earlier|at first"
                        r"|originally|to start with|to begin with)\b")
_PULL_BACK = re.compile(r"\b(?:pull|draw|bring|ease|come|move|inch|edge)(?: it| that| yourself"
                        r"| the \w+)? back\b(?! (?:down|up)\b|"
                        r" (?:to|toward|towards) (?!you\b|me\b|yourself\b))")
# "tell my daughter to slow down": a request passed on to someone else
_RELAYED = re.compile(r"^(?:please |could you |can you |would you )?(?:tell|ask|remind)"
                      r" (?!(?:the robot|yourself|it|the arm|the machine)\b)"
                      r"(?:my \w+|the \w+|him|her|them|someone|somebody|everyone) to\b"
                      # "can someone grab him a napkin": an errand asked of a person
                      r"|^(?:\w+ , )?(?:can|could|will|would) (?:someone|somebody|anyone|anybody"
                      r"|one of you) (?:please )?(?:grab|get|fetch|pass|hand|bring|call|ring"
                      r"|phone|answer|open|shut|close|find|make|put|pop|check)\b")


def _vocative(utterance: str, info: SceneInfo) -> bool:
    """True when the utterance opens (or ends) by calling a person by name ("Jenny, could you
    ...", "fancy a brew later, Dave?")."""
    m = _VOCATIVE.match(utterance) or _VOCATIVE_END.search(utterance)
    if m is None:
        return False
    w = m.group(1).lower()
    if re.sub(r"(.)\1+", r"\1", w) in _NOT_NAMES or not re.search(r"[^aeiouhwy]", w):
        return False  # "Owww, my bunion!", "Eeh, ...": a drawn-out cry, not a name
    return not (w in _NOT_NAMES or w in _KNOWN or w in lx.BODY_WORDS or w in FUNCTION_WORDS
                or w in COMMON_WORDS or w in DOMAIN_WORDS or w in info.objects
                or w in info.surface or _KNOWN_RX.fullmatch(w) is not None
                or bool(normalize(w, _KNOWN, tuple(info.object_words)).repairs))  # "Fasta,"


def _pulled_back(text: str, p: Parse, info: SceneInfo) -> list[Intent]:
    """"Pull it back a bit, you're reaching too far" with nothing to take back: the frame's back."""
    if "forward" not in info.frame_dirs or not _PULL_BACK.search(text) or p.mentioned_names:
        return []
    return [Intent("position", 1, p.ref_k, p.ref_graded, mode="shift", direction="back")]


def shift_distance(k: float) -> float:
    """Metres for a directional move: 0.02 by default, 0.01 "a little", 0.04 "a lot"."""
    if k <= 1.2:
        return 0.005
    if k <= 1.6:
        return 0.01
    if k >= 2.4:
        return 0.04
    return SHIFT_STEP


def _at_last_scope(intents: list[Intent], last: Modification) -> Modification | None:
    """One change said without a place ("no, lighter", "even slower") at the place of the last
    change, or None when the last change had no place for that quantity."""
    if len(intents) != 1 or intents[0].where != "global" or intents[0].explicit_global \
            or intents[0].quantity == "position":
        return None
    it = intents[0]
    return rescope(it.quantity, _clamp(it.k ** it.sign), last)


def _on_side(names: Iterable[str], side: str, info: SceneInfo) -> tuple[str, ...]:
    """The landmarks for the parts of ``names`` on ``side`` ("the left one")."""
    return tuple(dict.fromkeys(n for name in names
                               for n in info.body_part(split_side(name)[1], side)))


@lru_cache(maxsize=64)
def _known_with(names: tuple[str, ...]) -> frozenset[str]:
    """The parser's known words and a scene's names for its things (synonyms and plurals)."""
    return _KNOWN | frozenset(names)


def _other_side(text: str, prior: Modification | None, info: SceneInfo) -> tuple[str, ...]:
    """The last change's places on the side now named ("... my right foot" - "the left"; "the
    other side" after a change on one side), or ()."""
    if prior is None:
        return ()
    side = re.search(r"\b(?:my|the) (left|right)(?: one| side)?\b", text)
    named = side.group(1) if side else None
    if named is None and _THE_OTHER.search(text):
        sides = {split_side(n)[0] for n in prior.landmarks} - {None}
        if len(sides) == 1:
            named = "right" if sides == {"left"} else "left"
    if named is None:
        return ()
    return _on_side([n for n in prior.landmarks if split_side(n)[0] not in (None, named)],
                    named, info)


_NEWTONS = re.compile(r"\b(?:force|pressure|press|push)\b(?: \w+){0,3}? (?:to|at|of|with|about)"
                      r"(?: about| around| roughly)? (\d+(?:\.\d+)?|one|two|three|four|five|six"
                      r"|seven|eight|nine|ten|twelve|fifteen) ?(?:newtons?|n)\b")


def _newtons(text: str, info: SceneInfo) -> Intent | None:
    """A contact force said in newtons, as a global force change from the mean contact force
    now; None when none is said or nothing presses."""
    m = _NEWTONS.search(text)
    pressing = info.f[info.f > 0]
    if m is None or not len(pressing):
        return None
    said = m.group(1)
    want = float(said) if said[0].isdigit() else float(number_value(said))
    ratio = want / float(pressing.mean())
    if want <= 0 or abs(ratio - 1.0) < 0.02:
        return None
    return Intent("force", 1 if ratio > 1 else -1, _clamp(max(ratio, 1 / ratio)), True)


def _clamp(k: float) -> float:
    return min(max(k, lx.K_MIN), lx.K_MAX)


def _display(names: tuple[str, ...], p: Parse, info: SceneInfo, *, own: bool = False) -> str:
    """"your wrist" / "your arm" / "the coffee mug" for landmark names, as the person said it.

    ``own``: name the landmark itself unless the person said its word ("up my leg" goes toward
    the knee, and the sentence says so).
    """
    word = next((w for w in p.mentioned if any(w in n.lower() for n in names)), None) or next(
        (w for w in p.mentioned if any(w.split()[-1] in n.lower() for n in names)), None)
    if word is None and p.mentioned and not own:  # "your face" for the mouth: the person's word
        word = p.mentioned[0]
    bases = {split_side(n)[1] for n in names}
    if word is None and len(names) > 1 and len(bases) == 1 and " " not in next(iter(bases)):
        word = next(iter(bases)) + "s"  # both wrists: "your wrists"
    if word is None:
        word = names[0] if names else "that"
        if info.side is not None and word.startswith(info.side + " "):
            word = word[len(info.side) + 1:]
    body = any(is_body(n) for n in names) if names else word in lx.BODY_WORDS
    if not body:
        return f"the {names[0]}" if len(names) == 1 else f"the {word}"
    compound = re.fullmatch(r"(.+) of (?:the |my |your )?(\w+)", word)
    if compound:  # "the back of your neck", not "your back of the neck"
        return f"the {compound.group(1)} of your {compound.group(2)}"
    return f"your {word}"


def spread(intents: list[Intent], scene: Scene, params: EditParams) -> list[Intent]:
    """Changes at several places close together, made so they add up to no more than was asked.

    The editor multiplies the bells of nearby landmarks, so "way too fast on my foot" at the ankle
    and the heel, a third each, would slow the waypoints between them to 0.3: past both what was
    said and the paper's bound of three. The multiplier of such a change is lowered until its
    strongest effect on any waypoint, as the editor computes it, is the one asked for.
    """
    out: list[Intent] = []
    for it in intents:
        names = tuple(dict.fromkeys(n for n in it.names if n in scene.landmarks))
        if it.quantity == "position" or it.where != "landmark" or len(names) < 2 or it.k <= 1.0:
            out.append(it)
            continue

        def peak(k: float, it: Intent = it, names: tuple[str, ...] = names) -> float:
            one = LandmarkChange(**{it.quantity: k**it.sign})
            mod = Modification(landmarks=dict.fromkeys(names, one))
            f = scale_factors(scene.trajectory.x, scene.landmarks, mod, params, it.quantity)
            return float(np.abs(np.log(f)).max())

        want = math.log(it.k)
        if peak(it.k) <= want * 1.02:
            out.append(it)
            continue
        lo, hi = 1.0, it.k
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if peak(mid) <= want else (lo, mid)
        out.append(replace(it, k=max(1.0, math.floor(lo * 100.0) / 100.0)))  # (a short number)
    return out


def build(intents: list[Intent]) -> Modification:
    """The modification for a list of intents (multipliers clamped to [1/3, 3])."""
    vel = force = 1.0
    lms: dict[str, LandmarkChange] = {}
    wps: dict[int, WaypointChange] = {}
    shift: dict[str, float] = {}
    for it in intents:
        f = _clamp(it.k ** it.sign)
        if it.quantity == "position":
            if it.mode == "shift" and it.direction:
                step = min(it.distance, MAX_SHIFT) if it.distance else shift_distance(it.k)
                for axis, d in shift_from_direction(it.direction, step).items():
                    shift[axis] = shift.get(axis, 0.0) + d
            else:
                for n in dict.fromkeys(it.names):
                    c = lms.get(n, LandmarkChange())
                    lms[n] = replace(c, attract=_clamp(c.attract * f))
            continue
        if it.where == "global":
            if it.quantity == "velocity":
                vel = _clamp(vel * f)
            else:
                force = _clamp(force * f)
        elif it.where == "landmark":
            for n in dict.fromkeys(it.names):  # a name said twice ("scoop ... in the bowl")
                c = lms.get(n, LandmarkChange())
                lms[n] = replace(c, **{it.quantity: _clamp(getattr(c, it.quantity) * f)})
        else:
            for i in dict.fromkeys(it.waypoints):
                w = wps.get(i, WaypointChange())
                wps[i] = replace(w, **{it.quantity: _clamp(getattr(w, it.quantity) * f)})
    return Modification(velocity=vel, force=force, shift=shift, landmarks=lms,
                        waypoints=dict(sorted(wps.items())))


def _said_intents(intents: list[Intent], p: Parse, info: SceneInfo) -> list[Said]:
    out: list[Said] = []
    for it in intents:
        w = abs(math.log(it.k))
        if it.quantity == "position":
            if it.mode == "shift":
                out.append(Said("shift", it.k, direction=it.direction or "", weight=w))
            elif it.mode == "step":
                out.append(Said(it.direction or "up", it.k,
                                target=_display(it.names, p, info, own=True), weight=w))
            else:
                out.append(Said("attract" if it.sign > 0 else "repel", it.k,
                                target=_display(it.names, p, info), weight=w))
            continue
        where = ""
        if it.where == "landmark":
            where = f"around {_display(it.names, p, info)}"
        elif it.where == "stage" and it.stage:
            where = STAGE_PHRASES[it.stage]
        out.append(Said(f"{it.quantity}{'+' if it.sign > 0 else '-'}", it.k, where, weight=w,
                        exact=it.graded))
    return out


def _said_mod(mod: Modification, info: SceneInfo) -> list[Said]:
    """Describe a modification that came from history (more / less / undo)."""
    out: list[Said] = []
    p = Parse()
    for q in ("velocity", "force"):
        g = getattr(mod, q)
        if g != 1.0:
            out.append(Said(f"{q}{'+' if g > 1 else '-'}", max(g, 1 / g), weight=abs(math.log(g))))
            continue
        loc = [(n, getattr(c, q)) for n, c in mod.landmarks.items() if getattr(c, q) != 1.0]
        if loc:
            k = loc[0][1]
            names = tuple(n for n, _ in loc)
            out.append(Said(f"{q}{'+' if k > 1 else '-'}", max(k, 1 / k),
                            f"around {_display(names, p, info)}", weight=abs(math.log(k))))
            continue
        wk = [getattr(w, q) for w in mod.waypoints.values() if getattr(w, q) != 1.0]
        if wk:
            k = wk[0]
            where = ""
            for st, wps in info.stages.items():
                if set(wps) == {i for i, w in mod.waypoints.items() if getattr(w, q) != 1.0}:
                    where = STAGE_PHRASES[st]
                    break
            out.append(Said(f"{q}{'+' if k > 1 else '-'}", max(k, 1 / k), where,
                            weight=abs(math.log(k))))
    for n, c in mod.landmarks.items():
        if c.attract != 1.0:
            out.append(Said("attract" if c.attract > 1 else "repel",
                            max(c.attract, 1 / c.attract), target=_display((n,), p, info),
                            weight=abs(math.log(c.attract))))
    for axis, d in mod.shift.items():
        if d:
            name = axis if d > 0 else {"up": "down", "left": "right", "forward": "back"}[axis]
            out.append(Said("shift", 2.0 if abs(d) < 0.03 else 3.0, direction=name,
                            weight=abs(d) / SHIFT_STEP * math.log(2)))
    return out


def _normalized(utterance: str, info: SceneInfo) -> Normalized:
    """The utterance with speech-recognition damage repaired against this scene's words."""
    extra = tuple(dict.fromkeys((*info.object_words, *sorted(info.surface))))
    # (every name the scene's things go by is never repaired: "phone" is the telephone's,
    # not a damaged "photo")
    norm = normalize(utterance, _known_with(tuple(sorted(info.objects))), extra, _KNOWN_RX,
                     info.place_words)
    if info.objects:  # "keep away from the what a ring can": the watering can
        text, fixed = heard_names(norm.text, info.object_names, info.objects)
        if fixed:
            norm = replace(norm, text=text, repairs=(*norm.repairs, *fixed))
    said = _SAYING.match(norm.text)  # a carer passing on what the person says about the motion
    return replace(norm, text=norm.text[said.end():]) if said else norm


def _features(text: str, p: Parse, context: Context, prior: Modification | None) -> list[str]:
    return ml.features(text, p, pending=bool(context.pending_question), prior=prior is not None)


def frame_features(utterance: str, context: Context) -> list[str]:
    """What the frame model reads for ``utterance`` (the same features the interpreter uses)."""
    info = cached_info(context.scene, context.labels)
    text = _normalized(utterance, info).text
    return _features(text, parse(text, info), context, last_change(context))


class LocalInterpreter:
    """The appendix prompt's rules as code, with a small learned frame model as second opinion."""

    name = "local"

    def __init__(self, *, verbosity: str = "full", params: EditParams | None = None,
                 learned: bool = True, model: ml.FrameModel | None = None) -> None:
        """``learned=False`` uses the rules alone; ``model`` replaces the shipped frame model."""
        if verbosity not in VERBOSITIES:
            raise ConfigError(f"unknown verbosity '{verbosity}'; valid: {', '.join(VERBOSITIES)}")
        self.verbosity = verbosity
        self.params = params or DEFAULT
        self.model = (model or ml.load_model()) if learned else None
        if self.model is None:
            self.name = "local:rules"  # the rules alone (asked for, or no model shipped): reports
            # say which ran

    # ------------------------------------------------------------------------------------------
    def interpret(self, utterance: str, context: Context) -> Reply:
        t0 = time.perf_counter()
        frames: list[ml.Frame] = []  # the frame model's reading, when it read this utterance
        try:
            mod, sentence, conf = self._interpret(utterance, context, frames)
            if frames and not mod.stop:
                conf *= 0.6 + 0.4 * ml.agreement(frames[0], mod)
        except Exception as e:  # an interpreter must never raise on odd input
            dt = time.perf_counter() - t0
            return Reply.didnt_catch(error=f"local interpreter failed: {e!r}", source=self.name,
                                     timings={"local": dt})
        dt = time.perf_counter() - t0
        return Reply(mod, sentence, to_wire(mod, sentence), round(conf, 3), {"local": dt},
                     self.name)

    def _stop(self) -> tuple[Modification, str, float]:
        s = {"full": "Stopping now.", "short": "Stopping.", "silent": ""}[self.verbosity]
        return Modification(stop=True), s, 1.0

    def _ask(self, seed: str, landmark: str | None = None, kind: str = "unclear",
             conf: float = 0.5) -> tuple[Modification, str, float]:
        return (Modification(clarification=True), question(seed, self.verbosity, landmark, kind),
                conf)

    def _interpret(self, utterance: str, context: Context, frames: list[ml.Frame]
                   ) -> tuple[Modification, str, float]:
        if is_explicit_stop(utterance):
            return self._stop()
        info = cached_info(context.scene, context.labels)
        if _vocative(utterance, info):
            return Modification(), "", 0.7  # said to someone else: not for the robot
        norm = _normalized(utterance, info)
        text = norm.text
        if _RELAYED.match(text):
            return Modification(), "", 0.7  # for someone else to do
        if norm.repairs and is_explicit_stop(text):
            return self._stop()
        seed = text or utterance
        p = parse(text, info)
        prior = last_change(context)
        frame = self.model.read(_features(text, p, context, prior)) \
            if self.model is not None else None
        if frame is not None:
            frames.append(frame)
        question_names: tuple[str, ...] = ()
        if context.pending_question and not p.intents and (p.reference is None or prior is None):
            p, question_names = self._answer(text, p, context, info)
        elif context.pending_question:
            question_names = self._question_names(context, info)
        conf = max(0.55, 0.93 - 0.08 * len(norm.repairs) - 0.04 * min(norm.unknown, 3))
        if p.alt_reference and p.intents and all(it.mode == "shift" for it in p.intents) \
                and prior is not None and "position" not in prior.quantities():
            p.reference, p.intents = p.alt_reference, []  # "too much, bring it back down a bit"
        if p.alt_reference and all(it.mode == "shift" and it.direction == "back"
                                   for it in p.intents) and prior is not None:
            p.reference, p.intents = p.alt_reference, []
        if p.alt_reference == "partial_undo" and p.intents and prior is not None and all(
                (it.quantity == "position" and it.mode in ("step", "shift", "attract")
                 and (it.implicit or it.mode != "attract") and "position" not in prior.quantities())
                or (it.ambiguous and it.sign < 0 and it.quantity not in prior.quantities())
                or (it.quantity in ("velocity", "force")  # "too slow now, somewhere in between"
                    and direction(prior, it.quantity) == -it.sign) for it in p.intents):
            # "too much, back off slightly" / "bring it down a notch" / "ease off": take the
            # last change partly back, not a move or a force change of its own
            p.reference, p.intents = p.alt_reference, []
        if p.alt_reference == "undo" and p.intents and prior is not None \
                and _AS_BEFORE.search(text):
            p.reference, p.intents = "undo", []  # "back to how hard you were pressing before"
        if p.alt_reference == "undo" and p.intents and prior is not None and all(
                it.quantity in ("velocity", "force") and direction(prior, it.quantity) == -it.sign
                for it in p.intents):
            p.reference, p.intents = "undo", []  # "go back to how fast you were before"
        if p.reference == "partial_undo" and prior is not None and trend(prior) < 0 \
                and re.search(r"\bstill\b", text):
            p.reference = "more"  # "still too much" after "less pressure": more of the same
        bare = _BARE_NEARER.match(text)
        if bare and prior is not None and p.reference is None and not p.mentioned_names \
                and direction(prior, "attract") and all(
                    it.quantity == "position" and it.mode == "attract" and not it.names
                    for it in p.intents):
            # "even closer than that" after "closer to the tin": the last move, more or less
            toward = bare.group(1) in ("closer", "nearer", "in closer")
            p.intents = []
            p.reference = "more" if toward == (direction(prior, "attract") > 0) else "partial_undo"
            p.ref_k, p.ref_graded = grade(text)
        target = _newtons(text, info)
        if target is not None and p.reference is None:
            # "set contact force to three newtons": the factor that takes the contact force there
            p.intents = [it for it in p.intents if it.quantity != "force"] + [target]
        if p.intents:
            intents = p.intents
            whole = set(info.person) or set(info.visited)
            if question_names and not (whole and whole <= set(question_names)):
                # (a question about the whole limb being worked on leaves the answer global)
                intents = [self._rescoped(it, question_names) for it in intents]
            elif any(it.implicit for it in intents):
                last = prior
                moved = tuple(n for n, c in last.landmarks.items() if c.attract != 1.0) \
                    if last is not None else ()
                if moved:  # "further away" after "closer to my elbow": from the elbow
                    intents = [replace(it, names=moved) if it.implicit else it
                               for it in intents]
            if frame is not None and p.reference is None:  # the model, when it is sure
                intents = ml.overrule(intents, frame, text, p, info)
            intents = [it for it in intents if it.names or it.quantity != "position"
                       or it.mode == "shift"]  # a move away from nothing named
            if not intents and prior is None:
                intents = _pulled_back(text, p, info)
            if not intents:
                return self._ask(seed, conf=0.5)
            intents = spread(intents, context.scene, self.params)
            mod = build(intents)
            last = prior if _CORRECTION.search(text) or p.alt_reference == "other_way" else None
            if last is not None:  # "the other way, I meant lighter" after "harder on my elbow"
                mod = _at_last_scope(intents, last) or mod
            fixed = correct(last, mod) if last is not None else None
            if fixed is None and last is not None and _INSTEAD.search(text):
                fixed = last.inverse().then(mod)  # "I said harder, not faster": that one instead
            if fixed is not None:  # "no, I meant slower": the last change back, then this one
                return (fixed.clamped(lx.K_MIN, lx.K_MAX),
                        assurance(_said_intents(intents, p, info), seed, self.verbosity), conf)
            even = bool(_EVEN.search(text))
            last = prior if even else None
            if last is None and prior is not None and len(intents) == 1 \
                    and intents[0].quantity != "position" \
                    and direction(prior, intents[0].quantity) == -intents[0].sign:
                last = prior  # "that's too slow now, speed it up" after "slower on my wrists"
            if last is not None:
                again = _at_last_scope(intents, last)
                if again is not None:
                    mod = again
                    return mod, assurance(_said_mod(mod, info), seed, self.verbosity,
                                          even=even), conf
            if mod.is_identity():
                return Modification(), "", 0.6
            said = _said_intents(intents, p, info)
            return mod, assurance(said, seed, self.verbosity, even=even and prior is not None), conf
        if context.pending_question and _NO.match(text):
            return Modification(), "", 0.7
        if _RESUME.search(text) and context.last is not None and context.last.reply.stop:
            s = {"full": "Okay, I'll carry on.", "short": "Carrying on.", "silent": ""}
            return Modification(), s[self.verbosity], 0.85  # resume after a stop: no change
        other = _THE_OTHER.search(text)
        if p.reference in ("more", "extend") and prior is not None and other is not None \
                and (not p.mentioned_names or other.group(1)) \
                and (ext := extend(prior, _other_side(text, prior, info))) is not None:
            # "same again on the other side" after "keep clear of my left ear"
            return ext, assurance(_said_mod(ext, info), seed, self.verbosity), min(conf, 0.85)
        meant = p.reference == "undo" and prior is not None and bool(p.mentioned_names) \
            and not p.missing and bool(re.search(r"\bi (?:meant|mean)\b", text)) \
            and not set(p.mentioned_names) <= set(prior.landmarks)
        if meant:
            p.reference = None  # "scratch that, I meant my wrist": the last change, there instead
        if p.reference is not None:
            last = all_changes(context) if p.reference == "reset" else prior
            if last is None and _NEWS.search(text):
                return Modification(), "", 0.7  # "my physio says I should stretch more"
            if last is None and p.reference == "more" and _CARRY_ON.search(text):
                return Modification(), "", 0.8  # "keep going" with nothing to repeat: go on
            if last is None and _NEVER_MIND.search(text):
                return Modification(), "", 0.75  # "my phone buzzing, never mind it": nothing
            if last is None and (back := _pulled_back(text, p, info)):
                return build(back), assurance(_said_intents(back, p, info), seed,
                                              self.verbosity), conf
            if last is None:
                return self._ask(seed, conf=0.4)
            if p.reference == "extend":
                wps = info.stages_for(p.extend_stage) if p.extend_stage else ()
                ext = extend(last, tuple(p.mentioned_names), wps)
                if ext is None:
                    return self._ask(seed, conf=0.4)
                return ext, assurance(_said_mod(ext, info), seed, self.verbosity), min(conf, 0.85)
            mod = reference_change(p.reference, p.ref_k, p.ref_graded, last).clamped(
                lx.K_MIN, lx.K_MAX)
            undo = p.reference in ("undo", "partial_undo", "other_way", "reset")
            even = p.reference == "more" or (p.reference == "less" and trend(last) < 0)
            # ("knock a bit off that" after "faster" steps back: not "even slower")
            said = _said_mod(mod, info)
            return mod, assurance(said, seed, self.verbosity, even=even and not undo,
                                  undo=p.reference in ("undo", "reset")), min(conf, 0.9)
        if prior is not None and _MOSTLY.match(text) and p.mentioned_names and not p.missing:
            named = tuple(p.mentioned_names)  # "mostly round the vase": more of it there
            there = extend(prior, named)
            if there is not None:
                return (there.clamped(lx.K_MIN, lx.K_MAX),
                        assurance(_said_mod(there, info), seed, self.verbosity), min(conf, 0.85))
        turn = _SIDE_MEANT.search(text) if prior is not None and prior.shift else None
        if prior is not None and turn and _CORRECTION.search(text) and not p.intents \
                and lx.SHIFT_DIRS[turn.group(1)] in info.frame_dirs:
            # "sorry, I meant my right" after "move a little to the left": that move, this way
            size = max(abs(v) for v in prior.shift.values())
            there = Modification(shift=shift_from_direction(lx.SHIFT_DIRS[turn.group(1)], size))
            if there.shift != prior.shift:
                return (prior.inverse().then(there), assurance(_said_mod(there, info), seed,
                                                               self.verbosity), min(conf, 0.85))
        if prior is not None and _CORRECTION.search(text) and not p.intents \
                and not p.mentioned_names and (prior.waypoints or prior.landmarks):
            stage, _ = find_stage(text, [])  # "no, I meant when you're leaving" after "slower
            wps = first_or_last(text, stage, info.stages_for(stage),  # coming in"
                                info.stages.get("start", ())) if stage else ()
            at = extend(prior, (), wps) if wps and set(wps) != set(prior.waypoints) else None
            if at is not None:
                there = prior.inverse().then(at)
                return (there.clamped(lx.K_MIN, lx.K_MAX),
                        assurance(_said_mod(at, info), seed, self.verbosity), min(conf, 0.85))
        other_side = _other_side(text, prior, info)
        if other_side and not p.intents and not p.mentioned_names and pt.EXTEND.search(text):
            ext = extend(prior, other_side) if prior is not None else None  # "the same on the left"
            if ext is not None:
                return ext, assurance(_said_mod(ext, info), seed, self.verbosity), min(conf, 0.85)
        if other_side and _CORRECTION.search(text) and not p.mentioned_names:
            p.mentioned_names = list(other_side)  # "I meant my right one" after "... my left"
        last = prior if (_CORRECTION.search(text) or meant) and p.mentioned_names \
            and not p.missing else None
        if last is not None:
            named = tuple(n for n in p.mentioned_names if n not in last.landmarks) \
                or tuple(p.mentioned_names)
            there = move_to(last, named)
            if there is not None:  # "no, my elbow": the last change, made there instead
                return (there.clamped(lx.K_MIN, lx.K_MAX),
                        assurance(_said_mod(extend(last, named) or there, info), seed,
                                  self.verbosity), min(conf, 0.85))
        if p.stop_here:
            return self._ask(seed, kind="here", conf=0.6)
        if p.ack:
            return Modification(), "", 0.9
        if re.match(r"(?:(?:you know|y know|ya know|so|well|oh|anyway|honestly|actually"
                    r"|mind you),? )*"
                    r"(?:(?:i|we) used to\b|did i (?:leave|turn|switch|lock|forget|put)\b"
                    r"|(?:(?:sorry|oops|excuse me|pardon me|pardon),? )?i (?:was|am) just"
                    r" \w+ing\b)",
                    text) and not has_cue(text):
            return Modification(), "", 0.7  # "I used to swim every morning": the past; "sorry,
            # I was just clearing my throat": what the person did, not a request
        other = pt.OTHER_SUBJECT.match(text)
        past = bool(_PAST.search(text)) and not has_cue(text)
        news = (not p.unclear or past) and (past or not any(w.split()[-1] in lx.BODY_WORDS
                                                            for w in p.missing)) and (
            (not has_cue(text) and (_NEWS.search(text) or _PAST.search(text))) or (
                other is not None and other.group(1) not in pt.MOTION_SUBJECTS))
        if p.missing and info.objects and not info.person and not has_cue(text) \
                and all(w.split()[-1] in lx.BODY_WORDS for w in p.missing) \
                and not re.search(r"\b(?:you|your|please|could|can|would|will|robot|mind|careful"
                                  r"|watch|avoid|keep|stay|not|be|stop|go|move)\b", text):
            return Modification(), "", 0.7  # "my knees are killing me" while it wipes a thing
        if news and past and p.unclear and not p.intents and not p.mentioned_names:
            return Modification(), "", 0.7  # "my back's been playing up since I moved house"
        if p.missing and not news:  # ("there's a robin on the fence": news, not a request)
            miss = p.missing[0]
            return self._ask(seed, miss if miss.startswith("the ") else f"your {miss}",
                             kind="cannot", conf=0.6)
        if p.blocked:
            lm = _display(tuple(p.mentioned_names), p, info) if p.mentioned_names else None
            return self._ask(seed, lm, kind="cannot", conf=0.55)
        if _GENERAL.match(text) and not p.mentioned:
            return Modification(), "", 0.7
        if frame is not None and (rescued := ml.rescue(frame, text, p, info)):
            rescued = spread(rescued, context.scene, self.params)
            mod = build(rescued)  # a request in words the rules don't know, read by the model
            if not mod.is_identity():
                return mod, assurance(_said_intents(rescued, p, info), seed, self.verbosity), 0.6
        lm = _display(tuple(p.mentioned_names), p, info) if p.mentioned_names else None
        switch = frame.outcome if frame is not None else {}
        if (p.unclear and switch.get("ignore", 0.0) < ml.SWITCH_LEVEL) \
                or switch.get("clarify", 0.0) >= ml.SWITCH_LEVEL:
            return self._ask(seed, lm, conf=0.5)
        if context.pending_question and _NO.match(text):
            return Modification(), "", 0.7
        return Modification(), "", 0.75 if norm.unknown < 2 and not p.unclear else 0.6

    # clarification answers --------------------------------------------------------------------
    def _question_names(self, context: Context, info: SceneInfo) -> tuple[str, ...]:
        names: list[str] = []
        for txt in (context.pending_question or "",
                    context.last.utterance if context.last else ""):
            q = parse(normalize(txt, _KNOWN, info.object_words).text, info, question=True)
            names.extend(n for n in q.mentioned_names if n not in names)
            if names:
                break
        return tuple(names)

    def _answer(self, text: str, p: Parse, context: Context, info: SceneInfo
                ) -> tuple[Parse, tuple[str, ...]]:
        """Read an answer to the robot's question in that question's context."""
        qtext = normalize(context.pending_question or "", _KNOWN, info.object_words).text
        graded = GRADE_ONLY.match(text)
        if _YES.match(text) or graded:
            q = parse(re.sub(r"\b(?:would you like|do you want|should i|shall i|me to|"
                             r"you want me to)\b", " ", qtext), info)
            if len(q.intents) == 1:
                if graded:
                    k, _ = grade(text)
                    q.intents = [replace(q.intents[0], k=k, graded=True)]
                return q, ()
            return p, ()
        prev = context.last.utterance if context.last else ""
        prev_text = normalize(prev, _KNOWN, info.object_words).text if prev else ""
        if prev_text and not p.intents and pt.DISCOMFORT.search(prev_text):
            names = tuple(p.mentioned_names)  # "it's a bit sore" - "where?" - "my elbow"
            side = re.fullmatch(r"(?:the |my )?(left|right)(?: one| side)?", text)
            if not names and side:  # "my shoulder's tender" - "which?" - "the left one"
                names = _on_side(self._question_names(context, info), side.group(1), info)
            if names:
                p.intents = [Intent("force", -1, lx.DEFAULT_K, False, "landmark", names)]
                return p, ()
        noun = _ANSWER_NOUN.match(text)
        if noun and not p.intents and re.search(r"\b(?:much|too|uncomfortable|rough|hard|fast"
                                                 r"|not nice|not right|hurts?|sore|like|keen"
                                                 r"|sure|funny|off|wrong|weird|strange|odd)\b",
                                                 f"{prev_text} {qtext}"):
            # "it's all a bit much" - "what feels like too much?" - "the speed": less of it;
            # "I don't like that" - "what should I change?" - "the pressing, on my arm": less,
            # there (a complaint of no direction is eased: slower and softer are the safe way)
            word = noun.group(1)
            quantity = "velocity" if word in ("moving", "motion", "movement") else \
                "force" if word in ("pressing", "pushing") else lx.QUANTITY_NOUNS[word]
            up = re.search(r"\b(?:not enough|too (?:little|slow|gentle|soft|light|weak))\b",
                           prev_text)
            names = tuple(p.mentioned_names) if not p.missing else ()
            p.intents = [Intent(quantity, 1 if up else -1, lx.DEFAULT_K, False,
                                "landmark" if names else "global", names)]
            return p, ()
        if prev:
            both = parse(f"{prev_text} {text}", info)
            if both.intents:
                return both, ()
            if both.mentioned and not p.mentioned:
                p.mentioned, p.mentioned_names = both.mentioned, both.mentioned_names
                p.unclear = True
        return p, self._question_names(context, info)

    @staticmethod
    def _rescoped(it: Intent, names: tuple[str, ...]) -> Intent:
        if it.quantity == "position" and it.mode == "attract" and it.implicit:
            return replace(it, names=names)  # "move away from it" = the asked-about place
        if it.quantity == "position" or it.where != "global" or it.explicit_global:
            return it
        return replace(it, where="landmark", names=names)
