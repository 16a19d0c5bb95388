# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: "Ye can speed it up a wee bit, I'll be sat here till teatime."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-feed-pct-02
  trajectory: feeding
  utterance: "Increase velocity fifty percent."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
- id: vel-feed-mouth-03
  trajectory: feeding
  utterance: "Maybe, um, a touch slower when it's right at my mouth? I don't want it to bump my teeth, you know."
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: "You're pushing the spoon against his lips too hard."
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-bowl-02
  trajectory: feeding
  utterance: "You're only skimming the top, dear, press down a good bit harder in the bowl so you get a proper spoonful."
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-gentle-03
  trajectory: feeding
  utterance: "Gentler all round, pet."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: "Could you bring it a little closer to my mouth? I'm having to stretch my neck out like a tortoise."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-away-02
  trajectory: feeding
  utterance: "You're coming too close to her face, stay back from her mouth a bit."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-nearer-03
  trajectory: feeding
  utterance: "Approach point needs to be nearer the mouth."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: stage-feed-tomouth-01
  trajectory: feeding
  utterance: "Would it be possible to, er, go a bit slower on the way up to my mouth?"
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-back-02
  trajectory: feeding
  utterance: "Once I've had my mouthful ye can whip it away quicker."
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [7, 14, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: "Oh, it's all a bit slow and you're shoving it at my mouth, love, go quicker but be softer with the spoon on my lips."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-02
  trajectory: feeding
  utterance: "Half speed, half force."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force:
      at: all
      factor: [0.45, 0.55]
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - utterance: "Bring it closer to my mouth."
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: "Hmm, maybe just a tiny bit closer still?"
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: "Slow down near his mouth."
    reply: "mouth:\n    velocity: 1/2.0\nI'll go slower near his mouth."
  utterance: "Actually put that back how it was, he's fine with it."
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: up
      unchanged: {near: bowl}
- id: hist-feed-bowl-03
  trajectory: feeding
  history:
  - utterance: "Press harder."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Naw, I meant just in the bowl, no' at my mouth."
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
- id: hist-feed-answer-04
  trajectory: feeding
  history:
  - utterance: "Ooh, I'm not sure about this."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "Well, it's coming at me ever so fast, dear, it gives me a fright."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-mouth-01
  trajectory: feeding
  utterance: "come in closer to my mouse please"
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-slower-02
  trajectory: feeding
  utterance: "sew lower please"
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-gentle-03
  trajectory: feeding
  utterance: "be jen till with the spoon"
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-feed-faster-04
  trajectory: feeding
  utterance: "go a little fast her"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-feed-01
  trajectory: feeding
  utterance: "Stop it now, I'm full up."
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: "Please stop, she's coughing."
  expect: {outcome: stop}
- id: stop-feed-not-03
  trajectory: feeding
  utterance: "Oh, no, don't stop, I'm still, um, quite hungry actually."
  expect: {outcome: no_change}
- id: clar-feed-01
  trajectory: feeding
  utterance: "Ooh, I don't like that, dear."
  expect: {outcome: clarify}
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: "Something's off at the mouth."
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: "That's a braw bit of soup, that."
  expect: {outcome: ignore}
- id: ign-feed-02
  trajectory: feeding
  utterance: "Dad, do you want the telly on after?"
  expect: {outcome: ignore}
- id: imp-feed-01
  trajectory: feeding
  utterance: "Could you pop a bit of sugar on the next spoonful, dear?"
  expect: {outcome: no_change}
