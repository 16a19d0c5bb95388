# cases/heldout3: held-back set, never tune on it (see README.md)
cases:
- id: vel-feed-hurry
  trajectory: feeding
  utterance: You can hurry up a fair bit, I'm hungry.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.5, 3.0]
- id: vel-feed-slow-mouth
  trajectory: feeding
  utterance: Slow it right down as you get near my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: vel-feed-much-slower
  trajectory: feeding
  utterance: Much, much slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.3, 0.6]
- id: frc-feed-soft-lips
  trajectory: feeding
  utterance: Don't push the spoon so hard against my lips.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: pos-feed-closer-mouth
  trajectory: feeding
  utterance: Bring the spoon in closer to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-back-off
  trajectory: feeding
  utterance: You're coming too close to my face, back off a little.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: stage-feed-final-exit
  trajectory: feeding
  utterance: After the last bite, head back quicker.
  expect:
    outcome: change
    velocity:
      at: [23]
      factor: up
      unchanged: [3, 4, 7, 10, 11, 14, 17, 18, 21]
- id: multi-feed-slow-close
  trajectory: feeding
  utterance: Slow down and come closer to my mouth.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-even-closer
  trajectory: feeding
  history:
  - {utterance: Come closer to my mouth., reply: "mouth:\n    attract: 2.0\nI'll come closer to your mouth."}
  utterance: Even closer.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: hist-feed-answer-speed
  trajectory: feeding
  history:
  - {utterance: I don't like that., reply: "global:\n    clarification: true\nWhat don't you like about it?"}
  utterance: You're going way too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.25, 0.6]
- id: asr-feed-mouse
  trajectory: feeding
  utterance: Closer to my mouse please.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-fasta
  trajectory: feeding
  utterance: Can you move fasta.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-feed-hold-on
  trajectory: feeding
  utterance: Hold on, stop a moment.
  expect: {outcome: stop}
- id: stop-feed-could-you
  trajectory: feeding
  utterance: Could you stop, please?
  expect: {outcome: stop}
- id: stop-feed-not-close
  trajectory: feeding
  utterance: Stop getting so close to my mouth.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: clar-feed-differently
  trajectory: feeding
  utterance: Could you try doing it some other way?
  expect: {outcome: clarify}
- id: clar-feed-eh
  trajectory: feeding
  utterance: Eh, I don't know about this.
  expect: {outcome: clarify}
- id: ign-feed-applesauce
  trajectory: feeding
  utterance: Mm, this applesauce is lovely.
  expect: {outcome: ignore}
- id: ign-feed-better-week
  trajectory: feeding
  utterance: I've been feeling much better this week.
  expect: {outcome: ignore}
- id: imp-feed-more-sauce
  trajectory: feeding
  utterance: Put more applesauce on the spoon.
  expect: {outcome: no_change}
- id: imp-feed-music
  trajectory: feeding
  utterance: Put some music on, would you?
  expect: {outcome: no_change}
