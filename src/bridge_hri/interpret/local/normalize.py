"""Text clean-up and speech-recognition repair before parsing.

Speech-to-text damages exactly the words that matter ("fast or" for "faster", "jen tell" for
"gentle", "risk" for "wrist"). Each unknown word, and each pair of words that may be one split
word, is compared with the domain vocabulary (the lexicon's words plus this scene's landmark
names) by edit distance (rapidfuzz, C++, well under a microsecond a pair; a pure-Python fallback
when it is absent) and by a small phonetic key
(a simplified metaphone written here, so no extra dependency). Words the parser knows are never
replaced, so a clean utterance comes through unchanged.
"""

from __future__ import annotations

import importlib
import importlib.resources
import re
from collections.abc import Container, Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from bridge_hri.interpret.local.lexicon import BODY_WORDS, body_word_pattern
from bridge_hri.interpret.stop import PET_NAMES

_Lev: Any  # rapidfuzz's C++ edit distance; a pure-Python fallback keeps the core dependency-free
try:
    _Lev = importlib.import_module("rapidfuzz.distance").Levenshtein
except ModuleNotFoundError:  # pragma: no cover - exercised only without rapidfuzz
    _Lev = None


def similarity(a: str, b: str) -> float:
    """1 - Levenshtein distance / longer length (rapidfuzz's normalized similarity)."""
    if _Lev is not None:
        return float(_Lev.normalized_similarity(a, b))
    if not a and not b:
        return 1.0
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
        prev = cur
    return 1.0 - prev[-1] / max(len(a), len(b))

_CONTRACTIONS = (
    # Scots and northern English forms ("dinnae press sae hard", "summat's not reyt wi' me
    # elbow"), before the apostrophes go
    (r"\b(?:dinnae|dinna)\b", "do not"), (r"\bdidnae\b", "did not"),
    (r"\b(?:cannae|canna)\b", "can not"), (r"\b(would|could|should|is|was|will|does)nae\b",
                                           r"\1 not"),
    (r"\bwisnae\b", "was not"), (r"\bintae\b", "into"), (r"\bontae\b", "onto"),
    (r"\bsae\b", "so"), (r"\bma(?= [a-z]{3,})", "my"), (r"\bye\b", "you"), (r"\byer\b", "your"),
    (r"\bwi'(?= )", "with"), (r"\bno'(?= )", "not"), (r"\bnae\b", "no"),
    (r"(?<= )a'(?=\W|$)", "all"),
    (r"(?<= )o'(?= )", "of"),  # "a bit more o' that"
    (r"\bsummat\b", "something"), (r"\bnowt\b", "nothing"), (r"\bowt\b", "anything"),
    (r"\b([a-z]{2,})in'(?=[^a-z]|$)", r"\1ing"),  # "bringin'", "rushin'": the g dropped
    (r"\baff\b", "off"), (r"\bower\b", "over"), (r"\btae\b", "to"), (r"\bmair\b", "more"),
    (r"\bthe noo\b", "now"), (r"\bgey\b", "very"), (r"\bmooth\b", "mouth"), (r"\bheid\b", "head"),
    (r"\b(?:go|gang|be|take it) canny\b", "go easy"),
    (r"\breyt\b", "right"), (r"\bnaw\b", "no"), (r"\bawfy\b", "very"),
    (r"\bgonnae\b", "going to"), (r"\bback t'(?=[a-z]{3,})", "back to the "),
    (r"\bt'(?=[a-z]{3,})", "the "), (r"\btha(?= (?:can|could|will|should|must|need|are|is)\b)",
                                    "you"),
    (r"\bt'other\b", "the other"), (r"\bcan't\b|\bcannot\b", "can not"),
    (r"\bwon't\b", "will not"), (r"\bain't\b", "is not"),
    (r"\bshan't\b", "shall not"), (r"n't\b", " not"), (r"'re\b", " are"), (r"'m\b", " am"),
    (r"\b(he|she|it|that|this|who|there|one)'s got\b", r"\1 has got"),  # not "he is got"
    (r"\b(it|that|this|there|what|he|she|who|where|how|here|something|everything|nothing"
     r"|someone|everyone|anything|one)'s\b", r"\1 is"), (r"'ll\b", " will"),
    (r"'d\b", " would"), (r"'ve\b", " have"),
    (r"\bits(?= (?:too|to|two|so|very|really|a bit|a little|way|much|quite|getting|going|not"
     r"|fine|good|perfect|great|okay|better|worse|still|just|kind of|hurting|painful))", "it is"),
    (r"'s(?= (?:sore|tender|itchy|sensitive|aching|achy|stiff|raw|bruised|numb|painful|hurting"
     r"|fragile|delicate|swollen|dry|wet|cold|dirty|clean|ticklish|rough|red|cracked|flaky)\b)",
     " is"),
    # "my hair's dripping": a verb, unlike "my daughter's wedding"
    (r"'s(?= (?!(?:thing|something|evening|morning|ceiling|building|wedding|ring|king|wing"
     r"|string|pudding|clothing|bedding|filling|painting|feeling|setting|ending|beginning"
     r"|meeting|training|hearing|cooking|washing|shopping|parking|dressing|icing|lining"
     r"|wiring|sibling|darling|during|nothing|anything|everything|stuffing|spring)\b)"
     r"[a-z]+ing\b)", " is"),
    (r"'s(?= (?:too|to|two|so|very|really|a bit|a little|not|fine|good|way|much|quite|perfect|great"
     r"|okay|ok|better|worse|off|wrong|weird|strange|still|just|kind of|getting|going"
     r"|right (?:at|by|on|in|next|up|against|over)|nearly|almost|at|by|near|close|in my|actually"
     r"|on my|over my|against))", " is"),
    (r"'s\b", ""), (r"\bgonna\b", "going to"),
    (r"\bwanna\b", "want to"), (r"\bgotta\b", "have to"), (r"\bya\b", "you"),
    (r"\bok\b|\bokay\b", "okay"),
)
_CONTRACTIONS_RE = tuple((re.compile(a), b) for a, b in _CONTRACTIONS)
_UNITS = {w: i for i, w in enumerate(
    ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
     "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen",
     "nineteen"])}
_TENS = {w: 10 * (i + 2) for i, w in enumerate(
    ["twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"])}
_NUMBER_WORDS = (r"(?:a |one )?hundred|(?:" + "|".join(_TENS) + r")(?: (?:" + "|".join(
    list(_UNITS)[1:10]) + r"))?|" + "|".join(sorted(_UNITS, key=len, reverse=True)))
_PERCENT_RE = re.compile(r"\b(" + _NUMBER_WORDS + r")\s+(?:percent|per cent)\b")


def number_value(words: str) -> int:
    """The number a phrase of number words says ("twenty five" -> 25, "a hundred" -> 100)."""
    if words.endswith("hundred"):
        return 100
    parts = words.split()
    if parts[0] in _TENS:
        return _TENS[parts[0]] + (_UNITS[parts[1]] if len(parts) > 1 else 0)
    return _UNITS[parts[0]]


