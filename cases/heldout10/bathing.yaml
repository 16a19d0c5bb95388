# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Could you go a touch slower, love? You're rushing me a bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: You can speed it up, I'm not made of glass.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-bath-muchslower-03
  trajectory: bathing
  utterance: Slow right down, that's far too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-bath-elbow-04
  trajectory: bathing
  utterance: Take it slower round my elbow, the rest is fine.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: frc-bath-ease-01
  trajectory: bathing
  utterance: Ooh, that's a bit rough, can you ease off the pressure?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-bath-harder-02
  trajectory: bathing
  utterance: You could scrub a little harder, I can barely feel the flannel.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-wrist-03
  trajectory: bathing
  utterance: Press firmer around the wrist please.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: up
      unchanged:
        near: left elbow
- id: frc-bath-elbow-04
  trajectory: bathing
  utterance: Be ever so gentle on my elbow, it's been sore since the fall.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: pos-bath-toward-01
  trajectory: bathing
  utterance: Keep the cloth closer in to my elbow, you're missing the crease.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left elbow
- id: pos-bath-away-02
  trajectory: bathing
  utterance: Don't go so near my wrist, I've got a cannula in there.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-bath-away-03
  trajectory: bathing
  utterance: Could you keep a bit more clear of the elbow?
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
- id: stage-bath-retreat-01
  trajectory: bathing
  utterance: When you pull away after each wipe you can go quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 5
      - 9
      - 13
      - 17
      factor: up
      unchanged:
      - 3
      - 4
      - 7
      - 8
- id: stage-bath-approach-02
  trajectory: bathing
  utterance: Come in a bit slower at the very beginning, it makes me jump.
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
- id: multi-bath-slowlight-01
  trajectory: bathing
  utterance: Slower and a bit lighter please, my skin's quite thin these days.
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
- id: multi-bath-fastsoft-02
  trajectory: bathing
  utterance: Quicker overall, but go softer when you get to my elbow.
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
- id: hist-bath-again-01
  trajectory: bathing
  history:
  - utterance: Use less pressure.
    reply: "global:\n    force: 1/2.0\nI'll use less pressure."
  utterance: Still too much, drop it again.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-bath-meant-02
  trajectory: bathing
  history:
  - utterance: Go faster on my wrist.
    reply: "left wrist:\n    velocity: 2.0\nI'll go faster at your wrist."
  utterance: Sorry, no, I was on about my elbow there, not the wrist.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: up
- id: hist-bath-answer-03
  trajectory: bathing
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the pressure, it's too heavy-handed.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: asr-bath-gentle-01
  trajectory: bathing
  utterance: go a bit jen taller on my risk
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
- id: asr-bath-harder-02
  trajectory: bathing
  utterance: press hard are on the elbow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: stop-bath-explicit-01
  trajectory: bathing
  utterance: Stop, stop, that's hurting!
  expect:
    outcome: stop
- id: stop-bath-notstop-02
  trajectory: bathing
  utterance: Stop scrubbing away so hard at the wrist, would you.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: stop-bath-explicit-03
  trajectory: bathing
  utterance: Hold on, stop for a moment please.
  expect:
    outcome: stop
- id: clar-bath-vague-01
  trajectory: bathing
  utterance: Hmm, I'm not keen on how that feels.
  expect:
    outcome: clarify
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: Something's off about my elbow.
  expect:
    outcome: clarify
- id: ign-bath-chat-01
  trajectory: bathing
  utterance: My daughter's coming to visit this afternoon.
  expect:
    outcome: ignore
- id: imp-bath-water-01
  trajectory: bathing
  utterance: Can you warm the water up a bit first?
  expect:
    outcome: no_change
- id: imp-bath-knee-02
  trajectory: bathing
  utterance: Do my right knee after you finish this arm.
  expect:
    outcome: no_change
