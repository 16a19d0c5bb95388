"""Compiled patterns of the local parser: cues, scopes, stages, references, small talk.

Built once at import from the word lists in :mod:`.lexicon`; every pattern matches whole words
of normalized text (lower case, single spaces, commas kept).
"""

from __future__ import annotations

import re

from bridge_hri.interpret.local import lexicon as lx

_START = r"(?<![a-z0-9])"  # a word starts here
_END = r"(?![a-z0-9])"  # and ends here


def rx(pattern: str) -> re.Pattern[str]:
    """``pattern`` as whole words."""
    return re.compile(_START + "(?:" + pattern + ")" + _END)


VEL = tuple((rx(p), s) for p, s in lx.VELOCITY_CUES)
# force cues that are about speed when the clause talks about speed ("take it easier on the pace")
AMBIGUOUS = rx(r"eas(?:ier|ily|y)|ease (?:up|off)|go easy|easy on|take (?:it|things) easy"
               r"|lighten up|let up|calm\w*(?: down)?|relax\w*")
EASIER = rx(r"eas(?:ier|ily|y)")  # "take it easier": speed or force, by what else is said
EXCEPT = rx(r"except(?: for| at| near| around| on)?|apart from|other than|but not|excluding"
            r"|besides|not (?:at|near|around|on)|(?<=everywhere )but|(?<=everything )but")
EXCEPT_LEAD = re.compile(r"^(?:but |and )?(?:except|not|apart from|other than|excluding|besides"
                         r"|leaving out|skip)\b")
SPEED_TALK = rx(r"speed|pace|tempo|rush(?:ing)?|hurr(?:y|ying)|fast|quick(?:ly)?|slow(?:ly|er)?"
                r"|whizz\w*|zoom\w*|racing|flying|speeding|zipping|dashing|charging")
FORCE_TALK = rx(r"pressure|force|press(?:ing)?|push(?:ing)?|hard|harder|rough(?:ly)?|firm\w*")
FOR = tuple((rx(p), s) for p, s in lx.FORCE_CUES)
FINAL = re.compile(lx.FINAL_CUES)
NOUN = rx("|".join(lx.QUANTITY_NOUNS))
NOUN_UP = rx(lx.NOUN_UP)
NOUN_DOWN = rx(lx.NOUN_DOWN)
ATTRACT_STRONG = rx(r"(?<=itch is )(?:more |further |more like )?(?:over |up |down )?(?:by|near"
                    r"|at|on|round|around|towards?)"
                    r"|(?:deeper|further|farther) in(?:to)?(?= (?:the|my|your) )"
                    r"(?! (?:the|my|your) (?:muscles?|tissues?|knots?|flesh|skin)\b)"
                    r"|right up to(?= (?:it|them|the|my|your)\b)"
                    r"|(?:right )?up against(?= (?:it|them|the|my|your)\b)"
                    r"|(?:in )?tight (?:up )?(?:against|to)(?= (?:it|them|the|my|your)\b)"
                    r"|closer|nearer|toward(?:s)?|in closer|more on(?! (?:that|it|this)\b)"
                    r"|(?<!the )(?<!that )(?<!this )(?<!your )(?<!its )(?<!an )(?<!my )approach"
                    r"(?= (?:my|the|your|it|me|him|her|them|closer|nearer|a bit|a little|more"
                    r"|slower|faster|gently|slowly|carefully)\b)"  # (not "the mouth approach")
                    r"|more to(?:ward|wards)?(?! the (?:front|back|left|right|top|bottom|middle)\b)"
                    r"|focus(?: more)? on"
                    r"|concentrate (?:more )?(?:on|near|around|at)"
                    r"|focus (?:more )?(?:near|around|at)"
                    r"|over to(?! (?:the |your |my )?(?:left|right)\b)|aim for|head (?:for|to)"
                    r"|lean in|come in|move in|hug(?:ging)?"
                    r"|(?:get|go|come|tuck|work|wipe|dust|clean|move) in"
                    r" (?:a bit |a little |much )?"
                    r"(?:tighter|closer|nearer|snugger)"
                    r"|(?:keep|stay|get|come|go|move|sit|hold|work) (?:in )?"
                    r"(?:a bit |a little |much )?tighter (?:to|against|on|into|round|around)"
                    r"(?= (?:the|my|his|her|your|it)\b)"
                    r"|(?:stay|keep) (?:right )?on (?:it|them|there)(?= *$| please|,)"
                    r"|(?:stay|keep|get|come|be) (?:nice and |really |very |right |in )?close"
                    r"(?= *$| please| there| by| in| for)"
                    r"|(?:get|go|reach|work|wipe|clean|scrub|dust) (?:\w+ly )?(?:right )?(?:down )?"
                    r"(?:in )?"
                    r"(?:under|underneath|beneath|behind|in behind|into|round the back of)"
                    r"|(?:get|go|come|work) (?:right )?in (?:by|close to|next to|near)"
                    r"(?= (?:the|my|your|that|this) )"
                    r"|(?:(?<!quite )(?<!not )(?<!is )(?<!all )(?<!feels )(?<!looks )(?<!seems )"
                    r"(?<!feel )(?<!look )(?<!seem )(?<!just )(?<!that )(?<!it )(?<!are )"
                    r"(?<!am )(?<!were )(?<!bumping )(?<!hitting )(?<!knocking )(?<!banging )"
                    r"(?<!catching )(?<!clipping )(?<!poking )(?<!jabbing )right (?:on|over|onto)"
                    # ("slow down right at his mouth": where the change goes, not a pull)
                    r"|(?:directly|exactly|squarely|bang|smack) (?:on|over|at|onto))"
                    r"(?= (?:the|my|your|that|this) )"
                    r"(?! the (?:very )?(?:end|start|beginning|finish|moment|time|last|first|spot"
                    r"|money|mark|button|nail|target)\b)"  # ("right on the spot!": just right)
                    r"|(?:missed|missing|skipped|left) (?:a bit|a spot|some|a patch|a streak|bits"
                    r"|spots)(?= (?:by|near|around|next to|at|over by|beside|in front of) )")
# a misgiving with nothing said to change ("something about the way you go round it bothers me")
VAGUE = rx(r"^(?:there is )?something (?:about|in|with) (?:the way|how|what)\b.*\b(?:bothers"
           r"|worries|bugs|unsettles|troubles|annoys|is off|is not right|is wrong|feels off"
           r"|feels wrong|seems off|seems wrong|is weird|feels weird|is funny|feels funny)\b")
ATTRACT_WEAK = rx(r"near|close to|on|at|to|around|over|across|onto|on top of"
                  r"|round(?= (?:my|the|your) )")
FAR = rx(r"(?:too|so|very|a bit too|a little too|way too) far (?:away|off|from)(?: from)?"
         r"|(?:it|you|that|this|they|spoon|cloth|brush|sponge|towel) (?:does|do|can|could|will|is"
         r"|are|have|has) not (?:quite |really |properly |fully |even |actually |yet )?"
         r"(?:reach(?:ing|ed)?|get(?:ting)? (?:right |all the way |quite )?(?:down |up |over "
         r"|across |in |out )?(?:to|as far as)|got (?:right )?(?:down |up |over )?to"
         r"|touch(?:ing|ed)?|mak(?:e|ing) it (?:down |up |over )?to|go(?:ing)? (?:far enough|all"
         r" the way) (?:to|down to|up to))"
         r"|not close enough|could be closer|not near enough"
         r"|(?:barely|hardly|scarcely|only just|not even) reach(?:ing|es)?"
         r"|(?:skimming|skipping|sliding|gliding) (?:past|over|by)"
         r"|(?:you are|it is|you keep|you have been|you are always) (?:\w+ )?(?:stopping|coming"
         r"|falling|ending up|finishing|pulling up) (?:a bit |a little |just |well |way )?short"
         r"(?: of)?"
         # the person has to make up the distance: "I have to lean forward to get it"
         r"|(?:have|had|need|needs|got) to (?:lean|reach|stretch|strain|crane)(?: \w+){0,2}"
         r"|(?:i am|i keep|keep|am) (?:leaning|reaching|stretching|straining|craning)"
         r"(?: (?:forward|out|over))?")
