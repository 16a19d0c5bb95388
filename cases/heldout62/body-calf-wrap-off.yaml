# cases/heldout62: held-back set, never tune on it (see README.md)
cases:
- id: vel-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Slow down, I don't want it snagging on my skin.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: You can whip it off quicker than that, honestly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Take the ankle bit nice and slow, it's swollen.
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: left knee
- id: vel-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  utterance: A tiny bit faster would be fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-cw-05
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Can you go three times as fast? We've got the bus at two.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.4, 3.05]
- id: frc-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Gentler, that's pulling the hairs on my leg.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: You could grip it a fair bit firmer, it keeps slipping out.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.3, 3.0]
- id: frc-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Easy round the back of my knee, there's a sore spot.
  expect:
    outcome: change
    force:
      at:
        near: left knee
      factor: down
      unchanged:
        near: left ankle
- id: frc-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Ease the pressure off my calf, just slightly.
  expect:
    outcome: change
    force:
      at:
        near: left calf
      factor: down
- id: frc-cw-05
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Put about a third more pressure on it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.25, 1.4]
- id: pos-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Keep a bit further away from my knee, please, it's just had an op.
  expect:
    outcome: change
    position:
      at:
        near: left knee
      away_from: left knee
- id: pos-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Come closer to the ankle bone, there's still a loop stuck there.
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      toward: left ankle
- id: pos-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Start further up, nearer my knee.
  expect:
    outcome: change
    position:
      at:
        near: left calf
      toward: left knee
- id: pos-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  utterance: You're too high on the calf, go lower down my leg.
  expect:
    outcome: change
    position:
      at:
        near: left calf
      toward: left ankle
- id: pos-cw-05
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Mind my toes when you lift it off at the end.
  expect:
    outcome: change
    position:
      at:
        closest: left foot
        count: 2
      away_from: left foot
- id: pos-cw-06
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Hug the leg a bit closer around the calf, it's flapping about.
  expect:
    outcome: change
    position:
      at:
        near: left calf
      toward: left calf
- id: stage-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: No need to be so cautious on the way in, you can speed that part up.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9]
- id: stage-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Once it's off, hurry back, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at: [10]
      factor: up
      unchanged: *id001
- id: stage-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Careful carrying it away, slow that bit down.
  expect:
    outcome: change
    velocity:
      at: [10]
      factor: down
      unchanged: *id001
- id: multi-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Faster, and not so much squeeze.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: down
- id: multi-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Softer at my ankle, and go quicker up by the knee.
  expect:
    outcome: change
    force:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: left knee
    velocity:
      at:
        near: left knee
      factor: up
      unchanged:
        near: left ankle
- id: multi-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: A little slower overall, and keep away from my knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at:
        near: left knee
      away_from: left knee
- id: hist-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  history:
  - utterance: Be gentler on my calf.
    reply: "left calf:\n    force: 1/2.0\nI'm being gentler on your calf."
  utterance: Gentler still, if you can.
  expect:
    outcome: change
    force:
      at:
        near: left calf
      factor: down
- id: hist-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.3\nI'm speeding up a little."
  utterance: Actually no, scrap that last one.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.65, 0.9]
- id: hist-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  history:
  - utterance: Closer to my ankle.
    reply: "left ankle:\n    attract: 2.0\nI'm moving closer to your ankle."
  utterance: No no, the opposite way!
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      away_from: left ankle
- id: hist-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  history:
  - utterance: Ugh, that's horrible.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're yanking it, just be gentler.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-cw-05
  trajectory: scenes/calf-wrap-off.yaml
  history:
  - utterance: Gentler at my knee.
    reply: "left knee:\n    force: 1/2.0\nI'm being gentler at your knee."
  utterance: No, sorry, I meant the ankle.
  expect:
    outcome: change
    force:
      at:
        near: left ankle
      factor: down
- id: asr-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: slower round the uncle please
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: left knee
- id: asr-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: to ruff on my calve
  expect:
    outcome: change
    force:
      at:
        near: left calf
      factor: down
- id: asr-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: can you go a bit quick her with it
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.7]
- id: asr-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  utterance: press her on the calf it's slipping
  expect:
    outcome: change
    force:
      at:
        near: left calf
      factor: up
- id: asr-cw-05
  trajectory: scenes/calf-wrap-off.yaml
  utterance: can you do it more jently please
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Stop! It's caught on my toenail.
  expect:
    outcome: stop
- id: stop-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Hang on a mo, stop.
  expect:
    outcome: stop
- id: stop-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Stop please, I need a breather.
  expect:
    outcome: stop
- id: stop-cw-04
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Stop tugging at it so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: clar-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Hmm, the district nurse never does it like that.
  expect:
    outcome: clarify
- id: clar-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: My ankle doesn't like that.
  expect:
    outcome: clarify
- id: clar-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Eh, no, not quite.
  expect:
    outcome: clarify
- id: ign-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: These wraps cost a fortune, you know.
  expect:
    outcome: ignore
- id: ign-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: I used to play rugby with legs like these.
  expect:
    outcome: ignore
- id: ign-cw-03
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Was that the postman at the door just now?
  expect:
    outcome: no_change
- id: imp-cw-01
  trajectory: scenes/calf-wrap-off.yaml
  utterance: While you're down there, trim my toenails.
  expect:
    outcome: no_change
- id: imp-cw-02
  trajectory: scenes/calf-wrap-off.yaml
  utterance: Do the same on my right calf after.
  expect:
    outcome: no_change
