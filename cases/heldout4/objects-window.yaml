# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: obj-win-vel-whizzing
  trajectory: scenes/window.yaml
  utterance: You're whizzing across that glass, slow down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-win-vel-plant-steady
  trajectory: scenes/window.yaml
  utterance: Go steady near the plant, the leaves are right up against the window.
  expect:
    outcome: change
    velocity:
      at:
        near: potted plant
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13]
- id: obj-win-vel-twice
  trajectory: scenes/window.yaml
  utterance: Twice the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: obj-win-vel-latch-dawdle
  trajectory: scenes/window.yaml
  utterance: No need to dawdle round the latch.
  expect:
    outcome: change
    velocity:
      at:
        near: window latch
      factor: up
      unchanged: [1, 2, 3, 4, 7, 8, 9, 10, 12, 13, 14, 15, 16]
- id: obj-win-frc-streaks
  trajectory: scenes/window.yaml
  utterance: It's leaving streaks, press a little harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-win-frc-sticker-easy
  trajectory: scenes/window.yaml
  utterance: Go easy over the bird sticker or you'll peel it off.
  expect:
    outcome: change
    force:
      at:
        near: bird sticker
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 16]
- id: obj-win-frc-half
  trajectory: scenes/window.yaml
  utterance: Half the pressure, that pane's old.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-win-pos-top-bit
  trajectory: scenes/window.yaml
  utterance: You're missing the top bit, go a bit higher.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-win-pos-lower
  trajectory: scenes/window.yaml
  utterance: Bring the whole thing down a bit lower.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-win-pos-smear-left
  trajectory: scenes/window.yaml
  utterance: Further over to the left, there's a smear.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-win-pos-plant-pot
  trajectory: scenes/window.yaml
  utterance: Don't get too close to the plant, you'll knock the pot off the sill.
  expect:
    outcome: change
    position:
      at:
        near: potted plant
      away_from: potted plant
- id: obj-win-pos-latch-gunk
  trajectory: scenes/window.yaml
  utterance: Get closer in to the latch, there's gunk all round it.
  expect:
    outcome: change
    position:
      at:
        near: window latch
      toward: window latch
- id: obj-win-pos-rail-clear
  trajectory: scenes/window.yaml
  utterance: Keep well clear of the curtain rail.
  expect:
    outcome: change
    position:
      at:
        near: curtain rail
      away_from: curtain rail
- id: obj-win-stage-approach
  trajectory: scenes/window.yaml
  utterance: Come at the window more slowly at the beginning.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-win-stage-retreat
  trajectory: scenes/window.yaml
  utterance: On your way back off the glass, speed up a bit.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-win-multi-sticker
  trajectory: scenes/window.yaml
  utterance: Slower and lighter on that bird sticker.
  expect:
    outcome: change
    velocity:
      at:
        near: bird sticker
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 16]
    force:
      at:
        near: bird sticker
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13, 16]
- id: obj-win-multi-right-faster
  trajectory: scenes/window.yaml
  utterance: Move a bit to the right and go faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: all
      direction: right
- id: obj-win-hist-other-way
  trajectory: scenes/window.yaml
  history:
  - utterance: Go a bit higher.
    reply: "global:\n    shift:\n        up: 0.03\nI'm moving a little higher."
  utterance: No no, the opposite direction.
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-win-hist-bit-less
  trajectory: scenes/window.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: Hmm, a tad less than that.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-win-hist-same-plant
  trajectory: scenes/window.yaml
  history:
  - utterance: Slow down by the latch.
    reply: "window latch:\n    velocity: 1/2.0\nI'm slowing down near the latch."
  utterance: And the same for the plant.
  expect:
    outcome: change
    velocity:
      at:
        near: potted plant
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13]
- id: obj-win-asr-certain-rail
  trajectory: scenes/window.yaml
  utterance: stay away from the certain rail
  expect:
    outcome: change
    position:
      at:
        near: curtain rail
      away_from: curtain rail
- id: obj-win-asr-potted-planet
  trajectory: scenes/window.yaml
  utterance: slow down by the potted planet
  expect:
    outcome: change
    velocity:
      at:
        near: potted plant
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13]
- id: obj-win-asr-jen-tell-lash
  trajectory: scenes/window.yaml
  utterance: go more jen tell round the window lash
  expect:
    outcome: change
    force:
      at:
        near: window latch
      factor: down
      unchanged: [1, 2, 3, 4, 7, 8, 9, 10, 12, 13, 14, 15, 16]
- id: obj-win-stop-plant-over
  trajectory: scenes/window.yaml
  utterance: Stop! The plant's going over!
  expect:
    outcome: stop
- id: obj-win-stop-hold-on
  trajectory: scenes/window.yaml
  utterance: Hang on, stop for a sec.
  expect:
    outcome: stop
- id: obj-win-stop-crack
  trajectory: scenes/window.yaml
  utterance: Stop, you'll crack the glass.
  expect:
    outcome: stop
- id: obj-win-stop-non-creaking
  trajectory: scenes/window.yaml
  utterance: Stop pushing so hard on the glass, it's creaking.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-win-clar-had-in-mind
  trajectory: scenes/window.yaml
  utterance: That's not really what I had in mind.
  expect:
    outcome: clarify
- id: obj-win-clar-sticker
  trajectory: scenes/window.yaml
  utterance: I'm not sure about what you're doing near the sticker.
  expect:
    outcome: clarify
- id: obj-win-ign-robin
  trajectory: scenes/window.yaml
  utterance: There's a robin on the fence again.
  expect:
    outcome: ignore
- id: obj-win-imp-radiator
  trajectory: scenes/window.yaml
  utterance: Mind the radiator underneath.
  expect:
    outcome: no_change
- id: obj-win-imp-outside
  trajectory: scenes/window.yaml
  utterance: Do the outside of the window as well while you're at it.
  expect:
    outcome: no_change
