# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Could you slow down a bit, love? It's all a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: You can speed it up, I haven't got all day.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-elbow-03
  trajectory: bathing
  utterance: Take it slower round my elbow, it's a bit stiff these days.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: frc-bath-harder-01
  trajectory: bathing
  utterance: You can scrub a little harder than that, I won't break.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-wrist-02
  trajectory: bathing
  utterance: Gentler on my wrist please, the skin's ever so thin there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: frc-bath-feel-03
  trajectory: bathing
  utterance: I can barely feel the flannel, you know.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: pos-bath-awaywrist-01
  trajectory: bathing
  utterance: Mind my wrist, don't go so close to it, I've got a bruise there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-elbow-02
  trajectory: bathing
  utterance: You keep missing the crease of my elbow, come in closer to it.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: stage-bath-leave-01
  trajectory: bathing
  utterance: Once you're done with my arm and heading off, you can whizz back a bit quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 18
      - 19
      factor: up
      unchanged: &id001
      - 3
      - 4
      - 7
      - 8
      - 11
      - 12
      - 15
      - 16
- id: stage-bath-start-02
  trajectory: bathing
  utterance: Come towards me more slowly at the beginning, it makes me jump.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor: down
      unchanged: *id001
- id: multi-bath-01
  trajectory: bathing
  utterance: Slower and a touch softer, please.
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
  utterance: Go faster overall, but be gentler at my elbow.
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
  utterance: Keep off my wrist a bit and slow down a little while you're at it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-bath-more-01
  trajectory: bathing
  history:
  - utterance: Be a bit gentler.
    reply: "global:\n    force: 1/1.5\nI'll be a little gentler."
  utterance: Still a bit much, to be honest.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.55
      - 0.95
- id: hist-bath-undo-02
  trajectory: bathing
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Actually no, that's too slow now, put it back how it was.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 2.2
- id: hist-bath-meant-03
  trajectory: bathing
  history:
  - utterance: Softer on my wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
  utterance: Sorry, I got that wrong, I meant my elbow.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
- id: hist-bath-answer-04
  trajectory: bathing
  history:
  - utterance: Ooh, that's not nice.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's rubbing too hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-bath-wrist-01
  trajectory: bathing
  utterance: could you go a bit jen tell her on my risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: left elbow
- id: asr-bath-slower-02
  trajectory: bathing
  utterance: slow her down a tad please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-elbow-03
  trajectory: bathing
  utterance: press a bit hard her on the elbow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: left wrist
- id: stop-bath-01
  trajectory: bathing
  utterance: Stop! Stop it now, I've had quite enough of that.
  expect:
    outcome: stop
- id: stop-bath-nonstop-02
  trajectory: bathing
  utterance: Can you stop scrubbing so hard, it's making my skin go red.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-bath-nonstop-03
  trajectory: bathing
  utterance: Oh, don't stop on my account, you're doing grand.
  expect:
    outcome: ignore
- id: clar-bath-01
  trajectory: bathing
  utterance: Hmm, I don't know that I care for that, dear.
  expect:
    outcome: clarify
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: That's not right on my elbow, dear.
  expect:
    outcome: clarify
- id: ign-bath-01
  trajectory: bathing
  utterance: My grandson's coming round for tea on Sunday.
  expect:
    outcome: ignore
- id: ign-bath-02
  trajectory: bathing
  utterance: Has anyone seen where I put my reading specs?
  expect:
    outcome: ignore
- id: imp-bath-water-01
  trajectory: bathing
  utterance: The water's gone cold, could you warm it up for me?
  expect:
    outcome: no_change
- id: imp-bath-knee-02
  trajectory: bathing
  utterance: Give my knee a wash while you're down there.
  expect:
    outcome: no_change
