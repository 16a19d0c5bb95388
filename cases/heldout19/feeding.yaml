# cases/heldout19: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-starving-01
  trajectory: feeding
  utterance: I'm starving, quicker with the spoon please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-feed-mouth-02
  trajectory: feeding
  utterance: Go slower when the spoon's right at my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: You're pushing the spoon against my lips a bit hard.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-bowl-02
  trajectory: feeding
  utterance: Press down harder in the bowl, you're only getting half a spoonful.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
- id: frc-feed-softer-03
  trajectory: feeding
  utterance: Softer all round, please, I'm a bit delicate today.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-nearer-01
  trajectory: feeding
  utterance: I can't quite reach the spoon, bring it a little nearer my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-backoff-02
  trajectory: feeding
  utterance: You're coming right up in my face, back off a bit.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Hold the spoon a bit higher, it's down by my chin.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      direction: up
- id: stage-feed-up-01
  trajectory: feeding
  utterance: Quicker on the way up to my mouth, please.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
- id: stage-feed-down-02
  trajectory: feeding
  utterance: Once I've got the food, you can go back down to the bowl faster.
  expect:
    outcome: change
    velocity:
      at: [8, 15]
      factor: up
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
- id: multi-feed-face-01
  trajectory: feeding
  utterance: Faster, and don't come so close to my face.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: {near: mouth}
      away_from: mouth
- id: multi-feed-mouth-02
  trajectory: feeding
  utterance: Slow down at my mouth and be gentler with the spoon there.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-scoop-03
  trajectory: feeding
  utterance: A bit quicker generally, and scoop a little harder in the bowl.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: bowl}
      factor: [1.05, 1.6]
      unchanged: {near: mouth}
- id: hist-feed-again-01
  trajectory: feeding
  history:
  - utterance: Speed up a bit.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Bit faster again.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Ooh, no, that's far too close, put it back.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-answer-03
  trajectory: feeding
  history:
  - utterance: I don't like that.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's all so slow, I'll be here till teatime.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-feed-meant-04
  trajectory: feeding
  history:
  - utterance: Slower near the bowl.
    reply: "bowl:\n    velocity: 1/2.0\nI'll slow down at the bowl."
  utterance: No, I meant slower at my mouth, not the bowl.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
- id: hist-feed-less-05
  trajectory: feeding
  history:
  - utterance: Don't press so hard on my lips.
    reply: "mouth:\n    force: 1/2.0\nI'll be gentler at your mouth."
  utterance: Lighter still, if you can.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: come closer to my mouse please
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
  note: mouth
- id: asr-feed-fastor-02
  trajectory: feeding
  utterance: can you go a tad fast or with the spoon
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
  note: a bit faster
- id: asr-feed-ball-03
  trajectory: feeding
  utterance: scoop harder in the ball
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: up
      unchanged: {near: mouth}
  note: in the bowl
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop a sec, I'm going to cough.
  expect:
    outcome: stop
- id: stop-feed-not-02
  trajectory: feeding
  utterance: Stop shoving the spoon in so far.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: stop-feed-not-03
  trajectory: feeding
  utterance: I'll tell you when to stop, for now just go a little bit faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: clar-feed-01
  trajectory: feeding
  utterance: Oh dear, that's a bit awkward, that.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's off with the spoon at my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: This apple crumble's lovely, did you make it yourself?
  expect:
    outcome: ignore
- id: imp-feed-01
  trajectory: feeding
  utterance: Can I have some custard on it?
  expect:
    outcome: no_change
- id: imp-feed-02
  trajectory: feeding
  utterance: Blow on it first, it's too hot.
  expect:
    outcome: no_change
