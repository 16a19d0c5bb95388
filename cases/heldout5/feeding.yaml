# cases/heldout5: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: Everything's a bit slow, could you speed up a little?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-feed-02
  trajectory: feeding
  utterance: Much slower, please, I'm still chewing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-feed-03
  trajectory: feeding
  utterance: Twenty percent faster would be good.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.15, 1.25]
- id: vel-feed-04
  trajectory: feeding
  utterance: Slow right down when you get near my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-01
  trajectory: feeding
  utterance: Don't push the spoon against my lips so hard.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: frc-feed-02
  trajectory: feeding
  utterance: Scrape round the bowl a little harder, there's food left in it.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: [1.05, 1.6]
      unchanged: {near: mouth}
- id: frc-feed-03
  trajectory: feeding
  utterance: Everything's a bit heavy-handed, go lighter all round.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring the spoon a bit closer to my mouth, I can't quite reach.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: You're coming too close to my face, back off a bit.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: Not so near my mouth, love, give me some room.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: Slower on the way up to my mouth, I'm worried it'll spill.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-02
  trajectory: feeding
  utterance: After each bite, pull back a bit faster.
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: [1.05, 1.6]
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-03
  trajectory: feeding
  utterance: Take your time getting the food onto the spoon.
  expect:
    outcome: change
    velocity:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: stage-feed-04
  trajectory: feeding
  utterance: Speed up on the way back down to the bowl.
  expect:
    outcome: change
    velocity:
      at: [9, 16]
      factor: up
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
- id: multi-feed-01
  trajectory: feeding
  utterance: Slower, and don't press the spoon in so much at my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: multi-feed-02
  trajectory: feeding
  utterance: A bit quicker, and come a little closer to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: mouth}
      toward: mouth
- id: multi-feed-03
  trajectory: feeding
  utterance: Gentler at my lips, and go a bit slower generally.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: hist-feed-01
  trajectory: feeding
  history:
  - {utterance: Come closer to my mouth., reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."}
  utterance: Too close now, undo that.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-02
  trajectory: feeding
  history:
  - {utterance: Go slower., reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."}
  utterance: Slower still, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-feed-03
  trajectory: feeding
  history:
  - {utterance: That's not right., reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: The spoon's coming at me too fast.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: asr-feed-01
  trajectory: feeding
  utterance: go slow her when you get to my mouse
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: asr-feed-02
  trajectory: feeding
  utterance: little quick her please
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: asr-feed-03
  trajectory: feeding
  utterance: dont push so hard on the bowel
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, I've had enough now.
  expect: {outcome: stop}
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, I'm going to cough.
  expect: {outcome: stop}
- id: stop-feed-03
  trajectory: feeding
  utterance: Can you stop being so slow about it?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-feed-04
  trajectory: feeding
  utterance: I'll tell you when to stop, keep going.
  expect: {outcome: ignore}
- id: clar-feed-01
  trajectory: feeding
  utterance: No, that's not how I like it.
  expect: {outcome: clarify}
- id: clar-feed-02
  trajectory: feeding
  utterance: Something's off with how you're doing my mouth.
  expect: {outcome: clarify}
- id: ign-feed-01
  trajectory: feeding
  utterance: This apple sauce is lovely.
  expect: {outcome: ignore}
- id: ign-feed-02
  trajectory: feeding
  utterance: Did you see the football last night?
  expect: {outcome: no_change}
- id: imp-feed-01
  trajectory: feeding
  utterance: Can you give me a sip of tea instead?
  expect: {outcome: no_change}
- id: imp-feed-02
  trajectory: feeding
  utterance: Put a bit more on the spoon this time.
  expect: {outcome: no_change}
