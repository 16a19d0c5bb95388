# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you slow it down a touch, love?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-02
  trajectory: bathing
  utterance: You're dawdling, get a move on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-03
  trajectory: bathing
  utterance: Go at half the speed you are now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.47
      - 0.53
- id: vel-bath-04
  trajectory: bathing
  utterance: Take it easy round the elbow, no rush there.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: frc-bath-01
  trajectory: bathing
  utterance: Scrub a bit firmer, I'm not made of glass.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-02
  trajectory: bathing
  utterance: Ooh, that's far too rough on my wrist bone.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor:
      - 0.33
      - 0.56
      unchanged:
        near: left elbow
- id: frc-bath-03
  trajectory: bathing
  utterance: Lighter pressure all over, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-bath-01
  trajectory: bathing
  utterance: Keep a bit further away from my wrist, it's tender.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-02
  trajectory: bathing
  utterance: Can you get right in toward the elbow? That's where it's grubby.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: stage-bath-01
  trajectory: bathing
  utterance: When you pull away at the end, go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      - 19
      factor: up
      unchanged:
      - 3
      - 4
      - 15
      - 16
- id: stage-bath-02
  trajectory: bathing
  utterance: Come in slower at the very beginning, you startled me.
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
      - 7
      - 8
- id: multi-bath-01
  trajectory: bathing
  utterance: Faster, and press a little less too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-bath-02
  trajectory: bathing
  utterance: Gentler on the wrist but you can speed up overall.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Bit more than that, I can take it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: No, no, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 2.2
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: It's a bit sore.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: My elbow.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: asr-bath-01
  trajectory: bathing
  utterance: slow her down please it's too fast or
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-02
  trajectory: bathing
  utterance: be more jen tell on my el bow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop! Stop it!
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Please stop now, I need the toilet, sorry.
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Stop right there, that's enough.
  expect:
    outcome: stop
- id: stop-bath-04
  trajectory: bathing
  utterance: Stop rubbing so hard on my wrist.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I'm not too keen on that, pet.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: Something's not quite right about my elbow.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My granddaughter is visiting on Sunday.
  expect:
    outcome: ignore
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you squeeze a drop more soap onto the flannel first?
  expect:
    outcome: no_change
