# cases/heldout10: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-hurry-01
  trajectory: feeding
  utterance: This is painfully slow, could you hurry it along?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-feed-smidge-02
  trajectory: feeding
  utterance: Just a smidge faster with the spoon.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-three-03
  trajectory: feeding
  utterance: Bring it to me three times as fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.85
      - 3.15
- id: vel-feed-mouth-04
  trajectory: feeding
  utterance: Go slower when you get near my mouth please.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: Don't push the spoon against my lips so much.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-bowl-02
  trajectory: feeding
  utterance: Dig into the bowl a bit harder, you're not getting much on the spoon.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
- id: frc-feed-gentle-03
  trajectory: feeding
  utterance: Can you be a little more gentle all round?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: Bring the spoon a bit closer to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-away-02
  trajectory: feeding
  utterance: You're coming in too close to my face, back off from my mouth.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Hold the spoon a little higher, I'm sitting up straighter now.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
- id: pos-feed-lower-04
  trajectory: feeding
  utterance: A touch lower with the spoon, it's almost at my nose.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: down
- id: stage-feed-back-01
  trajectory: feeding
  utterance: Speed up on the trip back to the bowl, there's no food on it then.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
      - 7
      - 14
      - 21
- id: stage-feed-toward-02
  trajectory: feeding
  utterance: When you're bringing food over to me, go a little slower so it doesn't spill.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor:
      - 0.6
      - 0.95
      unchanged:
      - 3
      - 4
      - 10
      - 11
- id: stage-feed-end-03
  trajectory: feeding
  utterance: Right at the end, when you're putting the spoon away, you can go quickly.
  expect:
    outcome: change
    velocity:
      at:
      - 23
      factor: up
      unchanged:
      - 21
- id: multi-feed-fastaway-01
  trajectory: feeding
  utterance: Faster, and don't bring it quite so close to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at:
        near: mouth
      away_from: mouth
- id: multi-feed-scoopquick-02
  trajectory: feeding
  utterance: Scoop more gently and come to me a bit quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: hist-feed-even-01
  trajectory: feeding
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Even quicker than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-feed-tooclose-02
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'll come closer to your mouth."
  utterance: Oops, too close now, back a little.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: hist-feed-undo-03
  trajectory: feeding
  history:
  - utterance: Slow down a bit.
    reply: "global:\n    velocity: 1/1.5\nI'll slow down a bit."
  utterance: Actually, can you put the speed back to how it was before?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: er move the spoon in nearer to my mouse
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-fastor-02
  trajectory: feeding
  utterance: go fast or with the spoon please
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-feed-bowel-03
  trajectory: feeding
  utterance: slower near the bowel
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: stop-feed-explicit-01
  trajectory: feeding
  utterance: Stop! Hang on, I need to cough.
  expect:
    outcome: stop
- id: stop-feed-notstop-02
  trajectory: feeding
  utterance: Stop poking the spoon at my mouth so hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: stop-feed-explicit-03
  trajectory: feeding
  utterance: Please stop now, I've had enough to eat.
  expect:
    outcome: stop
- id: clar-feed-notlike-01
  trajectory: feeding
  utterance: No, no, that's not how I like my dinner done.
  expect:
    outcome: clarify
- id: clar-feed-spoon-02
  trajectory: feeding
  utterance: Hmm, the spoon business isn't working for me.
  expect:
    outcome: clarify
- id: ign-feed-apple-01
  trajectory: feeding
  utterance: This applesauce is lovely, did my wife make it?
  expect:
    outcome: ignore
- id: ign-feed-news-02
  trajectory: feeding
  utterance: Is it nearly time for the news?
  expect:
    outcome: ignore
- id: imp-feed-soup-01
  trajectory: feeding
  utterance: Could you give me some of the soup instead?
  expect:
    outcome: no_change
