# cases/heldout40: held-back set, never tune on it (see README.md)
cases:
- id: obj-djb-vel-01
  trajectory: scenes/dj-booth.yaml
  utterance: This is painfully slow, speed it up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-djb-vel-02
  trajectory: scenes/dj-booth.yaml
  utterance: Slow right down over by the mixer, the knobs are fiddly.
  expect:
    outcome: change
    velocity:
      at:
        near: mixer
      factor: down
      unchanged: [3, 7, 11]
- id: obj-djb-vel-03
  trajectory: scenes/dj-booth.yaml
  utterance: Make it one and a half times the speed you're doing now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: obj-djb-vel-04
  trajectory: scenes/dj-booth.yaml
  utterance: You could zip along a bit quicker near the headphones, there's not much there.
  expect:
    outcome: change
    velocity:
      at:
        near: headphones
      factor: up
      unchanged: [3, 4, 12]
- id: obj-djb-frc-01
  trajectory: scenes/dj-booth.yaml
  utterance: You're barely touching it, press a little harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-djb-frc-02
  trajectory: scenes/dj-booth.yaml
  utterance: Go really gently over the turntables, they scratch easily.
  expect:
    outcome: change
    force:
      at: [7, 12]
      factor: down
      unchanged: [4, 5, 13]
- id: obj-djb-frc-03
  trajectory: scenes/dj-booth.yaml
  utterance: Could you use about a third less pressure?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: obj-djb-pos-01
  trajectory: scenes/dj-booth.yaml
  utterance: Get right in close to the microphone, there's dust round the base.
  expect:
    outcome: change
    position:
      at:
        near: microphone
      toward: microphone
- id: obj-djb-pos-02
  trajectory: scenes/dj-booth.yaml
  utterance: Steer clear of the water bottle, the lid's not on properly.
  expect:
    outcome: change
    position:
      at:
        near: water bottle
      away_from: water bottle
- id: obj-djb-pos-03
  trajectory: scenes/dj-booth.yaml
  utterance: Pull it back a bit, you're reaching too far.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: back
- id: obj-djb-pos-04
  trajectory: scenes/dj-booth.yaml
  utterance: Shift everything an inch or so to the right.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: right
- id: obj-djb-pos-05
  trajectory: scenes/dj-booth.yaml
  utterance: Go up a little, you're catching the cables.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: up
- id: obj-djb-pos-06
  trajectory: scenes/dj-booth.yaml
  utterance: Don't get so close to the record box.
  expect:
    outcome: change
    position:
      at:
        near: record box
      away_from: record box
- id: obj-djb-stage-01
  trajectory: scenes/dj-booth.yaml
  utterance: Take it slower on the way in, you came at it a bit fast.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-djb-stage-02
  trajectory: scenes/dj-booth.yaml
  utterance: Once you've finished and you're pulling away, hurry up a bit.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-djb-multi-01
  trajectory: scenes/dj-booth.yaml
  utterance: Lighter and a bit quicker, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-djb-multi-02
  trajectory: scenes/dj-booth.yaml
  utterance: Go slower round the headphones and stay further off the mixer.
  expect:
    outcome: change
    velocity:
      at:
        near: headphones
      factor: down
      unchanged: [3, 4, 12]
    position:
      at:
        near: mixer
      away_from: mixer
- id: obj-djb-multi-03
  trajectory: scenes/dj-booth.yaml
  utterance: Speed up and move a little to the left.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: left
- id: obj-djb-hist-01
  trajectory: scenes/dj-booth.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Actually, undo that.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.5, 0.8]
- id: obj-djb-hist-02
  trajectory: scenes/dj-booth.yaml
  history:
  - utterance: Slow down near the water bottle.
    reply: "water bottle:\n    velocity: 1/2.0\nI'm slowing down at the water bottle."
  utterance: Even more than that, honestly.
  expect:
    outcome: change
    velocity:
      at:
        near: water bottle
      factor: down
      unchanged: [8, 11, 12]
- id: obj-djb-hist-03
  trajectory: scenes/dj-booth.yaml
  history:
  - utterance: This isn't right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're pushing down too much.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-djb-hist-04
  trajectory: scenes/dj-booth.yaml
  history:
  - utterance: Stay closer to the left turntable.
    reply: "left turntable:\n    attract: 2.0\nI'm staying closer to the left turntable."
  utterance: Oh no, I meant the right one.
  expect:
    outcome: change
    position:
      at:
        closest: right turntable
        count: 1
      toward: right turntable
- id: obj-djb-asr-01
  trajectory: scenes/dj-booth.yaml
  utterance: slow down around the mix a
  expect:
    outcome: change
    velocity:
      at:
        near: mixer
      factor: down
      unchanged: [3, 7, 11]
- id: obj-djb-asr-02
  trajectory: scenes/dj-booth.yaml
  utterance: be more jen tell with the head phones
  expect:
    outcome: change
    force:
      at:
        near: headphones
      factor: down
      unchanged: [3, 4, 12]
- id: obj-djb-asr-03
  trajectory: scenes/dj-booth.yaml
  utterance: stay away from the wreck or box
  expect:
    outcome: change
    position:
      at:
        near: record box
      away_from: record box
- id: obj-djb-asr-04
  trajectory: scenes/dj-booth.yaml
  utterance: press hard are on the left turn table
  expect:
    outcome: change
    force:
      at:
        near: left turntable
      factor: up
      unchanged: [4, 11, 13]
- id: obj-djb-stop-01
  trajectory: scenes/dj-booth.yaml
  utterance: Stop! The headphones are sliding off.
  expect:
    outcome: stop
- id: obj-djb-stop-02
  trajectory: scenes/dj-booth.yaml
  utterance: Right, that's enough, please stop.
  expect:
    outcome: stop
- id: obj-djb-stop-03
  trajectory: scenes/dj-booth.yaml
  utterance: Stop going so near the microphone, you'll knock it.
  expect:
    outcome: change
    position:
      at:
        near: microphone
      away_from: microphone
- id: obj-djb-clar-01
  trajectory: scenes/dj-booth.yaml
  utterance: No, no, no, that's all gone wrong.
  expect:
    outcome: clarify
- id: obj-djb-clar-02
  trajectory: scenes/dj-booth.yaml
  utterance: It looks a bit odd round the record box.
  expect:
    outcome: clarify
- id: obj-djb-clar-03
  trajectory: scenes/dj-booth.yaml
  utterance: Mm, not sure I like that.
  expect:
    outcome: clarify
- id: obj-djb-ign-01
  trajectory: scenes/dj-booth.yaml
  utterance: This set tonight is going to be massive.
  expect:
    outcome: ignore
- id: obj-djb-ign-02
  trajectory: scenes/dj-booth.yaml
  utterance: Is the bass too loud in here or is it just me?
  expect:
    outcome: no_change
- id: obj-djb-imp-01
  trajectory: scenes/dj-booth.yaml
  utterance: Give the laptop screen a wipe too.
  expect:
    outcome: no_change
- id: obj-djb-imp-02
  trajectory: scenes/dj-booth.yaml
  utterance: Dust the speaker stacks behind you as well.
  expect:
    outcome: no_change
