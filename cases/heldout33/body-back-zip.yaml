# cases/heldout33: held-back set, never tune on it (see README.md)
cases:
  - id: vel-zip-hurry-01
    trajectory: scenes/back-zip.yaml
    utterance: "Hurry up a bit, the taxi's waiting outside."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 2.1]}
  - id: vel-zip-steady-02
    trajectory: scenes/back-zip.yaml
    utterance: "Steady on, you're going too fast."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-zip-neck-03
    trajectory: scenes/back-zip.yaml
    utterance: "Slow right down at the top near my neck, that's where it always sticks."
    expect:
      outcome: change
      velocity: {at: {near: back of the neck}, factor: down, unchanged: {near: lower back}}
  - id: vel-zip-snail-04
    trajectory: scenes/back-zip.yaml
    utterance: "Speed it up, you're going at a snail's pace."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-zip-third-05
    trajectory: scenes/back-zip.yaml
    utterance: "Knock about a third off the speed."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.75]}
  - id: frc-zip-firmer-01
    trajectory: scenes/back-zip.yaml
    utterance: "Press a bit more firmly, the fabric's bunching up."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.7]}
  - id: frc-zip-heavy-02
    trajectory: scenes/back-zip.yaml
    utterance: "Not so heavy-handed, love."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-zip-neck-03
    trajectory: scenes/back-zip.yaml
    utterance: "Go easy at the top, by my neck."
    expect:
      outcome: change
      force: {at: {near: back of the neck}, factor: down, unchanged: {near: lower back}}
  - id: frc-zip-bottom-04
    trajectory: scenes/back-zip.yaml
    utterance: "You could hold the bottom of the zip a bit tighter, it keeps slipping."
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: up, unchanged: {near: back of the neck}}
  - id: frc-zip-half-05
    trajectory: scenes/back-zip.yaml
    utterance: "Half the pressure, please."
    expect:
      outcome: change
      force: {at: all, factor: [0.45, 0.55]}
  - id: pos-zip-left-01
    trajectory: scenes/back-zip.yaml
    utterance: "You're a bit off to the right, come left a touch."
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: pos-zip-hook-lower-02
    trajectory: scenes/back-zip.yaml
    utterance: "Bit lower with the hook, you're catching my hairline."
    expect:
      outcome: change
      position: {at: {near: back of the neck}, direction: down}
  - id: pos-zip-neck-away-03
    trajectory: scenes/back-zip.yaml
    utterance: "Not so close to the back of my neck."
    expect:
      outcome: change
      position: {at: {near: back of the neck}, away_from: back of the neck}
  - id: pos-zip-right-04
    trajectory: scenes/back-zip.yaml
    utterance: "Can you go a little further to my right?"
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: pos-zip-neck-toward-05
    trajectory: scenes/back-zip.yaml
    utterance: "Take it right up to the top of my neck."
    expect:
      outcome: change
      position: {at: {near: upper back}, toward: back of the neck}
  - id: pos-zip-higher-06
    trajectory: scenes/back-zip.yaml
    utterance: "A bit higher up my back, please."
    expect:
      outcome: change
      position: {at: {near: lower back}, direction: up}
  - id: stage-zip-approach-01
    trajectory: scenes/back-zip.yaml
    utterance: "On your way in, a bit slower please, you made me jump."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: [0.5, 0.95], unchanged: [3, 4, 5, 6, 7, 10, 11, 12]}
  - id: stage-zip-retreat-02
    trajectory: scenes/back-zip.yaml
    utterance: "When you back off at the end, you can go faster."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12]}
  - id: stage-zip-retreat-03
    trajectory: scenes/back-zip.yaml
    utterance: "Could you pull away a bit more gently when you're done?"
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 7, 10, 11, 12]}
  - id: multi-zip-01
    trajectory: scenes/back-zip.yaml
    utterance: "Quicker, but with a lighter touch."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: down}
  - id: multi-zip-02
    trajectory: scenes/back-zip.yaml
    utterance: "Slow down near my neck and don't press so hard there either."
    expect:
      outcome: change
      velocity: {at: {near: back of the neck}, factor: down, unchanged: {near: lower back}}
      force: {at: {near: back of the neck}, factor: down, unchanged: {near: lower back}}
  - id: multi-zip-03
    trajectory: scenes/back-zip.yaml
    utterance: "Hold it tighter at the bottom of the zip, and get a move on when you're leaving."
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: up, unchanged: {near: back of the neck}}
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 10, 11, 12]}
  - id: hist-zip-slower-01
    trajectory: scenes/back-zip.yaml
    history:
      - utterance: "Slow down a bit."
        reply: "global:\n    velocity: 1/1.5\nI'm slowing down a little."
    utterance: "Slower still, if you can."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: hist-zip-meant-right-02
    trajectory: scenes/back-zip.yaml
    history:
      - utterance: "Move a little to the left."
        reply: "global:\n    shift:\n        left: 0.02\nI'm moving a little to your left."
    utterance: "Sorry, I got that wrong, I meant my right."
    expect:
      outcome: change
      position: {at: all, direction: right}
  - id: hist-zip-forget-03
    trajectory: scenes/back-zip.yaml
    history:
      - utterance: "Gentler on my lower back."
        reply: "lower back:\n    force: 1/2.0\nI'll be gentler on your lower back."
    utterance: "Forget that, it was fine as it was."
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: up, unchanged: {near: back of the neck}}
  - id: hist-zip-answer-04
    trajectory: scenes/back-zip.yaml
    history:
      - utterance: "That doesn't feel quite right."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "You're pulling too hard."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: hist-zip-touch-more-05
    trajectory: scenes/back-zip.yaml
    history:
      - utterance: "Press harder at the top."
        reply: "back of the neck:\n    force: 2.0\nI'm pressing harder at the back of your neck."
    utterance: "Just a touch more there."
    expect:
      outcome: change
      force: {at: {near: back of the neck}, factor: up, unchanged: {near: lower back}}
  - id: asr-zip-neck-01
    trajectory: scenes/back-zip.yaml
    utterance: "slow down near my next"
    expect:
      outcome: change
      velocity: {at: {near: back of the neck}, factor: down, unchanged: {near: lower back}}
  - id: asr-zip-lighter-02
    trajectory: scenes/back-zip.yaml
    utterance: "lighter press your please"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: asr-zip-quicker-03
    trajectory: scenes/back-zip.yaml
    utterance: "go a tad quick her"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.8]}
  - id: asr-zip-left-04
    trajectory: scenes/back-zip.yaml
    utterance: "bit further to the lift"
    expect:
      outcome: change
      position: {at: all, direction: left}
  - id: asr-zip-firmer-05
    trajectory: scenes/back-zip.yaml
    utterance: "hold it firm are at the bottom"
    expect:
      outcome: change
      force: {at: {near: lower back}, factor: up, unchanged: {near: back of the neck}}
  - id: stop-zip-01
    trajectory: scenes/back-zip.yaml
    utterance: "Stop! My hair's caught in the zip!"
    expect:
      outcome: stop
  - id: stop-zip-02
    trajectory: scenes/back-zip.yaml
    utterance: "Please stop for a moment, I feel a bit dizzy."
    expect:
      outcome: stop
  - id: stop-zip-03
    trajectory: scenes/back-zip.yaml
    utterance: "Hang on, hang on, stop."
    expect:
      outcome: stop
  - id: stop-zip-notstop-04
    trajectory: scenes/back-zip.yaml
    utterance: "Don't stop, you're doing ever so well."
    expect:
      outcome: no_change
  - id: clar-zip-01
    trajectory: scenes/back-zip.yaml
    utterance: "Ooh, that feels odd."
    expect:
      outcome: clarify
  - id: clar-zip-top-02
    trajectory: scenes/back-zip.yaml
    utterance: "Something's not quite right up at the top."
    expect:
      outcome: clarify
  - id: clar-zip-03
    trajectory: scenes/back-zip.yaml
    utterance: "Er, can you do it a different way?"
    expect:
      outcome: clarify
  - id: ign-zip-01
    trajectory: scenes/back-zip.yaml
    utterance: "I haven't worn this dress since my sister's wedding."
    expect:
      outcome: ignore
  - id: ign-zip-02
    trajectory: scenes/back-zip.yaml
    utterance: "What are we having for tea tonight?"
    expect:
      outcome: ignore
  - id: ign-zip-03
    trajectory: scenes/back-zip.yaml
    utterance: "Do you think this colour suits me?"
    expect:
      outcome: ignore
  - id: imp-zip-heating-01
    trajectory: scenes/back-zip.yaml
    utterance: "Could you turn the heating up a bit, I'm chilly in this dress."
    expect:
      outcome: no_change
  - id: imp-zip-knee-02
    trajectory: scenes/back-zip.yaml
    utterance: "Mind my left knee while you're at it, it's been playing up."
    expect:
      outcome: no_change
