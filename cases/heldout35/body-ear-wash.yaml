# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: vel-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Not so fast behind my ear, I'm ticklish.
  expect:
    outcome: change
    velocity:
      at:
        near: left ear
      factor: down
      unchanged:
      - 8
- id: vel-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Speed it up a bit, the water's going cold.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Goodness, that's much too quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: You can go twice as fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-ear-05
  trajectory: scenes/ear-wash.yaml
  utterance: Dawdle a bit less on my neck.
  expect:
    outcome: change
    velocity:
      at:
        near: neck
      factor: up
- id: frc-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Gentler overall, please, my skin's very thin.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Give it a proper scrub, don't be shy.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Ow, lighter on the shoulder.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
      - 3
      - 4
- id: frc-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: Ease off behind my ear just slightly.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
      unchanged:
      - 8
- id: frc-ear-05
  trajectory: scenes/ear-wash.yaml
  utterance: Put thirty percent more pressure on.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.25
      - 1.35
- id: pos-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Keep clear of the inside of my ear.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: pos-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Tuck in closer to my neck, you're missing a patch.
  expect:
    outcome: change
    position:
      at:
        near: neck
      toward: neck
- id: pos-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Come further down towards my shoulder.
  expect:
    outcome: change
    position:
      at:
        near: neck
      toward: left shoulder
- id: pos-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: Keep off my collar, not so close to the shoulder.
  expect:
    outcome: change
    position:
      at:
        near: left shoulder
      away_from: left shoulder
- id: pos-ear-05
  trajectory: scenes/ear-wash.yaml
  utterance: Hug a bit closer behind the ear.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      toward: left ear
- id: stage-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Come in more slowly, I can't see you coming.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Once you're done you can whizz off quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 9
      - 10
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Ease into it slower at the beginning, as you come over.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: Slow down on your way out, you nearly clipped my glasses.
  expect:
    outcome: change
    velocity:
      at:
      - 9
      - 10
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: multi-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Bit slower and a softer touch, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Quicker on the neck and a bit lighter behind the ear.
  expect:
    outcome: change
    velocity:
      at:
        near: neck
      factor: up
    force:
      at:
        near: left ear
      factor: down
      unchanged:
      - 8
- id: multi-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Further from my ear and a bit more pressure overall.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: Take it at half speed and really scrub the shoulder.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
    force:
      at:
        near: left shoulder
      factor: up
      unchanged:
      - 3
      - 4
- id: hist-ear-01
  trajectory: scenes/ear-wash.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Too much, knock it back halfway.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-ear-02
  trajectory: scenes/ear-wash.yaml
  history:
  - utterance: Press harder on my neck.
    reply: "neck:\n    force: 2.0\nI'm pressing harder on your neck."
  utterance: Harder still, it's lovely.
  expect:
    outcome: change
    force:
      at:
        near: neck
      factor: up
- id: hist-ear-03
  trajectory: scenes/ear-wash.yaml
  history:
  - utterance: Closer to my ear.
    reply: "left ear:\n    attract: 2.0\nI'm moving closer to your ear."
  utterance: Oops, other way.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: hist-ear-04
  trajectory: scenes/ear-wash.yaml
  history:
  - utterance: That's not nice.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're pressing too hard on my shoulder.
  expect:
    outcome: change
    force:
      at:
        near: left shoulder
      factor: down
      unchanged:
      - 3
      - 4
- id: asr-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: softer behind my year
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
      unchanged:
      - 8
- id: asr-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: slow down buy my shoulder
  expect:
    outcome: change
    velocity:
      at:
        near: left shoulder
      factor: down
      unchanged:
      - 3
      - 4
- id: asr-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: go fast or I'm freezing
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: less press sure on my neck
  expect:
    outcome: change
    force:
      at:
        near: neck
      factor: down
- id: asr-ear-05
  trajectory: scenes/ear-wash.yaml
  utterance: a little bit jen tler around the year
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
      unchanged:
      - 8
- id: stop-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Stop, there's soap in my ear!
  expect:
    outcome: stop
- id: stop-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Right, I've had enough of that, stop please.
  expect:
    outcome: stop
- id: stop-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Can you stop? I need to cough.
  expect:
    outcome: stop
- id: stop-ear-04
  trajectory: scenes/ear-wash.yaml
  utterance: Don't stop, that's lovely, just a touch slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: clar-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Ooh, that feels weird on me.
  expect:
    outcome: clarify
- id: clar-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Not sure about that bit by my ear.
  expect:
    outcome: clarify
- id: clar-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Mm, no, not like that, dear.
  expect:
    outcome: clarify
- id: ign-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: My ears always stuck out when I was a boy.
  expect:
    outcome: ignore
- id: ign-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Have you met my cat, Biscuit?
  expect:
    outcome: no_change
- id: ign-ear-03
  trajectory: scenes/ear-wash.yaml
  utterance: Ooh, the radio's playing my song!
  expect:
    outcome: ignore
- id: imp-ear-01
  trajectory: scenes/ear-wash.yaml
  utterance: Do my toes next, will you?
  expect:
    outcome: no_change
- id: imp-ear-02
  trajectory: scenes/ear-wash.yaml
  utterance: Can you make the flannel a bit warmer?
  expect:
    outcome: no_change