CONTACT_VERB = rx(r"touch(?:es|ing)?|hit(?:s|ting)?|knock(?:s|ing)?(?: over| into)?"
                  r"|bump(?:s|ing)?(?: into)?|brush(?:es|ing)?(?: against)?|graz(?:e|es|ing)"
                  r"|poke|poking|run into|crash into|smack(?:ing)?|nudg(?:e|ing)"
                  r"|smudg(?:e|es|ing)|smear(?:s|ing)?|rub(?:s|bing)? (?:out|off)|eras(?:e|es|ing)"
                  r"|wip(?:e|es|ing) (?:off|away|out)"
                  r"|(?:ram|jam|shove|stab|jab)(?:s|med|ming|bing|bed)?(?: \w+){0,2} into")
REPEL = rx(lx.REPEL)
NOT_RIGHT = rx(r"(?:something|it|that|this)(?: is| feels| seems| looks)? (?:not (?:quite )?right"
               r"|off|wrong|weird|odd|funny)|(?:does|do) not (?:feel|seem|look) right"
               r"|not (?:quite )?right with|not how i"
               r"|(?:feels?|seems?|looks?) (?:all )?(?:wrong|off|odd|weird|funny|strange)"
               r"|not (?:happy|comfortable|comfy|keen|sure) (?:with|about) (?:how|the way|that"
               r"|this|it|what)")
# a request to move ("it's not right, go a bit higher"): not only a complaint about a place
MOVE_ASKED = rx(r"move|go|shift|slide|nudge|lift|lower|raise|higher|further|farther|closer"
                r"|nearer|away|bring|come|back off|keep off|stay off|inch|edge")
UP = rx(lx.UP_WORDS)
DOWN = rx(lx.DOWN_WORDS)
SHIFT = rx(r"(?:(?:move|go|shift|slide|scoot|step|come|lean|more|bit|little|further|farther"
           r"|over|wipe|work|stay|keep|nudge|edge|inch|budge|drift)"
           r"(?: the whole (?:thing|lot|path|route|pattern|pass|run"
           r"|line)| it all| them all| \w+)?(?: to)? (?:the |your |my )?|to (?:the|your|my) )"
           r"(left|right)(?! now| away| there| here| (?:by|next to|beside|against|up against"
           r"|on top of|in front of|over|at|near|round|around)\b)|(left|right)wards?"
           # ("you're missing the bit right by the tissues": exactly by, not to the right)
           r"|(?:move|go|shift|slide|scoot|come|step|lean|more|bit|little|further|farther|nudge"
           r"|edge|inch|budge) (?:it |it all |them |them all |everything |things "
           r"|the whole (?:thing |lot ))?(forward|forwards|ahead)"
           r"|^(?:a (?:bit|little|touch) |just |slightly )?(?:more )?"
           r"(?:to the )?(left|right|forward|forwards|ahead)"
           r"(?! (?:at|now|away|there|here|before|after|when|as|by|in|on|under|behind|where"
           r"|then|so|from|up to|until|round|around)\b)"
           r"|(?:toward|towards|to) (?:the |your |my )?(left|right|back|front)"
           r"(?! of (?!(?:me|my)\b))"
           r"|(?:toward|towards|to|nearer|nearer to|closer to|up to|down to) the (?:very )?"
           r"(top|bottom)(?! of (?:my|your))"
           r"|(?:move|go|shift|slide|scoot|come|step|a bit|a little|more|further|farther|pull|bring"
           r"|draw|ease|nudge|inch|edge)"
           r"(?: it| it all| them| them all| things| everything| yourself| the \w+"
           r"| the whole (?:thing|lot))?"
           r" (back|backward|backwards)(?! to)"
           r"|(?:move|shift|slide|scoot|push) (?:it|things|everything|the \w+) "
           r"(forward|forwards|ahead)")
BODY = re.compile(_START + r"(?:(left|right|other)\s+)?(" + lx.body_word_pattern() + ")" + _END)
# verbs that say how fast the robot goes, with a particle that says where ("zip off")
_SPEED_VERBS = ("zip", "whizz", "nip", "scoot", "zoom", "buzz", "shoot", "dash", "rush", "hurry",
                "race", "whip", "pop", "zipping", "whizzing", "rushing", "hurrying", "racing",
                "dashing", "zooming", "shooting")
_PART = r"(?:left |right |other )?(?:" + lx.body_word_pattern() + r")(?: end| side)?"
_OTHER = r"(?:the|my|your|her|his) (?:other|second|next)(?: one| \w+)?"
_TRAVEL = (r"(?:go|goes|going|went|mov\w*|cross\w*|switch\w*|swap\w*|chang\w*|travel\w*"
           r"|transfer\w*|head\w*|get|gets|getting|nip\w*|hop\w*|skip\w*|swing\w*|com\w*"
           r"|shift\w*|jump\w*|zip\w*|whizz\w*|scoot\w*|pass\w*|work\w*)")
