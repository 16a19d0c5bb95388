# cases/heldout8: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-slower-01
  trajectory: scratching
  utterance: Could you ease off the speed a bit, it's making me nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-scr-faster-02
  trajectory: scratching
  utterance: You can go quicker than that, I won't break.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-much-03
  trajectory: scratching
  utterance: Oh that's far too slow, get a move on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-scr-half-04
  trajectory: scratching
  utterance: Go at half the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: vel-scr-wrist-05
  trajectory: scratching
  utterance: Slow it right down around my wrist.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: [1, 14]
- id: vel-scr-bit-06
  trajectory: scratching
  utterance: Just a smidge faster if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Scratch a bit harder, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.0]
- id: frc-scr-softer-02
  trajectory: scratching
  utterance: Ooh, that's too rough on my skin, lighter please.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-lot-03
  trajectory: scratching
  utterance: You need to dig in a lot more than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-scr-wrist-04
  trajectory: scratching
  utterance: Go gentler on the wrist, it's tender there.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: frc-scr-pct-05
  trajectory: scratching
  utterance: Press about thirty percent harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.25, 1.35]
- id: frc-scr-slight-06
  trajectory: scratching
  utterance: Maybe a touch less pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: pos-scr-up-01
  trajectory: scratching
  utterance: Could you move further up my arm, the itch is higher.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-elbow-02
  trajectory: scratching
  utterance: Scratch closer to my elbow please.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-away-03
  trajectory: scratching
  utterance: Don't scratch so near my wrist bone.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-up-04
  trajectory: scratching
  utterance: The itchy bit is a little further up towards the elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stage-scr-back-01
  trajectory: scratching
  utterance: When you pull away afterwards, do it more slowly.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-approach-02
  trajectory: scratching
  utterance: Come in towards my arm a bit quicker at the beginning.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.05, 1.8]
      unchanged: *id001
- id: stage-scr-leave-03
  trajectory: scratching
  utterance: You can speed up on your way out.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: Could you go slower, and maybe a bit softer as well?
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-scr-02
  trajectory: scratching
  utterance: Faster, and press harder on my wrist.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left wrist}
      factor: up
- id: multi-scr-03
  trajectory: scratching
  utterance: Go up the arm a bit and scratch more firmly.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
    force: {at: all, factor: up}
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - {utterance: Slow down a little., reply: "global:\n    velocity: 1/1.3\nI'm slowing down a little."}
  utterance: Hmm, still a bit quick, slower again.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-scr-undo-02
  trajectory: scratching
  history:
  - {utterance: Press harder., reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: No, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: hist-scr-clar-03
  trajectory: scratching
  history:
  - {utterance: 'Hmm, something''s off.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's just moving too fast for me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-scr-opposite-04
  trajectory: scratching
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.3\nI'm going a bit faster."}
  utterance: Oops, I meant the other way, slower.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-scr-01
  trajectory: scratching
  utterance: can you go a little slow or
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: asr-scr-02
  trajectory: scratching
  utterance: be more jen tell on my risk
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
- id: asr-scr-03
  trajectory: scratching
  utterance: press hard or I can hardly feel it
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop, stop, that's sore!
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: Right, please stop now.
  expect: {outcome: stop}
- id: stop-scr-03
  trajectory: scratching
  utterance: Please stop, I need the loo.
  expect: {outcome: stop}
- id: stop-scr-notstop-04
  trajectory: scratching
  utterance: Can you stop scratching so hard?
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-scr-01
  trajectory: scratching
  utterance: Hmm, no, that's not quite what I wanted.
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: Something about my wrist feels funny.
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: My granddaughter's coming round this afternoon.
  expect: {outcome: ignore}
- id: ign-scr-02
  trajectory: scratching
  utterance: These midge bites are driving me mad.
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you do my left ankle next?
  expect: {outcome: no_change}
