# cases/heldout54: held-back set, never tune on it (see README.md)
cases:
- id: obj-bsb-vel-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Whoa, you're going like the clappers. Calm down a bit."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: obj-bsb-vel-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "You can go way faster than that, nobody's waiting."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: obj-bsb-vel-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Speed up by a third."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.3, 1.37]
- id: obj-bsb-vel-04
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Slow right down when you pass the bird droppings."
  expect:
    outcome: change
    velocity:
      at:
        near: bird droppings
      factor: down
      unchanged: [3, 4, 5, 6, 13, 19, 22, 23]
- id: obj-bsb-frc-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Lighter touch, please, it's only a seat."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-bsb-frc-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Really lean on it over the chewing gum."
  expect:
    outcome: change
    force:
      at:
        near: chewing gum
      factor: up
      unchanged: [3, 4, 5, 6, 8, 10, 13, 16, 23]
- id: obj-bsb-frc-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Bump the pressure up by about fifty percent."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.45, 1.55]
- id: obj-bsb-pos-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Get right up to the takeaway cup, there's sticky stuff round it."
  expect:
    outcome: change
    position:
      at:
        near: takeaway cup
      toward: takeaway cup
- id: obj-bsb-pos-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Keep well clear of the graffiti, the paint's still wet."
  expect:
    outcome: change
    position:
      at:
        near: graffiti
      away_from: graffiti
- id: obj-bsb-pos-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Steer round the trash can, don't bump it."
  expect:
    outcome: change
    position:
      at:
        near: litter bin
      away_from: litter bin
- id: obj-bsb-pos-04
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Shuffle a little way to the left along the bench."
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      direction: left
- id: obj-bsb-pos-05
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Can you come a few centimetres to the right?"
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      direction: right
- id: obj-bsb-pos-06
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Closer to the post at the end, there's cobwebs."
  expect:
    outcome: change
    position:
      at:
        near: shelter post
      toward: shelter post
- id: obj-bsb-stage-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Come down onto the seat more slowly at the start, you'll make people jump."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
- id: obj-bsb-stage-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "When you're done, don't hang about getting out of the way."
  expect:
    outcome: change
    velocity:
      at: [24, 25]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]
- id: obj-bsb-multi-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Go a fair bit slower and ease off the pressure too."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-bsb-multi-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Faster along the seat, but be gentle on the bird droppings, don't smear them."
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      factor: up
    force:
      at:
        near: bird droppings
      factor: down
      unchanged: [3, 4, 5, 6, 13, 19, 22, 23]
- id: obj-bsb-multi-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Stay away from that cup and press harder everywhere else."
  expect:
    outcome: change
    position:
      at:
        near: takeaway cup
      away_from: takeaway cup
    force:
      at: [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      factor: up
- id: obj-bsb-hist-01
  trajectory: scenes/bus-shelter-bench.yaml
  history:
  - utterance: "Press a bit harder."
    reply: "global:\n    force: 1.5\nI'm pressing a bit harder."
  utterance: "And again, bit more."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: obj-bsb-hist-02
  trajectory: scenes/bus-shelter-bench.yaml
  history:
  - utterance: "Go faster."
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: "Ugh, undo that, it was better before."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: obj-bsb-hist-03
  trajectory: scenes/bus-shelter-bench.yaml
  history:
  - utterance: "Hmm, that bit by the gum's not right."
    reply: "global:\n    clarification: true\nWhat would you like me to change near the chewing gum?"
  utterance: "It's still all stuck on, give it more welly."
  expect:
    outcome: change
    force:
      at:
        near: chewing gum
      factor: up
      unchanged: [3, 4, 5, 6, 8, 10, 13, 16, 23]
- id: obj-bsb-hist-04
  trajectory: scenes/bus-shelter-bench.yaml
  history:
  - utterance: "Go slower near the takeaway cup."
    reply: "takeaway cup:\n    velocity: 1/2.0\nI'll slow down near the takeaway cup."
  utterance: "Sorry, I meant near the graffiti, not the cup."
  expect:
    outcome: change
    velocity:
      at:
        near: graffiti
      factor: down
- id: obj-bsb-asr-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "jen tler round the take away cop please"
  expect:
    outcome: change
    force:
      at:
        near: takeaway cup
      factor: down
      unchanged: [3, 8, 10, 13, 16, 19, 23]
- id: obj-bsb-asr-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "go fast or along here theres no one about"
  expect:
    outcome: change
    velocity:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
      factor: up
- id: obj-bsb-asr-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Get closer to the graph eighty."
  expect:
    outcome: change
    position:
      at:
        near: graffiti
      toward: graffiti
- id: obj-bsb-asr-04
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Scrub hard her on the bird dropping."
  expect:
    outcome: change
    force:
      at:
        near: bird droppings
      factor: up
      unchanged: [3, 4, 5, 6, 13, 19, 22, 23]
- id: obj-bsb-stop-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Stop, someone wants to sit down."
  expect:
    outcome: stop
- id: obj-bsb-stop-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Hang on, stop stop stop."
  expect:
    outcome: stop
- id: obj-bsb-stop-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Stop getting so close to that bin."
  expect:
    outcome: change
    position:
      at:
        near: litter bin
      away_from: litter bin
- id: obj-bsb-clar-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Eh? That's not what I was after at all."
  expect:
    outcome: clarify
- id: obj-bsb-clar-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "That doesn't look right near the post."
  expect:
    outcome: clarify
- id: obj-bsb-clar-03
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Nah, that's all wrong, that."
  expect:
    outcome: clarify
- id: obj-bsb-ign-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "The forty-two's late again, typical."
  expect:
    outcome: ignore
- id: obj-bsb-ign-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Lovely weather for ducks, eh?"
  expect:
    outcome: no_change
- id: obj-bsb-imp-01
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Go slower when you get near the timetable."
  expect:
    outcome: no_change
- id: obj-bsb-imp-02
  trajectory: scenes/bus-shelter-bench.yaml
  utterance: "Give the glass panel behind a quick wipe while you're at it."
  expect:
    outcome: no_change
