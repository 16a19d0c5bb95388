# cases/heldout42: held-back set, never tune on it (see README.md)
cases:
- id: vel-blush-slower-touch-01
  trajectory: scenes/blusher.yaml
  utterance: Ooh, could you slow down just a touch, dear?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: vel-blush-much-slower-02
  trajectory: scenes/blusher.yaml
  utterance: You're flicking that brush about like there's a fire on, much slower please.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-blush-bit-quicker-03
  trajectory: scenes/blusher.yaml
  utterance: Bit quicker, love, the taxi's coming at eleven.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: vel-blush-get-a-move-on-04
  trajectory: scenes/blusher.yaml
  utterance: You can get a move on with it, honestly, I won't flinch.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-blush-right-cheek-slower-05
  trajectory: scenes/blusher.yaml
  utterance: Go slower over my right cheek so I can watch in the mirror.
  expect:
    outcome: change
    velocity:
      at: {near: right cheek}
      factor: down
      unchanged: [1, 18]
- id: frc-blush-heavy-handed-01
  trajectory: scenes/blusher.yaml
  utterance: That's a bit heavy-handed, lighter please.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-blush-hardly-feel-02
  trajectory: scenes/blusher.yaml
  utterance: I can hardly feel the brush, you could press a little more.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
- id: frc-blush-half-pressure-03
  trajectory: scenes/blusher.yaml
  utterance: Half the pressure, please, my skin's gone very thin these days.
  expect:
    outcome: change
    force:
      at: all
      factor: [0.45, 0.55]
- id: frc-blush-left-way-too-hard-04
  trajectory: scenes/blusher.yaml
  utterance: Way too hard on the left cheek, you'll have me looking bruised.
  expect:
    outcome: change
    force:
      at: {near: left cheek}
      factor: [0.33, 0.56]
- id: frc-blush-firmer-blend-05
  trajectory: scenes/blusher.yaml
  utterance: Firmer strokes, it's not blending in at all.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: pos-blush-left-eye-away-01
  trajectory: scenes/blusher.yaml
  utterance: You're getting awfully close to my left eye with that thing.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      away_from: left eye
- id: pos-blush-toward-ears-02
  trajectory: scenes/blusher.yaml
  utterance: Sweep it out more towards my ears, that's where it's meant to go.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      toward: left ear
- id: pos-blush-smidge-higher-03
  trajectory: scenes/blusher.yaml
  utterance: A smidge higher, up on the cheekbone proper.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      direction: up
- id: pos-blush-lower-jaw-04
  trajectory: scenes/blusher.yaml
  utterance: Bring it down a bit lower, nearer the jaw, it's sitting too high.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      direction: down
- id: pos-blush-more-left-05
  trajectory: scenes/blusher.yaml
  utterance: More over to my left, you're missing the side of my face.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      direction: left
- id: pos-blush-off-nose-06
  trajectory: scenes/blusher.yaml
  utterance: Keep the brush off my nose, it makes me want to sneeze.
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: nose
- id: stage-blush-approach-slower-01
  trajectory: scenes/blusher.yaml
  utterance: Don't come at my face so fast to start with, it makes me blink.
  expect:
    outcome: change
    velocity:
      at: [2]
      factor: down
      unchanged: &id001 [3, 4, 5, 6, 7, 8, 11, 12, 13, 14, 15, 16]
- id: stage-blush-leave-quicker-02
  trajectory: scenes/blusher.yaml
  utterance: When you're finished and pulling away, you can go quicker.
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: up
      unchanged: *id001
- id: stage-blush-leave-slower-03
  trajectory: scenes/blusher.yaml
  utterance: Go slower when you take the brush away at the end.
  expect:
    outcome: change
    velocity:
      at: [17]
      factor: down
      unchanged: *id001
- id: multi-blush-slower-lighter-01
  trajectory: scenes/blusher.yaml
  utterance: Slower, and not so heavy, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
    force: {at: all, factor: down}
- id: multi-blush-quicker-softer-right-02
  trajectory: scenes/blusher.yaml
  utterance: Speed up a little but go softer on my right cheek.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
    force:
      at: {near: right cheek}
      factor: down
- id: multi-blush-harder-higher-03
  trajectory: scenes/blusher.yaml
  utterance: Press a touch harder and take it a little higher.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.6]
    position:
      at: {near: left cheek}
      direction: up
