# bridge-hri heldout2: a held-back evaluation set (see README.md). Never tune on it.
# Format: shared/FORMATS.md section 2 (interpretation case file).
cases:
- id: vel-scr-quicker-dear
  trajectory: scratching
  utterance: Go quicker, dear.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-thirty-percent
  trajectory: scratching
  utterance: Can you go maybe 30 percent faster
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.35]
- id: vel-scr-slightly-slower
  trajectory: scratching
  utterance: Just slightly slower.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: frc-scr-more-lightly
  trajectory: scratching
  utterance: Scratch more lightly, please.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scr-dig-in
  trajectory: scratching
  utterance: Oh that's hardly anything, dig in much harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.6, 3.0]
- id: frc-scr-quarter-less
  trajectory: scratching
  utterance: A quarter less pressure, I think.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.72, 0.81]
- id: pos-scr-higher-toward-elbow
  trajectory: scratching
  utterance: Could you scratch a little higher up, toward the elbow?
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-further-up-arm
  trajectory: scratching
  utterance: A bit further up my arm, please.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-wrist-bone
  trajectory: scratching
  utterance: Not so close to my wrist bone.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-in-closer-wrist
  trajectory: scratching
  utterance: Come in closer to my wrist.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-scr-approach-slow
  trajectory: scratching
  utterance: Coming toward me is a bit slow, speed that part up.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-pull-away
  trajectory: scratching
  utterance: After the scratching, pull away faster.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-leave-gently
  trajectory: scratching
  utterance: Take your time when you leave.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: multi-scr-harder-higher
  trajectory: scratching
  utterance: Scratch harder and a bit higher up my arm.
  expect:
    outcome: change
    force:
      at: all
      factor: up
    position:
      at: {near: left wrist}
      toward: left elbow
- id: multi-scr-twice-half
  trajectory: scratching
  utterance: Twice as fast and half the pressure.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
    force:
      at: all
      factor: [0.47, 0.53]
- id: hist-scr-forget-that
  trajectory: scratching
  history:
  - utterance: Move closer to my elbow.
    reply: "left elbow:\n    attract: 2.0\nI'm moving closer to your elbow."
  utterance: Forget I said that.
  expect:
    outcome: change
    position:
      at: [4, 6, 8, 10, 12]
      away_from: left elbow
  note: 'repulsion reaches only 0.2 m: the attracted odd waypoints stay 0.21 m from the elbow, so an attract
    1/2 undo cannot move them'
- id: hist-scr-clar-too-slow
  trajectory: scratching
  history:
  - utterance: Hmm, I'm not sure about this.
    reply: "global:\n    clarification: true\nWhat are you unsure about?"
  utterance: It's all just too slow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-scr-more-force
  trajectory: scratching
  history:
  - utterance: Press a little harder.
    reply: "global:\n    force: 1.3\nI'm pressing a little harder."
  utterance: Bit more than that.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: hist-scr-undo-last-one
  trajectory: scratching
  history:
  - utterance: Faster, please.
    reply: "global:\n    velocity: 1.5\nI'm going faster."
  - utterance: A little more.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster still."
  utterance: Undo the last one.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.72]
- id: asr-scr-hard-her
  trajectory: scratching
  utterance: scratch hard her
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: asr-scr-slow-were
  trajectory: scratching
  utterance: go slow were please
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scr-little-higher-arm
  trajectory: scratching
  utterance: little higher arm
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-soft-her
  trajectory: scratching
  utterance: soft her please it's scratchy
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-scr-right-now
  trajectory: scratching
  utterance: Stop it right now.
  expect:
    outcome: stop
- id: stop-scr-not-digging
  trajectory: scratching
  utterance: Stop digging in so hard.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-scr-never
  trajectory: scratching
  utterance: I could do this all day, never stop.
  expect:
    outcome: no_change
- id: clar-scr-not-like-that
  trajectory: scratching
  utterance: No, not like that.
  expect:
    outcome: clarify
- id: clar-scr-wrist-dislikes
  trajectory: scratching
  utterance: My wrist doesn't like that.
  expect:
    outcome: clarify
- id: clar-scr-way-it-feels
  trajectory: scratching
  utterance: I don't like the way that feels.
  expect:
    outcome: clarify
- id: ign-scr-lovely-day
  trajectory: scratching
  utterance: Isn't it a lovely day out there.
  expect:
    outcome: ignore
- id: ign-scr-taught-school
  trajectory: scratching
  utterance: I taught school for forty years, did you know that?
  expect:
    outcome: ignore
- id: imp-scr-back
  trajectory: scratching
  utterance: Can you scratch my back instead?
  expect:
    outcome: no_change
- id: imp-scr-lotion
  trajectory: scratching
  utterance: Put some lotion on it afterwards.
  expect:
    outcome: no_change
