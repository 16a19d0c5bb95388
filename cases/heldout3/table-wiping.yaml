# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: obj-tbl-faster
  trajectory: table-wiping
  utterance: You can wipe quicker than that.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-tbl-slow-laptop
  trajectory: table-wiping
  utterance: Go slowly around the laptop.
  expect:
    outcome: change
    velocity:
      at: {near: laptop}
      factor: down
      unchanged: {near: plate}
- id: obj-tbl-scrub
  trajectory: table-wiping
  utterance: Put some elbow grease into it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tbl-soft-plate
  trajectory: table-wiping
  utterance: Press gently near the plate, it's my good china.
  expect:
    outcome: change
    force:
      at: {near: plate}
      factor: down
      unchanged: {near: coffee mug}
- id: obj-tbl-away-vase
  trajectory: table-wiping
  utterance: Keep well away from the vase.
  expect:
    outcome: change
    position:
      at: {near: flower vase}
      away_from: flower vase
- id: obj-tbl-closer-mug
  trajectory: table-wiping
  utterance: Get a bit closer to the mug, there's a ring there.
  expect:
    outcome: change
    position:
      at: {near: coffee mug}
      toward: coffee mug
- id: obj-tbl-shift-left
  trajectory: table-wiping
  utterance: Shift everything two centimetres to the left.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-tbl-stop
  trajectory: table-wiping
  utterance: Stop the wiping.
  expect: {outcome: stop}
- id: obj-tbl-clar
  trajectory: table-wiping
  utterance: That's not how I'd do it.
  expect: {outcome: clarify}
- id: obj-tbl-ign
  trajectory: table-wiping
  utterance: I bought that vase in Lisbon.
  expect: {outcome: ignore}
- id: obj-tbl-imp
  trajectory: table-wiping
  utterance: Dust the windowsill too.
  expect: {outcome: no_change}
- id: obj-tbl-hist-more
  trajectory: table-wiping
  history:
  - {utterance: Press a little harder., reply: "global:\n    force: 1.3\nI'm pressing a little harder."}
  utterance: More than that.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: obj-tbl-multi
  trajectory: table-wiping
  utterance: Slow down overall, and press lighter by the laptop.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: laptop}
      factor: down
      unchanged: {near: plate}
- id: obj-tbl-asr
  trajectory: table-wiping
  utterance: By the lap top go slow her.
  expect:
    outcome: change
    velocity:
      at: {near: laptop}
      factor: down
      unchanged: {near: plate}
- id: obj-tbl-approach
  trajectory: table-wiping
  utterance: Come in to the table slowly at the start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tbl-undo-shift
  trajectory: table-wiping
  history:
  - {utterance: Move over to the left by three centimetres., reply: "global:\n    shift:\n        left: 0.03\nI'm moving three\
      \ centimetres to the left."}
  utterance: Put it back where it was.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-tbl-forward
  trajectory: table-wiping
  utterance: Reach a bit further forward.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-tbl-not-stop
  trajectory: table-wiping
  utterance: Stop dawdling around the mug.
  expect:
    outcome: change
    velocity:
      at: {near: coffee mug}
      factor: up
      unchanged: {near: laptop}
