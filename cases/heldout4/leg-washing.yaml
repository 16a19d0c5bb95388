# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: vel-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: That's a bit slow, you can pick up the pace.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Slow down around my knee, it's a new one.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: vel-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: Go a little faster along my shin.
  expect:
    outcome: change
    velocity:
      at: {near: right shin}
      factor: [1.05, 1.6]
- id: vel-leg-04
  trajectory: scenes/leg-washing.yaml
  utterance: Halve the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: frc-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Go easy on my shin, it bruises easily.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: frc-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: A fair bit firmer, please, I've got dry skin.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.5, 3.0]
- id: frc-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: Less pressure at the ankle.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: frc-leg-04
  trajectory: scenes/leg-washing.yaml
  utterance: You can really scrub my knee, it's the grubbiest bit.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: up
      unchanged: {near: right ankle}
- id: pos-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Come a bit closer to my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right knee
- id: pos-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Keep away from my ankle, it's swollen.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: pos-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: You're not getting right down to my foot.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right foot
- id: stage-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Slow down when you first come toward my leg.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: stage-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Once you're done, pull away a lot faster.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: stage-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: Take it slowly as you lift off at the end.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: multi-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Gentler and slower on the knee.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: multi-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Faster on my shin and a bit harder at the ankle.
  expect:
    outcome: change
    velocity:
      at: {near: right shin}
      factor: up
    force:
      at: {near: right ankle}
      factor: [1.05, 1.6]
      unchanged: {near: right knee}
- id: multi-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: Lighter overall, and don't go so close to my ankle.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: hist-leg-01
  trajectory: scenes/leg-washing.yaml
  history:
  - utterance: Press harder on my knee.
    reply: "right knee:\n    force: 2.0\nI'm pressing harder on your knee."
  utterance: Hmm, a little less than that.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: [0.6, 0.95]
- id: hist-leg-02
  trajectory: scenes/leg-washing.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Oh, forget I said that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: hist-leg-03
  trajectory: scenes/leg-washing.yaml
  history:
  - utterance: Wash my leg a different way.
    reply: "global:\n    clarification: true\nWhat would you like me to change about how I wash your leg?"
  utterance: Just go slower along it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: closer to my uncle
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: asr-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: not so hard on my need
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: asr-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: press harder on my chin
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: up
- id: stop-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Ow! Stop!
  expect: {outcome: stop}
- id: stop-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Right, stop now please, that's plenty.
  expect: {outcome: stop}
- id: stop-leg-03
  trajectory: scenes/leg-washing.yaml
  utterance: Stop dragging it so slowly.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: clar-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: That feels funny on my knee.
  expect: {outcome: clarify}
- id: clar-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: Hmm, I'm not keen on that.
  expect: {outcome: clarify}
- id: ign-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: I used to play football, you know.
  expect: {outcome: ignore}
- id: ign-leg-02
  trajectory: scenes/leg-washing.yaml
  utterance: My physio comes on Tuesdays.
  expect: {outcome: ignore}
- id: imp-leg-01
  trajectory: scenes/leg-washing.yaml
  utterance: Do my left leg after this one.
  expect: {outcome: no_change}
