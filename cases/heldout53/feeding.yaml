# cases/heldout53: held-back set, never tune on it (see README.md)
cases:

- id: vel-feed-pct-01
  trajectory: feeding
  utterance: Speed up twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: "voice: Raj, lab engineer, terse and technical"

- id: vel-feed-pigeon-02
  trajectory: feeding
  utterance: "Not so fast with that spoon, love, I'm not a racing pigeon."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: vel-feed-mouth-03
  trajectory: feeding
  utterance: "Could you, um, maybe come in a bit more slowly right at my mouth? I'm a bit nervous of the spoon."
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: [0.6, 0.95]
      unchanged: {near: bowl}
  note: "voice: Tom, anxious, hedges a lot"

- id: frc-feed-lips-01
  trajectory: feeding
  utterance: "Oh, you're pushing that spoon against my lips a little hard there, hon."
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: "voice: Dolores, chatty American retiree"

- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: "Scoop with more force, you're only skimming the top."
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: "voice: Raj, lab engineer, terse and technical"

- id: frc-feed-lighten-03
  trajectory: feeding
  utterance: "Dad says it all feels a bit heavy-handed, can you lighten your touch overall?"
  expect:
    outcome: change
    force: {at: all, factor: down}
  note: "voice: Maria, carer speaking for her father / mother"

- id: pos-feed-toward-01
  trajectory: feeding
  utterance: "Bring it right up to me mouth, I can't be stretching forward like this."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: pos-feed-away-02
  trajectory: feeding
  utterance: "He's a bit wary of the spoon near his face, can you stay a little further back from his mouth?"
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: "voice: Maria, carer speaking for her father / mother"

- id: pos-feed-higher-03
  trajectory: feeding
  utterance: "Er, could you hold it a bit higher when it gets to me? Just a little."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
  note: "voice: Tom, anxious, hedges a lot"

- id: stage-feed-carry-01
  trajectory: feeding
  utterance: "Could you go a little slower while you're carrying the spoon over to me? I keep thinking it's going\
    \ to spill."
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
  note: "voice: Dolores, chatty American retiree"

- id: stage-feed-return-02
  trajectory: feeding
  utterance: "Return-to-bowl speed: increase."
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
  note: "voice: Raj, lab engineer, terse and technical"

- id: stage-feed-start-03
  trajectory: feeding
  utterance: "When you first come across toward the bowl at the beginning, could you take it slower? He gets a fright."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21]
  note: "voice: Maria, carer speaking for her father / mother"

- id: multi-feed-01
  trajectory: feeding
  utterance: "Slower, love, and don't shove it at me mouth so hard."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: multi-feed-02
  trajectory: feeding
  utterance: Velocity up fifty percent, scoop force down fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
    force:
      at: {near: bowl}
      factor: [0.4, 0.65]
      unchanged: {near: mouth}
  note: "voice: Raj, lab engineer, terse and technical"

- id: multi-feed-03
  trajectory: feeding
  utterance: "Bring the spoon in closer to my mouth and go a touch slower when you do, I've got this wobbly tooth."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
    velocity:
      at: [7, 14, 21]
      factor: down
  note: "voice: Dolores, chatty American retiree"

- id: hist-feed-tiny-01
  trajectory: feeding
  history:
  - utterance: "Could you maybe go a bit slower?"
    reply: "global:\n    velocity: 1/1.5\nI'm going a little slower."
  utterance: "Sorry, a tiny bit more?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, anxious, hedges a lot"

- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: "Could you bring the spoon closer to my mouth?"
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: "Oh no, that's too close, honey, go back to how you had it."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: "voice: Dolores, chatty American retiree"

- id: hist-feed-answer-03
  trajectory: feeding
  history:
  - utterance: "He doesn't seem happy with that."
    reply: "global:\n    clarification: true\nWhat would he like me to change?"
  utterance: "He says it's all going too quick for him."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Maria, carer speaking for her father / mother"

- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: bring it closer to my mouse i cant reach
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-feed-slow-02
  trajectory: feeding
  utterance: slow were with the spoon
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-feed-gentle-03
  trajectory: feeding
  utterance: be gentle or in the bowl
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: stop-feed-01
  trajectory: feeding
  utterance: "Stop, please stop, he's coughing."
  expect: {outcome: stop}
  note: "voice: Maria, carer speaking for her father / mother"

- id: stop-feed-02
  trajectory: feeding
  utterance: "Ooh stop, love, I've not swallowed the last lot yet."
  expect: {outcome: stop}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: stop-feed-notstop-03
  trajectory: feeding
  utterance: "Can you stop coming quite so close to my face with it, hon? It makes me go cross-eyed."
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
  note: "voice: Dolores, chatty American retiree"

- id: clar-feed-01
  trajectory: feeding
  utterance: "Something's off with that last one."
  expect: {outcome: clarify}
  note: "voice: Raj, lab engineer, terse and technical"

- id: clar-feed-02
  trajectory: feeding
  utterance: "Ooh, I'm not keen on that, love, not one bit."
  expect: {outcome: clarify}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: ign-feed-01
  trajectory: feeding
  utterance: "Mmm, is this the apple sauce? My mother used to make hers with cinnamon."
  expect: {outcome: ignore}
  note: "voice: Dolores, chatty American retiree"

- id: ign-feed-02
  trajectory: feeding
  utterance: "Oh, um, is it raining out? I think I can hear it on the window."
  expect: {outcome: ignore}
  note: "voice: Tom, anxious, hedges a lot"

- id: imp-feed-01
  trajectory: feeding
  utterance: "Can you warm it up a bit? It's gone stone cold."
  expect: {outcome: no_change}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"
