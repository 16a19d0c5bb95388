# cases/heldout61: held-back set, never tune on it (see README.md)
cases:
- id: obj-pot-vel-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Could you get a move on? I've got a class coming in at two.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-pot-vel-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Ease off the pace a little, you're flicking slip everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-pot-vel-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Take it really slowly past the jars of glaze, they tip if you so much as look at them.
  expect:
    outcome: change
    velocity:
      at: {near: glaze jars}
      factor: down
      unchanged: {near: bag of clay}
- id: obj-pot-vel-04
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Honestly, double the speed would be fine for this.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 2.2]
- id: obj-pot-frc-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Scrub harder, that slip's dried on like concrete.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-pot-frc-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Lighter on the bats, please, plaster chips if you lean on it.
  expect:
    outcome: change
    force:
      at: {near: plaster bats}
      factor: down
      unchanged: {near: glaze jars}
- id: obj-pot-frc-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Use about a third less pressure on the sponge, would you.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: obj-pot-pos-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Get right in close to the bag of clay, there's a crust of dried bits all round it.
  expect:
    outcome: change
    position:
      at: {near: bag of clay}
      toward: bag of clay
- id: obj-pot-pos-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Keep your distance from the bucket, I don't want it knocked into the wheel.
  expect:
    outcome: change
    position:
      at: {near: water bucket}
      away_from: water bucket
- id: obj-pot-pos-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Shift the whole wipe a bit to my left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-pot-pos-04
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Can you work a touch further forward on the bench?
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-pot-pos-05
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Nudge everything over to the right, about an inch.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-pot-pos-06
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: You're missing the gunk round the splash pan, go nearer to it.
  expect:
    outcome: change
    position:
      at: {near: splash pan}
      toward: splash pan
- id: obj-pot-stage-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: You can hurry up on the way over; once you're wiping, keep the speed as it is.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [5, 6, 7, 10, 13, 14, 15, 16]
- id: obj-pot-stage-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: When you've finished and you're heading off, go slowly so you don't drip on the floor.
  expect:
    outcome: change
    velocity:
      at: [27, 28]
      factor: down
      unchanged: [10, 13, 14, 15, 16, 19, 22, 23]
- id: obj-pot-multi-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Slower, and a bit firmer too, it needs proper elbow grease.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [1.05, 2.2]
- id: obj-pot-multi-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Go quicker overall, but gentle on the clay bag, the plastic splits.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: bag of clay}
      factor: down
      unchanged: {near: glaze jars}
- id: obj-pot-multi-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Stay clear of the glaze jars and don't rush that bit either.
  expect:
    outcome: change
    position:
      at: {near: glaze jars}
      away_from: glaze jars
    velocity:
      at: {near: glaze jars}
      factor: down
      unchanged: {near: bag of clay}
- id: obj-pot-hist-01
  trajectory: scenes/pottery-wheel-bench.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Ooh, a bit more than that, even, there's a lot of bench to get through.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 2.0]
- id: obj-pot-hist-02
  trajectory: scenes/pottery-wheel-bench.yaml
  history:
  - utterance: Wipe harder round the trimming tools.
    reply: "trimming tools:\n    force: 2.0\nI'm pressing harder around the trimming tools."
  utterance: Oops, no, put that back how it was.
  expect:
    outcome: change
    force:
      at: {near: trimming tools}
      factor: down
      unchanged: {near: water bucket}
- id: obj-pot-hist-03
  trajectory: scenes/pottery-wheel-bench.yaml
  history:
  - utterance: That's not right by the bucket.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the water bucket?"
  utterance: You're practically bumping it, give it more room.
  expect:
    outcome: change
    position:
      at: {near: water bucket}
      away_from: water bucket
- id: obj-pot-hist-04
  trajectory: scenes/pottery-wheel-bench.yaml
  history:
  - utterance: Move a bit to my left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a little to your left."
  utterance: Wrong way, sorry, I meant the right-hand side.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-pot-asr-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Slow down near the glaze jaws.
  expect:
    outcome: change
    velocity:
      at: {near: glaze jars}
      factor: down
      unchanged: {near: bag of clay}
- id: obj-pot-asr-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Press softer on the plastic bats.
  expect:
    outcome: change
    force:
      at: {near: plaster bats}
      factor: down
      unchanged: {near: water bucket}
- id: obj-pot-asr-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Go a bit farmer by the back of clay.
  expect:
    outcome: change
    force:
      at: {near: bag of clay}
      factor: up
      unchanged: {near: glaze jars}
- id: obj-pot-asr-04
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Keep away from the water buck it.
  expect:
    outcome: change
    position:
      at: {near: water bucket}
      away_from: water bucket
- id: obj-pot-stop-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Stop, stop, the bucket's going over!
  expect: {outcome: stop}
- id: obj-pot-stop-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Okay, the bench looks fine now, please stop.
  expect: {outcome: stop}
- id: obj-pot-stop-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Stop dragging the sponge so close to the trimming tools.
  expect:
    outcome: change
    position:
      at: {near: trimming tools}
      away_from: trimming tools
- id: obj-pot-clar-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Hmm, that's not how I'd wipe a bench.
  expect: {outcome: clarify}
- id: obj-pot-clar-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Something looks a bit off around the splash pan.
  expect: {outcome: clarify}
- id: obj-pot-clar-03
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Ugh, no, that's all wrong, look at it.
  expect: {outcome: clarify}
- id: obj-pot-ign-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: This glaze came out a lovely tenmoku in the last firing.
  expect: {outcome: ignore}
- id: obj-pot-ign-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Sam, did you remember to switch the kiln on last night?
  expect: {outcome: ignore}
- id: obj-pot-imp-01
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Slow down when you get to the banding wheel.
  expect: {outcome: no_change}
- id: obj-pot-imp-02
  trajectory: scenes/pottery-wheel-bench.yaml
  utterance: Stay away from the rolling pin, it's got a crack in it.
  expect: {outcome: no_change}
