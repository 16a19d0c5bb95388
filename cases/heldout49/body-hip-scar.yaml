# cases/heldout49: held-back set, never tune on it (see README.md)
cases:
- id: vel-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Slow it right down, would you? It's still quite tender after the op."
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: "Bit quicker, love, we'll be here all day."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: Go slower along the thigh part.
  expect:
    outcome: change
    velocity:
      at: {near: left thigh}
      factor: down
      unchanged: {near: left hip}
- id: vel-hipscar-04
  trajectory: scenes/hip-scar.yaml
  utterance: "Could you move a lot faster? This is painfully slow."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-hipscar-05
  trajectory: scenes/hip-scar.yaml
  utterance: Speed up a touch over the hip bit.
  expect:
    outcome: change
    velocity:
      at: {near: left hip}
      factor: [1.05, 1.6]
      unchanged: {near: left thigh}
- id: frc-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Firmer, please, you've got to really work a scar like this."
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: "Ease off on the hip end, that's the sore bit."
  expect:
    outcome: change
    force:
      at: {near: left hip}
      factor: down
      unchanged: {near: left thigh}
- id: frc-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: A fraction more pressure down the thigh would be good.
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: [1.05, 1.6]
      unchanged: {near: left hip}
- id: frc-hipscar-04
  trajectory: scenes/hip-scar.yaml
  utterance: "Can you drop the pressure by about twenty percent?"
  expect:
    outcome: change
    force:
      at: all
      factor: [0.77, 0.84]
- id: frc-hipscar-05
  trajectory: scenes/hip-scar.yaml
  utterance: "That's way too much pressure, you're hurting me."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: pos-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "When you get to the thigh don't go so far down, keep it further up towards my hip."
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left hip
- id: pos-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: Keep off the bony bit of my hip if you can.
  expect:
    outcome: change
    position:
      at: {near: left hip}
      away_from: left hip
- id: pos-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: Work a little closer to the middle of my thigh.
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left thigh
- id: pos-hipscar-04
  trajectory: scenes/hip-scar.yaml
  utterance: You could go further down my leg towards the knee on the lower strokes.
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left knee
- id: pos-hipscar-05
  trajectory: scenes/hip-scar.yaml
  utterance: "Right on the hip joint is where it's tight, go in closer there."
  expect:
    outcome: change
    position:
      at: {near: left hip}
      toward: left hip
- id: pos-hipscar-06
  trajectory: scenes/hip-scar.yaml
  utterance: Down a bit from the hip, please, more onto the leg.
  expect:
    outcome: change
    position:
      at: {near: left hip}
      toward: left thigh
- id: stage-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: Come in a bit faster at the start, no need to creep up on me.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10]
- id: stage-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: Take it slower on your way back out.
  expect:
    outcome: change
    velocity:
      at: [12]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10]
- id: stage-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: "Lift off more slowly when you've finished, it jolts me."
  expect:
    outcome: change
    velocity:
      at: [11]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10]
- id: multi-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Slower and a bit firmer on the thigh, that's where it's tight."
  expect:
    outcome: change
    velocity:
      at: {near: left thigh}
      factor: down
    force:
      at: {near: left thigh}
      factor: [1.05, 1.6]
      unchanged: {near: left hip}
- id: multi-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: Faster coming in, and lighter on my hip.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10]
    force:
      at: {near: left hip}
      factor: down
      unchanged: {near: left thigh}
- id: multi-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: Go much gentler and keep it nearer the hip bone.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
    position:
      at: {near: left hip}
      toward: left hip
- id: hist-hipscar-01
  trajectory: scenes/hip-scar.yaml
  history:
  - utterance: Gentler on my hip.
    reply: "left hip:\n    force: 1/2.0\nI'll be gentler on your hip."
  utterance: No, sorry, I meant the thigh, not the hip.
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: down
- id: hist-hipscar-02
  trajectory: scenes/hip-scar.yaml
  history:
  - utterance: Bit quicker.
    reply: "global:\n    velocity: 1.5\nI'm speeding up a little."
  utterance: Nah, go back to the old speed, that was better.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.8]
- id: hist-hipscar-03
  trajectory: scenes/hip-scar.yaml
  history:
  - utterance: "Something's not right."
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You keep going too far down my leg, I want it more on the hip.
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left hip
- id: hist-hipscar-04
  trajectory: scenes/hip-scar.yaml
  history:
  - utterance: Firmer on the thigh.
    reply: "left thigh:\n    force: 2.0\nI'll press firmer on your thigh."
  utterance: Ooh, even firmer than that if you can.
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: up
      unchanged: {near: left hip}
- id: hist-hipscar-05
  trajectory: scenes/hip-scar.yaml
  history:
  - utterance: Move closer to my hip bone.
    reply: "left hip:\n    attract: 2.0\nI'm moving closer to your hip bone."
  utterance: Hmm, a little less close than that.
  expect:
    outcome: change
    position:
      at: {near: left hip}
      away_from: left hip
- id: asr-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: gentler on the hips car please
  expect:
    outcome: change
    force:
      at: {near: left hip}
      factor: down
- id: asr-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: a bit firmer on my tie
  expect:
    outcome: change
    force:
      at: {near: left thigh}
      factor: [1.05, 1.6]
      unchanged: {near: left hip}
- id: asr-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: go a bit quick her if you can
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-hipscar-04
  trajectory: scenes/hip-scar.yaml
  utterance: closer to my need on the lower strokes
  expect:
    outcome: change
    position:
      at: {near: left thigh}
      toward: left knee
- id: asr-hipscar-05
  trajectory: scenes/hip-scar.yaml
  utterance: ow your pressing two hard
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Stop, stop, that's really sore!"
  expect:
    outcome: stop
- id: stop-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: "Can you stop now please? I've had enough for today."
  expect:
    outcome: stop
- id: stop-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: "Whoa, stop! My leg's cramping."
  expect:
    outcome: stop
- id: stop-hipscar-04
  trajectory: scenes/hip-scar.yaml
  utterance: "Don't stop, that's loosening it up nicely."
  expect:
    outcome: no_change
- id: clar-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Nope, that's not what I had in mind at all."
  expect:
    outcome: clarify
- id: clar-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: Not like that, it feels wrong on my hip.
  expect:
    outcome: clarify
- id: clar-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: "Hmm. Is there another way you could do it?"
  expect:
    outcome: clarify
- id: ign-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "The physio reckons I'll be walking without the stick by Christmas."
  expect:
    outcome: ignore
- id: ign-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: Six weeks tomorrow since they did the operation.
  expect:
    outcome: ignore
- id: ign-hipscar-03
  trajectory: scenes/hip-scar.yaml
  utterance: "Oh, is that the postman at the door?"
  expect:
    outcome: no_change
- id: imp-hipscar-01
  trajectory: scenes/hip-scar.yaml
  utterance: "Can you do my shoulder after this? It's been aching all week."
  expect:
    outcome: no_change
- id: imp-hipscar-02
  trajectory: scenes/hip-scar.yaml
  utterance: "Do the other hip as well when you're done."
  expect:
    outcome: no_change
