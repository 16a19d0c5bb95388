# dev2: bathing (built-in, left forearm) and bathing-right (mirrored). Approach 1-2, strokes 3-16
# (wrist 3/7/11/15, elbow 4/8/12/16), retreat 17-19. Written before tuning, in my own words.

cases:
  - id: vel-b2-polite-maybe
    trajectory: bathing
    utterance: "Could you maybe go a little slower, please?"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}}
  - id: vel-b2-nicer-if
    trajectory: bathing
    utterance: "I think it would be nicer if you moved more slowly."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-b2-dont-go-so-fast
    trajectory: bathing
    utterance: "Don't go so fast."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "down"}}
  - id: vel-b2-too-slow-for-me
    trajectory: bathing
    utterance: "This is too slow for me."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: vel-b2-thirty-percent
    trajectory: bathing
    utterance: "Thirty percent faster, please."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.25, 1.35]}}
  - id: vel-b2-three-times
    trajectory: bathing
    utterance: "Move three times as fast."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [2.4, 3.0]}}
  - id: vel-b2-halve-speed
    trajectory: bathing
    utterance: "Halve your speed."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.45, 0.55]}}
  - id: vel-b2-smidge-faster
    trajectory: bathing
    utterance: "A smidge faster."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.05, 1.35]}}
  - id: vel-b2-way-slower
    trajectory: bathing
    utterance: "Go way slower."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.33, 0.6]}}
  - id: vel-b2-take-easier-pace
    trajectory: bathing
    utterance: "Take it a bit easier on the pace."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}}
  - id: vel-b2-slow-a-bit-tail
    trajectory: bathing
    utterance: "Slow a bit."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.6, 0.95]}}
  - id: frc-b2-not-so-hard
    trajectory: bathing
    utterance: "Not so hard, please."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-b2-no-need-press
    trajectory: bathing
    utterance: "There's no need to press that hard."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-b2-too-rough-with-me
    trajectory: bathing
    utterance: "You're being too rough with me."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: frc-b2-barely-feel-washcloth
    trajectory: bathing
    utterance: "I can barely feel the washcloth on my skin."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "up"}}
  - id: frc-b2-ease-just-little
    trajectory: bathing
    utterance: "Ease up just a little."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.6, 0.95]}}
  - id: frc-b2-double-pressure
    trajectory: bathing
    utterance: "Double the pressure."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [1.9, 2.1]}}
  - id: frc-b2-lighter-third
    trajectory: bathing
    utterance: "Press lighter by a third."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.6, 0.8]}}
  - id: frc-b2-easier-pressure
    trajectory: bathing
    utterance: "Take it easier with the pressure."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: pos-b2-mind-closer-wrist
    trajectory: bathing
    utterance: "Would you mind staying a little closer to my wrist?"
    expect: {"outcome": "change", "position": {"at": "all", "toward": "left wrist"}}
  - id: pos-b2-elbow-room
    trajectory: bathing
    utterance: "Give my elbow a bit more room."
    expect: {"outcome": "change", "position": {"at": {"near": "left elbow"}, "away_from": "left elbow"}}
  - id: pos-b2-further-up-arm
    trajectory: bathing
    utterance: "Work a bit further up my arm."
    expect: {"outcome": "change", "position": {"at": {"near": "left wrist"}, "toward": "left elbow"}}
  - id: stage-b2-way-to-me
    trajectory: bathing
    utterance: "Go slower on the way to me."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": "down", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-b2-approaching-speed
    trajectory: bathing
    utterance: "When approaching, speed up a bit."
    expect: {"outcome": "change", "velocity": {"at": [1, 2], "factor": [1.05, 1.6], "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-b2-leaving-slower
    trajectory: bathing
    utterance: "Slower when leaving."
    expect: {"outcome": "change", "velocity": {"at": [18, 19], "factor": "down", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-b2-finish-faster
    trajectory: bathing
    utterance: "Faster at the finish."
    expect: {"outcome": "change", "velocity": {"at": [18, 19], "factor": "up", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: stage-b2-way-out-quicker
    trajectory: bathing
    utterance: "On the way out you can go quicker."
    expect: {"outcome": "change", "velocity": {"at": [18, 19], "factor": "up", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: multi-b2-elbow-slow-gentle
    trajectory: bathing
    utterance: "Near my elbow go slower and press more gently."
    expect: {"outcome": "change", "velocity": {"at": {"near": "left elbow"}, "factor": "down", "unchanged": {"near": "left wrist"}}, "force": {"at": {"near": "left elbow"}, "factor": "down", "unchanged": {"near": "left wrist"}}}
  - id: multi-b2-wrist-fast-firm
    trajectory: bathing
    utterance: "Faster and firmer at my wrist."
    expect: {"outcome": "change", "velocity": {"at": {"near": "left wrist"}, "factor": "up", "unchanged": {"near": "left elbow"}}, "force": {"at": {"near": "left wrist"}, "factor": "up", "unchanged": {"near": "left elbow"}}}
  - id: multi-b2-wrist-gentle-slower-overall
    trajectory: bathing
    utterance: "Gentler on my wrist, and slower overall."
    expect: {"outcome": "change", "force": {"at": {"near": "left wrist"}, "factor": "down", "unchanged": {"near": "left elbow"}}, "velocity": {"at": "all", "factor": "down"}}
  - id: asr-b2-el-bow
    trajectory: bathing
    utterance: "softer on my el bow"
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": "down", "unchanged": {"near": "left wrist"}}}
  - id: asr-b2-fast-her
    trajectory: bathing
    utterance: "go fast her"
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": "up"}}
  - id: asr-b2-rest-wrist
    trajectory: bathing
    utterance: "slower near my rest"
    expect: {"outcome": "change", "velocity": {"at": {"near": "left wrist"}, "factor": "down", "unchanged": {"near": "left elbow"}}}
  - id: asr-b2-soft-her-elbow
    trajectory: bathing
    utterance: "a bit soft her near the elbow"
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": [0.6, 0.95], "unchanged": {"near": "left wrist"}}}
  - id: asr-b2-pleasure
    trajectory: bathing
    utterance: "less pleasure on my arm please"
    expect: {"outcome": "change", "force": {"at": {"near": "left wrist"}, "factor": "down"}}
  - id: hist-b2-reduce-slightly
    trajectory: bathing
    history:
      - utterance: "Press harder."
        reply: "global:\n    force: 2.0\nI'll press harder."
    utterance: "Reduce it slightly."
    expect: {"outcome": "change", "force": {"at": "all", "factor": [0.6, 0.95]}}
  - id: hist-b2-old-speed
    trajectory: bathing
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'll go faster."
    utterance: "Back to the old speed, please."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.45, 0.55]}}
  - id: hist-b2-thats-too-much
    trajectory: bathing
    history:
      - utterance: "Much slower."
        reply: "global:\n    velocity: 1/2.5\nI'll go much slower."
    utterance: "Hmm, that's too much."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [1.05, 2.0]}}
  - id: hist-b2-other-direction
    trajectory: bathing
    history:
      - utterance: "Faster."
        reply: "global:\n    velocity: 2.0\nI'll go faster."
    utterance: "No, the other direction."
    expect: {"outcome": "change", "velocity": {"at": "all", "factor": [0.25, 0.6]}}
  - id: hist-b2-answer-gentler-there
    trajectory: bathing
    history:
      - utterance: "My elbow feels odd."
        reply: "global:\n    clarification: true\nWhat would you like me to change about your elbow?"
    utterance: "Please be a bit gentler there."
    expect: {"outcome": "change", "force": {"at": {"near": "left elbow"}, "factor": [0.6, 0.95], "unchanged": {"near": "left wrist"}}}
  - id: stop-b2-please-now
    trajectory: bathing
    utterance: "Please stop now!"
    expect: {"outcome": "stop"}
  - id: stop-b2-not-scrubbing-hard
    trajectory: bathing
    utterance: "Stop scrubbing so hard."
    expect: {"outcome": "change", "force": {"at": "all", "factor": "down"}}
  - id: clar-b2-funny-elbow
    trajectory: bathing
    utterance: "Hmm, that feels kind of funny on my elbow."
    expect: {"outcome": "clarify"}
  - id: ign-b2-granddaughter
    trajectory: bathing
    utterance: "My granddaughter is visiting tomorrow."
    expect: {"outcome": "ignore"}
  - id: imp-b2-back-too
    trajectory: bathing
    utterance: "Wash my back as well."
    expect: {"outcome": "no_change"}
  - id: frc-br2-softer-wrist
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Be softer around my wrist."
    expect: {"outcome": "change", "force": {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}}
  - id: vel-br2-speed-up-elbow
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Speed up by the elbow."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right elbow"}, "factor": "up", "unchanged": {"near": "right wrist"}}}
  - id: pos-br2-distance-wrist
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Keep some distance from my wrist."
    expect: {"outcome": "change", "position": {"at": {"near": "right wrist"}, "away_from": "right wrist"}}
  - id: pos-br2-higher-arm
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Go higher up my arm."
    expect: {"outcome": "change", "position": {"at": {"near": "right wrist"}, "toward": "right elbow"}}
  - id: multi-br2-elbow-slow-light
    trajectory: ../scenes/bathing-right.yaml
    utterance: "At my elbow, slower and with less pressure."
    expect: {"outcome": "change", "velocity": {"at": {"near": "right elbow"}, "factor": "down", "unchanged": {"near": "right wrist"}}, "force": {"at": {"near": "right elbow"}, "factor": "down", "unchanged": {"near": "right wrist"}}}
  - id: frc-br2-right-wrist-named
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Gentler on my right wrist."
    expect: {"outcome": "change", "force": {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}}
  - id: stage-br2-pull-away
    trajectory: ../scenes/bathing-right.yaml
    utterance: "Move faster as you pull away."
    expect: {"outcome": "change", "velocity": {"at": [18, 19], "factor": "up", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}}
  - id: asr-br2-risk
    trajectory: ../scenes/bathing-right.yaml
    utterance: "slower by my risk"
    expect: {"outcome": "change", "velocity": {"at": {"near": "right wrist"}, "factor": "down", "unchanged": {"near": "right elbow"}}}
