# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you speed it up a little? We'll be here all day at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001 [1.05, 1.6]
- id: vel-bath-02
  trajectory: bathing
  utterance: Slow down, love, you're rushing me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-bath-03
  trajectory: bathing
  utterance: Much quicker than that, please, I'm getting cold.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-bath-04
  trajectory: bathing
  utterance: Take it slower around my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: vel-bath-05
  trajectory: bathing
  utterance: Go about twenty percent faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: frc-bath-01
  trajectory: bathing
  utterance: You're scrubbing a bit hard.
  expect:
    outcome: change
    force:
      at: all
      factor: &id003 [0.6, 0.95]
- id: frc-bath-02
  trajectory: bathing
  utterance: Put some more elbow grease into it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-bath-03
  trajectory: bathing
  utterance: Be gentle on the wrist, it's a bit tender there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: frc-bath-04
  trajectory: bathing
  utterance: Harder at the elbow, the skin's rough there.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: frc-bath-05
  trajectory: bathing
  utterance: Way too much pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: pos-bath-01
  trajectory: bathing
  utterance: Go further up my arm, towards the shoulder.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left shoulder
- id: pos-bath-02
  trajectory: bathing
  utterance: Keep away from my wrist, I've got a cut there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Get right into the crook of my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: pos-bath-04
  trajectory: bathing
  utterance: You're a bit close to my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
- id: pos-bath-05
  trajectory: bathing
  utterance: Come in closer to the wrist bone.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
- id: stage-bath-01
  trajectory: bathing
  utterance: When you're finished, go back a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: *id001
      unchanged: &id002 [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-02
  trajectory: bathing
  utterance: Ease in more slowly at the start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: *id002
- id: stage-bath-03
  trajectory: bathing
  utterance: On your way over to me, could you hurry up a bit?
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: *id001
      unchanged: *id002
- id: multi-bath-01
  trajectory: bathing
  utterance: Could you go slower and a bit more gentle with me?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: *id003
- id: multi-bath-02
  trajectory: bathing
  utterance: Slow down at my wrist and press harder at my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: multi-bath-03
  trajectory: bathing
  utterance: A touch faster, but don't press as hard.
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
    force:
      at: all
      factor: down
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Even faster than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: Press harder on my arm.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: No, that's too much now, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.56]
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Be gentler at my wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: Sorry, I meant the elbow, not the wrist.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
- id: hist-bath-04
  trajectory: bathing
  history:
  - utterance: My elbow feels funny.
    reply: "global:\n    clarification: true\nWhat would you like me to change at your elbow?"
  utterance: You're going over it too quickly.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: asr-bath-01
  trajectory: bathing
  utterance: jen tell on my risk please
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: asr-bath-02
  trajectory: bathing
  utterance: go a bit fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
- id: asr-bath-03
  trajectory: bathing
  utterance: press hard her at the el bow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: stop-bath-01
  trajectory: bathing
  utterance: Oh stop, stop, I've had enough of that!
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Could you stop for a second please?
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Stop rubbing so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-bath-04
  trajectory: bathing
  utterance: I'd like you to stop now.
  expect:
    outcome: stop
- id: clar-bath-01
  trajectory: bathing
  utterance: Ooh, I'm not sure about that.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: Something's not right with my wrist.
  expect:
    outcome: clarify
- id: clar-bath-03
  trajectory: bathing
  utterance: Hmm, no, not like that.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming round later with the shopping.
  expect:
    outcome: ignore
- id: ign-bath-02
  trajectory: bathing
  utterance: Is that the same flannel as last week?
  expect:
    outcome: no_change
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you do my back while you're at it?
  expect:
    outcome: no_change