STAGES = (
    # the moves between two places worked on, neither the first approach nor the last retreat:
    # "from one cheek to the other", "going across from my hand to the elbow end", "switching
    # over to the other foot", "between the two feet"
    ("transfer", rx(r"(?:in )?between (?:the |each |your |my )?(?:wipes|strokes|passes|scratches"
                    r"|rows|sweeps|goes|rubs)"
                    r"|(?:for|to start) the next (?:wipe|stroke|pass|scratch|row|sweep|go|rub)"
                    # "each time you lift off and go back to the wrist": the runs between passes
                    r"|(?:each|every) time you lift(?: (?:it|the \w+))? off(?: (?:my|the) \w+)?"
                    r"(?: (?:and|to) go(?:ing)? back(?: (?:up |down )?to (?:my|the) \w+)?)?"
                    r"|(?:from|between) (?:one|the one|the first|one of (?:my|the|your|her|his)"
                    r" \w+)(?: \w+)? (?:over |across |round )?(?:to|and|onto|over to) " + _OTHER
                    + r"|" + _TRAVEL + r"(?: (?:over|across|round|back|on))? (?:on)?to " + _OTHER
                    + r"|" + _TRAVEL + r"(?: (?:over|across|round|back))? from (?:my|the|your"
                    r"|her|his) " + _PART + r" (?:over |across |round |up |down )?(?:to|onto)"
                    r" (?:(?:my|the|your|her|his) " + _PART + r"|the (?:left|right|other)\b)"
                    # (not "wash between my toes": that is a place; moving between them is not)
                    + r"|" + _TRAVEL + r"(?: (?:back and forth|to and fro|across|over))?"
                    r" (?:in )?between (?:my|the|your|her|his|both|the two) (?:two )?"
                    r"(?:" + lx.body_word_pattern() + r")")),
    # one run of the contact ("on the last pass"): first_or_last picks which
    ("contact", rx(r"(?:on|during|for|in|with) (?:the|your|each) (?:very )?(?:first|last|final"
                   r"|second|opening|closing) (?:pass|stroke|wipe|go|round|sweep|scratch|row|run"
                   r"|lap|swipe)(?:es|s)?"
                   # "the rubbing part itself", "just the washing bit": the work, not the moves
                   # "while you're actually drawing it on", "during the actual rubbing", "when the
                   # towel's actually on me"
                   r"|(?:while|when|as|whenever) (?:the \w+ is|it is|you are)"
                   r" (?:actually |really )?"
                   r"(?:on|touching|against|in contact with) (?:me|my \w+)"
                   r"|(?:while|when|as) (?:you are |it is |you )?(?:actually|really) \w+ing"
                   r"(?: (?:it|them|me|my \w+|the \w+))?(?: on| in| off| up)?"
                   r"|(?:during|for|in) the (?:actual|real) \w+ing"
                   r"|the (?:actual |real )?(?:rubbing|washing|scrubbing|wiping|scratching"
                   r"|cleaning|massaging|drying|polishing|dusting|brushing|creaming|shaving"
                   r"|touching|working) (?:part|bit|stage|itself)")),
    ("retreat", rx(r"on (?:the|your) way back (?:up|down)(?! to)"
                   r"|return(?: to(?: the)? \w+)? (?:leg|trip|journey|run|path|segment|phase)s?"
                   # "pull away from my ear more slowly": the leaving, said with how fast
                   r"|^(?:and |then |please |just )?(?:pull|come|move|draw|lift|ease|back|get)"
                   r" (?:away|off|back) from (?:my|the|your) \w+(?= (?:(?:a bit|a little|a lot"
                   r"|a touch|a tad|much|even|way) )?(?:more )?(?:slowly|quickly|gently|faster"
                   r"|slower|quicker|gentler)\b)"
                   r"|on the way back from (?:my|the|your) \w+"
                   r"|(?:when|while|as|whenever|once|if|after|where)"
                   r" (?:you are |you have |you |we are |we have |it is "
                   r"|it has |it )?(?:mov(?:e|es|ing) away|go(?:ing)? away"
                   r"|pull(?:s|ing)? (?:away|back|out)"
                   r"|leav(?:e|es|ing)|retreat(?:s|ing)?|back(?:s|ing)? (?:away|off|out)"
                   r"|com(?:e|es|ing) back|go(?:ing)? back|head(?:s|ing)? back|return(?:s|ing)?"
                   r"|withdraw(?:s|ing)?|(?:are )?done|com(?:e|es|ing) (?:off|away)"
                   r"|mov(?:e|es|ing) off"
                   r"|(?:are )?all (?:done|finished)|finish(?:ed)?"
                   r"|lift(?:s|ing)? (?:off|up|away)"
                   r"|(?:tak|bring|brought|pull|draw|lift|mov|carr|swing|put|tuck)\w*"
                   r" (?:it|that|the \w+"
                   r"|your \w+)(?: back)? (?:away|back|out|off)"
                   r"|(?:are|get|is|have got) (?:off|clear)(?= |$))"
                   r"(?: (?:from|out of|off of|off|away from) (?:me|my \w+|the \w+|her \w+"
                   r"|his \w+|him|her|them))?"
                   # "pull away nice and slow": how to leave, said as the leaving
                   r"|(?:pull|come|move|draw|back|ease|lift|go)(?:ing)? (?:away|off)"
                   r"(?= (?:nice and |really |very |a (?:bit|little|lot|touch) |much |more |even "
                   r"|so )*(?:slow|slowly|slower|quick|quickly|quicker|fast|faster|gently|gentle"
                   r"|gentler|carefully|steadily|smoothly)\b)"
                   r"|(?:the )?(?:return|homeward|way back) (?:legs?|strokes?|journeys?|runs?)"
                   r"|^(?:the |a |your |on the )?return(?: trip| journey| run)?"
                   r"(?= to (?:the |my |your )?(?!normal|usual|how|what|before|where)\w)"
                   r"|(?:on|during) (?:the |your )?(?:retract|retraction|pull back|pullback|exit)\b"
                   r"|on the way (?:back|out|away|off)"
                   r"|(?:on|during) (?:the |your )?(?:way back|return"
                   r"|retreat|withdrawal)|going back|moving away from me|away from me after"
                   r"|(?:on|during|for) (?:the|your) (?:very )?(?:final|last|first)"
                   r" (?:retreat|return|exit|pull back|pullback|withdrawal|way back|way out"
                   r"|retract)"
                   r"|on your way (?:back|out)"
                   r"|(?:(?:head|go|com|get|mov)\w*|on (?:the|your) way|going) back to (?:your|the)"
                   r" (?:spot|place|corner|base"
                   r"|home|dock|docking station|charger|charging station"
                   r"|parking spot|rest position|starting point|start position)"
                   r"|(?:on|during|for) (?:the|your|each) (?:trip|journey|ride|run) (?:back|home)"
                   r"|(?:whip|whisk|snatch|zip)\w* (?:it|the \w+) (?:away|back|off|out)"
                   # "careful carrying it away": how to leave, said with the leaving
                   r"|(?:(?<=careful )|^)(?:when |while )?(?:carrying|taking|bringing|lifting"
                   r"|moving|pulling) (?:it|that|the \w+) (?:away|off|back)\b(?! (?:from|to)\b)"
                   r"|(?:whip|tak|bring|swing|carr|mov|zip|pull|send|whisk)\w* (?:it|the \w+) back"
                   r"(?= (?:down |over )?to )"
                   # (the verb stays outside the stage: "you can whizz back to the start" is the
                   # speed there)
                   r"|(?:(?<=dash )|(?<=dashing )|(?<=hurry )|(?<=hurrying )|(?<=nip )|"
                   r"(?<=nipping )|(?<=pop )|(?<=popping )|(?<=rush )|(?<=rushing )|"
                   r"(?<=scoot )|(?<=scooting )|(?<=whip )|(?<=whipping )|(?<=whisk )|"
                   r"(?<=whisking )|(?<=whiz )|(?<=whizz )|(?<=whizzing )|(?<=zip )|"
                   r"(?<=zipping )|(?<=zoom )|(?<=zooming ))back"
                   r"(?= (?:down |over |up )?to )"
                   # ("don't hurry off": the stage is the "off", the hurrying is the speed)
                   r"|(?:(?<=rush )|(?<=rushing )|(?<=hurry )|(?<=hurrying )|(?<=dash )"
                   r"|(?<=race )|(?<=racing )|(?<=whizz )|(?<=shoot )|(?<=charge )"
                   r"|(?<=dashing )|(?<=charging ))off|\bafterwards\b"
                   r"|(?:when|while|as|once) (?:you )?go(?:es|ing)? off\b"
                   r"|after (?:the |each |every |your )?(?:touching|feeding|wiping"
                   r"|scratching|washing|scrubbing|cleaning|rubbing|dusting|polishing)"
                   r"|after (?:each|every|the)(?: (?:last|final))? (?:wipe|stroke|bite|pass"
                   r"|scratch|spoonful|mouthful|touch|row|one)"
                   r"|^(?:and |then |now |please )?(?:head|come) back(?= (?:a (?:bit|little|lot) "
                   r"|much |more |less )?(?:\w+er|\w+ly|more|less)\b)"
                   r"|(?:after|once) (?:i |you )?(?:take|have|get|finish|eat|swallow)\w*"
                   r"(?: (?:had|taken|got|eaten|swallowed|finished))? (?:a |the |each "
                   r"|my |every )?(?:bite|spoonful|mouthful|taste)"
                   r"|once (?:you )?(?:have )?let go(?: of (?:the|my|your) \w+)?"
                   r"|(?:till|until) (?:you are |you get )?back where you (?:started|began)"
                   r"|after (?:i|you) (?:eat|chew|swallow|have eaten|finish eating)\w*"
                   r"|on (?:the|your) way up|(?:coming|going|moving|lifting) (?:back )?up"
                   r"|(?:going|moving|heading|pulling|backing) (?:out|away|off)(?! from)"
                   r"|^(?:and |then )?(?:heading|coming|going|moving|on the way) back(?! to)"
                   r"|^(?:and |then )?(?:pulling|moving|backing|going|getting|coming|lifting"
                   r"|taking (?:it|the \w+)|bringing (?:it|the \w+)) (?:away|back|out|off)"
                   r"(?= (?:from|of|out of|off) (?:me|my \w+|the \w+))"
                   r"|^(?:and |then |when )?leaving (?:me|my \w+|the \w+)"
                   r"|on (?:the|your) way (?:back )?home"
                   r"|^(?:the|your) (?:way back|return|way out)"
                   r"|(?:going|heading|coming|getting) (?:back )?home"
                   r"|(?:(?<=zip )|(?<=whizz )|(?<=nip )|(?<=pop )|(?<=scoot )|(?<=go )|(?<=head )"
                   r"|(?<=come )|(?<=move )|(?<=get )|(?<=hurry )|(?<=rush ))back to (?:where you"
                   r" (?:started|began|were)|the start|your (?:spot|place|start))"
                   r"|(?:going|heading|moving) back to (?:the start|where you started|your (?:home"
                   r"|starting|rest) \w+)"
                   # "once I'm up you can pull away quicker", "and you're heading back"; after a
                   # verb of speed only the "off" is the stage ("you can zip off": the zip is fast)
                   r"|(?:(?<=you can )|(?<=you could )|(?<=you are )|(?<=you may )"
                   r"|(?<=feel free to ))(?:pull|mov(?:e|ing)|back|com(?:e|ing)|go|get|head"
                   r"|clear)(?:ing)?"
                   r" (?:off|away|out|back)(?! (?:to|in|on|onto|into|toward|towards)\b)"
                   r"|(?:" + "|".join(f"(?<={lead} {verb} )" for lead in ("can", "could", "are")
                                      for verb in _SPEED_VERBS) + r")"
                   r"(?:off|away|out|back)(?! (?:to|in|on|onto|into|toward|towards)\b)"
                   # an engineer's words: "retract at half speed", "exit motion slower"
                   r"|retract(?:s|ing|ion|ed)?|(?:the |on the )?(?:exit|egress|retraction|retreat"
                   r"|withdrawal|return)"
                   r" (?:motion|move|movement|path|phase|segment)")),
    ("approach", rx(r"where (?:you are |you )(?:first |just )?(?:com(?:e|es|ing)|mov(?:e|es|ing)"
                    r"|go(?:es|ing)?|head(?:s|ing)?|approach(?:es|ing)?|get(?:s|ting)?)"
                    r"(?: (?:in|over|closer|close|near|up|down))?"
                    r"(?: (?:to|toward|towards|at|near|up to) (?:me|my \w+|the \w+))?"
                    # ("the bit where you come over to me"; not "see where it is going on")
                    r"|(?:when|while|as|whenever|before|if|each time|every time|any time)"
                    r" (?:you are |you |it is |it |the (?:cloth|spoon|brush|sponge|towel|scratcher"
                    r"|arm|robot|tool|rag|pad) (?:is )?)?"
                    r"(?:first |just |then |still )?"
                    r"(?:com(?:e|es|ing)|mov(?:e|es|ing)|go(?:ing)?|head(?:s|ing)?"
                    r"|approach(?:es|ing)?|get(?:s|ting)?(?! (?:dark|light|late|cold|hot|warm|busy"
                    r"|wet|worse|better|tired|boring|going|started|done)\b)"
                    r"|(?:bring|carr|mov|tak|lift|swing)\w* (?:it|that|the \w+|your \w+)"
                    r"|(?:put|set|lower|plac|press)\w* (?:it|that|the \w+|your \w+) (?:down|onto"
                    r"|on|against)(?: (?:the|my) \w+)?)"
                    r"(?: (?:in|closer|close|near|over|up|down|down onto|onto|on))?"
                    r"(?: (?:to|toward|towards|at|near|up to) "
                    r"(?:me|my \w+|the \w+|your target))?"
                    r"|on the way (?:in|to me|toward me|towards me|over|there)"
                    r"|(?:on|during) (?:the |your )?(?:approach|way in|way to me|way over)"
                    r"|(?:on|during|for) (?:the|your) (?:very )?(?:first|last|final|initial)"
                    r" (?:approach|way in|way over)"
                    r"|com(?:e|ing) (?:toward|towards|to|at) me|before (?:you )?(?:touch|reach)\w*"
                    r"|before (?:you )?(?:start|begin)\w*(?: (?:\w+ing|work|the \w+))?"
                    r"|(?:the |on the )?(?:approach|entry|ingress) (?:motion|move|movement|path"
                    r"|phase|segment)"
                    r"|^(?:and |but |so |when |while |as )?going in(?= you\b| *$)"
                    r"|(?:getting|coming|on (?:the|your) way) (?:over )?here\b"
                    r"|(?:getting|moving|going|coming) into position"
                    r"|(?:com(?:e|ing)|mov(?:e|ing)|swing(?:ing)?|swoop(?:ing)?|sweep(?:ing)?) in"
                    r"(?! (?:a (?:bit|little|touch|tad|lot) |much |even )?"
                    r"(?:tighter|closer|nearer)\b)"
                    r"|on (?:the|your) way (?:back )?to (?:my|the|your)"
                    r" (?!(?:spot|place|corner|base|home|start|parking|rest|starting|dock)\b)\w+"
                    r"|(?:the|your) (?:trip|journey|run|move) (?:in|to me|toward me"
                    r"|towards me|(?:up |over |down )?to (?:my|the|her|his|their) \w+|over)"
                    r"|(?:getting|get|coming|come) (?:over )?to (?:me|you)\b"
                    # a carer's "going up to her": the trip to the person
                    r"|(?:go|going|come|coming|mov(?:e|ing)|head(?:ing)?|get(?:ting)?)"
                    r" (?:up |over |across |back )?(?:to|toward|towards) (?:her|him|them)\b"
                    r"|(?:coming|getting) over to (?:my|the|your) \w+"
                    r"|(?:the \w+|it|you) (?:comes?|moves?|goes?|gets?|is coming|are coming)"
                    r" (?:up |over |in |down )?(?:to|toward|towards) me\b"
                    r"|(?:go|going|head|heading|come|coming|move|moving|get|getting) back"
                    r" (?:down |up |over )?to (?:my|the|your)"
                    r" (?!(?:spot|place|corner|base|home|start|parking|rest|starting|dock)\b)\w+"
                    r"|^(?:and |then |when )?(?:coming|heading|moving|going|getting|on the way)"
                    r" (?:over |in |across |up |down )?(?:to|toward|towards) (?:me|my \w+|the \w+)"
                    r"|(?:coming|heading|on the way|on your way) over(?! to| there| here)"
                    r"|^(?:the|your) (?:way in|way over|way to me)"
                    r"|(?:getting|bringing|carrying) (?:it|that|the \w+|the food|food) over"
                    r"(?! to| there)"
                    r"|(?:reach\w*) (?:for|over to) (?:me|my \w+)"
                    r"|^(?:the )?transit (?:to|toward|towards) (?:the|my|your) \w+"
                    # ("transit to the mouth: slower": an engineer's name for the trip there)
                    # "lowering onto my leg", "you come down onto my hand": the landing
                    r"|(?:lower(?:s|ing)?(?: it| the \w+)?|com(?:e|es|ing) down|com(?:e|es|ing)"
                    r" in) (?:onto|on to) (?:my|the|your) \w+"
                    r"|(?:(?:the )?(?:leg|trip|journey|run|move)|going|moving|coming|getting"
                    r"|heading|travelling|traveling|on (?:the|your) way)"
                    r" from (?:the |my |your )?\w+"
                    r" (?:up |over |across )?(?:to|toward|towards)(?= \w)"
                    r"|(?:when|while|as|once|each time|every time) (?:you )?(?:first )?(?:bring"
                    r"|take|move|lift|carry)\w* (?:it|that|the \w+) (?:over |up |across )?"
                    r"(?:to|toward|towards) (?:me|my \w+)"
                    r"|(?:getting|bringing|carrying|taking|moving|lifting|carry)"
                    r" (?:it|that|the \w+"
                    r"|food|the food|each \w+) (?:over |up |across )?(?:to|toward|towards)"
                    r" (?:me|my \w+|his \w+|her \w+|their \w+)"
                    # "bring it up to his mouth more slowly" (not "bring it to me faster": all)
                    r"|bring (?:it|that|the \w+) (?:over |up |across )?(?:to|toward|towards)"
                    r" (?:my|his|her|their) \w+"
                    r"|on (?:the|your) way down|(?:coming|going|moving) down (?:onto|to)"
                    r"|^(?:please |now |just |and )?approach(?:es|ing)?(?= |$)"
                    r"|(?<=[a-z] )(?:toward|towards) (?:me|my \w+|your \w+)"
                    r"|(?:the|your|on the|on your|for the) (?:initial |first )?approach"
                    r"|^(?:initial|first) approach"
                    r"|(?:the (?:bit|part) )?where you (?:come|swoop|move|head|sweep)\w*"
                    r"(?: (?:swooping|sweeping|rushing|flying))? in"
                    r"|(?:com|swoop|mov)\w* in to land"
                    r"|the (?:initial|first|opening) (?:move|movement|swing|reach)"
                    r"(?: (?:toward|towards|to) (?:me|my \w+))?"
                    r"|(?:bring|bringing|carry|carrying|brought)\w* (?:it|that|the \w+) in"
                    r"(?= to (?:me|him|her|them|my \w+)| towards?\b| (?:a (?:bit|little|lot) |much "
                    r"|more |less |even )?(?:\w+er|\w+ly)\b|$)"
                    r"|(?:come|coming|comes) at (?:the|my|your|that) \w+"
                    r"|(?:the|your|on the|on your) (?:trip|journey|run|way|ride)"
                    r" (?:up |over |back )?"
                    r"from (?:the|my) (?!(?:mouth|lips|face|chin)\b)\w+"
                    r"|\bcome over(?= (?:a bit |a little |much |a lot )?(?:\w+er|\w+ly)\b)")),
    # (not "waiting ages between spoonfuls": that is the whole round, said as a wait)
    ("between", rx(r"(?<!ages )(?<!wait )(?<!waiting )(?<!forever )(?<!pause )(?<!gap )"
                   r"(?<!gaps )(?<!time )(?<!long )(?:in )?between (?:the )?(?:strokes|wipes|bites"
                   r"|passes|rows|scratches"
                   r"|spoonfuls"
                   r"|mouthfuls|sweeps|laps|goes|rounds"
                   r"|each \w+|them|touches)|when (?:you are )?not touching (?:me|my \w+)"
                   r"|(?:the )?coming and going|to-?ing and fro-?ing|the moves in and out"
                   r"(?: me| my \w+)?|on your way (?:in|to me|over)")),
    ("contact", rx(r"(?:when|while|as|whenever) (?:you are |you |it is )?"
                   r"(?:touch(?:es|ing)? me|in contact|on my \w+|(?:wip|scrub|wash|scratch|rubb|"
                   r"clean|feed|press|work)\w*(?: me| my \w+)?)|during (?:the )?(?:contact|wiping"
                   r"|scrubbing|washing|scratching|cleaning|feeding)")),
    ("start", rx(r"(?:at|in|near|towards?|for) (?:the )?(?:very )?(?:start|beginning)"
                 r"(?: of (?:it|the \w+|each \w+))?|at first|to begin with|first part|early on"
                 r"|(?:when|as|while|once) (?:you )?(?:start|begin)(?:s|ing)?(?! to)"
                 r"|(?:on|at|during) (?:the |your )?(?:first|opening) (?:part|bit|stretch|move)"
                 r"|^(?:the|your) (?:very )?(?:start|beginning|first (?:part|bit)|opening)"
                 r"|to start (?:off )?with|to start off|for starters"
                 r"|(?:when|as|while) (?:you are |you )?(?:reach|lean|com|mov|head)\w*"
                 r"(?: over| in| across)? to (?:start|begin)"
                 r"|(?:the )?(?:very )?first time (?:you |it )?(?:come|go|move|head|get|approach"
                 r"|reach|bring)\w*(?: (?:over|in|up|near|here|to me|toward me))?")),
    ("end", rx(r"(?:at|in|near|towards?|for) (?:the )?(?:very )?end(?: of (?:it|the \w+))?"
               r"|last part|at the finish|when (?:you are )?finishing|final part"
               r"|(?:on|at|during) (?:the |your )?(?:last|final|closing)"
               r" (?:part|bit|stretch|move)"
               r"|^(?:the|your) (?:very )?(?:end(?: part| bit)?|last (?:part|bit)"
               r"|final (?:part|bit)"
               r"|finish)")),
)
# a clause that opens with its place ("near my elbow go slower ...")
LEAD_PLACE = re.compile(r"^(?:and |but |also |please |just )?(?:near|around|at|on|by|over|in|for"
                        r"|with|close to|next to|when you are at) (?:my|the|your|that|this) ")
