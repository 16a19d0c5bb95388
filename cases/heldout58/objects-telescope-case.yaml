# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
- id: obj-tel-vel-01
  trajectory: scenes/telescope-case.yaml
  utterance: "This is taking forever, can you get a move on?"
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: obj-tel-vel-02
  trajectory: scenes/telescope-case.yaml
  utterance: "Go about twenty percent slower, if you would."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.76, 0.84]
- id: obj-tel-vel-03
  trajectory: scenes/telescope-case.yaml
  utterance: "Way too fast for delicate kit like this."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: obj-tel-vel-04
  trajectory: scenes/telescope-case.yaml
  utterance: "Take your time around the Barlow, it's a new one."
  expect:
    outcome: change
    velocity:
      at: {near: "Barlow lens"}
      factor: down
      unchanged: {near: eyepieces}
- id: obj-tel-frc-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Not so heavy-handed, it's only foam."
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: obj-tel-frc-02
  trajectory: scenes/telescope-case.yaml
  utterance: "There's grit wedged in by the lens caps, lean on it a bit more there."
  expect:
    outcome: change
    force:
      at: {near: "lens caps"}
      factor: up
      unchanged: {near: eyepieces}
- id: obj-tel-frc-03
  trajectory: scenes/telescope-case.yaml
  utterance: "Press twice as hard, it's barely doing anything."
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: obj-tel-pos-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Get in closer to the finder, there's fluff all round it."
  expect:
    outcome: change
    position:
      at: {near: "finder scope"}
      toward: "finder scope"
- id: obj-tel-pos-02
  trajectory: scenes/telescope-case.yaml
  utterance: "Keep the duster off the eyepieces, I don't want them smeared."
  expect:
    outcome: change
    position:
      at: {near: eyepieces}
      away_from: eyepieces
- id: obj-tel-pos-03
  trajectory: scenes/telescope-case.yaml
  utterance: "Can you shuffle over to the right slightly?"
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: obj-tel-pos-04
  trajectory: scenes/telescope-case.yaml
  utterance: "Reach a bit further forward, you're not getting to the back of the case."
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: obj-tel-pos-05
  trajectory: scenes/telescope-case.yaml
  utterance: "Could you bring the whole thing down a bit lower in the case?"
  expect:
    outcome: change
    position:
      at: all
      direction: down
- id: obj-tel-pos-06
  trajectory: scenes/telescope-case.yaml
  utterance: "You're nudging the star diagonal every pass, give it more room."
  expect:
    outcome: change
    position:
      at: {near: "star diagonal"}
      away_from: "star diagonal"
- id: obj-tel-stage-01
  trajectory: scenes/telescope-case.yaml
  utterance: "When you pull out at the end, do it more slowly."
  expect:
    outcome: change
    velocity:
      at: [22]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
- id: obj-tel-stage-02
  trajectory: scenes/telescope-case.yaml
  utterance: "You can come in faster at the beginning, it's the dusting that needs care."
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: up
      unchanged: *id001
- id: obj-tel-multi-01
  trajectory: scenes/telescope-case.yaml
  utterance: "A lot gentler and a little slower, this is my dad's old scope."
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: obj-tel-multi-02
  trajectory: scenes/telescope-case.yaml
  utterance: "Keep away from the red flashlight, and speed up a bit overall."
  expect:
    outcome: change
    position:
      at: {near: "red torch"}
      away_from: "red torch"
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: obj-tel-multi-03
  trajectory: scenes/telescope-case.yaml
  utterance: "Softer on the eyepieces and slower round the lens caps."
  expect:
    outcome: change
    force:
      at: {near: eyepieces}
      factor: down
      unchanged: {near: "lens caps"}
    velocity:
      at: {near: "lens caps"}
      factor: down
      unchanged: {near: eyepieces}
- id: obj-tel-hist-01
  trajectory: scenes/telescope-case.yaml
  history:
  - utterance: "Faster please."
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: "Hmm, that's too quick now, undo that."
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.4, 0.6]
- id: obj-tel-hist-02
  trajectory: scenes/telescope-case.yaml
  history:
  - utterance: "Press harder by the lens caps."
    reply: "lens caps:\n    force: 2.0\nI'm pressing harder by the lens caps."
  utterance: "Ooh, ease that back a little."
  expect:
    outcome: change
    force:
      at: {near: "lens caps"}
      factor: down
- id: obj-tel-hist-03
  trajectory: scenes/telescope-case.yaml
  history:
  - utterance: "Oh, careful with the torch."
    reply: "global:\n    clarification: true\nWhat would you like me to do differently near the red torch?"
  utterance: "Don't bash into it, leave a gap."
  expect:
    outcome: change
    position:
      at: {near: "red torch"}
      away_from: "red torch"
- id: obj-tel-hist-04
  trajectory: scenes/telescope-case.yaml
  history:
  - utterance: "Go a little slower near the finder scope."
    reply: "finder scope:\n    velocity: 1/1.5\nI'm slowing down a little near the finder scope."
  utterance: "And the same for the star diagonal."
  expect:
    outcome: change
    velocity:
      at: {near: "star diagonal"}
      factor: down
      unchanged: {near: "red torch"}
- id: obj-tel-asr-01
  trajectory: scenes/telescope-case.yaml
  utterance: "go slow were around the I pieces"
  expect:
    outcome: change
    velocity:
      at: {near: eyepieces}
      factor: down
      unchanged: {near: "lens caps"}
- id: obj-tel-asr-02
  trajectory: scenes/telescope-case.yaml
  utterance: "less press sure by the bar low lens"
  expect:
    outcome: change
    force:
      at: {near: "Barlow lens"}
      factor: down
      unchanged: {near: eyepieces}
- id: obj-tel-asr-03
  trajectory: scenes/telescope-case.yaml
  utterance: "get in closer to the lens cats"
  expect:
    outcome: change
    position:
      at: {near: "lens caps"}
      toward: "lens caps"
- id: obj-tel-asr-04
  trajectory: scenes/telescope-case.yaml
  utterance: "hard her please its not shifting the dust"
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: obj-tel-stop-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Stop, stop, you've caught the strap!"
  expect: &id002
    outcome: stop
- id: obj-tel-stop-02
  trajectory: scenes/telescope-case.yaml
  utterance: "OK robot, stop now please."
  expect: *id002
- id: obj-tel-stop-03
  trajectory: scenes/telescope-case.yaml
  utterance: "Stop rushing past the star diagonal like that."
  expect:
    outcome: change
    velocity:
      at: {near: "star diagonal"}
      factor: down
      unchanged: {near: "red torch"}
- id: obj-tel-clar-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Ehh, I don't like the look of that."
  expect: &id003
    outcome: clarify
- id: obj-tel-clar-02
  trajectory: scenes/telescope-case.yaml
  utterance: "Is that really how you ought to be doing the bit by the red torch?"
  expect: *id003
- id: obj-tel-clar-03
  trajectory: scenes/telescope-case.yaml
  utterance: "No, no, that's not what I had in mind for the case."
  expect: *id003
- id: obj-tel-ign-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Jupiter's meant to be really bright tonight."
  expect:
    outcome: ignore
- id: obj-tel-ign-02
  trajectory: scenes/telescope-case.yaml
  utterance: "I bought this case second-hand off a chap at the astronomy club."
  expect: &id004
    outcome: no_change
- id: obj-tel-imp-01
  trajectory: scenes/telescope-case.yaml
  utterance: "Give the main mirror a quick wipe as well."
  expect: *id004
- id: obj-tel-imp-02
  trajectory: scenes/telescope-case.yaml
  utterance: "Go easy near the tripod legs."
  expect: *id004
