# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: leg-vel-01
  trajectory: scenes/leg-washing.yaml
  utterance: That's a bit slow, you can pick up the pace.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: leg-vel-02
  trajectory: scenes/leg-washing.yaml
  utterance: Slow down around my knee, it's a new one.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: leg-vel-03
  trajectory: scenes/leg-washing.yaml
  utterance: Go a little faster along my shin.
  expect:
    outcome: change
    velocity:
      at: {near: right shin}
      factor: [1.05, 1.6]
- id: leg-vel-04
  trajectory: scenes/leg-washing.yaml
  utterance: Halve the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: leg-frc-01
  trajectory: scenes/leg-washing.yaml
  utterance: Go easy on my shin, it bruises easily.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: leg-frc-02
  trajectory: scenes/leg-washing.yaml
  utterance: A fair bit firmer, please, I've got dry skin.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.5, 3.0]
- id: leg-frc-03
  trajectory: scenes/leg-washing.yaml
  utterance: Less pressure at the ankle.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: leg-frc-04
  trajectory: scenes/leg-washing.yaml
  utterance: You can really scrub my knee, it's the grubbiest bit.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: up
      unchanged: {near: right ankle}
- id: leg-pos-01
  trajectory: scenes/leg-washing.yaml
  utterance: Come a bit closer to my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      toward: right knee
- id: leg-pos-02
  trajectory: scenes/leg-washing.yaml
  utterance: Keep away from my ankle, it's swollen.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: leg-pos-03
  trajectory: scenes/leg-washing.yaml
  utterance: You're not getting right down to my foot.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right foot
- id: leg-stage-01
  trajectory: scenes/leg-washing.yaml
  utterance: Slow down when you first come toward my leg.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: leg-stage-02
  trajectory: scenes/leg-washing.yaml
  utterance: Once you're done, pull away a lot faster.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: leg-stage-03
  trajectory: scenes/leg-washing.yaml
  utterance: Take it slowly as you lift off at the end.
  expect:
    outcome: change
    velocity:
      at: [12, 13]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: leg-multi-01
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
- id: leg-multi-02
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
- id: leg-multi-03
  trajectory: scenes/leg-washing.yaml
  utterance: Lighter overall, and don't go so close to my ankle.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: leg-hist-01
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
- id: leg-hist-02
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
- id: leg-hist-03
  trajectory: scenes/leg-washing.yaml
  history:
  - utterance: Wash my leg a different way.
    reply: "global:\n    clarification: true\nWhat would you like me to change about how I wash your leg?"
  utterance: Just go slower along it.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: leg-asr-01
  trajectory: scenes/leg-washing.yaml
  utterance: closer to my uncle
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: leg-asr-02
  trajectory: scenes/leg-washing.yaml
  utterance: not so hard on my need
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: leg-asr-03
  trajectory: scenes/leg-washing.yaml
  utterance: press harder on my chin
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: up
- id: leg-stop-01
  trajectory: scenes/leg-washing.yaml
  utterance: Ow! Stop!
  expect: {outcome: stop}
- id: leg-stop-02
  trajectory: scenes/leg-washing.yaml
  utterance: Right, stop now please, that's plenty.
  expect: {outcome: stop}
- id: leg-stop-03
  trajectory: scenes/leg-washing.yaml
  utterance: Stop dragging it so slowly.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: leg-clar-01
  trajectory: scenes/leg-washing.yaml
  utterance: That feels funny on my knee.
  expect: {outcome: clarify}
- id: leg-clar-02
  trajectory: scenes/leg-washing.yaml
  utterance: Hmm, I'm not keen on that.
  expect: {outcome: clarify}
- id: leg-ign-01
  trajectory: scenes/leg-washing.yaml
  utterance: I used to play football, you know.
  expect: {outcome: ignore}
- id: leg-ign-02
  trajectory: scenes/leg-washing.yaml
  utterance: My physio comes on Tuesdays.
  expect: {outcome: ignore}
- id: leg-imp-01
  trajectory: scenes/leg-washing.yaml
  utterance: Do my left leg after this one.
  expect: {outcome: no_change}
