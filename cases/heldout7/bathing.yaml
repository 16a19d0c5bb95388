# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-01
  trajectory: bathing
  utterance: Could you speed it up a little? This is taking ages.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-bath-02
  trajectory: bathing
  utterance: Oh dear, that's far too quick for me, slow right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-bath-03
  trajectory: bathing
  utterance: I reckon you could go twice as fast and I'd be fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 2.6
- id: vel-bath-04
  trajectory: bathing
  utterance: Take your time going over my elbow, no rush there.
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
  utterance: Go about twenty percent slower, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.77
      - 0.86
- id: frc-bath-01
  trajectory: bathing
  utterance: You can scrub a fair bit harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-bath-02
  trajectory: bathing
  utterance: Ooh, go easy around the wrist, it's a bit tender today.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: frc-bath-03
  trajectory: bathing
  utterance: Just a touch more pressure, love.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-04
  trajectory: bathing
  utterance: That flannel is rubbing way too hard, my skin's thin.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.33
      - 0.56
- id: frc-bath-05
  trajectory: bathing
  utterance: Can you halve the pressure please.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.47
      - 0.53
- id: frc-bath-06
  trajectory: bathing
  utterance: Press a little firmer when you get up to the elbow.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: pos-bath-01
  trajectory: bathing
  utterance: Could you come a bit closer in to my elbow, you're missing it.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: pos-bath-02
  trajectory: bathing
  utterance: Keep clear of my wrist if you can, I've got a cut there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-03
  trajectory: bathing
  utterance: Can you do a bit further up my arm?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-bath-04
  trajectory: bathing
  utterance: You're right on the bony bit of my elbow, not so close to it.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
- id: pos-bath-05
  trajectory: bathing
  utterance: Get a bit nearer the wrist, you keep missing the bit by my watch.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
- id: stage-bath-01
  trajectory: bathing
  utterance: Once you're done and moving off, take it slower, would you.
  expect:
    outcome: change
    velocity:
      at:
      - 17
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
- id: stage-bath-02
  trajectory: bathing
  utterance: Come in nice and slowly at the start, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: stage-bath-03
  trajectory: bathing
  utterance: You can hurry up on the way back out, just not while you're washing.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
      - 19
      factor: up
      unchanged: *id001
- id: stage-bath-04
  trajectory: bathing
  utterance: Bit quicker when you're coming over to me, please.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: up
      unchanged: *id001
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower and softer, please, I'm not a pan to be scoured.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-02
  trajectory: bathing
  utterance: Faster overall, but lighter on my elbow.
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
- id: multi-bath-03
  trajectory: bathing
  utterance: Push a little harder and move closer to my wrist.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
    position:
      at:
        near: left wrist
      toward: left wrist
- id: hist-bath-01
  trajectory: bathing
  history:
  - utterance: A little gentler, please.
    reply: "global:\n    force: 1/1.5\nI'm being a little gentler."
  utterance: Still too much, ease off a bit more.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-bath-02
  trajectory: bathing
  history:
  - utterance: A little gentler, please.
    reply: "global:\n    force: 1/1.5\nI'm being a little gentler."
  utterance: Hmm, actually no, put it back how it was.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.3
      - 1.8
- id: hist-bath-03
  trajectory: bathing
  history:
  - utterance: Slow down at my wrist.
    reply: "left wrist:\n    velocity: 1/2.0\nI'm slowing down at your wrist."
  utterance: Sorry love, I was thinking of the elbow, not the wrist.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
- id: hist-bath-04
  trajectory: bathing
  history:
  - utterance: Something's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's pressing on me too hard, that's what.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-bath-01
  trajectory: bathing
  utterance: can you go a bit slow or please
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: asr-bath-02
  trajectory: bathing
  utterance: can you press harder on my left risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: up
      unchanged:
        near: left elbow
- id: asr-bath-03
  trajectory: bathing
  utterance: be more jen tell round the elbow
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
  utterance: Stop, stop, that really stings!
  expect:
    outcome: stop
- id: stop-bath-02
  trajectory: bathing
  utterance: Can you stop now, please, I've had enough for today.
  expect:
    outcome: stop
- id: stop-bath-03
  trajectory: bathing
  utterance: Stop scrubbing so hard at my wrist.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: stop-bath-04
  trajectory: bathing
  utterance: Oi, stop for a minute, my arm's gone all pins and needles.
  expect:
    outcome: stop
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I'm not sure I like that.
  expect:
    outcome: clarify
- id: clar-bath-02
  trajectory: bathing
  utterance: Something feels off around my elbow.
  expect:
    outcome: clarify
- id: clar-bath-03
  trajectory: bathing
  utterance: Ooh no, not quite like that, dear.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My granddaughter is coming round for tea later.
  expect:
    outcome: ignore
- id: ign-bath-02
  trajectory: bathing
  utterance: Is that the postman at the door again?
  expect:
    outcome: no_change
- id: imp-bath-01
  trajectory: bathing
  utterance: Could you give my knees a wipe while you're at it?
  expect:
    outcome: no_change
