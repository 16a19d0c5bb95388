"""Utterance -> intents: quantity, direction, magnitude and scope, clause by clause.

The parser reads normalized text (see :mod:`.normalize`). An utterance is split into clauses at
"and" / "but" / commas; each clause yields at most one intent per quantity. A clause names its
scope (a landmark, a stage, or "overall"), otherwise the change is global (appendix prompt).
"""

from __future__ import annotations

import re
from dataclasses import replace

from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt
from bridge_hri.interpret.local.cues import (
    CUE_WORD,
    eased_apart,
    find_cues,
    find_stage,
    first_or_last,
    has_cue,
    polarity,
    reference_word,
)
from bridge_hri.interpret.local.intent import Intent, Parse, free, log_power, merge
from bridge_hri.interpret.local.magnitude import (
    DISTANCE,
    GRADE_ALL,
    GRADE_ONLY,
    distance,
    grade,
    magnitude,
)
from bridge_hri.interpret.local.mentions import find_mentions, has_place, own_scope
from bridge_hri.interpret.local.scope import SceneInfo
from bridge_hri.landmarks import OPPOSITE

__all__ = ["GRADE_ONLY", "Intent", "Parse", "grade", "log_power", "parse"]


def _landing(info: SceneInfo, wps: tuple[int, ...], stage: str) -> tuple[int, ...]:
    """For a force change said of a stage in the air ("gentle as you come in to land"): the
    contact waypoint each approach lands on (or each retreat lifts off from)."""
    out: set[int] = set()
    step = 1 if stage in ("approach", "start") else -1
    for w in wps:
        i = w - 1 + step
        while 0 <= i < info.n and info.f[i] <= 0:
            i += step
        if 0 <= i < info.n:
            out.add(i + 1)
    return tuple(sorted(out))


def _me_next(rest: str) -> bool:
    """True when the words after a move name the person ("closer to me", "toward you")."""
    return pt.ME.match(re.sub(r"^\s*(?:(?:to|towards?|at|by|from|near|into|onto|over to|up to)"
                              r"\s+)?(?:the\s+)?", "", rest)) is not None


# "keep it a wee bit higher": how high it is held (the frame's up), not a step up the arm
_HELD = re.compile(r"\b(?:hold|keep|carry) (?:it|the \w+|things|that) (?:a (?:bit|little|touch"
                   r"|tad|wee bit|smidge|little bit) |slightly |much )?(?:higher|lower)\b")
# "those strokes up my arm feel rushed": the way the strokes go, said before the complaint
_STROKES = re.compile(r"\b(?:strokes?|wipes?|pass|passes|sweeps?|rubs?|runs?|trips?|movements?"
                      r"|moves|circles|going|coming|way|bit|part)\s+$")
_TIME_LEAD = re.compile(r"^(?:once|when|after|as soon as|the moment) (?:i|i have|i am|i have got"
                        r"|it is|it has|the \w+ is|the \w+ has)\b")
# "that itch is really deep": what the person feels, said as the reason for a change
_FELT = re.compile(r"^(?:oh,? |well,? )?(?:the|that|this|my) (?:itch|knot|ache|pain|tension"
                   r"|tightness|soreness|stiffness) (?:is|feels|seems|goes) (?:\w+ )?"
                   r"(?:deep|strong|bad|intense|hard)\b")
# "hug the handle a bit tighter", "come in a bit tighter to the wrist" (not "a good bit tighter")
_HUGGED = re.compile(r"\b(?:hug|cling|stick|keep|stay|get|go|tuck|come|move|work)(?:s|es|ed|ing"
                     r"|ging|ting|ged)?\b.*\btight(?:er|ly)?$")


def _easing_apart(text: str) -> bool:
    """"slow down, and ease off round the ankle": the easing is a second change, of force."""
    found = find_cues(text, [])
    return any(q == "force" and pt.AMBIGUOUS.fullmatch(text[a:b]) and eased_apart(text, found, a)
               for q, _, a, b, _ in found)


def _scoped(it: Intent, ref: Intent) -> Intent:
    """``it`` at the place or stage of ``ref`` ("near my elbow, slower and gentler")."""
    return replace(it, where=ref.where, names=ref.names, stage=ref.stage, waypoints=ref.waypoints)


# a clause that says how someone is ("he has thin skin"): no place for the next clause
_STATEMENT = re.compile(r"^(?:he|she|they|i|we|my \w+|his \w+|her \w+) (?:has|have|had|has got"
                        r"|have got|gets|get|bruises|bruise)\b")
# a clause that acts on what was named ("elbow force, halve it")
_ACT = re.compile(r"(?:and |then |just )?(?:halve|double|triple|treble|quarter|increase|decrease"
                  r"|reduce|raise|lower|boost|cut|drop|bump)\b")


def _probe(clause: str, info: SceneInfo) -> Parse:
    """What ``clause`` names, read on its own (a scratch parse)."""
    probe = Parse()
    find_mentions(clause, info, probe)
    return probe


def _unplaced_statement(clause: str, info: SceneInfo) -> bool:
    """"He has thin skin": how someone is, naming no place a change could go."""
    return bool(_STATEMENT.match(clause)) and not _probe(clause, info).mentioned_names


# what opens talk that is no move: a question, news, thanks ("right, who is next in the chair")
_TALK_ON = re.compile(r"(?:who|what|where|when|why|how|is|are|was|were|do|does|did|shall|let|lets"
                      r"|i|we|that is|this is|thank|thanks|lovely|good|great|okay|ok)\b")
_PAST = re.compile(r"(?:and |just |right |so )?(above|below|beneath|past|beyond)"
                   r" (?:the|my|his|her|your) ")


def _past_step(clause: str, info: SceneInfo, last: Intent) -> str | None:
    """After a step up or down the body, "above the elbow" / "past my knee": the place one step
    on from the one named, that way; None when the clause says no such thing."""
    m = _PAST.match(clause)
    if m is None or last.mode != "step":
        return None
    named = _probe(clause, info).mentioned_names
    if not named:
        return None
    way = -1 if m.group(1) in ("below", "beneath") else 1 if m.group(1) == "above" \
        else 1 if last.direction == "up" else -1
    return info.landmarks.step(named[0], way)


