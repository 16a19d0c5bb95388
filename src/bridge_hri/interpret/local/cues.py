"""Which way: speed and force cues with their polarity, stages, and reference words."""

from __future__ import annotations

import re

from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt
from bridge_hri.interpret.local.intent import free


def polarity(prefix: str, suffix: str, sign: int, cue: str = "") -> int | None:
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
    if not comparative and described(prefix, cue, suffix):
        return -sign  # "still a bit slow", "kind of rough": what is wrong, not what to do
    if comparative and re.search(r"\bnot (?:too |that |so )?(?:much|a lot|way|far) $", prefix):
        return sign  # "not much slower, just a little": a small change, not the opposite
    plain = re.sub(r"\bso\s+$", "", prefix) if " " in cue.strip() else prefix
    if re.search(r"\b(?:you|it|this|that) (?:\w+ ){1,2}ever so\s*$", prefix):
        plain = prefix[:prefix.rindex("ever so")] + "so "  # "you come in ever so fast"
    if pt.NEG.search(pre) or lx.complaint_before(plain, strict=comparative) or re.search(
            r"\b(?:do not|does not|no|not) (?:need|have|want) (?:you )?to (?:\w+ ){1,5}"
            r"(?:that|so|as|too|quite so) $", prefix):
        # ("you don't need to scrape the bowl that hard": past the five-word window)
        flip = not flip  # (not "so lean on it a bit more": "so" before a verb is "therefore")
    if comparative and re.search(r"\b(?:you are|you have been|it is|this is|that is|you are going"
                                 r"|you are moving|you are being)(?: (?:even|much|way|a lot|far"
                                 r"|still))? $", prefix) and re.match(
            r"\s*than (?:a|an|my|the|your|some|any|old|molasses|treacle|mud)\b",
            suffix):
        return -sign  # "you're slower than a week of Sundays": a description, not a request
    if re.match(r"\s*than (?:i would like|i like|i want|i need|i can (?:take|stand|bear|manage)"
                r"|is necessary|necessary|is needed|needed|i am used to|i would want|it should be"
                r"|it needs to be)\b", suffix):
        return -sign  # "you're scrubbing it harder than I'd like": too hard
    if re.search(r"\bless\s+$", prefix) or re.search(r"\bless (?:a bit |so )?$", pre):
        flip = not flip
    elif not comparative and re.match(r"\s*(?:(?:on|onto|against|into|at) )?(?:(?:the|my|your) "
                                      r"\w+ )?(?:(?:a bit|a little|a lot|much|slightly|a tad"
                                      r"|a touch|just) )?less\b", suffix):
        flip = not flip  # "press the spoon against my lip a bit less"
    return -sign if flip else sign


_BASE_ADJ = re.compile(r"slow|fast|quick|hard|rough|firm|strong|heavy|soft|gentle|light|weak")
_STATED = (r"(?:you|it) (?!(?:can|could|should|would|will|must|may|might|need|do|did|are|is"
           r"|have to|better)\b)")  # "you come down ...": said of what it does, not asked
_GRADE = (r"a bit|a little|kind of|kinda|sort of|sorta|rather|quite|pretty|very|really|somewhat"
          r"|slightly|a tad|a touch|way|all|just|is all|is just|is")
_GRADES_ON = r" (?:(?:a little bit|" + _GRADE + r") )+$"  # (after what it does: "a little bit")
_GRADED_TAIL = re.compile(r"(?:^|\b(?:still|but|now|yet|and|okay|hmm|um|it|this|that))"
                          r" (?:(?:" + _GRADE + r") )+$"
                          # "it's scratching a little bit hard": what it does, and how
                          r"|\b(?:it|this|that|you) (?:is|are) (?!going to\b)\w+ing" + _GRADES_ON
                          # "you come down onto my hand a bit quick": how it is done, said of it
                          + r"|^ ?" + _STATED + r"(?:\w+ ){0,5}\w+" + _GRADES_ON)
_VERB = re.compile(r"\b(?:go|move|be|press|scratch|wipe|take|keep|stay|make|do|get|push|rub"
                   r"|scrub|feed|dust|clean|wash)\b")


