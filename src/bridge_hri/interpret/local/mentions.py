"""Where: body parts and scene objects named in a clause, and words for things not there."""

from __future__ import annotations

import re

from bridge_hri.interpret.local import lexicon as lx
from bridge_hri.interpret.local import patterns as pt
from bridge_hri.interpret.local.cues import find_cues
from bridge_hri.interpret.local.intent import Mention, Parse
from bridge_hri.interpret.local.normalize import (
    COMMON_ENGLISH,
    FUNCTION_WORDS,
    phonetic,
    similarity,
)
from bridge_hri.interpret.local.scope import MATERIALS, SceneInfo, is_body
from bridge_hri.landmarks import GROUPS, part_of, split_side

_PLACE_PREP = re.compile(r"\b(?:near|around|round|by|next to|close to|closer to|away from|from"
                         r"|toward|towards|on|over|at|beside|along|past|pass|passing"
                         r"|(?:get|gets|come|comes) (?:up |over |round )?to|reach|reaches"
                         r"|arrive at)"
                         r" (?:the|my|your|that|this) ([a-z]+)")  # ("when you get to the sink")
# "be gentle with the guitar amp" in an object scene: a thing (not "with the pulling")
_CAREFUL_WITH = re.compile(r"\b(?:gentle|gentler|careful|easy|easier|softer|rough|lighter) with"
                           r" (?:the|that|this) ([a-z]+(?<!ing))\b")
# "give the trolley handles a good hard scrub": the thing to work on, when said with a change
_GIVEN = re.compile(r"\bgive (?:the|that|this|my|your) ([a-z]+)")
_PART_PREP = re.compile(r"\b(?:back|top|side|front|base|bottom|nape) of (?:the|my|your) ([a-z]+)")
# "the bottom of my back" is the lower back, "the top of my arm" the upper arm
_END_OF = re.compile(r"\b(?:the )?(bottom|base|small|top|lower part|upper part)"
                     r" of (?:my|the|your) $")
_END_NAMES = {"bottom": "lower", "base": "lower", "small": "lower", "lower part": "lower",
              "top": "upper", "upper part": "upper"}
# how a place is ("the raw bit", "the tender spot"): not the name of a place
_CONDITIONS = frozenset("""
raw sore tender bony sensitive painful itchy red swollen bruised grazed broken healing dry wet
hairy ticklish numb stiff tight achy scabby weepy inflamed delicate fragile thin bad injured
hurting sticky rough scarred damp
""".split())  # noqa: SIM905
_NOT_PLACES = frozenset("""
dust dirt grime muck mess fluff gunk stains stain marks smears smudges
end start beginning way top bottom middle moment time same rest edge side corner area spot place
front left right back first last whole other start finish next part table counter shelf motion
lower upper top bottom middle second third big small little far near same
trajectory path task speed pressure force pace job thing one cloth washcloth rag towel sponge
spoon fork brush tool scratcher tray food robot gripper skin it way surface account behalf own
mind word life turn fault goodness heart daughter son grandson granddaughter husband wife
friend friends nurse doctor carer mum mother dad father sister brother family neighbour children
kids grandchildren niece nephew aunt uncle partner stroke strokes pass passes wipe wipes
sweep sweeps scrub rub morning afternoon evening night weekend week day minute moment while corner
trip journey ride run lap round return approach retreat descent exit very hairdresser hairdressers
dentist doctors surgery shops shop clinic chemist pharmacy church pub market bank library
old poor bad good dodgy gammy weak tired aching achy painful injured swollen bruised stiff tender
rate minute second moment
bony fleshy bones bone pressing pushing scrubbing rubbing wiping scratching brushing dusting
contact stitches stitch stitching sutures incision wound wounds itch itches
""".split())  # noqa: SIM905


_LOCATOR = re.compile(r" (?:on|of|in) (?:this|that|my|the|your) (?:left |right )?")
# a side said alone, after a sided place: "softer on the left one"
_OTHER_SIDE = re.compile(r"\b(?:on|at|near|around|by|for|to) (?:the|my|your) (left|right)"
                         r"(?: one| side)?(?= *$| please| too| as well| though| instead|,)")
