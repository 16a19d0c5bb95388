"""Domain vocabulary of the local interpreter: quantity cues, graded words, numbers, body words.

Everything the parser recognises is written here as data, so the speech-recognition repair in
:mod:`.normalize` can build its protected and target vocabularies from the same lists.
Multipliers follow the appendix prompt: default 2 (or 1/2), bounded by 3 (or 1/3).
"""

from __future__ import annotations

import re
from collections.abc import Mapping

DEFAULT_K = 2.0  # the paper's default change: double or half
K_MAX = 3.0  # the paper's bound on one change
K_MIN = 1.0 / 3.0

# "I'm getting a bit battered here": what the pressing does to the person (a complaint: less)
BATTERED_BODY = (r"(?:getting|being)(?: (?:a bit|a little|rather|quite|really|properly"
                 r"|well))? (?:battered|bruised|pummelled|pummeled|hammered|pounded|bashed"
                 r"|walloped|squashed|crushed|mangled|flattened)")
BATTERED = r"(?<=i am )" + BATTERED_BODY

# Graded words -> multiplier (as an increase; a decrease uses the reciprocal). Longest first.
GRADES: tuple[tuple[str, float], ...] = (
    (r"(?:a |the )?(?:tiny|teeny|wee|little tiny|tiniest|smallest|slightest|teeniest)"
     r" (?:little )?(?:bit|touch|amount|smidge|smidgen|tad|hair|fraction|notch)", 1.15),
    (r"a (?:hair|smidge|smidgen|tad|touch|notch|fraction|shade|whisker)|a tad|tad"
     r"|a hair's breadth", 1.2),
    (r"ever so slightly|(?:just )?barely|marginally|very slightly", 1.15),
    (r"(?:quite |rather )?a lot|lots|loads|a great deal|a ton|tons|heaps", 2.5),
    (r"fastest|quickest|slowest|hardest|softest|gentlest|lightest|firmest|strongest|weakest"
     r"|way too|far too|much too"
     r"|way(?= (?:more|less|too|\w+er\b))|far(?= (?:more|less|\w+er\b))"
     r"|by far|so much|a whole lot|extremely|super|hugely|massively"
     r"|as (?:\w+ )?as (?:you can|possible)|really really|tremendously|drastically"
     r"|dramatically|enormously|immensely|incredibly|unbelievably|insanely|ridiculously"
     r"|hugely|as much as (?:you can|possible)", 3.0),
    (r"quite a bit|a fair bit|a good bit|a fair amount|a good amount|quite a lot", 1.9),
    (r"(?<=it )way(?= (?:down|up)\b)|^way(?= (?:down|up)\b)", 2.5),  # "slow it way down"
    (r"(?:a )?(?:little |wee |small )?bit|a little|(?<!a )(?<!very )(?<!the )(?<!my )little"
     r"(?= \w+er\b| more\b| less\b)"
     r"|slightly|somewhat|a touch"
     r"|just a little"
     r"|a smidge|kind of|kinda|sort of|a little more|a little less|mildly|gradually|moderately"
     r"|not (?:too |that |so )?much|not a lot|a little bit|a tiny bit more"
     r"|not quite (?:so|as)", 1.4),
    (r"much|really|very|quite|significantly|considerably|substantially|a good deal|plenty"
     r"|seriously|totally|too too|noticeably", 2.5),
)

# Exact factors from numbers and number words ("twice", "by half", "20 percent").
_NUM_WORDS = {"two": 2.0, "three": 3.0, "four": 4.0, "five": 5.0, "six": 6.0, "seven": 7.0,
              "eight": 8.0, "nine": 9.0, "ten": 10.0, "hundred": 100.0, "a hundred": 100.0,
              "one and a half": 1.5, "1.5": 1.5}

# Words that flip a cue: "not so fast", "less hard", "stop rushing", "too fast".
NEGATIONS = ("not", "never", "stop", "quit", "without", "nor")

# Said of the motion, complaints of speed that hold their own way (so also in FINAL_CUES below)
IN_A_RUSH = r"(?:a bit of a|such a|a real|all a|in a|in such a|too much of a) (?:rush|hurry)"
# "it's all a bit rushed", "kind of rushed" (not "I don't feel rushed")
RUSHED = (r"(?<!not )(?<!never )(?:is|are|feels|feel|seems|seem|was|all|bit|little|of|so|too"
          r"|very) rushed")

