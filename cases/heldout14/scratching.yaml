# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-quicker-01
  trajectory: scratching
  utterance: Could you scratch quicker than that?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-frantic-02
  trajectory: scratching
  utterance: Slow it right down, that's too frantic.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scr-percent-03
  trajectory: scratching
  utterance: Twenty percent faster, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: frc-scr-barely-01
  trajectory: scratching
  utterance: Harder, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-ease-02
  trajectory: scratching
  utterance: Ooh, ease off the pressure a little.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-scr-lot-03
  trajectory: scratching
  utterance: You can scratch a lot harder than that, honestly.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: pos-scr-higher-01
  trajectory: scratching
  utterance: The itch is a bit higher up my arm.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-bony-02
  trajectory: scratching
  utterance: Stay a bit further from my wrist, it's too bony there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: stage-scr-leave-01
  trajectory: scratching
  utterance: When you've finished scratching, move away quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 13
      - 14
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
- id: multi-scr-dig-01
  trajectory: scratching
  utterance: Go slower, but dig in a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.7
- id: multi-scr-elbow-02
  trajectory: scratching
  utterance: Faster, and closer to my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-undo-01
  trajectory: scratching
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Actually, no, can you put the speed back how you had it?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-scr-harder-02
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Go on, harder again than that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-scr-clarify-03
  trajectory: scratching
  history:
  - utterance: Mm, not quite.
    reply: "global:\n    clarification: true\nWhat should I change?"
  utterance: The itch is further up, nearer my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: asr-scr-stretch-01
  trajectory: scratching
  utterance: stretch a bit harder please
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
  note: 'ASR: scratch'
- id: asr-scr-fasther-02
  trajectory: scratching
  utterance: can you scratch fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
  note: 'ASR: faster'
- id: stop-scr-01
  trajectory: scratching
  utterance: Stop now, that's plenty.
  expect:
    outcome: stop
- id: stop-scr-02
  trajectory: scratching
  utterance: Oh, stop, it's starting to bleed.
  expect:
    outcome: stop
- id: stop-scr-03
  trajectory: scratching
  utterance: Stop, stop, stop!
  expect:
    outcome: stop
- id: stop-scr-notstop-04
  trajectory: scratching
  utterance: Stop scratching so softly.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: clar-scr-01
  trajectory: scratching
  utterance: Mm, that's not really hitting the spot.
  expect:
    outcome: clarify
- id: clar-scr-02
  trajectory: scratching
  utterance: Eh... not quite, no.
  expect:
    outcome: clarify
- id: clar-scr-wrist-03
  trajectory: scratching
  utterance: It feels funny round my wrist now.
  expect:
    outcome: clarify
- id: ign-scr-01
  trajectory: scratching
  utterance: I reckon I caught this rash off the cat.
  expect:
    outcome: ignore
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you dab some calamine lotion on it afterwards?
  expect:
    outcome: no_change
