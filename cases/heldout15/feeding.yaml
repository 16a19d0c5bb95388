# cases/heldout15: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: Hurry up a bit, I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-02
  trajectory: feeding
  utterance: Much slower please, I can't keep up.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: vel-feed-03
  trajectory: feeding
  utterance: Could you go three times as fast as that?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.85
      - 3.15
- id: vel-feed-04
  trajectory: feeding
  utterance: Slow right down when the spoon gets near my mouth.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-01
  trajectory: feeding
  utterance: Don't jab the spoon into my lips like that, gentler.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-02
  trajectory: feeding
  utterance: Scoop firmer in the bowl, you're barely getting any.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring it a bit closer to my mouth, I can't reach.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: Don't come so close to my face with it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: Go slower on the way up to my mouth.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
      - 3
      - 4
      - 10
      - 11
- id: stage-feed-02
  trajectory: feeding
  utterance: You can nip back down to the bowl quicker.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      - 15
      - 16
      factor: up
      unchanged:
      - 7
      - 14
      - 21
- id: multi-feed-01
  trajectory: feeding
  utterance: Closer to my mouth and a bit slower, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    position:
      at:
        near: mouth
      toward: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: Speed it up and be softer with the spoon at my lips.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Quicker please.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Forget that, go back to before.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.56
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: Even slower than that, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: That's awkward for me.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Nearer, I can't reach it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-01
  trajectory: feeding
  utterance: bring the spoon closer to my mouse
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: slow wer please your two fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, I've had enough.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Oh stop, stop, I'm coughing.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: Somebody stop the robot!
  expect:
    outcome: stop
- id: stop-feed-04
  trajectory: feeding
  utterance: Stop shoving it at my mouth so quick.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: clar-feed-01
  trajectory: feeding
  utterance: I don't like that much.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: Hmm, that's not how I like it at my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: This applesauce is lovely.
  expect:
    outcome: ignore
- id: imp-feed-01
  trajectory: feeding
  utterance: Can you warm the soup up a bit first?
  expect:
    outcome: no_change