# Words the parser reads (or that are too common to repair), never "corrected".
FUNCTION_WORDS = frozenset("""
a about above after again against all also am an and any are around as at away back be been
before being below between both but by can could did do does doing done down during each even
few for from further go going gone got had has have having he her here hers him his how i if in
into is it its just keep let like little lot make me more most much my near need no nor not now
of off on once only or other our out over own please quite really right same she should so some
still such than that the their them then there these they this those through to too toward
towards under until up very want was way we were what when where which while who why will with
would you your yours yes yeah okay thanks thank hello hi hey good great nice fine well sorry
feel feels felt like bit tiny slightly enough move moving moved get getting come coming stay
start end beginning way back left right forward ahead side other time times percent twice half
double triple number one two three four five ten twenty thirty fifty hundred robot doing think
know see look looks say said tell told day today happy sad sore tired love weather lunch
something anything nothing everything somewhere else can not will shall may might must
""".split())  # noqa: SIM905
# Common English words that sound like domain words but are not damage.
COMMON_WORDS = frozenset("""
onto into upon across along behind beside inside outside during without within around against
toward towards beneath underneath throughout everyone someone anyone people person thing things
today tomorrow yesterday morning evening night week weekend year music movie book books song
sing sang sung water food lunch dinner breakfast coffee tea cold hot warm nice pretty lovely
beautiful wonderful great awesome fine okay alright sure maybe perhaps probably actually really
just still already again always never sometimes often usually feeling feelings fell fill fall
hand hands bit bite bites risky rested resting rest's last least lost list lust light lights
night nights fight right bright might sight tight slight master mister faster's pastor poster
faster slower gentle gently harder softer words world work works worked working walk walked talk
talked talking watch watched watching wash washed washing wish wished wished cat dog dogs cats
daughter son sister brother wife husband mother father nurse doctor friend friends family home
house room door window table chair bed car drive drives driving driven run runs running ran eat
eating ate sleep sleeping slept tired hungry thirsty sore happy sad glad mad angry scared afraid
worried excited bored funny silly strange weird odd good bad better best worse worst wait rest big
waiting hold holding hang hanging help helping thank thanks please sorry excuse pardon pass
handed handle handy
""".split())  # noqa: SIM905
# Domain words a damaged word may be repaired to.
DOMAIN_WORDS = (
    "faster", "slower", "quicker", "gentler", "gentle", "gently", "softer", "softly", "harder",
    "firmer", "lighter", "lightly", "pressure", "force", "speed", "slow", "fast", "quick",
    "closer", "nearer", "further", "farther", "higher", "lower", "away", "stop", "undo",
    "wrist", "elbow", "shoulder", "forearm", "mouth", "arm", "hand", "knee", "ankle", "fingers",
    "slowly", "quickly", "strong", "stronger", "weaker", "hurry", "rough", "firm", "hard",
    "soft", "light", "pace", "forget", "again", "less", "more", "upper", "face", "chin",
    "near", "gentler", "slowly", "rougher", "pressing", "scratch", "wipe", "careful",
)
# Known damage that edit distance alone would not catch safely (homophones in this domain).
CONFUSIONS = {
    "risk": "wrist", "wrest": "wrist", "rist": "wrist", "wrists": "wrist", "rests": "wrist",
    "elbo": "elbow", "elboe": "elbow", "soldier": "shoulder", "solder": "shoulder",
    "boulder": "shoulder", "pleasure": "pressure", "pressur": "pressure", "presser": "pressure",
    "mouse": "mouth", "mouths": "mouth", "gentile": "gentle", "gentil": "gentle",
    "jentle": "gentle", "gentlier": "gentler", "genteel": "gentle", "softa": "softer",
    "farmer": "firmer", "former": "firmer", "fasta": "faster", "fastor": "faster",
    "slowa": "slower", "hardr": "harder", "forarm": "forearm", "fourarm": "forearm",
    "foreman": "forearm", "lighta": "lighter", "clothes": "closer", "closure": "closer",
    "sped": "speed", "spead": "speed", "un do": "undo",
    "quick her": "quicker", "slow her": "slower", "fast her": "faster", "hard her": "harder",
    "soft her": "softer", "light her": "lighter", "firm her": "firmer", "gentle her": "gentler",
    "fast or": "faster", "slow or": "slower", "hard or": "harder", "soft or": "softer",
    "press sure": "pressure", "el bow": "elbow", "elle bow": "elbow", "for word": "forward",
    "for ward": "forward", "four ward": "forward",
    "fore arm": "forearm", "four arm": "forearm", "for arm": "forearm", "jen tell": "gentle",
    "gent ler": "gentler", "jen tler": "gentler", "gentle or": "gentler", "shoulda": "shoulder",
    "shoal der": "shoulder", "mount": "mouth", "stap": "stop", "stob": "stop",
    "lite": "light", "lyte": "light", "liter": "lighter", "moor": "more",
    "preshure": "pressure", "presure": "pressure", "pressures": "pressure", "ruff": "rough",
    "press harbour": "press harder", "press harbor": "press harder",
}
# Real words that are damage only where a quantity noun goes ("too much precious on my elbow",
# not "the vase is precious").
CONTEXT_CONFUSIONS = {"precious": "pressure", "fresher": "pressure", "forced": "force",
                      "forces": "force", "speeds": "speed", "paced": "pace", "farmer": "firmer",
                      "former": "firmer", "faster's": "faster", "hire": "higher"}
_QUANTITY_LEAD = frozenset({"much", "more", "less", "the", "some", "of", "little", "bit", "any",
                            "no", "your", "that", "this", "lighter", "softer", "harder", "firmer",
                            "extra", "lower", "higher", "enough"})
_DETERMINERS = frozenset({"the", "my", "your", "this", "that", "those", "these", "near", "from",
                          "by", "around", "to", "of", "toward", "towards", "avoid"})
# words before an infinitive "to" (what follows is a verb, not a name)
_INFINITIVE_LEAD = frozenset({"need", "want", "have", "going", "trying", "try", "like", "used",
                              "got", "able", "ought", "supposed", "mean", "meant", "seem"})
# Second halves of a word the recogniser split in two ("fast or", "jen tell").
_FRAGMENTS = frozenset({"or", "er", "her", "a", "tell", "bow", "arm", "sure", "ler", "der",
                        "ter", "ther", "tle", "low", "ist", "ow"})


def _common_english() -> frozenset[str]:
    """The 15,000 most frequent English words (``data/common_en.txt``; see its header)."""
    text = importlib.resources.files(__package__).joinpath("data/common_en.txt").read_text()
    return frozenset(w for w in text.split() if not w.startswith("#") and w.isalpha())


# Frequent real words are what the person said, not damage: "later" is not "lighter", "shiny" is
# not "chin". They are repaired only by the known confusions, after "my" (a body word is
# expected), or to one of the scene's names where a name is expected ("the mog" -> "mug").
COMMON_ENGLISH = _common_english()
_BODY = frozenset(BODY_WORDS)
_BODY_ALT = body_word_pattern()  # every body word, longest first, as one alternation
# "on me elbow", "had me mouthful": said for "my"
_ME_MY = re.compile(r"\bme(?= (?:left |right |poor |sore |bad )?(?:mouthful|spoonful|dinner|tea|"
                    + _BODY_ALT + r")\b)")
# a carer speaking of the person: "her wrist", "his left elbow" are the person's, as "my" is
_THIRD_BODY = re.compile(r"\b(?:his|her|their)(?= (?:left |right |poor |sore |bad )?(?:"
                         + _BODY_ALT + r")\b)")
_BODY_KEYS: dict[str, str] = {}  # phonetic key -> body word (filled once phonetic() exists)
_SHORT_GRADES = ("bit", "tad", "lot")
# body words to try, the ones this domain talks about most first (ties go to them)


@dataclass(frozen=True)
class Normalized:
    """The cleaned utterance and how much repair it needed."""

    text: str  # lower case, contractions expanded, repaired; single spaces
    repairs: tuple[tuple[str, str], ...]  # (heard, read) for every repaired word or pair
    unknown: int  # words neither known nor repaired (a hint that the text is damaged)


@lru_cache(maxsize=8192)
def phonetic(word: str) -> str:
    """A small metaphone-like key: similar-sounding words share it ("gentle", "jentell")."""
    w = re.sub(r"[^a-z]", "", word.lower())
    if not w:
        return ""
    w = re.sub(r"(?<=[aeiou])ss?(?=u[rae])", "x", w)  # "pressure" ~ "presher", "pleasure"
    w = re.sub(r"(?<=o)ugh$", "f", w)  # "cough" ~ "cuff", "rough" ~ "ruff"
    for a, b in (("^wr", "r"), ("^kn", "n"), ("^gn", "n"), ("^ps", "s"), ("ph", "f"),
                 ("gh", ""), ("ck", "k"), ("tch", "x"), ("ch", "x"), ("sh", "x"), ("sch", "sk"),
                 ("th", "f"), ("dg", "j"), ("c(?=[eiy])", "s"), ("c", "k"), ("g(?=[eiy])", "j"),
                 ("q", "k"), ("x", "ks"), ("z", "s"), ("v", "f"), ("b", "p"), ("d", "t"),
                 ("g", "k")):
        w = re.sub(a, b, w)
    first = "a" if w[0] in "aeiou" else w[0]
    rest = re.sub(r"[aeiouyhw]", "", w[1:])
    key = first + rest
    return re.sub(r"(.)\1+", r"\1", key)


