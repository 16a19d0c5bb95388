# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: "I'm starving here, pal, could you speed it up?"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Bernie, chatty American retiree"
- id: vel-feed-slower-02
  trajectory: feeding
  utterance: "Could you go slower? He needs time to get ready for each spoonful."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Priya, carer speaking for the person"
- id: vel-feed-mouth-03
  trajectory: feeding
  utterance: Slow down near the mouth only.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: "voice: Tom, terse lab engineer"
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: "Could you, um, not press the spoon against my lips quite so much?"
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: "voice: Lena, hedges a lot"
- id: frc-feed-bowl-02
  trajectory: feeding
  utterance: "You're scraping that bowl summat rotten, go easy on it."
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: frc-feed-lighter-03
  trajectory: feeding
  utterance: "Everything's a little heavy-handed, could you lighten your touch overall?"
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: "voice: Bernie, chatty American retiree"
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: "Bring it right up to me mouth, love, I can't reach."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: pos-feed-away-02
  trajectory: feeding
  utterance: "She doesn't like the spoon coming so close to her face, can you keep it back a bit?"
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: "voice: Priya, carer speaking for the person"
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: "It's, um, a bit low? Maybe hold it a little higher when it gets to me."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
  note: "voice: Lena, hedges a lot"
- id: stage-feed-to-mouth-01
  trajectory: feeding
  utterance: Slower on the leg from bowl to mouth.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [8, 15, 22]
  note: "voice: Tom, terse lab engineer"
- id: stage-feed-back-02
  trajectory: feeding
  utterance: "When you're heading back to the bowl you can really hustle, no need to dawdle."
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [6, 13, 20]
  note: "voice: Bernie, chatty American retiree"
- id: multi-feed-slow-jab-01
  trajectory: feeding
  utterance: "Slower, and don't jab it in me mouth so hard."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: multi-feed-speed-closer-02
  trajectory: feeding
  utterance: "One and a half times the speed, and bring the spoon a bit nearer the mouth."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
    position:
      at: {near: mouth}
      toward: mouth
  note: "voice: Tom, terse lab engineer"
- id: multi-feed-fast-higher-03
  trajectory: feeding
  utterance: "Maybe a tiny bit faster? And, um, hold the spoon up a little higher too?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: mouth}
      direction: up
  note: "voice: Lena, hedges a lot"
- id: hist-feed-other-way-01
  trajectory: feeding
  history:
  - utterance: "He'd like it faster."
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: "Oh dear, no, the other way, he's struggling to keep up."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Priya, carer speaking for the person"
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: Keep further from the mouth.
    reply: "mouth:\n    attract: 1/2.0\nI'm keeping further from your mouth."
  utterance: Undo last.
  expect:
    outcome: change
    position:
      at: {closest: mouth, count: 3}
      toward: mouth
  note: "voice: Tom, terse lab engineer"
- id: hist-feed-clar-answer-03
  trajectory: feeding
  history:
  - utterance: "Nay, that's not right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "It's all just too quick for me, love, that's what."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: hist-feed-less-04
  trajectory: feeding
  history:
  - utterance: "Could you ease off the pressure on my lips?"
    reply: "mouth:\n    force: 1/2.0\nI'll be gentler at your mouth."
  utterance: "Even less, if you don't mind."
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
  note: "voice: Bernie, chatty American retiree"
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: slow down when your by my mouse
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
  note: "voice: Walter, badly recognised speech"
- id: asr-feed-too-close-02
  trajectory: feeding
  utterance: your coming to close to my face
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: "voice: Walter, badly recognised speech"
- id: asr-feed-speed-up-03
  trajectory: feeding
  utterance: could you speed of a bit
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Walter, badly recognised speech"
- id: stop-feed-01
  trajectory: feeding
  utterance: "Whoa whoa, stop, I've got a mouthful already!"
  expect: {outcome: stop}
  note: "voice: Bernie, chatty American retiree"
- id: stop-feed-02
  trajectory: feeding
  utterance: "Um, could you stop now, please? I think I'm full."
  expect: {outcome: stop}
  note: "voice: Lena, hedges a lot"
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: "Don't stop, she's fine, just a little slower on the way over from the bowl."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: [0.55, 0.95]
  note: "voice: Priya, carer speaking for the person"
- id: clar-feed-01
  trajectory: feeding
  utterance: "Nope, not like that."
  expect: {outcome: clarify}
  note: "voice: Tom, terse lab engineer"
- id: clar-feed-02
  trajectory: feeding
  utterance: "Eeh, I can't say I care for that."
  expect: {outcome: clarify}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: ign-feed-01
  trajectory: feeding
  utterance: "Mmm, not bad, this applesauce, not bad at all."
  expect: {outcome: ignore}
  note: "voice: Bernie, chatty American retiree"
- id: ign-feed-02
  trajectory: feeding
  utterance: "I'll put the kettle on after this, Mr Patel."
  expect: {outcome: ignore}
  note: "voice: Priya, carer speaking for the person"
- id: imp-feed-salt-01
  trajectory: feeding
  utterance: "Can you put a bit more salt in it, love?"
  expect: {outcome: no_change}
  note: "voice: Maggie, older Yorkshire woman, dialect"
