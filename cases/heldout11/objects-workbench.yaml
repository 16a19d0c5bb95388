# cases/heldout11: held-back set, never tune on it (see README.md)
cases:
- id: obj-wkb-vel-01
  trajectory: scenes/workbench.yaml
  utterance: "You're going at a snail's pace, speed it up."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-wkb-vel-02
  trajectory: scenes/workbench.yaml
  utterance: "Slow right down, I want to see what it's picking up."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.6]
- id: obj-wkb-vel-03
  trajectory: scenes/workbench.yaml
  utterance: "Go a lot slower when you're near the drill, I don't want it knocked on the floor."
  expect:
    outcome: change
    velocity:
      at: {near: cordless drill}
      factor: down
      unchanged: {near: toolbox}
- id: obj-wkb-vel-04
  trajectory: scenes/workbench.yaml
  utterance: "Could you do the whole thing in about half the time?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: obj-wkb-vel-05
  trajectory: scenes/workbench.yaml
  utterance: "Pick up the pace round the toolbox, there's nothing that'll break there."
  expect:
    outcome: change
    velocity:
      at: {near: toolbox}
      factor: up
      unchanged: {near: bench vice}
- id: obj-wkb-vel-06
  trajectory: scenes/workbench.yaml
  utterance: Reduce the traverse speed by thirty percent, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.65, 0.75]
- id: obj-wkb-frc-01
  trajectory: scenes/workbench.yaml
  utterance: Put a bit of elbow grease into it, mate.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-wkb-frc-02
  trajectory: scenes/workbench.yaml
  utterance: "Ease off a tad, you're just pushing the dust into the grain."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-wkb-frc-03
  trajectory: scenes/workbench.yaml
  utterance: "Bear down harder by the vice, there's glue gone hard there."
  expect:
    outcome: change
    force:
      at: {near: bench vice}
      factor: up
      unchanged: {near: paint tins}
- id: obj-wkb-frc-04
  trajectory: scenes/workbench.yaml
  utterance: "Go softly over the extension lead, I don't want the cable damaged."
  expect:
    outcome: change
    force:
      at: {near: extension lead}
      factor: down
      unchanged: {near: toolbox}
- id: obj-wkb-pos-01
  trajectory: scenes/workbench.yaml
  utterance: "Keep your distance from the paint, I don't want a tin going over."
  expect:
    outcome: change
    position:
      at: {near: paint tins}
      away_from: paint tins
- id: obj-wkb-pos-02
  trajectory: scenes/workbench.yaml
  utterance: "There's a pile of shavings by the vice, get in closer there."
  expect:
    outcome: change
    position:
      at: {near: bench vice}
      toward: bench vice
- id: obj-wkb-pos-03
  trajectory: scenes/workbench.yaml
  utterance: Steer clear of the power lead, will you.
  expect:
    outcome: change
    position:
      at: {near: extension lead}
      away_from: extension lead
- id: obj-wkb-pos-04
  trajectory: scenes/workbench.yaml
  utterance: "Hug the toolbox a bit closer, you're leaving a ring of dust round it."
  expect:
    outcome: change
    position:
      at: {near: toolbox}
      toward: toolbox
- id: obj-wkb-pos-05
  trajectory: scenes/workbench.yaml
  utterance: Nudge over to the left about two centimetres.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-wkb-pos-06
  trajectory: scenes/workbench.yaml
  utterance: "A little further back, you're too near the far edge."
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-wkb-pos-07
  trajectory: scenes/workbench.yaml
  utterance: Shuffle it rightwards a smidge.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-wkb-pos-08
  trajectory: scenes/workbench.yaml
  utterance: "Raise the brush up a touch, would you?"
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-wkb-stage-01
  trajectory: scenes/workbench.yaml
  utterance: "When you're coming down onto the bench at the beginning, take it slower."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [4, 9, 16, 22, 30, 37]
- id: obj-wkb-stage-02
  trajectory: scenes/workbench.yaml
  utterance: "Once you've lifted off at the end, you can hurry back."
  expect:
    outcome: change
    velocity:
      at: &id002 [39, 40]
      factor: up
      unchanged: *id001
- id: obj-wkb-multi-01
  trajectory: scenes/workbench.yaml
  utterance: "Quicker and firmer, it's only an old bench."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: up}
- id: obj-wkb-multi-02
  trajectory: scenes/workbench.yaml
  utterance: "Slow down a bit by the paint tins and don't get so close to them."
  expect:
    outcome: change
    velocity:
      at: {near: paint tins}
      factor: down
      unchanged: {near: cordless drill}
    position:
      at: {near: paint tins}
      away_from: paint tins
