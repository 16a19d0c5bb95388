# cases/heldout9: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: Can you slow it right down, I'm struggling to keep up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-02
  trajectory: feeding
  utterance: Go a little quicker with the spoon, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-03
  trajectory: feeding
  utterance: Twice as fast, please, this is taking ages.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-feed-04
  trajectory: feeding
  utterance: Ease off the speed when you're down in the bowl.
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: frc-feed-01
  trajectory: feeding
  utterance: Press the spoon against my lip a bit less.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: bowl
- id: frc-feed-02
  trajectory: feeding
  utterance: Dig into the bowl a bit harder, you're missing most of the food.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor:
      - 1.05
      - 1.6
      unchanged:
        near: mouth
- id: frc-feed-03
  trajectory: feeding
  utterance: You're being too rough with that spoon.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring the spoon nearer my mouth, I can't quite reach it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: You're coming right up in my face with it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: Could you hold it up a bit higher when you come to me?
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
- id: pos-feed-04
  trajectory: feeding
  utterance: Stay a little further back from my mouth, please.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: Take the trip up to my mouth more slowly.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
      unchanged:
        near: bowl
- id: stage-feed-02
  trajectory: feeding
  utterance: You can go quicker on the way back to the bowl.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
        near: mouth
- id: stage-feed-03
  trajectory: feeding
  utterance: When you first come in, go a bit slower.
  expect:
    outcome: change
    velocity:
      at:
      - 1
      - 2
      factor:
      - 0.6
      - 0.95
      unchanged:
        near: mouth
- id: multi-feed-01
  trajectory: feeding
  utterance: Slow down and don't push the spoon against my lip so much.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: multi-feed-02
  trajectory: feeding
  utterance: Come closer to my mouth and go a bit quicker too.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
    position:
      at:
        near: mouth
      toward: mouth
- id: multi-feed-03
  trajectory: feeding
  utterance: Scoop a bit firmer in the bowl, but slower when you get to my mouth.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: That's not quite right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed, it's much too quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.33
      - 0.56
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Hmm, no, put it back where it was before.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: Slower near the bowl.
    reply: "bowl:\n    velocity: 1/2.0\nI'll go slower at the bowl."
  utterance: Even slower there, if you can.
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: asr-feed-01
  trajectory: feeding
  utterance: slow down near my mouse
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: asr-feed-02
  trajectory: feeding
  utterance: can you bring the spoon closer to my mount
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-03
  trajectory: feeding
  utterance: fast or please I'm starving
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop please, I've had enough now.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Hang on, stop for a second, I need to cough.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop rushing me with the spoon.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-feed-01
  trajectory: feeding
  utterance: Hmm, no, that's not how I like it.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's a bit off with the spoon.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: This soup smells lovely, who made it?
  expect:
    outcome: ignore
- id: ign-feed-02
  trajectory: feeding
  utterance: Did you see the football on the telly last night?
  expect:
    outcome: ignore
- id: imp-feed-01
  trajectory: feeding
  utterance: Can you make the soup a bit warmer first?
  expect:
    outcome: no_change