# a clause that is only a place, added to the change before it ("faster, near my wrist")
PLACE_PHRASE = re.compile(r"^(?:and |but |especially |mainly |mostly |only |just |particularly "
                          r"|even |also |more |less |a bit |a little )*(?:near|around|at|on|by|over"
                          r"|in|for|with|close to|next to|toward|towards|along|across|under|above"
                          r"|below|my|the|your|both|left|right|from)\b(?!.* (?:is|are|was|were|has"
                          r"|have|does|do|did|will|can) )")
THERE = rx(r"there|there too|in there|at that (?:spot|place|part)|as well|same (?:place|spot)"
           r"|(?:that|this|those) (?:part|bit|section|stretch|stage|parts|bits)"
           r"|(?<=[a-z] )too$")
ARRIVAL = rx(r"(?:when|once|as soon as|whenever|after|if|as|while|just as|right as|each time"
             r"|every time|any time)"
             r" (?:you |it |the \w+ )?(?:get(?:s)? (?:round|around|over)|get|gets|got|come back"
             r"|comes back|get back"
             r"|return|returns"
             r"|reach|reaches|arrive|arrives|are|is|come|comes) (?:to |at |near |up to |close to "
             r"|closer to |near to |right up to |really close to |right by |by |next to "
             r"|(?:down|up|over|right) (?:by|at|near|to|around) )?"
             r"(?:my|the|your) \w+")
