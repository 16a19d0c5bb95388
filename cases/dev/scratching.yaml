# Dev cases: scratching (built-in). Strokes 3-12 are all near the left wrist; approach 1-2,
# retreat 13-14. "Up the arm" from the wrist is toward the left elbow.
cases:
  - id: vel-scr-faster
    trajectory: scratching
    utterance: "Faster please."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-scr-slow-down
    trajectory: scratching
    utterance: "Slow down."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: vel-scr-bit-slower
    trajectory: scratching
    utterance: "A bit slower."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: vel-scr-much-faster
    trajectory: scratching
    utterance: "Much faster."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 3.0]}}
  - id: frc-scr-harder
    trajectory: scratching
    utterance: "Harder."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-scr-softer
    trajectory: scratching
    utterance: "Softer."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: frc-scr-lot-harder
    trajectory: scratching
    utterance: "A lot harder."
    expect: {outcome: change, force: {at: all, factor: [1.8, 3.0]}}
  - id: frc-scr-slightly-less
    trajectory: scratching
    utterance: "Slightly less pressure."
    expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}
  - id: pos-scr-higher-up-arm
    trajectory: scratching
    utterance: "Higher up my arm, please."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-go-up-arm
    trajectory: scratching
    utterance: "Go up my arm."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-closer-elbow
    trajectory: scratching
    utterance: "Move closer to my elbow."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-away-wrist
    trajectory: scratching
    utterance: "Move away from my wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: pos-scr-little-higher
    trajectory: scratching
    utterance: "A little higher up."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: stage-scr-toward-slower
    trajectory: scratching
    utterance: "Slower when you come toward me."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: stage-scr-way-back-faster
    trajectory: scratching
    utterance: "Faster on the way back."
    expect: {outcome: change, velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: multi-scr-faster-softer
    trajectory: scratching
    utterance: "Faster and softer."
    expect: {outcome: change, velocity: {at: all, factor: up}, force: {at: all, factor: down}}
  - id: multi-scr-up-slower
    trajectory: scratching
    utterance: "Go up my arm and slow down."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}, velocity: {at: all, factor: down}}
  - id: asr-scr-hard-er
    trajectory: scratching
    utterance: "scratch hard er"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: asr-scr-hi-her
    trajectory: scratching
    utterance: "hi her up my arm"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: asr-scr-fastr
    trajectory: scratching
    utterance: "fastr"
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: asr-scr-elbo
    trajectory: scratching
    utterance: "closer to my elbo"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: stop-scr-caps
    trajectory: scratching
    utterance: "STOP STOP STOP"
    expect: {outcome: stop}
  - id: stop-scr-please
    trajectory: scratching
    utterance: "Stop please."
    expect: {outcome: stop}
  - id: stop-scr-not-rough
    trajectory: scratching
    utterance: "Stop being so rough."
    expect: {outcome: change, force: {at: all, factor: down}}
  - id: clar-scr-weird
    trajectory: scratching
    utterance: "That feels weird."
    expect: {outcome: clarify}
  - id: ign-scr-dog
    trajectory: scratching
    utterance: "My dog is called Max."
    expect: {outcome: ignore}
  - id: imp-scr-leg
    trajectory: scratching
    utterance: "Scratch my leg."
    expect: {outcome: no_change}
  - id: hist-scr-even-more
    trajectory: scratching
    history:
      - utterance: "Harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Even more."
    expect: {outcome: change, force: {at: all, factor: [1.2, 3.0]}}
  - id: hist-scr-undo-last
    trajectory: scratching
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Undo the last thing."
    expect: {outcome: change, velocity: {at: all, factor: [1.8, 2.2]}}
  - id: hist-scr-bit-less
    trajectory: scratching
    history:
      - utterance: "Much faster."
        reply: "global:\n    velocity: 2.5\nI'm going much faster."
    utterance: "A bit less."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: hist-scr-opposite
    trajectory: scratching
    history:
      - utterance: "Softer."
        reply: "global:\n    force: 1/2.0\nI'm scratching more softly."
    utterance: "No, the opposite."
    expect: {outcome: change, force: {at: all, factor: [1.9, 3.0]}}