# a side said with "one" and no place ("on the left one, a bit faster" washing both hands)
_SIDE_ONE = re.compile(r"\b(?:on|at|near|around|by|for|to|with|do) (?:the|my|your|that)"
                       r" (left|right) (?:one|side)\b")
_HEAD_VERB = re.compile(r" (?:back|off|over|home|out|away|for|to|toward|towards|in|on|straight"
                        r"|across|along)\b")


# what the robot holds; a scene name that starts with one ("iron rest") is not named by it alone
_TOOLS = frozenset("""
iron cloth spoon brush sponge towel rag scratcher razor comb duster mop wipe hose squeegee pad
""".split())  # noqa: SIM905


_END_WORDS = {"lower": ("lower", "small", "bottom", "base"), "upper": ("upper", "top", "crown")}


def _covers_most(info: SceneInfo, group: str) -> bool:
    """True when at least half the places worked on are in ``group`` (washing the back)."""
    inside = [n for n in info.person
              if split_side(n)[1] == group or split_side(n)[1] in GROUPS[group]
              or lx.BODY_WORDS.get(split_side(n)[1].split()[-1], "") == group]
    return 2 * len(inside) >= len(info.person)


def _named_part(info: SceneInfo, head: str, word: str, side: str | None) -> tuple[str, ...]:
    """Landmarks named "<head> of the <word>" ("ball of the left foot"), on ``side`` if said."""
    want = {f"{head} of {w}" for w in (word, word.rstrip("s"), lx.BODY_WORDS.get(word, word))}
    hits = [n for n in info.landmarks.names
            if re.sub(r"\b(?:the|my|your) ", "", split_side(n)[1]) in want]
    sided = [n for n in hits if side is None or split_side(n)[0] == side]
    return tuple(sided or hits)


def _part_called(info: SceneInfo, head: str) -> tuple[str, ...]:
    """Body landmarks named "<head> of the ..." ("the top" for the "top of the head")."""
    named = tuple(n for n in info.person if re.match(rf"{head} of\b", split_side(n)[1]))
    if not named and head == "top":  # "quicker on top" brushing the head: the crown
        named = tuple(n for n in info.landmarks.names if split_side(n)[1] == "crown")
    return named


def _end_part(info: SceneInfo, end: str, base: str) -> tuple[str, ...]:
    """The landmark at one end of a part: "lower back", "small of back", "top of arm"."""
    exact = info.body_part(f"{end} {base}", None)
    if exact:
        return tuple(exact)
    return tuple(n for n in info.person if part_of(split_side(n)[1]) == base
                 and any(w in n.split() for w in _END_WORDS[end]))


def _sounds_like(word: str, info: SceneInfo) -> tuple[str, ...]:
    """The scene's body landmarks a word not in the scene was probably heard for ("press harder
    on my chin" washing a shin, "not so hard on my need" at the knee), or ()."""
    key = phonetic(word)
    best: tuple[float, tuple[str, ...]] = (0.0, ())
    for name in info.person:
        whole = split_side(name)[1]
        for base in dict.fromkeys((whole, part_of(whole))):  # "lower back", and its "back"
            k = phonetic(base)
            sim = similarity(word, base)
            if (k == key or ((key.startswith(k) or k.startswith(key)) and sim >= 0.5)) \
                    and sim > best[0] and word[0] in (base[0], "c", "k", "s", "n"):
                best = (sim, tuple(n for n in info.person
                                   if base in (split_side(n)[1], part_of(split_side(n)[1]))))
    return best[1]


def _add(out: list[Mention], parse: Parse, span: tuple[int, int], names: tuple[str, ...],
         word: str) -> None:
    """Record a mention of landmarks ``names``, said as ``word``."""
    out.append(Mention(span[0], span[1], names, word))
    parse.mentioned.append(word)
    parse.mentioned_names.extend(n for n in names if n not in parse.mentioned_names)


