# cases/heldout48: held-back set, never tune on it (see README.md)
cases:
- id: vel-ank-rushing
  trajectory: scenes/ankle-wrap.yaml
  utterance: Slow it right down, you're rushing me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: vel-ank-tiny-bit-faster
  trajectory: scenes/ankle-wrap.yaml
  utterance: A tiny bit faster would be good.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-ank-three-times
  trajectory: scenes/ankle-wrap.yaml
  utterance: Can you go three times as fast? This is taking forever.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 3.05]
- id: vel-ank-easy-ankle-bone
  trajectory: scenes/ankle-wrap.yaml
  utterance: Easy does it over the ankle bone, go slower there.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: [1, 15, 16, 17, 18]
- id: vel-ank-zip-shin
  trajectory: scenes/ankle-wrap.yaml
  utterance: You can zip along a bit on the shin part.
  expect:
    outcome: change
    velocity:
      at: {near: right shin}
      factor: up
      unchanged: {near: right foot}
- id: frc-ank-still-wrinkly
  trajectory: scenes/ankle-wrap.yaml
  utterance: Press it down firmer, it's still wrinkly.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: frc-ank-way-too-much-ankle
  trajectory: scenes/ankle-wrap.yaml
  utterance: Ow! Way too much pressure on the ankle.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: [0.3, 0.62]
      unchanged: [15]
- id: frc-ank-twenty-percent
  trajectory: scenes/ankle-wrap.yaml
  utterance: Go about 20 percent softer.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.77, 0.86]
- id: frc-ank-lean-top-of-foot
  trajectory: scenes/ankle-wrap.yaml
  utterance: Lean on the top of my foot a bit more.
  expect:
    outcome: change
    force:
      at: {near: right foot}
      factor: [1.05, 1.8]
      unchanged: {near: right shin}
- id: frc-ank-squash-shin
  trajectory: scenes/ankle-wrap.yaml
  utterance: Don't squash my shin quite so much.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
      unchanged: {near: right foot}
- id: pos-ank-left-little
  trajectory: scenes/ankle-wrap.yaml
  utterance: Could you shift over to the left a little?
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: pos-ank-fraction-right
  trajectory: scenes/ankle-wrap.yaml
  utterance: Nudge it a fraction to the right.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: right
- id: pos-ank-up-to-knee
  trajectory: scenes/ankle-wrap.yaml
  utterance: Carry on further up my leg, towards the knee.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      toward: right knee
- id: pos-ank-down-to-foot
  trajectory: scenes/ankle-wrap.yaml
  utterance: Work further down towards my foot.
  expect:
    outcome: change
    position:
      at: {near: right shin}
      toward: right foot
- id: pos-ank-swollen-bone
  trajectory: scenes/ankle-wrap.yaml
  utterance: Keep off the ankle bone itself, it's swollen.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: pos-ank-forward-smidge
  trajectory: scenes/ankle-wrap.yaml
  utterance: Move it all forward a smidge.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: forward
- id: stage-ank-take-your-time
  trajectory: scenes/ankle-wrap.yaml
  utterance: Take your time coming over to me at the start.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-ank-shoot-off
  trajectory: scenes/ankle-wrap.yaml
  utterance: Shoot off a bit quicker once you've finished smoothing.
  expect:
    outcome: change
    velocity:
      at: [16, 17, 18]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stage-ank-speed-up-way-in
  trajectory: scenes/ankle-wrap.yaml
  utterance: Speed up on the way in, it's only the pressing I want slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: multi-ank-firmer-shin-left
  trajectory: scenes/ankle-wrap.yaml
  utterance: Firmer on the shin, and a bit more to the left.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: up
      unchanged: {near: right foot}
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: multi-ank-slow-ease-ankle
  trajectory: scenes/ankle-wrap.yaml
  utterance: Slow down, and ease off around the ankle.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force:
      at: {near: right ankle}
      factor: down
      unchanged: [15]
- id: multi-ank-softer-faster-back
  trajectory: scenes/ankle-wrap.yaml
  utterance: Softer overall and faster on the way back.
  expect:
    outcome: change
    force: {at: all, factor: down}
    velocity:
      at: [16, 17, 18]
      factor: up
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: multi-ank-less-nearer-knee
  trajectory: scenes/ankle-wrap.yaml
  utterance: Less pressure, and carry on up nearer my knee.
  expect:
    outcome: change
    force: {at: all, factor: down}
    position:
      at: {near: right ankle}
      toward: right knee
