# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: obj-trn-vel-01
  trajectory: scenes/train-table.yaml
  utterance: "You can get a move on, we pull into the next station in five minutes."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-trn-vel-02
  trajectory: scenes/train-table.yaml
  utterance: "Steady on, that's a bit quick for me to keep an eye on."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-trn-vel-03
  trajectory: scenes/train-table.yaml
  utterance: "Go about half the speed round the paper cup, it's still got tea in it."
  expect:
    outcome: change
    velocity:
      at:
        near: paper cup
      factor: down
      unchanged: [8, 9, 17, 18, 20, 21]
- id: obj-trn-vel-04
  trajectory: scenes/train-table.yaml
  utterance: "Loads quicker, mate, you're absolutely crawling."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-trn-frc-01
  trajectory: scenes/train-table.yaml
  utterance: "Put a bit more elbow grease into it, there's jam dried on."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-trn-frc-02
  trajectory: scenes/train-table.yaml
  utterance: "Lighter round the ticket, I don't want it smudged, I still need that."
  expect:
    outcome: change
    force:
      at:
        near: train ticket
      factor: down
      unchanged: [14, 15, 17, 18, 20, 21]
- id: obj-trn-frc-03
  trajectory: scenes/train-table.yaml
  utterance: "You're pressing about twice as hard as you need to."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.56]
- id: obj-trn-pos-01
  trajectory: scenes/train-table.yaml
  utterance: "Get right in by the crisp packets, that's where all the crumbs are."
  expect:
    outcome: change
    position:
      at:
        near: crisp packets
      toward: crisp packets
- id: obj-trn-pos-02
  trajectory: scenes/train-table.yaml
  utterance: "Give the phone charger a wide berth, the cable's still plugged in."
  expect:
    outcome: change
    position:
      at:
        near: phone charger
      away_from: phone charger
- id: obj-trn-pos-03
  trajectory: scenes/train-table.yaml
  utterance: "Could you shuffle the whole thing a little to the left?"
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-trn-pos-04
  trajectory: scenes/train-table.yaml
  utterance: "Bring it back towards me a bit, you're reaching too far over."
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-trn-pos-05
  trajectory: scenes/train-table.yaml
  utterance: "Come up a centimetre or two, you keep catching the lip of the table."
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-trn-pos-06
  trajectory: scenes/train-table.yaml
  utterance: "Move everything a fraction to the right, would you."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-trn-stage-01
  trajectory: scenes/train-table.yaml
  utterance: "Whizz back quicker once you've finished the table."
  expect:
    outcome: change
    velocity:
      at: [23, 24, 25]
      factor: up
      unchanged: &id001 [6, 8, 10, 12, 14, 16, 18, 20]
- id: obj-trn-stage-02
  trajectory: scenes/train-table.yaml
  utterance: "On your way over to the table, ease the pace off a bit."
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id001
- id: obj-trn-multi-01
  trajectory: scenes/train-table.yaml
  utterance: "Slower, and a tad firmer, please."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-trn-multi-02
  trajectory: scenes/train-table.yaml
  utterance: "Don't press so hard by the charger, and you can go quicker on the rest of it."
  expect:
    outcome: change
    force:
      at:
        near: phone charger
      factor: down
      unchanged: [4, 5, 6, 7, 8, 13, 14]
    velocity:
      at: [4, 5, 6, 7, 8, 10, 11, 12, 13, 14, 20, 21]
      factor: up
- id: obj-trn-multi-03
  trajectory: scenes/train-table.yaml
  utterance: Keep off the cup and go a little gentler overall.
  expect:
    outcome: change
    position:
      at:
        near: paper cup
      away_from: paper cup
    force:
      at: all
      factor: [0.6, 0.95]
- id: obj-trn-hist-01
  trajectory: scenes/train-table.yaml
  history:
  - utterance: Speed up a little.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: "Ooh, that's better, go on, a smidge more again."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-trn-hist-02
  trajectory: scenes/train-table.yaml
  history:
  - utterance: "Scrub harder, it's sticky."
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: "Hang on, no, that's scraping now, put the pressure back how it was."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-trn-hist-03
  trajectory: scenes/train-table.yaml
  history:
  - utterance: Nudge it a bit to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to the left."
  utterance: "Whoops, that's the wrong way, I meant the opposite side."
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-trn-hist-04
  trajectory: scenes/train-table.yaml
  history:
  - utterance: Slow down near the cup.
    reply: "paper cup:\n    velocity: 1/2.0\nI'll slow down near the paper cup."
  utterance: "No, sorry, I meant by the crisps."
  expect:
    outcome: change
    velocity:
      at:
        near: crisp packets
      factor: down
      unchanged: [7, 8, 19, 20, 21]
- id: obj-trn-asr-01
  trajectory: scenes/train-table.yaml
  utterance: go slow or past the crisp pockets
  expect:
    outcome: change
    velocity:
      at:
        near: crisp packets
      factor: down
      unchanged: [5, 7, 8, 19, 20, 21]
- id: obj-trn-asr-02
  trajectory: scenes/train-table.yaml
  utterance: press hard or on the sandwich rapper
  expect:
    outcome: change
    force:
      at:
        near: sandwich wrapper
      factor: up
      unchanged: [5, 6, 7, 8, 19, 20]
- id: obj-trn-asr-03
  trajectory: scenes/train-table.yaml
  utterance: keep a weigh from the window sell
  expect:
    outcome: change
    position:
      at:
        near: window sill
      away_from: window sill
- id: obj-trn-asr-04
  trajectory: scenes/train-table.yaml
  utterance: can you do it a bit fast her this time
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-trn-stop-01
  trajectory: scenes/train-table.yaml
  utterance: "Stop! There's somebody's phone still on there."
  expect: &id002
    outcome: stop
- id: obj-trn-stop-02
  trajectory: scenes/train-table.yaml
  utterance: "Right, stop now please."
  expect: *id002
- id: obj-trn-stop-03
  trajectory: scenes/train-table.yaml
  utterance: "Can you stop leaning on it so hard near the ticket?"
  expect:
    outcome: change
    force:
      at:
        near: train ticket
      factor: down
      unchanged: [14, 15, 17, 18, 20, 21]
- id: obj-trn-clar-01
  trajectory: scenes/train-table.yaml
  utterance: "Hmm, that's not really what I had in mind."
  expect: &id003
    outcome: clarify
- id: obj-trn-clar-02
  trajectory: scenes/train-table.yaml
  utterance: "Something's off with how you're doing the window end."
  expect: *id003
- id: obj-trn-clar-03
  trajectory: scenes/train-table.yaml
  utterance: "Oh no, not like that with the wrapper."
  expect: *id003
- id: obj-trn-ign-01
  trajectory: scenes/train-table.yaml
  utterance: "Blimey, the state people leave these carriages in."
  expect:
    outcome: ignore
- id: obj-trn-ign-02
  trajectory: scenes/train-table.yaml
  utterance: "Are we running late again, do you know?"
  expect: &id004
    outcome: no_change
- id: obj-trn-imp-01
  trajectory: scenes/train-table.yaml
  utterance: Slow right down near the newspaper.
  expect: *id004
- id: obj-trn-imp-02
  trajectory: scenes/train-table.yaml
  utterance: "Keep well clear of the headphones, they're not mine."
  expect: *id004