# Quantity cues: (regex, quantity, sign). sign +1 means "more of it" (faster, harder, closer,
# up), -1 "less of it". Complaint words ("too fast") flip the sign in the parser.
VELOCITY_CUES: tuple[tuple[str, int], ...] = (
    (r"(?:whizz|zipp|zoom|rush|dash|rac|fly|hurry)\w* (?:about|around)"
     r"(?: all over the place)?", +1),  # "you're whizzing about all over the place": too fast
    (r"in (?:about |roughly |around )?half the time", +1),
    (IN_A_RUSH, -1),
    (RUSHED, -1),
    (r"(?:take|taking|takes) (?:twice|double) as long", -1),
    # "stop at the bowl a bit longer", "take longer over it": more time there, i.e. slower
    (r"(?:a (?:bit|little|touch|tad|moment|second) |much |a lot |a few seconds )?longer"
     r"(?! than| strokes?| sweeps?| way| distance)", -1),
    (r"(?:there is |there are |there will be )?(?:in )?no (?:rush|hurry|need to (?:rush|hurry"
     r"|race|dash|zoom|charge|belt|gallop))|hold your horses",
     -1),
    (r"(?:race|racing|dash|dashing|charge|charging|shoot|shooting|zoom|zooming|whizz|whizzing"
     r"|scoot|scooting|bolt|bolting)(?= off\b)", +1),  # "don't race off afterwards"
    (r"(?:whizz|whiz|zip|zoom|nip|shoot|dash|scoot|race)(?:es|zes|s|ing|zing|ping|ting)?"
     r"(?: (?:straight |right )?(?:back (?:out|off|away|home)|off|away|out)\b(?! from\b)"
     r"|(?= (?:straight |right )?back to\b))", +1),
    # (not "scoot away from it a smidge": a move away from a place; the trip back is the stage's)
    (r"(?:a bit |a little )?sharpish|hustle|hustling", +1),  # "come in a bit sharpish"
    (r"speed (?:it |things |this )?(?:up|along)|(?:zip|zipping|whizz|whizzing|zoom|zooming|race"
     r"|racing|breeze|breezing) (?:along|past|through|by)|hurry(?: up)?|rush(?:ing|ed)?"
     r"|pick up the pace|hurr(?:ying|ied|ies)(?= me| us| him| her)"
     r"|spend (?:a bit |a little |much |a lot )?less time|do not linger|do not dwell"
     r"|(?:a bit |a little |much |a lot )?less time(?= (?:on|at|near|around|in|by|with))"
     r"|(?:not|do not stay|do not spend) (?:so|as|that) long"
     r"|(?:do not|not|never|no need to) (?:stay|wait|pause|hold|linger|remain|sit|hover|hang"
     r"|dwell)(?: there| here| around)? (?:so|as|that|too) long"
     r"|(?:stay|wait|pause|hover|hold|linger|dwell|sit|hang)(?:s|ing)?(?: there| here| around)?"
     r" too long"
     r"|pick (?:it|the pace|things) up|step it up|accelerate|get a move on"
     r"|dragg?(?:ing|s)?(?: on)?(?! (?:on |at |across )?(?:my|the|your|it|them|that|this)\b)"
     r"|taking (?:forever|too long|ages|so long)|too long"
     r"|takes? (?:an age|ages|forever|an eternity|a lifetime)"
     r"|like a (?:snail|turtle|tortoise)|snail pace", +1),
    (r"(?:go|going|take it|nice and|keep it|more) stead(?:y|ily|ier)"
     r"|^(?:and |just )?steady(?= (?:past|round|around|by|over|near|at|as|when|with)\b|$)"
     r"|slow(?:ed|s|ing)? (?:it |things |this |yourself )?down|take (?:your|its|it|more|the) time"
     r"|spend (?:a bit |a little |much |a lot |some )?(?:more|extra|longer) time|linger(?:ing)?"
     r"|hang(?:ing)? (?:about|around)"
     r"|dwell(?:ing)?|(?:stay|wait|pause|hold|remain) (?:a bit |a little |much |a lot )?longer"
     r"|take longer|(?:give|leave|allow) (?:me |it )?(?:a bit |a little |some )?(?:more|extra) time"
     r"|(?:give|leave|allow) me (?:a|one|another) (?:second|moment|minute|sec|mo|breather)"
     r"|wait (?:a|one) (?:second|moment|minute|bit|sec|mo)(?= (?:before|between|after))"
     r"|decelerate|ease (?:off|up) (?:on )?the (?:speed|pace)", -1),
    (r"fast(?:er)?|quick(?:er|ly)?|rapid(?:ly)?|speedi(?:er|ly)|speedy|brisk(?:er|ly)?"
     r"|swift(?:er|ly)?|hast(?:y|ier)|zippier|nippier|nippy|sluggish|snappier|fastest|quickest"
     r"|abrupt(?:ly)?|sudden(?:ly)?|sharpish|pronto", +1),
    (r"shift yourself|get a shift on|look lively|chop chop|step on it", +1),  # hurry up
    (r"slow(?:er|ly|est)?|leisurely|unhurried|steadier|dawdl(?:e|ing)|dither(?:ing)?"
     r"|creep(?:ing|s)?(?= (?:about|along|around|round|past|by|over|up|in)\b)"
     r"|crawl(?:ing|s)?(?= (?:about|along|around|round|past|by|over|like)\b|$)|at a crawl", -1),
)
# jabbing the spoon into the lips is too much force there (said as a complaint, also negated)
JAB_VERBS = r"jab|pok|prod|stab|ram|jam|shov"
JAB = r"(?:" + JAB_VERBS + r")\w* (?:the \w+ |it |that \w+ )?(?:into|against|at|in)"
# mashing a thumb, yanking a sock over a heel: too much force there
MASH = (r"(?:mash|squash|squish|crush|yank|wrench|tug)(?:es|ed|ing|s|g|ged|ging)?"
        r"(?: (?:it|that|the \w+))?"
        r"(?: (?:over|onto|on|into|against|at))?")
# "barely touch my nose" asked for (not "you're barely touching me"): as light as can be
BARELY_TOUCH = (r"^(?:please |just |and |so |now )?(?:barely|hardly|scarcely|only just"
                r"|only lightly|just lightly) touch\b")
# "not so much tugging", "less pressing": less of what presses
LESS_OF_IT = (r"(?:not so much|not as much|less|no more|too much|so much|less of the|enough)"
              r" (?:tugging|pulling|yanking|dragging|pressing|pushing|squeezing|scrubbing"
              r"|digging|grinding|pinching)")
# "you're pressing it too hard", "don't squeeze my wrist so much"
PRESSING_TOO_MUCH = (r"(?:press|push|scrap|scrub|rubb|grind|dig|squeez|pinch|grip)(?:ing|es|e|s)?"
                     r"(?: (?:it|that|the \w+|me|my \w+))? (?:too much|so much|too hard|so hard"
                     r"|way too much)")
# "I won't break", "I'm not made of glass": said to have it firmer
UNBREAKABLE = (r"(?:i (?:will|would) not break|i am not (?:made of (?:glass|china)|going to break"
               r"|(?:that |so )?(?:fragile|delicate))|(?:you|it) (?:will|would) not break me"
               r"|(?:i promise |honestly )?(?:it|that) (?:will|would) not hurt(?: me)?)")