_FORCE_KEY = phonetic("force")  # "less fours": said like force, where a quantity goes
_BODY_KEYS_S: dict[str, str] = {}  # the same, with "sh" heard as "s"
_BODY_ORDER = tuple(sorted((w for w in _BODY if " " not in w),
                           key=lambda w: (w not in DOMAIN_WORDS, w)))
for _w in sorted(BODY_WORDS, key=len):  # the shortest body word for each sound
    if " " not in _w and BODY_WORDS[_w] != "skin":
        _BODY_KEYS.setdefault(phonetic(_w), _w)
        if phonetic(_w).startswith("ks"):
            _BODY_KEYS_S.setdefault(phonetic(_w)[1:], _w)


_TOO_RE = re.compile(r"(?:^|(?<=\bis )|(?<=\bare )|(?<=\bam )|(?<=\bwas )|(?<=\bwere )|(?<=ing )"
                     r"|(?<=\byour )"
                     r"|(?<=\bway )|(?<=\bfar )|(?<=\bfeels )|(?<=\bseems )|(?<=\bbit )|(?<=\bit )"
                     r"|(?<=ing (?:it|me) )|(?<=ing the \w{3} )|(?<=ing the \w{4} )"
                     r"|(?<=ing the \w{5} )|(?<=ing the \w{6} )"
                     r"|(?<=ing my \w{3} )|(?<=ing my \w{4} )|(?<=ing my \w{5} )"
                     r"|(?<=ing my \w{6} )|(?<=ing my \w{7} ))"
                     r"(?:to|two)(?= (?:much|fast|slow|hard|rough|ruff|close|near|gentle|soft|high"
                     r"|low|strong|quick|far|light|heavy|firm|weak|little|tight|deep|intense"
                     r"|slowly|quickly|roughly|firmly|heavily)\b(?! down| up| it| things| off))")
_AMOUNT_AFTER_RE = re.compile(r",\s*((?:(?:by|about|around|roughly|say|maybe|like|approximately"
                              r"|some|something like|or so) )*\d+ percent(?: or so)?)"
                              r"(?=\s*(?:,|$))")
# a request about the motion ("not so close to my ice"), where a word after "my" may be a place
_ASKS = re.compile(r"\b(?:too|so|not|less|more|closer|nearer|away|careful|mind|avoid|stay|keep"
                   r"|\w+er|slow\w*|fast|gentl\w*|soft\w*|hard|firm\w*|press\w*|push\w*)\b")
_PRESS_HER_RE = re.compile(r"\b(press|push|scrub|rub) her(?= (?:on|at|there|please|a bit|a little"
                           r"|now|than)\b|\s*,|\s*$)")
_YOUR_RE = re.compile(r"\byour (?!(?:thing|things|ring|morning|evening|wedding|building|painting"
                      r"|clothing|wing|string|ceiling|sibling|spring|feeling|feelings)\b)"
                      r"(?=(?:\w+ing|too|so|very|being|really|a bit|kind of|not)\b)")


