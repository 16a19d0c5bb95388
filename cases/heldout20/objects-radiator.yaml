# cases/heldout20: held-back set, never tune on it (see README.md)
cases:
- id: obj-rad-vel-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Could you slow it down a bit? I'd like to see what you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-rad-vel-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: You're dawdling, love, get a move on.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-rad-vel-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Take it nice and slow going past the wedding photo, it's only propped up.
  expect:
    outcome: change
    velocity:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: telephone}
- id: obj-rad-vel-04
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: You can speed up round the phone, there's hardly any dust there.
  expect:
    outcome: change
    velocity:
      at: {near: telephone}
      factor: up
      unchanged: {near: key bowl}
- id: obj-rad-frc-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: You're pressing far too hard, it's only a bit of dust.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-rad-frc-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Be ever so gentle round the candle, the jar's glass.
  expect:
    outcome: change
    force:
      at: {near: candle}
      factor: down
      unchanged: {near: spider plant}
- id: obj-rad-frc-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Push down a little harder by the key bowl, that's where the grit collects.
  expect:
    outcome: change
    force:
      at: {near: key bowl}
      factor: [1.05, 1.6]
      unchanged: {near: telephone}
- id: obj-rad-pos-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Get in a bit closer to the spider plant, there's soil all round the pot.
  expect:
    outcome: change
    position:
      at: {near: spider plant}
      toward: spider plant
- id: obj-rad-pos-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Keep clear of the candle, I don't want it knocked over.
  expect:
    outcome: change
    position:
      at: {near: candle}
      away_from: candle
- id: obj-rad-pos-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: You're brushing right up against the wedding photo, give it a bit more room.
  expect:
    outcome: change
    position:
      at: {near: wedding photo}
      away_from: wedding photo
- id: obj-rad-pos-04
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Can you go a touch further left?
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-rad-pos-05
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Reach further in towards the wall, the dust's all along the back edge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
      direction: forward
- id: obj-rad-stage-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: You can come in quicker at the start, it's only when you're dusting I want you careful.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 5, 7, 9, 11, 14, 16, 18]
- id: obj-rad-stage-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Once you've finished, back off a bit slower, the coat stand's right behind you.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: [0.6, 0.95]
      unchanged: [5, 7, 9, 14, 16, 18]
- id: obj-rad-stage-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: On your way out, get a shift on, you're blocking the hall.
  expect:
    outcome: change
    velocity:
      at: [21, 22]
      factor: up
      unchanged: [3, 5, 7, 9, 11, 14, 16, 18, 20]
- id: obj-rad-multi-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Slower, and not so heavy-handed either.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-rad-multi-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Bit lighter by the wedding photo, and shift a smidge to the right.
  expect:
    outcome: change
    force:
      at: {near: wedding photo}
      factor: [0.6, 0.95]
      unchanged: {near: candle}
    position: {at: all, direction: right}
- id: obj-rad-multi-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Speed up, and stay further away from the spider plant, the leaves are everywhere.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    position:
      at: {near: spider plant}
      away_from: spider plant
- id: obj-rad-hist-01
  trajectory: scenes/hall-radiator-shelf.yaml
  history:
  - {utterance: Go a bit quicker along the shelf., reply: "global:\n    velocity: 1.5\nI'm going a little\
      \ faster."}
  utterance: A touch more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-rad-hist-02
  trajectory: scenes/hall-radiator-shelf.yaml
  history:
  - {utterance: Keep well away from the candle., reply: "candle:\n    attract: 1/2.0\nI'll keep away from\
      \ the candle."}
  utterance: Actually, put that back how it was.
  expect:
    outcome: change
    position:
      at: {closest: candle, count: 2}
      toward: candle
- id: obj-rad-hist-03
  trajectory: scenes/hall-radiator-shelf.yaml
  history:
  - {utterance: 'Hmm, not sure about that bit by the photo.', reply: "global:\n    clarification: true\n\
      What would you like me to change near the wedding photo?"}
  utterance: Just be softer with it, the glass in the frame is loose.
  expect:
    outcome: change
    force:
      at: {near: wedding photo}
      factor: down
      unchanged: {near: telephone}
- id: obj-rad-hist-04
  trajectory: scenes/hall-radiator-shelf.yaml
  history:
  - {utterance: Slow down by the key bowl., reply: "key bowl:\n    velocity: 1/2.0\nI'll slow down by\
      \ the key bowl."}
  utterance: Sorry, I meant by the telephone, not the bowl.
  expect:
    outcome: change
    velocity:
      at: {near: telephone}
      factor: down
- id: obj-rad-asr-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Slow her down a bit round the keyboard.
  expect:
    outcome: change
    velocity:
      at: {near: key bowl}
      factor: [0.5, 0.95]
      unchanged: {near: telephone}
- id: obj-rad-asr-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Gentle a round the spider plan please.
  expect:
    outcome: change
    force:
      at: {near: spider plant}
      factor: down
      unchanged: {near: key bowl}
- id: obj-rad-asr-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Fast or, you're taking ages over this shelf.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-rad-asr-04
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Keep a way from the tell a phone.
  expect:
    outcome: change
    position:
      at: {near: telephone}
      away_from: telephone
- id: obj-rad-stop-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Stop, stop! The cat's jumped up on the radiator.
  expect: {outcome: stop}
- id: obj-rad-stop-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Please stop now, my son's coming in with the shopping.
  expect: {outcome: stop}
- id: obj-rad-stop-03
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Oh, don't stop on my account, you're doing a grand job of that shelf.
  expect: {outcome: ignore}
- id: obj-rad-stop-04
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Stop rushing round the candle, you'll have it over.
  expect:
    outcome: change
    velocity:
      at: {near: candle}
      factor: down
      unchanged: {near: spider plant}
- id: obj-rad-clar-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Hmm, I don't know about that.
  expect: {outcome: clarify}
- id: obj-rad-clar-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Something's not right round the plant.
  expect: {outcome: clarify}
- id: obj-rad-ign-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: That wedding photo's from nineteen sixty-eight, you know.
  expect: {outcome: ignore}
- id: obj-rad-ign-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Is that the postman at the door?
  expect: {outcome: ignore}
- id: obj-rad-imp-01
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Could you water the spider plant while you're there?
  expect: {outcome: no_change}
- id: obj-rad-imp-02
  trajectory: scenes/hall-radiator-shelf.yaml
  utterance: Do the mirror by the front door after this one.
  expect: {outcome: no_change}