# a clause that only says when ("while you're coming toward me, go slower")
STAGE_LEAD = re.compile(r"^(?:and |but |so |then )?(?:just |right |only |even |especially "
                        r"|careful |be careful )?"
                        r"(?:when|while|as|whenever|once|before|after|each time|every time"
                        r"|any time|anytime|the moment|as soon as|(?:the )?(?:very )?first time"
                        r"|the (?:next|last|second) time"
                        r"|on the way|on your way|during|in between|between|at the (?:start"
                        r"|end|beginning|finish)|at first|to begin with"
                        r"|(?:coming|heading|moving|going|getting|bringing|carrying|pulling"
                        r"|backing|taking|lifting|leaving) )\b")
EXTEND = rx(r"too|as well|also|likewise"
            r"|^(?:and )?(?:the )?same(?= (?:when|while|as|on|for|again)\b)"
            r"|same (?:for|at|with|on|near|around|goes for|there|here"
            r"|thing)|the same|that goes for|do (?:that|it|this|the same) (?:for|at|on|near|around)"
            r"|^(?:and|also|plus) (?:at|on|near|around|for|by|with)")
# said of a named body part, a complaint to ask about ("my wrist is a bit sore")
_SORE = r"sore|sensitive|achy|aching|irritated|raw|bruised|stiff|tender|numb"
DISCOMFORT = rx(_SORE + r"|itch(?:y|es)?")
# after a change, why it is wanted ("less pressure on my wrist, it's tender"): no change of its own
REASON = re.compile(r"^(?:because |as |since |cause |cos |coz )?"
                    r"(?:that is where |this is where |it is where )?"  # "that's where it's tight"
                    r"(?:it|they|that|this|my \w+(?: \w+)?|the skin|the skin \w+ \w+)"
                    r"(?: (?:is|are|feels|feel|gets|get|has been|have been|was|seems)"
                    r"(?: getting)?)?"
                    r"(?: (?:a bit|a little|really|very|so|quite|rather|pretty|kind of|still|all"
                    r"|ever so|awfully|terribly))*"
                    r" (?:" + _SORE + r"|itchy"
                    r"|arthritic|fragile|delicate|painful|hurting|ticklish|swollen|sunburnt"
                    r"|sunburned|healing|weak|injured|broken|bad|not great|dry|flaky|cracked"
                    r"|scaly|grubby|sticky|greasy|tight|knotted|tense|rough(?= there| here$))"
                    r"(?: up)?(?: there| here| now"
                    r"| today| at the moment)?"
                    r"(?: (?:where|since|after|from|ever since|because|when) [a-z ]+)?$"
                    r"|^(?:because |as |since |cos )?(?:it|that|this|you|they) (?:makes?|made"
                    r"|gives?|gave|startles?|startled|scares?|scared|frightens?) me\b"
                    r"(?! (?:want|need)\b).*$"
                    r"|^(?:because |as |since )?(?:it|that|this|they) (?:hurts|hurt|stings|aches)"
                    r"(?: a bit| a little| a lot)?$")