FORCE_CUES: tuple[tuple[str, int], ...] = (
    # "I won't break", "I'm not made of glass": more force is fine
    (UNBREAKABLE, +1),
    (BARELY_TOUCH, -1),
    # "rub it in properly": rubbing in, said with "properly" or "really", is firmer
    (r"(?<=rub it in )(?:properly|really well|good and proper|more firmly)", +1),
    # dragging on a place is pulling on the skin there: less force (said as a complaint, also
    # negated: "don't drag on it like that")
    (r"(?:(?:dragg?|tugg?)(?:ing|s|ed)? (?:on|at)|pull(?:ing|s|ed)? at)"
     r"(?= (?:it|them|that|this|my|the|your)\b)", -1),
    (r"(?:press|push)(?:ing)?(?: (?:down|in))?(?: (?:a|a bit|a little|a tad|a touch|slightly|just"
     r"|somewhat|much|a lot|way|bit|little|tad|touch|notch))+ (?:more|harder|firmer|deeper)"
     r"(?! \w+ly| gentl| soft| light)", +1),
    (r"(?:press|push)(?:ing)?(?: (?:a|a bit|a little|a tad|a touch|slightly|just|somewhat|much"
     r"|a lot|way|bit|little|tad|touch|notch))* (?:less|lighter|softer)", -1),
    (LESS_OF_IT, -1),
    (PRESSING_TOO_MUCH, -1),
    (r"(?:press|push)(?:ing|es)? (?:a lot|that much|really hard|very hard)", +1),
    (r"press(?:ing)? (?:down )?(?:harder|more(?! \w+ly| gentl| soft| light| careful)|firmer|in)"
     r"|push(?:ing)? (?:harder|more(?! \w+ly| gentl| soft| light)"
     r"|in(?! (?:so|too|that) (?:far|deep)))"
     r"|dig(?:ging|s)? in(?:to)?|b(?:ear|ears|earing|ore) down|(?:press|push)(?:ing)? into"
     r"|(?:press|push)(?:ing)? (?:down )?(?:properly|firmly|good and hard)"
     r"|(?:really|properly|thoroughly|vigorously) (?:scrub|rub|scour|work at|go at|get into"
     r"|work (?:it )?into|work (?:it )?in)"
     r"|(?:a )?(?:proper|good|real|thorough|decent) (?:scrub|rub|clean|going over)"
     r"|lean(?:ing|s)? (?:on|into|onto) (?:it|that|this|there)|(?:really|properly) lean"
     r"|lean(?:ing|s)? (?:on|into|onto)(?= (?:my|the|your) )"
     r"|(?:a )?(?:proper|good|firm|real|decent|big) (?:tug|pull|yank|push|squeeze|scratch)"
     r"|(?:press|push)(?:ing|es)? down (?:into|on|onto)(?= (?:the|my|your|it) )"
     r"|(?:press|push)(?:ing|es)? (?:it |the \w+ |that )?(?:on|onto|against|down on|into)"
     r"(?= (?:the|my|your|it|that) )"
     r"|(?:press|push)(?:ing|es)? (?:it|that|the \w+) in(?! closer| (?:so|too|that) (?:far|deep))"
     r"|put (?:some )?(?:more )?(?:weight|muscle|effort) (?:into|in)", +1),
    (JAB + r"(?= (?:my|the|your) )", -1),
    (r"less of a (?:push|press|shove|squeeze)", -1), (r"more of a (?:push|press|squeeze)", +1),
    (MASH + r"(?= (?:my|the|your) )", -1),
    # "I'm getting a bit battered here": what the pressing does to the person
    (BATTERED, -1),
    (r"(?:be )?careful(?:ly)? (?:on|with|around|at|of)(?= (?:my|your|me)\b)"
     r"|ease (?:up|off)|go easy|easy (?:on|with|round|around|near|by|over)"
     r"|back off (?:the )?(?:pressure|force)|lighten up"
     r"|let up|take (?:it|things) easy|heavy handed", -1),  # ("heavy-handed": too hard, FINAL)
    (r"hard(?:er)?|firm(?:er|ly)?|strong(?:er|ly)?"
     r"|deep(?:er|ly)?(?! in(?:to)? (?:the|my|your)\b"
     r"(?! (?:muscles?|tissues?|knots?|flesh|skin)\b))"
     r"|heav(?:ier|y|ily)(?! handed)"
     r"|rough(?:er|ly)?|intense|vigorous(?:ly)?|(?<!in )tight(?:er|ly)?"
     r"(?! (?:bit|bits|spot|part|area|patch|place|muscle|muscles)\b)|forceful(?:ly)?|brutal"
     r"|snug(?:ger|ly)?|on the tight side"
     r"|hardest|firmest|strongest|deepest", +1),
    (r"loos(?:er|en|en it|en off)|loser|less tight|slacker"  # a bandage, a scarf: looser
     r"|timid(?:ly)?|tentative(?:ly)?|gentl(?:e|er|y|est)|soft(?:er|ly|est)?"
     r"|light(?:er|ly|est)?(?! the\b| a\b| my\b| up\b| it\b| some\b)|weak(?:er)?"
     r"|(?<!nothing )(?<!nothing very )tender(?:ly)?"
     r"|eas(?:ier|ily)"
     r"|delicate(?:ly)?|feather(?:y)?|softl?i?er|smoother", -1),
    (r"(?:barely|hardly|scarcely|not really|not even) touch(?:ing|es)?(?: me| it| my \w+)?", +1),
    (r"(?:can ?not|barely|hardly|scarcely|do not|can only just) feel (?:it|that|anything|you"
     r"|a thing|much|(?:the|your|this|that) \w+)", +1),
)
# Cues that already are complaints: their sign is final (no "too" / "is" flip).
FINAL_CUES = (BARELY_TOUCH + "|" + BATTERED_BODY +
              r"|(?:do not|not|never|no need to) (?:stay|wait|pause|hold|linger|remain|sit"
              r"|hover|hang|dwell)(?: there| here| around)? (?:so|as|that|too) long"
              r"|(?:stay|wait|pause|hover|hold|linger|dwell|sit|hang)(?:s|ing)?"
              r"(?: there| here| around)? too long"
              r"|(?:there is |there are |there will be )?(?:in )?no (?:rush|hurry"
              r"|need to (?:rush|hurry))|(?:barely|hardly|scarcely|not really|not even) touch"
              r"(?:ing|es)?(?: me| it| my \w+)?|dragg?(?:ing|s)?(?: on)?"
              r"(?! (?:on |at |across )?(?:my|the|your|it|them|that|this)\b)"
              r"|(?:dragg?|tugg?)(?:ing|s|ed)? (?:on|at)|pull(?:ing|s|ed)? at"
              r"|taking (?:forever|too long|ages|so long)|too long"
              r"|takes? (?:an age|ages|forever|an eternity|a lifetime)"
              r"|" + LESS_OF_IT + "|" + PRESSING_TOO_MUCH +
              r"|like a (?:snail|turtle|tortoise)|snail pace|sluggish|" + JAB + "|" + MASH +
              r"|heavy handed|" + UNBREAKABLE +
              r"|" + IN_A_RUSH + "|" + RUSHED +
              r"|(?:can ?not|barely|hardly|scarcely|do not|can only just) feel"
              r" (?:(?:the|your|this|that) )?\w+")
# Nouns that name a quantity; the direction then comes from a nearby verb/adjective.
QUANTITY_NOUNS: Mapping[str, str] = {
    "speed": "velocity", "pace": "velocity", "velocity": "velocity", "tempo": "velocity",
    "frequency": "velocity",
    "pressure": "force", "force": "force", "strength": "force", "intensity": "force",
    "weight": "force", "pressing": "force", "pushing": "force", "vigour": "force",
    "vigor": "force", "effort": "force", "nail": "force", "nails": "force",
    "tension": "force",  # a bandage, a stocking, a strap
    "downforce": "force", "down force": "force",
    "rate": "velocity",  # "scratch at double the rate"
}
NOUN_UP = (r"twice|(?:one and a half|\d+(?:\.\d+)?|two|three) times"
           r"|too little|too (?:low|weak|small|light|soft|gentle|slow)|not enough"
           r"|(?:is|are|seems|feels) (?:\w+ ){0,2}(?:low|weak)|(?:could|can) (?:not|barely) feel"
           r"|increase|increasing"
           r"|raise"
           r"|more|higher|boost|up|add|bump|crank|extra|greater"
           r"|double|triple|turn up|bring up|pump")
