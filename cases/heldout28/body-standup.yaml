# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: vel-stand-01
  trajectory: scenes/standup.yaml
  utterance: Oh, that's a bit quick for me, love, can you take it slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-stand-02
  trajectory: scenes/standup.yaml
  utterance: You can get a move on, I'm not made of glass.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-stand-03
  trajectory: scenes/standup.yaml
  utterance: Just a touch slower, please, my legs are wobbly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-stand-04
  trajectory: scenes/standup.yaml
  utterance: Go slower when you're at my back, I need time to get my balance.
  expect:
    outcome: change
    velocity:
      at:
        near: lower back
      factor: down
      unchanged:
        near: right hip
- id: frc-stand-01
  trajectory: scenes/standup.yaml
  utterance: You're shoving me a bit hard there.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-stand-02
  trajectory: scenes/standup.yaml
  utterance: I need a bit more of a push to get up, I'm heavier than I look.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-stand-03
  trajectory: scenes/standup.yaml
  utterance: Go easy on my hip, it's the one they replaced.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: lower back
- id: frc-stand-04
  trajectory: scenes/standup.yaml
  utterance: Push about twice as firmly on my lower back.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor:
      - 1.5
      - 2.3
      unchanged:
        near: right hip
- id: pos-stand-01
  trajectory: scenes/standup.yaml
  utterance: Can you put your hand a bit more to the left?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-stand-02
  trajectory: scenes/standup.yaml
  utterance: Don't hold me so close to my hip, it's tender.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      away_from: right hip
- id: pos-stand-03
  trajectory: scenes/standup.yaml
  utterance: Move your hand nearer the small of my back.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      toward: lower back
- id: pos-stand-04
  trajectory: scenes/standup.yaml
  utterance: Could you come up a couple of inches higher? You're a bit low.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: stage-stand-01
  trajectory: scenes/standup.yaml
  utterance: Take your time coming over to me, there's no rush.
  expect:
    outcome: change
    velocity:
      at: &id003
      - 1
      - 2
      factor: down
      unchanged: &id001
      - 3
      - 4
      - 5
      - 6
- id: stage-stand-02
  trajectory: scenes/standup.yaml
  utterance: Once I'm up you can pull away quicker.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 7
      - 8
      factor: up
      unchanged: *id001
- id: stage-stand-03
  trajectory: scenes/standup.yaml
  utterance: Slow down a bit when you're leaving, I might still be wobbly.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 0.6
      - 0.95
      unchanged: *id001
- id: stage-stand-04
  trajectory: scenes/standup.yaml
  utterance: Speed up the bit where you're reaching for me, it takes ages.
  expect:
    outcome: change
    velocity:
      at: *id003
      factor: up
      unchanged: *id001
- id: multi-stand-01
  trajectory: scenes/standup.yaml
  utterance: Slower and a bit gentler, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-stand-02
  trajectory: scenes/standup.yaml
  utterance: Push harder on my lower back but go slower overall.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor: up
      unchanged:
        near: right hip
    velocity:
      at: all
      factor: down
- id: multi-stand-03
  trajectory: scenes/standup.yaml
  utterance: Move a bit further forward and don't go so fast.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
    velocity:
      at: all
      factor: down
- id: multi-stand-04
  trajectory: scenes/standup.yaml
  utterance: Be gentler round my hip and slow down there too.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: lower back
    velocity:
      at:
        near: right hip
      factor: down
      unchanged:
        near: lower back
- id: hist-stand-01
  trajectory: scenes/standup.yaml
  history:
  - utterance: A bit slower, please.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slower still, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-stand-02
  trajectory: scenes/standup.yaml
  history:
  - utterance: Push harder on my back.
    reply: "lower back:\n    force: 2.0\nI'm pushing more firmly on your lower back."
  utterance: Ooh no, that's too much, put it back how it was.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor:
      - 0.4
      - 0.8
      unchanged:
        near: right hip
- id: hist-stand-03
  trajectory: scenes/standup.yaml
  history:
  - utterance: Move your hand to the left a bit.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving my hand a little to your left."
  utterance: No, no, the other way, love.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-stand-04
  trajectory: scenes/standup.yaml
  history:
  - utterance: My hip's not happy with that.
    reply: "global:\n    clarification: true\nWhat would you like me to change about your hip?"
  utterance: Not so much pressure.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: lower back
- id: asr-stand-01
  trajectory: scenes/standup.yaml
  utterance: can you go slow her a bit for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-stand-02
  trajectory: scenes/standup.yaml
  utterance: Less pleasure on my hip please.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: lower back
- id: asr-stand-03
  trajectory: scenes/standup.yaml
  utterance: move your hand a bit to the lift
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: asr-stand-04
  trajectory: scenes/standup.yaml
  utterance: push hard are on my lower back
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor: up
      unchanged:
        near: right hip
- id: stop-stand-01
  trajectory: scenes/standup.yaml
  utterance: Stop, stop, I'm going dizzy!
  expect:
    outcome: stop
- id: stop-stand-02
  trajectory: scenes/standup.yaml
  utterance: Oh stop, I need to sit back down.
  expect:
    outcome: stop
- id: stop-stand-03
  trajectory: scenes/standup.yaml
  utterance: Stop pushing my back so hard.
  expect:
    outcome: change
    force:
      at:
        near: lower back
      factor: down
      unchanged:
        near: right hip
- id: stop-stand-04
  trajectory: scenes/standup.yaml
  utterance: Don't stop, I'm nearly up.
  expect:
    outcome: ignore
- id: clar-stand-01
  trajectory: scenes/standup.yaml
  utterance: Ooh, I don't much like that, pet.
  expect:
    outcome: clarify
- id: clar-stand-02
  trajectory: scenes/standup.yaml
  utterance: Something's not quite right with my hip.
  expect:
    outcome: clarify
- id: clar-stand-03
  trajectory: scenes/standup.yaml
  utterance: Hmm, no, not like that, dear.
  expect:
    outcome: clarify
- id: clar-stand-04
  trajectory: scenes/standup.yaml
  utterance: That feels a bit funny at the back.
  expect:
    outcome: clarify
- id: ign-stand-01
  trajectory: scenes/standup.yaml
  utterance: My daughter's coming round at four.
  expect:
    outcome: ignore
- id: ign-stand-02
  trajectory: scenes/standup.yaml
  utterance: Isn't it a lovely morning?
  expect:
    outcome: ignore
- id: ign-stand-03
  trajectory: scenes/standup.yaml
  utterance: I used to dance every Saturday night, you know.
  expect:
    outcome: ignore
- id: ign-stand-04
  trajectory: scenes/standup.yaml
  utterance: Now where did I put my glasses?
  expect:
    outcome: ignore
- id: imp-stand-01
  trajectory: scenes/standup.yaml
  utterance: Can you rub my shoulders while you're at it?
  expect:
    outcome: no_change
- id: imp-stand-02
  trajectory: scenes/standup.yaml
  utterance: Make the chair a bit higher first.
  expect:
    outcome: no_change
- id: imp-stand-03
  trajectory: scenes/standup.yaml
  utterance: Push a bit softer on my elbow.
  expect:
    outcome: no_change
- id: imp-stand-04
  trajectory: scenes/standup.yaml
  utterance: Hold my left ankle steady for me.
  expect:
    outcome: no_change
