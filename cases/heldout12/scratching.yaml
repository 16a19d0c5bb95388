# cases/heldout12: held-back set, never tune on it (see README.md)
# Writer A, built-in scratching scenario (back and forth near the left wrist).
# Contact waypoints 3-12 are all near the left wrist; approach 1 2; retreat 13 14.
# Waypoints 1 and 14 are the only ones >= 0.22 m from the wrist (force 0 there).
cases:
  # ---------------------------------------------------------------- speed
  - id: vel-scr-slower-01
    trajectory: scratching
    utterance: "Slow your scratching down, it's a bit frantic."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down}
  - id: vel-scr-faster-02
    trajectory: scratching
    utterance: "Quicker strokes would be nice, it's still itching like mad."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: up}
  - id: vel-scr-lot-03
    trajectory: scratching
    utterance: "Much, much faster than that, go on."
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 3.0]}
  - id: vel-scr-twice-05
    trajectory: scratching
    utterance: "Could you do it about twice as fast?"
    expect:
      outcome: change
      velocity: {at: all, factor: [1.8, 2.2]}
  - id: vel-scr-wrist-06
    trajectory: scratching
    utterance: "Go slower right by the wrist bone, the rest of it is fine."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: down, unchanged: [1, 14]}
  # ---------------------------------------------------------------- force
  - id: frc-scr-harder-01
    trajectory: scratching
    utterance: "Give it a proper scratch, I can barely feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-softer-02
    trajectory: scratching
    utterance: "Ow, not so rough, you'll break the skin."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-lot-03
    trajectory: scratching
    utterance: "Dig in a lot harder, it's really itchy."
    expect:
      outcome: change
      force: {at: all, factor: [1.8, 3.0]}
  - id: frc-scr-bit-04
    trajectory: scratching
    utterance: "A little less pressure, please, my skin's gone thin in my old age."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
  # ---------------------------------------------------------------- position
  - id: pos-scr-up-01
    trajectory: scratching
    utterance: "The itch is higher up, more towards my elbow."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-up-02
    trajectory: scratching
    utterance: "Move up my arm a bit, you're too low down."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-away-03
    trajectory: scratching
    utterance: "You're too near my wrist, it's ticklish, move off it a bit."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: pos-scr-closer-04
    trajectory: scratching
    utterance: "Come in closer to the wrist, that's where the spot is."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left wrist}
  # ---------------------------------------------------------------- stages
  - id: stage-scr-approach-01
    trajectory: scratching
    utterance: "Take your time coming over to my arm, there's no rush."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-retreat-02
    trajectory: scratching
    utterance: "Once you're done you can whizz back out quicker."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  # ---------------------------------------------------------------- several changes
  - id: multi-scr-01
    trajectory: scratching
    utterance: "Harder and faster, it's driving me up the wall."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-02
    trajectory: scratching
    utterance: "Slow down a touch and scratch a bit further up my arm."
    expect:
      outcome: change
      velocity: {at: {near: left wrist}, factor: [0.6, 0.95]}
      position: {at: {near: left wrist}, toward: left elbow}
  # ---------------------------------------------------------------- history
  - id: hist-scr-more-01
    trajectory: scratching
    history:
      - utterance: "Scratch a bit harder."
        reply: "global:\n    force: 1.5\nI'm scratching a bit harder."
    utterance: "Bit more still."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.8]}
  - id: hist-scr-undo-02
    trajectory: scratching
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going faster."
    utterance: "Actually, forget that, it was better before."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-scr-other-03
    trajectory: scratching
    history:
      - utterance: "Move further up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving further up your arm."
    utterance: "No, the other way, back down towards my wrist."
    expect:
      outcome: change
      position: {at: [4, 6, 8, 10, 12], toward: left wrist}
  - id: hist-scr-answer-04
    trajectory: scratching
    history:
      - utterance: "It's not quite there."
        reply: "global:\n    clarification: true\nWhere would you like me to scratch?"
    utterance: "Nearer the elbow."
    expect:
      outcome: change
      position: {at: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12], toward: left elbow}
  # ---------------------------------------------------------------- speech recognition
  - id: asr-scr-harder-01
    trajectory: scratching
    utterance: "can you scratch hard or it still itches"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-elbow-02
    trajectory: scratching
    utterance: "a little hire up towards my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-slower-03
    trajectory: scratching
    utterance: "go a bit slow were it's too quick"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  # ---------------------------------------------------------------- stops and not-stops
  - id: stop-scr-01
    trajectory: scratching
    utterance: "Stop, stop, that's plenty for today."
    expect:
      outcome: stop
  - id: stop-scr-02
    trajectory: scratching
    utterance: "Please stop, it's gone sore."
    expect:
      outcome: stop
  - id: stop-scr-03
    trajectory: scratching
    utterance: "That'll do, stop please."
    expect:
      outcome: stop
  - id: stop-scr-notstop-04
    trajectory: scratching
    utterance: "Don't stop yet, it's still itching."
    expect:
      outcome: no_change
  - id: stop-scr-notstop-05
    trajectory: scratching
    utterance: "Stop being so timid with it and scratch properly."
    expect:
      outcome: change
      force: {at: all, factor: up}
  # ---------------------------------------------------------------- unclear
  - id: clar-scr-01
    trajectory: scratching
    utterance: "Ugh, no, that's not it at all."
    expect:
      outcome: clarify
  - id: clar-scr-02
    trajectory: scratching
    utterance: "Hmm, something's not right with my wrist there."
    expect:
      outcome: clarify
  - id: clar-scr-03
    trajectory: scratching
    utterance: "I'm not so sure about this, you know."
    expect:
      outcome: clarify
  # ---------------------------------------------------------------- small talk
  - id: ign-scr-01
    trajectory: scratching
    utterance: "I think it's going to rain later, my knees are telling me."
    expect:
      outcome: ignore
  # ---------------------------------------------------------------- impossible
  - id: imp-scr-01
    trajectory: scratching
    utterance: "Could you scratch my back for me next?"
    expect:
      outcome: no_change
