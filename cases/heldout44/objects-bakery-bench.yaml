# cases/heldout44: held-back set, never tune on it (see README.md)
cases:
- id: obj-bak-vel-01
  trajectory: scenes/bakery-bench.yaml
  utterance: You're dawdling, love, we open at six.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bak-vel-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Half the speed, please, you're sending flour up in a cloud.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-bak-vel-03
  trajectory: scenes/bakery-bench.yaml
  utterance: Whizz past the cooling rack a bit faster, there's nothing on it.
  expect:
    outcome: change
    velocity:
      at: {near: cooling rack}
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 16, 17, 18]
- id: obj-bak-vel-04
  trajectory: scenes/bakery-bench.yaml
  utterance: Go twice as fast, there's loads still to do.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: obj-bak-frc-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Much lighter touch, it's only flour, not cement.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-bak-frc-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Push harder round the rolling pin, the dough's all stuck there.
  expect:
    outcome: change
    force:
      at: {near: rolling pin}
      factor: up
      unchanged: [3, 4, 5, 6, 10, 11, 15, 16, 17, 18]
- id: obj-bak-frc-03
  trajectory: scenes/bakery-bench.yaml
  utterance: Use a bit less pressure overall.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-bak-pos-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Get right up close to the scales, there's a pile of flour by them.
  expect:
    outcome: change
    position:
      at: {near: kitchen scales}
      toward: kitchen scales
- id: obj-bak-pos-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Mind the buns! Give that tray a wider berth.
  expect:
    outcome: change
    position:
      at: {near: tray of buns}
      away_from: tray of buns
- id: obj-bak-pos-03
  trajectory: scenes/bakery-bench.yaml
  utterance: Don't go so near the proving baskets, the linen will get caught.
  expect:
    outcome: change
    position:
      at: {near: proving baskets}
      away_from: proving baskets
- id: obj-bak-pos-04
  trajectory: scenes/bakery-bench.yaml
  utterance: Shift over to the right a bit, you're missing the edge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: right
- id: obj-bak-pos-05
  trajectory: scenes/bakery-bench.yaml
  utterance: You're not getting the crumbs on my side, come back towards me a bit.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: back
- id: obj-bak-pos-06
  trajectory: scenes/bakery-bench.yaml
  utterance: There's a mess all round the mixing bowl, get in nearer to it.
  expect:
    outcome: change
    position:
      at: {near: mixing bowl}
      toward: mixing bowl
- id: obj-bak-stage-01
  trajectory: scenes/bakery-bench.yaml
  utterance: On your way out, once the bench is done, slow down.
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-bak-stage-02
  trajectory: scenes/bakery-bench.yaml
  utterance: When you're coming over to the bench you can move a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-bak-multi-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Quicker, and don't press so hard.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force: {at: all, factor: down}
- id: obj-bak-multi-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Go gentler by the flour dredger and shift a bit to the left.
  expect:
    outcome: change
    force:
      at: {near: flour dredger}
      factor: down
      unchanged: [4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16, 17, 18]
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: left
- id: obj-bak-multi-03
  trajectory: scenes/bakery-bench.yaml
  utterance: Slow down a touch near the mixing bowl and keep away from it, it's full of batter.
  expect:
    outcome: change
    velocity:
      at: {near: mixing bowl}
      factor: down
      unchanged: [3, 4, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
    position:
      at: {near: mixing bowl}
      away_from: mixing bowl
- id: obj-bak-hist-01
  trajectory: scenes/bakery-bench.yaml
  history:
  - {utterance: Be gentler round the rolling pin., reply: "rolling pin:\n    force: 1/2.0\nI'm being gentler around the rolling\
      \ pin."}
  utterance: No, I meant round the scales.
  expect:
    outcome: change
    force:
      at: {near: kitchen scales}
      factor: down
      unchanged: [3, 4, 5, 6, 10, 15, 16, 17]
- id: obj-bak-hist-02
  trajectory: scenes/bakery-bench.yaml
  history:
  - {utterance: Go a lot slower., reply: "global:\n    velocity: 1/2.5\nI'm going a lot slower."}
  utterance: Hmm, too slow now, speed up a little.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bak-hist-03
  trajectory: scenes/bakery-bench.yaml
  history:
  - {utterance: Shift it forward a bit., reply: "global:\n    shift:\n        forward: 0.03\nI'm shifting a bit forward."}
  utterance: Scrap that last one.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-bak-hist-04
  trajectory: scenes/bakery-bench.yaml
  history:
  - {utterance: 'Ugh, not like that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's way too rough on the bench.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.6]
- id: obj-bak-asr-01
  trajectory: scenes/bakery-bench.yaml
  utterance: keep away from the rolling pen
  expect:
    outcome: change
    position:
      at: {near: rolling pin}
      away_from: rolling pin
- id: obj-bak-asr-02
  trajectory: scenes/bakery-bench.yaml
  utterance: slow down buy the cooling rock
  expect:
    outcome: change
    velocity:
      at: {near: cooling rack}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 16, 17, 18]
- id: obj-bak-asr-03
  trajectory: scenes/bakery-bench.yaml
  utterance: a bit fast her if you don't mind
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-bak-asr-04
  trajectory: scenes/bakery-bench.yaml
  utterance: get closer to the flower dredge a
  expect:
    outcome: change
    position:
      at: {near: flour dredger}
      toward: flour dredger
- id: obj-bak-stop-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Stop, stop, you've caught the tea towel!
  expect: {outcome: stop}
- id: obj-bak-stop-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Please stop for a second.
  expect: {outcome: stop}
- id: obj-bak-stop-03
  trajectory: scenes/bakery-bench.yaml
  utterance: Can you stop rushing round the tray of buns?
  expect:
    outcome: change
    velocity:
      at: {near: tray of buns}
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 18]
- id: obj-bak-clar-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Nah, that's not it.
  expect: {outcome: clarify}
- id: obj-bak-clar-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Oh dear, that doesn't look right by the mixing bowl.
  expect: {outcome: clarify}
- id: obj-bak-clar-03
  trajectory: scenes/bakery-bench.yaml
  utterance: I can't put my finger on it, but it's wrong somehow.
  expect: {outcome: clarify}
- id: obj-bak-ign-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Those sourdough loaves smell amazing.
  expect: {outcome: ignore}
- id: obj-bak-ign-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Did Mike ring back about the wedding cake order?
  expect: {outcome: no_change}
- id: obj-bak-imp-01
  trajectory: scenes/bakery-bench.yaml
  utterance: Give the bread slicer a good going over as well.
  expect: {outcome: no_change}
- id: obj-bak-imp-02
  trajectory: scenes/bakery-bench.yaml
  utterance: Watch out for the piping bags, go round them.
  expect: {outcome: no_change}
