# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Scratch a bit quicker, it's really itching.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001 [1.05, 1.6]
- id: vel-scr-02
  trajectory: scratching
  utterance: Slower, please, you're going at it like a woodpecker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-03
  trajectory: scratching
  utterance: Can you go loads faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-scr-04
  trajectory: scratching
  utterance: Half that speed, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: vel-scr-05
  trajectory: scratching
  utterance: That's a bit too speedy for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: frc-scr-01
  trajectory: scratching
  utterance: Scratch harder, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-02
  trajectory: scratching
  utterance: Ow, lighter.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-03
  trajectory: scratching
  utterance: Dig in a little more with the nails.
  expect:
    outcome: change
    force:
      at: all
      factor: *id001
- id: frc-scr-04
  trajectory: scratching
  utterance: A lot softer, it's starting to sting.
  expect:
    outcome: change
    force:
      at: all
      factor: &id003 [0.33, 0.56]
- id: frc-scr-05
  trajectory: scratching
  utterance: Can you press about three times harder?
  expect:
    outcome: change
    force:
      at: all
      factor: [2.8, 3.1]
- id: pos-scr-01
  trajectory: scratching
  utterance: Move up towards my elbow, that's where the itch is.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: Higher up the arm a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-03
  trajectory: scratching
  utterance: Not right on the wrist bone, it's sore.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-04
  trajectory: scratching
  utterance: Further along my forearm, nearer the elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-01
  trajectory: scratching
  utterance: Get out of the way quicker once you're done scratching.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: &id002 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-02
  trajectory: scratching
  utterance: Come in nice and slow at first.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id002
- id: stage-scr-03
  trajectory: scratching
  utterance: Speed up on the way in, you take ages to get here.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id002
- id: multi-scr-01
  trajectory: scratching
  utterance: Harder and faster, it's so itchy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: multi-scr-02
  trajectory: scratching
  utterance: Gentler, but keep the same speed.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: multi-scr-03
  trajectory: scratching
  utterance: Slow right down and scratch a little firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id003
    force:
      at: all
      factor: *id001
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Ooh yes, just a tad more of that.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm going slower."
  utterance: Ah, that's too slow now, go back to before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: hist-scr-03
  trajectory: scratching
  history:
  - utterance: That's not quite the spot.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Further up, towards my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-01
  trajectory: scratching
  utterance: scratch hard or please
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-02
  trajectory: scratching
  utterance: slow wear it tickles
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scr-03
  trajectory: scratching
  utterance: go up to words my elbow
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: That's done the trick, you can stop now.
  expect:
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: STOP, ow, you're hurting me!
  expect:
    outcome: stop
- id: stop-scr-03
  trajectory: scratching
  utterance: Stop going so fast at it, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-04
  trajectory: scratching
  utterance: Right, stop please.
  expect:
    outcome: stop
- id: clar-scr-01
  trajectory: scratching
  utterance: Eh, that's not doing it for me.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: Something's off.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: It's always worse at night, this itch.
  expect:
    outcome: ignore
- id: ign-scr-02
  trajectory: scratching
  utterance: Did you catch the rugby on Saturday?
  expect:
    outcome: no_change
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you put some cream on it afterwards?
  expect:
    outcome: no_change
- id: imp-scr-02
  trajectory: scratching
  utterance: Scratch my left knee instead.
  expect:
    outcome: no_change