# Idioms -> the plain cue they mean ("put some elbow grease into it" = press harder). The
# replacement keeps the words around it, so grades and negations still apply ("less oomph").
_IDIOMS = tuple((re.compile(a), b) for a, b in (
    (r"\b(?:and )?on top of (?:that|this|it all)(?= *(?:$|,)| please\b)", ""),  # "as well"
    (r"\bslow(s|ing|ed)? right down\b", r"slow\1 down a lot"),  # "slowing right down"
    (r"\bon top\b(?! of)", "on the top"),  # "quicker on top": the top (of the head)
    (r"\b(?:coming|coming right|be right) up(?=[\s,]*$|\s*,\s*(?:sir|madam|love)\b)", ""),
    # (a server's
    # promise, "two colas, coming right up", is no way to go)
    (r"\bthe other left\b", "the right"), (r"\bthe other right\b", "the left"),
    (r"\b(creep|creeping|creeps|sneak|sneaking|sneaks) up on\b", r"\1 at"),  # no way up
    # "dig in a bit more on the thigh": more digging in, there (not "more on" as "focus on")
    (r"\b((?:dig|press|push|lean|bear|scrub|rub)(?:ing)? (?:in|down)"
     r" (?:a bit |a little |a touch |a lot |much |slightly )?more) (?=on (?:the|my|your) )",
     r"\1 , "),
    # "reduce speed and force": both of them reduced
    (r"\b(increase|raise|reduce|lower|decrease|cut|drop|boost|up|halve|double)"
     r" (?:both )?(?:the |your )?(speed|pace|velocity|force|pressure)"
     r" and (?:the |your )?(speed|pace|velocity|force|pressure)\b", r"\1 the \2 and \1 the \3"),
    (r"\bease (?:it|that|things) (?:right |all the way )off\b", "ease off a lot"),
    (r"\bease (?:it|that|things) off\b", "ease off"),
    # "double the scratch rate": the rate of the work is its speed
    (r"\b(?:scratch|scratching|wipe|wiping|stroke|scrub|scrubbing|rub|rubbing|work|working"
     r"|feed|feeding|brush|brushing|dusting|polishing|cleaning|washing|movement|motion)"
     r" (?:rate|tempo)\b", "speed"),
    (r"\bget (?:a shift|a wiggle|a wriggle|your skates) on\b", "get a move on"),
    # heard "on the up her arm", "my write hip": the upper arm, the right hip
    (r"\b(the|my|your|his) up her (?=arms?\b)", r"\1 upper "),
    # heard "twice the seed": the speed, where a multiple asks for one
    (r"\b(twice|double|triple|treble|half|halve|times) the (?:seed|speech|spied|sped)\b",
     r"\1 the speed"),
    # heard "move it father back": further, where a way follows
    (r"\bfather (?=(?:back|up|down|away|in|out|along|over|forward|left|right|off)\b)", "further "),
    # "come in a little lower": the way to go, not closer
    (r"\bcome in (?=(?:a (?:little|bit|touch|tad) |slightly |just )?(?:lower|higher)\b)", "go "),
    (r"\bat (?:this|that|any|the) rate\b(?! of)", " "),  # an idiom, not the speed ("the rate")
    (r"\ba way from\b", "away from"), (r"\bweight back\b", "way back"),  # heard so
    (r"\b(speed|pace|force|pressure) (?:halved|cut in half)\b", r"half the \1"),
    (r"\b(speed|pace|force|pressure) doubled\b", r"double the \1"),
    (r"\bone point five\b", "1.5"), (r"\btwo point five\b", "2.5"),
    # "the ends of my fingers" are the fingertips
    (r"\bthe (?:very )?(?:ends|tips|end|tip) of (my|the|your) ((?:left |right )?)fingers?\b",
     r"\1 \2fingertips"),
    # "give the basin a quick wipe": a wipe asked for, not a speed
    (r"\ba (?:quick|fast|speedy|rapid) (?=(?:wipe|clean|dust|polish|scrub|rub|once over|going over"
     r"|look|go|brush|tidy|swipe)\b)", "a "),
    # "not so much squeeze": the squeeze is the pressure (not "squeeze a drop more soap on")
    (r"\b(so much|too much|as much|less|more|a lot of|the|that|your|a bit less|a bit more)"
     r" squeeze\b", r"\1 pressure"),
    # "move it a tad too the left": to the side, heard as "too"
    (r"\btoo the (left|right|front|back|side)\b", r"to the \1"),
    # "speed times two point five": a decimal said in words
    (r"\bone point five\b", "1.5"), (r"\btwo point five\b", "2.5"),
    # "scale velocity by 1.5": that many times it
    (r"\b(?:scale|multiply) (?:the )?(speed|velocity|pace|pressure|force) by (1\.5|2\.5|2|3)\b",
     r"\1 times \2"),
    # "half as fast again": one and a half times; "two-x speed": twice it
    (r"\bhalf as (fast|quick|hard|firm) again\b", r"1.5 times as \1"),
    (r"\b(two|three|2|3) ?x (speed|pace|pressure|force)\b", r"\1 times the \2"),
    # "that's a lot of pressure for a fresh scar": too much of it
    (r"\b(that|it|this) is (?:quite |rather |an awful |a bit |awfully )?a lot of"
     r" (pressure|force|speed)\b", r"\1 is too much \2"),
    # "crank it right up": all the way up, of whatever it is, no move up
    (r"\b(crank|turn|bump|ramp|jack|kick) (it|things|that|the \w+) (?:right|all the way|way) up\b",
     r"\1 \2 up a lot"),
    # "bring it down a notch", "take it down a peg": less of whatever it is, not lower
    (r"\b(?:bring|take|knock|tone|dial|turn|ease) (?:it|that|things|everything|this)"
     r" (down|back) (?:a|one) (?:notch|peg|touch|tad|smidge)\b", "turn it down a little"),
    (r"\b(?:bring|take|knock|tone|dial|turn|ease) (?:it|that|things|everything|this)"
     r" (down|back) another (?:notch|peg|touch|tad|smidge|bit)\b", "less again"),
    # "dial the speed back twenty percent", "knock the pace back a bit": turned down
    (r"\b(dial|wind|knock|turn|bring|take|ease|pull|scale|roll|tone|ratchet|throttle)"
     r" (the|your) (speed|pace|pressure|force|velocity) back\b(?! up\b)", r"\1 \2 \3 down"),
    (r"\bput (?:your|some|a bit of|a little|more|real) (?:back|muscle|weight|effort)"
     r"(?: into it| in it| into this)?", "harder"),
    # a noun idiom for force is the noun "pressure"; bare or with "some" it asks for more
    (r"\b(?:(?:some|a bit of|a little|a little bit of|a lot of|real|proper|bit of) )?"
     r"(?=(?:elbow grease|oomph|umph|welly)\b)(?<!more )(?<!less )(?<!much )(?<!enough )",
     "more "),
    (r"\b(?:elbow grease|oomph|umph|welly)\b", "pressure"),
    (r"\bkeep (?:it|that) up\b(?! (?:my|the|your|toward|towards|near|to|higher|further))",
     "that is good"),
    (r"\bkid gloves\b", "gently"),
    (r"\bslowdown\b", "slow down"),
    (r"\bthe (?:pam|parm|palms?) of (my|your) hand", r"my palm"), (r"\bspeedup\b", "speed up"),
    (r"\blesson (?=(?:the|my|your|that|this)\b)", "less on "),
    (r"\bmoron (?=(?:the|my|your|that|this)\b)", "more on "),
    # "nice and slowly": one word, not two clauses
    (r"\b(?:nice|good|lovely|real) (?:and|n) (?=(?:slow|slowly|gentle|gently|easy|soft|softly"
     r"|steady|steadily|firm|firmly|hard|quick|quickly|fast|light|lightly|careful|carefully)\b)",
     ""),
    (r"\bunder (?:a lot of |so much |some |too much |a bit of |a great deal of )?pressure\b",
     "stressed"),  # "I'm under a lot of pressure at work"
    (r"\b(slow|speed|calm|ease|settle|turn) (?:her|him|them) (down|up|off)\b", r"\1 it \2"),
    (r"\b(?:step on it|put your foot down|chop chop|get cracking|shake a leg|look lively"
     r"|get on with it|get a (?:shift|move|wiggle|wriggle|spurt|hurry) on|look sharp)\b", "faster"),
    (r"\b(?:gently|lightly|softly|carefully) does it\b", "be gentler"),
    (r"\bslowly does it\b", "go slower"),
    (r"\bdriving me (?:up the wall|round the bend|mad|crazy|nuts|bonkers|potty)\b", "annoying"),
    (r"\bkeep(?:s|ing)? an eye on\b", "watching"),
    (r"\bacross the board\b", "overall"),
    (r"\b(?:mover|moove|moover|mov) (?=a?way\b)", "move "),
    (r"\b(keep|stay|move|go|get|steer|back|pull|come) a (?:way|weigh|whey) from\b",
     r"\1 away from"),
    (r"\blike a bull (?:at|in) a (?:gate|china shop)\b", "too fast"),
    (r"\b(?:it is |this is |that is )?(?:like )?watching paint dry\b", "too slow"),
    (r"\b(?:at this rate )?(?:we will|we are going to) be here (?:all day|all night|till christmas"
     r"|until christmas|forever|for ever|till doomsday|all week)\b", "too slow"),
    (r"^(?:oof|ooh|oops|whoops|whoopsie|eek|yikes|argh|aargh|crikey|blimey),? ", ""),
    (r"^(?:right|alright|all right)(?: then| so| okay)?(?:\s*,)?\s+(?=(?:you|i|we|can|could|let"
     r"|now|so"
     r"|well)\b)", ""),  # "right you can go faster then": a discourse word, not a side
    (r"\b(?:like the clappers|like the wind|like a rocket|like a mad thing|hell for leather)\b",
     "too fast"),
    (r"\bhit bones?\b", "hip bone"),
    (r"\b(?:you are |it is )?cutting off (?:my|the) (?:circulation|blood supply|blood)\b",
     "far too tight"),
    (r"\b((?:squeez|press|push|grip|pinch|clamp)\w* (?:my|the|your) \w+) (?:so|too) much\b",
     r"\1 too hard"),  # "stop squeezing my wrist so much"
    (r"\bspeed of(?= (?:a bit|a little|a touch|would you|please)\b| *$)", "speed up"),
    # "can't you go faster?": a request, not a negation
    (r"\b(can|could|will|would) not you\b", r"\1 you"), (r"\bcannot you\b", "can you"),
    # "bit gentle are round it" heard for "gentler": the ending heard as a word
    (r"\b(fast|slow|hard|soft|light|firm|quick)(?: are| a)(?= (?:on|round|around|near|by|at|over"
     r"|please|with|there|here|now)\b| *$)", r"\1er"),
    (r"\bgentle (?:are|a)(?= (?:on|round|around|near|by|at|over|please|with|there|here|now)\b"
     r"| *$)", "gentler"),
    (r"\blet(?: us| is|s)? (?=(?:pressure|force|speed)(?: on| round| around| near| at| by"
     r"| over| please| there| here| now|$))", "less "),  # "let's pressure on my elbow"
    (r"\b(too|so|very|really|way|far|bit|little|rather|pretty) (?:darn|damn|dang|bloody"
     r"|flipping|freaking|frigging|ruddy|blooming|blinking|effing|darned|damned|danged) ", r"\1 "),
    (r"\b(my|the|your|his|her) for head\b", r"\1 forehead"),
    (r"\bthe hole (?=(?:thing|lot|way|time|counter|table|surface|top|desk|area|length|arm|leg"
     r"|back|floor|bench|worktop|side|front|face|shelf)\b)", "the whole "),
    (r"\bget(?:s|ting)? (?:really |properly )?stuck in(?:to it| there)?\b", "press harder"),
    # "that's awful hard on my wrist": too hard (an intensifier said as a complaint)
    (r"(?<=\bis )(?:awful|awfully|terribly|dreadfully|horribly|frightfully|desperately)"
     r"(?= (?:hard|fast|rough|quick|slow|firm|strong|heavy|rushed|close|near|far)\b)", "too"),
    # "there's nothing delicate there": why it may go faster, not a call to be gentle
    (r"\bthere is nothing (?:delicate|fragile|breakable|to break|to worry about)"
     r"(?: (?:there|here|on it|about it))?\b", ""),
    # "speed and pressure, each down by half": each one so
    (r"\b(speed|pace|rate|pressure|force) and (speed|pace|rate|pressure|force)(?:\s*,)?\s+"
     r"(?:each |both )?"
     r"(down|up)"
     r"\b", r"\1 \3 and \2 \3"),
    (r"\b(less|more|some|the|too much|much|bit of|lot of) press her\b", r"\1 pressure"),
    (r"\b(less|more|some|too much|much|bit of|lot of) for us\b", r"\1 force"),  # heard so
    # the weather: "it's turned nippy out", "has the drizzle let up", "the rain's picked up"
    (r"\b(?:turned |getting |a bit |proper |very |rather )*nippy(?= out\b| outside\b| today\b"
     r"| this morning\b| is not it\b| has not it\b| *$| ,)", "cold"),
    (r"\b(rain|snow|hail|sleet)( is| was)? (?:coming|pouring|bucketing|pelting|teeming|tipping)"
     r" (?:it )?down\b", r"\1\2 falling"),
    (r"\b(is|are|has been|have been|keeps|keep|been) playing up\b", r"\1 bothering me"),
    (r"\bbrighten(s|ing|ed)? up\b", r"brighten\1"), (r"\bis it (?:raining|snowing|sunny|windy"
     r"|cold|chilly|warm|nice) (?:out|outside|out there)?\b", "what is the weather like"),
    (r"\b(rain|drizzle|weather|snow|wind|sky|storm|sun|fog|mist|shower)( has| is| will| would)?"
     r" (?:let up|lets up|eased off|eased up|eases off|cleared up|clear up|picked up|let off)\b",
     r"\1\2 changed"),
    # "raise the temperature": the water or the room, not the motion
    (r"\b(?:raise|lower|turn up|turn down|increase|decrease|bump up|put up|warm up|cool down)"
     r" the (?:temperature|temp|heat|heating|water temperature|volume|music|radio|telly|tv"
     r"|thermostat)\b", "change the temperature"),
    # "pressing about twice as hard as you need to": half as hard would do
    (r"\b(?:about |roughly |around |maybe |nearly )?(?:twice|two times|double) as (hard|fast|firm"
     r"|rough|quick|heavy|strong) as (?:you need to|necessary|it needs to be|needed|you should"
     r"|i need|i want|is needed|i would like|i like)\b", r"half as \1"),
    # "that's the slowest scratch in history": far too slow
    (r"\b(?:is|was) the (slow|fast|hard|rough|soft)est (?:\w+ )?(?:in (?:history|the world"
     r"|living memory)|ever|i have ever (?:seen|had|felt|known))\b", r"is far too \1"),
    (r"\bdo up (?=(?:the|my|your|this|that|those|these|his|her) )", "fasten "),  # a strap
    (r"\breal (?=(?:slow|fast|quick|hard|rough|gentle|soft|firm|heavy|light|close|far)\b)",
     "really "),  # "it's real slow"
    (r"\bdo (the|my|your|this|that|those|these|his|her) (\w+) up\b", r"fasten \1 \2"),
    (r"\blean(?:ing)? (?:on|in|into it|on it) ((?:a (?:bit|little|touch|tad|lot) |much |a lot )?)"
     r"more\b", r"press \1harder"),
    (r"\b(is|that is|it is|feels|this is) no right\b", r"\1 not right"),  # Scots
    (r"\bdunno\b", "do not know"),
    (r"\b(press\w*|push\w*|scrub\w*|rub\w*) (?:to|too|two) heart\b", r"\1 too hard"),
    (r"\b(my|your|his|her) (?:write|rist|wrest)\b", r"\1 wrist"),
    (r"(?:^|(?<=\bbit )|(?<=\bgo )|(?<=\bbe )|(?<=\blittle ))(?:sew|sow) lower\b", "slower"),
    # an errand said aloud ("I must pick up more sandpaper from the shop")
    (r"^(?:i|we) (?:must|need to|have to|should|ought to|will have to|have got to|am going to)"
     r" (?:pick up|buy|get|grab|remember to|ring|call|phone|book|order|collect|fetch)\b.*",
     "just an errand"),
    # "another notch up on that": more of the last change, not a move up
    (r"\banother (?:notch|step|level|peg|bit|touch|click)(?: up)?(?: on that| on it| of that)?"
     r"(?! down)\b", "more"),
    (r"\banother (?:notch|step|level|peg|bit|touch|click) down(?: on that| on it| of that)?\b",
     "less"),
    # "is it okay if you slow down?": a polite request, not a condition
    (r"\b(?:is|would|will) it (?:be )?(?:okay|ok|alright|all right|possible|fine)"
     r" (?:if you|for you to)\b", "could you"),
    # "can use low it down" for "can you slow it down": the "s" heard on the word before
    (r"\buse low(?= (?:it |that |things |them |everything )?down\b)", "you slow"),
    (r"(?<!\bthe )\blow(?= (?:it|that|things|them|everything) down\b)", "slow"),
    # "speed up a bit its fine" (no comma heard): the reassurance is said apart from the request
    (r"(?<=[a-z])(?<!\bthink)(?<!\bguess)(?<!\bhope)(?<!\bsure)(?<!\bsay)(?<!\bif)(?<!\bso)"
     r"(?<!\band)(?<!\bbut)(?<!\bknow)(?<!\bsuppose)(?<!\breckon)(?<!\bbecause)(?<!\bhow)"
     r" (?=(?:it|that) is (?:fine|okay|ok|alright|all right)\b(?! with| for| to| if| by| as"
     r"| when| where| that| because| near| at| on| round| around| there| here))", ", "),
    (r"\bback of(?= (?:from|a bit|a little|a touch|slightly)\b)", "back off"),  # heard "back of"
    (r"\bpress your(?= (?:in|on|at|near|round|around|by|please|there)\b| *$)", "pressure"),
    # "you're scrubbing my wrist raw": far too hard there
    # (not "you'll rub it raw": a warning, the reason for another change)
    (r"\b((?:are|is|am|been|keep|keeps) (?:scrub|rubb|scrap|wip|scour)\w*"
     r"(?: it| me| (?:my|the) \w+)?) raw\b", r"\1 far too hard"),
    (r"\bon my account\b", ""),
    (r"\bdragg?(?:ing|s)? (?:your|its|their) feet\b", "going too slow"),
    (r"\byou (?:have |have got |got )?(?:good|lovely|gentle|magic) hands\b", "that is lovely"),
    (r"\b(?:poor thing|bless (?:her|him|them))\b", ""),
    (r"\b(?:you are|you have been) giving (?:my|the|your|it|them) \w+ (?:a wide berth|too wide a"
     r" berth)\b", "you are staying too far from them"),
    (r"\bgive (my|the|your) (\w+(?: \w+)?) a (?:wide|good|decent) berth\b",
     r"keep well away from \1 \2"),
    (r"\bto the lift\b", "to the left"), (r"\b(?:more |over )?my way\b", "closer to me"),
    (r"\b(?:at a (?:right old |fair |good |cracking )?lick|at a rate of knots)\b", "too fast"),
    (r"\blike (?:you are |you were )?(?:cleaning|scrubbing|scouring|doing) (?:a|the)"
     r" (?:pan|pot|oven"
     r"|floor|step|saucepan|frying pan|grill)\b", "too hard"),
    (r"\bcoming down with\b", "getting"), (r"\bthat is going round\b", ""),
    (r"\bmy (?:knees|joints|bones|hip|hips) (?:are|is) telling me\b", "i can tell"),
    (r"\b(?:you could|you can|i can) see (?:your|my) face in it\b", "lovely"),
    (r"\boff you (?:pop|go|trot)\b", "when you leave"),
    (r"\b((?:a )?(?:bit|little|tad|touch|lot)|much|even|slightly) like her(?=$| on | at | near"
     r"| there| please| round| around| by | with | when | while | over |,)", r"\1 lighter"),
    (r"\b(to|on) (the|your|my) (?:write|rite|wright)\b", r"\1 \2 right"),
    (r"\b(?:write|rite|wright)(?= (?:" + _BODY_ALT + r")\b)", "right"),
    (r"\b(my|left|right|your|other) years?\b", r"\1 ear"),  # "my left year"
    # "press a bit sofa": "softer" (not the sofa itself: "the sofa", "a sofa")
    (r"(?<!\bthe )(?<!\ba )(?<!\bmy )(?<!\byour )(?<!\bthat )(?<!\bthis )\bsofa(?= *$| please"
     r"| there| on | near | round | around | by |,)", "softer"),
    (r"\b(my|the|your) (?:lift|lest|loft)(?= (?:" + _BODY_ALT + r")\b)", r"\1 left"),
    (r"(?<!\bthe )(?<!\blong )(?<!\bsome )(?<!\bbit )(?<!\bfar )(?<!\ball )(?<!\bother )"
     r"(?<!\bany )(?<!\bno )(?<!\bone )(?<!\bthis )(?<!\bthat )(?<!\bwhich )\bway from\b",
     "away from"),  # heard "mover way from", "move way from"
))
# "take twenty percent off the pressure", "knock a bit off the speed": that much less of it
_TAKE_OFF_RE = re.compile(r"\b(?:take|knock|shave|cut|trim|drop)(?: about| maybe| roughly)?"
                          r" (\d+ percent|a (?:bit|little|touch|third|quarter|tad)|half)"
                          r" off (?:of )?(?:the |your )?(pressure|force|speed|pace)\b")
