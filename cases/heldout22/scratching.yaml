# cases/heldout22: held-back set, never tune on it (see README.md)
cases:
  - id: vel-scr-frantic-01
    trajectory: scratching
    utterance: "That's a bit frantic, could you slow it right down?"
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: vel-scr-pace-02
    trajectory: scratching
    utterance: "C'mon, you can pick up the pace some."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
  - id: vel-scr-half-03
    trajectory: scratching
    utterance: "Go at half the speed, would you?"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.47, 0.53]}
  - id: vel-scr-threetimes-04
    trajectory: scratching
    utterance: "Speed it up to three times what it is now."
    expect:
      outcome: change
      velocity: {at: all, factor: [2.4, 3.05]}
  - id: frc-scr-hardly-01
    trajectory: scratching
    utterance: "Scratch harder, I can hardly feel it."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: frc-scr-skinoff-02
    trajectory: scratching
    utterance: "Ow, lighter, you'll have the skin off me."
    expect:
      outcome: change
      force: {at: all, factor: down}
  - id: frc-scr-fraction-03
    trajectory: scratching
    utterance: "Just a fraction firmer if you can."
    expect:
      outcome: change
      force: {at: all, factor: [1.05, 1.6]}
  - id: pos-scr-itchbyelbow-01
    trajectory: scratching
    utterance: "It's more up by the elbow where it's itching, love."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: pos-scr-wristbone-02
    trajectory: scratching
    utterance: "Keep off the wrist bone, it's tender."
    expect:
      outcome: change
      position: {at: {near: left wrist}, away_from: left wrist}
  - id: stage-scr-dawdle-01
    trajectory: scratching
    utterance: "Don't dawdle on the way in, just get to the itchy bit."
    expect:
      outcome: change
      velocity: {at: [1, 2], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: stage-scr-pullaway-02
    trajectory: scratching
    utterance: "Slow down when you're pulling away afterwards."
    expect:
      outcome: change
      velocity: {at: [13, 14], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}
  - id: multi-scr-drivingmad-01
    trajectory: scratching
    utterance: "Faster and harder, it's driving me mad."
    expect:
      outcome: change
      velocity: {at: all, factor: up}
      force: {at: all, factor: up}
  - id: multi-scr-gentle-up-02
    trajectory: scratching
    utterance: "A bit more gently, and move up towards the elbow."
    expect:
      outcome: change
      force: {at: all, factor: [0.6, 0.95]}
      position: {at: {near: left wrist}, toward: left elbow}
  - id: multi-scr-slow-firm-03
    trajectory: scratching
    utterance: "Slow down, but press a touch harder."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
      force: {at: all, factor: [1.05, 1.6]}
  - id: hist-scr-evenharder-01
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Ooh yes, even harder than that."
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: hist-scr-scrapthat-02
    trajectory: scratching
    history:
      - utterance: "Go faster."
        reply: "global:\n    velocity: 2.0\nI'm going twice as fast."
    utterance: "Ah, scrap that, I liked it better the way it was going."
    expect:
      outcome: change
      velocity: {at: all, factor: [0.4, 0.6]}
  - id: hist-scr-answer-03
    trajectory: scratching
    history:
      - utterance: "Hmm, that's not it."
        reply: "global:\n    clarification: true\nWhat would you like me to change?"
    utterance: "It needs to be a lot softer."
    expect:
      outcome: change
      force: {at: all, factor: [0.33, 0.56]}
  - id: hist-scr-further-04
    trajectory: scratching
    history:
      - utterance: "Go higher up my arm."
        reply: "left elbow:\n    attract: 2.0\nI'm moving up your arm toward your elbow."
    utterance: "A smidge further again."
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: asr-scr-hardher-01
    trajectory: scratching
    utterance: "can you scratch hard her"
    expect:
      outcome: change
      force: {at: all, factor: up}
  - id: asr-scr-tofast-02
    trajectory: scratching
    utterance: "slow down a bit its to fast"
    expect:
      outcome: change
      velocity: {at: all, factor: [0.5, 0.95]}
  - id: asr-scr-towards-03
    trajectory: scratching
    utterance: "can you move up to wards my elbow"
    expect:
      outcome: change
      position: {at: {near: left wrist}, toward: left elbow}
  - id: stop-scr-donethetrick-01
    trajectory: scratching
    utterance: "Okay, you can stop now, that's done the trick."
    expect:
      outcome: stop
  - id: stop-scr-triple-02
    trajectory: scratching
    utterance: "okay stop stop stop"
    expect:
      outcome: stop
  - id: stop-scr-dizzy-03
    trajectory: scratching
    utterance: "Stop going so fast, you're making me dizzy."
    expect:
      outcome: change
      velocity: {at: all, factor: down}
  - id: stop-scr-dontyoudare-04
    trajectory: scratching
    utterance: "Ooh, don't you dare stop, that's the very spot."
    expect:
      outcome: ignore
  - id: clar-scr-notthatway-01
    trajectory: scratching
    utterance: "No, not that way, pet."
    expect:
      outcome: clarify
  - id: clar-scr-notdoingit-02
    trajectory: scratching
    utterance: "Mm, no, that's not really doing it."
    expect:
      outcome: clarify
  - id: ign-scr-kevin-01
    trajectory: scratching
    utterance: "Our Kevin's got a new job down at the bus depot, did I tell you?"
    expect:
      outcome: ignore
  - id: imp-scr-ankle-01
    trajectory: scratching
    utterance: "My ankle's itchy too, can you get that?"
    expect:
      outcome: no_change
