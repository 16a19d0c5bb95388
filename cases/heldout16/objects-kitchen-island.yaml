# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: obj-isl-vel-01
  trajectory: scenes/kitchen-island.yaml
  utterance: Could you slow down just a touch?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-isl-vel-02
  trajectory: scenes/kitchen-island.yaml
  utterance: You're whizzing round this island way too quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-isl-vel-03
  trajectory: scenes/kitchen-island.yaml
  utterance: Speed it up a bit, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-isl-vel-04
  trajectory: scenes/kitchen-island.yaml
  utterance: Go slower round the fruit bowl, would you.
  expect:
    outcome: change
    velocity:
      at:
        near: fruit bowl
      factor: down
      unchanged:
        near: pepper mill
- id: obj-isl-vel-05
  trajectory: scenes/kitchen-island.yaml
  utterance: Can you pick up the pace when you're by the kettle?
  expect:
    outcome: change
    velocity:
      at:
        near: kettle
      factor: up
      unchanged:
        near: chopping board
- id: obj-isl-vel-06
  trajectory: scenes/kitchen-island.yaml
  utterance: Half speed please, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: obj-isl-frc-07
  trajectory: scenes/kitchen-island.yaml
  utterance: Press a bit harder, there's dried-on jam here.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-isl-frc-08
  trajectory: scenes/kitchen-island.yaml
  utterance: Ease off the pressure, you'll scratch the surface.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-isl-frc-09
  trajectory: scenes/kitchen-island.yaml
  utterance: Gentler near the chopping board please.
  expect:
    outcome: change
    force:
      at:
        near: chopping board
      factor: down
      unchanged:
        near: kettle
- id: obj-isl-frc-10
  trajectory: scenes/kitchen-island.yaml
  utterance: Really scrub hard around the pepper mill, it's all greasy there.
  expect:
    outcome: change
    force:
      at:
        near: pepper mill
      factor: up
      unchanged:
        near: fruit bowl
- id: obj-isl-pos-11
  trajectory: scenes/kitchen-island.yaml
  utterance: Don't get so close to the kettle, it's only just boiled.
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-isl-pos-12
  trajectory: scenes/kitchen-island.yaml
  utterance: Wipe in a bit closer to the fruit bowl, there's juice round it.
  expect:
    outcome: change
    position:
      at:
        near: fruit bowl
      toward: fruit bowl
- id: obj-isl-pos-13
  trajectory: scenes/kitchen-island.yaml
  utterance: Shift the whole thing a little to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-isl-pos-14
  trajectory: scenes/kitchen-island.yaml
  utterance: Reach further forward, you're missing the far edge.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-isl-pos-15
  trajectory: scenes/kitchen-island.yaml
  utterance: Could you keep your distance from the board?
  expect:
    outcome: change
    position:
      at:
        near: chopping board
      away_from: chopping board
- id: obj-isl-pos-16
  trajectory: scenes/kitchen-island.yaml
  utterance: Get nearer the pepper grinder, there's crumbs all round it.
  expect:
    outcome: change
    position:
      at:
        near: pepper mill
      toward: pepper mill
- id: obj-isl-stage-17
  trajectory: scenes/kitchen-island.yaml
  utterance: Slow down when you're coming in at the start.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      - 3
      factor: down
      unchanged:
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
      - 16
      - 17
- id: obj-isl-stage-18
  trajectory: scenes/kitchen-island.yaml
  utterance: You can be quicker heading off once you're done.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      - 20
      factor: up
      unchanged:
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
      - 15
      - 16
      - 17
- id: obj-isl-multi-19
  trajectory: scenes/kitchen-island.yaml
  utterance: Slower and a touch gentler, please.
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
- id: obj-isl-multi-20
  trajectory: scenes/kitchen-island.yaml
  utterance: Faster overall, but go lighter on the chopping board.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: chopping board
      factor: down
      unchanged:
        near: kettle
- id: obj-isl-multi-21
  trajectory: scenes/kitchen-island.yaml
  utterance: Keep away from the kettle and go a bit slower while you're at it.
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-isl-hist-22
  trajectory: scenes/kitchen-island.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 0.75\nI'm slowing down a little."
  utterance: Mm, a bit more than that even.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-isl-hist-23
  trajectory: scenes/kitchen-island.yaml
  history:
  - utterance: Press harder by the fruit bowl.
    reply: "fruit bowl:\n    force: 2.0\nI'll press harder by the fruit bowl."
  utterance: Actually no, put it back how it was by the fruit bowl.
  expect:
    outcome: change
    force:
      at:
        near: fruit bowl
      factor: down
      unchanged:
        near: pepper mill
- id: obj-isl-hist-24
  trajectory: scenes/kitchen-island.yaml
  history:
  - utterance: This isn't right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're pressing too hard on it all.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-isl-hist-25
  trajectory: scenes/kitchen-island.yaml
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Ooh too much, take it down a notch.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: obj-isl-asr-26
  trajectory: scenes/kitchen-island.yaml
  utterance: can you go slow or near the fruit ball
  expect:
    outcome: change
    velocity:
      at:
        near: fruit bowl
      factor: down
      unchanged:
        near: pepper mill
- id: obj-isl-asr-27
  trajectory: scenes/kitchen-island.yaml
  utterance: press hard her on the chopping bored
  expect:
    outcome: change
    force:
      at:
        near: chopping board
      factor: up
      unchanged:
        near: kettle
- id: obj-isl-asr-28
  trajectory: scenes/kitchen-island.yaml
  utterance: stay away from the cattle please
  expect:
    outcome: change
    position:
      at:
        near: kettle
      away_from: kettle
- id: obj-isl-asr-29
  trajectory: scenes/kitchen-island.yaml
  utterance: can you be gentle her all over
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-isl-stop-30
  trajectory: scenes/kitchen-island.yaml
  utterance: Stop right now please.
  expect:
    outcome: stop
- id: obj-isl-stop-31
  trajectory: scenes/kitchen-island.yaml
  utterance: Stop going so near the pepper mill.
  expect:
    outcome: change
    position:
      at:
        near: pepper mill
      away_from: pepper mill
- id: obj-isl-stop-32
  trajectory: scenes/kitchen-island.yaml
  utterance: Whoa whoa, stop, there's a phone on the side.
  expect:
    outcome: stop
- id: obj-isl-clar-33
  trajectory: scenes/kitchen-island.yaml
  utterance: Hmm, that's not quite what I pictured for the island.
  expect:
    outcome: clarify
- id: obj-isl-clar-34
  trajectory: scenes/kitchen-island.yaml
  utterance: Something's off round the fruit bowl.
  expect:
    outcome: clarify
- id: obj-isl-ign-35
  trajectory: scenes/kitchen-island.yaml
  utterance: Lovely, this island's never been so clean.
  expect:
    outcome: ignore
- id: obj-isl-ign-36
  trajectory: scenes/kitchen-island.yaml
  utterance: My daughter bought me that kettle for Christmas.
  expect:
    outcome: ignore
- id: obj-isl-imp-37
  trajectory: scenes/kitchen-island.yaml
  utterance: Steer clear of the toaster.
  expect:
    outcome: no_change
- id: obj-isl-imp-38
  trajectory: scenes/kitchen-island.yaml
  utterance: Could you pop the kettle on while you're over there?
  expect:
    outcome: no_change