_WRITE_SIDE_RE = re.compile(r"\b(my|the|your|his|her) (?:write|rite|wright) ([a-z]+)")
_CRY_RE = re.compile(r"^\s*(?:(?:ow+|ouch|oof|ooh+|ah+|argh|eek|yikes|oops)\s+,\s+)+"
                     r"(?=(?:my|the|your|that|this|it|you|he|she)\b)")
_PLEASE_RE = re.compile(r"\s+,\s+(?:please|thanks|thank you|if you (?:can|could|would|do not mind))"
                        r"(?=\s+,\s+(?:but|and|only|just)\b)")
_VOCATIVE_RE = re.compile(rf"\s+,\s+(?:my )?(?:{'|'.join(PET_NAMES)})(?=\s+,\s|\s*$)")
_ROUGHLY_RE = re.compile(r"\broughly (?=(?:a|an|one|two|three|four|half|twice|double|triple"
                         r"|the same|as|by|\d+)\b)")


# "knock it up twenty percent, speed wise", "in terms of pressure, take it down a touch": the
# topic says what "it" is
_TOPIC_RE = re.compile(r"(?:\s,)?\s*\b(?:(speed|pace|pressure|force) wise|in terms of (?:the )?"
                       r"(speed|pace|pressure|force))\b(?:\s,)?"
                       # "contact force, double it": a topic said first
                       r"|^\s*(?:the )?(?:contact |overall |your )?(speed|pace|pressure|force)\s+,")
