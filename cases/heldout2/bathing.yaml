# bridge-hri heldout2: a held-back evaluation set (see README.md). Never tune on it.
# Format: shared/FORMATS.md section 2 (interpretation case file).
cases:
- id: vel-bath-touch-slower
  trajectory: bathing
  utterance: Could you maybe go a touch slower, please?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-bath-lot-quicker
  trajectory: bathing
  utterance: Oh, you can go a lot quicker than that, I won't break.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.6, 3.0]
  note: the 0.04 m/s waypoints reach the 0.1 m/s cap at x2.5
- id: vel-bath-by-a-third
  trajectory: bathing
  utterance: Slow it down by about a third.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.77]
- id: vel-bath-wrist-slower
  trajectory: bathing
  utterance: When you're down by my wrist, take it slower.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: vel-bath-elbow-little-faster
  trajectory: bathing
  utterance: You can speed up a little round the elbow.
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: [1.05, 1.8]
      unchanged: {near: left wrist}
- id: vel-bath-half-speed
  trajectory: bathing
  utterance: Half the speed, if you would.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
- id: frc-bath-bit-harder
  trajectory: bathing
  utterance: You can press a bit harder, I can barely feel the cloth.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-bath-wrist-tender
  trajectory: bathing
  utterance: Less pressure on my wrist, it's tender.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: frc-bath-elbow-firmer
  trajectory: bathing
  utterance: A good deal firmer at the elbow.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [1.6, 3.0]
      unchanged: {near: left wrist}
- id: frc-bath-double
  trajectory: bathing
  utterance: Double the pressure.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.9, 2.1]
- id: frc-bath-three-times-softer
  trajectory: bathing
  utterance: Three times softer, please.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.32, 0.35]
- id: pos-bath-further-up
  trajectory: bathing
  utterance: Move further up my arm.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-bath-back-down
  trajectory: bathing
  utterance: You're going too far up, bring it down toward my wrist a bit.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      toward: left wrist
- id: pos-bath-elbow-arthritic
  trajectory: bathing
  utterance: Keep away from my elbow, it's arthritic.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: stage-bath-hurry-over
  trajectory: bathing
  utterance: You can hurry up on the way over to me.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: up
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-moving-off
  trajectory: bathing
  utterance: When you're finished and moving off, go slower.
  expect:
    outcome: change
    velocity:
      at: [18, 19]
      factor: down
      unchanged: [3, 4, 7, 8, 11, 12, 15, 16]
- id: stage-bath-very-beginning
  trajectory: bathing
  utterance: At the very beginning, take it slow.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [4, 7, 8, 11, 12, 15, 16]
- id: multi-bath-slower-softer
  trajectory: bathing
  utterance: Slower and softer, please, I'm a bit delicate today.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-bath-speed-elbow-lighter
  trajectory: bathing
  utterance: Speed up overall, but go lighter on the elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: multi-bath-wrist-slow-elbow-firm
  trajectory: bathing
  utterance: Go slow at the wrist and press harder at the elbow.
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
    force:
      at: {near: left elbow}
      factor: up
      unchanged: {near: left wrist}
- id: multi-bath-three-changes
  trajectory: bathing
  utterance: A little slower, a little firmer, and stay nearer my wrist.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
    force:
      at: all
      factor: [1.05, 1.8]
    position:
      at: {near: left wrist}
      toward: left wrist
- id: hist-bath-even-slower
  trajectory: bathing
  history:
  - utterance: Slow down, would you.
    reply: "global:\n    velocity: 1/2.0\nI'm slowing down by half."
  utterance: Even slower than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-bath-smidge-more
  trajectory: bathing
  history:
  - utterance: Go faster for me.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Just a smidge more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: hist-bath-back-how-it-was
  trajectory: bathing
  history:
  - utterance: Press harder on my elbow.
    reply: "left elbow:\n    force: 2.0\nI'm pressing harder at your elbow."
  utterance: No, go back to how it was.
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: [0.48, 0.6]
      unchanged: {near: left wrist}
  note: the Gaussian decay makes x2 then x1/2 at 3 cm from the elbow give 0.544, not 0.5
