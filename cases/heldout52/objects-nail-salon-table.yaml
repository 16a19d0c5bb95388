# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
- id: obj-nal-vel-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Could you get a move on? My next client's due in at half past."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-nal-vel-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Slow right down, love, you're flicking drips all over."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-nal-vel-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Just a touch quicker, if you don't mind."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-nal-vel-04
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Take it slower going round the lamp, I don't want it tipping."
  expect:
    outcome: change
    velocity:
      at:
        near: "nail lamp"
      factor: down
      unchanged: [3, 4, 5, 6, 13, 14, 15, 16]
- id: obj-nal-frc-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "You're barely touching it, there's still gel residue, scrub harder."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-nal-frc-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Go easier on the pressure by the polishes, they rattle."
  expect:
    outcome: change
    force:
      at:
        near: "polish bottles"
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10]
- id: obj-nal-frc-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Press about half as hard, would you."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-nal-pos-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Keep well clear of the nail lamp, the cable's loose."
  expect:
    outcome: change
    position:
      at:
        near: "nail lamp"
      away_from: "nail lamp"
- id: obj-nal-pos-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Get right in round the finger bowl, there's a ring of water left."
  expect:
    outcome: change
    position:
      at:
        near: "finger bowl"
      toward: "finger bowl"
- id: obj-nal-pos-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Not so close to the acetone, I don't want it going over."
  expect:
    outcome: change
    position:
      at:
        near: "acetone bottle"
      away_from: "acetone bottle"
- id: obj-nal-pos-04
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Shift over to the left a bit, you're missing the edge there."
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18]
      direction: left
- id: obj-nal-pos-05
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Could you reach a little further forward? The far side's still tacky."
  expect:
    outcome: change
    position:
      at: *id001
      direction: forward
- id: obj-nal-pos-06
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Scoot a couple of centimetres to the right."
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-nal-stage-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Once you've finished and you're heading back, you can speed up, there's nothing in the way."
  expect:
    outcome: change
    velocity:
      at: [19, 20]
      factor: up
      unchanged: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
- id: obj-nal-stage-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Come in slower at the beginning, when you first reach over to the table."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-nal-multi-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Slower, and a bit gentler too, it's a brand new glass top."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-nal-multi-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Speed up overall, and press harder round the finger bowl where it's crusty."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: "finger bowl"
      factor: up
      unchanged: [3, 4, 8, 9, 10, 11, 12, 13, 14, 15, 16]
- id: obj-nal-multi-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Less pressure, and keep away from the lamp."
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at:
        near: "nail lamp"
      away_from: "nail lamp"
- id: obj-nal-hist-01
  trajectory: scenes/nail-salon-table.yaml
  history:
  - utterance: "Slow down a little."
    reply: "global:\n    velocity: 1/1.4\nI'm slowing down a little."
  utterance: "Ooh, a smidge more than that, there's wet varnish about."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-nal-hist-02
  trajectory: scenes/nail-salon-table.yaml
  history:
  - utterance: "Press harder near the tool tray."
    reply: "tool tray:\n    force: 2.0\nI'm pressing harder near the tool tray."
  utterance: "No, undo that, it's scratching the tray."
  expect:
    outcome: change
    force:
      at:
        near: "tool tray"
      factor: down
      unchanged: [3, 7, 8, 9, 10, 11, 12]
- id: obj-nal-hist-03
  trajectory: scenes/nail-salon-table.yaml
  history:
  - utterance: "That's not right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "You keep bumping the acetone bottle, steer round it."
  expect:
    outcome: change
    position:
      at:
        near: "acetone bottle"
      away_from: "acetone bottle"
- id: obj-nal-hist-04
  trajectory: scenes/nail-salon-table.yaml
  history:
  - utterance: "Move to the left a little."
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: "Other way, sorry, I meant right."
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: obj-nal-asr-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "go slow were near the finger bull"
  expect:
    outcome: change
    velocity:
      at:
        near: "finger bowl"
      factor: down
      unchanged: [3, 4, 9, 10, 11, 12, 13, 14, 15]
- id: obj-nal-asr-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "stay away from the nail lamb"
  expect:
    outcome: change
    position:
      at:
        near: "nail lamp"
      away_from: "nail lamp"
- id: obj-nal-asr-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "press hard her round the tissue box"
  expect:
    outcome: change
    force:
      at:
        near: "tissue box"
      factor: up
      unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14]
- id: obj-nal-asr-04
  trajectory: scenes/nail-salon-table.yaml
  utterance: "little bit fast her please"
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-nal-stop-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Stop, stop, there's a client's ring on the table!"
  expect: &id002
    outcome: stop
- id: obj-nal-stop-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Okay, that's plenty. Please stop now."
  expect: *id002
- id: obj-nal-stop-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Stop going so near the tool tray, you'll knock the files off."
  expect:
    outcome: change
    position:
      at:
        near: "tool tray"
      away_from: "tool tray"
- id: obj-nal-clar-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Hmm, no, that's not how I'd wipe a station down."
  expect: &id003
    outcome: clarify
- id: obj-nal-clar-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Something's off over by the lamp."
  expect: *id003
- id: obj-nal-clar-03
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Ugh, that's making it worse, honestly."
  expect: *id003
- id: obj-nal-ign-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Did you see the state of the car park this morning?"
  expect: &id004
    outcome: no_change
- id: obj-nal-ign-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Sandra, pass us the cuticle oil, would you?"
  expect:
    outcome: ignore
- id: obj-nal-imp-01
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Go slower around the foot spa."
  expect: *id004
- id: obj-nal-imp-02
  trajectory: scenes/nail-salon-table.yaml
  utterance: "Can you get closer to the card machine, it's filthy?"
  expect: *id004
