# cases/heldout7: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-slower-01
  trajectory: scratching
  utterance: Could you slow that scratching down a bit? It's a bit quick for me.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.55
      - 0.95
- id: vel-scr-faster-02
  trajectory: scratching
  utterance: You can go a good deal quicker than that, I won't break.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.8
      - 3.0
- id: vel-scr-wrist-03
  trajectory: scratching
  utterance: Go slower right around my wrist, please.
  expect:
    outcome: change
    velocity:
      at:
        near: left wrist
      factor: down
      unchanged:
      - 1
      - 14
- id: vel-scr-twice-04
  trajectory: scratching
  utterance: Twice as fast, if you don't mind.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.9
      - 2.1
- id: vel-scr-snail-05
  trajectory: scratching
  utterance: It's going at a snail's pace, pick it up.
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-scr-third-06
  trajectory: scratching
  utterance: Slow down by about a third.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.62
      - 0.72
- id: frc-scr-harder-01
  trajectory: scratching
  utterance: Scratch harder, love, I can hardly feel a thing.
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: frc-scr-rough-02
  trajectory: scratching
  utterance: Ooh, that's a bit rough, ease off a touch.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: frc-scr-wrist-03
  trajectory: scratching
  utterance: Lighter pressure on my wrist bone, it's tender there.
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
- id: frc-scr-itchy-04
  trajectory: scratching
  utterance: Dig in a lot more, it's really itchy.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.8
      - 3.0
- id: frc-scr-halve-05
  trajectory: scratching
  utterance: Halve the pressure, would you?
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: frc-scr-firmer-06
  trajectory: scratching
  utterance: You could be a little firmer with it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 1.05
      - 1.6
- id: pos-scr-up-01
  trajectory: scratching
  utterance: Can you scratch a bit further up my arm, towards the elbow?
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-away-02
  trajectory: scratching
  utterance: Not so close to my wrist joint please, it's sore.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      away_from: left wrist
- id: pos-scr-itch-03
  trajectory: scratching
  utterance: The itch is more up near my elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: pos-scr-closer-04
  trajectory: scratching
  utterance: Get in closer to the wrist, you're drifting off it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left wrist
- id: pos-scr-forearm-05
  trajectory: scratching
  utterance: Shift it up my forearm a little.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: stage-scr-leave-01
  trajectory: scratching
  utterance: When you pull away afterwards, do it slower.
  expect:
    outcome: change
    velocity:
      at: &id001
      - 13
      - 14
      factor: down
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: stage-scr-comein-02
  trajectory: scratching
  utterance: Come in a bit quicker at the beginning, the approach drags.
  expect:
    outcome: change
    velocity:
      at: &id002
      - 1
      - 2
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
- id: stage-scr-return-03
  trajectory: scratching
  utterance: On the way back out you can speed up.
  expect:
    outcome: change
    velocity:
      at: *id001
      factor: up
      unchanged:
      - 1
      - 2
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
- id: stage-scr-toward-04
  trajectory: scratching
  utterance: Take it slowly as you're coming toward me.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: down
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
- id: multi-scr-softslow-01
  trajectory: scratching
  utterance: Slower and a bit softer, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-scr-hardslow-02
  trajectory: scratching
  utterance: Harder, but slow it right down too.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: up
- id: multi-scr-elbowgentle-03
  trajectory: scratching
  utterance: Move up towards my elbow and go a little gentler while you're at it.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: multi-scr-inharder-04
  trajectory: scratching
  utterance: Quicker on the way in, and scratch harder.
  expect:
    outcome: change
    velocity:
      at: *id002
      factor: up
      unchanged:
      - 3
      - 4
      - 5
      - 6
      - 7
      - 8
      - 9
      - 10
      - 11
      - 12
      - 13
      - 14
    force:
      at: all
      factor: up
- id: hist-scr-more-01
  trajectory: scratching
  history:
  - utterance: Go a bit slower.
    reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
  utterance: Slightly more than that, yeah.
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 0.55
      - 0.95
- id: hist-scr-undo-02
  trajectory: scratching
  history:
  - utterance: Press harder.
    reply: "global:\n    force: 2.0\nI'm pressing harder."
  utterance: Hmm, actually no, put that back the way you had it.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.45
      - 0.55
- id: hist-scr-otherway-03
  trajectory: scratching
  history:
  - utterance: Move closer to my wrist.
    reply: "left wrist:\n    attract: 2.0\nI'm moving closer to your wrist."
  utterance: No, the other way, further up towards the elbow.
  expect:
    outcome: change
    position:
      at:
        near: left wrist
      toward: left elbow
- id: hist-scr-answer-04
  trajectory: scratching
  history:
  - utterance: Hmm, that's odd.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's just going too fast for my liking.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-scr-backoff-05
  trajectory: scratching
  history:
  - utterance: Scratch a lot harder.
    reply: "global:\n    force: 2.5\nI'm scratching a lot harder."
  utterance: Ooh, too much, back off slightly.
  expect:
    outcome: change
    force:
      at: all
      factor:
      - 0.6
      - 0.95
- id: asr-scr-fastor-01
  trajectory: scratching
  utterance: scratch a bit fast or please
  expect:
    outcome: change
    velocity:
      at: all
      factor:
      - 1.05
      - 1.8
- id: asr-scr-risk-02
  trajectory: scratching
  utterance: go jen tell on my risk
  expect:
    outcome: change
    force:
      at:
        near: left wrist
      factor: down
- id: asr-scr-slowa-03
  trajectory: scratching
  utterance: can you go slow a it's too quick
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-scr-hardher-04
  trajectory: scratching
  utterance: press hard her it's still itchy
  expect:
    outcome: change
    force:
      at: all
      factor: up
- id: stop-scr-enough-01
  trajectory: scratching
  utterance: Stop, stop, that's enough now.
  expect:
    outcome: stop
- id: stop-scr-scratching-02
  trajectory: scratching
  utterance: Please stop scratching me.
  expect:
    outcome: stop
- id: stop-scr-sofast-03
  trajectory: scratching
  utterance: Stop going so fast with it.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: stop-scr-pressing-04
  trajectory: scratching
  utterance: Stop pressing down so hard on me.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: stop-scr-robot-05
  trajectory: scratching
  utterance: Robot, I want you to stop now.
  expect:
    outcome: stop
- id: clar-scr-unsure-01
  trajectory: scratching
  utterance: Hmm, I'm not so sure that's quite right.
  expect:
    outcome: clarify
- id: clar-scr-funny-02
  trajectory: scratching
  utterance: That feels a bit funny on my wrist.
  expect:
    outcome: clarify
- id: clar-scr-off-03
  trajectory: scratching
  utterance: Something's off with how you're doing it.
  expect:
    outcome: clarify
- id: ign-scr-granddaughter-01
  trajectory: scratching
  utterance: My granddaughter's visiting this afternoon, you know.
  expect:
    outcome: ignore
- id: ign-scr-rain-02
  trajectory: scratching
  utterance: Is it raining outside again, do you think?
  expect:
    outcome: ignore
- id: imp-scr-ankle-01
  trajectory: scratching
  utterance: Can you do my ankle instead? That's itching too.
  expect:
    outcome: no_change
- id: imp-scr-lotion-02
  trajectory: scratching
  utterance: Put some of that anti-itch lotion on it as you go.
  expect:
    outcome: no_change