_TAKE_PCT_RE = re.compile(r"\btake ((?:\d+|" + _NUMBER_WORDS + r") (?:percent|per cent)) off\b")
_TOPIC_IT_RE = re.compile(r"\b(?:it|things|that|this)(?= (?:up|down|back)\b)"
                          r"|(?:(?<=double )|(?<=halve )|(?<=triple )|(?<=lower )|(?<=raise )"
                          r"|(?<=boost )|(?<=reduce ))(?:it|that|this)\b")


def _topic(t: str) -> str:
    m = _TOPIC_RE.search(t)
    if m is None:
        return t
    rest = t[:m.start()] + " , " + t[m.end():]
    topic = m.group(1) or m.group(2) or m.group(3)
    took = _TAKE_PCT_RE.search(rest)
    if took:  # "contact force: take thirty percent off": that much off the force
        return rest[:took.start()] + f"take {took.group(1)} off the {topic}" + rest[took.end():]
    if _TOPIC_IT_RE.search(rest) is None:
        return t
    return _TOPIC_IT_RE.sub(f"the {topic}", rest, count=1)


def basic(text: str) -> str:
    """Lower case, contractions expanded, punctuation dropped, number words for percentages."""
    t = text.lower().replace("’", "'").replace("‘", "'")
    t = t.replace("%", " percent ")
    for rx, rep in _CONTRACTIONS_RE:
        t = rx.sub(rep, t)
    t = re.sub(r"(?<!\d)\.(?!\d)|[!?;:]", " , ", t)
    t = re.sub(r"[^a-z0-9.,'/ -]", " ", t)
    t = t.replace(",", " , ")
    t = t.replace("'", " ").replace("-", " ")
    t = re.sub(r"\b(?:back and forth|to and fro|forth and back|up and down)\b", " ", t)
    # (the motion itself)
    t = re.sub(r"\b(?:weight|weigh|wait) (?=(?:to|two|too) (?:much|fast|hard|rough|quick|slow"
               r"|strong|heavy|firm|far|close)\b)", "way ", t)  # heard "weight to hard"
    t = _TOO_RE.sub("too", t)  # heard "to fast" / "two hard"
    t = _PRESS_HER_RE.sub(r"\1 harder", t)  # heard "press her on the calf"
    t = re.sub(r"\b(go|be|move|much|bit|little) so lower\b(?! (?:the|it|that|your|my|down)\b)",
               r"\1 slower", t)  # heard "go so lower"
    t = re.sub(r"\b(left|right) hand (side|one|ones)\b", r"\1 \2", t)  # a side, not a hand
    t = _WRITE_SIDE_RE.sub(lambda m: f"{m.group(1)} right {m.group(2)}" if m.group(2) in _BODY
                           else m.group(0), t)  # heard "my write hip": the right hip (but
    # "slower on my write" alone is the wrist)
    t = _topic(t)
    for rx, rep in _IDIOMS:
        t = rx.sub(rep, t)
    t = _ROUGHLY_RE.sub("about ", t)  # "roughly a third faster": a hedge, not rough handling
    t = _YOUR_RE.sub("you are ", t)  # heard "your pressing too hard"
    t = _CRY_RE.sub("", t)  # "ow, my fingers are sore, gentler there": the cry says no more
    t = _PLEASE_RE.sub(" , ", t)  # "slower, please, but only on the wrist": one request
    t = _VOCATIVE_RE.sub(" , ", t)  # "against me lips, love. gentler": the name said to the
    # robot is no clause of its own, so the "gentler" after it still follows the lips
    t = " ".join(t.split())
    t = re.sub(r"^(?:, )+|(?: ,)+$", "", re.sub(r"(?:, )+,", ",", t)).strip(" ,")
    t = t.replace(" ,", ",")
    t = _PERCENT_RE.sub(lambda m: f"{number_value(m.group(1))} percent", t)
    t = _AMOUNT_AFTER_RE.sub(r" \1", t)  # "faster, by 20 percent": how much, said after it
    t = _SET_TO_RE.sub(_set_to, t)
    t = _PLUS_RE.sub(lambda m: f"{m.group(3)} percent "
                     f"{'more' if m.group(2) in ('plus', 'up') else 'less'} {m.group(1)}", t)
    t = _TIMES_RE.sub(r"\2 times the \1", t)
    t = _TIMES_NOW_RE.sub(r"\2 times the \1", t)
    t = _SHARE_RE.sub(lambda m: f"{_SHARES[m.group(3)]} percent "
                      f"{'more' if m.group(2) in ('plus', 'up') else 'less'} {m.group(1)}", t)
    return _TAKE_OFF_RE.sub(r"\1 less \2", t)


# a terse setting: "force to fifty percent", "speed at 150 percent", "force times two"
_QUANTITY = r"(speed|pace|velocity|force|pressure)"
_SET_TO_RE = re.compile(r"\b" + _QUANTITY + r",? (?:to|at|down to|up to|back to)"
                        r"(?: about| around| roughly| approximately| maybe| say| something like)?"
                        r" (\d+) percent\b")  # ("the pace down to about sixty percent")
_PLUS_RE = re.compile(r"\b" + _QUANTITY + r",? (plus|minus|up|down) (\d+) percent\b")
# "force: one and a half times current", "contact force: minus one third"
_TIMES_NOW_RE = re.compile(r"\b" + _QUANTITY + r",? (one and a half|1\.5|two|three|2|3) times"
                           r" (?:the )?(?:current|current value|what it is|as much|now)\b")
