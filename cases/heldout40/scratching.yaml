# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-slower-01
  trajectory: scratching
  utterance: "Mum wants you to slow down a touch, it's a bit frantic."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Priya, carer speaking for the person"
- id: vel-scr-much-faster-02
  trajectory: scratching
  utterance: "Gosh, could you scratch a whole lot faster? It's itching like crazy."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
  note: "voice: Bernie, chatty American retiree"
- id: vel-scr-third-03
  trajectory: scratching
  utterance: Cut speed by a third.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.62, 0.72]
  note: "voice: Tom, terse lab engineer"
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: "Give it a proper good scratch, love, you're barely touching."
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: "Could you maybe, um, ease up on the pressure just slightly? If that's alright?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Lena, hedges a lot"
- id: frc-scr-triple-03
  trajectory: scratching
  utterance: Triple the force.
  expect:
    outcome: change
    force:
      at: all
      factor: [2.8, 3.0]
  note: "voice: Tom, terse lab engineer"
- id: pos-scr-up-01
  trajectory: scratching
  utterance: "It's actually itchier a bit higher up my arm, can you move on up toward my elbow?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: "voice: Bernie, chatty American retiree"
- id: pos-scr-away-wrist-02
  trajectory: scratching
  utterance: "He's got a graze right by his wrist bone, can you keep the scratcher away from there?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: "voice: Priya, carer speaking for the person"
- id: pos-scr-closer-wrist-03
  trajectory: scratching
  utterance: "Get right in by me wrist, that's where the itch is."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: "It's a bit, um, startling how fast you come at me at the beginning. Maybe slower there?"
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
  note: "voice: Lena, hedges a lot"
- id: stage-scr-retract-02
  trajectory: scratching
  utterance: Speed up the retract after scratching.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
  note: "voice: Tom, terse lab engineer"
- id: multi-scr-slow-hard-01
  trajectory: scratching
  utterance: "Slower and harder, love, like you mean it."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: multi-scr-fast-easy-02
  trajectory: scratching
  utterance: "Okay so I'd like it faster, and, uh, go a little easier with the pressure too."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Bernie, chatty American retiree"
- id: multi-scr-numbers-03
  trajectory: scratching
  utterance: "Force down fifty percent, speed up fifty percent."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
    force:
      at: all
      factor: [0.45, 0.55]
  note: "voice: Tom, terse lab engineer"
- id: hist-scr-other-way-01
  trajectory: scratching
  history:
  - utterance: "Could you maybe move a little away from my wrist?"
    reply: "left wrist:\n    attract: 1/1.5\nI'm moving a little away from your wrist."
  utterance: "Oh, sorry, no, actually the other way, I think?"
  expect:
    outcome: change
    position:
      at: {closest: left wrist, count: 10}
      toward: left wrist
  note: "voice: Lena, hedges a lot"
- id: hist-scr-more-02
  trajectory: scratching
  history:
  - utterance: "Slow down a bit, love."
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Bit more, it's still too quick."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: hist-scr-clar-answer-03
  trajectory: scratching
  history:
  - utterance: "Hmm, that's kinda weird."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "Well, it's like you're pushing too hard, I guess."
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: "voice: Bernie, chatty American retiree"
- id: hist-scr-undo-04
  trajectory: scratching
  history:
  - utterance: "She'd like it firmer."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Oh, she's changed her mind, put it back how it was."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
  note: "voice: Priya, carer speaking for the person"
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: can you scratch it a bit hard her
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Walter, badly recognised speech"
- id: asr-scr-less-force-02
  trajectory: scratching
  utterance: less for us on the rest
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: "voice: Walter, badly recognised speech"
- id: asr-scr-slower-03
  trajectory: scratching
  utterance: can you go slow were
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Walter, badly recognised speech"
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop. Itch is gone.
  expect: {outcome: stop}
  note: "voice: Tom, terse lab engineer"
- id: stop-scr-02
  trajectory: scratching
  utterance: "Please stop, he's had enough now, thank you."
  expect: {outcome: stop}
  note: "voice: Priya, carer speaking for the person"
- id: stop-scr-notstop-03
  trajectory: scratching
  utterance: "Stop dawdling, love, get a move on."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: clar-scr-01
  trajectory: scratching
  utterance: "Nah, that's not really doing it for me."
  expect: {outcome: clarify}
  note: "voice: Bernie, chatty American retiree"
- id: clar-scr-02
  trajectory: scratching
  utterance: "She's pulling a face at that, I don't think she likes it."
  expect: {outcome: clarify}
  note: "voice: Priya, carer speaking for the person"
- id: ign-scr-01
  trajectory: scratching
  utterance: "Our Sandra's got a new puppy, little terror it is."
  expect: {outcome: ignore}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: ign-scr-02
  trajectory: scratching
  utterance: "Oh, I think it might rain later, actually."
  expect: {outcome: ignore}
  note: "voice: Lena, hedges a lot"
- id: imp-scr-ankle-01
  trajectory: scratching
  utterance: "My ankle's been driving me nuts all week, can you scratch down there?"
  expect: {outcome: no_change}
  note: "voice: Bernie, chatty American retiree"
