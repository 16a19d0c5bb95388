# cases/heldout27: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-faster-01
  trajectory: feeding
  utterance: Everything's a bit slow, can you get a move on?
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.8
- id: vel-feed-slower-02
  trajectory: feeding
  utterance: Slow down, dear, I've still got a mouthful here.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-feed-mouth-03
  trajectory: feeding
  utterance: Go slower right at my mouth, I don't want it banging my teeth.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-scoop-01
  trajectory: feeding
  utterance: Dig the spoon in a bit firmer when you scoop, you're not getting much.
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
- id: frc-feed-lips-02
  trajectory: feeding
  utterance: You're pushing the spoon into my lips awfully hard.
  expect:
    outcome: change
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: frc-feed-lighter-03
  trajectory: feeding
  utterance: Lighter touch overall, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: pos-feed-closer-01
  trajectory: feeding
  utterance: Bring the spoon a little closer to my mouth, I can't quite reach.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: pos-feed-room-02
  trajectory: feeding
  utterance: Don't shove it right up to my mouth, give me some room.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: pos-feed-higher-03
  trajectory: feeding
  utterance: Hold the spoon a bit higher, I'm sitting up straight now.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: up
- id: stage-feed-tomouth-01
  trajectory: feeding
  utterance: Slower on the way to my mouth, it wobbles.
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
  utterance: You can go back to the bowl faster, no need to dawdle.
  expect:
    outcome: change
    velocity:
      at:
      - 8
      - 15
      factor: up
      unchanged:
      - 6
      - 13
      - 20
      - 3
      - 4
      - 10
      - 11
      - 17
      - 18
- id: multi-feed-01
  trajectory: feeding
  utterance: Slower and gentler near my mouth, please.
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
    force:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: multi-feed-02
  trajectory: feeding
  utterance: Scoop harder in the bowl, and speed up a bit overall.
  expect:
    outcome: change
    force:
      at:
        near: bowl
      factor: up
      unchanged:
        near: mouth
    velocity:
      at: all
      factor:
      - 1.05
      - 1.6
- id: hist-feed-more-01
  trajectory: feeding
  history:
  - utterance: Bring the spoon closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'll come closer to your mouth."
  utterance: Just a touch more than that, if you would.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: hist-feed-other-02
  trajectory: feeding
  history:
  - utterance: Hold the spoon a bit higher.
    reply: "global:\n    shift:\n        up: 0.03\nI'll hold the spoon a bit higher."
  utterance: No no, I meant the other way round.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      direction: down
- id: hist-feed-undo-03
  trajectory: feeding
  history:
  - utterance: Go much faster.
    reply: "global:\n    velocity: 2.5\nI'm going a lot faster."
  utterance: Oh, undo that, it's too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.36
      - 0.44
- id: hist-feed-answer-04
  trajectory: feeding
  history:
  - utterance: That's awkward.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: Well, it's coming at me too quickly.
  expect:
    outcome: change
    velocity:
      at:
      - 6
      - 13
      - 20
      factor: down
- id: asr-feed-mouse-01
  trajectory: feeding
  utterance: can you come a bit closer to my mouse please I can't reach
  expect:
    outcome: change
    position:
      at:
        near: mouth
      toward: mouth
- id: asr-feed-nia-02
  trajectory: feeding
  utterance: slow down nia my mouth
  expect:
    outcome: change
    velocity:
      at:
        near: mouth
      factor: down
      unchanged:
        near: bowl
- id: asr-feed-fours-03
  trajectory: feeding
  utterance: less fours on the spoon
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-feed-01
  trajectory: feeding
  utterance: Please stop, I've had enough for now.
  expect:
    outcome: stop
- id: stop-feed-02
  trajectory: feeding
  utterance: Stop a moment, I need to cough.
  expect:
    outcome: stop
- id: stop-feed-nonstop-03
  trajectory: feeding
  utterance: Stop bringing it so close to my mouth.
  expect:
    outcome: change
    position:
      at:
        near: mouth
      away_from: mouth
- id: clar-feed-01
  trajectory: feeding
  utterance: Mm, no, not quite like that either.
  expect:
    outcome: clarify
- id: clar-feed-mouth-02
  trajectory: feeding
  utterance: It feels a bit odd around my mouth.
  expect:
    outcome: clarify
- id: ign-feed-01
  trajectory: feeding
  utterance: Mm, this apple sauce is nice.
  expect:
    outcome: ignore
- id: ign-feed-02
  trajectory: feeding
  utterance: What's on the telly tonight?
  expect:
    outcome: ignore
- id: imp-feed-soup-01
  trajectory: feeding
  utterance: Could you give me some soup instead of this?
  expect:
    outcome: no_change
- id: imp-feed-napkin-02
  trajectory: feeding
  utterance: Wipe my chin with a napkin, would you?
  expect:
    outcome: no_change
