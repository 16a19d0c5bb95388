# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: vel-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: You could go a touch faster than this.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: It all feels a bit rushed, could you take your time?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Go slower when you're at my ankle.
  expect:
    outcome: change
    velocity:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: frc-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Rub it in a bit more firmly.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Lighter around my knee, it's the arthritic one.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: frc-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: You can press a lot harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Go easier on the pressure, it's a bit much.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Work a bit further up my leg.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      toward: right knee
- id: pos-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Not so close to my knee, it's very sore.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: pos-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: A little bit more to the right, please.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: stage-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Hurry up on the way back, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      factor: up
      unchanged:
        near: right knee
- id: stage-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Come in slowly at the beginning, I'm a bit nervous.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: right ankle
- id: multi-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Lighter on my knee and a little faster overall.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Slow down and shift a little to the left.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    position:
      at: all
      direction: left
- id: hist-leg-01
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Press harder on my ankle.
    reply: "right ankle:\n    force: 2.0\nI'll press harder at your ankle."
  utterance: The other way, I meant lighter.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: hist-leg-02
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: That's a bit much, ease off it a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: asr-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: press softer on my uncle
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: asr-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: go slower round my need
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: stop-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Stop, my leg's cramping up.
  expect:
    outcome: stop
- id: stop-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Please stop the robot.
  expect:
    outcome: stop
- id: clar-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Oh, I don't like that.
  expect:
    outcome: clarify
- id: clar-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: That feels a bit funny on my knee.
  expect:
    outcome: clarify
- id: ign-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: The nurse says my ankle's healing nicely.
  expect:
    outcome: ignore
- id: ign-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Is it Tuesday today or Wednesday?
  expect:
    outcome: no_change
- id: imp-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Can you rub some into my lower back too?
  expect:
    outcome: no_change