NOUN_DOWN = (r"(?<!and a )half|halve|a third of|thirds?|quarters?"
             r"|too much|hardly any|barely any|very little|almost no"
             r"|not (?:so|as|that|quite so|quite as) much|not (?:so|as|that) (?:strong|hard|firm)"
             r"|minimal|too (?:strong|high|big|intense|hard|heavy|fast|quick)"
             r"|excessive|decrease|(?:is|are|seems|feels|got) (?:\w+ ){0,2}(?:high|strong|intense)"
             r"|decreasing|reduce"
             r"|reducing|lower|less|fewer|down|drop|cut|lessen"
             r"|turn down|bring down|halve|minimi[sz]e|lighten|ease")

# Position cues.
ATTRACT = (r"closer|nearer|(?<!this )(?<!that )close|near|toward(?:s)?|approach|in closer|come in"
           r"|move in|get in"
           r"|lean in|stay (?:on|with)|focus (?:on|more on)|concentrate on"
           r"|more on(?! (?:that|it|this)\b)|over to"
           r"|go to|move to|aim for|head (?:for|to)")
REPEL = (r"crowd(?:ing|s)?(?= (?:the|my|your|his|her) | (?:it|them)\b)|"  # "don't crowd the cuff"
         r"(?<!of )(?<!the )(?<!some )(?<!any )"  # (not "a ring of dust round the jar": a noun)
         r"(?:go|move|steer|route|detour|navigate|wipe|work|clean|dust|polish|sweep|mop|scrub)"
         r" a?round(?! (?:to|towards?|the front|the back|more|further)\b)|steer clear"
    r"|(?<!scrubbing )(?<!rubbing )(?<!scratching )(?<!working )(?<!wiping )(?<!polishing )away"
         r"|leave (?:the|my|that|this|your) (?:\w+ ){1,2}alone|skip|miss(?: out)?(?= (?:the|my))"
         r"|pull(?:ing)? (?:\w+ ){0,2}back|short of|stop before"
         r"|further from|farther from|(?:long|good|fair|safe|decent) way (?:away )?from"
         r"|(?:further|farther|well|right) out from"
         r"|back off|back away|keep (?:your |some )?distance"
         r"|give me (?:some |more )?(?:space|room)|avoid|keep clear|clear of"
         r"|(?:keep|stay) (?:well |nicely |right )clear"
         r"|keep (?:the|my|your|that|this) (?:\w+ ){1,2}(?:well |nicely |right )?clear\b"
         r"|(?:keep|stay|get) (?:it )?out of(?= (?:the|my|your) )"
         r"|(?:keep|stay|hold)(?: it| the \w+)?(?: well| right| way)? back"
         r"(?: a bit| a little| a touch| slightly)? from"
         r"|mind(?= (?:the|my|your) )"
         r"|(?:stay|keep|get|move|come)(?: (?:it|that|the \w+))?"
         r"(?: (?:a bit|a little|a touch|well|right|further|farther|even|more)){0,2}"
         r" off(?= (?:the|my|your|of) )"
         r"|stay off|keep off"
         r"|(?:barg|bash|blund|crash|bump|knock|shov|nudg|push)\w*(?: into| against)?"
         r"(?= (?:the|my|your) \w+(?: \w+)? (?:about|around|over|aside|out of the way)\b)"
         r"|barg\w* into|blunder\w* into|crash\w* into"
         r"|(?:hitting|bumping|knocking|banging|bashing|catching"
         r"|clipping|scraping|brushing against|(?<!only )(?<!just )(?<!barely )skimming|grazing)"
         r"(?= (?:(?:right|straight|smack) (?:on|onto) (?:the point of )?)?(?:my|the|your|into"
         r"|against) )"
         r"|(?:poking|jabbing|prodding)(?= (?:my|your) )"
         r"|crowding|crowd(?:s|ed)? (?:me|my)|(?:right )?up (?:in|into) my face|in(?:to)? my face"
         r"|on top of me|breathing down"
         r"|(?:a bit|a little|bit|quite|rather|very|really|awfully|awful|pretty|a touch|kinda"
         r"|kind of"
         r"|sort of|a tad) (?:close|near)"
         r"(?= (?:to|by)\b)|(?:further|farther|more) (?:back|away) from"
         r"|(?<!is )(?<!that )(?<!it )not (?:right|directly|exactly|straight) on"
         r"(?= (?:the|my|your) )"
         r"|(?:move|get|come|lift|ease|shift|slide|step|edge|inch) off (?:it|that|there|of it)\b"
         r"|(?:less|not so much|not as much|not too much)(?: time)? (?:on|at|around|near)"
         r"(?= (?:my|the|your) )"
         r"|not (?:quite |really |all )(?:so|too|that) (?:close|near)"
         r"|too close|so close|off (?:of )?my|distance|further away|farther away|not near"
         r"|(?:too|so) near|not (?:so|too|that) (?:close|near)"
         r"|(?:so|too|that|as) (?:far|deep)(?: in| into| inside)"
         # "going too far out towards my temple", "not so far round toward my hip": overshooting
         r"|(?:too|so|that|as|less) far(?: (?:out|over|round|around|across|in|up|down|along))?"
         r" (?:toward|towards|to|into|onto|at)(?= (?:the|my|your|his|her) (?!left\b|right\b))"
         r"|(?<=\w )in (?:so|too|that) (?:far|deep)"
         r"|(?:more|some|a bit more|a little more|extra|enough) (?:space|room|clearance)"
         r"|(?:increase|widen|bigger) (?:the |your )?(?:clearance|distance|gap|space)"
         r"(?= (?:from|to|around|round|near|by)\b)"
         r"|give (?:me|it|my \w+|the \w+|your \w+)(?: \w+){0,3} (?:space|room|clearance|berth)")
UP_WORDS = (r"further up|farther up|higher up|higher|up(?:ward|wards)?|above|upper|raise"
            r"|(?<=too )high|(?<=so )high")
DOWN_WORDS = (r"further down|farther down|lower down|lower|down(?:ward|wards)?|below|beneath"
              r"|(?<=too )low|(?<=so )low")
SHIFT_DIRS: Mapping[str, str] = {
    "left": "left", "right": "right", "forward": "forward", "forwards": "forward",
    "ahead": "forward", "front": "forward", "backward": "back", "backwards": "back", "back": "back",
    "up": "up", "upward": "up", "upwards": "up", "higher": "up", "down": "down",
    "downward": "down", "downwards": "down", "lower": "down", "top": "up", "bottom": "down",
}

