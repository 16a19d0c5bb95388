# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: obj-tbl-vel-mug-full
  trajectory: table-wiping
  utterance: Ease up on the speed around my mug, it's full.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged: [8, 9, 10, 17, 18, 19, 20, 21]
- id: obj-tbl-vel-smidge
  trajectory: table-wiping
  utterance: Pick up the pace a smidge.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-tbl-vel-laptop-slow
  trajectory: table-wiping
  utterance: Slow right down when you're next to the laptop.
  expect:
    outcome: change
    velocity:
      at:
        near: laptop
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 14, 15, 22]
- id: obj-tbl-frc-ketchup
  trajectory: table-wiping
  utterance: Scrub harder round the plate, there's dried ketchup.
  expect:
    outcome: change
    force:
      at:
        near: plate
      factor: up
      unchanged: [1, 2, 3, 4, 5, 13, 14, 15, 16, 17, 22]
- id: obj-tbl-frc-sanding
  trajectory: table-wiping
  utterance: You're pressing like you're sanding it, lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-tbl-pos-vase-near
  trajectory: table-wiping
  utterance: Don't go so near the flower vase.
  expect:
    outcome: change
    position:
      at:
        near: flower vase
      away_from: flower vase
- id: obj-tbl-pos-plate-crumbs
  trajectory: table-wiping
  utterance: Wipe closer round the plate, there are crumbs by it.
  expect:
    outcome: change
    position:
      at:
        near: plate
      toward: plate
- id: obj-tbl-pos-further-forward
  trajectory: table-wiping
  utterance: Reach a bit further forward, away from me.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-tbl-pos-laptop-wet
  trajectory: table-wiping
  utterance: Keep the wet cloth away from the laptop!
  expect:
    outcome: change
    position:
      at:
        near: laptop
      away_from: laptop
- id: obj-tbl-stage-lift-off
  trajectory: table-wiping
  utterance: When you lift off at the end, go slowly.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tbl-stage-way-over
  trajectory: table-wiping
  utterance: You can hurry up on the way over to the table.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tbl-multi-mug-laptop
  trajectory: table-wiping
  utterance: Slow down by the mug, and keep away from the laptop.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged: [8, 9, 10, 17, 18, 19, 20, 21]
    position:
      at:
        near: laptop
      away_from: laptop
- id: obj-tbl-multi-slower-harder
  trajectory: table-wiping
  utterance: Slower, and press a bit harder overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-tbl-hist-bit-more
  trajectory: table-wiping
  history:
  - utterance: Go a little faster.
    reply: "global:\n    velocity: 1.3\nI'm going a little faster."
  utterance: Go on, a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-tbl-hist-undo-vase
  trajectory: table-wiping
  history:
  - utterance: Stay away from the vase.
    reply: "flower vase:\n    attract: 1/2.0\nI'm keeping away from the vase."
  utterance: Undo that last one.
  expect:
    outcome: change
    position:
      at:
        closest: flower vase
        count: 1
      toward: flower vase
- id: obj-tbl-hist-clar-rough
  trajectory: table-wiping
  history:
  - utterance: That's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're too rough with it.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-tbl-asr-coffee-mark
  trajectory: table-wiping
  utterance: go slower near the coffee mark
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged: [8, 9, 10, 17, 18, 19, 20, 21]
- id: obj-tbl-asr-flour-vase
  trajectory: table-wiping
  utterance: keep away from the flour vase
  expect:
    outcome: change
    position:
      at:
        near: flower vase
      away_from: flower vase
- id: obj-tbl-asr-lap-top
  trajectory: table-wiping
  utterance: press less hard next to the lap top
  expect:
    outcome: change
    force:
      at:
        near: laptop
      factor: down
      unchanged: [1, 2, 3, 4, 5, 6, 7, 8, 9, 13, 14, 15, 22]
- id: obj-tbl-stop-tip-mug
  trajectory: table-wiping
  utterance: Stop, you're going to tip my mug!
  expect:
    outcome: stop
- id: obj-tbl-stop-enough
  trajectory: table-wiping
  utterance: Stop now, that's enough wiping.
  expect:
    outcome: stop
- id: obj-tbl-stop-non-dont-stop
  trajectory: table-wiping
  utterance: Don't stop, that's going nicely.
  expect:
    outcome: no_change
- id: obj-tbl-stop-non-plate
  trajectory: table-wiping
  utterance: Stop going over the plate so much.
  expect:
    outcome: change
    position:
      at:
        near: plate
      away_from: plate
- id: obj-tbl-clar-not-keen
  trajectory: table-wiping
  utterance: Ooh, I'm not keen on that.
  expect:
    outcome: clarify
- id: obj-tbl-ign-fish
  trajectory: table-wiping
  utterance: We're having fish for tea tonight.
  expect:
    outcome: ignore
- id: obj-tbl-imp-salt
  trajectory: table-wiping
  utterance: Go round the salt and pepper, will you.
  expect:
    outcome: no_change
- id: obj-tbl-imp-warm
  trajectory: table-wiping
  utterance: Use warmer water on the cloth.
  expect:
    outcome: no_change
