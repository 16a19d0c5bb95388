# cases/heldout62: held-back set, never tune on it (see README.md)
# Part A, built-in scenario scratching. Voices: Morag, Dev, Linda, Bernie, Priya, Ray (see note: on each case).
cases:
  - id: vel-scr-slower-01
    trajectory: scratching
    note: voice Bernie
    utterance: "Jeez, you're going at it like a woodpecker, slow it way down."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.33, 0.56]}
  - id: vel-scr-number-02
    trajectory: scratching
    note: voice Dev
    utterance: "Velocity up a fifth, please."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.16, 1.24]}
  - id: vel-scr-quicker-03
    trajectory: scratching
    note: voice Priya
    utterance: "Would you mind, um, scratching a little quicker? Only if it's no bother."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.05, 1.6]}
  - id: vel-scr-wrist-04
    trajectory: scratching
    note: voice Linda
    utterance: "He'd like it slower, please, but only on the wrist part."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: [1, 14]}
  - id: frc-scr-harder-01
    trajectory: scratching
    note: voice Morag
    utterance: "Ye could dig in a wee bit harder, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: frc-scr-lighter-02
    trajectory: scratching
    note: voice Linda
    utterance: "He says it's too scratchy, can you lighten up on the pressure?"
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-lot-03
    trajectory: scratching
    note: voice Bernie
    utterance: "Can you really bear down on it? I mean properly, the itch is deep in there."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: pos-scr-upchain-01
    trajectory: scratching
    note: voice Linda
    utterance: "The itch is more up his arm, towards the elbow, could you move up a bit?"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-02
    trajectory: scratching
    note: voice Priya
    utterance: "Um, could you maybe not go quite so close to the wrist bone? I'd rather you kept off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-toward-03
    trajectory: scratching
    note: voice Dev
    utterance: "Move the contact zone proximally, toward the elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stage-scr-retreat-01
    trajectory: scratching
    note: voice Bernie
    utterance: "When you're pulling away afterwards, no need to dawdle, just zip on out of there."
    expect:
      outcome: change
      velocity: {at: [13], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-approach-02
    trajectory: scratching
    note: voice Priya
    utterance: "Could you come in a bit more slowly at the beginning, before you actually start scratching?"
    expect:
      outcome: change
      velocity: {at: [2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-numbers-01
    trajectory: scratching
    note: voice Dev
    utterance: "Half speed, double force."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
      force: {at: all, factor: [1.9, 2.1]}
  - id: multi-scr-slowfirm-02
    trajectory: scratching
    note: voice Morag
    utterance: "Slow doon a wee bit an' press a bit harder, that's the spot."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-scr-halfback-01
    trajectory: scratching
    note: voice Bernie
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh, that's a bit much now. Back it off halfway."
    expect:
      outcome: change
      force: {at: all, factor: [0.55, 0.9]}
  - id: hist-scr-again-02
    trajectory: scratching
    note: voice Linda
    history:
      - utterance: "Go slower."
        reply: "global:\n    velocity: 1/2.0\nI'm going slower."
    utterance: "Thanks, and a little more again, he says."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: hist-scr-undo-03
    trajectory: scratching
    note: voice Priya
    history:
      - utterance: "Don't go so close to my wrist."
        reply: "left wrist:\n    attract: 1/2.0\nI'm keeping further from your wrist."
    utterance: "Oh, um, actually, could you undo that? It was better before."
    expect:
      outcome: change
      position: {at: {closest: left wrist, count: 10}, toward: left wrist}
  - id: hist-scr-answer-04
    trajectory: scratching
    note: voice Dev
    history:
      - utterance: "Hmm, not quite."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "Reduce force. Slightly."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  - id: asr-scr-harder-01
    trajectory: scratching
    note: voice Ray
    utterance: "a bit hard her please"
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: asr-scr-slower-02
    trajectory: scratching
    note: voice Ray
    utterance: "could you slowed down a little there"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.6, 0.95]}
  - id: asr-scr-upchain-03
    trajectory: scratching
    note: voice Ray
    utterance: "go farther up toe words the elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-explicit-01
    trajectory: scratching
    note: voice Morag
    utterance: "Och, stop, stop, I need to blow my nose."
    expect:
      outcome: stop
  - id: stop-scr-explicit-02
    trajectory: scratching
    note: voice Dev
    utterance: "Stop. Tool's slipping."
    expect:
      outcome: stop
  - id: stop-scr-notstop-03
    trajectory: scratching
    note: voice Linda
    utterance: "Don't stop yet, he says it's still itchy."
    expect:
      outcome: no_change
  - id: clar-scr-vague-01
    trajectory: scratching
    note: voice Bernie
    utterance: "Huh. That's, uh... that's not really doing it for me."
    expect:
      outcome: clarify
  - id: clar-scr-wrist-02
    trajectory: scratching
    note: voice Priya
    utterance: "Hmm, I'm not sure, it feels kind of strange around my wrist?"
    expect:
      outcome: clarify
  - id: ign-scr-aside-01
    trajectory: scratching
    note: voice Linda
    utterance: "Dad, your programme's on at half six, don't let me forget."
    expect:
      outcome: ignore
  - id: ign-scr-thanks-02
    trajectory: scratching
    note: voice Morag
    utterance: "Ooh, that's lovely, ye've no idea how long that's been itching."
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    trajectory: scratching
    note: voice Bernie
    utterance: "Could you scratch my left ankle next? It's driving me nuts."
    expect:
      outcome: no_change
