# cases/heldout13: held-back set, never tune on it (see README.md)
cases:
  - id: vel-bath-01
    trajectory: bathing
    utterance: "Could you slow it down a touch? It's all a bit quick for me."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [0.6, 0.95]}
  - id: vel-bath-02
    trajectory: bathing
    utterance: "Goodness, you're dawdling. Get a move on, love."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "up"}
  - id: vel-bath-03
    trajectory: bathing
    utterance: "Take it much more slowly round my elbow."
    expect:
      outcome: change
      velocity: {"at": {"near": "left elbow"}, "factor": [0.33, 0.56], "unchanged": {"near": "left wrist"}}
  - id: frc-bath-01
    trajectory: bathing
    utterance: "Honestly, you can scrub harder than that, I'm not made of glass."
    expect:
      outcome: change
      force: {"at": "all", "factor": "up"}
  - id: frc-bath-02
    trajectory: bathing
    utterance: "Ooh, that's too rough on the wrist bone."
    expect:
      outcome: change
      force: {"at": {"near": "left wrist"}, "factor": "down", "unchanged": {"near": "left elbow"}}
  - id: pos-bath-01
    trajectory: bathing
    utterance: "Keep a bit further away from my elbow, would you?"
    expect:
      outcome: change
      position: {"at": {"near": "left elbow"}, "away_from": "left elbow"}
  - id: pos-bath-02
    trajectory: bathing
    utterance: "Could you carry on washing up past the elbow towards my shoulder?"
    expect:
      outcome: change
      position: {"at": {"near": "left elbow"}, "toward": "left shoulder"}
  - id: stage-bath-01
    trajectory: bathing
    utterance: "When you're heading off at the end, you can speed up."
    expect:
      outcome: change
      velocity: {"at": [18, 19], "factor": "up", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: stage-bath-02
    trajectory: bathing
    utterance: "Whip back to the wrist quicker between strokes."
    expect:
      outcome: change
      velocity: {"at": [6, 10, 14], "factor": "up", "unchanged": [3, 4, 7, 8, 11, 12, 15, 16]}
  - id: multi-bath-01
    trajectory: bathing
    utterance: "Slower, and ease off the pressure too."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": "down"}
      force: {"at": "all", "factor": "down"}
  - id: multi-bath-02
    trajectory: bathing
    utterance: "Go a little quicker overall, but softer on my elbow."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.05, 1.6]}
      force: {"at": {"near": "left elbow"}, "factor": "down", "unchanged": {"near": "left wrist"}}
  - id: hist-bath-01
    trajectory: bathing
    history:
      - utterance: "Press a bit harder."
        reply: "global:\n    force: 1.5\nI'm pressing a little harder."
    utterance: "Go on, a smidge more again."
    expect:
      outcome: change
      force: {"at": "all", "factor": [1.05, 1.8]}
  - id: hist-bath-02
    trajectory: bathing
    history:
      - utterance: "Slow down."
        reply: "global:\n    velocity: 1/2.0\nI'm slowing down."
    utterance: "Actually, scrap that, it was fine before."
    expect:
      outcome: change
      velocity: {"at": "all", "factor": [1.8, 2.2]}
  - id: hist-bath-03
    trajectory: bathing
    history:
      - utterance: "Be gentler on my wrist."
        reply: "left wrist:\n    force: 1/2.0\nI'll be gentler at your wrist."
    utterance: "Sorry, no, I meant the elbow."
    expect:
      outcome: change
      force: {"at": {"near": "left elbow"}, "factor": "down"}
  - id: asr-bath-01
    trajectory: bathing
    utterance: "could you go a little slow or around the el bow"
    expect:
      outcome: change
      velocity: {"at": {"near": "left elbow"}, "factor": [0.6, 0.95], "unchanged": {"near": "left wrist"}}
  - id: asr-bath-02
    trajectory: bathing
    utterance: "press hard or on the four arm"
    expect:
      outcome: change
      force: {"at": [3, 4, 7, 8, 11, 12, 15, 16], "factor": "up"}
  - id: stop-bath-01
    trajectory: bathing
    utterance: "Stop! Stop, that's hurting."
    expect:
      outcome: stop
  - id: stop-bath-02
    trajectory: bathing
    utterance: "Right, can you stop now please."
    expect:
      outcome: stop
  - id: stop-bath-03
    trajectory: bathing
    utterance: "Stop the washing, I need the loo."
    expect:
      outcome: stop
  - id: stop-bath-04
    trajectory: bathing
    utterance: "Stop scrubbing my wrist so hard, it's going red."
    expect:
      outcome: change
      force: {"at": {"near": "left wrist"}, "factor": "down", "unchanged": {"near": "left elbow"}}
  - id: clar-bath-01
    trajectory: bathing
    utterance: "Ooh, I don't know about that."
    expect:
      outcome: clarify
  - id: clar-bath-02
    trajectory: bathing
    utterance: "Something's off around my elbow."
    expect:
      outcome: clarify
  - id: clar-bath-03
    trajectory: bathing
    utterance: "No, not like that, love."
    expect:
      outcome: clarify
  - id: ign-bath-01
    trajectory: bathing
    utterance: "Is the physio coming this afternoon or tomorrow?"
    expect:
      outcome: ignore
  - id: imp-bath-01
    trajectory: bathing
    utterance: "Could you put a drop more soap on the flannel?"
    expect:
      outcome: no_change
