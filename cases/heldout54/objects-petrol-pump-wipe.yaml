# cases/heldout54: held-back set, never tune on it (see README.md)
cases:
- id: obj-pmp-vel-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Could you slow down a bit? I can't see what you're doing."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-pmp-vel-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "You're dawdling, love. Pick up the pace."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-pmp-vel-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Go about twenty-five percent quicker."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.2, 1.3]
- id: obj-pmp-vel-04
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Take your time going over the card reader, it's fiddly."
  expect:
    outcome: change
    velocity:
      at:
        near: card reader
      factor: down
      unchanged: [3, 4, 5, 6, 7, 22, 23, 24, 25, 26, 27]
- id: obj-pmp-frc-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Ease up on the pressure, that's a painted panel."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pmp-frc-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Give the fuel grade buttons a proper scrub, they're filthy."
  expect:
    outcome: change
    force:
      at:
        near: fuel grade buttons
      factor: up
      unchanged: [3, 4, 13, 17, 18, 22, 26, 27]
- id: obj-pmp-frc-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Only about half that pressure, if you would."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-pmp-pos-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Get in closer round the receipt slot, you're missing the edges."
  expect:
    outcome: change
    position:
      at:
        near: receipt slot
      toward: receipt slot
- id: obj-pmp-pos-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Keep your cloth off the no smoking sticker, it's peeling."
  expect:
    outcome: change
    position:
      at:
        near: no smoking sticker
      away_from: no smoking sticker
- id: obj-pmp-pos-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Not so close to the nozzles, you'll knock one out."
  expect:
    outcome: change
    position:
      at:
        near: nozzle holster
      away_from: nozzle holster
- id: obj-pmp-pos-04
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Everything wants to be a couple of centimetres more to the left."
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]
      direction: left
- id: obj-pmp-pos-05
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "You're a touch low, can you come up a bit?"
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]
      direction: up
- id: obj-pmp-pos-06
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Move your rows over to the right some, you keep missing that side."
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]
      direction: right
- id: obj-pmp-stage-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Don't rush when you're reaching in to start."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]
- id: obj-pmp-stage-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Once you've done the bottom row you can zip back out a bit faster."
  expect:
    outcome: change
    velocity:
      at: [28, 29]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
- id: obj-pmp-multi-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Slower, and a lot gentler overall, this thing's ancient."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-pmp-multi-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Speed up generally, but go softly over the price display, the screen scratches."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: price display
      factor: down
      unchanged: [3, 8, 9, 11, 12, 13, 20, 27]
- id: obj-pmp-multi-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Come a little closer to the keypad and press a bit harder there too."
  expect:
    outcome: change
    position:
      at:
        near: keypad
      toward: keypad
    force:
      at:
        near: keypad
      factor: up
      unchanged: [3, 4, 5, 10, 13, 14, 24, 25]
- id: obj-pmp-hist-01
  trajectory: scenes/petrol-pump-wipe.yaml
  history:
  - utterance: "Go a bit slower."
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Hmm, a tad more than that."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-pmp-hist-02
  trajectory: scenes/petrol-pump-wipe.yaml
  history:
  - utterance: "Stay away from the nozzle holster."
    reply: "nozzle holster:\n    attract: 1/2.0\nI'll keep clear of the nozzle holster."
  utterance: "Actually no, it was better where you had it, put it back."
  expect:
    outcome: change
    position:
      at: [22]
      toward: nozzle holster
- id: obj-pmp-hist-03
  trajectory: scenes/petrol-pump-wipe.yaml
  history:
  - utterance: "Something's not right by the card reader."
    reply: "global:\n    clarification: true\nWhat would you like me to change at the card reader?"
  utterance: "You're practically crawling past it."
  expect:
    outcome: change
    velocity:
      at:
        near: card reader
      factor: up
      unchanged: [3, 4, 5, 6, 7, 22, 23, 24, 25, 26, 27]
- id: obj-pmp-hist-04
  trajectory: scenes/petrol-pump-wipe.yaml
  history:
  - utterance: "Come up a bit."
    reply: "global:\n    shift:\n        up: 0.02\nI'm moving up a little."
  utterance: "Oops, wrong way, I meant lower down the pump."
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27]
      direction: down
- id: obj-pmp-asr-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "be more jen tell with the card ready"
  expect:
    outcome: change
    force:
      at:
        near: card reader
      factor: down
      unchanged: [3, 4, 5, 6, 7, 22, 23, 24, 25, 26, 27]
- id: obj-pmp-asr-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "press hard or on the prize display its greasy"
  expect:
    outcome: change
    force:
      at:
        near: price display
      factor: up
      unchanged: [3, 8, 9, 11, 12, 13, 20, 27]
- id: obj-pmp-asr-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Keep away from the muzzle holster."
  expect:
    outcome: change
    position:
      at:
        near: nozzle holster
      away_from: nozzle holster
- id: obj-pmp-asr-04
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "go a bit quick or past the fuel great buttons"
  expect:
    outcome: change
    velocity:
      at:
        near: fuel grade buttons
      factor: up
      unchanged: [3, 4, 13, 17, 18, 22, 26, 27]
- id: obj-pmp-stop-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Stop! There's a car pulling in."
  expect:
    outcome: stop
- id: obj-pmp-stop-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Right, that's clean enough, please stop now."
  expect:
    outcome: stop
- id: obj-pmp-stop-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Stop dragging it so hard over the keypad, you'll press the buttons."
  expect:
    outcome: change
    force:
      at:
        near: keypad
      factor: down
      unchanged: [3, 4, 5, 10, 13, 14, 24, 25]
- id: obj-pmp-clar-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Hmm. That's not how I'd do it."
  expect:
    outcome: clarify
- id: obj-pmp-clar-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "It looks a bit funny round the receipt slot."
  expect:
    outcome: clarify
- id: obj-pmp-clar-03
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Ooh, I'm not keen on that at all."
  expect:
    outcome: clarify
- id: obj-pmp-ign-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Diesel's gone up again, daylight robbery."
  expect:
    outcome: ignore
- id: obj-pmp-ign-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Is the shop still open, do you know?"
  expect:
    outcome: no_change
- id: obj-pmp-imp-01
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Mind the air and water machine when you go past it."
  expect:
    outcome: no_change
- id: obj-pmp-imp-02
  trajectory: scenes/petrol-pump-wipe.yaml
  utterance: "Can you make the cleaning spray smell less?"
  expect:
    outcome: no_change
