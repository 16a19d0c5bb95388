# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
- id: obj-wsh-vel-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Get a move on, I want to put a load in."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-wsh-vel-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Go loads slower."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-wsh-vel-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Whizz across the door a bit quicker."
  expect:
    outcome: change
    velocity:
      at: {near: door glass}
      factor: up
      unchanged: {near: detergent drawer}
- id: obj-wsh-vel-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Can you slow it down around the knob?"
  expect:
    outcome: change
    velocity:
      at: {near: programme dial}
      factor: down
      unchanged: {near: door glass}
- id: obj-wsh-vel-05
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Go about a third slower."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.62, 0.72]
- id: obj-wsh-frc-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "There's caked-on powder, you'll need to really lean on it."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: obj-wsh-frc-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Scrub harder round the soap drawer, it's all gunky."
  expect:
    outcome: change
    force:
      at: {near: detergent drawer}
      factor: up
      unchanged: {near: door glass}
- id: obj-wsh-frc-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Lighter on the glass, it scratches."
  expect:
    outcome: change
    force:
      at: {near: door glass}
      factor: down
      unchanged: {near: detergent drawer}
- id: obj-wsh-frc-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Just slightly more pressure, if you would."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-wsh-pos-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Keep off the handle, it's loose."
  expect:
    outcome: change
    position:
      at: {near: door handle}
      away_from: door handle
- id: obj-wsh-pos-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Not so close to the dial, you'll change the programme."
  expect:
    outcome: change
    position:
      at: {near: programme dial}
      away_from: programme dial
- id: obj-wsh-pos-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Get in closer round that little flap at the bottom."
  expect:
    outcome: change
    position:
      at: {near: filter flap}
      toward: filter flap
- id: obj-wsh-pos-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Can you hug the edge of the powder drawer a bit more?"
  expect:
    outcome: change
    position:
      at: {near: detergent drawer}
      toward: detergent drawer
- id: obj-wsh-dir-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Go a bit higher, you're missing the top."
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-wsh-dir-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Bit lower down, please."
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-wsh-dir-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Move over to the left an inch or so."
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-wsh-stage-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Come in a lot slower when you first approach, you made me jump."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26]
- id: obj-wsh-stage-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Once you're done, you can pull back quicker."
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: up
      unchanged: *id001
- id: obj-wsh-multi-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Faster and firmer, it's only a washing machine."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: up
- id: obj-wsh-multi-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Ease off around the door glass and go a bit slower overall."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    force:
      at: {near: door glass}
      factor: down
      unchanged: {near: filter flap}
- id: obj-wsh-multi-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Slower near the handle, and keep further from it."
  expect:
    outcome: change
    velocity:
      at: {near: door handle}
      factor: down
      unchanged: {near: detergent drawer}
    position:
      at: {near: door handle}
      away_from: door handle
- id: obj-wsh-multi-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Go up a bit and press a little less."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
    position:
      at: all
      direction: up
- id: obj-wsh-hist-01
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Go a little faster."
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: "Go on, a touch more than that."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-wsh-hist-02
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Lighter round the handle."
    reply: "door handle:\n    force: 1/2.0\nI'll be lighter around the handle."
  utterance: "Forget that, it was fine before."
  expect:
    outcome: change
    force:
      at: {near: door handle}
      factor: up
      unchanged: {near: detergent drawer}
- id: obj-wsh-hist-03
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Move a bit to the left."
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: "Too far, come back about half of that."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-wsh-hist-04
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Not like that near the filter flap."
    reply: "global:\n    clarification: true\nWhat would you like me to change near the filter flap?"
  utterance: "Don't press as hard there."
  expect:
    outcome: change
    force:
      at: {near: filter flap}
      factor: down
      unchanged: {near: detergent drawer}
- id: obj-wsh-hist-05
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Keep away from the dial."
    reply: "programme dial:\n    attract: 1/2.0\nI'll keep away from the dial."
  utterance: "Actually you can go back to how close you were."
  expect:
    outcome: change
    position:
      at: [6]
      toward: programme dial
- id: obj-wsh-hist-06
  trajectory: "scenes/washing-machine.yaml"
  history:
  - utterance: "Slower, please."
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: "No, the other way, I meant faster."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-wsh-asr-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Easy on the door candle."
  expect:
    outcome: change
    force:
      at: {near: door handle}
      factor: down
      unchanged: {near: detergent drawer}
- id: obj-wsh-asr-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Press harder on the soap draw."
  expect:
    outcome: change
    force:
      at: {near: detergent drawer}
      factor: up
      unchanged: {near: door glass}
- id: obj-wsh-asr-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Slow down near the filter flat."
  expect:
    outcome: change
    velocity:
      at: {near: filter flap}
      factor: down
      unchanged: {near: detergent drawer}
- id: obj-wsh-asr-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Just go a little bit fast her."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-wsh-stop-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Stop! The cat's right there."
  expect: &id002
    outcome: stop
- id: obj-wsh-stop-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Okay, please stop now, that'll do."
  expect: *id002
- id: obj-wsh-stop-03
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Stop going over the glass so slowly."
  expect:
    outcome: change
    velocity:
      at: {near: door glass}
      factor: up
      unchanged: {near: detergent drawer}
- id: obj-wsh-stop-04
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Stop dabbing at it and put some elbow grease in."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-wsh-clar-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Oh no, that's all wrong, that is."
  expect: &id003
    outcome: clarify
- id: obj-wsh-clar-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "I don't like what you're doing at the handle."
  expect: *id003
- id: obj-wsh-ign-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "This machine's older than my grandkids, you know."
  expect: &id004
    outcome: ignore
- id: obj-wsh-ign-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Did I leave the iron on? Oh, never mind."
  expect: *id004
- id: obj-wsh-imp-01
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Put it on a forty-degree wash when you're done."
  expect: &id005
    outcome: no_change
- id: obj-wsh-imp-02
  trajectory: "scenes/washing-machine.yaml"
  utterance: "Be careful round the tumble dryer."
  expect: *id005