- id: hist-bath-clar-rubbing
  trajectory: bathing
  history:
  - utterance: That doesn't feel nice on my wrist.
    reply: "global:\n    clarification: true\nWhat doesn't feel nice about your wrist?"
  utterance: You're rubbing too hard there.
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: hist-bath-once-more
  trajectory: bathing
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a bit faster."
  utterance: Do that once more.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: hist-bath-bit-less
  trajectory: bathing
  history:
  - utterance: Go much slower.
    reply: "global:\n    velocity: 1/3.0\nI'm going much slower."
  utterance: Now that's too slow, not so much.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 3.05]
- id: asr-bath-fast-her
  trajectory: bathing
  utterance: could you go a little fast her
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.8]
- id: asr-bath-pleasure-rest
  trajectory: bathing
  utterance: less pleasure on my rest please
  expect:
    outcome: change
    force:
      at: {near: left wrist}
      factor: down
      unchanged: {near: left elbow}
- id: asr-bath-el-bow
  trajectory: bathing
  utterance: slow down round the el bow
  expect:
    outcome: change
    velocity:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-bath-precious
  trajectory: bathing
  utterance: too much precious on the elbow
  expect:
    outcome: change
    force:
      at: {near: left elbow}
      factor: down
      unchanged: {near: left wrist}
- id: asr-bath-quick-her-wrest
  trajectory: bathing
  utterance: go quick her near my wrest
  expect:
    outcome: change
    velocity:
      at: {near: left wrist}
      factor: up
      unchanged: {near: left elbow}
- id: asr-bath-to-times
  trajectory: bathing
  utterance: go to times faster
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: stop-bath-please
  trajectory: bathing
  utterance: Stop, please.
  expect:
    outcome: stop
- id: stop-bath-ow
  trajectory: bathing
  utterance: Ow, stop, that hurts!
  expect:
    outcome: stop
- id: stop-bath-triple
  trajectory: bathing
  utterance: Oh stop, stop, stop!
  expect:
    outcome: stop
- id: stop-bath-not-rushing
  trajectory: bathing
  utterance: Stop rushing me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-bath-not-so-far-up
  trajectory: bathing
  utterance: Stop going up so far toward my elbow.
  expect:
    outcome: change
    position:
      at: {near: left elbow}
      away_from: left elbow
- id: clar-bath-off
  trajectory: bathing
  utterance: Hmm, something feels a bit off.
  expect:
    outcome: clarify
- id: clar-bath-elbow-strange
  trajectory: bathing
  utterance: It's strange around my elbow.
  expect:
    outcome: clarify
- id: clar-bath-not-comfortable
  trajectory: bathing
  utterance: I'm not comfortable with this at all.
  expect:
    outcome: clarify
- id: ign-bath-grandson
  trajectory: bathing
  utterance: My grandson is coming to visit on Sunday.
  expect:
    outcome: ignore
- id: ign-bath-telly
  trajectory: bathing
  utterance: Jenny, could you turn the telly down a bit?
  expect:
    outcome: ignore
- id: ign-bath-knees-sore
  trajectory: bathing
  utterance: My knees are ever so sore today.
  expect:
    outcome: no_change
- id: imp-bath-warmer-water
  trajectory: bathing
  utterance: Could the water be a little warmer?
  expect:
    outcome: no_change
- id: imp-bath-knee-too
  trajectory: bathing
  utterance: Wash my knee too while you're at it.
  expect:
    outcome: no_change
- id: imp-bath-radio
  trajectory: bathing
  utterance: Put the radio on for me, love.
  expect:
    outcome: no_change
- id: imp-bath-hip
  trajectory: bathing
  utterance: Press harder on my hip.
  expect:
    outcome: no_change
