# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: vel-br-faster-wrist
  trajectory: ../scenes/bathing-right.yaml
  utterance: Pick up the pace a little at my wrist.
  expect:
    outcome: change
    velocity:
      at: {near: right wrist}
      factor: [1.05, 1.8]
      unchanged: {near: right elbow}
- id: frc-br-softer
  trajectory: ../scenes/bathing-right.yaml
  utterance: Softer, dear.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-br-away-elbow
  trajectory: ../scenes/bathing-right.yaml
  utterance: Not so close to the elbow.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: stage-br-approach-much-slower
  trajectory: ../scenes/bathing-right.yaml
  utterance: Coming toward me the first time, a good deal slower.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [0.3, 0.65]
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: multi-br-slow-elbow-away
  trajectory: ../scenes/bathing-right.yaml
  utterance: Take it slower and don't get so close to my elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: stop-br-moving
  trajectory: ../scenes/bathing-right.yaml
  utterance: Okay, stop moving.
  expect: {outcome: stop}
- id: clar-br-strange
  trajectory: ../scenes/bathing-right.yaml
  utterance: That feels strange.
  expect: {outcome: clarify}
- id: imp-br-ankle
  trajectory: ../scenes/bathing-right.yaml
  utterance: Slow down by my ankle.
  expect: {outcome: no_change}