def clipped(word: str, info: SceneInfo) -> str:
    """The scene's word that ``word`` is a clipping of ("defib": the defibrillator), else it."""
    if len(word) < 4 or word in info.objects or word in FUNCTION_WORDS or not info.objects \
            or word in COMMON_ENGLISH or word in lx.BODY_WORDS:
        return word  # ("press" is a word of its own, not the pressure cuff clipped)
    longer = [w for w in info.objects if len(w) >= len(word) + 3 and w.startswith(word)]
    base = min(longer, key=len, default=word)  # (the plurals of one word are that word)
    return base if longer and all(w.startswith(base) for w in longer) else word


def _compound_head(after: str, info: SceneInfo) -> str:
    """The words after a word that is no place of its own ("heart") that make it part of a
    thing's name ("heart rate strap"), when that thing is not in the scene; else ""."""
    words = re.findall(r"[a-z]+", after[:40])
    got: list[str] = []
    for w in words[:2]:
        if w in FUNCTION_WORDS or w in _GENERIC or w in _CONDITIONS or w.endswith("ly") \
                or w not in COMMON_ENGLISH or w in info.objects or w in info.surface \
                or find_cues(w, []) or pt.GLOBAL.fullmatch(w):
            break
        got.append(w)
    rest = words[len(got):]
    if not got or any(w in _VERBS for w in got) or (rest and rest[0] not in _ENDERS):
        return ""
    return " ".join(got)


_ENDERS = frozenset((  # what may follow a thing's name ("round the heart rate strap, please")
    "please", "too", "as", "when", "while", "again", "now", "then", "thanks", "and", "but", "so",
    "because", "if", "for", "with", "on", "in", "at", "by", "near", "round", "around", "over",
    "there", "here", "whilst", "once", "before", "after", "or",
))
_VERBS = frozenset((  # a request said next ("over the counter, take it slower")
    "take", "go", "move", "be", "press", "keep", "slow", "make", "get", "come", "do", "give",
    "put", "let", "try", "stay", "stop", "speed", "ease", "push", "wipe", "clean", "dust",
))
# words of _NOT_PLACES that say which or how ("the whole counter"), not a thing's first word
_MODIFIERS = frozenset((
    "whole", "entire", "same", "other", "left", "right", "top", "bottom", "front", "back",
    "middle", "lower", "upper", "first", "last", "next", "second", "third", "big", "small",
    "little", "far", "near", "old", "poor", "bad", "good", "dodgy", "gammy", "weak", "tired",
    "aching", "achy", "painful", "injured", "swollen", "bruised", "stiff", "tender", "very", "own",
    "rest", "side", "edge", "corner", "end", "start", "finish", "area", "spot", "place", "part",
))
# a place said of another ("the heart bit", "the middle part"): no name of a thing
_GENERIC = frozenset((
    "bit", "bits", "part", "parts", "one", "ones", "side", "sides", "edge", "edges", "end",
    "ends", "area", "spot", "place", "way", "time", "moment", "thing", "things", "top", "bottom",
    "middle", "corner", "same", "rest",
))