# Body words -> the base name used by bridge_hri.landmarks (chains and groups).
BODY_WORDS: Mapping[str, str] = {
    "hand": "hand", "hands": "hand", "palm": "hand", "fingers": "fingers", "finger": "fingers",
    "wrist": "wrist", "wrists": "wrist", "forearm": "forearm", "forearms": "forearm",
    "lower arm": "forearm", "elbow": "elbow", "elbows": "elbow", "upper arm": "upper arm",
    "bicep": "upper arm", "biceps": "upper arm", "arm": "arm", "arms": "arm",
    "shoulder": "shoulder", "shoulders": "shoulder", "mouth": "mouth", "lips": "mouth",
    "gob": "mouth",
    "lip": "mouth", "face": "face", "chin": "chin", "cheek": "cheek", "cheeks": "cheek",
    "nose": "nose", "jaw": "jaw", "teeth": "teeth", "head": "head", "forehead": "forehead",
    "eyes": "eye", "eye": "eye", "eyebrow": "eyebrow",
    "neck": "neck", "chest": "chest", "stomach": "stomach", "belly": "stomach",
    "tummy": "stomach", "belly button": "stomach", "bellybutton": "stomach", "navel": "stomach",
    "tummy button": "stomach", "abdomen": "stomach", "ribs": "chest", "rib": "chest",
    "ribcage": "chest", "rib cage": "chest", "waist": "waist", "hip": "hip", "hips": "hip",
    "leg": "leg",
    "legs": "leg", "thigh": "thigh", "knee": "knee", "knees": "knee", "shin": "shin",
    "ankle": "ankle", "ankles": "ankle", "foot": "foot", "feet": "foot", "toes": "toes",
    "lower leg": "lower leg", "torso": "torso", "skin": "skin",
    "back": "back", "lower back": "lower back", "upper back": "upper back",
    "small of my back": "lower back", "small of the back": "lower back",
    "shoulder blade": "shoulder blade", "shoulder blades": "shoulder blade",
    "shoulderblade": "shoulder blade", "calf": "calf", "calves": "calf", "kneecap": "knee",
    "kneecaps": "knee", "knee cap": "knee",
    "heel": "foot", "heels": "foot", "sole": "foot", "instep": "foot", "toe": "toes",
    "big toe": "toes", "big toes": "toes", "little toes": "toes", "shins": "shin",
    "shinbone": "shin", "shin bone": "shin", "thighs": "thigh",
    "thumb": "fingers", "thumbs": "fingers", "knuckles": "hand", "knuckle": "hand",
    "palms": "hand", "armpit": "shoulder", "collarbone": "shoulder", "temple": "forehead",
    "brow": "forehead", "eyebrows": "eyebrow", "nostrils": "nose", "chins": "chin",
    "lower lip": "mouth", "upper lip": "mouth", "tongue": "mouth", "gums": "mouth",
    "fingertips": "fingers", "fingertip": "fingers", "upper arms": "upper arm", "ear": "ear",
    "ears": "ear", "earlobe": "ear", "ankle bone": "ankle", "anklebone": "ankle",
    "scalp": "head", "crown": "head", "hairline": "forehead", "nape": "neck", "throat": "neck",
    "jawline": "jaw",
    "temples": "forehead", "eyelid": "eye", "eyelids": "eye", "bum": "hip", "backside": "hip",
    # anatomy a care scene may name that has no chain of its own: the nearest part that has one
    "stump": "shin", "residual limb": "shin", "sternum": "chest",
    "breastbone": "chest", "spine": "back", "tailbone": "lower back", "coccyx": "lower back",
    "sacrum": "lower back", "buttock": "hip", "buttocks": "hip", "groin": "hip", "pelvis": "hip",
    "underarm": "shoulder", "achilles": "ankle", "hamstring": "thigh", "quad": "thigh",
    "quads": "thigh",
}
LIMB_BASES = frozenset({"fingers", "hand", "wrist", "forearm", "elbow", "upper arm", "shoulder",
                        "toes", "foot", "ankle", "shin", "calf", "knee", "thigh", "hip", "arm",
                        "leg",
                        "lower leg"})

# Common object synonyms (scene landmarks are free text).
OBJECT_SYNONYMS: Mapping[str, tuple[str, ...]] = {
    # keyed by a landmark name's last word; what else people call it
    "mug": ("cup", "coffee", "tea"), "cup": ("mug", "glass", "coffee", "tea"),
    "glass": ("cup", "tumbler", "drink"), "glasses": ("specs", "spectacles"),
    "tumbler": ("glass", "cup"), "bottle": ("flask",),
    "laptop": ("computer", "notebook", "pc"), "computer": ("pc", "laptop"),
    "monitor": ("screen", "display", "computer"), "screen": ("monitor", "display"),
    "display": ("screen", "monitor"), "television": ("tv", "telly", "screen"),
    "tv": ("telly", "television", "screen"), "keyboard": ("keys",), "phone": ("cellphone",
                                                                             "mobile"),
    "lamp": ("light",), "light": ("lamp",), "plate": ("dish",), "vase": ("flowers", "flower"),
    "bowl": ("dish", "scoop", "scooping", "scoops", "dip", "dipping"),
    "plant": ("pot", "plants", "flowers", "greenery"), "flowerpot": ("plant", "pot"),
    "book": ("books", "novel"), "books": ("book",), "spoon": ("utensil",),
    "stove": ("hob", "cooker", "oven", "range", "burner"), "hob": ("stove", "cooker"),
    "oven": ("stove", "cooker"), "cooker": ("stove", "hob", "oven"),
    "sink": ("basin", "washbasin"), "basin": ("sink",), "tap": ("faucet",), "faucet": ("tap",),
    "fridge": ("refrigerator",), "refrigerator": ("fridge",), "kettle": ("jug",),
    "latch": ("catch", "handle", "lock"), "handle": ("knob",), "knob": ("handle",),
    "rail": ("rod", "pole", "bar"), "rod": ("rail", "pole"), "pole": ("rail", "rod"),
    "iv": ("drip",),
    "curtain": ("curtains", "drapes"), "curtains": ("curtain", "drapes"),
    "sofa": ("couch", "settee"), "couch": ("sofa", "settee"), "chair": ("seat",),
    "seat": ("chair",), "pillow": ("cushion",), "cushion": ("pillow",),
    "remote": ("controller", "clicker"), "picture": ("photo", "painting", "frame"),
    "photo": ("picture", "photograph"), "painting": ("picture",),
    "hook": ("peg", "hanger"), "switch": ("button",), "button": ("switch",),
    "dispenser": ("pump",), "joystick": ("controller", "control", "stick", "controls"),
    "soap": ("dispenser", "pump"),
    "pill": ("tablets", "tablet", "pills", "medication", "meds", "medicine"),
    "pills": ("tablets", "tablet", "medication", "meds", "medicine"),
    "detergent": ("soap",), "drawer": ("draw",), "dial": ("knob", "control", "switch"),
    "rim": ("edge", "lip"), "bin": ("trash", "rubbish", "garbage"), "trash": ("bin",),
    "box": ("container", "crate"), "container": ("box", "tub"), "tin": ("can",), "can": ("tin",),
    "jar": ("pot",), "sticker": ("decal", "label"), "label": ("sticker",),
    "vise": ("vice", "clamp"), "vice": ("vise", "clamp"), "clamp": ("vise", "vice"),
    "wheel": ("steering",), "dashboard": ("dash",), "vent": ("grille", "grill"),
    "mirror": ("looking glass",), "toolbox": ("tools",), "clock": ("timer",),
    "spool": ("reel", "bobbin"), "spools": ("reels", "bobbins"), "reel": ("spool", "bobbin"),
    "reels": ("spools", "bobbins"), "thread": ("cotton",), "scissors": ("shears",),
    "telephone": ("phone", "landline", "receiver"), "armrest": ("arm", "arms"),
    "headboard": ("head",), "microscope": ("scope",),
    "umbrella": ("brolly", "parasol"), "parasol": ("umbrella", "brolly"),
}

