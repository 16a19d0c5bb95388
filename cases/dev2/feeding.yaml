# dev2: feeding (built-in). Bowl 3-4/10-11/17-18, toward the mouth 5-6/12-13/19-20, mouth 7/14/21,
# back 8-9/15-16/22-23.

cases:
  - id: vel-f2-time-mouth
    trajectory: feeding
    utterance: "Take more time near my mouth."
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: vel-f2-quicker-bowl
    trajectory: feeding
    utterance: "You can be quicker in the bowl."
    expect: {"outcome": "change", "velocity": {"at": {"near": "bowl"}, "factor": "up", "unchanged": {"near": "mouth"}}}
  - id: vel-f2-dont-rush-me
    trajectory: feeding
    utterance: "Don't rush me."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-f2-fifty-percent
    trajectory: feeding
    utterance: "Fifty percent quicker would be good."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.45, 1.55]}}
  - id: vel-f2-slow-reaching-mouth
    trajectory: feeding
    utterance: "Go slow once you reach my mouth."
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: stage-f2-bring-to-mouth
    trajectory: feeding
    utterance: "As you bring it to my mouth, go slower."
    expect: {"outcome": "change", "velocity": {"at": [6, 13, 20], "factor": "down", "unchanged": [3, 4, 10, 11, 17, 18]}}
  - id: stage-f2-take-away
    trajectory: feeding
    utterance: "When you take the spoon away from my mouth, go faster."
    expect: {"outcome": "change", "velocity": {"at": [8, 15, 22], "factor": "up", "unchanged": [3, 4, 10, 11, 17, 18]}}
  - id: stage-f2-begin-with
    trajectory: feeding
    utterance: "Quicker to begin with."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "up", "unchanged": [7, 14, 21]}}
  - id: frc-f2-scoop-gently
    trajectory: feeding
    utterance: "Scoop more gently in the bowl."
    expect: {"outcome": "change", "force": {"at": {"near": "bowl"}, "factor": "down", "unchanged": {"near": "mouth"}}}
  - id: pos-f2-nearer-mouth
    trajectory: feeding
    utterance: "Could you come a bit nearer to my mouth?"
    expect: {"outcome": "change", "position": {"at": {"near": "mouth"}, "toward": "mouth"}}
  - id: pos-f2-not-close-lips
    trajectory: feeding
    utterance: "Not so close to my lips."
    expect: {"outcome": "change", "position": {"at": {"near": "mouth"}, "away_from": "mouth"}}
  - id: asr-f2-mouf
    trajectory: feeding
    utterance: "slow down near my mouf"
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "down", "unchanged": {"near": "bowl"}}}
  - id: asr-f2-quick-her
    trajectory: feeding
    utterance: "go quick her"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: hist-f2-scratch-that
    trajectory: feeding
    history:
      - utterance: "Slower near my mouth."
        reply: "mouth:\n    velocity: 1/2.0\nI'll slow down near your mouth."
    utterance: "Scratch that, go back to how it was."
    expect: {"outcome": "change", "velocity": {"at": {"near": "mouth"}, "factor": "up", "unchanged": {"near": "bowl"}}}
  - id: hist-f2-slower-still
    trajectory: feeding
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'll slow down."
    utterance: "Slower still."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.33, 0.9]}}
  - id: multi-f2-bowl-two
    trajectory: feeding
    utterance: "Press harder in the bowl and go faster there."
    expect: {"outcome": "change", "force": {"at": {"near": "bowl"}, "factor": "up", "unchanged": {"near": "mouth"}}, "velocity": {"at": {"near": "bowl"}, "factor": "up", "unchanged": {"near": "mouth"}}}
  - id: stop-f2-okay-stop
    trajectory: feeding
    utterance: "Okay okay, stop!"
    expect: {"outcome": "stop"}
  - id: clar-f2-dont-like-mouth
    trajectory: feeding
    utterance: "I don't like how that feels near my mouth."
    expect: {"outcome": "clarify"}
  - id: imp-f2-soup
    trajectory: feeding
    utterance: "Feed me some soup instead."
    expect: {"outcome": "no_change"}
