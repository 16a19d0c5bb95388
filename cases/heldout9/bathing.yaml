# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you speed up a little bit, we haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-bath-02
  trajectory: bathing
  utterance: Whoa, you're going way too fast for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-bath-03
  trajectory: bathing
  utterance: Take it slower when you get round to my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: vel-bath-04
  trajectory: bathing
  utterance: Go about twenty percent quicker, would you.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.15
      - 1.25
- id: frc-bath-01
  trajectory: bathing
  utterance: Scrub a bit harder, it's not really getting me clean.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-02
  trajectory: bathing
  utterance: Much lighter please, my skin's ever so fragile these days.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-bath-03
  trajectory: bathing
  utterance: Could you press just a little firmer on the wrist part?
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: left elbow
- id: frc-bath-04
  trajectory: bathing
  utterance: Could you halve the pressure you're using on my arm?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.47
      - 0.53
- id: pos-bath-01
  trajectory: bathing
  utterance: Go a bit further up my arm with the cloth.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: Keep off my wrist a bit, it's tender where the cannula was.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Come in a bit closer round the elbow, you're missing it.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: stage-bath-01
  trajectory: bathing
  utterance: Slow down when you're coming towards me, it makes me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged:
        near: left wrist
- id: stage-bath-02
  trajectory: bathing
  utterance: On your way back out you can go quicker, that's fine.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
        near: left wrist
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower, and a little gentler as well please.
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
- id: multi-bath-02
  trajectory: bathing
  utterance: You can go faster, but press harder at my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: Could you go a little faster?
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Hmm, a touch more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: Softer on my elbow, please.
    reply: "left elbow:\n    force: 1/2.0\nI'll be gentler at your elbow."
  utterance: No, sorry, I meant my wrist, not the elbow.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Actually, forget that, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.3
      - 1.7
- id: asr-bath-01
  trajectory: bathing
  utterance: can you go a bit slow or on my risk
  expect:
    outcome: change
    velocity:
      at:
        near: left wrist
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: left elbow
- id: asr-bath-02
  trajectory: bathing
  utterance: little more jen tell please
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, stop, that's hurting me.
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Okay love, please stop now.
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Stop pressing so hard on my elbow.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: clar-bath-01
  trajectory: bathing
  utterance: That doesn't feel quite right on my elbow.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming to visit this afternoon, with the grandkids.
  expect:
    outcome: ignore
