# cases/heldout16: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-01
  trajectory: feeding
  utterance: You can bring it a lot quicker, I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-feed-02
  trajectory: feeding
  utterance: Slightly slower with the spoon, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: vel-feed-03
  trajectory: feeding
  utterance: Half the speed, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.45
      - 0.55
- id: vel-feed-04
  trajectory: feeding
  utterance: Slow down when you get near my mouth.
  expect:
    outcome: change
    velocity:
      at: &id002
        near: mouth
      factor: down
      unchanged: &id001
        near: bowl
- id: frc-feed-01
  trajectory: feeding
  utterance: Scoop a bit more gently in the bowl.
  expect:
    outcome: change
    force:
      at: *id001
      factor:
      - 0.6
      - 0.95
      unchanged: *id002
- id: frc-feed-02
  trajectory: feeding
  utterance: You're pressing that spoon into my lips too hard.
  expect:
    outcome: change
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: pos-feed-01
  trajectory: feeding
  utterance: Bring the spoon closer to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: pos-feed-02
  trajectory: feeding
  utterance: Not so near my face with it, keep it back a little.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: stage-feed-01
  trajectory: feeding
  utterance: Faster on the way to my mouth.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: up
      unchanged:
      - 7
      - 14
      - 21
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
- id: stage-feed-02
  trajectory: feeding
  utterance: Take your time going back to the bowl.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 9
      - 15
      - 16
      factor: down
      unchanged:
      - 7
      - 14
      - 21
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
- id: multi-feed-01
  trajectory: feeding
  utterance: Quicker, but gentler at my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: multi-feed-02
  trajectory: feeding
  utterance: A bit slower, and come nearer my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
    position:
      at: *id002
      toward: mouth
- id: hist-feed-01
  trajectory: feeding
  history:
  - utterance: Faster, please.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: And again, a bit more.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-feed-02
  trajectory: feeding
  history:
  - utterance: Slow down near my mouth.
    reply: "mouth:\n    velocity: 1/2.0\nI'm slowing down near your mouth."
  utterance: Actually, scrap that, go back to how it was.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor:
      - 1.4
      - 2.3
      unchanged: *id001
- id: hist-feed-03
  trajectory: feeding
  history:
  - utterance: This isn't right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the way the spoon rushes at me, too quick.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
- id: asr-feed-01
  trajectory: feeding
  utterance: hold it a touch nearer to the mouse love
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: asr-feed-02
  trajectory: feeding
  utterance: go slow wear please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-feed-03
  trajectory: feeding
  utterance: go on then fast her with the spoon
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop now, I'm full up.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Oh stop, stop, I'm going to choke.
  expect:
    outcome: stop
- id: stop-feed-03
  trajectory: feeding
  utterance: Please stop the spoon.
  expect:
    outcome: stop
- id: stop-feed-not-04
  trajectory: feeding
  utterance: Stop coming so close to my face.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: stop-feed-not-05
  trajectory: feeding
  utterance: Just keep going till I say stop.
  expect:
    outcome: no_change
- id: clar-feed-01
  trajectory: feeding
  utterance: No, no, that's not how I like it.
  expect:
    outcome: clarify
- id: clar-feed-02
  trajectory: feeding
  utterance: It feels awkward at my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: Mm, that's tasty, is it apple?
  expect:
    outcome: ignore
- id: imp-feed-01
  trajectory: feeding
  utterance: Can I have some more salt on it?
  expect:
    outcome: no_change
- id: imp-feed-02
  trajectory: feeding
  utterance: Wipe my chin, would you?
  expect:
    outcome: no_change
