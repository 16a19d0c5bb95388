# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: obj-tbl-vel-01
  trajectory: table-wiping
  utterance: Go a tad slower past the coffee mug.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-vel-02
  trajectory: table-wiping
  utterance: You're going a fair bit too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-tbl-frc-01
  trajectory: table-wiping
  utterance: Scrub harder near the plate, there's gravy on the table.
  expect:
    outcome: change
    force:
      at:
        near: plate
      factor: up
      unchanged:
        near: flower vase
- id: obj-tbl-frc-02
  trajectory: table-wiping
  utterance: Go easy on the pressure round the laptop.
  expect:
    outcome: change
    force:
      at:
        near: laptop
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-pos-01
  trajectory: table-wiping
  utterance: Keep your distance from the laptop, I don't want it getting wet.
  expect:
    outcome: change
    position:
      at:
        near: laptop
      away_from: laptop
- id: obj-tbl-pos-02
  trajectory: table-wiping
  utterance: Wipe a bit closer to the flower vase, there's pollen all round it.
  expect:
    outcome: change
    position:
      at:
        near: flower vase
      toward: flower vase
- id: obj-tbl-pos-03
  trajectory: table-wiping
  utterance: Move a bit further forward.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-tbl-pos-04
  trajectory: table-wiping
  utterance: A touch to the right, please.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-tbl-stage-01
  trajectory: table-wiping
  utterance: Slow it down as you come in.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tbl-stage-02
  trajectory: table-wiping
  utterance: Be a bit quicker going back to where you started.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: up
      unchanged: *id001
- id: obj-tbl-multi-01
  trajectory: table-wiping
  utterance: Slow down by the mug and press harder by the plate.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged:
        near: plate
    force:
      at:
        near: plate
      factor: up
      unchanged:
        near: flower vase
- id: obj-tbl-multi-02
  trajectory: table-wiping
  utterance: Lighter and slower, please, it's an old table.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-tbl-hist-01
  trajectory: table-wiping
  history:
  - utterance: Slow down near the plate.
    reply: "plate:\n    velocity: 1/2.0\nI'm slowing down near the plate."
  utterance: Hmm, slower still.
  expect:
    outcome: change
    velocity:
      at:
        near: plate
      factor: down
      unchanged:
        near: flower vase
- id: obj-tbl-hist-02
  trajectory: table-wiping
  history:
  - utterance: Keep away from the laptop.
    reply: "laptop:\n    attract: 1/2.0\nI'll keep away from the laptop."
  utterance: Forget that, go back to how it was.
  expect:
    outcome: change
    position:
      at:
        closest: laptop
        count: 2
      toward: laptop
- id: obj-tbl-hist-03
  trajectory: table-wiping
  history:
  - utterance: Something's wrong near the vase.
    reply: "global:\n    clarification: true\nWhat would you like me to change near the vase?"
  utterance: You're going too fast there.
  expect:
    outcome: change
    velocity:
      at:
        near: flower vase
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-asr-01
  trajectory: table-wiping
  utterance: slow down near the coffee mark
  expect:
    outcome: change
    velocity:
      at:
        near: coffee mug
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-asr-02
  trajectory: table-wiping
  utterance: press less on the lap top
  expect:
    outcome: change
    force:
      at:
        near: laptop
      factor: down
      unchanged:
        near: plate
- id: obj-tbl-stop-01
  trajectory: table-wiping
  utterance: Stop, you'll soak the laptop!
  expect: &id002
    outcome: stop
- id: obj-tbl-stop-02
  trajectory: table-wiping
  utterance: Right, stop now please, that's enough.
  expect: *id002
- id: obj-tbl-stop-03
  trajectory: table-wiping
  utterance: Hold on, stop!
  expect: *id002
- id: obj-tbl-stop-04
  trajectory: table-wiping
  utterance: Stop getting so close to the plate.
  expect:
    outcome: change
    position:
      at:
        near: plate
      away_from: plate
- id: obj-tbl-clar-01
  trajectory: table-wiping
  utterance: Ugh, that's not how I'd do it.
  expect:
    outcome: clarify
- id: obj-tbl-ign-01
  trajectory: table-wiping
  utterance: This table was my mother's, you know.
  expect:
    outcome: ignore
- id: obj-tbl-imp-01
  trajectory: table-wiping
  utterance: Don't get the newspaper wet.
  expect: &id003
    outcome: no_change
- id: obj-tbl-imp-02
  trajectory: table-wiping
  utterance: Could you dry it off with a towel afterwards?
  expect: *id003
