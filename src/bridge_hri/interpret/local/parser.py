"""Utterance -> intents: quantity, direction, magnitude and scope, clause by clause.

The parser reads normalized text (see :mod:`.normalize`). An utterance is split into clauses at
"and" / "but" / commas; each clause yields at most one intent per quantity. A clause names its
scope (a landmark, a stage, or "overall"), otherwise the change is global (appendix prompt).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, replace

from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt
from bridge_hri.interpret.local.scope import SceneInfo


@dataclass(frozen=True)
class Intent:
    """One change the person asked for."""

    quantity: str  # "velocity" | "force" | "position"
    sign: int  # +1: more / faster / attract / up; -1: less / slower / repel / down
    k: float  # magnitude as an increase, in [1, 3]
    graded: bool = False  # the magnitude came from a word or number
    where: str = "global"  # "global" | "landmark" | "stage"
    names: tuple[str, ...] = ()  # scope landmarks, or attract/repel targets for position
    stage: str | None = None
    waypoints: tuple[int, ...] = ()
    mode: str = ""  # position: "attract" | "step" | "shift"
    direction: str | None = None  # shift direction (frame name)
    explicit_global: bool = False
    implicit: bool = False  # the target was not named ("closer", "away from it")
    ambiguous: bool = False  # "take it easier": force unless the utterance talks about speed


@dataclass
class Parse:
    """Everything the parser read in one utterance."""

    intents: list[Intent] = field(default_factory=list)
    reference: str | None = None  # "undo" | "partial_undo" | "other_way" | "more" | "less"
    alt_reference: str | None = None  # an undo phrase seen next to a cue ("go back a little")
    ref_k: float = lx.DEFAULT_K
    ref_graded: bool = False
    mentioned: list[str] = field(default_factory=list)  # words for landmarks mentioned
    mentioned_names: list[str] = field(default_factory=list)  # resolved landmark names
    missing: list[str] = field(default_factory=list)  # body/object words not in the scene
    unclear: bool = False
    ack: bool = False
    stop_here: bool = False
    blocked: list[str] = field(default_factory=list)  # requests we cannot carry out here
    evidence: int = 0  # words explained by the parse (for confidence)
    extend_stage: str | None = None  # "and on the way back too": the stage to repeat it at


@dataclass
class _Mention:
    start: int
    end: int
    names: tuple[str, ...]
    word: str


def grade(text: str, at: int | None = None, cue_len: int = 0) -> tuple[float, bool]:
    """The graded word nearest to position ``at`` (the cue), else the first listed; default 2."""
    best: tuple[int, float] | None = None
    for rx, k in pt.GRADES:
        for m in rx.finditer(text):
            if at is None:
                return k, True
            if text[m.end():].startswith((" feel", " touch")):
                continue  # "I can barely feel it" asks for more, not for a little more
            d = min(abs(m.end() - at), abs(m.start() - at))
            if best is None or d < best[0]:
                best = (d, k)
    if best is not None:
        return best[1], True
    return lx.DEFAULT_K, False


def _magnitude(clause: str, prefix: str, suffix: str, sign: int, cue: str = "|"
               ) -> tuple[int, float, bool]:
    """(sign, k, graded) from numbers, then graded words near the cue."""
    if re.search(r"\bhalf (?:as|the|of the|speed|pace|pressure|force)\b", clause):
        return -1, 2.0, True
    m = re.search(r"(\d+(?:\.\d+)?)\s*percent", clause)
    if m:
        p = float(m.group(1)) / 100.0
        if p <= 0:
            return sign, 1.0, True
        if sign > 0:
            return sign, min(1.0 + p, lx.K_MAX), True
        return sign, lx.K_MAX if p >= 1 - lx.K_MIN else 1.0 / (1.0 - p), True
    m = re.search(r"\b(a|one|two|three) (third|quarter)s? (?:as|the)\b", clause)
    if m:  # "a third as fast": a factor below one
        frac = {"a": 1, "one": 1, "two": 2, "three": 3}[m.group(1)] / (
            3.0 if m.group(2) == "third" else 4.0)
        return -1, min(1.0 / frac, lx.K_MAX), True
    m = re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                  r"(two|three) (thirds|quarters)\b", clause)
    if m:  # "slow it down by two thirds": x (1 - 2/3)
        frac = {"two": 2, "three": 3}[m.group(1)] / (3.0 if m.group(2) == "thirds" else 4.0)
        return sign, (min(round(1.0 / (1.0 - frac), 6), lx.K_MAX) if sign < 0
                      else 1.0 + frac), True
    m = re.search(r"\b(?:a|one) (third|quarter)\b(?! (?:as|of|the|time|go|try)\b)", clause)
    if m:  # "slow down a third", "by one third": x (1 - 1/3) or x (1 + 1/3)
        d = 3.0 if m.group(1) == "third" else 4.0
        return sign, (d / (d - 1.0) if sign < 0 else (d + 1.0) / d), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                 r"(?:a )?half\b", clause):
        return sign, (2.0 if sign < 0 else 1.5), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately "
                 r"|something like |say )?a third\b"
                 r"|\ba third (?:slower|less|faster|more|lower|higher|harder"
                 r"|softer|gentler|lighter|quicker|firmer)", clause):
        return sign, (1.5 if sign < 0 else 4.0 / 3.0), True
    if re.search(r"\bby (?:about |around |roughly |maybe |nearly |almost |approximately )?"
                 r"a quarter\b|\ba quarter (?:slower|less|faster|more|harder|softer"
                 r"|gentler|lighter|quicker|firmer)", clause):
        return sign, (4.0 / 3.0 if sign < 0 else 1.25), True
    if re.search(r"\bhalf again\b", clause):
        return sign, 1.5, True
    num = lx.number_factor(clause)
    if num is not None:
        return sign, min(max(num, 1.0), lx.K_MAX), True
    head = " ".join(prefix.split()[-5:])
    near = head + f" {cue} " + " ".join(suffix.split()[:4])
    k, graded = grade(near, len(head) + 1, len(cue))
    if not graded:  # "ease up on the pressure a little": the grade may sit anywhere
        k, graded = grade(clause, len(prefix), len(cue))
    return sign, k, graded


_PLACE_PREP = re.compile(r"\b(?:near|around|by|next to|close to|closer to|away from|from|toward"
                         r"|towards|on|over|at|beside) (?:the|my|your|that|this) ([a-z]+)")
_NOT_PLACES = frozenset("""
end start beginning way top bottom middle moment time same rest edge side corner area spot place
front left right back first last whole other start finish next part table counter shelf motion
lower upper top bottom middle second third big small little far near same
trajectory path task speed pressure force pace job thing one cloth washcloth rag towel sponge
spoon fork brush tool scratcher tray food robot gripper skin it way surface account behalf own
mind word life turn fault goodness heart
""".split())  # noqa: SIM905


_HEAD_VERB = re.compile(r" (?:back|off|over|home|out|away|for|to|toward|towards|in|on|straight"
                        r"|across|along)\b")


def _find_mentions(clause: str, info: SceneInfo, parse: Parse) -> list[_Mention]:
    out: list[_Mention] = []
    taken: list[tuple[int, int]] = []
    for m in _PLACE_PREP.finditer(clause):
        w = m.group(1)
        if w in _NOT_PLACES or w in lx.BODY_WORDS or w in info.objects or len(w) < 3 \
                or w in info.surface:
            continue
        after = clause[m.end(1):].split(maxsplit=1)
        if after and after[0] in info.objects:
            continue  # a modifier of a name said next ("the desk lamp")
        parse.missing.append(w if not info.objects else f"the {w}")
        out.append(_Mention(m.start(1), m.end(1), (), w))
        taken.append((m.start(1), m.end(1)))
    for m in pt.BODY.finditer(clause):
        side, word = m.group(1), m.group(2)
        if word in ("back", "skin"):
            continue  # "back" is a direction; the skin is the whole person, not a place
        if word == "head" and not side and _HEAD_VERB.match(clause, m.end()) and not \
                re.search(r"\b(?:my|your|the|his|her|their|of)\s+$", clause[:m.start()]):
            continue  # "head back quicker": the verb, not the head
        if any(a <= m.start(2) < b for a, b in taken):
            continue
        base = lx.BODY_WORDS[word]
        names = tuple(info.body_part(base, side))
        shown = f"{side} {word}" if side and side != "other" else word
        if names:
            out.append(_Mention(m.start(), m.end(), names, shown))
            parse.mentioned.append(shown)
            parse.mentioned_names.extend(n for n in names if n not in parse.mentioned_names)
        else:
            parse.missing.append(shown)
            out.append(_Mention(m.start(), m.end(), (), shown))
        taken.append((m.start(), m.end()))
    if info.objects:
        for m in re.finditer(r"[a-z0-9]+", clause):
            w = m.group(0)
            if w in info.objects and not any(a <= m.start() < b for a, b in taken):
                # group adjacent words of one multi-word name ("coffee mug")
                if out and out[-1].end >= m.start() - 1 and set(out[-1].names) & set(
                        info.objects[w]):
                    prev = out[-1]
                    out[-1] = _Mention(prev.start, m.end(), tuple(
                        n for n in prev.names if n in info.objects[w]), f"{prev.word} {w}")
                    continue
                names = info.objects[w]
                out.append(_Mention(m.start(), m.end(), tuple(names), w))
        for mm in out:
            if mm.names and mm.word not in parse.mentioned:
                parse.mentioned.append(mm.word)
                parse.mentioned_names.extend(n for n in mm.names if n not in parse.mentioned_names)
    return out


def _free(span: tuple[int, int], used: list[tuple[int, int]]) -> bool:
    a, b = span
    return all(b <= x or a >= y for x, y in used)


def _polarity(prefix: str, suffix: str, sign: int, cue: str = "") -> int | None:
    """The sign after negation / complaint / "less"; None when the cue is a satisfied remark.

    A comparative ("if you were gentler", "it would be nicer slower") is a wish, not a
    description, so only a strict complaint word ("too") flips it.
    """
    words = prefix.split()[-5:]
    pre = " ".join(words)
    if re.match(r"^\s*enough\b", suffix):
        return sign if pt.NEG.search(pre) else None
    flip = False
    comparative = bool(re.fullmatch(r"\w+(?:er|ier)|more \w+", cue))
    if not comparative and _described(prefix, cue, suffix):
        return -sign  # "still a bit slow", "kind of rough": what is wrong, not what to do
    if comparative and re.search(r"\bnot (?:too |that |so )?(?:much|a lot|way|far) $", prefix):
        return sign  # "not much slower, just a little": a small change, not the opposite
    if pt.NEG.search(pre) or lx.complaint_before(prefix, strict=comparative):
        flip = not flip
    if re.search(r"\bless\s+$", prefix) or re.search(r"\bless (?:a bit |so )?$", pre):
        flip = not flip
    return -sign if flip else sign


_BASE_ADJ = re.compile(r"slow|fast|quick|hard|rough|firm|strong|heavy|soft|gentle|light|weak")
_GRADED_TAIL = re.compile(r"(?:^|\b(?:still|but|now|yet|and|okay|hmm|um|it|this|that)) "
                          r"(?:(?:a bit|a little|kind of|rather|quite|pretty|very|really|somewhat"
                          r"|slightly|a tad|a touch|way) )+$")
_VERB = re.compile(r"\b(?:go|move|be|press|scratch|wipe|take|keep|stay|make|do|get|push|rub"
                   r"|scrub|feed|dust|clean|wash)\b")


def _described(prefix: str, cue: str, suffix: str = "") -> bool:
    """A bare adjective after a grade and no verb describes the motion ("still a bit slow")."""
    pre = prefix if prefix.endswith(" ") or not prefix else prefix + " "
    return bool(_BASE_ADJ.fullmatch(cue) and _GRADED_TAIL.search(" " + pre)
                and not _VERB.search(prefix) and not _REQUEST.search(prefix + " " + suffix))


_REQUEST = re.compile(r"\b(?:please|could|can|would|will|should|try|want|like|need)\b")


def _cues(clause: str, used: list[tuple[int, int]]) -> list[tuple[str, int, int, int, bool]]:
    """(quantity, sign, start, end, is_noun) for velocity/force cues, longest patterns first."""
    found: list[tuple[str, int, int, int, bool]] = []
    speed_talk = [m for m in pt.SPEED_TALK.finditer(clause) if _free(m.span(), used)]
    for quantity, table in (("velocity", pt.VEL), ("force", pt.FOR)):
        for rx, sign in table:
            for m in rx.finditer(clause):
                if _free(m.span(), used):
                    used.append(m.span())
                    q = quantity
                    if q == "force" and speed_talk and pt.AMBIGUOUS.fullmatch(m.group(0)) \
                            and not pt.FORCE_TALK.search(clause):
                        q = "velocity"  # "take it easier on the pace": the speed, not force
                        used.extend(t.span() for t in speed_talk if _free(t.span(), used))
                        if any(f[0] == "velocity" for f in found):
                            continue
                    found.append((q, sign, m.start(), m.end(), False))
    for m in pt.NOUN.finditer(clause):
        if not _free(m.span(), used):
            continue
        quantity = lx.QUANTITY_NOUNS[m.group(0)]
        window_a = clause[max(0, m.start() - 40):m.start()]
        window_b = clause[m.end():m.end() + 30]
        ups = [*pt.NOUN_UP.finditer(window_a), *pt.NOUN_UP.finditer(window_b)]
        downs = [*pt.NOUN_DOWN.finditer(window_a), *pt.NOUN_DOWN.finditer(window_b)]
        if not ups and not downs:
            continue
        # the closest direction word wins
        na = len(window_a)
        best_up = min((na - u.end() if u.string is window_a else u.start() for u in ups),
                      default=999)
        best_dn = min((na - d.end() if d.string is window_a else d.start() for d in downs),
                      default=999)
        sign = 1 if best_up < best_dn else -1
        used.append(m.span())
        for wmatch in (*ups, *downs):
            off = max(0, m.start() - 40) if wmatch.string is window_a else m.end()
            used.append((wmatch.start() + off, wmatch.end() + off))
        found.append((quantity, sign, m.start(), m.end(), True))
    return sorted(found, key=lambda c: c[2])


def _stage(clause: str, used: list[tuple[int, int]]) -> tuple[str | None, tuple[int, int] | None]:
    arrival = pt.ARRIVAL.search(clause)
    for name, rx in pt.STAGES:
        m = rx.search(clause)
        if m and arrival is not None and m.start() == arrival.start():
            continue  # "when you get to my mouth" is at the mouth, not on the way there
        if m and _free(m.span(), used):
            used.append(m.span())
            return name, m.span()
    return None, None


def _clause(clause: str, info: SceneInfo, parse: Parse, raw_question: bool) -> list[Intent]:
    used: list[tuple[int, int]] = []
    stage, stage_span = _stage(clause, used)
    mentions = _find_mentions(clause, info, parse)
    all_mentions = list(mentions)
    stage_spans = [stage_span] if stage_span is not None else []
    stage_target: tuple[str, ...] = ()
    if stage_span is not None:
        inside = [mm for mm in mentions if stage_span[0] <= mm.start < stage_span[1] + 16]
        dest = inside and re.search(
            r"\b(?:to|toward|towards|from|leave|leaving|reach|reaching|near|at|off|onto|on|into|of"
            r"|approach|approaching|off of)"
            r" (?:my |the |your )?$",
            clause[stage_span[0]:inside[0].start])
        if inside and dest:
            stage_target = inside[0].names
            mentions = [mm for mm in mentions if mm is not inside[0]]
            stage_span = (stage_span[0], max(stage_span[1], inside[0].end))
            used.append(stage_span)
            stage_spans.append(stage_span)
    for mm in mentions:
        used.append((mm.start, mm.end))
    mention_spans = {(mm.start, mm.end) for mm in mentions}
    explicit_global = bool(pt.GLOBAL.search(clause))
    if pt.STOP_HERE.search(clause):
        parse.stop_here = True
        return []
    out: list[Intent] = []
    cues = _cues(clause, used)
    if stage is not None and not cues and stage_span in used:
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
    position_targets: set[int] = set()
    # position: attract / repel with a named target
    pos: list[Intent] = []
    neg_clause = bool(pt.NEG.search(clause))
    for rx, sign in ((pt.FAR, 2), (pt.REPEL, -1), (pt.ATTRACT_STRONG, 1)):
        for m in rx.finditer(clause):
            if not _free(m.span(), [u for u in used if u not in mention_spans]):
                continue  # a place may sit inside the cue ("give my elbow more room")
            if stage is not None and not mentions and cues and re.fullmatch(
                    r"(?:\w+ )?(?:away|back|out|closer|nearer|in|in closer)", m.group(0)):
                continue  # "when you're done, move away faster": the stage, said twice
            if stage is not None and cues and not mentions and re.fullmatch(
                    r"toward|towards", m.group(0)) and re.match(r" me\b", clause[m.end():]):
                continue  # "coming in toward me, slow down": where, not a move
            used.append(m.span())
            targets = [i for i, mm in enumerate(mentions) if mm.start >= m.start()
                       and i not in position_targets] or [
                i for i, mm in enumerate(mentions) if i not in position_targets]
            if not targets and re.match(r"(?:skip|miss|leave)\b", m.group(0)):
                used.remove(m.span())
                continue  # "skip lunch today": nothing here named to keep off
            s = 1 if sign == 2 else sign
            pre = clause[:m.start()]
            if sign == 1 and (re.search(r"\b(?:not|no|never|stop|do not)\b(?: \w+){0,4}\s*$", pre)
                             or re.search(r"\b(?:too|so) far(?: up| down| over| in)?\s*$", pre)
                             or lx.complaint_before(pre, strict=True)):
                s = -s
            _, k, graded = _magnitude(clause, pre, clause[m.end():], s, m.group(0))
            if targets:
                i = targets[0]
                position_targets.add(i)
                names = mentions[i].names
                if not names:
                    continue
            elif pt.ME.search(clause[m.end():]) or not mentions:
                names = info.person
                if not names:  # an object scene: "closer to me" names no landmark
                    if pt.ME.search(clause[m.end():]) and "back" in info.frame_dirs:
                        # the frame is the speaker's: toward me = back, away from me = forward
                        pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                                          direction="back" if s > 0 else "forward"))
                    elif pt.ME.search(clause[m.end():]):
                        parse.blocked.append("position")
                    elif s < 0:  # "keep your distance": from the place asked about, if any
                        pos.append(Intent("position", s, k, graded, "landmark", (),
                                          mode="attract", implicit=True))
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
        for rx, sign in ((pt.UP, 1), (pt.DOWN, -1)):
            um = rx.search(clause)
            if um is None or not _free(um.span(), used):
                continue
            m = um
            if re.search(r"\b(?:turn|speed|hurry|pick|ease|slow|let|lighten|calm|give|tone|dial"
                         r"|wind|settle|knock|cool|quiet|scale|toned|dialed|dialled"
                         r"|finish\w*|wrap\w*|tidy\w*|end|ending|clean|cleaning|mop\w*)"
                         r"(?: \w+){0,2} $",
                         clause[:m.start()]) or (m.group(0) == "down" and re.search(
                    r"\b(?:press|push|bear|weigh|pressing|pushing|presses|pushes)(?: it)? $",
                    clause[:m.start()])) or (m.group(0) in ("lower", "upper", "higher")
                                             and re.search(r"\b(?:the|my|your|that|this) $",
                                                           clause[:m.start()])):
                continue  # "the lower shelf" is a place word, not a move
            if re.match(r" (?:by|at|near|around|beside|next to|on|in) (?:my|the|your) ",
                        clause[m.end():]) and re.search(
                    r"\b(?:when|while|once|whenever|as|if)(?: \w+){1,3} $", clause[:m.start()]):
                continue  # "when you're down by my wrist": where it is, not a move
            if re.search(r"\b(?:turn|put|bring|keep)(?: \w+){1,2} $", clause[:m.start()]) \
                    and not re.search(r"\b(?:it|that|this|yourself|the (?:cloth|brush|spoon"
                                      r"|sponge|arm|tool|towel|scratcher|washcloth))(?: \w+)? $",
                                      clause[:m.start()]):
                continue  # "turn the telly down": some other thing, not the motion
            used.append(m.span())
            pre = clause[:m.start()]
            too_far = bool(re.search(r"\b(?:too|so|that|this) far(?: \w+)? $", pre))
            negated = bool(re.search(r"\b(?:not|no|never|stop|quit|do not)\b(?: \w+){0,3} $",
                                     pre))
            if lx.complaint_before(pre, strict=True) or too_far or negated:
                sign = -sign  # "too far up", "not up as far": the other way
            _, k, graded = _magnitude(clause, pre, clause[m.end():], 1, m.group(0))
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
            if (limb_words or info.anchor_is_limb()) and anchor is not None:
                # past the end of the chain ("down" from the wrist, no hand; "up" from the knee,
                # no thigh): toward the anchor, the visited landmark furthest that way
                target = info.landmarks.step(anchor, sign) or anchor
                if target is not None:
                    pos.append(Intent("position", 1, k, graded, "landmark", (target,),
                                      mode="step", direction="up" if sign > 0 else "down"))
                    break
            d = "up" if sign > 0 else "down"
            if d in info.frame_dirs:
                pos.append(Intent("position", 1, k, graded, "global", mode="shift", direction=d))
            else:
                parse.blocked.append(d)
            break
    # weak attract ("stay near my elbow", "stop going near my wrist") when no v/f cue
    if not cues and not pos and mentions:
        weak = [*pt.CONTACT_VERB.finditer(clause), *pt.ATTRACT_WEAK.finditer(clause)]
        for m in weak:
            verb = m.re is pt.CONTACT_VERB
            if not _free(m.span(), used) or not (verb or pt.MOVE_VERB.search(clause[:m.start()])):
                continue
            after = [i for i, mm in enumerate(mentions) if mm.start >= m.end()]
            if not after or not mentions[after[0]].names:
                continue
            pre = clause[:m.start()]
            s = -1 if (neg_clause and re.search(r"\b(?:not|no|never|stop|do not|avoid|without)\b",
                                                pre)) else 1
            third = re.search(r"(?:es|[^s]s)$", m.group(0).split()[0])  # "the spoon hits"
            if verb and (pt.WARNING.search(pre) or third or pt.NEG.search(pre)):
                s = -1  # "careful, you'll hit the vase", "the spoon hits my teeth"
            _, k, graded = _magnitude(clause, pre, clause[m.end():], s)
            position_targets.add(after[0])
            used.append(m.span())
            pos.append(Intent("position", s, k, graded, "landmark", mentions[after[0]].names,
                              mode="attract"))
            break
    # left / right / forward / back in the frame
    if not pos:
        sm = pt.SHIFT.search(clause)
        if sm and _free(sm.span(), used) and not re.search(r"\bon (?:my|the|your) $",
                                                          clause[:sm.start()]):
            m = sm
            word = next(g for g in m.groups() if g)
            nxt = clause[m.end():m.end() + 12]
            if stage == "retreat" and cues and word.startswith("back"):
                pass  # "when you're done, go back faster": the retreat, said twice
            elif not re.match(r"\s*(?:wrist|elbow|shoulder|arm|hand|side of)", nxt):
                d = lx.SHIFT_DIRS[word]
                used.append(m.span())
                _, k, graded = _magnitude(clause, clause[:m.end()], clause[m.end():], 1)
                if d in info.frame_dirs:
                    pos.append(Intent("position", 1, k, graded, "global", mode="shift",
                                      direction=d))
                else:
                    parse.blocked.append(d)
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
    seen: set[str] = set()
    for quantity, sign, a, b, noun in cues:
        if quantity in seen:
            continue
        prefix, suffix = clause[:a], clause[b:]
        if raw_question and not re.search(r"\b(?:too|so)\b", prefix):
            continue
        if pt.SELF.search(prefix) and not pt.ADDRESS.search(prefix + " " + suffix):
            continue
        final = noun or pt.FINAL.fullmatch(clause[a:b]) is not None
        if pt.THIRD_PARTY.match(clause) and not (final and not noun):
            continue  # "my son drives too fast", "I used to run fast" ("I can't feel it" is ours)
        if (re.search(r"\b(?:neither|nor)\s+$", prefix) and re.search(r"\bneither\b", clause)) \
                or (not noun and re.search(
                    r"(?:^|\b(?:but|just|please|so|and|now) )(?:no|not any)\s+$", prefix)):
            continue  # "neither faster nor slower", "no faster than this": keep it as it is
        if noun and re.search(r"\b(?:no|not any|no need for|without) (?:more|extra|additional)\s+$",
                              prefix):
            continue  # "no more pressure": not an increase (and not said to be less)
        pol = sign if final else _polarity(prefix, suffix, sign, clause[a:b])
        if pol is None or (pt.SATISFIED.search(clause[a:b + 25]) and not re.search(
                r"\b(?:too|not|more|less|er)\b", prefix)):
            continue
        s, k, graded = _magnitude(clause, prefix, suffix, pol, clause[a:b])
        if noun and re.search(r"\bnot (?:so|as|that|quite so|quite as) much\b", clause):
            k, graded = lx.DEFAULT_K, False  # "not so much pressure": less, by the usual step
        seen.add(quantity)
        amb = quantity == "force" and bool(pt.AMBIGUOUS.fullmatch(clause[a:b])) \
            and not pt.FORCE_TALK.search(clause)
        if scope_missing and not scope_names:
            parse.blocked.append(quantity)
            continue
        if stage is not None and not scope_names:
            wps = info.stages_for(stage, stage_target, toward=pt.TOWARD.search(clause) is not None)
            if not wps and stage_target:  # no such stage around that place: the task's own
                wps = info.stages_for(stage)
            wps = _first_or_last(clause, stage, wps)
            if wps:
                out.append(Intent(quantity, s, k, graded, "stage", stage=stage, waypoints=wps,
                                  ambiguous=amb))
                continue
        if scope_names and not explicit_global:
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


_FIRST = re.compile(r"\b(?:at|in) the (?:very )?(?:start|beginning)\b|\bat first\b"
                    r"|\bto begin with\b"
                    r"|\b(?:you )?first (?:come|go|move|head|get|approach|bring|reach)\b"
                    r"|\bthe first time\b")
_LAST = re.compile(r"\bat the (?:very )?end\b|\bthe (?:last|final) time\b"
                   r"|\b(?:the )?(?:last|final) (?:bite|spoonful|mouthful|wipe|stroke|pass"
                   r"|scratch|row|one|round|go)\b"
                   r"|\b(?:you )?(?:finally|last) (?:leave|go|move|head|come|pull)\b")


def _first_or_last(clause: str, stage: str, wps: tuple[int, ...]) -> tuple[int, ...]:
    """"at the start, when you first come over": only the first run of a repeated stage."""
    if stage in ("start", "end") or not wps:
        return wps
    runs: list[list[int]] = []
    for w in wps:
        if runs and w == runs[-1][-1] + 1:
            runs[-1].append(w)
        else:
            runs.append([w])
    if len(runs) < 2:
        return wps
    if _FIRST.search(clause):
        return tuple(runs[0])
    if _LAST.search(clause):
        return tuple(runs[-1])
    return wps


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
        if "," in m.group(0) and commas:
            commas[-1] = True  # the comma follows the last clause
        pos = m.end()
    if text[pos:].strip():
        clauses.append(text[pos:].strip())
        commas.append(False)
    if len(clauses) > 1 and commas[0] and _has_cue(clauses[1]) and re.fullmatch(
            r"(?:all )?right|alright|right then|okay right", clauses[0]):
        clauses, commas = clauses[1:], commas[1:]  # "Right, slower": a discourse word, not a side
    pending_scope = ""
    groups: list[tuple[str, list[Intent]]] = []
    comma_after: list[bool] = []
    leads: list[bool] = []  # the group's scope was said first ("near my elbow, go slower")
    for i, c in enumerate(clauses):
        if groups and pt.EXCEPT_LEAD.match(c) and not _has_cue(c) and _has_place(c, info):
            probe = Parse()
            _find_mentions(c, info, probe)
            glob = [it for it in groups[-1][1] if it.quantity != "position"
                    and it.where == "global"]
            if probe.mentioned_names and glob:  # "faster, but not near my wrist"
                names = tuple(probe.mentioned_names)
                groups[-1][1].extend(Intent(it.quantity, -it.sign, it.k, it.graded, "landmark",
                                            names) for it in glob)
                continue
        if i + 1 < len(clauses) and pt.STAGE_LEAD.match(c) and not _has_cue(c) \
                and any(rx.search(c) for _, rx in pt.STAGES):
            pending_scope += c + " "  # "while you're coming toward me, go slower"
            continue
        if not pending_scope and any(g for _, g in groups) and pt.REASON.match(c):
            continue  # "less pressure on my wrist, it's tender": the reason, not a new change
        got = _clause(pending_scope + c, info, p, raw_question)
        if not got and i + 1 < len(clauses) and _own_scope(c, info) \
                and (not pt.UNCLEAR.search(c) or _has_cue(clauses[i + 1])):
            pending_scope += c + " "  # "near my wrist, go slower"; "at the end, when you leave"
            continue
        if not got and groups and groups[-1][1] and GRADE_ONLY.match(c):
            k, _ = grade(c)
            last = groups[-1][1][-1]
            groups[-1][1][-1] = replace(last, k=k, graded=True)  # "faster, a little"
            continue
        if not got and pending_scope == "" and groups and groups[-1][1] and (
                (_has_place(c, info) and (pt.PLACE_PHRASE.match(c) or len(c.split()) <= 2))
                or any(rx.search(c) for _, rx in pt.STAGES)):
            last = groups[-1][1][-1]
            mm = re.match(r"^(?:and |but |then |a (?:bit|little|lot) |much |way |a touch )*"
                          r"(more|less)\b(?! so)", c)
            if mm and last.quantity != "position":
                # "less pressure near my wrist, more near my elbow": the same quantity, this way
                word = _CUE_WORD[last.quantity][1 if mm.group(1) == "more" else -1]
                again = _clause(f"{word} {c[mm.end():]}", info, Parse(), raw_question)
                if again and again[0].quantity == last.quantity:
                    k, graded = grade(c[:mm.start(1)]) if mm.start(1) else (last.k, last.graded)
                    groups.append((c, [replace(again[0], k=k, graded=graded)]))
                    comma_after.append(commas[i])
                    leads.append(False)
                    continue
            extra = _clause(f"near {c}", info, Parse(), raw_question) if last.where == \
                "landmark" else []
            if last.where == "landmark" and not extra:
                probe = Parse()
                _find_mentions(c, info, probe)
                add = tuple(n for n in probe.mentioned_names if n not in last.names)
                if add and not probe.missing:
                    groups[-1][1][-1] = replace(last, names=last.names + add)
                    p.mentioned.extend(probe.mentioned)
                    continue
            if last.where == "global" and last.quantity != "position" \
                    and not last.explicit_global:
                again = _clause(f"{_CUE_WORD[last.quantity][last.sign]} {c}", info, Parse(),
                                raw_question)
                if again:
                    groups[-1][1][-1] = _replace_k(again[0], last)
                    continue
        leads.append(bool(pending_scope) or bool(pt.LEAD_PLACE.match(c))
                     or bool(pt.STAGE_LEAD.match(c)))
        pending_scope = ""
        groups.append((c, got))
        comma_after.append(commas[i])
    # "near my elbow go slower and press more gently" / "... and faster there": a later bare
    # change shares the place said first (or pointed back to with "there")
    for i in range(1, len(groups)):
        c, got = groups[i]
        prev = [it for it in groups[i - 1][1] if it.quantity != "position"
                and it.where in ("landmark", "stage")]
        same = bool(prev) and all(any(it.quantity == q.quantity and it.sign == q.sign
                                          for q in prev) for it in got)
        if not got or not prev or _own_scope(c, info) or not (
                leads[i - 1] or pt.THERE.search(c) or same) or not all(
                it.where == "global" and not it.explicit_global and it.quantity != "position"
                for it in got):
            continue
        ref = prev[0]
        groups[i] = (c, [replace(it, where=ref.where, names=ref.names, stage=ref.stage,
                                 waypoints=ref.waypoints) for it in got])
        leads[i] = True
    # "slower and gentler near my mouth": a bare first change shares the next one's place
    for i in range(len(groups) - 1):
        c, got = groups[i]
        nxt = [it for it in groups[i + 1][1] if it.quantity != "position"
               and it.where in ("landmark", "stage")]
        if len(c.split()) <= 3 and got and nxt and not comma_after[i] and all(
                it.where == "global" and not it.explicit_global and it.quantity != "position"
                for it in got) and not {it.quantity for it in got} & {
                it.quantity for it in groups[i + 1][1]} \
                and not re.search(r"\b\w{3,}ing$", c):  # "gentler scooping" says its own when
            ref = nxt[0]
            groups[i] = (c, [replace(it, where=ref.where, names=ref.names, stage=ref.stage,
                                     waypoints=ref.waypoints) for it in got])
    intents = [it for _, got in groups for it in got]
    if any(it.ambiguous for it in intents) and not pt.FORCE_TALK.search(text) \
            and pt.EASIER.search(text):
        # "take it easier, you're going too fast": the easing is the slowing down
        slow = {(it.sign, it.where) for it in intents if it.quantity == "velocity"}
        intents = [it for it in intents if not (it.ambiguous and (it.sign, it.where) in slow)]
    if any(it.mode == "attract" and it.sign > 0 and not it.implicit for it in intents):
        # "too far down, go back up toward my elbow": the named target says where the move goes
        steps = [it for it in intents if it.mode == "step" and it.graded]
        intents = [it if not (steps and it.mode == "attract" and it.sign > 0 and not it.graded)
                   else replace(it, k=steps[0].k, graded=True)
                   for it in intents if it.mode != "step"]  # "down a bit, closer to my wrist"
    p.intents = _merge(intents)
    if p.intents:
        for kind, rx in (("undo", pt.UNDO), ("other_way", pt.OTHER), ("partial_undo", pt.PARTIAL)):
            if rx.search(text):
                p.alt_reference = kind
                p.ref_k, p.ref_graded = grade(text)
                break
    if not p.intents:
        if pt.UNDO.search(text):
            p.reference = "undo"
        elif pt.OTHER.search(text):
            p.reference = "other_way"
        elif pt.STILL.search(text):
            p.reference = "more"  # "still too far": not enough yet
        elif pt.PARTIAL.search(text):
            p.reference = "partial_undo"
        elif p.mentioned_names and pt.EXTEND.search(text):
            p.reference = "extend"  # "and at the elbow too": the last change at another place
        elif pt.EXTEND.search(text) and _stage(text, [])[0] is not None:
            p.reference = "extend"  # "and on the way back too"
            p.extend_stage = _stage(text, [])[0]
        elif _reference_word(pt.LESS, text):
            p.reference = "less"
        elif _reference_word(pt.MORE, text) and not pt.QUESTION_START.match(text):
            p.reference = "more"
        if p.reference is not None:
            rest = pt.PARTIAL.sub(" ", text) if p.reference == "partial_undo" else text
            p.ref_k, p.ref_graded = grade(rest)
    if not p.intents and p.reference is None and pt.CONTENT.search(text) and not p.missing \
            and not re.search(r"\b(?:not|never|no|but)\b", text):
        p.ack = True
        return p
    if not p.intents and p.reference is None and pt.LIFE.search(text) and not p.mentioned:
        return p  # how the person has been lately: small talk, nothing to ask about
    if not p.intents and p.reference is None:
        short = len(text.split()) <= 4 and not pt.SMALLTALK.search(text)
        p.unclear = bool(((p.mentioned or p.missing) and short) or pt.UNCLEAR.search(text)
                         or (p.mentioned and pt.DISCOMFORT.search(text))
                         or pt.NOUN.search(text) or p.blocked or p.unclear)
    return p


GRADE_ONLY = re.compile(r"^(?:yes |yeah |okay |just |maybe |only |please )*(?:" + "|".join(
    p for p, _ in lx.GRADES) + r")(?: please| more| less)?$")


def _has_cue(clause: str) -> bool:
    """True when ``clause`` holds a speed or force word (or a quantity noun)."""
    return any(rx.search(clause) for rx, _ in (*pt.VEL, *pt.FOR)) or bool(pt.NOUN.search(clause))


# words that may follow "more" / "less" when it refers to the last change
_AFTER_MORE = frozenset("""
please than of again now then still and but so on at near around there here for with to like in
by this that it time times yet too if when as overall everywhere is would could you i or okay the
my your a thanks thank just even much way one
""".split())  # noqa: SIM905


def _reference_word(rx: re.Pattern[str], text: str) -> bool:
    """A reference ("more", "reduce it"), not "more" of some thing ("buy more bananas")."""
    for m in rx.finditer(text):
        nxt = text[m.end():].split(maxsplit=1)
        word = nxt[0].strip(",") if nxt else ""
        if not word or "," in text[m.end():m.end() + 2] or word in _AFTER_MORE \
                or word in lx.QUANTITY_NOUNS or not m.group(0).endswith(("more", "less")):
            return True
    return False


def _own_scope(clause: str, info: SceneInfo) -> bool:
    """True when ``clause`` says where: a place, a stage, or "overall"."""
    return _has_place(clause, info) or bool(pt.GLOBAL.search(clause)) or any(
        rx.search(clause) for _, rx in pt.STAGES)


def _has_place(clause: str, info: SceneInfo) -> bool:
    """True when ``clause`` names a body part or one of the scene's objects."""
    if pt.BODY.search(clause):
        return True
    return any(w in info.objects for w in clause.split())


_CUE_WORD = {"velocity": {1: "faster", -1: "slower"}, "force": {1: "harder", -1: "gentler"}}


def _replace_k(new: Intent, old: Intent) -> Intent:
    return replace(new, k=old.k, graded=old.graded)


def _merge(intents: list[Intent]) -> list[Intent]:
    """Drop exact repeats ("slow down, slower"): one intent per quantity and scope."""
    out: list[Intent] = []
    keys: set[tuple[object, ...]] = set()
    def _key(it: Intent) -> tuple[object, ...]:
        if it.quantity == "position" and it.mode in ("attract", "step"):
            # "higher, toward the elbow": one move toward the elbow, said twice
            return (it.quantity, it.names, it.sign)
        return (it.quantity, it.where, it.names, it.waypoints, it.mode, it.direction)

    for it in intents:
        key = _key(it)
        if key in keys:
            if it.graded:  # "slower, much slower": the graded repeat says how much
                out = [it if _key(o) == key and not o.graded else o for o in out]
            continue
        keys.add(key)
        out.append(it)
    return out


def log_power(k: float) -> float:
    """How many "default changes" a multiplier is: log(k) / log(2)."""
    return math.log(k) / math.log(lx.DEFAULT_K)
