# cases/heldout38: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: "Och, you're going at it like a train, slow yourself down a wee bit."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-bath-pct-02
  trajectory: bathing
  utterance: "Speed up by twenty percent."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: vel-bath-quicker-03
  trajectory: bathing
  utterance: "Oh, you can go a good bit quicker than that, I used to do my own washing in half the time, you know."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-bath-wrist-04
  trajectory: bathing
  utterance: "I think, um, maybe go a little slower around the wrist? If that's alright."
  expect:
    outcome: change
    velocity:
      at:
        near: "left wrist"
      factor: down
      unchanged:
        near: "left elbow"
- id: frc-bath-lighter-01
  trajectory: bathing
  utterance: "Mum's skin is ever so thin, could you go much lighter with the cloth?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-bath-elbow-02
  trajectory: bathing
  utterance: "Give my elbow a proper scrub, you're barely touching it."
  expect:
    outcome: change
    force:
      at:
        near: "left elbow"
      factor: up
      unchanged:
        near: "left wrist"
- id: frc-bath-firmer-03
  trajectory: bathing
  utterance: "Increase contact force slightly."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: pos-bath-away-elbow-01
  trajectory: bathing
  utterance: "Don't come in so close to my elbow, hen, give it a wee bit of room."
  expect:
    outcome: change
    position:
      at:
        near: "left elbow"
      away_from: "left elbow"
- id: pos-bath-up-shoulder-02
  trajectory: bathing
  utterance: "While you're at it, could you carry on up past the elbow towards my shoulder? The top of my arm never gets done."
  expect:
    outcome: change
    position:
      at:
        near: "left elbow"
      toward: "left shoulder"
- id: pos-bath-closer-wrist-03
  trajectory: bathing
  utterance: "You're missing his wrist, can you stay closer to it?"
  expect:
    outcome: change
    position:
      at:
        near: "left wrist"
      toward: "left wrist"
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: "When you first come towards me, at the start, could you maybe come in a bit more slowly? It sort of makes me jump."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-retreat-02
  trajectory: bathing
  utterance: "Faster on the retreat after the last pass."
  expect:
    outcome: change
    velocity:
      at: [17, 18, 19]
      factor: up
      unchanged: *id001
- id: multi-bath-slow-soft-01
  trajectory: bathing
  utterance: "Oh, that's a bit rough and a bit quick, dear, slow down and ease off the pressure."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-bath-elbow-leave-02
  trajectory: bathing
  utterance: "Press a bit harder on her elbow, and when you're all done you can hurry off quicker."
  expect:
    outcome: change
    force:
      at:
        near: "left elbow"
      factor: up
      unchanged:
        near: "left wrist"
    velocity:
      at: [17, 18, 19]
      factor: up
      unchanged: *id001
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: "Slow down a bit."
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Aye, bit more again."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: "Increase force."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Roll back that last adjustment."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-bath-elbow-03
  trajectory: bathing
  history:
  - utterance: "Gentler on my wrist, please."
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: "Oh, sorry, no, I think I actually meant the elbow, not the wrist, if that makes sense."
  expect:
    outcome: change
    force:
      at:
        near: "left elbow"
      factor: down
- id: hist-bath-answer-04
  trajectory: bathing
  history:
  - utterance: "Hmm, I don't know about that."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "Well, it's just going a bit too quick for my liking, love."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-bath-gentle-wrist-01
  trajectory: bathing
  utterance: "can you go easier round my risk bone"
  expect:
    outcome: change
    force:
      at:
        near: "left wrist"
      factor: down
      unchanged:
        near: "left elbow"
- id: asr-bath-faster-02
  trajectory: bathing
  utterance: "a touch fast or if you can"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: "push a bit hard or near the elbow"
  expect:
    outcome: change
    force:
      at:
        near: "left elbow"
      factor: up
      unchanged:
        near: "left wrist"
- id: stop-bath-01
  trajectory: bathing
  utterance: "Stop, stop! That's enough now."
  expect: {outcome: stop}
- id: stop-bath-02
  trajectory: bathing
  utterance: "Could you, um, please stop for a moment?"
  expect: {outcome: stop}
- id: stop-bath-not-03
  trajectory: bathing
  utterance: "You can stop scrubbing like I'm a dirty pot, dear, I'm not that mucky."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-bath-01
  trajectory: bathing
  utterance: "Hmm, she's pulling a face, something's not right."
  expect: {outcome: clarify}
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: "Elbow pass feels off."
  expect: {outcome: clarify}
- id: ign-bath-01
  trajectory: bathing
  utterance: "My granddaughter's getting married in June, did I tell you?"
  expect: {outcome: ignore}
- id: ign-bath-02
  trajectory: bathing
  utterance: "Oh, that's lovely and warm, that is."
  expect: {outcome: ignore}
- id: imp-bath-01
  trajectory: bathing
  utterance: "Can you do his feet as well after this?"
  expect: {outcome: no_change}
