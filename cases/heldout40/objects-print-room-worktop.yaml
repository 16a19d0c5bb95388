# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: obj-prt-vel-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: You're going at a snail's pace, love, can you get a shift on?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-prt-vel-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Take it a good deal slower round the guillotine, that blade's lethal.
  expect:
    outcome: change
    velocity:
      at:
        near: paper guillotine
      factor: down
      unchanged: [7, 9, 12]
- id: obj-prt-vel-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Can you knock the speed up by about twenty per cent?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-prt-vel-04
  trajectory: scenes/print-room-worktop.yaml
  utterance: I'd rather you didn't rush past the label printer.
  expect:
    outcome: change
    velocity:
      at:
        near: label printer
      factor: down
      unchanged: [9, 12, 13]
- id: obj-prt-frc-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Put a bit more welly into it, there's toner all over.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.0]
- id: obj-prt-frc-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Don't lean on it so hard near the ream of paper, you'll split the wrapper.
  expect:
    outcome: change
    force:
      at:
        near: ream of paper
      factor: down
      unchanged: [3, 5, 9]
- id: obj-prt-frc-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Could you halve the pressure on the cloth?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-prt-pos-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Get in closer to the hole punch, the little paper dots end up all round it.
  expect:
    outcome: change
    position:
      at:
        near: hole punch
      toward: hole punch
- id: obj-prt-pos-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Give the photocopier a wider berth, I don't want it knocked.
  expect:
    outcome: change
    position:
      at:
        near: photocopier
      away_from: photocopier
- id: obj-prt-pos-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Scoot over a smidge to the left.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: left
- id: obj-prt-pos-04
  trajectory: scenes/print-room-worktop.yaml
  utterance: Reach a little further forward, you're leaving a strip along the far edge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: forward
- id: obj-prt-pos-05
  trajectory: scenes/print-room-worktop.yaml
  utterance: Could you move the whole thing a few centimetres to the right?
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: right
- id: obj-prt-pos-06
  trajectory: scenes/print-room-worktop.yaml
  utterance: Hover a touch higher, will you, you keep clipping the edges of things.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: up
- id: obj-prt-stage-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: On your way back out you can go a fair bit quicker.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-prt-stage-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Come in more slowly when you first head over.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-prt-multi-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Speed up generally, but go softer on the envelopes.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: stack of envelopes
      factor: down
      unchanged: [3, 11, 12]
- id: obj-prt-multi-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Slow down, and press a bit harder while you're at it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [1.05, 2.0]
- id: obj-prt-multi-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Ease off the pressure and nudge forward slightly.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: forward
- id: obj-prt-hist-01
  trajectory: scenes/print-room-worktop.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Bit more than that, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-prt-hist-02
  trajectory: scenes/print-room-worktop.yaml
  history:
  - utterance: Go easier on the hole punch.
    reply: "hole punch:\n    force: 1/2.0\nI'll be gentler at the hole punch."
  utterance: No, sorry, I meant the stapler, not the punch.
  expect:
    outcome: change
    force:
      at:
        near: stapler
      factor: down
- id: obj-prt-hist-03
  trajectory: scenes/print-room-worktop.yaml
  history:
  - utterance: Shift to the left a bit.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: Whoops, I meant the other way, sorry.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: right
- id: obj-prt-hist-04
  trajectory: scenes/print-room-worktop.yaml
  history:
  - utterance: Hmm, that's not how I'd do it.
    reply: "global:\n    clarification: true\nWhat would you like me to do differently?"
  utterance: You're rushing, just take your time with it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-prt-asr-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: can you go a little fast or now please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-prt-asr-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: less pressure by the whole punch
  expect:
    outcome: change
    force:
      at:
        near: hole punch
      factor: down
      unchanged: [3, 5, 12]
- id: obj-prt-asr-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: keep away from the gill a teen
  expect:
    outcome: change
    position:
      at:
        near: paper guillotine
      away_from: paper guillotine
- id: obj-prt-asr-04
  trajectory: scenes/print-room-worktop.yaml
  utterance: slow down buy the photo copy are
  expect:
    outcome: change
    velocity:
      at:
        near: photocopier
      factor: down
      unchanged: [3, 5, 7]
- id: obj-prt-stop-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Stop, stop, you've caught the paper!
  expect:
    outcome: stop
- id: obj-prt-stop-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Hang on, stop for a second please.
  expect:
    outcome: stop
- id: obj-prt-stop-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Stop dragging it so hard over the label printer.
  expect:
    outcome: change
    force:
      at:
        near: label printer
      factor: down
      unchanged: [9, 12, 13]
- id: obj-prt-clar-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Hmm, that's not really what I had in mind for the worktop.
  expect:
    outcome: clarify
- id: obj-prt-clar-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Something about the way you're doing the envelopes bothers me.
  expect:
    outcome: clarify
- id: obj-prt-clar-03
  trajectory: scenes/print-room-worktop.yaml
  utterance: Ooh, I don't know about that, you know.
  expect:
    outcome: clarify
- id: obj-prt-ign-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: That copier's been jammed since Tuesday, typical.
  expect:
    outcome: ignore
- id: obj-prt-ign-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Did anyone order more staples, do you know?
  expect:
    outcome: no_change
- id: obj-prt-imp-01
  trajectory: scenes/print-room-worktop.yaml
  utterance: Give the kettle a quick wipe while you're over there.
  expect:
    outcome: no_change
- id: obj-prt-imp-02
  trajectory: scenes/print-room-worktop.yaml
  utterance: Can you do round the shredder as well?
  expect:
    outcome: no_change
