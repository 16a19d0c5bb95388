# cases/heldout58: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: This is taking forever, buddy, can you hurry it up a lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 3.0]
- id: vel-feed-02
  trajectory: feeding
  utterance: Would you mind slowing down a little when you get near my mouth? I need a moment to open.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: [0.6, 0.95]
      unchanged: {near: bowl}
- id: vel-feed-03
  trajectory: feeding
  utterance: Bump the speed up by fifty percent.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.45, 1.55]
- id: vel-feed-04
  trajectory: feeding
  utterance: He's getting impatient, could you scoop a bit quicker in the bowl?
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: [1.05, 1.6]
      unchanged: {near: mouth}
- id: frc-feed-01
  trajectory: feeding
  utterance: You're pressing the spoon into his lip, can you ease off a bit?
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: [0.6, 0.95]
      unchanged: {near: bowl}
- id: frc-feed-02
  trajectory: feeding
  utterance: You gotta push down into the bowl harder, it's not picking anything up.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-03
  trajectory: feeding
  utterance: Not so heavy-handed, love, you're not stirring cement.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-feed-01
  trajectory: feeding
  utterance: I'm awfully sorry, I can't quite reach, could you bring it a little closer to my lips?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: Whoa, back off a bit, you're practically in my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: She has to duck down to reach it, can you hold the spoon a bit higher at her mouth?
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
- id: stage-feed-01
  trajectory: feeding
  utterance: Faster on the way to the mouth.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-02
  trajectory: feeding
  utterance: Take it slower going back down to the bowl, love, you're flinging it about.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: down
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: Speed it up, but go easier with the spoon on my lips, okay?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-02
  trajectory: feeding
  utterance: Could you slow down near my mouth and perhaps not come quite so close?
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-01
  trajectory: feeding
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Still kinda slow, more.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: hist-feed-02
  trajectory: feeding
  history:
  - {utterance: Come closer to my mouth., reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
  utterance: Ooh, too close now, undo that.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-03
  trajectory: feeding
  history:
  - {utterance: Slow down near my mouth., reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."}
  utterance: One more notch.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: hist-feed-04
  trajectory: feeding
  history:
  - {utterance: She doesn't like that., reply: "global:\n    clarification: true\nWhat would she like me to change?"}
  utterance: It's the speed, she finds it dragging.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-feed-01
  trajectory: feeding
  utterance: come a bit closer to my mouse I cant reach
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: your going to fast
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-feed-03
  trajectory: feeding
  utterance: less force in the bowel
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: stop-feed-01
  trajectory: feeding
  utterance: Oh, stop, please stop, I think I'm going to cough.
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: Stop the spoon, he's had enough.
  expect: {outcome: stop}
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop shoving it so close to my face.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: clar-feed-01
  trajectory: feeding
  utterance: I'm not keen on this, love.
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: It's the spoon, I think, it's just... I don't know.
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: Man, this soup is delicious, did you make it yourself?
  expect: {outcome: no_change}
- id: ign-feed-02
  trajectory: feeding
  utterance: I had a rough night, didn't sleep a wink.
  expect: {outcome: ignore}
- id: imp-feed-01
  trajectory: feeding
  utterance: Could you put a bit more salt in it for her?
  expect: {outcome: no_change}
