# cases/heldout65: held-back set, never tune on it (see README.md)
cases:
- id: vel-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Could you go a little quicker? My hand's getting stiff sitting like this.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Goodness, no need to race, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Honestly, you could do this twice as fast and I'd be fine.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Ease off the pace when you're down at my fingertips, I'm nervous about the nail.
  expect:
    outcome: change
    velocity:
      at:
        near: right fingertips
      factor: down
      unchanged: [1, 11]
- id: vel-ftape-05
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: This is painfully slow, can you pick it up a lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: frc-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Go lighter with the tape, it's pressing on the sore bit.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Press it on firmer or it'll just peel straight off.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Just a fraction more pressure so it sticks properly.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Much gentler on my fingers please, they're ever so swollen today.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: [0.25, 0.68]
- id: frc-ftape-05
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: You're squashing the end of my finger a bit there.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
- id: pos-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Can you bring that first strip in closer to my knuckle?
  expect:
    outcome: change
    position:
      at:
        near: right knuckles
      toward: right knuckles
- id: pos-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Keep back from my fingertips, I don't want tape stuck on the nails.
  expect:
    outcome: change
    position:
      at:
        near: right fingertips
      away_from: right fingertips
- id: pos-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Go a bit further up my hand with it.
  expect:
    outcome: change
    position:
      at:
        near: right knuckles
      toward: right wrist
- id: pos-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Shift the whole thing a smidge to the right, you're catching my middle finger.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: pos-ftape-05
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Slide it forward a bit, nearer the ends of my fingers.
  expect:
    outcome: change
    position:
      at:
        near: right knuckles
      direction: forward
- id: pos-ftape-06
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: It's sitting too far out on the finger, bring it back toward me a touch.
  expect:
    outcome: change
    position:
      at:
        near: right fingertips
      direction: back
- id: stage-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Take it steadier as you come in to my hand, the arm swinging over makes me flinch.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 7, 8]
- id: stage-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: In between the two bits of tape, when you lift off, don't dawdle.
  expect:
    outcome: change
    velocity:
      at: [5, 6]
      factor: up
      unchanged: [3, 4, 7, 8]
- id: stage-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: After you've done the last strip you can zip back off to your corner a bit faster.
  expect:
    outcome: change
    velocity:
      at: [10, 11]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 7, 8]
- id: multi-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Slower, and not so heavy-handed with it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Speed up a bit, but press a little more firmly on the strip by my knuckles.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at:
        near: right knuckles
      factor: up
- id: multi-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Go gentler near the tips and shift it over to the left slightly.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
    position:
      at: all
      direction: left
- id: multi-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Half the speed and half the pressure, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.55]
    force:
      at: all
      factor: [0.45, 0.55]
- id: hist-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Mm, a shade more than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  history:
  - utterance: Press a bit harder.
    reply: "global:\n    force: 1.5\nI'm pressing a little harder."
  utterance: Hmm, no, put it back the way it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.75]
- id: hist-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  history:
  - utterance: Shift it a bit to the left.
    reply: "global:\n    shift:\n        left: 0.01\nI'm moving a little to your left."
  utterance: No, no, you've gone the wrong way, other direction.
  expect:
    outcome: change
    position:
      at: all
      direction: right
- id: hist-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  history:
  - utterance: That's not comfy.
    reply: "global:\n    clarification: true\nWhat isn't comfortable?"
  utterance: It's when the tape goes on, it digs in right at my fingertips.
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
- id: hist-ftape-05
  trajectory: scenes/finger-buddy-tape.yaml
  history:
  - utterance: Closer to my knuckles.
    reply: "right knuckles:\n    attract: 2.0\nI'm moving closer to your knuckles."
  utterance: Yes, that's it, just a smidgen more.
  expect:
    outcome: change
    position:
      at:
        near: right knuckles
      toward: right knuckles
- id: asr-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: could you go a tad slow or for me
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: asr-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: be more jen tell on my knuckles there tender
  expect:
    outcome: change
    force:
      at:
        near: right knuckles
      factor: down
- id: asr-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: your pressing on the tip of my finger to hard
  expect:
    outcome: change
    force:
      at:
        near: right fingertips
      factor: down
- id: asr-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: move it up towards my risk a bit
  expect:
    outcome: change
    position:
      at:
        near: right knuckles
      toward: right wrist
- id: stop-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Stop! It's caught on my ring.
  expect:
    outcome: stop
- id: stop-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Oh, hang on, stop a second, my nose itches.
  expect:
    outcome: stop
- id: stop-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Please stop now, I've had enough of this for today.
  expect:
    outcome: stop
- id: stop-ftape-04
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: You can stop rushing, there's no bus to catch.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Hmm, that's not how the nurse did it.
  expect:
    outcome: clarify
- id: clar-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Something about my knuckle doesn't feel right.
  expect:
    outcome: clarify
- id: clar-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Ooh, I'm not sure about that at all, dear.
  expect:
    outcome: clarify
- id: ign-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: My granddaughter plays netball, that's how she hurt hers.
  expect:
    outcome: ignore
- id: ign-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Is it Tuesday today or is it Wednesday? I've lost track.
  expect:
    outcome: no_change
- id: ign-ftape-03
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: The tea trolley should be round soon.
  expect:
    outcome: ignore
- id: imp-ftape-01
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Could you tape my big toe while you're there?
  expect:
    outcome: no_change
- id: imp-ftape-02
  trajectory: scenes/finger-buddy-tape.yaml
  utterance: Use the skin-coloured tape instead, this white stuff looks daft.
  expect:
    outcome: no_change
