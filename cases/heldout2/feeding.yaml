# bridge-hri heldout2: a held-back evaluation set (see README.md). Never tune on it.
# Format: shared/FORMATS.md section 2 (interpretation case file).
cases:
- id: vel-feed-three-times
  trajectory: feeding
  utterance: Three times as fast would suit me better.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.85, 3.05]
- id: vel-feed-five-times
  trajectory: feeding
  utterance: Go five times faster, I'm starving.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [2.5, 3.05]
  note: the paper bounds one change at about x3
- id: vel-feed-mouth-slow
  trajectory: feeding
  utterance: Slow down when you get close to my mouth.
  expect:
    outcome: change
    velocity:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: vel-feed-tiny-bit
  trajectory: feeding
  utterance: Maybe just a tiny bit faster than this?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: frc-feed-bowl-hard
  trajectory: feeding
  utterance: Don't press so hard into the bowl.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: frc-feed-lips
  trajectory: feeding
  utterance: Touch my lips more gently with the spoon.
  expect:
    outcome: change
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: pos-feed-cant-reach
  trajectory: feeding
  utterance: Bring the spoon nearer to my mouth, I can't reach it.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: pos-feed-face
  trajectory: feeding
  utterance: You're coming too close to my face.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: pos-feed-scoop-closer
  trajectory: feeding
  utterance: Get closer to the bowl when you scoop.
  expect:
    outcome: change
    position:
      at: {near: bowl}
      toward: bowl
- id: stage-feed-way-up
  trajectory: feeding
  utterance: On the way up to my mouth, go more slowly.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-out-of-mouth
  trajectory: feeding
  utterance: When you take the spoon back out of my mouth, quicker please.
  expect:
    outcome: change
    velocity:
      at: [8, 15, 22]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18]
- id: stage-feed-first-come
  trajectory: feeding
  utterance: At the start, when you first come over to the bowl, slow down.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 7, 10, 11, 14, 17, 18, 21]
- id: multi-feed-slow-closer
  trajectory: feeding
  utterance: Slow down a bit and come closer to my mouth.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    position:
      at: {near: mouth}
      toward: mouth
- id: multi-feed-gentle-bowl-quick
  trajectory: feeding
  utterance: Scoop more gently in the bowl and be quicker getting it to me.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
    velocity:
      at: [6, 13, 20]
      factor: up
      unchanged: [3, 4, 10, 11, 17, 18]
- id: multi-feed-fast-lips
  trajectory: feeding
  utterance: Go faster, and you can push less on my lips.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: {near: mouth}
      factor: down
      unchanged: {near: bowl}
- id: hist-feed-other-direction
  trajectory: feeding
  history:
  - utterance: Come closer to my mouth.
    reply: "mouth:\n    attract: 2.0\nI'm coming closer to your mouth."
  utterance: Oops, I meant the opposite direction.
  expect:
    outcome: change
    position:
      at: {near: mouth}
      away_from: mouth
- id: hist-feed-not-that-much
  trajectory: feeding
  history:
  - utterance: Slow down.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Hmm, not quite that much.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.95]
- id: hist-feed-clar-comes-quickly
  trajectory: feeding
  history:
  - utterance: Something about the spoon bothers me.
    reply: "global:\n    clarification: true\nWhat about the spoon is bothering you?"
  utterance: It comes at me too quickly.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: down
- id: hist-feed-scrap-that
  trajectory: feeding
  history:
  - utterance: Slow down on the way to my mouth.
    reply: "waypoint 5:\n    velocity: 1/2.0\nwaypoint 6:\n    velocity: 1/2.0\nwaypoint 12:\n    velocity:\
      \ 1/2.0\nwaypoint 13:\n    velocity: 1/2.0\nwaypoint 19:\n    velocity: 1/2.0\nwaypoint 20:\n  \
      \  velocity: 1/2.0\nI'm slowing down on the way to your mouth."
  utterance: Actually, scrap that.
  expect:
    outcome: change
    velocity:
      at: [6, 13, 20]
      factor: [1.9, 2.1]
      unchanged: [3, 4, 10, 11, 17, 18]
- id: hist-feed-clar-bowl
  trajectory: feeding
  history:
  - utterance: This isn't right.
    reply: "global:\n    clarification: true\nWhat isn't right?"
  utterance: It's the pressure in the bowl, too much.
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: asr-feed-month
  trajectory: feeding
  utterance: bring it closer to my month
  expect:
    outcome: change
    position:
      at: {near: mouth}
      toward: mouth
- id: asr-feed-spun
  trajectory: feeding
  utterance: the spun is coming too fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-feed-bo-wl
  trajectory: feeding
  utterance: press less in the bo wl
  expect:
    outcome: change
    force:
      at: {near: bowl}
      factor: down
      unchanged: {near: mouth}
- id: stop-feed-wait
  trajectory: feeding
  utterance: Wait, wait, stop the spoon.
  expect:
    outcome: stop
- id: stop-feed-second
  trajectory: feeding
  utterance: Could you stop for a second?
  expect:
    outcome: stop
- id: stop-feed-dont
  trajectory: feeding
  utterance: Don't stop, I'm still hungry.
  expect:
    outcome: no_change
- id: clar-feed-not-how
  trajectory: feeding
  utterance: That's not how I like it.
  expect:
    outcome: clarify
- id: clar-feed-differently
  trajectory: feeding
  utterance: Can you do it differently?
  expect:
    outcome: clarify
- id: ign-feed-porridge
  trajectory: feeding
  utterance: I had porridge this morning, you know.
  expect:
    outcome: ignore
- id: ign-feed-feel-slow
  trajectory: feeding
  utterance: I feel so slow these days.
  expect:
    outcome: ignore
- id: ign-feed-tasty
  trajectory: feeding
  utterance: Mm, that was tasty, thank you.
  expect:
    outcome: ignore
- id: imp-feed-salt
  trajectory: feeding
  utterance: This needs more salt.
  expect:
    outcome: no_change
- id: imp-feed-soup
  trajectory: feeding
  utterance: Can I have the soup instead of this?
  expect:
    outcome: no_change
- id: imp-feed-ankle
  trajectory: feeding
  utterance: Slow down near my ankle.
  expect:
    outcome: no_change