- id: hist-blush-even-slower-01
  trajectory: scenes/blusher.yaml
  history:
  - {utterance: 'Slow down a bit, will you?', reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."}
  utterance: Mm, slower still, please.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: hist-blush-undo-left-soft-02
  trajectory: scenes/blusher.yaml
  history:
  - {utterance: Gentler on my left cheek., reply: "left cheek:\n    force: 1/2.0\nI'll be gentler on your left cheek."}
  utterance: Ah, now I can't feel it at all, put it back how it was.
  expect:
    outcome: change
    force:
      at: {near: left cheek}
      factor: [1.7, 2.3]
- id: hist-blush-answer-lighter-03
  trajectory: scenes/blusher.yaml
  history:
  - {utterance: 'Hmm, I''m not keen on that.', reply: "global:\n    clarification: true\nWhat would you like me to change?"}
  utterance: It's scratching, just use a lighter touch.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: hist-blush-meant-right-04
  trajectory: scenes/blusher.yaml
  history:
  - {utterance: Go slower on my left cheek., reply: "left cheek:\n    velocity: 1/2.0\nI'll go slower on your left cheek."}
  utterance: Sorry, no, I meant the right cheek.
  expect:
    outcome: change
    velocity:
      at: {near: right cheek}
      factor: down
      unchanged: [1, 18]
- id: hist-blush-higher-again-05
  trajectory: scenes/blusher.yaml
  history:
  - {utterance: A little bit higher., reply: "global:\n    shift:\n        up: 0.015\nI'm moving a little higher."}
  utterance: Go on, a touch more again.
  expect:
    outcome: change
    position:
      at: {near: left cheek}
      direction: up
- id: asr-blush-slow-her-01
  trajectory: scenes/blusher.yaml
  utterance: slow her with the brush please
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-blush-jen-tell-02
  trajectory: scenes/blusher.yaml
  utterance: be more jen tell on my cheeks
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: asr-blush-two-close-eye-03
  trajectory: scenes/blusher.yaml
  utterance: your two close to my right I
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      away_from: right eye
- id: asr-blush-hire-cheek-bones-04
  trajectory: scenes/blusher.yaml
  utterance: a bit hire up on the cheek bones
  expect:
    outcome: change
    position:
      at: {near: right cheek}
      direction: up
- id: asr-blush-fast-or-05
  trajectory: scenes/blusher.yaml
  utterance: little fast or if you don't mind
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: stop-blush-powder-eye-01
  trajectory: scenes/blusher.yaml
  utterance: Stop, stop, I think I've got powder in my eye!
  expect: {outcome: stop}
- id: stop-blush-sneeze-02
  trajectory: scenes/blusher.yaml
  utterance: Hold on, please stop for a second, I need to sneeze.
  expect: {outcome: stop}
- id: stop-blush-plenty-03
  trajectory: scenes/blusher.yaml
  utterance: Okay stop now, that's plenty of colour.
  expect: {outcome: stop}
- id: stop-blush-not-stop-dabbing-04
  trajectory: scenes/blusher.yaml
  utterance: Can you stop dabbing so hard, it stings a bit.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: clar-blush-not-sure-01
  trajectory: scenes/blusher.yaml
  utterance: Ooh, I'm not sure I like that, dear.
  expect: {outcome: clarify}
- id: clar-blush-left-off-02
  trajectory: scenes/blusher.yaml
  utterance: Hmm, something feels off on my left cheek.
  expect: {outcome: clarify}
- id: clar-blush-daughter-03
  trajectory: scenes/blusher.yaml
  utterance: No, no, that's not how my daughter does it.
  expect: {outcome: clarify}
- id: ign-blush-wedding-01
  trajectory: scenes/blusher.yaml
  utterance: My granddaughter's getting married on Saturday, you know.
  expect: {outcome: ignore}
- id: ign-blush-rose-or-peach-02
  trajectory: scenes/blusher.yaml
  utterance: Is that the rose one or the peach one?
  expect: {outcome: no_change}
- id: ign-blush-used-to-03
  trajectory: scenes/blusher.yaml
  utterance: I used to do my own face every morning before work.
  expect: {outcome: ignore}
- id: imp-blush-pinker-01
  trajectory: scenes/blusher.yaml
  utterance: Could you make it a bit pinker?
  expect: {outcome: no_change}
- id: imp-blush-neck-too-02
  trajectory: scenes/blusher.yaml
  utterance: Put a bit on my neck too, would you?
  expect: {outcome: no_change}
