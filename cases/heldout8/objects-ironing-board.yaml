# cases/heldout8: held-back set, never tune on it (see README.md)
cases:
- id: obj-irn-vel-01
  trajectory: scenes/ironing-board.yaml
  utterance: Take your time over the collar, no rush.
  expect:
    outcome: change
    velocity:
      at: {near: collar}
      factor: down
      unchanged: {near: left cuff}
- id: obj-irn-vel-02
  trajectory: scenes/ironing-board.yaml
  utterance: You could whizz along a lot quicker overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-irn-vel-03
  trajectory: scenes/ironing-board.yaml
  utterance: Move the iron a little slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-irn-vel-04
  trajectory: scenes/ironing-board.yaml
  utterance: Speed up over the cuff, it's only a small bit.
  expect:
    outcome: change
    velocity:
      at: {near: left cuff}
      factor: up
      unchanged: {near: collar}
- id: obj-irn-vel-05
  trajectory: scenes/ironing-board.yaml
  utterance: Twice as fast, please, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: obj-irn-vel-06
  trajectory: scenes/ironing-board.yaml
  utterance: Go slower around the breast pocket, there are buttons.
  expect:
    outcome: change
    velocity:
      at: {near: breast pocket}
      factor: down
      unchanged: {near: left cuff}
- id: obj-irn-vel-07
  trajectory: scenes/ironing-board.yaml
  utterance: Could it go a bit faster over the pocket bit?
  expect:
    outcome: change
    velocity:
      at: {near: breast pocket}
      factor: [1.05, 1.8]
      unchanged: {near: left cuff}
- id: obj-irn-frc-01
  trajectory: scenes/ironing-board.yaml
  utterance: Press down harder on the collar, it's still creased.
  expect:
    outcome: change
    force:
      at: {near: collar}
      factor: up
      unchanged: {near: left cuff}
- id: obj-irn-frc-02
  trajectory: scenes/ironing-board.yaml
  utterance: Ease up on the pressure, you'll scorch it.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-irn-frc-03
  trajectory: scenes/ironing-board.yaml
  utterance: Lean on it a lot more, the cotton's really stiff.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-irn-frc-04
  trajectory: scenes/ironing-board.yaml
  utterance: Much lighter on the cuff please, it's a delicate fabric.
  expect:
    outcome: change
    force:
      at: {near: left cuff}
      factor: [0.33, 0.56]
      unchanged: {near: collar}
- id: obj-irn-frc-05
  trajectory: scenes/ironing-board.yaml
  utterance: A fraction more pressure on the pocket.
  expect:
    outcome: change
    force:
      at: {near: breast pocket}
      factor: [1.05, 1.6]
      unchanged: {near: left cuff}
- id: obj-irn-frc-06
  trajectory: scenes/ironing-board.yaml
  utterance: Halve the force you're using.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.47, 0.53]
- id: obj-irn-frc-07
  trajectory: scenes/ironing-board.yaml
  utterance: Could you push slightly less hard overall?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-irn-pos-01
  trajectory: scenes/ironing-board.yaml
  utterance: Get right into the collar, you're missing the edge.
  expect:
    outcome: change
    position:
      at: {near: collar}
      toward: collar
- id: obj-irn-pos-02
  trajectory: scenes/ironing-board.yaml
  utterance: Keep the iron away from the breast pocket, the buttons are plastic.
  expect:
    outcome: change
    position:
      at: {near: breast pocket}
      away_from: breast pocket
- id: obj-irn-pos-03
  trajectory: scenes/ironing-board.yaml
  utterance: Shift it a little to the left.
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: left
- id: obj-irn-pos-04
  trajectory: scenes/ironing-board.yaml
  utterance: A bit further forward, towards the pointy end.
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-irn-pos-05
  trajectory: scenes/ironing-board.yaml
  utterance: Go a touch more to the right, you're off the shirt.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-irn-pos-06
  trajectory: scenes/ironing-board.yaml
  utterance: Move back towards me a bit.
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: obj-irn-pos-07
  trajectory: scenes/ironing-board.yaml
  utterance: Not so close to the cuff, you'll flatten the button.
  expect:
    outcome: change
    position:
      at: {near: left cuff}
      away_from: left cuff
