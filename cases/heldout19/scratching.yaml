# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-slower-01
  trajectory: scratching
  utterance: Not so quick, dear, slow it right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-quicker-02
  trajectory: scratching
  utterance: That's lovely, but you could go a little quicker back and forth.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
      factor: [1.05, 1.6]
- id: vel-scr-snail-03
  trajectory: scratching
  utterance: Honestly, you're going at a snail's pace, much faster please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Give it some welly, I can hardly feel a thing.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-lighter-02
  trajectory: scratching
  utterance: Ouch, that's too scratchy, lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-wrist-03
  trajectory: scratching
  utterance: Go easy on the wrist bone, it's a bit sore.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: pos-scr-up-01
  trajectory: scratching
  utterance: The itch is further up my arm, towards the elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-higher-02
  trajectory: scratching
  utterance: A little higher up my forearm, please, that's where it itches.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-away-03
  trajectory: scratching
  utterance: Can you keep away from my wrist, it's raw where the watch strap rubs.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: stage-scr-leave-01
  trajectory: scratching
  utterance: When you're finished, you can move off quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-approach-02
  trajectory: scratching
  utterance: Come in slower at the beginning, it makes me jumpy when you swoop in like that.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: multi-scr-both-01
  trajectory: scratching
  utterance: Harder and a bit faster, that's what I need.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: multi-scr-upgentle-02
  trajectory: scratching
  utterance: Move up towards my elbow and be a bit gentler while you're at it.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: left wrist}
      toward: left elbow
- id: multi-scr-proper-03
  trajectory: scratching
  utterance: Slower, and give it a proper good scratch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Scratch a bit harder.
    reply: "global:\n    force: 1.5\nI'll scratch a little harder."
  utterance: Bit more than that even.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-scr-undo-02
  trajectory: scratching
  history:
  - utterance: Can you go slower?
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Hmm, that's too slow now, go back to the speed you had.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.6, 2.5]
- id: hist-scr-answer-03
  trajectory: scratching
  history:
  - utterance: That's not doing it for me.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's more up my arm where it itches.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-otherway-04
  trajectory: scratching
  history:
  - utterance: Scratch a bit faster.
    reply: "global:\n    velocity: 1.5\nI'll scratch a little faster."
  utterance: No, the other way round, I wanted it slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scr-hire-01
  trajectory: scratching
  utterance: little bit hire up my arm please
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
  note: a bit higher up my arm
- id: asr-scr-hardher-02
  trajectory: scratching
  utterance: a little hard her please
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
  note: a little harder please
- id: asr-scr-tofast-03
  trajectory: scratching
  utterance: slow down its to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
  note: slow down, it's too fast
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop! That's enough now, thank you.
  expect:
    outcome: stop
- id: stop-scr-not-02
  trajectory: scratching
  utterance: Stop dawdling, dear, it's driving me up the wall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-scr-not-03
  trajectory: scratching
  utterance: Oh, that's stopped the itch there, lovely, now further up towards my elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: clar-scr-01
  trajectory: scratching
  utterance: No, that's not quite it.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: Funny feeling on my wrist when you do that.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: Pass me the remote, would you, Dave?
  expect:
    outcome: ignore
- id: imp-scr-01
  trajectory: scratching
  utterance: Can you do the middle of my back as well?
  expect:
    outcome: no_change
- id: imp-scr-02
  trajectory: scratching
  utterance: Put some of that cream on it while you're there.
  expect:
    outcome: no_change
