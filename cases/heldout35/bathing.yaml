# cases/heldout35: held-back set, never tune on it (see README.md)
cases:
- id: vel-bath-slower-01
  trajectory: bathing
  utterance: Ee, love, you're going at it a bit sharpish. Slow down, would you?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-bath-faster-02
  trajectory: bathing
  utterance: Increase wiping speed by fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.4
      - 1.6
- id: vel-bath-much-faster-03
  trajectory: bathing
  utterance: Honestly, at this rate we'll be here till supper. You can go a whole lot quicker than that, buddy.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-bath-elbow-slower-04
  trajectory: bathing
  utterance: When it gets up round his elbow, take it slower, he's a bit tender there.
  expect:
    outcome: change
    velocity:
      at:
        near: left elbow
      factor: down
      unchanged:
        near: left wrist
- id: frc-bath-firmer-01
  trajectory: bathing
  utterance: Um, I don't know if it's just me, but maybe you could press a little firmer? Only if that's alright.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: frc-bath-wrist-gentler-02
  trajectory: bathing
  utterance: Mind my wrist, love, it's a bit raw there. Not so heavy-handed.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: frc-bath-two-thirds-03
  trajectory: bathing
  utterance: Too much pressure. Cut force by two thirds.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.3
      - 0.37
- id: frc-bath-elbow-harder-04
  trajectory: bathing
  utterance: You know what, up by the elbow you could really scrub harder, that's where I get all crusty from the garden.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: pos-bath-up-elbow-01
  trajectory: bathing
  utterance: Go a bit further up towards me elbow, love, you're stopping short.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-bath-down-hand-02
  trajectory: bathing
  utterance: Work further down my arm. Toward the hand end.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      toward: left wrist
- id: pos-bath-away-elbow-03
  trajectory: bathing
  utterance: I'm sorry, it's just, maybe not quite so close to the elbow bone? It's a bit sensitive.
  expect:
    outcome: change
    position:
      at:
        near: left elbow
      away_from: left elbow
- id: stage-bath-retreat-01
  trajectory: bathing
  utterance: When you're done and pulling away at the end, you can zip back out of there a lot faster, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 17
      - 18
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
- id: stage-bath-approach-02
  trajectory: bathing
  utterance: Coming in towards him, slow right down, he startles easy.
  expect:
    outcome: change
    velocity:
      at:
      - 2
      factor: down
      unchanged: *id001
- id: multi-bath-slower-lighter-01
  trajectory: bathing
  utterance: Slower and lighter.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-quicker-softwrist-02
  trajectory: bathing
  utterance: You can speed up a touch, love, but go softer round me wrist.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: hist-bath-more-slower-01
  trajectory: bathing
  history:
  - utterance: Could you maybe go a bit slower?
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Hmm, maybe even a tiny bit slower than that, if it's okay?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: hist-bath-revert-02
  trajectory: bathing
  history:
  - utterance: Double the force.
    reply: "global:\n    force: 2.0\nI'm doubling the pressure."
  utterance: Roll that one back.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-bath-meant-elbow-03
  trajectory: bathing
  history:
  - utterance: Go gentler on his wrist.
    reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at his wrist."
  utterance: No, sorry, not the wrist. It's the elbow that's sore on him.
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: down
- id: asr-bath-slower-01
  trajectory: bathing
  utterance: slow or please its to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-bath-gentle-wrist-02
  trajectory: bathing
  utterance: can you be a bit more jen tell round my risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
      unchanged:
        near: left elbow
- id: asr-bath-harder-elbow-03
  trajectory: bathing
  utterance: could you press hard her at the elbow
  expect:
    outcome: change
    force:
      at:
        near: left elbow
      factor: up
      unchanged:
        near: left wrist
- id: stop-bath-stinging-01
  trajectory: bathing
  utterance: Stop! Stop, love, that's stinging.
  expect:
    outcome: stop
- id: stop-bath-whoa-02
  trajectory: bathing
  utterance: Whoa whoa, hang on, stop please.
  expect:
    outcome: stop
- id: stop-bath-dont-stop-03
  trajectory: bathing
  utterance: Oh, no, don't stop, that's actually really nice, keep going like that.
  expect:
    outcome: no_change
- id: clar-bath-not-right-01
  trajectory: bathing
  utterance: Hmm, I don't know, something about that just doesn't feel quite right.
  expect:
    outcome: clarify
- id: clar-bath-elbow-02
  trajectory: bathing
  utterance: He doesn't like something about the elbow part, I can't tell what.
  expect:
    outcome: clarify
- id: ign-bath-recital-01
  trajectory: bathing
  utterance: My granddaughter's got her recital Saturday, she plays the cello, can you believe it.
  expect:
    outcome: ignore
- id: ign-bath-weather-02
  trajectory: bathing
  utterance: Ooh, it's turned proper nippy out, hasn't it.
  expect:
    outcome: ignore
- id: imp-bath-temperature-01
  trajectory: bathing
  utterance: Water's cold. Raise the temperature.
  expect:
    outcome: no_change
