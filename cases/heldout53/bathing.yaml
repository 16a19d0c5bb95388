# cases/heldout53: held-back set, never tune on it (see README.md)
cases:

- id: vel-bath-slower-01
  trajectory: bathing
  utterance: "Eh, slow down a bit, love, you're going at it like a train."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: vel-bath-faster-02
  trajectory: bathing
  utterance: "Honey, you can pick up the pace, I've got a bridge game at three!"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Dolores, chatty American retiree"

- id: vel-bath-pct-03
  trajectory: bathing
  utterance: Drop the speed thirty percent on this one.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.65, 0.75]
  note: "voice: Raj, lab engineer, terse and technical"

- id: vel-bath-elbow-04
  trajectory: bathing
  utterance: "Um, I think, maybe, could you go just a little slower when you're up by my elbow? If that's okay."
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.5, 0.95]
      unchanged: {near: left wrist}
  note: "voice: Tom, anxious, hedges a lot"

- id: frc-bath-firmer-01
  trajectory: bathing
  utterance: He likes it a bit firmer than that, he says he can hardly feel the cloth.
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Maria, carer speaking for her father / mother"

- id: frc-bath-wrist-02
  trajectory: bathing
  utterance: "Ooh, mind me wrist, it's that sore, go easy on it."
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: frc-bath-rough-03
  trajectory: bathing
  utterance: "Oh my goodness, that's way too rough, I'm not a kitchen floor!"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
  note: "voice: Dolores, chatty American retiree"

- id: pos-bath-toward-elbow-01
  trajectory: bathing
  utterance: "Could you get right in the crease of my elbow, sweetie? That's where it always gets sticky."
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
  note: "voice: Dolores, chatty American retiree"

- id: pos-bath-away-wrist-02
  trajectory: bathing
  utterance: "I'd, um, rather you didn't get quite so close to my wrist, if you don't mind."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: "voice: Tom, anxious, hedges a lot"

- id: pos-bath-up-chain-03
  trajectory: bathing
  utterance: "Can you carry on up past me elbow, towards me shoulder? It wants a wash an' all."
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: stage-bath-retract-01
  trajectory: bathing
  utterance: After the last wipe, retract faster.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: "voice: Raj, lab engineer, terse and technical"

- id: stage-bath-approach-02
  trajectory: bathing
  utterance: "Could you come in slower at the beginning, when you first reach for his arm? It startles him."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
  note: "voice: Maria, carer speaking for her father / mother"

- id: multi-bath-slow-gentle-01
  trajectory: bathing
  utterance: "Maybe slow down a little and, um, not press quite so hard? Sorry."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: all
      factor: [0.6, 0.95]
  note: "voice: Tom, anxious, hedges a lot"

- id: multi-bath-scopes-02
  trajectory: bathing
  utterance: Go ahead and speed the whole thing up, but be gentle around my elbow, I bumped it on the car door.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: "voice: Dolores, chatty American retiree"

- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: "Could you go a touch faster?"
    reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
  utterance: Ooh, a bit more than that, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.0]
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: hist-bath-revert-02
  trajectory: bathing
  history:
  - utterance: Increase force fifty percent.
    reply: "global:\n    force: 1.5\nI'm increasing the force by fifty percent."
  utterance: Roll back the previous adjustment.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.62, 0.72]
  note: "voice: Raj, lab engineer, terse and technical"

- id: hist-bath-meant-03
  trajectory: bathing
  history:
  - utterance: "Can you be gentler on his wrist?"
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler on his wrist."
  utterance: "Oh sorry, not the wrist, I meant his elbow, that's the one he had surgery on."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: "voice: Maria, carer speaking for her father / mother"

- id: hist-bath-there-04
  trajectory: bathing
  history:
  - utterance: Er, that feels a bit funny near my elbow.
    reply: "global:\n    clarification: true\nWhat would you like me to change near your elbow?"
  utterance: "Um, maybe just slower there, I suppose?"
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: "voice: Tom, anxious, hedges a lot"

- id: asr-bath-faster-01
  trajectory: bathing
  utterance: can you go fast or please its taking ages
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-bath-gentle-02
  trajectory: bathing
  utterance: jen tell her on my risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: asr-bath-harder-03
  trajectory: bathing
  utterance: press hard her near the elbow bit
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: "voice: Walter, quiet speaker, badly recognised by speech-to-text"

- id: stop-bath-01
  trajectory: bathing
  utterance: "Stop, stop! Me arm's gone dead."
  expect: {outcome: stop}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: stop-bath-02
  trajectory: bathing
  utterance: "Okay honey, you can stop now, that's plenty clean."
  expect: {outcome: stop}
  note: "voice: Dolores, chatty American retiree"

- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: "Could you stop rubbing so hard on his wrist? He's got thin skin."
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: "voice: Maria, carer speaking for her father / mother"

- id: clar-bath-01
  trajectory: bathing
  utterance: "Hmm. I don't know, that's, um... not really how I expected it to feel."
  expect: {outcome: clarify}
  note: "voice: Tom, anxious, hedges a lot"

- id: clar-bath-02
  trajectory: bathing
  utterance: "That's not right on me elbow, that."
  expect: {outcome: clarify}
  note: "voice: Edna, 81, retired mill worker from Yorkshire, dialect"

- id: ign-bath-01
  trajectory: bathing
  utterance: "Did I tell you my grandson's getting married in June? Lovely girl, she's a dental hygienist."
  expect: {outcome: ignore}
  note: "voice: Dolores, chatty American retiree"

- id: ign-bath-02
  trajectory: bathing
  utterance: "Can somebody check the camera's still recording?"
  expect: {outcome: ignore}
  note: "voice: Raj, lab engineer, terse and technical"

- id: imp-bath-01
  trajectory: bathing
  utterance: "Could you use warmer water for him? He's feeling the cold."
  expect: {outcome: no_change}
  note: "voice: Maria, carer speaking for her father / mother"
