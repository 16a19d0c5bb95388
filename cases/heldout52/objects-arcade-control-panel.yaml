# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
- id: obj-arc-vel-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Honestly, a snail would beat you, speed it up."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-arc-vel-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Whoa, way too fast, calm it down."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-arc-vel-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Drop to half the speed you're doing now."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-arc-vel-04
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Slower over the trackball, it spins and flicks the cloth off."
  expect:
    outcome: change
    velocity:
      at:
        near: trackball
      factor: down
      unchanged: [3, 4, 5, 11, 12, 13, 15, 16, 17, 18]
- id: obj-arc-frc-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Put some elbow grease into it, that's years of sticky fingers."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-arc-frc-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Much lighter on the joystick, I don't want to snap it."
  expect:
    outcome: change
    force:
      at:
        near: joystick
      factor: down
      unchanged: [6, 7, 8, 9, 10, 11, 16, 17, 18]
- id: obj-arc-frc-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Could you press maybe ten percent harder?"
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.16]
- id: obj-arc-pos-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Get in closer around the fire buttons, there's gunk in the gaps."
  expect:
    outcome: change
    position:
      at:
        near: "fire buttons"
      toward: "fire buttons"
- id: obj-arc-pos-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Keep off the coin slot, the flap's broken."
  expect:
    outcome: change
    position:
      at:
        near: "coin slot"
      away_from: "coin slot"
- id: obj-arc-pos-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Pull back towards me a little, you're reaching too far over."
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17, 18]
      direction: back
- id: obj-arc-pos-04
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Lift up a touch, you're catching the edges of the buttons."
  expect:
    outcome: change
    position:
      at: *id001
      direction: up
- id: obj-arc-pos-05
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Could you go a bit more to the right?"
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-arc-pos-06
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Not so close to the speaker, you'll push the mesh in."
  expect:
    outcome: change
    position:
      at:
        near: "speaker grille"
      away_from: "speaker grille"
- id: obj-arc-stage-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "On the way out, when you're done, go quicker."
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-arc-stage-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Take the bit where you swing in slower, you startle the kids."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13]
- id: obj-arc-multi-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Faster and harder, we open in ten minutes."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-arc-multi-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Gentler on the start button, and a little more to the left."
  expect:
    outcome: change
    force:
      at:
        near: "start button"
      factor: down
      unchanged: [3, 4, 7, 8, 9, 15, 16, 17, 18]
    position:
      at: *id001
      direction: left
- id: obj-arc-multi-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Slow down, and stay closer to the trackball."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at:
        near: trackball
      toward: trackball
- id: obj-arc-hist-01
  trajectory: scenes/arcade-control-panel.yaml
  history:
  - utterance: "Go a bit faster."
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: "Bit more than that, we're behind."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-arc-hist-02
  trajectory: scenes/arcade-control-panel.yaml
  history:
  - utterance: "Press harder on the fire buttons."
    reply: "fire buttons:\n    force: 2.0\nI'm pressing harder on the fire buttons."
  utterance: "Too much, take it back about halfway."
  expect:
    outcome: change
    force:
      at:
        near: "fire buttons"
      factor: down
      unchanged: [3, 4, 8, 9, 15, 16, 17, 18]
- id: obj-arc-hist-03
  trajectory: scenes/arcade-control-panel.yaml
  history:
  - utterance: "Eh, that's not great."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "Slower. Much slower."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-arc-hist-04
  trajectory: scenes/arcade-control-panel.yaml
  history:
  - utterance: "Move away from the coin slot."
    reply: "coin slot:\n    attract: 1/2.0\nI'm moving away from the coin slot."
  utterance: "Actually, forget that, put it back how it was before, the flap's fine."
  expect:
    outcome: change
    position:
      at:
        closest: "coin slot"
        count: 2
      toward: "coin slot"
- id: obj-arc-asr-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "slow down near the joy stick"
  expect:
    outcome: change
    velocity:
      at:
        near: joystick
      factor: down
      unchanged: [6, 7, 8, 9, 10, 11, 16, 17, 18]
- id: obj-arc-asr-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "keep away from the coins lot"
  expect:
    outcome: change
    position:
      at:
        near: "coin slot"
      away_from: "coin slot"
- id: obj-arc-asr-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "go gentle or on the track ball"
  expect:
    outcome: change
    force:
      at:
        near: trackball
      factor: down
      unchanged: [3, 4, 11, 12, 13, 15, 16, 17, 18]
- id: obj-arc-asr-04
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "press hard on the star button"
  expect:
    outcome: change
    force:
      at:
        near: "start button"
      factor: up
      unchanged: [3, 4, 7, 8, 9, 15, 16, 17, 18]
- id: obj-arc-stop-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Stop! There's a kid's hand in the way!"
  expect: &id002
    outcome: stop
- id: obj-arc-stop-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Please stop, I need to open the panel up."
  expect: *id002
- id: obj-arc-stop-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Stop mashing the fire buttons like that, ease up."
  expect:
    outcome: change
    force:
      at:
        near: "fire buttons"
      factor: down
- id: obj-arc-clar-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Nah, that's not what I was after."
  expect: &id003
    outcome: clarify
- id: obj-arc-clar-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Weird, the joystick looks funny now."
  expect: *id003
- id: obj-arc-clar-03
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Hmm. Can you do the panel a different way?"
  expect: *id003
- id: obj-arc-ign-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Who left a crisp packet on the air hockey table?"
  expect: &id004
    outcome: ignore
- id: obj-arc-ign-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "High score's still Dave's from 2019, unbelievable."
  expect: *id004
- id: obj-arc-imp-01
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Slow down near the ticket dispenser."
  expect: &id005
    outcome: no_change
- id: obj-arc-imp-02
  trajectory: scenes/arcade-control-panel.yaml
  utterance: "Press harder on the pinball flippers."
  expect: *id005
