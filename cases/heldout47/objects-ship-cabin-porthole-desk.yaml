# cases/heldout47: held-back set, never tune on it (see README.md)
cases:
- id: obj-cab-vel-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Could you get a move on? We dock in twenty minutes.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-cab-vel-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Take it down to about two thirds of the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: obj-cab-vel-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: You can whizz past the logbook quicker, it's hardly dusty.
  expect:
    outcome: change
    velocity:
      at: {near: logbook}
      factor: up
      unchanged: {near: brass clock}
- id: obj-cab-vel-04
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Slow right down around the ship in the bottle, it was my grandad's.
  expect:
    outcome: change
    velocity:
      at: {near: ship in a bottle}
      factor: down
      unchanged: {near: binoculars}
- id: obj-cab-frc-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Put a bit more weight behind it, the desk's all sticky with rum.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-cab-frc-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Lighter on the binoculars, the lenses scratch easily.
  expect:
    outcome: change
    force:
      at: {near: binoculars}
      factor: down
      unchanged: {near: reading lamp}
- id: obj-cab-frc-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Don't press so hard on the porthole glass.
  expect:
    outcome: change
    force:
      at: {near: porthole}
      factor: down
      unchanged: {near: logbook}
- id: obj-cab-pos-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Get in closer to the clock, there's dust right round its base.
  expect:
    outcome: change
    position:
      at: {near: brass clock}
      toward: brass clock
- id: obj-cab-pos-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Don't get so close to the lamp, the bulb's hot.
  expect:
    outcome: change
    position:
      at: {near: reading lamp}
      away_from: reading lamp
- id: obj-cab-pos-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Shuffle a wee bit to the right, would you.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 16, 17, 18, 19]
      direction: right
- id: obj-cab-pos-04
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Higher up on the porthole, the top of the glass is all salty.
  expect:
    outcome: change
    position:
      at: [16, 17, 18, 19]
      direction: up
- id: obj-cab-pos-05
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Keep nearer the front edge of the desk, you're practically on the wall.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
      direction: back
- id: obj-cab-pos-06
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: You're leaving a ring of dust round the binoculars, get in tighter.
  expect:
    outcome: change
    position:
      at: {near: binoculars}
      toward: binoculars
- id: obj-cab-stage-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Once you're done and heading off, feel free to speed up.
  expect:
    outcome: change
    velocity:
      at: [20]
      factor: up
      unchanged: [3, 4, 6, 7, 9, 11, 12, 14, 16, 17, 18, 19]
- id: obj-cab-stage-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Ease in nice and slowly when you first come across to the desk.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 6, 7, 9, 11, 12, 14, 16, 17, 18, 19]
- id: obj-cab-multi-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Faster, but be softer with the glass in the porthole.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: porthole}
      factor: down
      unchanged: {near: logbook}
- id: obj-cab-multi-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Double the speed and halve the pressure, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
    force:
      at: all
      factor: [0.45, 0.55]
- id: obj-cab-multi-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Closer to the logbook, and slow down there too.
  expect:
    outcome: change
    position:
      at: {near: logbook}
      toward: logbook
    velocity:
      at: {near: logbook}
      factor: down
      unchanged: {near: brass clock}
- id: obj-cab-hist-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  history:
  - {utterance: 'Faster, please.', reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Ooh, a touch more than that even.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: obj-cab-hist-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  history:
  - {utterance: Slow down by the clock., reply: "brass clock:\n    velocity: 1/2.0\nI'm slowing down near\
      \ the brass clock."}
  utterance: Sorry, I meant by the lamp, not the clock.
  expect:
    outcome: change
    velocity:
      at: {near: reading lamp}
      factor: down
- id: obj-cab-hist-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  history:
  - {utterance: Something about the binoculars bothers me., reply: "global:\n    clarification: true\n\
      What would you like me to change about the binoculars?"}
  utterance: Just keep your distance from them.
  expect:
    outcome: change
    position:
      at: {near: binoculars}
      away_from: binoculars
- id: obj-cab-hist-04
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  history:
  - {utterance: Press harder on the porthole., reply: "porthole:\n    force: 2.0\nI'm pressing harder\
      \ on the porthole."}
  utterance: Undo that, the glass creaked.
  expect:
    outcome: change
    force:
      at: {near: porthole}
      factor: down
      unchanged: {near: logbook}
- id: obj-cab-asr-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: slow down by the pot hole
  expect:
    outcome: change
    velocity:
      at: {near: porthole}
      factor: down
      unchanged: {near: logbook}
- id: obj-cab-asr-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: be gentler on the reading lamb
  expect:
    outcome: change
    force:
      at: {near: reading lamp}
      factor: down
      unchanged: {near: brass clock}
- id: obj-cab-asr-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: get closer to the brass lock
  expect:
    outcome: change
    position:
      at: {near: brass clock}
      toward: brass clock
- id: obj-cab-asr-04
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: you can go quick her past the bin oculars
  expect:
    outcome: change
    velocity:
      at: {near: binoculars}
      factor: up
      unchanged: {near: reading lamp}
- id: obj-cab-stop-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Stop, stop, there's a wave coming!
  expect: {outcome: stop}
- id: obj-cab-stop-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Please stop for now, the captain's on the tannoy.
  expect: {outcome: stop}
- id: obj-cab-stop-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Stop going anywhere near the ship in a bottle.
  expect:
    outcome: change
    position:
      at: {near: ship in a bottle}
      away_from: ship in a bottle
- id: obj-cab-clar-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Oh dear, that's not quite it.
  expect: {outcome: clarify}
- id: obj-cab-clar-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Hmm, something's funny with the lamp.
  expect: {outcome: clarify}
- id: obj-cab-clar-03
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: I'm not keen on how you're doing that, to be honest.
  expect: {outcome: clarify}
- id: obj-cab-ign-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Is it just me or is the ship rolling a lot tonight?
  expect: {outcome: no_change}
- id: obj-cab-ign-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Fancy a cuppa after this, love?
  expect: {outcome: ignore}
- id: obj-cab-imp-01
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Dust the barometer too while you're at it.
  expect: {outcome: no_change}
- id: obj-cab-imp-02
  trajectory: scenes/ship-cabin-porthole-desk.yaml
  utterance: Slow down near the compass, please.
  expect: {outcome: no_change}
