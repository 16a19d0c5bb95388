# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: vel-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Slow down a touch, there's no hurry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: You can rub a lot faster than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Go slower round my knee.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: vel-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Faster over the foot, it tickles.
  expect:
    outcome: change
    velocity:
      at:
        near: right foot
      factor: up
      unchanged:
        near: right knee
- id: vel-leg-05
  trajectory: scenes/leg-lotion.yaml
  utterance: Speed up by about half again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: frc-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Rub it in harder, it's not soaking in.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Softer on my ankle, it's swollen.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: frc-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: You could press a bit more firmly on the knee.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: &id002 [1.05, 1.6]
      unchanged:
        near: right ankle
- id: frc-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Much lighter on the top of my foot.
  expect:
    outcome: change
    force:
      at:
        near: right foot
      factor: &id001 [0.33, 0.56]
      unchanged:
        near: right knee
- id: frc-leg-05
  trajectory: scenes/leg-lotion.yaml
  utterance: That's far too rough on my shin.
  expect:
    outcome: change
    force:
      at: [3, 5, 8, 10]
      factor: *id001
- id: frc-leg-06
  trajectory: scenes/leg-lotion.yaml
  utterance: Ease off the pressure by half.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: pos-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Work further up my leg, toward the knee.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      toward: right knee
- id: pos-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Keep off my ankle, it's really swollen.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      away_from: right ankle
- id: pos-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Get closer in to the kneecap.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      toward: right knee
- id: pos-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: A bit more to the left, you're missing the inside of my shin.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10]
      direction: left
- id: pos-leg-05
  trajectory: scenes/leg-lotion.yaml
  utterance: Don't go so near my foot.
  expect:
    outcome: change
    position:
      at:
        near: right foot
      away_from: right foot
- id: stage-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Come in slower at the beginning, you made me jump.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id003 [3, 4, 5, 8, 9, 10, 13, 14]
- id: stage-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: When you've finished, move off a bit faster.
  expect:
    outcome: change
    velocity:
      at: [16, 17]
      factor: *id002
      unchanged: *id003
- id: stage-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Hurry up getting to me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: *id003
- id: multi-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Slower and harder, really work it in.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Gentler on the ankle and quicker on the foot.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
    velocity:
      at:
        near: right foot
      factor: up
      unchanged:
        near: right knee
- id: multi-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Bit faster overall, and lighter at the knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id002
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: hist-leg-01
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Softer on my ankle.
    reply: "right ankle:\n    force: 1/2.0\nI'll be softer on your ankle."
  utterance: Softer still, it's really tender.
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
  utterance: Hmm, reverse that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.56]
- id: hist-leg-03
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Closer to my knee.
    reply: "right knee:\n    attract: 2.0\nI'll move closer to your knee."
  utterance: No, I meant my ankle.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      toward: right ankle
- id: hist-leg-04
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: My knee doesn't feel right.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your knee?"
  utterance: Too much pressing on it.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: asr-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: soft her on the ankle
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
  utterance: go fast or on my foot
  expect:
    outcome: change
    velocity:
      at:
        near: right foot
      factor: up
      unchanged:
        near: right knee
- id: asr-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: a bit further up the leg to wards the knee
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      toward: right knee
- id: stop-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Okay, that's plenty, stop.
  expect:
    outcome: stop
- id: stop-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Stop a minute, I've got cramp.
  expect:
    outcome: stop
- id: stop-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Stop pushing on my ankle like that.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: stop-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Don't stop, that feels nice.
  expect:
    outcome: ignore
- id: clar-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: That feels a bit funny.
  expect:
    outcome: clarify
- id: clar-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Not sure I like what you're doing to my knee.
  expect:
    outcome: clarify
- id: clar-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Hmm, could you do that some other way?
  expect:
    outcome: clarify
- id: ign-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: My legs have always been dry in the winter.
  expect:
    outcome: ignore
- id: ign-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: The nurse said to do this twice a day.
  expect:
    outcome: ignore
- id: imp-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Do my right hand next.
  expect:
    outcome: no_change
