# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
- id: obj-bsc-vel-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "You can go a fair bit quicker than that, love."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bsc-vel-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Just a touch slower."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-bsc-vel-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Take it nice and slow round the lamp."
  expect:
    outcome: change
    velocity:
      at: {near: bedside lamp}
      factor: down
      unchanged: {near: glass of water}
- id: obj-bsc-vel-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Could you go about twenty percent faster?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-bsc-vel-05
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Ease up on the speed when you're by my specs."
  expect:
    outcome: change
    velocity:
      at: {near: reading glasses}
      factor: down
      unchanged: {near: alarm clock}
- id: obj-bsc-frc-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Give it a proper scrub, there's a sticky ring on there."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-bsc-frc-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Press a wee bit harder by the clock."
  expect:
    outcome: change
    force:
      at: {near: alarm clock}
      factor: [1.03, 1.6]
      unchanged: {near: reading glasses}
- id: obj-bsc-frc-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Crikey, you're pressing far too hard."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-bsc-frc-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Half the pressure round my tablets, please."
  expect:
    outcome: change
    force:
      at: {near: pill box}
      factor: down
      unchanged: [3, 7, 18, 22]
- id: obj-bsc-pos-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Keep well away from the lamp, I don't want it going over."
  expect:
    outcome: change
    position:
      at: {near: bedside lamp}
      away_from: bedside lamp
- id: obj-bsc-pos-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Don't come so close to my glass of water."
  expect:
    outcome: change
    position:
      at: {near: glass of water}
      away_from: glass of water
- id: obj-bsc-pos-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "You're missing the dust right round the clock, get in closer."
  expect:
    outcome: change
    position:
      at: {near: alarm clock}
      toward: alarm clock
- id: obj-bsc-pos-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Give my glasses a wide berth."
  expect:
    outcome: change
    position:
      at: {near: reading glasses}
      away_from: reading glasses
- id: obj-bsc-pos-05
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Get right in next to the pill box, that's where the crumbs are."
  expect:
    outcome: change
    position:
      at: {near: pill box}
      toward: pill box
- id: obj-bsc-dir-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Shift over to the left a bit."
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-bsc-dir-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Move it a couple of centimetres to the right."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-bsc-stage-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Be quicker getting over to the cabinet, the wiping bit's fine."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]
- id: obj-bsc-stage-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "When you've finished and you're pulling away, slow right down."
  expect:
    outcome: change
    velocity:
      at: [23, 24]
      factor: down
      unchanged: *id001
- id: obj-bsc-stage-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Don't rush on your way in, I get a bit jumpy."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-bsc-multi-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Slower, and a shade softer too, if you can."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-bsc-multi-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Speed up, but keep clear of my water."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: {near: glass of water}
      away_from: glass of water
- id: obj-bsc-multi-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Softer round the lamp, and go a bit faster everywhere."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: bedside lamp}
      factor: down
      unchanged: {near: glass of water}
- id: obj-bsc-multi-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Move a little to the right and press harder."
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at: all
      direction: right
- id: obj-bsc-hist-01
  trajectory: "scenes/bedside-cabinet.yaml"
  history:
  - utterance: "Press harder."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Ooh, that's too much, undo it."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: obj-bsc-hist-02
  trajectory: "scenes/bedside-cabinet.yaml"
  history:
  - utterance: "Go slower near the lamp."
    reply: "bedside lamp:\n    velocity: 1/2.0\nI'll slow down near the lamp."
  utterance: "No sorry, I meant near the clock."
  expect:
    outcome: change
    velocity:
      at: {near: alarm clock}
      factor: down
- id: obj-bsc-hist-03
  trajectory: "scenes/bedside-cabinet.yaml"
  history:
  - utterance: "Shift a bit to the left."
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to the left."
  utterance: "Oops, no, I meant the other direction."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-bsc-hist-04
  trajectory: "scenes/bedside-cabinet.yaml"
  history:
  - utterance: "That's not quite right by my glasses."
    reply: "global:\n    clarification: true\nWhat would you like me to change near your glasses?"
  utterance: "Just don't get so close to them."
  expect:
    outcome: change
    position:
      at: {near: reading glasses}
      away_from: reading glasses
- id: obj-bsc-hist-05
  trajectory: "scenes/bedside-cabinet.yaml"
  history:
  - utterance: "Give my glass of water a bit more room."
    reply: "glass of water:\n    attract: 1/1.5\nI'll give your water a bit more room."
  utterance: "Bit more room than that still."
  expect:
    outcome: change
    position:
      at: {closest: glass of water, count: 2}
      away_from: glass of water
- id: obj-bsc-asr-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Slow down by the lamb."
  expect:
    outcome: change
    velocity:
      at: {near: bedside lamp}
      factor: down
      unchanged: {near: glass of water}
- id: obj-bsc-asr-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Be more gentle round the class of water."
  expect:
    outcome: change
    force:
      at: {near: glass of water}
      factor: down
      unchanged: {near: bedside lamp}
- id: obj-bsc-asr-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Can you go a bit quick or."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-bsc-asr-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Stay way from the pillbox."
  expect:
    outcome: change
    position:
      at: {near: pill box}
      away_from: pill box
- id: obj-bsc-stop-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Stop, stop, you've caught the lamp cord!"
  expect: &id002
    outcome: stop
- id: obj-bsc-stop-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Hang on, stop a minute, somebody's at the door."
  expect: *id002
- id: obj-bsc-stop-03
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Stop bumping into the clock."
  expect:
    outcome: change
    position:
      at: {near: alarm clock}
      away_from: alarm clock
- id: obj-bsc-stop-04
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "No, no, don't stop, you're doing fine."
  expect: &id004
    outcome: ignore
- id: obj-bsc-stop-05
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Stop rubbing it so hard."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bsc-clar-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Hmm, I'm not so sure I like that."
  expect: &id003
    outcome: clarify
- id: obj-bsc-clar-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Something's not right around the pill box."
  expect: *id003
- id: obj-bsc-ign-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "My grandson gave me that clock for my eightieth."
  expect: *id004
- id: obj-bsc-ign-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Is it still raining out, do you know?"
  expect: &id005
    outcome: no_change
- id: obj-bsc-imp-01
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Mind the photo frame."
  expect: *id005
- id: obj-bsc-imp-02
  trajectory: "scenes/bedside-cabinet.yaml"
  utterance: "Could you top up my water while you're over there?"
  expect: *id005