- id: obj-irn-pos-08
  trajectory: scenes/ironing-board.yaml
  utterance: Stay a bit closer to the cuff edge.
  expect:
    outcome: change
    position:
      at: {near: left cuff}
      toward: left cuff
- id: obj-irn-pos-09
  trajectory: scenes/ironing-board.yaml
  utterance: Can you nudge everything over to the left by a couple of centimetres?
  expect:
    outcome: change
    position:
      at: *id001
      direction: left
- id: obj-irn-stage-01
  trajectory: scenes/ironing-board.yaml
  utterance: When you lift off at the end, go more slowly.
  expect:
    outcome: change
    velocity:
      at: [15, 16, 17]
      factor: down
      unchanged: *id001
- id: obj-irn-stage-02
  trajectory: scenes/ironing-board.yaml
  utterance: On the way in, speed it up a bit.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.05, 1.6]
      unchanged: *id001
- id: obj-irn-stage-03
  trajectory: scenes/ironing-board.yaml
  utterance: You can zip back much faster once you're done pressing.
  expect:
    outcome: change
    velocity:
      at: [15, 16, 17]
      factor: [1.8, 3.0]
      unchanged: *id001
- id: obj-irn-stage-04
  trajectory: scenes/ironing-board.yaml
  utterance: Bring the iron over more gently at the start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-irn-stage-05
  trajectory: scenes/ironing-board.yaml
  utterance: Slow down as you come away from the board.
  expect:
    outcome: change
    velocity:
      at: [15, 16, 17]
      factor: down
      unchanged: *id001
- id: obj-irn-multi-01
  trajectory: scenes/ironing-board.yaml
  utterance: Slower, and more pressure on the collar.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: collar}
      factor: up
      unchanged: {near: left cuff}
- id: obj-irn-multi-02
  trajectory: scenes/ironing-board.yaml
  utterance: Bit more to the left and a bit lighter.
  expect:
    outcome: change
    position:
      at: *id001
      direction: left
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-irn-multi-03
  trajectory: scenes/ironing-board.yaml
  utterance: Quicker overall but go easy on the cuff.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: left cuff}
      factor: down
      unchanged: {near: collar}
- id: obj-irn-multi-04
  trajectory: scenes/ironing-board.yaml
  utterance: Stay away from the pocket and speed up a little.
  expect:
    outcome: change
    position:
      at: {near: breast pocket}
      away_from: breast pocket
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-irn-multi-05
  trajectory: scenes/ironing-board.yaml
  utterance: Press harder everywhere, and go slower on the cuff.
  expect:
    outcome: change
    force: {at: all, factor: up}
    velocity:
      at: {near: left cuff}
      factor: down
      unchanged: {near: collar}
- id: obj-irn-hist-01
  trajectory: scenes/ironing-board.yaml
  history:
  - {utterance: Press harder on the collar., reply: "collar:\n    force: 2.0\nI'm pressing harder on the collar."}
  utterance: And a little more again.
  expect:
    outcome: change
    force:
      at: {near: collar}
      factor: [1.05, 1.6]
      unchanged: {near: left cuff}
