# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster
  trajectory: scratching
  utterance: Faster, please.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-tad-slower
  trajectory: scratching
  utterance: Just a tad slower for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-scr-three-times
  trajectory: scratching
  utterance: Three times as fast as this.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
      factor: [2.8, 3.05]
- id: frc-scr-harder
  trajectory: scratching
  utterance: Harder. I can barely feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-scr-double
  trajectory: scratching
  utterance: Give it double the pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: frc-scr-way-too-hard
  trajectory: scratching
  utterance: Ouch, that's way too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.3, 0.6]
- id: frc-scr-slightly-less
  trajectory: scratching
  utterance: Slightly less pressure would be nice.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: pos-scr-up-arm
  trajectory: scratching
  utterance: Could you scratch a bit further up my arm?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-toward-elbow
  trajectory: scratching
  utterance: Move over toward my elbow.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stage-scr-approach-slow
  trajectory: scratching
  utterance: Come in slower before you touch me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-retreat-fast
  trajectory: scratching
  utterance: Once you're finished scratching, pull away faster.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-harder-slower
  trajectory: scratching
  utterance: A little harder and a little slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    force:
      at: all
      factor: [1.05, 1.8]
- id: multi-scr-fast-hard
  trajectory: scratching
  utterance: Quicker and with more oomph.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: hist-scr-other-way
  trajectory: scratching
  history:
  - {utterance: Speed up., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Wrong way round, the other way.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.15, 0.6]
- id: hist-scr-ease-off
  trajectory: scratching
  history:
  - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
  utterance: Hmm, now that's too much, ease off a little.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.95]
- id: hist-scr-still-quick
  trajectory: scratching
  history:
  - {utterance: A bit slower., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a bit."}
  utterance: Still a bit quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: asr-scr-harder-risk
  trajectory: scratching
  utterance: Press harder on my risk.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: up
- id: asr-scr-slow-were
  trajectory: scratching
  utterance: Go a little slow were.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: asr-scr-softer-dash
  trajectory: scratching
  utterance: soft her please it's too rough
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: stop-scr-triple
  trajectory: scratching
  utterance: No no, stop it.
  expect: {outcome: stop}
- id: stop-scr-hurts
  trajectory: scratching
  utterance: Stop, that hurts!
  expect: {outcome: stop}
- id: stop-scr-not-fast
  trajectory: scratching
  utterance: Stop rushing me like that.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-scr-uncomfortable
  trajectory: scratching
  utterance: I'm not comfortable with this.
  expect: {outcome: clarify}
- id: clar-scr-not-like-that
  trajectory: scratching
  utterance: No, not like that, dear.
  expect: {outcome: clarify}
- id: ign-scr-warm
  trajectory: scratching
  utterance: It's quite warm in here today.
  expect: {outcome: ignore}
- id: ign-scr-game
  trajectory: scratching
  utterance: Did you watch the match last night, Harold?
  expect: {outcome: ignore}
- id: imp-scr-back
  trajectory: scratching
  utterance: Now do my back, it's itching terribly.
  expect: {outcome: no_change}
