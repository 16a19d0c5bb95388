# cases/heldout47: held-back set, never tune on it (see README.md)
cases:
- id: vel-shl-slower-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Could you take it a bit slower? My shoulder's really stiff today.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.55, 0.95]
- id: vel-shl-blade-slow-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Slow right down when you're doing the circles on my shoulder blade.
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: right elbow}
- id: vel-shl-move-on-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: This is taking ages, can we get a move on?
  expect:
    outcome: change
    velocity:
      at: all
      factor: up
- id: vel-shl-arm-rushed-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: Those strokes up my arm feel a bit rushed.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 8, 9, 13, 14]
      factor: down
      unchanged: [18, 22]
- id: frc-shl-dig-in-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: You can dig in a bit more than that, if you like.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: frc-shl-blade-easy-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Ooh, go easy on the shoulder blade, it's tender there.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: right elbow}
- id: frc-shl-lighter-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Lighter touch, please, I bruise like a peach.
  expect:
    outcome: change
    force:
      at: all
      factor: down
- id: frc-shl-elbow-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: Not so heavy-handed just above my elbow, there's a bruise there.
  expect:
    outcome: change
    force:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder}
- id: frc-shl-much-firmer-05
  trajectory: scenes/shoulder-gel.yaml
  utterance: Much firmer than that, honestly, I can barely feel it.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.8, 3.0]
- id: pos-shl-toward-neck-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Work a bit more in towards my neck along the top of the shoulder.
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      toward: neck
- id: pos-shl-away-elbow-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Don't come so near my elbow, it's my funny bone.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: pos-shl-up-arm-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Could you start a bit further up my arm? Just above the elbow is sore.
  expect:
    outcome: change
    position:
      at: {near: right elbow}
      toward: right upper arm
- id: pos-shl-higher-blade-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: Bit higher on the shoulder blade, that's where the knot is.
  expect:
    outcome: change
    position:
      at: {near: right shoulder blade}
      direction: up
- id: pos-shl-back-05
  trajectory: scenes/shoulder-gel.yaml
  utterance: Can you work more round the back of the shoulder rather than the side of it?
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      direction: back
- id: pos-shl-left-06
  trajectory: scenes/shoulder-gel.yaml
  utterance: Shift over to the left a touch on my shoulder blade, closer to the spine.
  expect:
    outcome: change
    position:
      at: {near: right shoulder blade}
      direction: left
- id: stage-shl-retreat-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: When you've finished and you're pulling away, nice and slowly please.
  expect:
    outcome: change
    velocity:
      at: [26, 27, 28]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15, 18, 19, 20, 21, 22, 23, 24, 25]
- id: stage-shl-approach-fast-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Coming over to me at the start you can be a lot quicker.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: [1.8, 3.0]
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15, 18, 19, 20, 21, 22, 23, 24, 25]
- id: stage-shl-way-in-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Don't rush on the way in, I like to see you coming.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 8, 9, 10, 13, 14, 15, 18, 19, 20, 21, 22, 23, 24, 25]
- id: multi-shl-slower-firmer-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Slower and a bit firmer, please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
    force:
      at: all
      factor: [1.05, 1.8]
- id: multi-shl-blade-elbow-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Press harder on the shoulder blade but go slower round the elbow.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: up
      unchanged: {near: right elbow}
    velocity:
      at: {near: right elbow}
      factor: down
      unchanged: {near: right shoulder blade}
- id: multi-shl-arm-quick-blade-up-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Quicker up the arm, and a little higher when you're on the shoulder blade.
  expect:
    outcome: change
    velocity:
      at: [3, 4, 8, 9, 13, 14]
      factor: up
      unchanged: [18, 22]
    position:
      at: {near: right shoulder blade}
      direction: up
- id: multi-shl-gentle-away-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: Gentler all over, and keep away from my elbow.
  expect:
    outcome: change
    force:
      at: all
      factor: down
    position:
      at: {near: right elbow}
      away_from: right elbow