def find_mentions(clause: str, info: SceneInfo, parse: Parse) -> list[Mention]:
    out: list[Mention] = []
    taken: list[tuple[int, int]] = []
    careful = _CAREFUL_WITH.finditer(clause) if info.objects and not info.person else ()
    given = _GIVEN.finditer(clause) if find_cues(clause, []) else ()
    for m in (*_PLACE_PREP.finditer(clause), *_PART_PREP.finditer(clause), *careful, *given):
        w = clipped(m.group(1), info)
        s1, e1 = m.span(1)
        while info.objects and not info.person and w in _ADJECTIVES and w not in info.objects \
                and (nx := re.match(r" ([a-z]+)", clause[e1:])):
            e1 += nx.end()  # "near the little wooden cross": the cross
            s1, w = e1 - len(nx.group(1)), clipped(nx.group(1), info)
        if w in lx.BODY_WORDS or w in info.objects or (len(w) < 3 and w not in ("tv", "pc")) \
                or w in info.surface \
                or (w in MATERIALS and bool(info.objects)):
            continue
        if w == "wall" and info.wall_is_forward() and re.search(
                r"(?:towards?|nearer|closer to|up to|over to) the $", clause[:s1]):
            continue  # "towards the wall" on a worktop: the far side (the frame's forward)
        heard = _sounds_like(w, info) if not info.objects else ()
        if w in FUNCTION_WORDS and not heard:
            continue  # "away from the for to frame": a word the recogniser broke up
        if w in ("top", "front", "side", "bottom", "base", "crown") and (
                called := _part_called(info, w)) and not re.match(r" of\b", clause[e1:]):
            _add(out, parse, (s1, e1), called, split_side(called[0])[1])
            taken.append((s1, e1))  # "slower over the top": the top of the head
            continue
        if w in _CONDITIONS and re.match(r" (?:bit|bits|part|parts|spot|spots|patch|area|place)\b",
                                         clause[e1:]):
            continue  # "on the raw bit": the sore place itself, said by how it is, not a name
        if w in _NOT_PLACES and w not in _MODIFIERS and w not in lx.QUANTITY_NOUNS \
                and info.objects and not info.person \
                and (head := _compound_head(clause[e1:], info)):
            # "round the heart rate strap": a thing named in several words, not "the heart"
            parse.missing.append(f"the {w} {head}")
            out.append(Mention(s1, e1, (), w))
            taken.append((s1, e1))
            continue
        if w in _NOT_PLACES and not (heard and clause[s1 - 3:s1] == "my "):
            continue  # (but "on my next" is heard for "on my neck" where a neck is worked on)
        after = clause[e1:].split(maxsplit=1)
        if after and after[0] in info.objects:
            continue  # a modifier of a name said next ("the desk lamp")
        if re.match(r" (?:bit|part|side|end|top|edge|area|spot|patch) of\b", clause[e1:]) \
                or (re.match(r" of (?:the|my|your|that|this) ", clause[e1:])
                    and w in ("base", "foot", "bottom", "rim", "lip", "underside", "corner", "tip",
                              "front", "inside", "outside", "ball", "pad", "crease", "point")):
            continue  # "on the bony bit of my elbow", "round the base of the lamp": said after
        if heard:
            _add(out, parse, (s1, e1), heard, split_side(heard[0])[1])
        elif pt.PURPOSE.search(clause, 0, s1) is not None:
            continue  # "go slowly so you don't drip on the floor": what the change is for
        else:
            parse.missing.append(w if not info.objects else f"the {w}")
            out.append(Mention(s1, e1, (), w))
        taken.append((s1, e1))
    for m in pt.BODY.finditer(clause):
        side, word = m.group(1), m.group(2)
        if word == "back" and info.objects and not info.person:
            continue  # "right into the back by the tiles": the far side of the surface
        if word in ("leg", "legs") and (re.match(r" from\b", clause[m.end():]) or re.search(
                r"\b(?:return|homeward|outward|first|last|final|next|other|way back|second"
                r"|return to (?:the )?\w+) $",
                clause[:m.start()])) and not info.body_part("leg", None):
            continue  # "the return leg": a part of the trip, not a leg
        if word == "back" and not side and "back" in info.frame_dirs \
                and not info.body_part("back", None) and re.search(
                    r"\b(?:towards?|round|round to|over to|to|more to) (?:my|the|your) $",
                    clause[:m.start()]):
            continue  # "round towards my back" drying a side: the frame's back, not a place
        if not side and word in info.objects and not info.person:
            continue  # "the arm of the bench" in an object scene: the armrest, not a body
        if word == "face" and re.search(r"\b(?:pull|mak)\w* (?:a|such a|that|this|funny) $",
                                        clause[:m.start()]):
            continue  # "he's pulling a face": how he looks, not his face
        if word == "arm" and not side and re.search(
                r"\b(?:whip|whisk|swing|pull|take|move|bring|draw|lift|snatch|yank|zip|get)\w*"
                r" (?:the|your) $", clause[:m.start()]) and re.match(
                    r" (?:away|back|off|out|clear|up|in)\b", clause[m.end():]):
            continue  # "whip the arm away": the robot's own arm, how it leaves
        if not info.person and info.objects and re.match(r" of (?:the|that|this|your|my) ",
                                                         clause[m.end():]):
            continue  # "round the foot of the microscope": a part of the thing named next
        if word == "skin" or (word == "back" and not (
                re.search(r"\b(?:my|your|his|her|the|whole|entire)\s+$", clause[:m.start()])
                and not re.match(r" (?:of|to|toward|towards|up|down|off|away|out|in|there"
                                 r"|here|a bit|a little)\b", clause[m.end():]))):
            continue  # "back" is a direction (but "my back" is the back); the skin is everywhere
        if word == "head" and not side and _HEAD_VERB.match(clause, m.end()) and not \
                re.search(r"\b(?:my|your|the|his|her|their|of)\s+$", clause[:m.start()]):
            continue  # "head back quicker": the verb, not the head
        if any(a <= m.start(2) < b for a, b in taken):
            continue
        if not side and word in info.objects and any(
                re.search(r"\b" + re.escape(n.lower()) + r"\b", clause)
                for n in info.objects[word]):
            continue  # "the hand cream": the object's name, not the person's hand
        if word in ("arm", "arms", "hand", "hands", "fingers", "finger") and not side \
                and clause[:m.start()].endswith("your "):
            continue  # "your arm is too fast": the robot's arm, not a place on the person
        base = lx.BODY_WORDS[word]
        of = re.search(r"\b([a-z]+) of (?:my|the|your) $", clause[:m.start()])
        part = _named_part(info, of.group(1), word, side) if of else ()
        if of and part:  # "the ball of my foot": that landmark, not the whole foot
            _add(out, parse, (of.start(), m.end()), part, f"{of.group(1)} of {word}")
            taken.append((of.start(), m.end()))
            continue
        end = _END_OF.search(clause[:m.start()])
        if end and not side and (part := _end_part(info, _END_NAMES[end.group(1)], base)):
            _add(out, parse, m.span(), part, f"{_END_NAMES[end.group(1)]} {word}")
            taken.append((m.start(), m.end()))
            continue
        lit = info.body_part(word, side) if word != base and word not in GROUPS else []
        if not lit and word != base and not side:  # "the crown": the "crown of head"
            lit = [n for n in info.landmarks.names if is_body(n)
                   and re.search(rf"\b{re.escape(word)}\b", n)]
        if not lit and " " in word and word.endswith("s"):  # "the big toes": each big toe
            lit = [n for sd in ((side,) if side else ("left", "right"))
                   for n in info.landmarks.resolve(word[:-1], sd)]
        if word in ("arm", "arms") and re.search(r"\bunder(?:neath)? (?:my|the|your) $",
                                                   clause[:m.start()]):
            lit = info.body_part("armpit", side)  # "under my arm": the armpit, if it is one
        if not side and not lit and (word in info.task or base in info.task) and base in GROUPS \
                and len(info.person) > 1 and _covers_most(info, base):
            continue  # "scrub my back harder" washing the back: the whole task, not one place
            # (a group word, "back", "leg", not "knee"; "over my head" pulling a jumper over
            # the head onto the chest and waist is the head)
        names = tuple(lit or info.body_part(base, side))  # "thumb": the thumb, if it is one
        if not side and not lit and (word in (f"{base}s", f"{base}es") or base in ("head", "face")
                                     or (base, word) in (("foot", "feet"), ("tooth", "teeth"))):
            pair = [*info.body_part(base, "left"), *info.body_part(base, "right")]
            if {split_side(n)[0] for n in pair if n in info.visited} >= {"left", "right"}:
                names = tuple(dict.fromkeys(pair))  # "in my ears" fitting one aid in each: both
                # of them; "my head" going to each ear: the whole head
        called = ()
        if not names and not side and not re.match(r" of\b", clause[m.end():]):
            names = called = _part_called(info, word)  # "at the back": the back of the head
        if not side and not lit and (word in info.task or base in info.task) and not any(
                word in split_side(n)[1] or base in split_side(n)[1] for n in names):
            continue  # "whizzing across my chest" on a chest wipe: the whole task (not the
            # breastbone it has as a landmark)
        if names and base in GROUPS and len(info.person) > 1 and set(info.person) <= set(names):
            continue  # "on my arm" while washing the arm: every place worked on, i.e. global
        shown = f"{side} {word}" if side and side != "other" else word
        if called:
            shown = split_side(called[0])[1]
        if names:
            _add(out, parse, m.span(), names, shown)
        elif heard := _sounds_like(word, info):
            _add(out, parse, m.span(), heard, split_side(heard[0])[1])
        elif re.match(r" of (?:my|the|your|his|her) ", clause[m.end():]):
            continue  # "the tip of my big toe": the place said next
        else:
            parse.missing.append(shown)
            out.append(Mention(m.start(), m.end(), (), shown))
        taken.append((m.start(), m.end()))
    out = [mm for j, mm in enumerate(out) if not (
        j and mm.names and lx.BODY_WORDS.get(mm.word.split()[-1], "") in GROUPS
        and out[j - 1].names and _LOCATOR.fullmatch(clause, out[j - 1].end, mm.start))]
    # ("the fingertips on this right hand": the hand says where the fingertips are)
    said = [n for n in parse.mentioned_names if split_side(n)[0] in ("left", "right")]
    if said and not info.objects:
        for m in _OTHER_SIDE.finditer(clause):
            if any(a <= m.start(1) < b for a, b in taken):
                continue
            base = split_side(said[-1])[1]  # "harder on the right shoulder, softer on the left"
            names = tuple(info.body_part(base, m.group(1)))
            both_said = {split_side(n)[0] for n in said} >= {"left", "right"}
            if names and (names != (said[-1],) or both_said):
                # ("my fingers on the left": the left one of the places said, not both)
                both = [mm for mm in out if set(names) < set(mm.names) and {
                    split_side(n)[0] for n in mm.names} >= {"left", "right"}]
                out = [mm for mm in out if mm not in both]
                dropped = {n for mm in both for n in mm.names} - set(names)
                parse.mentioned_names[:] = [n for n in parse.mentioned_names if n not in dropped]
                _add(out, parse, m.span(1), names, f"{m.group(1)} {base}")
                taken.append(m.span(1))
    elif not said and not info.objects and not out:
        for m in _SIDE_ONE.finditer(clause):
            names = tuple(n for n in info.person if split_side(n)[0] == m.group(1))
            if names and len(names) < len(info.person):
                bases = {split_side(n)[1] for n in names}
                shown = f"{m.group(1)} {next(iter(bases))}" if len(bases) == 1 else \
                    f"{m.group(1)} side"
                _add(out, parse, m.span(1), names, shown)
                taken.append(m.span(1))
    if info.objects:
        for m in re.finditer(r"[a-z0-9]+", clause):
            w = clipped(m.group(0), info)
            prev_word = clause[:m.start()].split()[-1:]
            if w in FUNCTION_WORDS and not (prev_word and (
                    prev_word[0] in ("the", "a", "an", "that", "this", "my", "your", "of")
                    or prev_word[0] in info.objects)):
                continue  # "can you go faster": a modal, not the biscuit tin's "can"
            if w in info.objects and not any(a <= m.start() < b for a, b in taken):
                # group adjacent words of one multi-word name ("coffee mug")
                if out and out[-1].end >= m.start() - 1 and set(out[-1].names) & set(
                        info.objects[w]):
                    prev = out[-1]
                    out[-1] = Mention(prev.start, m.end(), tuple(
                        n for n in prev.names if n in info.objects[w]), f"{prev.word} {w}")
                    continue
                onames = info.objects[w]
                prv = clause[:m.start()].split()[-1:]
                bigram = tuple(n for n in onames if prv and f"{prv[0]} {w}" in n.lower())
                if bigram and len(bigram) < len(onames):
                    onames = bigram  # "the door handle", not the freezer drawer's handle
                nxt = clause[m.end():].split(maxsplit=1)
                whole = [n for n in onames if nxt and f"{w} {nxt[0]}" in n.lower()]
                heads = {n.lower().split()[-1] for n in onames}
                if not whole and prv == ["a"] and w in _GRADE_NOUNS:
                    continue  # "ease off just a touch": how much, not the "touch screen"
                if not whole and w not in heads and (w in lx.SHIFT_DIRS or w in _TOOLS
                                                     or w in lx.QUANTITY_NOUNS):
                    continue  # "to the left" is not the "left cuff"; "the iron" is the tool;
                    # "halve your speed" is not the "speed buttons"
                if not whole and w not in heads and w in _STUFF and not re.search(
                        r"\b(?:near|by|around|round|next to|beside|past|at|from|to|toward|towards"
                        r"|over|on|off|of|avoid|miss|missing|mind)(?: the| that| this)? $",
                        clause[:m.start()]):
                    continue  # "you're smearing the oil about": the stuff, not the "oil can"
                two_back = clause[:m.start()].split()[-2:-1]
                if not whole and not bigram and w in heads and prv and two_back \
                        and two_back[0] in ("the", "that", "this", "my", "your") \
                        and len(prv[0]) >= 3 and prv[0] not in FUNCTION_WORDS \
                        and all(similarity(prv[0], ow) < 0.5 and prv[0][:2] != ow[:2]
                                for ow in info.object_words) \
                        and len({n for n in onames if n.lower().split()[-1] == w}) >= 2 \
                        and prv[0] not in _ADJECTIVES \
                        and prv[0] not in _WHICH and prv[0] not in info.surface \
                        and not prv[0].endswith(("ly", "er", "est")) \
                        and all(len(n.split()) > 1 for n in onames):
                    # "by the slush machine" where there are a popcorn and a card machine: some
                    # other machine, not both of those
                    parse.missing.append(f"the {prv[0]} {w}")
                    out.append(Mention(m.start() - len(prv[0]) - 1, m.end(), (), w))
                    continue
                if out and out[-1].end == m.start() - 1 and out[-1].names and not whole \
                        and not set(out[-1].names) & set(onames) and w in heads:
                    prev = out.pop()  # "the speaker bar": a bar, named after a speaker
                    out.append(Mention(prev.start, m.end(), onames, f"{prev.word} {w}"))
                    continue
                out.append(Mention(m.start(), m.end(), onames, w))
        for mm in out:
            if mm.names and mm.word not in parse.mentioned:
                parse.mentioned.append(mm.word)
                parse.mentioned_names.extend(n for n in mm.names if n not in parse.mentioned_names)
    return out