# before a contact verb, a warning: the contact is to avoid ("you'll hit the vase")
WARNING = rx(r"you will|you are going to|you are about to|you (?:almost|nearly|just|keep|always)"
             r"|you are|you might|you could|careful|watch out|mind|do not want|be careful")
STILL = rx(r"still (?:too far(?: away)?|not (?:close|near) enough|too (?:slow|fast|hard|soft|gentle"
           r"|rough|weak|strong)|not enough)")
TOWARD = rx(r"(?:way|going|heading|coming|moving|go|back|return|returning|trip|journey)"
            r" (?:back )?(?:down |up |over )?(?:to|toward|towards)")
GLOBAL = rx(r"overall|everywhere|in general|generally|the whole (?:time|way|thing|trajectory)"
            r"|all (?:the time|over(?! (?:it|them|the|my|your|that|this)\b)|the way|along)"
            r"|throughout|elsewhere|otherwise|the rest"
            r"|everywhere else|in total|on the whole|across the board")
GRADES = tuple((rx(p), k) for p, k in lx.GRADES)
NEG = rx(r"not|never|stop(?! (?:at|by|on|in|there|here|for|over)\b)|quit|nor|without|do not|can not"
         r"|avoid|no more|no need(?: to)?"
         r"|no reason to|need not|no point")
ENOUGH = rx(r"enough")
# ("when you have finished and are moving away" is one stage, not two clauses)
SPLIT = re.compile(r"\s*(?:,|;|(?<!coming )\band\b(?! a half)"
                   r"(?! (?:are |you are |you |it is |it )?(?:moving"
                   r"|going|pulling|coming|heading|backing|lifting|getting) (?:away|off|back|out"
                   r"|clear)\b)|(?<!everywhere )(?<!everything )\bbut\b"
                   r"|\balso\b|\bplus\b|\bthen\b"
                   r"|\bas well as\b"
                   r"|\bwhile also\b|\band also\b"
                   # "slower please my knees are stiff": the request, then its reason
                   r"|\bplease\b(?= (?:my|it|i|this|that) (?:\w+ )?(?:is|are|am|feels?|was|were"
                   r"|hurts?|aches?)\b))\s*")
UNDO = rx(lx.UNDO)
RESET = rx(lx.RESET)
OTHER = rx(lx.OTHER_WAY)
PARTIAL = rx(lx.PARTIAL_UNDO)
MORE = rx(lx.MORE)
LESS = rx(lx.LESS)
UNCLEAR = rx(lx.UNCLEAR)
SMALLTALK = rx(r"love|like|nice|pretty|beautiful|lovely|favou?rite|bought|gift|old|new"
               r"|thanks|thank you|hello|hi")
THIRD_PARTY = re.compile(
    r"^(?:i|he|she|they|we|my (?!arm|wrist|elbow|hand|skin|forearm|shoulder|mouth|face)\w+"
    r"|our \w+|his \w+|her \w+|people|everyone|somebody|someone)\b(?!.*\b(?:you(?! know\b)|it"
    r"|this|that"
    r"|want|would like|like it|need|needs|prefer|wish|could use|please|robot|said|say|mean|meant"
    r"|have to|had to|keep|can|could|should|shall"
    r"|asked|told|think|guess|suppose|hope)\b)")
# a story about another time, said of no one here ("the nurse was rough with me yesterday")
# long ago: in a story told of another time ("when I was young", "years ago")
LONG_AGO = (r"years ago|when i was (?:young|younger|little|small|a \w+|(?:a lot|much) younger)"
            r"|back in the day|(?<!.)(?:i|we|my \w+|our \w+) used to")  # (said first: told)
ELEWHEN_TIME = (r"yesterday|last (?:week|night|month|year|weekend|christmas|summer)|" + LONG_AGO
                + r"|the other day|as a (?:child|kid|boy|girl)"
                r"|a (?:week|month|year) ago|this morning|earlier today"
                r"|these days|nowadays|in the old days|at work|at home|on the bus|on the news")
# a sentence about some other thing ("the traffic was slow", "life moves so fast"): its subject
# is neither the robot, its tool, the motion, the person's body nor anything in the scene
OTHER_SUBJECT = re.compile(r"^(?:(?:oh|well|honestly|you know),? )*"
                           r"(?:the |my |our |his |her |their |that |this |those |these )?"
                           r"([a-z]+)(?: (?:at|in|on|of|from|near|by|down|up) (?:the |my |a |our )?"
                           r"[a-z]+)? (?:(?:was|were|had been|moved|went|got|ran|drove|felt"
                           r"|seemed)"
                           r"|(?:is|are|moves|goes|gets|runs|drives|feels|seems)(?=.*\b(?:these"
                           r" days|nowadays|always|usually|sometimes|every day|in general"
                           r"|lately)\b))"
                           r"\b(?!.*\b(?:you(?! know\b)|please|could|would|can)\b)")
