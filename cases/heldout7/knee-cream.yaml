# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: vel-knee-tooquick-01
  trajectory: scenes/knee-cream.yaml
  utterance: Slow down, you're rubbing it in far too quickly.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.6
- id: vel-knee-littlefaster-02
  trajectory: scenes/knee-cream.yaml
  utterance: You can speed up a little, it's fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-knee-kneecap-03
  trajectory: scenes/knee-cream.yaml
  utterance: Take it slower over my kneecap.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: vel-knee-thigh-04
  trajectory: scenes/knee-cream.yaml
  utterance: Quicker along the top of my thigh, please.
  expect:
    outcome: change
    velocity:
      at:
        near: right thigh
      factor: up
      unchanged:
        near: right knee
- id: vel-knee-percent-05
  trajectory: scenes/knee-cream.yaml
  utterance: Knock the speed down about twenty percent, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.77
      - 0.83
- id: vel-knee-dragging-06
  trajectory: scenes/knee-cream.yaml
  utterance: This is dragging on, could you hurry it along?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-knee-threetimes-07
  trajectory: scenes/knee-cream.yaml
  utterance: Go three times slower than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.3
      - 0.37
- id: vel-knee-eversoslightly-08
  trajectory: scenes/knee-cream.yaml
  utterance: Ever so slightly faster, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.02
      - 1.5
- id: frc-knee-soakin-01
  trajectory: scenes/knee-cream.yaml
  utterance: Rub it in a bit harder, it's not soaking in.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-knee-bruised-02
  trajectory: scenes/knee-cream.yaml
  utterance: Gentler, please, my leg's quite bruised.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-knee-replaced-03
  trajectory: scenes/knee-cream.yaml
  utterance: Go easy on the knee, I had it replaced last year.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: frc-knee-muscle-04
  trajectory: scenes/knee-cream.yaml
  utterance: You can press firmer on the thigh, it's just muscle there.
  expect:
    outcome: change
    force:
      at:
        near: right thigh
      factor: up
      unchanged:
        near: right knee
- id: frc-knee-heavy-05
  trajectory: scenes/knee-cream.yaml
  utterance: Way too heavy-handed, much lighter please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-knee-double-06
  trajectory: scenes/knee-cream.yaml
  utterance: Double the pressure on it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.9
      - 2.1
- id: frc-knee-overall-07
  trajectory: scenes/knee-cream.yaml
  utterance: Less pressure on my leg overall.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-knee-tad-08
  trajectory: scenes/knee-cream.yaml
  utterance: A tad firmer around the knee would be lovely.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: right thigh
- id: pos-knee-hip-01
  trajectory: scenes/knee-cream.yaml
  utterance: Work further up my thigh towards the hip.
  expect:
    outcome: change
    position:
      at:
        near: right thigh
      toward: right hip
- id: pos-knee-kneecap-02
  trajectory: scenes/knee-cream.yaml
  utterance: Keep off my kneecap a bit, it's sensitive.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      away_from: right knee
- id: pos-knee-left-03
  trajectory: scenes/knee-cream.yaml
  utterance: Could you go a touch more to my left with it?
  expect:
    outcome: change
    position:
      at: all
      direction: left
- id: pos-knee-outside-04
  trajectory: scenes/knee-cream.yaml
  utterance: Move a little to the right, you're missing the outside of my leg.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: pos-knee-closer-05
  trajectory: scenes/knee-cream.yaml
  utterance: Come closer in around the knee.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      toward: right knee
- id: pos-knee-shin-06
  trajectory: scenes/knee-cream.yaml
  utterance: Go down a bit lower, towards my shin and ankle.
  expect:
    outcome: change
    position:
      at:
        near: right knee
      toward: right ankle
- id: pos-knee-lift-07
  trajectory: scenes/knee-cream.yaml
  utterance: Lift it a couple of centimetres higher.
  expect:
    outcome: change
    position:
      at: all
      direction: up
- id: pos-knee-backoff-08
  trajectory: scenes/knee-cream.yaml
  utterance: Back off from my thigh a bit, you're too close.
  expect:
    outcome: change
    position:
      at:
        near: right thigh
      away_from: right thigh
- id: stage-knee-comein-01
  trajectory: scenes/knee-cream.yaml
  utterance: Be slower coming in to start with.
  expect:
    outcome: change
    velocity:
      at: &id001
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
      - 9
      - 10
- id: stage-knee-done-02
  trajectory: scenes/knee-cream.yaml
  utterance: Once you're done, you can leave a bit faster.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 9
      - 10
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-knee-overtome-03
  trajectory: scenes/knee-cream.yaml
  utterance: Speed up the bit where you're moving over to me.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
- id: stage-knee-liftoff-04
  trajectory: scenes/knee-cream.yaml
  utterance: Slow right down as you lift off at the end.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: stage-knee-rubbing-05
  trajectory: scenes/knee-cream.yaml
  utterance: The rubbing part itself, could that be slower?
  expect:
    outcome: change
    velocity:
      at:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      factor: down
      unchanged:
      - 1
      - 2
      - 9
      - 10