# Conversation references.
UNDO = (r"undo|un do|(?:maybe|perhaps|actually|on second thoughts?),? not(?: (?:that|then))?$"
        r"|on second thoughts?|second thoughts"
        r"|go back(?! a little| a bit| slightly| partway| some| a touch| halfway)"
        r"|back to (?:the )?(?:old|original|previous|first) (?:way|one|setting|speed|pressure)"
        r"|forget (?:that|it|this|what i (?:just )?said|about it|i said that)"
        r"|never ?mind|cancel (?:that|it|the last)|revert|scratch that"
        r"|take (?:that|it) back(?! down| up| a little| a bit| slightly| some)"
        r"|put (?:that|it|things|everything) back(?= *$|,| please| then| again| the way| how| as"
        r"| to how| to the way| like)"
        r"|i did not mean (?:that|it)|(?:that is|that was|it is) not (?:what|the \w+) i"
        r" (?:meant|wanted|said|am after|was after|had in mind|asked for)"
        r"|let us not do that"
        r"|(?:go|get|put it) back to (?:how|the way) (?:fast|quick|slow|hard|firm|gentle|soft)"
        r" (?:you were|it was)(?: going| pressing| doing it)?(?: before)?"
        r"|(?:scrap|ditch|drop|bin|cancel|undo|lose) (?:that|it|the last (?:one|change|thing)"
        r"|what i (?:just )?said)(?= |$|,)(?! again| down| lower| more| further| a bit| a little"
        r"| a notch| a touch| slightly| some)"
        r"|reverse (?:that|it|the last)|put it back"
        r"|roll (?:that|it|this)(?: one| last one| change)? back|roll back(?: (?:that|the last))?"
        r"|(?:go|change it|set it) back to (?:how|the way|what) it was"
        r"|(?:back to|like) (?:before|how it was|the way it was|normal)|the way it was|as it was"
        r"|go back to before|i changed my mind|ignore (?:that|what i said)|disregard (?:that|it)"
        r"|(?:was|it was|it felt|that was|that felt) better (?:(?:on|at|in|with|near|around|round"
        r"|by|for) (?:that|this|the|my|your) \w+ )?before"
        r"|(?:liked|preferred|prefer) (?:it )?(?:better )?(?:before|the"
        r" way it was|how it was)|(?:change|put|set|turn) it back|back the way it was"
        r"|(?:put|set|turn|bring|change|take|get) (?:it|that|this|things|everything|the \w+)"
        r"(?: \w+)? back(?: to)?(?: how| the way| what| where)? (?:it|they|that) (?:was|were|used)"
        r"|back to (?:how|the way|what|where) (?:it|they|you) (?:was|were|used to be|started)"
        r"|back (?:where|how) (?:it|they) (?:was|were)"
        r"|(?:the way|how) you had (?:it|that|them)(?: before)?|as you had it"
        r"|(?:the )?(?:old|original|previous|earlier|usual) (?:speed|pace|pressure|force|way"
        r"|setting|position) (?:again|back)|as (?:it|they) (?:was|were) before"
        r"|restore (?:it|that|the \w+)"
        r"|(?:the|that) (?:old|original|previous|earlier|former|usual|normal) (?:way|one|setting"
        r"|speed|pace|pressure|force|version)|(?:that|this|it) (?:is|was|got|feels) (?:even |much "
        r"|a lot |way )?worse|worse (?:now|than before)")
# every change of the session undone ("put it back how it was at the beginning")
RESET = (r"(?:how|the way|where|what) (?:it|things|everything|you|they) (?:was|were|started"
         r"|used to be)(?: \w+)? (?:at the (?:very )?(?:beginning|start)|originally|to begin with"
         r"|at first|in the first place|when we started)"
         r"|(?<!zip )(?<!whizz )(?<!whiz )(?<!nip )(?<!dash )(?<!rush )(?<!hurry )(?<!scoot )"
         r"(?<!zoom )(?<!pop )"  # ("zip back to the start" once done: the trip, quicker)
         r"back to (?:the )?(?:very )?(?:beginning|start|original)(?! of)(?= *$| please|,)"
         r"|back to square one|(?:start|begin) (?:again |over )?from scratch"
         r"|undo (?:everything|all (?:of )?(?:that|it|those|them|the changes|my changes))"
         r"|all the way back(?= *$| to (?:how|the way|the start|the beginning|normal))"
         r"|reset (?:everything|it|all|the lot)|(?:the|your) original settings?")
OTHER_WAY = (r"(?:the )?other way(?: around| round)?|(?:the )?opposite(?: way| direction)?"
             r"|not that way"
             r"|wrong (?:way|direction)|other direction|reverse direction"
             r"|i (?:meant|said) the opposite")
PARTIAL_UNDO = (r"too much|(?:a bit|a little|slightly|just a bit) too (?:much|far)|overdid it"
                r"|overshot|overshoot|you have overshot"
                r"|overdoing it|overdone it|overdo it"
                r"|(?:a|a little|just a) bit much|a little much"
                r"|not (?:quite )?(?:that|so|as|this) (?:much|far)|went too far|that is too far"
                r"|not (?:quite )?(?:that|this) (?:quick|fast|slow|hard|soft|gentle|firm|rough"
                r"|light|heavy|strong)\b"
                r"|too far|back a (?:little|bit)|go back (?:a little|a bit|slightly|partway)"
                r"|(?:a bit|a little|halfway) back|tone it down|dial it (?:back|down)"
                r"|back it (?:off|down)|rein it in"
                r"|(?:somewhere |something )?in between(?: the two)?$"
                r"|(?:somewhere|something) in between|in between the two"
                r"|(?:go )?back up (?:a touch|a bit|a little|slightly|a tad)"
                r"|halfway|half way|middle ground|meet (?:me )?(?:in the middle|halfway)"
                r"|split the difference|(?:go|come) halfway back"
                r"|halve (?:it|that|this)|half (?:of )?that")