MOTION_SUBJECTS = frozenset("""
it this that you robot arm machine cloth washcloth rag towel sponge spoon fork brush scratcher tool
gripper movement motion speed pace pressure force touch stroke strokes scratching wiping washing
feeding cleaning everything thing which hand one what there here i we he she they pass passes
wipe wipes scratch scratches bit part time round go approach way trip start end beginning finish
last first second third spoonful bite mouthful row rows rub scrub contact landing move moves
journey return retreat exit entry session
""".split())  # noqa: SIM905
ELSEWHEN = re.compile(r"^(?!.*\b(?:you|your|it|this|robot|today|now|again|still)\b).*\b(?:"
                      + ELEWHEN_TIME + r")\b")
# what the person has owned or had done ("I've had this walker since my hip operation")
OWNED = re.compile(r"^(?:oh,? |well,? )?(?:i|we) (?:have had|had|have owned|bought|got)"
                   r" (?:this|that"
                   r"|these|those|my|the|our) \w+(?: \w+)? (?:since|for|from|when|after|years)\b")
# what someone else said about the person ("the physio said I should be walking by Christmas")
SAID_BY = (r"(?:the|my|our) (?:doctor|nurse|physio|physiotherapist|daughter|son|wife|husband"
           r"|carer|gp|consultant|surgeon|optician|dentist|vicar|neighbour)"
           r" (?:said|says|told me|thinks|reckons|wants me)")
REPORTED = re.compile(r"^(?:oh,? |well,? )?" + SAID_BY + r"\b(?!.*\b(?:you|robot)\b)")
# a story told in passing ("..., did I tell you?")
STORY_TAG = re.compile(r"\b(?:did i (?:tell|mention)|have i told you|i was telling you"
                       r"|guess what)\b")
# a story from long ago ("my late husband put this banister up in nineteen seventy-four")
PAST_STORY = re.compile(r"^(?!.*\b(?:please|could|can|would|will|let|make|you(?! know\b)|go|be)\b)"
                        r".*\b(?:in (?:nineteen|twenty|eighteen) [a-z]+(?: [a-z]+)?|in \d{4}"
                        r"|\d+ years ago|" + LONG_AGO + r"|donkey'?s years)\b")
# how the person has been, over days ("I have been feeling much better this week"): small talk
LIFE = re.compile(r"^(?:oh |well |you know,? |actually,? )*(?:i|we) (?:have been|am|was|feel|have"
                  r"|had|have had|got) (?!.*\b(?:you|your|it|this(?! (?:week|month|year|morning"
                  r"|afternoon|weekend))|that|robot|arm|pressure|speed)\b).*\b(?:this (?:week"
                  r"|month|year|morning|afternoon|weekend)|lately|recently"
                  r"|these days|all week|since (?:the|my|last|monday|tuesday|wednesday|thursday"
                  r"|friday|saturday|sunday|then)|for (?:days|weeks|months|ages|a while))\b")
# the person's likes and dislikes in life ("ugh, I hate Mondays"): small talk, unless about this
FEELING = re.compile(r"^(?:(?:ugh|oh|well|honestly|god|gosh)\s*,?\s*)*(?:i|we) (?:really )?(?:hate"
                     r"|love|adore|miss|can not stand|dread|loathe|enjoy)"
                     r" (?!(?:it|this|that|the way|how|when|what|you|your|the feeling|the pressure"
                     r"|the speed|the pace|being)\b)")
CONTENT = rx(r"(?:speed|pace|pressure|force|it|this|that|everything) (?:is|feels|seems) "
             r"(?:fine|good|perfect|great|right|nice|okay|just right|comfortable|lovely|ideal)"
             r"|i like (?:the|this|that|it|how)|(?:fast|slow|gentle|soft|firm|hard) enough"
             r"|(?:thanks|thank you)(?: so much| very much| a lot)?")
CARRY_ON = re.compile(r"^(?:oh,? |no,? )?(?:do not|do not you|no need to|you do not need to"
                      r"|you need not|you do not have to) stop\b"
                      r"(?! (?:\w+ing|at|by|near|on the|there|here))")
ACK = re.compile(r"^(?:oh |yes |yeah |okay |ah |ahh |wow |great |good |mmm |oh yes )*(?:that is |"
                 r"this is |it is |now |(?:that|this|it) (?:feels|seems|looks|is getting) )?"
                 r"(?:much |way |a lot |so |even )?(?:good|great|better|perfect|fine|nice|"
                 r"lovely|okay|excellent|wonderful|right|just right|awesome|comfortable|much "
                 r"better)(?: now| thanks| thank you| like that| keep it like that)*$")
BATTERED = re.compile(lx.BATTERED_BODY)  # "getting a bit battered": what the pressing does
SELF = re.compile(r"(?:\bi (?:feel|am|was|felt|get)|\bi am feeling|\bwe are|\bhe is|\bshe is"
                  r"|\bthey are|\bmy (?!\w+ (?:is|feels) (?:too|so))\w+ (?:is|was))"
                  r"(?: (?:so|very|really|kind of|a bit|pretty|ever so|rather|quite|a little"
                  r"|awfully|terribly|dreadfully|a tad))*\s*$")
ADDRESS = rx(r"you|it|this(?! (?:morning|afternoon|evening|week|weekend|month|year)\b)|that|go"
             r"|move|be|please|could|can|would|the robot|make|keep|get")
QUESTION_START = re.compile(r"^(?!how about|what about|why not|what if|do you (?:think|mind|reckon)"
                            r"|is it possible|is there (?:any )?way|are you able|would it be"
                            r"|do you want to)(?:how|what|why|where|who"
                            r"|when (?:is|are|will|do|does|did|can)|are you|is it|is that"
                            r"|do you|did you|have you)\b")
SATISFIED = rx(r"(?:is|are|feels|seems) (?:fine|good|okay|great|perfect|just right"
               r"|right(?! (?:at|by|on|over|up|down|next|near|in)\b))"
               r"|(?<!not )(?:fast|slow|hard|soft|gentle|firm|strong) enough")
STOP_HERE = rx(r"stop (?:right )?(?:here|there)|stay (?:right )?(?:here|there)|right there"
               r"|that (?:spot|place) is (?:good|right)"
               r"|(?:keep|stay) (?:at |on )?this (?:spot|place)")
# "that's some good applesauce right there": praise of a thing, not a place to stop at
PRAISE_THERE = rx(r"(?:good|great|nice|lovely|tasty|fine|gorgeous|delicious|yummy)(?: \w+){0,4}"
                  r" right there")
ME = rx(r"me|my body|my skin|you|the person|person|myself|him|her"
        r"|my (?:side|end|edge|bit)(?: of (?:the|it|this)(?: \w+)?)?")
MOVE_VERB = rx(r"go(?:es|ing)?|mov(?:e|es|ing)|stay(?:ing)?|com(?:e|ing)|get(?:ting)?"
               r"|keep(?:ing)?|scratch(?:ing)?|wip(?:e|ing)|work(?:ing)?|stick"
               r"|remain|rub(?:bing)?|wash(?:ing)?|scrub(?:bing)?|clean(?:ing)?|aim|put"
               r"|bring|hold|press(?:ing)?|massag(?:e|ing)|spend|touch(?:ing)?|stop|avoid"
               r"|dust(?:ing)?|polish(?:ing)?|sweep(?:ing)?|mop(?:ping)?|eras(?:e|ing)|go(?:ing)?")