- id: obj-wkb-multi-03
  trajectory: scenes/workbench.yaml
  utterance: Go a bit further left and ease up on the pressure.
  expect:
    outcome: change
    position: {at: all, direction: left}
    force: {at: all, factor: down}
- id: obj-wkb-multi-04
  trajectory: scenes/workbench.yaml
  utterance: Twice the speed, half the force, that should do it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-wkb-hist-01
  trajectory: scenes/workbench.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
  utterance: "Same again, that's better already."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.1, 1.8]
- id: obj-wkb-hist-02
  trajectory: scenes/workbench.yaml
  history:
  - utterance: Keep away from the drill.
    reply: "cordless drill:\n    attract: 1/2.0\nI'm keeping away from the cordless drill."
  utterance: Actually no, forget that.
  expect:
    outcome: change
    position:
      at: {closest: cordless drill, count: 3}
      toward: cordless drill
- id: obj-wkb-hist-03
  trajectory: scenes/workbench.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Too much now, come back about halfway.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.9]
- id: obj-wkb-hist-04
  trajectory: scenes/workbench.yaml
  history:
  - utterance: "That's not quite right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "It's too rough, basically."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-wkb-hist-05
  trajectory: scenes/workbench.yaml
  history:
  - utterance: Move right a bit.
    reply: "global:\n    shift:\n        right: 0.03\nI'm moving a bit to the right."
  utterance: Little bit further still, nearly there.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-wkb-hist-06
  trajectory: scenes/workbench.yaml
  history:
  - utterance: Slow down near the vice.
    reply: "bench vice:\n    velocity: 1/2.0\nI'm slowing down near the bench vice."
  utterance: No, the toolbox, I said the toolbox.
  expect:
    outcome: change
    velocity:
      at: {near: toolbox}
      factor: down
      unchanged: {near: cordless drill}
- id: obj-wkb-asr-01
  trajectory: scenes/workbench.yaml
  utterance: press hard or near the vice
  expect:
    outcome: change
    force:
      at: {near: bench vice}
      factor: up
      unchanged: {near: paint tins}
- id: obj-wkb-asr-02
  trajectory: scenes/workbench.yaml
  utterance: keep a way from the pain tins
  expect:
    outcome: change
    position:
      at: {near: paint tins}
      away_from: paint tins
- id: obj-wkb-asr-03
  trajectory: scenes/workbench.yaml
  utterance: slow were near the court less drill
  expect:
    outcome: change
    velocity:
      at: {near: cordless drill}
      factor: down
      unchanged: {near: toolbox}
- id: obj-wkb-asr-04
  trajectory: scenes/workbench.yaml
  utterance: go fast or on the way back
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged: *id001
- id: obj-wkb-stop-01
  trajectory: scenes/workbench.yaml
  utterance: "Whoa whoa, stop right now!"
  expect: {outcome: stop}
- id: obj-wkb-stop-02
  trajectory: scenes/workbench.yaml
  utterance: Hang on, stop a sec, I need to shift the drill.
  expect: {outcome: stop}
- id: obj-wkb-stop-03
  trajectory: scenes/workbench.yaml
  utterance: Stop going so near the extension lead.
  expect:
    outcome: change
    position:
      at: {near: extension lead}
      away_from: extension lead
- id: obj-wkb-stop-04
  trajectory: scenes/workbench.yaml
  utterance: Stop bearing down so much on the toolbox end.
  expect:
    outcome: change
    force:
      at: {near: toolbox}
      factor: down
      unchanged: {near: bench vice}
- id: obj-wkb-clar-01
  trajectory: scenes/workbench.yaml
  utterance: "Nah, that's not right at all, mate."
  expect: {outcome: clarify}
- id: obj-wkb-clar-02
  trajectory: scenes/workbench.yaml
  utterance: "I'm not keen on what it's doing round the paint tins."
  expect: {outcome: clarify}
- id: obj-wkb-ign-01
  trajectory: scenes/workbench.yaml
  utterance: I built this bench myself back in eighty-seven, you know.
  expect: {outcome: ignore}
- id: obj-wkb-imp-01
  trajectory: scenes/workbench.yaml
  utterance: Keep well clear of the circular saw.
  expect: {outcome: no_change}
- id: obj-wkb-imp-02
  trajectory: scenes/workbench.yaml
  utterance: "Go slower past the radio, it's an old one."
  expect: {outcome: no_change}