MORE = (r"(?:a bit |a little |bit |some )?more (?:over )?(?:that way|in that direction)"
        r"|(?:further|farther) (?:over )?that way|the same way again|more|again|keep going"
        r"|even more|further|some more|a bit more|a little more|same again"
        r"|do (?:that|it) again|once more|do more|keep it up|continue|still not enough"
        r"|not enough|more of that|still|that direction|go on|turn it up"
        r"|(?:bump|crank|ramp|jack|kick|knock|notch) (?:it|things|that) (?:right |all the way )?up"
        r"|more on (?:that|it|this)"
        r"|(?:increase|boost|raise|amplify|intensify|strengthen|up) (?:it|that|this|them)"
        r"|(?:double|triple) (?:it|that|this)|twice that|do (?:it|that) twice"
        r"|(?:another|one more|a further) (?:step|notch|level|bit|little bit|touch|go|dose|round)"
        r"(?: up| on that| of that)?"
        r"|another \d+ ?percent|another (?:half|third|quarter)")
LESS = (r"less|a bit less|a little less|turn it down|not as much|fewer"
        r"|(?:dial|wind|crank|ramp) (?:it|things|that) (?:down|back)"
        r"|(?:reduce|decrease|lessen|lower|cut|soften|weaken|scale back|tone down) (?:it|that|this"
        r"|them)(?! down| up)|(?:reduce|decrease|lessen|cut back|scale back|scale down)(?= |$)"
        r"|(?:knock|take|shave|trim) (?:a (?:bit|little|touch|tad|smidge|little bit) |some )?"
        r"(?:more )?off(?: (?:it|that|this|again))?")  # "knock a little more off that"

# An utterance with these and no cue is an unclear request about the motion (ask, never act).
UNCLEAR = (r"(?:pull|mak)(?:s|es|ed|ing)? (?:a|such a|that|this|a funny) face|grimac\w*"
           r"|making me (?:a bit |a little |rather |quite |really |so |very )?(?:nervous|anxious"
           r"|uneasy|jumpy|twitchy|uncomfortable|wary|tense|edgy)"
           r"|winc(?:e|es|ed|ing)\b"
           r"|(?:feel|look|seem|sound)(?:s|ing|ed)? (?:(?:a bit|a little|rather|quite|very|kind of"
           r"|ever so|really|so|a little bit|all) )?"
           r"(?:weird|strange|odd|off|wrong|bad|funny|not right|uncomfortable|iffy|dodgy|peculiar"
           r"|unusual|not normal)"
           r"|something about .* (?:is|feels|seems) (?:a bit )?(?:off|wrong|not right|weird|odd)"
           r"|(?:coming|turning) out (?:how|the way) i"
           r"|(?:does not|do not|not|did not) sit (?:right|well)(?: with me)?"
           r"|(?:is not|are not|not) sitting (?:right|well)|not quite it\b"
           r"|(?:funny|odd|strange|weird|peculiar) (?:feeling|sensation)"
           r"|stop(?:ping|s)? and start(?:ing|s)?|jerky|juddering|stuttering|go smoothly"
           r"|(?:sort|kind) of,? no$|(?:was not|is not|not) (?:very |that |so )?nice\b"
           r"|\bawkward\b|not (?:really |quite )?hitting the spot"
           r"|(?:is|that is|it is) not (?:quite |really )?working"
           r"|(?:does|do|did) not (?:like|love|enjoy) something about"
           r"|(?:is|that is|it is|this is) not (?:very |that |so |really |too )?"
           r"(?:comfy|comfortable|pleasant)|do not know about (?:this|that|it)"
           r"|not sure about (?:this|that|it)"
           r"|(?:pass|stroke|wipe|go|one|round) (?:was|is|felt|feels) (?:a bit |a little |rather )?"
           r"(?:off|wrong|weird|odd|funny)\b"
           r"|(?:is|that is|it is|this is) not (?:really |quite )?doing (?:much|anything|a lot)"
           r" for me"
           r"|in two minds|(?:does not|do not|did not) feel (?:how|like|the way) it (?:normally"
           r"|usually) (?:does|did|feels)|not (?:how|like|the way) it (?:normally|usually)"
           r" (?:is|feels|goes)"
           r"|(?:is|that is|it is) not (?:really |quite )?doing it(?: for me)?\b"
           r"|i do not (?:really )?care for (?:that|this|it)"
           r"|i (?:can not|could not|would not) (?:say|pretend) (?:that )?i (?:care for|like|love"
           r"|enjoy|am (?:keen on|fond of|happy with|a fan of)) (?:that|this|it)"
           r"|i do not (?:think i )?(?:like|enjoy) (?:that|this|it)(?: very much| much| at all)?$"
           r"|^(?:is|was) (?:it|that|this|the \w+) (?:meant|supposed) to (?:be )?"
           r"(?:do|doing|go|going"
           r"|move|moving|feel|press)|^should (?:it|that|this|you) be (?:doing|going|moving)"
           r"|^(?:oh,? |ugh,? )?i (?:really )?(?:hate|do not like|can not stand|dislike)"
           r" (?:this|that"
           r"|it(?: when you do that)?|how (?:that|this|it) feels)$"
           r"|not doing (?:anything|much|it) for me"
           r"|i do not know(?:,)? (?:it is )?(?:funny|odd|weird)"
           r"|it is (?:just )?(?:funny|odd|weird)$|(?:a bit|just),? i do not know\b"
           r"|(?:does not|do not|not|did not) (?:feel|look|seem|sound)"
           r" (?:so |very |quite |at all )?"
           r"(?:good|right|great|nice|okay|ok|correct)|uncomfortable"
           r"|(?:do not|not) know about (?:this|that|it)|not (?:so |too |really |entirely )?sure"
           r" (?:about|of) (?:this|that|it)|unsure|uncertain|not convinced|iffy|dodgy"
           r"|^(?:eh|meh|hmph|pfft|nah)$|^meh\b|(?:a bit|a little|kind of|sort of|feels?|feeling)"
           r" funny|not quite(?: it| there| right)?(?: yet)?$|something else|another way"
           r"|(?:a )?different"
           r" way|irritat\w*|^(?:that|it|this) is (?:a lot|a bit much|too much)$"
           r"|not (?:really |quite |exactly )?(?:where|the (?:right )?(?:spot|place|bit))"
           r"|not (?:so |too |really |entirely )?sure (?:that|if|whether|it|this|i|about)"
           r"|^(?:a bit |a little |just )?(?:to|over to) (?:the|one) side$|^over a bit$"
           r"|^a bit over$|^(?:move )?over(?: a bit| a little)?$"
           r"|spill(?:s|ing|ed)?|dripp?(?:ing|ed|s)?|shak(?:ing|y)|wobbl(?:e|ing|y)|jerky"
           r"|(?:have|got) (?:my |some )?doubts|not (?:so |too |that |very |really )?(?:keen|fond)"
           r"|not (?:a |much of a |really a )?fan"
           r"|not (?:really |quite |exactly )?(?:doing it|working|cutting it) for me"
           r"|(?:does|do) nothing for me|not my (?:thing|cup of tea)"
           r"|something (?:is |feels |seems |looks )?"
           r"(?:a bit |a little |slightly |just |not quite )?(?:off|wrong|not right|weird|funny"
           r"|strange)|watch out|look out|watch it|mind (?:the|my|your)"
           r"|careful (?:of|with|around|near|by)|steady on|whoa+|woah+|easy (?:now|there)"
           r"|not (?:right|good|great|quite right|comfortable|nice|ideal|working)"
           r"|weird|strange|odd|something is off|off somehow|i do not like"
           r"|do not (?:much |really |quite |particularly |at all )?like"
           r"|(?:can|could|would) you (?:change|adjust|fix|do something|tweak)"
           r"|change (?:it|that|this|something)"
           r"|adjust|fix (?:it|that|this)|different(?:ly)?|wrong"
           r"|not (?:quite |really |exactly )?like (?:that|this)"
           r"|not (?:how|the way) (?:my|the|you|it|she|he|they|i|we)\b"
           r"|hurt(?:s|ing)?|pain(?:ful)?|ouch|ow|ugh|hmm+|um+|uh+|what about|how about"
           r"|careful(?:ly)?|(?<!getting )(?<!got )(?<!feeling )(?<!feel )(?<!is )(?<!are )"
           r"(?<!much )(?<!lot )better|improve|annoying|bother(?:s|ing)?|tickl(?:e|es|ing)"
           r"|stings?|pinch(?:es|ing)?|scratchy|itchy|too much|i (?:am|feel) not sure"
           r"|(?:a )?(?:bit|little) much|somewhere else|elsewhere|another (?:spot|place|area)"
           r"|(?:a )?different (?:spot|place|area|way)|not (?:there|that spot|here)"
           r"|something (?:is )?(?:off|wrong|not right)|not (?:how|what) i (?:wanted|meant|asked"
           r"|expected|had in mind|like|want)|not (?:happy|pleased|satisfied)|unhappy|dissatisfied"
           r"|not (?:look|seem|sound)(?:ing)? (?:too |very |that |so |all that |at all )?"
           r"(?:happy|pleased|comfortable|comfy|keen|sure|right)"
           r"|not (?:too|very|that|so|all that) (?:happy|pleased|comfortable|comfy|keen)"
           r"|\b(?:that|this|it) is not it\b"
           r"|(?:not|never) (?:quite |really |exactly )?(?:what|how) (?:i|it should)"
           r"|not (?:clean|done) (?:yet|enough)|still (?:dirty|wet|itchy|itches)"
           r"|missed (?:a |some )?spots?|(?:missed|missing|skipped) (?:a bit|some|bits|a patch)"
           r"|(?:more|less) (?:comfortable|pleasant)|nicer")

