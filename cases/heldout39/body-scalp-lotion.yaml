# cases/heldout39: held-back set, never tune on it (see README.md)
cases:
- id: vel-scl-rushing-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Ooh, you're rushing me a bit, can you take your time?
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: vel-scl-hairdresser-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: You can get a move on, I've got the hairdresser at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scl-touch-quicker-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Just a touch quicker, love.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-scl-way-too-fast-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: Way too fast, slow right down please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-scl-behind-ear-05
  trajectory: scenes/scalp-lotion.yaml
  utterance: Slow down when you get round behind my ear, it's a bit raw there.
  expect:
    outcome: change
    velocity:
      at:
        near: left ear
      factor: down
      unchanged: [1, 2, 6, 15]
- id: frc-scl-dab-lightly-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: That's a bit heavy, can you dab more lightly?
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-scl-hardly-feel-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: You can press a bit firmer, I can hardly feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scl-crown-ease-off-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Ow, far too hard on my crown, ease off a lot.
  expect:
    outcome: change
    force:
      at:
        near: top of the head
      factor: [0.3, 0.65]
- id: frc-scl-third-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: Reduce the contact force by about a third.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.62, 0.71]
- id: frc-scl-nape-itchy-05
  trajectory: scenes/scalp-lotion.yaml
  utterance: Bit more pressure at the nape, it's really itchy there.
  expect:
    outcome: change
    force:
      at:
        near: nape of the neck
      factor: up
      unchanged: [3, 4, 7, 8]
- id: pos-scl-missing-patch-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Could you work a bit closer in behind my ear? You're missing the patch.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      toward: left ear
- id: pos-scl-catching-ear-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: Keep off my ear a bit, you keep catching it.
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: pos-scl-over-left-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Move it over a little to my left, the sore bit's further across.
  expect:
    outcome: change
    position:
      at:
        near: top of the head
      direction: left
- id: pos-scl-hairline-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: Start a bit further forward, right at my hairline.
  expect:
    outcome: change
    position:
      at:
        near: forehead
      direction: forward
- id: pos-scl-toward-neck-05
  trajectory: scenes/scalp-lotion.yaml
  utterance: Go a bit lower down, toward my neck, that's where it flakes.
  expect:
    outcome: change
    position:
      at:
        near: back of the head
      toward: nape of the neck
- id: pos-scl-too-low-back-06
  trajectory: scenes/scalp-lotion.yaml
  utterance: You're too low at the back, come up a bit.
  expect:
    outcome: change
    position:
      at:
        near: back of the head
      direction: up
- id: stage-scl-jumpy-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: When you're coming at me at the start, slow down, it makes me jumpy.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 7, 8, 9]
- id: stage-scl-whip-away-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: You can whip away quicker once you've finished.
  expect:
    outcome: change
    velocity:
      at: [14]
      factor: up
      unchanged: [3, 4, 5, 7, 8, 9, 10, 12, 13]
- id: stage-scl-swings-face-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: It's the first bit, when the arm swings towards my face, that's too quick.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 7, 8, 9, 10, 12, 13]
- id: multi-scl-sore-today-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Slower and softer, please, my scalp's ever so sore today.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: down
- id: multi-scl-ear-else-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: Lighter behind the ear, but you can speed up everywhere else.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 7, 8]
      factor: up
    force:
      at:
        near: left ear
      factor: down
- id: multi-scl-half-twenty-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Drop the speed by half and add twenty percent to the force.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.47, 0.53]
    force:
      at: all
      factor: [1.15, 1.25]
- id: multi-scl-back-press-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: Come further back toward the back of my head and press a little more there.
  expect:
    outcome: change
    position:
      at:
        near: top of the head
      toward: back of the head
    force:
      at:
        near: back of the head
      factor: up
- id: hist-scl-lighter-still-01
  trajectory: scenes/scalp-lotion.yaml
  history:
  - utterance: Go a little lighter.
    reply: "global:\n    force: 1/1.5\nI'm pressing a little more lightly."
  utterance: Bit lighter still.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: hist-scl-how-you-were-02
  trajectory: scenes/scalp-lotion.yaml
  history:
  - utterance: Speed up.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: No, that's worse, go back to how you were.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-scl-wrong-way-03
  trajectory: scenes/scalp-lotion.yaml
  history:
  - utterance: Move a bit more to my left.
    reply: "global:\n    shift:\n        left: 0.03\nI'm moving a bit to your left."
  utterance: No, no, that's the wrong side, go the other way instead.
  expect:
    outcome: change
    position:
      at:
        near: top of the head
      direction: right
- id: hist-scl-meant-ear-04
  trajectory: scenes/scalp-lotion.yaml
  history:
  - utterance: Gentler on my forehead.
    reply: "forehead:\n    force: 1/2.0\nI'm being gentler on your forehead."
  utterance: Sorry, not my forehead, I meant behind my ear.
  expect:
    outcome: change
    force:
      at:
        near: left ear
      factor: down
- id: hist-scl-dragging-05
  trajectory: scenes/scalp-lotion.yaml
  history:
  - utterance: Hmm, that's not quite it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's dragging through my hair too quickly.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scl-gentle-her-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: could you be gentle her on the top of my head
  expect:
    outcome: change
    force:
      at:
        near: top of the head
      factor: down
- id: asr-scl-slow-a-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: go slow a please it's pulling my hair
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scl-year-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: not so close to my year
  expect:
    outcome: change
    position:
      at:
        near: left ear
      away_from: left ear
- id: asr-scl-nap-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: bit more pressure on the nap of my neck
  expect:
    outcome: change
    force:
      at:
        near: nape of the neck
      factor: up
      unchanged: [3, 4, 7, 8]
- id: stop-scl-eye-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Stop, stop, it's gone in my eye!
  expect: &id001
    outcome: stop
- id: stop-scl-sneeze-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: Please stop a moment, I need to sneeze.
  expect: *id001
- id: stop-scl-that-will-do-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Okay, that'll do, you can stop now.
  expect: *id001
- id: stop-scl-not-dabbing-04
  trajectory: scenes/scalp-lotion.yaml
  utterance: Stop dabbing so hard on my crown.
  expect:
    outcome: change
    force:
      at:
        near: top of the head
      factor: down
- id: clar-scl-not-sure-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Hmm. I'm not sure I like that, dear.
  expect: &id002
    outcome: clarify
- id: clar-scl-funny-ear-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: That feels a bit funny behind my ear.
  expect: *id002
- id: clar-scl-not-like-that-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: Ooh, no, not like that, love.
  expect: *id002
- id: ign-scl-pillowcase-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Does this stuff stain the pillowcase, do you know?
  expect: &id003
    outcome: no_change
- id: ign-scl-grandkids-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: Our Susan's bringing the little ones over on Sunday.
  expect:
    outcome: ignore
- id: ign-scl-tar-03
  trajectory: scenes/scalp-lotion.yaml
  utterance: It smells a bit like tar, this lotion.
  expect: *id003
- id: imp-scl-eyebrows-01
  trajectory: scenes/scalp-lotion.yaml
  utterance: Can you do my eyebrows while you're at it? They get flaky too.
  expect: *id003
- id: imp-scl-warm-lotion-02
  trajectory: scenes/scalp-lotion.yaml
  utterance: Could you warm the lotion up first? It's freezing.
  expect: *id003
