# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
- id: vel-btn-rushing-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: You're rushing me, slow down a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-btn-minibus-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: Could you get a move on? I'll miss the minibus at this rate.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-btn-neck-much-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Much slower round my neck, please, it makes me nervous.
  expect:
    outcome: change
    velocity:
      at: {closest: neck, count: 1}
      factor: [0.33, 0.6]
      unchanged: {near: belly button}
- id: vel-btn-third-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Could you do the buttons about a third quicker than this?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.25, 1.42]
- id: vel-btn-forever-05
  trajectory: scenes/shirt-buttons.yaml
  utterance: Honestly, this is taking forever.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: frc-btn-breastbone-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: You're pressing on my breastbone a bit much.
  expect:
    outcome: change
    force:
      at: {near: breastbone}
      factor: down
      unchanged: [3, 8]
- id: frc-btn-stiff-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: Push harder, the buttonholes on this shirt are ever so stiff.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-btn-throat-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Go gently by my throat, please.
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: belly button}
- id: frc-btn-bottom-smidge-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Just a smidge more pressure on the bottom buttons.
  expect:
    outcome: change
    force:
      at: {closest: belly button, count: 1}
      factor: [1.03, 1.6]
      unchanged: {near: neck}
- id: frc-btn-mattress-05
  trajectory: scenes/shirt-buttons.yaml
  utterance: Use a lot less force, it's a shirt, not a mattress.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: pos-btn-right-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: You're a touch too far to the left, the buttons are more over to my right.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8]
      direction: right
- id: pos-btn-higher-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: A bit higher, love, you've missed the top button.
  expect:
    outcome: change
    position:
      at: {near: neck}
      direction: up
- id: pos-btn-chin-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Don't come so close to my chin.
  expect:
    outcome: change
    position:
      at: [3]
      away_from: chin
- id: pos-btn-chest-closer-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Come in a bit closer to my chest, you're missing the buttonholes.
  expect:
    outcome: change
    position:
      at: {near: breastbone}
      toward: breastbone
- id: pos-btn-forward-05
  trajectory: scenes/shirt-buttons.yaml
  utterance: Could you work a couple of centimetres further forward? You're right up against me.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8]
      direction: forward
- id: stage-btn-approach-slow-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: Come towards me more slowly, you gave me a fright just then.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8]
- id: stage-btn-leave-quick-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: When you've done the last button you can move off quicker.
  expect:
    outcome: change
    velocity:
      at: [10, 11]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8]
- id: stage-btn-backoff-slow-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Slow right down when you back away at the end.
  expect:
    outcome: change
    velocity:
      at: [10, 11]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8]
- id: stage-btn-approach-fast-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Speed up coming over to me, it's only the buttons you need to take your time on.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8]
- id: multi-btn-neck-slow-soft-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: Slower and gentler near my neck.
  expect:
    outcome: change
    velocity:
      at: {near: neck}
      factor: down
      unchanged: {near: belly button}
    force:
      at: {near: neck}
      factor: down
      unchanged: {near: belly button}
- id: multi-btn-right-lighter-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: A bit to the right and a bit lighter, please.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8]
      direction: right
    force:
      at: all
      factor: [0.6, 0.95]
- id: multi-btn-faster-tummy-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Faster overall, but don't press so hard on my tummy.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: {near: belly button}
      factor: down
      unchanged: {near: neck}
- id: multi-btn-approach-chin-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Come in slower and keep well away from my chin.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8]
    position:
      at: [3]
      away_from: chin
- id: hist-btn-left-more-01
  trajectory: scenes/shirt-buttons.yaml
  history:
  - utterance: Move a bit to the left.
    reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
  utterance: A touch more that way, nearly there.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8]
      direction: left
- id: hist-btn-undo-neck-02
  trajectory: scenes/shirt-buttons.yaml
  history:
  - utterance: Gentler on my neck.
    reply: "neck:\n    force: 1/2.0\nI'll be gentler at your neck."
  utterance: Actually, forget that, it was fine as it was.
  expect:
    outcome: change
    force:
      at: {near: neck}
      factor: up
      unchanged: {near: belly button}
- id: hist-btn-even-slower-03
  trajectory: scenes/shirt-buttons.yaml
  history:
  - utterance: Go slower.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Even slower than that, I want to watch how you do it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-btn-clarify-chin-04
  trajectory: scenes/shirt-buttons.yaml
  history:
  - utterance: That's not right.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: You keep bumping my chin with it.
  expect:
    outcome: change
    position:
      at: [3]
      away_from: chin
- id: hist-btn-halfway-back-05
  trajectory: scenes/shirt-buttons.yaml
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing twice as hard."
  utterance: Oops, that's too much now, come back about halfway.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.85]
- id: asr-btn-buy-neck-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: slow down buy my neck
  expect:
    outcome: change
    velocity:
      at: {near: neck}
      factor: down
      unchanged: {near: belly button}
- id: asr-btn-breast-bone-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: your pressing to hard on my breast bone
  expect:
    outcome: change
    force:
      at: {near: breastbone}
      factor: down
      unchanged: [3, 8]
- id: asr-btn-write-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: a bit more to the write
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 6, 7, 8]
      direction: right
- id: asr-btn-mine-chin-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: mine my chin
  expect:
    outcome: change
    position:
      at: [3]
      away_from: chin
- id: asr-btn-belly-but-in-05
  trajectory: scenes/shirt-buttons.yaml
  utterance: gentle on my belly but in
  expect:
    outcome: change
    force:
      at: {near: belly button}
      factor: down
      unchanged: {near: neck}
- id: stop-btn-necklace-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: Stop, you've caught my necklace!
  expect:
    outcome: stop
- id: stop-btn-wrong-hole-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: Whoa, stop right now, that's the wrong hole.
  expect:
    outcome: stop
- id: stop-btn-not-poking-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: Stop poking me under the chin.
  expect:
    outcome: change
    position:
      at: [3]
      away_from: chin
- id: stop-btn-not-rushing-04
  trajectory: scenes/shirt-buttons.yaml
  utterance: Stop rushing, there's no hurry this morning.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: clar-btn-notsure-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: Ooh, I'm not sure I like that, pet.
  expect:
    outcome: clarify
- id: clar-btn-neck-funny-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: That feels a bit funny around my neck.
  expect:
    outcome: clarify
- id: clar-btn-all-wrong-03
  trajectory: scenes/shirt-buttons.yaml
  utterance: No, no, you're going about it all wrong, dear.
  expect:
    outcome: clarify
- id: ign-btn-husband-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: This was my husband's favourite shirt, you know.
  expect:
    outcome: ignore
- id: ign-btn-tea-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: Mum, your tea's going cold on the side.
  expect:
    outcome: ignore
- id: imp-btn-shoelaces-01
  trajectory: scenes/shirt-buttons.yaml
  utterance: Can you do my shoelaces up after this?
  expect:
    outcome: no_change
- id: imp-btn-cuffs-02
  trajectory: scenes/shirt-buttons.yaml
  utterance: Do the buttons on my cuffs as well.
  expect:
    outcome: no_change