_COMPLAINT = re.compile(
    r"\b(?:too|overly|way too|far too|(?<!ever )so|excessively"
    r"|(?:startling|scary|frightening|alarming|shocking|worrying|unnerving|crazy|mad) how"
    r"|(?:is|are|am|feels|feel|seems|seem|was|were|going|moving|pressing|being|getting|looks"
    r"|going at it|going at me|coming at me|pressing on|comes|comes in|coming in|goes|moves"
    r"|finding it|find it|finds it|is all|it is all)"
    r"(?: (?:quite|very|really|pretty|kind of|kinda|a bit|a little|a touch|a tad|rather|way"
    r"|sort of|super|that|still|just|maybe|perhaps|a tiny bit|a wee bit|a teeny bit"
    r"|a little bit|a small bit|awful|terrible|dreadful|proper|real|mighty|bloody|damn"
    r"|(?!(?:only|really|nearly|actually|usually|normally|finally|probably|lovely)\b)\w+ly))"
    r"{0,3}"  # ("it's maybe a tiny bit fast", "it's just a wee bit quick")
    r"|(?<!when )(?<!while )(?<!whenever )(?<!as )(?<!if )(?<!once )(?<!before )(?<!after )"
    r"(?<!until )(?<!since )"
    r"(?:you are|you were|you have been|it is|it was|that is) \w+ing"
    r"(?: me| it| things| her| him| them| (?:my|the|your) \w+)?"
    r"(?: (?:quite|very|really|pretty|kind of|a bit|a little|rather|awfully))?"
    # ("you're dragging the material against my skin quite hard": with a grade after the place)
    r"|(?:you are|you were|you have been|it is|it was) \w+ing(?: it| (?:my|the|your|that|this)"
    r" \w+)?"
    r" (?:against|on|into|across|over|along|round|around|at|in) (?:me|(?:my|the|your) \w+)"
    r" (?:quite|very|really|pretty|kind of|a bit|a little|rather|awfully|ever so|so|far too"
    r"|way too))\s+$")


# ("so" before a comparative is "therefore": "my left is the bad one, so lighter on that side")
_STRICT_COMPLAINT = re.compile(r"\b(?:too|overly|way too|far too|excessively)\s+$")


def complaint_before(prefix: str, *, strict: bool = False) -> bool:
    """True when the text just before a cue makes it a complaint ("too fast" = slow down).

    Not ``strict``, a description counts too ("it is rough", "you are slow"); ``strict`` is for
    places, where "the itch is higher up" describes the goal rather than complains.
    """
    return bool((_STRICT_COMPLAINT if strict else _COMPLAINT).search(prefix))


def number_factor(text: str) -> float | None:
    """An exact factor named by a number phrase, as an increase (>1); None when there is none.

    "twice" / "two times" / "double" -> 2; "triple" -> 3; "by half" / "half" -> 2 (the parser
    applies the direction); "20 percent" -> 1.2; "1.5 times" -> 1.5.
    """
    m = re.search(r"(\d+(?:\.\d+)?)\s*(?:percent|per cent|%)", text)
    if m:
        p = float(m.group(1)) / 100.0
        return 1.0 + p if p > 0 else None
    m = re.search(r"(\d+(?:\.\d+)?|one and a half|two|three|four|five|six|seven|eight|nine"
                  r"|ten|a hundred|hundred)\s*(?:times|x)\b", text)
    if m:
        g = m.group(1)
        return _NUM_WORDS.get(g) or float(g)
    if re.search(r"\btwice\b|\bdouble\b|\bdoubled\b", text):
        return 2.0
    if re.search(r"\btriple\b|\btripled\b|\bthrice\b", text):
        return 3.0
    if re.search(r"\bhalf\b|\bhalve\b|\bhalved\b", text):
        return 2.0
    if re.search(r"\ba third\b|\bone third\b", text):
        return 3.0
    if re.search(r"\ba quarter\b", text):
        return 1.25
    if re.search(r"\b(?:a|one) fifth\b", text):
        return 1.2
    return None


def body_word_pattern() -> str:
    """Regex alternation of body words, longest first."""
    return "|".join(sorted((re.escape(w) for w in BODY_WORDS), key=len, reverse=True))
