# cases/heldout29: held-back set, never tune on it (see README.md)
# part A: built-in scenario 'feeding'
cases:
  - id: vel-feed-double-01
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "Oh, this is painfully slow, sweetie, you could go twice as fast and I'd still be fine."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.9, 2.1]}
  - id: vel-feed-lot-02
    trajectory: feeding
    note: "voice: carer speaking for the person"
    utterance: "He's waiting ages between spoonfuls, could you speed it up a lot?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-feed-bowl-03
    trajectory: feeding
    note: "voice: hesitant hedger"
    utterance: "Could you, um, go slower when you're scooping? I keep worrying it'll spill."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: vel-feed-third-04
    trajectory: feeding
    note: "voice: terse lab engineer"
    utterance: "Reduce speed by a third."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.72]}
  - id: frc-feed-bowl-01
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    utterance: "You're scraping the bottom of that bowl something awful, go easier on it."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: frc-feed-lips-02
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "Don't press the spoon so hard against my lips, honey, it's not a crowbar."
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-scoop-03
    trajectory: feeding
    note: "voice: carer speaking for the person"
    utterance: "She's hardly getting any on the spoon, can you scoop a bit firmer in the bowl?"
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: up, unchanged: {near: mouth}}
  - id: pos-feed-mouth-01
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    utterance: "Bring it right up to me mouth, love, I can't reach it from here."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-away-02
    trajectory: feeding
    note: "voice: hesitant hedger"
    utterance: "Um, it's coming quite close to my face, maybe not so close?"
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-bowl-03
    trajectory: feeding
    note: "voice: terse lab engineer"
    utterance: "Scoop lower in the bowl. You're skimming the top."
    expect:
      outcome: change
      position: {at: {near: bowl}, toward: bowl}
  - id: stage-feed-tomouth-01
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "When you're carrying it over to me, slow it down, honey, it wobbles."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-back-02
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    utterance: "Once I've had me mouthful you can whip back to the bowl a bit quicker."
    expect:
      outcome: change
      velocity: {at: [8, 15, 22], factor: up, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: multi-feed-fast-gentle-01
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "Go a bit faster overall, but be gentler with the spoon once it's in my mouth."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-slow-closer-02
    trajectory: feeding
    note: "voice: hesitant hedger"
    utterance: "Could you slow down a bit and, um, come a little closer to my mouth?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      position: {at: {near: mouth}, toward: mouth}
  - id: multi-feed-bowl-slow-03
    trajectory: feeding
    note: "voice: terse lab engineer"
    utterance: "Less force in the bowl. Also slower overall."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: {near: bowl}, factor: down, unchanged: {near: mouth}}
  - id: hist-feed-more-01
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Even quicker than that, love, I'll be here all day."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: hist-feed-undo-02
    trajectory: feeding
    note: "voice: hesitant hedger"
    history:
      - utterance: "Stay back a bit from my mouth."
        reply: "mouth:\n    attract: 1/2.0\nI'm staying further from your mouth."
    utterance: "Oh, um, could you undo that? I can't quite reach the spoon now."
    expect:
      outcome: change
      position: {at: {closest: mouth, count: 3}, toward: mouth}
  - id: hist-feed-meant-03
    trajectory: feeding
    note: "voice: carer speaking for the person"
    history:
      - utterance: "Gentler, please."
        reply: "global:\n    force: 1/2.0\nI'm being gentler."
    utterance: "No, sorry, I meant slower for her, not softer."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.6, 2.2]}
  - id: asr-feed-mouth-01
    trajectory: feeding
    note: "voice: badly recognised speech"
    utterance: "slow down when your near my mouse"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-reach-02
    trajectory: feeding
    note: "voice: badly recognised speech"
    utterance: "the spoons to far from my mouse"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: asr-feed-bet-03
    trajectory: feeding
    note: "voice: badly recognised speech"
    utterance: "you can speed up a bet"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "Stop, honey, I'm full as a tick."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    note: "voice: carer speaking for the person"
    utterance: "Wait, stop please, he needs to cough."
    expect:
      outcome: stop
  - id: stop-feed-notstop-03
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    utterance: "Can you stop shoving it at me so fast, love?"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down}
  - id: clar-feed-01
    trajectory: feeding
    note: "voice: hesitant hedger"
    utterance: "Hmm, I'm not sure I like this."
    expect:
      outcome: clarify
  - id: clar-feed-mouth-02
    trajectory: feeding
    note: "voice: terse lab engineer"
    utterance: "Mouth. Not right."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: chatty American retiree"
    utterance: "This applesauce tastes just like the kind my mother used to make back home."
    expect:
      outcome: ignore
  - id: ign-feed-02
    trajectory: feeding
    note: "voice: older Yorkshire woman"
    utterance: "Can you hear them blackbirds outside? Lovely."
    expect:
      outcome: no_change
  - id: imp-feed-honey-01
    trajectory: feeding
    note: "voice: carer speaking for the person"
    utterance: "Could you put a bit of honey on it for her? She likes it sweet."
    expect:
      outcome: no_change
