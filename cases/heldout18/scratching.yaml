# cases/heldout18: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-pick-up-pace-01
  trajectory: scratching
  utterance: It's a bit sluggish, can you pick up the pace?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-slightly-slower-02
  trajectory: scratching
  utterance: Slow down just slightly, it's tickling more than scratching.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-scr-twice-03
  trajectory: scratching
  utterance: Could you go about twice as quick as that?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: frc-scr-dig-in-01
  trajectory: scratching
  utterance: You can dig in a bit more, it's proper itchy.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-scr-ow-02
  trajectory: scratching
  utterance: Ow, not so hard!
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-lighter-03
  trajectory: scratching
  utterance: Lighter, please, just a gentle scratch.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: pos-scr-higher-01
  trajectory: scratching
  utterance: Higher. A bit higher up my arm.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-itch-up-there-02
  trajectory: scratching
  utterance: Can you move nearer my elbow? The itch is more up there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-wrist-bone-03
  trajectory: scratching
  utterance: You're right on my wrist bone, shift away from it a bit.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: stage-scr-approach-01
  trajectory: scratching
  utterance: Go slower when you're coming towards me, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-leave-02
  trajectory: scratching
  utterance: Once you're done you can pull away quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: *id001
- id: multi-scr-harder-quicker-01
  trajectory: scratching
  utterance: Harder and quicker, please, it's driving me mad.
  expect:
    outcome: change
    force: {at: all, factor: up}
    velocity: {at: all, factor: up}
- id: multi-scr-up-softer-02
  trajectory: scratching
  utterance: Move up toward my elbow a little and don't press so hard.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
    force: {at: all, factor: down}
- id: multi-scr-slower-higher-03
  trajectory: scratching
  utterance: Slower, and scratch further up, nearer the elbow.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-too-much-01
  trajectory: scratching
  history:
  - {utterance: Scratch harder., reply: "global:\n    force: 2.0\nI'm scratching harder."}
  utterance: Ooh, that's too much now, back off a little.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.95]
- id: hist-scr-further-still-02
  trajectory: scratching
  history:
  - {utterance: 'Higher up my arm, please.', reply: "left elbow:\n    attract: 2.0\nI'm moving up your arm."}
  utterance: Further still.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: hist-scr-slower-still-03
  trajectory: scratching
  history:
  - {utterance: Scratch a bit slower., reply: "global:\n    velocity: 1/1.5\nI'm scratching a bit slower."}
  utterance: Better, but slower still.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-scr-clarify-answer-04
  trajectory: scratching
  history:
  - {utterance: 'Hmm, that''s not quite right.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's more towards my elbow that itches.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-hard-her-01
  trajectory: scratching
  utterance: scratch a bit hard her please
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: asr-scr-el-bow-02
  trajectory: scratching
  utterance: move further up to my el bow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: asr-scr-to-slow-03
  trajectory: scratching
  utterance: its to slow can you speed it up
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-scr-enough-01
  trajectory: scratching
  utterance: Oh stop now, that's enough scratching.
  expect: {outcome: stop}
- id: stop-scr-so-slowly-02
  trajectory: scratching
  utterance: Stop going so slowly, will you?
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: stop-scr-tell-you-03
  trajectory: scratching
  utterance: Keep going, I'll tell you when you can stop.
  expect: {outcome: ignore}
- id: clar-scr-not-where-01
  trajectory: scratching
  utterance: No, that's not where I meant.
  expect: {outcome: clarify}
- id: clar-scr-not-right-love-02
  trajectory: scratching
  utterance: It doesn't feel right, love.
  expect: {outcome: clarify}
- id: ign-scr-heavenly-01
  trajectory: scratching
  utterance: Oh, that's heavenly, that is.
  expect: {outcome: ignore}
- id: ign-scr-football-02
  trajectory: scratching
  utterance: Did you catch the match on the telly last night?
  expect: {outcome: ignore}
- id: imp-scr-ankle-01
  trajectory: scratching
  utterance: Could you do my ankle after this? That's itchy too.
  expect: {outcome: no_change}
