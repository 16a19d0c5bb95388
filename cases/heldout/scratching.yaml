# Held-back cases: scratching (built-in). Every stroke (waypoints 3-12) is near the left wrist;
# approach = 1-2, retreat = 13-14. "Up the arm" from the wrist is toward the left elbow.
cases:
  - id: vel-scr-faster
    trajectory: scratching
    utterance: "Scratch faster."
    expect: {outcome: change, velocity: {at: all, factor: up}}
  - id: vel-scr-touch-slower
    trajectory: scratching
    utterance: "Could you slow it down a touch?"
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.98]}}
  - id: vel-scr-three-times
    trajectory: scratching
    utterance: "Go three times faster."
    expect: {outcome: change, velocity: {at: all, factor: [2.4, 3.0]}}
  - id: frc-scr-harder
    trajectory: scratching
    utterance: "Scratch harder."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-scr-tickles
    trajectory: scratching
    utterance: "Too light, it tickles."
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: frc-scr-ease-up-little
    trajectory: scratching
    utterance: "Ease up on the pressure a little."
    expect: {outcome: change, force: {at: all, factor: [0.6, 0.95]}}
  - id: frc-scr-much-less
    trajectory: scratching
    utterance: "Much less force."
    expect: {outcome: change, force: {at: all, factor: [0.33, 0.55]}}
  - id: pos-scr-bit-higher-arm
    trajectory: scratching
    utterance: "A bit higher up my arm."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-up-toward-elbow
    trajectory: scratching
    utterance: "Move up toward my elbow."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-itch-further-up
    trajectory: scratching
    utterance: "The itch is further up."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: pos-scr-not-close-wrist
    trajectory: scratching
    utterance: "Not so close to my wrist."
    expect: {outcome: change, position: {at: {near: left wrist}, away_from: left wrist}}
  - id: pos-scr-closer-elbow
    trajectory: scratching
    utterance: "Scratch closer to the elbow."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: stage-scr-leave-faster
    trajectory: scratching
    utterance: "When you're done, move away faster."
    expect: {outcome: change, velocity: {at: [13, 14], factor: up, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: stage-scr-come-in-slower
    trajectory: scratching
    utterance: "Come in slower at the start."
    expect: {outcome: change, velocity: {at: [1, 2], factor: down, unchanged: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}}
  - id: multi-scr-harder-slower
    trajectory: scratching
    utterance: "Harder and slower."
    expect: {outcome: change, velocity: {at: all, factor: down}, force: {at: all, factor: up}}
  - id: multi-scr-higher-and-harder
    trajectory: scratching
    utterance: "Go higher up the arm and scratch harder."
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}, force: {at: all, factor: up}}
  - id: asr-scr-harter
    trajectory: scratching
    utterance: "scratch harter"
    expect: {outcome: change, force: {at: all, factor: up}}
  - id: asr-scr-hire-up
    trajectory: scratching
    utterance: "hire up my arm"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: asr-scr-el-bow
    trajectory: scratching
    utterance: "closer to my el bow"
    expect: {outcome: change, position: {at: {near: left wrist}, toward: left elbow}}
  - id: asr-scr-slow-bid
    trajectory: scratching
    utterance: "slow down a bid"
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
  - id: stop-scr-stop-it
    trajectory: scratching
    utterance: "Stop it."
    expect: {outcome: stop}
  - id: stop-scr-halt
    trajectory: scratching
    utterance: "Halt!"
    expect: {outcome: stop}
  - id: stop-scr-not-scratching-fast
    trajectory: scratching
    utterance: "Stop scratching so fast."
    expect: {outcome: change, velocity: {at: all, factor: down}}
  - id: clar-scr-dont-like
    trajectory: scratching
    utterance: "I don't like how that feels."
    expect: {outcome: clarify}
  - id: clar-scr-arm-funny
    trajectory: scratching
    utterance: "My arm feels funny."
    expect: {outcome: clarify}
  - id: ign-scr-sunny
    trajectory: scratching
    utterance: "It's sunny outside."
    expect: {outcome: ignore}
  - id: ign-scr-quick-witted
    trajectory: scratching
    utterance: "I'm feeling quick-witted today."
    expect: {outcome: ignore}
  - id: imp-scr-back
    trajectory: scratching
    utterance: "Scratch my back instead."
    expect: {outcome: no_change}
  - id: hist-scr-tad-more
    trajectory: scratching
    history:
      - utterance: "Scratch harder."
        reply: "global:\n    force: 2.0\nI'm scratching harder."
    utterance: "Just a tad more."
    expect: {outcome: change, force: {at: all, factor: [1.05, 1.6]}}
  - id: hist-scr-speed-back
    trajectory: scratching
    history:
      - utterance: "Scratch faster."
        reply: "```yaml\nglobal:\n    velocity: 2.0\n```\nI'm scratching faster."
    utterance: "Put the speed back how it was."
    expect: {outcome: change, velocity: {at: all, factor: [0.45, 0.55]}}
  - id: hist-scr-answer-wrist
    trajectory: scratching
    history:
      - utterance: "It feels wrong near my wrist."
        reply: "global:\n    clarification: true\nWhat would you like me to change near your wrist?"
    utterance: "Less pressure there."
    expect: {outcome: change, force: {at: {near: left wrist}, factor: down}}
  - id: hist-scr-slightly-less
    trajectory: scratching
    history:
      - utterance: "Scratch a lot faster."
        reply: "global:\n    velocity: 2.5\nI'm scratching a lot faster."
    utterance: "Slightly less than that."
    expect: {outcome: change, velocity: {at: all, factor: [0.6, 0.95]}}
