# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Ooh, could you slow down a wee bit, love?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: Chop chop, you can go quicker than this, pet.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-half-03
  trajectory: bathing
  utterance: Take it at half the speed you're going now.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: frc-bath-softer-01
  trajectory: bathing
  utterance: That's rubbing a bit hard on my skin.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-bath-firmer-02
  trajectory: bathing
  utterance: You can scrub a lot harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-bath-wrist-03
  trajectory: bathing
  utterance: Go easy round my wrist, it's been sore since I fell.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: pos-bath-upelbow-01
  trajectory: bathing
  utterance: Can you wash further up, nearer the elbow?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-bath-awaywrist-02
  trajectory: bathing
  utterance: Keep off my wrist a bit, there's a bandage there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-lower-03
  trajectory: bathing
  utterance: Press the cloth down a touch lower, you're barely reaching me.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      direction: down
- id: stage-bath-leave-01
  trajectory: bathing
  utterance: When you pull away at the end, do it more slowly.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: down
      unchanged: &id001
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
  utterance: You can come at me quicker to begin with, it's the scrubbing I want slow.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id001
- id: multi-bath-slowsoft-01
  trajectory: bathing
  utterance: Slower and gentler, please, my skin's very thin these days.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-fastelbow-02
  trajectory: bathing
  utterance: Speed up, but mind my elbow, be softer there.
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
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Scrub harder.
    reply: "global:\n    force: 2.0\nI'm scrubbing harder."
  utterance: Ooh yes, go on, even a smidge more than that.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.8
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hang on, no, change the speed back to what it was before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.4
      - 0.6
- id: hist-bath-answer-03
  trajectory: bathing
  history:
  - utterance: Hmm, I'm not keen on that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just too rough.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-bath-gentle-01
  trajectory: bathing
  utterance: be jen tell on the risk there please
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: asr-bath-slower-02
  trajectory: bathing
  utterance: could you go slow were
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: move up to my el bow
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stop-bath-01
  trajectory: bathing
  utterance: Oh stop, stop it!
  expect: &id002
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Please stop now, I need a minute.
  expect: *id002
- id: stop-bath-03
  trajectory: bathing
  utterance: Robot, I said stop right now.
  expect: *id002
- id: stop-bath-notstop-04
  trajectory: bathing
  utterance: Stop pressing so hard on me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, that isn't quite what I was after.
  expect: &id003
    outcome: clarify
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: My elbow feels funny with that.
  expect: *id003
- id: ign-bath-01
  trajectory: bathing
  utterance: My daughter's coming round later with the grandkids.
  expect: &id004
    outcome: ignore
- id: ign-bath-02
  trajectory: bathing
  utterance: Is it bingo night tonight or is that Thursday?
  expect: *id004
- id: imp-bath-water-01
  trajectory: bathing
  utterance: Could you warm the water up a bit for me?
  expect: &id005
    outcome: no_change
- id: imp-bath-knee-02
  trajectory: bathing
  utterance: Do my right knee next.
  expect: *id005
