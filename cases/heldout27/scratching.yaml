# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-slower-01
  trajectory: scratching
  utterance: Slow down a smidge, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-scr-quicker-02
  trajectory: scratching
  utterance: Quicker strokes, please, it's more satisfying that way.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-twice-03
  trajectory: scratching
  utterance: Could you go about twice as fast?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Scratch harder, I can hardly feel a thing through this sleeve.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-rough-02
  trajectory: scratching
  utterance: Ow, that's way too rough.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-scr-half-03
  trajectory: scratching
  utterance: Ease off the pressure by about half.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: pos-scr-up-01
  trajectory: scratching
  utterance: The itch isn't there, it's further up my arm, sweetheart.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-wristbone-02
  trajectory: scratching
  utterance: Not so close to the wrist bone, please.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: stage-scr-start-01
  trajectory: scratching
  utterance: You can come in a bit quicker at the start.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 1.05
      - 1.6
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
- id: stage-scr-after-02
  trajectory: scratching
  utterance: Go slower when you move your arm away from me afterwards.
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
  utterance: Harder and faster, please.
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
  utterance: Much gentler, and a bit slower too.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-scr-03
  trajectory: scratching
  utterance: Scratch higher up my arm, and a bit more slowly.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'll press harder."
  utterance: Ooh, even harder.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-scr-less-02
  trajectory: scratching
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, that's a bit too quick now, knock it back a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.55
      - 0.95
- id: hist-scr-undo-03
  trajectory: scratching
  history:
  - utterance: Scratch a bit softer.
    reply: "global:\n    force: 1/1.5\nI'll scratch a little softer."
  utterance: No, put it back the way it was.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.3
      - 1.7
- id: hist-scr-answer-04
  trajectory: scratching
  history:
  - utterance: That's not the right spot.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Higher up than that, more toward the elbow end.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-harder-01
  trajectory: scratching
  utterance: scratch a bit hard or
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-scr-faster-02
  trajectory: scratching
  utterance: could you go fast or with the scratching please
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-scr-elbow-03
  trajectory: scratching
  utterance: bit further up the arm towards the el bow
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: Okay, stop now please.
  expect:
    outcome: stop
- id: stop-scr-nonstop-02
  trajectory: scratching
  utterance: Stop digging in so hard, it stings.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-scr-nonstop-03
  trajectory: scratching
  utterance: Ooh, don't stop, that's exactly the spot.
  expect:
    outcome: no_change
- id: clar-scr-01
  trajectory: scratching
  utterance: That's not quite doing it for me.
  expect:
    outcome: clarify
- id: clar-scr-wrist-02
  trajectory: scratching
  utterance: Something about my wrist isn't right.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: That nice nurse said she'd pop back around three o'clock.
  expect:
    outcome: ignore
- id: ign-scr-02
  trajectory: scratching
  utterance: Lovely weather we're having, isn't it?
  expect:
    outcome: ignore
- id: imp-scr-back-01
  trajectory: scratching
  utterance: Can you do my back next? It's driving me mad.
  expect:
    outcome: no_change
- id: imp-scr-cream-02
  trajectory: scratching
  utterance: Put some cream on it after, would you?
  expect:
    outcome: no_change
