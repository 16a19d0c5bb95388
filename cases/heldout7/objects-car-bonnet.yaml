# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: obj-bon-vel-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Take your time over the bonnet, there's no rush at all.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-bon-vel-02
  trajectory: scenes/car-bonnet.yaml
  utterance: You could go quite a lot faster on this, it's only a car.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: obj-bon-vel-03
  trajectory: scenes/car-bonnet.yaml
  utterance: Slow up a bit round the wipers, I don't want them bent.
  expect:
    outcome: change
    velocity:
      at:
        near: windscreen wipers
      factor: down
      unchanged:
        near: bonnet badge
- id: obj-bon-vel-04
  trajectory: scenes/car-bonnet.yaml
  utterance: Thirty percent slower please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.74
      - 0.8
- id: obj-bon-frc-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Really lean into it on the bird droppings, they've baked on in the sun.
  expect:
    outcome: change
    force:
      at:
        near: bird droppings
      factor: up
      unchanged:
        near: tree sap
- id: obj-bon-frc-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Ease up on the pressure, mate, you'll scratch the paintwork.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bon-frc-03
  trajectory: scenes/car-bonnet.yaml
  utterance: A tad more elbow grease overall, if you can manage it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: obj-bon-frc-04
  trajectory: scenes/car-bonnet.yaml
  utterance: Go gentle by the badge, it's only stuck on with glue.
  expect:
    outcome: change
    force:
      at:
        near: bonnet badge
      factor: down
      unchanged:
        near: windscreen wipers
- id: obj-bon-pos-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Get right in by the tree sap, you keep skimming past it.
  expect:
    outcome: change
    position:
      at:
        near: tree sap
      toward: tree sap
- id: obj-bon-pos-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Keep clear of the wipers, would you.
  expect:
    outcome: change
    position:
      at:
        near: windscreen wipers
      away_from: windscreen wipers
- id: obj-bon-pos-03
  trajectory: scenes/car-bonnet.yaml
  utterance: Shift your strokes a little further forward, toward the windscreen.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-bon-pos-04
  trajectory: scenes/car-bonnet.yaml
  utterance: Could you come over to my left a bit?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-bon-pos-05
  trajectory: scenes/car-bonnet.yaml
  utterance: Don't get so close to the badge, you keep catching the edge of it.
  expect:
    outcome: change
    position:
      at:
        near: bonnet badge
      away_from: bonnet badge
- id: obj-bon-stage-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Come in nice and slow to start with, no sudden moves.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: &id001
      - 3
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
- id: obj-bon-stage-02
  trajectory: scenes/car-bonnet.yaml
  utterance: When you pull away at the end, go a good bit quicker.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 18
      - 19
      factor: up
      unchanged: *id001
- id: obj-bon-stage-03
  trajectory: scenes/car-bonnet.yaml
  utterance: Coming back off the bonnet, slow it down a little.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 0.6
      - 0.95
      unchanged: *id001
- id: obj-bon-multi-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Scrub harder on the bird droppings and slow down there too.
  expect:
    outcome: change
    force:
      at:
        near: bird droppings
      factor: up
      unchanged:
        near: tree sap
    velocity:
      at:
        near: bird droppings
      factor: down
      unchanged:
        near: tree sap
- id: obj-bon-multi-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Lighter and quicker, please, it's just a quick rinse really.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor: up
- id: obj-bon-multi-03
  trajectory: scenes/car-bonnet.yaml
  utterance: A bit to the right, and ease off when you get to the wipers.
  expect:
    outcome: change
    position:
      at: all
      direction: right
    force:
      at:
        near: windscreen wipers
      factor: down
      unchanged:
        near: bonnet badge
- id: obj-bon-hist-01
  trajectory: scenes/car-bonnet.yaml
  history:
  - utterance: Go a little faster.
    reply: "global:\n    velocity: 1.4\nI'm going a little faster."
  utterance: Bit more than that, go on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-bon-hist-02
  trajectory: scenes/car-bonnet.yaml
  history:
  - utterance: Press harder by the tree sap.
    reply: "tree sap:\n    force: 2.0\nI'm pressing harder by the tree sap."
  utterance: Ah, hang on, I meant the bird droppings, not the sap.
  expect:
    outcome: change
    force:
      at:
        near: bird droppings
      factor: up