# --- used by the clause parser ------------------------------------------------------------
# what may come just before a bare "up" / "down" that is a move: a motion verb, a grade, a
# complaint ("a bit up", "too far down", "move it up", "go back up")
MOVED = re.compile(r"(?:\b(?:move|moving|moved|go|going|goes|went|come|coming|came|shift\w*"
                   r"|slid\w*|pull\w*|get|getting|bring\w*|brought|take|taking|work\w*|head\w*|lift\w*|rais\w*"
                   r"|drop\w*|sink\w*|dip\w*"
                   r"|lower\w*|put|keep|stay|aim\w*|reach\w*|start\w*|finish\w*|wip\w*|scrub\w*"
                   r"|rub\w*|scratch\w*|brush\w*|wash\w*|dry\w*|dried|stroke\w*|push\w*|carr\w*|hold\w*"
                   r"|stretch\w*|edg\w*|inch\w*|creep\w*|nudg\w*|sweep\w*|clean\w*|do|doing|apply\w*"
                   r"|pat\w*|further|farther|bit|little"
                   r"|touch|tad|more|slightly|way|right|much|far|back|a lot|lots|fraction"
                   r"|smidge|notch|inch|centimetres?|cm|mm|bit more|little more|spot)\b"
                   r"(?: \w+){0,3}\s*$|^\s*$)")
DRIFT = re.compile(r"\b(?:wander|drift|stray|veer|creep|slid|slip)\w*\b")
TO_WALL = re.compile(r"\b(?:(?:towards?|nearer|closer to|up to|right up to|over to) the"
                     r" (?:wall|back)|(?:right )?into the back)(?! of (?!(?:the |this |that )?"
                     r"(?:shelf|shelves|table|surface|worktop|counter|desk|tray|cupboard|unit"
                     r"|bench|top|trolley|bookcase|sideboard|dresser|cabinet|mantelpiece)\b))\b")
FORGET = re.compile(r"^(?:just )?(?:forget|never mind|scrap|ignore|leave) (?:about )?(?:the )?"
                    r"(speed|pace|pressure|force)\b")
ON_IT = re.compile(r"\b(?:on|(?<!you are )at|around|round|near|by|over|off|onto) (?:it|them)\b")
SELF_FIX_ONLY = re.compile(r"(?:(?:no|nope|sorry|hang on|wait|actually|oops|i mean|i meant)"
                           r"\s*)+")
SELF_FIX = re.compile(r"^(?:(?:no|nope)(?: no)*(?:$| sorry| wait| i mean| i meant| hang on"
                      r"| actually)|sorry|i mean|i meant|hang on|wait|actually|or rather"
                      r"|make that|oops|scratch that)\b")
KEEP = re.compile(r"^(?:but |and )?(?:keep|leave) (?:the |your )?[a-z]+(?: [a-z]+){0,3}"
                  r" (?:as it is|as is|as they are|the same|unchanged)$"  # "keep the X as is"
                  r"|^(?:but |and )?(?:it is |that is )?(?:just |only )?the \w+(?: (?:bit|part"
                  r"|itself)|(?<=ing)(?: itself)?)"
                  r" (?:that )?(?:(?:i|you) (?:want|like|need|prefer)(?: it| them| kept)?"
                  r"|(?:should|needs to|has to|ought to) be|wants to be)"
                  r" (?:slow|gentle|soft|firm|hard|fast|quick|light|steady)$"
                  r"|^(?:the )?[a-z]+(?: [a-z]+){0,4} (?:is|are) (?:fine|okay|all right|alright"
                  r"|good|perfect|great|lovely)(?: (?:speed wise|as it is|as is|as they are))?$"
                  r"|^(?:but )?(?:it is|that is) (?:only|just) .* that (?:i|it|wants|needs)\b"
                  r"|^(?:but )?keep (?:the|my|your) [a-z]+(?: [a-z]+)? (?:firm|as it is|as they are"
                  r"|the same|like that|how it is|how they are)$")
PUT_ON = re.compile(r"\bput (?:(?:some|more|a bit|a little|a bit more|a little more|extra|a dab"
                    r"|a drop|a blob|a spot|plenty)(?: of)? )?"
                    r"(?:(?!pressure|weight|force|effort|muscle|elbow|it\b|that\b|this\b)[a-z]+ )?"
                    r"(?:on|onto|in|into) (?:the|my|your|a) "
                    r"|\b(?:clear|tidy|take|put|move|stack|load)\w* (?:the |my |those |these )?\w+"
                    r"(?: away)? (?:into|in) (?:the|a) (?:dishwasher|sink|bin|cupboard|drawer)")
# "I won't break": more force is fine, unless another change is said beside it (then it is why)
UNBREAKABLE = re.compile(r"\b" + lx.UNBREAKABLE)
# what a change is for ("so you don't slop water everywhere", "or it'll go everywhere")
PURPOSE = re.compile(r"\b(?:so (?:that )?(?:you|it|i|we|they|he|she|the \w+|there)"
                     r" (?:do not|does not|will not|would not|can not|is not|are not|do|will)"
                     r"|(?:or|otherwise|or else) (?:it|you|they|that)"
                     r" (?:will|would|might|could))\b")
# said to someone else, or about having been busy with them: not for the robot
ASIDE = re.compile(r"\b(?:i (?:was|am|were)|(?:that|it) was (?:just |only )?me)"
                   r" (?:just |only )?(?:talking|speaking|chatting|on the phone|on the line)"
                   r" (?:to|with)\b")
# "mind my elbow, be softer there": a warning that says where the change after it goes
MIND = re.compile(r"^(?:but |and |just |oh )*(?:mind|watch|careful (?:of|with|around|near)"
                  r"|be careful (?:of|with|around|near)) (?:the|my|your|those|these) ")
# after a change, the dirt is why ("push harder there, the hair's really ground in")
DIRT_REASON = re.compile(r"^(?:because |as |since |cos )?(?:there is |there are )?"
                         r"(?:the |some |this |that |all the |all this )?\w+"
                         r" (?:is |are |has |have |keeps |gets )?"
                         r"(?:\w+ ){0,2}(?:ground in|stuck|caked|dried on|baked on|dirty|filthy"
                         r"|grubby|sticky|greasy|still there|everywhere|building up|piling up"
                         r"|not coming off|not shifting|stubborn|smeared|crusted)\b")
# after a move, how it touches is why ("lift up slightly, you're dragging")
CONTACT_REASON = re.compile(r"^(?:because |as |since |cos )?(?:you are|it is|you keep|it keeps"
                            r"|the \w+ is) (?:just |only |still |barely |hardly |only just )?"
                            r"(?:dragging|scraping|catching|snagging|skimming|(?:barely|hardly"
                            r"|only just|not really|not even) touching|stopping short"
                            r"|falling short|not (?:quite |really )?(?:reaching|going far enough"
                            r"|getting far enough))\b")
SUBJECT = re.compile(r"^(?:the|our|this|that) ([a-z]+)(?: \w+){0,2} (?:is|are|was|were|keeps|goes"
                     r"|gets|is not|are not|isn't|end up|ends up|pile up|piles up|collect|collects"
                     r"|land|lands|fall|falls|drop|drops|spill|spills|stick|sticks)\b")
ALONG_BODY = re.compile(r" (?:my|the|your) (?:whole )?(?:" + lx.body_word_pattern() + r")\b")
