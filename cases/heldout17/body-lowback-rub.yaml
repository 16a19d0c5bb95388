# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: vel-lbr-slower-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Slower, dear, there's no rush.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-lbr-faster-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Pick up the pace a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-lbr-twice-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Go twice as quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-lbr-hip-04
  trajectory: scenes/lowback-rub.yaml
  utterance: Move slower over my left hip.
  expect:
    outcome: change
    velocity:
      at:
        near: left hip
      factor: down
      unchanged:
        near: right hip
- id: vel-lbr-snail-05
  trajectory: scenes/lowback-rub.yaml
  utterance: It's like a snail, honestly, much faster.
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
      - 9
      factor:
      - 1.8
      - 3.0
- id: frc-lbr-firm-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Really lean into it, I can take it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-lbr-soft-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Gentler, please, it's a bit raw.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-lbr-rhip-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Go easy on the right hip, I had it replaced.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: left hip
- id: frc-lbr-lhip-04
  trajectory: scenes/lowback-rub.yaml
  utterance: More pressure on my left hip.
  expect:
    outcome: change
    force:
      at:
        near: left hip
      factor: up
      unchanged:
        near: right hip
- id: frc-lbr-pct-05
  trajectory: scenes/lowback-rub.yaml
  utterance: Take twenty percent off the pressure.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.77
      - 0.83
- id: pos-lbr-higher-01
  trajectory: scenes/lowback-rub.yaml
  utterance: A little higher, please.
  expect:
    outcome: change
    position:
      at:
        near: lower back
      direction: up
- id: pos-lbr-left-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Bit more to the left.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      direction: left
- id: pos-lbr-away-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Keep off my right hip, would you.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      away_from: right hip
- id: pos-lbr-lower-04
  trajectory: scenes/lowback-rub.yaml
  utterance: Lower down, nearer the bottom of my back.
  expect:
    outcome: change
    position:
      at:
        near: lower back
      direction: down
- id: stage-lbr-in-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Slow down as you come towards me.
  expect:
    outcome: change
    velocity:
      at: &id001
      - 1
      - 2
      factor: down
      unchanged:
        near: lower back
- id: stage-lbr-out-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Leave a bit quicker once you've finished.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 10
      - 11
      factor:
      - 1.05
      - 1.6
- id: stage-lbr-in-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Speed up getting to me, it takes ages.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged:
        near: lower back
- id: stage-lbr-out-04
  trajectory: scenes/lowback-rub.yaml
  utterance: Don't rush off after, take it slow on the way back.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged:
        near: lower back
- id: multi-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Harder but slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Softer on the left hip and a touch faster everywhere.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: left hip
      factor: down
      unchanged:
        near: right hip
- id: multi-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Firmer on the right hip, lighter on the left.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: up
- id: multi-lbr-04
  trajectory: scenes/lowback-rub.yaml
  utterance: Go gentler and move it up a bit.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at:
        near: lower back
      direction: up
- id: hist-lbr-more-01
  trajectory: scenes/lowback-rub.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.3\nI'm slowing down a little."
  utterance: Even slower than that, if you can manage it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-lbr-undo-02
  trajectory: scenes/lowback-rub.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Actually, forget that, go back to before.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-lbr-answer-03
  trajectory: scenes/lowback-rub.yaml
  history:
  - utterance: That's not great.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: The right hip, it's too rough there.
  expect:
    outcome: change
    force:
      at:
        near: right hip
      factor: down
      unchanged:
        near: left hip
- id: hist-lbr-other-04
  trajectory: scenes/lowback-rub.yaml
  history:
  - utterance: A bit to the left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to the left."
  utterance: No, the other way, my other side.
  expect:
    outcome: change
    position:
      at:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      direction: right
- id: asr-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: jen tellah please
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: a little slow her on the lower bag
  expect:
    outcome: change
    velocity:
      at:
        near: lower back
      factor:
      - 0.6
      - 0.95
- id: asr-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: press hard or
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-lbr-04
  trajectory: scenes/lowback-rub.yaml
  utterance: move faster on the write hip
  expect:
    outcome: change
    velocity:
      at:
        near: right hip
      factor: up
      unchanged:
        near: left hip
- id: stop-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Stop! Stop rubbing!
  expect:
    outcome: stop
- id: stop-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Oh, please stop, I need the loo.
  expect:
    outcome: stop
- id: stop-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Right, that's enough for today, stop please.
  expect:
    outcome: stop
- id: stop-lbr-not-04
  trajectory: scenes/lowback-rub.yaml
  utterance: Stop going so close to my right hip.
  expect:
    outcome: change
    position:
      at:
        near: right hip
      away_from: right hip
- id: stop-lbr-not-05
  trajectory: scenes/lowback-rub.yaml
  utterance: The ache's stopped already, you're a marvel.
  expect:
    outcome: ignore
- id: clar-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Hmm, that's a bit odd.
  expect:
    outcome: clarify
- id: clar-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: My left hip doesn't feel right with that.
  expect:
    outcome: clarify
- id: clar-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Can you do it differently on my back?
  expect:
    outcome: clarify
- id: ign-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: I used to play bowls every Sunday.
  expect:
    outcome: ignore
- id: ign-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Is the kettle on, Margaret?
  expect:
    outcome: ignore
- id: ign-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Lovely weather for it.
  expect:
    outcome: ignore
- id: imp-lbr-01
  trajectory: scenes/lowback-rub.yaml
  utterance: Can you put some heat on it?
  expect:
    outcome: no_change
- id: imp-lbr-02
  trajectory: scenes/lowback-rub.yaml
  utterance: Do my feet after this.
  expect:
    outcome: no_change
- id: imp-lbr-03
  trajectory: scenes/lowback-rub.yaml
  utterance: Use the other cream, the minty one.
  expect:
    outcome: no_change
