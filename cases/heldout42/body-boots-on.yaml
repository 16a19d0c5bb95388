# cases/heldout42: held-back set, never tune on it (see README.md)
cases:
- id: vel-boot-steady-01
  trajectory: scenes/boots-on.yaml
  utterance: Steady on, slow it down a bit, my legs aren't what they were.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-boot-far-too-quick-02
  trajectory: scenes/boots-on.yaml
  utterance: Goodness, that's far too quick, slow right down.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-boot-crack-on-03
  trajectory: scenes/boots-on.yaml
  utterance: Crack on, a bit faster than that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-boot-twice-04
  trajectory: scenes/boots-on.yaml
  utterance: Twice as fast would be fine by me.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.9, 2.1]
- id: vel-boot-left-ankle-slower-05
  trajectory: scenes/boots-on.yaml
  utterance: Go slower round my left ankle, please, so I can keep my foot straight.
  expect:
    outcome: change
    velocity:
      at: {near: left ankle}
      factor: down
      unchanged: {near: right ankle}
- id: frc-boot-yank-01
  trajectory: scenes/boots-on.yaml
  utterance: Don't yank on them so hard.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-boot-proper-shove-02
  trajectory: scenes/boots-on.yaml
  utterance: It needs a proper shove, pull a lot harder.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: frc-boot-fraction-firmer-03
  trajectory: scenes/boots-on.yaml
  utterance: Just a fraction firmer, they're not quite going on.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-boot-right-toes-corn-04
  trajectory: scenes/boots-on.yaml
  utterance: Less pressure over my right toes, I've got a corn there.
  expect:
    outcome: change
    force:
      at: {near: right toes}
      factor: down
      unchanged: {near: right knee}
- id: frc-boot-knees-gentler-05
  trajectory: scenes/boots-on.yaml
  utterance: Gentler up by my knees when you get to the top.
  expect:
    outcome: change
    force:
      at: {near: right knee}
      factor: down
      unchanged: {near: right toes}
- id: pos-boot-further-up-calf-01
  trajectory: scenes/boots-on.yaml
  utterance: Pull the top up a bit further, it's sitting too low on my calf.
  expect:
    outcome: change
    position:
      at: {near: right calf}
      toward: right knee
- id: pos-boot-not-so-far-up-02
  trajectory: scenes/boots-on.yaml
  utterance: Not so far up, it's rubbing the back of my knee.
  expect:
    outcome: change
    position:
      at: {near: right knee}
      away_from: right knee
- id: pos-boot-left-big-toe-03
  trajectory: scenes/boots-on.yaml
  utterance: Keep away from my left big toe, the nail's ingrown.
  expect:
    outcome: change
    position:
      at: {near: left toes}
      away_from: left toes
- id: pos-boot-closer-calf-04
  trajectory: scenes/boots-on.yaml
  utterance: Come in closer to my leg going up the calf, it's flapping about.
  expect:
    outcome: change
    position:
      at: {near: right calf}
      toward: right calf
- id: pos-boot-lower-down-calf-05
  trajectory: scenes/boots-on.yaml
  utterance: Not quite so high up my calf, bring it down a touch.
  expect:
    outcome: change
    position:
      at: {near: right calf}
      toward: right ankle
- id: pos-boot-right-ankle-room-06
  trajectory: scenes/boots-on.yaml
  utterance: Give the bony bit of my right ankle a bit more room.
  expect:
    outcome: change
    position:
      at: {near: right ankle}
      away_from: right ankle
- id: stage-boot-approach-slower-01
  trajectory: scenes/boots-on.yaml
  utterance: Slow down when you first bring the boot to my foot.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11]
- id: stage-boot-whizz-off-02
  trajectory: scenes/boots-on.yaml
  utterance: Once you've finished with both, you can whizz off a bit quicker.
  expect:
    outcome: change
    velocity:
      at: [23]
      factor: [1.05, 1.6]
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 21, 22]
- id: stage-boot-back-off-slowly-03
  trajectory: scenes/boots-on.yaml
  utterance: When you back off at the end, do it more slowly.
  expect:
    outcome: change
    velocity:
      at: [23]
      factor: down
      unchanged: *id001
- id: multi-boot-left-ankle-slow-gentle-01
  trajectory: scenes/boots-on.yaml
  utterance: Slower and gentler round my left ankle.
  expect:
    outcome: change
    velocity:
      at: {near: left ankle}
      factor: down
      unchanged: {near: right ankle}
    force:
      at: {near: left ankle}
      factor: down
      unchanged: {near: right ankle}
- id: multi-boot-quicker-less-tugging-02
  trajectory: scenes/boots-on.yaml
  utterance: Bit quicker, and not so much tugging.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force: {at: all, factor: down}
