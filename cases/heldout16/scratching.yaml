# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Can you scratch a little bit faster? It's ever so itchy.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-scr-02
  trajectory: scratching
  utterance: Slow it right down, it's making me dizzy watching.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-03
  trajectory: scratching
  utterance: Three times as fast, please.
  expect:
    outcome: change
    velocity:
      at: &id001
        near: left wrist
      factor:
      - 2.8
      - 3.1
- id: frc-scr-01
  trajectory: scratching
  utterance: Harder, dear, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-02
  trajectory: scratching
  utterance: That's a bit too scratchy, go lighter.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-03
  trajectory: scratching
  utterance: Press twice as hard.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: pos-scr-01
  trajectory: scratching
  utterance: A bit further up my arm, that's where it itches.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: Move up towards my elbow a little.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: pos-scr-03
  trajectory: scratching
  utterance: You're too close to my wrist, shift away from it.
  expect:
    outcome: change
    position:
      at: *id001
      away_from: left wrist
- id: stage-scr-01
  trajectory: scratching
  utterance: When you're done, pull away more slowly.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: down
      unchanged: &id002
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: stage-scr-02
  trajectory: scratching
  utterance: Come in a bit quicker at the beginning.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 1.05
      - 1.6
      unchanged: *id002
- id: multi-scr-01
  trajectory: scratching
  utterance: Quicker, and dig in a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: multi-scr-02
  trajectory: scratching
  utterance: Go up towards my elbow and be gentler.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
    force:
      at: all
      factor: down
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Ooh yes, harder again, just a tad.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: No, the other way, I meant quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-scr-03
  trajectory: scratching
  history:
  - utterance: Hmm, that's not it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Higher up, nearer the elbow.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: asr-scr-01
  trajectory: scratching
  utterance: could you scratch hard a please
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-02
  trajectory: scratching
  utterance: go up to the el bow a bit
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: asr-scr-03
  trajectory: scratching
  utterance: little soft her please
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-scr-01
  trajectory: scratching
  utterance: Okay, stop, that's done the trick.
  expect:
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: STOP. Now.
  expect:
    outcome: stop
- id: stop-scr-03
  trajectory: scratching
  utterance: Can you stop please?
  expect:
    outcome: stop
- id: stop-scr-not-04
  trajectory: scratching
  utterance: Stop scratching in the same spot, go higher up.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: stop-scr-not-05
  trajectory: scratching
  utterance: Stop dawdling, hurry it up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: clar-scr-01
  trajectory: scratching
  utterance: Ehh... no, not like that.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: It's not quite hitting the spot.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: Who won the match on Saturday, do you know?
  expect:
    outcome: ignore
- id: imp-scr-01
  trajectory: scratching
  utterance: Can you get the itch on my back as well?
  expect:
    outcome: no_change
- id: imp-scr-02
  trajectory: scratching
  utterance: Scratch my left ankle instead.
  expect:
    outcome: no_change