- id: multi-knee-fastfirm-01
  trajectory: scenes/knee-cream.yaml
  utterance: Faster, and press a bit more firmly too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-knee-kneeslow-02
  trajectory: scenes/knee-cream.yaml
  utterance: Gentler on the knee and slow down overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: multi-knee-hipquick-03
  trajectory: scenes/knee-cream.yaml
  utterance: Go higher up towards my hip, and quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: right thigh
      toward: right hip
- id: multi-knee-easestart-04
  trajectory: scenes/knee-cream.yaml
  utterance: Ease off the pressure and come in slower at the start.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
    force:
      at: all
      factor: down
- id: hist-knee-split-01
  trajectory: scenes/knee-cream.yaml
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: That's too much now, split the difference.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.55
      - 0.9
- id: hist-knee-eventhere-02
  trajectory: scenes/knee-cream.yaml
  history:
  - utterance: Press harder on my thigh.
    reply: "right thigh:\n    force: 2.0\nI'm pressing harder on your thigh."
  utterance: Even more there, it's lovely.
  expect:
    outcome: change
    force:
      at:
        near: right thigh
      factor: up
      unchanged:
        near: right knee
- id: hist-knee-forget-03
  trajectory: scenes/knee-cream.yaml
  history:
  - utterance: Slow down near my knee.
    reply: "right knee:\n    velocity: 1/2.0\nI'm slowing down near your knee."
  utterance: Forget that, go back to the normal speed.
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: up
      unchanged:
        near: right thigh
- id: hist-knee-answer-04
  trajectory: scenes/knee-cream.yaml
  history:
  - utterance: I don't like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're pushing too hard on my knee.
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: hist-knee-otherway-05
  trajectory: scenes/knee-cream.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to your left."
  utterance: No, the other way, sorry.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: asr-knee-slowwere-01
  trajectory: scenes/knee-cream.yaml
  utterance: go slow were on my knee
  expect:
    outcome: change
    velocity:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: asr-knee-thy-02
  trajectory: scenes/knee-cream.yaml
  utterance: press a bit firm or on my thy
  expect:
    outcome: change
    force:
      at:
        near: right thigh
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: right knee
- id: asr-knee-need-03
  trajectory: scenes/knee-cream.yaml
  utterance: less pressure on the need please
  expect:
    outcome: change
    force:
      at:
        near: right knee
      factor: down
      unchanged:
        near: right thigh
- id: asr-knee-weightback-04
  trajectory: scenes/knee-cream.yaml
  utterance: faster on the weight back
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
- id: asr-knee-upwords-05
  trajectory: scenes/knee-cream.yaml
  utterance: move up words my hip
  expect:
    outcome: change
    position:
      at:
        near: right thigh
      toward: right hip
- id: stop-knee-hurts-01
  trajectory: scenes/knee-cream.yaml
  utterance: Stop! That hurts.
  expect:
    outcome: stop
- id: stop-knee-moment-02
  trajectory: scenes/knee-cream.yaml
  utterance: Could you stop for a moment please.
  expect:
    outcome: stop
- id: stop-knee-enoughcream-03
  trajectory: scenes/knee-cream.yaml
  utterance: Right, stop now, I've had enough cream.
  expect:
    outcome: stop
- id: stop-knee-holdon-04
  trajectory: scenes/knee-cream.yaml
  utterance: Hold on, hold on, stop the robot.
  expect:
    outcome: stop
- id: stop-knee-rubbing-05
  trajectory: scenes/knee-cream.yaml
  utterance: Stop rubbing so hard, it's my bad leg.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-knee-dawdling-06
  trajectory: scenes/knee-cream.yaml
  utterance: Stop dawdling on the way in.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
- id: clar-knee-wife-01
  trajectory: scenes/knee-cream.yaml
  utterance: That's not how my wife used to do it.
  expect:
    outcome: clarify
- id: clar-knee-dontknow-02
  trajectory: scenes/knee-cream.yaml
  utterance: Ooh, I'm not sure I like this at all.
  expect:
    outcome: clarify
- id: clar-knee-notright-03
  trajectory: scenes/knee-cream.yaml
  utterance: Something about the knee doesn't feel right.
  expect:
    outcome: clarify
- id: ign-knee-lavender-01
  trajectory: scenes/knee-cream.yaml
  utterance: This cream smells lovely, is it lavender?
  expect:
    outcome: ignore
- id: ign-knee-walking-02
  trajectory: scenes/knee-cream.yaml
  utterance: The doctor said I should be walking more.
  expect:
    outcome: ignore
- id: ign-knee-patient-03
  trajectory: scenes/knee-cream.yaml
  utterance: Thank you dear, you're very patient with me.
  expect:
    outcome: ignore
- id: imp-knee-elbow-01
  trajectory: scenes/knee-cream.yaml
  utterance: Put some cream on my elbow as well.
  expect:
    outcome: no_change
- id: imp-knee-warm-02
  trajectory: scenes/knee-cream.yaml
  utterance: Warm the cream up first, it's freezing.
  expect:
    outcome: no_change