_SHARE_RE = re.compile(r"\b" + _QUANTITY + r",? (plus|minus|up|down) (?:one |a )(half|third"
                       r"|quarter)\b")
_SHARES = {"half": 50, "third": 33, "quarter": 25}
_TIMES_RE = re.compile(r"\b" + _QUANTITY + r",? (?:times|x|multiplied by) (two|three|1\.5|2\.5|2|3"
                       r"|one and a half)\b")


def _set_to(m: re.Match[str]) -> str:
    """"force to 50 percent" -> "50 percent less force"; above 100, that much more."""
    n = int(m.group(2))
    if n == 100 or n <= 0:
        return m.group(0)
    return f"{abs(n - 100)} percent {'less' if n < 100 else 'more'} {m.group(1)}"


@lru_cache(maxsize=64)
def _targets(extra: tuple[str, ...]) -> tuple[tuple[str, ...], dict[str, list[str]],
                                              frozenset[str]]:
    words = tuple(dict.fromkeys((*extra, *DOMAIN_WORDS)))
    keys: dict[str, list[str]] = {}
    for w in words:
        keys.setdefault(phonetic(w), []).append(w)
    return words, keys, frozenset(words)


@lru_cache(maxsize=64)
def _scene_keys(extra: tuple[str, ...]) -> dict[str, list[str]]:
    """Phonetic key -> the scene's own words (the only repairs a frequent word may get)."""
    keys: dict[str, list[str]] = {}
    for w in extra:
        keys.setdefault(phonetic(w), []).append(w)
    return keys


# words that may stand between a determiner and a name ("on the right heal", "the big tow")
_NAME_ADJ = frozenset({"left", "right", "big", "little", "other"})


def _name_slot(toks: list[str], i: int) -> bool:
    """True when ``toks[i]`` stands where a name goes: after "the", "my", "near" and the like,
    or after a side or size word that follows one ("on the right heal")."""
    j = i - 1
    while j >= 0 and toks[j] in _NAME_ADJ and i - j <= 2:  # ("the right big tow": two)
        j -= 1
    if j < 0:
        return False
    return toks[j] in _DETERMINERS or (j < i - 1 and toks[j] in ("my", "his", "her"))


def _shared_start(a: str, b: str) -> int:
    """How many leading letters ``a`` and ``b`` share."""
    n = 0
    while n < min(len(a), len(b)) and a[n] == b[n]:
        n += 1
    return n


def _best(token: str, words: tuple[str, ...], keys: dict[str, list[str]],
          scene: frozenset[str] = frozenset(), named: bool = False) -> str | None:
    """The domain word ``token`` most likely is, or None.

    Same phonetic key and a similar spelling, or a spelling within 20 % edits (words of five
    letters or more). Scene words (object names) are accepted on a looser spelling match, since
    they are few and the person is likely to name them.
    """
    key = phonetic(token)
    best: tuple[float, str] | None = None
    for cand in keys.get(key, ()):
        if cand in scene and not named:
            continue  # object names are repaired only where a name is expected ("the mog")
        sim = similarity(token, cand)
        need = 0.3 if cand in scene else 0.4 if len(key) >= 3 else 0.6
        if sim >= need - 1e-9 and (best is None or sim > best[0]):
            best = (sim, cand)
    if best is not None:
        return best[1]
    if named and len(token) >= 4:  # "the stow" -> "stove": one or two edits of a scene name
        # the most similar, then the one sharing the longest start ("tiles and": the tiles, not
        # "tiled"), then the first in spelling order: never the order a set happens to hash in
        ranked = sorted((-similarity(token, cand), -_shared_start(token, cand), cand)
                        for cand in scene if cand[0] == token[0])
        if ranked and -ranked[0][0] >= 0.6:
            return ranked[0][2]
    if len(token) < 5:
        return None
    best_word, best_sim = "", 0.85  # the first word with the highest similarity >= 0.85
    for w in words:
        if abs(len(w) - len(token)) <= 2:
            sim = similarity(token, w)
            if sim > best_sim or (sim == best_sim and not best_word):
                best_word, best_sim = w, sim
    if best_word and best_word[0] == token[0] and token not in (f"{best_word}s",
                                                                 f"{best_word}es"):
        return best_word
    return None


