# cases/heldout66: held-back set, never tune on it (see README.md)
cases:
- id: obj-aql-vel-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Half speed, please, the fish keep darting about.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: obj-aql-vel-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: You can go a fair bit faster than that, they're used to it.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-aql-vel-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Just a tad slower, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: obj-aql-vel-04
  trajectory: scenes/aquarium-lid.yaml
  utterance: Speed up around the light bar, there's nothing delicate there.
  expect:
    outcome: change
    velocity:
      at: {near: light bar}
      factor: up
      unchanged: {near: tub of fish food}
- id: obj-aql-frc-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Press a lot more lightly, that lid's only thin plastic.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: obj-aql-frc-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: You could push down a bit firmer, the limescale's not shifting.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-aql-frc-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Don't lean on the feeding flap so hard, the hinge is a bit loose.
  expect:
    outcome: change
    force:
      at: {near: feeding flap}
      factor: down
      unchanged: {near: light bar}
- id: obj-aql-pos-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Get right up to the air pump, there's dust all round its feet.
  expect:
    outcome: change
    position:
      at: {near: air pump}
      toward: air pump
- id: obj-aql-pos-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: Keep the cloth off the test kit, please, the strips mustn't get damp.
  expect:
    outcome: change
    position:
      at: {near: water test kit}
      away_from: water test kit
- id: obj-aql-pos-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Move everything back towards me a little.
  expect:
    outcome: change
    position: {at: all, direction: back}
- id: obj-aql-pos-04
  trajectory: scenes/aquarium-lid.yaml
  utterance: Shift over to the right a touch, you keep missing that corner.
  expect:
    outcome: change
    position: {at: all, direction: right}
- id: obj-aql-pos-05
  trajectory: scenes/aquarium-lid.yaml
  utterance: Raise the whole thing up a little bit, you're catching the lid clips.
  expect:
    outcome: change
    position: {at: all, direction: up}
- id: obj-aql-pos-06
  trajectory: scenes/aquarium-lid.yaml
  utterance: Not so close to the filter, you'll knock the tubing off.
  expect:
    outcome: change
    position:
      at: {near: filter}
      away_from: filter
- id: obj-aql-stage-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Take your time pulling away afterwards, there's no rush once the wiping's done.
  expect:
    outcome: change
    velocity:
      at: [24]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22]
- id: obj-aql-stage-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: You can come in quicker to begin with, it's only the wiping bit that needs care.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: *id001
- id: obj-aql-multi-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Quicker, and a bit firmer, please.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: all
      factor: [1.05, 1.6]
- id: obj-aql-multi-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: Go slower by the tub of fish food and keep a bit further from it, the lid's not on properly.
  expect:
    outcome: change
    velocity:
      at: {near: tub of fish food}
      factor: down
      unchanged: {near: filter}
    position:
      at: {near: tub of fish food}
      away_from: tub of fish food
- id: obj-aql-multi-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Half the pressure everywhere, and steer a little more to the left.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
    position: {at: all, direction: left}
- id: obj-aql-hist-01
  trajectory: scenes/aquarium-lid.yaml
  history:
  - {utterance: Slow down a bit., reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: More, please, they're all still hiding behind the rocks.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: obj-aql-hist-02
  trajectory: scenes/aquarium-lid.yaml
  history:
  - {utterance: Press harder near the light bar., reply: "light bar:\n    force: 2.0\nI'm pressing harder near the light bar."}
  utterance: Hmm, too much, take it back a little.
  expect:
    outcome: change
    force:
      at: {near: light bar}
      factor: down
      unchanged: {near: tub of fish food}
- id: obj-aql-hist-03
  trajectory: scenes/aquarium-lid.yaml
  history:
  - {utterance: It's doing something funny by the air pump., reply: "global:\n    clarification: true\nWhat would you like\
      \ me to change around the air pump?"}
  utterance: Just keep further away from it.
  expect:
    outcome: change
    position:
      at: {near: air pump}
      away_from: air pump
- id: obj-aql-hist-04
  trajectory: scenes/aquarium-lid.yaml
  history:
  - {utterance: Move a little to the right., reply: "global:\n    shift:\n        right: 0.03\nI'm moving a little to the\
      \ right."}
  utterance: Oops, I meant my other right, sorry.
  expect:
    outcome: change
    position: {at: all, direction: left}
- id: obj-aql-asr-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: can you go fast her over by the light bar
  expect:
    outcome: change
    velocity:
      at: {near: light bar}
      factor: up
      unchanged: {near: tub of fish food}
- id: obj-aql-asr-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: stay back from the top of fish food
  expect:
    outcome: change
    position:
      at: {near: tub of fish food}
      away_from: tub of fish food
- id: obj-aql-asr-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: less presser on the feeding flat please
  expect:
    outcome: change
    force:
      at: {near: feeding flap}
      factor: down
      unchanged: {near: light bar}
- id: obj-aql-asr-04
  trajectory: scenes/aquarium-lid.yaml
  utterance: slower near the water test kid
  expect:
    outcome: change
    velocity:
      at: {near: water test kit}
      factor: down
      unchanged: {near: filter}
- id: obj-aql-stop-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Stop! The cat's up on the cabinet.
  expect: {outcome: stop}
- id: obj-aql-stop-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: That's plenty now, stop please.
  expect: {outcome: stop}
- id: obj-aql-stop-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Can you stop dragging the cloth so slowly? We'll be here all night.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: obj-aql-clar-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Mm, that's not quite it.
  expect: {outcome: clarify}
- id: obj-aql-clar-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: I don't like what you're doing near the light bar.
  expect: {outcome: clarify}
- id: obj-aql-clar-03
  trajectory: scenes/aquarium-lid.yaml
  utterance: Eh, that looks a bit odd from where I'm sitting.
  expect: {outcome: clarify}
- id: obj-aql-ign-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: The little orange one's called Biscuit.
  expect: {outcome: ignore}
- id: obj-aql-ign-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: I need to pick up more dechlorinator from the pet shop tomorrow.
  expect: {outcome: ignore}
- id: obj-aql-imp-01
  trajectory: scenes/aquarium-lid.yaml
  utterance: Be careful round the heater, it's new.
  expect: {outcome: no_change}
- id: obj-aql-imp-02
  trajectory: scenes/aquarium-lid.yaml
  utterance: Could you wipe nearer the castle ornament?
  expect: {outcome: no_change}