- id: hist-ank-other-way
  trajectory: scenes/ankle-wrap.yaml
  history:
  - {utterance: Move over to the right a little., reply: "global:\n    shift:\n        right: 0.02\nI'm\
      \ moving a little to your right."}
  utterance: Not that way, dear, the other direction.
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: hist-ank-too-quick-now
  trajectory: scenes/ankle-wrap.yaml
  history:
  - {utterance: Go faster., reply: "global:\n    velocity: 2.0\nI'm going faster."}
  utterance: Ooh, that's too quick now, back off a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.45, 0.95]
- id: hist-ank-lighter-still
  trajectory: scenes/ankle-wrap.yaml
  history:
  - {utterance: Lighter on my ankle., reply: "right ankle:\n    force: 1/2.0\nI'll press more lightly\
      \ on your ankle."}
  utterance: Lighter still.
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: [15]
- id: hist-ank-answer-pushing
  trajectory: scenes/ankle-wrap.yaml
  history:
  - {utterance: That's not comfortable on my shin., reply: "global:\n    clarification: true\nWhat would\
      \ you like me to change about your shin?"}
  utterance: You're pushing far too hard there.
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: down
      unchanged: {near: right foot}
- id: asr-ank-uncle
  trajectory: scenes/ankle-wrap.yaml
  utterance: easy on my uncle
  expect:
    outcome: change
    force:
      at: {near: right ankle}
      factor: down
      unchanged: [15]
- id: asr-ank-quick-her
  trajectory: scenes/ankle-wrap.yaml
  utterance: go quick her please
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-ank-lift
  trajectory: scenes/ankle-wrap.yaml
  utterance: a little more to the lift
  expect:
    outcome: change
    position:
      at: [3, 4, 5, 8, 9, 10, 13, 14, 15]
      direction: left
- id: asr-ank-firm-or-shin
  trajectory: scenes/ankle-wrap.yaml
  utterance: press firm or on the shin
  expect:
    outcome: change
    force:
      at: {near: right shin}
      factor: up
      unchanged: {near: right foot}
- id: asr-ank-slowed-down-back
  trajectory: scenes/ankle-wrap.yaml
  utterance: slowed down on the way back
  expect:
    outcome: change
    velocity:
      at: [16, 17, 18]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15]
- id: stop-ank-pinching
  trajectory: scenes/ankle-wrap.yaml
  utterance: Stop, please, it's pinching me.
  expect: {outcome: stop}
- id: stop-ank-gone-numb
  trajectory: scenes/ankle-wrap.yaml
  utterance: Oh hang on, stop a sec, my foot's gone numb.
  expect: {outcome: stop}
- id: stop-ank-want-you-to
  trajectory: scenes/ankle-wrap.yaml
  utterance: Right, I want you to stop now.
  expect: {outcome: stop}
- id: stop-ank-dont-stop
  trajectory: scenes/ankle-wrap.yaml
  utterance: Don't stop now, that's lovely and smooth.
  expect: {outcome: ignore}
- id: clar-ank-not-it
  trajectory: scenes/ankle-wrap.yaml
  utterance: Hmm, no, that's not it at all.
  expect: {outcome: clarify}
- id: clar-ank-ankle-doesnt-like
  trajectory: scenes/ankle-wrap.yaml
  utterance: My ankle doesn't like that much.
  expect: {outcome: clarify}
- id: clar-ank-peculiar
  trajectory: scenes/ankle-wrap.yaml
  utterance: That feels peculiar.
  expect: {outcome: clarify}
- id: ign-ank-bus
  trajectory: scenes/ankle-wrap.yaml
  utterance: I went over on it stepping off the bus.
  expect: {outcome: ignore}
- id: ign-ank-job-long
  trajectory: scenes/ankle-wrap.yaml
  utterance: Have you been doing this job long?
  expect: {outcome: no_change}
- id: ign-ank-physio-keep-up
  trajectory: scenes/ankle-wrap.yaml
  utterance: The physio said to keep it up for a few days.
  expect: {outcome: ignore}
- id: imp-ank-ice-pack
  trajectory: scenes/ankle-wrap.yaml
  utterance: Could you put an ice pack on it after?
  expect: {outcome: no_change}
- id: imp-ank-hip
  trajectory: scenes/ankle-wrap.yaml
  utterance: While you're at it, can you do my hip? It's been aching.
  expect: {outcome: no_change}
