# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: vel-shin-slower-01
  trajectory: scenes/shin-cream.yaml
  utterance: Could you slow down a wee bit, love?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-shin-faster-02
  trajectory: scenes/shin-cream.yaml
  utterance: Come on, get a wriggle on, the kettle's boiling.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-shin-halfspeed-03
  trajectory: scenes/shin-cream.yaml
  utterance: Try going at half that speed for my shin.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.48
      - 0.52
- id: vel-shin-knee-04
  trajectory: scenes/shin-cream.yaml
  utterance: Take it slower over my knee, it's my bad one.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: vel-shin-muchslower-05
  trajectory: scenes/shin-cream.yaml
  utterance: That's far too quick, much much slower please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-shin-firmer-01
  trajectory: scenes/shin-cream.yaml
  utterance: Rub it in a bit more firmly, it's not soaking in.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-shin-gentle-02
  trajectory: scenes/shin-cream.yaml
  utterance: Gently does it, my skin's ever so thin there.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-shin-ankle-03
  trajectory: scenes/shin-cream.yaml
  utterance: Less pressure round the ankle bone.
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: frc-shin-knee-04
  trajectory: scenes/shin-cream.yaml
  utterance: You can press harder on the knee, that's where it aches.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: up
      unchanged:
        near: right ankle
- id: frc-shin-twice-05
  trajectory: scenes/shin-cream.yaml
  utterance: Twice as much pressure, if you would.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: pos-shin-towardknee-01
  trajectory: scenes/shin-cream.yaml
  utterance: Work your way further up towards the knee.
  expect:
    outcome: change
    position:
      at:
        near: right shin
      toward: right knee
- id: pos-shin-awayankle-02
  trajectory: scenes/shin-cream.yaml
  utterance: Don't come so close to my ankle, it's swollen.
  expect:
    outcome: change
    position:
      at:
        near: right ankle
      away_from: right ankle
- id: pos-shin-left-03
  trajectory: scenes/shin-cream.yaml
  utterance: Move over a touch to the left, you're missing the dry bit.
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-shin-right-04
  trajectory: scenes/shin-cream.yaml
  utterance: Bit more to the right, dear.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: pos-shin-closershin-05
  trajectory: scenes/shin-cream.yaml
  utterance: Stay closer on the shin itself.
  expect:
    outcome: change
    position:
      at:
        near: right shin
      toward: right shin
- id: stage-shin-leave-01
  trajectory: scenes/shin-cream.yaml
  utterance: When you're done, go quicker getting away.
  expect:
    outcome: change
    velocity:
      at:
      - 16
      - 17
      - 18
      factor: up
      unchanged: &id001
      - 3
      - 4
      - 5
      - 8
      - 9
      - 10
      - 13
      - 14
      - 15
- id: stage-shin-coming-02
  trajectory: scenes/shin-cream.yaml
  utterance: Come in nice and slow at the start, please.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-shin-approach-03
  trajectory: scenes/shin-cream.yaml
  utterance: You can speed up on the way over to me, just not on the leg.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged: *id001
- id: multi-shin-slowfirm-01
  trajectory: scenes/shin-cream.yaml
  utterance: Slower, and a bit firmer too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-shin-kneeslow-02
  trajectory: scenes/shin-cream.yaml
  utterance: Faster on the shin but go easy on the knee.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: multi-shin-lightquick-03
  trajectory: scenes/shin-cream.yaml
  utterance: Lighter and quicker, like you're just smoothing it over.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor: down
- id: hist-shin-more-01
  trajectory: scenes/shin-cream.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Ooh, a tiny smidgen more than that, dear.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-shin-undo-02
  trajectory: scenes/shin-cream.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Nah, put the speed back the way it was before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-shin-clarans-03
  trajectory: scenes/shin-cream.yaml
  history:
  - utterance: Ooh, my knee doesn't like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your knee?"
  utterance: Less pressure, that's all.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: hist-shin-otherway-04
  trajectory: scenes/shin-cream.yaml
  history:
  - utterance: Change the speed.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Other way, I meant slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-shin-jentle-01
  trajectory: scenes/shin-cream.yaml
  utterance: jen tell on the nee please
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: asr-shin-fastor-02
  trajectory: scenes/shin-cream.yaml
  utterance: could you go a little fast or on my leg
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: asr-shin-ankle-03
  trajectory: scenes/shin-cream.yaml
  utterance: not so hard on the and call
  expect:
    outcome: change
    force:
      at:
        near: right ankle
      factor: down
      unchanged:
        near: right knee
- id: asr-shin-slower-04
  trajectory: scenes/shin-cream.yaml
  utterance: slow her down a bet
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-shin-plain-01
  trajectory: scenes/shin-cream.yaml
  utterance: Stop! Stop the thing!
  expect:
    outcome: stop
- id: stop-shin-hurts-02
  trajectory: scenes/shin-cream.yaml
  utterance: Ow, stop, stop, that stings.
  expect:
    outcome: stop
- id: stop-shin-please-03
  trajectory: scenes/shin-cream.yaml
  utterance: Please stop now, I need to nip to the loo.
  expect:
    outcome: stop
- id: stop-shin-notstop-04
  trajectory: scenes/shin-cream.yaml
  utterance: Stop going so fast, you're making me nervous.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-shin-notstop-05
  trajectory: scenes/shin-cream.yaml
  utterance: Don't stop, that's lovely.
  expect:
    outcome: ignore
- id: stop-shin-notstop-06
  trajectory: scenes/shin-cream.yaml
  utterance: Stop pushing so hard on my knee.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right ankle
- id: clar-shin-odd-01
  trajectory: scenes/shin-cream.yaml
  utterance: Hmm, that isn't quite right on my leg, somehow.
  expect:
    outcome: clarify
- id: clar-shin-knee-02
  trajectory: scenes/shin-cream.yaml
  utterance: Something's off around my knee.
  expect:
    outcome: clarify
- id: clar-shin-funny-03
  trajectory: scenes/shin-cream.yaml
  utterance: Ooh, that feels a bit funny, I don't know.
  expect:
    outcome: clarify
- id: ign-shin-smell-01
  trajectory: scenes/shin-cream.yaml
  utterance: That cream smells like my mother's hand lotion.
  expect:
    outcome: ignore
- id: ign-shin-grandson-02
  trajectory: scenes/shin-cream.yaml
  utterance: My grandson's coming round after school today.
  expect:
    outcome: ignore
- id: ign-shin-weather-03
  trajectory: scenes/shin-cream.yaml
  utterance: Looks like rain again, doesn't it.
  expect:
    outcome: ignore
- id: imp-shin-elbow-01
  trajectory: scenes/shin-cream.yaml
  utterance: Do my elbows while you're at it.
  expect:
    outcome: no_change
- id: imp-shin-warm-02
  trajectory: scenes/shin-cream.yaml
  utterance: Can you warm the cream up first?
  expect:
    outcome: no_change
- id: imp-shin-back-03
  trajectory: scenes/shin-cream.yaml
  utterance: Put a bit on my back as well.
  expect:
    outcome: no_change