def _clause(clause: str, info: SceneInfo, parse: Parse, raw_question: bool) -> list[Intent]:
    measured = distance(clause)  # "move 2 cm left": the length, then the words without it
    if measured is not None:
        clause = " ".join(DISTANCE.sub(" ", clause).split())
    used: list[tuple[int, int]] = []
    stage, stage_span = find_stage(clause, used)
    mentions = find_mentions(clause, info, parse)
    all_mentions = list(mentions)
    stage_spans = [stage_span] if stage_span is not None else []
    stage_target: tuple[str, ...] = ()
    if stage == "transfer" and stage_span is not None:  # its places say where it goes between
        mentions = [mm for mm in mentions if not stage_span[0] <= mm.start < stage_span[1]]
    elif stage_span is not None:
        inside = sorted((mm for mm in mentions if stage_span[0] <= mm.start < stage_span[1] + 16),
                        key=lambda mm: mm.start)
        # "bring it in more slowly when you first come at my feet": the same stage said again,
        # with its place
        for later in ([] if inside else (m for n, rx in pt.STAGES if n == stage
                                         for m in rx.finditer(clause, stage_span[1]))):
            inside = [mm for mm in mentions if later.start() <= mm.start < later.end() + 16]
            if inside:
                if stage_span in used:
                    used.remove(stage_span)
                stage_span = later.span()
                used.append(stage_span)
                break
        dest = inside and re.search(
            r"\b(?:to|toward|towards|from|leave|leaving|reach|reaching|near|at|off|onto|on|into|of"
            r"|approach|approaching|off of|for|with|done|finished)"  # ("once you're done with
            # my foot", "once you've done my elbow")
            r" (?:my |the |your |her |his |their )?$",
            clause[stage_span[0]:inside[0].start])
        if inside and dest and len(inside) > 1 and dest.group(0).startswith("from") \
                and re.fullmatch(r" (?:up |over |across )?(?:to|toward|towards)"
                                 r" (?:my |the |your |her |his )?",
                                 clause[inside[0].end:inside[1].start]):
            # "the leg from the bowl to my mouth": the trip to the second place; but "from my
            # mouth to the bowl" is the trip away from the person
            if set(inside[0].names) & set(info.person) \
                    and not set(inside[1].names) & set(info.person):
                mentions = [mm for mm in mentions if mm is not inside[1]]
                inside = inside[:1]
            else:
                mentions = [mm for mm in mentions if mm is not inside[0]]
                inside = inside[1:]
                dest = re.search(r"to (?:my |the |your |her |his )?$", clause[:inside[0].start])
        if inside and dest:
            stage_target = inside[0].names
            if stage == "approach" and re.match(r"from\b", dest.group(0)):
                stage = "retreat"  # "the trip up from the bowl": leaving the bowl
            elif stage == "retreat" and re.match(r"(?:to|toward|towards)\b", dest.group(0)) \
                    and re.search(r"\breturn", clause[stage_span[0]:stage_span[1]]) \
                    and not set(stage_target) & set(info.person):
                stage_target = ()  # "the return legs to the bowl": the trips from the person
            mentions = [mm for mm in mentions if mm is not inside[0]]
            stage_span = (stage_span[0], max(stage_span[1], inside[0].end))
            used.append(stage_span)
            stage_spans.append(stage_span)
    if stage is not None and not stage_target and find_cues(clause, list(used)):
        # "after I've taken a bite you can go back to the bowl faster": where the stage goes
        dest_of = [mm for mm in mentions if mm.names and re.search(
            r"\b(?:(?:back|return\w*|go|head\w*|come|get) (?:back )?(?:down |up |over )?to"
            r"|reach\w* (?:for|over to|out to))"
            r" (?:the |my |your )?$", clause[:mm.start])]
        if dest_of:
            stage_target = dest_of[0].names
            mentions = [mm for mm in mentions if mm is not dest_of[0]]
            used.append((dest_of[0].start, dest_of[0].end))
    for mm in mentions:
        used.append((mm.start, mm.end))
    mention_spans = {(mm.start, mm.end) for mm in mentions}
    explicit_global = bool(pt.GLOBAL.search(pt.PURPOSE.split(clause, maxsplit=1)[0]))
    # ("slower round the bowls so you don't slop water everywhere": the everywhere is the mess's)
    here = pt.STOP_HERE.search(clause)
    if here and not pt.PRAISE_THERE.search(clause) and not (
            here.group(0) == "right there" and find_cues(clause, list(used))):
        # ("dig in a little more right there on the wrist": where the change goes)
        parse.stop_here = True
        return []
    if pt.VAGUE.search(clause) and not has_cue(clause):
        parse.unclear = True  # ask, naming the place if one was said
        return []
    out: list[Intent] = []
    if pt.KEEP.search(clause):
        return []  # "it's the rubbing bit I want slow", "coming back down the arm is fine"
    cues = find_cues(clause, used)
    for c in [c for c in cues if c[0] == "force" and _HUGGED.search(clause[:c[3]])]:
        cues.remove(c)  # "hug the left handle a bit tighter": closer, not harder
        used.remove((c[2], c[3]))
    if not cues and pt.PUT_ON.search(clause):
        return []  # "put some starch on the collar", "a bit more on the spoon": not the motion
    if stage is not None and not cues and stage_span in used and not (
            re.match(r"(?:when|while|as|once|whenever|each time|every time)\b",
                     clause[stage_span[0]:]) and stage_span[0] > 0) \
            and not re.search(r"\b(?:the same|same again|likewise|as well)\b|\btoo$", clause):
        # ("and the same going up to her": the stage the last change is wanted at too)
        # no speed or force word: the stage words are a place or a move ("move toward my elbow")
        for sp in stage_spans:
            if sp in used:
                used.remove(sp)
        for mm in all_mentions:
            if mm not in mentions:
                used.append((mm.start, mm.end))
                mention_spans.add((mm.start, mm.end))
        mentions = all_mentions
        stage = None
        stage_target = ()
    # a clause about some other thing ("the water is going cold on my back") moves nothing
    subject = pt.SUBJECT.match(clause)
    position_targets: set[int] = set()
    unknown_targets: set[int] = set()  # things not in the scene that a move was said of
    # position: attract / repel with a named target
    pos: list[Intent] = []
    neg_clause = bool(pt.NEG.search(clause))
    arrival = pt.ARRIVAL.search(clause)
    wall = pt.TO_WALL.search(clause) if info.wall_is_forward() else None
    for rx, sign in ((pt.FAR, 2), (pt.REPEL, -1), (pt.ATTRACT_STRONG, 1)):
        for m in rx.finditer(clause):
            if not free(m.span(), [u for u in used if u not in mention_spans]):
                continue  # a place may sit inside the cue ("give my elbow more room")
            if m.group(0).endswith("up against") and not any(
                    mm.names and m.end() <= mm.start <= m.end() + 6 for mm in mentions):
                continue  # "the leaves are right up against the window": no place of ours
            if sign == -1 and m.group(0).startswith("off") and "up" in info.frame_dirs \
                    and re.search(r"\b(?:up|higher)(?: \w+){0,3} $",
                                  clause[:m.start()]):
                continue  # "hold it a bit higher off my arm": a height (the frame's up, below)
            if sign == -1 and re.match(r"scraping|brushing against|catching", m.group(0)) \
                    and any(c[0] == "force" for c in cues):
                continue  # "you're scraping the bowl really hard": too much force there
            if sign == -1 and cues and m.group(0) == "mind":
                continue  # "mind my ribs there, a bit gentle": where the gentler goes
            if sign == 1 and wall and m.start() <= wall.start() <= m.end() + 1:
                continue  # "towards the wall": the frame's forward (below), not a place
            if sign == 1 and cues and arrival and arrival.start() <= m.start() < arrival.end():
                continue  # "ease off once you get over to my elbow": where, not a move
            if sign == -1 and cues and m.group(0) == "away" and re.search(
                    r"\b(?:tak|put|bring|mov|lift|pull|draw|whip|whisk|snatch|zip)\w*"
                    r" (?:it|that|the \w+) $",
                    clause[:m.start()]):
                continue  # "take the spoon away nice and slowly": how it leaves, not a move
            if sign == -1 and m.group(0) == "away" and re.search(
                    r"\b(?:do not|never|no need to|without) (?:\w+ )?(?:whip|whisk|snatch|yank|rip"
                    r"|jerk|pull|take|zip|tear|fling)\w*(?: (?:it|that|the \w+))? $",
                    clause[:m.start()]):
                continue  # "don't whip it away": how it should leave, not a move from a place
            if sign == 1 and cues and m.group(0) == "over to" and _me_next(clause[m.end():]) \
                    and re.search(r"\b(?:when|while|as) (?:you are |you )\w+ $",
                                  clause[:m.start()]):
                continue  # "faster when you're reaching over to me": the approach, not a move
            if sign == 1 and cues and m.group(0) in ("come in", "move in") and re.match(
                    r" (?:a (?:bit|little|touch|lot) |much |more |even |that )?(?:\w+er|\w+ly)\b",
                    clause[m.end():]):
                continue  # "could you come in slower": how it comes in, not closer
            if stage is not None and not mentions and cues and re.fullmatch(
                    r"(?:\w+ )?(?:away|back|out|closer|nearer|in|in closer)", m.group(0)):
                continue  # "when you're done, move away faster": the stage, said twice
            if stage is not None and cues and not mentions and re.fullmatch(
                    r"toward|towards", m.group(0)) and re.match(r" me\b", clause[m.end():]):
                continue  # "coming in toward me, slow down": where, not a move
            if sign == 1 and cues and re.match(r" me\b", clause[m.end():]) and re.search(
                    r"\b(?:rush|hurry|race|dash|zoom|speed|charge|fly|whizz|zip|shoot|creep"
                    r"|crawl|dawdle)\w*(?: \w+)? $", clause[:m.start()]):
                continue  # "don't rush over to me": how fast it comes, not a move
            if sign == 1 and not mentions and not _me_next(clause[m.end():]):
                sm = pt.SHIFT.search(clause)
                word = next((g for g in sm.groups() if g), None) if sm else None
                if word and lx.SHIFT_DIRS.get(word) in info.frame_dirs:
                    continue  # "shift over to the right": the frame's direction, not a place
            used.append(m.span())
            targets = [i for i, mm in enumerate(mentions) if mm.start >= m.start()
                       and i not in position_targets | unknown_targets] or [
                i for i, mm in enumerate(mentions) if i not in position_targets | unknown_targets]
            if any(len(mentions[i].names) == 1 for i in targets):
                # "closer to the hole punch, the paper bits end up round it": a word shared by
                # several things, said in an aside after the one named, is not a target too
                targets = [i for i in targets if len(mentions[i].names) == 1
                           or "," not in clause[m.end():mentions[i].start]]
            thing = re.match(r" (?:the|that|this) ([a-z]+)", clause[m.end():])
            if sign == -1 and not targets and thing and thing.group(1) not in info.objects \
                    and thing.group(1) not in lx.BODY_WORDS \
                    and not (info.objects and thing.group(1) in info.surface):
                continue  # "you're catching the cushion underneath": a thing not in the scene
            if sign == -1 and cues and thing and re.search(r"ing$", m.group(0)) \
                    and thing.group(1) not in info.objects and thing.group(1) not in lx.BODY_WORDS:
                used.remove(m.span())
                continue  # "you're scraping the fabric along my shin so hard": how, not where
            if not targets and re.match(r"(?:skip|miss|leave)\b", m.group(0)):
                used.remove(m.span())
                continue  # "skip lunch today": nothing here named to keep off
            s = 1 if sign == 2 else sign
            pre = clause[:m.start()]
            if sign == -1 and m.group(0).startswith("off") and pt.DRIFT.search(pre):
                s = 1  # "you're drifting off the hip": come back onto it
            if sign == 1 and (re.search(r"\b(?:not|no|never|stop|do not)\b(?: \w+){0,4}\s*$", pre)
                             or re.search(r"\b(?:too|so) far(?: up| down| over| in)?\s*$", pre)
                             or lx.complaint_before(pre, strict=True)
                             or (m.group(0).endswith("up against") and re.search(
                                 r"\b(?:you are|you keep|it is|it keeps|you have been)"
                                 r" (?:\w+ing )?(?:right )?$", pre))):  # ("you're brushing right
                # up against the photo": too close)
                s = -s
            _, k, graded = magnitude(clause, pre, clause[m.end():], s, m.group(0))
            if targets:
                i = targets[0]
                names = mentions[i].names
                if not names:
                    unknown_targets.add(i)  # (what is said of it is not done, and not elsewhere)
                    continue
                position_targets.add(i)
            elif _me_next(clause[m.end():]) and "back" in info.frame_dirs and info.person \
                    and re.search(r"\b(?:shift|move|slide|bring|pull|draw|nudge|take|ease)\w*"
                                  r"(?: (?:it|the whole (?:thing|lot)|everything))? back $", pre):
                pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                                  direction="back", distance=measured))
                continue  # "shift the whole thing back towards me": the frame's back
            elif _me_next(clause[m.end():]) or not mentions:
                names = info.person
                if not names:  # an object scene: "closer to me" names no landmark
                    if _me_next(clause[m.end():]) and "back" in info.frame_dirs:
                        # the frame is the speaker's: toward me = back, away from me = forward
                        pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                                          direction="back" if s > 0 or m.group(0).endswith(
                                              "back") else "forward",  # ("pull it back to me")
                                          distance=measured))
                    elif _me_next(clause[m.end():]):
                        parse.blocked.append("position")
                    elif s < 0:  # "keep your distance": from the place asked about, if any
                        pos.append(Intent("position", s, k, graded, "landmark", (),
                                          mode="attract", implicit=True))
                    elif parse.mentioned_names and re.fullmatch(
                            r"(?:stay|keep|get|come|be) (?:\w+ )?close", m.group(0)):
                        # "stop there for the nappies, stay close": the place said before
                        pos.append(Intent("position", s, k, graded, "landmark",
                                          tuple(parse.mentioned_names), mode="attract"))
                    else:  # "more on the left side": leave the words to the frame
                        used.remove(m.span())
                        parse.unclear = True
                    continue
            else:
                continue
            pos.append(Intent("position", s, k, graded, "landmark", tuple(names), mode="attract",
                              implicit=not targets))
    # up / down
    if not pos:
        for sign, um in ((sign, um) for rx, sign in ((pt.UP, 1), (pt.DOWN, -1))
                         for um in rx.finditer(clause) if free(um.span(), used)):
            # (every up / down word in turn: "could the spoon come up a bit higher" is its
            # "higher", the "come up" being how it moves)
            m = um
            if (m.group(0) in ("up", "down") and re.search(
                    r"\b(?:turn|speed|hurry|pick|ease|slow|let|lighten|calm|give|tone|dial|scoop\w*"
                    r"|fluff\w*|plump\w*|puff\w*|fold\w*|shake|roll|zip|button|sweep\w*"
                    r"|knot\w*|bunch\w*|swell\w*|swoll\w*|ruck\w*|crumpl\w*|heap\w*|tens\w*"
                    r"|seiz\w*|bung\w*|clog\w*|tangl\w*|twist\w*|screw\w*"
                    r"|(?:it|that) (?:has |is )?come"
                    r"|came"
                    r"|spoon\w*|gather\w*"
                         r"|wind|settle|knock|cool|quiet|scale|toned|dialed|dialled|keep|catch"
                         r"|set|warm|heat|cheer|wake|fill|mess|eat|drink|use|sit|heal|dry|buck"
                         r"|sum|add|break|shut|hang|wash|clear|lock|pack|open|write|look"
                         r"|finish\w*|wrap\w*|tidy\w*|end|ending|clean|cleaning|mop\w*"
                         r"|do (?:the|my|your|his|her|these|those|them|it)\b(?: \w+)?)"
                         r"(?: \w+){0,3} $",
                         clause[:m.start()])) or (m.group(0) == "down" and re.search(
                    r"\b(?:press|push|bear|weigh|pressing|pushing|presses|pushes)(?: it)? $",
                    clause[:m.start()])) or (m.group(0) in ("lower", "upper", "higher")
                                             and re.search(r"\b(?:the|my|your|that|this) $",
                                                           clause[:m.start()])):
                continue  # "the lower shelf" is a place word, not a move
            if m.group(0) in ("up", "down") and ((cues and re.match(
                    r" (?:by|at|near|around|beside|next to|on|in) (?:my|the|your) ",
                    clause[m.end():])) or (subject and subject.group(1) not in pt.MOTION_SUBJECTS
                                           and re.search(r"\b(?:coming|going|getting|moving"
                                                         r"|lifting|rising|come|go)\b", clause))):
                continue  # "firmer down by the handle"; "the dog hair isn't coming up"
            if m.group(0) in ("up", "down") and (re.search(
                    r"\bwant (?:it|that|this|them|food|anything|any) $", clause[:m.start()])
                    or re.search(r"\b(?:feeling|sensation|pain|ache|tingl\w*|shivers?|chill|twinge"
                                 r"|itch|tickle)(?: \w+)? $", clause[:m.start()])
                    or re.match(r" (?:lovely|nicely|well|clean|a treat|beautifully|great|good"
                                r"|shiny|sparkling|brilliant)\b", clause[m.end():])):
                continue  # "I don't want it down my front", "it's coming up lovely"
            told_at = re.match(r" (?:at|into|towards?|against|onto|in) (?:my|the|your) \w+",
                               clause[m.end():])
            if m.group(0) in ("up", "down") and told_at and re.search(
                    r"\b(?:it is|you are|it keeps|you keep|it has been|you have been) \w+ing $",
                    clause[:m.start()]):
                used.append((m.start(), m.end() + told_at.end()))
                continue  # "it's coming up at my nose": what is wrong, the request said beside
            if m.group(0) in ("up", "down") and (re.match(r" (?:there|here|until|till|to when)\b",
                                                          clause[m.end():]) or (cues and re.match(
                    r" (?:onto|on to|into) (?:the|my|your)\b", clause[m.end():]))):
                continue  # "while you're up there": where it is, not a move
            told = re.match(r"^(?:some|the|my|a|an|this|that|his|her) (?:\w+ )?(?:has|have|had|is"
                            r"|are|was|were|keeps|went|ran|run|dripped|dribbled|came|come)\b",
                            clause)  # ("some gravy has run down my chin": told, not asked)
            if m.group(0) in ("up", "down") and not pt.MOVED.search(clause[:m.start()]) \
                    and (not pt.ALONG_BODY.match(clause, m.end()) or told) \
                    and clause[:m.start()].strip():
                continue  # "cut the bits up", "it fills up", "right up until I was eighty"
            along = re.match(r" (?:the|my|your) (\w+)(?: (\w+))?", clause[m.end():])
            if m.group(0) in ("up", "down") and along and (
                    any(c[2] < m.start() for c in cues) or (cues and _STROKES.search(
                        clause[:m.start()]))) \
                    and (pt.ALONG_BODY.match(clause, m.end())
                         or any(g in info.objects for g in along.groups() if g)):
                continue  # "a bit fast down my back / the gap": the way the stroke goes
            if re.match(r" (?:by|at|near|around|beside|next to|on|in|to) (?:my|the|your) ",
                        clause[m.end():]) and re.search(
                    r"\b(?:when|while|once|whenever|as|if)(?: \w+){1,3} $", clause[:m.start()]):
                continue  # "when you're down by my wrist": where it is, not a move
            if re.match(r" against\b", clause[m.end():]) or (re.search(
                    r"\bright $", clause[:m.start()]) and re.match(r" (?:against|next to|by)\b",
                                                                   clause[m.end():])):
                continue  # "the leaves are right up against the window": where, not a move
            if m.group(0) in ("up", "down") and re.search(
                    r"\b(?:turn|put|bring|keep|set|warm|heat|cool|clean|tidy|fill|wash|dry"
                         r"|give|eat|drink|use|hang|lock|open|look)(?: \w+){1,3} $",
                         clause[:m.start()]) \
                    and not re.search(r"\b(?:it|that|this|yourself|everything|the whole (?:thing"
                                      r"|lot|path|motion|movement)|the (?:cloth|brush|spoon"
                                      r"|sponge|arm|tool|towel|scratcher|washcloth|rag|pad"
                                      r"|wiper|duster|squeegee|robot))(?: \w+)? $",
                                      clause[:m.start()]):
                continue  # "turn the telly down": some other thing, not the motion
            if m.group(0) in ("above", "below", "beneath") and re.search(
                    r"\b(?:the|a|that|this|those|these) (?!bit\b|little\b|touch\b|tad\b)[a-z]+ $",
                    clause[:m.start()]):
                continue  # "the picture above the fireplace": which thing, not a move
            if cues and m.group(0) in ("above", "below", "beneath") and not re.search(
                    r"\b(?:move|go|come|shift|work|get|aim|head|stay|keep|slid|lift)\w*\b",
                    clause[:m.start()]):
                continue  # "press firmer just above the knee": where, not a move
            used.append(m.span())
            pre = clause[:m.start()]
            too_far = bool(re.search(r"\b(?:too|so|that|this) far(?: \w+)? $", pre))
            negated = bool(re.search(r"\b(?:not|no|never|stop|quit|do not)\b(?: \w+){0,3} $",
                                     pre))
            if lx.complaint_before(pre, strict=True) or too_far or negated:
                sign = -sign  # "too far up", "not up as far": the other way
            _, k, graded = magnitude(clause, pre, clause[m.end():], 1, m.group(0))
            limb_words = [mm for mm in mentions if mm.names and any(
                w in mm.word for w in ("arm", "leg", "wrist", "elbow", "hand", "shoulder",
                                       "forearm", "knee", "ankle", "foot", "thigh", "calf",
                                       "shin"))]
            anchor = info.anchor(sign)
            targeted = [mm for mm in mentions if mm.names and mm.start > m.start()
                        and not any(w in mm.word for w in ("arm", "leg"))
                        and (re.search(r"\b(?:to|toward|towards|onto)\b", clause[m.end():mm.start])
                             or (m.group(0) in ("above", "below", "beneath", "under")
                                 and re.fullmatch(r" (?:my|the|your) ", clause[m.end():mm.start])))]
            if targeted:
                # "stop going up so far toward my elbow": less of that move, away from it
                s_t = -1 if (negated or too_far) else 1
                pos.append(Intent("position", s_t, k, graded, "landmark", targeted[0].names,
                                  mode="attract"))
                break
            off_body = bool(re.search(r"^(?: \w+){0,4} off (?:of )?(?:my|the|your)\b",
                                      clause[m.end():]))  # "up a bit higher off my arm"
            vertical = (measured is not None or bool(re.search(r"\b(?:lift|rais)\w*\b", clause))
                        or off_body or bool(_HELD.search(clause))) \
                and ("up" if sign > 0 else "down") in info.frame_dirs \
                and m.group(0) in ("higher", "lower", "up", "down") \
                and (not limb_words or off_body)
            # ("lift up a fraction higher", "2 cm lower": a height, the frame's up or down)
            if ("up" if sign > 0 else "down") in info.frame_dirs and any(
                    mm.start > m.start() and not any(w in mm.word for w in ("arm", "leg"))
                    and re.search(r"\b(?:on|at|over|around|round) (?:my|the|your) $",
                                  clause[:mm.start]) for mm in limb_words):
                vertical = True  # "sit a touch higher on my shoulder": there, the frame's up
            if (limb_words or info.anchor_is_limb()) and anchor is not None and not vertical:
                # ("2 cm higher" is a height: the frame's up, not the next place up the leg)
                # past the end of the chain ("down" from the wrist, no hand; "up" from the knee,
                # no thigh): toward the anchor, the visited landmark furthest that way
                target = info.landmarks.step(anchor, sign) or anchor
                if target is not None:
                    pos.append(Intent("position", 1, k, graded, "landmark", (target,),
                                      mode="step", direction="up" if sign > 0 else "down"))
                    break
            d = "up" if sign > 0 else "down"
            if d in info.frame_dirs:
                pos.append(Intent("position", 1, k, graded, "global", mode="shift", direction=d,
                                  distance=measured))
            else:
                parse.blocked.append(d)
            break
    # weak attract ("stay near my elbow", "stop going near my wrist") when no v/f cue
    if subject and subject.group(1) not in pt.MOTION_SUBJECTS \
            and subject.group(1) not in lx.BODY_WORDS and subject.group(1) not in info.objects:
        mentions = []  # "the water is going cold on my back": said of the water, not a move
    if not cues and not pos and mentions:
        weak = [*pt.CONTACT_VERB.finditer(clause), *pt.ATTRACT_WEAK.finditer(clause)]
        for m in weak:
            verb = m.re is pt.CONTACT_VERB
            if not free(m.span(), used) or not (verb or any(
                    not clause[:v.start()].endswith("a ")  # ("a touch more on the toes")
                    for v in pt.MOVE_VERB.finditer(clause[:m.start()]))):
                continue
            if verb and re.search(r"\ba $", clause[:m.start()]):
                continue  # "a touch more on the toes": an amount, not a touch
            if m.group(0) == "close to" and re.search(r"\b(?:this|that) $", clause[:m.start()]):
                continue  # "I get nervous with things this close to my eyes": how it is
            if arrival is not None and arrival.start() <= m.start() < arrival.end():
                continue  # "she pulls a face whenever you get to her wrist": when, not a move
            if not verb and (sh := pt.SHIFT.search(clause)) and sh.start() <= m.start() \
                    and free(sh.span(), used) and re.search(
                        r"\b(?:the|your|my) (?:left|right)$|(?:left|right)wards?$", sh.group(0)):
                continue  # "shift to the left a touch on my shoulder blade": which way, there
            after = [i for i, mm in enumerate(mentions) if mm.start >= m.end()]
            if not after or not mentions[after[0]].names:
                continue
            pre = clause[:m.start()]
            s = -1 if (neg_clause and re.search(r"\b(?:not|no|never|stop|do not|avoid|without)\b",
                                                pre)) else 1
            third = re.search(r"(?:es|[^s]s)$", m.group(0).split()[0])  # "the spoon hits"
            if verb and (pt.WARNING.search(pre) or third or pt.NEG.search(pre)):
                s = -1  # "careful, you'll hit the vase", "the spoon hits my teeth"
            _, k, graded = magnitude(clause, pre, clause[m.end():], s)
            position_targets.add(after[0])
            used.append(m.span())
            pos.append(Intent("position", s, k, graded, "landmark", mentions[after[0]].names,
                              mode="attract"))
            break
    # left / right / forward / back in the frame
    if not pos:
        sm = pt.SHIFT.search(clause)
        if sm and free(sm.span(), used) and not re.search(r"\bon (?:my|the|your) $",
                                                          clause[:sm.start()]):
            m = sm
            word = next(g for g in m.groups() if g)
            bare_back = re.search(r"\b(?:go|come|head)(?:ing)? back$", clause[:m.end()])
            if (stage == "retreat" or bare_back) and cues and word.startswith("back"):
                pass  # "when you're done, go back faster": the retreat, said twice
            elif arrival is not None and arrival.start() <= m.start() <= arrival.end() + 12:
                pass  # "gentler when you get to the top": when, not where to move
            elif wall and word == "back" and wall.start() <= m.end() <= wall.end() + 1:
                pass  # "towards the back edge" of a worktop: its far side (forward, below)
            elif not re.match(r"\s*(?:side of (?:my|your))", clause[m.end():m.end() + 20]) \
                    and not (re.match(r" ([a-z]+(?: [a-z]+)?)", clause[m.end():])
                             and pt.BODY.match(clause, m.end() + 1)):  # ("my right cheek")
                d = lx.SHIFT_DIRS[word]
                overshot = re.search(r"\b(?:too|so) far (?:over |across |out |off )?(?:to )?"
                                     r"(?:the |my |your )?$|\b(?:are|is|been|bit|little|slightly"
                                     r"|way) off (?:over )?(?:to )?(?:the |my |your )?$",
                                     clause[:m.start(m.lastindex or 0)])  # ("a bit off to the
                # right": drifted there)
                if (pt.DRIFT.search(clause[:m.end()]) or overshot) \
                        and OPPOSITE.get(d) in info.frame_dirs:
                    d = OPPOSITE[d]  # "you're wandering off to the right": come back left
                used.append(m.span())
                _, k, graded = magnitude(clause, clause[:m.end()], clause[m.end():], 1)
                if d in info.frame_dirs:
                    pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                                      direction=d, distance=measured))
                else:
                    parse.blocked.append(d)
        if not pos and wall and free(wall.span(), used):
            used.append(wall.span())  # "go further towards the wall": the far side, forward
            _, k, graded = magnitude(clause, clause[:wall.end()], clause[wall.end():], 1)
            pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                              direction="forward", distance=measured))
    # velocity / force
    ex = pt.EXCEPT.search(clause)
    excluded = tuple(n for i, mm in enumerate(mentions) if ex is not None and mm.start >= ex.end()
                     and i not in position_targets for n in mm.names)
    if excluded and ex is not None:  # "faster everywhere except near my wrist": undone there
        position_targets |= {i for i, mm in enumerate(mentions) if mm.start >= ex.end()}
        explicit_global = True
    scope_names = tuple(n for i, mm in enumerate(mentions) if i not in position_targets
                        for n in mm.names)
    scope_missing = any(not mm.names for i, mm in enumerate(mentions) if i not in position_targets)
    # "don't shove the spoon in so hard": into the person's one place (the mouth)
    jabbed_in = len(info.person) == 1 and not scope_names and re.search(
        r"\b(?:shov|jab|pok|ram|jam|stab|push|prod)\w* (?:the \w+|it) in\b", clause) is not None
    seen: set[str] = set()
    # ("it's dragging through my hair too quickly": the "too" cue says which way)
    cues = sorted(cues, key=lambda c: not lx.complaint_before(clause[:c[2]], strict=True))
    for quantity, sign, a, b, noun in cues:
        if quantity in seen:
            continue
        prefix, suffix = clause[:a], clause[b:]
        if raw_question and not re.search(r"\b(?:too|so)\b", prefix):
            continue
        if pt.SELF.search(prefix) and not pt.ADDRESS.search(prefix + " " + suffix) \
                and not pt.BATTERED.fullmatch(clause[a:b]):  # ("I'm getting battered": by us)
            continue
        made = re.search(r"\bmake (?:the|my|your|this|that) (\w+)"
                         r" (?:a (?:bit|little|lot) |much )?$", prefix)
        if made and made.group(1) not in pt.MOTION_SUBJECTS and made.group(1) not in info.objects \
                and made.group(1) not in lx.BODY_WORDS and made.group(1) not in lx.QUANTITY_NOUNS:
            continue  # "make the disinfectant stronger": some other thing, not the motion
        if re.search(r"\b(?:if|in case|otherwise|or else|or) you (?!(?:were|could|would|did"
                     r"|might|went|got|tried)\b)(?:\w+ )?$", prefix) \
                and not re.match(r"^(?:if|in case)\b", clause):
            continue  # "slower round it, it wobbles if you rush past it": the reason
        final = noun or pt.FINAL.fullmatch(clause[a:b]) is not None
        if pt.THIRD_PARTY.match(clause) and not (final and not noun):
            continue  # "my son drives too fast", "I used to run fast" ("I can't feel it" is ours)
        if (felt := _FELT.match(clause)) and b <= felt.end():
            continue  # "that itch is really deep, you can dig in harder": why, not how hard
        other = pt.OTHER_SUBJECT.match(clause)
        if other and other.end() <= a and other.group(1) not in pt.MOTION_SUBJECTS \
                and other.group(1) not in lx.BODY_WORDS and other.group(1) not in info.objects \
                and other.group(1) not in info.surface and other.group(1) not in lx.QUANTITY_NOUNS:
            continue  # "the traffic was slow this morning", "life moves so fast"
        if re.search(r"ly$", clause[a:b]) and re.fullmatch(
                r"(?:it|that|this|they|the \w+|my \w+) (?!(?:is|was|goes|moves|comes|feels|seems"
                r"|gets|keeps|needs|has|does)\b)[a-z]+s(?: over| off| up| down| out| away)?"
                r"(?: ever so| so| very| really| quite| too)? ", prefix):
            continue  # "it chips easily", "my skin bruises easily": what it is like, no request
        if re.search(r"\b(?:a|an)\s+$", prefix) and not re.search(r"(?:er|ly)$", clause[a:b]) \
                and re.match(r" (?!(?:touch|stroke|strokes|pressure|hand|grip|pace|speed|rub"
                             r"|scrub|wipe|scratch|motion|push|press|bit|little|lot|tad|go"
                             r"|job|way|pass)\b)[a-z]+", suffix):
            continue  # "that's a soft towel", "it's a hard life": a thing described
        if (re.search(r"\b(?:neither|nor)\s+$", prefix) and re.search(r"\bneither\b", clause)) \
                or (not noun and re.search(
                    r"(?:^|\b(?:but|just|please|so|and|now) )(?:no|not any)\s+$", prefix)):
            continue  # "neither faster nor slower", "no faster than this": keep it as it is
        if re.search(r"\bnot (?:\w+ )?any\s+$", prefix) and re.fullmatch(r"\w+er", clause[a:b]):
            continue  # "don't press any harder than you are": as it is
        if noun and re.search(r"\b(?:no|not any|no need for|without) (?:more|extra|additional)\s+$",
                              prefix):
            continue  # "no more pressure": not an increase (and not said to be less)
        pol = sign if final else polarity(prefix, suffix, sign, clause[a:b])
        sat = pt.SATISFIED.search(clause, a)  # (read past the window: "is right at my mouth")
        if pol is None or (sat is not None and sat.start() < b + 25 and not re.search(
                r"\b(?:too|not|more|less|er)\b", prefix)):
            continue
        s, k, graded = magnitude(clause, prefix, suffix, pol, clause[a:b])
        if noun and re.search(r"\bnot (?:so|as|that|quite so|quite as) much\b", clause):
            k, graded = lx.DEFAULT_K, False  # "not so much pressure": less, by the usual step
        seen.add(quantity)
        amb = quantity == "force" and bool(pt.AMBIGUOUS.fullmatch(clause[a:b])) \
            and not pt.FORCE_TALK.search(clause) and not eased_apart(clause, cues, a)
        if scope_missing and not scope_names:
            parse.blocked.append(quantity)
            continue
        if stage is not None and not scope_names:
            tw = pt.TOWARD.search(clause)
            if tw and (re.search(r"\b(?:back|return\w*)\b", tw.group(0))
                       or re.match(r"(?:on )?(?:the |a |your )?return\b", clause)) and info.person \
                    and stage_target and not set(stage_target) & set(info.person):
                stage, stage_target = "retreat", ()  # "back to the bowl": the trip from the person
            wps = info.stages_for(stage, stage_target, toward=tw is not None)
            if not wps and stage_target:  # no such stage around that place: the task's own
                wps = info.stages_for(stage)
            wps = first_or_last(clause, stage, wps, info.stages.get("start", ()))
            in_air = bool(wps) and all(info.f[w - 1] <= 0 for w in wps)
            moved = re.fullmatch(r"(?:more )?(?:gently|softly)", clause[a:b]) \
                and s < 0 and not pt.FORCE_TALK.search(clause) and pt.MOVE_VERB.search(clause)
            if quantity == "force" and in_air and (amb or moved):
                out.append(Intent("velocity", s, k, graded, "stage", stage=stage, waypoints=wps))
                continue  # "take it easy heading back": easy in the air is slowly; so is
                # "move away nice and gently", how it moves ("go gentler coming in": the landing)
            if quantity == "force" and in_air:
                wps = _landing(info, wps, stage)  # force in the air: where it touches down
            if wps:
                said = stage
                if stage_target and info.person and not set(stage_target) & set(info.person):
                    # leaving the bowl is coming to the person, and going to it is going back
                    said = {"retreat": "approach", "approach": "retreat"}.get(stage, stage)
                out.append(Intent(quantity, s, k, graded, "stage", stage=said, waypoints=wps,
                                  ambiguous=amb))
                continue
        if quantity == "force" and jabbed_in and not explicit_global:
            out.append(Intent(quantity, s, k, graded, "landmark", info.person, ambiguous=amb))
        elif scope_names and not explicit_global:
            out.append(Intent(quantity, s, k, graded, "landmark", scope_names, ambiguous=amb))
        else:
            out.append(Intent(quantity, s, k, graded, explicit_global=explicit_global,
                              ambiguous=amb))
    if excluded:
        out.extend(Intent(it.quantity, -it.sign, it.k, it.graded, "landmark", excluded)
                   for it in list(out) if it.quantity != "position" and it.where == "global")
    if (pt.THIRD_PARTY.match(clause) and not re.search(
            r"\b(?:should|could|can|let us|need|must|ought|better)\b", clause)) \
            or pt.ELSEWHEN.search(clause):
        pos = []  # "my grandson is coming over", "I went up to London": not a move for us
        if pt.ELSEWHEN.search(clause):
            out = []  # "the nurse was rough with me yesterday": another time, not this motion
    out.extend(pos)
    parse.evidence += len(used)
    return out


