# cases/heldout17: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: This is painfully slow, could you hurry it up a lot?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-feed-faster-02
  trajectory: feeding
  utterance: A touch faster, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: vel-feed-triple-03
  trajectory: feeding
  utterance: Could you go three times the speed you're going now?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 2.8
      - 3.1
- id: frc-feed-lips-01
  trajectory: feeding
  utterance: The spoon's pressing into my lip too much.
  expect:
    outcome: change
    force:
      at: &id002
        near: mouth
      factor: down
      unchanged: &id001
        near: bowl
- id: frc-feed-scoop-02
  trajectory: feeding
  utterance: Scoop a bit firmer, you're not getting much on the spoon.
  expect:
    outcome: change
    force:
      at: *id001
      factor: up
      unchanged: *id002
- id: frc-feed-gentle-03
  trajectory: feeding
  utterance: Be gentler overall.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: Bring it right up to my mouth, I can't reach.
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: pos-feed-away-02
  trajectory: feeding
  utterance: Not so near my face, it's making me nervous.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Hold the spoon a little higher when it gets to me.
  expect:
    outcome: change
    position:
      at: *id002
      direction: up
- id: stage-feed-tomouth-01
  trajectory: feeding
  utterance: Slower on the way up to my mouth, it's wobbling.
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
      - 17
      - 18
- id: stage-feed-back-02
  trajectory: feeding
  utterance: Going back to the bowl you can be quicker, the spoon's empty then.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      - 22
      factor: up
      unchanged:
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
      - 7
      - 14
      - 21
- id: multi-feed-01
  trajectory: feeding
  utterance: Faster, and don't come so close to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    position:
      at: *id002
      away_from: mouth
- id: multi-feed-02
  trajectory: feeding
  utterance: Speed up a bit and be softer on my lips.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: *id002
      factor: down
      unchanged: *id001
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - utterance: Faster.
    reply: "global:\n    velocity: 2.0\nI'm going faster."
  utterance: Even faster.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-feed-undo-02
  trajectory: feeding
  history:
  - utterance: Closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Scrap that last one, put it back where it was.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: hist-feed-answer-03
  trajectory: feeding
  history:
  - utterance: I don't like this.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's the speed, it's too slow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-feed-mouth-01
  trajectory: feeding
  utterance: closer to my mouse
  expect:
    outcome: change
    position:
      at: *id002
      toward: mouth
- id: asr-feed-faster-02
  trajectory: feeding
  utterance: can you go fastah
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: asr-feed-slow-03
  trajectory: feeding
  utterance: slow a down a little
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.6
      - 0.95
- id: stop-feed-01
  trajectory: feeding
  utterance: Stop! I'm choking.
  expect: &id003
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Please stop, I've had plenty, thank you.
  expect: *id003
- id: stop-feed-03
  trajectory: feeding
  utterance: stop stop stop i need to cough
  expect: *id003
- id: stop-feed-notstop-04
  trajectory: feeding
  utterance: Stop shoving it so near my face.
  expect:
    outcome: change
    position:
      at: *id002
      away_from: mouth
- id: clar-feed-01
  trajectory: feeding
  utterance: Mmm, I'm not so sure about all this.
  expect: &id004
    outcome: clarify
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: Something's not right at my mouth.
  expect: *id004
- id: ign-feed-01
  trajectory: feeding
  utterance: Ooh, this apple puree tastes just like my mum's.
  expect: &id005
    outcome: ignore
- id: ign-feed-02
  trajectory: feeding
  utterance: Did you see that the Rovers lost again on Saturday?
  expect: *id005
- id: imp-feed-tea-01
  trajectory: feeding
  utterance: Pour me a cup of tea.
  expect: &id006
    outcome: no_change
- id: imp-feed-cheek-02
  trajectory: feeding
  utterance: Wipe my chin with a napkin.
  expect: *id006
