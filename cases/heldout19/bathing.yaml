# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-faster-01
  trajectory: bathing
  utterance: Come on, pet, you can go quicker than this, we'll be here all morning.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-slower-02
  trajectory: bathing
  utterance: Could you slow down a touch? It's all a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: frc-bath-harder-01
  trajectory: bathing
  utterance: Honestly, you can rub a little firmer, I'm tougher than I look.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-bath-wrist-02
  trajectory: bathing
  utterance: That's rubbing my wrist quite raw, ease off there would you.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: frc-bath-idiom-03
  trajectory: bathing
  utterance: I can hardly feel the flannel, put some elbow grease into it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
  note: 'idiom: the whole wipe, not the elbow'
- id: pos-bath-elbow-01
  trajectory: bathing
  utterance: You keep missing the bit by my elbow, get in closer there.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left elbow
- id: pos-bath-wrist-02
  trajectory: bathing
  utterance: Keep the cloth off my wrist, I've got a bandage on it.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-bath-up-03
  trajectory: bathing
  utterance: Could you carry on further up my arm, towards the shoulder?
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left shoulder
- id: stage-bath-leave-01
  trajectory: bathing
  utterance: Once you've finished washing, you can pull away a good bit faster.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-approach-02
  trajectory: bathing
  utterance: Coming in towards me at the start is a bit sudden, slow that part down.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: multi-bath-both-01
  trajectory: bathing
  utterance: Slower and softer, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-scopes-02
  trajectory: bathing
  utterance: Speed up a little overall but go easier on my wrist.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: multi-bath-elbow-03
  trajectory: bathing
  utterance: Press firmer at my elbow and get a bit closer in to it.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
    position:
      at: {near: left elbow}
      toward: left elbow
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Be a bit gentler, would you?
    reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
  utterance: Still too much, even lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Could you hurry it up?
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: No, that's too fast now, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.7]
- id: hist-bath-meant-03
  trajectory: bathing
  history:
  - utterance: Gentler on my wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: Oops, my mistake, it's my elbow that wants the gentle touch, not the wrist.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
- id: hist-bath-answer-04
  trajectory: bathing
  history:
  - utterance: Ooh, I'm not sure about that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just a bit rough, that's all.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: hist-bath-same-05
  trajectory: bathing
  history:
  - utterance: Slow down around my wrist.
    reply: "left wrist:\n    velocity: 1/2.0\nI'll slow down at your wrist."
  utterance: And the same at the elbow end, please.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-bath-gentle-01
  trajectory: bathing
  utterance: be more jen tell on the risk please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
  note: gentle on the wrist
- id: asr-bath-toofast-02
  trajectory: bathing
  utterance: woah your going way to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
  note: you're going way too fast
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: press hard her on my el bow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
  note: press harder on my elbow
- id: stop-bath-01
  trajectory: bathing
  utterance: Ow! Stop it, stop, that really hurts.
  expect:
    outcome: stop
- id: stop-bath-not-02
  trajectory: bathing
  utterance: Stop scrubbing so hard, it stings.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-bath-not-03
  trajectory: bathing
  utterance: Don't stop, you're doing fine, just a touch slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, no, that's not how the nurse does it.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: Something's not right at my wrist.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: Did you remember to feed the cat this morning, Jean?
  expect:
    outcome: ignore
- id: imp-bath-01
  trajectory: bathing
  utterance: The water's gone cold, can you warm it up for me?
  expect:
    outcome: no_change
- id: imp-bath-02
  trajectory: bathing
  utterance: Do my feet after this, they need a wash too.
  expect:
    outcome: no_change
