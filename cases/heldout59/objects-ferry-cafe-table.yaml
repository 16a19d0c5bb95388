# cases/heldout59: held-back set, never tune on it (see README.md)
cases:
- id: obj-fer-vel-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: We've a boat docking in ten minutes, get a shift on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-fer-vel-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Slow it down round the coffee cups, there's still a bit left in one of them.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee cups
      factor: down
      unchanged:
        near: salt and pepper
- id: obj-fer-vel-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Knock about twenty percent off your speed.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.76, 0.84]
- id: obj-fer-vel-04
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: No need to crawl past the napkin dispenser, speed up there.
  expect:
    outcome: change
    velocity:
      at:
        near: napkin dispenser
      factor: up
      unchanged:
        near: coffee cups
- id: obj-fer-frc-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Put some welly into it, the whole table's tacky with spilt cola.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-fer-frc-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Go easy on the pressure near the menu stand, it's only clipped on.
  expect:
    outcome: change
    force:
      at:
        near: menu stand
      factor: down
      unchanged:
        near: coffee cups
- id: obj-fer-frc-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Scrub a lot harder round the ketchup, there's a dried ring of sauce.
  expect:
    outcome: change
    force:
      at:
        near: ketchup bottle
      factor: up
      unchanged:
        near: salt and pepper
- id: obj-fer-pos-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Get in closer to the sugar, that's where it's all been spilt.
  expect:
    outcome: change
    position:
      at:
        near: sugar sachets
      toward: sugar sachets
- id: obj-fer-pos-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Give the salt and pepper a wider berth, I don't want them knocked over.
  expect:
    outcome: change
    position:
      at:
        near: salt and pepper
      away_from: salt and pepper
- id: obj-fer-pos-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Shift everything a bit to the right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-fer-pos-04
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Go a little further across the table, away from me.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-fer-pos-05
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Raise the whole path up a centimetre or so.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-fer-pos-06
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: You're practically touching the ketchup bottle, back off from it.
  expect:
    outcome: change
    position:
      at:
        near: ketchup bottle
      away_from: ketchup bottle
- id: obj-fer-stage-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Once you've finished and you're pulling away, go faster.
  expect:
    outcome: change
    velocity:
      at: [31]
      factor: up
      unchanged: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
        28, 29]
- id: obj-fer-stage-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Come in slower at the beginning, people keep walking past.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
- id: obj-fer-multi-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Faster, and put a bit more pressure on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-fer-multi-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Slow down near the coffee cups and shift a bit to the left.
  expect:
    outcome: change
    velocity:
      at:
        near: coffee cups
      factor: down
      unchanged:
        near: salt and pepper
    position:
      at:
        near: coffee cups
      direction: left
- id: obj-fer-multi-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Ease off on the pressure, and keep a bit further from the napkin dispenser.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at:
        near: napkin dispenser
      away_from: napkin dispenser
- id: obj-fer-hist-01
  trajectory: scenes/ferry-cafe-table.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Ooh, that's a bit much, knock it back a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.5, 0.95]
- id: obj-fer-hist-02
  trajectory: scenes/ferry-cafe-table.yaml
  history:
  - utterance: Slower near the sugar sachets.
    reply: "sugar sachets:\n    velocity: 1/2.0\nI'll go slower near the sugar sachets."
  utterance: No, I meant the salt and pepper, not the sugar.
  expect:
    outcome: change
    velocity:
      at:
        near: salt and pepper
      factor: down
      unchanged:
        near: coffee cups
- id: obj-fer-hist-03
  trajectory: scenes/ferry-cafe-table.yaml
  history:
  - utterance: Shift over to the left a bit.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a bit to the left."
  utterance: Sorry, the other left. My right.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-fer-hist-04
  trajectory: scenes/ferry-cafe-table.yaml
  history:
  - utterance: Hmm, it's not right by the ketchup.
    reply: "global:\n    clarification: true\nWhat would you like me to change by the ketchup bottle?"
  utterance: Press harder there, the sauce has dried on.
  expect:
    outcome: change
    force:
      at:
        near: ketchup bottle
      factor: up
      unchanged:
        near: salt and pepper
- id: obj-fer-asr-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: slow down by the cough he cups
  expect:
    outcome: change
    velocity:
      at:
        near: coffee cups
      factor: down
      unchanged:
        near: salt and pepper
- id: obj-fer-asr-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: less pressure near the nap kin dispensers
  expect:
    outcome: change
    force:
      at:
        near: napkin dispenser
      factor: down
      unchanged:
        near: coffee cups
- id: obj-fer-asr-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: move a bit further from the assault and pepper
  expect:
    outcome: change
    position:
      at:
        near: salt and pepper
      away_from: salt and pepper
- id: obj-fer-asr-04
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: press hard her it's still sticky everywhere
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-fer-stop-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Stop, there's a kid's hand on the table!
  expect:
    outcome: stop
- id: obj-fer-stop-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Whoa, whoa, please stop.
  expect:
    outcome: stop
- id: obj-fer-stop-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Stop scraping so hard near the sugar sachets, you'll split them open.
  expect:
    outcome: change
    force:
      at:
        near: sugar sachets
      factor: down
      unchanged:
        near: coffee cups
- id: obj-fer-clar-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Nah, that's not quite what I was picturing.
  expect:
    outcome: clarify
- id: obj-fer-clar-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: The bit by the menu stand looks wrong.
  expect:
    outcome: clarify
- id: obj-fer-clar-03
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Could you do it more, you know, properly?
  expect:
    outcome: clarify
- id: obj-fer-ign-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Look, you can see the lighthouse from here.
  expect:
    outcome: ignore
- id: obj-fer-ign-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Two flat whites and a tea for table six!
  expect:
    outcome: ignore
- id: obj-fer-imp-01
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Slow down near the cutlery tray.
  expect:
    outcome: no_change
- id: obj-fer-imp-02
  trajectory: scenes/ferry-cafe-table.yaml
  utterance: Don't go near the newspaper, someone's still reading it.
  expect:
    outcome: no_change
