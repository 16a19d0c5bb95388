# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-faster-01
  trajectory: scratching
  utterance: Quicker strokes, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-slower-02
  trajectory: scratching
  utterance: Whoa, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-scr-20pct-03
  trajectory: scratching
  utterance: Twenty percent faster would be about right.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Dig in a little bit more with it, I can barely feel a thing.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-softer-02
  trajectory: scratching
  utterance: Ow, lighter, that's scratching me raw.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-twice-03
  trajectory: scratching
  utterance: Try double the pressure on that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: pos-scr-up-01
  trajectory: scratching
  utterance: The itch is higher up, towards my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-upmore-02
  trajectory: scratching
  utterance: A little further up the arm.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-away-03
  trajectory: scratching
  utterance: Not right on the wrist bone, move off it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Come in quicker at the beginning.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: &id001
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
- id: stage-scr-leave-02
  trajectory: scratching
  utterance: Take your time going back afterwards.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: down
      unchanged: *id001
- id: multi-scr-01
  trajectory: scratching
  utterance: Harder and a bit faster, that's the spot.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    velocity:
      at: all
      factor: up
- id: multi-scr-02
  trajectory: scratching
  utterance: Slow it right down and ease off the pressure a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-scr-less-01
  trajectory: scratching
  history:
  - utterance: Gentler.
    reply: "global:\n    force: 1/2.0\nI'll be gentler."
  utterance: Less than that.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-scr-otherway-02
  trajectory: scratching
  history:
  - utterance: Change the speed.
    reply: "global:\n    velocity: 1/2.0\nI'm going slower."
  utterance: Wrong way round, do the opposite.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-scr-answer-03
  trajectory: scratching
  history:
  - utterance: Erm, something's off.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Right there's fine but faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-scr-faster-01
  trajectory: scratching
  utterance: can you go a bit fast or with that
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-scr-harder-02
  trajectory: scratching
  utterance: press a bit hard her on it
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-lighter-03
  trajectory: scratching
  utterance: a bit like her on the risk
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop it now, the itch is gone, stop.
  expect: &id002
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: Okay that'll do, stop it now.
  expect: *id002
- id: stop-scr-03
  trajectory: scratching
  utterance: Can you stop please, it's fine now.
  expect: *id002
- id: stop-scr-notstop-04
  trajectory: scratching
  utterance: Stop rushing, you're going like the clappers.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-notstop-05
  trajectory: scratching
  utterance: Don't you stop, that's absolute heaven.
  expect: &id004
    outcome: ignore
- id: clar-scr-01
  trajectory: scratching
  utterance: No no, not like that, dear.
  expect: &id003
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: That's worse somehow.
  expect: *id003
- id: ign-scr-01
  trajectory: scratching
  utterance: These mosquito bites are driving me mad.
  expect: *id004
- id: imp-scr-back-01
  trajectory: scratching
  utterance: Could you scratch between my shoulder blades instead?
  expect: &id005
    outcome: no_change
- id: imp-scr-ankle-02
  trajectory: scratching
  utterance: Now my right ankle's itching, get that.
  expect: *id005
