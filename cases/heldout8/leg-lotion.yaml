# cases/heldout8: held-back set, never tune on it (see README.md)
cases:
- id: vel-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: You're rushing through it, slow down and let it soak in.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Just a fraction quicker on the strokes, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id002 [1.05, 1.6]
- id: vel-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Take it nice and slow over my knee, it's the one that was operated on.
  expect:
    outcome: change
    velocity:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: vel-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Heavens, this is taking forever, go loads faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: frc-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Rub it in a bit firmer, it's just sitting on the skin.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: My ankle's quite swollen, so barely any pressure there please.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: [0.2, 0.56]
      unchanged: {near: right knee}
- id: frc-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: A bit less heavy-handed on the shin bone, it's right under the skin there.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
- id: frc-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Push about twenty percent harder, that'd be just right.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.15, 1.25]
- id: pos-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: You're creeping up onto my kneecap, stay further away from it.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Get a bit nearer the ankle bone, it's dry as anything round there.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right ankle
- id: pos-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Shift over to my left a little, you're going down the side of my leg.
  expect:
    outcome: change
    position:
      at: &id001 [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: pos-leg-04
  trajectory: scenes/leg-lotion.yaml
  utterance: Move over to the right a touch, you're catching my other leg.
  expect:
    outcome: change
    position:
      at: *id001
      direction: right
- id: stage-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Come in more slowly at the beginning, it makes me jump when you swoop in.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: {near: right knee}
- id: stage-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: After the last stroke you can zip off out of the way faster.
  expect:
    outcome: change
    velocity:
      at: [17, 18]
      factor: up
      unchanged: {near: right ankle}
- id: multi-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Slower and firmer, really work it in.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: up}
- id: multi-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: Lighter on the ankle, and keep off my kneecap.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
    position:
      at: {near: right knee}
      away_from: right knee
- id: multi-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: A little faster overall, and much more pressure on the knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id002
    force:
      at: {near: right knee}
      factor: [1.8, 3.0]
      unchanged: {near: right ankle}
- id: hist-leg-01
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: That's too much now, bring it down a notch.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: hist-leg-02
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: Change the speed a little.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: No, the other way, I wanted it slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.15, 0.6]
- id: hist-leg-03
  trajectory: scenes/leg-lotion.yaml
  history:
  - utterance: My knee isn't happy with that.
    reply: "global:\n    clarification: true\nWhat would you like me to change about your knee?"
  utterance: Too hard, that's what's wrong.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right ankle}
- id: asr-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: be a bit gentler around my uncle
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: {near: right knee}
- id: asr-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: press hard or on the shin its not going in
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: up
- id: stop-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Stop, I've got a cramp in my calf!
  expect: {outcome: stop}
- id: stop-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: That's plenty of cream now, please stop.
  expect: {outcome: stop}
- id: stop-leg-03
  trajectory: scenes/leg-lotion.yaml
  utterance: Please stop going so close to my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: clar-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: Ooh, I'm not so sure about this one, love.
  expect: {outcome: clarify}
- id: clar-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: My ankle feels a bit peculiar now.
  expect: {outcome: clarify}
- id: ign-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: This cream smells of coconut, doesn't it?
  expect: {outcome: ignore}
- id: ign-leg-02
  trajectory: scenes/leg-lotion.yaml
  utterance: I used to walk the dog for miles on these legs, you know.
  expect: {outcome: ignore}
- id: imp-leg-01
  trajectory: scenes/leg-lotion.yaml
  utterance: While you're down there could you do my left foot as well?
  expect: {outcome: no_change}