def described(prefix: str, cue: str, suffix: str = "") -> bool:
    """A bare adjective after a grade and no verb describes the motion ("still a bit slow")."""
    pre = prefix if prefix.endswith(" ") or not prefix else prefix + " "
    if _BASE_ADJ.fullmatch(cue) and re.fullmatch(r"\s*bit\s*", prefix) \
            and not _REQUEST.search(suffix):
        return True  # "bit rough, that"
    return bool(_BASE_ADJ.fullmatch(cue) and _GRADED_TAIL.search(" " + pre)
                and (not _VERB.search(prefix) or re.match(r"\s*" + _STATED, prefix))
                and not _REQUEST.search(prefix + " " + suffix))


_REQUEST = re.compile(r"\b(?:please|could|can|would|will|should|try|want|like|need)\b")


def eased_apart(clause: str, found: list[tuple[str, int, int, int, bool]], at: int,
                speed_talk: list[re.Match[str]] | None = None) -> bool:
    """"slow down, and ease off round the ankle": every speed word belongs to a speed cue said
    before, and a conjunction stands between: the easing is a second change (of force)."""
    if speed_talk is None:
        speed_talk = list(pt.SPEED_TALK.finditer(clause))
    vel = [f for f in found if f[0] == "velocity" and f[3] <= at]
    return bool(vel) and all(any(v[2] <= t.start() < v[3] for v in vel) for t in speed_talk) \
        and all(t.start() < at for t in speed_talk) \
        and re.search(r"\b(?:and|but|also|plus|then)\b", clause[vel[-1][3]:at]) is not None


def find_cues(clause: str, used: list[tuple[int, int]]) -> list[tuple[str, int, int, int, bool]]:
    """(quantity, sign, start, end, is_noun) for velocity/force cues, longest patterns first."""
    found: list[tuple[str, int, int, int, bool]] = []
    speed_talk = [m for m in pt.SPEED_TALK.finditer(clause) if free(m.span(), used)]
    for quantity, table in (("velocity", pt.VEL), ("force", pt.FOR)):
        for rx, sign in table:
            for m in rx.finditer(clause):
                if free(m.span(), used):
                    used.append(m.span())
                    q = quantity
                    if q == "force" and speed_talk and pt.AMBIGUOUS.fullmatch(m.group(0)) \
                            and not pt.FORCE_TALK.search(clause) \
                            and not eased_apart(clause, found, m.start(), speed_talk):
                        q = "velocity"  # "take it easier on the pace": the speed, not force
                        used.extend(t.span() for t in speed_talk if free(t.span(), used))
                        if any(f[0] == "velocity" for f in found):
                            continue
                    found.append((q, sign, m.start(), m.end(), False))
    for m in pt.NOUN.finditer(clause):
        if not free(m.span(), used):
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


_SOMEONE_ELSES = re.compile(r"\b(?:i|we) (?:have got|got|have|am expecting|are expecting)"
                            r" (?:a |an |some |my |our |the |people |visitors )?(?:\w+ )?\w+ $")


_LEAVING = re.compile(r"(?:pull|come|move|draw|back|ease|lift|go|get)\w* (?:away|off)\b")


def find_stage(clause: str, used: list[tuple[int, int]]
               ) -> tuple[str | None, tuple[int, int] | None]:
    """The first stage phrase in ``clause`` not inside a used span, and its span."""
    arrival = pt.ARRIVAL.search(clause)
    for name, rx in pt.STAGES:
        m = rx.search(clause)
        if m and arrival is not None and arrival.start() <= m.start() < arrival.end():
            continue  # "when you get to my mouth" is at the mouth, not on the way there
        if m and _SOMEONE_ELSES.search(clause, 0, m.start()):
            continue  # "I've got a class coming in at two": someone else's coming and going
        if m and free(m.span(), used):
            wider = [(n, w) for n, r in pt.STAGES if n != name and (w := r.search(clause))
                     and w.start() <= m.start() and w.end() >= m.end()
                     and w.end() - w.start() > m.end() - m.start() and free(w.span(), used)]
            if wider:  # "the first time you come in": the whole phrase, not its "come in"
                name, m = wider[0]
            used.append(m.span())
            used.extend(o.span() for o in dict(pt.STAGES)[name].finditer(clause)
                        if o.span() != m.span() and free(o.span(), used)
                        and _LEAVING.match(o.group(0)))
            # ("once you've finished, back off nice and quick": the leaving, said twice)
            return name, m.span()
    return None, None


