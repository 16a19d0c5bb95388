# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Scratch quicker, it's really itching.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-02
  trajectory: scratching
  utterance: Slightly slower strokes, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-scr-03
  trajectory: scratching
  utterance: Can you triple your speed?
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: [2.8, 3.05]
- id: vel-scr-04
  trajectory: scratching
  utterance: You're going a tad too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: frc-scr-01
  trajectory: scratching
  utterance: Harder! Really dig in there.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-scr-02
  trajectory: scratching
  utterance: That's scratching a bit too hard, go softer.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: frc-scr-03
  trajectory: scratching
  utterance: Can you do it with double the pressure?
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: frc-scr-04
  trajectory: scratching
  utterance: Mm, lighter, it's starting to sting.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-05
  trajectory: scratching
  utterance: A fraction firmer, if you can.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: pos-scr-01
  trajectory: scratching
  utterance: The itch is further up, more towards my elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: A little higher up the arm.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-03
  trajectory: scratching
  utterance: Not right on the wrist bone, move off it a bit.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-04
  trajectory: scratching
  utterance: Closer in to the wrist, you're barely reaching it.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-scr-01
  trajectory: scratching
  utterance: Don't rush towards me before you start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-02
  trajectory: scratching
  utterance: When you pull away at the end, go faster.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: multi-scr-01
  trajectory: scratching
  utterance: Faster and harder, please, it's driving me mad.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: Go a little slower but press a lot harder.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: all
      factor: [1.8, 3.0]
- id: multi-scr-03
  trajectory: scratching
  utterance: Gentler, and move up towards my elbow a bit.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-01
  trajectory: scratching
  history:
  - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
  utterance: Just a smidge more than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-scr-02
  trajectory: scratching
  history:
  - {utterance: Slower near my wrist., reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."}
  utterance: No, that's too slow now, go back a little.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: up
- id: hist-scr-03
  trajectory: scratching
  history:
  - {utterance: Hmm., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Just quicker.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-scr-01
  trajectory: scratching
  utterance: can you scratch hard her there
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-02
  trajectory: scratching
  utterance: a little bit slow were please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-scr-03
  trajectory: scratching
  utterance: more to word my elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: Right, stop now, that's done the trick.
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: No no no, stop!
  expect: {outcome: stop}
- id: stop-scr-03
  trajectory: scratching
  utterance: Ow, stop, you're hurting me!
  expect: {outcome: stop}
- id: stop-scr-04
  trajectory: scratching
  utterance: Don't stop, that's lovely, just a touch harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: clar-scr-01
  trajectory: scratching
  utterance: That's not really where it itches.
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: Eh, I'm not so sure that's working.
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: Oh, that's the nurse at the door.
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: I think it's these new tablets making me itchy.
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you scratch my back instead?
  expect: {outcome: no_change}