- id: multi-boot-harder-off-knee-03
  trajectory: scenes/boots-on.yaml
  utterance: Pull harder, but keep it off the back of my knee.
  expect:
    outcome: change
    force: {at: all, factor: up}
    position:
      at: {near: right knee}
      away_from: right knee
- id: hist-boot-undo-harder-01
  trajectory: scenes/boots-on.yaml
  history:
  - {utterance: Pull a bit harder., reply: "global:\n    force: 1.5\nI'm pulling a little harder."}
  utterance: Oof, too much, go back to what it was.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.6, 0.72]
- id: hist-boot-same-right-02
  trajectory: scenes/boots-on.yaml
  history:
  - {utterance: Slower round my left ankle., reply: "left ankle:\n    velocity: 1/2.0\nI'll go slower around your left ankle."}
  utterance: And the same on the right one, please.
  expect:
    outcome: change
    velocity:
      at: {near: right ankle}
      factor: down
      unchanged: {near: left ankle}
- id: hist-boot-answer-too-fast-03
  trajectory: scenes/boots-on.yaml
  history:
  - {utterance: 'Ugh, I don''t like that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: You're going too fast for me.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-boot-more-up-04
  trajectory: scenes/boots-on.yaml
  history:
  - {utterance: Take it a bit higher up my leg., reply: "right knee:\n    attract: 1.5\nleft knee:\n    attract: 1.5\nI'll take it a little higher up your leg."}
  utterance: A little bit more, nearly there.
  expect:
    outcome: change
    position:
      at: {near: right calf}
      toward: right knee
- id: hist-boot-other-way-05
  trajectory: scenes/boots-on.yaml
  history:
  - {utterance: Go a bit faster., reply: "global:\n    velocity: 1.5\nI'm going a little faster."}
  utterance: No, the other way, I meant slower.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-boot-left-uncle-01
  trajectory: scenes/boots-on.yaml
  utterance: slow down by my left uncle
  expect:
    outcome: change
    velocity:
      at: {near: left ankle}
      factor: down
      unchanged: {near: right ankle}
- id: asr-boot-jen-tler-02
  trajectory: scenes/boots-on.yaml
  utterance: be jen tler pulling them on
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-boot-quick-her-03
  trajectory: scenes/boots-on.yaml
  utterance: quick her if you can
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: asr-boot-hire-up-leg-04
  trajectory: scenes/boots-on.yaml
  utterance: hire up my leg with the top of it
  expect:
    outcome: change
    position:
      at: {near: right calf}
      toward: right knee
- id: asr-boot-easy-tows-05
  trajectory: scenes/boots-on.yaml
  utterance: easy on my tows
  expect:
    outcome: change
    force:
      at: {near: right toes}
      factor: down
      unchanged: {near: right knee}
- id: stop-boot-pinching-01
  trajectory: scenes/boots-on.yaml
  utterance: Stop! It's pinching my foot.
  expect: {outcome: stop}
- id: stop-boot-cramp-02
  trajectory: scenes/boots-on.yaml
  utterance: Oh, stop please, I've got cramp in my calf.
  expect: {outcome: stop}
- id: stop-boot-loo-03
  trajectory: scenes/boots-on.yaml
  utterance: Right, can you stop that now, I need the loo.
  expect: {outcome: stop}
- id: stop-boot-not-dont-stop-04
  trajectory: scenes/boots-on.yaml
  utterance: Don't stop, you're doing grand, keep going.
  expect: {outcome: ignore}
- id: clar-boot-left-foot-01
  trajectory: scenes/boots-on.yaml
  utterance: That doesn't feel right on my left foot.
  expect: {outcome: clarify}
- id: clar-boot-not-like-that-02
  trajectory: scenes/boots-on.yaml
  utterance: Ooh, not like that, no.
  expect: {outcome: clarify}
- id: clar-boot-not-happy-03
  trajectory: scenes/boots-on.yaml
  utterance: Hmm, I'm not happy with how that's going.
  expect: {outcome: clarify}
- id: ign-boot-christmas-01
  trajectory: scenes/boots-on.yaml
  utterance: I haven't had these boots on since Christmas.
  expect: {outcome: ignore}
- id: ign-boot-feet-swell-02
  trajectory: scenes/boots-on.yaml
  utterance: My feet always swell up by the afternoon.
  expect: {outcome: no_change}
- id: ign-boot-snooker-03
  trajectory: scenes/boots-on.yaml
  utterance: Did you catch the snooker final last night?
  expect: {outcome: ignore}
- id: imp-boot-zips-01
  trajectory: scenes/boots-on.yaml
  utterance: Can you do the zips up too while you're down there?
  expect: {outcome: no_change}
- id: imp-boot-hip-02
  trajectory: scenes/boots-on.yaml
  utterance: Watch my hip, it's the replacement one.
  expect: {outcome: no_change}
