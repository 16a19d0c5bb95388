# cases/heldout57: held-back set, never tune on it (see README.md)
# Part A: built-in scenario 'feeding'. Voices are named in each case's note.
cases:
  - id: vel-feed-01
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "By 'eck, I'll be ninety by the time that spoon gets here. Speed up, love."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-feed-02
    trajectory: feeding
    note: "voice: Dev, terse lab engineer"
    utterance: "Triple the velocity."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.8, 3.05]}
  - id: vel-feed-03
    trajectory: feeding
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Would it be okay to go, like, slightly quicker? Only if it's no trouble."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-feed-04
    trajectory: feeding
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Can it go slower near his mouth? He panics when it comes at him fast."
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-01
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    utterance: "Whoa, that spoon's jabbing my lips, can you ease up on the pressure when it gets to my mouth?"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: frc-feed-02
    trajectory: feeding
    note: "voice: Dev, terse lab engineer"
    utterance: "Scoop force in the bowl: increase slightly."
    expect:
      outcome: change
      force: {at: {near: bowl}, factor: [1.03, 1.6], unchanged: {near: mouth}}
  - id: frc-feed-03
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Tha's pressing on me lip like tha's posting a letter. Lighter!"
    expect:
      outcome: change
      force: {at: {near: mouth}, factor: down}
  - id: pos-feed-01
    trajectory: feeding
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Um, could you maybe bring the spoon a bit closer to my mouth? I have to lean quite far."
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: pos-feed-02
    trajectory: feeding
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Not so close to his face, please, he likes to take it off the spoon himself."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: pos-feed-03
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    utterance: "It keeps bumping my nose, honey, could you bring it in a little lower?"
    expect:
      outcome: change
      position: {at: {near: mouth}, direction: down}
  - id: stage-feed-01
    trajectory: feeding
    note: "voice: Dev, terse lab engineer"
    utterance: "Transit to the mouth: slower. Scooping: unchanged."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
  - id: stage-feed-02
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Tha can come back t'bowl a lot faster, there's nowt on t'spoon then."
    expect:
      outcome: change
      velocity: {at: [8, 15], factor: [1.8, 3.0], unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]}
  - id: multi-feed-01
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    utterance: "Could you speed up in general, but don't press so hard when it touches my lips?"
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: multi-feed-02
    trajectory: feeding
    note: "voice: Rosa, carer speaking for her father"
    utterance: "Slower on the way up to his mouth, and don't push it in so far."
    expect:
      outcome: change
      velocity: {at: [6, 13, 20], factor: down, unchanged: [3, 4, 10, 11, 17, 18]}
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-01
    trajectory: feeding
    note: "voice: Tom, hedges and apologises a lot"
    history:
      - utterance: "Maybe a little faster?"
        reply: "global:\n    velocity: 1.5\nI'm going a little faster."
    utterance: "Hmm, maybe just a little more, if that's okay?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
  - id: hist-feed-02
    trajectory: feeding
    note: "voice: Dev, terse lab engineer"
    history:
      - utterance: "Move closer to the mouth."
        reply: "mouth:\n    attract: 2.0\nI'm moving closer to your mouth."
    utterance: "Too far. Undo."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: hist-feed-03
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    history:
      - utterance: "Slow down near me mouth, love."
        reply: "mouth:\n    velocity: 1/2.0\nI'll slow down near your mouth."
    utterance: "Nay, not there, I meant when tha's in t'bowl."
    expect:
      outcome: change
      velocity: {at: {near: bowl}, factor: down}
  - id: hist-feed-04
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    history:
      - utterance: "Hmm, I dunno about this."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "The speed, I guess? It's like watching paint dry."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: asr-feed-01
    trajectory: feeding
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "slow down when you get near my mouse please"
    expect:
      outcome: change
      velocity: {at: {near: mouth}, factor: down, unchanged: {near: bowl}}
  - id: asr-feed-02
    trajectory: feeding
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "go a bit quick her please i'm starving"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.7]}
  - id: asr-feed-03
    trajectory: feeding
    note: "voice: Obi, speech badly recognised (raw ASR transcript)"
    utterance: "bring it bit closer my mouth"
    expect:
      outcome: change
      position: {at: {near: mouth}, toward: mouth}
  - id: stop-feed-01
    trajectory: feeding
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Oh -- could you, um, stop? Please stop."
    expect:
      outcome: stop
  - id: stop-feed-02
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "Right, stop now, I'm full to bursting."
    expect:
      outcome: stop
  - id: stop-feed-03
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    utterance: "Stop bringing it right up to my teeth, hon, I can reach."
    expect:
      outcome: change
      position: {at: {near: mouth}, away_from: mouth}
  - id: clar-feed-01
    trajectory: feeding
    note: "voice: Dev, terse lab engineer"
    utterance: "Hmm. That's off somehow."
    expect:
      outcome: clarify
  - id: clar-feed-02
    trajectory: feeding
    note: "voice: Rosa, carer speaking for her father"
    utterance: "He doesn't like what it's doing at his mouth."
    expect:
      outcome: clarify
  - id: ign-feed-01
    trajectory: feeding
    note: "voice: Peggy, 82, broad Yorkshire dialect"
    utterance: "This soup's grand, is it leek and potato?"
    expect:
      outcome: no_change
  - id: ign-feed-02
    trajectory: feeding
    note: "voice: Bev, chatty American retiree"
    utterance: "Oh look, the cardinals are back at the feeder!"
    expect:
      outcome: ignore
  - id: imp-feed-01
    trajectory: feeding
    note: "voice: Tom, hedges and apologises a lot"
    utterance: "Could you maybe blow on it first? It might be a little hot."
    expect:
      outcome: no_change
