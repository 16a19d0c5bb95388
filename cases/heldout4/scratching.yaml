# cases/heldout4: held-back set, never tune on it (see README.md)
cases:
- id: vel-scr-01
  trajectory: scratching
  utterance: Quicker strokes would be better.
  expect:
    outcome: change
    velocity: {at: all, factor: up}
- id: vel-scr-02
  trajectory: scratching
  utterance: Ooh, slow right down, that's way too fast.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.33, 0.56]
- id: vel-scr-03
  trajectory: scratching
  utterance: Could you go twenty percent slower?
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.78, 0.86]
- id: vel-scr-04
  trajectory: scratching
  utterance: Go on, speed it up a tiny bit.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [1.05, 1.6]
- id: frc-scr-01
  trajectory: scratching
  utterance: Dig in a bit more, it's really itchy.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 2.0]
- id: frc-scr-02
  trajectory: scratching
  utterance: Gentler, you're going to scratch my skin off.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-03
  trajectory: scratching
  utterance: Press three times as hard.
  expect:
    outcome: change
    force:
      at: all
      factor: [2.85, 3.0]
- id: frc-scr-04
  trajectory: scratching
  utterance: Not so heavy-handed.
  expect:
    outcome: change
    force: {at: all, factor: down}
- id: frc-scr-05
  trajectory: scratching
  utterance: You're barely touching me, I can hardly feel it.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: pos-scr-01
  trajectory: scratching
  utterance: The itch is further up my arm.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-02
  trajectory: scratching
  utterance: A bit nearer the elbow, that's where it itches.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: pos-scr-03
  trajectory: scratching
  utterance: Move off my wrist a little, the bone's right there.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      away_from: left wrist
- id: pos-scr-04
  trajectory: scratching
  utterance: Right on the wrist itself, please.
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left wrist
- id: stage-scr-01
  trajectory: scratching
  utterance: Come in slower before you start scratching.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-02
  trajectory: scratching
  utterance: When you've finished, you can whizz back out quicker.
  expect:
    outcome: change
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: stage-scr-03
  trajectory: scratching
  utterance: Don't rush over to me at the beginning.
  expect:
    outcome: change
    velocity:
      at: [1, 2]
      factor: down
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: multi-scr-01
  trajectory: scratching
  utterance: Harder and faster, it's driving me mad.
  expect:
    outcome: change
    force: {at: all, factor: up}
    velocity: {at: all, factor: up}
- id: multi-scr-02
  trajectory: scratching
  utterance: Slow down a little and go a bit closer to my elbow.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
    position:
      at: {near: left wrist}
      toward: left elbow
- id: multi-scr-03
  trajectory: scratching
  utterance: Softer please, and you can leave faster when you're done.
  expect:
    outcome: change
    force: {at: all, factor: down}
    velocity:
      at: [13, 14]
      factor: up
      unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
- id: hist-scr-01
  trajectory: scratching
  history:
  - utterance: Scratch harder.
    reply: "global:\n    force: 2.0\nI'm scratching harder."
  utterance: Bit more.
  expect:
    outcome: change
    force:
      at: all
      factor: [1.05, 1.8]
- id: hist-scr-02
  trajectory: scratching
  history:
  - utterance: Go faster.
    reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
  utterance: Too much, back it off a little.
  expect:
    outcome: change
    velocity:
      at: all
      factor: [0.6, 0.95]
- id: hist-scr-03
  trajectory: scratching
  history:
  - utterance: Ugh, that's not it.
    reply: "global:\n    clarification: true\nWhat would you like me to change?"
  utterance: It needs to be firmer.
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-01
  trajectory: scratching
  utterance: can you press hard her
  expect:
    outcome: change
    force: {at: all, factor: up}
- id: asr-scr-02
  trajectory: scratching
  utterance: slow were please
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: asr-scr-03
  trajectory: scratching
  utterance: move to word my elbow
  expect:
    outcome: change
    position:
      at: {near: left wrist}
      toward: left elbow
- id: stop-scr-01
  trajectory: scratching
  utterance: Okay, that's lovely, you can stop now.
  expect: {outcome: stop}
- id: stop-scr-02
  trajectory: scratching
  utterance: Whoa whoa, stop.
  expect: {outcome: stop}
- id: stop-scr-03
  trajectory: scratching
  utterance: Don't stop, it's just getting good.
  expect: {outcome: no_change}
- id: stop-scr-04
  trajectory: scratching
  utterance: Stop scratching so fast, you'll rub it raw.
  expect:
    outcome: change
    velocity: {at: all, factor: down}
- id: clar-scr-01
  trajectory: scratching
  utterance: Nah, that's not doing it for me.
  expect: {outcome: clarify}
- id: clar-scr-02
  trajectory: scratching
  utterance: Something about that feels wrong.
  expect: {outcome: clarify}
- id: ign-scr-01
  trajectory: scratching
  utterance: Did you watch the match last night?
  expect: {outcome: no_change}
- id: ign-scr-02
  trajectory: scratching
  utterance: My grandson set this thing up for me.
  expect: {outcome: ignore}
- id: imp-scr-01
  trajectory: scratching
  utterance: Could you do the middle of my back next?
  expect: {outcome: no_change}
