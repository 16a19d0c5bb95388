# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: obj-tbl-vel-01
  trajectory: table-wiping
  utterance: Slow down by the laptop, I don't want it splashed.
  expect:
    outcome: change
    velocity:
      at:
        near: laptop
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-frc-01
  trajectory: table-wiping
  utterance: Go a wee bit softer near the plate.
  expect:
    outcome: change
    force:
      at:
        near: plate
      factor: &id001
      - 0.6
      - 0.95
      unchanged:
        near: coffee mug
- id: obj-tbl-pos-01
  trajectory: table-wiping
  utterance: Get right up to the flower vase, there's pollen underneath.
  expect:
    outcome: change
    position:
      at:
        near: flower vase
      toward: flower vase
- id: obj-tbl-pos-02
  trajectory: table-wiping
  utterance: Shift everything a couple of centimetres forward.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-tbl-pos-03
  trajectory: table-wiping
  utterance: Back off from the coffee mug a bit.
  expect:
    outcome: change
    position:
      at:
        near: coffee mug
      away_from: coffee mug
- id: obj-tbl-stage-01
  trajectory: table-wiping
  utterance: Make the trip in a bit slower.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: *id001
      unchanged:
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
      - 18
      - 19
      - 20
- id: obj-tbl-multi-01
  trajectory: table-wiping
  utterance: Gentler on the laptop side, and slow down there as well.
  expect:
    outcome: change
    velocity:
      at:
        near: laptop
      factor: down
      unchanged:
        near: plate
    force:
      at:
        near: laptop
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-hist-01
  trajectory: table-wiping
  history:
  - utterance: Press harder around the plate.
    reply: "plate:\n    force: 2.0\nI'm pressing harder around the plate."
  utterance: A bit more.
  expect:
    outcome: change
    force:
      at:
        near: plate
      factor:
      - 1.05
      - 1.8
      unchanged:
        near: coffee mug
- id: obj-tbl-hist-02
  trajectory: table-wiping
  history:
  - utterance: Slow down near the mug.
    reply: "coffee mug:\n    velocity: 1/2.0\nI'm slowing down near the mug."
  utterance: Actually, forget that.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: up
      unchanged:
        near: plate
- id: obj-tbl-asr-01
  trajectory: table-wiping
  utterance: slower by the flower face
  expect:
    outcome: change
    velocity:
      at:
        near: flower vase
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-asr-02
  trajectory: table-wiping
  utterance: press lesson the coffee mug
  expect:
    outcome: change
    force:
      at:
        near: coffee mug
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-stop-01
  trajectory: table-wiping
  utterance: Stop, you're about to hit the vase!
  expect:
    outcome: stop
- id: obj-tbl-stop-02
  trajectory: table-wiping
  utterance: Stop it, stop, the mug's tipping.
  expect:
    outcome: stop
- id: obj-tbl-stop-03
  trajectory: table-wiping
  utterance: Please stop, I'll move the laptop first.
  expect:
    outcome: stop
- id: obj-tbl-stop-04
  trajectory: table-wiping
  utterance: Stop scrubbing so hard round the plate.
  expect:
    outcome: change
    force:
      at:
        near: plate
      factor: down
      unchanged:
        near: coffee mug
- id: obj-tbl-clar-01
  trajectory: table-wiping
  utterance: Hmm, not like that round the laptop.
  expect:
    outcome: clarify
- id: obj-tbl-ign-01
  trajectory: table-wiping
  utterance: That mug was a present from my daughter.
  expect:
    outcome: ignore
- id: obj-tbl-imp-01
  trajectory: table-wiping
  utterance: Mind the teapot.
  expect:
    outcome: no_change