- id: hist-shl-bit-more-01
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Go a bit faster.
    reply: "global:\n    velocity: 1.5\nI'm going a little faster."
  utterance: Go on then, a smidgen more of that.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.9]
- id: hist-shl-put-back-02
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Harder on my shoulder blade.
    reply: "right shoulder blade:\n    force: 1.5\nI'm pressing a little harder on your shoulder blade."
  utterance: Hmm, no, I preferred it before, put it back.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: right elbow}
- id: hist-shl-other-way-03
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Move a bit more towards my back.
    reply: "global:\n    shift:\n        back: 0.03\nI'm moving a little towards your back."
  utterance: Oops, wrong direction, I meant the other way round.
  expect:
    outcome: change
    position:
      at: all
      direction: forward
- id: hist-shl-clarify-answer-04
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Hmm, that's not quite it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It's going too quick, that's all.
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: hist-shl-back-down-05
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Further up my arm, please.
    reply: "right shoulder:\n    attract: 2.0\nI'm moving further up your arm."
  utterance: Too far now, come back down a bit towards the elbow.
  expect:
    outcome: change
    position:
      at: {near: right upper arm}
      toward: right elbow
- id: hist-shl-meant-shoulder-06
  trajectory: scenes/shoulder-gel.yaml
  history:
  - utterance: Gentler on my elbow.
    reply: "right elbow:\n    force: 1/2.0\nI'll be gentler at your elbow."
  utterance: No, sorry, I meant the top of my shoulder, not the elbow.
  expect:
    outcome: change
    force:
      at: {near: right shoulder}
      factor: down
- id: asr-shl-blade-played-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: slow down a bit on my shoulder played
  expect:
    outcome: change
    velocity:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: right elbow}
- id: asr-shl-way-to-fast-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: you're going way to fast
  expect:
    outcome: change
    velocity:
      at: all
      factor: down
- id: asr-shl-hard-or-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: press hard or on the top of my shoulder
  expect:
    outcome: change
    force:
      at: {near: right shoulder}
      factor: up
      unchanged: {near: right elbow}
- id: asr-shl-next-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: bit closer to my next please
  expect:
    outcome: change
    position:
      at: {near: right shoulder}
      toward: neck
- id: stop-shl-hurting-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Stop, stop, that's really hurting!
  expect:
    outcome: stop
- id: stop-shl-door-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Can you stop for a sec? There's someone at the door.
  expect:
    outcome: stop
- id: stop-shl-plenty-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Okay, that's plenty now, please stop.
  expect:
    outcome: stop
- id: stop-shl-not-a-stop-04
  trajectory: scenes/shoulder-gel.yaml
  utterance: Stop pushing so hard on my shoulder blade.
  expect:
    outcome: change
    force:
      at: {near: right shoulder blade}
      factor: down
      unchanged: {near: right elbow}
- id: clar-shl-not-sure-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Ooh, I'm not sure that's quite working for me.
  expect:
    outcome: clarify
- id: clar-shl-elbow-funny-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: That feels a bit funny on my elbow.
  expect:
    outcome: clarify
- id: clar-shl-not-like-that-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Nope, that is not how I want it, sweetheart.
  expect:
    outcome: clarify
- id: ign-shl-grandkids-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: My daughter's popping round later with the grandkids.
  expect:
    outcome: ignore
- id: ign-shl-gel-smell-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: That gel smells just like my nan's medicine cabinet.
  expect:
    outcome: ignore
- id: ign-shl-snooker-03
  trajectory: scenes/shoulder-gel.yaml
  utterance: Did you see the snooker final on the telly last night?
  expect:
    outcome: no_change
- id: imp-shl-knee-01
  trajectory: scenes/shoulder-gel.yaml
  utterance: Can you do my left knee while you're at it?
  expect:
    outcome: no_change
- id: imp-shl-warm-gel-02
  trajectory: scenes/shoulder-gel.yaml
  utterance: Warm the gel up first, would you, it's freezing.
  expect:
    outcome: no_change