def parse(text: str, info: SceneInfo, *, question: bool = False) -> Parse:
    """Read ``text`` (normalized) into a :class:`Parse`."""
    p = Parse()
    if not text:
        return p
    if pt.ACK.match(text.replace(",", "")):  # "okay, that is better"
        p.ack = True
        return p
    raw_question = question or bool(pt.QUESTION_START.match(text))
    clauses: list[str] = []
    commas: list[bool] = []  # a comma before clause i (so "a, and b" is not "a and b")
    pos = 0
    for m in pt.SPLIT.finditer(text):
        piece = text[pos:m.start()].strip()
        if piece:
            clauses.append(piece)
            commas.append(False)
        if ("," in m.group(0) or re.search(r"\bbut\b", m.group(0))) and commas:
            commas[-1] = True  # the comma (or a contrasting "but") follows the last clause
        pos = m.end()
    if text[pos:].strip():
        clauses.append(text[pos:].strip())
        commas.append(False)
    if len(clauses) > 1 and commas[0] and (has_cue(clauses[1]) or _TALK_ON.match(clauses[1])) \
            and re.fullmatch(r"(?:all )?right|alright|right then|okay right", clauses[0]):
        clauses, commas = clauses[1:], commas[1:]  # "Right, slower", "Right, who is next?": a
        # discourse word, not a side
    pending_scope = ""
    groups: list[tuple[str, list[Intent]]] = []
    comma_after: list[bool] = []
    leads: list[bool] = []  # the group's scope was said first ("near my elbow, go slower")
    marks: list[int] = []  # where the person corrected themselves ("faster, no, I mean slower")
    instead: list[int] = []  # "..., slower I mean": the change said just before is replaced
    for i, c in enumerate(clauses):
        if pt.KEEP.search(c) or pt.CARRY_ON.match(c):
            continue  # "coming back down the arm is fine", "don't stop": nothing to change
        if re.fullmatch(r"(?:but )?not (?:\w+ )?\w+(?:er|ly)", c) and re.search(
                r"\bi (?:said|meant|wanted|asked for)\b", text) and i > 0:
            continue  # "I said harder, not faster": the change misheard, not a request
        drop = pt.FORGET.match(c)
        if drop and groups:  # "faster, actually no, forget the speed, just lighter"
            q = "velocity" if drop.group(1) in ("speed", "pace") else "force"
            groups = [(gc, [it for it in got if it.quantity != q]) for gc, got in groups]
            continue
        if groups and re.search(r"\bi mean(?:t)?$", c):
            marks.append(len(groups))  # "go gently, slower I mean": this instead of that
            instead.append(len(groups))
        if groups and pt.SELF_FIX.match(c):
            marks.append(len(groups))
            if pt.SELF_FIX_ONLY.fullmatch(c):
                continue  # "no", "sorry", "hang on": the fix itself comes next
        fixing = bool(marks) and marks[-1] == len(groups)
        if fixing:
            side = re.fullmatch(r"(?:to )?(?:my|the|your) (left|right)(?: side)?", c)
            shifts = [it for it in groups[-1][1] if it.mode == "shift"]
            if side and shifts and side.group(1) in info.frame_dirs:
                groups.append((c, [replace(shifts[0], direction=side.group(1))]))
                comma_after.append(commas[i])
                leads.append(False)
                continue  # "a bit to my left, no, sorry, my right"
        if groups and pt.EXCEPT_LEAD.match(c) and not has_cue(c) and has_place(c, info) \
                and not re.search(r"\bnot (?:quite |really )?(?:so|too|that|as) (?:close|near)"
                                  r"|\bnot (?:right|directly|exactly|straight|bang) on\b"
                                  r"|\b(?:away|distance"
                                  r"|room|space|clear of)\b", c):  # "not so close to X": a move
            probe = _probe(c, info)
            glob = [it for it in groups[-1][1] if it.quantity != "position"
                    and it.where == "global"]
            if probe.mentioned_names and glob:  # "faster, but not near my wrist"
                names = tuple(probe.mentioned_names)
                groups[-1][1].extend(Intent(it.quantity, -it.sign, it.k, it.graded, "landmark",
                                            names) for it in glob)
                continue
        if i + 1 < len(clauses) and pt.STAGE_LEAD.match(c) and not has_cue(c) \
                and any(rx.search(c) for _, rx in pt.STAGES):
            pending_scope += c + " "  # "while you're coming toward me, go slower"
            continue
        why = pt.REASON.match(c) if i + 1 < len(clauses) and not groups else None
        place = re.match(r"^(?:because |as |since )?(my (?:left |right )?\w+(?: \w+)?) (?:is|are"
                         r"|feels|feel|gets|has been|have been|was|seems)\b", c) if why else None
        if place and has_place(place.group(1), info) and has_cue(clauses[i + 1]) \
                and pt.THERE.search(clauses[i + 1]):
            pending_scope += f"at {place.group(1)} "  # "my wrist is sore, lighter there please"
            continue
        if pt.UNBREAKABLE.search(c) and not has_cue(pt.UNBREAKABLE.sub(" ", c)) and (
                any(g for _, g in groups) or any(has_cue(x) for x in clauses[i + 1:])):
            continue  # "go a lot quicker, I won't break": why, with the change said beside it
        if not pending_scope and any(g for _, g in groups) and (
                pt.REASON.match(c) or (pt.DIRT_REASON.match(c) and not has_cue(c))):
            continue  # "less pressure on my wrist, it's tender": the reason, not a new change
        if not pending_scope and pt.CONTACT_REASON.match(c) and any(
                it.quantity == "position" for _, g in groups for it in g):
            continue  # "bit lower, you're barely touching the top": why it should move
        if not pending_scope and i + 1 < len(clauses) and _TIME_LEAD.match(c) \
                and not has_cue(c) and find_stage(clauses[i + 1], [])[0] is not None:
            continue  # "once it's in my mouth, pull away slowly": when; the stage says where
        got = _clause(pending_scope + c, info, p, raw_question)
        if not got and i + 1 < len(clauses) and own_scope(c, info) and not fixing \
                and not pt.STOP_HERE.search(c) and not _unplaced_statement(c, info) \
                and (not pt.UNCLEAR.search(c) or has_cue(clauses[i + 1])) \
                and not (groups and groups[-1][1] and (pt.REASON.match(clauses[i + 1]) or not (
                    has_cue(clauses[i + 1]) or own_scope(clauses[i + 1], info)
                    or _ACT.match(clauses[i + 1])))):
            # (not "dig in a bit more, on the thigh, it's knotted": the place of the change
            # before it, with only a reason after)
            pending_scope += c + " "  # "near my wrist, go slower"; "at the end, when you leave"
            continue
        if not got and groups and groups[-1][1] and GRADE_ONLY.match(c):
            k, _ = grade(c)
            last = groups[-1][1][-1]
            groups[-1][1][-1] = replace(last, k=k, graded=True)  # "faster, a little"
            if GRADE_ALL.search(c):  # "faster and firmer, both just a little": every change
                groups = [(gc, [replace(it, k=k, graded=True) if it.quantity != "position"
                                else it for it in got]) for gc, got in groups]
            continue
        about = pt.SUBJECT.match(c)
        if not got and pending_scope == "" and groups and groups[-1][1] and (
                (has_place(c, info) and (pt.PLACE_PHRASE.match(c) or len(c.split()) <= 2
                                         or fixing))
                or any(rx.search(c) for _, rx in pt.STAGES)) and not (
                about and about.group(1) not in pt.MOTION_SUBJECTS) \
                and not re.match(r"(?:we|they|he|she) (?:have|has|are|is|got|will|need|had)\b", c):
            # (not "we've got another job coming in": news of something else)
            # (not "the dog hair isn't coming up": what some other thing does)
            last = groups[-1][1][-1]
            mm = re.match(r"^(?:and |but |then |a (?:bit|little|lot) |much |way |a touch )*"
                          r"(more|less)\b(?! so)", c)
            if mm and last.quantity != "position":
                # "less pressure near my wrist, more near my elbow": the same quantity, this way
                word = CUE_WORD[last.quantity][1 if mm.group(1) == "more" else -1]
                again = _clause(f"{word} {c[mm.end():]}", info, Parse(), raw_question)
                if again and again[0].quantity == last.quantity:
                    k, graded = grade(c[:mm.start(1)]) if mm.start(1) else (last.k, last.graded)
                    groups.append((c, [replace(again[0], k=k, graded=graded)]))
                    comma_after.append(commas[i])
                    leads.append(False)
                    continue
            if (step := _past_step(c, info, last)) is not None:
                groups[-1][1][-1] = replace(last, names=(step,))  # "further up, past the elbow"
                continue
            extra = _clause(f"near {c}", info, Parse(), raw_question) if last.where == \
                "landmark" else []
            if last.where == "landmark" and not extra:
                probe = _probe(c, info)
                add = tuple(n for n in probe.mentioned_names if n not in last.names)
                if add and not probe.missing:  # (after "no, sorry": instead, not as well)
                    groups[-1][1][-1] = replace(last, names=add if fixing else last.names + add)
                    p.mentioned.extend(probe.mentioned)
                    continue
            if last.where == "global" and last.quantity != "position" \
                    and not last.explicit_global:
                again = _clause(f"{CUE_WORD[last.quantity][last.sign]} {c}", info, Parse(),
                                raw_question)
                if again:
                    groups[-1][1][-1] = _replace_k(again[0], last)
                    continue
        leads.append(bool(pending_scope) or bool(pt.LEAD_PLACE.match(c))
                     or bool(pt.STAGE_LEAD.match(c)))
        pending_scope = ""
        groups.append((c, got))
        comma_after.append(commas[i])
    for mk in instead:
        if len(groups) > mk and groups[mk][1]:
            placed = [it for it in groups[mk - 1][1] if it.where != "global"]
            if placed:  # (where the replaced change was said is where this one goes)
                ref = placed[0]
                groups[mk] = (groups[mk][0], [
                    _scoped(it, ref) if it.where == "global" and not it.explicit_global else it
                    for it in groups[mk][1]])
            groups[mk - 1] = (groups[mk - 1][0], [])
    for mk in marks:  # what is said after "no, sorry" replaces what was said before it
        later = {(it.quantity, it.mode) for _, got in groups[mk:] for it in got}
        groups[:mk] = [(c, [it for it in got if (it.quantity, it.mode) not in later])
                       for c, got in groups[:mk]]
    # "near my elbow go slower and press more gently" / "... and faster there": a later bare
    # change shares the place said first (or pointed back to with "there")
    for i in range(1, len(groups)):
        c, got = groups[i]
        prev = [it for it in groups[i - 1][1] if it.quantity != "position"
                and it.where in ("landmark", "stage")]
        mind = bool(pt.MIND.match(groups[i - 1][0]))  # "mind my belly button, a bit softer"
        back = i - 1
        while not prev and back > 0 and pt.THERE.search(c) and not any(
                it.names for it in groups[back][1]):  # "mind my ankle, I bruise like a
            back -= 1  # peach, softer there": "there" points past the reason to the place
            prev = [it for it in groups[back][1] if it.quantity != "position"
                    and it.where in ("landmark", "stage")]
            mind = bool(pt.MIND.match(groups[back][0]))
        if not prev and (pt.THERE.search(c) or pt.ON_IT.search(c) or mind):
            # "go nearer the dispenser and slower there", "keep clear of it and slower near it"
            prev = [replace(it, quantity="velocity", mode="") for it in groups[back][1]
                    if it.quantity == "position" and it.mode == "attract" and it.names
                    and not it.implicit]
        same = bool(prev) and all(any(it.quantity == q.quantity and it.sign == q.sign
                                          for q in prev) for it in got)
        if not got or not prev or own_scope(c, info) or not (
                leads[back] or pt.THERE.search(c) or same or pt.ON_IT.search(c) or mind) \
                or not all(it.where == "global" and not it.explicit_global
                           and it.quantity != "position" for it in got):
            continue
        ref = prev[0]
        groups[i] = (c, [_scoped(it, ref) for it in got])
        leads[i] = True
    for i in range(len(groups) - 1):
        c, got = groups[i]
        said_next = {n for _, later in groups[i + 1:] for it in later
                     if it.quantity != "position" for n in it.names}
        if got and pt.MIND.match(c) and all(
                it.quantity == "position" and it.mode == "attract" and it.sign < 0
                and set(it.names) & said_next for it in got):
            groups[i] = (c, [])  # "mind the pins, lighter by the pincushion": only the lighter
    # "slower and gentler near my mouth": a bare first change shares the next one's place
    for i in range(len(groups) - 1):
        c, got = groups[i]
        nxt = [it for it in groups[i + 1][1] if it.quantity != "position"
               and it.where in ("landmark", "stage")]
        if len(c.split()) <= 3 and got and nxt and not comma_after[i] and all(
                it.where == "global" and not it.explicit_global and it.quantity != "position"
                for it in got) and not {it.quantity for it in got} & {
                it.quantity for it in groups[i + 1][1]} \
                and not re.search(r"\b\w{3,}ing$", c) \
                and not re.search(r"\b(?:push|press|dig|" + lx.JAB_VERBS + r")\w* (?:the \w+ |it )?"
                                  r"(?:into|against|at)\b", groups[i + 1][0]):
            # ("gentler scooping" says its own when; "slow down and don't push the spoon against
            # my lip": the lip is where the pushing is, not where to slow down)
            ref = nxt[0]
            groups[i] = (c, [_scoped(it, ref) for it in got])
    for i in range(len(groups) - 1):
        c, got = groups[i]
        after = {(it.quantity, it.sign) for _, g in groups[i + 1:] for it in g
                 if it.where != "global"}
        if got and re.match(r"(?:and |but |so )?(?:there is )?no need to\b", c) and all(
                (it.quantity, it.sign) in after and it.where == "global" for it in got):
            groups[i] = (c, [])  # "no need to hang about, go quicker on the way back": the
            # reason first, then the change where it goes
    for i in range(1, len(groups)):
        c, got = groups[i]
        before = {(it.quantity, it.sign) for _, g in groups[:i] for it in g}
        if got and re.match(r"(?:and |but |so )?(?:there is )?no need to\b", c) and all(
                (it.quantity, it.sign) in before for it in got):
            groups[i] = (c, [])  # "faster at the start, no need to creep": the reason, said
            continue  # again; the change said first, where it was said, stands
        prev = groups[i - 1][1]
        if prev and len(got) == 1 and got[0].mode == "attract" and got[0].sign > 0 \
                and (step := _past_step(c, info, prev[-1])) is not None:
            prev[-1] = replace(prev[-1], names=(step,))  # "further up his arm, above the elbow":
            groups[i] = (c, [])  # the step goes past the elbow, not to it
    intents = [it for _, got in groups for it in got]
    if any(it.ambiguous for it in intents) and _easing_apart(text):
        intents = [replace(it, ambiguous=False) for it in intents]
    if any(it.ambiguous for it in intents) and not pt.FORCE_TALK.search(text) and any(
            it.quantity == "velocity" and it.where == "global" and not it.explicit_global
            and any(a.ambiguous and a.sign == it.sign and a.where != "global" for a in intents)
            for it in intents):
        # "go easy near the laptop, you're zooming past it": the easing is slowing down there
        intents = [replace(it, quantity="velocity", ambiguous=False) if it.ambiguous else it
                   for it in intents if not (it.quantity == "velocity" and it.where == "global")]
    if not pt.FORCE_TALK.search(text) and any(
            it.quantity == "velocity" and it.where == "global" and any(
                a.ambiguous and a.where == "global" and a.sign == it.sign for a in intents)
            for it in intents):
        # "you're going at a right old lick, ease up": the easing is the slowing down
        intents = [it for it in intents if not (it.ambiguous and it.where == "global")]
    if any(it.ambiguous for it in intents) and not pt.FORCE_TALK.search(text) \
            and not any(it.quantity == "velocity" for it in intents) \
            and any(m.group(0) not in ("easy", "easier", "easily")
                    for m in pt.SPEED_TALK.finditer(text)):
        # "take it easy round the wheel, you're whizzing past it": the easing is the speed
        intents = [replace(it, quantity="velocity", ambiguous=False) if it.ambiguous else it
                   for it in intents]
    if any(it.ambiguous for it in intents) and not pt.FORCE_TALK.search(text) \
            and pt.EASIER.search(text):
        # "take it easier, you're going too fast": the easing is the slowing down (and where it
        # was said, "be careful as you come off the wall, there's no rush", is where to slow)
        slow = {it.sign for it in intents if it.quantity == "velocity"}
        placed = [it for it in intents if it.ambiguous and it.sign in slow and it.where != "global"]
        intents = [it for it in intents if not (it.ambiguous and it.sign in slow)]
        if placed:
            ref = placed[0]
            intents = [_scoped(it, ref)
                       if it.quantity == "velocity" and it.where == "global"
                       and not it.explicit_global and it.sign == ref.sign else it
                       for it in intents]
    if any(it.mode == "attract" and it.sign > 0 and not it.implicit for it in intents):
        # "too far down, go back up toward my elbow": the named target says where the move goes
        steps = [it for it in intents if it.mode == "step" and it.graded]
        intents = [it if not (steps and it.mode == "attract" and it.sign > 0 and not it.graded)
                   else replace(it, k=steps[0].k, graded=True)
                   for it in intents if it.mode != "step"]  # "down a bit, closer to my wrist"
    if any(it.mode == "attract" and it.sign > 0 and it.names and not it.implicit
           for it in intents) and re.search(r"\bnot (?:right |directly |exactly |just )?on "
                                            r"(?:my|the|your) \w+$", text):
        # "more up towards the elbow, not right on the wrist": where to go, not a second move
        intents = [it for it in intents if not (it.mode == "attract" and it.sign < 0)]
    if p.mentioned_names and re.search(r"\b(?:it|them|there|that one|those)\b", text):
        # "softer by the frame, and keep away from it too": "it" is the place said before
        said = tuple(dict.fromkeys(p.mentioned_names))
        intents = [replace(it, names=said, implicit=False)
                   if it.quantity == "position" and it.mode == "attract" and it.implicit
                   and (not it.names or set(it.names) == set(info.person)) else it
                   for it in intents]
        if (pt.ON_IT.search(text) or re.search(r"\bthere\b", text)) \
                and not any(it.where != "global" for it in intents):
            # "the sound bar is sticky, so lean on it a bit more there": at the place said
            intents = [replace(it, where="landmark", names=said)
                       if it.quantity != "position" and not it.explicit_global else it
                       for it in intents]
    if intents and pt.NOT_RIGHT.search(text) and not has_cue(text) \
            and not pt.ATTRACT_STRONG.search(text) and not pt.FAR.search(text) \
            and not pt.REPEL.search(text) and all(
                it.quantity == "position" and (it.mode == "attract" or (
                    it.mode in ("shift", "step") and not pt.MOVE_ASKED.search(text)))
                for it in intents):
        intents = []  # "something's not right with how it's coming to my mouth": ask
        p.unclear = True  # (and "not quite right up at the top": where, not a move up)
    story = bool(pt.PAST_STORY.match(text) or pt.OWNED.match(text))
    if story:
        intents = []  # a story from long ago, or of what the person has had: not a request
    p.intents = merge(intents)
    if p.intents:
        for kind, rx in (("undo", pt.UNDO), ("other_way", pt.OTHER), ("partial_undo", pt.PARTIAL)):
            if rx.search(text):
                p.alt_reference = kind
                p.ref_k, p.ref_graded = grade(text)
                break
    if not p.intents:
        if pt.RESET.search(text):
            p.reference = "reset"  # "back how it was at the beginning": every change undone
        elif pt.UNDO.search(text):
            p.reference = "undo"
        elif pt.OTHER.search(text):
            p.reference = "other_way"
        elif pt.STILL.search(text):
            p.reference = "more"  # "still too far": not enough yet
        elif pt.PARTIAL.search(text):
            p.reference = "partial_undo"
        elif p.mentioned_names and pt.EXTEND.search(text):
            p.reference = "extend"  # "and at the elbow too": the last change at another place
        elif pt.EXTEND.search(text) and find_stage(text, [])[0] is not None:
            p.reference = "extend"  # "and on the way back too"
            p.extend_stage = find_stage(text, [])[0]
        elif reference_word(pt.LESS, text):
            p.reference = "less"
        elif reference_word(pt.MORE, text) and not pt.QUESTION_START.match(text):
            p.reference = "more"
        if p.reference is not None:
            rest = pt.PARTIAL.sub(" ", text) if p.reference == "partial_undo" else text
            p.ref_k, p.ref_graded = grade(rest)
    if not p.intents and p.reference is None and pt.CONTENT.search(text) and not p.missing \
            and not re.search(r"\b(?:not|never|no|but)\b", text):
        p.ack = True
        return p
    if not p.intents and pt.CARRY_ON.match(text):
        p.ack, p.reference = True, None  # "don't stop on my account, I'm only coughing"
        return p
    if not p.intents and p.reference is None and (story or pt.REPORTED.match(text)
                                                  or pt.STORY_TAG.search(text)
                                                  or pt.ASIDE.search(text)):
        p.missing, p.mentioned, p.mentioned_names = [], [], []
        return p  # a story: what the person has had, or did long ago
    if not p.intents and p.reference is None and (pt.LIFE.search(text) or (
            pt.FEELING.match(text) and not has_cue(text))) and not p.mentioned:
        return p  # how the person has been lately: small talk, nothing to ask about
    if not p.intents and p.reference is None:
        short = len(text.split()) <= 4 and not pt.SMALLTALK.search(text)
        p.unclear = bool(((p.mentioned or p.missing) and short) or pt.UNCLEAR.search(text)
                         or (p.mentioned and pt.DISCOMFORT.search(text))
                         or pt.NOUN.search(text) or p.blocked or p.unclear)
    return p



def _replace_k(new: Intent, old: Intent) -> Intent:
    return replace(new, k=old.k, graded=old.graded)
