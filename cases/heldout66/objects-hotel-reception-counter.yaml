# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: obj-hrc-vel-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Could you get a wriggle on? Check-in opens in ten minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-hrc-vel-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Whoa, that's far too quick, I can't even see what you're doing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-hrc-vel-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Go about twenty-five percent faster, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.2, 1.3]
- id: obj-hrc-vel-04
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Ease off the speed when you're wiping round the service bell.
  expect:
    outcome: change
    velocity:
      at: {near: service bell}
      factor: down
      unchanged: {near: card machine}
- id: obj-hrc-frc-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: You don't need to scrub it that hard, it's only fingerprints.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: obj-hrc-frc-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Put just a smidge more pressure on, there's a sticky ring from someone's coffee.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-hrc-frc-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Press harder on the bit by the card machine, people lean their sweaty hands there.
  expect:
    outcome: change
    force:
      at: {near: card machine}
      factor: up
      unchanged: {near: service bell}
- id: obj-hrc-pos-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Get a bit closer in to the guest book, you're leaving a dusty strip along it.
  expect:
    outcome: change
    position:
      at: {near: guest book}
      toward: guest book
- id: obj-hrc-pos-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Mind the leaflet stand, it topples over if you so much as breathe on it.
  expect:
    outcome: change
    position:
      at: {near: leaflet stand}
      away_from: leaflet stand
- id: obj-hrc-pos-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Shift everything over to the left a few centimetres.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-hrc-pos-04
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: You keep stopping short of the far side of the counter, go a little further forward.
  expect:
    outcome: change
    position: {at: all, direction: forward}
- id: obj-hrc-pos-05
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Move over to the right a little, you keep missing that end.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-hrc-pos-06
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Stay nearer the mints, there's sugar dust all round that bowl.
  expect:
    outcome: change
    position:
      at: {near: bowl of mints}
      toward: bowl of mints
- id: obj-hrc-stage-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Once you're done and heading back, feel free to whizz.
  expect:
    outcome: change
    velocity:
      at: [24]
      factor: up
      unchanged: &id001 [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23]
- id: obj-hrc-stage-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Come in slower at the beginning, before you touch the counter, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: *id001
- id: obj-hrc-multi-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Slow it down, and you're being a bit heavy-handed with that cloth too.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: obj-hrc-multi-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Keep clear of the card machine, and speed up a little while you're at it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: card machine}
      away_from: card machine
- id: obj-hrc-multi-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Ease up on the pressure by the leaflet stand and shift the whole lot a bit to the left.
  expect:
    outcome: change
    force:
      at: {near: leaflet stand}
      factor: down
      unchanged: {near: service bell}
    position: {at: all, direction: left}
- id: obj-hrc-hist-01
  trajectory: scenes/hotel-reception-counter.yaml
  history:
  - {utterance: 'A little quicker, please.', reply: "global:\n    velocity: 1.4\nI'm going a little faster."}
  utterance: Go on, bit more again, we're running behind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-hrc-hist-02
  trajectory: scenes/hotel-reception-counter.yaml
  history:
  - {utterance: 'Keep away from the service bell, it keeps dinging.', reply: "service bell:\n    attract: 1/2.0\nI'm keeping\
      \ away from the service bell."}
  utterance: Actually, forget that, it was fine where it was.
  expect:
    outcome: change
    position:
      at: {closest: service bell, count: 1}
      toward: service bell
- id: obj-hrc-hist-03
  trajectory: scenes/hotel-reception-counter.yaml
  history:
  - {utterance: Something's not right near the guest book., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change near the guest book?"}
  utterance: You're pressing on it too much, the cover's leather.
  expect:
    outcome: change
    force:
      at: {near: guest book}
      factor: down
      unchanged: {near: service bell}
- id: obj-hrc-hist-04
  trajectory: scenes/hotel-reception-counter.yaml
  history:
  - {utterance: Slow down by the bell., reply: "service bell:\n    velocity: 1/2.0\nI'll slow down near the service bell."}
  utterance: Sorry, no, I meant the card machine, not the bell.
  expect:
    outcome: change
    velocity:
      at: {near: card machine}
      factor: down
      unchanged: {near: pen pot}
- id: obj-hrc-asr-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: could you go fast or past the guessed book
  expect:
    outcome: change
    velocity:
      at: {near: guest book}
      factor: up
      unchanged: {near: bowl of mints}
- id: obj-hrc-asr-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: keep away from the cart machine
  expect:
    outcome: change
    position:
      at: {near: card machine}
      away_from: card machine
- id: obj-hrc-asr-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: a bit more pressure by the bowl of mince it's all sticky
  expect:
    outcome: change
    force:
      at: {near: bowl of mints}
      factor: up
      unchanged: {near: card machine}
- id: obj-hrc-asr-04
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: bit gentle or around the pen pot
  expect:
    outcome: change
    force:
      at: {near: pen pot}
      factor: down
      unchanged: {near: service bell}
- id: obj-hrc-stop-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Stop, stop, there's a guest waiting.
  expect: {outcome: stop}
- id: obj-hrc-stop-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Right, stop now please, the manager wants a word.
  expect: {outcome: stop}
- id: obj-hrc-stop-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Can you stop clipping the pen pot? There's pens everywhere.
  expect:
    outcome: change
    position:
      at: {near: pen pot}
      away_from: pen pot
- id: obj-hrc-clar-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Hmm, no, that's not how we do it here.
  expect: {outcome: clarify}
- id: obj-hrc-clar-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Something about the way you go round the bowl of mints bothers me.
  expect: {outcome: clarify}
- id: obj-hrc-clar-03
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Ooh, I'm not sure I like that, love.
  expect: {outcome: clarify}
- id: obj-hrc-ign-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: We've got a coach party arriving at four, it'll be chaos.
  expect: {outcome: ignore}
- id: obj-hrc-ign-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Honestly, the night porter never wipes anything down.
  expect: {outcome: ignore}
- id: obj-hrc-imp-01
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Go gently round the telephone, it's brand new.
  expect: {outcome: no_change}
- id: obj-hrc-imp-02
  trajectory: scenes/hotel-reception-counter.yaml
  utterance: Keep well away from the orchid, it's the manager's pride and joy.
  expect: {outcome: no_change}