def normalize(text: str, known: Iterable[str] = (), extra: tuple[str, ...] = (),
              known_rx: re.Pattern[str] | None = None,
              places: tuple[str, ...] = ()) -> Normalized:
    """Clean ``text`` and repair recognition damage.

    ``known``: extra words never to repair; ``known_rx``: a pattern of further such words (the
    parser's inflected cue words); ``extra``: extra repair targets (landmark words); ``places``:
    the words of the body places worked on, repaired to only where a name goes ("on the right
    heal" is the heel, "the big tow" the toe, "the right showed her" the shoulder).
    """
    t = basic(text)
    toks = t.replace(",", " , ").split()
    if not toks:
        return Normalized("", (), 0)
    words, keys, targets = _targets(extra)
    scene = frozenset(extra)
    named_set = scene | frozenset(places)  # what a name slot may be repaired to
    known_set = frozenset(known)
    protected = FUNCTION_WORDS | COMMON_WORDS | targets | known_set
    out: list[str] = []
    repairs: list[tuple[str, str]] = []
    unknown = 0
    i = 0
    while i < len(toks):
        tok = toks[i]
        if tok == ",":
            out.append(tok)
            i += 1
            continue
        if i + 1 < len(toks) and toks[i + 1] != ",":
            pair = f"{tok} {toks[i + 1]}"
            fixed = CONFUSIONS.get(pair)
            named_here = _name_slot(toks, i) or (i > 0 and toks[i - 1] in scene)
            if fixed is None and (toks[i + 1] in _FRAGMENTS or tok not in protected
                                  or named_here) \
                    and tok not in FUNCTION_WORDS and not tok.isdigit() \
                    and toks[i + 1] not in targets:
                joined = tok + toks[i + 1]
                cand = _best(joined, words, keys,
                             named_set if named_here and tok not in _BODY else scene, named_here)
                long_half = len(toks[i + 1]) > 4 and toks[i + 1] not in _FRAGMENTS \
                    and tok in COMMON_ENGLISH  # ("jen taller": a first half that is no word)
                two_words = toks[i + 1] in FUNCTION_WORDS and toks[i + 1] not in _FRAGMENTS \
                    and tok in COMMON_ENGLISH and not (cand in known_set and cand in scene) \
                    and cand not in places  # ("cheek so", "hear it"; not "teeth in ring")
                if cand is not None and (tok not in protected or toks[i + 1] in _FRAGMENTS
                                         or (named_here and cand in named_set)) \
                        and cand != tok and not (long_half and cand not in named_set) \
                        and not two_words:
                    # (a scene's own name where a name goes: "the hair rush" is the hairbrush)
                    # a split word's second half is short ("fast or", "jen tell", "tool box");
                    # two whole words ("soup hotter") are not one damaged word
                    fixed = cand
            if fixed is not None:
                out.append(fixed)
                repairs.append((pair, fixed))
                i += 2
                continue
        prev = out[-1] if out else ""
        possessive = prev in ("my", "your") or (prev in ("left", "right") and len(out) > 1
                                                and out[-2] in ("my", "your"))
        if possessive and tok not in _BODY and tok not in FUNCTION_WORDS and len(tok) >= 3 \
                and tok not in targets and tok not in known_set \
                and not (known_rx is not None and known_rx.fullmatch(tok)):
            body = _BODY_KEYS.get(phonetic(tok)) or _BODY_KEYS_S.get(phonetic(tok))
            # ("my rest" -> "my wrist", "my mouf" -> mouth, "my soldiers" -> shoulders)
            if body is None:  # "my mout" -> "my mouth": one edit of a body word
                body = next((b for b in _BODY_ORDER if b[0] == tok[0] and " " not in b
                             and similarity(tok, b) >= 0.75), None)
            if body is None and len(tok) >= 4:  # "my list" -> "my wrist": the same ending
                body = next((b for b in _BODY_ORDER if b in DOMAIN_WORDS and len(b) >= 4
                             and tok[-3:] == b[-3:] and similarity(tok, b) >= 0.6), None)
            nxt_tok = toks[i + 1] if i + 1 < len(toks) else ","
            if body is None and nxt_tok != "," and nxt_tok not in _BODY:
                glued = next((b for b in _BODY_ORDER if " " not in b and len(b) >= 4
                              and similarity(tok + nxt_tok, b) >= 0.7), None)
                if glued is not None:  # "my hell bow" -> "my elbow"
                    out.append(glued)
                    repairs.append((f"{tok} {nxt_tok}", glued))
                    i += 2
                    continue
            if body is None and places and nxt_tok in (",", *FUNCTION_WORDS):
                body = next((w for w in sorted(places) if w[0] == tok[0] and w != tok
                             and abs(len(w) - len(tok)) <= 1
                             and similarity(tok, w) >= 0.5 and (
                                 phonetic(tok).startswith(phonetic(w))
                                 or phonetic(w).startswith(phonetic(tok)))), None)
                # ("away from my next" where a neck is a place here; not "my next visit")
            if body is not None and similarity(tok, body) >= 0.4:
                out.append(body)
                repairs.append((tok, body))
                i += 1
                continue
        nxt = toks[i + 1] if i + 1 < len(toks) else ","
        if len(tok) == 3 and prev in ("a", "little", "tiny", "wee") and tok not in _SHORT_GRADES \
                and (nxt == "," or (nxt in FUNCTION_WORDS and (tok != "but" or prev == "a"))
                     or nxt.endswith("er") or nxt in ("slower", "faster", "softer", "harder")):
            # ("speed up a little but go softer": a real "but" before the next request)
            short = next((g for g in _SHORT_GRADES if g[0] == tok[0]
                          and similarity(tok, g) >= 0.6), None)
            if short is not None:  # "slow down a bid" -> "a bit"
                out.append(short)
                repairs.append((tok, short))
                i += 1
                continue
        heard = CONTEXT_CONFUSIONS.get(tok) or (
            "force" if tok[0] == "f" and tok != "force" and phonetic(tok) == _FORCE_KEY else None)
        if heard is not None and i > 0 and toks[i - 1] in _QUANTITY_LEAD:
            out.append(heard)  # ("less fours on the spoon": said like "force", where it goes)
            repairs.append((tok, heard))
            i += 1
            continue
        if tok in COMMON_WORDS and tok not in targets and i > 0 and toks[i - 1] in _DETERMINERS:
            sound = next((w for w in sorted(scene)  # (a fixed order, not a set's hashing)
                          if phonetic(w) == phonetic(tok) and w[0] == tok[0]
                          and similarity(tok, w) >= 0.5), None)
            if sound is not None:  # "on the bored" -> "on the board": a scene's own word
                out.append(sound)
                repairs.append((tok, sound))
                i += 1
                continue
        if tok in protected or tok.isdigit() or len(tok) < 3 or (
                len(tok) > 4 and tok.endswith("s") and tok[:-1] in scene):
            # (a plural of a scene's own word is that word's plural: "the bowls", both bowls)
            out.append(tok)
            i += 1
            continue
        if known_rx is not None and known_rx.fullmatch(tok):
            out.append(tok)
            i += 1
            continue
        named = (_name_slot(toks, i) or (i > 0 and toks[i - 1] in scene)) and not (
            toks[i - 1] == "to" and i > 1 and toks[i - 2] in _INFINITIVE_LEAD)
        # ("no need to creep about": a verb after "need to", not a name)
        common = tok in COMMON_ENGLISH and tok not in CONFUSIONS  # a real word, known
        if common:
            fixed = _best(tok, extra, _scene_keys(extra), scene, named) if named else None
            if fixed is None and named and f"h{tok}" in named_set:
                fixed = f"h{tok}"  # "on the airline": the hairline, its h dropped
            if fixed is None and named and places:
                fixed = next((w for w in sorted(places) if w != tok and (
                    w[0] == tok[0] or (w[0] in "aeiou" and tok[0] in "aeiou"))
                    and phonetic(w) == phonetic(tok) and similarity(tok, w) >= 0.5),
                    None)  # "on the right heal": a place worked on, said alike ("round the
                # uncle": the ankle)
            if fixed is None and places and i > 0 and toks[i - 1] == "my" \
                    and tok not in _BODY and _ASKS.search(t):
                fixed = next((w for w in sorted(places) if w != tok and len(tok) >= 3 and (
                    phonetic(w) == phonetic(tok) or (w[0] == tok[0] and similarity(tok, w) >= 0.6
                                                     and abs(len(w) - len(tok)) <= 2))), None)
                # "not so close to my ice", "away from my niece": a place worked on, heard as
                # another word after "my" (only in a request: "I dropped my book" is news)
        else:
            fixed = CONFUSIONS.get(tok) or _best(tok, words, keys, scene, named)
            if fixed in _BODY and tok not in CONFUSIONS and not named \
                    and similarity(tok, fixed) < 0.75:
                fixed = None  # a body word where no "my" / "the" asks for one: "nice and shiny"
        if fixed is not None and fixed != tok:
            out.append(fixed)
            repairs.append((tok, fixed))
        else:
            out.append(tok)
            unknown += 0 if common else 1
        i += 1
    text = _ME_MY.sub("my", _THIRD_BODY.sub("my", " ".join(out).replace(" ,", ",")))
    return Normalized(text, tuple(repairs), unknown)


_NAME_LEAD = frozenset({"the", "a", "my", "your", "that", "this", "round", "around", "near", "by",
                        "past", "from", "off", "to", "toward", "towards", "on", "over", "at"})


@lru_cache(maxsize=256)
def _name_keys(names: tuple[str, ...]) -> tuple[tuple[str, str, str], ...]:
    """Each name with its letters and its sound, spaces left out."""
    return tuple((n, n.replace(" ", ""), phonetic(n.replace(" ", ""))) for n in names
                 if len(n.replace(" ", "")) >= 5)


def heard_names(text: str, names: Iterable[str], known: Container[str] = frozenset()
                ) -> tuple[str, tuple[tuple[str, str], ...]]:
    """Multi-word thing names the recogniser broke into other words ("the what a ring can": the
    watering can, "the assault and pepper": the salt and pepper), put back.

    A run of two to four words after "the" / "round" / ... is read as a name when, spaces left
    out, the mean of its letters' and its sound's similarity to the name's is at least 0.77. A
    run with the name in it, or whose words all name things of the scene (``known``), is left
    alone; one word alone never is repaired here ("the keyboard" near a cupboard is another
    thing, not damage).
    """
    targets = _name_keys(tuple(names))
    if not targets:
        return text, ()
    toks = text.split()
    out: list[str] = []
    repairs: list[tuple[str, str]] = []
    i = 0
    while i < len(toks):
        out.append(toks[i])
        if toks[i] not in _NAME_LEAD:
            i += 1
            continue
        best: tuple[float, int, str] | None = None
        for n in (4, 3, 2):
            span = toks[i + 1:i + 1 + n]
            if len(span) < n or any(w.endswith(",") or w == "," for w in span[:-1]):
                continue
            words = [w.rstrip(",") for w in span]
            said = " ".join(words)
            if words[0] in _NAME_LEAD or all(w in known for w in words) \
                    or any(nm in said for nm, _, _ in targets):
                continue  # (a run with the name in it is that name, said with more words)
            joined = "".join(words)
            for nm, flat, sound in targets:
                if not 0.7 <= len(joined) / len(flat) <= 1.4:
                    continue
                score = 0.5 * (similarity(joined, flat) + similarity(phonetic(joined), sound))
                if score >= 0.77 and (best is None or score > best[0]):
                    best = (score, n, nm)
        if best is None:
            i += 1
            continue
        _, n, nm = best
        span = toks[i + 1:i + 1 + n]
        out.append(nm + ("," if span[-1].endswith(",") else ""))
        repairs.append((" ".join(w.rstrip(",") for w in span), nm))
        i += 1 + n
    return " ".join(out), tuple(repairs)