# words that say which thing, before its name ("the little wooden cross")
_ADJECTIVES = frozenset("""
little small big large tiny huge wooden metal plastic glass old new red blue green yellow black
white brown grey gray silver gold golden brass round square tall short long empty full dirty clean
pink orange purple shiny
""".split())  # noqa: SIM905
# words that say which one or where, not what kind ("the far slot", "the whole counter")
_WHICH = frozenset("""
whole entire same other first second third last next near far top bottom front back left right
middle side main inner outer upper lower centre center end corner edge usual nearest
""".split())  # noqa: SIM905
# stuff a thing is named after ("oil can", "hair dryer"), said on its own of the stuff itself
_STUFF = frozenset("""
oil hair water paint soap grease glue dust crumbs juice milk ink sauce wax chalk sand salt sugar
flour coffee tea polish cream gel lotion shampoo bleach spray
""".split())  # noqa: SIM905
_GRADE_NOUNS = frozenset(("touch", "tad", "bit", "hair", "notch", "fraction", "smidge", "shade",
                          "lot", "little", "wee"))


def own_scope(clause: str, info: SceneInfo) -> bool:
    """True when ``clause`` says where: a place, a stage, or "overall"."""
    return has_place(clause, info) or bool(pt.GLOBAL.search(clause)) or any(
        rx.search(clause) for _, rx in pt.STAGES)


def has_place(clause: str, info: SceneInfo) -> bool:
    """True when ``clause`` names a body part or one of the scene's objects."""
    if any(m.group(2) != "back" or re.search(r"\b(?:my|your|his|her|the|whole|lower|upper)\s+$",
                                             clause[:m.start()])
           for m in pt.BODY.finditer(clause)):
        return True  # ("go back slowly": a direction, not the back)
    return any(w in info.objects for w in clause.split())
