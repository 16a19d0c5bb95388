# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-woodpecker-01
  trajectory: scratching
  utterance: You're going at it like a woodpecker, slow down!
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-twenty-02
  trajectory: scratching
  utterance: Could you scratch about twenty percent faster?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: vel-scr-bit-03
  trajectory: scratching
  utterance: Bit quicker on the scratching, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-scr-itchy-01
  trajectory: scratching
  utterance: Harder, it's really itchy!
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-lot-02
  trajectory: scratching
  utterance: Scratch a lot harder, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-scr-ease-03
  trajectory: scratching
  utterance: Ease up a little, you'll take the skin off.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-scr-halve-04
  trajectory: scratching
  utterance: Halve the pressure, please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.48
      - 0.52
- id: pos-scr-itchup-01
  trajectory: scratching
  utterance: The itch is further up, towards my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-uparm-02
  trajectory: scratching
  utterance: Move up my arm a bit.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-bone-03
  trajectory: scratching
  utterance: Not right on the wrist bone, a bit away from it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-moretoward-04
  trajectory: scratching
  utterance: It's more toward the elbow than that.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Come in a bit slower before you start scratching.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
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
- id: stage-scr-retreat-02
  trajectory: scratching
  utterance: Once you're done you can whizz off faster.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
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
- id: multi-scr-spot-01
  trajectory: scratching
  utterance: Faster and harder, that's the spot.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: multi-scr-upgentle-02
  trajectory: scratching
  utterance: A bit further up my arm, and gentler please.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
    force:
      at: all
      factor: down
- id: multi-scr-slowpress-03
  trajectory: scratching
  utterance: Slower but press in a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'll scratch harder."
  utterance: A little more than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-scr-undo-02
  trajectory: scratching
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: No, undo that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: asr-scr-hardher-01
  trajectory: scratching
  utterance: scratch hard her please
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-elbow-02
  trajectory: scratching
  utterance: move up towards my el bow
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-scr-enough-01
  trajectory: scratching
  utterance: That's enough now, stop.
  expect:
    outcome: stop
- id: stop-scr-notstop-02
  trajectory: scratching
  utterance: Stop going so fast at it, there's no rush.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-whoa-03
  trajectory: scratching
  utterance: Whoa, stop stop stop!
  expect:
    outcome: stop
- id: clar-scr-spot-01
  trajectory: scratching
  utterance: That's not really the spot.
  expect:
    outcome: clarify
- id: clar-scr-ugh-02
  trajectory: scratching
  utterance: Ugh, it's not doing it for me.
  expect:
    outcome: clarify
- id: ign-scr-garden-01
  trajectory: scratching
  utterance: I got bitten by something in the garden yesterday.
  expect:
    outcome: ignore
- id: imp-scr-back-01
  trajectory: scratching
  utterance: Now scratch my back for me.
  expect:
    outcome: no_change
