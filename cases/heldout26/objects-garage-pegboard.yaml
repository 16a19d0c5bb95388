# cases/heldout26: held-back set, never tune on it (see README.md)
cases:
- id: obj-peg-vel-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: You're going at a snail's pace, pick it up a bit.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-peg-vel-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Halve your speed, I want to watch how you go about it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-peg-vel-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Go a lot slower past the hand saw, them teeth will catch the duster.
  expect:
    outcome: change
    velocity:
      at: {near: hand saw}
      factor: down
      unchanged: {near: tape measure}
- id: obj-peg-frc-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: You're barely touching it, there's years of sawdust on that board.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-peg-frc-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Ease off a little, the board's only hanging on a couple of screws.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-peg-frc-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Lighter round the spirit level, the bubble's cracked already.
  expect:
    outcome: change
    force:
      at: {near: spirit level}
      factor: down
      unchanged: {near: claw hammer}
- id: obj-peg-pos-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Get in closer to the claw hammer, the dust is thick behind it.
  expect:
    outcome: change
    position:
      at: {near: claw hammer}
      toward: claw hammer
- id: obj-peg-pos-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Go nearer the tape measure, you keep missing the hook it hangs off.
  expect:
    outcome: change
    position:
      at: {near: tape measure}
      toward: tape measure
- id: obj-peg-pos-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Don't go so near the garden shears, they're sharp and they'll snag.
  expect:
    outcome: change
    position:
      at: {near: garden shears}
      away_from: garden shears
- id: obj-peg-pos-04
  trajectory: scenes/garage-pegboard.yaml
  utterance: I'd rather you kept your distance from the hand saw.
  expect:
    outcome: change
    position:
      at: {near: hand saw}
      away_from: hand saw
- id: obj-peg-dir-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: A bit higher, you're doing the same strip as last time.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-peg-dir-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Drop it down a few centimetres, would you.
  expect:
    outcome: change
    position: {at: all, direction: down}
- id: obj-peg-dir-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Shuffle over to the right a touch.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-peg-stage-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: When you pull away at the end, do it slowly, the extension lead's trailing just there.
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]
- id: obj-peg-stage-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Come at the board a bit slower to begin with.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.6, 0.95]
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28]
- id: obj-peg-stage-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: While you're actually dusting, go faster; getting there and back is fine.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]
      factor: up
      unchanged: [1, 2, 27, 28]
- id: obj-peg-multi-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Faster and firmer, I haven't got all day.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: obj-peg-multi-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Slow right down by the tape measure and don't press on it so hard either.
  expect:
    outcome: change
    velocity:
      at: {near: tape measure}
      factor: down
      unchanged: {near: spirit level}
    force:
      at: {near: tape measure}
      factor: down
      unchanged: {near: hand saw}
- id: obj-peg-multi-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Move a little to the left and go gentler overall.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position: {at: all, direction: left}
- id: obj-peg-hist-01
  trajectory: scenes/garage-pegboard.yaml
  history:
  - {utterance: Go closer to the spirit level., reply: "spirit level:\n    attract: 2.0\nI'm moving closer to the\
      \ spirit level."}
  utterance: A bit more than that.
  expect:
    outcome: change
    position:
      at: {near: spirit level}
      toward: spirit level
- id: obj-peg-hist-02
  trajectory: scenes/garage-pegboard.yaml
  history:
  - {utterance: Speed up., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: That's too quick now, bring it down a notch.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-peg-hist-03
  trajectory: scenes/garage-pegboard.yaml
  history:
  - {utterance: Press harder near the claw hammer., reply: "claw hammer:\n    force: 2.0\nI'll press harder near\
      \ the claw hammer."}
  utterance: Nah, scrap that last one, it was better before.
  expect:
    outcome: change
    force:
      at: {near: claw hammer}
      factor: down
      unchanged: {near: tape measure}
- id: obj-peg-hist-04
  trajectory: scenes/garage-pegboard.yaml
  history:
  - {utterance: Shift a bit to the left., reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to\
      \ the left."}
  utterance: Not that way, you daft thing, the opposite way.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-peg-asr-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: slow down near the hands or
  expect:
    outcome: change
    velocity:
      at: {near: hand saw}
      factor: down
      unchanged: {near: claw hammer}
- id: obj-peg-asr-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: keep a way from the garden shares
  expect:
    outcome: change
    position:
      at: {near: garden shears}
      away_from: garden shears
- id: obj-peg-asr-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: go closer to the spear it level
  expect:
    outcome: change
    position:
      at: {near: spirit level}
      toward: spirit level
- id: obj-peg-asr-04
  trajectory: scenes/garage-pegboard.yaml
  utterance: you can press hard or than that on the board
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-peg-stop-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Stop right now, the board's coming off the wall!
  expect: {outcome: stop}
- id: obj-peg-stop-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Stop dawdling and get on with it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-peg-stop-03
  trajectory: scenes/garage-pegboard.yaml
  utterance: Hold on a sec... okay, stop.
  expect: {outcome: stop}
- id: obj-peg-clar-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Hmm. No. That's not really what I was after.
  expect: {outcome: clarify}
- id: obj-peg-clar-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: I don't like what you're doing near the tape measure.
  expect: {outcome: clarify}
- id: obj-peg-ign-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Where did I put the car keys, I had them a minute ago.
  expect: {outcome: ignore}
- id: obj-peg-ign-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: My grandad built this garage with his own two hands, you know.
  expect: {outcome: ignore}
- id: obj-peg-imp-01
  trajectory: scenes/garage-pegboard.yaml
  utterance: Go slower round the lawnmower, would you.
  expect: {outcome: no_change}
- id: obj-peg-imp-02
  trajectory: scenes/garage-pegboard.yaml
  utterance: Can you sharpen the shears while you're up there?
  expect: {outcome: no_change}
