# cases/heldout14: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-third-slower-01
  trajectory: bathing
  utterance: Could you go about a third slower than you are now?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.72
- id: vel-bath-dawdle-02
  trajectory: bathing
  utterance: Goodness, you're dawdling, get a move on.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: frc-bath-elbowgrease-01
  trajectory: bathing
  utterance: Put a bit more elbow grease into it, would you?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.7
  note: 'idiom: harder overall, not the elbow'
- id: frc-bath-wrist-sore-02
  trajectory: bathing
  utterance: Lighter on the wrist, it's a bit sore there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: frc-bath-twice-03
  trajectory: bathing
  utterance: Press about twice as hard as that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.85
      - 2.15
- id: pos-bath-shoulder-01
  trajectory: bathing
  utterance: Could you wipe further up, towards my shoulder?
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left shoulder
- id: pos-bath-graze-02
  trajectory: bathing
  utterance: Don't come so close to my wrist, there's a graze on it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: stage-bath-approach-01
  trajectory: bathing
  utterance: Take it slower while you're coming in at the start.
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
      - 18
      - 19
- id: stage-bath-leave-02
  trajectory: bathing
  utterance: Once you've finished washing, you can speed up on the way out.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
- id: multi-bath-slow-firm-01
  trajectory: bathing
  utterance: Slow down a touch and press a little bit harder.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: multi-bath-quick-elbow-02
  trajectory: bathing
  utterance: Go quicker overall, but be softer when you get to my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: hist-bath-less-01
  trajectory: bathing
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Hmm, a touch less than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-bath-meant-elbow-02
  trajectory: bathing
  history:
  - utterance: Slow down near my wrist.
    reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down near your wrist."
  utterance: No, sorry, I meant near my elbow.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
- id: hist-bath-clarify-03
  trajectory: bathing
  history:
  - utterance: That's not very pleasant.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You're rubbing much too hard.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: asr-bath-risk-01
  trajectory: bathing
  utterance: go slow or around my risk please
  expect:
    outcome: change
    velocity:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
  note: 'ASR: slower, wrist'
- id: asr-bath-elbows-02
  trajectory: bathing
  utterance: press soft her on my elbows
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
  note: 'ASR: softer, elbow'
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop, the cloth's slipping.
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Hang on, stop, stop.
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Please stop now, I've had enough.
  expect:
    outcome: stop
- id: stop-bath-notstop-04
  trajectory: bathing
  utterance: Stop scrubbing away so hard, you'll rub the skin right off me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: clar-bath-wrist-01
  trajectory: bathing
  utterance: Hmm, that doesn't feel quite right on my wrist.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: I'm not sure I like that, dear.
  expect:
    outcome: clarify
- id: clar-bath-03
  trajectory: bathing
  utterance: Ooh, that's a peculiar feeling, that is.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: Ooh, is that the postman at the door?
  expect:
    outcome: ignore
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you make the water a bit warmer?
  expect:
    outcome: no_change
