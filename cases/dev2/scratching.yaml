# dev2: scratching (built-in). Strokes 3-12 near the left wrist; approach 1-2, retreat 13-14.

cases:
  - id: frc-s2-whole-lot-harder
    trajectory: scratching
    utterance: "Scratch a whole lot harder."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.8, 3.0]}}
  - id: frc-s2-not-hard-enough
    trajectory: scratching
    utterance: "That's not hard enough."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: frc-s2-too-gentle
    trajectory: scratching
    utterance: "You're too gentle."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: frc-s2-so-much-lighter
    trajectory: scratching
    utterance: "So much lighter, please."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.33, 0.6]}}
  - id: frc-s2-wondering-tiny
    trajectory: scratching
    utterance: "I was wondering if you could press a tiny bit harder."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.35]}}
  - id: vel-s2-way-too-slow
    trajectory: scratching
    utterance: "Way too slow."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.8, 3.0]}}
  - id: vel-s2-touch-quicker
    trajectory: scratching
    utterance: "Just a touch quicker."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.05, 1.35]}}
  - id: vel-s2-dont-rush-it
    trajectory: scratching
    utterance: "Don't rush it."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-s2-dragging-bit
    trajectory: scratching
    utterance: "It's dragging on a bit, go quicker."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: pos-s2-up-toward-elbow
    trajectory: scratching
    utterance: "Work your way up toward my elbow."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: stage-s2-come-in
    trajectory: scratching
    utterance: "Slow down as you come in."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: stage-s2-very-beginning
    trajectory: scratching
    utterance: "A bit faster at the very beginning."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": [1.05, 1.6], "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: stage-s2-once-done
    trajectory: scratching
    utterance: "Once you're done, go faster."
    expect: {"outcome": "change", "velocity": {"at": [13, 14], "factor": "up", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: stage-s2-heading-back
    trajectory: scratching
    utterance: "Slower while heading back."
    expect: {"outcome": "change", "velocity": {"at": [13, 14], "factor": "down", "unchanged": [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: asr-s2-hard-or
    trajectory: scratching
    utterance: "scratch hard or"
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: asr-s2-bit-fast-or
    trajectory: scratching
    utterance: "a bit fast or"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.05, 1.6]}}
  - id: asr-s2-jen-tiller
    trajectory: scratching
    utterance: "be more jentle"
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: hist-s2-bit-more-please
    trajectory: scratching
    history:
      - utterance: "Harder."
        reply: "global:\n    force: 2.0\nI'll press harder."
    utterance: "Bit more please."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.05, 1.6]}}
  - id: hist-s2-halfway-back
    trajectory: scratching
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'll go faster."
    utterance: "Go halfway back."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.5, 0.95]}}
  - id: hist-s2-now-too-much
    trajectory: scratching
    history:
      - utterance: "Much harder."
        reply: "global:\n    force: 2.5\nI'll press much harder."
    utterance: "Now that's too much."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.4, 0.95]}}
  - id: hist-s2-meant-opposite
    trajectory: scratching
    history:
      - utterance: "Slower."
        reply: "global:\n    velocity: 1/2.0\nI'll go slower."
    utterance: "I meant the opposite."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.5, 3.0]}}
  - id: hist-s2-reduce-speed-slightly
    trajectory: scratching
    history:
      - utterance: "Speed up."
        reply: "global:\n    velocity: 2.0\nI'll speed up."
    utterance: "Reduce that a little."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}}
  - id: stop-s2-halt-please
    trajectory: scratching
    utterance: "Halt, please."
    expect: {"outcome": "stop"}
  - id: stop-s2-not-rubbing-fast
    trajectory: scratching
    utterance: "Stop rubbing so fast."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: clar-s2-not-what-wanted
    trajectory: scratching
    utterance: "That isn't quite what I wanted."
    expect: {"outcome": "clarify"}
  - id: ign-s2-drink-water
    trajectory: scratching
    utterance: "The nurse said I should drink more water."
    expect: {"outcome": "no_change"}
