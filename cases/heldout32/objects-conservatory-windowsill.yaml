# cases/heldout32: held-back set, never tune on it (see README.md)
cases:
- id: obj-sil-vel-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Ooh, you can go quicker than that, love."
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-sil-vel-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Would you mind slowing right down? I like to watch what you're doing."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.32, 0.6]
- id: obj-sil-vel-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Go slower by the orchid, the flowers bruise ever so easily."
  expect:
    outcome: change
    velocity:
      at: {near: orchid}
      factor: down
      unchanged: {near: cactus}
- id: obj-sil-vel-04
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Twenty per cent quicker, if you can manage it."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: obj-sil-frc-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "You can put a bit more elbow grease into it, the sill's filthy."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.7]
- id: obj-sil-frc-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Gently round the tea lights, they're only sitting in saucers."
  expect:
    outcome: change
    force:
      at: {near: tea lights}
      factor: down
      unchanged: {near: spider plant}
- id: obj-sil-frc-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Halve the pressure on that cloth for me, would you."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-sil-pos-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Go right up close to the cactus, there's soil spilled all round it."
  expect:
    outcome: change
    position:
      at: {near: cactus}
      toward: cactus
- id: obj-sil-pos-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Not so close to the photo frame, it topples over if you so much as breathe on it."
  expect:
    outcome: change
    position:
      at: {near: photo frame}
      away_from: photo frame
- id: obj-sil-pos-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Come a smidge further back towards me, the front edge needs doing too."
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-sil-pos-04
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Move over a tad to the right."
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-sil-pos-05
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Raise the cloth up a little, you're rubbing on the bottoms of the pots."
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-sil-pos-06
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Reach further forward, right in to the glass."
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-sil-stage-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "You came in far too fast at the start there, take that bit much more slowly."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: {near: orchid}
- id: obj-sil-stage-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Once you've done the last bit, you can take the cloth away quicker."
  expect:
    outcome: change
    velocity:
      at: [14, 15]
      factor: up
      unchanged: {near: cactus}
- id: obj-sil-multi-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Softer and a fair bit slower overall."
  expect:
    outcome: change
    force: {at: all, factor: down}
    velocity:
      at: all
      factor: [0.33, 0.75]
- id: obj-sil-multi-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Press harder near the watering can but slow down round the orchid."
  expect:
    outcome: change
    force:
      at: {near: watering can}
      factor: up
      unchanged: {near: orchid}
    velocity:
      at: {near: orchid}
      factor: down
      unchanged: {near: watering can}
- id: obj-sil-multi-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "A bit further forward, and go slower by the tea lights."
  expect:
    outcome: change
    velocity:
      at: {near: tea lights}
      factor: down
      unchanged: {near: spider plant}
    position: {at: all, direction: forward}
- id: obj-sil-hist-01
  trajectory: scenes/conservatory-windowsill.yaml
  history:
  - utterance: "Go faster."
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: "Hmm, undo that, it was better before."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: obj-sil-hist-02
  trajectory: scenes/conservatory-windowsill.yaml
  history:
  - utterance: "Be a bit gentler near the orchid."
    reply: "orchid:\n    force: 1/1.5\nI'll be a bit gentler near the orchid."
  utterance: "Just a touch more of that."
  expect:
    outcome: change
    force:
      at: {near: orchid}
      factor: down
      unchanged: {near: cactus}
- id: obj-sil-hist-03
  trajectory: scenes/conservatory-windowsill.yaml
  history:
  - utterance: "Get closer to the spider plant."
    reply: "spider plant:\n    attract: 2.0\nI'll get closer to the spider plant."
  utterance: "Too close now, back off it a bit."
  expect:
    outcome: change
    position:
      at: {near: spider plant}
      away_from: spider plant
- id: obj-sil-hist-04
  trajectory: scenes/conservatory-windowsill.yaml
  history:
  - utterance: "Ooh, that's not right by the candles."
    reply: "global:\n    clarification: true\nWhat would you like me to change near the tea lights?"
  utterance: "You're going that fast you'll knock them over."
  expect:
    outcome: change
    velocity:
      at: {near: tea lights}
      factor: down
- id: obj-sil-asr-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "slower by the or kid please"
  expect:
    outcome: change
    velocity:
      at: {near: orchid}
      factor: down
      unchanged: {near: watering can}
- id: obj-sil-asr-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "press hard are near the cactus"
  expect:
    outcome: change
    force:
      at: {near: cactus}
      factor: up
      unchanged: {near: photo frame}
- id: obj-sil-asr-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "don't go so near the tea lice"
  expect:
    outcome: change
    position:
      at: {near: tea lights}
      away_from: tea lights
- id: obj-sil-asr-04
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "move to the lift a bit"
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-sil-stop-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Stop, the phone's ringing."
  expect: {outcome: stop}
- id: obj-sil-stop-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Please stop a moment, I want to move the orchid out of the way."
  expect: {outcome: stop}
- id: obj-sil-stop-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Stop bashing into the watering can."
  expect:
    outcome: change
    position:
      at: {near: watering can}
      away_from: watering can
- id: obj-sil-clar-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Ooh, I'm not keen on that, dear."
  expect: {outcome: clarify}
- id: obj-sil-clar-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "The bit round the spider plant feels wrong somehow."
  expect: {outcome: clarify}
- id: obj-sil-clar-03
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Could you do it, I don't know, differently?"
  expect: {outcome: clarify}
- id: obj-sil-ign-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "My sister gave me that orchid for my eightieth."
  expect: {outcome: ignore}
- id: obj-sil-ign-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "The blue tits have been at the feeder all morning."
  expect: {outcome: ignore}
- id: obj-sil-imp-01
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Give the geraniums a wipe round as well."
  expect: {outcome: no_change}
- id: obj-sil-imp-02
  trajectory: scenes/conservatory-windowsill.yaml
  utterance: "Could you open the window a crack while you're over there?"
  expect: {outcome: no_change}