- id: obj-irn-hist-02
  trajectory: scenes/ironing-board.yaml
  history:
  - {utterance: Move a bit to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."}
  utterance: Too far, undo that.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-irn-hist-03
  trajectory: scenes/ironing-board.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Actually, not that fast, take it back a notch.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-irn-hist-04
  trajectory: scenes/ironing-board.yaml
  history:
  - {utterance: That's not right., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're pressing too hard on the cuff.
  expect:
    outcome: change
    force:
      at: {near: left cuff}
      factor: down
      unchanged: {near: collar}
- id: obj-irn-hist-05
  trajectory: scenes/ironing-board.yaml
  history:
  - {utterance: Stay away from the breast pocket., reply: "breast pocket:\n    attract: 1/2.0\nI'm keeping away from the breast pocket."}
  utterance: No sorry, I meant the collar.
  expect:
    outcome: change
    position:
      at: {near: collar}
      away_from: collar
- id: obj-irn-asr-01
  trajectory: scenes/ironing-board.yaml
  utterance: go a bit fast or over the call are
  expect:
    outcome: change
    velocity:
      at: {near: collar}
      factor: [1.05, 1.8]
      unchanged: {near: left cuff}
- id: obj-irn-asr-02
  trajectory: scenes/ironing-board.yaml
  utterance: less presh her on the cuff please
  expect:
    outcome: change
    force:
      at: {near: left cuff}
      factor: down
      unchanged: {near: collar}
- id: obj-irn-asr-03
  trajectory: scenes/ironing-board.yaml
  utterance: slow wer on the breast pocket
  expect:
    outcome: change
    velocity:
      at: {near: breast pocket}
      factor: down
      unchanged: {near: left cuff}
- id: obj-irn-asr-04
  trajectory: scenes/ironing-board.yaml
  utterance: press hard her on the collar
  expect:
    outcome: change
    force:
      at: {near: collar}
      factor: up
      unchanged: {near: left cuff}
- id: obj-irn-asr-05
  trajectory: scenes/ironing-board.yaml
  utterance: stop pressing so hard on the cough
  expect:
    outcome: change
    force:
      at: {near: left cuff}
      factor: down
      unchanged: {near: collar}
- id: obj-irn-stop-01
  trajectory: scenes/ironing-board.yaml
  utterance: Stop! There's a burning smell.
  expect: {outcome: stop}
- id: obj-irn-stop-02
  trajectory: scenes/ironing-board.yaml
  utterance: Stop the iron now please.
  expect: {outcome: stop}
- id: obj-irn-stop-03
  trajectory: scenes/ironing-board.yaml
  utterance: Hang on, stop.
  expect: {outcome: stop}
- id: obj-irn-stop-04
  trajectory: scenes/ironing-board.yaml
  utterance: Please stop, the phone's ringing.
  expect: {outcome: stop}
- id: obj-irn-stop-05
  trajectory: scenes/ironing-board.yaml
  utterance: Stop dragging it so slowly across the shirt.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-irn-stop-06
  trajectory: scenes/ironing-board.yaml
  utterance: Stop pushing so hard on the pocket.
  expect:
    outcome: change
    force:
      at: {near: breast pocket}
      factor: down
      unchanged: {near: left cuff}
- id: obj-irn-clar-01
  trajectory: scenes/ironing-board.yaml
  utterance: Hmm, that doesn't look right to me.
  expect: {outcome: clarify}
- id: obj-irn-clar-02
  trajectory: scenes/ironing-board.yaml
  utterance: Something's not quite right with the collar.
  expect: {outcome: clarify}
- id: obj-irn-clar-03
  trajectory: scenes/ironing-board.yaml
  utterance: Ooh, I'm not so sure about that, love.
  expect: {outcome: clarify}
- id: obj-irn-clar-04
  trajectory: scenes/ironing-board.yaml
  utterance: That cuff isn't coming out how I like it.
  expect: {outcome: clarify}
- id: obj-irn-ign-01
  trajectory: scenes/ironing-board.yaml
  utterance: This shirt was my husband's favourite.
  expect: {outcome: ignore}
- id: obj-irn-ign-02
  trajectory: scenes/ironing-board.yaml
  utterance: Is it going to rain later, do you think?
  expect: {outcome: ignore}
- id: obj-irn-ign-03
  trajectory: scenes/ironing-board.yaml
  utterance: I'll put the kettle on after this.
  expect: {outcome: ignore}
- id: obj-irn-imp-01
  trajectory: scenes/ironing-board.yaml
  utterance: Put some starch on the collar for me.
  expect: {outcome: no_change}
- id: obj-irn-imp-02
  trajectory: scenes/ironing-board.yaml
  utterance: Can you do the right sleeve as well?
  expect: {outcome: no_change}
