# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: vel-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Could you go a wee bit faster? The water's going cold on my back.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-back-02
  trajectory: scenes/back-washing.yaml
  utterance: Slow it down, you're making me dizzy.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Go slower across my shoulders.
  expect:
    outcome: change
    velocity:
      at: [3, 8]
      factor: down
      unchanged: {near: lower back}
- id: vel-back-04
  trajectory: scenes/back-washing.yaml
  utterance: You can zip along a bit quicker over my lower back.
  expect:
    outcome: change
    velocity:
      at: {near: lower back}
      factor: [1.05, 1.6]
      unchanged: {near: neck}
- id: vel-back-05
  trajectory: scenes/back-washing.yaml
  utterance: Can you do it at half the speed you're going?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
- id: frc-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Scrub my back a lot harder, I like a proper scrub.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-back-02
  trajectory: scenes/back-washing.yaml
  utterance: Go easy on the back of my neck.
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: lower back}
- id: frc-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Press a touch harder between my shoulder blades.
  expect:
    outcome: change
    force:
      at: [4, 9]
      factor: [1.05, 1.6]
      unchanged: {near: lower back}
- id: frc-back-04
  trajectory: scenes/back-washing.yaml
  utterance: My lower back's tender, much lighter there.
  expect:
    outcome: change
    force:
      at: {near: lower back}
      factor: [0.33, 0.56]
      unchanged: {near: neck}
- id: frc-back-05
  trajectory: scenes/back-washing.yaml
  utterance: That's a bit rough on my right shoulder.
  expect:
    outcome: change
    force:
      at: {near: right shoulder}
      factor: [0.6, 0.95]
      unchanged: {near: left shoulder}
- id: pos-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Move a bit to the left, you're missing a spot.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14]
      direction: left
- id: pos-back-02
  trajectory: scenes/back-washing.yaml
  utterance: A little higher, please, nearer my neck.
  expect:
    outcome: change
    position:
      at: [4, 9]
      toward: neck
- id: pos-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Not so close to my neck, it's ticklish.
  expect:
    outcome: change
    position:
      at: {near: neck}
      away_from: neck
- id: pos-back-04
  trajectory: scenes/back-washing.yaml
  utterance: Get right down into the small of my back.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      toward: lower back
- id: pos-back-05
  trajectory: scenes/back-washing.yaml
  utterance: Shift over to the right a little.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14]
      direction: right
- id: stage-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Come in slower from behind, I can't see you coming.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14]
- id: stage-back-02
  trajectory: scenes/back-washing.yaml
  utterance: When you've finished, back away nice and slowly.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14]
- id: stage-back-03
  trajectory: scenes/back-washing.yaml
  utterance: You can leave a lot quicker once you're done.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14]
- id: multi-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Harder on my shoulder blades and a little slower overall.
  expect:
    outcome: change
    force:
      at: [4, 9]
      factor: up
      unchanged: {near: lower back}
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: multi-back-02
  trajectory: scenes/back-washing.yaml
  utterance: Quicker, but gentle on my neck.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: lower back}
- id: multi-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Lighter and slower on my lower back.
  expect:
    outcome: change
    velocity:
      at: {near: lower back}
      factor: down
      unchanged: {near: neck}
    force:
      at: {near: lower back}
      factor: down
      unchanged: {near: neck}
- id: hist-back-01
  trajectory: scenes/back-washing.yaml
  history:
  - {utterance: Press harder on my lower back., reply: "lower back:\n    force: 2.0\nI'm pressing harder on your lower back."}
  utterance: Ooh yes, even more.
  expect:
    outcome: change
    force:
      at: {near: lower back}
      factor: up
      unchanged: {near: neck}
- id: hist-back-02
  trajectory: scenes/back-washing.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going twice as fast."}
  utterance: Hang on, that's too quick, go back to how you were.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: hist-back-03
  trajectory: scenes/back-washing.yaml
  history:
  - {utterance: Move away from my neck., reply: "neck:\n    attract: 1/2.0\nI'm keeping further from your neck."}
  utterance: The other way, actually.
  expect:
    outcome: change
    position:
      at: {near: neck}
      toward: neck
- id: hist-back-04
  trajectory: scenes/back-washing.yaml
  history:
  - {utterance: That feels weird on my left shoulder., reply: "global:\n    clarification: true\nWhat would you like me to change at your left shoulder?"}
  utterance: Just slow down there.
  expect:
    outcome: change
    velocity:
      at: {near: left shoulder}
      factor: down
      unchanged: {near: right shoulder}
- id: asr-back-01
  trajectory: scenes/back-washing.yaml
  utterance: press hard her on my shoulder blades
  expect:
    outcome: change
    force:
      at: [4, 9]
      factor: up
      unchanged: {near: lower back}
- id: asr-back-02
  trajectory: scenes/back-washing.yaml
  utterance: go easy on my next please
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: lower back}
- id: asr-back-03
  trajectory: scenes/back-washing.yaml
  utterance: slow down on my lower bag
  expect:
    outcome: change
    velocity:
      at: {near: lower back}
      factor: down
      unchanged: {near: neck}
- id: stop-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Stop please, I'm getting cold.
  expect: {outcome: stop}
- id: stop-back-02
  trajectory: scenes/back-washing.yaml
  utterance: Can you stop? I need a minute.
  expect: {outcome: stop}
- id: stop-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Could you stop digging into my neck?
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: lower back}
- id: clar-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Ooh, I'm not very keen on that, dear.
  expect: {outcome: clarify}
- id: clar-back-02
  trajectory: scenes/back-washing.yaml
  utterance: That's a bit odd on my lower back.
  expect: {outcome: clarify}
- id: clar-back-03
  trajectory: scenes/back-washing.yaml
  utterance: Hmm, can you do it differently?
  expect: {outcome: clarify}
- id: ign-back-01
  trajectory: scenes/back-washing.yaml
  utterance: My back's been playing up since Christmas.
  expect: {outcome: ignore}
- id: ign-back-02
  trajectory: scenes/back-washing.yaml
  utterance: Is that lavender soap? Smells nice.
  expect: {outcome: no_change}
- id: imp-back-01
  trajectory: scenes/back-washing.yaml
  utterance: Do my feet next, would you?
  expect: {outcome: no_change}