- id: obj-bon-hist-03
  trajectory: scenes/car-bonnet.yaml
  history:
  - utterance: Hmm, that's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Too fast, I can't see what you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-bon-hist-04
  trajectory: scenes/car-bonnet.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a bit to the left."
  utterance: Undo that last bit, would you.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-bon-hist-05
  trajectory: scenes/car-bonnet.yaml
  history:
  - utterance: Keep away from the wipers.
    reply: "windscreen wipers:\n    attract: 1/2.0\nI'm keeping away from the wipers."
  utterance: Actually it's fine, you can go back near them now.
  expect:
    outcome: change
    position:
      at:
        closest: windscreen wipers
        count: 1
      toward: windscreen wipers
- id: obj-bon-asr-01
  trajectory: scenes/car-bonnet.yaml
  utterance: slow down by the wind screen wipe is
  expect:
    outcome: change
    velocity:
      at:
        near: windscreen wipers
      factor: down
      unchanged:
        near: bonnet badge
- id: obj-bon-asr-02
  trajectory: scenes/car-bonnet.yaml
  utterance: press harder on the bird drop ins
  expect:
    outcome: change
    force:
      at:
        near: bird droppings
      factor: up
      unchanged:
        near: tree sap
- id: obj-bon-asr-03
  trajectory: scenes/car-bonnet.yaml
  utterance: keep a way from the bonnet batch
  expect:
    outcome: change
    position:
      at:
        near: bonnet badge
      away_from: bonnet badge
- id: obj-bon-asr-04
  trajectory: scenes/car-bonnet.yaml
  utterance: less force on the tree sat please
  expect:
    outcome: change
    force:
      at:
        near: tree sap
      factor: down
      unchanged:
        near: bird droppings
- id: obj-bon-asr-05
  trajectory: scenes/car-bonnet.yaml
  utterance: go much slow were
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: obj-bon-stop-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Stop, there's a cat under the car!
  expect:
    outcome: stop
- id: obj-bon-stop-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Whoa, whoa, stop stop stop.
  expect:
    outcome: stop
- id: obj-bon-stop-03
  trajectory: scenes/car-bonnet.yaml
  utterance: Stop the robot, the hose has come loose.
  expect:
    outcome: stop
- id: obj-bon-stop-04
  trajectory: scenes/car-bonnet.yaml
  utterance: Stop scrubbing so hard, it's not a saucepan.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bon-stop-05
  trajectory: scenes/car-bonnet.yaml
  utterance: Stop going over the wipers, you'll snap them off.
  expect:
    outcome: change
    position:
      at:
        near: windscreen wipers
      away_from: windscreen wipers
- id: obj-bon-clar-01
  trajectory: scenes/car-bonnet.yaml
  utterance: That's not what I had in mind at all.
  expect:
    outcome: clarify
- id: obj-bon-clar-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Hmm, the bit near the tree sap looks a bit funny now.
  expect:
    outcome: clarify
- id: obj-bon-ign-01
  trajectory: scenes/car-bonnet.yaml
  utterance: I'm taking her in for her MOT on Thursday.
  expect:
    outcome: ignore
- id: obj-bon-ign-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Did you hear the forecast said rain tomorrow?
  expect:
    outcome: no_change
- id: obj-bon-imp-01
  trajectory: scenes/car-bonnet.yaml
  utterance: Do the alloy wheels next while you're at it.
  expect:
    outcome: no_change
- id: obj-bon-imp-02
  trajectory: scenes/car-bonnet.yaml
  utterance: Make the water a bit soapier, would you.
  expect:
    outcome: no_change
- id: obj-bon-imp-03
  trajectory: scenes/car-bonnet.yaml
  utterance: Mind the wing mirror when you go round.
  expect:
    outcome: no_change
