# cases/heldout28: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Oh... slower, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-bath-touch-02
  trajectory: bathing
  utterance: Right, we're a bit pushed for time, can you speed it up a touch?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-bath-teatime-03
  trajectory: bathing
  utterance: I tell you what, at this rate we'll be here till teatime.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: frc-bath-harder-01
  trajectory: bathing
  utterance: Use more pressure, I can barely feel the cloth.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-bath-elbow-02
  trajectory: bathing
  utterance: Dad's elbow is quite tender, could you go easier on it?
  expect:
    outcome: change
    force:
      at: &id002
        near: left elbow
      factor: down
      unchanged: &id001
        near: left wrist
- id: frc-bath-rough-03
  trajectory: bathing
  utterance: Ooh, that's far too rough.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: pos-bath-elbowend-01
  trajectory: bathing
  utterance: Could you get a bit nearer the elbow end? That's where it's grubby from the garden.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left elbow
- id: pos-bath-cannula-02
  trajectory: bathing
  utterance: Keep clear of my wrist, it's got a cannula in.
  expect:
    outcome: change
    position:
      at: *id001
      away_from: left wrist
- id: pos-bath-reach-03
  trajectory: bathing
  utterance: You're not quite reaching his wrist, bring it in closer.
  expect:
    outcome: change
    position:
      at: *id001
      toward: left wrist
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: Come at me a bit slower, love, it makes me jump.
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
- id: stage-bath-leave-02
  trajectory: bathing
  utterance: When you're finished with her arm you can whizz back quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
      - 3
      - 4
      - 7
      - 8
      - 11
      - 12
      - 15
      - 16
- id: multi-bath-slowfirm-01
  trajectory: bathing
  utterance: Slower, and firmer.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-bath-fall-02
  trajectory: bathing
  utterance: Go a bit slower overall, and be gentle around my wrist, I had a fall on it last winter.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: multi-bath-daughter-03
  trajectory: bathing
  utterance: He says it's too slow and he'd like it a little harder at the elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id002
      factor: up
      unchanged: *id001
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Hmm, a tad more than that, if you can.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.5
      - 0.95
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Actually, no, go back to how you had it, that was nicer.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-bath-answer-03
  trajectory: bathing
  history:
  - utterance: That's not nice.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's scratchy on me elbow.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: hist-bath-meant-04
  trajectory: bathing
  history:
  - utterance: Go gentler at his wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at his wrist."
  utterance: Sorry, no, I meant his elbow, the wrist was fine.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
- id: asr-bath-slowher-01
  trajectory: bathing
  utterance: go slow her on that please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-jentell-02
  trajectory: bathing
  utterance: be more jen tell on the risk
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: asr-bath-fastor-03
  trajectory: bathing
  utterance: a little fast or near the elbow
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 1.05
      - 1.6
      unchanged: *id001
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop. Stop, please.
  expect:
    outcome: stop
- id: stop-bath-notdrag-02
  trajectory: bathing
  utterance: Stop dragging it so hard over my wrist.
  expect:
    outcome: change
    force:
      at: *id001
      factor: down
      unchanged: *id002
- id: stop-bath-notaccount-03
  trajectory: bathing
  utterance: Don't stop on my account, I'm just chattering away.
  expect:
    outcome: ignore
- id: clar-bath-unsure-01
  trajectory: bathing
  utterance: Hmm, I'm not so sure about this, you know.
  expect:
    outcome: clarify
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: Something about my elbow isn't right.
  expect:
    outcome: clarify
- id: ign-bath-wife-01
  trajectory: bathing
  utterance: My late wife used to say I'd never get the garden soil out from under these nails.
  expect:
    outcome: ignore
- id: ign-bath-telly-02
  trajectory: bathing
  utterance: Dad, do you want the telly on after this?
  expect:
    outcome: ignore
- id: imp-bath-feet-01
  trajectory: bathing
  utterance: Could you do my feet as well?
  expect:
    outcome: no_change
