# cases/heldout11: held-back set, never tune on it (see README.md)
cases:
- id: obj-ktw-vel-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Could you get a move on? I'd like to get the tea on before my programme starts."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-ktw-vel-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Ooh, that's a bit quick for me, love, slow down a touch."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-ktw-vel-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Take it much slower round the kettle, it's only just boiled."
  expect:
    outcome: change
    velocity:
      at: {near: kettle}
      factor: down
      unchanged: {near: storage jars}
- id: obj-ktw-vel-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Go about twenty percent faster, would you?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-ktw-vel-05
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "You can nip past the fruit a bit quicker, there's nothing much to wipe there."
  expect:
    outcome: change
    velocity:
      at: {near: fruit bowl}
      factor: up
      unchanged: {near: kettle}
- id: obj-ktw-frc-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Give it a proper scrub, there's jam dried on all over."
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-ktw-frc-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Not so heavy-handed, you'll scratch my nice new worktop."
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-ktw-frc-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "There's crumbs stuck down by the chopping board, press a bit harder there."
  expect:
    outcome: change
    force:
      at: {near: chopping board}
      factor: up
      unchanged: {near: storage jars}
- id: obj-ktw-frc-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Lighter around the jars please, they're a bit wobbly."
  expect:
    outcome: change
    force:
      at: {near: storage jars}
      factor: down
      unchanged: {near: kettle}
- id: obj-ktw-frc-05
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Use about half the pressure you're using now."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-ktw-pos-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Keep further away from the kettle, the flex is trailing just there.
  expect:
    outcome: change
    position:
      at: {near: kettle}
      away_from: kettle
- id: obj-ktw-pos-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Get right in close to the board, that's where all the crumbs end up."
  expect:
    outcome: change
    position:
      at: {near: chopping board}
      toward: chopping board
- id: obj-ktw-pos-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "You're nearly knocking the apples over, give the bowl a wider berth."
  expect:
    outcome: change
    position:
      at: {near: fruit bowl}
      away_from: fruit bowl
- id: obj-ktw-pos-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Wipe nearer the storage jars, there's sugar spilt all round them."
  expect:
    outcome: change
    position:
      at: {near: storage jars}
      toward: storage jars
- id: obj-ktw-pos-05
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Shift it over to the left a little, love.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-ktw-pos-06
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Reach a bit further forward, you're missing the strip by the wall tiles."
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-ktw-pos-07
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Pull back a bit, you're going too far forward."
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-ktw-stage-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Once you've finished, you can zip back out of the way faster."
  expect:
    outcome: change
    velocity:
      at: [34, 35]
      factor: up
      unchanged: &id001 [3, 10, 13, 20, 28, 33]
- id: obj-ktw-stage-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Come down onto the counter more slowly at the start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-ktw-multi-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Slow down and go easier on the pressure, there's no rush."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-ktw-multi-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Speed up generally, and press lighter by the kettle.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: kettle}
      factor: down
      unchanged: {near: fruit bowl}
- id: obj-ktw-multi-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Move a little to the right and press harder, it's all greasy."
  expect:
    outcome: change
    position: {at: all, direction: right}
    force: {at: all, factor: up}
- id: obj-ktw-multi-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Stay clear of the fruit bowl and slow down when you're near it."
  expect:
    outcome: change
    position:
      at: {near: fruit bowl}
      away_from: fruit bowl
    velocity:
      at: {near: fruit bowl}
      factor: down
      unchanged: {near: kettle}
- id: obj-ktw-hist-01
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Just a wee bit more of that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-ktw-hist-02
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: Press harder near the chopping board.
    reply: "chopping board:\n    force: 2.0\nI'm pressing harder near the chopping board."
  utterance: "Ah no, that's too much, put it back how it was."
  expect:
    outcome: change
    force:
      at: {near: chopping board}
      factor: down
      unchanged: {near: kettle}
- id: obj-ktw-hist-03
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: "Wrong way, the other way!"
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-ktw-hist-04
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: "Hmm, that's not right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "You're rushing it a bit, to be honest."
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-ktw-hist-05
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: Slow down around the kettle.
    reply: "kettle:\n    velocity: 1/2.0\nI'm slowing down around the kettle."
  utterance: Sorry, I meant the jars, not the kettle.
  expect:
    outcome: change
    velocity:
      at: {near: storage jars}
      factor: down
      unchanged: {near: fruit bowl}
- id: obj-ktw-hist-06
  trajectory: scenes/kitchen-worktop.yaml
  history:
  - utterance: "Something's not right near the fruit bowl."
    reply: "global:\n    clarification: true\nWhat would you like me to change near the fruit bowl?"
  utterance: You keep bumping into it.
  expect:
    outcome: change
    position:
      at: {near: fruit bowl}
      away_from: fruit bowl
- id: obj-ktw-asr-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: go slow or near the cattle
  expect:
    outcome: change
    velocity:
      at: {near: kettle}
      factor: down
      unchanged: {near: storage jars}
- id: obj-ktw-asr-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: press hard her on the shopping board
  expect:
    outcome: change
    force:
      at: {near: chopping board}
      factor: up
      unchanged: {near: storage jars}
- id: obj-ktw-asr-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: a little bit gentle or please
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-ktw-asr-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: keep away from the fruit bold
  expect:
    outcome: change
    position:
      at: {near: fruit bowl}
      away_from: fruit bowl
- id: obj-ktw-stop-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Stop! Stop, the phone's going."
  expect: {outcome: stop}
- id: obj-ktw-stop-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Stop scrubbing so hard round the board.
  expect:
    outcome: change
    force:
      at: {near: chopping board}
      factor: down
      unchanged: {near: storage jars}
- id: obj-ktw-stop-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Stop dawdling, love, we'll be here all day."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-ktw-stop-04
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Don't stop, you're doing grand."
  expect: {outcome: ignore}
- id: obj-ktw-clar-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Hmm, that's not how I'd do it."
  expect: {outcome: clarify}
- id: obj-ktw-clar-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Something's off over by the kettle."
  expect: {outcome: clarify}
- id: obj-ktw-ign-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: My daughter brought me that fruit bowl back from Spain.
  expect: {outcome: ignore}
- id: obj-ktw-imp-01
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Keep well away from the microwave.
  expect: {outcome: no_change}
- id: obj-ktw-imp-02
  trajectory: scenes/kitchen-worktop.yaml
  utterance: Go slower when you pass the toaster.
  expect: {outcome: no_change}
- id: obj-ktw-imp-03
  trajectory: scenes/kitchen-worktop.yaml
  utterance: "Could you put the kettle on while you're over there?"
  expect: {outcome: no_change}
