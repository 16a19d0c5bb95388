# cases/heldout6: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: Could you bring it a bit quicker? I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id001 [1.05, 1.6]
- id: vel-feed-02
  trajectory: feeding
  utterance: Much slower, dear, I can't keep up with my chewing.
  expect:
    outcome: change
    velocity:
      at: all
      factor: &id002 [0.33, 0.56]
- id: vel-feed-03
  trajectory: feeding
  utterance: Faster with the spoon, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-feed-04
  trajectory: feeding
  utterance: Go easy, slow it right down when you're near my mouth.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: vel-feed-05
  trajectory: feeding
  utterance: Twice as quick, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: frc-feed-01
  trajectory: feeding
  utterance: Don't push the spoon into my lips so hard.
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
  utterance: Scoop a bit firmer in the bowl, you're not getting much.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: *id001
      unchanged:
        near: mouth
- id: frc-feed-03
  trajectory: feeding
  utterance: Gentler with the spoon.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-feed-04
  trajectory: feeding
  utterance: You can press a little harder against my mouth.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: *id001
      unchanged:
        near: bowl
- id: pos-feed-01
  trajectory: feeding
  utterance: Come closer to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: That's too close to my face.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-03
  trajectory: feeding
  utterance: You're stopping a bit short of my mouth.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-04
  trajectory: feeding
  utterance: Hold the spoon further back from my mouth.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: Be quicker on the way up to my mouth.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21, 8, 15, 22]
- id: stage-feed-02
  trajectory: feeding
  utterance: Slow down as you come towards my face.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18, 8, 15, 22]
- id: stage-feed-03
  trajectory: feeding
  utterance: You can go faster going back to the bowl.
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21, 6, 13, 20]
- id: stage-feed-04
  trajectory: feeding
  utterance: When you're all done, put the spoon away a bit slower.
  expect:
    outcome: change
    velocity:
      at: [23]
      factor: [0.6, 0.95]
      unchanged: [3, 4, 10, 11, 17, 18, 7, 14, 21, 6, 13, 20]
- id: multi-feed-01
  trajectory: feeding
  utterance: Slower and a lot more gently, please, my gums are sore.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: *id002
- id: multi-feed-02
  trajectory: feeding
  utterance: Scoop faster, and be gentler at my mouth.
  expect:
    outcome: change
    velocity:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: multi-feed-03
  trajectory: feeding
  utterance: A little faster, and don't press so hard when you scoop.
  expect:
    outcome: change
    velocity:
      at: all
      factor: *id001
    force:
      at:
        near: bowl
      factor: down
      unchanged:
        near: mouth
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Hmm, a bit faster still.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'll come closer to your mouth."
  utterance: Oops, too close, undo that.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
  utterance: The other way, I meant quicker.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.8, 4.2]
- id: asr-feed-01
  trajectory: feeding
  utterance: can you bring the spoon closer to my mouse
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: slow her with the spoon
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-feed-03
  trajectory: feeding
  utterance: more jen tull near my mouth
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop, I'm full.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, I need to cough.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: Stop bringing it so close to my face.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: stop-feed-04
  trajectory: feeding
  utterance: Hold on hold on, stop.
  expect:
    outcome: stop
- id: clar-feed-01
  trajectory: feeding
  utterance: Not like that, dear.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: The spoon's doing something weird near my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: Mmm, this applesauce is lovely.
  expect:
    outcome: ignore
- id: ign-feed-02
  trajectory: feeding
  utterance: Can you pass me the remote?
  expect:
    outcome: no_change
- id: imp-feed-01
  trajectory: feeding
  utterance: Put some more sugar in it.
  expect:
    outcome: no_change
- id: imp-feed-02
  trajectory: feeding
  utterance: Could you feed my husband as well?
  expect:
    outcome: no_change
