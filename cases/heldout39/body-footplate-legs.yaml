# cases/heldout39: held-back set, never tune on it (see README.md)
cases:
- id: vel-fpl-poor-legs-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Steady on, that's a bit quick for my poor legs.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-fpl-minibus-02
  trajectory: scenes/footplate-legs.yaml
  utterance: You can go quicker than that, we'll miss the minibus at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-fpl-seventy-03
  trajectory: scenes/footplate-legs.yaml
  utterance: Bring the speed down to about seventy percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.66, 0.74]
- id: vel-fpl-painfully-slow-04
  trajectory: scenes/footplate-legs.yaml
  utterance: Honestly, this is painfully slow, go a lot faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-fpl-swollen-ankle-05
  trajectory: scenes/footplate-legs.yaml
  utterance: Take it slower round his left ankle, it's swollen.
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: right ankle
- id: frc-fpl-far-too-tight-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Blimey, you're holding on far too tight.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-fpl-slipping-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Hold on a little more firmly, he feels like he's slipping.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-fpl-ulcer-03
  trajectory: scenes/footplate-legs.yaml
  utterance: Go easy on the right calf, she's got a leg ulcer there.
  expect:
    outcome: change
    force:
      at:
        near: right calf
      factor: down
      unchanged:
        near: left calf
- id: frc-fpl-settle-foot-04
  trajectory: scenes/footplate-legs.yaml
  utterance: Can you push a bit harder when you settle my left foot?
  expect:
    outcome: change
    force:
      at:
        near: left foot
      factor: up
      unchanged:
        near: right foot
- id: frc-fpl-forty-05
  trajectory: scenes/footplate-legs.yaml
  utterance: Cut the force by forty percent.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.56, 0.64]
- id: pos-fpl-tuck-calf-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Tuck in closer to the back of my right calf.
  expect:
    outcome: change
    position:
      at:
        near: right calf
      toward: right calf
- id: pos-fpl-toes-sore-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Not so close to her right foot, her toes are ever so sore.
  expect:
    outcome: change
    position:
      at:
        near: right foot
      away_from: right foot
- id: pos-fpl-nearer-knee-03
  trajectory: scenes/footplate-legs.yaml
  utterance: On my left leg, hold a bit higher up, nearer the knee.
  expect:
    outcome: change
    position:
      at:
        near: left calf
      toward: left knee
- id: pos-fpl-nearer-ankle-04
  trajectory: scenes/footplate-legs.yaml
  utterance: Further down his right leg, you want to be nearer his ankle.
  expect:
    outcome: change
    position:
      at:
        near: right calf
      toward: right ankle
- id: pos-fpl-go-lower-05
  trajectory: scenes/footplate-legs.yaml
  utterance: You're holding too high up on my left leg, go lower.
  expect:
    outcome: change
    position:
      at:
        near: left calf
      toward: left ankle
- id: pos-fpl-balloon-06
  trajectory: scenes/footplate-legs.yaml
  utterance: Keep your hand away from my left ankle, it's swollen up like a balloon.
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      away_from: left ankle
- id: stage-fpl-flinch-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Come in slower at the start, you made me flinch.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6]
- id: stage-fpl-zip-off-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Once my feet are both on, you can zip off quicker.
  expect:
    outcome: change
    velocity:
      at: [13]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: stage-fpl-dawdle-03
  trajectory: scenes/footplate-legs.yaml
  utterance: When you're reaching in towards my legs, don't dawdle so much.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: [3, 4, 5, 6, 9, 10, 11, 12]
- id: multi-fpl-wobbly-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Slow down and hold on a bit more firmly, I feel wobbly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-fpl-faster-ankle-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Faster overall, but gentler on her right ankle.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: left ankle
- id: multi-fpl-halve-quarter-03
  trajectory: scenes/footplate-legs.yaml
  utterance: Halve the speed and drop the force by a quarter.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
    force:
      at: all
      factor: [0.72, 0.78]
- id: multi-fpl-closer-squeeze-04
  trajectory: scenes/footplate-legs.yaml
  utterance: Get closer to my right calf and don't squeeze it so much.
  expect:
    outcome: change
    position:
      at:
        near: right calf
      toward: right calf
    force:
      at:
        near: right calf
      factor: down
