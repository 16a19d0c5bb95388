# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: "Ooh, steady on, love, you're going at it like a bull at a gate."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: Speed plus twenty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
  note: "voice: Tom, terse lab engineer"
- id: vel-bath-elbow-slower-03
  trajectory: bathing
  utterance: "I don't know, maybe you could, um, take it a little slower when you get round to the elbow part?"
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [0.6, 0.95]
      unchanged: {near: left wrist}
  note: "voice: Lena, hedges a lot"
- id: frc-bath-firmer-01
  trajectory: bathing
  utterance: "You're only tickling me, love, put some welly into it."
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: frc-bath-wrist-02
  trajectory: bathing
  utterance: "Less pressure at the wrist. Elbow's fine."
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: "voice: Tom, terse lab engineer"
- id: frc-bath-elbow-much-03
  trajectory: bathing
  utterance: "Oh boy, that's way too much pressure on my elbow, I've got arthritis there, you know."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [0.3, 0.65]
      unchanged: {near: left wrist}
  note: "voice: Bernie, chatty American retiree"
- id: pos-bath-up-01
  trajectory: bathing
  utterance: "Would it be alright, maybe, to go a bit further up my arm? Past the elbow, sort of?"
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
  note: "voice: Lena, hedges a lot"
- id: pos-bath-away-wrist-02
  trajectory: bathing
  utterance: "Don't go so near me wrist bone, love, give it a bit of room."
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: pos-bath-down-wrist-03
  trajectory: bathing
  utterance: "You're kinda skipping the bottom bit by my wrist, could you come down a little more toward it?"
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
  note: "voice: Bernie, chatty American retiree"
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: Approach slower. Contact speed is fine.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
  note: "voice: Tom, terse lab engineer"
- id: stage-bath-leave-02
  trajectory: bathing
  utterance: "When you're all done and heading off, feel free to zip out of there quicker."
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: *id001
  note: "voice: Bernie, chatty American retiree"
- id: multi-bath-slow-firm-01
  trajectory: bathing
  utterance: "Half speed, slightly more force."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force:
      at: all
      factor: [1.05, 1.6]
  note: "voice: Tom, terse lab engineer"
- id: multi-bath-fast-elbow-soft-02
  trajectory: bathing
  utterance: "She's fine with it going quicker, but can you be softer around her elbow?"
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
  note: "voice: Priya, carer speaking for the person"
- id: multi-bath-slow-gentle-03
  trajectory: bathing
  utterance: "Um, if it's okay, maybe slower, and, I guess, not pressing quite so hard?"
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
  note: "voice: Lena, hedges a lot"
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: "Press a bit harder, love."
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: "Aye, that's better, but a tad more yet."
  expect:
    outcome: change
    force: {at: all, factor: up}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Double the speed.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Roll that last one back.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
  note: "voice: Tom, terse lab engineer"
- id: hist-bath-meant-elbow-03
  trajectory: bathing
  history:
  - utterance: "Go easy on my wrist, would ya?"
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: "No no, not the wrist, I meant the elbow, sorry about that."
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
  note: "voice: Bernie, chatty American retiree"
- id: hist-bath-clar-answer-04
  trajectory: bathing
  history:
  - utterance: "He says that's not quite right."
    reply: "global:\n    clarification: true\nWhat would he like me to change?"
  utterance: "He'd like it slower, he's finding it a bit quick."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
  note: "voice: Priya, carer speaking for the person"
- id: asr-bath-faster-01
  trajectory: bathing
  utterance: could you go a bit fast or please
  expect:
    outcome: change
    velocity: {at: all, factor: up}
  note: "voice: Walter, badly recognised speech"
- id: asr-bath-gentle-wrist-02
  trajectory: bathing
  utterance: be a bit more jen tell on the risk part
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
  note: "voice: Walter, badly recognised speech"
- id: asr-bath-elbow-slow-03
  trajectory: bathing
  utterance: slow down a round my el bow
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
  note: "voice: Walter, badly recognised speech"
- id: stop-bath-01
  trajectory: bathing
  utterance: "Stop, stop, stop! That's me done for today."
  expect: {outcome: stop}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: stop-bath-02
  trajectory: bathing
  utterance: "Sorry, um, could you just stop for a moment? I need to scratch my nose."
  expect: {outcome: stop}
  note: "voice: Lena, hedges a lot"
- id: stop-bath-notstop-03
  trajectory: bathing
  utterance: "Hey, you can stop babying me, scrub a little harder, I won't break."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.7]
  note: "voice: Bernie, chatty American retiree"
- id: clar-bath-01
  trajectory: bathing
  utterance: "Hmm. I'm not sure, that doesn't feel quite right?"
  expect: {outcome: clarify}
  note: "voice: Lena, hedges a lot"
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: "Ey, summat's not right with me elbow there."
  expect: {outcome: clarify}
  note: "voice: Maggie, older Yorkshire woman, dialect"
- id: ign-bath-01
  trajectory: bathing
  utterance: "My grandson's flying in from Denver on Saturday, can't wait."
  expect: {outcome: ignore}
  note: "voice: Bernie, chatty American retiree"
- id: ign-bath-02
  trajectory: bathing
  utterance: "Dad, your tea's going cold on the side there."
  expect: {outcome: ignore}
  note: "voice: Priya, carer speaking for the person"
- id: imp-bath-back-01
  trajectory: bathing
  utterance: "Could you do me back while you're at it? It's that itchy."
  expect: {outcome: no_change}
  note: "voice: Maggie, older Yorkshire woman, dialect"
