# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
- id: vel-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: "Could you slow down a little? It's a sensitive spot."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Goodness, you're whizzing round, steady on."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: Take your time round the stoma itself.
  expect:
    outcome: change
    velocity:
      at: {near: stoma}
      factor: down
      unchanged: [1, 13]
- id: vel-stoma-04
  trajectory: scenes/stoma-skin.yaml
  utterance: "You can speed up, pet, I'm not made of glass."
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-stoma-05
  trajectory: scenes/stoma-skin.yaml
  utterance: "Honestly it could go twice as quick and I'd be fine."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.85, 2.15]
- id: frc-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: Lighter please, the skin round it is really sore today.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Press a tiny bit harder, it's not shifting the sticky residue."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: "That's far too rough for me."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-stoma-04
  trajectory: scenes/stoma-skin.yaml
  utterance: "Could you do it with about half the pressure? The skin's thin there."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-stoma-05
  trajectory: scenes/stoma-skin.yaml
  utterance: "When you're drying it you can pat a bit firmer."
  expect:
    outcome: change
    force:
      at: [9, 10, 11]
      factor: up
      unchanged: [3, 4, 5, 6, 7]
- id: pos-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: "Bit lower down, you're catching above where it needs to be."
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: down
- id: pos-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Could you go a smidge more to my left?"
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: left
- id: pos-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: More over to the right, towards my side.
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: right
- id: pos-stoma-04
  trajectory: scenes/stoma-skin.yaml
  utterance: "You're practically on the stoma, keep back from it a touch."
  expect:
    outcome: change
    position:
      at: {near: stoma}
      away_from: stoma
- id: pos-stoma-05
  trajectory: scenes/stoma-skin.yaml
  utterance: Work a bit closer in round the stoma, the edge of the skin there still has paste on it.
  expect:
    outcome: change
    position:
      at: {near: stoma}
      toward: stoma
- id: pos-stoma-06
  trajectory: scenes/stoma-skin.yaml
  utterance: Go up a bit, nearer my belly button.
  expect:
    outcome: change
    position:
      at: {near: stoma}
      toward: belly button
- id: stage-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: "Come in a bit slower, I don't like it rushing at me."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 9, 10, 11]
- id: stage-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Once you've finished, you can whip away a bit quicker."
  expect:
    outcome: change
    velocity:
      at: [13]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 11]
- id: stage-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: "In between the wiping and the drying there's no need to dawdle."
  expect:
    outcome: change
    velocity:
      at: [8]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 11]
- id: multi-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: Slower and gentler, please, both of them.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: Press less right by the stoma, but you can come in faster.
  expect:
    outcome: change
    force:
      at: {near: stoma}
      factor: down
    velocity:
      at: [2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 11]
- id: multi-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: A little more to the right and a bit firmer.
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: right
    force:
      at: all
      factor: [1.05, 1.6]
- id: hist-stoma-01
  trajectory: scenes/stoma-skin.yaml
  history:
  - utterance: Slow down a touch.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: "Mm, could you go slower again, just a touch more?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-stoma-02
  trajectory: scenes/stoma-skin.yaml
  history:
  - utterance: Bit more to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: Oh no, I meant the opposite way, sorry.
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: right
- id: hist-stoma-03
  trajectory: scenes/stoma-skin.yaml
  history:
  - utterance: "That's not quite right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: "It's pressing on me too much."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-stoma-04
  trajectory: scenes/stoma-skin.yaml
  history:
  - utterance: Gentler on the stoma.
    reply: "stoma:\n    force: 1/2.0\nI'll be gentler around your stoma."
  utterance: Sorry, go back to how it was, it was fine before.
  expect:
    outcome: change
    force:
      at: {near: stoma}
      factor: [1.4, 2.6]
- id: hist-stoma-05
  trajectory: scenes/stoma-skin.yaml
  history:
  - utterance: Come in faster.
    reply: "waypoint 1:\n    velocity: 2.0\nwaypoint 2:\n    velocity: 2.0\nI'll come towards you faster."
  utterance: Do the same when you leave as well.
  expect:
    outcome: change
    velocity:
      at: [13]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 9, 10, 11]
- id: asr-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: slow dine around the stomach please
  expect:
    outcome: change
    velocity:
      at: {near: stoma}
      factor: down
- id: asr-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: could you be a bit jen teller
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: asr-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: fast or please this is taking ages
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-stoma-04
  trajectory: scenes/stoma-skin.yaml
  utterance: a little bit more to the lift
  expect:
    outcome: change
    position:
      at: {near: stoma}
      direction: left
- id: asr-stoma-05
  trajectory: scenes/stoma-skin.yaml
  utterance: can you ease of the pressure
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: "Stop! It's started leaking."
  expect:
    outcome: stop
- id: stop-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Could you stop, please? I feel a bit light-headed."
  expect:
    outcome: stop
- id: stop-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: Oh hang on, stop a sec, I need to sneeze.
  expect:
    outcome: stop
- id: stop-stoma-04
  trajectory: scenes/stoma-skin.yaml
  utterance: Stop dabbing it so hard.
  expect:
    outcome: change
    force:
      at: [9, 10, 11]
      factor: down
- id: clar-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: Hmm, no, that feels all wrong somehow.
  expect:
    outcome: clarify
- id: clar-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Ooh, I'm not keen on that, whatever it is you're doing."
  expect:
    outcome: clarify
- id: clar-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: "Something's a bit off round the stoma."
  expect:
    outcome: clarify
- id: ign-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: My daughter normally helps me with this on a Sunday.
  expect:
    outcome: ignore
- id: ign-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "The stoma nurse said it's looking nice and healthy."
  expect:
    outcome: ignore
- id: ign-stoma-03
  trajectory: scenes/stoma-skin.yaml
  utterance: "Is it meant to rain later, do you know?"
  expect:
    outcome: no_change
- id: imp-stoma-01
  trajectory: scenes/stoma-skin.yaml
  utterance: "Can you change the bag for me while you're there?"
  expect:
    outcome: no_change
- id: imp-stoma-02
  trajectory: scenes/stoma-skin.yaml
  utterance: "Warm those wipes up first, would you, they're freezing."
  expect:
    outcome: no_change