- id: hist-fpl-even-slower-01
  trajectory: scenes/footplate-legs.yaml
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm going a bit slower."
  utterance: Even slower, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-fpl-scrap-that-02
  trajectory: scenes/footplate-legs.yaml
  history:
  - utterance: Hold his right calf more firmly.
    reply: "right calf:\n    force: 2.0\nI'm holding his right calf more firmly."
  utterance: Actually, forget that, he was better how you had it.
  expect:
    outcome: change
    force:
      at:
        near: right calf
      factor: down
      unchanged:
        near: left calf
- id: hist-fpl-left-one-03
  trajectory: scenes/footplate-legs.yaml
  history:
  - utterance: Gentler on my right ankle.
    reply: "right ankle:\n    force: 1/2.0\nI'm being gentler on your right ankle."
  utterance: No, my left one, the right's fine.
  expect:
    outcome: change
    force:
      at:
        near: left ankle
      factor: down
- id: hist-fpl-back-of-legs-04
  trajectory: scenes/footplate-legs.yaml
  history:
  - utterance: Ooh, I don't like that.
    reply: "global:\n    clarification: true\nWhat don't you like about it?"
  utterance: You're squeezing the back of my legs too hard.
  expect:
    outcome: change
    force:
      at: [3, 4, 9, 10]
      factor: down
- id: hist-fpl-back-off-05
  trajectory: scenes/footplate-legs.yaml
  history:
  - utterance: Move closer to my left ankle.
    reply: "left ankle:\n    attract: 2.0\nI'm moving closer to your left ankle."
  utterance: That's a bit too close now, back off a little.
  expect:
    outcome: change
    position:
      at:
        near: left ankle
      away_from: left ankle
- id: asr-fpl-cough-01
  trajectory: scenes/footplate-legs.yaml
  utterance: your squeezing my cough to hard
  expect:
    outcome: change
    force:
      at: [3, 4, 9, 10]
      factor: down
- id: asr-fpl-uncle-02
  trajectory: scenes/footplate-legs.yaml
  utterance: slow down near my left uncle
  expect:
    outcome: change
    velocity:
      at:
        near: left ankle
      factor: down
      unchanged:
        near: right ankle
- id: asr-fpl-fast-are-03
  trajectory: scenes/footplate-legs.yaml
  utterance: can you go a bit fast are please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-fpl-right-need-04
  trajectory: scenes/footplate-legs.yaml
  utterance: hold higher up near my right need
  expect:
    outcome: change
    position:
      at:
        near: right calf
      toward: right knee
- id: stop-fpl-caught-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Stop! My foot's caught on the plate.
  expect: &id001
    outcome: stop
- id: stop-fpl-slipper-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Hang on, stop, stop, his slipper's come off.
  expect: *id001
- id: stop-fpl-cramp-03
  trajectory: scenes/footplate-legs.yaml
  utterance: Can you stop for a sec? I've got cramp.
  expect: *id001
- id: stop-fpl-not-ankles-04
  trajectory: scenes/footplate-legs.yaml
  utterance: Stop holding my ankles so tightly.
  expect:
    outcome: change
    force:
      at: [5, 11]
      factor: down
- id: clar-fpl-not-right-01
  trajectory: scenes/footplate-legs.yaml
  utterance: That's not right, is it?
  expect: &id002
    outcome: clarify
- id: clar-fpl-off-left-leg-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Something's off with my left leg.
  expect: *id002
- id: clar-fpl-feels-wrong-03
  trajectory: scenes/footplate-legs.yaml
  utterance: Erm, I don't know, it just feels wrong.
  expect: *id002
- id: ign-fpl-glasses-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Where did I put my reading specs, I wonder?
  expect: &id004
    outcome: no_change
- id: ign-fpl-garden-centre-02
  trajectory: scenes/footplate-legs.yaml
  utterance: We're off to the garden centre after this.
  expect: &id003
    outcome: ignore
- id: ign-fpl-slippers-03
  trajectory: scenes/footplate-legs.yaml
  utterance: These new slippers are lovely and warm.
  expect: *id003
- id: imp-fpl-armrests-01
  trajectory: scenes/footplate-legs.yaml
  utterance: Could you pop my arms on the armrests as well?
  expect: *id004
- id: imp-fpl-lower-footplates-02
  trajectory: scenes/footplate-legs.yaml
  utterance: Can you lower the footplates a notch?
  expect: *id004