_FIRST = re.compile(r"\b(?:at|in) the (?:very )?(?:start|beginning)\b|\bat first\b"
                    r"|\bthe (?:very )?(?:first|opening) (?:pass|stroke|wipe|go|round|sweep"
                    r"|scratch|row|run|lap|swipe)\b"
                    r"|\bto begin with\b"
                    r"|\b(?:you )?first (?:come|go|move|head|get|approach|bring|reach)\b"
                    r"|\bthe first time\b"
                    r"|\b(?:first|initial) (?:retreat|return|exit|pull back|pullback|withdrawal"
                    r"|approach|way back|way in|way out)\b")
_LAST = re.compile(r"\bat the (?:very )?end\b|\bthe (?:last|final) time\b"
                   r"|\bback to (?:your|the) (?:spot|place|corner|base|home|dock|start|parking spot"
                   r"|rest position|starting point|start position)\b"
                   r"|\b(?:the )?(?:last|final) (?:bite|spoonful|mouthful|wipe|stroke|pass"
                   r"|scratch|row|one|round|go|sweep|run|lap|swipe)\b"
                   r"|\b(?:you )?(?:finally|last) (?:leave|go|move|head|come|pull)\b"
                   r"|\b(?:when|once|after) (?:you are|you have|you) (?:all )?(?:done|finished)\b"
                   r"|\bback to where you (?:started|began|came from)\b"
                   r"|\b(?:last|final) (?:retreat|retract|return|exit|pull back|pullback|withdrawal"
                   r"|approach|way back|way in|way out)\b")


def first_or_last(clause: str, stage: str, wps: tuple[int, ...], lead: tuple[int, ...] = ()
                  ) -> tuple[int, ...]:
    """"at the start, when you first come over": only the first run of a repeated stage.

    ``lead`` is the task's lead-in: when it comes before the first approach (feeding goes to the
    bowl before it comes to the mouth), "when you first come in" is the lead-in.
    """
    if stage in ("start", "end") or not wps:
        return wps
    if stage == "approach" and lead and lead[-1] < wps[0] and _FIRST.search(clause):
        return lead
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


def has_cue(clause: str) -> bool:
    """True when ``clause`` holds a speed or force word (or a quantity noun)."""
    return any(rx.search(clause) for rx, _ in (*pt.VEL, *pt.FOR)) or bool(pt.NOUN.search(clause))


# words that may follow "more" / "less" when it refers to the last change
_AFTER_MORE = frozenset("""
please than of again now then still and but so on at near around there here for with to like in
by this that it time times yet too if when as overall everywhere is would could you i or okay the
my your a thanks thank just even much way one
""".split())  # noqa: SIM905


def reference_word(rx: re.Pattern[str], text: str) -> bool:
    """A reference ("more", "reduce it"), not "more" of some thing ("buy more bananas")."""
    for m in rx.finditer(text):
        before = text[:m.start()]
        if m.group(0) == "again" and len(before.split()) > 3 and not re.search(
                r"\b(?:do|did|it|that|this|same|more|go|once|yes|please|and|then)\W*$", before):
            continue  # "there's a robin on the fence again": news, not "do it again"
        nxt = text[m.end():].split(maxsplit=1)
        word = nxt[0].strip(",") if nxt else ""
        if not word or "," in text[m.end():m.end() + 2] or word in _AFTER_MORE \
                or word in lx.QUANTITY_NOUNS or not m.group(0).endswith(("more", "less")):
            return True
    return False


CUE_WORD = {"velocity": {1: "faster", -1: "slower"}, "force": {1: "harder", -1: "gentler"}}
