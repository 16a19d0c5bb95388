# bridge-hri heldout2: a held-back evaluation set (see README.md). Never tune on it.
# Format: shared/FORMATS.md section 2 (interpretation case file).
cases:
- id: obj-tbl-vel-knock-over
  trajectory: table-wiping
  utterance: Slow down a little, you'll knock something over.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-tbl-vel-whizz
  trajectory: table-wiping
  utterance: You can whizz along faster than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-tbl-vel-three-times-cap
  trajectory: table-wiping
  utterance: Go three times as fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.05]
  note: '0.05 m/s x3 hits the 0.1 m/s cap: the ratio is 2'
- id: obj-tbl-vel-laptop
  trajectory: table-wiping
  utterance: Go slowly past the laptop.
  expect:
    outcome: change
    velocity:
      at: {near: laptop}
      factor: down
      unchanged: {near: coffee mug}
- id: obj-tbl-frc-sticky-spot
  trajectory: table-wiping
  utterance: Scrub harder, there's a sticky spot.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-tbl-frc-plate
  trajectory: table-wiping
  utterance: Lighter near the plate.
  expect:
    outcome: change
    force:
      at: {near: plate}
      factor: down
      unchanged: {near: coffee mug}
- id: obj-tbl-frc-twenty-percent
  trajectory: table-wiping
  utterance: Twenty percent more pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.15, 1.25]
- id: obj-tbl-pos-clear-mug
  trajectory: table-wiping
  utterance: Keep clear of the coffee mug.
  expect:
    outcome: change
    position:
      at: {near: coffee mug}
      away_from: coffee mug
- id: obj-tbl-pos-left
  trajectory: table-wiping
  utterance: Shift a little to the left.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-tbl-pos-vase-dusty
  trajectory: table-wiping
  utterance: Get in closer to the vase, it's dusty there.
  expect:
    outcome: change
    position:
      at: {near: flower vase}
      toward: flower vase
- id: obj-tbl-stage-coming-over
  trajectory: table-wiping
  utterance: Coming over to the table, speed it up.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tbl-stage-heading-back
  trajectory: table-wiping
  utterance: When you're done and heading back, go slower.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
- id: obj-tbl-multi-slower-gentler
  trajectory: table-wiping
  utterance: Slower, and press more gently.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-tbl-multi-fast-avoid-laptop
  trajectory: table-wiping
  utterance: Go faster, but stay away from the laptop.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: {near: laptop}
      away_from: laptop
- id: obj-tbl-hist-keep-going-right
  trajectory: table-wiping
  history:
  - utterance: A bit to the right.
    reply: "global:\n    shift:\n        right: 0.02\nI'm moving a bit to the right."
  utterance: Keep going that way a bit.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-tbl-hist-take-back
  trajectory: table-wiping
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Take that back.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.47, 0.53]
- id: obj-tbl-hist-clar-quick
  trajectory: table-wiping
  history:
  - utterance: That's not quite it.
    reply: "global:\n    clarification: true\nWhat isn't quite right?"
  utterance: You're going too quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-tbl-asr-lap-top
  trajectory: table-wiping
  utterance: go slow her by the lap top
  expect:
    outcome: change
    velocity:
      at: {near: laptop}
      factor: down
      unchanged: {near: coffee mug}
- id: obj-tbl-asr-played
  trajectory: table-wiping
  utterance: press less near the played
  expect:
    outcome: change
    force:
      at: {near: plate}
      factor: down
      unchanged: {near: coffee mug}
- id: obj-tbl-asr-coffee-mud
  trajectory: table-wiping
  utterance: stay away from the coffee mud
  expect:
    outcome: change
    position:
      at: {near: coffee mug}
      away_from: coffee mug
- id: obj-tbl-stop-cat
  trajectory: table-wiping
  utterance: Stop, the cat's jumped on the table!
  expect:
    outcome: stop
- id: obj-tbl-stop-not-scrubbing
  trajectory: table-wiping
  utterance: Stop scrubbing so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-tbl-clar-look-right
  trajectory: table-wiping
  utterance: Hmm, that doesn't look right.
  expect:
    outcome: clarify
- id: obj-tbl-ign-vase-spain
  trajectory: table-wiping
  utterance: I bought that vase in Spain years ago.
  expect:
    outcome: ignore
- id: obj-tbl-imp-water-flowers
  trajectory: table-wiping
  utterance: Could you water the flowers as well?
  expect:
    outcome: no_change
- id: obj-tbl-imp-toaster
  trajectory: table-wiping
  utterance: Go slower near the toaster.
  expect:
    outcome: no_change
