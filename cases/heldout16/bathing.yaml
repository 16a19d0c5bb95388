# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Could you slow down a touch, love? It's a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: You can get a move on, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-wrist-03
  trajectory: bathing
  utterance: Much slower down by my wrist, please.
  expect:
    outcome: change
    velocity:
      at: &id002
        near: left wrist
      factor:
      - 0.33
      - 0.56
      unchanged: &id001
        near: left elbow
- id: vel-bath-elbow-04
  trajectory: bathing
  utterance: Go a wee bit quicker round the elbow.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor:
      - 1.05
      - 1.6
      unchanged: *id002
- id: frc-bath-lighter-01
  trajectory: bathing
  utterance: Ooh, that's rough. Lighter, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-bath-harder-02
  trajectory: bathing
  utterance: Give it a proper scrub, harder than that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-bath-elbow-03
  trajectory: bathing
  utterance: Ease off the pressure on my elbow, it's my arthritis.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: frc-bath-percent-04
  trajectory: bathing
  utterance: Press about twenty percent harder.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.15
      - 1.25
- id: pos-bath-away-01
  trajectory: bathing
  utterance: Don't get so close to my wrist, would you?
  expect:
    outcome: change
    position:
      at: *id002
      away_from: left wrist
- id: pos-bath-up-02
  trajectory: bathing
  utterance: Can you work further up my arm?
  expect:
    outcome: change
    position:
      at: *id002
      toward: left elbow
- id: pos-bath-toward-03
  trajectory: bathing
  utterance: Get right in near the elbow, it never gets washed properly.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: stage-bath-back-01
  trajectory: bathing
  utterance: Speed up on the way back, there's no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      - 19
      factor: up
      unchanged: &id003
      - 3
      - 4
      - 7
      - 8
      - 11
      - 12
      - 15
      - 16
- id: stage-bath-approach-02
  trajectory: bathing
  utterance: Come in slower when you're reaching towards me at the start.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id003
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower and a lot gentler, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: multi-bath-02
  trajectory: bathing
  utterance: Go quicker overall, but softer at the elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Slower, please.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Could you go slower again? Still a bit quick.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Oops, no, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.4
      - 0.6
- id: hist-bath-meant-03
  trajectory: bathing
  history:
  - utterance: Gentler on my wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: Oh, not the wrist, I meant up at the elbow.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
- id: hist-bath-answer-04
  trajectory: bathing
  history:
  - utterance: Something's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed, it's too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-01
  trajectory: bathing
  utterance: jen tell on the risk please
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: asr-bath-02
  trajectory: bathing
  utterance: could you go slow or
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-03
  trajectory: bathing
  utterance: press hard or on my el bow
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
      unchanged: *id002
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, please, that'll do.
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Can you stop now, I need to go to the toilet.
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Whoa, whoa, stop it.
  expect:
    outcome: stop
- id: stop-bath-not-04
  trajectory: bathing
  utterance: Stop scrubbing me so hard, my skin's going red.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-bath-not-05
  trajectory: bathing
  utterance: Keep going, don't stop yet, that's nice.
  expect:
    outcome: no_change
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I'm not sure about that.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: Something feels funny around my elbow.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming at four, did they tell you?
  expect:
    outcome: ignore
- id: imp-bath-01
  trajectory: bathing
  utterance: The flannel's gone cold, can you warm it up?
  expect:
    outcome: no_change
- id: imp-bath-02
  trajectory: bathing
  utterance: Do my knee next, would you?
  expect:
    outcome: no_change
