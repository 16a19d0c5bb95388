# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: "Buddy, at this rate I'll be ninety before lunch is over, can you speed the whole thing up?"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-feed-slower-02
  trajectory: feeding
  utterance: "Steady, love, slow it down a bit, I can't keep up."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.97]
- id: vel-feed-third-03
  trajectory: feeding
  utterance: "Reduce velocity by a third."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: vel-feed-mouth-04
  trajectory: feeding
  utterance: "Um, could it maybe slow down a bit right when it's near my mouth? Sorry."
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: "She says the spoon's pressing on her lip too much, can you go easier there?"
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: "More force in the bowl when scooping."
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-heavy-03
  trajectory: feeding
  utterance: "You're being awful heavy-handed with that spoon, love."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: "Bring it in closer to my mouth, man, I can't reach it from here."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-face-02
  trajectory: feeding
  utterance: "Can you not come quite so close to her face? It's making her nervous."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: "Sorry, could the spoon come up just a little higher? It's sort of at my chin."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
- id: pos-feed-bowl-04
  trajectory: feeding
  utterance: "Go deeper into the bowl on each scoop."
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: stage-feed-tomouth-01
  trajectory: feeding
  utterance: "Go a bit slower bringing it up to me mouth, I don't want it all down me front."
  expect:
    outcome: change
    velocity:
      at: [5, 6, 12, 13, 19, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-back-02
  trajectory: feeding
  utterance: "Once I've got the food, you can head back to the bowl a lot quicker."
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: [1.6, 3.0]
      unchanged: [3, 4, 5, 6, 7, 10, 11, 12, 13, 14, 17, 18, 19, 20, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: "Sorry, um, could you go a little slower, and maybe not come quite so close to my mouth?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.97]
    position:
      at: {near: mouth}
      away_from: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: "Faster between bowl and mouth, gentler at the mouth."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: hist-feed-otherway-01
  trajectory: feeding
  history:
  - utterance: "Slow down a bit, love."
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "No, t'other way, love, I meant quicker!"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: hist-feed-answer-02
  trajectory: feeding
  history:
  - utterance: "She's not happy with that."
    reply: "global:\n    clarification: true\nWhat would she like me to change?"
  utterance: "She says it's all just a bit too fast for her."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-feed-undo-03
  trajectory: feeding
  history:
  - utterance: "Bring it closer to my mouth."
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: "Nah, that's way too close, undo that."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: asr-feed-01
  trajectory: feeding
  utterance: "bring the spoon nearer my mouse please"
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: 'ASR of: mouth'
- id: asr-feed-02
  trajectory: feeding
  utterance: "could you go slow a near my mouth"
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: 'ASR of: slower near'
- id: asr-feed-03
  trajectory: feeding
  utterance: "you can go quick her than this"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: 'ASR of: quicker than this'
- id: stop-feed-01
  trajectory: feeding
  utterance: "Oh, um, sorry, can you stop? Please stop."
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: "Hang on, stop, stop, I've still got a mouthful!"
  expect: {outcome: stop}
- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: "Can you stop bringing it right up against her lips? Just a little further off would be better."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: clar-feed-01
  trajectory: feeding
  utterance: "Eh, I dunno, this just ain't working for me, pal."
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: "Something's off near the mouth."
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: "Ooh, this is nice, is it apple?"
  expect: {outcome: no_change}
- id: ign-feed-02
  trajectory: feeding
  utterance: "Sorry, that was me talking to my sister on the phone."
  expect: {outcome: ignore}
- id: imp-feed-01
  trajectory: feeding
  utterance: "Any chance you could put a bit of salt on this first?"
  expect: {outcome: no_change}
