# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
- id: obj-pew-vel-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Could you take it a bit steadier? It's a very old pew."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-pew-vel-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "You can speed up, the service starts at ten and we've the whole row to do."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-pew-vel-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Half the speed you're going now, you're flicking dust everywhere."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-pew-vel-04
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Slow right down when you get to the candle holder."
  expect:
    outcome: change
    velocity:
      at: {near: "candle holder"}
      factor: down
      unchanged: {near: "service sheets"}
- id: obj-pew-frc-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Lighter touch, love, that varnish is a hundred years old."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-pew-frc-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "That brass plaque's all tarnished, give it a proper rub."
  expect:
    outcome: change
    force:
      at: {near: "brass plaque"}
      factor: up
      unchanged: {near: "service sheets"}
- id: obj-pew-frc-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Just a fraction more pressure all the way along, please."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-pew-pos-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "You're leaving dust round the hymn books, get in closer to them."
  expect:
    outcome: change
    position:
      at: {near: "hymn books"}
      toward: "hymn books"
- id: obj-pew-pos-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Mind those reading glasses, somebody's left them there, keep well clear."
  expect:
    outcome: change
    position:
      at: {near: "reading glasses"}
      away_from: "reading glasses"
- id: obj-pew-pos-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Shift over to your left a little, would you?"
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-pew-pos-04
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Come back towards me a touch, you're right up against the far edge."
  expect:
    outcome: change
    position:
      at: all
      direction: back
- id: obj-pew-pos-05
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "You keep catching the lip of the ledge, go a bit higher."
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: obj-pew-pos-06
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Don't go so near that candle, there's wax all down it."
  expect:
    outcome: change
    position:
      at: {near: "candle holder"}
      away_from: "candle holder"
- id: obj-pew-stage-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Once you've finished and you're heading off, you can go quicker."
  expect:
    outcome: change
    velocity:
      at: [26]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]
- id: obj-pew-stage-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "On your way in, come slower, there's folk sat in the next row."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
- id: obj-pew-multi-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Slower and softer, please, it's not a kitchen table."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: obj-pew-multi-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Ease off on the hymn books but pick up the pace everywhere else."
  expect:
    outcome: change
    force:
      at: {near: "hymn books"}
      factor: down
      unchanged: {near: "reading glasses"}
    velocity:
      at: {near: "candle holder"}
      factor: up
- id: obj-pew-multi-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "A little further forward, and press harder by the brass plaque."
  expect:
    outcome: change
    position:
      at: all
      direction: forward
    force:
      at: {near: "brass plaque"}
      factor: up
      unchanged: {near: "reading glasses"}
- id: obj-pew-hist-01
  trajectory: scenes/pew-book-ledge.yaml
  history:
  - utterance: "Go a bit slower along here."
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Mm, a touch more than that, if you don't mind."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-pew-hist-02
  trajectory: scenes/pew-book-ledge.yaml
  history:
  - utterance: "Keep away from the kneeling cushion."
    reply: "kneeling cushion:\n    attract: 1/2.0\nI'll keep away from the kneeling cushion."
  utterance: "Sorry, wrong one, it's the service sheets I meant."
  expect:
    outcome: change
    position:
      at: {near: "service sheets"}
      away_from: "service sheets"
- id: obj-pew-hist-03
  trajectory: scenes/pew-book-ledge.yaml
  history:
  - utterance: "Shift to the right a bit."
    reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little to the right."
  utterance: "Nope, wrong way, go the other way."
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: obj-pew-hist-04
  trajectory: scenes/pew-book-ledge.yaml
  history:
  - utterance: "That's not right round the candle holder."
    reply: "global:\n    clarification: true\nWhat would you like me to change around the candle holder?"
  utterance: "It's pressing too hard on it, that's all."
  expect:
    outcome: change
    force:
      at: {near: "candle holder"}
      factor: down
      unchanged: {near: "kneeling cushion"}
- id: obj-pew-asr-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "slow her near the him books"
  expect:
    outcome: change
    velocity:
      at: {near: "hymn books"}
      factor: down
      unchanged: {near: "reading glasses"}
- id: obj-pew-asr-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "jen tell on the brass black please"
  expect:
    outcome: change
    force:
      at: {near: "brass plaque"}
      factor: down
      unchanged: {near: "reading glasses"}
- id: obj-pew-asr-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "keep a way from the reading classes"
  expect:
    outcome: change
    position:
      at: {near: "reading glasses"}
      away_from: "reading glasses"
- id: obj-pew-asr-04
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "can you go fast or along the whole of it"
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-pew-stop-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Stop! Stop, the vicar's coming through."
  expect: &id002
    outcome: stop
- id: obj-pew-stop-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Right, please stop for a minute."
  expect: *id002
- id: obj-pew-stop-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "You can stop scrubbing so hard round the candle holder, it's only dust."
  expect:
    outcome: change
    force:
      at: {near: "candle holder"}
      factor: down
      unchanged: {near: "kneeling cushion"}
- id: obj-pew-clar-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Hmm. No, that's not how I'd dust a pew."
  expect: &id003
    outcome: clarify
- id: obj-pew-clar-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Something about the way you're doing the service sheets bothers me."
  expect: *id003
- id: obj-pew-clar-03
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "That looks a bit off to me, if I'm honest."
  expect: *id003
- id: obj-pew-ign-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Mrs Patel always sits in this pew, you know."
  expect:
    outcome: ignore
- id: obj-pew-ign-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Lovely flowers they've put in for the wedding on Saturday."
  expect: &id004
    outcome: no_change
- id: obj-pew-imp-01
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Give the collection plate a polish while you're there."
  expect: *id004
- id: obj-pew-imp-02
  trajectory: scenes/pew-book-ledge.yaml
  utterance: "Slow down near the little wooden cross."
  expect: *id004
