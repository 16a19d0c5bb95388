# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: vel-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: You're drying me like you're in a race, slow it down a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Go a little faster, my hair's dripping down my back.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Go slowly over the back of my neck, the rest is fine.
  expect:
    outcome: change
    velocity:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: left shoulder
- id: frc-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Rub a bit harder with the towel, I'm still damp.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Careful on my left shoulder, it's the one with the arthritis.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: frc-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Lots lighter on my neck please, it's very sensitive.
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor:
      - 0.33
      - 0.56
      unchanged:
        near: right shoulder
- id: frc-neck-04
  trajectory: scenes/neck-drying.yaml
  utterance: Give my right shoulder a firmer rub, it's aching.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: left shoulder
- id: pos-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Move a touch to the left, you're missing a wet patch.
  expect:
    outcome: change
    position:
      at: &id001
      - 3
      - 4
      - 5
      - 9
      - 10
      - 11
      direction: left
- id: pos-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Don't get so close to my neck, it tickles.
  expect:
    outcome: change
    position:
      at:
        near: back of neck
      away_from: back of neck
- id: pos-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Could you get in a bit closer to my right shoulder?
  expect:
    outcome: change
    position:
      at:
        near: right shoulder
      toward: right shoulder
- id: pos-neck-04
  trajectory: scenes/neck-drying.yaml
  utterance: Go a bit further back, you're nearly in my ear.
  expect:
    outcome: change
    position:
      at: *id001
      direction: back
- id: stage-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Come in more slowly before you start, I can't see you behind me.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: When you've finished and are moving away, you can go faster.
  expect:
    outcome: change
    velocity:
      at:
      - 12
      - 13
      - 14
      factor: up
      unchanged: *id001
- id: stage-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Be a bit slower as you pull away at the end.
  expect:
    outcome: change
    velocity:
      at:
      - 12
      - 13
      - 14
      factor:
      - 0.6
      - 0.95
      unchanged: *id001
- id: multi-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Gentler and a bit slower, you'll rub my skin raw.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Harder on the right shoulder, softer on the left one.
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: back of neck
- id: multi-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Quicker please, and stay off my neck a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: back of neck
      away_from: back of neck
- id: hist-neck-01
  trajectory: scenes/neck-drying.yaml
  history:
  - utterance: Softer on my neck.
    reply: "back of neck:\n    force: 1/2.0\nI'm being softer on your neck."
  utterance: And a little bit softer again.
  expect:
    outcome: change
    force:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: left shoulder
- id: hist-neck-02
  trajectory: scenes/neck-drying.yaml
  history:
  - utterance: Softer on my neck.
    reply: "back of neck:\n    force: 1/2.0\nI'm being softer on your neck."
  utterance: No, I meant my shoulders, not my neck.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
- id: hist-neck-03
  trajectory: scenes/neck-drying.yaml
  history:
  - utterance: Faster, please.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Scrap that, it was better before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.4
      - 0.6
- id: asr-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: lighter on my left soldier
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
        near: right shoulder
- id: asr-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: slow down on the back of my neck it's a bit soar
  expect:
    outcome: change
    velocity:
      at:
        near: back of neck
      factor: down
      unchanged:
        near: right shoulder
- id: asr-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: rub harder on the right show there
  expect:
    outcome: change
    force:
      at:
        near: right shoulder
      factor: up
      unchanged:
        near: left shoulder
- id: stop-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Stop, you've caught my hair!
  expect:
    outcome: stop
- id: stop-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Okay that'll do, stop now thank you.
  expect:
    outcome: stop
- id: stop-neck-03
  trajectory: scenes/neck-drying.yaml
  utterance: Please stop a second, I'm going to sneeze.
  expect:
    outcome: stop
- id: stop-neck-04
  trajectory: scenes/neck-drying.yaml
  utterance: Stop going so near my neck, it makes me shiver.
  expect:
    outcome: change
    position:
      at:
        near: back of neck
      away_from: back of neck
- id: clar-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: Hmm, that's a bit funny on my shoulder.
  expect:
    outcome: clarify
- id: clar-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: I don't know, it just feels strange.
  expect:
    outcome: clarify
- id: ign-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: The hairdresser used to do this with a hot towel, you know.
  expect:
    outcome: ignore
- id: ign-neck-02
  trajectory: scenes/neck-drying.yaml
  utterance: Ah, that's nice and warm, lovely.
  expect:
    outcome: no_change
- id: imp-neck-01
  trajectory: scenes/neck-drying.yaml
  utterance: While you're there, dry between my toes.
  expect:
    outcome: no_change
