# cases/heldout52: held-back set, never tune on it (see README.md)
cases:
- id: vel-hpad-rushing-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: You're rushing me, slow down.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-hpad-physio-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Could you go a bit quicker? I've got the physio coming at ten.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-hpad-slightly-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Could you go just a shade slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-hpad-blade-04
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Take your time over my shoulder blade.
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: lower back}
- id: vel-hpad-halfagain-05
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Half as fast again, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.4, 1.6]
- id: frc-hpad-barely-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Press it in a bit firmer, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-hpad-heavy-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: That's far too heavy on me.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.33, 0.56]
- id: frc-hpad-tender-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Lighter on my lower back, it's awfully tender there.
  expect:
    outcome: change
    force:
      at: {near: lower back}
      factor: down
      unchanged: {near: right shoulder blade}
- id: frc-hpad-knot-04
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Really lean into my shoulder blade, that's where the knot is.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: up
      unchanged: {near: lower back}
- id: frc-hpad-twenty-05
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Can you use about twenty percent less pressure?
  expect:
    outcome: change
    force:
      at: all
      factor: [0.76, 0.84]
- id: pos-hpad-left-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Could you shift it over to my left a little?
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: left
- id: pos-hpad-right-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Nudge it to the right a touch.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: right
- id: pos-hpad-base-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Lower down, dear, it's more at the base of my spine.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: down
- id: pos-hpad-upback-04
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Go a little further up my back with it.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: up
- id: pos-hpad-wrongblade-05
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: It's my left shoulder blade that's stiff, not the right one.
  expect:
    outcome: change
    position:
      at: {near: right shoulder blade}
      toward: left shoulder blade
- id: pos-hpad-bladeup-06
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: When you're on my shoulder blade, bring it up a bit higher.
  expect:
    outcome: change
    position:
      at: {near: right shoulder blade}
      direction: up
- id: stage-hpad-behind-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Come in slower, I can't see you behind me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 5, 6, 7, 11, 12, 13, 14]
- id: stage-hpad-wayoff-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Don't hang about on the way off, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [4, 5, 6, 7, 11, 12, 13, 14]
- id: stage-hpad-between-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Move faster when you're going from one spot to the other.
  expect:
    outcome: change
    velocity:
      at: [8, 9]
      factor: up
      unchanged: [4, 5, 6, 7, 11, 12, 13, 14]
- id: multi-hpad-softslow-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Gentler and slower please, I'm a bit fragile today.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-hpad-bladefirm-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Firmer on my shoulder blade, and slow down a bit there too.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: up
      unchanged: {near: lower back}
    velocity:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: lower back}
- id: multi-hpad-leftout-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Slide it a bit to the left and go a little quicker on your way out.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: left
    velocity:
      at: [15, 16]
      factor: [1.05, 1.6]
      unchanged: [4, 5, 6, 7, 11, 12, 13, 14]
- id: hist-hpad-smidge-01
  trajectory: scenes/lumbar-heat-pad.yaml
  history:
  - {utterance: Slide it to the left a bit., reply: "global:\n    shift:\n        left: 0.02\nI'm moving a bit to your left."}
  utterance: Go on, a smidge further.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: left
- id: hist-hpad-undo-02
  trajectory: scenes/lumbar-heat-pad.yaml
  history:
  - {utterance: 'Harder, please.', reply: "global:\n    force: 2.0\nI'm pressing harder."}
  utterance: Ooh, no, that's too much, put it back to where you had it.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.4, 0.6]
- id: hist-hpad-alsoblade-03
  trajectory: scenes/lumbar-heat-pad.yaml
  history:
  - {utterance: Slower on my lower back., reply: "lower back:\n    velocity: 1/2.0\nI'm going slower at your lower back."}
  utterance: And the same on my shoulder blade.
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: lower back}
- id: hist-hpad-answer-04
  trajectory: scenes/lumbar-heat-pad.yaml
  history:
  - {utterance: 'Mm, that''s a bit odd.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's digging into me too much.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-hpad-otherway-05
  trajectory: scenes/lumbar-heat-pad.yaml
  history:
  - {utterance: Move it a little to the right., reply: "global:\n    shift:\n        right: 0.02\nI'm moving a little to your right."}
  utterance: No, wrong way, the other side.
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: left
- id: asr-hpad-lift-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: a bit more too the lift please
  expect:
    outcome: change
    position:
      at: {near: lower back}
      direction: left
- id: asr-hpad-lowerbag-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: gentle or on my lower bag
  expect:
    outcome: change
    force:
      at: {near: lower back}
      factor: down
      unchanged: {near: right shoulder blade}
- id: asr-hpad-fasther-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: you can go fast her on the way back
  expect:
    outcome: change
    velocity:
      at: [15, 16]
      factor: up
      unchanged: [4, 5, 6, 7, 11, 12, 13, 14]
- id: asr-hpad-played-04
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: harder on my shoulder played
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: up
      unchanged: {near: lower back}
- id: asr-hpad-easeof-05
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: ease of the pressure a bit
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.95]
- id: stop-hpad-hot-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Stop! Ooh, that's too hot.
  expect: {outcome: stop}
- id: stop-hpad-phone-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Stop please, my phone's going.
  expect: {outcome: stop}
- id: stop-hpad-cough-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Oh stop, stop, I need to cough.
  expect: {outcome: stop}
- id: stop-hpad-dontstop-04
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Don't stop, that's doing me the world of good.
  expect: {outcome: no_change}
- id: clar-hpad-dontlike-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Oh, I don't much like that.
  expect: {outcome: clarify}
- id: clar-hpad-strange-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: That's a strange feeling on my shoulder blade.
  expect: {outcome: clarify}
- id: clar-hpad-spot-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: I'm not sure that's the right spot.
  expect: {outcome: clarify}
- id: ign-hpad-wardrobe-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: My back's been playing up ever since I moved that wardrobe.
  expect: {outcome: ignore}
- id: ign-hpad-rain-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Listen to that rain coming down.
  expect: {outcome: ignore}
- id: ign-hpad-ta-03
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Ta very much, that's lovely.
  expect: {outcome: ignore}
- id: imp-hpad-heat-01
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Can you turn the heat up on it?
  expect: {outcome: no_change}
- id: imp-hpad-knee-02
  trajectory: scenes/lumbar-heat-pad.yaml
  utterance: Do my left knee next, would you.
  expect: {outcome: no_change}
