# cases/heldout42: held-back set, never tune on it (see README.md)
cases:
- id: obj-phb-vel-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Could you slow it down a bit? I can't see where you've been.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-phb-vel-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Honestly, you're going at a snail's pace, pick it up.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-phb-vel-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Go slower round the label printer, I don't want it knocked off.
  expect:
    outcome: change
    velocity:
      at: {near: label printer}
      factor: down
      unchanged: &id002 [7, 8, 9, 10, 11, 12]
- id: obj-phb-vel-04
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Take it at about half the speed you're doing now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
- id: obj-phb-frc-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: You'll need more elbow grease than that, someone's spilt linctus everywhere.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-phb-frc-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Ease off the pressure by the stapler.
  expect:
    outcome: change
    force:
      at: {near: stapler}
      factor: down
      unchanged: &id001 [3, 4, 5, 9, 10, 11, 12]
- id: obj-phb-frc-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Could you press a touch lighter all over? It's only a laminate top.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.55, 0.95]
- id: obj-phb-pos-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Get in closer to the pill counting tray, there's powder all round the edge of it.
  expect:
    outcome: change
    position:
      at: {near: pill counting tray}
      toward: pill counting tray
- id: obj-phb-pos-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Keep well clear of the hand sanitiser, it goes over if you so much as breathe on it.
  expect:
    outcome: change
    position:
      at: {near: hand sanitiser}
      away_from: hand sanitiser
- id: obj-phb-pos-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Shift over to the left a little for me.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: left
- id: obj-phb-pos-04
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Reach a bit further forward, you keep leaving a strip along the far edge.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: forward
- id: obj-phb-pos-05
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Can you go a few centimetres more to the right?
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: right
- id: obj-phb-pos-06
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Don't go so near the measuring cylinder, it's glass.
  expect:
    outcome: change
    position:
      at: {near: measuring cylinder}
      away_from: measuring cylinder
- id: obj-phb-stage-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: When you've finished and you're heading back, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: up
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-phb-stage-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: On the way in to the bench, slow right down.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-phb-multi-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Slower and a bit gentler please, I've got someone waiting at the hatch and it's clattering.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: all
      factor: [0.55, 0.95]
- id: obj-phb-multi-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Go easy on the pressure near the prescription baskets, but speed up everywhere else.
  expect:
    outcome: change
    force:
      at: {near: prescription baskets}
      factor: down
      unchanged: &id003 [3, 4, 5, 9, 10, 11]
    velocity:
      at: [3, 4, 5, 9, 10, 11]
      factor: up
- id: obj-phb-multi-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Push harder and get closer to the label printer, there's ink on the bench there.
  expect:
    outcome: change
    force:
      at: {near: label printer}
      factor: up
    position:
      at: {near: label printer}
      toward: label printer
- id: obj-phb-hist-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a bit faster."}
  utterance: Mm, and a tad more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-phb-hist-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  history:
  - {utterance: Press harder by the stapler., reply: "stapler:\n    force: 2.0\nI'm pressing harder by the stapler."}
  utterance: Actually no, can you put that back the way it was before?
  expect:
    outcome: change
    force:
      at: {near: stapler}
      factor: down
      unchanged: *id001
- id: obj-phb-hist-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  history:
  - {utterance: That's not right at all., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: Gentler round the pill tray, you're flicking tablets off it.
  expect:
    outcome: change
    force:
      at: {near: pill counting tray}
      factor: down
      unchanged: [7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-phb-hist-04
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  history:
  - {utterance: Move over to the left a bit., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a bit\
      \ to the left."}
  utterance: Oops, sorry, I meant the other direction entirely.
  expect:
    outcome: change
    position:
      at: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
      direction: right
- id: obj-phb-asr-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: slow dune near the label print her
  expect:
    outcome: change
    velocity:
      at: {near: label printer}
      factor: down
      unchanged: *id002
- id: obj-phb-asr-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: could you go fast or please
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-phb-asr-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: closer to the prescription bass kits
  expect:
    outcome: change
    position:
      at: {near: prescription baskets}
      toward: prescription baskets
- id: obj-phb-asr-04
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: less press sure around the stable her
  expect:
    outcome: change
    force:
      at: {near: stapler}
      factor: down
      unchanged: *id001
- id: obj-phb-stop-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Stop, stop, somebody's left a box of insulin pens there!
  expect: {outcome: stop}
- id: obj-phb-stop-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Stop please, the pharmacist needs the bench back.
  expect: {outcome: stop}
- id: obj-phb-stop-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Stop scrubbing so hard near the baskets.
  expect:
    outcome: change
    force:
      at: {near: prescription baskets}
      factor: down
      unchanged: *id003
- id: obj-phb-clar-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Hmm, I'm not sure I like that, you know.
  expect: {outcome: clarify}
- id: obj-phb-clar-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Something's off with how you're doing the printer end.
  expect: {outcome: clarify}
- id: obj-phb-clar-03
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Eh, that's not how we do it here.
  expect: {outcome: clarify}
- id: obj-phb-ign-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Did you see the wholesaler's delivery came late again?
  expect: {outcome: ignore}
- id: obj-phb-ign-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Ta, that's looking loads cleaner already.
  expect: {outcome: ignore}
- id: obj-phb-imp-01
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Give the till screen a quick wipe while you're over there.
  expect: {outcome: no_change}
- id: obj-phb-imp-02
  trajectory: scenes/pharmacy-dispensing-bench.yaml
  utterance: Mind you go slowly past the controlled drugs cabinet.
  expect: {outcome: no_change}
